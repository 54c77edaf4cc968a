//! Outputs y = g(x, u) (DESIGN.md 3.6): air data, flight path, accelerometer, rotor outputs.

mod common;

use common::{deg, hover_collective};
use rotorcraft::physics::frames::Vec3;
use rotorcraft::physics::model::body_index;
use rotorcraft::{Controls, Model};

#[test]
fn accelerometer_reads_minus_g_in_a_balanced_hover() {
    for ac in ["bo105", "aw09"] {
        let model = Model::load(ac, 10).unwrap();
        let (u, x) = hover_collective(&model, deg(8.0));
        let y = model.outputs(&x, &u);
        // Thrust = weight along the (slightly tilted) shaft: a_z = -g cos(tilt) within the
        // secant tolerance; a_x = +g sin(tilt) from the forward shaft tilt.
        let tilt = model.config.main_rotor[0].shaft_tilt_forward;
        assert!(
            (y.specific_force.z + model.gravity * tilt.cos()).abs() < 0.02 * model.gravity,
            "{ac}: a_z {}",
            y.specific_force.z
        );
        assert!(y.specific_force.x > 0.0);
        assert!((y.thrust - model.body.mass * model.gravity).abs() < 0.01 * y.thrust);
        assert!(y.power > 0.0 && y.torque > 0.0 && y.tail_thrust > 0.0);
        assert!(
            y.rotors[0].beta0 > deg(1.0) && y.rotors[0].beta0 < deg(5.0),
            "{ac}: coning {}",
            y.rotors[0].beta0
        );
        assert_eq!(y.controls, u);
    }
}

#[test]
fn air_data_and_flight_path_signs() {
    let model = Model::load("bo105", 8).unwrap();
    let u = Controls::default();
    // Level attitude, climbing at 5 m/s while flying forward at 30 m/s: w < 0.
    let x = model.initial_state(Vec3::new(30.0, 4.0, -5.0), 1000.0);
    let y = model.outputs(&x, &u);
    assert!((y.airspeed - (30.0f64 * 30.0 + 16.0 + 25.0).sqrt()).abs() < 1e-12);
    assert!(y.alpha < 0.0 && (y.alpha - (-5.0f64).atan2(30.0)).abs() < 1e-12);
    assert!(y.beta > 0.0);
    assert!(y.gamma > 0.0 && (y.gamma - (5.0f64).atan2((900.0f64 + 16.0).sqrt())).abs() < 1e-12);
    assert!((y.altitude - 1000.0).abs() < 1e-12);
    // Nose 10 deg up while moving horizontally: alpha = -10 deg, gamma = 0.
    let mut x = model.initial_state(Vec3::zeros(), 0.0);
    let th = deg(10.0);
    x[body_index::THETA] = th;
    x[body_index::U] = 30.0 * th.cos();
    x[body_index::W] = 30.0 * th.sin();
    let y = model.outputs(&x, &u);
    assert!((y.alpha - th).abs() < 1e-12, "alpha {}", y.alpha);
    assert!(y.gamma.abs() < 1e-12, "gamma {}", y.gamma);
}

#[test]
fn state_names_follow_the_documented_layout() {
    let model = Model::load("bo105", 0).unwrap();
    let names = model.state_names();
    assert_eq!(names.len(), model.n_states());
    assert_eq!(
        &names[..12],
        &["u", "v", "w", "p", "q", "r", "phi", "theta", "psi", "x_N", "y_E", "z_D"]
    );
    assert_eq!(
        &names[12..],
        &[
            "main.beta0",
            "main.beta1s",
            "main.beta1c",
            "main.betad",
            "main.beta0_dot",
            "main.beta1s_dot",
            "main.beta1c_dot",
            "main.betad_dot",
            "main.lambda0",
            "main.lambda1s",
            "main.lambda1c",
            "main.psi_r"
        ]
    );
    assert_eq!(Model::load("aw09", 0).unwrap().n_states(), 12 + 2 * 5 + 4);
}

#[test]
fn f_is_pure() {
    let model = Model::load("aw09", 0).unwrap();
    let mut x = model.initial_state(Vec3::new(40.0, 0.0, 0.0), 300.0);
    x[model.slots[0].azimuth] = 1.234;
    let u = Controls {
        theta0: deg(14.0),
        theta1s: deg(-3.0),
        theta1c: deg(1.0),
        theta0tr: deg(7.0),
    };
    let a = model.derivatives(&x, &u);
    let _ = model.derivatives(
        &model.initial_state(Vec3::zeros(), 0.0),
        &Controls::default(),
    );
    assert_eq!(a, model.derivatives(&x, &u));
    assert_eq!(a, model.clone().derivatives(&x, &u));
}

#[test]
fn an_unvalidated_singular_inertia_is_an_error_not_a_panic() {
    let mut cfg = rotorcraft::physics::config::load_aircraft("bo105").unwrap();
    cfg.mass.iyy = 0.0;
    let err = Model::new(&cfg, rotorcraft::BladeMode::Real)
        .unwrap_err()
        .to_string();
    assert!(err.contains("bo105") && err.contains("inertia"), "{err}");
    assert!(Model::load("no-such-aircraft", 8)
        .unwrap_err()
        .to_string()
        .contains("unknown aircraft"));
}

#[test]
fn checked_derivatives_name_bad_inputs_and_results() {
    let model = Model::load("bo105", 8).unwrap();
    let x = model.initial_state(Vec3::new(20.0, 0.0, 0.0), 0.0);
    let u = Controls {
        theta0: deg(14.0),
        ..Default::default()
    };
    assert_eq!(
        model.checked_derivatives(&x, &u).unwrap(),
        model.derivatives(&x, &u)
    );
    let bad = Controls {
        theta1s: f64::NAN,
        ..u
    };
    let err = model.checked_derivatives(&x, &bad).unwrap_err().to_string();
    assert!(
        err.contains("theta1s") && err.contains("not finite"),
        "{err}"
    );
    let err = model
        .checked_derivatives(&x[..5], &u)
        .unwrap_err()
        .to_string();
    assert!(err.contains("5 entries"), "{err}");
}
