#!/usr/bin/env python3
"""Side-by-side speed of `fvk-sce simulate` and its peers: the numpy peer
(benches/peer/numpy_euler.py) and the JAX peer (benches/peer/jax_euler.py, f64 and f32), at the
same N, g, dt and integrator (Euler), alternating, each pinned to one core with taskset.

Two ways to run R trajectories are timed beside the single one: the JAX peer with its step
`jax.vmap`ped over R trajectories (`--runs R`, default 10: the paper's ensemble), and ours as
`simulate --runs R` runs them (rayon over runs, here on the one pinned core). Their rates are per
trajectory (R·steps over the CPU seconds), so they compare directly with the single ones.

Ours and numpy are timed as whole processes (start-up, planning and statistics included) in
CPU seconds (user + system from os.wait4), so load from other work inflates them less than wall
time would. JAX is timed in-process after a warm-up call (jit compiles on the first; the
process's CPU seconds during the timed call), which favours it. With --pair,
also both cores by wall time (two runs of the simulator against two peer processes at once):
meaningful only on a quiet machine. Prints one table and, with --json, one JSON document.
Numbers go to docs/benchmarks.md; nothing here is asserted.

Run it with a Python that has numpy and jax, e.g. the venv of docs/benchmarks.md:
  python3 -m venv target/peer-venv && target/peer-venv/bin/pip install numpy "jax[cpu]"
  target/peer-venv/bin/python benches/peer/compare.py [--n 20] [--rounds 3]
       [--precision f64 f32] [--runs 10] [--bin target/release/fvk-sce] [--no-jax] [--pair]
       [--json]
Every figure goes with the CPU it was measured on: the table's first line names it (model, and
whether it has AVX-512, which XLA uses and rustfft does not).
"""

import argparse
import json
import os
import shutil
import subprocess
import sys
import time

HERE = os.path.dirname(os.path.abspath(__file__))


def cpu(cmd, env):
    """(CPU seconds of the child, its stdout)."""
    p = subprocess.Popen(cmd, stdout=subprocess.PIPE, stderr=subprocess.PIPE, env=env)
    out = p.stdout.read()
    _, status, ru = os.wait4(p.pid, 0)
    err = p.stderr.read().decode()
    p.stdout.close()
    p.stderr.close()
    if os.waitstatus_to_exitcode(status) != 0:
        print(f"compare: {' '.join(cmd)} failed: {err.strip()}", file=sys.stderr)
        sys.exit(1)
    return ru.ru_utime + ru.ru_stime, out


def cpu_model():
    """The processor's model name (Linux), or the platform's word for it."""
    try:
        with open("/proc/cpuinfo") as f:
            for line in f:
                if line.startswith("model name"):
                    return line.split(":", 1)[1].strip()
    except OSError:
        pass
    import platform
    return platform.processor() or platform.machine()


def has_avx512():
    """Whether the processor has AVX-512 (avx512f in /proc/cpuinfo); None where unknown."""
    try:
        with open("/proc/cpuinfo") as f:
            return any(line.startswith("flags") and " avx512f" in line for line in f)
    except OSError:
        return None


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
    ap.add_argument("--seconds", type=float, default=4.0, help="rough CPU length of each timed run")
    ap.add_argument("--precision", nargs="+", default=["f64", "f32"],
                    help="precisions to time ('default': pass no --precision, for old builds)")
    ap.add_argument("--bin", default=os.path.join(HERE, "..", "..", "target", "release", "fvk-sce"))
    ap.add_argument("--runs", type=int, default=10,
                    help="trajectories of the ensemble rows (JAX vmapped, ours --runs); 1: none")
    ap.add_argument("--cpu", default="0", help="the core to pin to")
    ap.add_argument("--no-jax", action="store_true", help="skip the JAX peer")
    ap.add_argument("--pair", action="store_true", help="also both cores, by wall time")
    ap.add_argument("--json", action="store_true")
    a = ap.parse_args()
    if not os.path.exists(a.bin):
        print(f"compare: no binary at {a.bin}: run `cargo build --release` first", file=sys.stderr)
        sys.exit(2)
    has_tasks = shutil.which("taskset") is not None
    pin = ["taskset", "-c", a.cpu] if has_tasks else []
    env1 = dict(os.environ, RAYON_NUM_THREADS="1", OMP_NUM_THREADS="1", OPENBLAS_NUM_THREADS="1",
                XLA_FLAGS="--xla_cpu_multi_thread_eigen=false intra_op_parallelism_threads=1")

    def peer(steps, cpu_=pin):
        return cpu_ + [sys.executable, os.path.join(HERE, "numpy_euler.py"), "--n", str(a.n),
                       "--g", str(a.g), "--dt", str(a.dt), "--steps", str(steps)]

    def jax_peer(steps, precision, runs=1):
        return pin + [sys.executable, os.path.join(HERE, "jax_euler.py"), "--n", str(a.n),
                      "--g", str(a.g), "--dt", str(a.dt), "--steps", str(steps), "--precision",
                      "f32" if precision == "f32" else "f64", "--runs", str(runs), "--json"]

    def ours(steps, precision, runs=1, cpu_=pin):
        return cpu_ + [a.bin, "simulate", "--g", str(a.g), "--n", str(a.n), "--dt", str(a.dt),
                       "--steps", str(steps), "--runs", str(runs), "--integrator", "euler",
                       "--json"] + ([] if precision == "default" else ["--precision", precision])

    use_jax = not a.no_jax
    if use_jax:
        try:
            subprocess.run([sys.executable, "-c", "import jax"], check=True,
                           stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
        except subprocess.CalledProcessError:
            print("compare: this Python has no jax: skipping the JAX peer (--no-jax)",
                  file=sys.stderr)
            use_jax = False

    # Calibrate the step counts so that each timed run lasts about --seconds of CPU.
    t, _ = cpu(peer(200), env1)
    peer_steps = max(200, int(200 * a.seconds / t))
    t, _ = cpu(ours(2000, a.precision[0]), env1)
    our_steps = max(2000, int(2000 * a.seconds / t))
    R = a.runs
    # R runs of ours share the single run's total work: R·steps_R ≈ steps.
    our_steps_r = max(200, our_steps // R)
    jax_steps, jax_steps_r = {}, {}
    if use_jax:
        for p in a.precision:
            _, out = cpu(jax_peer(500, p), env1)
            rate = json.loads(out)["steps_per_cpu_s"]
            jax_steps[p] = max(500, int(rate * a.seconds))
            if R > 1:
                _, out = cpu(jax_peer(100, p, R), env1)
                rate = json.loads(out)["steps_per_cpu_s"]  # per trajectory
                jax_steps_r[p] = max(100, int(rate * a.seconds / R))

    rows = {"numpy": []}
    for p in a.precision:
        rows[p] = []
        if R > 1:
            rows[f"{p} x{R}"] = []
        if use_jax:
            rows[f"jax {p}"] = []
            if R > 1:
                rows[f"jax {p} x{R}"] = []
    jax_whole = {p: [] for p in jax_steps}
    for r in range(a.rounds):
        c, _ = cpu(peer(peer_steps), env1)
        rows["numpy"].append(peer_steps / c)
        for p in a.precision:
            c, _ = cpu(ours(our_steps, p), env1)
            rows[p].append(our_steps / c)
            if R > 1:
                c, _ = cpu(ours(our_steps_r, p, runs=R), env1)
                rows[f"{p} x{R}"].append(R * our_steps_r / c)
            if use_jax:
                c, out = cpu(jax_peer(jax_steps[p], p), env1)
                rows[f"jax {p}"].append(json.loads(out)["steps_per_cpu_s"])
                jax_whole[p].append(jax_steps[p] / c)
                if R > 1:
                    _, out = cpu(jax_peer(jax_steps_r[p], p, R), env1)
                    rows[f"jax {p} x{R}"].append(json.loads(out)["steps_per_cpu_s"])
        print(f"round {r + 1}/{a.rounds}: " + ", ".join(f"{k} {v[-1]:.0f}" for k, v in rows.items()),
              file=sys.stderr)
    pair = {}
    if a.pair:
        # Both cores: two peer processes at once against one simulator with two runs.
        env2 = dict(env1, RAYON_NUM_THREADS="2")
        pin2 = ["taskset", "-c", "0,1"] if has_tasks else []
        pair["numpy"] = []
        for p in a.precision:
            pair[p] = []
        for r in range(a.rounds):
            t0 = time.perf_counter()
            procs = [subprocess.Popen(peer(peer_steps, ["taskset", "-c", str(c)] if has_tasks
                                           else []), stdout=subprocess.DEVNULL, env=env1)
                     for c in (0, 1)]
            for q in procs:
                q.wait()
            pair["numpy"].append(2 * peer_steps / (time.perf_counter() - t0))
            for p in a.precision:
                pair[p].append(2 * our_steps / wall(ours(our_steps, p, runs=2, cpu_=pin2), env2))

    def mean(v):
        return sum(v) / len(v)

    base = mean(rows["numpy"])
    out = {
        "cpu": cpu_model(), "avx512": has_avx512(),
        "n": a.n, "g": a.g, "dt": a.dt, "integrator": "euler", "rounds": a.rounds, "runs": R,
        "peer_steps": peer_steps, "our_steps": our_steps, "our_steps_runs": our_steps_r,
        "jax_steps": jax_steps, "jax_steps_runs": jax_steps_r,
        "one_core_cpu": {k: {"steps_per_cpu_s": v, "mean": mean(v), "vs_numpy": mean(v) / base}
                         for k, v in rows.items()},
        "jax_whole_process": {p: mean(v) for p, v in jax_whole.items()},
    }
    if use_jax:
        out["ours_vs_jax"] = {p: mean(rows[p]) / mean(rows[f"jax {p}"]) for p in a.precision}
        if R > 1:
            out["ours_vs_jax_runs"] = {p: mean(rows[f"{p} x{R}"]) / mean(rows[f"jax {p} x{R}"])
                                       for p in a.precision}
    if pair:
        b2 = mean(pair["numpy"])
        out["two_cores_wall"] = {k: {"steps_per_s": v, "mean": mean(v), "vs_numpy": mean(v) / b2}
                                 for k, v in pair.items()}
    if a.json:
        print(json.dumps(out))
        return
    print(f"{out['cpu']}, AVX-512 {'yes' if out['avx512'] else 'no'}")
    print(f"N = {a.n}, g = {a.g}, Euler dt = {a.dt}, {a.rounds} alternating rounds, one core "
          f"(steps per CPU second; ours and numpy whole process, JAX in-process after warm-up; "
          f"x{R}: {R} trajectories, per trajectory)")
    for k, v in out["one_core_cpu"].items():
        runs = " / ".join(f"{x:,.0f}" for x in v["steps_per_cpu_s"])
        print(f"  {k:>12}: {v['mean']:8,.0f}  ({runs})  {v['vs_numpy']:.2f}x numpy")
    for p, r in out.get("ours_vs_jax", {}).items():
        print(f"  ours {p} / jax {p}: {r:.2f}x (JAX whole process: "
              f"{out['jax_whole_process'][p]:,.0f} steps per CPU second)")
    for p, r in out.get("ours_vs_jax_runs", {}).items():
        print(f"  ours {p} x{R} / jax {p} x{R} (vmap): {r:.2f}x")
    if "two_cores_wall" in out:
        print("  two cores, wall:")
        for k, v in out["two_cores_wall"].items():
            runs = " / ".join(f"{x:,.0f}" for x in v["steps_per_s"])
            print(f"    {k:>6}: {v['mean']:8,.0f} steps/s  ({runs})  {v['vs_numpy']:.2f}x numpy")


if __name__ == "__main__":
    main()
