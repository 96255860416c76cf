//! The HTTP API: one module per resource, each owning its routes, merged in [`routes`]. The
//! composition root ([`crate::service::app`]) adds the dashboard and the middleware.

use axum::Router;

use super::AppState;

pub mod decay;
pub mod events;
pub mod health;
pub mod iterations;
pub mod jobs;
pub mod receptance;
pub mod reference;
pub mod roughness;
pub mod spectra;
pub mod studies;

/// Every API route (without middleware).
pub fn routes() -> Router<AppState> {
    Router::new()
        .merge(jobs::routes())
        .merge(events::routes())
        .merge(iterations::routes())
        .merge(spectra::routes())
        .merge(studies::routes())
        .merge(receptance::routes())
        .merge(decay::routes())
        .merge(reference::routes())
        .merge(roughness::routes())
        .merge(health::routes())
}
