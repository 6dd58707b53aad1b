//! xoshiro256++ (Blackman & Vigna) with its jump, and ziggurat normals (Marsaglia & Tsang 2000,
//! 256 layers as in rand_distr): small enough to own, so the generator's whole state is four u64
//! that a checkpoint stores exactly, and the normals need nothing else (no spare value).
//!
//! The ziggurat draws one u64 per normal in 98.5 % of the calls (8 bits pick the layer, 52 give
//! the abscissa), against Box–Muller's two uniforms, a logarithm, a square root and a sine and
//! cosine per pair; at N = 20 the noise of a step is 1,680 normals. The tables are built once
//! with `libm`, whose exp and ln are the same on every platform, so a seed gives the same stream
//! everywhere.

use serde::{Deserialize, Serialize};
use std::sync::OnceLock;

/// The generator state.
#[derive(Debug, Clone, PartialEq, Eq, Serialize, Deserialize)]
pub struct Rng {
    s: [u64; 4],
}

/// The start of the normal's tail, r, and the area v of each of the 256 layers (the base layer
/// includes the tail beyond r) for the unnormalised density e^{−x²/2}: Marsaglia & Tsang's
/// constants for 256 layers.
const ZIG_R: f64 = 3.654_152_885_361_009;
const ZIG_V: f64 = 0.004_928_673_233_99;

/// The layers' right edges x_i (x_0 = v/f(r) is the base layer's pseudo-width, x_1 = r, x_256 =
/// 0) and f(x_i) = e^{−x_i²/2}.
struct Ziggurat {
    x: [f64; 257],
    f: [f64; 257],
}

fn ziggurat() -> &'static Ziggurat {
    static Z: OnceLock<Ziggurat> = OnceLock::new();
    Z.get_or_init(|| {
        let pdf = |x: f64| libm::exp(-0.5 * x * x);
        let mut x = [0.0; 257];
        x[0] = ZIG_V / pdf(ZIG_R);
        x[1] = ZIG_R;
        // Each layer [x_{i+1}, x_i] × [f(x_i), f(x_{i+1})] has area v: x_i (f(x_{i+1}) − f(x_i)) = v.
        for i in 1..256 {
            let y = ZIG_V / x[i] + pdf(x[i]);
            x[i + 1] = if y < 1.0 {
                libm::sqrt(-2.0 * libm::log(y))
            } else {
                0.0
            };
        }
        x[256] = 0.0;
        let mut f = [0.0; 257];
        for (fi, xi) in f.iter_mut().zip(&x) {
            *fi = pdf(*xi);
        }
        Ziggurat { x, f }
    })
}

fn splitmix(x: &mut u64) -> u64 {
    *x = x.wrapping_add(0x9e37_79b9_7f4a_7c15);
    let mut z = *x;
    z = (z ^ (z >> 30)).wrapping_mul(0xbf58_476d_1ce4_e5b9);
    z = (z ^ (z >> 27)).wrapping_mul(0x94d0_49bb_1331_11eb);
    z ^ (z >> 31)
}

impl Rng {
    /// Seeded by splitmix64 of `seed`, as the authors recommend.
    pub fn new(seed: u64) -> Self {
        let mut x = seed;
        Rng {
            s: [
                splitmix(&mut x),
                splitmix(&mut x),
                splitmix(&mut x),
                splitmix(&mut x),
            ],
        }
    }

    /// The stream for run `k` of a seed: the seed's generator jumped k times (2¹²⁸ steps each),
    /// so runs never overlap and do not depend on how they are spread over threads. The k jumps
    /// are taken as one, by the jump polynomial's k-th power ([`Rng::jump_by`]), so any k costs
    /// the same few microseconds.
    pub fn stream(seed: u64, k: usize) -> Self {
        let mut r = Rng::new(seed);
        r.jump_by(k as u64);
        r
    }

    /// `k` jumps at once: the state is advanced by the polynomial x^(k·2¹²⁸) mod P(x), P the
    /// characteristic polynomial of xoshiro256's linear engine, computed as J(x)ᵏ mod P by
    /// squaring (J the jump polynomial of [`Rng::jump`]). The same state as `k` calls of
    /// [`Rng::jump`], bit for bit (the polynomials agree mod P, and P(T) = 0 for the engine's
    /// matrix T).
    pub fn jump_by(&mut self, k: u64) {
        if k <= 4 {
            for _ in 0..k {
                self.jump();
            }
            return;
        }
        let p = gf2::char_poly();
        let q = gf2::pow_mod(&JUMP, k, p);
        self.apply(&q);
    }

    /// The state advanced by the polynomial `q` in the engine: Σ qᵢ Tⁱ s.
    fn apply(&mut self, q: &[u64; 4]) {
        let mut t = [0u64; 4];
        for j in q {
            for b in 0..64 {
                if j & (1u64 << b) != 0 {
                    for (ti, si) in t.iter_mut().zip(self.s) {
                        *ti ^= si;
                    }
                }
                self.next_u64();
            }
        }
        self.s = t;
    }

    /// The four words of the state.
    pub fn state(&self) -> [u64; 4] {
        self.s
    }

    /// Next 64 random bits.
    pub fn next_u64(&mut self) -> u64 {
        let s = &mut self.s;
        let result = (s[0].wrapping_add(s[3])).rotate_left(23).wrapping_add(s[0]);
        let t = s[1] << 17;
        s[2] ^= s[0];
        s[3] ^= s[1];
        s[1] ^= s[2];
        s[0] ^= s[3];
        s[2] ^= t;
        s[3] = s[3].rotate_left(45);
        result
    }

    /// Uniform in (0, 1].
    pub fn uniform(&mut self) -> f64 {
        ((self.next_u64() >> 11) as f64 + 1.0) * (1.0 / (1u64 << 53) as f64)
    }

    /// Standard normal (ziggurat).
    #[inline]
    pub fn normal(&mut self) -> f64 {
        self.normal_in(ziggurat())
    }

    /// `f(j, a, b)` for j = 0, 1, …, n − 1 with a, b the values of successive calls of
    /// [`Self::normal`] (a first): for a loop that uses its normals as they are drawn, so that
    /// the generator's chain of dependent integer operations overlaps the loop's floating-point
    /// work instead of running alone before it.
    #[inline(always)]
    pub fn normal_pairs(&mut self, n: usize, mut f: impl FnMut(usize, f64, f64)) {
        let z = ziggurat();
        for j in 0..n {
            let a = self.normal_in(z);
            let b = self.normal_in(z);
            f(j, a, b);
        }
    }

    /// The rectangle test inline (98.5 % of the calls end there); the rest out of line.
    #[inline(always)]
    fn normal_in(&mut self, z: &Ziggurat) -> f64 {
        let bits = self.next_u64();
        let i = (bits & 0xff) as usize;
        // The 52 high bits, independent of the layer's 8 low ones: u uniform in [−1, 1).
        let u = (bits >> 12) as f64 * (2.0 / (1u64 << 52) as f64) - 1.0;
        let x = u * z.x[i];
        if x.abs() < z.x[i + 1] {
            return x;
        }
        self.normal_rest(z, i, u, x)
    }

    /// The draw that missed the rectangle: the base layer's tail or the wedge test, then
    /// new draws as in [`Self::normal_in`] until one is accepted.
    #[cold]
    #[inline(never)]
    fn normal_rest(&mut self, z: &Ziggurat, mut i: usize, mut u: f64, mut x: f64) -> f64 {
        loop {
            if i == 0 {
                return self.tail(u < 0.0);
            }
            // The wedge between the rectangle and the curve.
            if z.f[i + 1] + (z.f[i] - z.f[i + 1]) * self.uniform() < libm::exp(-0.5 * x * x) {
                return x;
            }
            let bits = self.next_u64();
            i = (bits & 0xff) as usize;
            u = (bits >> 12) as f64 * (2.0 / (1u64 << 52) as f64) - 1.0;
            x = u * z.x[i];
            if x.abs() < z.x[i + 1] {
                return x;
            }
        }
    }

    /// A normal beyond ±r (Marsaglia 1964): r + e with e exponential of rate r, accepted with
    /// probability e^{−e²/2}.
    #[cold]
    fn tail(&mut self, negative: bool) -> f64 {
        loop {
            let e = -libm::log(self.uniform()) / ZIG_R;
            let y = -libm::log(self.uniform());
            if 2.0 * y >= e * e {
                return if negative { -ZIG_R - e } else { ZIG_R + e };
            }
        }
    }

    /// The xoshiro256 jump: equivalent to 2¹²⁸ calls of `next_u64`.
    pub fn jump(&mut self) {
        self.apply(&JUMP);
    }
}

/// The authors' jump polynomial x^(2¹²⁸) mod P(x), coefficient i in bit i % 64 of word i / 64.
const JUMP: [u64; 4] = [
    0x180e_c6d3_3cfd_0aba,
    0xd5a6_1266_f0c9_392c,
    0xa958_2618_e03f_c9aa,
    0x39ab_dc45_29b1_661c,
];

/// Polynomials over GF(2) for the jump: degree < 256 in four words, P of degree 256 in five.
mod gf2 {
    use std::sync::OnceLock;

    /// The characteristic polynomial P of xoshiro256's linear engine (degree 256, monic): the
    /// minimal polynomial, by Berlekamp–Massey, of one state bit's sequence, which is P itself
    /// since P is primitive (the period is 2²⁵⁶ − 1); the tests check x^(2¹²⁸) mod P against the
    /// authors' jump constants.
    pub fn char_poly() -> &'static [u64; 5] {
        static P: OnceLock<[u64; 5]> = OnceLock::new();
        P.get_or_init(|| {
            let mut r = super::Rng::new(1);
            let bits: Vec<bool> = (0..512)
                .map(|_| {
                    let b = r.s[0] & 1 == 1;
                    r.next_u64();
                    b
                })
                .collect();
            berlekamp_massey(&bits)
        })
    }

    /// The connection polynomial of `s` reversed into the characteristic one: with
    /// C(x) = 1 + c₁x + … + c_L x^L the shortest recurrence, P(x) = x^L C(1/x).
    fn berlekamp_massey(s: &[bool]) -> [u64; 5] {
        let n = s.len();
        let (mut c, mut b) = (vec![false; n + 1], vec![false; n + 1]);
        c[0] = true;
        b[0] = true;
        let (mut l, mut m) = (0usize, 1usize);
        for i in 0..n {
            let mut d = s[i];
            for j in 1..=l {
                d ^= c[j] && s[i - j];
            }
            if !d {
                m += 1;
                continue;
            }
            let t = c.clone();
            for j in 0..=n - m {
                c[j + m] ^= b[j];
            }
            if 2 * l <= i {
                l = i + 1 - l;
                b = t;
                m = 1;
            } else {
                m += 1;
            }
        }
        assert_eq!(l, 256, "xoshiro256's engine has degree 256");
        let mut p = [0u64; 5];
        for i in 0..=l {
            if c[l - i] {
                p[i / 64] |= 1 << (i % 64);
            }
        }
        p
    }

    /// a·b mod p (a, b of degree < 256).
    fn mul_mod(a: &[u64; 4], b: &[u64; 4], p: &[u64; 5]) -> [u64; 4] {
        let mut prod = [0u64; 8];
        for i in 0..256 {
            if a[i / 64] >> (i % 64) & 1 == 1 {
                xor_shifted(&mut prod, b, i);
            }
        }
        for i in (256..512).rev() {
            if prod[i / 64] >> (i % 64) & 1 == 1 {
                xor_shifted(&mut prod, p, i - 256);
            }
        }
        [prod[0], prod[1], prod[2], prod[3]]
    }

    /// acc ^= v·x^shift.
    fn xor_shifted(acc: &mut [u64; 8], v: &[u64], shift: usize) {
        let (w, b) = (shift / 64, shift % 64);
        for (k, &x) in v.iter().enumerate() {
            acc[k + w] ^= x << b;
            if b > 0 && k + w + 1 < acc.len() {
                acc[k + w + 1] ^= x >> (64 - b);
            }
        }
    }

    /// jᵏ mod p by squaring.
    pub fn pow_mod(j: &[u64; 4], mut k: u64, p: &[u64; 5]) -> [u64; 4] {
        let (mut out, mut base) = ([1u64, 0, 0, 0], *j);
        while k > 0 {
            if k & 1 == 1 {
                out = mul_mod(&out, &base, p);
            }
            base = mul_mod(&base, &base, p);
            k >>= 1;
        }
        out
    }

    /// x^(2^e) mod p: x squared e times.
    #[cfg(test)]
    pub fn x_pow_two_pow(e: u32, p: &[u64; 5]) -> [u64; 4] {
        let mut v = [2u64, 0, 0, 0];
        for _ in 0..e {
            v = mul_mod(&v, &v, p);
        }
        v
    }
}

#[cfg(test)]
mod tests {
    use super::Rng;

    /// P(X > x) for a standard normal, from libm's erfc (an independent route to the CDF).
    fn upper(x: f64) -> f64 {
        0.5 * libm::erfc(x / std::f64::consts::SQRT_2)
    }

    #[test]
    fn the_characteristic_polynomial_reproduces_the_authors_jump() {
        // An independent route to x^(2¹²⁸) mod P: 128 squarings of x, against the published
        // constants.
        let p = super::gf2::char_poly();
        assert_eq!(p[4], 1, "monic of degree 256");
        assert_eq!(super::gf2::x_pow_two_pow(128, p), super::JUMP);
    }

    #[test]
    fn k_jumps_at_once_are_k_jumps_one_by_one() {
        for seed in [1u64, 7, 0xdead_beef] {
            let mut one_by_one = Rng::new(seed);
            for k in 0..40u64 {
                assert_eq!(
                    Rng::stream(seed, k as usize),
                    one_by_one,
                    "seed {seed}, k {k}"
                );
                one_by_one.jump();
            }
        }
        // Powers compose: jumping 2³² + 3 times is jumping 2³² and then 3 times.
        let mut a = Rng::stream(5, (1usize << 32) + 3);
        let mut b = Rng::stream(5, 1usize << 32);
        b.jump_by(3);
        assert_eq!(a, b);
        assert_ne!(a.next_u64(), Rng::stream(5, 1usize << 32).next_u64());
    }

    #[test]
    fn normal_pairs_gives_the_calls_values_in_order() {
        let (mut a, mut b) = (Rng::new(7), Rng::new(7));
        let mut seen = Vec::new();
        a.normal_pairs(50_000, |j, x, y| seen.push((j, x, y)));
        for (k, &(j, x, y)) in seen.iter().enumerate() {
            assert_eq!(j, k);
            assert_eq!(x.to_bits(), b.normal().to_bits(), "pair {k}, first");
            assert_eq!(y.to_bits(), b.normal().to_bits(), "pair {k}, second");
        }
        assert_eq!(a.state(), b.state());
    }

    #[test]
    fn ziggurat_moments_are_the_normal_ones() {
        let mut r = Rng::new(11);
        let n = 2_000_000usize;
        let (mut m1, mut m2, mut m4) = (0.0, 0.0, 0.0);
        for _ in 0..n {
            let x = r.normal();
            m1 += x;
            m2 += x * x;
            m4 += x.powi(4);
        }
        let nf = n as f64;
        let (m1, m2, m4) = (m1 / nf, m2 / nf, m4 / nf);
        // Standard errors: 1/√n, √(2/n), √(96/n).
        assert!(m1.abs() < 5.0 / nf.sqrt(), "mean {m1}");
        assert!((m2 - 1.0).abs() < 5.0 * (2.0 / nf).sqrt(), "variance {m2}");
        assert!(
            (m4 - 3.0).abs() < 5.0 * (96.0 / nf).sqrt(),
            "fourth moment {m4}"
        );
    }

    #[test]
    fn ziggurat_histogram_and_tails_match_the_cdf() {
        let mut r = Rng::new(5);
        let n = 4_000_000usize;
        // Bins of width 0.25 on [−4.5, 4.5] and the two tails beyond.
        let edges: Vec<f64> = (0..=36).map(|k| -4.5 + 0.25 * k as f64).collect();
        let mut counts = vec![0u64; edges.len() + 1];
        let (mut beyond_r, mut beyond_45) = (0u64, 0u64);
        for _ in 0..n {
            let x = r.normal();
            let k = edges.partition_point(|&e| e <= x);
            counts[k] += 1;
            beyond_r += u64::from(x.abs() > super::ZIG_R);
            beyond_45 += u64::from(x.abs() > 4.5);
        }
        let nf = n as f64;
        let mut chi2 = 0.0;
        for (k, &c) in counts.iter().enumerate() {
            let lo = if k == 0 {
                f64::NEG_INFINITY
            } else {
                edges[k - 1]
            };
            let hi = if k == edges.len() {
                f64::INFINITY
            } else {
                edges[k]
            };
            let p = upper(lo) - upper(hi);
            let e = nf * p;
            chi2 += (c as f64 - e).powi(2) / e;
        }
        let dof = (counts.len() - 1) as f64;
        assert!(
            chi2 < dof + 5.0 * (2.0 * dof).sqrt(),
            "chi2 {chi2} on {dof} dof"
        );
        // The tail beyond r comes from the separate sampler: its mass must be 2 P(X > r).
        let e = nf * 2.0 * upper(super::ZIG_R);
        assert!(
            (beyond_r as f64 - e).abs() < 5.0 * e.sqrt(),
            "{beyond_r} beyond r, expected {e}"
        );
        let e = nf * 2.0 * upper(4.5);
        assert!(
            (beyond_45 as f64 - e).abs() < 5.0 * e.sqrt() + 1.0,
            "{beyond_45} beyond 4.5"
        );
    }

    #[test]
    fn layers_have_equal_area() {
        let z = super::ziggurat();
        for i in 1..256 {
            let area = z.x[i] * (z.f[i + 1] - z.f[i]);
            assert!(
                (area / super::ZIG_V - 1.0).abs() < 1e-6,
                "layer {i}: {area}"
            );
        }
        // The base layer: rectangle to r plus the tail, ∫_r^∞ e^{−x²/2} = √(2π) P(X > r).
        let base =
            super::ZIG_R * z.f[1] + (2.0 * std::f64::consts::PI).sqrt() * upper(super::ZIG_R);
        assert!((base / super::ZIG_V - 1.0).abs() < 1e-9, "base {base}");
    }
}
