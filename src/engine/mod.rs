//! The evolution engine: a validated job specification and the iteration loop that repeats
//! forces → wear → new profile. Depends on [`crate::physics`]; knows nothing of I/O.

pub mod decay;
pub mod evolution;
pub mod receptance;
pub mod spec;
