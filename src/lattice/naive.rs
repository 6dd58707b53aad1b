//! The O(N⁴) direct sum of `eq:disc integ equ` (with the noise weight w_l in place of |l|²):
//! the reference for [`super::fft`].

use super::{LatticeProblem, Operator};
use crate::modes::cross;

/// Direct summation, term by term as the paper writes it.
#[derive(Debug, Clone)]
pub struct NaiveOperator {
    problem: LatticeProblem,
    modes: Vec<(i64, i64)>,
}

impl NaiveOperator {
    /// The operator for `problem`.
    pub fn new(problem: &LatticeProblem) -> Self {
        NaiveOperator {
            problem: problem.clone(),
            modes: problem.modes.modes(),
        }
    }
}

impl Operator for NaiveOperator {
    fn apply(&mut self, gamma: &[f64], out: &mut [f64]) {
        let ms = &self.problem.modes;
        out.iter_mut().for_each(|x| *x = 0.0);
        for &n in &self.modes {
            let n2 = (n.0 * n.0 + n.1 * n.1) as f64;
            let mut sum = 0.0;
            for &l in &self.modes {
                if l == n {
                    continue;
                }
                let w = self.problem.weight(l.0, l.1);
                let c = cross(n, l) as f64;
                let d = ((n.0 - l.0).pow(2) + (n.1 - l.1).pow(2)) as f64;
                sum += w * c.powi(4) / (gamma[ms.index(l.0, l.1)] * d * d);
            }
            out[ms.index(n.0, n.1)] = self.problem.g * n2 * n2 + 0.5 * sum;
        }
    }
}
