//! The response bubble of the screened SCE (THEORY.md §9, checked in docs/theory.md):
//!
//! ```text
//! Π(m) = Σ_{ordered pairs a+b=m; a, b in the mode set, a, b ≠ 0} |a×b|⁴ S_a / (Γ_a + Γ_b),
//! S_a = w_a/(2Γ_a),
//! ```
//!
//! the static linear response δ⟨P_m⟩ = −Π(m) Φ_m of the linearised sheet's stress source
//! P_m = Σ_{a+b=m} |a×b|² ξ_a ξ_b to a stress Φ_m. m runs over [−2N, 2N]², stored on a
//! (4N+1)² grid as `pi[(2N+mx)(4N+1) + 2N+my]` ([`index`]).
//!
//! Three routes: [`pair_sum_direct`], every ordered pair (the O(M²) oracle, any Γ);
//! [`PairSum`], the same sum over unordered pairs on 1/8 of the m plane, with a contiguous inner
//! loop; and the exponential-sum FFT route [`ExpSumFft`] of §9. The fast routes use the square's
//! symmetry group (inversion, 90° rotations, reflections), which both mode sets have and the
//! lattice iteration preserves (its start is isotropic and its operators commute with the group);
//! [`Bubble`] picks the route by N ([`Route::for_n`], the measured crossover).

mod expsum;
mod pairs;

pub use expsum::{ExpSum, ExpSumFft, DEFAULT_RTOL};
pub use pairs::PairSum;

use crate::model::Model;
use crate::modes::ModeSet;
use serde::{Deserialize, Serialize};

/// Side 4N + 1 of the m grid of half-width N.
pub fn side(n: usize) -> usize {
    4 * n + 1
}

/// Flat index of m = (mx, my), |mx|, |my| ≤ 2N, in the (4N+1)² grid.
pub fn index(n: usize, mx: i64, my: i64) -> usize {
    let h = 2 * n as i64;
    ((mx + h) * (2 * h + 1) + (my + h)) as usize
}

/// S_a = w_a/(2Γ_a) on the (2N+1)² mode grid, 0 at a = 0 and off the mode set.
pub fn structure_factor(model: &Model, gamma: &[f64]) -> Vec<f64> {
    let ms = &model.modes;
    let mut s = vec![0.0; ms.side() * ms.side()];
    for (x, y) in ms.modes() {
        let i = ms.index(x, y);
        s[i] = model.weight(x, y) / (2.0 * gamma[i]);
    }
    s
}

/// Π by every ordered pair (a, b) of nonzero modes: the oracle of the fast routes, valid for any
/// Γ (no symmetry assumed). O(M²) in the number of modes M.
pub fn pair_sum_direct(model: &Model, gamma: &[f64]) -> Vec<f64> {
    let ms = &model.modes;
    let n = ms.n;
    let modes = ms.modes();
    let s = structure_factor(model, gamma);
    let mut pi = vec![0.0; side(n) * side(n)];
    for &a in &modes {
        let (sa, ga) = (s[ms.index(a.0, a.1)], gamma[ms.index(a.0, a.1)]);
        for &b in &modes {
            let c = crate::modes::cross(a, b) as f64;
            let gb = gamma[ms.index(b.0, b.1)];
            pi[index(n, a.0 + b.0, a.1 + b.1)] += c.powi(4) * sa / (ga + gb);
        }
    }
    pi
}

/// Which route computes Π.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "lowercase")]
pub enum Route {
    /// [`PairSum`]: O(M²), exact to rounding.
    Pairs,
    /// [`ExpSumFft`]: O(Q N² log N), to a stated relative accuracy.
    Fft,
}

/// The N from which the FFT route is faster than the pair sum, measured on this project's
/// machine (docs/benchmarks.md, "Screened SCE"): both routes timed alternately in one process.
pub const CROSSOVER_N: usize = 112;

impl Route {
    /// The faster route at half-width `n` ([`CROSSOVER_N`]).
    pub fn for_n(n: usize) -> Route {
        if n >= CROSSOVER_N {
            Route::Fft
        } else {
            Route::Pairs
        }
    }
}

/// Π by one route, planned once for a mode set.
#[derive(Debug)]
pub enum Bubble {
    /// The pair sum.
    Pairs(PairSum),
    /// The exponential-sum FFT route.
    Fft(Box<ExpSumFft>),
}

impl Bubble {
    /// The route `route` for `modes`; `rtol` is the FFT route's relative accuracy (ignored by
    /// the pair sum, which is exact to rounding).
    pub fn new(modes: &ModeSet, route: Route, rtol: f64) -> Self {
        match route {
            Route::Pairs => Bubble::Pairs(PairSum::new(modes)),
            Route::Fft => Bubble::Fft(Box::new(ExpSumFft::new(modes, rtol))),
        }
    }

    /// Which route this is.
    pub fn route(&self) -> Route {
        match self {
            Bubble::Pairs(_) => Route::Pairs,
            Bubble::Fft(_) => Route::Fft,
        }
    }

    /// Write Π of `gamma` (a lattice-symmetric Γ on the mode grid) into `pi` (the m grid).
    pub fn compute(&mut self, model: &Model, gamma: &[f64], pi: &mut [f64]) {
        match self {
            Bubble::Pairs(p) => p.compute(model, gamma, pi),
            Bubble::Fft(f) => f.compute(model, gamma, pi),
        }
    }

    /// Bytes the route allocates for half-width N.
    pub fn memory_bytes(n: usize, route: Route) -> u128 {
        match route {
            Route::Pairs => 4 * 8 * ((2 * n + 1) as u128).pow(2),
            Route::Fft => expsum::memory_bytes(n),
        }
    }
}
