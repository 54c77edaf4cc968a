//! `rotorcraft.trim(...)` and its result `rotorcraft.Trim`.

use crate::aircraft::{self, Aircraft};
use crate::case::{self, Condition};
use crate::convert::to_py;
use crate::errors::released;
use numpy::PyArray1;
use pyo3::prelude::*;
use pyo3::types::PyDict;
use rotorcraft::analysis::api;
use rotorcraft::analysis::trim::{trim as trim_model, TrimOptions, TrimReport};
use rotorcraft::physics::output_names::Output;
use rotorcraft::Model;
use serde_json::Value;

/// A converged trim: the controls, attitudes, flapping, state vector and its names, power,
/// residual and convergence. `to_dict()` is the object `rotorcraft trim --json` prints.
#[pyclass(frozen, module = "rotorcraft")]
pub struct Trim {
    pub json: Value,
    pub report: TrimReport,
    /// The model the trim was made on (N_V, flap coordinates, nacelle angle).
    pub model: Model,
    /// The aircraft's `source` (built-in name or path).
    pub source: String,
}

impl Trim {
    fn get<'py>(&self, py: Python<'py>, key: &str) -> PyResult<Bound<'py, PyAny>> {
        to_py(py, &self.json[key])
    }
}

#[pymethods]
impl Trim {
    /// The aircraft as given (built-in name or path).
    #[getter]
    fn aircraft(&self) -> &str {
        &self.source
    }
    /// The number of virtual blades (0: the real blades).
    #[getter]
    fn n_v(&self) -> usize {
        self.model.mode.n_v()
    }
    /// True airspeed, kt.
    #[getter]
    fn speed_kt(&self) -> f64 {
        self.json["speed_kt"].as_f64().unwrap_or(f64::NAN)
    }
    /// Always True: a trim that does not converge raises `RotorcraftError`.
    #[getter]
    fn converged(&self) -> bool {
        true
    }
    /// `"virtual"` (Newton on the virtual-blade state) or `"periodic"` (real blades).
    #[getter]
    fn method<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyAny>> {
        self.get(py, "method")
    }
    #[getter]
    fn iterations(&self) -> usize {
        self.report.iterations
    }
    /// Largest frozen residual, SI.
    #[getter]
    fn residual(&self) -> f64 {
        self.report.residual
    }
    #[getter]
    fn wall_time_s(&self) -> f64 {
        self.report.wall_time_s
    }
    /// Real blades: the periodicity error of the rotor states over a blade passage (else None).
    #[getter]
    fn periodicity_error(&self) -> Option<f64> {
        self.report.periodicity_error
    }
    /// `{"theta0", "theta1s", "theta1c", "theta0tr"}`, deg.
    #[getter]
    fn controls_deg<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyAny>> {
        self.get(py, "controls_deg")
    }
    /// `{"theta0", "theta1s", "theta1c", "theta0tr"}`, rad.
    #[getter]
    fn controls_rad<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyAny>> {
        self.get(py, "controls_rad")
    }
    /// `{"phi", "theta"}`, deg.
    #[getter]
    fn attitude_deg<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyAny>> {
        self.get(py, "attitude_deg")
    }
    /// `{"beta0", "beta1c", "beta1s", "beta2c", ...}`, deg.
    #[getter]
    fn flapping_deg<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyAny>> {
        self.get(py, "flapping_deg")
    }
    /// Total shaft power, kW.
    #[getter]
    fn power_kw(&self) -> f64 {
        self.report.output(Output::Power) / 1000.0
    }
    /// Engine power (through the drive train, plus accessories), kW.
    #[getter]
    fn engine_power_kw(&self) -> f64 {
        self.report.output(Output::EnginePower) / 1000.0
    }
    /// The trimmed state vector (float64, in the order of `state_names`).
    #[getter]
    fn state<'py>(&self, py: Python<'py>) -> Bound<'py, PyArray1<f64>> {
        PyArray1::from_slice(py, &self.report.point.state)
    }
    #[getter]
    fn state_names(&self) -> Vec<String> {
        self.model.state_names()
    }
    /// Every output at trim by name, SI (rad, m/s, N, W; a passage mean for real blades).
    #[getter]
    fn outputs<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyDict>> {
        let d = PyDict::new(py);
        for &o in Output::ALL {
            d.set_item(o.name(), self.report.output(o))?;
        }
        Ok(d)
    }
    /// The object `rotorcraft trim --json` prints for the same case.
    fn to_dict<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyAny>> {
        to_py(py, &self.json)
    }
    fn __repr__(&self) -> String {
        format!(
            "Trim({} at {} kt, N_V = {}, theta0 {:.3} deg, power {:.1} kW, residual {:.1e})",
            self.source,
            self.speed_kt(),
            self.n_v(),
            self.report.point.controls.theta0.to_degrees(),
            self.power_kw(),
            self.report.residual
        )
    }
}

/// Trim an aircraft at one flight condition (the CLI's `rotorcraft trim`).
///
/// aircraft: an `Aircraft` or a built-in name / file path; speed_kt: true airspeed, kt;
/// altitude_m: ISA altitude, m; blades: "real" or N_V; nacelle_deg: a tiltrotor's nacelle
/// angle (90 helicopter mode); preset: "level", "climb", "turn", "sideslip" or "pull-up"
/// (checks that only that preset's argument is set); gamma_deg (climb > 0), turn_rate_deg_s,
/// sideslip_deg, pitch_rate_deg_s; flap_coordinates: "auto", "paper" or a harmonic order.
/// Raises RotorcraftError (a ValueError) with the CLI's message.
#[pyfunction]
#[pyo3(signature = (aircraft, speed_kt, altitude_m = 0.0, *, blades = None, nacelle_deg = None,
    preset = None, gamma_deg = 0.0, turn_rate_deg_s = 0.0, sideslip_deg = 0.0,
    pitch_rate_deg_s = 0.0, flap_coordinates = None))]
#[allow(clippy::too_many_arguments)]
pub fn trim(
    py: Python<'_>,
    aircraft: &Bound<'_, PyAny>,
    speed_kt: f64,
    altitude_m: f64,
    blades: Option<&Bound<'_, PyAny>>,
    nacelle_deg: Option<f64>,
    preset: Option<String>,
    gamma_deg: f64,
    turn_rate_deg_s: f64,
    sideslip_deg: f64,
    pitch_rate_deg_s: f64,
    flap_coordinates: Option<&Bound<'_, PyAny>>,
) -> PyResult<Trim> {
    crate::errors::guarded(|| {
        let condition = Condition {
            speed_kt,
            altitude_m,
            gamma_deg,
            turn_rate_deg_s,
            sideslip_deg,
            pitch_rate_deg_s,
            preset,
        };
        let (model, a) = case_model(py, aircraft, blades, flap_coordinates, nacelle_deg)?;
        let a = a.get();
        trim_case(py, &model, a, &condition)
    })
}

/// The aircraft and the model of a case (defaults: real blades, `auto` flap coordinates).
pub fn case_model(
    py: Python<'_>,
    aircraft: &Bound<'_, PyAny>,
    blades: Option<&Bound<'_, PyAny>>,
    flap_coordinates: Option<&Bound<'_, PyAny>>,
    nacelle_deg: Option<f64>,
) -> PyResult<(Model, Py<Aircraft>)> {
    let a = aircraft::extract(aircraft)?;
    let real = "real".into_pyobject(py)?.into_any();
    let auto = "auto".into_pyobject(py)?.into_any();
    let model = case::model(
        &a.get().config,
        blades.unwrap_or(&real),
        flap_coordinates.unwrap_or(&auto),
        nacelle_deg,
    )?;
    Ok((model, a))
}

/// Check the condition, trim, and make the result object.
pub fn trim_case(
    py: Python<'_>,
    model: &Model,
    a: &Aircraft,
    condition: &Condition,
) -> PyResult<Trim> {
    let fc = condition.check(model.config.max_airspeed())?;
    let (source, speed_kt) = (a.source.as_str(), condition.speed_kt);
    let (report, json) = released(py, || {
        let r = trim_model(model, &fc, &TrimOptions::default()).map_err(|e| e.to_string())?;
        let json = api::trim_json(model, source, speed_kt, &r);
        Ok((r, json))
    })?;
    Ok(Trim {
        json,
        report,
        model: model.clone(),
        source: a.source.clone(),
    })
}
