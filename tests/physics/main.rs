//! The physics layer against independent truth: Timoshenko elements, the FE track model,
//! the wheel–rail interaction and the track decay rate (docs/model.md). One test binary
//! per layer (they link and start once); run in release mode (`cargo test --release --test
//! physics`).

mod clip;
mod contact;
mod decay;
mod element;
mod interaction;
mod rail_loss;
mod track_model;
