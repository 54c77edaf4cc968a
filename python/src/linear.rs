//! `rotorcraft.linearize(...)` and its result `rotorcraft.Linear`.

use crate::case::Condition;
use crate::convert::to_py;
use crate::errors::{error, guarded, released};
use crate::trim::{case_model, trim_case, Trim};
use numpy::{PyArray1, PyArray2};
use pyo3::prelude::*;
use rotorcraft::analysis::api;
use rotorcraft::analysis::linearize::{
    linearize as linearize_model, LinearModel, LinearizationMethod,
};
use serde_json::{json, Value};

/// A linear model dx/dt = A dx + B du, dy = C dx + D du about an operating point; states,
/// inputs (the four controls, rad) and outputs (SI) by name; the modes. `to_dict()` is the
/// object `rotorcraft linearize --json` prints.
#[pyclass(frozen, module = "rotorcraft")]
pub struct Linear {
    lin: LinearModel,
    json: Value,
    trim: Option<Py<Trim>>,
}

fn matrix<'py>(py: Python<'py>, m: &nalgebra::DMatrix<f64>) -> Bound<'py, PyArray2<f64>> {
    let a = numpy::ndarray::Array2::from_shape_fn((m.nrows(), m.ncols()), |(i, j)| m[(i, j)]);
    PyArray2::from_owned_array(py, a)
}

#[pymethods]
impl Linear {
    /// State matrix, n x n (float64).
    #[getter(A)]
    fn a<'py>(&self, py: Python<'py>) -> Bound<'py, PyArray2<f64>> {
        matrix(py, &self.lin.a)
    }
    /// Input matrix, n x 4.
    #[getter(B)]
    fn b<'py>(&self, py: Python<'py>) -> Bound<'py, PyArray2<f64>> {
        matrix(py, &self.lin.b)
    }
    /// Output matrix, n_y x n.
    #[getter(C)]
    fn c<'py>(&self, py: Python<'py>) -> Bound<'py, PyArray2<f64>> {
        matrix(py, &self.lin.c)
    }
    /// Feed-through matrix, n_y x 4.
    #[getter(D)]
    fn d<'py>(&self, py: Python<'py>) -> Bound<'py, PyArray2<f64>> {
        matrix(py, &self.lin.d)
    }
    #[getter]
    fn states(&self) -> Vec<String> {
        self.lin.states.clone()
    }
    #[getter]
    fn inputs(&self) -> Vec<String> {
        self.lin.inputs.clone()
    }
    #[getter]
    fn outputs(&self) -> Vec<String> {
        self.lin.outputs.clone()
    }
    /// The operating point's states (order of `states`).
    #[getter]
    fn x_op<'py>(&self, py: Python<'py>) -> Bound<'py, PyArray1<f64>> {
        PyArray1::from_slice(py, &self.lin.x_op)
    }
    /// The operating point's outputs (order of `outputs`), SI.
    #[getter]
    fn y_op<'py>(&self, py: Python<'py>) -> Bound<'py, PyArray1<f64>> {
        PyArray1::from_slice(py, &self.lin.y_op)
    }
    /// The operating point's controls [theta0, theta1s, theta1c, theta0tr], rad.
    #[getter]
    fn u_op<'py>(&self, py: Python<'py>) -> Bound<'py, PyArray1<f64>> {
        PyArray1::from_slice(py, &self.lin.u_op.to_array())
    }
    /// The eigenvalues of A (complex128, 1/s), in the order of `modes`.
    #[getter]
    fn eigenvalues<'py>(&self, py: Python<'py>) -> Bound<'py, PyArray1<numpy::Complex64>> {
        let e: Vec<numpy::Complex64> = self
            .lin
            .modes()
            .iter()
            .map(|m| numpy::Complex64::new(m.re, m.im))
            .collect();
        PyArray1::from_vec(py, e)
    }
    /// The modes: dicts of re, im (1/s), natural_frequency (rad/s), damping_ratio, period_s,
    /// time_to_half_s, time_to_double_s (None where not defined) and label.
    #[getter]
    fn modes<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyAny>> {
        to_py(py, &self.json["modes"])
    }
    /// `"classical"` or `"finite-horizon"`.
    #[getter]
    fn method<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyAny>> {
        to_py(py, &self.json["method"])
    }
    /// True after the quasi-static reduction to the rigid-body states.
    #[getter]
    fn reduced(&self) -> bool {
        self.json["reduced"].as_bool().unwrap_or(false)
    }
    /// The trim the model was linearized about.
    #[getter]
    fn trim(&self, py: Python<'_>) -> Option<Py<Trim>> {
        self.trim.as_ref().map(|t| t.clone_ref(py))
    }
    /// The object `rotorcraft linearize --json` prints for the same case.
    fn to_dict<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyAny>> {
        to_py(py, &self.json)
    }
    /// A `control.StateSpace` (python-control, an optional dependency) with the state, input
    /// and output names.
    fn to_statespace<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyAny>> {
        let control = py.import("control").map_err(|e| {
            pyo3::exceptions::PyImportError::new_err(format!(
                "to_statespace needs python-control (pip install control): {e}"
            ))
        })?;
        let kwargs = pyo3::types::PyDict::new(py);
        kwargs.set_item("states", self.states())?;
        kwargs.set_item("inputs", self.inputs())?;
        kwargs.set_item("outputs", self.outputs())?;
        control.getattr("StateSpace")?.call(
            (self.a(py), self.b(py), self.c(py), self.d(py)),
            Some(&kwargs),
        )
    }
    fn __repr__(&self) -> String {
        format!(
            "Linear({} states, {} inputs, {} outputs, {})",
            self.lin.states.len(),
            self.lin.inputs.len(),
            self.lin.outputs.len(),
            self.json["method"].as_str().unwrap_or("?")
        )
    }
}

/// `"classical"` or `"finite-horizon"`.
pub fn method(name: &str) -> PyResult<LinearizationMethod> {
    match name {
        "classical" => Ok(LinearizationMethod::Classical),
        "finite-horizon" => Ok(LinearizationMethod::FiniteHorizon),
        other => Err(error(format!(
            "method `{other}` is not `classical` or `finite-horizon`"
        ))),
    }
}

/// Trim (the arguments of `trim`), then linearize about the trim (the CLI's `rotorcraft
/// linearize`); with `at=trim` linearize about that trim's point without trimming again.
///
/// method: "classical" (central differences at the point) or "finite-horizon" (of the means
/// over a blade passage); reduce: None or "rigid-body" (rotor and inflow condensed out).
#[pyfunction]
#[pyo3(signature = (aircraft, speed_kt = None, altitude_m = 0.0, *, blades = None,
    nacelle_deg = None, preset = None, gamma_deg = 0.0, turn_rate_deg_s = 0.0,
    sideslip_deg = 0.0, pitch_rate_deg_s = 0.0, flap_coordinates = None,
    method = "classical", reduce = None, at = None))]
#[allow(clippy::too_many_arguments)]
pub fn linearize(
    py: Python<'_>,
    aircraft: &Bound<'_, PyAny>,
    speed_kt: Option<f64>,
    altitude_m: f64,
    blades: Option<&Bound<'_, PyAny>>,
    nacelle_deg: Option<f64>,
    preset: Option<String>,
    gamma_deg: f64,
    turn_rate_deg_s: f64,
    sideslip_deg: f64,
    pitch_rate_deg_s: f64,
    flap_coordinates: Option<&Bound<'_, PyAny>>,
    method: &str,
    reduce: Option<&str>,
    at: Option<Py<Trim>>,
) -> PyResult<Linear> {
    guarded(|| {
        let method = self::method(method)?;
        let reduce = match reduce {
            None => false,
            Some("rigid-body") => true,
            Some(other) => {
                return Err(error(format!(
                    "reduce `{other}` is not None or `rigid-body`"
                )))
            }
        };
        let trim = match (&at, speed_kt) {
            (Some(_), Some(_)) => {
                return Err(error(
                    "give either speed_kt (trim, then linearize) or at=trim, not both",
                ))
            }
            (Some(t), None) => {
                let a = crate::aircraft::extract(aircraft)?;
                if a.get().source != t.get().source {
                    return Err(error(format!(
                        "at: the trim is for aircraft `{}`, not `{}`",
                        t.get().source,
                        a.get().source
                    )));
                }
                t.clone_ref(py)
            }
            (None, Some(speed_kt)) => {
                let (model, a) = case_model(py, aircraft, blades, flap_coordinates, nacelle_deg)?;
                let condition = Condition {
                    speed_kt,
                    altitude_m,
                    gamma_deg,
                    turn_rate_deg_s,
                    sideslip_deg,
                    pitch_rate_deg_s,
                    preset,
                };
                Py::new(py, trim_case(py, &model, a.get(), &condition)?)?
            }
            (None, None) => return Err(error("speed_kt is required (or at=trim)")),
        };
        let t = trim.get();
        let (model, point) = (&t.model, &t.report.point);
        let lin = released(py, || {
            let mut lin = linearize_model(model, &point.state, &point.controls, method)
                .map_err(|e| e.to_string())?;
            if reduce {
                lin = lin.reduce_rigid_body().map_err(|e| e.to_string())?;
            }
            Ok(lin)
        })?;
        let mut json = api::linear_json(&lin);
        json["method"] = json!(method.name());
        json["reduced"] = json!(reduce);
        json["trim"] = t.json.clone();
        Ok(Linear {
            lin,
            json,
            trim: Some(trim),
        })
    })
}
