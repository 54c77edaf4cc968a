//! Compressibility corrections of the analytic polar, each switched by its own key
//! (docs/airfoil-tables.md): the Prandtl-Glauert lift slope and the Korn-Lock drag rise.

/// The Mach number the Prandtl-Glauert factor saturates at: 1/sqrt(1 - M^2) grows without
/// bound at M = 1, where the linear theory fails long before; above 0.9 the factor stays
/// 1/sqrt(1 - 0.81) = 2.294.
pub const PRANDTL_GLAUERT_MACH_MAX: f64 = 0.9;

/// Prandtl-Glauert factor on the lift slope, 1/sqrt(1 - M^2) for |M| up to
/// [`PRANDTL_GLAUERT_MACH_MAX`], constant above (Glauert, "The effect of compressibility on the
/// lift of an aerofoil", Proc. R. Soc. A 118, 1928; Leishman, "Principles of Helicopter
/// Aerodynamics", 2nd ed., 2006, ch. 7).
#[inline]
pub fn prandtl_glauert(mach: f64) -> f64 {
    let m = mach.abs().min(PRANDTL_GLAUERT_MACH_MAX);
    1.0 / (1.0 - m * m).sqrt()
}

/// Technology factor kappa_A of Korn's equation for conventional (NACA 6-series and older)
/// sections; 0.95 would be a supercritical one (Mason, "Configuration Aerodynamics", Virginia
/// Tech course notes, ch. 7).
pub const KORN_CONVENTIONAL: f64 = 0.87;

/// Profile-drag rise of an unswept section, added to C_d: Lock's fourth-power law
/// dC_d = 20 (M - M_crit)^4 above the critical Mach number M_crit = M_dd - (0.1/80)^(1/3),
/// with the drag-divergence Mach number from Korn's equation M_dd = kappa_A - t/c - |C_l|/10
/// (kappa_A = [`KORN_CONVENTIONAL`]); zero below M_crit. The Korn-Lock method of Malone and
/// Mason, "Multidisciplinary optimization in aircraft design using analytic technology
/// models", J. Aircraft 32(2), 1995. The offset makes dC_d/dM = 0.1 at M_dd (80 (0.1/80) = 0.1,
/// the usual definition of drag divergence), where the rise is 20 (0.1/80)^(4/3) = 0.0027.
///
/// `thickness` is t/c; `cl` the section lift coefficient.
#[inline]
pub fn korn_lock_drag_rise(mach: f64, thickness: f64, cl: f64) -> f64 {
    let m_dd = KORN_CONVENTIONAL - thickness - 0.1 * cl.abs();
    let m_crit = m_dd - CRITICAL_OFFSET;
    let excess = (mach.abs() - m_crit).max(0.0);
    let sq = excess * excess;
    20.0 * sq * sq
}

/// (0.1 / 80)^(1/3), the distance of M_crit below M_dd in the Korn-Lock method.
const CRITICAL_OFFSET: f64 = 0.107_721_734_501_594_2;

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn critical_offset_is_the_cube_root() {
        assert!((CRITICAL_OFFSET - (0.1f64 / 80.0).cbrt()).abs() < 1e-16);
    }

    #[test]
    fn prandtl_glauert_is_one_over_sqrt_one_minus_m_squared() {
        assert_eq!(prandtl_glauert(0.0), 1.0);
        for m in [0.3, 0.6, 0.8] {
            assert!((prandtl_glauert(m) - 1.0 / (1.0 - m * m).sqrt()).abs() < 1e-15);
        }
        // Rises monotonically, saturates at 0.9.
        assert!(prandtl_glauert(0.8) > prandtl_glauert(0.6));
        assert_eq!(prandtl_glauert(1.5), prandtl_glauert(0.9));
        assert!((prandtl_glauert(0.6) - 1.25).abs() < 1e-15);
    }

    #[test]
    fn korn_lock_drag_rise_has_slope_0_1_at_divergence_and_is_zero_below_critical() {
        // t/c 0.12, C_l 0.3: M_dd = 0.87 - 0.12 - 0.03 = 0.72.
        let m_dd = 0.72;
        assert!((korn_lock_drag_rise(m_dd, 0.12, 0.3) - 0.002_693).abs() < 1e-6);
        // Slope 0.1 at M_dd (d/dM 20 x^4 = 80 x^3 = 80 * 0.1/80).
        let h = 1e-6;
        let slope = (korn_lock_drag_rise(m_dd + h, 0.12, 0.3)
            - korn_lock_drag_rise(m_dd - h, 0.12, 0.3))
            / (2.0 * h);
        assert!((slope - 0.1).abs() < 1e-6, "{slope}");
        assert_eq!(korn_lock_drag_rise(m_dd - CRITICAL_OFFSET, 0.12, 0.3), 0.0);
        assert_eq!(korn_lock_drag_rise(0.5, 0.12, 0.3), 0.0);
        // More lift, earlier divergence: more drag at the same Mach number.
        assert!(korn_lock_drag_rise(0.75, 0.12, 0.6) > korn_lock_drag_rise(0.75, 0.12, 0.0));
    }
}
