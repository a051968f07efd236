//! The cube root the hot loops take for footprint radii.

/// Cube root for the hot loops (footprint radii): an exponent-halving first
/// guess refined by three Newton steps, relative error below 1e-6 over
/// 1e-9..1e3 g, several times cheaper than the correctly rounded `f64::cbrt`
/// (which profiling showed was most of a step's time).
#[inline]
pub(super) fn fast_cbrt(x: f64) -> f64 {
    if x <= 0.0 {
        return 0.0;
    }
    let bits = x.to_bits();
    // Divide the biased exponent (and mantissa, as a linear guess) by three.
    let mut y = f64::from_bits(bits / 3 + 0x2A9F_7893_782D_A1CE);
    y = (2.0 * y + x / (y * y)) * (1.0 / 3.0);
    y = (2.0 * y + x / (y * y)) * (1.0 / 3.0);
    y = (2.0 * y + x / (y * y)) * (1.0 / 3.0);
    y
}

#[cfg(test)]
mod tests {
    #[test]
    fn fast_cbrt_is_accurate() {
        let mut x = 1e-9;
        while x < 1e3 {
            let e = (super::fast_cbrt(x) / x.cbrt() - 1.0).abs();
            assert!(e < 1e-6, "cbrt({x}): relative error {e}");
            x *= 1.37;
        }
        assert_eq!(super::fast_cbrt(0.0), 0.0);
        assert_eq!(super::fast_cbrt(-1.0), 0.0);
    }
}
