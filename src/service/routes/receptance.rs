//! `GET /v1/receptance?pads=&damper=&method=&from=&to=&points=`: the same JSON as
//! `railwear receptance`, computed on the blocking pool (bounded by `--workers`) and cached in
//! memory per request.

use std::sync::Arc;

use axum::Router;
use axum::extract::State;
use axum::http::{HeaderValue, StatusCode, header};
use axum::response::{IntoResponse, Response};
use axum::routing::get;
use serde::Deserialize;
use tracing::Instrument;

use super::ApiQuery;
use crate::engine::receptance::{ReceptanceReportError, ReceptanceRequest, receptance_report};
use crate::physics::damper::DamperDesign;
use crate::physics::receptance::Method;
use crate::physics::track::Pads;
use crate::service::AppState;
use crate::service::error::ApiError;
use crate::service::worker::run_cpu;

/// Routes of this resource.
pub fn routes() -> Router<AppState> {
    Router::new().route("/v1/receptance", get(receptance))
}

/// Cached reports kept at most (the cache is cleared when full).
const CACHE_ENTRIES: usize = 64;

#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
struct ReceptanceQuery {
    pads: Option<Pads>,
    damper: Option<DamperDesign>,
    method: Option<Method>,
    /// Lowest frequency, Hz.
    from: Option<f64>,
    /// Highest frequency, Hz.
    to: Option<f64>,
    /// Number of log-spaced frequencies.
    points: Option<usize>,
}

async fn receptance(
    State(state): State<AppState>,
    ApiQuery(q): ApiQuery<ReceptanceQuery>,
) -> Result<Response, ApiError> {
    let d = ReceptanceRequest::default();
    let req = ReceptanceRequest {
        pads: q.pads.unwrap_or(d.pads),
        damper: q.damper.unwrap_or(d.damper),
        method: q.method.unwrap_or(d.method),
        from_hz: q.from.unwrap_or(d.from_hz),
        to_hz: q.to.unwrap_or(d.to_hz),
        points: q.points.unwrap_or(d.points),
    };
    // Non-finite or out-of-range numbers (`from=NaN`, `to=inf`) are refused here, by name.
    req.validate().map_err(map_err)?;
    let key = format!(
        "{:?}|{:?}|{:?}|{:x}|{:x}|{}",
        req.pads,
        req.damper,
        req.method,
        req.from_hz.to_bits(),
        req.to_hz.to_bits(),
        req.points
    );
    let cached = state
        .receptance_cache
        .lock()
        .ok()
        .and_then(|c| c.get(&key).cloned());
    let body = match cached {
        Some(b) => b,
        None => {
            let span = tracing::info_span!("receptance", ?req.pads, ?req.damper, ?req.method);
            let report = run_cpu(&state.cpu, move || receptance_report(&req))
                .instrument(span)
                .await
                .map_err(|e| ApiError::Internal(e.to_string()))?
                .map_err(map_err)?;
            let json =
                serde_json::to_string(&report).map_err(|e| ApiError::Internal(e.to_string()))?;
            let json: Arc<str> = Arc::from(json);
            if let Ok(mut c) = state.receptance_cache.lock() {
                if c.len() >= CACHE_ENTRIES {
                    c.clear();
                }
                c.insert(key, json.clone());
            }
            json
        }
    };
    Ok((
        StatusCode::OK,
        [(
            header::CONTENT_TYPE,
            HeaderValue::from_static("application/json"),
        )],
        body.to_string(),
    )
        .into_response())
}

fn map_err(e: ReceptanceReportError) -> ApiError {
    match e {
        ReceptanceReportError::Invalid { field, message } => ApiError::Validation {
            field: field.to_string(),
            message,
        },
        ReceptanceReportError::Failed(m) => ApiError::Internal(format!("receptance: {m}")),
    }
}
