//! Job change notifications feeding the SSE streams and idle workers.
//!
//! The database is the source of truth: a notification only says "job X changed", and each
//! subscriber re-reads what it has not sent yet. A lagging subscriber therefore loses
//! nothing (it re-reads), and a reconnect with `Last-Event-ID` resumes from the store.

use std::sync::Arc;

use tokio::sync::{Notify, broadcast};

use super::store::JobId;

/// Capacity of the broadcast channel (a lagging receiver simply re-reads the store).
const CAPACITY: usize = 1024;

/// The per-process hub (cheap to clone).
#[derive(Clone, Debug)]
pub struct EventHub {
    changed: broadcast::Sender<JobId>,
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
        let _ = self.changed.send(*id);
    }

    /// A receiver of job changes; subscribe *before* reading the store so no change is missed.
    pub fn subscribe(&self) -> broadcast::Receiver<JobId> {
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
