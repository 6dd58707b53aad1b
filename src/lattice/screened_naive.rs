//! The O(N⁴) direct sum of the screened SCE, term by term as THEORY.md §9 writes it,
//!
//! ```text
//! T(Γ)_n = g|n|⁴ + Σ_{l≠n, l≠0} K(n,l) S_l / (1 + Π(n−l)/|n−l|⁴),   K = |n×l|⁴/|n−l|⁴,
//! ```
//!
//! with S_l = w_l/(2Γ_l) and Π by every ordered pair ([`super::bubble::pair_sum_direct`]): the
//! reference for [`super::screened`], assuming no symmetry of Γ.

use super::bubble;
use super::{LatticeProblem, Operator};
use crate::modes::cross;

/// Direct summation of the screened SCE.
#[derive(Debug, Clone)]
pub struct NaiveScreenedOperator {
    problem: LatticeProblem,
    modes: Vec<(i64, i64)>,
}

impl NaiveScreenedOperator {
    /// The operator for `problem`.
    pub fn new(problem: &LatticeProblem) -> Self {
        NaiveScreenedOperator {
            problem: problem.clone(),
            modes: problem.modes.modes(),
        }
    }
}

impl Operator for NaiveScreenedOperator {
    fn apply(&mut self, gamma: &[f64], out: &mut [f64]) {
        let ms = &self.problem.modes;
        let pi = bubble::pair_sum_direct(&self.problem, gamma);
        out.iter_mut().for_each(|x| *x = 0.0);
        for &n in &self.modes {
            let n2 = (n.0 * n.0 + n.1 * n.1) as f64;
            let mut sum = 0.0;
            for &l in &self.modes {
                if l == n {
                    continue;
                }
                let s = self.problem.weight(l.0, l.1) / (2.0 * gamma[ms.index(l.0, l.1)]);
                let (mx, my) = (n.0 - l.0, n.1 - l.1);
                let m4 = ((mx * mx + my * my) as f64).powi(2);
                let k = (cross(n, l) as f64).powi(4) / m4;
                sum += k * s / (1.0 + pi[bubble::index(ms.n, mx, my)] / m4);
            }
            out[ms.index(n.0, n.1)] = self.problem.g * n2 * n2 + sum;
        }
    }

    fn closure(&self) -> super::Closure {
        super::Closure::Screened
    }
}
