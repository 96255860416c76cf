//! The HTTP API: one module per resource, each owning its routes, merged in [`routes`]. The
//! composition root ([`crate::service::app`]) adds the dashboard and the middleware.

use axum::Router;
use axum::middleware::from_fn_with_state;

use crate::service::state::AppState;

pub mod calibrations;
pub mod charts;
pub mod decay;
pub mod events;
pub mod health;
pub mod iterations;
pub mod jobs;
pub mod limit;
pub mod noise;
pub mod optimisation_events;
pub mod optimisations;
pub mod receptance;
pub mod reference;
pub mod resolve;
pub mod roughness;
pub mod spectra;
pub mod studies;
pub mod svg;
pub mod watch;

/// Every API route (without the service-wide middleware). The costly ones — those that
/// compute on request: receptance, decay, charts, study results, calibrations, a job's
/// limit crossing, noise history and spectra (with the initial roughness) — are behind the per-client
/// rate limit ([`crate::service::ratelimit`]) and compute on the admission-controlled pool
/// ([`crate::service::admission`]).
pub fn routes(state: &AppState) -> Router<AppState> {
    let costly = Router::new()
        .merge(receptance::routes())
        .merge(decay::routes())
        .merge(studies::costly())
        .merge(calibrations::costly())
        .merge(limit::costly())
        .merge(noise::costly())
        .merge(spectra::costly())
        .merge(charts::routes())
        .route_layer(from_fn_with_state(
            state.clone(),
            crate::service::middleware::limit_costly,
        ));
    Router::new()
        .merge(jobs::routes())
        .merge(events::routes())
        .merge(iterations::routes())
        .merge(studies::routes())
        .merge(optimisations::routes())
        .merge(optimisation_events::routes())
        .merge(reference::routes())
        .merge(roughness::routes())
        .merge(calibrations::routes())
        .merge(health::routes())
        .merge(costly)
}
