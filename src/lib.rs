//! railwear: how rail roughness grows under traffic, and how much rail dampers slow it.
//!
//! The model follows Croft, Jones & Thompson (rail dampers and roughness growth), documented in
//! `docs/model.md`: a finite element track (Timoshenko rail on pads, sleepers and ballast, with
//! optional rail dampers) → a first-order modal basis → receptance → time-domain two-wheel
//! interaction over the current rail profile → frictional-work wear → new profile →
//! one-third-octave spectra and growth rates, repeated per iteration over a traffic mix.
//!
//! Data flows one way: [`physics`] (pure numerics) ← [`engine`] (the one route that runs a
//! step: track contexts, the evolution loop, studies) ← [`cli`], [`service`] and [`report`].
//! [`chart`] draws the SVG figures of the report, the studies ([`chart::study`]) and the
//! dashboard; [`provenance`] records what a committed result was made with. The modules:
//! [`physics`], [`engine`], [`chart`], [`cli`], [`service`], [`report`], [`provenance`].

pub mod chart;
pub mod cli;
pub mod engine;
pub mod physics;
pub mod provenance;
pub mod report;
pub mod service;
