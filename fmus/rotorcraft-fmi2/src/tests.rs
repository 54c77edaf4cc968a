//! The C entry points called as an importer would, with a logger that records the messages.

use super::*;
use rotorcraft::fmi::rotorcraft::variables::{
    VR_AIRCRAFT, VR_D_THETA1S, VR_N_V, VR_Q, VR_U, VR_V_T,
};
use std::ffi::{CStr, CString};
use std::sync::Mutex;

/// Messages per environment pointer: each test passes its own `Mutex<Vec<..>>` as env.
type Messages = Mutex<Vec<(i32, String, String)>>;

/// The logger, non-variadic: on the Linux x86-64 and AArch64 calling conventions, a call through
/// the variadic fmi2CallbackLogger type with these six pointer/integer arguments reaches it
/// unchanged. It checks that the format is "%s".
unsafe extern "C" fn record(
    env: *mut c_void,
    _name: *const c_char,
    status: Fmi2Status,
    category: *const c_char,
    format: *const c_char,
    message: *const c_char,
) {
    let text = |p| unsafe { CStr::from_ptr(p) }.to_string_lossy().into_owned();
    assert_eq!(text(format), "%s");
    let messages = unsafe { &*(env as *const Messages) };
    messages
        .lock()
        .unwrap()
        .push((status, text(category), text(message)));
}

unsafe extern "C" fn calloc_stub(_n: usize, _s: usize) -> *mut c_void {
    unreachable!("canNotUseMemoryManagementFunctions: never called")
}

unsafe extern "C" fn free_stub(_p: *mut c_void) {
    unreachable!("canNotUseMemoryManagementFunctions: never called")
}

fn callbacks(messages: &Messages) -> Fmi2CallbackFunctions {
    Fmi2CallbackFunctions {
        // SAFETY: see `record`.
        logger: Some(unsafe {
            std::mem::transmute::<
                unsafe extern "C" fn(
                    *mut c_void,
                    *const c_char,
                    Fmi2Status,
                    *const c_char,
                    *const c_char,
                    *const c_char,
                ),
                unsafe extern "C" fn(
                    *mut c_void,
                    *const c_char,
                    Fmi2Status,
                    *const c_char,
                    *const c_char,
                    ...
                ),
            >(record)
        }),
        allocate_memory: Some(calloc_stub),
        free_memory: Some(free_stub),
        step_finished: None,
        component_environment: messages as *const Messages as *mut c_void,
    }
}

fn guid() -> CString {
    CString::new(GUID).unwrap()
}

fn instantiate_with(messages: &Messages, guid: &CStr, fmu_type: c_int) -> Fmi2Component {
    let cb = callbacks(messages);
    unsafe {
        fmi2Instantiate(
            c"inst".as_ptr(),
            fmu_type,
            guid.as_ptr(),
            c"file:///nonexistent/resources".as_ptr(),
            &cb,
            0,
            0,
        )
    }
}

fn last(messages: &Messages) -> String {
    messages
        .lock()
        .unwrap()
        .last()
        .map(|m| m.2.clone())
        .unwrap_or_default()
}

const OK: Fmi2Status = Status::Ok as Fmi2Status;
const ERROR: Fmi2Status = Status::Error as Fmi2Status;

#[test]
#[cfg(all(
    target_os = "linux",
    any(target_arch = "x86_64", target_arch = "aarch64")
))]
fn instantiate_checks_type_guid_and_name() {
    let m = Messages::default();
    assert!(instantiate_with(&m, c"{wrong}", FMI2_CO_SIMULATION).is_null());
    let e = last(&m);
    assert!(e.contains("fmuGUID \"{wrong}\" does not match"), "{e}");
    assert!(instantiate_with(&m, &guid(), 2).is_null());
    assert!(last(&m).contains("fmuType 2 is not an fmi2Type"));
    // Model Exchange needs the state list in the resources (not in this directory).
    assert!(instantiate_with(&m, &guid(), 0).is_null());
    assert!(
        last(&m).contains("packed without Model Exchange states"),
        "{}",
        last(&m)
    );
    let cb = callbacks(&m);
    let c = unsafe { fmi2Instantiate(c"".as_ptr(), 1, guid().as_ptr(), ptr::null(), &cb, 0, 0) };
    assert!(c.is_null());
    assert!(last(&m).contains("instanceName must not be empty"));
    let mut no_alloc = callbacks(&m);
    no_alloc.allocate_memory = None;
    let c = unsafe {
        fmi2Instantiate(
            c"x".as_ptr(),
            1,
            guid().as_ptr(),
            ptr::null(),
            &no_alloc,
            0,
            0,
        )
    };
    assert!(c.is_null());
    assert!(last(&m).contains("allocateMemory"));
    let c = unsafe {
        fmi2Instantiate(
            c"x".as_ptr(),
            1,
            guid().as_ptr(),
            c"http://x/r".as_ptr(),
            &cb,
            0,
            0,
        )
    };
    assert!(c.is_null());
    assert!(last(&m).contains("not a file URI"));
    assert!(unsafe {
        fmi2Instantiate(
            c"x".as_ptr(),
            1,
            guid().as_ptr(),
            ptr::null(),
            ptr::null(),
            0,
            0,
        )
    }
    .is_null());
}

#[test]
fn null_instances_and_arrays_are_errors() {
    let mut v = [0.0];
    unsafe {
        assert_eq!(fmi2DoStep(ptr::null_mut(), 0.0, 0.1, 0), ERROR);
        assert_eq!(
            fmi2GetReal(ptr::null_mut(), &VR_U, 1, v.as_mut_ptr()),
            ERROR
        );
        assert_eq!(fmi2EnterInitializationMode(ptr::null_mut()), ERROR);
        fmi2FreeInstance(ptr::null_mut());
    }
    assert_eq!(
        unsafe { CStr::from_ptr(fmi2GetVersion()) }
            .to_str()
            .unwrap(),
        "2.0"
    );
    assert_eq!(
        unsafe { CStr::from_ptr(fmi2GetTypesPlatform()) }
            .to_str()
            .unwrap(),
        "default"
    );
}

#[test]
#[cfg(all(
    target_os = "linux",
    any(target_arch = "x86_64", target_arch = "aarch64")
))]
fn a_run_through_the_c_interface() {
    let m = Messages::default();
    let c = instantiate_with(&m, &guid(), 1);
    assert!(!c.is_null(), "{:?}", m.lock().unwrap());
    unsafe {
        let mut v = [0.0];
        assert_eq!(fmi2GetReal(c, ptr::null(), 1, v.as_mut_ptr()), ERROR);
        assert!(last(&m).contains("fmi2GetReal: vr[] is NULL but nvr = 1"));
        assert_eq!(fmi2DoStep(c, 0.0, 0.01, 0), ERROR);
        assert!(last(&m).contains("fmi2DoStep: Illegal call sequence"));
        let aircraft = [c"aw09".as_ptr()];
        assert_eq!(fmi2SetString(c, &VR_AIRCRAFT, 1, aircraft.as_ptr()), OK);
        assert_eq!(fmi2SetInteger(c, &VR_N_V, 1, &5), OK);
        assert_eq!(fmi2SetupExperiment(c, 0, 0.0, 0.0, 1, 1.0), OK);
        assert_eq!(
            fmi2EnterInitializationMode(c),
            OK,
            "{:?}",
            m.lock().unwrap()
        );
        assert!(fmi2ExitInitializationMode(c) <= Status::Warning as Fmi2Status);
        for k in 0..10 {
            assert_eq!(fmi2DoStep(c, k as f64 * 0.01, 0.01, 1), OK);
        }
        assert_eq!(fmi2GetReal(c, &VR_V_T, 1, v.as_mut_ptr()), OK);
        assert!(v[0] > 25.0 && v[0] < 35.0, "{}", v[0]);
        let mut s = [ptr::null::<c_char>()];
        assert_eq!(fmi2GetString(c, &VR_AIRCRAFT, 1, s.as_mut_ptr()), OK);
        assert_eq!(CStr::from_ptr(s[0]).to_str().unwrap(), "aw09");
        // '#' is escaped for the logger.
        let names = [c"log#Nope".as_ptr()];
        assert_eq!(fmi2SetDebugLogging(c, 1, 1, names.as_ptr()), ERROR);
        assert!(last(&m).contains("\"log##Nope\""), "{}", last(&m));

        // FMU state: get, serialize, deserialize, set; overwrite in place; free.
        let mut state: Fmi2FMUstate = ptr::null_mut();
        assert_eq!(fmi2GetFMUstate(c, &mut state), OK);
        let mut size = 0;
        assert_eq!(fmi2SerializedFMUstateSize(c, state, &mut size), OK);
        let mut bytes = vec![0 as c_char; size];
        assert_eq!(
            fmi2SerializeFMUstate(c, state, bytes.as_mut_ptr(), size - 1),
            ERROR
        );
        assert_eq!(
            fmi2SerializeFMUstate(c, state, bytes.as_mut_ptr(), size),
            OK
        );
        let mut q_saved = [0.0];
        fmi2GetReal(c, &VR_Q, 1, q_saved.as_mut_ptr());
        assert_eq!(fmi2DoStep(c, 0.1, 0.05, 0), OK);
        assert_eq!(fmi2GetFMUstate(c, &mut state), OK, "overwrites in place");
        let mut restored: Fmi2FMUstate = ptr::null_mut();
        assert_eq!(
            fmi2DeSerializeFMUstate(c, bytes.as_ptr(), size, &mut restored),
            OK
        );
        assert_eq!(fmi2SetFMUstate(c, restored), OK);
        let mut q = [0.0];
        fmi2GetReal(c, &VR_Q, 1, q.as_mut_ptr());
        assert_eq!(q, q_saved);
        assert_eq!(
            fmi2DeSerializeFMUstate(c, bytes.as_ptr(), 3, &mut restored),
            ERROR
        );
        assert!(last(&m).contains("magic"), "{}", last(&m));
        assert_eq!(fmi2SetFMUstate(c, ptr::null_mut()), ERROR);
        assert_eq!(fmi2FreeFMUstate(c, &mut state), OK);
        assert!(state.is_null());
        assert_eq!(fmi2FreeFMUstate(c, &mut restored), OK);
        assert_eq!(fmi2FreeFMUstate(c, &mut state), OK, "freeing NULL is fine");

        let mut t = 0.0;
        assert_eq!(fmi2GetRealStatus(c, 2, &mut t), OK);
        assert!((t - 0.1).abs() < 1e-12);
        assert_eq!(fmi2GetRealStatus(c, 7, &mut t), ERROR);
        let mut dq = [f64::NAN];
        assert_eq!(
            fmi2GetDirectionalDerivative(
                c,
                [VR_Q].as_ptr(),
                1,
                [VR_D_THETA1S].as_ptr(),
                1,
                [1.0].as_ptr(),
                dq.as_mut_ptr()
            ),
            OK
        );
        assert!(dq[0].is_finite(), "dq/d(d_theta1s) = {}", dq[0]);
        assert_eq!(
            fmi2GetDirectionalDerivative(
                c,
                [VR_Q].as_ptr(),
                1,
                ptr::null(),
                1,
                [1.0].as_ptr(),
                dq.as_mut_ptr()
            ),
            ERROR
        );
        assert!(last(&m).contains("vKnown_ref[] is NULL"));
        assert_eq!(fmi2CancelStep(c), ERROR);
        assert_eq!(fmi2Terminate(c), OK);
        fmi2FreeInstance(c);
    }
}

#[test]
#[cfg(all(
    target_os = "linux",
    any(target_arch = "x86_64", target_arch = "aarch64")
))]
fn a_panic_becomes_fatal_and_is_logged() {
    let m = Messages::default();
    let c = instantiate_with(&m, &guid(), 1);
    let s = unsafe { with_instance::<Fmi2Model>(c, Function::DoStep, |_| panic!("boom")) };
    assert_eq!(s, Status::Fatal as Fmi2Status);
    assert!(last(&m).contains("fmi2DoStep: internal error (panic): boom"));
    // Nothing but freeing afterwards.
    assert_eq!(unsafe { fmi2EnterInitializationMode(c) }, ERROR);
    assert!(last(&m).contains("Illegal call sequence"));
    unsafe { fmi2FreeInstance(c) };
}

#[test]
#[cfg(all(
    target_os = "linux",
    any(target_arch = "x86_64", target_arch = "aarch64")
))]
fn instances_on_two_threads_are_independent() {
    fn run(n_v: i32) -> Vec<f64> {
        let m = Messages::default();
        let c = instantiate_with(&m, &guid(), 1);
        unsafe {
            fmi2SetInteger(c, &VR_N_V, 1, &n_v);
            fmi2SetupExperiment(c, 0, 0.0, 0.0, 0, 0.0);
            fmi2EnterInitializationMode(c);
            fmi2ExitInitializationMode(c);
            let mut out = Vec::new();
            for k in 0..20 {
                assert_eq!(fmi2DoStep(c, k as f64 * 0.01, 0.01, 1), OK);
                let mut q = [0.0];
                fmi2GetReal(c, &VR_Q, 1, q.as_mut_ptr());
                out.push(q[0]);
            }
            fmi2FreeInstance(c);
            out
        }
    }
    let alone = (run(8), run(12));
    let a = std::thread::spawn(|| run(8));
    let b = std::thread::spawn(|| run(12));
    let together = (a.join().unwrap(), b.join().unwrap());
    assert_eq!(alone, together);
    assert_ne!(
        alone.0, alone.1,
        "the two runs differ, so mixing them would show"
    );
}

/// Issue 6: FMU states belong to their instance. fmi2FreeInstance frees the states still held
/// (they leaked before), and a state of another instance may be restored but not freed or
/// overwritten there.
#[test]
#[cfg(all(
    target_os = "linux",
    any(target_arch = "x86_64", target_arch = "aarch64")
))]
fn fmu_states_belong_to_their_instance() {
    let (ma, mb) = (Messages::default(), Messages::default());
    let (a, b) = (
        instantiate_with(&ma, &guid(), 1),
        instantiate_with(&mb, &guid(), 1),
    );
    unsafe {
        let mut s: Fmi2FMUstate = ptr::null_mut();
        assert_eq!(fmi2GetFMUstate(a, &mut s), OK);
        let comp = &*(a as *const Component<Fmi2Model>);
        assert_eq!(comp.states.len(), 1, "held by a");
        assert_eq!(fmi2SetFMUstate(b, s), OK, "b may restore a's state");
        let mut t = s;
        assert_eq!(fmi2FreeFMUstate(b, &mut t), ERROR);
        assert!(
            last(&mb).contains("not made by this instance"),
            "{}",
            last(&mb)
        );
        assert_eq!(t, s, "a refused free leaves the pointer");
        assert_eq!(fmi2GetFMUstate(b, &mut t), ERROR, "nor overwrite it");
        let mut fake = [0u64; 8];
        let mut f = fake.as_mut_ptr() as Fmi2FMUstate;
        assert_eq!(fmi2FreeFMUstate(a, &mut f), ERROR);
        assert_eq!(fmi2SetFMUstate(a, f), ERROR);
        assert!(
            last(&ma).contains("not created by this FMU"),
            "{}",
            last(&ma)
        );
        let mut second: Fmi2FMUstate = ptr::null_mut();
        assert_eq!(fmi2GetFMUstate(a, &mut second), OK);
        assert_eq!(fmi2FreeFMUstate(a, &mut second), OK);
        assert!(second.is_null());
        assert_eq!(comp.states.len(), 1);
        // `s` is still held: fmi2FreeInstance frees it (valgrind checks there is no leak).
        fmi2FreeInstance(a);
        fmi2FreeInstance(b);
    }
}

/// A resource location whose directory does not exist is a warning naming it (the instance goes
/// on with the built-in data); an existing directory gives none.
#[test]
#[cfg(all(
    target_os = "linux",
    any(target_arch = "x86_64", target_arch = "aarch64")
))]
fn a_missing_resources_directory_is_logged() {
    let warnings = |m: &Messages| -> Vec<String> {
        m.lock()
            .unwrap()
            .iter()
            .filter(|(s, ..)| *s == Status::Warning as Fmi2Status)
            .map(|(.., text)| text.clone())
            .collect()
    };
    let m = Messages::default();
    let c = instantiate_with(&m, &guid(), FMI2_CO_SIMULATION);
    assert!(!c.is_null());
    let w = warnings(&m);
    assert!(
        w.iter()
            .any(|w| w.contains("\"/nonexistent/resources\"") && w.contains("does not exist")),
        "{w:?}"
    );
    unsafe { fmi2FreeInstance(c) };

    let m = Messages::default();
    let cb = callbacks(&m);
    // The workspace's aircraft directory (this crate is fmus/rotorcraft-fmi2).
    let dir = CString::new(format!(
        "file://{}/../../aircraft",
        env!("CARGO_MANIFEST_DIR")
    ))
    .unwrap();
    let c = unsafe {
        fmi2Instantiate(
            c"inst".as_ptr(),
            FMI2_CO_SIMULATION,
            guid().as_ptr(),
            dir.as_ptr(),
            &cb,
            0,
            0,
        )
    };
    assert!(!c.is_null());
    assert_eq!(warnings(&m), Vec::<String>::new());
    unsafe { fmi2FreeInstance(c) };
}
