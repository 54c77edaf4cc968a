//! The start point of a run, chosen at fmi2ExitInitializationMode from the parameters: the trim
//! at (V_trim, h_trim, gamma_trim, turn_rate_trim, beta_trim) when `trim` is true, else the
//! untrimmed start.
//!
//! Untrimmed start (`trim` = false): [`Model::initial_state`] with body velocity (V_trim, 0, 0),
//! level attitude, heading north, at h_trim, rotors unflapped, inflow at its momentum value for
//! thrust = weight; all trim controls zero, so the controls are the inputs themselves;
//! trim_converged = false, trim_residual = 0. gamma_trim, turn_rate_trim and beta_trim are not
//! used then.

use crate::fmi2::parameters::Parameters;
use crate::physics::frames::Vec3;
use crate::physics::model::{Controls, Model};

/// Where a run starts.
#[derive(Debug, Clone, PartialEq)]
pub struct StartPoint {
    /// State vector.
    pub x: Vec<f64>,
    /// Trim controls; the inputs are added to them.
    pub controls: Controls,
    /// The trim converged (false for the untrimmed start).
    pub converged: bool,
    /// Final trim residual, SI (0 for the untrimmed start).
    pub residual: f64,
    /// The trim report, one line per entry (log category logTrim).
    pub report: Vec<String>,
    /// A warning to log with the start (status Warning).
    pub warning: Option<String>,
}

/// The start point for `params` on `model` (built with the chosen N_V). A failed trim is an
/// error naming the failing equations.
pub fn start_point(model: &Model, params: &Parameters) -> Result<StartPoint, String> {
    if params.trim {
        trim_start(model, params)
    } else {
        Ok(untrimmed(model, params))
    }
}

fn untrimmed(model: &Model, params: &Parameters) -> StartPoint {
    StartPoint {
        x: model.initial_state(Vec3::new(params.v_trim, 0.0, 0.0), params.h_trim),
        controls: Controls::default(),
        converged: false,
        residual: 0.0,
        report: vec![format!(
            "trim = false: untrimmed start at V = {} m/s, h = {} m, level, zero trim controls",
            params.v_trim, params.h_trim
        )],
        warning: None,
    }
}

/// The trim (rotorcraft::analysis::trim). Not on this branch yet: until it is merged the start
/// is the untrimmed one, with trim_converged = false and a warning saying so.
fn trim_start(model: &Model, params: &Parameters) -> Result<StartPoint, String> {
    let mut start = untrimmed(model, params);
    start.warning = Some(
        "trim = true, but this build has no trim solver yet: starting untrimmed (trim_converged = false)"
            .to_string(),
    );
    Ok(start)
}
