//! The engine's error: why building a track context or running a job failed. Its own file so
//! that every engine module can return it without importing the evolution loop (no circle
//! between the context cache and the loop).

use crate::physics::interaction::InteractionError;
use crate::physics::modal::ModalError;
use crate::physics::roughness::RoughnessError;
use crate::physics::track::TrackError;

/// Why the engine failed.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum EngineError {
    /// The track model could not be built.
    #[error("track model: {0}")]
    Track(#[from] TrackError),
    /// The modal basis could not be formed.
    #[error("modal basis: {0}")]
    Modal(#[from] ModalError),
    /// The initial roughness could not be synthesised.
    #[error("roughness: {0}")]
    Roughness(#[from] RoughnessError),
    /// The interaction failed.
    #[error("interaction ({train}): {source}")]
    Interaction {
        /// Train label.
        train: String,
        /// Cause.
        source: InteractionError,
    },
    /// The job names a measured record whose data was not filled in (only the service can
    /// resolve a stored record).
    #[error(
        "initial_roughness.measured: record {0} is not resolved (submit the job to the service, \
         which fills in the record's data, or give initial_roughness.measured.data)"
    )]
    UnresolvedRecord(String),
    /// The job names a stored calibration whose K was not filled in.
    #[error(
        "wear_calibration: calibration {0} is not resolved (submit the job to the service, \
         which sets wear.coefficient to its K, or set wear.coefficient yourself)"
    )]
    UnresolvedCalibration(String),
    /// A state does not belong to this scenario.
    #[error("state does not fit this job: {0}")]
    BadState(String),
}
