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
use std::convert::Infallible;
use std::time::Duration;

use axum::Router;
use axum::extract::State;
use axum::response::sse::{Event, KeepAlive, Sse};
use axum::response::{IntoResponse, Response};
use axum::routing::get;
use futures_util::stream::{self, Stream};
use serde_json::Value;
use tokio::sync::broadcast;

use super::optimisations::{OptimisationIdPath, view};
use crate::service::error::ApiError;
use crate::service::events::{Change, Woken, wait_for_change};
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

struct Cursor {
    state: AppState,
    id: OptimisationId,
    /// The jobs of its batches at the last read (the changes that wake the stream).
    jobs: HashSet<JobId>,
    last: Option<Value>,
    rx: broadcast::Receiver<Change>,
    done: bool,
}

impl Cursor {
    /// Reads the optimisation: the event to send now, if any.
    async fn read(&mut self) -> Result<Option<Event>, ApiError> {
        let row = match self.state.store.optimisation(&self.id).await {
            Ok(row) => row,
            Err(e) => {
                let e = ApiError::from(e);
                if matches!(e, ApiError::NotFound(_)) {
                    self.done = true;
                    return Ok(Some(
                        Event::default().event("end").data("{\"deleted\":true}"),
                    ));
                }
                return Err(e);
            }
        };
        let mut jobs = HashSet::new();
        for (_, study) in self.state.store.optimisation_studies(&self.id).await? {
            jobs.extend(
                self.state
                    .store
                    .study_runs(&study)
                    .await?
                    .into_iter()
                    .map(|r| r.job.id),
            );
        }
        self.jobs = jobs;
        let full = serde_json::to_value(view(&self.state, &row, true).await?)
            .map_err(|e| ApiError::Internal(e.to_string()))?;
        if row.status.is_terminal() {
            self.done = true;
            return Ok(Event::default().event("end").json_data(&full).ok());
        }
        let progress: serde_json::Map<String, Value> = PROGRESS_FIELDS
            .iter()
            .map(|k| (k.to_string(), full[*k].clone()))
            .collect();
        let progress = Value::Object(progress);
        if self.last.as_ref() == Some(&progress) {
            return Ok(None);
        }
        let evaluations = progress["progress"]["evaluations"].as_u64().unwrap_or(0);
        let event = Event::default()
            .event("progress")
            .id(evaluations.to_string())
            .json_data(&progress)
            .ok();
        self.last = Some(progress);
        Ok(event)
    }

    async fn next(mut self) -> Option<(Result<Event, Infallible>, Self)> {
        loop {
            if self.done || self.state.shutdown.is_cancelled() {
                return None;
            }
            match self.read().await {
                Ok(Some(e)) => return Some((Ok(e), self)),
                Ok(None) => {}
                Err(e) => tracing::warn!(error = %e, "optimisation event stream read failed"),
            }
            let jobs = &self.jobs;
            let woken = wait_for_change(
                &mut self.rx,
                |j| jobs.contains(j),
                POLL,
                &self.state.shutdown,
            )
            .await;
            if woken == Woken::Stop {
                return None;
            }
        }
    }
}

fn stream_of(cursor: Cursor) -> impl Stream<Item = Result<Event, Infallible>> {
    stream::unfold(cursor, Cursor::next)
}

async fn events(
    State(state): State<AppState>,
    IdPath(id): OptimisationIdPath,
) -> Result<Response, ApiError> {
    // Subscribe before the first read so that no change in between is missed.
    let rx = state.hub.subscribe();
    state.store.optimisation(&id).await?;
    let cursor = Cursor {
        state,
        id,
        jobs: HashSet::new(),
        last: None,
        rx,
        done: false,
    };
    Ok(Sse::new(stream_of(cursor))
        .keep_alive(KeepAlive::default())
        .into_response())
}
