//! `/v1/studies`: submit a study (with `Idempotency-Key`; expanded into ordinary jobs in one
//! transaction), list, show (counts by status, progress over every run), cancel and delete
//! (reaching every run), an SSE progress stream, and the results table (JSON or
//! `?format=csv`).

use std::collections::{BTreeMap, HashMap, HashSet};
use std::time::Duration;

use axum::Router;
use axum::extract::State;
use axum::http::{HeaderValue, StatusCode, header};
use axum::response::sse::Event;
use axum::response::{IntoResponse, Response};
use axum::routing::{get, post};
use serde::{Deserialize, Serialize};
use serde_json::value::RawValue;

use super::jobs::check_service_caps;
use super::watch::{Step, Watch, deleted, json_event, respond};
use crate::engine::context::TrackKey;
use crate::engine::study::{Expanded, PointCondition, parse_study};
use crate::service::error::ApiError;
use crate::service::extract::{
    ApiQuery, Format, FormatQuery, IdPath, IdempotencyKey, JsonBody, Listed, PageQuery,
    StudyIdPath, csv_answer,
};
use crate::service::state::AppState;
use crate::service::store::{
    JobId, JobStatus, NewJob, NewStudy, NewStudyRun, OptimisationId, StudyId, StudyInserted,
    StudyRow, StudyRunRow, rfc3339,
};
use crate::service::study_results::{prefetch_study_facts, study_results};

/// Routes of this resource.
pub fn routes() -> Router<AppState> {
    Router::new()
        .route("/v1/studies", post(submit).get(list))
        .route("/v1/studies/{id}", get(show).delete(remove))
        .route("/v1/studies/{id}/cancel", post(cancel))
        .route("/v1/studies/{id}/events", get(events))
}

/// The routes of this resource that compute on request (the results table).
pub fn costly() -> Router<AppState> {
    Router::new().route("/v1/studies/{id}/results", get(results))
}

/// A point as stored with the study (for views and charts).
#[derive(Clone, Debug, Serialize, Deserialize)]
pub struct PointSummary {
    /// Point index.
    pub index: usize,
    /// Axis values.
    pub values: Vec<serde_json::Value>,
    /// Whether it is a baseline.
    pub baseline: bool,
    /// The point it is compared with.
    pub baseline_point: Option<usize>,
    /// In a robust study, the design and condition this point runs (absent for the designs).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub condition: Option<PointCondition>,
}

/// Progress of a study over all its runs.
#[derive(Clone, Debug, Serialize, PartialEq)]
pub struct StudyProgress {
    /// Runs (points × seeds).
    pub runs: usize,
    /// Distinct jobs (identical runs share one).
    pub jobs: usize,
    /// Jobs by status.
    pub by_status: BTreeMap<&'static str, usize>,
    /// Iterations stored over all jobs.
    pub iterations_done: i64,
    /// Iterations of all jobs.
    pub iterations: i64,
    /// iterations_done / iterations (0 to 1).
    pub fraction: f64,
}

/// A study as the API shows it.
#[derive(Serialize)]
pub struct StudyView {
    id: StudyId,
    name: String,
    /// `queued`, `running`, `succeeded`, `failed` (a run failed) or `cancelled`.
    status: &'static str,
    progress: StudyProgress,
    points: Vec<PointSummary>,
    created_at: String,
    links: StudyLinks,
    #[serde(skip_serializing_if = "Option::is_none")]
    spec: Option<Box<RawValue>>,
}

#[derive(Serialize)]
struct StudyLinks {
    #[serde(rename = "self")]
    this: String,
    results: String,
    events: String,
    jobs: Vec<JobId>,
    /// The optimisation this study is a batch of.
    #[serde(skip_serializing_if = "Option::is_none")]
    optimisation: Option<String>,
}

/// A point's validation error named from the study body (`points[i].field`).
fn at_point(point: usize, e: ApiError) -> ApiError {
    match e {
        ApiError::Validation { field, message } => ApiError::Validation {
            field: format!("points[{point}].{field}"),
            message,
        },
        other => other,
    }
}

/// Progress and status of the runs of a study.
fn progress(runs: &[StudyRunRow]) -> (StudyProgress, &'static str) {
    let mut seen = HashSet::new();
    let mut by_status: BTreeMap<&'static str, usize> = BTreeMap::new();
    let (mut done, mut total) = (0i64, 0i64);
    for r in runs {
        if seen.insert(r.job.id) {
            *by_status.entry(r.job.status.as_str()).or_default() += 1;
            done += r.job.iterations_done;
            total += r.job.iterations;
        }
    }
    let count = |s: JobStatus| by_status.get(s.as_str()).copied().unwrap_or(0);
    let status = if count(JobStatus::Running) > 0
        || (count(JobStatus::Queued) > 0 && seen.len() > count(JobStatus::Queued))
    {
        "running"
    } else if count(JobStatus::Queued) > 0 {
        "queued"
    } else if count(JobStatus::Failed) > 0 {
        "failed"
    } else if count(JobStatus::Cancelled) > 0 {
        "cancelled"
    } else {
        "succeeded"
    };
    (
        StudyProgress {
            runs: runs.len(),
            jobs: seen.len(),
            by_status,
            iterations_done: done,
            iterations: total,
            fraction: if total > 0 {
                done as f64 / total as f64
            } else {
                0.0
            },
        },
        status,
    )
}

fn view(row: &StudyRow, runs: &[StudyRunRow], with_spec: bool) -> Result<StudyView, ApiError> {
    let (progress, status) = progress(runs);
    let points: Vec<PointSummary> = serde_json::from_str(&row.points_json)
        .map_err(|e| ApiError::Internal(format!("points of study {}: {e}", row.id)))?;
    let base = format!("/v1/studies/{}", row.id);
    let mut jobs: Vec<JobId> = Vec::new();
    for r in runs {
        if !jobs.contains(&r.job.id) {
            jobs.push(r.job.id);
        }
    }
    Ok(StudyView {
        id: row.id,
        name: row.name.clone(),
        status,
        progress,
        points,
        created_at: rfc3339(row.created_ms),
        links: StudyLinks {
            results: format!("{base}/results"),
            events: format!("{base}/events"),
            this: base,
            jobs,
            optimisation: row
                .optimisation_id
                .map(|o| format!("/v1/optimisations/{o}")),
        },
        spec: if with_spec {
            RawValue::from_string(row.spec_json.clone()).ok()
        } else {
            None
        },
    })
}

fn json(status: StatusCode, body: &impl Serialize) -> Response {
    (status, axum::Json(body)).into_response()
}

/// Expands a study body: 400 if it is not JSON, 422 naming the field otherwise.
fn parse_body(body: &[u8], max_runs: usize) -> Result<Expanded, ApiError> {
    let text = std::str::from_utf8(body)
        .map_err(|e| ApiError::MalformedJson(format!("the body is not UTF-8: {e}")))?;
    if let Err(syntax) = serde_json::from_str::<serde::de::IgnoredAny>(text) {
        return Err(ApiError::MalformedJson(syntax.to_string()));
    }
    let spec = parse_study(text).map_err(|e| ApiError::Validation {
        field: e.field,
        message: e.message,
    })?;
    spec.expand(max_runs).map_err(|e| ApiError::Validation {
        field: e.field,
        message: e.message,
    })
}

/// The rows of an expanded study as the store inserts them: every run's measured records and
/// calibrations resolved (each run gets its record's data and its calibration's K), the
/// service's caps checked once per distinct track and iteration count (errors name the point,
/// `points[i].field`), one job per run. The one way a study becomes rows, for a submitted study
/// and an optimisation's batch (`batch_of`) alike.
pub async fn prepare_study(
    state: &AppState,
    mut study: Expanded,
    idempotency_key: Option<String>,
    batch_of: Option<(OptimisationId, usize)>,
) -> Result<NewStudy, ApiError> {
    let mut resolved = super::resolve::Resolved::default();
    for run in &mut study.runs {
        let s = run.scenario.clone();
        run.scenario = super::resolve::resolve_stored(state, s, &mut resolved)
            .await
            .map_err(|e| at_point(run.point, e))?;
    }
    let mut checked = HashSet::new();
    for run in &study.runs {
        let s = &run.scenario;
        if checked.insert((TrackKey::of(&s.track, &s.spec.modal), s.spec.iterations)) {
            check_service_caps(s, &state.config)
                .await
                .map_err(|e| at_point(run.point, e))?;
        }
    }
    let internal = |e: serde_json::Error| ApiError::Internal(e.to_string());
    let points: Vec<PointSummary> = study
        .points
        .iter()
        .map(|p| PointSummary {
            index: p.index,
            values: p.values.clone(),
            baseline: p.baseline,
            baseline_point: p.baseline_point,
            condition: p.condition,
        })
        .collect();
    // Queued in the order this process's workers compute best (they share track contexts);
    // each run row keeps its point and seed, so the order is only the queue's.
    let mut runs = Vec::with_capacity(study.runs.len());
    for i in study.computation_order(state.config.workers as usize) {
        let run = &study.runs[i];
        runs.push(NewStudyRun {
            point: run.point,
            seed_index: run.seed_index,
            seed: run.seed,
            key: run.key.clone(),
            job: NewJob::of_scenario(&run.scenario, state.config.api.max_attempts, None, None)?,
        });
    }
    Ok(NewStudy {
        name: study.spec.name.clone(),
        spec_json: serde_json::to_string(&study.spec).map_err(internal)?,
        points_json: serde_json::to_string(&points).map_err(internal)?,
        idempotency_key,
        batch_of,
        runs,
    })
}

async fn submit(
    State(state): State<AppState>,
    IdempotencyKey(key): IdempotencyKey,
    JsonBody(body): JsonBody,
) -> Result<Response, ApiError> {
    let study = parse_body(&body, state.config.api.max_study_runs as usize)?;
    let new = prepare_study(&state, study, key, None).await?;
    let (status, row) = match state.store.insert_study(new).await? {
        StudyInserted::Created(row) => {
            tracing::info!(study_id = %row.id, runs = row.runs, "study queued");
            state.hub.job_submitted();
            prefetch_study_facts(&state, &row);
            (StatusCode::CREATED, row)
        }
        StudyInserted::Existing(row) => (StatusCode::OK, row),
    };
    let runs = state.store.study_runs(&row.id).await?;
    let mut resp = json(status, &view(&row, &runs, true)?);
    if let Ok(loc) = HeaderValue::from_str(&format!("/v1/studies/{}", row.id)) {
        resp.headers_mut().insert(header::LOCATION, loc);
    }
    Ok(resp)
}

async fn list(
    State(state): State<AppState>,
    ApiQuery(q): ApiQuery<PageQuery>,
) -> Result<Response, ApiError> {
    let page = q.page(20, 100)?;
    let rows = state.store.list_studies(page.cursor, page.limit).await?;
    let next_cursor = page.next_cursor(&rows, |r| r.seq);
    let ids: Vec<StudyId> = rows.iter().map(|r| r.id).collect();
    let mut runs: HashMap<StudyId, Vec<StudyRunRow>> = HashMap::new();
    for (study, run) in state.store.runs_of_studies(&ids).await? {
        runs.entry(study).or_default().push(run);
    }
    let mut items = Vec::with_capacity(rows.len());
    for row in &rows {
        let of_row = runs.remove(&row.id).unwrap_or_default();
        items.push(view(row, &of_row, false)?);
    }
    Ok(json(StatusCode::OK, &Listed { items, next_cursor }))
}

async fn show(
    State(state): State<AppState>,
    IdPath(id): StudyIdPath,
) -> Result<Response, ApiError> {
    let row = state.store.study(&id).await?;
    let runs = state.store.study_runs(&id).await?;
    Ok(json(StatusCode::OK, &view(&row, &runs, true)?))
}

async fn cancel(
    State(state): State<AppState>,
    IdPath(id): StudyIdPath,
) -> Result<Response, ApiError> {
    state.store.cancel_study(&id).await?;
    let row = state.store.study(&id).await?;
    let runs = state.store.study_runs(&id).await?;
    for r in &runs {
        state.hub.job_changed(&r.job.id);
    }
    Ok(json(StatusCode::ACCEPTED, &view(&row, &runs, false)?))
}

async fn remove(
    State(state): State<AppState>,
    IdPath(id): StudyIdPath,
) -> Result<Response, ApiError> {
    let runs = state.store.study_runs(&id).await?;
    state.store.delete_study(&id).await?;
    for r in &runs {
        state.hub.job_changed(&r.job.id);
    }
    Ok(StatusCode::NO_CONTENT.into_response())
}

async fn results(
    State(state): State<AppState>,
    IdPath(id): StudyIdPath,
    ApiQuery(q): ApiQuery<FormatQuery>,
) -> Result<Response, ApiError> {
    let row = state.store.study(&id).await?;
    let results = study_results(&state, &row).await?;
    Ok(match q.format.unwrap_or_default() {
        Format::Json => json(StatusCode::OK, &*results),
        Format::Csv => csv_answer(results.to_csv()),
    })
}

/// Fallback re-read period when no notification arrives.
const POLL: Duration = Duration::from_secs(5);

/// A study's stream: a `progress` event whenever the progress changed (event id = the
/// iterations stored so far), then one `end` event when every job has finished.
struct StudyWatch {
    id: StudyId,
    jobs: HashSet<JobId>,
    last: Option<StudyProgress>,
}

impl Watch for StudyWatch {
    async fn read(&mut self, state: &AppState) -> Result<Step, ApiError> {
        let row = match state.store.study(&self.id).await.map_err(ApiError::from) {
            Ok(row) => row,
            Err(ApiError::NotFound(_)) => return Ok(Step::one(deleted(), true)),
            Err(e) => return Err(e),
        };
        let runs = state.store.study_runs(&self.id).await?;
        self.jobs = runs.iter().map(|r| r.job.id).collect();
        let (p, status) = progress(&runs);
        let mut step = Step::idle();
        if self.last.as_ref() != Some(&p) {
            let id = p.iterations_done.to_string();
            let data = serde_json::json!({ "status": status, "progress": p });
            step.events.push(json_event("progress", Some(id), &data));
            self.last = Some(p);
        }
        if runs.iter().all(|r| r.job.status.is_terminal()) {
            step.done = true;
            step.events.push(match view(&row, &runs, false) {
                Ok(v) => json_event("end", None, &v),
                Err(_) => Event::default().event("end").data("{}"),
            });
        }
        Ok(step)
    }

    fn wakes_on(&self, job: &JobId) -> bool {
        self.jobs.contains(job)
    }
}

async fn events(
    State(state): State<AppState>,
    IdPath(id): StudyIdPath,
) -> Result<Response, ApiError> {
    // Subscribe before the first read so that no change in between is missed.
    let rx = state.hub.subscribe();
    state.store.study(&id).await?;
    let watch = StudyWatch {
        id,
        jobs: HashSet::new(),
        last: None,
    };
    Ok(respond(state, rx, watch, POLL))
}
