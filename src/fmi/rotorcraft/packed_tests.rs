//! The packed configuration: an instance starts at the starts of the description packed in its
//! FMU (the state list's aircraft and N_V), and a Co-Simulation instance of another aircraft or
//! N_V reads every declared state variable without an error.

use super::tests::{real, resources_packed_for};
use super::Instance;
use crate::fmi::core::logger::Status;
use crate::fmi::core::logger::{recording, Recorded};
use crate::fmi::rotorcraft::model::MISMATCH_VALUE;
use crate::fmi::rotorcraft::model_exchange::{DERIVATIVE_VR0, STATE_VR0};
use crate::fmi::rotorcraft::variables::*;
use crate::physics::model::Model;

/// A resources directory whose state list is that of `aircraft` with `n_v`; removed on drop.
struct Resources(std::path::PathBuf);

impl Resources {
    fn packed_for(aircraft: &str, n_v: usize) -> Resources {
        Resources(resources_packed_for("packed", aircraft, n_v))
    }

    fn instance(&self) -> (Instance, Recorded) {
        let (logger, log) = recording(false);
        (Instance::new("packed", Some(self.0.clone()), logger), log)
    }
}

impl Drop for Resources {
    fn drop(&mut self) {
        let _ = std::fs::remove_dir_all(&self.0);
    }
}

/// The aircraft and N_V of an instance in initialization mode (FMI 2.0 has no getters before).
fn flown(i: &mut Instance) -> (String, i32) {
    assert_eq!(i.setup_experiment(0.0, None), Status::Ok);
    assert_eq!(i.enter_initialization_mode(), Status::Ok);
    let mut aircraft = [String::new()];
    assert_eq!(i.get_string(&[VR_AIRCRAFT], &mut aircraft), Status::Ok);
    let mut n_v = [-1];
    assert_eq!(i.get_integer(&[VR_N_V], &mut n_v), Status::Ok);
    (aircraft[0].clone(), n_v[0])
}

#[test]
fn an_instance_starts_at_the_packed_aircraft_and_n_v() {
    let resources = Resources::packed_for("aw09", 0);
    let (mut i, log) = resources.instance();
    assert_eq!(flown(&mut i), ("aw09".to_string(), 0), "{:?}", log.borrow());
    // Reset returns to the packed starts, not the compile-time ones.
    assert_eq!(i.set_integer(&[VR_N_V], &[12]), Status::Ok);
    assert_eq!(i.reset(), Status::Ok);
    assert_eq!(flown(&mut i), ("aw09".to_string(), 0));
}

#[test]
fn every_declared_state_reads_in_a_co_simulation_of_another_configuration() {
    // Declared: bo105 with N_V = 10; flown: the xv15 with N_V = 10 (the body states share
    // their names, the bo105's main-rotor states are not the tiltrotor's).
    let resources = Resources::packed_for("bo105", 10);
    let declared = Model::load("bo105", 10).unwrap().state_names();
    let flown = Model::load("xv15", 10).unwrap().state_names();
    assert!(
        declared.iter().any(|n| !flown.contains(n)),
        "some declared state is not flown"
    );
    let (mut i, log) = resources.instance();
    assert_eq!(i.setup_experiment(0.0, None), Status::Ok);
    assert_eq!(
        i.set_integer(&[VR_AIRCRAFT_TYPE], &[3]),
        Status::Ok,
        "xv15 by aircraft_type"
    );
    assert_eq!(
        i.enter_initialization_mode(),
        Status::Ok,
        "{:?}",
        log.borrow()
    );
    let n = declared.len() as u32;
    let all: Vec<u32> = (STATE_VR0..STATE_VR0 + n)
        .chain(DERIVATIVE_VR0..DERIVATIVE_VR0 + n)
        .collect();
    let mut v = vec![f64::NAN; all.len()];
    assert_eq!(i.get_real(&all, &mut v), Status::Ok, "initialization mode");
    assert!(i.exit_initialization_mode() <= Status::Warning);
    assert_eq!(i.do_step(0.0, 0.01), Status::Ok);
    assert_eq!(i.get_real(&all, &mut v), Status::Ok, "after a step");
    assert!(v.iter().all(|x| x.is_finite()));
    assert_eq!(v[0], real(&mut i, VR_U), "state.u is the model's u");
    for (k, name) in declared.iter().enumerate() {
        if !flown.contains(name) {
            assert_eq!(v[k], MISMATCH_VALUE, "{name}");
        }
    }
    let warnings: Vec<String> = log
        .borrow()
        .iter()
        .filter(|m| m.0 == Status::Warning)
        .map(|m| m.2.clone())
        .collect();
    assert_eq!(warnings.len(), 1, "one warning per instance: {warnings:?}");
    assert!(
        warnings[0].contains("\"bo105\" with N_V = 10") && warnings[0].contains("\"xv15\""),
        "{}",
        warnings[0]
    );
}
