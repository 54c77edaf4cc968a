//! The model through the core, as the C entry points drive it: the free and forced responses
//! against the closed-form solutions, energy conservation without damping, the range checks,
//! FMU states.

use super::*;
use fmi_export::core::instance::Instance;
use fmi_export::core::logger::{recording, Recorded, Status};
use fmi_export::core::serialize::{from_bytes, to_bytes};
use variables::*;

fn running(params: &[(u32, f64)]) -> (Instance<MassSpringDamper>, Recorded) {
    let (logger, log) = recording(false);
    let mut i = Instance::new("msd", None, logger);
    assert_eq!(i.setup_experiment(0.0, None), Status::Ok);
    for &(vr, v) in params {
        assert_eq!(i.set_real(&[vr], &[v]), Status::Ok);
    }
    assert_eq!(i.enter_initialization_mode(), Status::Ok);
    assert_eq!(i.exit_initialization_mode(), Status::Ok);
    (i, log)
}

fn xv(i: &mut Instance<MassSpringDamper>) -> [f64; 2] {
    let mut y = [0.0; 2];
    assert_eq!(i.get_real(&[VR_X, VR_V], &mut y), Status::Ok);
    y
}

/// Steps of `h` from the instance's time, `n` of them, each checked.
fn run(i: &mut Instance<MassSpringDamper>, h: f64, n: usize, mut each: impl FnMut(f64, [f64; 2])) {
    for _ in 0..n {
        let t = i.time();
        assert_eq!(i.do_step(t, h), Status::Ok);
        each(t + h, xv(i));
    }
}

#[test]
fn the_free_response_is_the_underdamped_closed_form() {
    // m = 1, k = (2 pi)^2, c = 0.4: omega_n = 2 pi rad/s, zeta = c / (2 m omega_n).
    let (mut i, _) = running(&[]);
    let (m, k, c, x0) = (1.0, 39.47841760435743_f64, 0.4, 0.1);
    let wn = (k / m).sqrt();
    let zeta = c / (2.0 * m * wn);
    let wd = wn * (1.0 - zeta * zeta).sqrt();
    let exact = |t: f64| {
        let e = (-zeta * wn * t).exp();
        let x = x0 * e * ((wd * t).cos() + zeta * wn / wd * (wd * t).sin());
        let v = -x0 * e * wn * wn / wd * (wd * t).sin();
        [x, v]
    };
    assert_eq!(xv(&mut i), [0.1, 0.0]);
    // 5 s in communication steps of 10 ms (10 RK4 sub-steps each).
    run(&mut i, 0.01, 500, |t, y| {
        let e = exact(t);
        assert!((y[0] - e[0]).abs() < 1e-9, "x({t}) = {} vs {}", y[0], e[0]);
        assert!((y[1] - e[1]).abs() < 1e-8, "v({t}) = {} vs {}", y[1], e[1]);
    });
}

#[test]
fn a_constant_force_settles_at_the_static_deflection_on_its_side() {
    // F = 2 N along +x from rest at x = 0, damping twice critical: x -> F / k > 0.
    let k: f64 = 39.47841760435743;
    let c = 4.0 * k.sqrt();
    let (mut i, _) = running(&[(VR_X0, 0.0), (VR_C, c)]);
    assert_eq!(i.set_real(&[VR_F], &[2.0]), Status::Ok);
    run(&mut i, 0.1, 400, |_, y| {
        assert!(y[0] >= 0.0, "x = {} moves against F", y[0])
    });
    let [x, v] = xv(&mut i);
    assert!((x - 2.0 / k).abs() < 1e-10, "x = {x}, F/k = {}", 2.0 / k);
    assert!(v.abs() < 1e-10, "v = {v}");
}

#[test]
fn without_damping_the_energy_is_conserved() {
    let k = 39.47841760435743;
    let (mut i, _) = running(&[(VR_C, 0.0), (VR_V0, 0.3)]);
    let energy = |[x, v]: [f64; 2]| 0.5 * k * x * x + 0.5 * v * v;
    let e0 = energy([0.1, 0.3]);
    // Communication steps that are not a multiple of the sub-step (7 sub-steps of 0.97 ms).
    run(&mut i, 0.0068, 1500, |t, y| {
        assert!(
            (energy(y) / e0 - 1.0).abs() < 1e-9,
            "E({t}) / E0 = {}",
            energy(y) / e0
        );
    });
}

#[test]
fn a_bad_parameter_is_an_error_naming_it() {
    let (logger, log) = recording(false);
    let mut i: Instance<MassSpringDamper> = Instance::new("msd", None, logger);
    assert_eq!(i.set_real(&[VR_M], &[0.0]), Status::Error);
    assert!(
        log.borrow()
            .last()
            .unwrap()
            .2
            .contains("`m` must be > 0 kg"),
        "{:?}",
        log.borrow()
    );
    assert_eq!(i.set_real(&[VR_K], &[f64::NAN]), Status::Error);
    assert!(
        log.borrow()
            .last()
            .unwrap()
            .2
            .contains("`k` must be finite"),
        "{:?}",
        log.borrow()
    );
}

#[test]
fn a_serialized_state_continues_bit_for_bit() {
    let (mut i, _) = running(&[]);
    assert_eq!(i.set_real(&[VR_F], &[0.5]), Status::Ok);
    run(&mut i, 0.05, 10, |_, _| {});
    let (status, snap) = i.get_fmu_state();
    assert_eq!(status, Status::Ok);
    let bytes = to_bytes::<MassSpringDamper>(&snap.unwrap());
    let back = from_bytes::<MassSpringDamper>(&bytes).unwrap();
    run(&mut i, 0.05, 10, |_, _| {});
    let after = xv(&mut i);
    assert_eq!(i.set_fmu_state(&back), Status::Ok);
    run(&mut i, 0.05, 10, |_, _| {});
    assert_eq!(xv(&mut i), after);
}
