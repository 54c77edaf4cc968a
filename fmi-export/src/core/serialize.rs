//! FMU states (fmi2GetFMUstate) and their byte format (fmi2SerializeFMUstate), for any model.
//!
//! The bytes hold no pointer: magic `RCFMUSTA`, the model's state format version
//! ([`FmuModel::STATE_FORMAT`], u32), total length (u64), the model GUID, the calling-sequence
//! state (u8), time, last successful time (f64), terminated (u8), then the model's part
//! ([`FmuModel::write_snapshot`]), little endian, strings and vectors length-prefixed (u32);
//! last the CRC-32 (IEEE) of all the bytes before it (u32). [`from_bytes`] checks magic,
//! version, length, checksum, GUID, that every number is finite, and the model's part
//! ([`FmuModel::read_snapshot`]: every parameter valid, as the setters check); what needs the
//! model (its sizes) is checked when the state is set. The checksum catches every damage of up
//! to 32 consecutive bits (any single-bit flip among them); the field checks behind it catch
//! what a forged checksum would let through.

pub use super::bytes::{Reader, Writer};
use super::model::FmuModel;
use super::state_machine::State;

const MAGIC: &[u8; 8] = b"RCFMUSTA";

/// Bytes of the header before the GUID: magic, version, length.
const HEADER: usize = 8 + 4 + 8;
/// Bytes of the checksum trailer.
const CHECKSUM: usize = 4;

/// Everything needed to continue an instance from where it was: the core's part and the
/// model's `S`.
#[derive(Debug, Clone, PartialEq)]
pub struct Snapshot<S> {
    /// The calling-sequence state.
    pub state: State,
    /// The current time (s).
    pub time: f64,
    /// The end of the last successful step (s).
    pub last_successful_time: f64,
    /// Whether the model asked to terminate.
    pub terminated: bool,
    /// The model's part.
    pub model: S,
}

/// The bytes of a snapshot of model `M`.
pub fn to_bytes<M: FmuModel>(s: &Snapshot<M::Snapshot>) -> Vec<u8> {
    let mut w = Writer(Vec::with_capacity(512));
    w.0.extend_from_slice(MAGIC);
    w.u32(M::STATE_FORMAT);
    w.0.extend_from_slice(&0u64.to_le_bytes()); // total length, patched below
    w.bytes(M::GUID.as_bytes());
    w.u8(s.state.code());
    w.f64(s.time);
    w.f64(s.last_successful_time);
    w.u8(u8::from(s.terminated));
    M::write_snapshot(&s.model, &mut w);
    let len = (w.0.len() + CHECKSUM) as u64;
    w.0[12..HEADER].copy_from_slice(&len.to_le_bytes());
    let crc = crc32fast::hash(&w.0);
    w.u32(crc);
    w.0
}

/// The snapshot of model `M` in `bytes`; errors say what is wrong ("not an FMU state of this
/// model", ...).
pub fn from_bytes<M: FmuModel>(bytes: &[u8]) -> Result<Snapshot<M::Snapshot>, String> {
    let mut r = Reader { b: bytes, at: 0 };
    if r.take(8, "the magic number").ok() != Some(&MAGIC[..]) {
        return Err(format!(
            "not a serialized state of the {} FMU (bad magic number)",
            M::MODEL_IDENTIFIER
        ));
    }
    let version = r.u32("the format version")?;
    if version != M::STATE_FORMAT {
        return Err(format!(
            "serialized state format version {version}, this FMU reads version {}",
            M::STATE_FORMAT
        ));
    }
    let len = u64::from_le_bytes(r.array("the length")?);
    if len != bytes.len() as u64 || bytes.len() < HEADER + CHECKSUM {
        return Err(format!(
            "serialized state has {} bytes, its header says {len}",
            bytes.len()
        ));
    }
    let (body, trailer) = bytes.split_at(bytes.len() - CHECKSUM);
    let stored = u32::from_le_bytes(trailer.try_into().expect("4 bytes"));
    let computed = crc32fast::hash(body);
    if stored != computed {
        return Err(format!(
            "serialized state is damaged: checksum {stored:#010x}, its bytes give {computed:#010x}"
        ));
    }
    let mut r = Reader { b: body, at: r.at };
    let guid = r.string("the GUID")?;
    if guid != M::GUID {
        return Err(format!(
            "serialized state belongs to the model with GUID {guid}, this FMU is {}",
            M::GUID
        ));
    }
    let code = r.u8("the instance state")?;
    let state = State::from_code(code)
        .filter(|s| !matches!(s, State::StartAndEnd | State::Fatal | State::StepInProgress))
        .ok_or_else(|| format!("instance state code {code} cannot be restored"))?;
    let time = r.f64("time")?;
    let last_successful_time = r.f64("the last successful time")?;
    let terminated = r.bool("terminated")?;
    let model = M::read_snapshot(&mut r)?;
    if r.at != body.len() {
        return Err(format!(
            "serialized state has {} bytes after its end",
            body.len() - r.at
        ));
    }
    Ok(Snapshot {
        state,
        time,
        last_successful_time,
        terminated,
        model,
    })
}

/// The length of the checksum trailer, for tests that forge a state.
pub const CHECKSUM_BYTES: usize = CHECKSUM;
