//! The FMU's model through the core, as the C entry points drive it: the outputs are the
//! plain-Rust Dryden process of the seed, the checks name the variable, FMU states restore.

use super::*;
use fmi_export::core::instance::Instance;
use fmi_export::core::logger::{Logger, Sink, Status};
use rotorcraft::physics::turbulence::Conditions;
use std::cell::RefCell;
use std::rc::Rc;

use crate::variables::*;

type Log = Rc<RefCell<Vec<String>>>;

fn instance() -> (Instance<TurbulenceModel>, Log) {
    let log: Log = Rc::default();
    let l = log.clone();
    let sink: Sink = Box::new(move |_s, _c, m| l.borrow_mut().push(m.to_string()));
    (
        Instance::new("t", None, Logger::new(Some(sink), false)),
        log,
    )
}

fn running(set: impl FnOnce(&mut Instance<TurbulenceModel>)) -> (Instance<TurbulenceModel>, Log) {
    let (mut i, log) = instance();
    assert_eq!(i.setup_experiment(0.0, None), Status::Ok);
    set(&mut i);
    assert_eq!(i.enter_initialization_mode(), Status::Ok);
    assert_eq!(i.exit_initialization_mode(), Status::Ok);
    (i, log)
}

fn outputs(i: &mut Instance<TurbulenceModel>) -> [f64; 6] {
    let mut y = [0.0; 6];
    let vrs = [VR_WIND_N, VR_WIND_E, VR_WIND_D, VR_U_G, VR_V_G, VR_W_G];
    assert_eq!(i.get_real(&vrs, &mut y), Status::Ok);
    y
}

fn last(log: &Log) -> String {
    log.borrow().last().cloned().unwrap_or_default()
}

#[test]
fn the_outputs_are_the_dryden_process_of_the_seed() {
    let (mut i, _) = running(|i| {
        assert_eq!(i.set_integer(&[VR_SEED], &[7]), Status::Ok);
        let vrs = [VR_V, VR_H, VR_PSI, VR_MEAN_WIND_N];
        assert_eq!(i.set_real(&vrs, &[30.0, 50.0, 0.5, 2.0]), Status::Ok);
    });
    let c = Conditions {
        v: 30.0,
        h: 50.0,
        w20: 15.4333,
        v_min: 5.0,
    };
    let mut d = Dryden::new(7);
    for k in 0..100 {
        let y = outputs(&mut i);
        let g = d.velocities(&c);
        let e = Dryden::earth_wind(g, 0.5, [2.0, 0.0]);
        assert_eq!(y, [e[0], e[1], e[2], g[0], g[1], g[2]], "step {k}");
        assert_eq!(i.do_step(k as f64 * 0.01, 0.01), Status::Ok);
        d.step(&c, 0.01);
    }
    assert!(outputs(&mut i).iter().all(|v| v.abs() > 0.0));
}

#[test]
fn bad_values_are_errors_naming_the_variable() {
    let (mut i, log) = running(|_| {});
    assert_eq!(i.set_real(&[VR_V], &[f64::NAN]), Status::Error);
    assert!(
        last(&log).contains("input `V` must be finite"),
        "{}",
        last(&log)
    );
    assert_eq!(i.set_real(&[VR_W20], &[-1.0]), Status::Error);
    assert!(last(&log).contains("`W20` must be >= 0"), "{}", last(&log));
    assert_eq!(i.set_integer(&[VR_SEED], &[3]), Status::Error, "fixed");
    assert!(
        last(&log).contains("`seed` is a fixed parameter"),
        "{}",
        last(&log)
    );
    assert_eq!(i.set_real(&[VR_WIND_N], &[1.0]), Status::Error);
    assert!(last(&log).contains("is an output"), "{}", last(&log));
    let mut v = [0.0];
    assert_eq!(i.get_real(&[999], &mut v), Status::Error);
    assert!(
        last(&log).contains("unknown value reference 999"),
        "{}",
        last(&log)
    );
    assert_eq!(i.get_real(&[VR_SEED], &mut v), Status::Error);
    assert!(
        last(&log).contains("is a Integer variable"),
        "{}",
        last(&log)
    );
    // V_min must be positive (before initialization).
    let (mut j, log) = instance();
    assert_eq!(j.set_real(&[VR_V_MIN], &[0.0]), Status::Error);
    assert!(last(&log).contains("`V_min` must be > 0"), "{}", last(&log));
    // All or nothing: a rejected value undoes the ones before it.
    assert_eq!(j.set_real(&[VR_W20, VR_V_MIN], &[1.0, -1.0]), Status::Error);
    let mut w = [0.0];
    assert_eq!(j.enter_initialization_mode(), Status::Ok);
    assert_eq!(j.get_real(&[VR_W20], &mut w), Status::Ok);
    assert_eq!(w[0], 15.4333);
    // The calling sequence is the core's.
    let (mut k, log) = instance();
    assert_eq!(k.do_step(0.0, 0.01), Status::Error);
    assert!(last(&log).contains("fmi2DoStep"), "{}", last(&log));
}

#[test]
fn an_fmu_state_restores_the_process_and_its_bytes_round_trip() {
    let (mut i, _) = running(|i| {
        assert_eq!(i.set_real(&[VR_V, VR_H], &[20.0, 30.0]), Status::Ok);
    });
    for k in 0..10 {
        assert_eq!(i.do_step(k as f64 * 0.1, 0.1), Status::Ok);
    }
    let (s, snap) = i.get_fmu_state();
    assert_eq!(s, Status::Ok);
    let snap = snap.unwrap();
    let ahead: Vec<[f64; 6]> = (10..20)
        .map(|k| {
            assert_eq!(i.do_step(k as f64 * 0.1, 0.1), Status::Ok);
            outputs(&mut i)
        })
        .collect();
    let bytes = fmi_export::core::serialize::to_bytes::<TurbulenceModel>(&snap);
    let back = fmi_export::core::serialize::from_bytes::<TurbulenceModel>(&bytes).unwrap();
    assert_eq!(back, snap);
    let (mut j, _) = instance();
    assert_eq!(j.set_fmu_state(&back), Status::Ok);
    for (k, want) in (10..20).zip(&ahead) {
        assert_eq!(j.do_step(k as f64 * 0.1, 0.1), Status::Ok);
        assert_eq!(&outputs(&mut j), want);
    }
    // A damaged state is rejected.
    let mut other = bytes.clone();
    other[24] ^= 1;
    assert!(fmi_export::core::serialize::from_bytes::<TurbulenceModel>(&other).is_err());
}

#[test]
fn reset_returns_to_the_start_values() {
    let (mut i, _) = running(|i| {
        assert_eq!(i.set_real(&[VR_W20], &[3.0]), Status::Ok);
    });
    assert_eq!(i.reset(), Status::Ok);
    assert_eq!(i.enter_initialization_mode(), Status::Ok);
    let mut w = [0.0];
    assert_eq!(i.get_real(&[VR_W20], &mut w), Status::Ok);
    assert_eq!(w[0], 15.4333);
}
