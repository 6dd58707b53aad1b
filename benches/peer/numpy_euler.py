#!/usr/bin/env python3
"""The numpy peer of `fvk-sce simulate --integrator euler`: a straightforward pseudo-spectral
Euler–Maruyama simulator of eq:fvk fourier dmnless, written the way a physicist would write it in
numpy (8 real 2-D FFTs of (4N+1)² per step, vectorised products, no statistics beyond Σ|ξ_n|²).

It exists to be timed against the Rust simulator (benches/peer/compare.py), not to be used: the
product is the Rust crate. It is a faithful peer: the same mode set (square box |n_x|, |n_y| ≤ N,
n ≠ 0), the same cubic term N = ½[ξ, Φ] with Φ = [ξ, ξ]/|k|⁴ on the dealiasing grid, the same
conserved noise |n|√dt (a + ib)/√2 and the same Hermitian k_y = 0 column, so its S_n agrees with
`fvk-sce simulate` within statistical errors (`--check` prints the S_n of the rays' first modes).

Usage: numpy_euler.py --n 20 --g 0.1 --dt 1e-6 --steps 2000 [--seed 1] [--json]
"""

import json
import os
import sys
import time

import numpy as np

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from peer_common import cubic_term, grid, parse, rays as ray_s  # noqa: E402


def main():
    a = parse("numpy_euler", __doc__, lambda ap: (
        ap.add_argument("--burn-in", type=int, default=None),
        ap.add_argument("--grid", type=int, default=None,
                        help="grid points per axis (default 4N+1)")))
    t0 = time.perf_counter()
    n, g, dt = a.n, a.g, a.dt
    m = a.grid or 4 * n + 1
    burn = a.burn_in if a.burn_in is not None else a.steps // 2
    rng = np.random.default_rng(a.seed)
    G = grid(np, n, m, g)
    cubic = cubic_term(np, G)
    lin, mirror_src, mirror_dst = G.lin, G.src, G.dst
    where = np.nonzero(G.indep)
    amp = np.sqrt(G.k2 * dt / 2.0)[where]

    xi = np.zeros((m, m // 2 + 1), dtype=complex)
    sums = np.zeros(xi.shape)
    t1, c1 = time.perf_counter(), time.process_time()
    for step in range(a.steps):
        xi = xi + dt * (-lin * xi - cubic(xi))
        k = amp.size
        xi[where] += (rng.standard_normal(k) + 1j * rng.standard_normal(k)) * amp
        xi[mirror_dst, 0] = np.conj(xi[mirror_src, 0])
        if not np.isfinite(xi).all():
            print(f"numpy_euler: blew up at step {step}; use a smaller --dt", file=sys.stderr)
            sys.exit(1)
        if step >= burn:
            sums += np.abs(xi) ** 2
    t2, c2 = time.perf_counter(), time.process_time()
    s = sums / (a.steps - burn)
    rays = ray_s(s, n, m)
    out = {
        "n": n,
        "grid": m,
        "steps": a.steps,
        "steps_per_s": a.steps / (t2 - t1),
        "steps_per_cpu_s": a.steps / (c2 - c1),
        "wall_s": t2 - t0,
        "numpy": np.__version__,
        "S": rays,
    }
    if a.json:
        print(json.dumps(out))
    else:
        print(f"numpy peer N = {n}, grid {m}²: {out['steps_per_s']:.0f} steps/s "
              f"({a.steps} steps, {t2 - t1:.2f} s in the loop, {out['wall_s']:.2f} s in all)")
        for k, v in rays.items():
            print(f"  S{k} = {v:.6g}")


if __name__ == "__main__":
    main()
