//! The multiple-tau correlator of C_n(t) = Re⟨ξ_n(s + t) conj ξ_n(s)⟩ (Ramírez, Sukumaran,
//! Vorselaars, Likhtman, J. Chem. Phys. 133, 154103 (2010); THEORY.md §7), and its naive
//! all-pairs oracle.
//!
//! Level 0 keeps the last p samples and correlates each new sample with them: lags 0 … p − 1
//! steps. Level l ≥ 1 is fed the mean of each two consecutive values of level l − 1 (so its
//! values are means over 2^l steps) and correlates lags p/2 … p − 1 in its units of 2^l steps.
//! The lag grid therefore runs from one step to the run length with p/2 points per octave, for
//! ≈ 1.5 p multiply-adds per mode and step, and O(p · log₂(steps) · modes) memory. Block means
//! smooth C at lag t over a window of 2^l ≤ 2t/p steps: a relative bias of order (2/p)² C''/C
//! times t², negligible against the statistics for p ≥ 16.
//!
//! Every accumulator is stored as f64 bit patterns so a checkpoint resumes bit for bit; the
//! counts are the same for every mode and stored once per level.

use rustfft::num_complex::Complex;
use serde::{Deserialize, Serialize};

type C = Complex<f64>;

/// The deepest level: 2^60 steps is beyond any run.
const MAX_LEVELS: usize = 60;

/// `Vec<f64>` as bit patterns: serde_json's float parsing is not guaranteed to round-trip.
mod bits {
    use serde::{Deserialize, Deserializer, Serialize, Serializer};

    pub fn serialize<S: Serializer>(v: &[f64], s: S) -> Result<S::Ok, S::Error> {
        v.iter()
            .map(|x| x.to_bits())
            .collect::<Vec<u64>>()
            .serialize(s)
    }

    pub fn deserialize<'de, D: Deserializer<'de>>(d: D) -> Result<Vec<f64>, D::Error> {
        Ok(Vec::<u64>::deserialize(d)?
            .into_iter()
            .map(f64::from_bits)
            .collect())
    }
}

/// One level of the correlator, for every mode at once.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
struct Level {
    /// The last p values per mode (real and imaginary parts), ring buffers of length p laid
    /// end to end: mode m's slot s is at m·p + s.
    #[serde(with = "bits")]
    re: Vec<f64>,
    #[serde(with = "bits")]
    im: Vec<f64>,
    /// Slot of the newest value.
    head: usize,
    /// Values stored so far (≤ p).
    filled: usize,
    /// Σ Re(x(t) conj x(t − j)) per mode and lag index j, at m·p + j.
    #[serde(with = "bits")]
    sums: Vec<f64>,
    /// Pairs accumulated per lag index (the same for every mode).
    counts: Vec<u64>,
    /// Running sum of the values not yet passed on to the next level.
    #[serde(with = "bits")]
    acc_re: Vec<f64>,
    #[serde(with = "bits")]
    acc_im: Vec<f64>,
    /// How many values are in `acc` (0 or 1).
    acc_n: u32,
}

impl Level {
    fn new(p: usize, modes: usize) -> Self {
        Level {
            re: vec![0.0; modes * p],
            im: vec![0.0; modes * p],
            head: p - 1,
            filled: 0,
            sums: vec![0.0; modes * p],
            counts: vec![0; p],
            acc_re: vec![0.0; modes],
            acc_im: vec![0.0; modes],
            acc_n: 0,
        }
    }
}

/// A multiple-tau correlator over `modes` complex signals sampled at the same times.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct MultiTau {
    p: usize,
    modes: usize,
    levels: Vec<Level>,
    /// Scratch for the pair means passed down (not state: always empty between pushes).
    #[serde(skip)]
    carry: Vec<C>,
}

impl MultiTau {
    /// A correlator with `p` lags per level (even, ≥ 4) for `modes` signals.
    ///
    /// # Panics
    /// If `p` is odd or below 4 (validated earlier by [`super::SimConfig::validate`]).
    pub fn new(p: usize, modes: usize) -> Self {
        assert!(p >= 4 && p.is_multiple_of(2), "p must be even and >= 4");
        MultiTau {
            p,
            modes,
            levels: vec![Level::new(p, modes)],
            carry: Vec::new(),
        }
    }

    /// Lags per level.
    pub fn lags_per_level(&self) -> usize {
        self.p
    }

    /// Number of signals.
    pub fn modes(&self) -> usize {
        self.modes
    }

    /// Add one sample of every signal (`x.len() == modes`).
    pub fn push(&mut self, x: &[C]) {
        debug_assert_eq!(x.len(), self.modes);
        self.carry.clear();
        self.carry.extend_from_slice(x);
        let mut l = 0;
        loop {
            let lo = if l == 0 { 0 } else { self.p / 2 };
            let passed = add_to_level(&mut self.levels[l], self.p, lo, &mut self.carry);
            if !passed || l + 1 >= MAX_LEVELS {
                // Scratch, not state: a resumed correlator must compare equal.
                self.carry.clear();
                break;
            }
            l += 1;
            if l == self.levels.len() {
                self.levels.push(Level::new(self.p, self.modes));
            }
        }
    }

    /// The lag grid in steps, and for each lag its (level, index).
    fn grid(&self) -> Vec<(u64, usize, usize)> {
        let mut out = Vec::new();
        for (l, lev) in self.levels.iter().enumerate() {
            let lo = if l == 0 { 0 } else { self.p / 2 };
            for j in lo..self.p {
                if lev.counts[j] > 0 {
                    out.push(((j as u64) << l, l, j));
                }
            }
        }
        out
    }

    /// The lags (in steps) at which [`MultiTau::correlation`] has values, increasing.
    pub fn lags(&self) -> Vec<u64> {
        self.grid().into_iter().map(|g| g.0).collect()
    }

    /// C at each lag of [`MultiTau::lags`] for every signal: `out[m][k]`.
    pub fn correlation(&self) -> Vec<Vec<f64>> {
        let grid = self.grid();
        (0..self.modes)
            .map(|m| {
                grid.iter()
                    .map(|&(_, l, j)| {
                        let lev = &self.levels[l];
                        lev.sums[m * self.p + j] / lev.counts[j] as f64
                    })
                    .collect()
            })
            .collect()
    }
}

/// Push `x` into one level; if a pair mean is completed, leave it in `x` and return true.
fn add_to_level(lev: &mut Level, p: usize, lo: usize, x: &mut [C]) -> bool {
    lev.head = (lev.head + 1) % p;
    let head = lev.head;
    lev.filled = (lev.filled + 1).min(p);
    let filled = lev.filled;
    for j in lo..filled {
        lev.counts[j] += 1;
    }
    for (m, v) in x.iter().enumerate() {
        let base = m * p;
        let (re, im) = (&mut lev.re[base..base + p], &mut lev.im[base..base + p]);
        re[head] = v.re;
        im[head] = v.im;
        let sums = &mut lev.sums[base..base + p];
        // Lag j pairs the new value with slot head − j (mod p): j ≤ head directly, the rest
        // wrapped from the end of the ring.
        for (j, sum) in sums.iter_mut().enumerate().take(filled).skip(lo) {
            let s = if j <= head { head - j } else { head + p - j };
            *sum += v.re * re[s] + v.im * im[s];
        }
    }
    if lev.acc_n == 0 {
        for (m, v) in x.iter().enumerate() {
            lev.acc_re[m] = v.re;
            lev.acc_im[m] = v.im;
        }
        lev.acc_n = 1;
        false
    } else {
        for (m, v) in x.iter_mut().enumerate() {
            *v = C::new((lev.acc_re[m] + v.re) * 0.5, (lev.acc_im[m] + v.im) * 0.5);
        }
        lev.acc_n = 0;
        true
    }
}

/// The oracle: C at lag k (in samples) of one complex series by all pairs,
/// Σ_{s} Re(x[s + k] conj x[s]) / (len − k), for k < `max_lag`.
pub fn naive_correlation(x: &[C], max_lag: usize) -> Vec<f64> {
    (0..max_lag.min(x.len()))
        .map(|k| {
            let n = x.len() - k;
            (0..n).map(|s| (x[s + k] * x[s].conj()).re).sum::<f64>() / n as f64
        })
        .collect()
}

/// The oracle for the multiple-tau scheme itself: the block means of level l (means over 2^l
/// consecutive samples, aligned at the start) correlated at lag j by all pairs, as the fast
/// kernel computes them. Returns (lag in samples, C) for the same grid as [`MultiTau::lags`].
pub fn naive_multi_tau(x: &[C], p: usize) -> Vec<(u64, f64)> {
    let mut out = Vec::new();
    let mut level: Vec<C> = x.to_vec();
    let mut l = 0;
    while !level.is_empty() {
        let lo = if l == 0 { 0 } else { p / 2 };
        for j in lo..p {
            if j < level.len() {
                let n = level.len() - j;
                let c = (0..n)
                    .map(|s| (level[s + j] * level[s].conj()).re)
                    .sum::<f64>()
                    / n as f64;
                out.push(((j as u64) << l, c));
            }
        }
        level = level.chunks_exact(2).map(|w| (w[0] + w[1]) * 0.5).collect();
        l += 1;
    }
    out
}
