//! `/v1/jobs`: submit (with `Idempotency-Key`), list (status filter, cursor pages), show,
//! cancel and delete.
//!
//! A submission passes the engine's own validation first, then this service's caps
//! (`--max-iterations`, `--max-track-dofs`; 422 naming the field and the allowed range) and
//! the queue limit (`--max-queued-jobs`; 429 with `Retry-After`).

use axum::Router;
use axum::extract::State;
use axum::http::{HeaderValue, StatusCode, header};
use axum::response::{IntoResponse, Response};
use axum::routing::{get, post};
use serde::{Deserialize, Serialize};
use serde_json::value::RawValue;

use crate::engine::spec::{Scenario, parse_spec};
use crate::service::config::ServeArgs;
use crate::service::error::ApiError;
use crate::service::extract::{ApiQuery, IdPath, IdempotencyKey, JobIdPath, JsonBody, Page};
use crate::service::state::AppState;
use crate::service::store::{
    Cancelled, Inserted, JobId, JobRow, JobStatus, NewJob, StudyId, rfc3339,
};

/// Routes of this resource.
pub fn routes() -> Router<AppState> {
    Router::new()
        .route("/v1/jobs", post(submit).get(list))
        .route("/v1/jobs/{id}", get(show).delete(remove))
        .route("/v1/jobs/{id}/cancel", post(cancel))
}

/// Progress of a job.
#[derive(Serialize)]
pub struct Progress {
    /// Last stored iteration.
    pub iteration: i64,
    /// Iterations requested.
    pub iterations: i64,
    /// Wheel passages represented by the stored iterations.
    pub cumulative_passes: f64,
    /// Wheel passages of the whole job.
    pub total_passes: f64,
    /// iteration / iterations (0 to 1).
    pub fraction: f64,
}

/// Links of a job.
#[derive(Serialize)]
pub struct Links {
    #[serde(rename = "self")]
    this: String,
    iterations: String,
    events: String,
    spectra: String,
    profile: String,
    /// The study this job is a run of.
    #[serde(skip_serializing_if = "Option::is_none")]
    study: Option<String>,
}

/// A job as the API shows it.
#[derive(Serialize)]
pub struct JobView {
    id: JobId,
    name: String,
    status: JobStatus,
    progress: Progress,
    attempts: i64,
    max_attempts: i64,
    cancel_requested: bool,
    error: Option<String>,
    created_at: String,
    updated_at: String,
    started_at: Option<String>,
    finished_at: Option<String>,
    /// The study this job is a run of (`null` for a job submitted alone).
    study_id: Option<StudyId>,
    links: Links,
    #[serde(skip_serializing_if = "Option::is_none")]
    spec: Option<Box<RawValue>>,
}

impl JobView {
    /// The view of a row, with its normalised spec when `with_spec`.
    pub fn of(row: &JobRow, with_spec: bool) -> Self {
        let base = format!("/v1/jobs/{}", row.id);
        let spec = if with_spec {
            RawValue::from_string(row.spec_json.clone()).ok()
        } else {
            None
        };
        JobView {
            id: row.id,
            name: row.name.clone(),
            status: row.status,
            progress: Progress {
                iteration: row.iterations_done,
                iterations: row.iterations,
                cumulative_passes: row.cumulative_passes,
                total_passes: row.passes_per_iteration * row.iterations as f64,
                fraction: row.iterations_done as f64 / (row.iterations.max(1)) as f64,
            },
            attempts: row.attempts,
            max_attempts: row.max_attempts,
            cancel_requested: row.cancel_requested,
            error: row.error.clone(),
            created_at: rfc3339(row.created_ms),
            updated_at: rfc3339(row.updated_ms),
            started_at: row.started_ms.map(rfc3339),
            finished_at: row.finished_ms.map(rfc3339),
            study_id: row.study_id,
            links: Links {
                study: row.study_id.map(|s| format!("/v1/studies/{s}")),
                iterations: format!("{base}/iterations"),
                events: format!("{base}/events"),
                spectra: format!("{base}/spectra"),
                profile: format!("{base}/profile"),
                this: base,
            },
            spec,
        }
    }
}

fn json_response(status: StatusCode, body: &impl Serialize) -> Response {
    match serde_json::to_vec(body) {
        Ok(bytes) => (
            status,
            [(
                header::CONTENT_TYPE,
                HeaderValue::from_static("application/json"),
            )],
            bytes,
        )
            .into_response(),
        Err(e) => ApiError::Internal(format!("serialise: {e}")).into_response(),
    }
}

/// Parses and validates a job body: 400 if it is not JSON at all, 422 naming the field path
/// otherwise. Non-finite numbers cannot be written in JSON: `NaN`/`Infinity` tokens are
/// malformed JSON (400) and overflowing literals such as `1e400` are rejected as out of range
/// (422) by their field.
pub fn parse_job_body(body: &[u8]) -> Result<crate::engine::spec::Scenario, ApiError> {
    let text = std::str::from_utf8(body)
        .map_err(|e| ApiError::MalformedJson(format!("the body is not UTF-8: {e}")))?;
    if !text.trim_start().starts_with('{') {
        return match serde_json::from_str::<serde::de::IgnoredAny>(text) {
            Err(syntax) => Err(ApiError::MalformedJson(syntax.to_string())),
            Ok(_) => Err(ApiError::Validation {
                field: String::new(),
                message: "the job spec must be a JSON object".to_string(),
            }),
        };
    }
    match parse_spec(text) {
        Ok(spec) => spec.validate().map_err(|e| ApiError::Validation {
            field: e.field,
            message: e.message,
        }),
        Err(e) => {
            // Syntax (not a JSON document) or data (a field of the wrong type or range)?
            match serde_json::from_str::<serde::de::IgnoredAny>(text) {
                Err(syntax) => Err(ApiError::MalformedJson(syntax.to_string())),
                Ok(_) => Err(ApiError::Validation {
                    field: e.field,
                    message: e.message,
                }),
            }
        }
    }
}

/// The 422 of a track over `--max-track-dofs`.
fn track_too_large(scenario: &Scenario, dofs: usize, max: u32) -> ApiError {
    let t = &scenario.spec.track;
    ApiError::Validation {
        field: "track".to_string(),
        message: format!(
            "the track model has {dofs} degrees of freedom ({} bays × {} elements per bay, \
             damper {}); this service accepts 1 to {max} (--max-track-dofs): reduce \
             track.bays or track.elements_per_bay",
            t.bays,
            t.elements_per_bay,
            t.damper.name(),
        ),
    }
}

/// This service's caps on a validated job, beyond the engine's ranges: `iterations` ≤
/// `--max-iterations` and the track model's degrees of freedom ≤ `--max-track-dofs` (counted
/// by the physics without assembling the model: microseconds, so on the request's own task).
pub async fn check_service_caps(scenario: &Scenario, cfg: &ServeArgs) -> Result<(), ApiError> {
    let iterations = scenario.spec.iterations;
    if iterations > cfg.api.max_iterations {
        return Err(ApiError::Validation {
            field: "iterations".to_string(),
            message: format!(
                "must be from 1 to {} on this service (--max-iterations; got {iterations})",
                cfg.api.max_iterations
            ),
        });
    }
    let max = cfg.api.max_track_dofs;
    // Counting the degrees of freedom numbers the mesh only (no assembly): microseconds.
    let dofs = scenario
        .track
        .dof_count()
        .map_err(|e| ApiError::Validation {
            field: "track".to_string(),
            message: e.to_string(),
        })?;
    if dofs > max as usize {
        return Err(track_too_large(scenario, dofs, max));
    }
    Ok(())
}

async fn submit(
    State(state): State<AppState>,
    IdempotencyKey(key): IdempotencyKey,
    JsonBody(body): JsonBody,
) -> Result<Response, ApiError> {
    let scenario = parse_job_body(&body)?;
    let scenario =
        super::resolve::resolve_stored(&state, scenario, &mut super::resolve::Resolved::default())
            .await?;
    check_service_caps(&scenario, &state.config).await?;
    let new = NewJob::of_scenario(
        &scenario,
        state.config.api.max_attempts,
        key,
        Some(state.config.api.max_queued_jobs),
    )?;
    let (status, row) = match state.store.insert_job(new).await? {
        Inserted::Created(row) => {
            tracing::info!(job_id = %row.id, "job queued");
            state.hub.job_submitted();
            (StatusCode::CREATED, row)
        }
        Inserted::Existing(row) => (StatusCode::OK, row),
    };
    let mut resp = json_response(status, &JobView::of(&row, true));
    if let Ok(loc) = HeaderValue::from_str(&format!("/v1/jobs/{}", row.id)) {
        resp.headers_mut().insert(header::LOCATION, loc);
    }
    Ok(resp)
}

/// Query of `GET /v1/jobs`.
#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
struct ListQuery {
    status: Option<JobStatus>,
    limit: Option<u32>,
    cursor: Option<String>,
}

/// A page of jobs.
#[derive(Serialize)]
struct JobPage {
    items: Vec<JobView>,
    next_cursor: Option<String>,
}

/// The largest page.
const MAX_PAGE: u32 = 100;

async fn list(
    State(state): State<AppState>,
    ApiQuery(q): ApiQuery<ListQuery>,
) -> Result<Response, ApiError> {
    let page = Page::parse(q.limit, q.cursor.as_deref(), 20, MAX_PAGE)?;
    let rows = state
        .store
        .list_jobs(q.status, page.cursor, page.limit)
        .await?;
    let next_cursor = page.next_cursor(&rows, |r| r.seq);
    let items = rows.iter().map(|r| JobView::of(r, false)).collect();
    Ok(json_response(
        StatusCode::OK,
        &JobPage { items, next_cursor },
    ))
}

async fn show(State(state): State<AppState>, IdPath(id): JobIdPath) -> Result<Response, ApiError> {
    let row = state.store.job(&id).await?;
    Ok(json_response(StatusCode::OK, &JobView::of(&row, true)))
}

async fn cancel(
    State(state): State<AppState>,
    IdPath(id): JobIdPath,
) -> Result<Response, ApiError> {
    let out = state.store.cancel_job(&id).await?;
    state.hub.job_changed(&id);
    match out {
        Cancelled::Now(row) => Ok(json_response(StatusCode::OK, &JobView::of(&row, false))),
        Cancelled::Requested(row) => Ok(json_response(
            StatusCode::ACCEPTED,
            &JobView::of(&row, false),
        )),
        Cancelled::AlreadyFinished(row) if row.status == JobStatus::Cancelled => {
            Ok(json_response(StatusCode::OK, &JobView::of(&row, false)))
        }
        Cancelled::AlreadyFinished(row) => Err(ApiError::Conflict(format!(
            "job {id} has already {}",
            row.status.as_str()
        ))),
    }
}

async fn remove(
    State(state): State<AppState>,
    IdPath(id): JobIdPath,
) -> Result<Response, ApiError> {
    state.store.delete_job(&id).await?;
    state.hub.job_changed(&id);
    Ok(StatusCode::NO_CONTENT.into_response())
}
