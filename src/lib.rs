//! TailBoom: a helicopter tail-boom vibration model — the modal
//! Euler–Bernoulli cantilever of Batrakov et al. (2017) — and its FMI 2.0
//! Co-Simulation wrapper.
//!
//! The physics modules know nothing of FMI; `fmi` (the variable table, the
//! model instance and the C ABI) only translates and delegates.

#![deny(unsafe_op_in_unsafe_fn)]

pub mod boom;
pub mod error;
pub mod fmi;
pub mod load;
pub mod modes;
pub mod oscillator;
pub mod section;
pub mod simulation;

pub use boom::{Boom, BoomConfig, MAX_MODES};
pub use error::ParamError;
pub use load::{LoadShape, Loads, RotorLoad, STRIPS};
pub use modes::{ModeShape, Roots};
pub use section::{BoomGeometry, Section};
pub use simulation::{BoomState, RootLoads, Simulation};
