//! `GET /v1/receptance?pads=&damper=&tuning_hz=&clip_length_m=&method=&from=&to=&points=`: the same JSON as
//! `railwear receptance`; `GET /v1/jobs/{id}/receptance?method=&from=&to=&points=`: the same
//! curves for the track of a job (its spec may change any track parameter). Computed and
//! cached by [`crate::service::reports`].

use axum::Router;
use axum::extract::State;
use axum::response::{IntoResponse, Response};
use axum::routing::get;
use serde::Deserialize;

use crate::engine::receptance::ReceptanceRequest;
use crate::physics::damper::DamperDesign;
use crate::physics::receptance::Method;
use crate::physics::track::Pads;
use crate::service::error::ApiError;
use crate::service::extract::{ApiQuery, IdPath, JobIdPath};
use crate::service::reports::{FrequencyQuery, canonical_receptance, job_receptance};
use crate::service::state::AppState;

/// Routes of this resource.
pub fn routes() -> Router<AppState> {
    Router::new()
        .route("/v1/receptance", get(receptance))
        .route("/v1/jobs/{id}/receptance", get(job_track_receptance))
}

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
    /// Tuning of the lumped or beam absorber, Hz (as `GET /v1/decay`).
    tuning_hz: Option<f64>,
    /// Length of rail the absorber is clipped over, m (as `GET /v1/decay`).
    clip_length_m: Option<f64>,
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
        tuning_hz: q.tuning_hz,
        clip_length_m: q.clip_length_m,
        ..d
    };
    let report = canonical_receptance(&state, req).await?;
    Ok(axum::Json(&*report).into_response())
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

async fn job_track_receptance(
    State(state): State<AppState>,
    IdPath(id): JobIdPath,
    ApiQuery(q): ApiQuery<JobReceptanceQuery>,
) -> Result<Response, ApiError> {
    let job = state.store.job(&id).await?;
    let q = FrequencyQuery {
        method: q.method,
        from_hz: q.from,
        to_hz: q.to,
        points: q.points,
    };
    let report = job_receptance(&state, &job, q).await?;
    Ok(axum::Json(&*report).into_response())
}
