#!/usr/bin/env bash
# Installs every build, test and run dependency of tiltrotor from Debian 12 apt.
# Idempotent and non-interactive; run as root (or via sudo) on a fresh machine.
set -euo pipefail

PACKAGES=(
  build-essential cmake ninja-build pkg-config
  libeigen3-dev libboost-dev libyaml-cpp-dev libcli11-dev libfmt-dev nlohmann-json3-dev
  libgtest-dev libgmock-dev googletest libbenchmark-dev
  libslicot-dev liblapack-dev libblas-dev gfortran libmatio-dev libtbb-dev
  coinor-libipopt-dev  # constrained optimisation (min-power trims, the conversion corridor)
  libopenmpi-dev openmpi-bin
  octave octave-control
  python3-numpy python3-matplotlib python3-scipy python3-pandas
  python3-pybind11 pybind11-dev python3-pytest python3-yaml
  python3-jsonschema  # the config files' JSON Schemas are checked with it (python/tests/test_schema.py)
  python3-pip python3-venv python3-setuptools  # `pip install .` (pyproject.toml, setup.py) and its test
  chromium python3-pil  # `tiltrotor report` is tested in headless Chromium (python/tests/test_report.py)
  clang-14 libclang-rt-14-dev  # scripts/fuzz.sh: libFuzzer, ASan, UBSan
)
# `tiltrotor report` bundles its web front-end with Node.js and npm at build time. Install Debian's
# only where they are absent: a NodeSource `nodejs` already ships npm, and Debian's npm conflicts with it.
command -v node >/dev/null 2>&1 || PACKAGES+=(nodejs)
command -v npm >/dev/null 2>&1 || PACKAGES+=(npm)

missing=()
for p in "${PACKAGES[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done

if [ ${#missing[@]} -eq 0 ]; then
  echo "setup: all ${#PACKAGES[@]} packages already installed"
  exit 0
fi

SUDO=""
if [ "$(id -u)" -ne 0 ]; then SUDO="sudo"; fi
echo "setup: installing ${missing[*]}"
export DEBIAN_FRONTEND=noninteractive
$SUDO apt-get update -qq
$SUDO apt-get install -y -qq --no-install-recommends "${missing[@]}"
