//! The FMU's model through the core: its start values are the laws' defaults, its outputs the
//! laws at its inputs, the references are captured at the first step, FMU states restore.

use super::*;
use fmi_export::core::instance::Instance;
use fmi_export::core::logger::{Logger, Sink, Status};
use rotorcraft::control::autopilot::DEFAULT_GAINS;
use std::cell::RefCell;
use std::rc::Rc;

use crate::variables::*;

type Log = Rc<RefCell<Vec<String>>>;

fn instance() -> (Instance<AutopilotModel>, Log) {
    let log: Log = Rc::default();
    let l = log.clone();
    let sink: Sink = Box::new(move |_s, _c, m| l.borrow_mut().push(m.to_string()));
    (
        Instance::new("a", None, Logger::new(Some(sink), false)),
        log,
    )
}

fn last(log: &Log) -> String {
    log.borrow().last().cloned().unwrap_or_default()
}

fn outputs(i: &mut Instance<AutopilotModel>) -> [f64; 4] {
    let mut y = [0.0; 4];
    let vrs = [VR_D_THETA0, VR_D_THETA1S, VR_D_THETA1C, VR_D_THETA0TR];
    assert_eq!(i.get_real(&vrs, &mut y), Status::Ok);
    y
}

#[test]
fn the_start_values_are_the_default_gains_and_limits() {
    let (i, _) = instance();
    assert_eq!(i.model().gains(), DEFAULT_GAINS);
    let l = i.model().limits();
    let d = Limits::default();
    for (a, b) in [
        (l.theta0, d.theta0),
        (l.theta1s, d.theta1s),
        (l.theta1c, d.theta1c),
        (l.theta0tr, d.theta0tr),
    ] {
        assert!((a - b).abs() < 1e-15, "{a} vs {b}");
    }
}

#[test]
fn references_are_captured_at_the_first_step_and_the_outputs_are_the_laws() {
    let (mut i, _) = instance();
    assert_eq!(i.setup_experiment(0.0, None), Status::Ok);
    assert_eq!(i.enter_initialization_mode(), Status::Ok);
    let vrs = [VR_THETA, VR_PHI, VR_PSI, VR_H, VR_Q];
    assert_eq!(
        i.set_real(&vrs, &[0.05, -0.02, 1.0, 100.0, 0.0]),
        Status::Ok
    );
    assert_eq!(i.exit_initialization_mode(), Status::Ok);
    // Before the first step the references follow the inputs: no attitude error.
    assert_eq!(outputs(&mut i), [0.0; 4]);
    assert_eq!(i.do_step(0.0, 0.01), Status::Ok);
    // Captured: 0.01 rad nose up more gives d_theta1s = -K_theta 0.01.
    assert_eq!(i.set_real(&[VR_THETA], &[0.06]), Status::Ok);
    let y = outputs(&mut i);
    assert!((y[1] + DEFAULT_GAINS.k_theta * 0.01).abs() < 1e-12, "{y:?}");
    assert_eq!([y[0], y[2], y[3]], [0.0; 3]);
    // One step of the error integrates it.
    assert_eq!(i.do_step(0.01, 0.01), Status::Ok);
    let y = outputs(&mut i);
    let want = -(DEFAULT_GAINS.k_theta * 0.01 + DEFAULT_GAINS.ki_theta * 0.01 * 0.01);
    assert!((y[1] - want).abs() < 1e-12, "{y:?}");
}

#[test]
fn the_altitude_hold_damps_with_the_climb_rate_input_not_v_t_sin_gamma() {
    let (mut i, _) = instance();
    assert_eq!(i.enter_initialization_mode(), Status::Ok);
    assert_eq!(i.exit_initialization_mode(), Status::Ok);
    assert_eq!(i.do_step(0.0, 0.01), Status::Ok); // references captured at h = 0
                                                  // Climbing at 2 m/s: d_theta0 = -K_hdot h_dot.
    assert_eq!(i.set_real(&[VR_H_DOT], &[2.0]), Status::Ok);
    let y = outputs(&mut i);
    assert!((y[0] + DEFAULT_GAINS.k_hdot * 2.0).abs() < 1e-15, "{y:?}");
    // The airspeed and flight-path angle (hover: gamma of a tiny ground speed) change nothing.
    assert_eq!(i.set_real(&[VR_V_T, VR_GAMMA], &[3.0, -1.5]), Status::Ok);
    assert_eq!(outputs(&mut i), y);
}

#[test]
fn explicit_references_and_limits() {
    let (mut i, _) = instance();
    assert_eq!(
        i.set_boolean(&[VR_CAPTURE_REFERENCES], &[false]),
        Status::Ok
    );
    assert_eq!(i.enter_initialization_mode(), Status::Ok);
    assert_eq!(i.set_real(&[VR_H_REF, VR_H], &[100.0, 0.0]), Status::Ok);
    assert_eq!(i.exit_initialization_mode(), Status::Ok);
    // 100 m too low: full collective up, at the limit.
    let y = outputs(&mut i);
    assert!((y[0] - 5f64.to_radians()).abs() < 1e-12, "{y:?}");
    // Tunable: the limit and the reference change during the run.
    assert_eq!(i.set_real(&[VR_LIMIT_THETA0], &[0.01]), Status::Ok);
    assert_eq!(outputs(&mut i)[0], 0.01);
    assert_eq!(i.set_real(&[VR_H_REF], &[0.0]), Status::Ok);
    assert_eq!(outputs(&mut i)[0], 0.0);
    assert_eq!(i.set_boolean(&[VR_ENABLE_ALTITUDE], &[false]), Status::Ok);
}

#[test]
fn bad_values_are_errors_naming_the_variable() {
    let (mut i, log) = instance();
    assert_eq!(i.set_real(&[VR_K_Q], &[-0.1]), Status::Error);
    assert!(last(&log).contains("`K_q` must be >= 0"), "{}", last(&log));
    assert_eq!(i.set_real(&[VR_LIMIT_THETA1S], &[0.0]), Status::Error);
    assert!(
        last(&log).contains("`limit_theta1s` must be > 0"),
        "{}",
        last(&log)
    );
    assert_eq!(i.enter_initialization_mode(), Status::Ok);
    assert_eq!(i.exit_initialization_mode(), Status::Ok);
    assert_eq!(i.set_real(&[VR_P], &[f64::INFINITY]), Status::Error);
    assert!(
        last(&log).contains("input `p` must be finite"),
        "{}",
        last(&log)
    );
    assert_eq!(
        i.set_boolean(&[VR_CAPTURE_REFERENCES], &[false]),
        Status::Error
    );
    assert!(last(&log).contains("fixed parameter"), "{}", last(&log));
    assert_eq!(i.set_real(&[VR_D_THETA0], &[0.0]), Status::Error);
    assert!(last(&log).contains("is an output"), "{}", last(&log));
}

#[test]
fn an_fmu_state_restores_the_integrators_and_the_references() {
    let (mut i, _) = instance();
    assert_eq!(i.enter_initialization_mode(), Status::Ok);
    assert_eq!(i.exit_initialization_mode(), Status::Ok);
    assert_eq!(i.do_step(0.0, 0.01), Status::Ok);
    assert_eq!(i.set_real(&[VR_PHI, VR_PSI], &[0.02, 0.1]), Status::Ok);
    for k in 1..50 {
        assert_eq!(i.do_step(k as f64 * 0.01, 0.01), Status::Ok);
    }
    let snap = i.get_fmu_state().1.unwrap();
    let bytes = fmi_export::core::serialize::to_bytes::<AutopilotModel>(&snap);
    let back = fmi_export::core::serialize::from_bytes::<AutopilotModel>(&bytes).unwrap();
    assert_eq!(back, snap);
    let y = outputs(&mut i);
    let (mut j, _) = instance();
    assert_eq!(j.set_fmu_state(&back), Status::Ok);
    assert_eq!(outputs(&mut j), y);
    assert!(y[2] > 0.0 && y[3] > 0.0, "{y:?}");
}
