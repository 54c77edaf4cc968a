//! International Standard Atmosphere (ISA), troposphere and lower stratosphere.

/// Sea-level standard density, kg/m^3.
pub const RHO0: f64 = 1.225;
/// Standard gravity, m/s^2.
pub const G0: f64 = 9.80665;
const T0: f64 = 288.15; // K
const P0: f64 = 101_325.0; // Pa
const LAPSE: f64 = 0.0065; // K/m
const R_AIR: f64 = 287.052_87; // J/(kg K)
const H_TROPOPAUSE: f64 = 11_000.0; // m, geopotential
const EARTH_RADIUS: f64 = 6_356_766.0; // m, for geopotential altitude

/// Air state at a geometric altitude.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Air {
    /// Density, kg/m^3.
    pub density: f64,
    /// Temperature, K.
    pub temperature: f64,
    /// Static pressure, Pa.
    pub pressure: f64,
    /// Speed of sound, m/s.
    pub speed_of_sound: f64,
}

/// ISA at geometric altitude `h` (m above mean sea level, positive up). Valid to 20 km; above
/// the tropopause the layer is isothermal.
pub fn isa(h: f64) -> Air {
    // The ISA layers are defined in geopotential altitude.
    let h = EARTH_RADIUS * h / (EARTH_RADIUS + h);
    let exponent = G0 / (R_AIR * LAPSE);
    let (temperature, pressure) = if h <= H_TROPOPAUSE {
        let t = T0 - LAPSE * h;
        (t, P0 * (t / T0).powf(exponent))
    } else {
        let t11 = T0 - LAPSE * H_TROPOPAUSE;
        let p11 = P0 * (t11 / T0).powf(exponent);
        (t11, p11 * (-G0 * (h - H_TROPOPAUSE) / (R_AIR * t11)).exp())
    };
    Air {
        density: pressure / (R_AIR * temperature),
        temperature,
        pressure,
        speed_of_sound: (1.4 * R_AIR * temperature).sqrt(),
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn sea_level_matches_standard() {
        let a = isa(0.0);
        assert!((a.density - 1.225).abs() < 1e-3);
        assert!((a.speed_of_sound - 340.29).abs() < 0.05);
    }

    #[test]
    fn tabulated_points() {
        // ISA table (geometric altitude): 3000 m -> 0.9093 kg/m^3, 11000 m -> 0.3648, 15000 m -> 0.1948.
        assert!((isa(3000.0).density - 0.9093).abs() < 5e-4);
        assert!((isa(11_000.0).density - 0.3648).abs() < 5e-4);
        assert!((isa(15_000.0).density - 0.1948).abs() < 5e-4);
    }
}
