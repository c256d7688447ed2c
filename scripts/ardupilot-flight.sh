#!/usr/bin/env bash
# SPDX-License-Identifier: GPL-3.0-or-later
#
# ardupilot-flight.sh - fly ArduPlane SITL (real ArduPilot firmware) on tiltrotor's physics and
# check the flight (docs/ardupilot.md). Opt-in, not in CI: it needs an ArduPlane SITL binary
# (scripts/build-arduplane.sh builds one) and takes a few minutes.
#
#   ARDUPLANE=/path/to/arduplane scripts/ardupilot-flight.sh [OUT]      (default OUT: results/ardupilot-flight)
#
# What it does:
#   1. installs node-mavlink (npm) once into $FLIGHT_DEPS (default ~/.cache/tiltrotor/ardupilot-flight),
#      outside the repository: the MAVLink library the ground station uses;
#   2. starts `tiltrotor sitl` for configs/vehicles/tt1-vtol.yaml (recording to OUT/record) and
#      ArduPlane with configs/sitl/tt1-vtol.parm (fresh EEPROM, --speedup $SPEEDUP, default 8);
#   3. runs the ground station scripts/ardupilot_flight.mjs: arm in QLOITER on the ground, climb to
#      15 m, hold 20 s, then AUTO: VTOL take-off, transition, two fixed-wing waypoints, VTOL landing;
#   4. ends both, plots the record (OUT/record/plots) and checks it: the altitude held within 1 m in
#      the 20-s hover (of its mean, which is at least 14 m: the stick is centred at 14.5 m and QLOITER
#      stops the climb above that), the transition completed (airspeed above AIRSPEED_MIN with the rotors forward),
#      landed within 5 m of home, and no crash status. Exit 0 if every check passes.
# Environment: ARDUPLANE (required), TILTROTOR (default build/bin/tiltrotor), SPEEDUP, FLIGHT_DEPS,
# NODE (default node), PYTHON (default /usr/bin/python3).
set -euo pipefail
cd "$(dirname "$0")/.."
REPO=$PWD
ARDUPLANE=${ARDUPLANE:?set ARDUPLANE=/path/to/arduplane (scripts/build-arduplane.sh builds it)}
TILTROTOR=${TILTROTOR:-$REPO/build/bin/tiltrotor}
OUT=$(realpath -m "${1:-results/ardupilot-flight}")
SPEEDUP=${SPEEDUP:-8}
FLIGHT_DEPS=${FLIGHT_DEPS:-$HOME/.cache/tiltrotor/ardupilot-flight}
NODE=${NODE:-node}
PYTHON=${PYTHON:-/usr/bin/python3}
[[ -x "$ARDUPLANE" ]] || { echo "ardupilot-flight.sh: ARDUPLANE=$ARDUPLANE is not an executable" >&2; exit 2; }
[[ -x "$TILTROTOR" ]] || { echo "ardupilot-flight.sh: $TILTROTOR missing: run scripts/build.sh" >&2; exit 2; }

# 1. node-mavlink, pinned, outside the repository.
if [[ ! -f "$FLIGHT_DEPS/node_modules/node-mavlink/package.json" ]]; then
  echo "==> installing node-mavlink into $FLIGHT_DEPS"
  mkdir -p "$FLIGHT_DEPS"
  (cd "$FLIGHT_DEPS" && { [[ -f package.json ]] || npm init -y >/dev/null; } && npm install --no-fund --no-audit node-mavlink@2.3.0)
fi
# ES modules resolve packages beside the script: run a copy of the ground station from there.
cp scripts/ardupilot_flight.mjs "$FLIGHT_DEPS/"

rm -rf "$OUT"
mkdir -p "$OUT/arduplane"
pids=()
cleanup() { for p in "${pids[@]}"; do kill "$p" 2>/dev/null || true; done; }
trap cleanup EXIT

# 2. the physics server, then the autopilot (each logging to OUT).
"$TILTROTOR" sitl --vehicle configs/vehicles/tt1-vtol.yaml -o "$OUT/record" >"$OUT/sitl.log" 2>&1 &
sitl_pid=$!
pids+=("$sitl_pid")
sleep 1
(cd "$OUT/arduplane" && exec "$ARDUPLANE" --model JSON:127.0.0.1 --serial0 udpclient:127.0.0.1:14550 \
   --speedup "$SPEEDUP" --wipe --defaults "$REPO/configs/sitl/tt1-vtol.parm") >"$OUT/arduplane.log" 2>&1 &
pids+=("$!")
echo "==> tiltrotor sitl (pid $sitl_pid) and ArduPlane (pid $!) running; logs in $OUT"

# 3. the ground station.
status=0
"$NODE" "$FLIGHT_DEPS/ardupilot_flight.mjs" 14550 "$OUT/flight.json" | tee "$OUT/flight.log" || status=$?

# 4. end the flight (SIGINT: the server writes the record), plot and check it.
kill "${pids[1]}" 2>/dev/null || true
kill -INT "$sitl_pid" 2>/dev/null || true
wait "$sitl_pid" || true
"$TILTROTOR" plot "$OUT/record" >/dev/null
"$PYTHON" - "$OUT" "$status" <<'PY'
import csv, json, math, sys
out, status = sys.argv[1], int(sys.argv[2])
flight = json.load(open(f"{out}/flight.json"))
summary = json.load(open(f"{out}/record/summary.json"))
rows = list(csv.DictReader(open(f"{out}/record/trajectory.csv")))
checks = []
def check(ok, what):
    checks.append(ok)
    print(f"{'PASS' if ok else 'FAIL'}: {what}")
check(status == 0 and flight["result"] == "landed", f"the mission ran to the landing ({flight['result']})")
hold = flight.get("hold")
if hold:
    t0, t1 = hold["start_ms"] / 1000, hold["end_ms"] / 1000
    alt = [-float(r["z"]) for r in rows if t0 <= float(r["t"]) <= t1]
    mean = sum(alt) / max(len(alt), 1)
    check(bool(alt) and mean >= 14 and max(abs(a - mean) for a in alt) <= 1.0,
          f"hover: altitude held within 1 m for {t1 - t0:.0f} s at {mean:.2f} m (true altitude "
          f"{min(alt, default=math.nan):.2f}-{max(alt, default=math.nan):.2f} m; the autopilot's estimate "
          f"{hold['min_alt']:.2f}-{hold['max_alt']:.2f} m)")
else:
    check(False, "hover hold reached")
airspeed = [math.hypot(float(r["u"]) - 0, float(r["w"])) for r in rows]
tilted = [min(float(r["delta_l"]), float(r["delta_r"])) for r in rows]
fw = [a for a, d in zip(airspeed, tilted) if d > math.radians(80)]
check(bool(fw) and max(fw) >= 13, f"transition completed: rotors forward (> 80 deg) at up to {max(fw, default=0):.1f} m/s body speed")
last = rows[-1]
dist = math.hypot(float(last["x"]), float(last["y"]))
check(dist <= 5, f"landed within 5 m of home ({dist:.2f} m)")
check(summary["status"] in ("completed", "interrupted"), f"no crash ({summary['status']}: {summary['reason']})")
print(f"record: {out}/record (plots in {out}/record/plots)")
sys.exit(0 if all(checks) else 1)
PY
