//! Prandtl's tip-loss factor (docs/airfoil-tables.md).

use std::f64::consts::FRAC_2_PI;

/// Prandtl's tip-loss factor F = (2/pi) arccos(exp(-f)), f = (N/2) (1 - x) / (x phi), at
/// x = r/R with N blades and the section's inflow angle phi (rad, magnitude: the angle of the
/// section's air velocity to the disc plane, atan(|U_P| / |U_T|)). F multiplies the section
/// lift: 0 at the tip, tending to 1 inboard and as phi -> 0 (an edgewise rotor in fast forward
/// flight has almost no tip loss on its advancing side). Prandtl's appendix to Betz,
/// "Schraubenpropeller mit geringstem Energieverlust", Goettinger Nachrichten, 1919; in the form
/// used for rotors, Leishman, "Principles of Helicopter Aerodynamics", 2nd ed., 2006, ch. 3
/// (blade element momentum theory, Prandtl's tip-loss function).
///
/// Returns 1 for phi = 0 (f infinite) and for x <= 0 is not used (stations lie outboard of
/// the root). Never NaN for finite x in (0, 1] and phi >= 0.
#[inline]
pub fn prandtl_factor(blades: f64, x: f64, phi: f64) -> f64 {
    if phi.is_nan() || phi <= 0.0 {
        return 1.0;
    }
    let f = 0.5 * blades * (1.0 - x).max(0.0) / (x * phi);
    FRAC_2_PI * (-f).exp().acos()
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn matches_the_closed_form_at_three_points_and_tends_to_one_inboard() {
        // N = 4, phi = 0.05 rad: f = 2 (1 - x) / (0.05 x).
        let by_hand = |x: f64| {
            let f = 2.0 * (1.0 - x) / (0.05 * x);
            2.0 / std::f64::consts::PI * (-f).exp().acos()
        };
        // x = 0.99: f = 0.40404, exp(-f) = 0.667617, F = 0.534629.
        assert!((prandtl_factor(4.0, 0.99, 0.05) - 0.534_629).abs() < 1e-6);
        for x in [0.9, 0.97, 0.99] {
            assert!((prandtl_factor(4.0, x, 0.05) - by_hand(x)).abs() < 1e-15);
        }
        // x = 0.9: f = 4.444, F = 0.992524.
        assert!((prandtl_factor(4.0, 0.9, 0.05) - 0.992_524).abs() < 1e-6);
        // Inboard F -> 1; at the tip 0; monotonic in x.
        assert!(1.0 - prandtl_factor(4.0, 0.5, 0.05) < 1e-15);
        assert_eq!(prandtl_factor(4.0, 1.0, 0.05), 0.0);
        let mut last = 1.0;
        for k in 0..=100 {
            let f = prandtl_factor(4.0, 0.9 + 0.001 * k as f64, 0.05);
            assert!(f <= last);
            last = f;
        }
        // More blades or a smaller inflow angle: less loss.
        assert!(prandtl_factor(6.0, 0.97, 0.05) > prandtl_factor(4.0, 0.97, 0.05));
        assert!(prandtl_factor(4.0, 0.97, 0.02) > prandtl_factor(4.0, 0.97, 0.05));
        assert_eq!(prandtl_factor(4.0, 0.97, 0.0), 1.0);
    }
}
