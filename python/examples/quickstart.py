"""fvk_sce in five steps: the (A, B) table, Γ(q), a lattice heat map and S_n from a simulation.

    pip install ./python matplotlib
    python python/examples/quickstart.py        # writes quickstart_*.png beside the cwd
"""

import numpy as np

import fvk_sce

# 1. A(g), B(g) of the two-point approximation (eq:A,B 1, eq:A,B 2); vectorised over g.
g = np.array([0.0, 0.1, 0.3, 0.5, 0.7, 0.9])
A, B = fvk_sce.ab(g)
print("     g          A          B")
for row in zip(g, A, B):
    print("{:6.2f} {:10.6f} {:10.6f}".format(*row))
print("branch ends at g =", fvk_sce.fold()["g_fold"])

# 2. The exact continuum Γ(q) (eq:cont integ equ) on a log grid, and the two-point form beside it.
q = np.geomspace(1e-4, 1.0, 200)
gamma = fvk_sce.gamma_exact(q, 0.1)
c = fvk_sce.continuum(0.1, points=200, q_min=1e-4, method="exact")
print("max relative error of eq:ODE sol at g = 0.1:", c["max_rel_err"]["two_point"])

# 3. The lattice SCE (eq:disc integ equ): Γ_n on the (2N+1)² box, gamma[N+nx, N+ny].
n = 32
gamma_n, info = fvk_sce.lattice(0.1, n)
print(f"lattice N = {n}: {info['sweeps']} sweeps, residual {info['residual']:.1e}")

# 4. A short Langevin run (releases the GIL; Ctrl-C raises KeyboardInterrupt).
r = fvk_sce.simulate(0.1, 8, 1e-4, 20_000, runs=4, progress=False)
ray = r["angles"][0]  # the 0-degree ray: |n|, S, S_err, S_sce
print("S_n on the 0-degree ray:", np.round(ray["S"], 4))

# 5. Figures (matplotlib is needed by this example only).
try:
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
except ImportError:
    print("matplotlib not installed: skipping the figures")
else:
    fig, ax = plt.subplots(1, 3, figsize=(13, 4))
    ax[0].loglog(q, gamma, label="exact")
    ax[0].loglog(c["q"], c["two_point"], "--", label="two-point (eq:ODE sol)")
    ax[0].set(xlabel="q", ylabel="Γ(q)", title="continuum, g = 0.1")
    ax[0].legend()
    im = ax[1].imshow(np.log10(np.where(gamma_n > 0, gamma_n, np.nan)).T, origin="lower",
                      extent=[-n - 0.5, n + 0.5, -n - 0.5, n + 0.5])
    fig.colorbar(im, ax=ax[1], label="log10 Γ_n")
    ax[1].set(xlabel="n_x", ylabel="n_y", title=f"lattice SCE, N = {n}")
    for a in r["angles"]:
        ax[2].errorbar(a["n"], a["S"], yerr=a["S_err"], fmt="o", ms=3, label=f"{a['degrees']:g}°")
    ax[2].plot(ray["n"], ray["S_sce"], "k-", label="SCE |n|²/(2Γ_n)")
    ax[2].set(xscale="log", yscale="log", xlabel="|n|", ylabel="S_n", title="simulation")
    ax[2].legend(fontsize=7)
    fig.tight_layout()
    fig.savefig("quickstart.png", dpi=100)
    print("wrote quickstart.png")
