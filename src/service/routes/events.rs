//! `GET /v1/jobs/{id}/events`: Server-Sent Events, one `iteration` event per stored iteration
//! (event id = iteration number, so a reconnect with `Last-Event-ID` resumes after it), then
//! one terminal `end` event with the final job. Streams end when the service shuts down.

use std::collections::VecDeque;
use std::convert::Infallible;
use std::time::Duration;

use axum::Router;
use axum::extract::State;
use axum::http::HeaderMap;
use axum::response::sse::{Event, KeepAlive, Sse};
use axum::response::{IntoResponse, Response};
use axum::routing::get;
use futures_util::stream::{self, Stream};
use tokio::sync::broadcast;

use super::jobs::JobView;
use crate::service::error::ApiError;
use crate::service::events::{Woken, wait_for_change};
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

struct Cursor {
    state: AppState,
    id: JobId,
    last: i64,
    rx: broadcast::Receiver<crate::service::events::Change>,
    pending: VecDeque<Event>,
    done: bool,
}

fn event_json(kind: &str, id: Option<i64>, data: &impl serde::Serialize) -> Event {
    let e = Event::default().event(kind);
    let e = match id {
        Some(i) => e.id(i.to_string()),
        None => e,
    };
    e.json_data(data)
        .unwrap_or_else(|_| Event::default().event("error").data("serialisation failed"))
}

impl Cursor {
    /// Reads what is new; `false` if there is nothing to send yet.
    async fn refill(&mut self) -> Result<bool, ApiError> {
        let items = self
            .state
            .store
            .list_iterations(&self.id, self.last, BATCH)
            .await?;
        if let Some(last) = items.last() {
            self.last = last.iteration;
            for it in &items {
                self.pending
                    .push_back(event_json("iteration", Some(it.iteration), it));
            }
            return Ok(true);
        }
        match self.state.store.find_job(&self.id).await? {
            None => {
                self.pending
                    .push_back(Event::default().event("end").data("{\"deleted\":true}"));
                self.done = true;
                Ok(true)
            }
            Some(row) if row.status.is_terminal() && row.iterations_done <= self.last => {
                self.pending
                    .push_back(event_json("end", None, &JobView::of(&row, false)));
                self.done = true;
                Ok(true)
            }
            Some(_) => Ok(false),
        }
    }

    async fn next(mut self) -> Option<(Result<Event, Infallible>, Self)> {
        loop {
            if let Some(e) = self.pending.pop_front() {
                return Some((Ok(e), self));
            }
            if self.done || self.state.shutdown.is_cancelled() {
                return None;
            }
            match self.refill().await {
                Ok(true) => continue,
                Ok(false) => {}
                Err(e) => {
                    tracing::warn!(error = %e, "event stream read failed");
                }
            }
            // Wait for a change of this job, a fallback poll, or shutdown.
            let id = self.id;
            let woken =
                wait_for_change(&mut self.rx, |j| *j == id, POLL, &self.state.shutdown).await;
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
    let cursor = Cursor {
        state,
        id,
        last,
        rx,
        pending: VecDeque::new(),
        done: false,
    };
    Ok(Sse::new(stream_of(cursor))
        .keep_alive(KeepAlive::default())
        .into_response())
}
