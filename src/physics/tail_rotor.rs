//! Tail rotor: actuator disc with blade-element thrust and uniform momentum inflow, solved
//! inside f by a fixed, deterministic Newton iteration (DESIGN.md 3.5). Quasi-steady: no states.
//!
//! With mu the in-plane and mu_n the through-disc velocity (positive when the hub moves along
//! the thrust axis, i.e. the air flows through the disc in the sense of the induced flow), both
//! divided by Omega R, and lambda = lambda_i + mu_n:
//!   C_T = (a sigma / 2) [theta (1/3 + mu^2/2) - lambda/2],  lambda_i = C_T / (2 sqrt(mu^2 + lambda^2)),
//!   C_Q = sigma d0 / 8 (1 + 4.6 mu^2) + lambda C_T.

use crate::physics::config::TailRotorConfig;
use crate::physics::frames::Vec3;
use std::f64::consts::PI;

#[derive(Debug, Clone)]
pub struct TailRotor {
    pub radius: f64,
    pub omega: f64,
    pub solidity: f64,
    pub lift_slope: f64,
    pub drag_d0: f64,
    /// Hub position in body axes relative to the CG, m.
    pub position: Vec3,
    /// Unit thrust direction in body axes.
    pub thrust_axis: Vec3,
}

/// Tail-rotor loads in body axes.
#[derive(Debug, Clone, Copy)]
pub struct TailRotorOutput {
    /// Thrust along the thrust axis, N.
    pub thrust: f64,
    /// Force on the airframe, body axes, N.
    pub force: Vec3,
    /// Shaft torque, N m.
    pub torque: f64,
    /// Power, W.
    pub power: f64,
    /// Induced inflow ratio.
    pub lambda_i: f64,
}

impl TailRotor {
    pub fn new(cfg: &TailRotorConfig) -> TailRotor {
        TailRotor {
            radius: cfg.radius,
            omega: cfg.omega,
            solidity: cfg.blades as f64 * cfg.chord / (PI * cfg.radius),
            lift_slope: cfg.lift_slope,
            drag_d0: cfg.drag_d0,
            position: Vec3::from(cfg.position),
            thrust_axis: Vec3::from(cfg.thrust_axis),
        }
    }

    /// Loads for collective `theta0` (rad) with the hub moving at `hub_velocity` (body axes,
    /// relative to the air, m/s) in air of density `rho`.
    pub fn evaluate(&self, theta0: f64, hub_velocity: Vec3, rho: f64) -> TailRotorOutput {
        let omega_r = self.omega * self.radius;
        let v_n = hub_velocity.dot(&self.thrust_axis);
        let mu_n = v_n / omega_r;
        let mu = (hub_velocity - self.thrust_axis * v_n).norm() / omega_r;
        let k = 0.5 * self.lift_slope * self.solidity;
        let blade_term = theta0 * (1.0 / 3.0 + 0.5 * mu * mu);
        let c_t = |lambda_i: f64| k * (blade_term - 0.5 * (lambda_i + mu_n));
        // Newton on h(l) = 2 l sqrt(mu^2 + (l + mu_n)^2) - C_T(l), from the hover estimate.
        let ct0 = c_t(0.0);
        let mut l = ct0.signum() * (0.5 * ct0.abs()).sqrt();
        for _ in 0..30 {
            let lam = l + mu_n;
            let root = (mu * mu + lam * lam).sqrt().max(1e-9);
            let h = 2.0 * l * root - c_t(l);
            let dh = 2.0 * root + 2.0 * l * lam / root + 0.5 * k;
            let step = h / dh;
            // Damped: never move more than half the current magnitude plus a small floor.
            let limit = 0.5 * l.abs() + 0.01;
            l -= step.max(-limit).min(limit); // NaN-safe: a NaN step stays NaN and is reported
            if step.abs() < 1e-13 {
                break;
            }
        }
        let ct = c_t(l);
        let area = PI * self.radius * self.radius;
        let thrust = ct * rho * area * omega_r * omega_r;
        let cq = self.solidity * self.drag_d0 / 8.0 * (1.0 + 4.6 * mu * mu) + (l + mu_n) * ct;
        let torque = cq * rho * area * omega_r * omega_r * self.radius;
        TailRotorOutput {
            thrust,
            force: self.thrust_axis * thrust,
            torque,
            power: torque * self.omega,
            lambda_i: l,
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn bo105_tail() -> TailRotor {
        TailRotor {
            radius: 0.95,
            omega: 232.5,
            solidity: 2.0 * 0.18 / (PI * 0.95),
            lift_slope: 5.7,
            drag_d0: 0.008,
            position: Vec3::new(-6.0, 0.0, -1.72),
            thrust_axis: Vec3::y(),
        }
    }

    #[test]
    fn hover_satisfies_momentum_and_blade_element_theory() {
        let tr = bo105_tail();
        let out = tr.evaluate(0.15, Vec3::zeros(), 1.225);
        let omega_r = tr.omega * tr.radius;
        let ct = out.thrust / (1.225 * PI * tr.radius.powi(2) * omega_r * omega_r);
        assert!((out.lambda_i - (ct / 2.0).sqrt()).abs() < 1e-10);
        let k = 0.5 * tr.lift_slope * tr.solidity;
        assert!((ct - k * (0.15 / 3.0 - 0.5 * out.lambda_i)).abs() < 1e-12);
        assert!(out.thrust > 0.0 && out.force.y > 0.0 && out.power > 0.0);
    }

    #[test]
    fn thrust_grows_with_collective_and_drops_when_moving_along_thrust() {
        let tr = bo105_tail();
        let t1 = tr.evaluate(0.1, Vec3::zeros(), 1.225).thrust;
        let t2 = tr.evaluate(0.2, Vec3::zeros(), 1.225).thrust;
        assert!(t2 > t1);
        let moving = tr.evaluate(0.2, Vec3::new(0.0, 10.0, 0.0), 1.225).thrust;
        assert!(moving < t2);
        let negative = tr.evaluate(-0.1, Vec3::zeros(), 1.225);
        assert!(negative.thrust < 0.0 && negative.lambda_i < 0.0);
    }

    #[test]
    fn forward_flight_converges_to_momentum_solution() {
        let tr = bo105_tail();
        let out = tr.evaluate(0.12, Vec3::new(60.0, 0.0, 0.0), 1.225);
        let omega_r = tr.omega * tr.radius;
        let mu = 60.0 / omega_r;
        let ct = out.thrust / (1.225 * PI * tr.radius.powi(2) * omega_r * omega_r);
        let lam = out.lambda_i;
        assert!((lam - ct / (2.0 * (mu * mu + lam * lam).sqrt())).abs() < 1e-10);
    }
}
