//! Time integration: fixed-step classical Runge-Kutta 4 (DESIGN.md 3.7).
//!
//! The real-blade model needs a step that resolves the revolution (about 5 deg of azimuth or
//! less: [`real_blade_step`]); virtual blades allow larger steps.

use crate::physics::model::{Controls, Model, ModelError};

/// One RK4 step of x_dot = f(x, u) with `u` held over the step.
pub fn rk4_step(model: &Model, x: &[f64], u: &Controls, dt: f64) -> Vec<f64> {
    rk4_step_with(x, dt, |x| model.derivatives(x, u))
}

/// One RK4 step of x_dot = f(x) for any derivative function `f`.
pub fn rk4_step_with(x: &[f64], dt: f64, f: impl Fn(&[f64]) -> Vec<f64>) -> Vec<f64> {
    let n = x.len();
    let k1 = f(x);
    let mut tmp = vec![0.0; n];
    for i in 0..n {
        tmp[i] = x[i] + 0.5 * dt * k1[i];
    }
    let k2 = f(&tmp);
    for i in 0..n {
        tmp[i] = x[i] + 0.5 * dt * k2[i];
    }
    let k3 = f(&tmp);
    for i in 0..n {
        tmp[i] = x[i] + dt * k3[i];
    }
    let k4 = f(&tmp);
    (0..n)
        .map(|i| x[i] + dt / 6.0 * (k1[i] + 2.0 * k2[i] + 2.0 * k3[i] + k4[i]))
        .collect()
}

/// Integrate only the rotor and inflow states for `duration` (s) with the body held at its
/// state in `x` ([`Model::derivatives_body_fixed`]), step `dt`: settles the rotor at a frozen
/// flight condition, e.g. before a run or as a trim start.
pub fn settle_rotor(model: &Model, x: &[f64], u: &Controls, duration: f64, dt: f64) -> Vec<f64> {
    let steps = (duration / dt).round() as usize;
    let mut x = x.to_vec();
    for _ in 0..steps {
        x = rk4_step_with(&x, dt, |x| model.derivatives_body_fixed(x, u));
    }
    x
}

/// The step that advances the fastest main rotor by `degrees` of azimuth, s.
pub fn real_blade_step(model: &Model, degrees: f64) -> f64 {
    let omega = model.rotors.iter().map(|r| r.omega).fold(0.0, f64::max);
    degrees.to_radians() / omega
}

/// A simulated time history.
#[derive(Debug, Clone)]
pub struct Trajectory {
    /// Step used, s.
    pub step: f64,
    pub times: Vec<f64>,
    pub states: Vec<Vec<f64>>,
}

/// Simulate from `x0` over [0, duration] with fixed step `dt` and controls `u(t)` (held constant
/// over each step, sampled at its start). Stops with an error naming the state and time if the
/// state stops being finite.
pub fn simulate(
    model: &Model,
    x0: &[f64],
    duration: f64,
    dt: f64,
    mut controls: impl FnMut(f64) -> Controls,
) -> Result<Trajectory, ModelError> {
    if !(dt > 0.0 && dt.is_finite()) {
        return Err(ModelError::BadInput(format!(
            "integration step must be positive and finite, got {dt}"
        )));
    }
    model.check_inputs(x0, &controls(0.0))?;
    let steps = (duration / dt).round() as usize;
    let mut traj = Trajectory {
        step: dt,
        times: Vec::with_capacity(steps + 1),
        states: Vec::with_capacity(steps + 1),
    };
    traj.times.push(0.0);
    traj.states.push(x0.to_vec());
    let mut x = x0.to_vec();
    for i in 0..steps {
        let t = i as f64 * dt;
        let u = controls(t);
        x = rk4_step(model, &x, &u, dt);
        if let Some(j) = x.iter().position(|v| !v.is_finite()) {
            return Err(ModelError::BadInput(format!(
                "simulation diverged at t = {:.4} s: state '{}' is not finite",
                t + dt,
                model.state_names()[j]
            )));
        }
        traj.times.push(t + dt);
        traj.states.push(x.clone());
    }
    Ok(traj)
}
