//! The SQLite store: one writer connection (every write transaction `BEGIN IMMEDIATE`) and a
//! read pool, WAL journal, `synchronous = NORMAL`, an explicit busy timeout; migrations from
//! `migrations/` embedded and applied at start-up. Queries are checked at run time (no
//! compile-time macros needing a live database).

use std::str::FromStr;
use std::time::{Duration, SystemTime, UNIX_EPOCH};

use serde::Serialize;
use sqlx::sqlite::{
    SqliteConnectOptions, SqliteJournalMode, SqlitePool, SqlitePoolOptions, SqliteSynchronous,
};
use sqlx::{Row, Sqlite, Transaction};

use super::config::ServeArgs;
use super::error::ApiError;

/// Why the store could not be opened.
#[derive(Debug, thiserror::Error)]
pub enum StoreError {
    /// Connecting or configuring SQLite failed.
    #[error("cannot open the database {url}: {source}")]
    Open {
        /// The URL or path given.
        url: String,
        /// Cause.
        source: sqlx::Error,
    },
    /// A migration failed.
    #[error("migrations: {0}")]
    Migrate(#[from] sqlx::migrate::MigrateError),
}

/// The job store (cheap to clone).
#[derive(Clone, Debug)]
pub struct Store {
    /// The single writer connection.
    pub(crate) writer: SqlitePool,
    /// Read-only connections for the API.
    pub(crate) reader: SqlitePool,
}

/// Unix time now, ms.
pub fn now_ms() -> i64 {
    SystemTime::now()
        .duration_since(UNIX_EPOCH)
        .map(|d| d.as_millis().min(i64::MAX as u128) as i64)
        .unwrap_or(0)
}

/// RFC 3339 UTC timestamp (millisecond precision) of a Unix time in ms.
pub fn rfc3339(ms: i64) -> String {
    let secs = ms.div_euclid(1000);
    let milli = ms.rem_euclid(1000);
    let days = secs.div_euclid(86_400);
    let sod = secs.rem_euclid(86_400);
    // Civil date from days since 1970-01-01 (H. Hinnant, "chrono-compatible low-level date
    // algorithms", civil_from_days).
    let z = days + 719_468;
    let era = z.div_euclid(146_097);
    let doe = z.rem_euclid(146_097);
    let yoe = (doe - doe / 1460 + doe / 36_524 - doe / 146_096) / 365;
    let doy = doe - (365 * yoe + yoe / 4 - yoe / 100);
    let mp = (5 * doy + 2) / 153;
    let day = doy - (153 * mp + 2) / 5 + 1;
    let month = if mp < 10 { mp + 3 } else { mp - 9 };
    let year = yoe + era * 400 + i64::from(month <= 2);
    format!(
        "{year:04}-{month:02}-{day:02}T{:02}:{:02}:{:02}.{milli:03}Z",
        sod / 3600,
        (sod / 60) % 60,
        sod % 60
    )
}

/// Little-endian f64 bytes of `values` (exact).
pub fn f64s_to_blob(values: &[f64]) -> Vec<u8> {
    values.iter().flat_map(|v| v.to_le_bytes()).collect()
}

/// Values of a little-endian f64 BLOB (a trailing partial value is ignored).
pub fn blob_to_f64s(bytes: &[u8]) -> Vec<f64> {
    bytes
        .chunks_exact(8)
        .map(|c| {
            let mut b = [0u8; 8];
            b.copy_from_slice(c);
            f64::from_le_bytes(b)
        })
        .collect()
}

/// Job status (the `status` column).
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, serde::Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum JobStatus {
    /// Waiting for a worker.
    Queued,
    /// Leased by a worker.
    Running,
    /// All iterations stored.
    Succeeded,
    /// Stopped by an error or out of attempts.
    Failed,
    /// Cancelled by a client.
    Cancelled,
}

impl JobStatus {
    /// The column value.
    pub fn as_str(self) -> &'static str {
        match self {
            JobStatus::Queued => "queued",
            JobStatus::Running => "running",
            JobStatus::Succeeded => "succeeded",
            JobStatus::Failed => "failed",
            JobStatus::Cancelled => "cancelled",
        }
    }

    /// Parses a column value.
    pub fn parse(s: &str) -> Option<Self> {
        Some(match s {
            "queued" => JobStatus::Queued,
            "running" => JobStatus::Running,
            "succeeded" => JobStatus::Succeeded,
            "failed" => JobStatus::Failed,
            "cancelled" => JobStatus::Cancelled,
            _ => return None,
        })
    }

    /// Whether the job will not change any more.
    pub fn is_terminal(self) -> bool {
        matches!(
            self,
            JobStatus::Succeeded | JobStatus::Failed | JobStatus::Cancelled
        )
    }
}

/// One row of `jobs` as the API shows it.
#[derive(Clone, Debug)]
pub struct JobRow {
    /// Insertion order (list cursor).
    pub seq: i64,
    /// Public id.
    pub id: String,
    /// Job name.
    pub name: String,
    /// Status.
    pub status: JobStatus,
    /// Normalised spec JSON.
    pub spec_json: String,
    /// Train labels JSON.
    pub train_labels_json: String,
    /// Iterations requested.
    pub iterations: i64,
    /// Wheel passages per iteration.
    pub passes_per_iteration: f64,
    /// Last stored iteration.
    pub iterations_done: i64,
    /// Wheel passages represented by the stored iterations.
    pub cumulative_passes: f64,
    /// Claims so far.
    pub attempts: i64,
    /// Claims allowed.
    pub max_attempts: i64,
    /// Whether a cancel is pending.
    pub cancel_requested: bool,
    /// Failure message.
    pub error: Option<String>,
    /// Times, Unix ms.
    pub created_ms: i64,
    /// Last change.
    pub updated_ms: i64,
    /// First claim.
    pub started_ms: Option<i64>,
    /// Terminal state reached.
    pub finished_ms: Option<i64>,
}

const JOB_COLUMNS: &str = "seq, id, name, status, spec_json, train_labels_json, iterations, \
     passes_per_iteration, iterations_done, cumulative_passes, attempts, max_attempts, \
     cancel_requested, error, created_ms, updated_ms, started_ms, finished_ms";

fn job_from_row(r: &sqlx::sqlite::SqliteRow) -> Result<JobRow, sqlx::Error> {
    let status: String = r.try_get("status")?;
    Ok(JobRow {
        seq: r.try_get("seq")?,
        id: r.try_get("id")?,
        name: r.try_get("name")?,
        status: JobStatus::parse(&status).ok_or_else(|| sqlx::Error::ColumnDecode {
            index: "status".into(),
            source: format!("unknown status {status:?}").into(),
        })?,
        spec_json: r.try_get("spec_json")?,
        train_labels_json: r.try_get("train_labels_json")?,
        iterations: r.try_get("iterations")?,
        passes_per_iteration: r.try_get("passes_per_iteration")?,
        iterations_done: r.try_get("iterations_done")?,
        cumulative_passes: r.try_get("cumulative_passes")?,
        attempts: r.try_get("attempts")?,
        max_attempts: r.try_get("max_attempts")?,
        cancel_requested: r.try_get::<i64, _>("cancel_requested")? != 0,
        error: r.try_get("error")?,
        created_ms: r.try_get("created_ms")?,
        updated_ms: r.try_get("updated_ms")?,
        started_ms: r.try_get("started_ms")?,
        finished_ms: r.try_get("finished_ms")?,
    })
}

/// A job to insert.
#[derive(Clone, Debug)]
pub struct NewJob {
    /// Name.
    pub name: String,
    /// Normalised spec JSON.
    pub spec_json: String,
    /// Train labels JSON array.
    pub train_labels_json: String,
    /// Iterations.
    pub iterations: u32,
    /// Wheel passages per iteration.
    pub passes_per_iteration: f64,
    /// Claims allowed.
    pub max_attempts: u32,
    /// Client's idempotency key.
    pub idempotency_key: Option<String>,
    /// Refuse the job (429) when this many jobs are already queued (`None`: no limit).
    pub max_queued: Option<u32>,
}

/// `Retry-After` of a submission refused because the queue is full, s: about the time a
/// worker needs to take the next job off a full queue (one small job).
pub const QUEUE_FULL_RETRY_AFTER_SECS: u64 = 10;

/// What `insert_job` did.
#[derive(Debug)]
pub enum Inserted {
    /// A new job.
    Created(JobRow),
    /// The idempotency key was used before with the same spec: that job.
    Existing(JobRow),
}

/// Outcome of a cancel request.
#[derive(Debug)]
pub enum Cancelled {
    /// The job was queued and is now cancelled.
    Now(JobRow),
    /// The job is running; it stops before its next iteration.
    Requested(JobRow),
    /// The job had already finished.
    AlreadyFinished(JobRow),
}

/// Summary of a stored iteration.
#[derive(Clone, Debug, Serialize)]
pub struct IterationSummary {
    /// Iteration number (1-based).
    pub iteration: i64,
    /// Wheel passages after it.
    pub cumulative_passes: f64,
    /// Uniform wear depth of this iteration, m.
    pub mean_depth_m: f64,
    /// Rms of the applied fluctuating wear, m.
    pub rms_fluctuation_m: f64,
    /// Largest |applied fluctuating wear|, m.
    pub max_fluctuation_m: f64,
    /// Whether any wheel lost contact.
    pub contact_lost: bool,
    /// Roughness band levels after it, dB re 1 µm (longest wavelength first).
    pub roughness_level_db: Vec<f64>,
    /// When it was stored (RFC 3339).
    pub stored_at: String,
}

/// One iteration's spectra (the BLOB columns).
#[derive(Clone, Debug)]
pub struct SpectraRow {
    /// Iteration.
    pub iteration: i64,
    /// Wheel passages after it.
    pub cumulative_passes: f64,
    /// Roughness levels, dB re 1 µm.
    pub roughness_db: Vec<f64>,
    /// Growth rates, per wheel passage.
    pub growth_per_pass: Vec<f64>,
    /// Force levels, dB re 1 N, train-major then leading/trailing then band.
    pub force_db: Vec<f64>,
}

/// The stored window profile of one iteration.
#[derive(Clone, Debug)]
pub struct ProfileRow {
    /// Position of the first sample, m.
    pub x0_m: f64,
    /// Sample spacing, m.
    pub dx_m: f64,
    /// Heights, m.
    pub heights_m: Vec<f64>,
}

/// Counts of the store for `/metrics`.
#[derive(Clone, Debug, Default, PartialEq, Eq)]
pub struct JobCounts {
    /// (status, jobs) for every status present.
    pub jobs: Vec<(JobStatus, i64)>,
    /// Stored iteration rows of all jobs.
    pub iterations: i64,
}

impl JobCounts {
    /// Jobs of one status (0 if none).
    pub fn by_status(&self, status: JobStatus) -> i64 {
        self.jobs
            .iter()
            .find(|(s, _)| *s == status)
            .map_or(0, |(_, n)| *n)
    }
}

fn connect_options(cfg: &ServeArgs) -> Result<SqliteConnectOptions, StoreError> {
    let base = if cfg.db.starts_with("sqlite:") {
        SqliteConnectOptions::from_str(&cfg.db).map_err(|source| StoreError::Open {
            url: cfg.db.clone(),
            source,
        })?
    } else {
        SqliteConnectOptions::new().filename(&cfg.db)
    };
    Ok(base
        .create_if_missing(true)
        .journal_mode(SqliteJournalMode::Wal)
        .synchronous(SqliteSynchronous::Normal)
        .busy_timeout(Duration::from_millis(cfg.busy_timeout_ms))
        .foreign_keys(true))
}

impl Store {
    /// Opens (creating if needed) the database and applies the migrations.
    pub async fn open(cfg: &ServeArgs) -> Result<Self, StoreError> {
        let opts = connect_options(cfg)?;
        let open_err = |source| StoreError::Open {
            url: cfg.db.clone(),
            source,
        };
        let writer = SqlitePoolOptions::new()
            .max_connections(1)
            .min_connections(1)
            .acquire_timeout(Duration::from_secs(60))
            .connect_with(opts.clone())
            .await
            .map_err(open_err)?;
        sqlx::migrate!("./migrations").run(&writer).await?;
        let reader = SqlitePoolOptions::new()
            .max_connections(cfg.read_connections)
            .acquire_timeout(Duration::from_secs(30))
            .connect_with(opts.read_only(true))
            .await
            .map_err(open_err)?;
        Ok(Self { writer, reader })
    }

    /// Closes both pools (waits for connections to be returned).
    pub async fn close(&self) {
        self.reader.close().await;
        self.writer.close().await;
    }

    /// A write transaction on the writer connection, begun with `BEGIN IMMEDIATE`.
    pub async fn write_tx(&self) -> Result<Transaction<'static, Sqlite>, sqlx::Error> {
        self.writer.begin_with("BEGIN IMMEDIATE").await
    }

    /// Whether the database answers.
    pub async fn ping(&self) -> Result<(), sqlx::Error> {
        sqlx::query("SELECT 1")
            .execute(&self.reader)
            .await
            .map(|_| ())
    }

    /// Inserts a job, honouring the idempotency key (same key and same normalised spec: the
    /// existing job; same key and another spec: 409) and the queue limit (429 when
    /// `max_queued` jobs are already queued; checked in the same write transaction, so
    /// concurrent submissions cannot overshoot it; a replayed idempotent submission is answered
    /// even when the queue is full).
    pub async fn insert_job(&self, job: NewJob) -> Result<Inserted, ApiError> {
        let mut tx = self.write_tx().await?;
        if let Some(key) = &job.idempotency_key {
            let sql = format!("SELECT {JOB_COLUMNS} FROM jobs WHERE idempotency_key = ?");
            let existing = sqlx::query(sqlx::AssertSqlSafe(sql))
                .bind(key.clone())
                .fetch_optional(&mut *tx)
                .await?;
            if let Some(row) = existing {
                let row = job_from_row(&row)?;
                tx.rollback().await?;
                return if row.spec_json == job.spec_json {
                    Ok(Inserted::Existing(row))
                } else {
                    Err(ApiError::Conflict(
                        "this Idempotency-Key was used with another request body".to_string(),
                    ))
                };
            }
        }
        if let Some(max) = job.max_queued {
            let queued: i64 =
                sqlx::query_scalar("SELECT COUNT(*) FROM jobs WHERE status = 'queued'")
                    .fetch_one(&mut *tx)
                    .await?;
            if queued >= i64::from(max) {
                tx.rollback().await?;
                return Err(ApiError::TooManyRequests {
                    message: format!(
                        "the queue is full ({queued} jobs queued, at most {max}): retry later"
                    ),
                    retry_after_secs: QUEUE_FULL_RETRY_AFTER_SECS,
                });
            }
        }
        let now = now_ms();
        let id = uuid::Uuid::new_v4().to_string();
        let sql = format!(
            "INSERT INTO jobs (id, name, status, spec_json, train_labels_json, iterations, \
             passes_per_iteration, max_attempts, idempotency_key, created_ms, updated_ms) \
             VALUES (?, ?, 'queued', ?, ?, ?, ?, ?, ?, ?, ?) RETURNING {JOB_COLUMNS}"
        );
        let row = sqlx::query(sqlx::AssertSqlSafe(sql))
            .bind(id)
            .bind(job.name)
            .bind(job.spec_json)
            .bind(job.train_labels_json)
            .bind(i64::from(job.iterations))
            .bind(job.passes_per_iteration)
            .bind(i64::from(job.max_attempts))
            .bind(job.idempotency_key)
            .bind(now)
            .bind(now)
            .fetch_one(&mut *tx)
            .await?;
        let row = job_from_row(&row)?;
        tx.commit().await?;
        Ok(Inserted::Created(row))
    }

    /// Jobs by status and stored iterations, read in one snapshot (a read transaction).
    pub async fn job_counts(&self) -> Result<JobCounts, sqlx::Error> {
        let mut tx = self.reader.begin().await?;
        let rows: Vec<(String, i64)> =
            sqlx::query_as("SELECT status, COUNT(*) FROM jobs GROUP BY status")
                .fetch_all(&mut *tx)
                .await?;
        let iterations: i64 = sqlx::query_scalar("SELECT COUNT(*) FROM iterations")
            .fetch_one(&mut *tx)
            .await?;
        tx.commit().await?;
        let jobs = rows
            .into_iter()
            .filter_map(|(s, n)| JobStatus::parse(&s).map(|s| (s, n)))
            .collect();
        Ok(JobCounts { jobs, iterations })
    }

    /// One job.
    pub async fn get_job(&self, id: &str) -> Result<Option<JobRow>, sqlx::Error> {
        let sql = format!("SELECT {JOB_COLUMNS} FROM jobs WHERE id = ?");
        let row = sqlx::query(sqlx::AssertSqlSafe(sql))
            .bind(id.to_string())
            .fetch_optional(&self.reader)
            .await?;
        row.as_ref().map(job_from_row).transpose()
    }

    /// Jobs newest first, optionally of one status, strictly older than `before_seq`.
    pub async fn list_jobs(
        &self,
        status: Option<JobStatus>,
        before_seq: Option<i64>,
        limit: u32,
    ) -> Result<Vec<JobRow>, sqlx::Error> {
        let sql = format!(
            "SELECT {JOB_COLUMNS} FROM jobs WHERE (?1 IS NULL OR status = ?1) \
             AND (?2 IS NULL OR seq < ?2) ORDER BY seq DESC LIMIT ?3"
        );
        let rows = sqlx::query(sqlx::AssertSqlSafe(sql))
            .bind(status.map(|s| s.as_str()))
            .bind(before_seq)
            .bind(i64::from(limit))
            .fetch_all(&self.reader)
            .await?;
        rows.iter().map(job_from_row).collect()
    }

    /// Cancels a queued job at once, or flags a running one.
    pub async fn cancel_job(&self, id: &str) -> Result<Option<Cancelled>, sqlx::Error> {
        let mut tx = self.write_tx().await?;
        let now = now_ms();
        let sql = format!(
            "UPDATE jobs SET status = CASE status WHEN 'queued' THEN 'cancelled' ELSE status END, \
             finished_ms = CASE status WHEN 'queued' THEN ?2 ELSE finished_ms END, \
             cancel_requested = CASE WHEN status IN ('queued', 'running') THEN 1 ELSE cancel_requested END, \
             updated_ms = ?2 WHERE id = ?1 RETURNING {JOB_COLUMNS}"
        );
        // The RETURNING row shows the new values; the old status decides the outcome.
        let before: Option<String> = sqlx::query_scalar("SELECT status FROM jobs WHERE id = ?")
            .bind(id.to_string())
            .fetch_optional(&mut *tx)
            .await?;
        let Some(before) = before else {
            tx.rollback().await?;
            return Ok(None);
        };
        let row = sqlx::query(sqlx::AssertSqlSafe(sql))
            .bind(id.to_string())
            .bind(now)
            .fetch_one(&mut *tx)
            .await?;
        let row = job_from_row(&row)?;
        tx.commit().await?;
        Ok(Some(match before.as_str() {
            "queued" => Cancelled::Now(row),
            "running" => Cancelled::Requested(row),
            _ => Cancelled::AlreadyFinished(row),
        }))
    }

    /// Deletes a finished job and everything stored for it. `Ok(None)`: no such job;
    /// `Ok(Some(false))`: not finished.
    pub async fn delete_job(&self, id: &str) -> Result<Option<bool>, sqlx::Error> {
        let mut tx = self.write_tx().await?;
        let status: Option<String> = sqlx::query_scalar("SELECT status FROM jobs WHERE id = ?")
            .bind(id.to_string())
            .fetch_optional(&mut *tx)
            .await?;
        let out = match status.as_deref().and_then(JobStatus::parse) {
            None => None,
            Some(s) if !s.is_terminal() => Some(false),
            Some(_) => {
                sqlx::query("DELETE FROM jobs WHERE id = ?")
                    .bind(id.to_string())
                    .execute(&mut *tx)
                    .await?;
                Some(true)
            }
        };
        tx.commit().await?;
        Ok(out)
    }

    /// Iteration summaries after `after`, in order.
    pub async fn list_iterations(
        &self,
        job_id: &str,
        after: i64,
        limit: u32,
    ) -> Result<Vec<IterationSummary>, sqlx::Error> {
        let rows = sqlx::query(
            "SELECT iteration, cumulative_passes, mean_depth_m, rms_fluctuation_m, \
             max_fluctuation_m, contact_lost, roughness_db, created_ms FROM iterations \
             WHERE job_id = ? AND iteration > ? ORDER BY iteration LIMIT ?",
        )
        .bind(job_id.to_string())
        .bind(after)
        .bind(i64::from(limit))
        .fetch_all(&self.reader)
        .await?;
        rows.iter()
            .map(|r| {
                Ok(IterationSummary {
                    iteration: r.try_get("iteration")?,
                    cumulative_passes: r.try_get("cumulative_passes")?,
                    mean_depth_m: r.try_get("mean_depth_m")?,
                    rms_fluctuation_m: r.try_get("rms_fluctuation_m")?,
                    max_fluctuation_m: r.try_get("max_fluctuation_m")?,
                    contact_lost: r.try_get::<i64, _>("contact_lost")? != 0,
                    roughness_level_db: blob_to_f64s(&r.try_get::<Vec<u8>, _>("roughness_db")?),
                    stored_at: rfc3339(r.try_get("created_ms")?),
                })
            })
            .collect()
    }

    /// The stored `IterationResult` JSON of one iteration.
    pub async fn iteration_json(
        &self,
        job_id: &str,
        n: i64,
    ) -> Result<Option<String>, sqlx::Error> {
        sqlx::query_scalar("SELECT result_json FROM iterations WHERE job_id = ? AND iteration = ?")
            .bind(job_id.to_string())
            .bind(n)
            .fetch_optional(&self.reader)
            .await
    }

    /// Spectra BLOBs of every stored iteration, in order.
    pub async fn spectra(&self, job_id: &str) -> Result<Vec<SpectraRow>, sqlx::Error> {
        let rows = sqlx::query(
            "SELECT iteration, cumulative_passes, roughness_db, growth_per_pass, force_db \
             FROM iterations WHERE job_id = ? ORDER BY iteration",
        )
        .bind(job_id.to_string())
        .fetch_all(&self.reader)
        .await?;
        rows.iter()
            .map(|r| {
                Ok(SpectraRow {
                    iteration: r.try_get("iteration")?,
                    cumulative_passes: r.try_get("cumulative_passes")?,
                    roughness_db: blob_to_f64s(&r.try_get::<Vec<u8>, _>("roughness_db")?),
                    growth_per_pass: blob_to_f64s(&r.try_get::<Vec<u8>, _>("growth_per_pass")?),
                    force_db: blob_to_f64s(&r.try_get::<Vec<u8>, _>("force_db")?),
                })
            })
            .collect()
    }

    /// The window profile stored with iteration `n`.
    pub async fn profile(&self, job_id: &str, n: i64) -> Result<Option<ProfileRow>, sqlx::Error> {
        let row = sqlx::query(
            "SELECT window_x0_m, dx_m, window_profile FROM iterations \
             WHERE job_id = ? AND iteration = ?",
        )
        .bind(job_id.to_string())
        .bind(n)
        .fetch_optional(&self.reader)
        .await?;
        row.map(|r| {
            Ok(ProfileRow {
                x0_m: r.try_get("window_x0_m")?,
                dx_m: r.try_get("dx_m")?,
                heights_m: blob_to_f64s(&r.try_get::<Vec<u8>, _>("window_profile")?),
            })
        })
        .transpose()
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn rfc3339_matches_known_dates() {
        assert_eq!(rfc3339(0), "1970-01-01T00:00:00.000Z");
        assert_eq!(rfc3339(951_782_400_123), "2000-02-29T00:00:00.123Z");
        assert_eq!(rfc3339(1_798_761_599_999), "2026-12-31T23:59:59.999Z");
    }

    #[test]
    fn blobs_are_exact_and_keep_non_finite_values() {
        let v = [0.1, -0.0, f64::MIN_POSITIVE, f64::NAN, f64::INFINITY, 1e300];
        let back = blob_to_f64s(&f64s_to_blob(&v));
        assert_eq!(v.len(), back.len());
        for (a, b) in v.iter().zip(&back) {
            assert_eq!(a.to_bits(), b.to_bits());
        }
    }
}
