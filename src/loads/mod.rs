//! The boom's loads, beside its structure, in pure safe Rust (no FMI): one
//! file per aerodynamic element, its closed forms beside it.
//!
//! The main rotor's wake acting on the boom:
//! - `rotor`: the blade-element rotor (thrust, torque, hub moments, trim);
//! - `inflow`: uniform momentum inflow (Glauert) with a linear fore-aft skew;
//! - `pitt_peters`: the three-state dynamic inflow, advanced in time;
//! - `vortex_cylinder`: the skewed semi-infinite cylinder of tangential vorticity (mean wake);
//! - `vortex_segment`: a straight vortex segment with a Vatistas core (Biot–Savart);
//! - `helix`: the prescribed tip-vortex helices, one per blade, on segments (blade passage);
//! - `strip`: the boom's strips, circular cylinders in crossflow;
//! - `wake`: rotor + inflow + wake + boom placement → induced velocity and strip loads.
//!
//! Frame (the rotor's disk frame): origin at the hub, x aft in the disk plane
//! (along the boom), y to starboard, z up the shaft. The blades turn
//! counter-clockwise seen from above; azimuth ψ = 0 points aft.
//!
//! A periodic load file of the user's own (docs/loads-file.md), beside the wake
//! (its azimuth is eq. (2)'s blade-passage angle over N, not the frame's above):
//! - `table`: the file, parsed and checked;
//! - `period`: the period its table covers, its header's or `loads.period`'s, and the grid closed on it;
//! - `fourier`: its harmonics per station and axis, with the fit's residual;
//! - `distribution`: a load linear between stations, on the modes and summed;
//! - `file`: the load file as the boom's configuration holds it, made periodic loads on its families.
//!
//! One periodic load, whatever made it, and its three producers:
//! - `periodic`: harmonics of an angle, per mode and per side (where each side's resultant acts);
//! - `turning`: a periodic load on a family in motion, each harmonic integrated exactly;
//! - `main_rotor`: eq. (2), its harmonics in closed form, on the vertical plane;
//! - `tail_rotor`: the tail rotor's thrust and torque at the tip;
//! - `file`: a load file's, above.

pub mod distribution;
pub mod file;
pub mod fourier;
pub mod helix;
pub mod inflow;
pub mod main_rotor;
pub mod period;
pub mod periodic;
pub mod pitt_peters;
pub mod rotor;
pub mod strip;
pub mod table;
pub mod tail_rotor;
pub mod turning;
pub mod vortex_cylinder;
pub mod vortex_segment;
pub mod wake;

pub use rotor::{Control, Flight, Rotor, RotorState};
pub use wake::{BoomPlacement, Wake, WakeConfig, WakeModel};

/// A point or a velocity in the disk frame.
pub type Vec3 = nalgebra::Vector3<f64>;

use crate::error::ParamError;

/// `Ok(())` if `value` is finite, else an error naming it.
pub(crate) fn finite(name: &'static str, value: f64) -> Result<(), ParamError> {
    ParamError::require(name, value, value.is_finite(), "must be finite")
}

/// `Ok(())` if `value` is finite and > 0, else an error naming it.
pub(crate) fn positive(name: &'static str, value: f64) -> Result<(), ParamError> {
    ParamError::require(name, value, value > 0.0 && value.is_finite(), "must be finite and > 0")
}

/// A rotor's parameters: every value finite, the frequency ≥ 0, 1…16 blades.
pub(crate) fn check_rotor(
    finite: &[(&'static str, f64)],
    (f_name, f): (&'static str, f64),
    (n_name, n): (&'static str, u32),
) -> Result<(), ParamError> {
    for &(name, v) in finite {
        ParamError::require(name, v, v.is_finite(), "must be finite")?;
    }
    ParamError::require(f_name, f, f >= 0.0, "must be >= 0")?;
    ParamError::require(n_name, n.into(), (1..=16).contains(&n), "must be 1…16 blades")
}
