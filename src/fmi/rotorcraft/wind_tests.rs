//! The wind inputs `wind_N`, `wind_E`, `wind_D` of the instance: the trim is in the wind, a
//! steady wind is the matching change of airspeed, a zero wind changes nothing, a wind is held
//! over the communication step, and the directional derivatives with respect to the wind are
//! the air-data geometry.

use super::Instance;
use crate::fmi::core::logger::recording;
use crate::fmi::core::logger::Status;
use crate::fmi::core::state_machine::Function;
use crate::fmi::rotorcraft::model::internal_step;
use crate::fmi::rotorcraft::variables::*;
use crate::physics::frames::Vec3;
use crate::physics::integrator::rk4_step;

const KNOT: f64 = 1852.0 / 3600.0;
const V: f64 = 60.0 * KNOT;

/// Bo105 at N_V = 10, trimmed level at 60 kt (airspeed), with the wind set before
/// initialization, in StepComplete at t = 0.
fn trimmed_in(wind: [f64; 3]) -> Instance {
    let (logger, log) = recording(false);
    let mut i = Instance::new("wind", None, logger);
    assert_eq!(i.setup_experiment(0.0, None), Status::Ok);
    assert_eq!(i.set_real(&[VR_V_TRIM], &[V]), Status::Ok);
    if wind != [0.0; 3] {
        assert_eq!(
            i.set_real(&[VR_WIND_N, VR_WIND_E, VR_WIND_D], &wind),
            Status::Ok
        );
    }
    assert_eq!(i.enter_initialization_mode(), Status::Ok);
    assert!(
        i.exit_initialization_mode() <= Status::Warning,
        "{:?}",
        log.borrow()
    );
    i
}

fn reals(i: &mut Instance, vrs: &[u32]) -> Vec<f64> {
    let mut v = vec![f64::NAN; vrs.len()];
    assert_eq!(i.get_real(vrs, &mut v), Status::Ok);
    v
}

/// The air-relative response: rates, attitude, air data, accelerations, blade pitch.
const AIR_RELATIVE: [u32; 13] = [
    VR_P, VR_Q, VR_R, VR_PHI, VR_THETA, VR_PSI, VR_V_T, VR_ALPHA, VR_BETA, VR_A_X, VR_A_Y, VR_A_Z,
    VR_THETA1S,
];

#[test]
fn a_steady_wind_gives_the_air_relative_response_of_calm_air_at_the_same_airspeed() {
    // 10 m/s of headwind (the trim flies north, psi = 0): the same trim in the air, then the
    // same response to a 0.2 s longitudinal cyclic pulse; only the ground track differs, by
    // the wind times the time.
    let mut calm = trimmed_in([0.0; 3]);
    let mut windy = trimmed_in([-10.0, 0.0, 0.0]);
    for k in 0..100 {
        let pulse = if (10..30).contains(&k) { 0.01 } else { 0.0 };
        for i in [&mut calm, &mut windy] {
            assert_eq!(i.set_real(&[VR_D_THETA1S], &[pulse]), Status::Ok);
            let t = i.time();
            assert_eq!(i.do_step(t, 0.01), Status::Ok);
        }
        let (a, b) = (
            reals(&mut calm, &AIR_RELATIVE),
            reals(&mut windy, &AIR_RELATIVE),
        );
        for (j, (a, b)) in a.iter().zip(&b).enumerate() {
            // The two trims agree to their convergence tolerance (1e-7), the response with it.
            assert!(
                (a - b).abs() < 1e-5 * a.abs().max(1.0),
                "t = {:.2} s, {}: {a} calm vs {b} in the wind",
                calm.time(),
                variable(AIR_RELATIVE[j]).unwrap().info().name
            );
        }
    }
    // The pulse moved the aircraft (the comparison is not of two steady states).
    let q = reals(&mut calm, &[VR_Q])[0];
    assert!(q.abs() > 1e-3, "q = {q} rad/s after the pulse");
    let (xc, xw) = (
        reals(&mut calm, &[VR_X_N])[0],
        reals(&mut windy, &[VR_X_N])[0],
    );
    assert!(
        (xc - xw - 10.0).abs() < 1e-3,
        "1 s in 10 m/s of headwind: {xc} m calm vs {xw} m"
    );
}

#[test]
fn a_zero_wind_changes_nothing() {
    let mut calm = trimmed_in([0.0; 3]);
    let mut zero = trimmed_in([0.0; 3]);
    assert_eq!(
        zero.set_real(&[VR_WIND_N, VR_WIND_E, VR_WIND_D], &[0.0; 3]),
        Status::Ok
    );
    for _ in 0..20 {
        for i in [&mut calm, &mut zero] {
            let t = i.time();
            assert_eq!(i.do_step(t, 0.01), Status::Ok);
        }
        assert_eq!(
            calm.model.run.as_ref().unwrap().x,
            zero.model.run.as_ref().unwrap().x
        );
    }
}

#[test]
fn a_wind_set_during_the_run_is_held_over_the_communication_step() {
    let mut i = trimmed_in([0.0; 3]);
    // The outputs read in calm air are the first RK4 stage of a step in calm air only.
    let _ = reals(&mut i, &AIR_RELATIVE);
    let run = i.model.run.clone().unwrap();
    assert_eq!(i.set_real(&[VR_WIND_E, VR_WIND_D], &[3.0, 1.0]), Status::Ok);
    assert_eq!(i.do_step(0.0, 0.01), Status::Ok);
    let mut model = run.model.clone();
    model.wind = Vec3::new(0.0, 3.0, 1.0);
    let (n, sub) = internal_step(i.model.params.step_size_internal, &model, 0.01);
    let mut x = run.x.clone();
    for _ in 0..n {
        x = rk4_step(&model, &x, &run.trim_controls, sub);
    }
    assert_eq!(i.model.run.as_ref().unwrap().x, x);
    assert_eq!(reals(&mut i, &[VR_WIND_E, VR_WIND_D]), [3.0, 1.0]);
}

#[test]
fn the_directional_derivatives_with_respect_to_the_wind_are_the_air_data_geometry() {
    // In calm air the body velocity (u, v, w) is air-relative; a wind w_k along earth axis k
    // changes it by -R^T e_k (R: body to earth), and V_T = |v|, alpha = atan2(w, u),
    // beta = asin(v / V_T) follow. Level at 60 kt heading north these are about
    // dV_T/dwind_N = -1, dbeta/dwind_E = -1/V, dalpha/dwind_D = -1/V.
    let mut i = trimmed_in([0.0; 3]);
    let y = reals(&mut i, &[VR_U, VR_V, VR_W, VR_PHI, VR_THETA, VR_PSI]);
    let (u, v, w) = (y[0], y[1], y[2]);
    let vt = (u * u + v * v + w * w).sqrt();
    let r = crate::physics::frames::body_to_earth(y[3], y[4], y[5]);
    let mut d = |unknown: u32, known: u32| {
        let mut out = [f64::NAN];
        let s = i.derivative(
            Function::GetDirectionalDerivative,
            false,
            &[unknown],
            &[known],
            &[1.0],
            &mut out,
        );
        assert_eq!(s, Status::Ok);
        out[0]
    };
    for (k, vr) in [VR_WIND_N, VR_WIND_E, VR_WIND_D].into_iter().enumerate() {
        let e = -r.transpose() * Vec3::ith(k, 1.0);
        let d_vt = (u * e.x + v * e.y + w * e.z) / vt;
        let d_alpha = (u * e.z - w * e.x) / (u * u + w * w);
        let d_beta = (e.y / vt - v * d_vt / (vt * vt)) / (1.0 - (v / vt).powi(2)).sqrt();
        for (vr_y, want) in [(VR_V_T, d_vt), (VR_ALPHA, d_alpha), (VR_BETA, d_beta)] {
            let got = d(vr_y, vr);
            assert!(
                (got - want).abs() < 1e-6 * want.abs().max(1.0 / vt),
                "d{}/d{}: {got} vs {want}",
                variable(vr_y).unwrap().info().name,
                variable(vr).unwrap().info().name
            );
        }
        // The state outputs do not depend on the inputs (the ModelStructure says so).
        assert_eq!(d(VR_THETA, vr), 0.0);
    }
    assert!((d(VR_V_T, VR_WIND_N) + 1.0).abs() < 0.01, "heading north");
    // An updraft (wind_D < 0) raises the thrust: dT/dwind_D < 0.
    let dt = d(VR_THRUST, VR_WIND_D);
    assert!(dt < 0.0, "dthrust/dwind_D = {dt} N/(m/s)");
}

#[test]
fn an_fmu_state_restores_the_wind_it_was_taken_in() {
    // Taken in a 5 m/s crosswind, restored after the wind changed: the run repeats bit for bit
    // (the restored wind is back in the model, not only in the inputs).
    let mut i = trimmed_in([0.0, 5.0, 0.0]);
    let (status, saved) = i.get_fmu_state();
    assert_eq!(status, Status::Ok);
    let saved = saved.unwrap();
    step(&mut i, 5);
    let first = i.model.run.as_ref().unwrap().x.clone();
    assert_eq!(i.set_real(&[VR_WIND_E], &[-5.0]), Status::Ok);
    assert_eq!(i.set_fmu_state(&saved), Status::Ok);
    assert_eq!(reals(&mut i, &[VR_WIND_E]), [5.0]);
    step(&mut i, 5);
    assert_eq!(i.model.run.as_ref().unwrap().x, first);
}

fn step(i: &mut Instance, n: usize) {
    for _ in 0..n {
        let t = i.time();
        assert_eq!(i.do_step(t, 0.01), Status::Ok);
    }
}

#[test]
fn a_rejected_set_call_restores_the_models_wind_with_the_inputs() {
    let mut i = trimmed_in([0.0; 3]);
    // wind_N is accepted, then d_theta1s = NaN rejects the call: all or nothing.
    assert_eq!(
        i.set_real(&[VR_WIND_N, VR_D_THETA1S], &[8.0, f64::NAN]),
        Status::Error
    );
    assert_eq!(reals(&mut i, &[VR_WIND_N]), [0.0]);
    let wind = i.model.run.as_ref().unwrap().model.wind;
    assert_eq!(
        wind,
        Vec3::zeros(),
        "the model flies in the wind of its inputs"
    );
    // So a step after the rejected call is the step in calm air.
    let mut calm = trimmed_in([0.0; 3]);
    step(&mut i, 10);
    step(&mut calm, 10);
    assert_eq!(
        i.model.run.as_ref().unwrap().x,
        calm.model.run.as_ref().unwrap().x
    );
}
