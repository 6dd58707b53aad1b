//! Anderson acceleration of the screened continuum's damped fixed point in ln Γ (its own file so
//! that the solver's file holds the equations and their quadrature).

/// Anderson's history depth: the plain damped sweep slows to a crawl (over 400 sweeps at white
/// noise with d_c = 6), where this converges in tens.
pub(super) const ANDERSON_DEPTH: usize = 6;

/// Anderson acceleration of x ↦ x + β r(x), r = ln T − x.
pub(super) struct Anderson {
    depth: usize,
    beta: f64,
    xs: Vec<Vec<f64>>,
    rs: Vec<Vec<f64>>,
}

impl Anderson {
    pub(super) fn new(depth: usize, beta: f64) -> Self {
        Anderson {
            depth,
            beta,
            xs: Vec::new(),
            rs: Vec::new(),
        }
    }

    /// The next iterate from the current x and its residual r.
    pub(super) fn step(&mut self, x: &[f64], r: &[f64]) -> Vec<f64> {
        self.xs.push(x.to_vec());
        self.rs.push(r.to_vec());
        if self.xs.len() > self.depth + 1 {
            self.xs.remove(0);
            self.rs.remove(0);
        }
        let k = self.xs.len() - 1;
        let n = x.len();
        let plain: Vec<f64> = x.iter().zip(r).map(|(x, r)| x + self.beta * r).collect();
        if k == 0 {
            return plain;
        }
        let dr = nalgebra::DMatrix::from_fn(n, k, |i, j| self.rs[j + 1][i] - self.rs[j][i]);
        let rk = nalgebra::DVector::from_column_slice(r);
        let Ok(gamma) = dr.clone().svd(true, true).solve(&rk, 1e-12) else {
            return plain;
        };
        let mut out = plain;
        for j in 0..k {
            let c = gamma[j];
            for i in 0..n {
                let dx = self.xs[j + 1][i] - self.xs[j][i];
                out[i] -= c * (dx + self.beta * dr[(i, j)]);
            }
        }
        if out.iter().all(|v| v.is_finite()) {
            out
        } else {
            self.xs.clear();
            self.rs.clear();
            x.iter().zip(r).map(|(x, r)| x + self.beta * r).collect()
        }
    }
}
