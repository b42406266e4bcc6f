//! Numbers as the tools' windows write them ([`short`], [`significant`]).

/// 3 significant digits, without an exponent for ordinary magnitudes.
pub fn short(v: f64) -> String {
    significant(v, 3)
}

/// `digits` significant digits (at least 1), without an exponent from 1e-3 to 1e5.
pub fn significant(v: f64, digits: usize) -> String {
    let digits = digits.max(1);
    let a = v.abs();
    if v == 0.0 {
        "0".into()
    } else if !v.is_finite() {
        format!("{v}")
    } else if !(1e-3..1e5).contains(&a) {
        let decimals = digits - 1;
        format!("{v:.decimals$e}")
    } else {
        let decimals = (digits as i32 - 1 - a.log10().floor() as i32).max(0) as usize;
        format!("{v:.decimals$}")
    }
}

/// [`significant`] without the trailing zeros of its decimals: `30`, `0.5`, `109.7`.
pub fn compact(v: f64, digits: usize) -> String {
    let s = significant(v, digits);
    if s.contains('.') && !s.contains('e') {
        s.trim_end_matches('0').trim_end_matches('.').to_string()
    } else {
        s
    }
}

/// `v` with its sign and `decimals` decimals: `+0.123`, `-4.5000`; a value that they
/// would round to zero in two significant digits, as the HUD writes it (`-4.0e-7`,
/// not `-0.000000`: issue 36.9), and zero as `0.0000`, never `-0.0000`.
pub fn signed(v: f64, decimals: usize) -> String {
    let s = format!("{v:+.decimals$}");
    if !s[1..].bytes().all(|b| b == b'0' || b == b'.') {
        s
    } else if v == 0.0 {
        format!("{:.decimals$}", 0.0)
    } else {
        format!("{v:+.1e}")
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_signed_number_has_no_negative_zero() {
        assert_eq!(signed(-0.00001, 4), "-1.0e-5");
        assert_eq!(signed(-4e-7, 6), "-4.0e-7");
        assert_eq!(signed(3.2e-9, 6), "+3.2e-9");
        assert_eq!(signed(0.0, 2), "0.00");
        assert_eq!(signed(-0.0, 0), "0");
        assert_eq!(signed(-0.00006, 4), "-0.0001");
        assert_eq!(signed(0.123, 3), "+0.123");
        assert_eq!(signed(-412.0, 0), "-412");
    }

    #[test]
    fn numbers_keep_their_significant_digits() {
        assert_eq!(short(109.67741935483872), "110");
        assert_eq!(significant(109.67741935483872, 4), "109.7");
        assert_eq!(significant(30.967741935483872, 4), "30.97");
        assert_eq!(significant(0.012345, 4), "0.01235");
        assert_eq!(significant(-2.5e-5, 3), "-2.50e-5");
        assert_eq!(significant(123456.0, 4), "1.235e5");
        assert_eq!(significant(7.0, 0), "7");
        assert_eq!(short(0.0), "0");
        assert_eq!(compact(30.0, 4), "30");
        assert_eq!(compact(0.5, 4), "0.5");
        assert_eq!(compact(109.67741935483872, 4), "109.7");
        assert_eq!(compact(100.0, 4), "100");
        assert_eq!(compact(-2.5e-5, 4), "-2.500e-5");
    }
}
