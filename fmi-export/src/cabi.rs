//! What the C ABI modules of both FMI versions share: the object behind an instance pointer,
//! FMU-state boxes and their ownership, the panic guard, and pointer-to-slice and C-string
//! conversions. No FMI semantics here (those are the core's); the statuses of FMI 2.0 and 3.0
//! have the same values (OK 0 ... Fatal 4), so both return a C `int`.
//!
//! FMU states belong to the instance that made them (get, deserialize): only it overwrites or
//! frees them, and freeing the instance frees those still held, so no state outlives its
//! instance. Another instance of this FMU may restore or serialize them.

#![allow(clippy::missing_safety_doc)]

use std::ffi::{c_char, c_int, c_void, CStr, CString};
use std::panic::{catch_unwind, AssertUnwindSafe};
use std::ptr;

use crate::core::instance::Instance;
use crate::core::logger::Status;
use crate::core::model::FmuModel;
pub use crate::core::model::StateArray;
use crate::core::serialize::{to_bytes, Snapshot};
use crate::core::state_machine::Function;

/// An FMI status as C returns it.
pub type CStatus = c_int;

/// What an instance pointer (`fmi2Component`, `fmi3Instance`) points to.
pub struct Component<M: FmuModel> {
    /// The instance of the core.
    pub instance: Instance<M>,
    /// The strings handed out by the last string getter (valid until the next call).
    pub strings: Vec<CString>,
    /// The FMU states this instance made and has not freed; freed with it.
    pub states: Vec<*mut StateBox<M>>,
}

impl<M: FmuModel> Component<M> {
    /// A component around `instance`, as a pointer for C (freed by [`free`]).
    pub fn into_raw(instance: Instance<M>) -> *mut c_void {
        Box::into_raw(Box::new(Component {
            instance,
            strings: Vec::new(),
            states: Vec::new(),
        })) as *mut c_void
    }

    fn owns(&self, state: *mut c_void) -> Option<usize> {
        self.states.iter().position(|s| *s as *mut c_void == state)
    }
}

impl<M: FmuModel> Drop for Component<M> {
    fn drop(&mut self) {
        for s in self.states.drain(..) {
            // SAFETY: made by Box::into_raw in `store_snapshot`, not freed (it is still listed).
            drop(unsafe { Box::from_raw(s) });
        }
    }
}

/// Free a component of [`Component::into_raw`] (null: nothing), never unwinding.
pub unsafe fn free<M: FmuModel>(c: *mut c_void) {
    if c.is_null() {
        return;
    }
    let _ = catch_unwind(|| {
        // SAFETY: a component of `into_raw`, freed once (FMI contract).
        drop(unsafe { Box::from_raw(c as *mut Component<M>) });
    });
}

/// What an FMU-state pointer points to; the tag catches a pointer that is not one of ours.
pub struct StateBox<M: FmuModel> {
    tag: u64,
    /// The state.
    pub snapshot: Snapshot<M::Snapshot>,
}

const STATE_TAG: u64 = 0x5243_464d_5553_5441; // "RCFMUSTA"

/// The C value of a status.
pub fn status(s: Status) -> CStatus {
    s as CStatus
}

fn panic_message(payload: &(dyn std::any::Any + Send)) -> String {
    payload
        .downcast_ref::<&str>()
        .map(|s| s.to_string())
        .or_else(|| payload.downcast_ref::<String>().cloned())
        .unwrap_or_else(|| "unknown panic".to_string())
}

/// Run `body` on the instance behind `c`: null is Error; a panic is Fatal, logged.
pub unsafe fn with_instance<M: FmuModel>(
    c: *mut c_void,
    function: Function,
    body: impl FnOnce(&mut Component<M>) -> Status,
) -> CStatus {
    if c.is_null() {
        return status(Status::Error);
    }
    // SAFETY: a non-null instance pointer is one the instantiate function returned (FMI contract).
    let comp = unsafe { &mut *(c as *mut Component<M>) };
    match catch_unwind(AssertUnwindSafe(|| body(comp))) {
        Ok(s) => status(s),
        Err(payload) => {
            let message = panic_message(payload.as_ref());
            let _ = catch_unwind(AssertUnwindSafe(|| {
                comp.instance.set_fatal();
                comp.instance.log(
                    Status::Fatal,
                    function,
                    &format!("internal error (panic): {message}"),
                );
            }));
            status(Status::Fatal)
        }
    }
}

/// The slice behind `p`, or an error message if `p` is null with `n > 0`.
pub unsafe fn slice<'a, T>(p: *const T, n: usize, what: &str) -> Result<&'a [T], String> {
    if n == 0 {
        Ok(&[])
    } else if p.is_null() {
        Err(format!("{what} is NULL but nvr = {n}"))
    } else {
        // SAFETY: the importer passes n valid elements (FMI contract).
        Ok(unsafe { std::slice::from_raw_parts(p, n) })
    }
}

/// The mutable slice behind `p`, as [`slice`](fn@slice).
pub unsafe fn slice_mut<'a, T>(p: *mut T, n: usize, what: &str) -> Result<&'a mut [T], String> {
    if n == 0 {
        Ok(&mut [])
    } else if p.is_null() {
        Err(format!("{what} is NULL but nvr = {n}"))
    } else {
        // SAFETY: as for `slice`.
        Ok(unsafe { std::slice::from_raw_parts_mut(p, n) })
    }
}

/// A C string as UTF-8, or what is wrong with it.
pub unsafe fn string(p: *const c_char, what: &str) -> Result<String, String> {
    if p.is_null() {
        return Err(format!("{what} is NULL"));
    }
    // SAFETY: a non-null FMI string is NUL-terminated (FMI contract).
    unsafe { CStr::from_ptr(p) }
        .to_str()
        .map(str::to_string)
        .map_err(|_| format!("{what} is not UTF-8"))
}

/// The C strings of an array of `n` strings.
pub unsafe fn strings(
    p: *const *const c_char,
    n: usize,
    what: &str,
) -> Result<Vec<String>, String> {
    unsafe { slice(p, n, what)? }
        .iter()
        .map(|s| unsafe { string(*s, what) })
        .collect()
}

/// A Rust string for C: NUL bytes become spaces.
pub fn c_string(s: &str) -> CString {
    CString::new(s.replace('\0', " ")).unwrap_or_default()
}

/// Logs `message` as an error of `function` and returns Error.
pub fn reject<M: FmuModel>(comp: &Component<M>, function: Function, message: &str) -> Status {
    comp.instance.log(Status::Error, function, message);
    Status::Error
}

/// Keep `values` as the C strings handed out and write their pointers to `out`.
pub fn hand_out_strings<M: FmuModel>(
    comp: &mut Component<M>,
    values: Vec<String>,
    out: &mut [*const c_char],
) {
    comp.strings = values.iter().map(|v| c_string(v)).collect();
    for (o, v) in out.iter_mut().zip(&comp.strings) {
        *o = v.as_ptr();
    }
}

/// The snapshot behind an FMU-state pointer of ours.
pub unsafe fn state_box<'a, M: FmuModel>(
    state: *mut c_void,
) -> Result<&'a mut StateBox<M>, String> {
    if state.is_null() {
        return Err("FMUstate is NULL".into());
    }
    // SAFETY: an FMU state is one this FMU handed out (FMI contract); the tag checks it.
    let b = unsafe { &mut *(state as *mut StateBox<M>) };
    if b.tag != STATE_TAG {
        return Err("FMUstate was not created by this FMU".into());
    }
    Ok(b)
}

/// Put the snapshot made by `make` into `*fmu_state`: overwrite the state it points to (one of
/// this instance's), or a new one if it is NULL (`fmu_state` itself NULL is an error).
pub unsafe fn store_snapshot<M: FmuModel>(
    comp: &mut Component<M>,
    f: Function,
    fmu_state: *mut *mut c_void,
    make: impl FnOnce(&mut Instance<M>) -> (Status, Option<Snapshot<M::Snapshot>>),
) -> Status {
    if fmu_state.is_null() {
        return reject(comp, f, "FMUstate is NULL");
    }
    // SAFETY: non-null, points to an FMU-state pointer (FMI contract).
    let existing = unsafe { *fmu_state };
    if !existing.is_null() && comp.owns(existing).is_none() {
        return reject(comp, f, &not_own(comp));
    }
    let (s, snapshot) = make(&mut comp.instance);
    if let Some(snapshot) = snapshot {
        if existing.is_null() {
            let b = Box::into_raw(Box::new(StateBox {
                tag: STATE_TAG,
                snapshot,
            }));
            comp.states.push(b);
            unsafe { *fmu_state = b as *mut c_void };
        } else {
            // SAFETY: one of this instance's live states (checked above).
            unsafe { (*(existing as *mut StateBox<M>)).snapshot = snapshot };
        }
    }
    s
}

/// Why an FMU state cannot be overwritten or freed by this instance.
fn not_own<M: FmuModel>(comp: &Component<M>) -> String {
    let i = &comp.instance;
    format!(
        "FMUstate was not made by this instance ({} or {} of this instance): it can only be \
         overwritten or freed by the instance that made it",
        i.fname(Function::GetFMUstate),
        i.fname(Function::DeSerializeFMUstate)
    )
}

/// The FMU-state functions, the same in both versions.
pub unsafe fn set_fmu_state<M: FmuModel>(c: *mut c_void, fmu_state: *mut c_void) -> CStatus {
    let f = Function::SetFMUstate;
    unsafe {
        with_instance::<M>(c, f, |comp| match state_box::<M>(fmu_state) {
            Ok(b) => comp.instance.set_fmu_state(&b.snapshot),
            Err(e) => reject(comp, f, &e),
        })
    }
}

/// Get (make or overwrite) an FMU state.
pub unsafe fn get_fmu_state<M: FmuModel>(c: *mut c_void, fmu_state: *mut *mut c_void) -> CStatus {
    let f = Function::GetFMUstate;
    unsafe {
        with_instance::<M>(c, f, |comp| {
            store_snapshot(comp, f, fmu_state, |i| i.get_fmu_state())
        })
    }
}

/// Free an FMU state of this instance (NULL or a pointer to NULL: nothing).
pub unsafe fn free_fmu_state<M: FmuModel>(c: *mut c_void, fmu_state: *mut *mut c_void) -> CStatus {
    unsafe {
        with_instance::<M>(c, Function::FreeFMUstate, |comp| {
            let why = not_own(comp);
            let states = &mut comp.states;
            comp.instance.state_function(Function::FreeFMUstate, || {
                if fmu_state.is_null() || (*fmu_state).is_null() {
                    return Ok(());
                }
                let at = states
                    .iter()
                    .position(|s| *s as *mut c_void == *fmu_state)
                    .ok_or(why)?;
                drop(Box::from_raw(states.swap_remove(at)));
                *fmu_state = ptr::null_mut();
                Ok(())
            })
        })
    }
}

/// The size of a serialized FMU state.
pub unsafe fn serialized_size<M: FmuModel>(
    c: *mut c_void,
    fmu_state: *mut c_void,
    size: *mut usize,
) -> CStatus {
    unsafe {
        with_instance::<M>(c, Function::SerializedFMUstateSize, |comp| {
            comp.instance
                .state_function(Function::SerializedFMUstateSize, || {
                    let b = state_box::<M>(fmu_state)?;
                    if size.is_null() {
                        return Err("size is NULL".into());
                    }
                    *size = to_bytes::<M>(&b.snapshot).len();
                    Ok(())
                })
        })
    }
}

/// Serialize an FMU state into `size` bytes at `out`.
pub unsafe fn serialize<M: FmuModel>(
    c: *mut c_void,
    fmu_state: *mut c_void,
    out: *mut u8,
    size: usize,
) -> CStatus {
    unsafe {
        with_instance::<M>(c, Function::SerializeFMUstate, |comp| {
            let size_function = comp.instance.fname(Function::SerializedFMUstateSize);
            comp.instance
                .state_function(Function::SerializeFMUstate, || {
                    let bytes = to_bytes::<M>(&state_box::<M>(fmu_state)?.snapshot);
                    if bytes.len() != size {
                        return Err(format!(
                            "size is {size}, the serialized state has {} bytes ({size_function})",
                            bytes.len()
                        ));
                    }
                    let out = slice_mut(out, size, "serializedState")?;
                    out.copy_from_slice(&bytes);
                    Ok(())
                })
        })
    }
}

/// Deserialize `size` bytes at `bytes` into an FMU state of this instance.
pub unsafe fn deserialize<M: FmuModel>(
    c: *mut c_void,
    bytes: *const u8,
    size: usize,
    fmu_state: *mut *mut c_void,
) -> CStatus {
    let f = Function::DeSerializeFMUstate;
    unsafe {
        with_instance::<M>(c, f, |comp| {
            let bytes = match slice(bytes, size, "serializedState") {
                Ok(b) => b,
                Err(e) => return reject(comp, f, &e),
            };
            store_snapshot(comp, f, fmu_state, |i| i.deserialize_fmu_state(bytes))
        })
    }
}

/// Error with "not supported: `why`" (after the calling-sequence check).
pub unsafe fn unsupported<M: FmuModel>(c: *mut c_void, f: Function, why: &str) -> CStatus {
    unsafe { with_instance::<M>(c, f, |comp| comp.instance.unsupported(f, why)) }
}

/// Fill the importer's array of `n` states, derivatives or nominals.
pub unsafe fn state_array<M: FmuModel>(
    c: *mut c_void,
    which: StateArray,
    out: *mut f64,
    n: usize,
) -> CStatus {
    let f = match which {
        StateArray::States => Function::GetContinuousStates,
        StateArray::Derivatives => Function::GetContinuousStateDerivatives,
        StateArray::Nominals => Function::GetNominalsOfContinuousStates,
    };
    unsafe {
        with_instance::<M>(c, f, |comp| match slice_mut(out, n, "the array") {
            Ok(out) => comp.instance.get_state_array(which, out),
            Err(e) => reject(comp, f, &e),
        })
    }
}

/// Set the `n` continuous states at `x`.
pub unsafe fn set_continuous_states<M: FmuModel>(
    c: *mut c_void,
    x: *const f64,
    n: usize,
) -> CStatus {
    let f = Function::SetContinuousStates;
    unsafe {
        with_instance::<M>(c, f, |comp| match slice(x, n, "x[]") {
            Ok(x) => comp.instance.set_continuous_states(x),
            Err(e) => reject(comp, f, &e),
        })
    }
}

/// A directional (`adjoint` false) or adjoint derivative: the value-reference arrays, the seed
/// and the sensitivity array with their lengths (see
/// [`crate::core::instance::Instance::derivative`]).
#[allow(clippy::too_many_arguments)]
pub unsafe fn derivative<M: FmuModel>(
    c: *mut c_void,
    f: Function,
    adjoint: bool,
    unknowns: (*const u32, usize),
    knowns: (*const u32, usize),
    seed: (*const f64, usize),
    sensitivity: (*mut f64, usize),
    names: [&str; 4],
) -> CStatus {
    unsafe {
        with_instance::<M>(c, f, |comp| {
            let args = (|| {
                Ok::<_, String>((
                    slice(unknowns.0, unknowns.1, names[0])?,
                    slice(knowns.0, knowns.1, names[1])?,
                    slice(seed.0, seed.1, names[2])?,
                    slice_mut(sensitivity.0, sensitivity.1, names[3])?,
                ))
            })();
            match args {
                Ok((u, k, s, out)) => comp.instance.derivative(f, adjoint, u, k, s, out),
                Err(e) => reject(comp, f, &e),
            }
        })
    }
}
