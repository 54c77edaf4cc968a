//! `rotorcraft.simulate(...)`: the nonlinear model flown from a trim on the Rust side (the
//! FMU's communication step: equal RK4 sub-steps, the inputs held over each step), returning
//! numpy time histories, so that a run costs no Python call per step.

use crate::errors::{error, guarded, released};
use crate::trim::Trim;
use numpy::{PyArray1, PyArray2, PyArrayMethods, PyReadonlyArray2, PyUntypedArrayMethods};
use pyo3::prelude::*;
use rotorcraft::physics::integrator::{
    automatic_step, rk4_step, rk4_step_from, sub_steps, StepBasis,
};
use rotorcraft::physics::output_names::Output;
use rotorcraft::{Controls, Model};

/// A time history: `t` (n+1), `y` (n+1 x outputs, SI, in the order of `outputs`), `x`
/// (n+1 x states), `u` (n x 4: the controls of each step, rad).
#[pyclass(frozen, module = "rotorcraft")]
pub struct Simulation {
    #[pyo3(get)]
    t: Py<PyArray1<f64>>,
    #[pyo3(get)]
    y: Py<PyArray2<f64>>,
    #[pyo3(get)]
    x: Py<PyArray2<f64>>,
    #[pyo3(get)]
    u: Py<PyArray2<f64>>,
    #[pyo3(get)]
    outputs: Vec<String>,
    #[pyo3(get)]
    states: Vec<String>,
}

#[pymethods]
impl Simulation {
    fn __repr__(&self, py: Python<'_>) -> String {
        format!(
            "Simulation({} samples of {} outputs)",
            self.t.bind(py).len(),
            self.outputs.len()
        )
    }
}

/// The run's stepping: the model, the state, the trim controls and the sub-steps of one
/// communication step.
struct Stepper<'a> {
    model: &'a Model,
    x: Vec<f64>,
    trim: Controls,
    sub: (usize, f64),
    dt: f64,
    outputs: &'a [Output],
    /// f at (x, u) of the last sample: the next step's first RK4 stage when its controls are
    /// the same (as the FMU does it: the same result, one evaluation fewer).
    first_stage: Option<(Controls, Vec<f64>)>,
}

impl Stepper<'_> {
    fn controls(&self, du: [f64; 4]) -> Controls {
        let t = self.trim.to_array();
        Controls::from_array(std::array::from_fn(|i| t[i] + du[i]))
    }

    fn sample(&mut self, u: &Controls, y: &mut Vec<f64>) {
        let ev = self.model.evaluate(&self.x, u);
        let out = self.model.outputs_from(&self.x, u, &ev);
        y.extend(self.outputs.iter().map(|&o| out.get(o)));
        self.first_stage = Some((*u, ev.x_dot));
    }

    /// Step k (from t_k = k dt) with the controls `u`.
    fn step(&mut self, k: usize, u: &Controls) -> Result<(), String> {
        let (n, h) = self.sub;
        let known = self.first_stage.take().filter(|(u0, _)| u0 == u);
        for s in 0..n {
            self.x = match (s, &known) {
                (0, Some((_, k1))) => rk4_step_from(self.model, &self.x, k1, u, h),
                _ => rk4_step(self.model, &self.x, u, h),
            };
            if let Some(j) = self.x.iter().position(|v| !v.is_finite()) {
                return Err(format!(
                    "the simulation diverged at t = {:.6} s: state `{}` is not finite",
                    k as f64 * self.dt + (s + 1) as f64 * h,
                    self.model.state_names()[j]
                ));
            }
        }
        Ok(())
    }
}

/// The control increments of step k: from the array, or from the callable at t_k.
enum Inputs<'py> {
    None,
    Array(PyReadonlyArray2<'py, f64>),
    Callable(Bound<'py, PyAny>),
}

fn finite4(v: [f64; 4], what: &str) -> Result<[f64; 4], String> {
    match v.iter().position(|x| !x.is_finite()) {
        Some(i) => Err(format!("{what}[{i}] must be a finite number, got {}", v[i])),
        None => Ok(v),
    }
}

/// Fly `trim`'s model from its trim for `duration` s in communication steps of `dt` s.
///
/// inputs: None (the trim controls held), an array (n_steps x 4) of control increments
/// [theta0, theta1s, theta1c, theta0tr] (rad) added to the trim controls and held over each
/// step, or a callable f(t) giving the 4 increments for the step starting at t (one Python
/// call per step). outputs: output names (default every output). Each step is integrated in
/// equal RK4 sub-steps of at most `step_size_internal` s (0: the automatic step, the FMU's
/// default). y[0] is g(x(0), u_0), y[k+1] is g(x(t_k+1), u_k): the outputs an FMU gives after
/// step k. The GIL is released while the model runs (an array or no inputs: the whole run).
#[pyfunction]
#[pyo3(signature = (aircraft, trim, duration, dt, inputs = None, outputs = None, *,
    step_size_internal = 0.0))]
#[allow(clippy::too_many_arguments)]
pub fn simulate(
    py: Python<'_>,
    aircraft: &Bound<'_, PyAny>,
    trim: PyRef<'_, Trim>,
    duration: f64,
    dt: f64,
    inputs: Option<&Bound<'_, PyAny>>,
    outputs: Option<Vec<String>>,
    step_size_internal: f64,
) -> PyResult<Simulation> {
    guarded(|| {
        let a = crate::aircraft::extract(aircraft)?;
        if a.get().source != trim.source {
            return Err(error(format!(
                "trim: the trim is for aircraft `{}`, not `{}`",
                trim.source,
                a.get().source
            )));
        }
        if !(dt > 0.0 && dt.is_finite()) {
            return Err(error(format!(
                "dt must be a positive finite step, s, got {dt}"
            )));
        }
        if !(duration > 0.0 && duration.is_finite()) {
            return Err(error(format!(
                "duration must be a positive finite time, s, got {duration}"
            )));
        }
        if !(step_size_internal >= 0.0 && step_size_internal.is_finite()) {
            return Err(error(format!(
                "step_size_internal must be 0 (automatic) or a positive step, s, got \
                 {step_size_internal}"
            )));
        }
        let steps = (duration / dt).round();
        if (steps * dt - duration).abs() > 1e-9 * duration {
            return Err(error(format!(
                "duration {duration} s is not a whole number of steps dt = {dt} s"
            )));
        }
        let steps = steps as usize;
        let names: Vec<String> =
            outputs.unwrap_or_else(|| Output::ALL.iter().map(|o| o.name().to_string()).collect());
        let chosen: Vec<Output> = names
            .iter()
            .map(|n| {
                Output::ALL
                    .iter()
                    .copied()
                    .find(|o| o.name() == n)
                    .ok_or_else(|| {
                        let all: Vec<&str> = Output::ALL.iter().map(|o| o.name()).collect();
                        error(format!(
                            "outputs: `{n}` is not an output; the outputs are {}",
                            all.join(", ")
                        ))
                    })
            })
            .collect::<PyResult<_>>()?;
        let inputs = match inputs {
            None => Inputs::None,
            Some(f) if f.is_callable() => Inputs::Callable(f.clone()),
            Some(v) => {
                let arr = py
                    .import("numpy")?
                    .getattr("asarray")?
                    .call1((v, "float64"))
                    .map_err(|e| error(format!("inputs: not an array of numbers: {e}")))?;
                let arr: PyReadonlyArray2<'_, f64> = arr.extract().map_err(|_| {
                    error(format!(
                        "inputs has {} dimension(s); expected an array of shape (n_steps, 4) \
                         = ({steps}, 4): one row of control increments [theta0, theta1s, \
                         theta1c, theta0tr] (rad) per step",
                        arr.getattr("ndim")
                            .and_then(|d| d.extract::<usize>())
                            .unwrap_or(0)
                    ))
                })?;
                let shape = arr.shape();
                if shape != [steps, 4] {
                    return Err(error(format!(
                        "inputs has shape ({}, {}); expected (n_steps, 4) = ({steps}, 4): one \
                         row of control increments [theta0, theta1s, theta1c, theta0tr] (rad) \
                         per step",
                        shape[0], shape[1]
                    )));
                }
                if let Some((i, v)) = arr.as_array().indexed_iter().find(|(_, v)| !v.is_finite()) {
                    return Err(error(format!(
                        "inputs[{}, {}] must be a finite number, got {v}",
                        i.0, i.1
                    )));
                }
                Inputs::Array(arr)
            }
        };
        let model = &trim.model;
        let max_step = if step_size_internal == 0.0 {
            automatic_step(StepBasis::of(model), dt)
        } else {
            step_size_internal
        };
        let mut run = Stepper {
            model,
            x: trim.report.point.state.clone(),
            trim: trim.report.point.controls,
            sub: sub_steps(dt, max_step),
            dt,
            outputs: &chosen,
            first_stage: None,
        };
        let n_x = run.x.len();
        let mut xs = Vec::with_capacity((steps + 1) * n_x);
        let mut ys = Vec::with_capacity((steps + 1) * chosen.len());
        let mut us = Vec::with_capacity(steps * 4);
        xs.extend_from_slice(&run.x);
        match &inputs {
            Inputs::Callable(f) => {
                for k in 0..steps {
                    let t = k as f64 * dt;
                    let du: Vec<f64> = f.call1((t,)).and_then(|v| v.extract()).map_err(|e| {
                        error(format!(
                            "inputs({t}) must return 4 numbers (control increments, rad): {e}"
                        ))
                    })?;
                    let du: [f64; 4] = du.as_slice().try_into().map_err(|_| {
                        error(format!(
                            "inputs({t}) returned {} numbers; expected 4 [theta0, theta1s, \
                             theta1c, theta0tr]",
                            du.len()
                        ))
                    })?;
                    let du = finite4(du, &format!("inputs({t})")).map_err(error)?;
                    let u = run.controls(du);
                    if k == 0 {
                        run.sample(&u, &mut ys);
                    }
                    released(py, || run.step(k, &u))?;
                    run.sample(&u, &mut ys);
                    xs.extend_from_slice(&run.x);
                    us.extend_from_slice(&u.to_array());
                }
            }
            other => {
                let rows: Option<Vec<f64>> = match other {
                    Inputs::Array(a) => Some(a.as_array().iter().copied().collect()),
                    _ => None,
                };
                released(py, || {
                    for k in 0..steps {
                        let du = match &rows {
                            Some(r) => std::array::from_fn(|i| r[4 * k + i]),
                            None => [0.0; 4],
                        };
                        let u = run.controls(du);
                        if k == 0 {
                            run.sample(&u, &mut ys);
                        }
                        run.step(k, &u)?;
                        run.sample(&u, &mut ys);
                        xs.extend_from_slice(&run.x);
                        us.extend_from_slice(&u.to_array());
                    }
                    Ok(())
                })?;
            }
        }
        let t: Vec<f64> = (0..=steps).map(|k| k as f64 * dt).collect();
        let y2 = PyArray1::from_vec(py, ys).reshape([steps + 1, chosen.len()])?;
        let x2 = PyArray1::from_vec(py, xs).reshape([steps + 1, n_x])?;
        let u2 = PyArray1::from_vec(py, us).reshape([steps, 4])?;
        Ok(Simulation {
            t: PyArray1::from_vec(py, t).unbind(),
            y: y2.unbind(),
            x: x2.unbind(),
            u: u2.unbind(),
            outputs: names,
            states: model.state_names(),
        })
    })
}
