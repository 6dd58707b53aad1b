#!/usr/bin/env python3
"""The JAX peer of `fvk-sce simulate --integrator euler`: the numpy peer's grid and update
(benches/peer/numpy_euler.py: 8 real 2-D FFTs of (4N+1)² per step, the same mode set, cubic term,
conserved noise and Hermitian k_y = 0 column), jit-compiled with many steps fused in one
`lax.fori_loop`, in f32 or f64 (`--precision`). The first call compiles; the timed call is the
second, on the same shapes, so compile time is excluded (reported separately). With `--runs R`
(R > 1) it steps R independent trajectories at once, the step `jax.vmap`ped over them (each its
own key), as a user with an ensemble would write it; rates are then per trajectory.

It exists to be timed against the Rust simulator (benches/peer/compare.py). Pin it to one core
with taskset and XLA_FLAGS="--xla_cpu_multi_thread_eigen=false intra_op_parallelism_threads=1"
(compare.py does) for a per-core figure.

Usage: jax_euler.py --n 20 --g 0.1 --dt 1e-6 --steps 2000 [--precision f32|f64] [--runs 1]
       [--seed 1] [--json]
"""

import json
import os
import sys
import time

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from peer_common import cubic_term, grid, parse, rays as ray_s  # noqa: E402


def main():
    a = parse("jax_euler", __doc__, lambda ap: (
        ap.add_argument("--precision", choices=["f32", "f64"], default="f64"),
        ap.add_argument("--runs", type=int, default=1,
                        help="trajectories stepped at once by jax.vmap (1: the plain loop)")))
    if a.runs < 1:
        print("jax_euler: --runs >= 1", file=sys.stderr)
        sys.exit(2)
    t0 = time.perf_counter()
    import jax
    # The counter-based generator XLA runs fastest on CPU; threefry, the default, costs more
    # than the cubic term's transforms here.
    jax.config.update("jax_default_prng_impl", "rbg")
    if a.precision == "f64":
        # Before jax.numpy is used: otherwise every array is f32.
        jax.config.update("jax_enable_x64", True)
    import jax.numpy as jnp
    from jax import lax

    real = jnp.float64 if a.precision == "f64" else jnp.float32
    cplx = jnp.complex128 if a.precision == "f64" else jnp.complex64
    n, g, dt = a.n, a.g, a.dt
    m = 4 * n + 1
    G = grid(jnp, n, m, g, real)
    cubic = cubic_term(jnp, G)
    lin, src, dst = G.lin, G.src, G.dst
    # Noise amplitude on the independent modes only; the k_x < 0 half of the k_y = 0 column
    # is set to the conjugate of the k_x > 0 half after every step.
    amp = jnp.where(G.indep, jnp.sqrt(G.k2 * dt / 2.0), 0.0).astype(real)

    def one(xi, sums, key, i, burn):
        """One Euler step of one trajectory, and its sums after the burn-in."""
        key, k1, k2_ = jax.random.split(key, 3)
        xi = xi + dt * (-lin * xi - cubic(xi))
        shape = xi.shape
        w = (jax.random.normal(k1, shape, real) + 1j * jax.random.normal(k2_, shape, real)) * amp
        xi = (xi + w).astype(cplx)
        xi = xi.at[dst, 0].set(jnp.conj(xi[src, 0]))
        sums = sums + jnp.where(i >= burn, jnp.abs(xi) ** 2, 0.0).astype(real)
        return xi, sums, key

    runs = a.runs
    # R trajectories: the same step mapped over a leading axis of fields, sums and keys.
    step = one if runs == 1 else jax.vmap(one, in_axes=(0, 0, 0, None, None))
    shape = (m, m // 2 + 1) if runs == 1 else (runs, m, m // 2 + 1)

    def body(i, state):
        xi, sums, key, burn = state
        xi, sums, key = step(xi, sums, key, i, burn)
        return xi, sums, key, burn

    @jax.jit
    def run(key, steps):
        # `steps` is traced: the warm-up and the timed call share one compiled loop.
        xi = jnp.zeros(shape, dtype=cplx)
        sums = jnp.zeros(shape, dtype=real)
        return lax.fori_loop(0, steps, body, (xi, sums, key, steps // 2))

    key = jax.random.PRNGKey(a.seed)
    if runs > 1:
        key = jax.random.split(key, runs)
    t1 = time.perf_counter()
    jax.block_until_ready(run(key, 20))  # compile and warm up
    t2, c2 = time.perf_counter(), time.process_time()
    xi, sums, _, _ = jax.block_until_ready(run(key, a.steps))
    t3, c3 = time.perf_counter(), time.process_time()
    burn = a.steps // 2
    if not bool(jnp.isfinite(xi).all()):
        print("jax_euler: blew up; use a smaller --dt", file=sys.stderr)
        sys.exit(1)
    s = sums / (a.steps - burn)
    if runs > 1:
        s = s.mean(axis=0)
    rays = ray_s(s, n, m, diagonal=False)
    out = {
        "n": n,
        "grid": m,
        "steps": a.steps,
        "runs": runs,
        "precision": a.precision,
        # Per trajectory: R trajectories of `steps` steps each are R·steps steps.
        "steps_per_s": runs * a.steps / (t3 - t2),
        # CPU seconds of this process (every thread) during the timed call.
        "steps_per_cpu_s": runs * a.steps / (c3 - c2),
        "compile_and_warm_up_s": t2 - t1,
        "wall_s": t3 - t0,
        "jax": jax.__version__,
        "S": rays,
    }
    if a.json:
        print(json.dumps(out))
    else:
        print(f"jax peer N = {n}, grid {m}², {a.precision}, {runs} trajectories: "
              f"{out['steps_per_s']:.0f} steps/s per trajectory, "
              f"{out['steps_per_cpu_s']:.0f} per CPU second "
              f"({a.steps} steps in {t3 - t2:.2f} s; compile + warm-up {t2 - t1:.2f} s)")
        for k, v in rays.items():
            print(f"  S{k} = {v:.6g}")


if __name__ == "__main__":
    main()
