//! `GET /v1/reference/roughness-limit`: the ISO 3095:2013 rail roughness limit spectrum.

use axum::Router;
use axum::routing::get;
use axum::{Json, response::IntoResponse};
use serde::Serialize;

use crate::physics::bands::{ISO3095_LIMIT_DB, nominal_centres_m};
use crate::service::state::AppState;

/// Routes of this resource.
pub fn routes() -> Router<AppState> {
    Router::new().route("/v1/reference/roughness-limit", get(limit))
}

/// The limit spectrum.
#[derive(Serialize)]
struct Limit {
    standard: &'static str,
    unit: &'static str,
    /// Nominal one-third-octave band centre wavelengths, m (longest first).
    wavelength_m: Vec<f64>,
    /// Limit level per band, dB re 1 µm.
    level_db: Vec<f64>,
}

async fn limit() -> impl IntoResponse {
    Json(Limit {
        standard: "ISO 3095:2013",
        unit: "dB re 1 µm",
        wavelength_m: nominal_centres_m().to_vec(),
        level_db: ISO3095_LIMIT_DB.to_vec(),
    })
}
