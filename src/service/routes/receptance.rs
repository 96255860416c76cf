//! `GET /v1/receptance?pads=&damper=&method=&from=&to=&points=`: the same JSON as
//! `railwear receptance`, computed on the blocking pool (bounded by `--workers`) and cached in
//! memory per request; `GET /v1/jobs/{id}/receptance?method=&from=&to=&points=`: the same
//! curves for the track of a job (its spec may change any track parameter).

use std::sync::Arc;

use axum::Router;
use axum::extract::State;
use axum::http::{HeaderValue, StatusCode, header};
use axum::response::{IntoResponse, Response};
use axum::routing::get;
use serde::Deserialize;
use tracing::Instrument;

use super::jobs::find_job;
use super::{ApiPath, ApiQuery};
use crate::engine::receptance::{
    ReceptanceReportError, ReceptanceRequest, TrackReceptance, receptance_report, track_receptance,
};
use crate::engine::spec::parse_spec;
use crate::physics::damper::DamperDesign;
use crate::physics::receptance::Method;
use crate::physics::receptance::log_frequencies;
use crate::physics::track::Pads;
use crate::service::AppState;
use crate::service::error::ApiError;
use crate::service::worker::run_cpu;

/// Routes of this resource.
pub fn routes() -> Router<AppState> {
    Router::new()
        .route("/v1/receptance", get(receptance))
        .route("/v1/jobs/{id}/receptance", get(job_receptance))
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
    let body = match cached(&state, &key) {
        Some(b) => b,
        None => {
            let span = tracing::info_span!("receptance", ?req.pads, ?req.damper, ?req.method);
            let report = run_cpu(&state.cpu, move || receptance_report(&req))
                .instrument(span)
                .await
                .map_err(|e| ApiError::Internal(e.to_string()))?
                .map_err(map_err)?;
            remember(&state, key, &report)?
        }
    };
    Ok(json_body(&body))
}

/// A cached report (JSON) by key.
pub(crate) fn cached(state: &AppState, key: &str) -> Option<Arc<str>> {
    state
        .receptance_cache
        .lock()
        .ok()
        .and_then(|c| c.get(key).cloned())
}

/// Keeps `value` as JSON under `key` (the cache is cleared when full); the JSON.
pub(crate) fn remember(
    state: &AppState,
    key: String,
    value: &impl serde::Serialize,
) -> Result<Arc<str>, ApiError> {
    let json = serde_json::to_string(value).map_err(|e| ApiError::Internal(e.to_string()))?;
    let json: Arc<str> = Arc::from(json);
    if let Ok(mut c) = state.receptance_cache.lock() {
        if c.len() >= CACHE_ENTRIES {
            c.clear();
        }
        c.insert(key, json.clone());
    }
    Ok(json)
}

fn json_body(body: &str) -> Response {
    (
        StatusCode::OK,
        [(
            header::CONTENT_TYPE,
            HeaderValue::from_static("application/json"),
        )],
        body.to_string(),
    )
        .into_response()
}

#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
struct JobReceptanceQuery {
    method: Option<Method>,
    /// Lowest frequency, Hz.
    from: Option<f64>,
    /// Highest frequency, Hz.
    to: Option<f64>,
    /// Number of log-spaced frequencies.
    points: Option<usize>,
}

/// The receptance of job `id`'s track (direct route by default, 50 Hz to 5 kHz, 400
/// log-spaced frequencies), computed once per job and request and cached; the JSON text.
pub async fn job_receptance_json(
    state: &AppState,
    id: &str,
    method: Option<Method>,
    from: Option<f64>,
    to: Option<f64>,
    points: Option<usize>,
) -> Result<Arc<str>, ApiError> {
    let job = find_job(state, id).await?;
    let d = ReceptanceRequest::default();
    // The frequency fields are checked by the same rules as the canonical route.
    let req = ReceptanceRequest {
        method: method.unwrap_or(d.method),
        from_hz: from.unwrap_or(d.from_hz),
        to_hz: to.unwrap_or(d.to_hz),
        points: points.unwrap_or(d.points),
        ..d
    };
    req.validate().map_err(map_err)?;
    let key = format!(
        "job:{id}|{:?}|{:x}|{:x}|{}",
        req.method,
        req.from_hz.to_bits(),
        req.to_hz.to_bits(),
        req.points
    );
    if let Some(b) = cached(state, &key) {
        return Ok(b);
    }
    // The stored spec was validated at submission; failing now is an internal error.
    let scenario = parse_spec(&job.spec_json)
        .and_then(|s| s.validate())
        .map_err(|e| ApiError::Internal(format!("stored spec of job {id}: {e}")))?;
    let params = scenario.track;
    let span = tracing::info_span!("job_receptance", job_id = %id, ?req.method);
    let report: TrackReceptance = run_cpu(&state.cpu, move || {
        let freqs = log_frequencies(req.from_hz, req.to_hz, req.points);
        track_receptance(&params, req.method, &freqs)
    })
    .instrument(span)
    .await
    .map_err(|e| ApiError::Internal(e.to_string()))?
    .map_err(map_err)?;
    remember(state, key, &report)
}

async fn job_receptance(
    State(state): State<AppState>,
    ApiPath(id): ApiPath<String>,
    ApiQuery(q): ApiQuery<JobReceptanceQuery>,
) -> Result<Response, ApiError> {
    let body = job_receptance_json(&state, &id, q.method, q.from, q.to, q.points).await?;
    Ok(json_body(&body))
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
