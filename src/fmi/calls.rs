//! The FMI 2.0 state machines, Co-Simulation and Model Exchange, as one
//! table: which function may be called in which phase. The two interfaces'
//! running phases are disjoint (step mode; event and continuous-time mode),
//! so one table serves both.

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
    EnterEventMode,
    NewDiscreteStates,
    EnterContinuousTimeMode,
    CompletedIntegratorStep,
    SetTime,
    SetContinuousStates,
    GetDerivatives,
    GetEventIndicators,
    GetContinuousStates,
    GetNominalsOfContinuousStates,
}

const ANY_BUT_FATAL: &[Phase] = &[Instantiated, Initialization, StepComplete, Terminated, EventMode, ContinuousTime];
const READABLE: &[Phase] = &[Initialization, StepComplete, Terminated, EventMode, ContinuousTime];
const WRITABLE: &[Phase] = &[Instantiated, Initialization, StepComplete, EventMode, ContinuousTime];
const ME_READABLE: &[Phase] = &[Initialization, EventMode, ContinuousTime, Terminated];

impl Call {
    /// The phases in which the call is legal (FMI 2.0, sections 3.2.3 and 4.2.4).
    pub fn allowed(self) -> &'static [Phase] {
        use Call::*;
        match self {
            SetDebugLogging | Reset => ANY_BUT_FATAL,
            FreeInstance => &[Instantiated, Initialization, StepComplete, Terminated, Fatal, EventMode, ContinuousTime],
            SetupExperiment | EnterInitializationMode => &[Instantiated],
            ExitInitializationMode => &[Initialization],
            Terminate => &[StepComplete, EventMode, ContinuousTime],
            DoStep => &[StepComplete],
            EnterEventMode => &[EventMode, ContinuousTime],
            NewDiscreteStates | EnterContinuousTimeMode => &[EventMode],
            CompletedIntegratorStep | SetContinuousStates => &[ContinuousTime],
            SetTime => &[EventMode, ContinuousTime],
            GetDerivatives | GetEventIndicators | GetContinuousStates | GetNominalsOfContinuousStates => ME_READABLE,
            GetReal | GetInteger | GetBoolean | GetString | GetDirectionalDerivative => READABLE,
            SetReal | SetInteger | SetBoolean | SetString => WRITABLE,
            SetRealInputDerivatives => &[Instantiated, Initialization, StepComplete],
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
