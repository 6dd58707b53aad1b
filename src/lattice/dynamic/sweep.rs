//! One application of the dynamic closure's map (THEORY.md §11, docs/theory.md "The dynamic
//! closure"): from R_n(t), C_n(t) on a [`TimeGrid`] to their next iterate,
//!
//! ```text
//! Π^R, Π^C (t)  →  W^R(m,ω) = 1/(|m|⁴ + Π^R(m,ω)),  W^C = |W^R|² Π^C   →  w, W^C (t)
//!               →  σ_n, Σ^K_n (t)  →  R_n(ω) = 1/(Γ⁰_n − iω + σ_n(ω)),  C_n(ω) = |R_n|²(D_n + Σ^K_n)
//! ```
//!
//! with the instantaneous part Γ⁰_n = g|n|⁴ + Σ_m |n×m|⁴ C_{n−m}(0)/|m|⁴ (the first order's Γ
//! term, from the δ(t)/|m|⁴ of W^R). Every inverse transform is taken of a rest whose leading
//! behaviour is subtracted exactly: e^{−Γ⁰t} for R, (D/2Γ⁰)e^{−Γ⁰t} for C, and −Π^R/|m|⁸,
//! Π^C/|m|⁸ (the first term of W^R − 1/|m|⁴ and of W^C in powers of Π) for the stress, so the
//! transforms only carry what decays fast in ω.

use super::grid::TimeGrid;
use super::sums::{Geometry, MomentumSums};
use super::Approximation;

/// What a sweep needs besides R and C: the model's constant parts per mode and stress momentum.
#[derive(Debug, Clone)]
pub struct Coefficients {
    /// g|n|⁴ per mode.
    pub linear: Vec<f64>,
    /// D_n (|n|² conserved, 1 white) per mode.
    pub noise: Vec<f64>,
    /// d_c, the factor of both bubbles.
    pub components: f64,
    /// Which terms the map keeps.
    pub approximation: Approximation,
}

/// Scratch of a sweep, sized once.
#[derive(Debug, Clone)]
pub struct Workspace {
    pir: Vec<f64>,
    pic: Vec<f64>,
    wre: Vec<f64>,
    wim: Vec<f64>,
    wc: Vec<f64>,
    w_t: Vec<f64>,
    wc_t: Vec<f64>,
    sig: Vec<f64>,
    sk: Vec<f64>,
    sre: Vec<f64>,
    sim: Vec<f64>,
    skw: Vec<f64>,
    rest: Vec<f64>,
    back: Vec<f64>,
    /// Γ⁰_n of the last sweep.
    pub gamma0: Vec<f64>,
}

impl Workspace {
    /// Scratch for `geo` on `grid`.
    pub fn new(geo: &Geometry, grid: &dyn TimeGrid) -> Self {
        let (nt, nw) = (grid.times().len(), grid.freqs().len());
        let (m, mm) = (geo.modes.len(), geo.stress.len());
        let z = |k: usize| vec![0.0; k];
        Workspace {
            pir: z(mm * nt),
            pic: z(mm * nt),
            wre: z(mm * nw),
            wim: z(mm * nw),
            wc: z(mm * nw),
            w_t: z(mm * nt),
            wc_t: z(mm * nt),
            sig: z(m * nt),
            sk: z(m * nt),
            sre: z(m * nw),
            sim: z(m * nw),
            skw: z(m * nw),
            rest: z(mm.max(m) * nw),
            back: z(mm.max(m) * nt),
            gamma0: z(m),
        }
    }
}

/// Bytes of a [`Workspace`] plus the iterate, for M modes, Mm stress momenta, nt and nω nodes.
pub fn workspace_bytes(m: usize, mm: usize, nt: usize, nw: usize) -> u128 {
    let (m, mm, nt, nw) = (m as u128, mm as u128, nt as u128, nw as u128);
    8 * (mm * (4 * nt + 3 * nw) + m * (2 * nt + 3 * nw) + (mm.max(m)) * (nt + nw) + 8 * m * nt)
}

/// The static sum Σ_m |n×m|⁴ S_{n−m} K(m) per mode.
fn static_sum(sums: &mut dyn MomentumSums, s: &[f64], k: &[f64], out: &mut [f64]) {
    let zeros = vec![0.0; k.len()];
    let mut sk = vec![0.0; out.len()];
    sums.self_energies(s, s, k, &zeros, 1, out, &mut sk);
}

/// R', C' = the map of (R, C), `[mode][t]`.
#[allow(clippy::too_many_arguments)]
pub fn sweep(
    geo: &Geometry,
    coef: &Coefficients,
    grid: &dyn TimeGrid,
    sums: &mut dyn MomentumSums,
    ws: &mut Workspace,
    r: &[f64],
    c: &[f64],
    r_out: &mut [f64],
    c_out: &mut [f64],
) {
    let (t, w) = (grid.times(), grid.freqs());
    let (nt, nw) = (t.len(), w.len());
    let (m, mm) = (geo.modes.len(), geo.stress.len());
    let s0: Vec<f64> = (0..m).map(|i| c[i * nt]).collect();
    let inv_m4: Vec<f64> = geo.m4.iter().map(|x| 1.0 / x).collect();
    let dynamic = coef.approximation == Approximation::Dynamic;
    match coef.approximation {
        Approximation::FirstOrder => static_sum(sums, &s0, &inv_m4, &mut ws.gamma0),
        Approximation::Adiabatic => {
            sums.bubbles(r, c, nt, &mut ws.pir, &mut ws.pic);
            // Π(m) = ∫_0^∞ Π^R(m,t) dt: the screened closure's bubble when R, C are exponentials.
            let k: Vec<f64> = (0..mm)
                .map(|i| {
                    let p = coef.components * grid.integral(&ws.pir[i * nt..(i + 1) * nt]);
                    1.0 / (geo.m4[i] + p)
                })
                .collect();
            static_sum(sums, &s0, &k, &mut ws.gamma0);
        }
        Approximation::Dynamic => {
            static_sum(sums, &s0, &inv_m4, &mut ws.gamma0);
            sums.bubbles(r, c, nt, &mut ws.pir, &mut ws.pic);
            let dc = coef.components;
            ws.pir[..mm * nt].iter_mut().for_each(|x| *x *= dc);
            ws.pic[..mm * nt].iter_mut().for_each(|x| *x *= dc);
            grid.forward(&ws.pir, mm, &mut ws.wre, &mut ws.wim);
            grid.forward_cos(&ws.pic, mm, &mut ws.wc);
            // In ω: W^R = 1/(|m|⁴ + Π^R); the rests (W^R − 1/|m|⁴ + Π^R/|m|⁸) and
            // (|W^R|²Π^C − Π^C/|m|⁸), with Π^C(ω) = 2∫ Π^C cos.
            for i in 0..mm {
                let m4 = geo.m4[i];
                let m8 = m4 * m4;
                for k in 0..nw {
                    let j = i * nw + k;
                    let (pr, pi) = (ws.wre[j], ws.wim[j]);
                    let pc = 2.0 * ws.wc[j];
                    let (dr, di) = (m4 + pr, pi);
                    let d2 = dr * dr + di * di;
                    let wr_re = dr / d2;
                    ws.rest[j] = wr_re - 1.0 / m4 + pr / m8;
                    ws.wc[j] = pc / d2 - pc / m8;
                }
            }
            grid.cosine(&ws.rest, mm, &mut ws.back);
            let two_pi = 2.0 / std::f64::consts::PI;
            for i in 0..mm {
                let m8 = geo.m4[i] * geo.m4[i];
                for j in 0..nt {
                    let q = i * nt + j;
                    ws.w_t[q] = -ws.pir[q] / m8 + two_pi * ws.back[q];
                }
            }
            grid.cosine(&ws.wc, mm, &mut ws.back);
            for i in 0..mm {
                let m8 = geo.m4[i] * geo.m4[i];
                for j in 0..nt {
                    let q = i * nt + j;
                    ws.wc_t[q] = ws.pic[q] / m8 + ws.back[q] / std::f64::consts::PI;
                }
            }
            sums.self_energies(r, c, &ws.w_t, &ws.wc_t, nt, &mut ws.sig, &mut ws.sk);
            grid.forward(&ws.sig, m, &mut ws.sre, &mut ws.sim);
            grid.forward_cos(&ws.sk, m, &mut ws.skw);
        }
    }
    for i in 0..m {
        ws.gamma0[i] += coef.linear[i];
    }
    // Dyson in ω, then back with the exponential references.
    let pi = std::f64::consts::PI;
    for i in 0..m {
        let (g0, d) = (ws.gamma0[i], coef.noise[i]);
        for (k, &wk) in w.iter().enumerate().take(nw) {
            let j = i * nw + k;
            let (sr, si, skw) = if dynamic {
                (ws.sre[j], ws.sim[j], 2.0 * ws.skw[j])
            } else {
                (0.0, 0.0, 0.0)
            };
            // R = 1/(Γ⁰ + σ − iω)
            let (a, b) = (g0 + sr, si - wk);
            let den = a * a + b * b;
            let lor = 1.0 / (g0 * g0 + wk * wk);
            ws.rest[j] = a / den - g0 * lor;
            ws.sre[j] = (d + skw) / den - d * lor;
        }
    }
    grid.cosine(&ws.rest, m, &mut ws.back);
    for i in 0..m {
        let g0 = ws.gamma0[i];
        for j in 0..nt {
            r_out[i * nt + j] = (-g0 * t[j]).exp() + 2.0 / pi * ws.back[i * nt + j];
        }
    }
    grid.cosine(&ws.sre, m, &mut ws.back);
    for i in 0..m {
        let (g0, d) = (ws.gamma0[i], coef.noise[i]);
        for j in 0..nt {
            c_out[i * nt + j] = d / (2.0 * g0) * (-g0 * t[j]).exp() + ws.back[i * nt + j] / pi;
        }
    }
}
