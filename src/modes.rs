//! Mode sets of the lattice problems: the square box [−N, N]² of the paper's simulation
//! (n_max = N√2) and the disk |n| ≤ N the continuum limit assumes (n_max = N), always without the
//! conserved zero mode (THEORY.md §2). Also the rays of THEORY.md §6 used to compare along angles.

use crate::error::{Error, Param, Range, Result};
use serde::{Deserialize, Serialize};

/// Which set of lattice modes.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "lowercase")]
pub enum ModeKind {
    /// The square box [−N, N]², as in the paper's simulation.
    Square,
    /// The disk |n| ≤ N.
    Disk,
}

/// Largest N accepted before the memory check (the FFT grid is ≥ 4N + 1 per axis).
pub const MAX_N: usize = 1 << 14;

/// A mode set of half-width N on the (2N+1)² grid, indexed as `gamma[N+nx][N+ny]`.
#[derive(Debug, Clone, PartialEq)]
pub struct ModeSet {
    /// Square or disk.
    pub kind: ModeKind,
    /// Half-width N.
    pub n: usize,
}

/// a × b = a_x b_y − a_y b_x.
pub fn cross(a: (i64, i64), b: (i64, i64)) -> i64 {
    a.0 * b.1 - a.1 * b.0
}

impl ModeSet {
    /// Validate 1 ≤ N ≤ [`MAX_N`].
    ///
    /// # Errors
    /// [`Error::Invalid`] naming `n`.
    pub fn new(kind: ModeKind, n: usize) -> Result<Self> {
        if n == 0 || n > MAX_N {
            return Err(Error::bad(
                Param::N,
                n,
                Range::Between {
                    lo: 1,
                    hi: MAX_N as u64,
                },
            ));
        }
        Ok(ModeSet { kind, n })
    }

    /// Side 2N + 1 of the grid.
    pub fn side(&self) -> usize {
        2 * self.n + 1
    }

    /// Flat index of (nx, ny) in the (2N+1)² grid.
    pub fn index(&self, nx: i64, ny: i64) -> usize {
        let n = self.n as i64;
        ((nx + n) * (2 * n + 1) + (ny + n)) as usize
    }

    /// Whether (nx, ny) is a mode of the set (the zero mode never is).
    pub fn contains(&self, nx: i64, ny: i64) -> bool {
        let n = self.n as i64;
        if (nx, ny) == (0, 0) || nx.abs() > n || ny.abs() > n {
            return false;
        }
        match self.kind {
            ModeKind::Square => true,
            ModeKind::Disk => nx * nx + ny * ny <= n * n,
        }
    }

    /// All modes, in index order.
    pub fn modes(&self) -> Vec<(i64, i64)> {
        let n = self.n as i64;
        let mut v = Vec::new();
        for nx in -n..=n {
            for ny in -n..=n {
                if self.contains(nx, ny) {
                    v.push((nx, ny));
                }
            }
        }
        v
    }

    /// The cut-off n_max: N√2 for the square box (its corner), N for the disk.
    pub fn n_max(&self) -> f64 {
        match self.kind {
            ModeKind::Square => self.n as f64 * std::f64::consts::SQRT_2,
            ModeKind::Disk => self.n as f64,
        }
    }

    /// The ray at `degrees` (THEORY.md §6): for k = 1, 2, … the lattice point nearest
    /// k(cos θ, sin θ), repeats and points outside the set dropped.
    pub fn ray(&self, degrees: f64) -> Vec<(i64, i64)> {
        let (s, c) = degrees.to_radians().sin_cos();
        let mut out: Vec<(i64, i64)> = Vec::new();
        let kmax = 2 * self.n as i64 + 2;
        for k in 1..=kmax {
            let p = ((k as f64 * c).round() as i64, (k as f64 * s).round() as i64);
            if self.contains(p.0, p.1) && !out.contains(&p) {
                out.push(p);
            }
        }
        out
    }
}
