//! The Turbulence FMU's model: parameters `seed`, `W20`, `V_min`, `mean_wind_N`, `mean_wind_E`,
//! inputs `V`, `h`, `psi`, outputs the earth-axis wind and the along-track components.
//!
//! Timing: the process starts from its stationary distribution at fmi2ExitInitializationMode
//! (seeded by `seed`; in initialization mode the outputs are those of that start). fmi2DoStep
//! from t to t + h advances it exactly over h at the inputs V and h held over the step; the
//! outputs at a communication point are the process there, scaled by the intensities at the
//! current h and rotated by the current psi.

use fmi_export::core::instance::{check_interface_of, state_has_run};
use fmi_export::core::model::{Context, Failure, FmuModel};
use fmi_export::core::serialize::{Reader, Writer};
use fmi_export::core::simple::{self, Store};
use fmi_export::core::state_machine::State;
use fmi_export::core::table::{VariableInfo, VariableType};
use fmi_export::core::value::Value;
use rotorcraft::physics::turbulence::{Conditions, Dryden, Noise};

use crate::variables::{self, Var, VARIABLES};

/// The Turbulence FMU's model.
#[derive(Debug, Clone, PartialEq)]
pub struct TurbulenceModel {
    store: Store,
    /// After initialization: the process.
    dryden: Option<Dryden>,
}

/// Its part of an FMU state.
pub type TurbulenceSnapshot = TurbulenceModel;

/// The range checks of a parameter value (the type and finiteness are checked before).
fn check_range(info: &VariableInfo, value: &Value) -> Result<(), String> {
    match (Var::of(info.value_reference), value) {
        (Some(Var::W20), Value::Real(v)) if *v < 0.0 => Err(format!(
            "`W20` must be >= 0 m/s (light 7.7, moderate 15.4, severe 23.2), got {v}"
        )),
        (Some(Var::VMin), Value::Real(v)) if *v <= 0.0 => {
            Err(format!("`V_min` must be > 0 m/s, got {v}"))
        }
        _ => Ok(()),
    }
}

impl TurbulenceModel {
    fn real(&self, v: Var) -> f64 {
        self.store.real(v as usize)
    }

    /// The seed as the generator's (an i32 extended to 64 bits: every value its own stream).
    fn seed(&self) -> u64 {
        i64::from(self.store.integer(Var::Seed as usize)) as u64
    }

    /// The conditions of the current inputs and parameters.
    fn conditions(&self) -> Conditions {
        Conditions {
            v: self.real(Var::V),
            h: self.real(Var::H),
            w20: self.real(Var::W20),
            v_min: self.real(Var::VMin),
        }
    }

    /// An output now (in initialization mode: of the start the seed gives).
    fn output(&self, var: Var) -> f64 {
        let fresh;
        let d = match &self.dryden {
            Some(d) => d,
            None => {
                fresh = Dryden::new(self.seed());
                &fresh
            }
        };
        let g = d.velocities(&self.conditions());
        let mean = [self.real(Var::MeanWindN), self.real(Var::MeanWindE)];
        let e = Dryden::earth_wind(g, self.real(Var::Psi), mean);
        match var {
            Var::WindN => e[0],
            Var::WindE => e[1],
            Var::WindD => e[2],
            Var::UG => g[0],
            Var::VG => g[1],
            Var::WG => g[2],
            Var::Seed | Var::W20 | Var::VMin | Var::MeanWindN | Var::MeanWindE => {
                unreachable!("parameters are stored")
            }
            Var::V | Var::H | Var::Psi => unreachable!("inputs are stored"),
        }
    }
}

impl FmuModel for TurbulenceModel {
    const GUID: &'static str = variables::GUID;
    const MODEL_IDENTIFIER: &'static str = variables::MODEL_IDENTIFIER;
    const LOG_CATEGORIES: &'static [(&'static str, &'static str)] = variables::LOG_CATEGORIES;
    const STATE_FORMAT: u32 = 1;

    type Snapshot = TurbulenceSnapshot;
    type Saved = Store;

    fn new(_ctx: &Context) -> TurbulenceModel {
        TurbulenceModel {
            store: Store::new(VARIABLES),
            dryden: None,
        }
    }

    fn reset(&mut self, ctx: &Context) {
        *self = TurbulenceModel::new(ctx);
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
        self.dryden = Some(Dryden::new(self.seed()));
        Ok(None)
    }

    fn do_step(&mut self, _ctx: &mut Context, _t: f64, h: f64) -> Result<(), Failure> {
        let c = self.conditions();
        self.dryden
            .as_mut()
            .expect("Step Mode has the process")
            .step(&c, h);
        Ok(())
    }

    fn snapshot(&self, _ctx: &Context) -> TurbulenceSnapshot {
        self.clone()
    }

    fn restore(
        &mut self,
        ctx: &Context,
        snapshot: &TurbulenceSnapshot,
        state: State,
    ) -> Result<(), Failure> {
        check_interface_of(ctx, state)?;
        if state_has_run(state) && snapshot.dryden.is_none() {
            return Err(Failure::error(format!(
                "the FMU state is in state {state:?} but holds no turbulence process"
            )));
        }
        *self = snapshot.clone();
        Ok(())
    }

    fn write_snapshot(s: &TurbulenceSnapshot, w: &mut Writer) {
        s.store.write(w);
        match &s.dryden {
            None => w.u8(0),
            Some(d) => {
                w.u8(1);
                w.f64(d.z_u);
                w.f64s(&[d.z_v[0], d.z_v[1], d.z_w[0], d.z_w[1]]);
                d.noise.state().iter().for_each(|v| w.u64(*v));
            }
        }
    }

    fn read_snapshot(r: &mut Reader<'_>) -> Result<TurbulenceSnapshot, String> {
        let store = Store::read(VARIABLES, r, check_range)?;
        let dryden = if r.bool("the process flag")? {
            let z_u = r.f64("z_u")?;
            let n = r.u32("the lateral states")?;
            if n != 4 {
                return Err(format!("{n} lateral states, the process has 4"));
            }
            let z: Vec<f64> = (0..4)
                .map(|i| r.f64(&format!("lateral state {i}")))
                .collect::<Result<_, _>>()?;
            let mut s = [0u64; 4];
            for v in &mut s {
                *v = r.u64("the noise state")?;
            }
            let noise = Noise::from_state(s)
                .ok_or("the noise state is all zero (not a generator state)")?;
            Some(Dryden {
                z_u,
                z_v: [z[0], z[1]],
                z_w: [z[2], z[3]],
                noise,
            })
        } else {
            None
        };
        Ok(TurbulenceModel { store, dryden })
    }
}

#[cfg(test)]
mod tests;
