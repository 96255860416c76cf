//! Why noise could not be computed: the one error of `physics::noise` (its own file, so
//! that every part of the model returns it without importing the model's root).

use crate::physics::receptance::ReceptanceError;

/// Why noise could not be computed.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum NoiseError {
    /// A parameter or input is out of range.
    #[error("{field} = {value} is out of range: {allowed}")]
    OutOfRange {
        /// Field name.
        field: String,
        /// Value given.
        value: f64,
        /// What is allowed.
        allowed: &'static str,
    },
    /// A frequency response failed.
    #[error(transparent)]
    Receptance(#[from] ReceptanceError),
    /// The caller's interrupt was set.
    #[error("interrupted")]
    Interrupted,
}
