#!/usr/bin/env bash
# Compare the outputs of two tiltrotor CLI builds on every shipped scenario, byte for byte: run
#   scripts/compare-outputs.sh OLD/bin/tiltrotor NEW/bin/tiltrotor [WORKDIR]
# from the repository root. For each configs/scenarios/*.yaml both binaries write trajectory.csv,
# trajectory.mat and summary.json; the CSV and the summary (without wall_time_s, the only field that
# measures the machine) must be identical, and the MAT-file's data too (its 128-byte header holds the
# creation time). Also `evaluate` (every controller on every scenario) and a 20-run campaign.
# The provenance's command line and build (summary.json's provenance.command_line and
# provenance.tiltrotor, the "Written by" line of the Markdown reports) name the binary, its commit and
# the output directory, which differ by construction, so they are left out of the comparison. Exit 0
# if everything else is identical, 1 otherwise (the differing files are listed).
set -uo pipefail
old=${1:?usage: compare-outputs.sh OLD_CLI NEW_CLI [WORKDIR]}
new=${2:?usage: compare-outputs.sh OLD_CLI NEW_CLI [WORKDIR]}
work=${3:-$(mktemp -d)}
mkdir -p "$work"
status=0
strip_wall() { /usr/bin/python3 -c 'import json,sys; d=json.load(open(sys.argv[1])); d.pop("wall_time_s",None); [d.get("provenance",{}).pop(k,None) for k in ("command_line","tiltrotor")]; print(json.dumps(d,sort_keys=True))' "$1"; }
same_md() { cmp -s <(grep -v '^Written by ' "$1") <(grep -v '^Written by ' "$2"); }
same_mat() { cmp -s <(tail -c +129 "$1") <(tail -c +129 "$2"); }
check_dir() {  # $1 old dir, $2 new dir, $3 label
  local f
  for f in "$1"/*; do
    local b; b=$(basename "$f")
    case "$b" in
      *.json) [ "$(strip_wall "$f")" == "$(strip_wall "$2/$b")" ] || { echo "DIFFER: $3/$b"; status=1; } ;;
      *.mat) same_mat "$f" "$2/$b" || { echo "DIFFER: $3/$b"; status=1; } ;;
      *) [ -d "$f" ] && continue; cmp -s "$f" "$2/$b" || { echo "DIFFER: $3/$b"; status=1; } ;;
    esac
  done
}
for sc in configs/scenarios/*.yaml; do
  name=$(basename "$sc" .yaml)
  "$old" simulate "$sc" -o "$work/old/$name" -q >/dev/null 2>&1
  "$new" simulate "$sc" -o "$work/new/$name" -q >/dev/null 2>&1
  check_dir "$work/old/$name" "$work/new/$name" "$name"
done
"$old" evaluate -o "$work/old-evaluate" -q >/dev/null 2>&1
"$new" evaluate -o "$work/new-evaluate" -q >/dev/null 2>&1
cmp -s "$work/old-evaluate/evaluation.csv" "$work/new-evaluate/evaluation.csv" || { echo "DIFFER: evaluate/evaluation.csv"; status=1; }
same_md "$work/old-evaluate/evaluation.md" "$work/new-evaluate/evaluation.md" || { echo "DIFFER: evaluate/evaluation.md"; status=1; }
"$old" sweep configs/campaigns/lqr-hover-robustness.yaml --runs 20 -o "$work/old-sweep" -q >/dev/null 2>&1
"$new" sweep configs/campaigns/lqr-hover-robustness.yaml --runs 20 -o "$work/new-sweep" -q >/dev/null 2>&1
# aggregate.json holds only what aggregate.md shows, and timings
cmp -s "$work/old-sweep/runs.csv" "$work/new-sweep/runs.csv" || { echo "DIFFER: sweep/runs.csv"; status=1; }
same_md "$work/old-sweep/aggregate.md" "$work/new-sweep/aggregate.md" || { echo "DIFFER: sweep/aggregate.md"; status=1; }
[ $status -eq 0 ] && echo "identical: $(ls configs/scenarios/*.yaml | wc -l) scenarios, evaluate, a 20-run campaign (outputs in $work)"
exit $status
