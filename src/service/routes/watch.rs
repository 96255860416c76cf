//! The one loop behind every Server-Sent Events stream (a job's iterations, a study's and an
//! optimisation's progress): read what is new from the store, send it, and otherwise wait for
//! a change of a watched job ([`crate::service::events`]), a fallback re-read period, or
//! shutdown. The store is the source of truth; a notification only says when to re-read, so
//! a missed one costs at most the poll period.

use std::collections::VecDeque;
use std::convert::Infallible;
use std::future::Future;
use std::time::Duration;

use axum::response::sse::{Event, KeepAlive, Sse};
use axum::response::{IntoResponse, Response};
use futures_util::stream::{self, Stream};
use tokio::sync::broadcast;

use crate::service::error::ApiError;
use crate::service::events::{Change, Woken, wait_for_change};
use crate::service::state::AppState;
use crate::service::store::JobId;

/// What one read of a watched resource gave.
#[derive(Default)]
pub struct Step {
    /// Events to send now, in order.
    pub events: Vec<Event>,
    /// The resource reached its end (finished or deleted): the stream closes after `events`.
    pub done: bool,
}

impl Step {
    /// Nothing new yet.
    pub fn idle() -> Self {
        Self::default()
    }

    /// One event; `done` ends the stream after it.
    pub fn one(event: Event, done: bool) -> Self {
        Self {
            events: vec![event],
            done,
        }
    }
}

/// A resource an SSE stream follows.
pub trait Watch: Send + Sync + 'static {
    /// Reads what is new since the last read.
    fn read(&mut self, state: &AppState) -> impl Future<Output = Result<Step, ApiError>> + Send;

    /// Whether a change of `job` may change what [`Watch::read`] gives.
    fn wakes_on(&self, job: &JobId) -> bool;
}

/// A JSON event of `kind` (with `id` if given); a value that does not serialise becomes an
/// `error` event.
pub fn json_event(kind: &str, id: Option<String>, data: &impl serde::Serialize) -> Event {
    let e = Event::default().event(kind);
    let e = match id {
        Some(i) => e.id(i),
        None => e,
    };
    e.json_data(data)
        .unwrap_or_else(|_| Event::default().event("error").data("serialisation failed"))
}

/// The `end` event of a deleted resource.
pub fn deleted() -> Event {
    Event::default().event("end").data("{\"deleted\":true}")
}

struct Cursor<W> {
    state: AppState,
    watch: W,
    rx: broadcast::Receiver<Change>,
    poll: Duration,
    pending: VecDeque<Event>,
    done: bool,
}

impl<W: Watch> Cursor<W> {
    async fn next(mut self) -> Option<(Result<Event, Infallible>, Self)> {
        loop {
            if let Some(e) = self.pending.pop_front() {
                return Some((Ok(e), self));
            }
            if self.done || self.state.shutdown.is_cancelled() {
                return None;
            }
            match self.watch.read(&self.state).await {
                Ok(step) => {
                    self.done = step.done;
                    if !step.events.is_empty() || step.done {
                        self.pending.extend(step.events);
                        continue;
                    }
                }
                Err(e) => tracing::warn!(error = %e, "event stream read failed"),
            }
            let watch = &self.watch;
            let woken = wait_for_change(
                &mut self.rx,
                |j| watch.wakes_on(j),
                self.poll,
                &self.state.shutdown,
            )
            .await;
            if woken == Woken::Stop {
                return None;
            }
        }
    }
}

fn stream_of<W: Watch>(cursor: Cursor<W>) -> impl Stream<Item = Result<Event, Infallible>> {
    stream::unfold(cursor, Cursor::next)
}

/// The event stream of `watch`, re-read at least every `poll`. Take `rx` from
/// `state.hub.subscribe()` *before* checking that the resource exists, so that no change in
/// between is missed.
pub fn respond<W: Watch>(
    state: AppState,
    rx: broadcast::Receiver<Change>,
    watch: W,
    poll: Duration,
) -> Response {
    let cursor = Cursor {
        state,
        watch,
        rx,
        poll,
        pending: VecDeque::new(),
        done: false,
    };
    Sse::new(stream_of(cursor))
        .keep_alive(KeepAlive::default())
        .into_response()
}
