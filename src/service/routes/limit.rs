//! `GET /v1/jobs/{id}/limit`: when the job's rail reaches the ISO 3095 / TSI roughness limit
//! ([`crate::engine::limit`]) — wheel passages, and days where the job's traffic gives
//! trains per day: the grinding interval of the site. Computed on request from the stored
//! spectra (levels and growth rates of every iteration) and the job's initial roughness (on the admission-controlled pool); while no
//! band has reached the limit it is extrapolated at the last growth rates and says so.

use axum::Router;
use axum::extract::State;
use axum::response::{IntoResponse, Response};
use axum::routing::get;
use serde::Serialize;

use crate::engine::limit::{IterationLevels, LimitCrossing, crossing};
use crate::service::error::ApiError;
use crate::service::extract::{IdPath, JobIdPath};
use crate::service::state::AppState;
use crate::service::store::JobId;

/// Routes of this resource (they compute: behind the per-client rate limit).
pub fn costly() -> Router<AppState> {
    Router::new().route("/v1/jobs/{id}/limit", get(show))
}

#[derive(Serialize)]
struct LimitView {
    job_id: JobId,
    /// Iterations the answer is based on.
    iterations_stored: usize,
    #[serde(flatten)]
    crossing: LimitCrossing,
}

async fn show(State(state): State<AppState>, IdPath(id): JobIdPath) -> Result<Response, ApiError> {
    let job = state.store.job(&id).await?;
    let per_day = crate::service::reports::stored_scenario(&job)?.wheel_passages_per_day;
    let initial = crate::service::reports::initial_levels(&state, &job).await?;
    let iterations: Vec<IterationLevels> = state
        .store
        .spectra(&id)
        .await?
        .into_iter()
        .map(IterationLevels::from)
        .collect();
    let crossing = (iterations.len(), crossing(&initial, &iterations, per_day));
    Ok(axum::Json(LimitView {
        job_id: id,
        iterations_stored: crossing.0,
        crossing: crossing.1,
    })
    .into_response())
}
