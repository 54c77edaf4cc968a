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

/// Collective (rad) giving main-rotor thrust = weight in hover with the body held fixed,
/// by a secant iteration on the settled rotor; returns the settled state as well.
pub fn hover_collective(model: &Model, theta0tr: f64) -> (Controls, Vec<f64>) {
    let weight = model.body.mass * model.gravity;
    let x0 = model.initial_state(rotorcraft::physics::frames::Vec3::zeros(), 0.0);
    let dt = settle_step(model);
    let thrust_error = |th: f64, x: &[f64]| {
        let u = Controls {
            theta0: th,
            theta0tr,
            ..Default::default()
        };
        let xs = settle_rotor(model, x, &u, 1.0, dt);
        (model.outputs(&xs, &u).thrust - weight, xs)
    };
    let (mut a, mut b) = (deg(12.0), deg(15.0));
    let (mut fa, _) = thrust_error(a, &x0);
    let (mut fb, mut xb) = thrust_error(b, &x0);
    for _ in 0..8 {
        let c = b - fb * (b - a) / (fb - fa);
        a = b;
        fa = fb;
        b = c;
        let (f, x) = thrust_error(b, &xb);
        fb = f;
        xb = x;
        if fb.abs() < 1e-3 * weight {
            break;
        }
    }
    (
        Controls {
            theta0: b,
            theta0tr,
            ..Default::default()
        },
        xb,
    )
}

/// A settling step: 2 deg of azimuth for real blades, 2 ms for virtual ones.
pub fn settle_step(model: &Model) -> f64 {
    match model.mode {
        rotorcraft::BladeMode::Real => rotorcraft::physics::integrator::real_blade_step(model, 2.0),
        rotorcraft::BladeMode::Virtual(_) => 0.002,
    }
}
