//! Simulate both built-in aircraft in real-blade mode and with N_V = N and 2N virtual blades,
//! from near-hover controls, and compare the modes and their cost.
//!
//! `cargo run --release --example simulate`
//!
//! For each aircraft and mode:
//! 1. near-hover controls: the main-rotor collective theta0 by a secant iteration so that the
//!    main-rotor thrust equals the weight with the body held fixed in hover (rotor and inflow
//!    states settled by integrating only them), then the tail-rotor collective theta0tr by a
//!    secant iteration so that the total yaw moment is zero; cyclic zero. This is not a trim.
//! 2. 5 s of the full 6-DOF model from that state with those controls, timed.

use rotorcraft::physics::config::BUILTIN_AIRCRAFT;
use rotorcraft::physics::frames::Vec3;
use rotorcraft::physics::integrator::{real_blade_step, rk4_step_with, simulate};
use rotorcraft::physics::model::body_index;
use rotorcraft::{Controls, Model};
use std::error::Error;
use std::process::ExitCode;
use std::time::Instant;

/// Hover altitude, m.
const ALTITUDE: f64 = 100.0;
/// Simulated time, s.
const DURATION: f64 = 5.0;
/// Rotor settling time with the body held fixed, s.
const SETTLE: f64 = 1.5;
/// Real blades resolve the revolution: 5 deg of azimuth per step.
const REAL_STEP_DEG: f64 = 5.0;
/// Virtual blades are time-invariant and need not resolve the revolution; the step is limited
/// by the advancing flap mode (lambda_beta + 1) Omega ~ 94 rad/s (Bo105) and RK4's stability
/// limit (|lambda| dt ~ 2.8): 0.005 s gives |lambda| dt ~ 0.47.
const VIRTUAL_STEP: f64 = 0.005;
/// Secant tolerances: thrust as a fraction of the weight, yaw moment in N m.
const THRUST_TOL: f64 = 1e-5;
const YAW_TOL: f64 = 1e-2;
const MAX_ITER: usize = 30;

type Result<T> = std::result::Result<T, Box<dyn Error>>;

fn main() -> ExitCode {
    match run() {
        Ok(()) => ExitCode::SUCCESS,
        Err(e) => {
            eprintln!("error: {e}");
            ExitCode::FAILURE
        }
    }
}

fn run() -> Result<()> {
    println!(
        "Near-hover runs of the built-in aircraft, real blades and N_V = N, 2N virtual blades."
    );
    println!(
        "Controls are NOT a full trim (that arrives with the trim issue): theta0 makes main-rotor \
         thrust = weight and theta0tr makes the yaw moment zero, both with the body held fixed at \
         hover and the rotor settled for {SETTLE} s; cyclic is zero. So the aircraft drifts over \
         the {DURATION} s of free 6-DOF flight. The point is the comparison of the modes and their \
         cost."
    );
    println!(
        "Steps: real blades {REAL_STEP_DEG} deg of azimuth, virtual blades {} ms (RK4). Power: \
         main rotor at t = 0. Ratio: wall time of the real-blade run / this run's.",
        VIRTUAL_STEP * 1e3
    );
    println!();
    println!(
        "{:<8} {:<6} {:>8} {:>9} {:>11} {:>9} {:>8} {:>8} {:>8} {:>8} {:>8} {:>9} {:>6}",
        "aircraft",
        "mode",
        "step ms",
        "theta0 °",
        "theta0tr °",
        "P_mr kW",
        "u m/s",
        "v m/s",
        "w m/s",
        "phi °",
        "theta °",
        "wall ms",
        "ratio"
    );

    for aircraft in BUILTIN_AIRCRAFT {
        let blades = Model::load(aircraft, 0)
            .map_err(|e| format!("{aircraft}: {e}"))?
            .rotors
            .first()
            .map(|r| r.blades)
            .ok_or_else(|| format!("{aircraft}: no main rotor"))?;
        let mut real_wall = None;
        for n_v in [0, blades, 2 * blades] {
            let mode = if n_v == 0 {
                "real".to_string()
            } else {
                format!("NV={n_v}")
            };
            let model =
                Model::load(aircraft, n_v).map_err(|e| format!("{aircraft} N_V = {n_v}: {e}"))?;
            let row = run_case(&model).map_err(|e| format!("{aircraft} {mode}: {e}"))?;
            let real = *real_wall.get_or_insert(row.wall_ms);
            let deg = f64::to_degrees;
            println!(
                "{:<8} {:<6} {:>8.3} {:>9.3} {:>11.3} {:>9.1} {:>8.3} {:>8.3} {:>8.3} {:>8.2} {:>8.2} {:>9.1} {:>6.2}",
                aircraft,
                mode,
                row.step * 1e3,
                deg(row.controls.theta0),
                deg(row.controls.theta0tr),
                row.power * 1e-3,
                row.final_state[body_index::U],
                row.final_state[body_index::V],
                row.final_state[body_index::W],
                deg(row.final_state[body_index::PHI]),
                deg(row.final_state[body_index::THETA]),
                row.wall_ms,
                real / row.wall_ms
            );
        }
    }
    Ok(())
}

/// One table row.
struct Row {
    step: f64,
    controls: Controls,
    power: f64,
    final_state: Vec<f64>,
    wall_ms: f64,
}

fn run_case(model: &Model) -> Result<Row> {
    let step = if model.mode.n_v() == 0 {
        real_blade_step(model, REAL_STEP_DEG)
    } else {
        VIRTUAL_STEP
    };
    let (x0, controls) = near_hover(model, step)?;
    let power = model
        .outputs(&x0, &controls)
        .rotors
        .iter()
        .map(|r| r.power)
        .sum();

    let start = Instant::now();
    let traj = simulate(model, &x0, DURATION, step, |_| controls)?;
    let wall_ms = start.elapsed().as_secs_f64() * 1e3;
    let final_state = traj
        .states
        .last()
        .cloned()
        .ok_or("simulation returned no states")?;
    Ok(Row {
        step,
        controls,
        power,
        final_state,
        wall_ms,
    })
}

/// Near-hover controls and the settled rotor state in hover (body at rest, level).
fn near_hover(model: &Model, dt: f64) -> Result<(Vec<f64>, Controls)> {
    let weight = model.body.mass * model.gravity;
    let x_hover = model.initial_state(Vec3::zeros(), ALTITUDE);
    let mut u = Controls {
        theta0: 0.15,
        theta1s: 0.0,
        theta1c: 0.0,
        theta0tr: 0.1,
    };

    // Collective: with the body fixed the main-rotor thrust does not depend on the (quasi-steady)
    // tail rotor, so theta0 is found first. Each evaluation settles from the previous settled
    // state, so the residual transient shrinks as the iteration converges.
    let mut x = x_hover.clone();
    let thrust_error = |theta0: f64, x: &mut Vec<f64>| -> Result<f64> {
        let uu = Controls { theta0, ..u };
        let settled = settle_rotor(model, x, &uu, SETTLE, dt)?;
        *x = settled.state;
        Ok(settled.thrust / weight - 1.0)
    };
    let theta0 = secant(0.15, 0.20, THRUST_TOL, |th| thrust_error(th, &mut x))
        .map_err(|e| format!("collective: {e}"))?;
    u.theta0 = theta0;
    // Settle once more at the converged collective; keep the last revolution for the averages.
    let settled = settle_rotor(model, &x, &u, SETTLE, dt)?;

    // Tail-rotor collective: the yaw moment averaged over the last revolution of the settled
    // rotor (constant in virtual-blade mode, N/rev ripple in real-blade mode).
    let yaw = |theta0tr: f64| -> Result<f64> {
        let uu = Controls { theta0tr, ..u };
        let sum: f64 = settled
            .last_rev
            .iter()
            .map(|xs| model.evaluate(xs, &uu).total.moment.z)
            .sum();
        Ok(sum / settled.last_rev.len() as f64)
    };
    u.theta0tr = secant(0.05, 0.10, YAW_TOL, yaw).map_err(|e| format!("tail collective: {e}"))?;
    Ok((settled.state, u))
}

/// A rotor settled with the body held fixed.
struct Settled {
    state: Vec<f64>,
    /// Main-rotor thrust averaged over the last revolution, N.
    thrust: f64,
    /// States over the last revolution.
    last_rev: Vec<Vec<f64>>,
}

/// Integrate only the rotor and inflow states (RK4) for `duration`, body held at its state.
fn settle_rotor(model: &Model, x: &[f64], u: &Controls, duration: f64, dt: f64) -> Result<Settled> {
    let steps = (duration / dt).round() as usize;
    let omega = model.rotors.iter().map(|r| r.omega).fold(0.0, f64::max);
    let rev_steps = ((std::f64::consts::TAU / omega / dt).round() as usize).clamp(1, steps.max(1));
    let mut x = x.to_vec();
    let mut last_rev = Vec::with_capacity(rev_steps);
    for i in 0..steps {
        x = rk4_step_with(&x, dt, |x| model.derivatives_body_fixed(x, u));
        if let Some(j) = x.iter().position(|v| !v.is_finite()) {
            return Err(format!(
                "rotor settling diverged at t = {:.4} s: state '{}' is not finite",
                (i + 1) as f64 * dt,
                model.state_names()[j]
            )
            .into());
        }
        if i + rev_steps >= steps {
            last_rev.push(x.clone());
        }
    }
    if last_rev.is_empty() {
        last_rev.push(x.clone());
    }
    let thrust = last_rev
        .iter()
        .map(|xs| model.outputs(xs, u).thrust)
        .sum::<f64>()
        / last_rev.len() as f64;
    Ok(Settled {
        state: x,
        thrust,
        last_rev,
    })
}

/// Secant iteration for g(z) = 0 from z0, z1; stops when |g| < tol.
fn secant(
    mut z0: f64,
    mut z1: f64,
    tol: f64,
    mut g: impl FnMut(f64) -> Result<f64>,
) -> Result<f64> {
    let mut g0 = g(z0)?;
    for _ in 0..MAX_ITER {
        let g1 = g(z1)?;
        if !g1.is_finite() {
            return Err(format!("residual not finite at {z1}").into());
        }
        if g1.abs() < tol {
            return Ok(z1);
        }
        if g1 == g0 {
            return Err(format!("secant stalled at {z1} (residual {g1:e})").into());
        }
        let z2 = z1 - g1 * (z1 - z0) / (g1 - g0);
        z0 = z1;
        g0 = g1;
        z1 = z2;
    }
    Err(format!("secant did not converge in {MAX_ITER} iterations (last {z1})").into())
}
