//! The queue's domain types: a claim and its fencing token, what a worker stores per
//! iteration and what a reaper pass did. The queue's methods ([`super::queue`]) implement the
//! semantics of [`crate::service::queue`] on them; a fenced write that did not happen is
//! [`StoreError::LeaseLost`].

use super::{JobId, StoreError};

/// A job handed to a worker by `Store::claim`.
#[derive(Clone, Debug)]
pub struct Claimed {
    /// Job id.
    pub id: JobId,
    /// Fencing token of this claim.
    pub owner: String,
    /// Normalised spec JSON.
    pub spec_json: String,
    /// Iterations requested.
    pub iterations: u32,
    /// Last stored iteration.
    pub iterations_done: u32,
    /// Wheel passages of the stored iterations.
    pub cumulative_passes: f64,
    /// This claim's attempt number (1-based).
    pub attempt: i64,
}

/// Everything stored for one iteration.
#[derive(Clone, Debug)]
pub struct IterationRecord {
    /// Iteration number (1-based).
    pub iteration: u32,
    /// Wheel passages after it.
    pub cumulative_passes: f64,
    /// `IterationResult` JSON.
    pub result_json: String,
    /// Roughness levels, dB re 1 µm.
    pub roughness_db: Vec<f64>,
    /// Growth rates, per wheel passage.
    pub growth_per_pass: Vec<f64>,
    /// Force levels, dB re 1 N, in the `store::force_layout` order.
    pub force_db: Vec<f64>,
    /// Uniform wear depth of the iteration, m.
    pub mean_depth_m: f64,
    /// Rms of the applied fluctuating wear, m.
    pub rms_fluctuation_m: f64,
    /// Largest |applied fluctuating wear|, m.
    pub max_fluctuation_m: f64,
    /// Whether any wheel lost contact.
    pub contact_lost: bool,
    /// Window profile: first position, m.
    pub window_x0_m: f64,
    /// Window profile: spacing, m.
    pub dx_m: f64,
    /// Window profile heights, m.
    pub window_profile: Vec<f64>,
    /// The whole rail profile (little-endian f64) to resume from.
    pub resume_profile: Vec<u8>,
}

/// What the worker should do after storing an iteration.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum AfterStore {
    /// Go on with the next iteration.
    Continue,
    /// That was the last iteration: the job has succeeded.
    Finished,
    /// A client asked to cancel: stop (and call `Store::finish_cancelled`).
    CancelRequested,
}

/// What one reaper pass did.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub struct Reaped {
    /// Jobs with an expired lease put back in the queue.
    pub requeued: u64,
    /// Jobs with an expired lease and no attempts left, failed (or cancelled if asked).
    pub ended: u64,
    /// Finished jobs deleted by retention.
    pub purged: u64,
}

/// The outcome of a write fenced on the lease owner: exactly one row, or the lease was lost.
pub(crate) fn fenced(rows_affected: u64) -> Result<(), StoreError> {
    if rows_affected == 1 {
        Ok(())
    } else {
        Err(StoreError::LeaseLost)
    }
}
