//! The FMI wrapper, FMI 2.0 and 3.0, Co-Simulation and Model Exchange: the variable table,
//! modelDescription.xml, the model instance with its state machine and FMU states (the FMI
//! semantics, once for both versions), the modal model files it reads, and
//! the C ABI, a thin front end per version.

pub mod abi;
pub mod calls;
pub mod defaults;
pub mod frf;
pub mod instance;
pub mod loads_file;
pub mod model;
pub mod modes_file;
pub mod packed;
pub mod readout;
pub mod refusal;
pub mod snapshot;
pub mod variables;
pub mod xml;
