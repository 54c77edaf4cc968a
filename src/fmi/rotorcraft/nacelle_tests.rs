//! The tiltrotor's nacelle on the FMU: `nacelle_trim` sets the angle of the initialization trim,
//! the input `d_nacelle` commands the conversion actuator, which moves the nacelle (output
//! `nacelle`) at its rate limit; bad angles and helicopters are refused with the value named;
//! an FMU state holds the actuator's position.

use super::tests::{initialize, last_error, real};
use super::Instance;
use crate::fmi::core::logger::Status;
use crate::fmi::core::logger::{recording, Recorded};
use crate::fmi::core::state_machine::State;
use crate::fmi::rotorcraft::variables::*;

const KNOT: f64 = 1852.0 / 3600.0;
const RATE: f64 = 7.5 * std::f64::consts::PI / 180.0; // aircraft/xv15.toml conversion_rate

fn deg(v: f64) -> f64 {
    v.to_radians()
}

/// The XV-15 (N_V = 6) trimmed level at `kt` with the nacelle at `nacelle_deg`, in StepComplete.
fn xv15(kt: f64, nacelle_deg: f64) -> (Instance, Recorded) {
    let (logger, log) = recording(false);
    let mut i = Instance::new("xv15", None, logger);
    assert_eq!(i.setup_experiment(0.0, None), Status::Ok);
    assert_eq!(
        i.set_string(&[VR_AIRCRAFT], &["xv15".to_string()]),
        Status::Ok
    );
    assert_eq!(i.set_integer(&[VR_N_V], &[6]), Status::Ok);
    assert_eq!(
        i.set_real(
            &[VR_V_TRIM, VR_NACELLE_TRIM],
            &[kt * KNOT, deg(nacelle_deg)]
        ),
        Status::Ok
    );
    initialize(&mut i, &log);
    (i, log)
}

fn steps(i: &mut Instance, h: f64, n: usize) {
    for _ in 0..n {
        let t = i.time();
        assert_eq!(i.do_step(t, h), Status::Ok);
    }
}

#[test]
fn the_trim_is_at_nacelle_trim_and_the_actuator_moves_at_its_rate_limit() {
    let (mut i, _) = xv15(100.0, 60.0);
    let mut converged = [false];
    assert_eq!(
        i.get_boolean(&[VR_TRIM_CONVERGED], &mut converged),
        Status::Ok
    );
    assert!(converged[0]);
    assert!((real(&mut i, VR_NACELLE) - deg(60.0)).abs() < 1e-12);
    // Trimmed: a second of flight without a command leaves the nacelle and the attitude.
    let theta0 = real(&mut i, VR_THETA);
    let thrust_at_60 = real(&mut i, VR_THRUST);
    steps(&mut i, 0.01, 20);
    assert_eq!(real(&mut i, VR_NACELLE), deg(60.0));
    assert!((real(&mut i, VR_THETA) - theta0).abs() < deg(0.05));
    // Command 30 deg forward: 7.5 deg/s, so 2 s to move 15 deg, 4 s for all 30, then it stays.
    assert_eq!(i.set_real(&[VR_D_NACELLE], &[deg(-30.0)]), Status::Ok);
    // Nothing moves at the communication point itself.
    assert_eq!(real(&mut i, VR_NACELLE), deg(60.0));
    steps(&mut i, 0.01, 200);
    let moved = deg(60.0) - real(&mut i, VR_NACELLE);
    assert!(
        (moved - 2.0 * RATE).abs() < 1e-9,
        "moved {} deg in 2 s",
        moved.to_degrees()
    );
    steps(&mut i, 0.01, 300);
    assert!((real(&mut i, VR_NACELLE) - deg(30.0)).abs() < 1e-12);
    // The rotors tilted forward with it: at fixed collective the freestream now flows through
    // the discs (axial inflow), so the blades' angle of attack and the thrust fall, as a
    // proprotor's do until the pilot adds collective.
    assert!(
        real(&mut i, VR_THRUST) < 0.5 * thrust_at_60,
        "{}",
        real(&mut i, VR_THRUST)
    );
}

#[test]
fn the_nacelle_moves_the_same_over_any_communication_step() {
    let (mut a, _) = xv15(100.0, 60.0);
    let (mut b, _) = xv15(100.0, 60.0);
    for i in [&mut a, &mut b] {
        assert_eq!(i.set_real(&[VR_D_NACELLE], &[deg(-20.0)]), Status::Ok);
    }
    steps(&mut a, 0.05, 20);
    steps(&mut b, 0.01, 100);
    assert!((real(&mut a, VR_NACELLE) - real(&mut b, VR_NACELLE)).abs() < 1e-12);
    assert!((real(&mut a, VR_NACELLE) - (deg(60.0) - RATE)).abs() < 1e-9);
}

#[test]
fn bad_nacelle_angles_and_helicopters_are_refused_naming_the_value() {
    // nacelle_trim outside 0..95 deg: rejected at the setter, value kept.
    let (logger, log) = recording(false);
    let mut i = Instance::new("bad", None, logger);
    assert_eq!(i.setup_experiment(0.0, None), Status::Ok);
    assert_eq!(i.set_real(&[VR_NACELLE_TRIM], &[deg(100.0)]), Status::Error);
    let e = last_error(&log);
    assert!(
        e.contains("nacelle_trim") && e.contains("100.000 deg") && e.contains("0..95"),
        "{e}"
    );
    // A helicopter with a nacelle angle: the initialization names the parameter and aircraft.
    assert_eq!(i.set_real(&[VR_NACELLE_TRIM], &[deg(60.0)]), Status::Ok);
    assert_eq!(i.enter_initialization_mode(), Status::Error);
    let e = last_error(&log);
    assert!(
        e.contains("nacelle_trim") && e.contains("no tilting nacelles"),
        "{e}"
    );

    // A command beyond the range: error, the input keeps its value, the run goes on.
    let (mut x, log) = xv15(60.0, 90.0);
    assert_eq!(x.set_real(&[VR_D_NACELLE], &[deg(10.0)]), Status::Error);
    let e = last_error(&log);
    assert!(
        e.contains("d_nacelle") && e.contains("100.000 deg") && e.contains("0..95"),
        "{e}"
    );
    let mut v = [1.0];
    assert_eq!(x.get_real(&[VR_D_NACELLE], &mut v), Status::Ok);
    assert_eq!(v[0], 0.0);
    assert_eq!(x.state(), State::StepComplete);
    steps(&mut x, 0.01, 1);

    // A helicopter's d_nacelle must stay 0.
    let (logger, log) = recording(false);
    let mut h = Instance::new("bo105", None, logger);
    assert_eq!(h.setup_experiment(0.0, None), Status::Ok);
    assert_eq!(h.enter_initialization_mode(), Status::Ok);
    assert!(h.exit_initialization_mode() <= Status::Warning);
    assert_eq!(h.set_real(&[VR_D_NACELLE], &[deg(-5.0)]), Status::Error);
    assert!(
        last_error(&log).contains("no tilting nacelles"),
        "{}",
        last_error(&log)
    );
    assert_eq!(real(&mut h, VR_NACELLE), deg(90.0));
}

#[test]
fn an_fmu_state_holds_the_actuator_position_mid_conversion() {
    let (mut i, _) = xv15(100.0, 60.0);
    assert_eq!(i.set_real(&[VR_D_NACELLE], &[deg(-30.0)]), Status::Ok);
    steps(&mut i, 0.01, 100);
    let (status, saved) = i.get_fmu_state();
    assert_eq!(status, Status::Ok);
    let saved = saved.unwrap();
    let at_save = real(&mut i, VR_NACELLE);
    steps(&mut i, 0.01, 100);
    let (nacelle, theta) = (real(&mut i, VR_NACELLE), real(&mut i, VR_THETA));
    assert_eq!(i.set_fmu_state(&saved), Status::Ok);
    assert_eq!(real(&mut i, VR_NACELLE), at_save);
    steps(&mut i, 0.01, 100);
    assert_eq!(real(&mut i, VR_NACELLE), nacelle);
    assert_eq!(real(&mut i, VR_THETA), theta);
}
