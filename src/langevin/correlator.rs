//! The multiple-tau correlator of X_n(t) = Re⟨a_n(s + t) conj b_n(s)⟩ (Ramírez, Sukumaran,
//! Vorselaars, Likhtman, J. Chem. Phys. 133, 154103 (2010); THEORY.md §7), and its naive
//! all-pairs oracle. For C_n(t) = Re⟨ξ_n(s + t) conj ξ_n(s)⟩ both signals are the sample; the
//! split-noise integrators correlate their sample x_k with their state y_k (see
//! [`super::stepper::Stepper::observed_pair`]).
//!
//! Level 0 keeps the last p values of b and correlates each new a with them: lags 0 … p − 1
//! steps. Level l ≥ 1 is fed the mean of each two consecutive values of level l − 1 (so its
//! values are means over 2^l steps) and correlates lags p/2 … p − 1 in its units of 2^l steps.
//! The lag grid therefore runs from one step to the run length with p/2 points per octave, for
//! ≈ 1.5 p multiply-adds per mode and step, and O(p · log₂(steps) · modes) memory. Block means
//! smooth C at lag t over a window of 2^l ≤ 2t/p steps: a relative bias of order (2/p)² C''/C
//! times t², negligible against the statistics for p ≥ 16.
//!
//! Every accumulator is stored as f64 bit patterns so a checkpoint resumes bit for bit; the
//! counts are the same for every mode and stored once per level.
//!
//! The lag sums are updated [`BLOCK`] values at a time, mode chunk by mode chunk: each
//! (lag, mode) sum still receives its products one by one in time order, so the sums are the
//! same to the bit as one value at a time, but a level's sums, ring and pending values are read
//! once per block from L1 instead of once per value from L2 (the push was bound by that traffic:
//! ~640 kB per step at N = 20). Values waiting for their block are part of the state (and of a
//! serialised correlator); [`MultiTau::flush`] adds them, and every reading of the sums sees
//! them.

use rustfft::num_complex::Complex;
use serde::{Deserialize, Serialize};

type C = Complex<f64>;

/// The deepest level: 2^60 steps is beyond any run.
const MAX_LEVELS: usize = 60;

/// Values a level collects before it adds their lag products.
pub const BLOCK: usize = 16;

/// Modes per chunk of a block's update: a chunk's pending values, ring slots and sums
/// (BLOCK·32 + p·16 + p·8 bytes per mode) stay in a 48 kB L1 up to p = 64.
const CHUNK: usize = 32;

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
    /// The last p values of b (real and imaginary parts), a ring of p slots, each slot holding
    /// every mode: slot s, mode m at s·modes + m (slot-major, so the lag loop runs over
    /// contiguous modes and vectorises).
    #[serde(with = "bits")]
    re: Vec<f64>,
    #[serde(with = "bits")]
    im: Vec<f64>,
    /// Slot of the newest value.
    head: usize,
    /// Values stored so far (≤ p).
    filled: usize,
    /// Σ Re(a(t) conj b(t − j)) per lag index j and mode, at j·modes + m.
    #[serde(with = "bits")]
    sums: Vec<f64>,
    /// Pairs accumulated per lag index (the same for every mode).
    counts: Vec<u64>,
    /// The value of a and of b (re, im, interleaved per mode: a.re, a.im, b.re, b.im) waiting
    /// for its partner before the pair mean is passed on to the next level.
    #[serde(with = "bits")]
    acc: Vec<f64>,
    /// How many values are in `acc` (0 or 1).
    acc_n: u32,
    /// Values of a and b (re, im) whose lag products wait for the block: value k, mode m at
    /// k·modes + m; empty between blocks.
    #[serde(with = "bits", default, skip_serializing_if = "Vec::is_empty")]
    pend_are: Vec<f64>,
    #[serde(with = "bits", default, skip_serializing_if = "Vec::is_empty")]
    pend_aim: Vec<f64>,
    #[serde(with = "bits", default, skip_serializing_if = "Vec::is_empty")]
    pend_bre: Vec<f64>,
    #[serde(with = "bits", default, skip_serializing_if = "Vec::is_empty")]
    pend_bim: Vec<f64>,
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
            acc: vec![0.0; 4 * modes],
            acc_n: 0,
            pend_are: Vec::new(),
            pend_aim: Vec::new(),
            pend_bre: Vec::new(),
            pend_bim: Vec::new(),
        }
    }

    /// Add the pending values' lag products (lags lo … p − 1) and move their b into the ring.
    fn flush(&mut self, p: usize, lo: usize, modes: usize) {
        let np = self.pend_bre.len() / modes.max(1);
        if np == 0 {
            return;
        }
        let (head0, filled0) = (self.head, self.filled);
        let filled_at = |k: usize| (filled0 + k + 1).min(p);
        for k in 0..np {
            for c in &mut self.counts[lo..filled_at(k).max(lo)] {
                *c += 1;
            }
        }
        for c0 in (0..modes).step_by(CHUNK) {
            let c1 = (c0 + CHUNK).min(modes);
            for k in 0..np {
                let (are, aim) = (
                    &self.pend_are[k * modes + c0..k * modes + c1],
                    &self.pend_aim[k * modes + c0..k * modes + c1],
                );
                for j in lo..filled_at(k) {
                    // b at lag j from value k: pending value k − j, or the ring's (j − k)-th
                    // newest before the block.
                    let (re, im) = if j <= k {
                        let o = (k - j) * modes;
                        (
                            &self.pend_bre[o + c0..o + c1],
                            &self.pend_bim[o + c0..o + c1],
                        )
                    } else {
                        let back = j - k - 1;
                        let slot = if back <= head0 {
                            head0 - back
                        } else {
                            head0 + p - back
                        } * modes;
                        (
                            &self.re[slot + c0..slot + c1],
                            &self.im[slot + c0..slot + c1],
                        )
                    };
                    let sums = &mut self.sums[j * modes + c0..j * modes + c1];
                    for ((((sum, ur), ui), r), i) in
                        sums.iter_mut().zip(are).zip(aim).zip(re).zip(im)
                    {
                        *sum += ur * r + ui * i;
                    }
                }
            }
        }
        for k in 0..np {
            self.head = (self.head + 1) % p;
            self.filled = (self.filled + 1).min(p);
            let slot = self.head * modes;
            self.re[slot..slot + modes].copy_from_slice(&self.pend_bre[k * modes..(k + 1) * modes]);
            self.im[slot..slot + modes].copy_from_slice(&self.pend_bim[k * modes..(k + 1) * modes]);
        }
        self.pend_are.clear();
        self.pend_aim.clear();
        self.pend_bre.clear();
        self.pend_bim.clear();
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
    carry_a: Vec<C>,
    #[serde(skip)]
    carry_b: Vec<C>,
    #[serde(skip)]
    next_a: Vec<C>,
    #[serde(skip)]
    next_b: Vec<C>,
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
            carry_a: Vec::new(),
            carry_b: Vec::new(),
            next_a: Vec::new(),
            next_b: Vec::new(),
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

    /// Whether this is a correlator after `pushes` samples: every level's sizes, ring position,
    /// pair counts, values waiting for their block and pending half-pair as [`MultiTau::push`]
    /// and [`MultiTau::flush`] leave them (level l has seen ⌊pushes/2ˡ⌋ values). A checkpoint's
    /// correlator is read through this check before any index is trusted.
    ///
    /// # Errors
    /// The first inconsistency, in words with numbers.
    pub fn check(&self, pushes: u64) -> std::result::Result<(), String> {
        let (p, modes) = (self.p, self.modes);
        let (lo_p, hi_p) = super::config::CORR_LAGS_RANGE;
        if p < lo_p || p > hi_p || !p.is_multiple_of(2) {
            return Err(format!(
                "p = {p} lags per level, not an even number in {lo_p}..={hi_p}"
            ));
        }
        let want_levels = (1..MAX_LEVELS).take_while(|&l| pushes >> l >= 1).count() + 1;
        if self.levels.len() != want_levels {
            return Err(format!(
                "{} levels, {pushes} samples make {want_levels}",
                self.levels.len()
            ));
        }
        let len = modes.checked_mul(p).ok_or("modes × p overflows")?;
        for (l, lev) in self.levels.iter().enumerate() {
            let k = pushes >> l;
            let lo = if l == 0 { 0 } else { p / 2 };
            let sizes = [
                ("re", lev.re.len(), len),
                ("im", lev.im.len(), len),
                ("sums", lev.sums.len(), len),
                ("counts", lev.counts.len(), p),
                ("acc", lev.acc.len(), 4 * modes),
            ];
            for (name, got, want) in sizes {
                if got != want {
                    return Err(format!("level {l}: {name} holds {got} values, not {want}"));
                }
            }
            // Values wait for their block (fewer than BLOCK; none after a flush): the ring and
            // the pair counts hold the others.
            let pending = lev.pend_bre.len();
            if [&lev.pend_are, &lev.pend_aim, &lev.pend_bim]
                .iter()
                .any(|v| v.len() != pending)
                || !pending.is_multiple_of(modes.max(1))
                || pending / modes.max(1) >= BLOCK
                || (pending / modes.max(1)) as u64 > k
            {
                return Err(format!(
                    "level {l}: {pending} pending values, not fewer than {BLOCK} of {modes} modes"
                ));
            }
            let in_ring = k - (pending / modes.max(1)) as u64;
            let acc_n = k % 2;
            let k = in_ring;
            let filled = k.min(p as u64) as usize;
            let head = ((p as u64 - 1 + k % p as u64) % p as u64) as usize;
            if lev.filled != filled || lev.head != head || u64::from(lev.acc_n) != acc_n {
                return Err(format!(
                    "level {l}: ring at (head {}, filled {}, half-pair {}), {k} values put it \
                     at ({head}, {filled}, {acc_n})",
                    lev.head, lev.filled, lev.acc_n
                ));
            }
            for (j, &c) in lev.counts.iter().enumerate() {
                let want = if j >= lo && (j as u64) < k {
                    k - j as u64
                } else {
                    0
                };
                if c != want {
                    return Err(format!(
                        "level {l}: {c} pairs at lag index {j}, {k} values make {want}"
                    ));
                }
            }
        }
        Ok(())
    }

    /// Add one sample of every signal's pair (a, b) (`a.len() == b.len() == modes`); for an
    /// autocorrelation pass the same slice twice.
    pub fn push(&mut self, a: &[C], b: &[C]) {
        debug_assert!(a.len() == self.modes && b.len() == self.modes);
        // Level 0 reads the sample where it is; a pair mean passed down is written to the
        // carry, and each level reads the carry its upper neighbour wrote and writes the other.
        let mut passed = add_to_level(
            &mut self.levels[0],
            self.p,
            0,
            a,
            b,
            &mut self.carry_a,
            &mut self.carry_b,
        );
        let mut l = 0;
        let (mut from_a, mut from_b) = (
            std::mem::take(&mut self.carry_a),
            std::mem::take(&mut self.carry_b),
        );
        let (mut to_a, mut to_b) = (
            std::mem::take(&mut self.next_a),
            std::mem::take(&mut self.next_b),
        );
        while passed && l + 1 < MAX_LEVELS {
            l += 1;
            if l == self.levels.len() {
                self.levels.push(Level::new(self.p, self.modes));
            }
            passed = add_to_level(
                &mut self.levels[l],
                self.p,
                self.p / 2,
                &from_a,
                &from_b,
                &mut to_a,
                &mut to_b,
            );
            std::mem::swap(&mut from_a, &mut to_a);
            std::mem::swap(&mut from_b, &mut to_b);
        }
        // Scratch, not state: a resumed correlator must compare equal.
        for v in [&mut from_a, &mut from_b, &mut to_a, &mut to_b] {
            v.clear();
        }
        (self.carry_a, self.carry_b, self.next_a, self.next_b) = (from_a, from_b, to_a, to_b);
    }

    /// Add every pending value's lag products now (the sums are then complete; what is read
    /// from them does not change, since [`MultiTau::correlation`] and [`MultiTau::lags`] see
    /// pending values anyway). The ensemble flushes at every checkpoint, so checkpoints hold no
    /// pending values.
    pub fn flush(&mut self) {
        let (p, modes) = (self.p, self.modes);
        for (l, lev) in self.levels.iter_mut().enumerate() {
            lev.flush(p, if l == 0 { 0 } else { p / 2 }, modes);
        }
    }

    /// Self, flushed (a copy only if something is pending).
    fn complete(&self) -> std::borrow::Cow<'_, MultiTau> {
        if self.levels.iter().all(|l| l.pend_bre.is_empty()) {
            std::borrow::Cow::Borrowed(self)
        } else {
            let mut c = self.clone();
            c.flush();
            std::borrow::Cow::Owned(c)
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
        self.complete().grid().into_iter().map(|g| g.0).collect()
    }

    /// X at each lag of [`MultiTau::lags`] for every signal: `out[m][k]`.
    pub fn correlation(&self) -> Vec<Vec<f64>> {
        let me = self.complete();
        let grid = me.grid();
        (0..me.modes)
            .map(|m| {
                grid.iter()
                    .map(|&(_, l, j)| {
                        let lev = &me.levels[l];
                        lev.sums[j * me.modes + m] / lev.counts[j] as f64
                    })
                    .collect()
            })
            .collect()
    }
}

/// Push (a, b) into one level (its lag products wait for the block, [`BLOCK`]); if a pair mean
/// is completed, write it to (next_a, next_b) and return true.
fn add_to_level(
    lev: &mut Level,
    p: usize,
    lo: usize,
    a: &[C],
    b: &[C],
    next_a: &mut Vec<C>,
    next_b: &mut Vec<C>,
) -> bool {
    let modes = a.len();
    lev.pend_are.extend(a.iter().map(|v| v.re));
    lev.pend_aim.extend(a.iter().map(|v| v.im));
    lev.pend_bre.extend(b.iter().map(|v| v.re));
    lev.pend_bim.extend(b.iter().map(|v| v.im));
    if lev.pend_bre.len() >= BLOCK * modes {
        lev.flush(p, lo, modes);
    }
    if lev.acc_n == 0 {
        for (m, (u, v)) in a.iter().zip(b.iter()).enumerate() {
            lev.acc[4 * m..4 * m + 4].copy_from_slice(&[u.re, u.im, v.re, v.im]);
        }
        lev.acc_n = 1;
        false
    } else {
        next_a.clear();
        next_b.clear();
        for (m, (u, v)) in a.iter().zip(b.iter()).enumerate() {
            let w = &lev.acc[4 * m..4 * m + 4];
            next_a.push(C::new((w[0] + u.re) * 0.5, (w[1] + u.im) * 0.5));
            next_b.push(C::new((w[2] + v.re) * 0.5, (w[3] + v.im) * 0.5));
        }
        lev.acc_n = 0;
        true
    }
}

/// The oracle: C at lag k (in samples) of one complex series by all pairs,
/// Σ_s Re(x(s + k) conj x(s)) / (len − k), for k < `max_lag`.
pub fn naive_correlation(x: &[C], max_lag: usize) -> Vec<f64> {
    (0..max_lag.min(x.len()))
        .map(|k| {
            let n = x.len() - k;
            (0..n).map(|s| (x[s + k] * x[s].conj()).re).sum::<f64>() / n as f64
        })
        .collect()
}

/// The oracle for the multiple-tau scheme itself: the block means of level l (means over 2^l
/// consecutive samples, aligned at the start) of a and b, correlated at lag j by all pairs,
/// Σ_s Re(ā(s + j) conj b̄(s)) / (len − j), as the fast kernel computes them. Returns
/// (lag in samples, X) for the same grid as [`MultiTau::lags`].
pub fn naive_multi_tau(a: &[C], b: &[C], p: usize) -> Vec<(u64, f64)> {
    let mut out = Vec::new();
    let (mut la, mut lb): (Vec<C>, Vec<C>) = (a.to_vec(), b.to_vec());
    let mut l = 0;
    while !la.is_empty() {
        let lo = if l == 0 { 0 } else { p / 2 };
        for j in lo..p {
            if j < la.len() {
                let n = la.len() - j;
                let c = (0..n).map(|s| (la[s + j] * lb[s].conj()).re).sum::<f64>() / n as f64;
                out.push(((j as u64) << l, c));
            }
        }
        let halve =
            |v: &[C]| -> Vec<C> { v.chunks_exact(2).map(|w| (w[0] + w[1]) * 0.5).collect() };
        la = halve(&la);
        lb = halve(&lb);
        l += 1;
    }
    out
}
