//! Physics of the main rotor: momentum-theory limits, flap frequency, signs of the controls and
//! of the rate damping, inflow skew, torque reaction (DESIGN.md 3.2, 3.4).

mod common;

use common::{
    deg, hover_collective, rotor_only_derivatives, rotor_residual, settle_rotor, settle_step,
};
use nalgebra::DMatrix;
use rotorcraft::physics::config::load_aircraft;
use rotorcraft::physics::frames::Vec3;
use rotorcraft::physics::model::body_index;
use rotorcraft::{BladeMode, Controls, Model};
use std::f64::consts::PI;

fn virtual_model(ac: &str) -> Model {
    let n = load_aircraft(ac).unwrap().main_rotor[0].blades;
    Model::load(ac, 2 * n).unwrap()
}

#[test]
fn hover_inflow_is_momentum_theory() {
    for ac in ["bo105", "aw09"] {
        for model in [virtual_model(ac), Model::load(ac, 0).unwrap()] {
            let (u, x) = hover_collective(&model, deg(8.0));
            let y = model.outputs(&x, &u);
            let r = &model.rotors[0];
            let omega_r = r.omega * r.radius;
            let ct = y.thrust / (1.225 * PI * r.radius.powi(2) * omega_r * omega_r);
            let lambda0 = x[model.slots[0].inflow];
            let momentum = (ct / 2.0).sqrt();
            assert!(
                (lambda0 - momentum).abs() < 0.01 * momentum,
                "{ac} {:?}: lambda0 {lambda0} vs sqrt(C_T/2) {momentum}",
                model.mode
            );
            // Axisymmetric hover: no harmonic inflow.
            assert!(
                x[model.slots[0].inflow + 1].abs() < 1e-3 * lambda0
                    && x[model.slots[0].inflow + 2].abs() < 1e-3 * lambda0
            );
        }
    }
}

#[test]
fn hover_thrust_and_power_match_blade_element_momentum_theory() {
    // Bo105 data as given (root cutout 0, no tip loss), profile drag reduced to its constant term
    // so that the closed form C_P = lambda C_T + sigma d0 / 8 applies.
    let mut cfg = load_aircraft("bo105").unwrap();
    cfg.main_rotor[0].drag_d1 = 0.0;
    cfg.main_rotor[0].drag_d2 = 0.0;
    let model = Model::new(&cfg, BladeMode::Virtual(8)).unwrap();
    let r = &model.rotors[0];
    let (a, sigma, tw) = (
        cfg.main_rotor[0].lift_slope,
        r.solidity,
        cfg.main_rotor[0].twist,
    );
    for theta0 in [deg(8.0), deg(12.0), deg(15.0)] {
        let u = Controls {
            theta0,
            ..Default::default()
        };
        let x = settle_rotor(
            &model,
            &model.initial_state(Vec3::zeros(), 0.0),
            &u,
            1.5,
            0.002,
        );
        assert!(rotor_residual(&model, &x, &u) < 1e-6);
        let y = model.outputs(&x, &u);
        let omega_r = r.omega * r.radius;
        let norm = 1.225 * PI * r.radius.powi(2) * omega_r * omega_r;
        // Closed forms with uniform inflow lambda = sqrt(C_T / 2).
        let k = 0.5 * a * sigma;
        // C_T = k (theta0/3 + tw/4 - lambda/2), lambda = sqrt(C_T/2): solve the quadratic in lambda.
        let c = k * (theta0 / 3.0 + tw / 4.0);
        let lambda = (-(k / 2.0) + ((k / 2.0).powi(2) + 8.0 * c).sqrt()) / 4.0;
        let ct = 2.0 * lambda * lambda;
        let cp = lambda * ct + sigma * cfg.main_rotor[0].drag_d0 / 8.0;
        let thrust = ct * norm;
        let power = cp * norm * omega_r;
        let main_power = y.rotors[0].power;
        assert!(
            (y.thrust - thrust).abs() < 0.03 * thrust,
            "theta0 {theta0}: thrust {} vs BEMT {thrust}",
            y.thrust
        );
        assert!(
            (main_power - power).abs() < 0.03 * power,
            "theta0 {theta0}: power {main_power} vs BEMT {power}"
        );
    }
}

#[test]
fn published_bo105_hover_collective_is_reproduced() {
    // NASA CR-3144 (2096 kg): collective about 14.3 deg. Ours at 2200 kg with the body fixed level.
    let model = virtual_model("bo105");
    let (u, _) = hover_collective(&model, deg(8.0));
    let theta0 = u.theta0.to_degrees();
    assert!((theta0 - 14.3).abs() < 1.5, "hover collective {theta0} deg");
}

/// Jacobian of the flap states (b, b_dot) of rotor 0 by central differences, body fixed.
fn flap_jacobian(model: &Model, x: &[f64], u: &Controls) -> DMatrix<f64> {
    let s = model.slots[0];
    let n = 2 * s.blades;
    let mut j = DMatrix::zeros(n, n);
    for c in 0..n {
        let h = 1e-6;
        let (mut xp, mut xm) = (x.to_vec(), x.to_vec());
        xp[s.flap + c] += h;
        xm[s.flap + c] -= h;
        let dp = rotor_only_derivatives(model, &xp, u);
        let dm = rotor_only_derivatives(model, &xm, u);
        for r in 0..n {
            j[(r, c)] = (dp[s.flap + r] - dm[s.flap + r]) / (2.0 * h);
        }
    }
    j
}

#[test]
fn flap_frequency_in_vacuum_is_lambda_beta_omega() {
    for (ac, expected_ratio) in [("bo105", 1.117), ("aw09", 1.07)] {
        let mut model = Model::load(ac, 0).unwrap();
        model.rotors[0].set_aerodynamics(false);
        let ratio = model.rotors[0].flap_frequency_ratio();
        assert!(
            (ratio - expected_ratio).abs() < 0.005,
            "{ac}: lambda_beta {ratio}"
        );
        let omega = model.rotors[0].omega;

        // Real blades: pluck blade 1 alone and time its oscillation in the rotating frame.
        let s = model.slots[0];
        let n = s.blades;
        let set = rotorcraft::physics::rotor::mbc::BladeSet::real_blades(n, 0.0);
        let mut x = model.initial_state(Vec3::zeros(), 0.0);
        let mut blade = vec![0.0; n];
        blade[0] = deg(1.0);
        let b = &set.m_pinv * nalgebra::DVector::from_vec(blade);
        x[s.flap..s.flap + n].copy_from_slice(b.as_slice());
        let u = Controls::default();
        let dt = rotorcraft::physics::integrator::real_blade_step(&model, 1.0);
        let mut crossings = Vec::new();
        let mut prev = deg(1.0);
        let mut t = 0.0;
        while crossings.len() < 7 {
            x = settle_rotor(&model, &x, &u, dt, dt);
            t += dt;
            let set = rotorcraft::physics::rotor::mbc::BladeSet::real_blades(n, x[s.azimuth]);
            let beta1 = (0..n).map(|j| set.m[(0, j)] * x[s.flap + j]).sum::<f64>();
            if prev > 0.0 && beta1 <= 0.0 || prev < 0.0 && beta1 >= 0.0 {
                crossings.push(t - dt * beta1 / (beta1 - prev));
            }
            prev = beta1;
            assert!(t < 5.0, "no oscillation");
        }
        let period = 2.0 * (crossings[6] - crossings[0]) / 6.0;
        let measured = 2.0 * PI / period / omega;
        assert!(
            (measured - ratio).abs() < 0.005 * ratio,
            "{ac} real blades: {measured} vs {ratio}"
        );

        // Virtual blades: the coning eigenvalue of the multi-blade system is +-i lambda_beta Omega,
        // the cyclic ones (lambda_beta -+ 1) Omega in the non-rotating frame.
        for n_v in [n, 2 * n] {
            model.set_mode(BladeMode::Virtual(n_v)).unwrap();
            assert!(!model.rotors[0].blade.aerodynamics);
            let x = model.initial_state(Vec3::zeros(), 0.0);
            let eig = flap_jacobian(&model, &x, &u).complex_eigenvalues();
            for target in [ratio, ratio - 1.0, ratio + 1.0] {
                let hit = eig.iter().any(|e| {
                    e.re.abs() < 1e-6 * omega
                        && (e.im.abs() - target * omega).abs() < 0.005 * target * omega
                });
                assert!(
                    hit,
                    "{ac} N_V={n_v}: no undamped mode at {target} Omega in {eig:?}"
                );
            }
        }
    }
}

/// Settled hover with controls `u`; returns the state and the main-rotor loads about the CG.
fn settled(model: &Model, x0: &[f64], u: &Controls) -> (Vec<f64>, Vec3, Vec3) {
    let x = settle_rotor(model, x0, u, 1.5, settle_step(model));
    let ev = model.evaluate(&x, u);
    (
        x.clone(),
        ev.main_rotor_loads.force,
        ev.main_rotor_loads.moment,
    )
}

#[test]
fn cyclic_signs() {
    for ac in ["bo105", "aw09"] {
        let model = virtual_model(ac);
        let (trim, x0) = hover_collective(&model, deg(8.0));
        let (_, _, m0) = settled(&model, &x0, &trim);
        let y0 = model.outputs(&x0, &trim);

        // Forward cyclic theta1s < 0: disc tilts forward (beta1c > 0), nose-down moment.
        let fwd = Controls {
            theta1s: deg(-2.0),
            ..trim
        };
        let (x, _, m) = settled(&model, &x0, &fwd);
        let y = model.outputs(&x, &fwd);
        assert!(
            y.rotors[0].beta1c - y0.rotors[0].beta1c > deg(1.0),
            "{ac}: beta1c {}",
            y.rotors[0].beta1c
        );
        assert!(m.y < m0.y, "{ac}: pitch moment {} vs {}", m.y, m0.y);

        // Left cyclic theta1c > 0: disc tilts to port (beta1s > 0), rolling moment to the left.
        let left = Controls {
            theta1c: deg(2.0),
            ..trim
        };
        let (x, _, m) = settled(&model, &x0, &left);
        let y = model.outputs(&x, &left);
        assert!(
            y.rotors[0].beta1s - y0.rotors[0].beta1s > deg(1.0),
            "{ac}: beta1s {}",
            y.rotors[0].beta1s
        );
        assert!(m.x < m0.x, "{ac}: roll moment {} vs {}", m.x, m0.x);

        // More collective, more thrust.
        let up = Controls {
            theta0: trim.theta0 + deg(1.0),
            ..trim
        };
        let (x, _, _) = settled(&model, &x0, &up);
        assert!(model.outputs(&x, &up).thrust > 1.05 * y0.thrust);
    }
}

#[test]
fn body_rates_are_damped_by_the_rotor() {
    for ac in ["bo105", "aw09"] {
        for model in [virtual_model(ac), Model::load(ac, 0).unwrap()] {
            let (trim, x0) = hover_collective(&model, deg(8.0));
            let (_, _, m0) = settled(&model, &x0, &trim);
            for (axis, index) in [(1, body_index::Q), (0, body_index::P)] {
                let mut x = x0.clone();
                x[index] = 0.1;
                let (xs, _, m) = settled(&model, &x, &trim);
                let damping = (m[axis] - m0[axis]) / 0.1;
                // The hub moment itself (about the hub centre) opposes the rate too.
                let hub = model.evaluate(&xs, &trim).rotors[0].hub_moment[axis]
                    - model.evaluate(&x0, &trim).rotors[0].hub_moment[axis];
                assert!(
                    hub < 0.0,
                    "{ac}: hub moment change {hub} for a positive rate about axis {axis}"
                );
                // Quasi-steady centre-spring theory (Padfield ch. 3/4) with dynamic inflow lowering the
                // effective Lock number in hover, gamma* = gamma / (1 + sigma a / (16 lambda0)):
                // tip-path-plane lag 16 q/(gamma* Omega) / sqrt(1 + S*^2), S* = 8 (lambda_beta^2 - 1)/gamma*,
                // hub moment (N/2) K_beta times that tilt.
                let r = &model.rotors[0];
                let cfg = &model.config.main_rotor[0];
                let lambda0 = x0[model.slots[0].inflow];
                let lock = r.lock_number(1.225) * (cfg.tip_loss.powi(4) - cfg.root_cutout.powi(4));
                let lock_eff = lock / (1.0 + r.solidity * cfg.lift_slope / (16.0 * lambda0));
                let stiffness = 8.0 * (r.flap_frequency_ratio().powi(2) - 1.0) / lock_eff;
                let tilt = 16.0 / (lock_eff * r.omega) / (1.0 + stiffness * stiffness).sqrt();
                let theory = -(r.blades as f64 / 2.0) * cfg.flap_spring * tilt;
                let hub_damping = hub / 0.1;
                let tol = if ac == "bo105" { 0.02 } else { 0.05 };
                assert!(
                    (hub_damping / theory - 1.0).abs() < tol,
                    "{ac} {:?} axis {axis}: hub damping {hub_damping:.0} vs theory {theory:.0}",
                    model.mode
                );
                // Hingeless rotors: M_q, L_p of order -1e4 .. -1e5 N m s/rad. Without the gyroscopic
                // terms the moment would be a fraction of this (or of the wrong sign).
                assert!(
                    damping < -5e3,
                    "{ac} {:?}: axis {axis} damping {damping} N m s/rad",
                    model.mode
                );
            }
        }
    }
}

#[test]
fn forward_flight_has_more_inflow_over_the_tail() {
    for ac in ["bo105", "aw09"] {
        let model = virtual_model(ac);
        let u = Controls {
            theta0: deg(12.0),
            theta1s: deg(-4.0),
            theta0tr: deg(5.0),
            ..Default::default()
        };
        let x0 = model.initial_state(Vec3::new(40.0, 0.0, 0.0), 0.0);
        let x = settle_rotor(&model, &x0, &u, 1.5, 0.002);
        let s = model.slots[0];
        assert!(x[s.inflow + 2] > 0.0, "{ac}: lambda1c {}", x[s.inflow + 2]);
        // Thrust-only steady Pitt-Peters: lambda1c = (15 pi / 32) tan(chi / 2) lambda0 (Coleman's
        // skewed-wake gradient); the hub moments add a smaller part.
        let r = &model.rotors[0];
        let hub_velocity =
            r.to_local * (Vec3::new(40.0, 0.0, 0.0) + Vec3::zeros().cross(&r.position));
        let omega_r = r.omega * r.radius;
        let mu = (hub_velocity.x.powi(2) + hub_velocity.y.powi(2)).sqrt() / omega_r;
        let lambda = x[s.inflow] - hub_velocity.z / omega_r;
        let coleman = 15.0 * PI / 32.0 * (0.5 * mu.atan2(lambda)).tan() * x[s.inflow];
        let ratio = x[s.inflow + 2] / coleman;
        assert!(
            (ratio - 1.0).abs() < 0.2,
            "{ac}: lambda1c {} vs skewed-wake estimate {coleman}",
            x[s.inflow + 2]
        );
    }
}

#[test]
fn torque_reaction_yaws_nose_right_and_tail_rotor_opposes_it() {
    for ac in ["bo105", "aw09"] {
        let model = virtual_model(ac);
        let (trim, x) = hover_collective(&model, deg(8.0));
        let ev = model.evaluate(&x, &trim);
        assert!(
            ev.main_rotor_loads.moment.z > 0.0,
            "{ac}: main rotor yaw moment {}",
            ev.main_rotor_loads.moment.z
        );
        assert!(
            ev.tail_rotor_loads.moment.z < 0.0,
            "{ac}: tail rotor yaw moment {}",
            ev.tail_rotor_loads.moment.z
        );
        assert!(ev.tail_rotor_loads.force.y > 0.0);
        // The torque reaction equals the shaft torque (power / Omega), projected on body z.
        let q = ev.rotors[0].torque;
        let tilt = load_aircraft(ac).unwrap().main_rotor[0].shaft_tilt_forward;
        assert!(
            (ev.rotors[0].hub_moment.z - q * tilt.cos()).abs() < 0.02 * q,
            "{ac}: {} vs {q}",
            ev.rotors[0].hub_moment.z
        );
    }
}

#[test]
fn clockwise_rotor_is_the_mirror_image() {
    let cfg = load_aircraft("bo105").unwrap();
    let mut mirrored = cfg.clone();
    mirrored.main_rotor[0].rotation = rotorcraft::physics::config::Rotation::Clockwise;
    let a = Model::new(&cfg, BladeMode::Virtual(8)).unwrap();
    let b = Model::new(&mirrored, BladeMode::Virtual(8)).unwrap();
    let mut x = a.initial_state(Vec3::new(30.0, 3.0, 1.0), 0.0);
    x[body_index::P] = 0.1;
    x[body_index::Q] = 0.05;
    x[body_index::R] = -0.08;
    let s = a.slots[0];
    x[s.flap] = deg(3.0);
    x[s.flap + 2] = deg(1.0);
    let u = Controls {
        theta0: deg(12.0),
        theta1s: deg(-3.0),
        theta1c: deg(1.0),
        ..Default::default()
    };
    // Mirror the flight condition in y: v, p, r change sign.
    let mut xm = x.clone();
    for i in [body_index::V, body_index::P, body_index::R] {
        xm[i] = -xm[i];
    }
    let ra = &a.evaluate(&x, &u).rotors[0];
    let rb = &b.evaluate(&xm, &u).rotors[0];
    let tol = 1e-9 * ra.thrust;
    assert!(
        (ra.hub_force.x - rb.hub_force.x).abs() < tol
            && (ra.hub_force.y + rb.hub_force.y).abs() < tol
    );
    assert!((ra.hub_force.z - rb.hub_force.z).abs() < tol);
    assert!(
        (ra.hub_moment.x + rb.hub_moment.x).abs() < tol
            && (ra.hub_moment.y - rb.hub_moment.y).abs() < tol
    );
    assert!((ra.hub_moment.z + rb.hub_moment.z).abs() < tol);
}

#[test]
fn forward_flight_flaps_the_disc_back_and_towards_the_advancing_side() {
    // Without cyclic, the advancing blade's extra lift flaps the disc back (beta1c < 0), more so at
    // higher speed; coning and the longitudinal inflow gradient tilt it down on the advancing
    // (starboard) side: beta1s < 0 (the "transverse flow" roll to the advancing side).
    for ac in ["bo105", "aw09"] {
        let model = virtual_model(ac);
        let u = Controls {
            theta0: deg(12.0),
            ..Default::default()
        };
        let mut previous_beta1c = 0.0;
        for speed in [20.0, 40.0, 60.0] {
            let x0 = model.initial_state(Vec3::new(speed, 0.0, 0.0), 0.0);
            let x = settle_rotor(&model, &x0, &u, 1.5, 0.002);
            let y = model.outputs(&x, &u);
            let r = &y.rotors[0];
            assert!(
                r.beta1c < previous_beta1c,
                "{ac} at {speed} m/s: beta1c {} deg",
                r.beta1c.to_degrees()
            );
            assert!(
                r.beta1s < 0.0,
                "{ac} at {speed} m/s: beta1s {} deg",
                r.beta1s.to_degrees()
            );
            previous_beta1c = r.beta1c;
        }
    }
}
