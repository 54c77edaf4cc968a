//! The C entry points of the FMI 2.0 common, Co-Simulation and Model Exchange APIs, for any
//! model: `export_fmi2!(ModelType)` emits every `fmi2*` function of a binary serving
//! `ModelType` (an [`FmuModel`](crate::core::model::FmuModel)), so a new FMU binary is a
//! few lines: a cdylib crate whose source is one invocation.
//!
//! They only translate: pointers to slices and strings, C enums to Rust ones, and back; the
//! behaviour is [`Instance`](crate::core::instance::Instance)'s. Every entry point runs under
//! `catch_unwind` (a panic becomes fmi2Fatal and a log message, never an unwind into C); a null
//! instance is fmi2Error, and so is a null array with nvr > 0 (with a log message). No function keeps global state, so
//! instances are independent, also on different threads.
//!
//! FMU states: see [`crate::cabi`] (shared with FMI 3.0).

#[doc(hidden)]
#[macro_export]
macro_rules! __fmi2_getter {
    ($model:ty, $name:ident, $function:ident, $c_type:ty, $rust:ty, $default:expr, $method:ident, $to_c:expr) => {
        #[no_mangle]
        pub unsafe extern "C" fn $name(
            c: Fmi2Component,
            vr: *const Fmi2ValueReference,
            nvr: usize,
            value: *mut $c_type,
        ) -> Fmi2Status {
            let f = $crate::core::state_machine::Function::$function;
            unsafe {
                $crate::cabi::with_instance::<$model>(c, f, |comp| {
                    let (vrs, out) = match get_arrays(vr, nvr, value) {
                        Ok(p) => p,
                        Err(e) => return $crate::cabi::reject(comp, f, &e),
                    };
                    let mut values: Vec<$rust> = vec![$default; nvr];
                    let s = comp.instance.$method(vrs, &mut values);
                    if s <= $crate::core::logger::Status::Warning {
                        let to_c = $to_c;
                        for (o, v) in out.iter_mut().zip(values) {
                            *o = to_c(comp, v);
                        }
                    }
                    s
                })
            }
        }
    };
}

#[doc(hidden)]
#[macro_export]
macro_rules! __fmi2_setter {
    ($model:ty, $name:ident, $function:ident, $c_type:ty, $method:ident, $from_c:expr) => {
        #[no_mangle]
        pub unsafe extern "C" fn $name(
            c: Fmi2Component,
            vr: *const Fmi2ValueReference,
            nvr: usize,
            value: *const $c_type,
        ) -> Fmi2Status {
            let f = $crate::core::state_machine::Function::$function;
            unsafe {
                $crate::cabi::with_instance::<$model>(c, f, |comp| {
                    let values = $crate::cabi::slice(vr, nvr, "vr[]").and_then(|v| {
                        let from_c = $from_c;
                        let values = $crate::cabi::slice(value, nvr, "value[]")?
                            .iter()
                            .map(from_c)
                            .collect::<Result<Vec<_>, String>>()?;
                        Ok((v, values))
                    });
                    match values {
                        Ok((vrs, values)) => comp.instance.$method(vrs, &values),
                        Err(e) => $crate::cabi::reject(comp, f, &e),
                    }
                })
            }
        }
    };
}

#[doc(hidden)]
#[macro_export]
macro_rules! __fmi2_status_getter {
    ($model:ty, $name:ident, $function:ident, $c_type:ty, |$comp:ident, $kind:ident, $value:ident| $body:expr) => {
        #[no_mangle]
        pub unsafe extern "C" fn $name(
            c: Fmi2Component,
            raw_kind: c_int,
            value: *mut $c_type,
        ) -> Fmi2Status {
            let f = $crate::core::state_machine::Function::$function;
            unsafe {
                $crate::cabi::with_instance::<$model>(c, f, |$comp| {
                    if value.is_null() {
                        return $crate::cabi::reject($comp, f, "value is NULL");
                    }
                    let $kind = match kind($comp, f, raw_kind) {
                        Ok(k) => k,
                        Err(s) => return s,
                    };
                    let $value = &mut *value;
                    $body
                })
            }
        }
    };
}

/// Emits every FMI 2.0 C entry point (common, Co-Simulation, Model Exchange) for the model type
/// `$model` into the module that invokes it. Invoke it once per binary.
#[macro_export]
macro_rules! export_fmi2 {
    ($model:ty) => {
        use std::ffi::{c_char, c_int, c_uint, c_void};
        use std::panic::catch_unwind;
        use std::ptr;

        use $crate::cabi::{
            self, c_string, hand_out_strings, reject, slice, slice_mut, status, string, with_instance,
            Component,
        };
        use $crate::core::instance::{Instance, StatusKind};
        use $crate::core::logger::{Logger, Sink, Status};
        use $crate::core::model::FmuModel;
        use $crate::core::state_machine::Function;
        use $crate::core::uri::file_uri_to_path;

        /// The model this FMU serves.
        type Fmi2Model = $model;
        /// `guid` of the model description.
        const GUID: &str = <Fmi2Model as FmuModel>::GUID;

        pub type Fmi2Component = *mut c_void;
        pub type Fmi2FMUstate = *mut c_void;
        pub type Fmi2Status = c_int;
        pub type Fmi2Boolean = c_int;
        pub type Fmi2ValueReference = c_uint;

        /// `fmi2CallbackLogger`: C-variadic, called with the format "%s" and the message.
        pub type Fmi2CallbackLogger = Option<
            unsafe extern "C" fn(
                env: *mut c_void,
                instance_name: *const c_char,
                status: Fmi2Status,
                category: *const c_char,
                message: *const c_char,
                ...
            ),
        >;

        /// `fmi2CallbackFunctions`.
        #[repr(C)]
        #[derive(Clone, Copy)]
        pub struct Fmi2CallbackFunctions {
            pub logger: Fmi2CallbackLogger,
            pub allocate_memory: Option<unsafe extern "C" fn(usize, usize) -> *mut c_void>,
            pub free_memory: Option<unsafe extern "C" fn(*mut c_void)>,
            pub step_finished: Option<unsafe extern "C" fn(*mut c_void, Fmi2Status)>,
            pub component_environment: *mut c_void,
        }

        /// `fmi2CoSimulation`.
        const FMI2_CO_SIMULATION: c_int = 1;
        /// `fmi2ModelExchange`.
        const FMI2_MODEL_EXCHANGE: c_int = 0;

        /// The logger sink that calls the importer's logger with the format "%s".
        fn sink(callbacks: &Fmi2CallbackFunctions, name: &str) -> Option<Sink> {
            let logger = callbacks.logger?;
            let env = callbacks.component_environment;
            let name = c_string(name);
            Some(Box::new(move |s: Status, category: &str, message: &str| {
                let category = c_string(category);
                let message = c_string(message);
                // SAFETY: the importer's logger, called as FMI 2.0 specifies.
                unsafe {
                    logger(
                        env,
                        name.as_ptr(),
                        status(s),
                        category.as_ptr(),
                        c"%s".as_ptr(),
                        message.as_ptr(),
                    )
                }
            }))
        }

        // ---------------------------------------------------------------------------------------------
        // Common functions
        // ---------------------------------------------------------------------------------------------

        #[no_mangle]
        pub extern "C" fn fmi2GetTypesPlatform() -> *const c_char {
            c"default".as_ptr()
        }

        #[no_mangle]
        pub extern "C" fn fmi2GetVersion() -> *const c_char {
            c"2.0".as_ptr()
        }

        #[no_mangle]
        pub unsafe extern "C" fn fmi2Instantiate(
            instance_name: *const c_char,
            fmu_type: c_int,
            fmu_guid: *const c_char,
            fmu_resource_location: *const c_char,
            functions: *const Fmi2CallbackFunctions,
            _visible: Fmi2Boolean,
            logging_on: Fmi2Boolean,
        ) -> Fmi2Component {
            catch_unwind(|| unsafe {
                instantiate(
                    instance_name,
                    fmu_type,
                    fmu_guid,
                    fmu_resource_location,
                    functions,
                    logging_on != 0,
                )
            })
            .unwrap_or(ptr::null_mut())
        }

        unsafe fn instantiate(
            instance_name: *const c_char,
            fmu_type: c_int,
            fmu_guid: *const c_char,
            fmu_resource_location: *const c_char,
            functions: *const Fmi2CallbackFunctions,
            logging_on: bool,
        ) -> Fmi2Component {
            if functions.is_null() {
                return ptr::null_mut();
            }
            // Copied by value: the importer need not keep the struct alive.
            // SAFETY: non-null, points to an fmi2CallbackFunctions (FMI contract).
            let callbacks = unsafe { ptr::read(functions) };
            let name = unsafe { string(instance_name, "instanceName") };
            let logger = Logger::new(sink(&callbacks, name.as_deref().unwrap_or("")), logging_on);
            let fail = |message: String| {
                logger.status(Status::Error, &format!("fmi2Instantiate: {message}"));
                ptr::null_mut()
            };
            let name = match name {
                Ok(n) if !n.trim().is_empty() => n,
                Ok(_) => return fail("instanceName must not be empty".into()),
                Err(e) => return fail(e),
            };
            if fmu_type != FMI2_CO_SIMULATION && fmu_type != FMI2_MODEL_EXCHANGE {
                return fail(format!(
                    "fmuType {fmu_type} is not an fmi2Type (fmi2ModelExchange = 0, fmi2CoSimulation = 1)"
                ));
            }
            match unsafe { string(fmu_guid, "fmuGUID") } {
                Ok(g) if g == GUID => {}
                Ok(g) => {
                    return fail(format!(
                        "fmuGUID \"{g}\" does not match the GUID of this FMU, {GUID} (wrong modelDescription.xml?)"
                    ))
                }
                Err(e) => return fail(e),
            }
            if callbacks.allocate_memory.is_none() || callbacks.free_memory.is_none() {
                return fail(
                    "the callback functions allocateMemory and freeMemory must not be NULL".into(),
                );
            }
            let resources = if fmu_resource_location.is_null() {
                logger.status(
                    Status::Warning,
                    "fmi2Instantiate: no fmuResourceLocation: only the built-in aircraft data and files given by path are available",
                );
                None
            } else {
                let uri = match unsafe { string(fmu_resource_location, "fmuResourceLocation") } {
                    Ok(u) => u,
                    Err(e) => return fail(e),
                };
                match file_uri_to_path(&uri) {
                    Ok(path) => Some(path),
                    Err(e) => return fail(e),
                }
            };
            let instance = Instance::<Fmi2Model>::new(&name, resources, logger);
            if fmu_type == FMI2_MODEL_EXCHANGE {
                match instance.into_model_exchange() {
                    Ok(i) => Component::into_raw(i),
                    Err(e) => {
                        // The instance (and its logger) is gone: log through a fresh one.
                        let logger = Logger::new(sink(&callbacks, &name), logging_on);
                        logger.status(Status::Error, &format!("fmi2Instantiate: {e}"));
                        ptr::null_mut()
                    }
                }
            } else {
                Component::into_raw(instance)
            }
        }

        #[no_mangle]
        pub unsafe extern "C" fn fmi2FreeInstance(c: Fmi2Component) {
            unsafe { cabi::free::<Fmi2Model>(c) }
        }

        #[no_mangle]
        pub unsafe extern "C" fn fmi2SetDebugLogging(
            c: Fmi2Component,
            logging_on: Fmi2Boolean,
            n_categories: usize,
            categories: *const *const c_char,
        ) -> Fmi2Status {
            let f = Function::SetDebugLogging;
            unsafe {
                with_instance::<Fmi2Model>(c, f, |comp| {
                    let names = match slice(categories, n_categories, "categories[]").and_then(|ps| {
                        ps.iter()
                            .map(|p| string(*p, "a category name"))
                            .collect::<Result<Vec<_>, _>>()
                    }) {
                        Ok(n) => n,
                        Err(e) => return reject(comp, f, &e),
                    };
                    let names: Vec<&str> = names.iter().map(String::as_str).collect();
                    comp.instance.set_debug_logging(logging_on != 0, &names)
                })
            }
        }

        #[no_mangle]
        pub unsafe extern "C" fn fmi2SetupExperiment(
            c: Fmi2Component,
            _tolerance_defined: Fmi2Boolean,
            _tolerance: f64,
            start_time: f64,
            stop_time_defined: Fmi2Boolean,
            stop_time: f64,
        ) -> Fmi2Status {
            unsafe {
                with_instance::<Fmi2Model>(c, Function::SetupExperiment, |comp| {
                    let stop = (stop_time_defined != 0).then_some(stop_time);
                    comp.instance.setup_experiment(start_time, stop)
                })
            }
        }

        #[no_mangle]
        pub unsafe extern "C" fn fmi2EnterInitializationMode(c: Fmi2Component) -> Fmi2Status {
            unsafe {
                with_instance::<Fmi2Model>(c, Function::EnterInitializationMode, |comp| {
                    comp.instance.enter_initialization_mode()
                })
            }
        }

        #[no_mangle]
        pub unsafe extern "C" fn fmi2ExitInitializationMode(c: Fmi2Component) -> Fmi2Status {
            unsafe {
                with_instance::<Fmi2Model>(c, Function::ExitInitializationMode, |comp| {
                    comp.instance.exit_initialization_mode()
                })
            }
        }

        #[no_mangle]
        pub unsafe extern "C" fn fmi2Terminate(c: Fmi2Component) -> Fmi2Status {
            unsafe { with_instance::<Fmi2Model>(c, Function::Terminate, |comp| comp.instance.terminate()) }
        }

        #[no_mangle]
        pub unsafe extern "C" fn fmi2Reset(c: Fmi2Component) -> Fmi2Status {
            unsafe { with_instance::<Fmi2Model>(c, Function::Reset, |comp| comp.instance.reset()) }
        }

        // ---------------------------------------------------------------------------------------------
        // Getters and setters
        // ---------------------------------------------------------------------------------------------

        /// The value references and the output array of an fmi2GetXXX call.
        unsafe fn get_arrays<'a, T>(
            vr: *const Fmi2ValueReference,
            nvr: usize,
            value: *mut T,
        ) -> Result<(&'a [Fmi2ValueReference], &'a mut [T]), String> {
            unsafe { Ok((slice(vr, nvr, "vr[]")?, slice_mut(value, nvr, "value[]")?)) }
        }


        $crate::__fmi2_getter!(
            Fmi2Model,
            fmi2GetReal,
            GetReal,
            f64,
            f64,
            0.0,
            get_real,
            |_: &mut Component<Fmi2Model>, v: f64| v
        );
        $crate::__fmi2_getter!(
            Fmi2Model,
            fmi2GetInteger,
            GetInteger,
            c_int,
            i32,
            0,
            get_integer,
            |_: &mut Component<Fmi2Model>, v: i32| v
        );
        $crate::__fmi2_getter!(
            Fmi2Model,
            fmi2GetBoolean,
            GetBoolean,
            Fmi2Boolean,
            bool,
            false,
            get_boolean,
            |_: &mut Component<Fmi2Model>, v: bool| Fmi2Boolean::from(v)
        );

        #[no_mangle]
        pub unsafe extern "C" fn fmi2GetString(
            c: Fmi2Component,
            vr: *const Fmi2ValueReference,
            nvr: usize,
            value: *mut *const c_char,
        ) -> Fmi2Status {
            let f = Function::GetString;
            unsafe {
                with_instance::<Fmi2Model>(c, f, |comp| {
                    let (vrs, out) = match get_arrays(vr, nvr, value) {
                        Ok(p) => p,
                        Err(e) => return reject(comp, f, &e),
                    };
                    let mut values = vec![String::new(); nvr];
                    let s = comp.instance.get_string(vrs, &mut values);
                    if s <= Status::Warning {
                        hand_out_strings(comp, values, out);
                    }
                    s
                })
            }
        }


        $crate::__fmi2_setter!(Fmi2Model, fmi2SetReal, SetReal, f64, set_real, |v: &f64| Ok(*v));
        $crate::__fmi2_setter!(Fmi2Model,
            fmi2SetInteger,
            SetInteger,
            c_int,
            set_integer,
            |v: &c_int| Ok(*v)
        );
        $crate::__fmi2_setter!(Fmi2Model,
            fmi2SetBoolean,
            SetBoolean,
            Fmi2Boolean,
            set_boolean,
            |v: &Fmi2Boolean| Ok(*v != 0)
        );
        $crate::__fmi2_setter!(Fmi2Model,
            fmi2SetString,
            SetString,
            *const c_char,
            set_string,
            |v: &*const c_char| string(*v, "a string value")
        );

        // ---------------------------------------------------------------------------------------------
        // FMU states
        // ---------------------------------------------------------------------------------------------

        #[no_mangle]
        pub unsafe extern "C" fn fmi2GetFMUstate(
            c: Fmi2Component,
            fmu_state: *mut Fmi2FMUstate,
        ) -> Fmi2Status {
            unsafe { cabi::get_fmu_state::<Fmi2Model>(c, fmu_state) }
        }

        #[no_mangle]
        pub unsafe extern "C" fn fmi2SetFMUstate(c: Fmi2Component, fmu_state: Fmi2FMUstate) -> Fmi2Status {
            unsafe { cabi::set_fmu_state::<Fmi2Model>(c, fmu_state) }
        }

        #[no_mangle]
        pub unsafe extern "C" fn fmi2FreeFMUstate(
            c: Fmi2Component,
            fmu_state: *mut Fmi2FMUstate,
        ) -> Fmi2Status {
            unsafe { cabi::free_fmu_state::<Fmi2Model>(c, fmu_state) }
        }

        #[no_mangle]
        pub unsafe extern "C" fn fmi2SerializedFMUstateSize(
            c: Fmi2Component,
            fmu_state: Fmi2FMUstate,
            size: *mut usize,
        ) -> Fmi2Status {
            unsafe { cabi::serialized_size::<Fmi2Model>(c, fmu_state, size) }
        }

        #[no_mangle]
        pub unsafe extern "C" fn fmi2SerializeFMUstate(
            c: Fmi2Component,
            fmu_state: Fmi2FMUstate,
            serialized_state: *mut c_char,
            size: usize,
        ) -> Fmi2Status {
            unsafe { cabi::serialize::<Fmi2Model>(c, fmu_state, serialized_state as *mut u8, size) }
        }

        #[no_mangle]
        pub unsafe extern "C" fn fmi2DeSerializeFMUstate(
            c: Fmi2Component,
            serialized_state: *const c_char,
            size: usize,
            fmu_state: *mut Fmi2FMUstate,
        ) -> Fmi2Status {
            unsafe { cabi::deserialize::<Fmi2Model>(c, serialized_state as *const u8, size, fmu_state) }
        }

        // ---------------------------------------------------------------------------------------------
        // Unsupported optional functions
        // ---------------------------------------------------------------------------------------------

        use cabi::unsupported;

        /// The partial derivatives of outputs with respect to inputs at the current communication
        /// point (the model's directional derivatives): dv_unknown = J dv_known.
        #[no_mangle]
        pub unsafe extern "C" fn fmi2GetDirectionalDerivative(
            c: Fmi2Component,
            v_unknown_ref: *const Fmi2ValueReference,
            n_unknown: usize,
            v_known_ref: *const Fmi2ValueReference,
            n_known: usize,
            dv_known: *const f64,
            dv_unknown: *mut f64,
        ) -> Fmi2Status {
            unsafe {
                cabi::derivative::<Fmi2Model>(
                    c,
                    Function::GetDirectionalDerivative,
                    false,
                    (v_unknown_ref, n_unknown),
                    (v_known_ref, n_known),
                    (dv_known, n_known),
                    (dv_unknown, n_unknown),
                    ["vUnknown_ref[]", "vKnown_ref[]", "dvKnown[]", "dvUnknown[]"],
                )
            }
        }

        #[no_mangle]
        pub unsafe extern "C" fn fmi2SetRealInputDerivatives(
            c: Fmi2Component,
            _vr: *const Fmi2ValueReference,
            _nvr: usize,
            _order: *const c_int,
            _value: *const f64,
        ) -> Fmi2Status {
            unsafe {
                unsupported::<Fmi2Model>(
                    c,
                    Function::SetRealInputDerivatives,
                    "canInterpolateInputs is false",
                )
            }
        }

        #[no_mangle]
        pub unsafe extern "C" fn fmi2GetRealOutputDerivatives(
            c: Fmi2Component,
            _vr: *const Fmi2ValueReference,
            _nvr: usize,
            _order: *const c_int,
            _value: *mut f64,
        ) -> Fmi2Status {
            unsafe {
                unsupported::<Fmi2Model>(
                    c,
                    Function::GetRealOutputDerivatives,
                    "maxOutputDerivativeOrder is 0",
                )
            }
        }

        #[no_mangle]
        pub unsafe extern "C" fn fmi2CancelStep(c: Fmi2Component) -> Fmi2Status {
            unsafe {
                unsupported::<Fmi2Model>(
                    c,
                    Function::CancelStep,
                    "fmi2DoStep never returns fmi2Pending",
                )
            }
        }

        // ---------------------------------------------------------------------------------------------
        // Co-simulation
        // ---------------------------------------------------------------------------------------------

        #[no_mangle]
        pub unsafe extern "C" fn fmi2DoStep(
            c: Fmi2Component,
            current_communication_point: f64,
            communication_step_size: f64,
            _no_set_fmu_state_prior_to_current_point: Fmi2Boolean,
        ) -> Fmi2Status {
            unsafe {
                with_instance::<Fmi2Model>(c, Function::DoStep, |comp| {
                    comp.instance
                        .do_step(current_communication_point, communication_step_size)
                })
            }
        }

        /// The status kind, or an error naming the raw value.
        fn kind(comp: &Component<Fmi2Model>, f: Function, raw: c_int) -> Result<StatusKind, Status> {
            StatusKind::from_raw(raw)
                .ok_or_else(|| reject(comp, f, &format!("unknown fmi2StatusKind {raw}")))
        }


        $crate::__fmi2_status_getter!(Fmi2Model, fmi2GetStatus, GetStatus, Fmi2Status, |comp, k, _v| comp
            .instance
            .get_other_status(Function::GetStatus, k));
        $crate::__fmi2_status_getter!(Fmi2Model,
            fmi2GetIntegerStatus,
            GetIntegerStatus,
            c_int,
            |comp, k, _v| comp
                .instance
                .get_other_status(Function::GetIntegerStatus, k)
        );
        $crate::__fmi2_status_getter!(Fmi2Model,
            fmi2GetStringStatus,
            GetStringStatus,
            *const c_char,
            |comp, k, _v| comp.instance.get_other_status(Function::GetStringStatus, k)
        );
        $crate::__fmi2_status_getter!(Fmi2Model, fmi2GetRealStatus, GetRealStatus, f64, |comp, k, v| comp
            .instance
            .get_real_status(k, v));
        $crate::__fmi2_status_getter!(Fmi2Model,
            fmi2GetBooleanStatus,
            GetBooleanStatus,
            Fmi2Boolean,
            |comp, k, v| {
                let mut b = false;
                let s = comp.instance.get_boolean_status(k, &mut b);
                if s <= Status::Warning {
                    *v = Fmi2Boolean::from(b);
                }
                s
            }
        );

        // ---------------------------------------------------------------------------------------------
        // Model Exchange
        // ---------------------------------------------------------------------------------------------

        /// `fmi2EventInfo`.
        #[repr(C)]
        pub struct Fmi2EventInfo {
            pub new_discrete_states_needed: Fmi2Boolean,
            pub terminate_simulation: Fmi2Boolean,
            pub nominals_of_continuous_states_changed: Fmi2Boolean,
            pub values_of_continuous_states_changed: Fmi2Boolean,
            pub next_event_time_defined: Fmi2Boolean,
            pub next_event_time: f64,
        }

        #[no_mangle]
        pub unsafe extern "C" fn fmi2EnterEventMode(c: Fmi2Component) -> Fmi2Status {
            unsafe {
                with_instance::<Fmi2Model>(c, Function::EnterEventMode, |comp| {
                    comp.instance.enter_event_mode()
                })
            }
        }

        #[no_mangle]
        pub unsafe extern "C" fn fmi2NewDiscreteStates(
            c: Fmi2Component,
            event_info: *mut Fmi2EventInfo,
        ) -> Fmi2Status {
            let f = Function::UpdateDiscreteStates;
            unsafe {
                with_instance::<Fmi2Model>(c, f, |comp| {
                    if event_info.is_null() {
                        return reject(comp, f, "fmi2EventInfo is NULL");
                    }
                    let mut terminate = false;
                    let s = comp.instance.update_discrete_states(&mut terminate);
                    if s <= Status::Warning {
                        *event_info = Fmi2EventInfo {
                            new_discrete_states_needed: 0,
                            terminate_simulation: Fmi2Boolean::from(terminate),
                            nominals_of_continuous_states_changed: 0,
                            values_of_continuous_states_changed: 0,
                            next_event_time_defined: 0,
                            next_event_time: 0.0,
                        };
                    }
                    s
                })
            }
        }

        #[no_mangle]
        pub unsafe extern "C" fn fmi2EnterContinuousTimeMode(c: Fmi2Component) -> Fmi2Status {
            unsafe {
                with_instance::<Fmi2Model>(c, Function::EnterContinuousTimeMode, |comp| {
                    comp.instance.enter_continuous_time_mode()
                })
            }
        }

        #[no_mangle]
        pub unsafe extern "C" fn fmi2CompletedIntegratorStep(
            c: Fmi2Component,
            _no_set_fmu_state_prior_to_current_point: Fmi2Boolean,
            enter_event_mode: *mut Fmi2Boolean,
            terminate_simulation: *mut Fmi2Boolean,
        ) -> Fmi2Status {
            let f = Function::CompletedIntegratorStep;
            unsafe {
                with_instance::<Fmi2Model>(c, f, |comp| {
                    if enter_event_mode.is_null() || terminate_simulation.is_null() {
                        return reject(comp, f, "enterEventMode or terminateSimulation is NULL");
                    }
                    let mut terminate = false;
                    let s = comp.instance.completed_integrator_step(&mut terminate);
                    *enter_event_mode = 0;
                    *terminate_simulation = Fmi2Boolean::from(terminate);
                    s
                })
            }
        }

        #[no_mangle]
        pub unsafe extern "C" fn fmi2SetTime(c: Fmi2Component, time: f64) -> Fmi2Status {
            unsafe { with_instance::<Fmi2Model>(c, Function::SetTime, |comp| comp.instance.set_time(time)) }
        }

        #[no_mangle]
        pub unsafe extern "C" fn fmi2SetContinuousStates(
            c: Fmi2Component,
            x: *const f64,
            nx: usize,
        ) -> Fmi2Status {
            unsafe { cabi::set_continuous_states::<Fmi2Model>(c, x, nx) }
        }

        #[no_mangle]
        pub unsafe extern "C" fn fmi2GetDerivatives(
            c: Fmi2Component,
            out: *mut f64,
            nx: usize,
        ) -> Fmi2Status {
            unsafe { cabi::state_array::<Fmi2Model>(c, cabi::StateArray::Derivatives, out, nx) }
        }

        #[no_mangle]
        pub unsafe extern "C" fn fmi2GetContinuousStates(
            c: Fmi2Component,
            out: *mut f64,
            nx: usize,
        ) -> Fmi2Status {
            unsafe { cabi::state_array::<Fmi2Model>(c, cabi::StateArray::States, out, nx) }
        }

        #[no_mangle]
        pub unsafe extern "C" fn fmi2GetNominalsOfContinuousStates(
            c: Fmi2Component,
            out: *mut f64,
            nx: usize,
        ) -> Fmi2Status {
            unsafe { cabi::state_array::<Fmi2Model>(c, cabi::StateArray::Nominals, out, nx) }
        }

        #[no_mangle]
        pub unsafe extern "C" fn fmi2GetEventIndicators(
            c: Fmi2Component,
            _event_indicators: *mut f64,
            ni: usize,
        ) -> Fmi2Status {
            unsafe {
                with_instance::<Fmi2Model>(c, Function::GetEventIndicators, |comp| {
                    comp.instance.get_event_indicators(ni)
                })
            }
        }
    };
}
