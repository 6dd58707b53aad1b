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

import argparse
import json
import sys
import time

import numpy as np


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--n", type=int, default=20)
    ap.add_argument("--g", type=float, default=0.1)
    ap.add_argument("--dt", type=float, default=1e-6)
    ap.add_argument("--steps", type=int, default=2000)
    ap.add_argument("--burn-in", type=int, default=None)
    ap.add_argument("--seed", type=int, default=1)
    ap.add_argument("--grid", type=int, default=None, help="grid points per axis (default 4N+1)")
    ap.add_argument("--json", action="store_true")
    a = ap.parse_args()
    if a.n < 1 or a.steps < 1 or not a.dt > 0 or not a.g >= 0:
        print("numpy_euler: --n, --steps >= 1, --dt > 0, --g >= 0", file=sys.stderr)
        sys.exit(2)
    t0 = time.perf_counter()
    n, g, dt = a.n, a.g, a.dt
    m = a.grid or 4 * n + 1
    burn = a.burn_in if a.burn_in is not None else a.steps // 2
    rng = np.random.default_rng(a.seed)

    # Half spectrum (rfft2 layout): axis 0 is k_x mod m, axis 1 is k_y in [0, m//2].
    kx = np.fft.fftfreq(m, 1.0 / m)[:, None]
    ky = np.arange(m // 2 + 1, dtype=float)[None, :]
    k2 = kx**2 + ky**2
    inv_k4 = np.where(k2 > 0, 1.0 / np.where(k2 > 0, k2, 1.0) ** 2, 0.0)
    dxx, dyy, dxy = -(kx**2) + 0 * ky, -(ky**2) + 0 * kx, -kx * ky
    box = (np.abs(kx) <= n) & (ky <= n) & (k2 > 0)
    # Independent modes: k_y > 0, or k_y = 0 and k_x > 0; the k_x < 0 half of the k_y = 0
    # column is their conjugate.
    indep = box & ((ky > 0) | (kx > 0))
    mirror_src = np.arange(1, n + 1)
    mirror_dst = (m - mirror_src) % m
    lin = g * k2**2
    where = np.nonzero(indep)
    amp = np.sqrt(k2 * dt / 2.0)[where]

    def irfft2(s):
        return np.fft.irfft2(s, s=(m, m), norm="forward")

    def rfft2(f):
        return np.fft.rfft2(f, norm="forward")

    def cubic(xi):
        xx, yy, xy = irfft2(dxx * xi), irfft2(dyy * xi), irfft2(dxy * xi)
        phi = rfft2(2.0 * (xx * yy - xy * xy)) * inv_k4
        pxx, pyy, pxy = irfft2(dxx * phi), irfft2(dyy * phi), irfft2(dxy * phi)
        return 0.5 * rfft2(xx * pyy + yy * pxx - 2.0 * xy * pxy) * box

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
    rays = {f"({q},0)": s[q % m, 0] for q in (1, 2, 4, 8) if q <= n}
    rays.update({f"({q},{q})": s[q % m, q] for q in (1, 2, 4) if q <= n})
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
