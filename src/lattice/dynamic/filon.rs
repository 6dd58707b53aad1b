//! Fourier integrals of functions sampled on a nonuniform grid: the function is interpolated by a
//! local polynomial of degree [`DEG`] (through the [`DEG`] + 1 nodes around each segment) and the
//! integral of that polynomial against e^{iκx} is taken exactly (Filon's idea), so the rule is as
//! accurate at κh ≫ 1 as at κ = 0. The weights are a matrix W[κ][node] built once per grid.

use rustfft::num_complex::Complex;

type C = Complex<f64>;

/// Degree of the interpolating polynomial. Quintic: on the dynamic closure's grids the transform
/// error falls like p^-5.5 with p points per decade (measured: 20 points per decade give 5e-6 on
/// exponentials, cubic pieces 7e-5).
pub const DEG: usize = 5;

/// Below this |κh| the moments come from their power series; above, from the upward recurrence,
/// whose error grows like p!/(κh)^p (≤ 5⁻¹·5! /2.5⁵ ≈ 1.2 at the switch).
const SERIES_BELOW: f64 = 2.5;

/// μ_p = ∫_0^h (u/h)^p e^{iκu} du for p = 0..=DEG.
pub fn moments(kappa: f64, h: f64) -> [C; DEG + 1] {
    let z = kappa * h;
    let nu = if z.abs() < SERIES_BELOW {
        series(z)
    } else {
        recurrence(z)
    };
    nu.map(|v| v * h)
}

/// ν_p = ∫_0^1 v^p e^{izv} dv = Σ_q (iz)^q / (q! (p + q + 1)).
fn series(z: f64) -> [C; DEG + 1] {
    let mut nu = [C::new(0.0, 0.0); DEG + 1];
    for (p, m) in nu.iter_mut().enumerate() {
        let mut term = C::new(1.0, 0.0);
        for q in 0..60 {
            let add = term / (p + q + 1) as f64;
            *m += add;
            if add.norm() < 1e-18 * m.norm() {
                break;
            }
            term *= C::new(0.0, z) / (q + 1) as f64;
        }
    }
    nu
}

/// ν_0 = (e^{iz} − 1)/(iz), ν_p = (e^{iz} − p ν_{p−1})/(iz).
fn recurrence(z: f64) -> [C; DEG + 1] {
    let mut nu = [C::new(0.0, 0.0); DEG + 1];
    let e = C::new(z.cos(), z.sin());
    let iz = C::new(0.0, z);
    nu[0] = (e - 1.0) / iz;
    for p in 1..=DEG {
        nu[p] = (e - nu[p - 1] * p as f64) / iz;
    }
    nu
}

/// Coefficients c[l][p] of the Lagrange basis polynomials through `nodes` (in units where the
/// segment is [0, 1]): L_l(v) = Σ_p c[l][p] v^p.
fn lagrange(nodes: &[f64; DEG + 1]) -> [[f64; DEG + 1]; DEG + 1] {
    let mut c = [[0.0; DEG + 1]; DEG + 1];
    for l in 0..=DEG {
        let mut poly = [0.0; DEG + 1];
        poly[0] = 1.0;
        let mut deg = 0;
        let mut denom = 1.0;
        for m in 0..=DEG {
            if m == l {
                continue;
            }
            // poly *= (v − v_m)
            deg += 1;
            for p in (0..=deg).rev() {
                let lower = if p > 0 { poly[p - 1] } else { 0.0 };
                poly[p] = lower - nodes[m] * poly[p];
            }
            denom *= nodes[l] - nodes[m];
        }
        for p in 0..=DEG {
            c[l][p] = poly[p] / denom;
        }
    }
    c
}

/// W[i][j] (row-major, `kappa.len()` × `x.len()`) such that Σ_j W[i][j] f(x_j) = ∫_{x_0}^{x_K}
/// P(x) e^{iκ_i x} dx, P the piecewise interpolant. Needs at least DEG + 1 nodes.
pub fn matrix(x: &[f64], kappa: &[f64]) -> Vec<C> {
    let k = x.len();
    assert!(k > DEG, "a Filon grid needs at least {} nodes", DEG + 1);
    let mut w = vec![C::new(0.0, 0.0); kappa.len() * k];
    for j in 0..k - 1 {
        let s = j.saturating_sub(DEG.div_ceil(2) - 1).min(k - DEG - 1);
        let h = x[j + 1] - x[j];
        let mut nodes = [0.0; DEG + 1];
        for (l, v) in nodes.iter_mut().enumerate() {
            *v = (x[s + l] - x[j]) / h;
        }
        let c = lagrange(&nodes);
        for (i, &kap) in kappa.iter().enumerate() {
            let mu = moments(kap, h);
            let ph = C::new((kap * x[j]).cos(), (kap * x[j]).sin());
            let row = &mut w[i * k..(i + 1) * k];
            for l in 0..=DEG {
                let mut acc = C::new(0.0, 0.0);
                for p in 0..=DEG {
                    acc += mu[p] * c[l][p];
                }
                row[s + l] += acc * ph;
            }
        }
    }
    w
}

/// The sine integral Si(x) = ∫_0^x sin(u)/u du, to ~1e-15 (series below 2, the continued
/// fraction of E₁(ix) above: Numerical Recipes' `cisi`).
pub fn si(x: f64) -> f64 {
    let ax = x.abs();
    let v = if ax < 2.0 {
        // Σ (−1)^k x^{2k+1} / ((2k+1)(2k+1)!)
        let mut term = ax;
        let mut sum = 0.0;
        for k in 0..40usize {
            let add = term / (2 * k + 1) as f64;
            sum += add;
            if add.abs() <= 1e-17 * sum.abs() {
                break;
            }
            term *= -ax * ax / ((2 * k + 2) as f64 * (2 * k + 3) as f64);
        }
        sum
    } else {
        // Lentz on E₁(ix) = e^{−ix} · 1/(1 + ix − 1/(3 + ix − 4/(5 + ix − …))).
        let tiny = 1e-300;
        let mut b = C::new(1.0, ax);
        let mut c = C::new(1.0 / tiny, 0.0);
        let mut d = C::new(1.0, 0.0) / b;
        let mut h = d;
        for i in 1..200 {
            let a = -((i * i) as f64);
            b += 2.0;
            d = C::new(1.0, 0.0) / (d * a + b);
            c = b + C::new(a, 0.0) / c;
            let del = c * d;
            h *= del;
            if (del - 1.0).norm() < 1e-16 {
                break;
            }
        }
        let e1 = C::new(ax.cos(), -ax.sin()) * h;
        // Si(x) = π/2 + Im E₁(ix)... with E₁(ix) = −Ci(x) + i(Si(x) − π/2).
        std::f64::consts::FRAC_PI_2 + e1.im
    };
    if x < 0.0 {
        -v
    } else {
        v
    }
}

/// ∫_{ω_K}^∞ cos(ωt)/ω² dω · ω_K², the weight that extends a cosine integral past its last node
/// ω_K with the tail F(ω) ≈ F(ω_K)(ω_K/ω)² (every transformed function here decays like 1/ω²).
pub fn tail_weight(omega_k: f64, t: f64) -> f64 {
    let x = omega_k * t;
    omega_k * omega_k * ((x.cos()) / omega_k - t * (std::f64::consts::FRAC_PI_2 - si(x)))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn sine_integral_matches_its_series_and_limits() {
        // Si(1) = 0.946083070367183..., Si(5) = 1.549931244944674..., Si(∞) = π/2
        assert!((si(1.0) - 0.946_083_070_367_183).abs() < 1e-14);
        assert!((si(5.0) - 1.549_931_244_944_674).abs() < 1e-13);
        assert!((si(2.0) - 1.605_412_976_802_695).abs() < 1e-13);
        assert!((si(1e6) - std::f64::consts::FRAC_PI_2).abs() < 2e-6);
        assert!((si(-3.0) + si(3.0)).abs() < 1e-16);
    }

    #[test]
    fn series_and_recurrence_agree_around_the_switch() {
        for z in [
            0.8 * SERIES_BELOW,
            SERIES_BELOW,
            1.5 * SERIES_BELOW,
            -SERIES_BELOW,
        ] {
            let (a, b) = (series(z), recurrence(z));
            for p in 0..=DEG {
                assert!(
                    (a[p] - b[p]).norm() < 1e-13,
                    "z {z} p {p}: {} vs {}",
                    a[p],
                    b[p]
                );
            }
        }
    }

    #[test]
    fn filon_weights_integrate_exponentials() {
        // ∫_0^X e^{−t} e^{iωt} dt = (1 − e^{(iω−1)X})/(1 − iω)
        let x: Vec<f64> = (0..200).map(|i| 0.05 * i as f64).collect();
        let kap = [0.0, 0.3, 3.0, 30.0, 300.0];
        let w = matrix(&x, &kap);
        for (i, &k) in kap.iter().enumerate() {
            let z = C::new(-1.0, k);
            let exact = ((z * x[x.len() - 1]).exp() - 1.0) / z;
            let got: C = (0..x.len())
                .map(|j| w[i * x.len() + j] * (-x[j]).exp())
                .sum();
            assert!(
                (got - exact).norm() < 1e-9 * exact.norm(),
                "κ {k}: {got} vs {exact}"
            );
        }
    }
}
