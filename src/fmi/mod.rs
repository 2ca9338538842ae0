//! The FMI 2.0 wrapper, Co-Simulation and Model Exchange: the variable table, modelDescription.xml,
//! the model instance with its state machine, FMU states, and the C ABI.

pub mod abi;
pub mod calls;
pub mod instance;
pub mod model;
pub mod readout;
pub mod snapshot;
pub mod variables;
pub mod xml;
