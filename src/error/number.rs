//! Numbers in messages, in their shortest form: Rust's `{}` for an f64 never uses an exponent
//! (1e300 prints as 301 digits), `{:e}` always does (0.1 prints as 1e-1). [`Short`] picks by
//! magnitude, as Python's `repr` and JavaScript do; both forms give the shortest digits that read
//! back as the same f64.

use std::fmt;

/// An f64 that displays as `{}` when 1e-5 <= |x| < 1e16 (and for 0, ±inf, NaN), as `{:e}`
/// otherwise: 0.1, 250, 1e300, 2.5e-7, 1e16.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Short(pub f64);

impl fmt::Display for Short {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        let x = self.0;
        let a = x.abs();
        if x == 0.0 || !x.is_finite() || (1e-5..1e16).contains(&a) {
            write!(f, "{x}")
        } else {
            write!(f, "{x:e}")
        }
    }
}

/// `text` with a float written by `{}` rewritten in the [`Short`] form; any other text (an
/// integer too large for an f64 to hold exactly, a path, "(none)") unchanged. What
/// [`Error::bad`](super::Error::bad) does to the offending value, whatever its type.
pub fn shorten(text: String) -> String {
    match text.parse::<f64>() {
        // Only text that is exactly Display of that f64: "18446744073709551615" reads as
        // 1.8446744073709552e19, whose `{}` differs, so it stays as it is.
        Ok(x) if x.to_string() == text => Short(x).to_string(),
        _ => text,
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn large_and_small_floats_get_an_exponent_and_the_rest_do_not() {
        assert_eq!(Short(1e300).to_string(), "1e300");
        assert_eq!(Short(-2.5e-7).to_string(), "-2.5e-7");
        assert_eq!(Short(1e16).to_string(), "1e16");
        assert_eq!(Short(9999999999999998.0).to_string(), "9999999999999998");
        assert_eq!(Short(0.1).to_string(), "0.1");
        assert_eq!(Short(1e-5).to_string(), "0.00001");
        assert_eq!(Short(0.0).to_string(), "0");
        assert_eq!(Short(f64::INFINITY).to_string(), "inf");
        for x in [
            1e300,
            2.5e-7,
            0.1,
            1.0 / 3.0,
            f64::MAX,
            f64::MIN_POSITIVE,
            5e-324,
        ] {
            let back: f64 = Short(x).to_string().parse().unwrap();
            assert_eq!(back.to_bits(), x.to_bits(), "{x:e}");
        }
    }

    #[test]
    fn shorten_rewrites_floats_only() {
        assert_eq!(shorten(1e300.to_string()), "1e300");
        assert_eq!(shorten("-1".into()), "-1");
        assert_eq!(shorten(u64::MAX.to_string()), "18446744073709551615");
        assert_eq!(shorten("(none)".into()), "(none)");
        assert_eq!(shorten("run.json".into()), "run.json");
        assert_eq!(shorten("1000000".into()), "1000000");
    }
}
