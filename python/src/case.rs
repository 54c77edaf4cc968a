//! The arguments every analysis takes: the blades (`"real"` or N_V), the flap coordinates of
//! virtual blades, the nacelle angle of a tiltrotor, the flight condition.

use crate::errors::error;
use pyo3::prelude::*;
use pyo3::types::PyBool;
use rotorcraft::analysis::api::{self, ConditionArgs};
use rotorcraft::analysis::condition::FlightCondition;
use rotorcraft::physics::config::AircraftConfig;
use rotorcraft::{Model, VirtualFlap};

/// `blades`: `"real"` (N_V = 0) or a number of virtual blades N_V >= N.
pub fn blades(b: &Bound<'_, PyAny>) -> PyResult<usize> {
    if b.is_instance_of::<PyBool>() {
        return Err(error(
            "blades must be \"real\" or a number of virtual blades, got a bool",
        ));
    }
    if let Ok(n) = b.extract::<i64>() {
        return usize::try_from(n).map_err(|_| {
            error(format!(
                "blades = {n}: the number of virtual blades N_V cannot be negative"
            ))
        });
    }
    match b.extract::<String>() {
        Ok(s) => api::parse_blades(&s).map_err(|e| error(format!("blades: {e}"))),
        Err(_) => Err(error(format!(
            "blades must be \"real\" or a number of virtual blades, got {}",
            b.repr()?
        ))),
    }
}

/// `flap_coordinates`: `"auto"`, `"paper"` or a harmonic order H.
pub fn flap(f: &Bound<'_, PyAny>) -> PyResult<VirtualFlap> {
    if !f.is_instance_of::<PyBool>() {
        if let Ok(h) = f.extract::<usize>() {
            return Ok(VirtualFlap::Harmonics(h));
        }
        if let Ok(s) = f.extract::<String>() {
            return api::parse_flap(&s).map_err(|e| error(format!("flap_coordinates: {e}")));
        }
    }
    Err(error(format!(
        "flap_coordinates must be \"auto\", \"paper\" or a harmonic order H, got {}",
        f.repr()?
    )))
}

/// The model of a case: N_V, flap coordinates, nacelle angle (deg).
pub fn model(
    config: &AircraftConfig,
    blades: &Bound<'_, PyAny>,
    flap_coordinates: &Bound<'_, PyAny>,
    nacelle_deg: Option<f64>,
) -> PyResult<Model> {
    let n_v = self::blades(blades)?;
    let flap = self::flap(flap_coordinates)?;
    if let Some(n) = nacelle_deg.filter(|n| !n.is_finite()) {
        return Err(error(format!(
            "nacelle_deg must be a finite number, got {n}"
        )));
    }
    api::model_for(config, n_v, flap, nacelle_deg, "nacelle_deg").map_err(error)
}

/// The flight-condition presets (DESIGN.md 4) and the one condition argument each may set.
const PRESETS: &[(&str, Option<&str>)] = &[
    ("level", None),
    ("climb", Some("gamma_deg")),
    ("turn", Some("turn_rate_deg_s")),
    ("sideslip", Some("sideslip_deg")),
    ("pull-up", Some("pitch_rate_deg_s")),
];

/// A flight condition, in the units of the argument names; `preset`, when given, names the
/// one condition argument besides speed and altitude that may be non-zero.
pub struct Condition {
    pub speed_kt: f64,
    pub altitude_m: f64,
    pub gamma_deg: f64,
    pub turn_rate_deg_s: f64,
    pub sideslip_deg: f64,
    pub pitch_rate_deg_s: f64,
    pub preset: Option<String>,
}

impl Condition {
    /// The condition in SI, checked against the aircraft's speed limit, the altitude range,
    /// the preset.
    pub fn check(&self, max_speed: f64) -> PyResult<FlightCondition> {
        let args = ConditionArgs {
            speed_kt: ("speed_kt", self.speed_kt),
            altitude_m: ("altitude_m", self.altitude_m),
            gamma_deg: ("gamma_deg", self.gamma_deg),
            turn_rate_deg_s: ("turn_rate_deg_s", self.turn_rate_deg_s),
            sideslip_deg: ("sideslip_deg", self.sideslip_deg),
            pitch_rate_deg_s: ("pitch_rate_deg_s", self.pitch_rate_deg_s),
        };
        if let Some(p) = &self.preset {
            let names: Vec<&str> = PRESETS.iter().map(|(n, _)| *n).collect();
            let allowed = PRESETS
                .iter()
                .find(|(n, _)| n == p)
                .ok_or_else(|| error(format!("preset `{p}` is not one of {}", names.join(", "))))?
                .1;
            for (name, v) in [
                args.gamma_deg,
                args.turn_rate_deg_s,
                args.sideslip_deg,
                args.pitch_rate_deg_s,
            ] {
                if v != 0.0 && Some(name) != allowed {
                    return Err(error(format!(
                        "preset `{p}` sets {}; {name} = {v} belongs to another preset",
                        allowed.unwrap_or(
                            "none of gamma_deg, turn_rate_deg_s, sideslip_deg, pitch_rate_deg_s"
                        )
                    )));
                }
            }
        }
        api::condition(&args, max_speed).map_err(error)
    }
}
