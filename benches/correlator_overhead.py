#!/usr/bin/env python3
"""The cost of `simulate --correlations`: the same run without and with the correlator,
alternating, whole process, pinned to one core (taskset), timed as CPU seconds (user + system
from os.wait4, so other load on the machine inflates it less than wall time would). Prints one
table; with --json one JSON document. Numbers go to docs/benchmarks.md; nothing is asserted.

Usage: python3 benches/correlator_overhead.py [--n 20 8] [--pairs 5] [--steps 40000]
       [--bin target/release/fvk-sce] [--cpu 0] [--json]
"""

import argparse
import json
import os
import shutil
import subprocess
import sys

HERE = os.path.dirname(os.path.abspath(__file__))
# exp-lm at dt·max Γ_n ≈ 0.7 (its 1 % step, docs/benchmarks.md), g = 0.1, from the SCE Gaussian.
DT = {8: 4e-5, 12: 1.5e-5, 20: 4e-6, 32: 6e-7}


def cpu_time(cmd, env):
    """User + system CPU seconds of one child process (and its threads)."""
    p = subprocess.Popen(cmd, stdout=subprocess.DEVNULL, stderr=subprocess.PIPE, env=env)
    _, status, ru = os.wait4(p.pid, 0)
    err = p.stderr.read().decode()
    p.stderr.close()
    if os.waitstatus_to_exitcode(status) != 0:
        print(f"correlator_overhead: {' '.join(cmd)} failed: {err.strip()}", file=sys.stderr)
        sys.exit(1)
    return ru.ru_utime + ru.ru_stime


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--n", type=int, nargs="+", default=[20, 8])
    ap.add_argument("--pairs", type=int, default=5)
    ap.add_argument("--steps", type=int, default=40000)
    ap.add_argument("--cpu", default="0", help="core to pin to")
    ap.add_argument("--bin", default=os.path.join(HERE, "..", "target", "release", "fvk-sce"))
    ap.add_argument("--json", action="store_true")
    a = ap.parse_args()
    if not os.path.exists(a.bin):
        print(f"correlator_overhead: no binary at {a.bin}: run `cargo build --release` first",
              file=sys.stderr)
        sys.exit(2)
    pin = ["taskset", "-c", a.cpu] if shutil.which("taskset") else []
    env = dict(os.environ, RAYON_NUM_THREADS="1")
    out = {"steps": a.steps, "pairs": a.pairs, "rows": []}
    for n in a.n:
        dt = DT.get(n, 4e-6 * (20 / n) ** 4)
        base = pin + [a.bin, "simulate", "--g", "0.1", "--n", str(n), "--dt", str(dt), "--steps",
                      str(a.steps), "--burn-in", "0", "--runs", "1", "--integrator", "exp-lm",
                      "--sce-start", "--json"]
        without, with_ = [], []
        for k in range(a.pairs):
            without.append(cpu_time(base, env))
            with_.append(cpu_time(base + ["--correlations"], env))
            print(f"N = {n}, pair {k + 1}/{a.pairs}: {without[-1]:.2f} s / {with_[-1]:.2f} s",
                  file=sys.stderr)
        m0, m1 = sum(without) / len(without), sum(with_) / len(with_)
        out["rows"].append({"n": n, "dt": dt, "without_s": without, "with_s": with_,
                            "overhead": m1 / m0 - 1})
    if a.json:
        print(json.dumps(out))
        return
    print(f"--correlations: {a.steps} steps, one run pinned to core {a.cpu}, CPU seconds, "
          f"{a.pairs} alternating pairs")
    print("| N | dt | without (s) | with (s) | overhead (means) |")
    print("|---|---|---|---|---|")
    for r in out["rows"]:
        w0 = " / ".join(f"{x:.2f}" for x in r["without_s"])
        w1 = " / ".join(f"{x:.2f}" for x in r["with_s"])
        print(f"| {r['n']} | {r['dt']:g} | {w0} | {w1} | {100 * r['overhead']:.1f} % |")


if __name__ == "__main__":
    main()
