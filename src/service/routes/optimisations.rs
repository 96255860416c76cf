//! `/v1/optimisations`: submit an optimisation (with `Idempotency-Key`), list, show (status,
//! progress, the current best and every evaluation so far), cancel and delete (reaching every
//! job of its batches), and the result (JSON, or `?format=csv`: one line per evaluation);
//! its progress as Server-Sent Events is [`super::optimisation_events`].
//! The search runs in a driver ([`crate::service::optimiser`]), each batch an ordinary study
//! of ordinary jobs; its charts are under `/charts/` ([`super::charts`]).

use axum::Router;
use axum::extract::State;
use axum::http::{HeaderValue, StatusCode, header};
use axum::response::{IntoResponse, Response};
use axum::routing::{get, post};
use serde::Serialize;
use serde_json::value::RawValue;

use super::studies::prepare_study;
use crate::engine::optimise::{Direction, Evaluation, OptimisationResult, parse_optimisation};
use crate::service::error::ApiError;
use crate::service::extract::{
    ApiQuery, Format, FormatQuery, IdPath, IdempotencyKey, JsonBody, Listed, PageQuery, csv_answer,
};
use crate::service::optimiser::current_result;
use crate::service::state::AppState;
use crate::service::store::id::Optimisation;
use crate::service::store::{
    JobStatus, NewOptimisation, OptimisationId, OptimisationInserted, OptimisationRow, StudyId,
    rfc3339,
};

/// The `{id}` of an optimisation route.
pub type OptimisationIdPath = IdPath<Optimisation>;

/// Routes of this resource.
pub fn routes() -> Router<AppState> {
    Router::new()
        .route("/v1/optimisations", post(submit).get(list))
        .route("/v1/optimisations/{id}", get(show).delete(remove))
        .route("/v1/optimisations/{id}/cancel", post(cancel))
        .route("/v1/optimisations/{id}/result", get(result))
}

/// How far an optimisation is.
#[derive(Serialize)]
struct Progress {
    /// Evaluations done.
    evaluations: usize,
    /// Most evaluations allowed.
    budget: usize,
    /// evaluations / budget (0 to 1; a search may stop before its budget).
    fraction: f64,
    /// Batches (studies) started, the baseline and the reference grid included.
    batches: usize,
    /// The newest batch while the optimisation runs: its study and the share of its
    /// iterations stored.
    #[serde(skip_serializing_if = "Option::is_none")]
    batch: Option<BatchProgress>,
}

#[derive(Serialize)]
struct BatchProgress {
    study: StudyId,
    iterations_done: i64,
    iterations: i64,
    fraction: f64,
}

#[derive(Serialize)]
struct Links {
    #[serde(rename = "self")]
    this: String,
    result: String,
    csv: String,
    /// Server-Sent Events of its progress ([`super::optimisation_events`]).
    events: String,
    convergence_chart: String,
    variable_charts: Vec<String>,
    studies: Vec<String>,
}

/// An optimisation as the API shows it.
#[derive(Serialize)]
pub(super) struct OptimisationView {
    id: OptimisationId,
    name: String,
    /// `queued`, `running`, `succeeded`, `failed` or `cancelled`.
    status: &'static str,
    cancel_requested: bool,
    progress: Progress,
    algorithm: String,
    variables: Vec<String>,
    objective: String,
    objective_unit: String,
    direction: Direction,
    seeds: Vec<u64>,
    /// The best feasible evaluation so far.
    best: Option<Evaluation>,
    /// Every evaluation so far (on `GET /v1/optimisations/{id}` only).
    #[serde(skip_serializing_if = "Option::is_none")]
    evaluations: Option<Vec<Evaluation>>,
    /// Best feasible objective after each evaluation (on the single view only).
    #[serde(skip_serializing_if = "Option::is_none")]
    convergence: Option<Vec<Option<f64>>>,
    #[serde(skip_serializing_if = "Option::is_none")]
    error: Option<String>,
    created_at: String,
    updated_at: String,
    #[serde(skip_serializing_if = "Option::is_none")]
    finished_at: Option<String>,
    links: Links,
    #[serde(skip_serializing_if = "Option::is_none")]
    spec: Option<Box<RawValue>>,
}

fn internal(e: impl std::fmt::Display) -> ApiError {
    ApiError::Internal(e.to_string())
}

/// The view of `row`; `full` adds the evaluations, the convergence, the spec and the newest
/// batch's progress.
pub(super) async fn view(
    state: &AppState,
    row: &OptimisationRow,
    full: bool,
) -> Result<OptimisationView, ApiError> {
    let max_jobs = state.config.api.max_study_runs as usize;
    let r: OptimisationResult = current_result(row, max_jobs).map_err(internal)?;
    let studies = if full {
        state.store.optimisation_studies(&row.id).await?
    } else {
        Vec::new()
    };
    let batch = match (full, studies.last()) {
        (true, Some((_, study))) if row.status == JobStatus::Running => {
            let runs = state.store.study_runs(study).await?;
            let mut seen = std::collections::HashSet::new();
            let (mut done, mut total) = (0, 0);
            for run in &runs {
                if seen.insert(run.job.id) {
                    done += run.job.iterations_done;
                    total += run.job.iterations;
                }
            }
            Some(BatchProgress {
                study: *study,
                iterations_done: done,
                iterations: total,
                fraction: if total > 0 {
                    done as f64 / total as f64
                } else {
                    0.0
                },
            })
        }
        _ => None,
    };
    let base = format!("/v1/optimisations/{}", row.id);
    let n = r.evaluations.len();
    Ok(OptimisationView {
        id: row.id,
        name: row.name.clone(),
        status: row.status.as_str(),
        cancel_requested: row.cancel_requested,
        progress: Progress {
            evaluations: n,
            budget: r.budget,
            fraction: if r.budget > 0 {
                (n as f64 / r.budget as f64).min(1.0)
            } else {
                0.0
            },
            batches: studies.len(),
            batch,
        },
        best: r.best_evaluation().cloned(),
        algorithm: r.algorithm.clone(),
        variables: r.variables.clone(),
        objective: r.objective.clone(),
        objective_unit: r.objective_unit.clone(),
        direction: r.direction,
        seeds: r.seeds.clone(),
        convergence: full.then(|| r.convergence.clone()),
        evaluations: full.then_some(r.evaluations),
        error: row.error.clone(),
        created_at: rfc3339(row.created_ms),
        updated_at: rfc3339(row.updated_ms),
        finished_at: row.finished_ms.map(rfc3339),
        links: Links {
            result: format!("{base}/result"),
            csv: format!("{base}/result?format=csv"),
            events: format!("{base}/events"),
            convergence_chart: format!("{base}/charts/convergence.svg"),
            variable_charts: (0..r.variables.len())
                .map(|i| format!("{base}/charts/variable-{i}.svg"))
                .collect(),
            studies: studies
                .iter()
                .map(|(_, s)| format!("/v1/studies/{s}"))
                .collect(),
            this: base,
        },
        spec: if full {
            RawValue::from_string(row.spec_json.clone()).ok()
        } else {
            None
        },
    })
}

/// A field of a batch study's error, named from the optimisation body: the batch's point is
/// the base spec with the variables set, so `points[0].X` is `base.X`.
fn at_base(e: ApiError) -> ApiError {
    match e {
        ApiError::Validation { field, message } => ApiError::Validation {
            field: match field.strip_prefix("points[0].") {
                Some(rest) => format!("base.{rest}"),
                None => field,
            },
            message,
        },
        other => other,
    }
}

async fn submit(
    State(state): State<AppState>,
    IdempotencyKey(key): IdempotencyKey,
    JsonBody(body): JsonBody,
) -> Result<Response, ApiError> {
    let text = std::str::from_utf8(&body)
        .map_err(|e| ApiError::MalformedJson(format!("the body is not UTF-8: {e}")))?;
    if let Err(syntax) = serde_json::from_str::<serde::de::IgnoredAny>(text) {
        return Err(ApiError::MalformedJson(syntax.to_string()));
    }
    let validation = |e: crate::engine::spec::SpecError| ApiError::Validation {
        field: e.field,
        message: e.message,
    };
    let problem = parse_optimisation(text)
        .and_then(|s| s.check(state.config.api.max_study_runs as usize))
        .map_err(validation)?;
    // The service's caps and the stored records and calibrations the base names, checked on
    // the first point the search can ask for (the centre of the box) and on the baseline.
    let centre = problem.point(&vec![0.5; problem.dimension()]);
    for study in [
        problem.batch_study(std::slice::from_ref(&centre)),
        problem.baseline_study(&centre),
    ] {
        let expanded = study.expand(usize::MAX).map_err(validation)?;
        prepare_study(&state, expanded, None, None)
            .await
            .map_err(at_base)?;
    }
    let new = NewOptimisation {
        name: problem.spec.name.clone(),
        spec_json: serde_json::to_string(&problem.spec).map_err(internal)?,
        idempotency_key: key,
    };
    let (status, row) = match state.store.insert_optimisation(new).await? {
        OptimisationInserted::Created(row) => {
            tracing::info!(optimisation_id = %row.id, budget = problem.spec.budget,
                "optimisation queued");
            state.hub.job_submitted();
            (StatusCode::CREATED, row)
        }
        OptimisationInserted::Existing(row) => (StatusCode::OK, row),
    };
    let mut resp = (status, axum::Json(view(&state, &row, true).await?)).into_response();
    if let Ok(loc) = HeaderValue::from_str(&format!("/v1/optimisations/{}", row.id)) {
        resp.headers_mut().insert(header::LOCATION, loc);
    }
    Ok(resp)
}

async fn list(
    State(state): State<AppState>,
    ApiQuery(q): ApiQuery<PageQuery>,
) -> Result<Response, ApiError> {
    let page = q.page(20, 100)?;
    let rows = state
        .store
        .list_optimisations(page.cursor, page.limit)
        .await?;
    let mut views = Vec::with_capacity(rows.len());
    for row in &rows {
        views.push(view(&state, row, false).await?);
    }
    let page = Listed {
        next_cursor: page.next_cursor(&rows, |r| r.seq),
        items: views,
    };
    Ok(axum::Json(page).into_response())
}

async fn show(
    State(state): State<AppState>,
    IdPath(id): OptimisationIdPath,
) -> Result<Response, ApiError> {
    let row = state.store.optimisation(&id).await?;
    Ok(axum::Json(view(&state, &row, true).await?).into_response())
}

async fn cancel(
    State(state): State<AppState>,
    IdPath(id): OptimisationIdPath,
) -> Result<Response, ApiError> {
    let row = state.store.cancel_optimisation(&id).await?;
    for (_, study) in state.store.optimisation_studies(&id).await? {
        for r in state.store.study_runs(&study).await? {
            state.hub.job_changed(&r.job.id);
        }
    }
    Ok((
        StatusCode::ACCEPTED,
        axum::Json(view(&state, &row, false).await?),
    )
        .into_response())
}

async fn remove(
    State(state): State<AppState>,
    IdPath(id): OptimisationIdPath,
) -> Result<Response, ApiError> {
    state.store.delete_optimisation(&id).await?;
    state.hub.resync();
    Ok(StatusCode::NO_CONTENT.into_response())
}

/// The result as `railwear optimise` writes it (`optimisation.json`, or `evaluations.csv`
/// with `?format=csv`); while the optimisation runs, the evaluations so far assembled the
/// same way (`stopped`: `running`).
async fn result(
    State(state): State<AppState>,
    IdPath(id): OptimisationIdPath,
    ApiQuery(q): ApiQuery<FormatQuery>,
) -> Result<Response, ApiError> {
    let row = state.store.optimisation(&id).await?;
    let r = current_result(&row, state.config.api.max_study_runs as usize).map_err(internal)?;
    Ok(match q.format.unwrap_or_default() {
        Format::Json => axum::Json(r).into_response(),
        Format::Csv => csv_answer(r.to_csv()),
    })
}
