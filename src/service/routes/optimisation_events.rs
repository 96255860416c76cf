//! `GET /v1/optimisations/{id}/events`: Server-Sent Events of an optimisation, as for jobs
//! and studies. A `progress` event whenever its status, progress (evaluations, batches, the
//! newest batch's stored iterations) or best point changed — event id = the evaluations done
//! — and one terminal `end` event with the whole optimisation (as `GET
//! /v1/optimisations/{id}` shows it) once it has succeeded, failed or been cancelled, or
//! `{"deleted":true}` if it was deleted. A stream ends when the service shuts down.
//!
//! The stream wakes on every change of a job of its batches (the hub; across processes on
//! PostgreSQL through its notifications) and re-reads at least every [`POLL`]: the driver,
//! which may run in another process, writes evaluations without a job change of its own.

use std::collections::HashSet;
use std::time::Duration;

use axum::Router;
use axum::extract::State;
use axum::response::Response;
use axum::routing::get;
use serde_json::Value;

use super::optimisations::{OptimisationIdPath, view};
use super::watch::{Step, Watch, deleted, json_event, respond};
use crate::service::error::ApiError;
use crate::service::extract::IdPath;
use crate::service::state::AppState;
use crate::service::store::{JobId, OptimisationId};

/// Routes of this resource.
pub fn routes() -> Router<AppState> {
    Router::new().route("/v1/optimisations/{id}/events", get(events))
}

/// Fallback re-read period: the longest a `progress` event can lag the driver's write.
pub const POLL: Duration = Duration::from_secs(2);

/// The fields of a `progress` event (a subset of the optimisation's view).
const PROGRESS_FIELDS: [&str; 4] = ["status", "cancel_requested", "progress", "best"];

struct OptimisationWatch {
    id: OptimisationId,
    /// The jobs of its batches at the last read (the changes that wake the stream).
    jobs: HashSet<JobId>,
    last: Option<Value>,
}

impl Watch for OptimisationWatch {
    async fn read(&mut self, state: &AppState) -> Result<Step, ApiError> {
        let row = match state
            .store
            .optimisation(&self.id)
            .await
            .map_err(ApiError::from)
        {
            Ok(row) => row,
            Err(ApiError::NotFound(_)) => return Ok(Step::one(deleted(), true)),
            Err(e) => return Err(e),
        };
        let mut jobs = HashSet::new();
        for (_, study) in state.store.optimisation_studies(&self.id).await? {
            let runs = state.store.study_runs(&study).await?;
            jobs.extend(runs.into_iter().map(|r| r.job.id));
        }
        self.jobs = jobs;
        let full = serde_json::to_value(view(state, &row, true).await?)
            .map_err(|e| ApiError::Internal(e.to_string()))?;
        if row.status.is_terminal() {
            return Ok(Step::one(json_event("end", None, &full), true));
        }
        let progress: serde_json::Map<String, Value> = PROGRESS_FIELDS
            .iter()
            .map(|k| (k.to_string(), full[*k].clone()))
            .collect();
        let progress = Value::Object(progress);
        if self.last.as_ref() == Some(&progress) {
            return Ok(Step::idle());
        }
        let evaluations = progress["progress"]["evaluations"].as_u64().unwrap_or(0);
        let event = json_event("progress", Some(evaluations.to_string()), &progress);
        self.last = Some(progress);
        Ok(Step::one(event, false))
    }

    fn wakes_on(&self, job: &JobId) -> bool {
        self.jobs.contains(job)
    }
}

async fn events(
    State(state): State<AppState>,
    IdPath(id): OptimisationIdPath,
) -> Result<Response, ApiError> {
    // Subscribe before the first read so that no change in between is missed.
    let rx = state.hub.subscribe();
    state.store.optimisation(&id).await?;
    let watch = OptimisationWatch {
        id,
        jobs: HashSet::new(),
        last: None,
    };
    Ok(respond(state, rx, watch, POLL))
}
