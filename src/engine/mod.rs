//! The evolution engine: validated job and study specifications, the track contexts shared
//! between them, and the one route that runs a step (forces → wear → new profile). Depends on
//! [`crate::physics`]; knows nothing of I/O.

pub mod calibrate;
pub mod context;
pub mod decay;
pub mod evolution;
pub mod limit;
pub mod parallel;
pub mod receptance;
pub mod record;
pub mod spec;
pub mod study;
