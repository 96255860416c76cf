//! `GET /healthz` (the process answers), `GET /readyz` (the store answers and every worker
//! runs) and `GET /openapi.yaml` (the hand-written contract).

use std::sync::atomic::Ordering;

use axum::extract::State;
use axum::http::{HeaderValue, header};
use axum::response::IntoResponse;
use axum::routing::get;
use axum::{Json, Router};
use serde_json::json;

use crate::service::error::ApiError;
use crate::service::state::AppState;

/// The OpenAPI 3.1 document of this service.
pub const OPENAPI_YAML: &str = include_str!("../../../api/openapi.yaml");

/// Routes of this resource.
pub fn routes() -> Router<AppState> {
    probes().route("/openapi.yaml", get(openapi))
}

/// `/healthz` and `/readyz` alone (a worker's health port serves these and `/metrics`).
pub fn probes() -> Router<AppState> {
    Router::new()
        .route("/healthz", get(healthz))
        .route("/readyz", get(readyz))
}

async fn healthz() -> impl IntoResponse {
    Json(json!({ "status": "ok" }))
}

async fn readyz(State(state): State<AppState>) -> Result<impl IntoResponse, ApiError> {
    if state.shutdown.is_cancelled() {
        return Err(ApiError::Unavailable("shutting down".to_string()));
    }
    state
        .store
        .ping()
        .await
        .map_err(|e| ApiError::Unavailable(format!("store unreachable: {e}")))?;
    let alive = state.workers_alive.load(Ordering::SeqCst);
    let want = state.config.workers as usize;
    if alive < want {
        return Err(ApiError::Unavailable(format!(
            "{alive} of {want} workers running"
        )));
    }
    Ok(Json(json!({ "status": "ready", "workers": alive })))
}

async fn openapi() -> impl IntoResponse {
    (
        [(
            header::CONTENT_TYPE,
            HeaderValue::from_static("application/yaml"),
        )],
        OPENAPI_YAML,
    )
}
