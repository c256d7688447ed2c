#!/usr/bin/env bash
# SPDX-License-Identifier: GPL-3.0-or-later
#
# build-arduplane.sh - build ArduPilot's ArduPlane SITL binary *outside* this repository,
# for flying tiltrotor's JSON physics server (see the usage line printed at the end).
#
# This program is free software: you can redistribute it and/or modify it under the terms
# of the GNU General Public License as published by the Free Software Foundation, either
# version 3 of the License, or (at your option) any later version. It is distributed
# WITHOUT ANY WARRANTY; see the file LICENSE at the root of this repository.
#
# Nothing of ArduPilot is copied into this repository: the tree is checked out in
# $ARDUPILOT_DIR and built there. Re-running the script skips the steps already done.
#
# Environment:
#   ARDUPILOT_DIR     where to check out and build ArduPilot (default: $HOME/ardupilot)
#   ARDUPILOT_COMMIT  ArduPilot commit to build (default: 90700977c5, the tested one)
#   ARDUPILOT_MIRROR  unset: clone from github.com (needs internet). Set to a directory of
#                     local git mirrors named OWNER+NAME/repo (e.g. /work/.mirror) to take
#                     the tree and its submodules from there instead (offline machines).
#   ARDUPILOT_MIRROR_TREE  mirror holding the ArduPilot tree (default: ArduPilot+ardupilot)
#   PYTHON            Python with empy 3.x, used for waf (default: /usr/bin/python3)
#   JOBS              parallel compile jobs (default: nproc);  NICE  niceness (default: 15)
#   REBUILD=1         run `waf plane` even if the binary already exists
set -euo pipefail

ARDUPILOT_DIR=${ARDUPILOT_DIR:-$HOME/ardupilot}
ARDUPILOT_COMMIT=${ARDUPILOT_COMMIT:-90700977c553d2dfd95a305acf1c3e098e4d9477}
ARDUPILOT_MIRROR=${ARDUPILOT_MIRROR:-}
ARDUPILOT_MIRROR_TREE=${ARDUPILOT_MIRROR_TREE:-ArduPilot+ardupilot}
PYTHON=${PYTHON:-/usr/bin/python3}
JOBS=${JOBS:-$(nproc)}
NICE=${NICE:-15}
REBUILD=${REBUILD:-0}
# The submodules a SITL build needs (networking is configured off, so lwip is not needed).
MODULES=(modules/waf modules/mavlink modules/littlefs modules/DroneCAN/DSDL
  modules/DroneCAN/pydronecan modules/DroneCAN/dronecan_dsdlc modules/DroneCAN/libcanard)
CONFIGURE_ARGS=(--board sitl --debug --disable-networking --no-submodule-update)
BIN=$ARDUPILOT_DIR/build/sitl/bin/arduplane

STEP="start"
step() { STEP=$1; echo "==> $1"; }
die() { echo "build-arduplane.sh: error: $*" >&2; exit 1; }
on_exit() {
  local rc=$?
  [[ $rc -eq 0 ]] || echo "build-arduplane.sh: step \"$STEP\" failed (exit $rc)." \
    "Fix the error above and re-run: the steps already done are skipped." >&2
}
trap on_exit EXIT

# Mirror directory for a GitHub URL: https://github.com/Owner/Name(.git) -> $ARDUPILOT_MIRROR/Owner+Name/repo,
# matched case-insensitively (GitHub names are; e.g. DroneCAN/DSDL is mirrored as dronecan+DSDL).
mirror_of() {
  local name=${1#https://github.com/}; name=${name%.git}; name=${name//\//+}
  local dir; dir=$(find "$ARDUPILOT_MIRROR" -mindepth 1 -maxdepth 1 -iname "$name" -print -quit)
  [[ -n "$dir" && -d "$dir/repo" ]] || die "no mirror of $1 under $ARDUPILOT_MIRROR (expected ${name}/repo)"
  echo "$dir/repo"
}

# Clone a local mirror into DEST and check out COMMIT. Mirror snapshots may lack a few large
# blobs (board pictures, prebuilt ARM libraries, a test log): a sparse checkout leaves out
# exactly the files whose blobs `git cat-file` cannot find, none of which the SITL build uses.
clone_from_mirror() {  # SRC DEST COMMIT
  local src=$1 dest=$2 commit=$3 missing
  git clone -q --no-checkout "$src" "$dest" || die "git clone $src"
  git -C "$dest" cat-file -e "$commit^{commit}" 2>/dev/null || die "$src lacks commit $commit"
  missing=$(git -C "$dest" ls-tree -r "$commit" | awk '$2 == "blob" { print $3 }' |
    git -C "$dest" cat-file --batch-check | awk '$2 == "missing" { print $1 }')
  if [[ -n "$missing" ]]; then
    echo "    leaving out $(wc -l <<<"$missing") file(s) whose blobs the mirror lacks"
    git -C "$dest" config core.sparseCheckout true
    { echo '/*'; git -C "$dest" ls-tree -r "$commit" | grep -Ff <(echo "$missing") | cut -f2- | sed 's|^|!/|'; } \
      >"$(git -C "$dest" rev-parse --absolute-git-dir)/info/sparse-checkout"
  fi
  # (git still names the left-out blobs as "invalid object" while writing its index: harmless, hidden)
  git -C "$dest" -c advice.detachedHead=false checkout -q "$commit" 2> >(grep -v '^error: invalid object' >&2) ||
    die "checkout of $commit in $dest"
}

# True if DIR is a checkout whose HEAD is COMMIT.
at_commit() { [[ -e "$1/.git" && "$(git -C "$1" rev-parse HEAD 2>/dev/null)" == "$2" ]]; }

# Step 1: the ArduPilot tree at the pinned commit, in $ARDUPILOT_DIR.
step "ArduPilot tree at ${ARDUPILOT_COMMIT:0:10} in $ARDUPILOT_DIR"
command -v git >/dev/null || die "git is missing: apt-get install -y git"
if at_commit "$ARDUPILOT_DIR" "$ARDUPILOT_COMMIT"; then
  echo "    already there"
elif [[ -e "$ARDUPILOT_DIR" ]]; then
  die "$ARDUPILOT_DIR exists but is not a checkout of $ARDUPILOT_COMMIT: remove it or set ARDUPILOT_DIR"
elif [[ -n "$ARDUPILOT_MIRROR" ]]; then
  [[ -d "$ARDUPILOT_MIRROR/$ARDUPILOT_MIRROR_TREE/repo" ]] ||
    die "no ArduPilot mirror at $ARDUPILOT_MIRROR/$ARDUPILOT_MIRROR_TREE/repo: set ARDUPILOT_MIRROR_TREE"
  clone_from_mirror "$ARDUPILOT_MIRROR/$ARDUPILOT_MIRROR_TREE/repo" "$ARDUPILOT_DIR" "$ARDUPILOT_COMMIT"
else  # shallow fetch of just that commit (a full clone of ArduPilot is well over 1 GB)
  git init -q "$ARDUPILOT_DIR"
  git -C "$ARDUPILOT_DIR" remote add origin https://github.com/ArduPilot/ardupilot.git
  git -C "$ARDUPILOT_DIR" fetch -q --depth 1 origin "$ARDUPILOT_COMMIT" || {
    rm -rf "$ARDUPILOT_DIR"; die "fetching $ARDUPILOT_COMMIT from github.com (no internet? set ARDUPILOT_MIRROR)"; }
  git -C "$ARDUPILOT_DIR" -c advice.detachedHead=false checkout -q FETCH_HEAD
fi
cd "$ARDUPILOT_DIR"

# Step 2: the submodules, each at the commit the tree pins (`git ls-tree HEAD <path>`),
# plus pymavlink inside mavlink. Upstream's pins are used (e.g. littlefs from ArduPilot/littlefs,
# whose pin builds cleanly with -Werror=unused-variable under GCC 12). With a mirror they come from their upstream repositories'
# mirrors, found by the URL in .gitmodules; otherwise via `git submodule update`.
step "submodules"
need_module() {  # REPO_DIR PATH: fetch PATH of the checkout REPO_DIR at its pinned commit
  local repo=$1 path=$2 pin name url src
  pin=$(git -C "$repo" ls-tree HEAD "$path" | awk '$2 == "commit" { print $3 }')
  [[ -n "$pin" ]] || die "$repo pins no submodule at $path"
  if at_commit "$repo/$path" "$pin"; then echo "    $path: already at ${pin:0:10}"; return; fi
  echo "    $path: ${pin:0:10}"
  if [[ -n "$ARDUPILOT_MIRROR" ]]; then
    name=$(git -C "$repo" config -f .gitmodules --get-regexp '^submodule\..*\.path$' |
      awk -v p="$path" '$2 == p { sub(/^submodule\./, "", $1); sub(/\.path$/, "", $1); print $1 }')
    url=$(git -C "$repo" config -f .gitmodules "submodule.$name.url") || die "no URL for $path in .gitmodules"
    src=$(mirror_of "$url")
    rm -rf "${repo:?}/$path"
    clone_from_mirror "$src" "$repo/$path" "$pin"
  else
    git -C "$repo" submodule update --init -- "$path" || die "git submodule update $path (no internet? set ARDUPILOT_MIRROR)"
  fi
}
for m in "${MODULES[@]}"; do need_module "$ARDUPILOT_DIR" "$m"; done
need_module "$ARDUPILOT_DIR/modules/mavlink" pymavlink

# Step 3: build tools. waf runs under Debian's python3, which must have empy 3.x (empy 4
# breaks dronecan_dsdlc), future (mavgen), lxml (mavgen's XML check) and pexpect (dsdlc).
step "build tools and Python modules"
PKGS=()
command -v g++ >/dev/null || PKGS+=(g++)
"$PYTHON" -c 'import em, sys; sys.exit(not em.__version__.startswith("3."))' 2>/dev/null || PKGS+=(python3-empy)
for mod in future lxml pexpect; do "$PYTHON" -c "import $mod" 2>/dev/null || PKGS+=("python3-$mod"); done
if [[ ${#PKGS[@]} -gt 0 ]]; then
  echo "    installing ${PKGS[*]}"
  SUDO=(); [[ $(id -u) -eq 0 ]] || SUDO=(sudo)
  "${SUDO[@]}" apt-get install -y "${PKGS[@]}" || die "apt-get install -y ${PKGS[*]} (try apt-get update first)"
  "$PYTHON" -c 'import em, future, lxml, pexpect' || die "$PYTHON still lacks empy/future/lxml/pexpect: set PYTHON"
else
  echo "    all present"
fi
# Debian's python first on PATH, so that waf's helper scripts use it too (not e.g. pyenv's).
PATH="$(dirname "$PYTHON"):$PATH"; export PATH

# Step 4: configure the SITL board: debug symbols, networking (lwip) off, and no submodule
# update (waf would try to re-clone from the URLs in .gitmodules). Redone only if the
# arguments change (recorded in a stamp file in the build directory).
step "waf configure ${CONFIGURE_ARGS[*]}"
STAMP=build/.build-arduplane-configure
if [[ -f "$STAMP" && "$(cat "$STAMP")" == "${CONFIGURE_ARGS[*]}" && -f build/c4che/sitl_cache.py ]]; then
  echo "    already configured"
else
  nice -n "$NICE" "$PYTHON" ./waf configure "${CONFIGURE_ARGS[@]}" || die "waf configure (see build/config.log)"
  echo "${CONFIGURE_ARGS[*]}" >"$STAMP"
fi

# Step 5: build ArduPlane (11-18 min on two cores, ~1300 files), at low priority.
step "waf plane (-j$JOBS, nice $NICE)"
if [[ -x "$BIN" && "$BIN" -nt "$STAMP" && "$REBUILD" != 1 ]]; then
  echo "    $BIN already built (REBUILD=1 to run waf again)"
else
  start=$SECONDS
  nice -n "$NICE" "$PYTHON" ./waf plane -j "$JOBS" || die "waf plane (scroll up for the first compiler error)"
  echo "    built in $(( (SECONDS - start) / 60 )) min $(( (SECONDS - start) % 60 )) s"
fi

# Step 6: smoke test: the binary runs and prints its help.
step "smoke test"
"$BIN" --help >/dev/null 2>&1 || die "$BIN --help did not run"
echo
echo "ArduPlane SITL: $BIN"
echo "Fly tt1-vtol with it (docs/ardupilot.md): in one shell, from tiltrotor's source tree,"
echo "  tiltrotor sitl --vehicle configs/vehicles/tt1-vtol.yaml -o results/sitl"
echo "and in another"
echo "  $BIN --model JSON:127.0.0.1 --serial0 udpclient:127.0.0.1:14550 --defaults configs/sitl/tt1-vtol.parm"
