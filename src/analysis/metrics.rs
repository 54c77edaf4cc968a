//! Comparison metrics of the virtual-blades study (DESIGN.md 8.3).

/// The normalized error of the seed paper, in percent:
/// NormErr = sum |ref_i - other_i| / n / max |ref_i| * 100.
///
/// Both series must have the same length (samples at the same times). An all-zero reference
/// gives 0 if `other` is zero too and infinity otherwise; an empty pair gives 0.
pub fn norm_err(reference: &[f64], other: &[f64]) -> f64 {
    assert_eq!(
        reference.len(),
        other.len(),
        "norm_err: series of different lengths"
    );
    if reference.is_empty() {
        return 0.0;
    }
    let n = reference.len() as f64;
    let sum: f64 = reference
        .iter()
        .zip(other)
        .map(|(a, b)| (a - b).abs())
        .sum();
    let max = reference.iter().fold(0.0f64, |m, v| m.max(v.abs()));
    if max == 0.0 {
        return if sum == 0.0 { 0.0 } else { f64::INFINITY };
    }
    sum / n / max * 100.0
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn norm_err_by_hand() {
        // |diff| = 0, 0.1, 0.2, 0.1: mean 0.1; max |ref| = 2: 5 %.
        let r = [0.0, 1.0, -2.0, 1.0];
        let o = [0.0, 1.1, -1.8, 0.9];
        assert!((norm_err(&r, &o) - 5.0).abs() < 1e-12);
        assert_eq!(norm_err(&r, &r), 0.0);
        assert_eq!(norm_err(&[0.0, 0.0], &[0.0, 0.0]), 0.0);
        assert!(norm_err(&[0.0], &[1.0]).is_infinite());
    }
}
