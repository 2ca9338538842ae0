//! The FMI 2.0 Co-Simulation state machine as one table: which function may
//! be called in which phase.

use super::instance::Phase::{self, *};

/// Declares [`Call`] and `Call::ALL` from one list, so that ALL is complete.
macro_rules! calls {
    ($($name:ident),* $(,)?) => {
        /// The FMI functions that act on an instance.
        #[derive(Clone, Copy, Debug, PartialEq, Eq)]
        pub enum Call {
            $($name),*
        }

        impl Call {
            /// Every call, for tests that probe them all.
            pub const ALL: [Call; [$(stringify!($name)),*].len()] = [$(Call::$name),*];
        }
    };
}

calls! {
    SetDebugLogging,
    SetupExperiment,
    EnterInitializationMode,
    ExitInitializationMode,
    Terminate,
    Reset,
    FreeInstance,
    GetReal,
    GetInteger,
    GetBoolean,
    GetString,
    SetReal,
    SetInteger,
    SetBoolean,
    SetString,
    GetFmuState,
    SetFmuState,
    FreeFmuState,
    SerializedFmuStateSize,
    SerializeFmuState,
    DeserializeFmuState,
    GetDirectionalDerivative,
    SetRealInputDerivatives,
    GetRealOutputDerivatives,
    DoStep,
    CancelStep,
    GetStatus,
    GetRealStatus,
    GetIntegerStatus,
    GetBooleanStatus,
    GetStringStatus,
}

const ANY_BUT_FATAL: &[Phase] = &[Instantiated, Initialization, StepComplete, Terminated];
const READABLE: &[Phase] = &[Initialization, StepComplete, Terminated];
const WRITABLE: &[Phase] = &[Instantiated, Initialization, StepComplete];

impl Call {
    /// The phases in which the call is legal (FMI 2.0, section 4.2.4).
    pub fn allowed(self) -> &'static [Phase] {
        use Call::*;
        match self {
            SetDebugLogging | Reset => ANY_BUT_FATAL,
            FreeInstance => &[Instantiated, Initialization, StepComplete, Terminated, Fatal],
            SetupExperiment | EnterInitializationMode => &[Instantiated],
            ExitInitializationMode => &[Initialization],
            Terminate | DoStep => &[StepComplete],
            GetReal | GetInteger | GetBoolean | GetString | GetDirectionalDerivative => READABLE,
            SetReal | SetInteger | SetBoolean | SetString | SetRealInputDerivatives => WRITABLE,
            GetFmuState
            | SetFmuState
            | FreeFmuState
            | SerializedFmuStateSize
            | SerializeFmuState
            | DeserializeFmuState => ANY_BUT_FATAL,
            GetRealOutputDerivatives
            | GetStatus
            | GetRealStatus
            | GetIntegerStatus
            | GetBooleanStatus
            | GetStringStatus => &[StepComplete, Terminated],
            // steps never stay in progress: there is nothing to cancel
            CancelStep => &[],
        }
    }

    /// The C function's name, for log messages.
    pub fn name(self) -> String {
        let debug = format!("{self:?}").replace("FmuState", "FMUstate").replace("Deserialize", "DeSerialize");
        format!("fmi2{debug}")
    }
}
