#!/usr/bin/env python3
"""Side-by-side speed of `fvk-sce simulate` and the numpy peer (benches/peer/numpy_euler.py):
the same N, g, dt and integrator (Euler), alternating the two, whole process (start-up, planning
and statistics included), pinned to one core with taskset; then both cores (two runs of the
simulator against two peer processes at once). Prints one table and, with --json, one JSON
document. Numbers go to docs/benchmarks.md; nothing here is asserted.

Usage: python3 benches/peer/compare.py [--n 20] [--rounds 3] [--precision f64 f32]
       [--bin target/release/fvk-sce] [--json]
"""

import argparse
import json
import os
import shutil
import subprocess
import sys
import time

HERE = os.path.dirname(os.path.abspath(__file__))


def wall(cmd, env=None):
    t = time.perf_counter()
    subprocess.run(cmd, check=True, stdout=subprocess.DEVNULL, env=env)
    return time.perf_counter() - t


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--n", type=int, default=20)
    ap.add_argument("--g", type=float, default=0.1)
    ap.add_argument("--dt", type=float, default=1e-6)
    ap.add_argument("--rounds", type=int, default=3)
    ap.add_argument("--seconds", type=float, default=4.0, help="rough length of each timed run")
    ap.add_argument("--precision", nargs="+", default=["f64", "f32"],
                    help="precisions to time ('default': pass no --precision, for old builds)")
    ap.add_argument("--bin", default=os.path.join(HERE, "..", "..", "target", "release", "fvk-sce"))
    ap.add_argument("--no-pair", action="store_true", help="skip the two-core comparison")
    ap.add_argument("--json", action="store_true")
    a = ap.parse_args()
    if not os.path.exists(a.bin):
        print(f"compare: no binary at {a.bin}: run `cargo build --release` first", file=sys.stderr)
        sys.exit(2)
    pin = ["taskset", "-c", "0"] if shutil.which("taskset") else []
    pin2 = ["taskset", "-c", "0,1"] if shutil.which("taskset") else []
    env1 = dict(os.environ, RAYON_NUM_THREADS="1", OMP_NUM_THREADS="1", OPENBLAS_NUM_THREADS="1")

    def peer(steps, cpu=pin):
        return cpu + [sys.executable, os.path.join(HERE, "numpy_euler.py"), "--n", str(a.n),
                      "--g", str(a.g), "--dt", str(a.dt), "--steps", str(steps)]

    def ours(steps, precision, runs=1, cpu=pin):
        return cpu + [a.bin, "simulate", "--g", str(a.g), "--n", str(a.n), "--dt", str(a.dt),
                      "--steps", str(steps), "--runs", str(runs), "--integrator", "euler",
                      "--json"] + ([] if precision == "default" else ["--precision", precision])

    # Calibrate the step counts so that each timed run lasts about --seconds.
    t = wall(peer(200), env1)
    peer_steps = max(200, int(200 * a.seconds / t))
    t = wall(ours(2000, a.precision[0]), env1)
    our_steps = max(2000, int(2000 * a.seconds / t))

    rows = {"numpy": []}
    for p in a.precision:
        rows[p] = []
    for r in range(a.rounds):
        rows["numpy"].append(peer_steps / wall(peer(peer_steps), env1))
        for p in a.precision:
            rows[p].append(our_steps / wall(ours(our_steps, p), env1))
        print(f"round {r + 1}/{a.rounds}: " + ", ".join(f"{k} {v[-1]:.0f}" for k, v in rows.items()),
              file=sys.stderr)
    pair = {}
    if not a.no_pair:
        # Both cores: two peer processes at once against one simulator with two runs.
        env2 = dict(env1, RAYON_NUM_THREADS="2")
        pair["numpy"] = []
        for p in a.precision:
            pair[p] = []
        for r in range(a.rounds):
            t0 = time.perf_counter()
            procs = [subprocess.Popen(peer(peer_steps, ["taskset", "-c", str(c)] if pin else []),
                                      stdout=subprocess.DEVNULL, env=env1) for c in (0, 1)]
            for q in procs:
                q.wait()
            pair["numpy"].append(2 * peer_steps / (time.perf_counter() - t0))
            for p in a.precision:
                pair[p].append(2 * our_steps / wall(ours(our_steps, p, runs=2, cpu=pin2), env2))

    def mean(v):
        return sum(v) / len(v)

    base = mean(rows["numpy"])
    out = {
        "n": a.n, "g": a.g, "dt": a.dt, "integrator": "euler", "rounds": a.rounds,
        "peer_steps": peer_steps, "our_steps": our_steps,
        "one_core": {k: {"steps_per_s": v, "mean": mean(v), "ratio": mean(v) / base}
                     for k, v in rows.items()},
    }
    if pair:
        b2 = mean(pair["numpy"])
        out["two_cores"] = {k: {"steps_per_s": v, "mean": mean(v), "ratio": mean(v) / b2}
                            for k, v in pair.items()}
    if a.json:
        print(json.dumps(out))
        return
    print(f"N = {a.n}, g = {a.g}, Euler dt = {a.dt}, whole process, {a.rounds} alternating rounds")
    for title, key in (("one core", "one_core"), ("two cores", "two_cores")):
        if key not in out:
            continue
        print(f"  {title}:")
        for k, v in out[key].items():
            runs = " / ".join(f"{x:,.0f}" for x in v["steps_per_s"])
            print(f"    {k:>6}: {v['mean']:8,.0f} steps/s  ({runs})  {v['ratio']:.2f}x numpy")


if __name__ == "__main__":
    main()
