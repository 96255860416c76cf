//! `GET /v1/jobs/{id}/events`: Server-Sent Events, one `iteration` event per stored iteration
//! (event id = iteration number, so a reconnect with `Last-Event-ID` resumes after it), then
//! one terminal `end` event with the final job. Streams end when the service shuts down.

use std::time::Duration;

use axum::Router;
use axum::extract::State;
use axum::http::HeaderMap;
use axum::response::Response;
use axum::routing::get;

use super::jobs::JobView;
use super::watch::{Step, Watch, deleted, json_event, respond};
use crate::service::error::ApiError;
use crate::service::extract::{IdPath, JobIdPath};
use crate::service::state::AppState;
use crate::service::store::JobId;

/// Routes of this resource.
pub fn routes() -> Router<AppState> {
    Router::new().route("/v1/jobs/{id}/events", get(events))
}

/// Fallback re-read period when no notification arrives.
const POLL: Duration = Duration::from_secs(5);
/// Iterations read per store query.
const BATCH: u32 = 100;

/// A job's stream: the iterations after `last`, then the end.
struct JobWatch {
    id: JobId,
    last: i64,
}

impl Watch for JobWatch {
    async fn read(&mut self, state: &AppState) -> Result<Step, ApiError> {
        let items = state
            .store
            .list_iterations(&self.id, self.last, BATCH)
            .await?;
        if let Some(last) = items.last() {
            self.last = last.iteration;
            let events = items
                .iter()
                .map(|it| json_event("iteration", Some(it.iteration.to_string()), it))
                .collect();
            return Ok(Step {
                events,
                done: false,
            });
        }
        Ok(match state.store.find_job(&self.id).await? {
            None => Step::one(deleted(), true),
            Some(row) if row.status.is_terminal() && row.iterations_done <= self.last => {
                Step::one(json_event("end", None, &JobView::of(&row, false)), true)
            }
            Some(_) => Step::idle(),
        })
    }

    fn wakes_on(&self, job: &JobId) -> bool {
        *job == self.id
    }
}

async fn events(
    State(state): State<AppState>,
    IdPath(id): JobIdPath,
    headers: HeaderMap,
) -> Result<Response, ApiError> {
    // Subscribe before the first read so that no change in between is missed.
    let rx = state.hub.subscribe();
    state.store.job(&id).await?;
    let last = match headers.get("last-event-id") {
        None => 0,
        Some(v) => v
            .to_str()
            .ok()
            .and_then(|s| s.trim().parse::<i64>().ok())
            .filter(|n| *n >= 0)
            .ok_or_else(|| {
                ApiError::BadRequest("Last-Event-ID must be an iteration number".to_string())
            })?,
    };
    Ok(respond(state, rx, JobWatch { id, last }, POLL))
}
