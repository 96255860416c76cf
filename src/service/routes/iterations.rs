//! `GET /v1/jobs/{id}/iterations` (cursor pages of summaries), `/iterations/{n}` (the
//! engine's full result, served exactly as stored) and `/profile` (the rail profile over the
//! result window after an iteration, optionally decimated).

use axum::Router;
use axum::extract::State;
use axum::http::{HeaderValue, StatusCode, header};
use axum::response::{IntoResponse, Response};
use axum::routing::get;
use serde::{Deserialize, Serialize};

use crate::service::error::ApiError;
use crate::service::extract::{ApiPath, ApiQuery, IdPath, JobIdPath, Page};
use crate::service::state::AppState;
use crate::service::store::{IterationSummary, JobId};

/// Routes of this resource.
pub fn routes() -> Router<AppState> {
    Router::new()
        .route("/v1/jobs/{id}/iterations", get(list))
        .route("/v1/jobs/{id}/iterations/{n}", get(show))
        .route("/v1/jobs/{id}/profile", get(profile))
}

#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
struct PageQuery {
    limit: Option<u32>,
    cursor: Option<String>,
}

#[derive(Serialize)]
struct IterationPage {
    job_id: JobId,
    items: Vec<IterationSummary>,
    next_cursor: Option<String>,
}

const MAX_PAGE: u32 = 1000;

async fn list(
    State(state): State<AppState>,
    IdPath(id): JobIdPath,
    ApiQuery(q): ApiQuery<PageQuery>,
) -> Result<Response, ApiError> {
    let page = Page::parse(q.limit, q.cursor.as_deref(), 100, MAX_PAGE)?;
    state.store.job(&id).await?;
    let items = state
        .store
        .list_iterations(&id, page.cursor.unwrap_or(0), page.limit)
        .await?;
    let next_cursor = page.next_cursor(&items, |i| i.iteration);
    Ok(axum::Json(IterationPage {
        job_id: id,
        items,
        next_cursor,
    })
    .into_response())
}

async fn show(
    State(state): State<AppState>,
    IdPath(id): JobIdPath,
    ApiPath((_, n)): ApiPath<(String, i64)>,
) -> Result<Response, ApiError> {
    let job = state.store.job(&id).await?;
    let json = state.store.iteration_json(&id, n).await?.ok_or_else(|| {
        ApiError::NotFound(format!(
            "iteration {n} of job {id} (stored: 1 to {})",
            job.iterations_done
        ))
    })?;
    Ok((
        StatusCode::OK,
        [(
            header::CONTENT_TYPE,
            HeaderValue::from_static("application/json"),
        )],
        json,
    )
        .into_response())
}

#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
struct ProfileQuery {
    iteration: Option<i64>,
    decimate: Option<u32>,
}

/// The rail profile over the result window.
#[derive(Serialize)]
struct ProfileView {
    job_id: JobId,
    iteration: i64,
    /// Position of the first sample along the rail, m.
    x0_m: f64,
    /// Spacing of the returned samples, m.
    dx_m: f64,
    /// Every `decimate`-th stored sample is returned.
    decimate: u32,
    /// Profile heights r(x), m.
    heights_m: Vec<f64>,
}

const MAX_DECIMATE: u32 = 10_000;

async fn profile(
    State(state): State<AppState>,
    IdPath(id): JobIdPath,
    ApiQuery(q): ApiQuery<ProfileQuery>,
) -> Result<Response, ApiError> {
    let decimate = q.decimate.unwrap_or(1);
    if !(1..=MAX_DECIMATE).contains(&decimate) {
        return Err(ApiError::BadRequest(format!(
            "decimate must be from 1 to {MAX_DECIMATE} (got {decimate})"
        )));
    }
    let job = state.store.job(&id).await?;
    let n = q.iteration.unwrap_or(job.iterations_done);
    let p = state.store.profile(&id, n).await?.ok_or_else(|| {
        ApiError::NotFound(format!(
            "profile of iteration {n} of job {id} (stored: 1 to {})",
            job.iterations_done
        ))
    })?;
    if p.heights_m.is_empty() {
        return Err(ApiError::NotFound(format!(
            "profile of iteration {n} of job {id}: not kept (the job's keep_profiles keeps \
             {})",
            job.keep_profiles_text()
        )));
    }
    let heights_m = p
        .heights_m
        .iter()
        .step_by(decimate as usize)
        .copied()
        .collect();
    Ok(axum::Json(ProfileView {
        job_id: id,
        iteration: n,
        x0_m: p.x0_m,
        dx_m: p.dx_m * f64::from(decimate),
        decimate,
        heights_m,
    })
    .into_response())
}
