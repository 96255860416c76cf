//! railwear: how rail roughness grows under traffic, and how much rail dampers slow it.
//!
//! The model follows Croft, Jones & Thompson (rail dampers and roughness growth) as specified
//! in `MODEL.md`: a finite element track (Timoshenko rail on pads, sleepers and ballast, with
//! optional rail dampers) → a first-order modal basis → receptance → (later layers) time-domain
//! wheel–rail interaction → frictional-work wear → roughness evolution.
//!
//! Data flows one way: [`physics`] (pure numerics) ← [`cli`] (the command line).

pub mod chart;
pub mod cli;
pub mod engine;
pub mod physics;
pub mod report;
pub mod service;
