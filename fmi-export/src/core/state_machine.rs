//! The calling sequence of FMI 2.0 (FMI 2.0.4, 3.2.3 Model Exchange, 4.2.4 Co-Simulation) and
//! FMI 3.0 (FMI 3.0.2, 3.2 Model Exchange, 4.2 Co-Simulation): the states of an instance and,
//! per function, the states in which it may be called (the masks of modelica/Reference-FMUs).
//! A Co-Simulation instance never reaches EventMode or ContinuousTimeMode, a Model Exchange
//! instance never reaches the Step states, so one mask per function serves both interfaces.

/// The state of an instance (Co-Simulation: Step*, Model Exchange: EventMode,
/// ContinuousTimeMode).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum State {
    /// Before instantiation and after freeing.
    StartAndEnd,
    /// Instantiated, before initialization.
    Instantiated,
    /// Between enter and exit initialization mode.
    InitializationMode,
    /// Co-Simulation: ready for the next step.
    StepComplete,
    /// Co-Simulation: an asynchronous step runs (never here).
    StepInProgress,
    /// Co-Simulation: a step failed (fmi2Discard with terminate).
    StepFailed,
    /// Co-Simulation: a step was cancelled.
    StepCanceled,
    /// After terminate.
    Terminated,
    /// After an Error: only reset, free and the status functions.
    Error,
    /// After a Fatal: only free.
    Fatal,
    /// Model Exchange: event mode.
    EventMode,
    /// Model Exchange: continuous-time mode.
    ContinuousTimeMode,
}

impl State {
    /// Every state (in the order of their codes: new states are appended).
    pub const ALL: [State; 12] = [
        State::StartAndEnd,
        State::Instantiated,
        State::InitializationMode,
        State::StepComplete,
        State::StepInProgress,
        State::StepFailed,
        State::StepCanceled,
        State::Terminated,
        State::Error,
        State::Fatal,
        State::EventMode,
        State::ContinuousTimeMode,
    ];

    const fn bit(self) -> u16 {
        1 << self as u16
    }

    /// The byte that stands for this state in a serialized FMU state.
    pub fn code(self) -> u8 {
        self as u8
    }

    /// The state of a code written by [`State::code`].
    pub fn from_code(code: u8) -> Option<State> {
        State::ALL.get(usize::from(code)).copied()
    }
}

use State::*;

const fn mask(states: &[State]) -> u16 {
    let mut m = 0;
    let mut i = 0;
    while i < states.len() {
        m |= states[i].bit();
        i += 1;
    }
    m
}

/// The Model Exchange states after initialization.
const ME: u16 = mask(&[EventMode, ContinuousTimeMode]);
const ANY_BUT_START: u16 = ME
    | mask(&[
        Instantiated,
        InitializationMode,
        StepComplete,
        StepInProgress,
        StepFailed,
        StepCanceled,
        Terminated,
        Error,
    ]);
const FREE: u16 = ME
    | mask(&[
        Instantiated,
        InitializationMode,
        StepComplete,
        StepFailed,
        StepCanceled,
        Terminated,
        Error,
    ]);
const GET: u16 = ME
    | mask(&[
        InitializationMode,
        StepComplete,
        StepFailed,
        StepCanceled,
        Terminated,
        Error,
    ]);
const STATUS: u16 = mask(&[StepComplete, StepInProgress, StepFailed, Terminated]);

/// The FMI version an instance serves: it names the functions in messages and picks their masks.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum Version {
    /// FMI 2.0 (`fmi2*`).
    Fmi2,
    /// FMI 3.0 (`fmi3*`).
    Fmi3,
}

macro_rules! functions {
    ($($variant:ident => $name2:literal, $mask2:expr, $name3:literal, $mask3:expr;)*) => {
        /// A function of the FMI 2.0 or 3.0 API, version-neutral: the same operation of the core
        /// under its name in each version (`""`: the version has no such function; its mask is
        /// then empty).
        #[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
        pub enum Function {
            $(#[doc = concat!("`", $name2, "` / `", $name3, "`")] $variant,)*
        }

        impl Function {
            /// Every function of either version.
            pub const ALL: &'static [Function] = &[$(Function::$variant,)*];

            /// The C name in `version` (`""` if that version has no such function).
            pub fn name_in(self, version: Version) -> &'static str {
                match (self, version) {
                    $((Function::$variant, Version::Fmi2) => $name2,
                      (Function::$variant, Version::Fmi3) => $name3,)*
                }
            }

            fn mask(self, version: Version) -> u16 {
                match (self, version) {
                    $((Function::$variant, Version::Fmi2) => $mask2,
                      (Function::$variant, Version::Fmi3) => $mask3,)*
                }
            }
        }
    };
}

/// The states of FMI 3.0 Co-Simulation in which getters work: also Instantiated (parameters;
/// an output there is an error saying the instance is not initialized), as the Reference FMUs.
const GET3: u16 = GET | Instantiated.bit();
const SET: u16 = ME | mask(&[Instantiated, InitializationMode, StepComplete]);
/// Model Exchange: the evaluation functions (derivatives, states, event indicators).
const EVAL: u16 = ME | mask(&[Terminated, Error]);
/// Optional FMI 3.0 functions this FMU does not support: callable in any state but the start,
/// where they answer "not supported".
const UNSUPPORTED3: u16 = ANY_BUT_START;

// FMI 3.0 names map the states as: StepComplete = Step Mode, StepFailed = the step-discarded
// state of the Reference FMUs (after an fmi3DoStep returned fmi3Discard with
// terminateSimulation); this FMU has no Event Mode (eventModeUsed is not offered) and no
// Configuration Mode (no structural parameters).
functions! {
    GetTypesPlatform => "fmi2GetTypesPlatform", ANY_BUT_START | StartAndEnd.bit(), "", 0;
    GetVersion => "fmi2GetVersion", ANY_BUT_START | StartAndEnd.bit(),
        "fmi3GetVersion", ANY_BUT_START | StartAndEnd.bit();
    SetDebugLogging => "fmi2SetDebugLogging", ANY_BUT_START, "fmi3SetDebugLogging", ANY_BUT_START;
    Instantiate => "fmi2Instantiate", StartAndEnd.bit(),
        "fmi3InstantiateCoSimulation", StartAndEnd.bit();
    FreeInstance => "fmi2FreeInstance", FREE, "fmi3FreeInstance", FREE;
    // FMI 3.0 passes the experiment to fmi3EnterInitializationMode.
    SetupExperiment => "fmi2SetupExperiment", Instantiated.bit(),
        "fmi3EnterInitializationMode", Instantiated.bit();
    EnterInitializationMode => "fmi2EnterInitializationMode", Instantiated.bit(),
        "fmi3EnterInitializationMode", Instantiated.bit();
    ExitInitializationMode => "fmi2ExitInitializationMode", InitializationMode.bit(),
        "fmi3ExitInitializationMode", InitializationMode.bit();
    Terminate => "fmi2Terminate", ME | mask(&[StepComplete, StepFailed]),
        "fmi3Terminate", ME | mask(&[StepComplete, StepFailed]);
    Reset => "fmi2Reset", FREE, "fmi3Reset", FREE;
    GetReal => "fmi2GetReal", GET, "fmi3GetFloat64", GET3;
    GetInteger => "fmi2GetInteger", GET, "fmi3GetInt32", GET3;
    GetBoolean => "fmi2GetBoolean", GET, "fmi3GetBoolean", GET3;
    GetString => "fmi2GetString", GET, "fmi3GetString", GET3;
    SetReal => "fmi2SetReal", SET, "fmi3SetFloat64", SET;
    SetInteger => "fmi2SetInteger", SET, "fmi3SetInt32", SET;
    SetBoolean => "fmi2SetBoolean", SET, "fmi3SetBoolean", SET;
    SetString => "fmi2SetString", SET, "fmi3SetString", SET;
    GetFMUstate => "fmi2GetFMUstate", FREE, "fmi3GetFMUState", FREE;
    SetFMUstate => "fmi2SetFMUstate", FREE, "fmi3SetFMUState", FREE;
    FreeFMUstate => "fmi2FreeFMUstate", FREE, "fmi3FreeFMUState", FREE;
    SerializedFMUstateSize => "fmi2SerializedFMUstateSize", FREE,
        "fmi3SerializedFMUStateSize", FREE;
    SerializeFMUstate => "fmi2SerializeFMUstate", FREE, "fmi3SerializeFMUState", FREE;
    DeSerializeFMUstate => "fmi2DeSerializeFMUstate", FREE, "fmi3DeserializeFMUState", FREE;
    GetDirectionalDerivative => "fmi2GetDirectionalDerivative", GET,
        "fmi3GetDirectionalDerivative", GET;
    GetAdjointDerivative => "", 0, "fmi3GetAdjointDerivative", GET;
    SetRealInputDerivatives => "fmi2SetRealInputDerivatives", SET, "", 0;
    GetRealOutputDerivatives => "fmi2GetRealOutputDerivatives",
        mask(&[StepComplete, StepFailed, StepCanceled, Terminated, Error]),
        "fmi3GetOutputDerivatives", mask(&[StepComplete, StepFailed, Terminated, Error]);
    DoStep => "fmi2DoStep", StepComplete.bit(), "fmi3DoStep", StepComplete.bit();
    CancelStep => "fmi2CancelStep", StepInProgress.bit(), "", 0;
    GetStatus => "fmi2GetStatus", STATUS, "", 0;
    GetRealStatus => "fmi2GetRealStatus", STATUS, "", 0;
    GetIntegerStatus => "fmi2GetIntegerStatus", STATUS, "", 0;
    GetBooleanStatus => "fmi2GetBooleanStatus", STATUS, "", 0;
    GetStringStatus => "fmi2GetStringStatus", STATUS, "", 0;
    GetDoStepDiscardedStatus => "", 0,
        "fmi3GetDoStepDiscardedStatus", mask(&[StepComplete, StepFailed]);
    // Model Exchange (FMI 3.0 Co-Simulation has no Event Mode here: fmi3EnterEventMode in Step
    // Mode answers "not supported").
    EnterEventMode => "fmi2EnterEventMode", ME,
        "fmi3EnterEventMode", ContinuousTimeMode.bit() | StepComplete.bit();
    UpdateDiscreteStates => "fmi2NewDiscreteStates", EventMode.bit(),
        "fmi3UpdateDiscreteStates", EventMode.bit();
    EnterContinuousTimeMode => "fmi2EnterContinuousTimeMode", EventMode.bit(),
        "fmi3EnterContinuousTimeMode", EventMode.bit();
    CompletedIntegratorStep => "fmi2CompletedIntegratorStep", ContinuousTimeMode.bit(),
        "fmi3CompletedIntegratorStep", ContinuousTimeMode.bit();
    SetTime => "fmi2SetTime", ME, "fmi3SetTime", ME;
    SetContinuousStates => "fmi2SetContinuousStates", ContinuousTimeMode.bit(),
        "fmi3SetContinuousStates", ContinuousTimeMode.bit();
    GetContinuousStateDerivatives => "fmi2GetDerivatives", EVAL,
        "fmi3GetContinuousStateDerivatives", EVAL | InitializationMode.bit();
    GetEventIndicators => "fmi2GetEventIndicators", EVAL | InitializationMode.bit(),
        "fmi3GetEventIndicators", EVAL | InitializationMode.bit();
    GetContinuousStates => "fmi2GetContinuousStates", EVAL | InitializationMode.bit(),
        "fmi3GetContinuousStates", EVAL | InitializationMode.bit();
    GetNominalsOfContinuousStates => "fmi2GetNominalsOfContinuousStates",
        EVAL | Instantiated.bit(),
        "fmi3GetNominalsOfContinuousStates", EVAL | Instantiated.bit() | InitializationMode.bit();
    GetNumberOfEventIndicators => "", 0, "fmi3GetNumberOfEventIndicators", ANY_BUT_START;
    GetNumberOfContinuousStates => "", 0, "fmi3GetNumberOfContinuousStates", ANY_BUT_START;
    // FMI 3.0 functions of features this FMU does not offer (see UNSUPPORTED3).
    EnterStepMode => "", 0, "fmi3EnterStepMode", UNSUPPORTED3;
    EnterConfigurationMode => "", 0, "fmi3EnterConfigurationMode", UNSUPPORTED3;
    ExitConfigurationMode => "", 0, "fmi3ExitConfigurationMode", UNSUPPORTED3;
    EvaluateDiscreteStates => "", 0, "fmi3EvaluateDiscreteStates", UNSUPPORTED3;
    GetVariableDependencies => "", 0, "fmi3GetVariableDependencies", UNSUPPORTED3;
    GetNumberOfVariableDependencies => "", 0, "fmi3GetNumberOfVariableDependencies", UNSUPPORTED3;
    InstantiateModelExchange => "", 0, "fmi3InstantiateModelExchange", StartAndEnd.bit();
    InstantiateScheduledExecution => "", 0, "fmi3InstantiateScheduledExecution",
        StartAndEnd.bit();
    ActivateModelPartition => "", 0, "fmi3ActivateModelPartition", UNSUPPORTED3;
    // The FMI 3.0 types this FMU has no variables of: a call with value references is an error
    // naming the type of each.
    GetFloat32 => "", 0, "fmi3GetFloat32", GET3;
    GetInt8 => "", 0, "fmi3GetInt8", GET3;
    GetUInt8 => "", 0, "fmi3GetUInt8", GET3;
    GetInt16 => "", 0, "fmi3GetInt16", GET3;
    GetUInt16 => "", 0, "fmi3GetUInt16", GET3;
    GetUInt32 => "", 0, "fmi3GetUInt32", GET3;
    GetInt64 => "", 0, "fmi3GetInt64", GET3;
    GetUInt64 => "", 0, "fmi3GetUInt64", GET3;
    GetBinary => "", 0, "fmi3GetBinary", GET3;
    SetFloat32 => "", 0, "fmi3SetFloat32", SET;
    SetInt8 => "", 0, "fmi3SetInt8", SET;
    SetUInt8 => "", 0, "fmi3SetUInt8", SET;
    SetInt16 => "", 0, "fmi3SetInt16", SET;
    SetUInt16 => "", 0, "fmi3SetUInt16", SET;
    SetUInt32 => "", 0, "fmi3SetUInt32", SET;
    SetInt64 => "", 0, "fmi3SetInt64", SET;
    SetUInt64 => "", 0, "fmi3SetUInt64", SET;
    SetBinary => "", 0, "fmi3SetBinary", SET;
    // Clocks: this FMU has none.
    GetClock => "", 0, "fmi3GetClock", UNSUPPORTED3;
    SetClock => "", 0, "fmi3SetClock", UNSUPPORTED3;
    GetIntervalDecimal => "", 0, "fmi3GetIntervalDecimal", UNSUPPORTED3;
    GetIntervalFraction => "", 0, "fmi3GetIntervalFraction", UNSUPPORTED3;
    GetShiftDecimal => "", 0, "fmi3GetShiftDecimal", UNSUPPORTED3;
    GetShiftFraction => "", 0, "fmi3GetShiftFraction", UNSUPPORTED3;
    SetIntervalDecimal => "", 0, "fmi3SetIntervalDecimal", UNSUPPORTED3;
    SetIntervalFraction => "", 0, "fmi3SetIntervalFraction", UNSUPPORTED3;
    SetShiftDecimal => "", 0, "fmi3SetShiftDecimal", UNSUPPORTED3;
    SetShiftFraction => "", 0, "fmi3SetShiftFraction", UNSUPPORTED3;
}

impl Function {
    /// The FMI 2.0 C name (the FMI 2.0 layer and its tests).
    pub fn name(self) -> &'static str {
        self.name_in(Version::Fmi2)
    }

    /// True if the function may be called in `state` (FMI 2.0).
    pub fn allowed_in(self, state: State) -> bool {
        self.allowed_in_version(Version::Fmi2, state)
    }

    /// True if the function may be called in `state` under `version`.
    pub fn allowed_in_version(self, version: Version, state: State) -> bool {
        self.mask(version) & state.bit() != 0
    }

    /// The functions of `version`.
    pub fn of(version: Version) -> impl Iterator<Item = Function> {
        Function::ALL
            .iter()
            .copied()
            .filter(move |f| !f.name_in(version).is_empty())
    }

    /// `Ok` if allowed (FMI 2.0), else the "Illegal call sequence" message.
    pub fn check(self, state: State) -> Result<(), String> {
        self.check_in(Version::Fmi2, state)
    }

    /// `Ok` if allowed under `version`, else the "Illegal call sequence" message naming the
    /// function, the state and the states it may be called in.
    pub fn check_in(self, version: Version, state: State) -> Result<(), String> {
        if self.allowed_in_version(version, state) {
            return Ok(());
        }
        let allowed: Vec<String> = State::ALL
            .iter()
            .filter(|s| self.allowed_in_version(version, **s))
            .map(|s| format!("{s:?}"))
            .collect();
        Err(format!(
            "{}: Illegal call sequence: called in state {state:?}, allowed in {}",
            self.name_in(version),
            if allowed.is_empty() {
                "no state (not available in this FMI version)".to_string()
            } else {
                allowed.join(", ")
            }
        ))
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn do_step_only_after_initialization() {
        assert!(Function::DoStep.allowed_in(StepComplete));
        for s in [
            Instantiated,
            InitializationMode,
            StepFailed,
            Terminated,
            Error,
        ] {
            assert!(!Function::DoStep.allowed_in(s), "{s:?}");
        }
        let msg = Function::DoStep.check(Instantiated).unwrap_err();
        assert!(
            msg.starts_with("fmi2DoStep: Illegal call sequence")
                && msg.contains("Instantiated")
                && msg.contains("allowed in StepComplete"),
            "{msg}"
        );
    }

    #[test]
    fn masks_follow_the_reference_fmus() {
        assert!(Function::SetupExperiment.allowed_in(Instantiated));
        assert!(!Function::SetupExperiment.allowed_in(InitializationMode));
        assert!(Function::GetReal.allowed_in(InitializationMode));
        assert!(!Function::GetReal.allowed_in(Instantiated));
        assert!(Function::GetReal.allowed_in(Error));
        assert!(Function::SetReal.allowed_in(StepComplete));
        assert!(!Function::SetReal.allowed_in(Terminated));
        assert!(Function::SetFMUstate.allowed_in(Instantiated));
        assert!(Function::Reset.allowed_in(Error));
        assert!(Function::Terminate.allowed_in(StepFailed));
        assert!(!Function::Terminate.allowed_in(Instantiated));
        assert!(Function::GetBooleanStatus.allowed_in(StepFailed));
        // Nothing but freeing is possible after a fatal error.
        for f in Function::ALL {
            assert!(!f.allowed_in(Fatal), "{f:?}");
            assert!(!f.allowed_in_version(Version::Fmi3, Fatal), "{f:?}");
        }
    }

    #[test]
    fn state_codes_round_trip() {
        for s in State::ALL {
            assert_eq!(State::from_code(s.code()), Some(s));
        }
        assert_eq!(State::from_code(200), None);
    }

    #[test]
    fn the_exported_functions_are_the_fmi2_cs_set() {
        assert_eq!(Function::of(Version::Fmi2).count(), 44, "common, CS and ME");
        assert!(Function::of(Version::Fmi2).all(|f| f.name().starts_with("fmi2")));
        assert!(Function::of(Version::Fmi3).all(|f| f.name_in(Version::Fmi3).starts_with("fmi3")));
    }
}
