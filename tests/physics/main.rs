//! The physics layer against independent truth: Timoshenko elements, the FE track model,
//! the wheel–rail interaction and the track decay rate (docs/model.md). One test binary
//! per layer (they link and start once); run in release mode (`cargo test --release --test
//! physics`).

mod analytic;
mod bands;
mod clip;
mod contact;
mod damper;
mod decay;
mod element;
mod interaction;
mod interrupt;
mod kalker3d;
mod measured;
mod noise;
mod profile;
mod rail_loss;
mod roughness;
mod spectrum;
mod temperature;
mod track;
mod track_model;
mod wear;
