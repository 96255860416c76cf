//! Job change notifications feeding the SSE streams and idle workers.
//!
//! The database is the source of truth: a notification only says "job X changed", and each
//! subscriber re-reads what it has not sent yet. A lagging subscriber therefore loses
//! nothing (it re-reads), and a reconnect with `Last-Event-ID` resumes from the store.
//! Changes made by other processes (on PostgreSQL) arrive through [`super::notify`]; when
//! its listener reconnects it sends [`Change::Any`], because notifications sent while it
//! was away are lost, and every subscriber re-reads.

use std::sync::Arc;

use tokio::sync::{Notify, broadcast};

use super::store::JobId;

/// Capacity of the broadcast channel (a lagging receiver simply re-reads the store).
const CAPACITY: usize = 1024;

/// What changed.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Change {
    /// This job (a new iteration or status).
    Job(JobId),
    /// Possibly any job (notifications may have been missed): re-read.
    Any,
}

/// The per-process hub (cheap to clone).
#[derive(Clone, Debug)]
pub struct EventHub {
    changed: broadcast::Sender<Change>,
    submitted: Arc<Notify>,
}

impl Default for EventHub {
    fn default() -> Self {
        Self::new()
    }
}

impl EventHub {
    /// A hub with no subscribers.
    pub fn new() -> Self {
        let (changed, _) = broadcast::channel(CAPACITY);
        Self {
            changed,
            submitted: Arc::new(Notify::new()),
        }
    }

    /// Tells subscribers that job `id` changed (new iteration or status).
    pub fn job_changed(&self, id: &JobId) {
        // No receiver is fine: nobody is watching.
        let _ = self.changed.send(Change::Job(*id));
    }

    /// Tells every subscriber to re-read (changes may have been missed) and wakes idle
    /// workers.
    pub fn resync(&self) {
        let _ = self.changed.send(Change::Any);
        self.submitted.notify_waiters();
    }

    /// A receiver of job changes; subscribe *before* reading the store so no change is missed.
    pub fn subscribe(&self) -> broadcast::Receiver<Change> {
        self.changed.subscribe()
    }

    /// Wakes idle workers: a job was queued.
    pub fn job_submitted(&self) {
        self.submitted.notify_waiters();
    }

    /// The notifier of submissions (create a `notified()` future and `enable()` it before
    /// looking for work, so a submission in between is not missed).
    pub fn submitted(&self) -> Arc<Notify> {
        self.submitted.clone()
    }
}

/// How a wait for a change ended.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Woken {
    /// A watched job changed, the receiver lagged (re-read anyway) or the poll period ran out.
    Reread,
    /// The service is shutting down or the hub is gone: end the stream.
    Stop,
}

/// Waits until `rx` reports a job for which `watched` is true (or lags), `poll` passes — the
/// fallback re-read in case a notification was missed — or `shutdown` is cancelled.
pub async fn wait_for_change(
    rx: &mut broadcast::Receiver<Change>,
    watched: impl Fn(&JobId) -> bool,
    poll: std::time::Duration,
    shutdown: &tokio_util::sync::CancellationToken,
) -> Woken {
    let deadline = tokio::time::sleep(poll);
    tokio::pin!(deadline);
    loop {
        tokio::select! {
            _ = shutdown.cancelled() => return Woken::Stop,
            _ = &mut deadline => return Woken::Reread,
            msg = rx.recv() => match msg {
                Ok(Change::Any) => return Woken::Reread,
                Ok(Change::Job(id)) if watched(&id) => return Woken::Reread,
                Ok(_) => {}
                Err(broadcast::error::RecvError::Lagged(_)) => return Woken::Reread,
                Err(broadcast::error::RecvError::Closed) => return Woken::Stop,
            },
        }
    }
}
