//! The boom's physics in pure safe Rust, from structure to motion:
//! - `section`: the cross-section formulas (the paper's §5 or standard thin wall);
//! - `structure`: the boom as built: taper, concentrated masses (on the axis or off it), root flexibility,
//!   and which planes the offset masses couple into one family;
//! - `modes`: the uniform clamped boom's cantilever modes in closed form;
//! - `fe`: numerical modes of any other boom, its coupled planes assembled together (hierarchical elements);
//! - `model_file`: a boom's modal model as a file (`tailboom-modes`), parsed and checked;
//! - `sampled`: a mode component given at stations (a model file's), cubic or linear between them;
//! - `shape`: one component of a mode shape, whichever way it was computed;
//! - `basis`: one family's modes, a component in each of its planes, with every load projection on them;
//! - `export`: a parametric boom written as a modal model file;
//! - `given`: the boom of a modal model file, its modes one family of all three planes;
//! - `boom`: the configured boom, with a basis per family (a plane each, or planes coupled);
//! - `family`: one family's modes in motion;
//! - `load`, `oscillator`, `simulation`: the held loads, the exact step, the boom in motion;
//! - `frf`: the boom in the frequency domain, H(iω) of its exact linear part.

pub mod basis;
pub mod boom;
pub mod export;
pub mod family;
pub mod fe;
pub mod frf;
pub mod given;
pub mod load;
pub mod model_file;
pub mod modes;
pub mod oscillator;
pub mod sampled;
pub mod section;
pub mod shape;
pub mod simulation;
pub mod structure;

pub use crate::loads::{main_rotor::RotorLoad, tail_rotor::TailRotor};
pub use boom::{Boom, BoomConfig, MAX_MODES};
pub use load::{LoadShape, Loads, STRIPS};
pub use modes::{ModeShape, Roots};
pub use section::{BoomGeometry, Section};
pub use simulation::{BoomState, RootLoads, Simulation};
pub use structure::{Plane, PointMass, GAUGES, MASSES};
