//! `rotorcraft.sweep(...)` and its result `rotorcraft.Sweep`: the grid's trims and linear
//! models as numpy arrays, the arrays of the CLI's `sweep --database` archive.

use crate::convert::to_py;
use crate::errors::{error, guarded, released};
use numpy::PyArray1;
use pyo3::prelude::*;
use pyo3::types::{PyDict, PyList};
use rotorcraft::analysis::api::{self, ConditionArgs};
use rotorcraft::analysis::condition::KNOT;
use rotorcraft::analysis::npz::Array;
use rotorcraft::analysis::sweep::{database, models, sweep as sweep_grid, Grid, SweepOptions};
use rotorcraft::analysis::trim::TrimOptions;
use serde_json::{json, Value};

/// The result of a sweep: `arrays` (name to numpy array: the axes, per-point convergence, trim
/// states, controls and outputs, and with `linearize=True` the A, B, C, D matrices and
/// eigenvalues; the names and shapes of the CLI's database, see docs/python.md), `trims` (one
/// dict per point, `to_dict()` of its trim or the error), `grid_shape` (mass, altitude,
/// gamma, turn rate, speed) and `to_xarray()`.
#[pyclass(frozen, module = "rotorcraft")]
pub struct Sweep {
    arrays: Py<PyDict>,
    trims: Py<PyList>,
    grid_shape: [usize; 5],
}

#[pymethods]
impl Sweep {
    #[getter]
    fn arrays(&self, py: Python<'_>) -> Py<PyDict> {
        self.arrays.clone_ref(py)
    }
    #[getter]
    fn trims(&self, py: Python<'_>) -> Py<PyList> {
        self.trims.clone_ref(py)
    }
    /// Axis lengths: mass, altitude, gamma, turn rate, speed (the points in C order).
    #[getter]
    fn grid_shape(&self) -> (usize, usize, usize, usize, usize) {
        let [a, b, c, d, e] = self.grid_shape;
        (a, b, c, d, e)
    }
    fn __getitem__<'py>(&self, py: Python<'py>, name: &str) -> PyResult<Bound<'py, PyAny>> {
        self.arrays
            .bind(py)
            .get_item(name)?
            .ok_or_else(|| pyo3::exceptions::PyKeyError::new_err(name.to_string()))
    }
    fn keys<'py>(&self, py: Python<'py>) -> Bound<'py, PyList> {
        self.arrays.bind(py).keys()
    }
    fn __len__(&self) -> usize {
        self.grid_shape.iter().product()
    }
    /// An `xarray.Dataset` over (mass, altitude, gamma, turn_rate, speed) (xarray, an
    /// optional dependency).
    fn to_xarray<'py>(slf: &Bound<'py, Self>) -> PyResult<Bound<'py, PyAny>> {
        slf.py()
            .import("rotorcraft._xarray")?
            .getattr("to_xarray")?
            .call1((slf,))
    }
    fn __repr__(&self) -> String {
        format!(
            "Sweep({} points, grid {:?})",
            self.__len__(),
            self.grid_shape
        )
    }
}

/// One archive array as numpy (float64, int64, bool or str).
fn numpy_of<'py>(py: Python<'py>, a: &Array) -> PyResult<Bound<'py, PyAny>> {
    let shape = a.shape().to_vec();
    let flat = match a {
        Array::F64 { data, .. } => PyArray1::from_slice(py, data).into_any(),
        Array::I64 { data, .. } => PyArray1::from_slice(py, data).into_any(),
        Array::Bool { data, .. } => PyArray1::from_slice(py, data).into_any(),
        Array::Str { data, .. } => py
            .import("numpy")?
            .getattr("array")?
            .call1((data.clone(),))?,
    };
    flat.call_method1("reshape", (shape,))
}

/// Trim (and linearize) over a grid, on all cores, with continuation along the speed axis
/// (the CLI's `rotorcraft sweep`; the arrays are its `--database`).
///
/// speeds_kt: the speeds, kt (in order); altitudes_m (ISA, m), gammas_deg (climb > 0),
/// turn_rates_deg_s: the other axes; masses_kg: gross masses (default the aircraft's;
/// inertia and CG kept); linearize: linearize every converged trim with `method`; threads: 0
/// one per core; progress: a tqdm bar (tqdm.auto, shown in Jupyter) when tqdm is installed.
/// A point that does not trim comes back with converged False and its error.
#[pyfunction]
#[pyo3(signature = (aircraft, speeds_kt, altitudes_m = vec![0.0], gammas_deg = vec![0.0],
    turn_rates_deg_s = vec![0.0], masses_kg = None, *, blades = None, nacelle_deg = None,
    flap_coordinates = None, linearize = false, method = "classical", threads = 0,
    progress = true))]
#[allow(clippy::too_many_arguments)]
pub fn sweep(
    py: Python<'_>,
    aircraft: &Bound<'_, PyAny>,
    speeds_kt: Vec<f64>,
    altitudes_m: Vec<f64>,
    gammas_deg: Vec<f64>,
    turn_rates_deg_s: Vec<f64>,
    masses_kg: Option<Vec<f64>>,
    blades: Option<&Bound<'_, PyAny>>,
    nacelle_deg: Option<f64>,
    flap_coordinates: Option<&Bound<'_, PyAny>>,
    linearize: bool,
    method: &str,
    threads: usize,
    progress: bool,
) -> PyResult<Sweep> {
    guarded(|| {
        let (model, a) =
            crate::trim::case_model(py, aircraft, blades, flap_coordinates, nacelle_deg)?;
        let a = a.get();
        let method = crate::linear::method(method)?;
        let max_speed = model.config.max_airspeed();
        for (name, axis) in [
            ("speeds_kt", &speeds_kt),
            ("altitudes_m", &altitudes_m),
            ("gammas_deg", &gammas_deg),
            ("turn_rates_deg_s", &turn_rates_deg_s),
        ] {
            if axis.is_empty() {
                return Err(error(format!("{name} is empty")));
            }
        }
        // Every axis value checked as a trim would check it, before the first trim.
        let base = ConditionArgs {
            speed_kt: ("speeds_kt", 60.0_f64.min(max_speed / KNOT)),
            altitude_m: ("altitudes_m", 0.0),
            gamma_deg: ("gammas_deg", 0.0),
            turn_rate_deg_s: ("turn_rates_deg_s", 0.0),
            sideslip_deg: ("sideslip_deg", 0.0),
            pitch_rate_deg_s: ("pitch_rate_deg_s", 0.0),
        };
        let check = |c: ConditionArgs<'_>| api::condition(&c, max_speed).map_err(error);
        for &v in &speeds_kt {
            check(ConditionArgs {
                speed_kt: ("speeds_kt", v),
                ..base
            })?;
        }
        for &v in &altitudes_m {
            check(ConditionArgs {
                altitude_m: ("altitudes_m", v),
                ..base
            })?;
        }
        for &v in &gammas_deg {
            check(ConditionArgs {
                gamma_deg: ("gammas_deg", v),
                ..base
            })?;
        }
        for &v in &turn_rates_deg_s {
            check(ConditionArgs {
                turn_rate_deg_s: ("turn_rates_deg_s", v),
                ..base
            })?;
        }
        let masses = masses_kg.unwrap_or_else(|| vec![model.config.mass.mass]);
        if masses.is_empty() {
            return Err(error("masses_kg is empty"));
        }
        if let Some(m) = masses.iter().find(|m| !(m.is_finite() && **m > 0.0)) {
            return Err(error(format!("masses_kg: {m} kg must be positive")));
        }
        let grid = Grid {
            speeds: speeds_kt.iter().map(|v| v * KNOT).collect(),
            altitudes: altitudes_m.clone(),
            gammas: gammas_deg.iter().map(|g| g.to_radians()).collect(),
            turn_rates: turn_rates_deg_s.iter().map(|r| r.to_radians()).collect(),
            masses,
        };
        let options = SweepOptions {
            linearize: linearize.then_some(method),
            threads,
            trim: TrimOptions::default(),
            flap: model.virtual_flap,
            nacelle: model.has_nacelles().then(|| model.nacelle()),
        };
        let bar: Option<Py<PyAny>> = if progress {
            py.import("tqdm.auto")
                .and_then(|m| {
                    let kwargs = PyDict::new(py);
                    kwargs.set_item("total", grid.len())?;
                    kwargs.set_item("desc", "sweep")?;
                    kwargs.set_item("unit", "point")?;
                    m.getattr("tqdm")?.call((), Some(&kwargs))
                })
                .ok()
                .map(Bound::unbind)
        } else {
            None
        };
        let tick = |_: &rotorcraft::analysis::sweep::PointResult| {
            if let Some(b) = &bar {
                Python::attach(|py| {
                    let _ = b.call_method1(py, "update", (1,));
                });
            }
        };
        let source = a.source.clone();
        let (npz, trims) = released(py, || {
            let results = sweep_grid(&model.config, model.mode, &grid, &options, &tick)
                .map_err(|e| e.to_string())?;
            let mut point_models = models(&model.config, model.mode, model.virtual_flap, &grid)
                .map_err(|e| e.to_string())?;
            if let Some(n) = options.nacelle {
                for m in &mut point_models {
                    m.set_nacelle(n).map_err(|e| e.to_string())?;
                }
            }
            let trims: Vec<Value> = results
                .iter()
                .map(|r| {
                    let [im, ia, ig, it, is] = r.point.index;
                    let mut v = match &r.trim {
                        Ok(t) => api::trim_json(&point_models[im], &source, speeds_kt[is], t),
                        Err(e) => json!({
                            "aircraft": source,
                            "n_v": model.mode.n_v(),
                            "speed_kt": speeds_kt[is],
                            "converged": false,
                            "error": e,
                        }),
                    };
                    v["altitude_m"] = json!(altitudes_m[ia]);
                    v["gamma_deg"] = json!(gammas_deg[ig]);
                    v["turn_rate_deg_s"] = json!(turn_rates_deg_s[it]);
                    v["mass_kg"] = json!(r.point.mass);
                    if let Some(Err(e)) = &r.linear {
                        v["error"] = json!(format!("linearization: {e}"));
                    }
                    v
                })
                .collect();
            Ok((database(&model, &results, &grid), trims))
        })?;
        if let Some(b) = &bar {
            b.call_method0(py, "close")?;
        }
        let arrays = PyDict::new(py);
        for (name, array) in &npz.arrays {
            arrays.set_item(name, numpy_of(py, array)?)?;
        }
        let list = PyList::empty(py);
        for t in &trims {
            list.append(to_py(py, t)?)?;
        }
        Ok(Sweep {
            arrays: arrays.unbind(),
            trims: list.unbind(),
            grid_shape: grid.shape(),
        })
    })
}
