//! The evolution engine: validated job and study specifications, the track contexts shared
//! between them, and the one route that runs a step (forces → wear → new profile). Depends on
//! [`crate::physics`]; knows nothing of I/O.
//!
//! The job [`spec`] and its validation into a scenario; the engine's [`error`]; the track
//! [`context`] cache; the [`evolution`] loop (resumable iterations) and its jobs run in
//! [`crate::physics::parallel`] within a thread budget; passages and days to the ISO 3095 [`limit`]; the
//! [`receptance`] and [`decay`] reports of a track; the tangential [`contact`] diagnostic; the rail damper's [`absorber`]s against the elastomer temperature; the analysis of a measured [`record`] and
//! the wear-coefficient fit to two of them ([`calibrate`]); [`study`] expansion, metrics and
//! aggregation; the [`optimise`]r that searches job-spec fields for the best metric under
//! constraints; the per-seed statistics ([`stat`]) of studies and the paper report; and the
//! exact byte form of f64 sequences ([`codec`]).

pub mod absorber;
pub mod calibrate;
pub mod codec;
pub mod contact;
pub mod context;
pub mod decay;
pub mod error;
pub mod evolution;
pub mod limit;
pub mod noise;
pub mod optimise;
pub mod receptance;
pub mod record;
pub mod spec;
pub mod stat;
pub mod study;
pub mod track_choice;
