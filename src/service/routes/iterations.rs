//! `GET /v1/jobs/{id}/iterations` (cursor pages of summaries), `/iterations/{n}` (the
//! engine's full result, served exactly as stored) and `/profile` (the rail profile over the
//! result window after an iteration, optionally decimated).

use axum::Router;
use axum::extract::State;
use axum::http::{HeaderValue, StatusCode, header};
use axum::response::{IntoResponse, Response};
use axum::routing::get;
use serde::{Deserialize, Serialize};

use super::jobs::find_job;
use super::{ApiPath, ApiQuery};
use crate::service::AppState;
use crate::service::error::ApiError;
use crate::service::store::IterationSummary;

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
    job_id: String,
    items: Vec<IterationSummary>,
    next_cursor: Option<String>,
}

const MAX_PAGE: u32 = 1000;

async fn list(
    State(state): State<AppState>,
    ApiPath(id): ApiPath<String>,
    ApiQuery(q): ApiQuery<PageQuery>,
) -> Result<Response, ApiError> {
    let limit = q.limit.unwrap_or(100);
    if !(1..=MAX_PAGE).contains(&limit) {
        return Err(ApiError::BadRequest(format!(
            "limit must be from 1 to {MAX_PAGE} (got {limit})"
        )));
    }
    let after = match q.cursor.as_deref() {
        None | Some("") => 0,
        Some(c) => c.parse::<i64>().ok().filter(|v| *v >= 0).ok_or_else(|| {
            ApiError::BadRequest("cursor is not one this service issued".to_string())
        })?,
    };
    find_job(&state, &id).await?;
    let items = state.store.list_iterations(&id, after, limit).await?;
    let next_cursor = if items.len() == limit as usize {
        items.last().map(|i| i.iteration.to_string())
    } else {
        None
    };
    Ok(axum::Json(IterationPage {
        job_id: id,
        items,
        next_cursor,
    })
    .into_response())
}

async fn show(
    State(state): State<AppState>,
    ApiPath((id, n)): ApiPath<(String, i64)>,
) -> Result<Response, ApiError> {
    let job = find_job(&state, &id).await?;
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
    job_id: String,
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
    ApiPath(id): ApiPath<String>,
    ApiQuery(q): ApiQuery<ProfileQuery>,
) -> Result<Response, ApiError> {
    let decimate = q.decimate.unwrap_or(1);
    if !(1..=MAX_DECIMATE).contains(&decimate) {
        return Err(ApiError::BadRequest(format!(
            "decimate must be from 1 to {MAX_DECIMATE} (got {decimate})"
        )));
    }
    let job = find_job(&state, &id).await?;
    let n = q.iteration.unwrap_or(job.iterations_done);
    let p = state.store.profile(&id, n).await?.ok_or_else(|| {
        ApiError::NotFound(format!(
            "profile of iteration {n} of job {id} (stored: 1 to {})",
            job.iterations_done
        ))
    })?;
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
