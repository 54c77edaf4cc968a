//! Steady flight conditions to trim for (DESIGN.md 4 presets).

use crate::analysis::trim_error::TrimError;

/// Knots to m/s.
pub const KNOT: f64 = 1852.0 / 3600.0;

/// The largest true airspeed the trim accepts for an aircraft that sets no `max_airspeed`, m/s
/// (160 kt: above the Vne of the built-in helicopters, below the advance ratio where the
/// rigid-blade model stops being credible). An aircraft's own limit is
/// [`crate::physics::config::AircraftConfig::max_airspeed`] (the XV-15's: 300 kt).
pub const MAX_TRIM_AIRSPEED: f64 = crate::physics::config::DEFAULT_MAX_AIRSPEED;

/// The altitude range of the trim, m (the ISA troposphere and lower stratosphere).
pub const TRIM_ALTITUDE_RANGE: (f64, f64) = (-500.0, 8000.0);

/// A steady (or, with `pitch_rate`, instantaneous) flight condition. SI units, Padfield's signs.
///
/// The presets: straight and level (all angles and rates zero), climb or descent (`gamma`),
/// steady coordinated turn (`turn_rate`, sideslip zero), steady heading sideslip (`sideslip`),
/// pull-up or push-over (`pitch_rate`). A turn and a pull-up cannot be combined.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct FlightCondition {
    /// True airspeed, m/s, 0 (hover) to the aircraft's limit ([`MAX_TRIM_AIRSPEED`] unless its
    /// configuration sets `max_airspeed`).
    pub airspeed: f64,
    /// Altitude (ISA), m.
    pub altitude: f64,
    /// Flight-path angle, rad, positive climbing.
    pub gamma: f64,
    /// Turn rate psi_dot, rad/s, positive turning right.
    pub turn_rate: f64,
    /// Sideslip asin(v / V), rad, positive with the wind from the right.
    pub sideslip: f64,
    /// Body pitch rate q of a pull-up (positive) or push-over (negative), rad/s.
    pub pitch_rate: f64,
}

impl FlightCondition {
    /// Straight and level flight.
    pub fn level(airspeed: f64, altitude: f64) -> FlightCondition {
        FlightCondition {
            airspeed,
            altitude,
            gamma: 0.0,
            turn_rate: 0.0,
            sideslip: 0.0,
            pitch_rate: 0.0,
        }
    }

    /// Straight climb (gamma > 0) or descent (gamma < 0).
    pub fn climb(airspeed: f64, altitude: f64, gamma: f64) -> FlightCondition {
        FlightCondition {
            gamma,
            ..Self::level(airspeed, altitude)
        }
    }

    /// Steady coordinated (zero sideslip) level turn.
    pub fn turn(airspeed: f64, altitude: f64, turn_rate: f64) -> FlightCondition {
        FlightCondition {
            turn_rate,
            ..Self::level(airspeed, altitude)
        }
    }

    /// Steady heading sideslip.
    pub fn sideslip(airspeed: f64, altitude: f64, sideslip: f64) -> FlightCondition {
        FlightCondition {
            sideslip,
            ..Self::level(airspeed, altitude)
        }
    }

    /// Pull-up (pitch_rate > 0) or push-over (< 0) through level flight.
    pub fn pull_up(airspeed: f64, altitude: f64, pitch_rate: f64) -> FlightCondition {
        FlightCondition {
            pitch_rate,
            ..Self::level(airspeed, altitude)
        }
    }

    /// Check every field; the error names the field, its value and the allowed range.
    pub fn validate(&self) -> Result<(), TrimError> {
        self.validate_for(MAX_TRIM_AIRSPEED)
    }

    /// [`FlightCondition::validate`] with the aircraft's airspeed limit `max_speed`, m/s
    /// ([`crate::physics::config::AircraftConfig::max_airspeed`]).
    pub fn validate_for(&self, max_speed: f64) -> Result<(), TrimError> {
        let bad = |what: String| Err(TrimError::Condition(what));
        let fields = [
            ("airspeed", self.airspeed),
            ("altitude", self.altitude),
            ("gamma", self.gamma),
            ("turn_rate", self.turn_rate),
            ("sideslip", self.sideslip),
            ("pitch_rate", self.pitch_rate),
        ];
        if let Some((name, v)) = fields.iter().find(|(_, v)| !v.is_finite()) {
            return bad(format!("{name} is not finite ({v})"));
        }
        if !(0.0..=max_speed).contains(&self.airspeed) {
            return bad(format!(
                "airspeed {:.1} kt is out of range: 0 to {:.0} kt",
                self.airspeed / KNOT,
                max_speed / KNOT
            ));
        }
        let (h_min, h_max) = TRIM_ALTITUDE_RANGE;
        if !(h_min..=h_max).contains(&self.altitude) {
            return bad(format!(
                "altitude {:.0} m is out of range: {h_min} to {h_max} m",
                self.altitude
            ));
        }
        let limit = |name: &str, v: f64, max_deg: f64| {
            if v.abs() > max_deg.to_radians() {
                Err(TrimError::Condition(format!(
                    "{name} {:.1} deg is out of range: at most {max_deg} deg in magnitude",
                    v.to_degrees()
                )))
            } else {
                Ok(())
            }
        };
        limit("gamma", self.gamma, 30.0)?;
        limit("sideslip", self.sideslip, 30.0)?;
        let rate = |name: &str, v: f64, max_deg_s: f64| {
            if v.abs() > max_deg_s.to_radians() {
                Err(TrimError::Condition(format!(
                    "{name} {:.1} deg/s is out of range: at most {max_deg_s} deg/s in magnitude",
                    v.to_degrees()
                )))
            } else {
                Ok(())
            }
        };
        rate("turn_rate", self.turn_rate, 30.0)?;
        rate("pitch_rate", self.pitch_rate, 20.0)?;
        if self.turn_rate != 0.0 && self.pitch_rate != 0.0 {
            return bad("a turn and a pull-up cannot be trimmed together".into());
        }
        if self.airspeed == 0.0
            && (self.gamma != 0.0 || self.sideslip != 0.0 || self.pitch_rate != 0.0)
        {
            return bad("in hover (airspeed 0) gamma, sideslip and pitch_rate must be zero".into());
        }
        Ok(())
    }
}
