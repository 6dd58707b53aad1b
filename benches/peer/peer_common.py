"""What the two Python peers of the Euler simulator share (numpy_euler.py, jax_euler.py): their
command line, the spectral grid of the cubic term, the cubic term itself and the S_n of the rays'
first modes. `xp` is the array module, numpy or jax.numpy: both peers run the same arithmetic, so
that timing them against each other and against the Rust simulator compares implementations, not
equations.
"""

import argparse
import sys
from types import SimpleNamespace


def parse(name, doc, extra=None):
    """The peers' common options (--n --g --dt --steps --seed --json), plus those `extra(ap)` adds;
    exits 2 with one line on a value out of range."""
    ap = argparse.ArgumentParser(description=doc.split("\n")[0])
    ap.add_argument("--n", type=int, default=20)
    ap.add_argument("--g", type=float, default=0.1)
    ap.add_argument("--dt", type=float, default=1e-6)
    ap.add_argument("--steps", type=int, default=2000)
    ap.add_argument("--seed", type=int, default=1)
    ap.add_argument("--json", action="store_true")
    if extra is not None:
        extra(ap)
    a = ap.parse_args()
    if a.n < 1 or a.steps < 1 or not a.dt > 0 or not a.g >= 0:
        print(f"{name}: --n, --steps >= 1, --dt > 0, --g >= 0", file=sys.stderr)
        sys.exit(2)
    return a


def grid(xp, n, m, g, real=float):
    """The half spectrum (rfft2 layout) of an m × m grid for the square box |n_x|, |n_y| <= N:
    axis 0 is k_x mod m, axis 1 is k_y in [0, m//2]. `indep` marks the independent modes (k_y > 0,
    or k_y = 0 and k_x > 0); the k_x < 0 half of the k_y = 0 column, rows `dst`, is the conjugate of
    rows `src`."""
    kx = xp.fft.fftfreq(m, 1.0 / m).astype(real)[:, None]
    ky = xp.arange(m // 2 + 1, dtype=real)[None, :]
    k2 = kx**2 + ky**2
    box = (xp.abs(kx) <= n) & (ky <= n) & (k2 > 0)
    src = xp.arange(1, n + 1)
    return SimpleNamespace(
        m=m,
        k2=k2,
        inv_k4=xp.where(k2 > 0, 1.0 / xp.where(k2 > 0, k2, 1.0) ** 2, 0.0).astype(real),
        dxx=-(kx**2) + 0 * ky,
        dyy=-(ky**2) + 0 * kx,
        dxy=-kx * ky,
        box=box,
        indep=box & ((ky > 0) | (kx > 0)),
        lin=(g * k2**2).astype(real),
        src=src,
        dst=(m - src) % m,
    )


def cubic_term(xp, G):
    """The cubic term N = ½[ξ, Φ] with Φ = [ξ, ξ]/|k|⁴ on the grid `G` (8 real 2-D FFTs)."""
    m = G.m
    box = G.box.astype(G.inv_k4.dtype)

    def irfft2(s):
        return xp.fft.irfft2(s, s=(m, m), norm="forward")

    def rfft2(f):
        return xp.fft.rfft2(f, norm="forward")

    def cubic(xi):
        xx, yy, xy = irfft2(G.dxx * xi), irfft2(G.dyy * xi), irfft2(G.dxy * xi)
        phi = rfft2(2.0 * (xx * yy - xy * xy)) * G.inv_k4
        pxx, pyy, pxy = irfft2(G.dxx * phi), irfft2(G.dyy * phi), irfft2(G.dxy * phi)
        return 0.5 * rfft2(xx * pyy + yy * pxx - 2.0 * xy * pxy) * box

    return cubic


def rays(s, n, m, diagonal=True):
    """S_n of the first modes of the 0° ray (and the 45° ray with `diagonal`), by label."""
    out = {f"({q},0)": float(s[q % m, 0]) for q in (1, 2, 4, 8) if q <= n}
    if diagonal:
        out.update({f"({q},{q})": float(s[q % m, q]) for q in (1, 2, 4) if q <= n})
    return out
