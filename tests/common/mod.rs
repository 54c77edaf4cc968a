//! Shared helpers of the integration tests.
#![allow(dead_code)]

use rotorcraft::physics::model::body_index;
use rotorcraft::{Controls, Model};

/// f with the body held fixed: body-state derivatives zeroed, rotor and inflow free.
pub fn rotor_only_derivatives(model: &Model, x: &[f64], u: &Controls) -> Vec<f64> {
    let mut d = model.derivatives(x, u);
    for v in d.iter_mut().take(body_index::COUNT) {
        *v = 0.0;
    }
    d
}

/// Integrate the rotor and inflow states with the body held at its state in `x` (RK4).
pub fn settle_rotor(model: &Model, x: &[f64], u: &Controls, duration: f64, dt: f64) -> Vec<f64> {
    let mut x = x.to_vec();
    let n = x.len();
    let steps = (duration / dt).round() as usize;
    for _ in 0..steps {
        let k1 = rotor_only_derivatives(model, &x, u);
        let a: Vec<f64> = (0..n).map(|i| x[i] + 0.5 * dt * k1[i]).collect();
        let k2 = rotor_only_derivatives(model, &a, u);
        let b: Vec<f64> = (0..n).map(|i| x[i] + 0.5 * dt * k2[i]).collect();
        let k3 = rotor_only_derivatives(model, &b, u);
        let c: Vec<f64> = (0..n).map(|i| x[i] + dt * k3[i]).collect();
        let k4 = rotor_only_derivatives(model, &c, u);
        for i in 0..n {
            x[i] += dt / 6.0 * (k1[i] + 2.0 * k2[i] + 2.0 * k3[i] + k4[i]);
        }
    }
    x
}

/// Largest |x_dot| over the rotor and inflow states (zero at a steady rotor condition).
pub fn rotor_residual(model: &Model, x: &[f64], u: &Controls) -> f64 {
    let d = rotor_only_derivatives(model, x, u);
    let s = &model.slots[0];
    d[s.flap..s.azimuth].iter().fold(0.0, |m, v| m.max(v.abs()))
}

pub fn deg(d: f64) -> f64 {
    d.to_radians()
}
