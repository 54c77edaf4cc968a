//! An FMU state of the rotorcraft taken and restored: `RotorcraftModel::snapshot_now` and
//! `RotorcraftModel::restore_from` between the running model and its [`RotorcraftSnapshot`]
//! (whose bytes are the `snapshot` module's).

use super::model::{n_v_error, RotorcraftModel, Run};
use super::snapshot::{RotorcraftSnapshot, RunSnapshot};
use crate::fmi::core::instance::{check_interface_of, state_has_run};
use crate::fmi::core::model::{Context, Failure};
use crate::fmi::core::state_machine::State;
use crate::physics::model::Controls;
use crate::physics::rotor::mbc::BladeMode;

impl RotorcraftModel {
    /// The model's part of an FMU state now.
    pub(crate) fn snapshot_now(&self) -> RotorcraftSnapshot {
        RotorcraftSnapshot {
            params: self.params.clone(),
            inputs: self.inputs,
            trim_converged: self.trim_converged,
            trim_residual: self.trim_residual,
            run: self.run.as_ref().map(|r| RunSnapshot {
                active_n_v: u32::try_from(r.model.mode.n_v()).expect("N_V fits u32"),
                trim_controls: r.trim_controls.to_array(),
                x: r.x.clone(),
                nacelle: r.model.nacelle(),
            }),
        }
    }

    /// Restore an FMU state taken in `state`: the model is rebuilt from the aircraft stored in
    /// the state unless it is the current one (also right after instantiation); its state
    /// length must match.
    pub(crate) fn restore_from(
        &mut self,
        ctx: &Context,
        snap: &RotorcraftSnapshot,
        state: State,
    ) -> Result<(), Failure> {
        let run = match &snap.run {
            None => None,
            Some(r) => {
                let n_v = r.active_n_v as usize;
                let same_aircraft = self
                    .run
                    .as_ref()
                    .filter(|_| self.params.aircraft_name() == snap.params.aircraft_name());
                let model = match same_aircraft {
                    Some(current) => {
                        let mut m = current.model.clone();
                        if m.mode.n_v() != n_v {
                            m.set_mode(BladeMode::from_n_v(n_v))
                                .map_err(|e| Failure::error(n_v_error(&e)))?;
                        }
                        m
                    }
                    None => Self::build_model(ctx, snap.params.aircraft_name(), n_v)
                        .map_err(|f| Failure::error(format!("the FMU state: {}", f.message)))?,
                };
                let mut model = model;
                if model.has_nacelles() {
                    model
                        .set_nacelle(r.nacelle)
                        .map_err(|e| Failure::error(format!("the FMU state: {e}")))?;
                }
                if r.x.len() != model.n_states() {
                    return Err(Failure::error(format!(
                        "the FMU state holds {} states, but aircraft \"{}\" has {}",
                        r.x.len(),
                        snap.params.aircraft_name(),
                        model.n_states()
                    )));
                }
                Some(Run {
                    model,
                    x: r.x.clone(),
                    trim_controls: Controls::from_array(r.trim_controls),
                })
            }
        };
        check_interface_of(ctx, state)?;
        if state_has_run(state) && run.is_none() {
            return Err(Failure::error(format!(
                "the FMU state is in state {state:?} but holds no simulation"
            )));
        }
        self.params = snap.params.clone();
        self.inputs = snap.inputs;
        self.trim_converged = snap.trim_converged;
        self.trim_residual = snap.trim_residual;
        self.run = run;
        self.forget_cache();
        self.apply_wind();
        Ok(())
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::fmi::core::serialize::{self, Snapshot, CHECKSUM_BYTES as CHECKSUM};
    use crate::fmi::rotorcraft::parameters::Parameters;
    use crate::fmi::rotorcraft::snapshot::FORMAT_VERSION;

    fn sample() -> Snapshot<RotorcraftSnapshot> {
        Snapshot {
            state: State::StepComplete,
            time: 5.0,
            last_successful_time: 5.0,
            terminated: false,
            model: RotorcraftSnapshot {
                params: Parameters::default(),
                inputs: [0.01, -0.02, 0.0, 0.03, -5.0, 2.5, 0.5, -0.1],
                trim_converged: true,
                trim_residual: 1e-9,
                run: Some(RunSnapshot {
                    active_n_v: 10,
                    trim_controls: [0.2, -0.03, 0.01, 0.1],
                    x: (0..36).map(|i| i as f64 * 0.5).collect(),
                    nacelle: 1.2,
                }),
            },
        }
    }

    fn to_bytes(s: &Snapshot<RotorcraftSnapshot>) -> Vec<u8> {
        serialize::to_bytes::<RotorcraftModel>(s)
    }

    fn from_bytes(b: &[u8]) -> Result<Snapshot<RotorcraftSnapshot>, String> {
        serialize::from_bytes::<RotorcraftModel>(b)
    }

    #[test]
    fn round_trip() {
        let s = sample();
        assert_eq!(from_bytes(&to_bytes(&s)).unwrap(), s);
        let mut before_init = sample();
        before_init.model.run = None;
        before_init.state = State::Instantiated;
        assert_eq!(from_bytes(&to_bytes(&before_init)).unwrap(), before_init);
    }

    /// `b` with its checksum made to match again (a forged state).
    fn resealed(mut b: Vec<u8>) -> Vec<u8> {
        let n = b.len() - CHECKSUM;
        let crc = crc32fast::hash(&b[..n]);
        b[n..].copy_from_slice(&crc.to_le_bytes());
        b
    }

    #[test]
    fn every_single_bit_flip_is_caught_by_the_checksum() {
        let good = to_bytes(&sample());
        for i in 0..good.len() * 8 {
            let mut b = good.clone();
            b[i / 8] ^= 1 << (i % 8);
            assert!(from_bytes(&b).is_err(), "bit {i} flipped and accepted");
        }
        let mut b = good.clone();
        b[40] ^= 0x10;
        let e = from_bytes(&b).unwrap_err();
        assert!(e.contains("damaged: checksum"), "{e}");
    }

    #[test]
    fn damaged_bytes_are_rejected_with_the_reason() {
        let good = to_bytes(&sample());
        let err = |b: &[u8]| from_bytes(b).unwrap_err();
        assert!(err(&good[..good.len() - 1]).contains("bytes"));
        assert!(err(&[]).contains("magic"));
        let mut b = good.clone();
        b[0] = b'X';
        assert!(err(&b).contains("magic"));
        let mut b = good.clone();
        b[8] = 99;
        assert!(err(&b).contains("version 99"));
        let mut b = good.clone();
        let g = 24; // first GUID byte: magic 8, version 4, length 8, GUID length 4
        b[g] = if b[g] == b'0' { b'1' } else { b'0' };
        assert!(err(&b).contains("checksum"));
        assert!(err(&resealed(b)).contains("GUID"));
        // The last state entry (before the nacelle angle) and the nacelle angle, each NaN.
        let mut b = good.clone();
        let last = b.len() - CHECKSUM - 16;
        b[last..last + 8].copy_from_slice(&f64::NAN.to_le_bytes());
        let b = resealed(b);
        assert!(
            err(&b).contains("state entry 35 is not finite"),
            "{}",
            err(&b)
        );
        let mut b = good.clone();
        let nacelle = b.len() - CHECKSUM - 8;
        b[nacelle..nacelle + 8].copy_from_slice(&f64::NAN.to_le_bytes());
        let b = resealed(b);
        assert!(
            err(&b).contains("nacelle angle is not finite"),
            "{}",
            err(&b)
        );
        let mut b = good.clone();
        b.push(0);
        assert!(err(&b).contains("bytes"));
        // The header's length itself damaged: the length check, not an out-of-range read.
        let mut b = good.clone();
        b[12..20].copy_from_slice(&u64::MAX.to_le_bytes());
        assert!(err(&b).contains("header says"));
        // A state of format 1 (no checksum) names both versions.
        let mut b = good.clone();
        b[8..12].copy_from_slice(&1u32.to_le_bytes());
        assert!(
            err(&b).contains(&format!(
                "version 1, this FMU reads version {FORMAT_VERSION}"
            )),
            "{}",
            err(&b)
        );
        // A parameter out of range is caught by the checks of fmi2SetXXX.
        let mut bad = sample();
        bad.model.params.step_size_internal = 1e-7;
        assert!(
            err(&to_bytes(&bad)).contains("step_size_internal"),
            "{}",
            err(&to_bytes(&bad))
        );
    }
}
