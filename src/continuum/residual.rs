//! The residual of the continuum integral equation `eq:cont integ equ` by quadrature, with Λ = 1
//! (use x = q/Λ for other cut-offs):
//!
//! ```text
//! R(q) = Γ(q) − g q⁴ − (3π/8) ( ∫₀^q k⁷/Γ(k) dk + q⁴ ∫_q^1 k³/Γ(k) dk ).
//! ```
//!
//! A candidate Γ is given as u(k) = Γ(k)/k⁴, so the integrands are k³/u(k) and 1/(k u(k)), both
//! integrable at 0 (u grows like √(ln 1/k)). Gauss–Legendre on geometrically graded panels
//! toward k = 0 and uniform ones elsewhere.

/// 20-point Gauss–Legendre nodes on [−1, 1] (positive half) and weights.
const GL_X: [f64; 10] = [
    0.076_526_521_133_497_33,
    0.227_785_851_141_645_1,
    0.373_706_088_715_419_55,
    0.510_867_001_950_827_1,
    0.636_053_680_726_515,
    0.746_331_906_460_150_8,
    0.839_116_971_822_218_8,
    0.912_234_428_251_326,
    0.963_971_927_277_913_8,
    0.993_128_599_185_094_9,
];
const GL_W: [f64; 10] = [
    0.152_753_387_130_725_85,
    0.149_172_986_472_603_75,
    0.142_096_109_318_382_05,
    0.131_688_638_449_176_63,
    0.118_194_531_961_518_42,
    0.101_930_119_817_240_44,
    0.083_276_741_576_704_75,
    0.062_672_048_334_109_06,
    0.040_601_429_800_386_94,
    0.017_614_007_139_152_118,
];

fn gauss(f: &impl Fn(f64) -> f64, a: f64, b: f64) -> f64 {
    let (m, h) = (0.5 * (a + b), 0.5 * (b - a));
    let s: f64 = GL_X
        .iter()
        .zip(GL_W)
        .map(|(&x, w)| w * (f(m - h * x) + f(m + h * x)))
        .sum();
    s * h
}

/// ∫_a^b f (0 ≤ a < b) on Gauss–Legendre panels: 32 uniform ones on [s, b] with
/// s = max(a, b/64) (s = b/64 when a = 0), then geometric ones [h/2, h] from h = s down to a,
/// at most 200 halvings (to b/64·2⁻²⁰⁰ ≈ 2.5e-62·b). When a = 0 (f must be integrable there)
/// the halvings stop once h < 1e-60, after about 194 of them for b = 1.
fn integrate(f: &impl Fn(f64) -> f64, a: f64, b: f64) -> f64 {
    if b <= a {
        return 0.0;
    }
    let mut total = 0.0;
    // Uniform panels on [split, b]; below split, geometric panels (see the doc above).
    let split = if a > 0.0 { a.max(b / 64.0) } else { b / 64.0 };
    let n = 32;
    let h = (b - split) / n as f64;
    for i in 0..n {
        total += gauss(f, split + i as f64 * h, split + (i + 1) as f64 * h);
    }
    let mut hi = split;
    for _ in 0..200 {
        let lo = (hi * 0.5).max(a);
        if hi <= lo {
            break;
        }
        total += gauss(f, lo, hi);
        hi = lo;
        // a ≥ 0, so a <= 0 means a = 0: the integral starts at the origin. Below 1e-60 the
        // integrand k³/u(k) of ∫₀^q contributes ~1e-240 relative.
        if a <= 0.0 && hi < 1e-60 {
            break;
        }
    }
    total
}

/// R(q) / Γ(q) for the candidate u(k) = Γ(k)/k⁴ at g, Λ = 1, 0 < q ≤ 1.
pub fn relative_residual(u: &impl Fn(f64) -> f64, g: f64, q: f64) -> f64 {
    let inner = integrate(&|k: f64| k * k * k / u(k), 0.0, q);
    let outer = integrate(&|k: f64| 1.0 / (k * u(k)), q, 1.0);
    let q4 = q * q * q * q;
    // Γ(q) = q⁴u(q); divide the equation by q⁴: u(q) − g − (3π/8)(q⁻⁴∫₀^q + ∫_q^1).
    let rhs = g + 0.375 * std::f64::consts::PI * (inner / q4 + outer);
    (u(q) - rhs) / u(q)
}
