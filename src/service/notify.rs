//! Changes made by other processes: on PostgreSQL, one `LISTEN` connection per process turns
//! the store's notifications ([`JOB_CHANNEL`]: a job id; [`QUEUE_CHANNEL`]: work was queued)
//! into this process's [`EventHub`] wake-ups, so that an API node streams the iterations of
//! a job computed on another machine and an idle worker claims a job submitted elsewhere at
//! once.
//!
//! Notifications are hints, never data: they are lost while the listener is disconnected
//! (its backend terminated, the server restarted, the network cut). After every reconnect
//! the listener sends [`EventHub::resync`] so that every stream re-reads the tables; the
//! streams' own periodic re-read covers the time the listener is down, and workers poll.

use std::time::Duration;

use sqlx::postgres::PgListener;
use tokio_util::sync::CancellationToken;

use super::events::EventHub;
use super::metrics::Metrics;
use super::store::JobId;
use super::store::PgStore;
use super::store::postgres::{JOB_CHANNEL, QUEUE_CHANNEL};

/// First wait before reconnecting a lost listener; doubled per failure up to [`MAX_BACKOFF`].
const FIRST_BACKOFF: Duration = Duration::from_millis(100);
/// Longest wait between reconnection attempts.
const MAX_BACKOFF: Duration = Duration::from_secs(5);

/// Listens until `shutdown`, reconnecting with backoff.
/// Each connection counts in `railwear_change_listener_connects_total`.
pub async fn listen_loop(
    store: PgStore,
    hub: EventHub,
    metrics: std::sync::Arc<Metrics>,
    shutdown: CancellationToken,
) {
    let mut backoff = FIRST_BACKOFF;
    while !shutdown.is_cancelled() {
        match listen_once(&store, &hub, &metrics, &shutdown).await {
            Ok(()) => backoff = FIRST_BACKOFF,
            Err(e) => {
                tracing::warn!(error = %e, retry_ms = backoff.as_millis() as u64,
                    "change listener unavailable");
            }
        }
        // Whatever happened while not listening is re-read.
        hub.resync();
        tokio::select! {
            _ = shutdown.cancelled() => return,
            _ = tokio::time::sleep(backoff) => {}
        }
        backoff = (backoff * 2).min(MAX_BACKOFF);
    }
}

/// One listener connection: `Ok` when it was lost after working, `Err` if it failed.
async fn listen_once(
    store: &PgStore,
    hub: &EventHub,
    metrics: &Metrics,
    shutdown: &CancellationToken,
) -> Result<(), sqlx::Error> {
    let mut listener = PgListener::connect_with(store.pool()).await?;
    let pid = listener_pid(&mut listener).await;
    // Last, so that `pg_stat_activity.query` of this connection shows the LISTEN.
    listener.listen_all([JOB_CHANNEL, QUEUE_CHANNEL]).await?;
    // Counted before it is logged, so that a reader of the log finds the count at least there.
    metrics.listener_connected();
    tracing::info!(pid = ?pid, "change listener connected");
    // Anything before this point was missed.
    hub.resync();
    loop {
        let next = tokio::select! {
            _ = shutdown.cancelled() => return Ok(()),
            n = listener.try_recv() => n?,
        };
        let Some(n) = next else {
            tracing::warn!("change listener lost its connection; reconnecting");
            return Ok(());
        };
        if n.channel() == QUEUE_CHANNEL {
            hub.job_submitted();
        } else if let Ok(id) = n.payload().parse::<JobId>() {
            hub.job_changed(&id);
        }
    }
}

/// The backend process id of the listener's connection (logged, so that an operator can
/// match it in `pg_stat_activity`).
async fn listener_pid(listener: &mut PgListener) -> Option<i32> {
    sqlx::query_scalar("SELECT pg_backend_pid()")
        .fetch_one(listener)
        .await
        .ok()
}
