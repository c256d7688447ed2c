# SPDX-License-Identifier: GPL-3.0-or-later
"""VecEnv's Python boundary: one step of n TT-1 vehicles with numpy arrays in and out.

The C++ core is timed by Google Benchmark (BM_BatchStep, BM_BatchBareRk4 in bench/bench_batch.cpp);
this measures what Python adds on top: the actions array in, obs/reward/terminated/truncated/info
out, nothing per vehicle in Python. The flight is that of BM_BatchStep (TT-1 near its hover trim at
1 km, one 1-ms RK4 step per 1-kHz command). Prints ns per vehicle-step for each (n, threads), the
median of `--repeat` timings of `--seconds` each. docs/PERFORMANCE.md "VecEnv" has the figures.

    PYTHONPATH=build/python /usr/bin/python3 bench/vec_env.py [--n 1024] [--threads 1 2]
"""
import argparse
import statistics
import time
from pathlib import Path

import numpy as np

import tiltrotor

TT1 = str(Path(__file__).resolve().parents[1] / "configs" / "vehicles" / "tt1.yaml")


def main():
    p = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("--n", type=int, nargs="+", default=[1024])
    p.add_argument("--threads", type=int, nargs="+", default=[1, 2])
    p.add_argument("--seconds", type=float, default=1.0)
    p.add_argument("--repeat", type=int, default=3)
    a = p.parse_args()
    v = tiltrotor.load_vehicle(TT1)
    trim = tiltrotor.trim(v)
    u = np.array(trim.u)
    u[0] *= 1.005
    scenario = tiltrotor.load_scenario({
        "vehicle": TT1, "duration_s": 1e4, "initial_state": {"z": -1000}, "output": {"rate_hz": 1},
        "inputs": {"rate_hz": 1000, **dict(zip(v.input_names, map(float, trim.u)))},
        "integrator": {"type": "rk4", "dt_s": 0.001}})
    for n in a.n:
        actions = np.ascontiguousarray(np.tile(u, (n, 1)))
        for threads in a.threads:
            venv = tiltrotor.VecEnv(scenario, n, threads=threads)
            venv.reset()
            venv.step(actions)  # the first step starts the episodes' clocks (warm-up)
            times = []
            for _ in range(a.repeat):
                steps, t0 = 0, time.perf_counter()
                while time.perf_counter() - t0 < a.seconds:
                    venv.step(actions)
                    steps += 1
                times.append((time.perf_counter() - t0) / steps / n * 1e9)
            print(f"VecEnv n={n} threads={threads}: {statistics.median(times):.0f} ns per vehicle-step "
                  f"(median of {a.repeat}: {', '.join(f'{t:.0f}' for t in times)})")


if __name__ == "__main__":
    main()
