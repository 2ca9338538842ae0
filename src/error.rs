//! The one error type of the physics: which parameter, which value, why.

use thiserror::Error;

/// A rejected model parameter. `name` is the FMU variable name, so that the
/// FMI layer can report it unchanged.
#[derive(Clone, Debug, PartialEq, Error)]
#[error("parameter {name} = {value} is invalid: {reason}")]
pub struct ParamError {
    pub name: &'static str,
    pub value: f64,
    pub reason: String,
}

impl ParamError {
    pub fn new(name: &'static str, value: f64, reason: impl Into<String>) -> Self {
        ParamError { name, value, reason: reason.into() }
    }

    /// `Ok(())` when `ok`, else the error for `name = value`.
    pub fn require(name: &'static str, value: f64, ok: bool, reason: &str) -> Result<(), ParamError> {
        if ok {
            Ok(())
        } else {
            Err(ParamError::new(name, value, reason))
        }
    }
}
