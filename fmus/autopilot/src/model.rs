//! The Autopilot FMU's model: the inputs are the rotorcraft's measured outputs, the outputs the
//! control increments of [`rotorcraft::control::autopilot`], the gains, limits, references and
//! enables its parameters.
//!
//! Timing (a sampled controller with direct feedthrough): the outputs at a communication point
//! are the laws at the inputs set there and the integrators so far; fmi2DoStep from t to t + h
//! advances the integrators over h with the inputs of t held (conditional integration). With
//! `capture_references` the references are the inputs at the first fmi2DoStep; until then they
//! follow the inputs (only the rate damping acts).

use fmi_export::core::instance::check_interface_of;
use fmi_export::core::model::{Context, Failure, FmuModel};
use fmi_export::core::serialize::{Reader, Writer};
use fmi_export::core::simple::{self, Store};
use fmi_export::core::state_machine::State;
use fmi_export::core::table::{VariableInfo, VariableType};
use fmi_export::core::value::Value;
use rotorcraft::control::autopilot::{
    Autopilot, Enables, Gains, Increments, Limits, Measurements, References,
};

use crate::variables::{self, Var, VARIABLES};

/// The Autopilot FMU's model.
#[derive(Debug, Clone, PartialEq)]
pub struct AutopilotModel {
    store: Store,
    /// The references captured at the first step (`capture_references`).
    captured: Option<References>,
    laws: Autopilot,
}

/// Its part of an FMU state.
pub type AutopilotSnapshot = AutopilotModel;

/// The range checks of a parameter value (the type and finiteness are checked before): gains
/// >= 0 (the signs are in the laws), limits > 0.
fn check_range(info: &VariableInfo, value: &Value) -> Result<(), String> {
    let Value::Real(v) = value else {
        return Ok(());
    };
    let name = info.name;
    if name.starts_with("limit_") && *v <= 0.0 {
        return Err(format!("`{name}` must be > 0 rad, got {v}"));
    }
    if (name.starts_with("K_") || name.starts_with("Ki_")) && *v < 0.0 {
        return Err(format!(
            "`{name}` must be >= 0 (the signs of the loops are in the laws), got {v}"
        ));
    }
    Ok(())
}

impl AutopilotModel {
    fn real(&self, v: Var) -> f64 {
        self.store.real(v as usize)
    }

    fn flag(&self, v: Var) -> bool {
        self.store.boolean(v as usize)
    }

    /// The measurements of the current inputs.
    pub fn measurements(&self) -> Measurements {
        Measurements {
            p: self.real(Var::P),
            q: self.real(Var::Q),
            r: self.real(Var::R),
            phi: self.real(Var::Phi),
            theta: self.real(Var::Theta),
            psi: self.real(Var::Psi),
            h: self.real(Var::H),
            h_dot: self.real(Var::HDot),
        }
    }

    /// The gains of the parameters.
    pub fn gains(&self) -> Gains {
        Gains {
            k_p: self.real(Var::KP),
            k_q: self.real(Var::KQ),
            k_r: self.real(Var::KR),
            k_phi: self.real(Var::KPhi),
            k_theta: self.real(Var::KTheta),
            k_psi: self.real(Var::KPsi),
            ki_phi: self.real(Var::KiPhi),
            ki_theta: self.real(Var::KiTheta),
            ki_psi: self.real(Var::KiPsi),
            k_h: self.real(Var::KH),
            k_hdot: self.real(Var::KHdot),
            ki_h: self.real(Var::KiH),
        }
    }

    /// The output limits of the parameters.
    pub fn limits(&self) -> Limits {
        Limits {
            theta0: self.real(Var::LimitTheta0),
            theta1s: self.real(Var::LimitTheta1s),
            theta1c: self.real(Var::LimitTheta1c),
            theta0tr: self.real(Var::LimitTheta0tr),
        }
    }

    fn enables(&self) -> Enables {
        Enables {
            attitude: self.flag(Var::EnableAttitude),
            heading: self.flag(Var::EnableHeading),
            altitude: self.flag(Var::EnableAltitude),
        }
    }

    /// The references now: captured, the inputs until the capture, or the parameters.
    fn references(&self) -> References {
        if self.flag(Var::CaptureReferences) {
            self.captured
                .unwrap_or_else(|| References::hold(&self.measurements()))
        } else {
            References {
                phi: self.real(Var::PhiRef),
                theta: self.real(Var::ThetaRef),
                psi: self.real(Var::PsiRef),
                h: self.real(Var::HRef),
            }
        }
    }

    /// The output `var` now (the laws at the current inputs and integrators).
    fn output(&self, var: Var) -> f64 {
        let y = self.increments();
        match var {
            Var::DTheta0 => y[0],
            Var::DTheta1s => y[1],
            Var::DTheta1c => y[2],
            Var::DTheta0tr => y[3],
            // Exhaustive: a variable added to the XML does not compile until it is served.
            Var::CaptureReferences
            | Var::PhiRef
            | Var::ThetaRef
            | Var::PsiRef
            | Var::HRef
            | Var::KP
            | Var::KQ
            | Var::KR
            | Var::KPhi
            | Var::KTheta
            | Var::KPsi
            | Var::KiPhi
            | Var::KiTheta
            | Var::KiPsi
            | Var::KH
            | Var::KHdot
            | Var::KiH
            | Var::LimitTheta0
            | Var::LimitTheta1s
            | Var::LimitTheta1c
            | Var::LimitTheta0tr
            | Var::EnableAttitude
            | Var::EnableHeading
            | Var::EnableAltitude => {
                unreachable!("parameters are stored")
            }
            Var::P
            | Var::Q
            | Var::R
            | Var::Phi
            | Var::Theta
            | Var::Psi
            | Var::H
            | Var::VT
            | Var::Gamma
            | Var::U
            | Var::V
            | Var::XN
            | Var::YE
            | Var::HDot => {
                unreachable!("inputs are stored")
            }
        }
    }

    /// The control increments now.
    fn increments(&self) -> Increments {
        self.laws.outputs(
            &self.measurements(),
            &self.references(),
            &self.gains(),
            &self.limits(),
            &self.enables(),
        )
    }
}

impl FmuModel for AutopilotModel {
    const GUID: &'static str = variables::GUID;
    const MODEL_IDENTIFIER: &'static str = variables::MODEL_IDENTIFIER;
    const LOG_CATEGORIES: &'static [(&'static str, &'static str)] = variables::LOG_CATEGORIES;
    const STATE_FORMAT: u32 = 1;

    type Snapshot = AutopilotSnapshot;
    type Saved = Store;

    fn new(_ctx: &Context) -> AutopilotModel {
        AutopilotModel {
            store: Store::new(VARIABLES),
            captured: None,
            laws: Autopilot::default(),
        }
    }

    fn reset(&mut self, ctx: &Context) {
        *self = AutopilotModel::new(ctx);
    }

    fn info(&self, vr: u32) -> Option<(&'static str, VariableType)> {
        simple::info(VARIABLES, vr)
    }

    fn get(&mut self, _ctx: &mut Context, vr: u32) -> Result<Value, Failure> {
        self.store
            .get_or_output(vr, |vr| self.output(Var::of(vr).expect("in the table")))
    }

    fn set(&mut self, ctx: &mut Context, vr: u32, value: Value) -> Result<(), Failure> {
        self.store.set_checked(ctx, vr, value, check_range)
    }

    fn save(&self) -> Store {
        self.store.clone()
    }

    fn restore_saved(&mut self, saved: Store) {
        self.store = saved;
    }

    fn enter_initialization_mode(&mut self, _ctx: &mut Context) -> Result<(), Failure> {
        Ok(())
    }

    fn exit_initialization_mode(&mut self, _ctx: &mut Context) -> Result<Option<String>, Failure> {
        self.laws = Autopilot::default();
        self.captured = None;
        Ok(None)
    }

    fn do_step(&mut self, _ctx: &mut Context, _t: f64, h: f64) -> Result<(), Failure> {
        let m = self.measurements();
        if self.flag(Var::CaptureReferences) && self.captured.is_none() {
            self.captured = Some(References::hold(&m));
        }
        let (r, g, l, en) = (
            self.references(),
            self.gains(),
            self.limits(),
            self.enables(),
        );
        self.laws.step(&m, &r, &g, &l, &en, h);
        Ok(())
    }

    fn snapshot(&self, _ctx: &Context) -> AutopilotSnapshot {
        self.clone()
    }

    fn restore(
        &mut self,
        ctx: &Context,
        snapshot: &AutopilotSnapshot,
        state: State,
    ) -> Result<(), Failure> {
        check_interface_of(ctx, state)?;
        *self = snapshot.clone();
        Ok(())
    }

    fn write_snapshot(s: &AutopilotSnapshot, w: &mut Writer) {
        s.store.write(w);
        match &s.captured {
            None => w.u8(0),
            Some(r) => {
                w.u8(1);
                w.f64s(&[r.phi, r.theta, r.psi, r.h]);
            }
        }
        w.f64s(&s.laws.integrals);
    }

    fn read_snapshot(r: &mut Reader<'_>) -> Result<AutopilotSnapshot, String> {
        let store = Store::read(VARIABLES, r, check_range)?;
        let four = |r: &mut Reader<'_>, what: &str| -> Result<[f64; 4], String> {
            let n = r.u32(what)?;
            if n != 4 {
                return Err(format!("{what}: {n} values, expected 4"));
            }
            let mut a = [0.0; 4];
            for v in &mut a {
                *v = r.f64(what)?;
            }
            Ok(a)
        };
        let captured = if r.bool("the capture flag")? {
            let a = four(r, "the references")?;
            Some(References {
                phi: a[0],
                theta: a[1],
                psi: a[2],
                h: a[3],
            })
        } else {
            None
        };
        let integrals = four(r, "the integrals")?;
        Ok(AutopilotModel {
            store,
            captured,
            laws: Autopilot { integrals },
        })
    }
}

#[cfg(test)]
mod tests;
