//! The FMI 2.0 Co-Simulation calling sequence (FMI 2.0.4, 4.2.4): the states of an instance and,
//! per function, the states in which it may be called (the masks of modelica/Reference-FMUs).

/// The state of a co-simulation instance.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum State {
    StartAndEnd,
    Instantiated,
    InitializationMode,
    StepComplete,
    StepInProgress,
    StepFailed,
    StepCanceled,
    Terminated,
    Error,
    Fatal,
}

impl State {
    /// Every state.
    pub const ALL: [State; 10] = [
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

const ANY_BUT_START: u16 = mask(&[
    Instantiated,
    InitializationMode,
    StepComplete,
    StepInProgress,
    StepFailed,
    StepCanceled,
    Terminated,
    Error,
]);
const FREE: u16 = mask(&[
    Instantiated,
    InitializationMode,
    StepComplete,
    StepFailed,
    StepCanceled,
    Terminated,
    Error,
]);
const GET: u16 = mask(&[
    InitializationMode,
    StepComplete,
    StepFailed,
    StepCanceled,
    Terminated,
    Error,
]);
const STATUS: u16 = mask(&[StepComplete, StepInProgress, StepFailed, Terminated]);

macro_rules! functions {
    ($($variant:ident => $name:literal, $mask:expr;)*) => {
        /// An fmi2 function of the common and co-simulation APIs.
        #[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
        pub enum Function {
            $(#[doc = $name] $variant,)*
        }

        impl Function {
            /// Every function the FMU exports.
            pub const ALL: &'static [Function] = &[$(Function::$variant,)*];

            /// The C name.
            pub fn name(self) -> &'static str {
                match self {
                    $(Function::$variant => $name,)*
                }
            }

            fn mask(self) -> u16 {
                match self {
                    $(Function::$variant => $mask,)*
                }
            }
        }
    };
}

functions! {
    GetTypesPlatform => "fmi2GetTypesPlatform", ANY_BUT_START | StartAndEnd.bit();
    GetVersion => "fmi2GetVersion", ANY_BUT_START | StartAndEnd.bit();
    SetDebugLogging => "fmi2SetDebugLogging", ANY_BUT_START;
    Instantiate => "fmi2Instantiate", StartAndEnd.bit();
    FreeInstance => "fmi2FreeInstance", FREE;
    SetupExperiment => "fmi2SetupExperiment", Instantiated.bit();
    EnterInitializationMode => "fmi2EnterInitializationMode", Instantiated.bit();
    ExitInitializationMode => "fmi2ExitInitializationMode", InitializationMode.bit();
    Terminate => "fmi2Terminate", mask(&[StepComplete, StepFailed]);
    Reset => "fmi2Reset", FREE;
    GetReal => "fmi2GetReal", GET;
    GetInteger => "fmi2GetInteger", GET;
    GetBoolean => "fmi2GetBoolean", GET;
    GetString => "fmi2GetString", GET;
    SetReal => "fmi2SetReal", mask(&[Instantiated, InitializationMode, StepComplete]);
    SetInteger => "fmi2SetInteger", mask(&[Instantiated, InitializationMode, StepComplete]);
    SetBoolean => "fmi2SetBoolean", mask(&[Instantiated, InitializationMode, StepComplete]);
    SetString => "fmi2SetString", mask(&[Instantiated, InitializationMode, StepComplete]);
    GetFMUstate => "fmi2GetFMUstate", FREE;
    SetFMUstate => "fmi2SetFMUstate", FREE;
    FreeFMUstate => "fmi2FreeFMUstate", FREE;
    SerializedFMUstateSize => "fmi2SerializedFMUstateSize", FREE;
    SerializeFMUstate => "fmi2SerializeFMUstate", FREE;
    DeSerializeFMUstate => "fmi2DeSerializeFMUstate", FREE;
    GetDirectionalDerivative => "fmi2GetDirectionalDerivative", GET;
    SetRealInputDerivatives => "fmi2SetRealInputDerivatives",
        mask(&[Instantiated, InitializationMode, StepComplete]);
    GetRealOutputDerivatives => "fmi2GetRealOutputDerivatives",
        mask(&[StepComplete, StepFailed, StepCanceled, Terminated, Error]);
    DoStep => "fmi2DoStep", StepComplete.bit();
    CancelStep => "fmi2CancelStep", StepInProgress.bit();
    GetStatus => "fmi2GetStatus", STATUS;
    GetRealStatus => "fmi2GetRealStatus", STATUS;
    GetIntegerStatus => "fmi2GetIntegerStatus", STATUS;
    GetBooleanStatus => "fmi2GetBooleanStatus", STATUS;
    GetStringStatus => "fmi2GetStringStatus", STATUS;
}

impl Function {
    /// True if the function may be called in `state`.
    pub fn allowed_in(self, state: State) -> bool {
        self.mask() & state.bit() != 0
    }

    /// `Ok` if allowed, else the "Illegal call sequence" message naming the function, the state
    /// and the states it may be called in.
    pub fn check(self, state: State) -> Result<(), String> {
        if self.allowed_in(state) {
            return Ok(());
        }
        let allowed: Vec<String> = State::ALL
            .iter()
            .filter(|s| self.allowed_in(**s))
            .map(|s| format!("{s:?}"))
            .collect();
        Err(format!(
            "{}: Illegal call sequence: called in state {state:?}, allowed in {}",
            self.name(),
            allowed.join(", ")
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
        assert_eq!(Function::ALL.len(), 34);
        assert!(Function::ALL.iter().all(|f| f.name().starts_with("fmi2")));
    }
}
