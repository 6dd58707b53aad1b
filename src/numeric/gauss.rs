//! Gauss–Legendre nodes and weights.

use std::f64::consts::PI;

/// Gauss–Legendre nodes (ascending) and weights of `n` points on [−1, 1]: each positive node by
/// Newton on the Legendre recurrence from cos(π(i + ¾)/(n + ½)), its negative mirrored, so the
/// rule is exactly symmetric.
pub fn gauss_legendre(n: usize) -> (Vec<f64>, Vec<f64>) {
    let mut x = vec![0.0; n];
    let mut w = vec![0.0; n];
    for i in 0..n.div_ceil(2) {
        let mut z = (PI * (i as f64 + 0.75) / (n as f64 + 0.5)).cos();
        let mut dp = 1.0;
        for _ in 0..100 {
            let (mut p0, mut p1) = (1.0, z);
            for k in 2..=n {
                let p2 = ((2 * k - 1) as f64 * z * p1 - (k - 1) as f64 * p0) / k as f64;
                p0 = p1;
                p1 = p2;
            }
            let pn = if n == 0 { 1.0 } else { p1 };
            let pm = if n == 1 { 1.0 } else { p0 };
            dp = n as f64 * (z * pn - pm) / (z * z - 1.0);
            let dz = pn / dp;
            z -= dz;
            if dz.abs() < 1e-16 {
                break;
            }
        }
        x[i] = -z;
        x[n - 1 - i] = z;
        w[i] = 2.0 / ((1.0 - z * z) * dp * dp);
        w[n - 1 - i] = w[i];
    }
    (x, w)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn integrates_polynomials_of_degree_2n_minus_1() {
        let (x, w) = gauss_legendre(8);
        let s: f64 = x.iter().zip(&w).map(|(x, w)| w * x.powi(14)).sum();
        assert!((s - 2.0 / 15.0).abs() < 1e-15, "{s}");
        // Odd n: the middle node is 0 and the weights sum to the interval's length.
        let (x, w) = gauss_legendre(7);
        assert!(x[3].abs() < 1e-15, "{}", x[3]);
        assert!((w.iter().sum::<f64>() - 2.0).abs() < 1e-14);
    }

    #[test]
    fn sixteen_points_match_the_tabulated_rule() {
        // Abramowitz & Stegun, table 25.4, n = 16: the largest node and its weight.
        let (x, w) = gauss_legendre(16);
        assert!((x[15] - 0.989_400_934_991_65).abs() < 1e-15, "{}", x[15]);
        assert!((w[15] - 0.027_152_459_411_754_1).abs() < 1e-15, "{}", w[15]);
        assert!(x.windows(2).all(|p| p[0] < p[1]));
    }
}
