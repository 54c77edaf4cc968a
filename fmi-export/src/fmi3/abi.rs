//! The C entry points of the FMI 3.0 API (common, Co-Simulation, Model Exchange), for any
//! model: `export_fmi3!(ModelType)` emits every function of `fmi3Functions.h` for a binary
//! serving `ModelType` (an [`FmuModel`](crate::core::model::FmuModel)), beside
//! [`export_fmi2!`](crate::export_fmi2). An FMI 3.0 binary is a cdylib crate whose source is one
//! invocation (in the rotorcraft workspace: `fmi3/`, `fmus/turbulence-fmi3`, `fmus/autopilot-fmi3`).
//!
//! They only translate (pointers to slices and strings, C enums and `bool`s) to the calls of the
//! version-neutral core [`Instance`](crate::core::instance::Instance). Interfaces:
//! Co-Simulation without Event Mode, intermediate update or clocks, and Model Exchange if the
//! model has it ([`FmuModel::enable_model_exchange`](crate::core::model::FmuModel::enable_model_exchange);
//! otherwise fmi3InstantiateModelExchange returns NULL with the model's message);
//! `fmi3InstantiateScheduledExecution` returns NULL with a message. The functions of features
//! the FMU does not offer return fmi3Error with "not supported" (after the calling-sequence
//! check). Every entry point runs under `catch_unwind` (a panic is fmi3Fatal and a log
//! message); a NULL instance is fmi3Error; so is a NULL array with a non-zero length (with a
//! message).
//!
//! Each FMU binary must export exactly the functions of its standard: invoke only this macro in
//! the cdylib crate of the FMI 3.0 binary, and `export_fmi2!` in another one (a cdylib exports
//! the `#[no_mangle]` functions of every crate it links).
//!
//! The `__fmi3_*` helper macros are expanded inside the module of `export_fmi3!` and use its
//! items (`Fmi3Model`, `Fmi3Instance`, `with_instance`, ...).

#[doc(hidden)]
#[macro_export]
macro_rules! __fmi3_getter {
    ($name:ident, $function:ident, $c_type:ty, $rust:ty, $default:expr, $method:ident, $to_c:expr) => {
        #[no_mangle]
        pub unsafe extern "C" fn $name(
            instance: Fmi3Instance,
            vr: *const Fmi3ValueReference,
            nvr: usize,
            values: *mut $c_type,
            n_values: usize,
        ) -> Fmi3Status {
            let f = Function::$function;
            unsafe {
                with_instance(instance, f, |comp| {
                    let (vrs, out) = match get_arrays(vr, nvr, values, n_values) {
                        Ok(p) => p,
                        Err(e) => return reject(comp, f, &e),
                    };
                    let mut got: Vec<$rust> = vec![$default; n_values];
                    let s = comp.instance.$method(vrs, &mut got);
                    if s <= Status::Warning {
                        let to_c = $to_c;
                        for (o, v) in out.iter_mut().zip(got) {
                            *o = to_c(v);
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
macro_rules! __fmi3_setter {
    ($name:ident, $function:ident, $c_type:ty, $method:ident, $from_c:expr) => {
        #[no_mangle]
        pub unsafe extern "C" fn $name(
            instance: Fmi3Instance,
            vr: *const Fmi3ValueReference,
            nvr: usize,
            values: *const $c_type,
            n_values: usize,
        ) -> Fmi3Status {
            let f = Function::$function;
            unsafe {
                with_instance(instance, f, |comp| {
                    let args = slice(vr, nvr, "valueReferences[]").and_then(|v| {
                        let from_c = $from_c;
                        let values = slice(values, n_values, "values[]")?
                            .iter()
                            .map(from_c)
                            .collect::<Result<Vec<_>, String>>()?;
                        Ok((v, values))
                    });
                    match args {
                        Ok((vrs, values)) => comp.instance.$method(vrs, &values),
                        Err(e) => reject(comp, f, &e),
                    }
                })
            }
        }
    };
}

/// The getters and setters of the types this FMU has no variables of: OK without value
/// references, else fmi3Error naming the variable's type (the other arguments are not read).
#[doc(hidden)]
#[macro_export]
macro_rules! __fmi3_other_type {
    ($($name:ident, $function:ident, $type_name:literal, ($($arg:ident: $ty:ty),*);)*) => {$(
        #[no_mangle]
        pub unsafe extern "C" fn $name(
            instance: Fmi3Instance,
            vr: *const Fmi3ValueReference,
            nvr: usize,
            $($arg: $ty),*
        ) -> Fmi3Status {
            $(let _ = $arg;)*
            let f = Function::$function;
            unsafe {
                with_instance(instance, f, |comp| match slice(vr, nvr, "valueReferences[]") {
                    Ok(vrs) => comp.instance.other_type(f, $type_name, vrs),
                    Err(e) => reject(comp, f, &e),
                })
            }
        }
    )*};
}

/// fmi3GetDirectionalDerivative (`adjoint` false) and fmi3GetAdjointDerivative (true): the
/// partial derivatives of outputs (and state derivatives) with respect to inputs (and states)
/// at the current point (the model's [`FmuModel::derivative`](crate::core::model::FmuModel::derivative)).
#[doc(hidden)]
#[macro_export]
macro_rules! __fmi3_derivative {
    ($name:ident, $function:ident, $adjoint:expr) => {
        #[no_mangle]
        pub unsafe extern "C" fn $name(
            instance: Fmi3Instance,
            unknowns: *const Fmi3ValueReference,
            n_unknowns: usize,
            knowns: *const Fmi3ValueReference,
            n_knowns: usize,
            seed: *const f64,
            n_seed: usize,
            sensitivity: *mut f64,
            n_sensitivity: usize,
        ) -> Fmi3Status {
            unsafe {
                cabi::derivative::<Fmi3Model>(
                    instance,
                    Function::$function,
                    $adjoint,
                    (unknowns, n_unknowns),
                    (knowns, n_knowns),
                    (seed, n_seed),
                    (sensitivity, n_sensitivity),
                    ["unknowns[]", "knowns[]", "seed[]", "sensitivity[]"],
                )
            }
        }
    };
}

/// Exported functions that answer fmi3Error "not supported: <why>" (after the calling-sequence
/// check), whatever their arguments.
#[doc(hidden)]
#[macro_export]
macro_rules! __fmi3_unsupported {
    ($($name:ident, $function:ident, $why:literal, ($($arg:ident: $ty:ty),*);)*) => {$(
        #[no_mangle]
        pub unsafe extern "C" fn $name(instance: Fmi3Instance, $($arg: $ty),*) -> Fmi3Status {
            $(let _ = $arg;)*
            unsafe { cabi::unsupported::<Fmi3Model>(instance, Function::$function, $why) }
        }
    )*};
}

/// Emits every FMI 3.0 C entry point (`fmi3Functions.h`: common, Co-Simulation, Model
/// Exchange, Scheduled Execution) for the model type `$model` into the module that invokes
/// it. Invoke it once per binary.
#[macro_export]
macro_rules! export_fmi3 {
    ($model:ty) => {
        use std::ffi::{c_char, c_int, c_void};
        use std::panic::catch_unwind;
        use std::path::PathBuf;
        use std::ptr;

        use $crate::cabi::{
            self, c_string, hand_out_strings, reject, slice, slice_mut, string, strings, CStatus,
        };
        use $crate::core::logger::{Logger, Sink, Status};
        use $crate::core::model::FmuModel;
        use $crate::core::state_machine::{Function, Version};

        /// The model this binary serves.
        type Fmi3Model = $model;
        type Instance = $crate::core::instance::Instance<Fmi3Model>;
        type Component = $crate::cabi::Component<Fmi3Model>;
        /// The `instantiationToken` of the model description.
        const GUID: &str = <Fmi3Model as FmuModel>::GUID;

        /// [`cabi::with_instance`] for this binary's model.
        unsafe fn with_instance(
            c: *mut c_void,
            function: Function,
            body: impl FnOnce(&mut Component) -> Status,
        ) -> CStatus {
            unsafe { cabi::with_instance::<Fmi3Model>(c, function, body) }
        }

        pub type Fmi3Instance = *mut c_void;
        pub type Fmi3FMUState = *mut c_void;
        pub type Fmi3Status = CStatus;
        pub type Fmi3ValueReference = u32;
        pub type Fmi3String = *const c_char;
        pub type Fmi3InstanceEnvironment = *mut c_void;

        /// `fmi3LogMessageCallback`.
        pub type Fmi3LogMessageCallback = Option<
            unsafe extern "C" fn(
                env: Fmi3InstanceEnvironment,
                status: Fmi3Status,
                category: Fmi3String,
                message: Fmi3String,
            ),
        >;

        /// Any callback this FMU never calls (intermediate update, clock update, preemption locks).
        pub type Fmi3UnusedCallback = Option<unsafe extern "C" fn()>;

        /// The logger sink that calls the importer's `logMessage`.
        fn sink(log: Fmi3LogMessageCallback, env: Fmi3InstanceEnvironment) -> Option<Sink> {
            let log = log?;
            Some(Box::new(move |s: Status, category: &str, message: &str| {
                let category = c_string(category);
                let message = c_string(message);
                // SAFETY: the importer's callback, called as FMI 3.0 specifies.
                unsafe { log(env, cabi::status(s), category.as_ptr(), message.as_ptr()) }
            }))
        }

        // ---------------------------------------------------------------------------------------------
        // Common functions
        // ---------------------------------------------------------------------------------------------

        #[no_mangle]
        pub extern "C" fn fmi3GetVersion() -> *const c_char {
            c"3.0".as_ptr()
        }

        #[no_mangle]
        pub unsafe extern "C" fn fmi3SetDebugLogging(
            instance: Fmi3Instance,
            logging_on: bool,
            n_categories: usize,
            categories: *const Fmi3String,
        ) -> Fmi3Status {
            let f = Function::SetDebugLogging;
            unsafe {
                with_instance(instance, f, |comp| {
                    match strings(categories, n_categories, "categories[]") {
                        Ok(names) => {
                            let names: Vec<&str> = names.iter().map(String::as_str).collect();
                            comp.instance.set_debug_logging(logging_on, &names)
                        }
                        Err(e) => reject(comp, f, &e),
                    }
                })
            }
        }

        #[no_mangle]
        pub unsafe extern "C" fn fmi3InstantiateCoSimulation(
            instance_name: Fmi3String,
            instantiation_token: Fmi3String,
            resource_path: Fmi3String,
            _visible: bool,
            logging_on: bool,
            event_mode_used: bool,
            _early_return_allowed: bool,
            _required_intermediate_variables: *const Fmi3ValueReference,
            _n_required_intermediate_variables: usize,
            instance_environment: Fmi3InstanceEnvironment,
            log_message: Fmi3LogMessageCallback,
            _intermediate_update: Fmi3UnusedCallback,
        ) -> Fmi3Instance {
            catch_unwind(|| unsafe {
                let logger = Logger::new(sink(log_message, instance_environment), logging_on);
                instantiate(
                    "fmi3InstantiateCoSimulation",
                    instance_name,
                    instantiation_token,
                    resource_path,
                    logger,
                    event_mode_used,
                )
                .map_or(ptr::null_mut(), Component::into_raw)
            })
            .unwrap_or(ptr::null_mut())
        }

        /// The checks of the instantiation functions and the new instance (`function` names it in
        /// messages).
        unsafe fn instantiate(
            function: &str,
            instance_name: Fmi3String,
            token: Fmi3String,
            resource_path: Fmi3String,
            logger: Logger,
            event_mode_used: bool,
        ) -> Option<Instance> {
            let fail = |message: String| {
                logger.status(Status::Error, &format!("{function}: {message}"));
                None
            };
            let name = match unsafe { string(instance_name, "instanceName") } {
                Ok(n) if !n.trim().is_empty() => n,
                Ok(_) => return fail("instanceName must not be empty".into()),
                Err(e) => return fail(e),
            };
            match unsafe { string(token, "instantiationToken") } {
                Ok(g) if g == GUID => {}
                Ok(g) => {
                    return fail(format!(
                        "instantiationToken \"{g}\" does not match the token of this FMU, {GUID} (wrong modelDescription.xml?)"
                    ))
                }
                Err(e) => return fail(e),
            }
            if event_mode_used {
                return fail(
                    "eventModeUsed = true is not supported: this FMU has no Event Mode (hasEventMode = false)"
                        .into(),
                );
            }
            let resources = if resource_path.is_null() {
                logger.status(
                    Status::Warning,
                    &format!("{function}: no resourcePath: only the built-in aircraft data and files given by path are available"),
                );
                None
            } else {
                match unsafe { string(resource_path, "resourcePath") } {
                    Ok(p) if p.is_empty() => return fail("resourcePath is empty".into()),
                    Ok(p) => Some(PathBuf::from(p)),
                    Err(e) => return fail(e),
                }
            };
            Some(Instance::of_version(
                Version::Fmi3,
                &name,
                resources,
                logger,
            ))
        }

        /// The instantiation function of an interface type this FMU does not offer: NULL, logged.
        unsafe fn refuse(
            function: &str,
            log_message: Fmi3LogMessageCallback,
            env: Fmi3InstanceEnvironment,
            why: &str,
        ) -> Fmi3Instance {
            let _ = catch_unwind(|| {
                Logger::new(sink(log_message, env), false)
                    .status(Status::Error, &format!("{function}: {why}"));
            });
            ptr::null_mut()
        }

        #[no_mangle]
        pub unsafe extern "C" fn fmi3InstantiateModelExchange(
            instance_name: Fmi3String,
            instantiation_token: Fmi3String,
            resource_path: Fmi3String,
            _visible: bool,
            logging_on: bool,
            instance_environment: Fmi3InstanceEnvironment,
            log_message: Fmi3LogMessageCallback,
        ) -> Fmi3Instance {
            catch_unwind(|| unsafe {
                let logger = Logger::new(sink(log_message, instance_environment), logging_on);
                let Some(instance) = instantiate(
                    "fmi3InstantiateModelExchange",
                    instance_name,
                    instantiation_token,
                    resource_path,
                    logger,
                    false,
                ) else {
                    return ptr::null_mut();
                };
                match instance.into_model_exchange() {
                    Ok(i) => Component::into_raw(i),
                    Err(e) => {
                        Logger::new(sink(log_message, instance_environment), logging_on)
                            .status(Status::Error, &format!("fmi3InstantiateModelExchange: {e}"));
                        ptr::null_mut()
                    }
                }
            })
            .unwrap_or(ptr::null_mut())
        }

        #[no_mangle]
        pub unsafe extern "C" fn fmi3InstantiateScheduledExecution(
            _instance_name: Fmi3String,
            _instantiation_token: Fmi3String,
            _resource_path: Fmi3String,
            _visible: bool,
            _logging_on: bool,
            instance_environment: Fmi3InstanceEnvironment,
            log_message: Fmi3LogMessageCallback,
            _clock_update: Fmi3UnusedCallback,
            _lock_preemption: Fmi3UnusedCallback,
            _unlock_preemption: Fmi3UnusedCallback,
        ) -> Fmi3Instance {
            unsafe {
                refuse(
                    "fmi3InstantiateScheduledExecution",
                    log_message,
                    instance_environment,
                    "Scheduled Execution is not supported by this FMU (no <ScheduledExecution> element)",
                )
            }
        }

        #[no_mangle]
        pub unsafe extern "C" fn fmi3FreeInstance(instance: Fmi3Instance) {
            unsafe { cabi::free::<Fmi3Model>(instance) }
        }

        #[no_mangle]
        pub unsafe extern "C" fn fmi3EnterInitializationMode(
            instance: Fmi3Instance,
            _tolerance_defined: bool,
            _tolerance: f64,
            start_time: f64,
            stop_time_defined: bool,
            stop_time: f64,
        ) -> Fmi3Status {
            unsafe {
                with_instance(instance, Function::EnterInitializationMode, |comp| {
                    let stop = stop_time_defined.then_some(stop_time);
                    match comp.instance.setup_experiment(start_time, stop) {
                        Status::Ok => comp.instance.enter_initialization_mode(),
                        failed => failed,
                    }
                })
            }
        }

        #[no_mangle]
        pub unsafe extern "C" fn fmi3ExitInitializationMode(instance: Fmi3Instance) -> Fmi3Status {
            unsafe {
                with_instance(instance, Function::ExitInitializationMode, |comp| {
                    comp.instance.exit_initialization_mode()
                })
            }
        }

        #[no_mangle]
        pub unsafe extern "C" fn fmi3Terminate(instance: Fmi3Instance) -> Fmi3Status {
            unsafe {
                with_instance(instance, Function::Terminate, |comp| {
                    comp.instance.terminate()
                })
            }
        }

        #[no_mangle]
        pub unsafe extern "C" fn fmi3Reset(instance: Fmi3Instance) -> Fmi3Status {
            unsafe { with_instance(instance, Function::Reset, |comp| comp.instance.reset()) }
        }

        // ---------------------------------------------------------------------------------------------
        // Getters and setters
        // ---------------------------------------------------------------------------------------------

        /// The value references and values of a getter (`n_values` must equal their count: every
        /// variable of this FMU is a scalar; the core checks it).
        unsafe fn get_arrays<'a, T>(
            vr: *const Fmi3ValueReference,
            nvr: usize,
            values: *mut T,
            n_values: usize,
        ) -> Result<(&'a [Fmi3ValueReference], &'a mut [T]), String> {
            unsafe {
                Ok((
                    slice(vr, nvr, "valueReferences[]")?,
                    slice_mut(values, n_values, "values[]")?,
                ))
            }
        }


        $crate::__fmi3_getter!(fmi3GetFloat64, GetReal, f64, f64, 0.0, get_real, |v: f64| v);
        $crate::__fmi3_getter!(
            fmi3GetInt32,
            GetInteger,
            i32,
            i32,
            0,
            get_integer,
            |v: i32| v
        );
        $crate::__fmi3_getter!(
            fmi3GetBoolean,
            GetBoolean,
            bool,
            bool,
            false,
            get_boolean,
            |v: bool| v
        );

        #[no_mangle]
        pub unsafe extern "C" fn fmi3GetString(
            instance: Fmi3Instance,
            vr: *const Fmi3ValueReference,
            nvr: usize,
            values: *mut Fmi3String,
            n_values: usize,
        ) -> Fmi3Status {
            let f = Function::GetString;
            unsafe {
                with_instance(instance, f, |comp| {
                    let (vrs, out) = match get_arrays(vr, nvr, values, n_values) {
                        Ok(p) => p,
                        Err(e) => return reject(comp, f, &e),
                    };
                    let mut got = vec![String::new(); n_values];
                    let s = comp.instance.get_string(vrs, &mut got);
                    if s <= Status::Warning {
                        hand_out_strings(comp, got, out);
                    }
                    s
                })
            }
        }


        $crate::__fmi3_setter!(fmi3SetFloat64, SetReal, f64, set_real, |v: &f64| Ok(*v));
        $crate::__fmi3_setter!(fmi3SetInt32, SetInteger, i32, set_integer, |v: &i32| Ok(*v));
        $crate::__fmi3_setter!(
            fmi3SetBoolean,
            SetBoolean,
            bool,
            set_boolean,
            |v: &bool| Ok(*v)
        );
        $crate::__fmi3_setter!(
            fmi3SetString,
            SetString,
            Fmi3String,
            set_string,
            |v: &Fmi3String| string(*v, "a string value")
        );


        $crate::__fmi3_other_type! {
            fmi3GetFloat32, GetFloat32, "Float32", (values: *mut f32, n: usize);
            fmi3GetInt8, GetInt8, "Int8", (values: *mut i8, n: usize);
            fmi3GetUInt8, GetUInt8, "UInt8", (values: *mut u8, n: usize);
            fmi3GetInt16, GetInt16, "Int16", (values: *mut i16, n: usize);
            fmi3GetUInt16, GetUInt16, "UInt16", (values: *mut u16, n: usize);
            fmi3GetUInt32, GetUInt32, "UInt32", (values: *mut u32, n: usize);
            fmi3GetInt64, GetInt64, "Int64", (values: *mut i64, n: usize);
            fmi3GetUInt64, GetUInt64, "UInt64", (values: *mut u64, n: usize);
            fmi3GetBinary, GetBinary, "Binary",
                (sizes: *mut usize, values: *mut *const u8, n: usize);
            fmi3SetFloat32, SetFloat32, "Float32", (values: *const f32, n: usize);
            fmi3SetInt8, SetInt8, "Int8", (values: *const i8, n: usize);
            fmi3SetUInt8, SetUInt8, "UInt8", (values: *const u8, n: usize);
            fmi3SetInt16, SetInt16, "Int16", (values: *const i16, n: usize);
            fmi3SetUInt16, SetUInt16, "UInt16", (values: *const u16, n: usize);
            fmi3SetUInt32, SetUInt32, "UInt32", (values: *const u32, n: usize);
            fmi3SetInt64, SetInt64, "Int64", (values: *const i64, n: usize);
            fmi3SetUInt64, SetUInt64, "UInt64", (values: *const u64, n: usize);
            fmi3SetBinary, SetBinary, "Binary",
                (sizes: *const usize, values: *const *const u8, n: usize);
        }

        // ---------------------------------------------------------------------------------------------
        // FMU states
        // ---------------------------------------------------------------------------------------------

        #[no_mangle]
        pub unsafe extern "C" fn fmi3GetFMUState(
            instance: Fmi3Instance,
            fmu_state: *mut Fmi3FMUState,
        ) -> Fmi3Status {
            unsafe { cabi::get_fmu_state::<Fmi3Model>(instance, fmu_state) }
        }

        #[no_mangle]
        pub unsafe extern "C" fn fmi3SetFMUState(
            instance: Fmi3Instance,
            fmu_state: Fmi3FMUState,
        ) -> Fmi3Status {
            unsafe { cabi::set_fmu_state::<Fmi3Model>(instance, fmu_state) }
        }

        #[no_mangle]
        pub unsafe extern "C" fn fmi3FreeFMUState(
            instance: Fmi3Instance,
            fmu_state: *mut Fmi3FMUState,
        ) -> Fmi3Status {
            unsafe { cabi::free_fmu_state::<Fmi3Model>(instance, fmu_state) }
        }

        #[no_mangle]
        pub unsafe extern "C" fn fmi3SerializedFMUStateSize(
            instance: Fmi3Instance,
            fmu_state: Fmi3FMUState,
            size: *mut usize,
        ) -> Fmi3Status {
            unsafe { cabi::serialized_size::<Fmi3Model>(instance, fmu_state, size) }
        }

        #[no_mangle]
        pub unsafe extern "C" fn fmi3SerializeFMUState(
            instance: Fmi3Instance,
            fmu_state: Fmi3FMUState,
            serialized_state: *mut u8,
            size: usize,
        ) -> Fmi3Status {
            unsafe { cabi::serialize::<Fmi3Model>(instance, fmu_state, serialized_state, size) }
        }

        #[no_mangle]
        pub unsafe extern "C" fn fmi3DeserializeFMUState(
            instance: Fmi3Instance,
            serialized_state: *const u8,
            size: usize,
            fmu_state: *mut Fmi3FMUState,
        ) -> Fmi3Status {
            unsafe { cabi::deserialize::<Fmi3Model>(instance, serialized_state, size, fmu_state) }
        }

        // ---------------------------------------------------------------------------------------------
        // Co-simulation
        // ---------------------------------------------------------------------------------------------

        /// Write `value` to `p` if it is not NULL.
        unsafe fn put<T>(p: *mut T, value: T) {
            if !p.is_null() {
                // SAFETY: a non-null output argument points to a T (FMI contract).
                unsafe { *p = value };
            }
        }

        #[no_mangle]
        pub unsafe extern "C" fn fmi3DoStep(
            instance: Fmi3Instance,
            current_communication_point: f64,
            communication_step_size: f64,
            _no_set_fmu_state_prior_to_current_point: bool,
            event_handling_needed: *mut bool,
            terminate_simulation: *mut bool,
            early_return: *mut bool,
            last_successful_time: *mut f64,
        ) -> Fmi3Status {
            unsafe {
                with_instance(instance, Function::DoStep, |comp| {
                    let s = comp
                        .instance
                        .do_step(current_communication_point, communication_step_size);
                    put(event_handling_needed, false);
                    put(early_return, false);
                    put(terminate_simulation, comp.instance.wants_to_terminate());
                    put(last_successful_time, comp.instance.last_successful_time());
                    s
                })
            }
        }

        #[no_mangle]
        pub unsafe extern "C" fn fmi3GetDoStepDiscardedStatus(
            instance: Fmi3Instance,
            terminate_simulation: *mut bool,
            last_successful_time: *mut f64,
        ) -> Fmi3Status {
            unsafe {
                with_instance(instance, Function::GetDoStepDiscardedStatus, |comp| {
                    let mut out = (false, 0.0);
                    let s = comp.instance.do_step_discarded_status(&mut out);
                    if s <= Status::Warning {
                        put(terminate_simulation, out.0);
                        put(last_successful_time, out.1);
                    }
                    s
                })
            }
        }

        // ---------------------------------------------------------------------------------------------
        // Derivatives
        // ---------------------------------------------------------------------------------------------


        $crate::__fmi3_derivative!(
            fmi3GetDirectionalDerivative,
            GetDirectionalDerivative,
            false
        );
        $crate::__fmi3_derivative!(fmi3GetAdjointDerivative, GetAdjointDerivative, true);

        // ---------------------------------------------------------------------------------------------
        // Fmi3Model Exchange
        // ---------------------------------------------------------------------------------------------

        #[no_mangle]
        pub unsafe extern "C" fn fmi3EnterEventMode(instance: Fmi3Instance) -> Fmi3Status {
            unsafe {
                with_instance(instance, Function::EnterEventMode, |comp| {
                    comp.instance.enter_event_mode()
                })
            }
        }

        #[no_mangle]
        pub unsafe extern "C" fn fmi3UpdateDiscreteStates(
            instance: Fmi3Instance,
            discrete_states_need_update: *mut bool,
            terminate_simulation: *mut bool,
            nominals_changed: *mut bool,
            values_changed: *mut bool,
            next_event_time_defined: *mut bool,
            next_event_time: *mut f64,
        ) -> Fmi3Status {
            unsafe {
                with_instance(instance, Function::UpdateDiscreteStates, |comp| {
                    let mut terminate = false;
                    let s = comp.instance.update_discrete_states(&mut terminate);
                    if s <= Status::Warning {
                        put(discrete_states_need_update, false);
                        put(terminate_simulation, terminate);
                        put(nominals_changed, false);
                        put(values_changed, false);
                        put(next_event_time_defined, false);
                        put(next_event_time, 0.0);
                    }
                    s
                })
            }
        }

        #[no_mangle]
        pub unsafe extern "C" fn fmi3EnterContinuousTimeMode(instance: Fmi3Instance) -> Fmi3Status {
            unsafe {
                with_instance(instance, Function::EnterContinuousTimeMode, |comp| {
                    comp.instance.enter_continuous_time_mode()
                })
            }
        }

        #[no_mangle]
        pub unsafe extern "C" fn fmi3CompletedIntegratorStep(
            instance: Fmi3Instance,
            _no_set_fmu_state_prior_to_current_point: bool,
            enter_event_mode: *mut bool,
            terminate_simulation: *mut bool,
        ) -> Fmi3Status {
            unsafe {
                with_instance(instance, Function::CompletedIntegratorStep, |comp| {
                    let mut terminate = false;
                    let s = comp.instance.completed_integrator_step(&mut terminate);
                    put(enter_event_mode, false);
                    put(terminate_simulation, terminate);
                    s
                })
            }
        }

        #[no_mangle]
        pub unsafe extern "C" fn fmi3SetTime(instance: Fmi3Instance, time: f64) -> Fmi3Status {
            unsafe {
                with_instance(instance, Function::SetTime, |comp| {
                    comp.instance.set_time(time)
                })
            }
        }

        #[no_mangle]
        pub unsafe extern "C" fn fmi3SetContinuousStates(
            instance: Fmi3Instance,
            x: *const f64,
            nx: usize,
        ) -> Fmi3Status {
            unsafe { cabi::set_continuous_states::<Fmi3Model>(instance, x, nx) }
        }

        #[no_mangle]
        pub unsafe extern "C" fn fmi3GetContinuousStateDerivatives(
            instance: Fmi3Instance,
            out: *mut f64,
            n: usize,
        ) -> Fmi3Status {
            unsafe { cabi::state_array::<Fmi3Model>(instance, cabi::StateArray::Derivatives, out, n) }
        }

        #[no_mangle]
        pub unsafe extern "C" fn fmi3GetContinuousStates(
            instance: Fmi3Instance,
            out: *mut f64,
            n: usize,
        ) -> Fmi3Status {
            unsafe { cabi::state_array::<Fmi3Model>(instance, cabi::StateArray::States, out, n) }
        }

        #[no_mangle]
        pub unsafe extern "C" fn fmi3GetNominalsOfContinuousStates(
            instance: Fmi3Instance,
            out: *mut f64,
            n: usize,
        ) -> Fmi3Status {
            unsafe { cabi::state_array::<Fmi3Model>(instance, cabi::StateArray::Nominals, out, n) }
        }

        #[no_mangle]
        pub unsafe extern "C" fn fmi3GetEventIndicators(
            instance: Fmi3Instance,
            _event_indicators: *mut f64,
            n: usize,
        ) -> Fmi3Status {
            unsafe {
                with_instance(instance, Function::GetEventIndicators, |comp| {
                    comp.instance.get_event_indicators(n)
                })
            }
        }

        /// fmi3GetNumberOfContinuousStates / fmi3GetNumberOfEventIndicators.
        unsafe fn number(instance: Fmi3Instance, f: Function, out: *mut usize) -> Fmi3Status {
            unsafe {
                with_instance(instance, f, |comp| {
                    if out.is_null() {
                        return reject(comp, f, "the output argument is NULL");
                    }
                    comp.instance.get_number(f, &mut *out)
                })
            }
        }

        #[no_mangle]
        pub unsafe extern "C" fn fmi3GetNumberOfContinuousStates(
            instance: Fmi3Instance,
            n: *mut usize,
        ) -> Fmi3Status {
            unsafe { number(instance, Function::GetNumberOfContinuousStates, n) }
        }

        #[no_mangle]
        pub unsafe extern "C" fn fmi3GetNumberOfEventIndicators(
            instance: Fmi3Instance,
            n: *mut usize,
        ) -> Fmi3Status {
            unsafe { number(instance, Function::GetNumberOfEventIndicators, n) }
        }

        // ---------------------------------------------------------------------------------------------
        // Functions of features this FMU does not offer
        // ---------------------------------------------------------------------------------------------


        $crate::__fmi3_unsupported! {
            fmi3EnterStepMode, EnterStepMode,
                "hasEventMode is false: fmi3ExitInitializationMode enters Step Mode", ();
            fmi3EnterConfigurationMode, EnterConfigurationMode,
                "this FMU has no structural parameters", ();
            fmi3ExitConfigurationMode, ExitConfigurationMode,
                "this FMU has no structural parameters", ();
            fmi3EvaluateDiscreteStates, EvaluateDiscreteStates,
                "providesEvaluateDiscreteStates is false", ();
            fmi3GetNumberOfVariableDependencies, GetNumberOfVariableDependencies,
                "the dependencies are declared in <ModelStructure>", (vr: u32, n: *mut usize);
            fmi3GetVariableDependencies, GetVariableDependencies,
                "the dependencies are declared in <ModelStructure>",
                (vr: u32, a: *mut usize, b: *mut u32, c: *mut usize, d: *mut c_int, n: usize);
            fmi3GetOutputDerivatives, GetRealOutputDerivatives, "maxOutputDerivativeOrder is 0",
                (vr: *const u32, nvr: usize, o: *const i32, v: *mut f64, n: usize);
            fmi3ActivateModelPartition, ActivateModelPartition, "this FMU has no clocks",
                (clock: u32, t: f64);
            fmi3GetClock, GetClock, "this FMU has no clocks", (vr: *const u32, nvr: usize, v: *mut bool);
            fmi3SetClock, SetClock, "this FMU has no clocks",
                (vr: *const u32, nvr: usize, v: *const bool);
            fmi3GetIntervalDecimal, GetIntervalDecimal, "this FMU has no clocks",
                (vr: *const u32, nvr: usize, i: *mut f64, q: *mut c_int);
            fmi3GetIntervalFraction, GetIntervalFraction, "this FMU has no clocks",
                (vr: *const u32, nvr: usize, c: *mut u64, r: *mut u64, q: *mut c_int);
            fmi3GetShiftDecimal, GetShiftDecimal, "this FMU has no clocks",
                (vr: *const u32, nvr: usize, s: *mut f64);
            fmi3GetShiftFraction, GetShiftFraction, "this FMU has no clocks",
                (vr: *const u32, nvr: usize, c: *mut u64, r: *mut u64);
            fmi3SetIntervalDecimal, SetIntervalDecimal, "this FMU has no clocks",
                (vr: *const u32, nvr: usize, i: *const f64);
            fmi3SetIntervalFraction, SetIntervalFraction, "this FMU has no clocks",
                (vr: *const u32, nvr: usize, c: *const u64, r: *const u64);
            fmi3SetShiftDecimal, SetShiftDecimal, "this FMU has no clocks",
                (vr: *const u32, nvr: usize, s: *const f64);
            fmi3SetShiftFraction, SetShiftFraction, "this FMU has no clocks",
                (vr: *const u32, nvr: usize, c: *const u64, r: *const u64);
        }
    };
}
