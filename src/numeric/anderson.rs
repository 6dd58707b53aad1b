//! Anderson acceleration (Anderson mixing, "type II") of a fixed-point iteration x ← G(x): the
//! next iterate is G(x) − ΔG γ with γ = argmin ‖f − ΔF γ‖, f = G(x) − x, over the last `depth`
//! differences ΔF of the residuals and ΔG of the images. The lattice SCE iterates it on
//! x = ln Γ with G(x) = ½(x + ln T(eˣ)), the screened continuum on ln Γ of its grid with the
//! same damping.

use nalgebra::{DMatrix, DVector};

/// Anderson(m) mixing: the history of differences, at most `depth` deep.
#[derive(Debug, Clone)]
pub struct Anderson {
    depth: usize,
    dfs: Vec<DVector<f64>>,
    dgs: Vec<DVector<f64>>,
    prev: Option<(DVector<f64>, DVector<f64>)>,
}

impl Anderson {
    /// Mixing over at most `depth` differences (depth 0 is the plain iteration x ← G(x)).
    pub fn new(depth: usize) -> Self {
        Anderson {
            depth,
            dfs: Vec::new(),
            dgs: Vec::new(),
            prev: None,
        }
    }

    /// The next iterate from the residual `f` = G(x) − x and the image `gx` = G(x) of the
    /// current x: gx − ΔG γ with γ = argmin ‖f − ΔF γ‖ by the normal equations with a Tikhonov
    /// term of 1e-14 times their largest diagonal entry. Plain `gx` while the history is empty,
    /// and, clearing the history, when the factorisation fails or the mixed iterate is not
    /// finite (an extrapolation that overflowed).
    pub fn next(&mut self, f: &DVector<f64>, gx: &DVector<f64>) -> DVector<f64> {
        if let Some((pf, pg)) = &self.prev {
            self.dfs.push(f - pf);
            self.dgs.push(gx - pg);
            if self.dfs.len() > self.depth {
                self.dfs.remove(0);
                self.dgs.remove(0);
            }
        }
        self.prev = Some((f.clone(), gx.clone()));
        if self.dfs.is_empty() {
            return gx.clone();
        }
        let m = self.dfs.len();
        let df = DMatrix::from_columns(&self.dfs);
        let mut a = df.transpose() * &df;
        let scale = (0..m).map(|i| a[(i, i)]).fold(0.0, f64::max);
        for i in 0..m {
            a[(i, i)] += 1e-14 * scale;
        }
        let rhs = df.transpose() * f;
        let mixed = a.cholesky().map(|ch| {
            let gam = ch.solve(&rhs);
            let dg = DMatrix::from_columns(&self.dgs);
            gx - dg * gam
        });
        match mixed {
            Some(x) if x.iter().all(|v| v.is_finite()) => x,
            _ => {
                self.dfs.clear();
                self.dgs.clear();
                gx.clone()
            }
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// On an affine map G(x) = Mx + c with contraction M, Anderson(m ≥ dim) is GMRES in
    /// disguise: it reaches the fixed point (solved directly) in about dim + 1 steps, where the
    /// plain iteration's error has shrunk only by the spectral radius per step.
    #[test]
    fn solves_an_affine_contraction_in_a_few_steps() {
        let m = DMatrix::from_row_slice(3, 3, &[0.9, 0.05, 0.0, 0.0, 0.8, 0.1, 0.02, 0.0, 0.95]);
        let c = DVector::from_vec(vec![1.0, -2.0, 0.5]);
        let exact = (DMatrix::identity(3, 3) - &m).lu().solve(&c).unwrap();
        let mut and = Anderson::new(6);
        let mut x = DVector::zeros(3);
        for _ in 0..6 {
            let gx = &m * &x + &c;
            let f = &gx - &x;
            x = and.next(&f, &gx);
        }
        assert!((&x - &exact).norm() < 1e-9 * exact.norm(), "{x} vs {exact}");
        let mut plain = DVector::zeros(3);
        for _ in 0..6 {
            plain = &m * &plain + &c;
        }
        assert!((&plain - &exact).norm() > 1e-2 * exact.norm());
    }

    #[test]
    fn depth_zero_is_the_plain_iteration() {
        let mut and = Anderson::new(0);
        let gx = DVector::from_vec(vec![2.0, 3.0]);
        let f = DVector::from_vec(vec![1.0, 1.0]);
        assert_eq!(and.next(&f, &gx), gx);
        let gx2 = DVector::from_vec(vec![2.5, 3.5]);
        assert_eq!(and.next(&(&gx2 - &gx), &gx2), gx2);
    }
}
