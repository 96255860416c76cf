//! The SQL-backed queue: claim in one statement, a per-job lease renewed by a heartbeat,
//! every worker write fenced on the lease owner (a fresh token per claim), and a reaper that
//! re-queues only jobs whose lease expired, failing those out of attempts.
//!
//! Results are stored exactly once although execution is at least once: each iteration row
//! is keyed on (job, iteration) and written in the same transaction as the progress update
//! and the resume profile; the progress update is also fenced on the expected previous
//! iteration, so a worker can never store an iteration twice or out of order.

use super::store::{JobId, Store, f64s_to_blob, now_ms};

/// A job handed to a worker by [`claim`].
#[derive(Clone, Debug)]
pub struct Claimed {
    /// Job id.
    pub id: JobId,
    /// Fencing token of this claim.
    pub owner: String,
    /// Normalised spec JSON.
    pub spec_json: String,
    /// Iterations requested.
    pub iterations: u32,
    /// Last stored iteration.
    pub iterations_done: u32,
    /// Wheel passages of the stored iterations.
    pub cumulative_passes: f64,
    /// This claim's attempt number (1-based).
    pub attempt: i64,
}

/// Why a fenced write did not happen.
#[derive(Debug, thiserror::Error)]
pub enum QueueError {
    /// The lease is no longer ours (expired and re-queued, or the job was removed).
    #[error("lease lost")]
    LeaseLost,
    /// A database failure.
    #[error("database: {0}")]
    Database(#[from] sqlx::Error),
}

/// Everything stored for one iteration.
#[derive(Clone, Debug)]
pub struct IterationRecord {
    /// Iteration number (1-based).
    pub iteration: u32,
    /// Wheel passages after it.
    pub cumulative_passes: f64,
    /// `IterationResult` JSON.
    pub result_json: String,
    /// Roughness levels, dB re 1 µm.
    pub roughness_db: Vec<f64>,
    /// Growth rates, per wheel passage.
    pub growth_per_pass: Vec<f64>,
    /// Force levels, dB re 1 N, in the `store::force_layout` order.
    pub force_db: Vec<f64>,
    /// Uniform wear depth of the iteration, m.
    pub mean_depth_m: f64,
    /// Rms of the applied fluctuating wear, m.
    pub rms_fluctuation_m: f64,
    /// Largest |applied fluctuating wear|, m.
    pub max_fluctuation_m: f64,
    /// Whether any wheel lost contact.
    pub contact_lost: bool,
    /// Window profile: first position, m.
    pub window_x0_m: f64,
    /// Window profile: spacing, m.
    pub dx_m: f64,
    /// Window profile heights, m.
    pub window_profile: Vec<f64>,
    /// The whole rail profile (little-endian f64) to resume from.
    pub resume_profile: Vec<u8>,
}

/// What the worker should do after storing an iteration.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum AfterStore {
    /// Go on with the next iteration.
    Continue,
    /// That was the last iteration: the job has succeeded.
    Finished,
    /// A client asked to cancel: stop (and call [`finish_cancelled`]).
    CancelRequested,
}

/// Claims the oldest queued job for `owner` with a lease of `lease_ms`, in one statement.
pub async fn claim(
    store: &Store,
    owner: &str,
    lease_ms: i64,
) -> Result<Option<Claimed>, sqlx::Error> {
    let now = now_ms();
    let row: Option<(String, String, i64, i64, f64, i64)> = sqlx::query_as(
        "UPDATE jobs SET status = 'running', lease_owner = ?1, lease_expires_ms = ?2 + ?3, \
         attempts = attempts + 1, started_ms = COALESCE(started_ms, ?2), updated_ms = ?2 \
         WHERE id = (SELECT id FROM jobs WHERE status = 'queued' ORDER BY seq LIMIT 1) \
         RETURNING id, spec_json, iterations, iterations_done, cumulative_passes, attempts",
    )
    .bind(owner.to_string())
    .bind(now)
    .bind(lease_ms)
    .fetch_optional(&store.writer)
    .await?;
    row.map(
        |(id, spec_json, iterations, done, cumulative_passes, attempt)| {
            Ok(Claimed {
                id: JobId::from_column(&id, "id")?,
                owner: owner.to_string(),
                spec_json,
                iterations: u32::try_from(iterations).unwrap_or(0),
                iterations_done: u32::try_from(done).unwrap_or(0),
                cumulative_passes,
                attempt,
            })
        },
    )
    .transpose()
}

/// Renews the lease; `Err(LeaseLost)` if it is no longer ours.
pub async fn heartbeat(
    store: &Store,
    id: &JobId,
    owner: &str,
    lease_ms: i64,
) -> Result<(), QueueError> {
    let now = now_ms();
    let n = sqlx::query(
        "UPDATE jobs SET lease_expires_ms = ?3 + ?4 \
         WHERE id = ?1 AND lease_owner = ?2 AND status = 'running'",
    )
    .bind(id.to_string())
    .bind(owner.to_string())
    .bind(now)
    .bind(lease_ms)
    .execute(&store.writer)
    .await?
    .rows_affected();
    fenced(n)
}

/// Whether a client asked to cancel the job (fenced read: `Err(LeaseLost)` if not ours).
pub async fn cancel_requested(store: &Store, id: &JobId, owner: &str) -> Result<bool, QueueError> {
    let flag: Option<i64> = sqlx::query_scalar(
        "SELECT cancel_requested FROM jobs WHERE id = ? AND lease_owner = ? AND status = 'running'",
    )
    .bind(id.to_string())
    .bind(owner.to_string())
    .fetch_optional(&store.writer)
    .await?;
    flag.map(|f| f != 0).ok_or(QueueError::LeaseLost)
}

/// The resume state of a job: (iteration, cumulative passes, whole-rail profile bytes).
pub async fn load_state(
    store: &Store,
    id: &JobId,
) -> Result<Option<(u32, f64, Vec<u8>)>, sqlx::Error> {
    let row: Option<(i64, f64, Vec<u8>)> = sqlx::query_as(
        "SELECT iteration, cumulative_passes, profile FROM job_state WHERE job_id = ?",
    )
    .bind(id.to_string())
    .fetch_optional(&store.writer)
    .await?;
    Ok(row.map(|(i, c, p)| (u32::try_from(i).unwrap_or(0), c, p)))
}

/// Stores one iteration, its progress and its resume profile in one `BEGIN IMMEDIATE`
/// transaction, fenced on the lease owner and on the previous iteration; renews the lease
/// and, after the last iteration, marks the job succeeded in the same transaction.
pub async fn store_iteration(
    store: &Store,
    claim: &Claimed,
    rec: &IterationRecord,
    lease_ms: i64,
) -> Result<AfterStore, QueueError> {
    let now = now_ms();
    let last = rec.iteration >= claim.iterations;
    let mut tx = store.write_tx().await?;
    let fenced: Option<i64> = sqlx::query_scalar(
        "UPDATE jobs SET iterations_done = ?4, cumulative_passes = ?5, updated_ms = ?6, \
         lease_expires_ms = ?6 + ?7, \
         status = CASE WHEN ?8 THEN 'succeeded' ELSE status END, \
         lease_owner = CASE WHEN ?8 THEN NULL ELSE lease_owner END, \
         finished_ms = CASE WHEN ?8 THEN ?6 ELSE finished_ms END \
         WHERE id = ?1 AND lease_owner = ?2 AND status = 'running' AND iterations_done = ?3 \
         RETURNING cancel_requested",
    )
    .bind(claim.id.to_string())
    .bind(claim.owner.clone())
    .bind(i64::from(rec.iteration) - 1)
    .bind(i64::from(rec.iteration))
    .bind(rec.cumulative_passes)
    .bind(now)
    .bind(lease_ms)
    .bind(last)
    .fetch_optional(&mut *tx)
    .await?;
    let Some(cancel) = fenced else {
        tx.rollback().await?;
        return Err(QueueError::LeaseLost);
    };
    sqlx::query(
        "INSERT INTO iterations (job_id, iteration, cumulative_passes, result_json, roughness_db, \
         growth_per_pass, force_db, mean_depth_m, rms_fluctuation_m, max_fluctuation_m, \
         contact_lost, window_x0_m, dx_m, window_profile, created_ms) \
         VALUES (?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?)",
    )
    .bind(claim.id.to_string())
    .bind(i64::from(rec.iteration))
    .bind(rec.cumulative_passes)
    .bind(rec.result_json.clone())
    .bind(f64s_to_blob(&rec.roughness_db))
    .bind(f64s_to_blob(&rec.growth_per_pass))
    .bind(f64s_to_blob(&rec.force_db))
    .bind(rec.mean_depth_m)
    .bind(rec.rms_fluctuation_m)
    .bind(rec.max_fluctuation_m)
    .bind(rec.contact_lost)
    .bind(rec.window_x0_m)
    .bind(rec.dx_m)
    .bind(f64s_to_blob(&rec.window_profile))
    .bind(now)
    .execute(&mut *tx)
    .await?;
    if last {
        // Nothing left to resume.
        sqlx::query("DELETE FROM job_state WHERE job_id = ?")
            .bind(claim.id.to_string())
            .execute(&mut *tx)
            .await?;
    } else {
        sqlx::query(
            "INSERT INTO job_state (job_id, iteration, cumulative_passes, profile) \
             VALUES (?1, ?2, ?3, ?4) ON CONFLICT (job_id) DO UPDATE SET \
             iteration = excluded.iteration, cumulative_passes = excluded.cumulative_passes, \
             profile = excluded.profile",
        )
        .bind(claim.id.to_string())
        .bind(i64::from(rec.iteration))
        .bind(rec.cumulative_passes)
        .bind(rec.resume_profile.clone())
        .execute(&mut *tx)
        .await?;
    }
    tx.commit().await?;
    Ok(if last {
        AfterStore::Finished
    } else if cancel != 0 {
        AfterStore::CancelRequested
    } else {
        AfterStore::Continue
    })
}

async fn finish(
    store: &Store,
    claim: &Claimed,
    status: &str,
    error: Option<String>,
) -> Result<(), QueueError> {
    let now = now_ms();
    let n = sqlx::query(
        "UPDATE jobs SET status = ?3, error = ?4, lease_owner = NULL, lease_expires_ms = NULL, \
         finished_ms = ?5, updated_ms = ?5 WHERE id = ?1 AND lease_owner = ?2 AND status = 'running'",
    )
    .bind(claim.id.to_string())
    .bind(claim.owner.clone())
    .bind(status.to_string())
    .bind(error)
    .bind(now)
    .execute(&store.writer)
    .await?
    .rows_affected();
    fenced(n)
}

/// Marks the job cancelled (fenced).
pub async fn finish_cancelled(store: &Store, claim: &Claimed) -> Result<(), QueueError> {
    finish(store, claim, "cancelled", None).await
}

/// Marks the job failed with `message` (fenced).
pub async fn fail(store: &Store, claim: &Claimed, message: String) -> Result<(), QueueError> {
    finish(store, claim, "failed", Some(message)).await
}

/// Hands the job back to the queue (shutdown): it keeps its stored iterations, and the
/// interrupted attempt is not counted.
pub async fn hand_back(store: &Store, claim: &Claimed) -> Result<(), QueueError> {
    let n = sqlx::query(
        "UPDATE jobs SET status = 'queued', lease_owner = NULL, lease_expires_ms = NULL, \
         attempts = MAX(attempts - 1, 0), updated_ms = ?3 \
         WHERE id = ?1 AND lease_owner = ?2 AND status = 'running'",
    )
    .bind(claim.id.to_string())
    .bind(claim.owner.clone())
    .bind(now_ms())
    .execute(&store.writer)
    .await?
    .rows_affected();
    fenced(n)
}

/// What one reaper pass did.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub struct Reaped {
    /// Jobs with an expired lease put back in the queue.
    pub requeued: u64,
    /// Jobs with an expired lease and no attempts left, failed (or cancelled if asked).
    pub ended: u64,
    /// Finished jobs deleted by retention.
    pub purged: u64,
}

/// Re-queues running jobs whose lease expired (only those), ends those out of attempts or
/// with a pending cancel, and deletes finished jobs older than `retention_ms` (if any).
pub async fn reap(store: &Store, retention_ms: Option<i64>) -> Result<Reaped, sqlx::Error> {
    let now = now_ms();
    let mut tx = store.write_tx().await?;
    let ended = sqlx::query(
        "UPDATE jobs SET \
         status = CASE WHEN cancel_requested = 1 THEN 'cancelled' ELSE 'failed' END, \
         error = CASE WHEN cancel_requested = 1 THEN error \
                 ELSE 'lease expired on attempt ' || attempts || ' of ' || max_attempts || \
                      ': the worker stopped responding' END, \
         lease_owner = NULL, lease_expires_ms = NULL, finished_ms = ?1, updated_ms = ?1 \
         WHERE status = 'running' AND lease_expires_ms < ?1 \
         AND (attempts >= max_attempts OR cancel_requested = 1)",
    )
    .bind(now)
    .execute(&mut *tx)
    .await?
    .rows_affected();
    let requeued = sqlx::query(
        "UPDATE jobs SET status = 'queued', lease_owner = NULL, lease_expires_ms = NULL, \
         updated_ms = ?1 WHERE status = 'running' AND lease_expires_ms < ?1",
    )
    .bind(now)
    .execute(&mut *tx)
    .await?
    .rows_affected();
    let purged = match retention_ms {
        Some(r) => {
            let cutoff = now.saturating_sub(r);
            // A study's jobs go with their study, once every one of them finished before the
            // cutoff; other jobs one by one.
            let jobs = sqlx::query(
                "DELETE FROM jobs WHERE study_id IS NULL \
                 AND status IN ('succeeded', 'failed', 'cancelled') AND finished_ms < ?",
            )
            .bind(cutoff)
            .execute(&mut *tx)
            .await?
            .rows_affected();
            sqlx::query(
                "DELETE FROM studies WHERE NOT EXISTS (SELECT 1 FROM jobs WHERE \
                 jobs.study_id = studies.id AND (finished_ms IS NULL OR finished_ms >= ?))",
            )
            .bind(cutoff)
            .execute(&mut *tx)
            .await?;
            jobs
        }
        None => 0,
    };
    tx.commit().await?;
    Ok(Reaped {
        requeued,
        ended,
        purged,
    })
}

/// The outcome of a write fenced on the lease owner: exactly one row, or the lease was lost.
fn fenced(rows_affected: u64) -> Result<(), QueueError> {
    if rows_affected == 1 {
        Ok(())
    } else {
        Err(QueueError::LeaseLost)
    }
}
