//! A cooperative stop request for long computations: the caller keeps one end, the numerics
//! check the other at their checkpoints (between frequencies, between bands, between study
//! points) and return early with an "interrupted" error. Setting it never changes a result
//! that completes: a computation either finishes with the same bits as without it or stops.

use std::sync::Arc;
use std::sync::atomic::{AtomicBool, Ordering};

/// A shared stop flag (cheap to clone; every clone sees the same flag).
#[derive(Clone, Debug, Default)]
pub struct Interrupt(Arc<AtomicBool>);

impl Interrupt {
    /// A flag that is not set.
    pub fn new() -> Self {
        Self::default()
    }

    /// Asks every computation holding this flag to stop at its next checkpoint.
    pub fn set(&self) {
        self.0.store(true, Ordering::Release);
    }

    /// Whether a stop was asked for.
    pub fn is_set(&self) -> bool {
        self.0.load(Ordering::Acquire)
    }
}
