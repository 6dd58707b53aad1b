"""Overhead of the Python layer over the Rust functions (docs/benchmarks.md, "Python bindings").

The Rust side is timed inside the extension (fvk_sce._native._bench_*), the same calls in a
Rust loop, so both sides see the same machine state. Run: python python/examples/benchmark.py
"""

import time

import numpy as np

import fvk_sce
from fvk_sce import _native


def per_call(f, reps):
    t = time.perf_counter()
    for _ in range(reps):
        f()
    return (time.perf_counter() - t) / reps


def main():
    # Scalar ab: Python call vs Branch::solve in a Rust loop.
    fvk_sce.ab(0.3)
    reps = 200_000
    py = min(per_call(lambda: fvk_sce.ab(0.3), reps) for _ in range(5))
    rs = min(_native._bench_ab(0.3, reps) for _ in range(5))
    print(f"ab scalar: python {py * 1e6:.3f} us, rust {rs * 1e6:.3f} us, "
          f"overhead {(py - rs) * 1e6:.3f} us")

    # lattice(n=64): the end-to-end difference is below the noise of this shared machine, so
    # the conversion the Python layer adds is timed by itself: inside the extension (Γ grid into
    # an ndarray, the report through pythonize) plus fvk_sce._arrays on the rays, against the
    # solve, the fastest of 9 each.
    solve, conv = [], []
    for _ in range(9):
        s, c, raw = _native._bench_lattice(0.1, 64)
        t = time.perf_counter()
        fvk_sce._arrays(raw)
        conv.append(c + time.perf_counter() - t)
        solve.append(s)
    t_py = min(per_call(lambda: fvk_sce.lattice(0.1, 64), 1) for _ in range(9))
    print(f"lattice n=64: python call {t_py * 1e3:.2f} ms, rust solve {min(solve) * 1e3:.2f} ms, "
          f"conversion {min(conv) * 1e3:.3f} ms = {100 * min(conv) / min(solve):.2f} %")

    # gamma_exact over 1e6 points: vectorised call vs a Rust loop into a Vec.
    q = np.random.default_rng(1).uniform(1e-6, 1.0, 1_000_000)
    ql = q.tolist()
    py = min(per_call(lambda: fvk_sce.gamma_exact(q, 0.3), 1) for _ in range(5))
    rs = min(_native._bench_gamma_exact(ql, 0.3, 1.0) for _ in range(5))
    print(f"gamma_exact 1e6: python {py * 1e3:.2f} ms, rust {rs * 1e3:.2f} ms, "
          f"ratio {py / rs:.3f}")


if __name__ == "__main__":
    main()
