//! Jobs in the store, written once for both dialects: submission (idempotency key, queue
//! limit), reads of jobs and their iterations, cancel and delete.

use super::rows::{self, JOB_COLUMNS, SPECTRA_COLUMNS, SUMMARY_COLUMNS, same_body};
use super::{
    Cancelled, Inserted, IterationSummary, JobCounts, JobId, JobRow, JobStatus, NewJob, ProfileRow,
    SpectraRow, Store, StoreError, now_ms,
};

/// Inserts a queued job (a run of study `$study_id`, if `Some`) at time `$now` within the
/// transaction `$tx`; evaluates to the new [`JobRow`] (a macro so that one text serves both
/// dialects' transactions).
macro_rules! insert_job_row {
    ($tx:ident, $job:expr, $study_id:expr, $now:expr) => {{
        let job: NewJob = $job;
        let sql = format!(
            "INSERT INTO jobs (id, name, status, spec_json, train_labels_json, iterations, \
             passes_per_iteration, max_attempts, idempotency_key, created_ms, updated_ms, \
             study_id) VALUES ($1, $2, 'queued', $3, $4, $5, $6, $7, $8, $9, $9, $10) \
             RETURNING {}",
            super::rows::JOB_COLUMNS
        );
        let row = sqlx::query(sqlx::AssertSqlSafe(sql))
            .bind(JobId::new().to_string())
            .bind(job.name)
            .bind(job.spec_json)
            .bind(job.train_labels_json)
            .bind(i64::from(job.iterations))
            .bind(job.passes_per_iteration)
            .bind(i64::from(job.max_attempts))
            .bind(job.idempotency_key)
            .bind($now)
            .bind($study_id)
            .fetch_one(&mut *$tx)
            .await?;
        super::rows::job(&row)?
    }};
}
pub(super) use insert_job_row;

/// The row stored earlier under the idempotency key `$key` in table `$table` (`$columns`
/// selected, decoded by `$decode`), read within `$tx`; evaluates to an `Option`.
macro_rules! replayed {
    ($tx:ident, $table:expr, $columns:expr, $key:expr, $decode:path) => {{
        let sql = format!(
            "SELECT {} FROM {} WHERE idempotency_key = $1",
            $columns, $table
        );
        let found = sqlx::query(sqlx::AssertSqlSafe(sql))
            .bind($key.to_string())
            .fetch_optional(&mut *$tx)
            .await?;
        found.as_ref().map($decode).transpose()?
    }};
}
pub(super) use replayed;

impl Store {
    /// Inserts a job, honouring the idempotency key (same key and same normalised spec: the
    /// existing job; same key and another spec: [`StoreError::Conflict`]) and the queue limit
    /// ([`StoreError::QueueFull`] when `max_queued` jobs are already queued, checked in the
    /// submission transaction so concurrent submissions cannot overshoot it; a replayed
    /// idempotent submission is answered even when the queue is full).
    pub async fn insert_job(&self, job: NewJob) -> Result<Inserted, StoreError> {
        on_backend!(self, db => {
            let mut tx = db.submit_tx().await?;
            if let Some(key) = &job.idempotency_key
                && let Some(row) = replayed!(tx, "jobs", JOB_COLUMNS, key, rows::job)
            {
                tx.rollback().await?;
                return same_body(row, &job.spec_json, |r| &r.spec_json)
                    .map(Inserted::Existing);
            }
            if let Some(max) = job.max_queued {
                let queued: i64 =
                    sqlx::query_scalar("SELECT COUNT(*) FROM jobs WHERE status = 'queued'")
                        .fetch_one(&mut *tx)
                        .await?;
                if queued >= i64::from(max) {
                    tx.rollback().await?;
                    return Err(StoreError::QueueFull { queued, max });
                }
            }
            let row = insert_job_row!(tx, job, None::<String>, now_ms());
            db.queue_changed(&mut tx).await?;
            db.job_changed(&mut tx, &row.id.to_string()).await?;
            tx.commit().await?;
            Ok(Inserted::Created(row))
        })
    }

    /// Jobs by status and stored iterations, read in one snapshot.
    pub async fn job_counts(&self) -> Result<JobCounts, StoreError> {
        on_backend!(self, db => {
            let mut tx = db.snapshot_tx().await?;
            let found: Vec<(String, i64)> =
                sqlx::query_as("SELECT status, COUNT(*) FROM jobs GROUP BY status")
                    .fetch_all(&mut *tx)
                    .await?;
            let iterations: i64 = sqlx::query_scalar("SELECT COUNT(*) FROM iterations")
                .fetch_one(&mut *tx)
                .await?;
            tx.commit().await?;
            let jobs = found
                .into_iter()
                .filter_map(|(s, n)| JobStatus::parse(&s).map(|s| (s, n)))
                .collect();
            Ok(JobCounts { jobs, iterations })
        })
    }

    /// One job, if it exists.
    pub async fn find_job(&self, id: &JobId) -> Result<Option<JobRow>, StoreError> {
        let sql = format!("SELECT {JOB_COLUMNS} FROM jobs WHERE id = $1");
        on_backend!(self, db => {
            let row = sqlx::query(sqlx::AssertSqlSafe(sql))
                .bind(id.to_string())
                .fetch_optional(db.reader())
                .await?;
            Ok(row.as_ref().map(rows::job).transpose()?)
        })
    }

    /// One job ([`StoreError::NotFound`] if there is none).
    pub async fn job(&self, id: &JobId) -> Result<JobRow, StoreError> {
        self.find_job(id)
            .await?
            .ok_or_else(|| StoreError::NotFound(format!("job {id}")))
    }

    /// Jobs newest first, optionally of one status, strictly older than `before_seq`.
    pub async fn list_jobs(
        &self,
        status: Option<JobStatus>,
        before_seq: Option<i64>,
        limit: u32,
    ) -> Result<Vec<JobRow>, StoreError> {
        let sql = format!(
            "SELECT {JOB_COLUMNS} FROM jobs WHERE (CAST($1 AS TEXT) IS NULL OR status = $1) \
             AND seq < $2 ORDER BY seq DESC LIMIT $3"
        );
        on_backend!(self, db => {
            let found = sqlx::query(sqlx::AssertSqlSafe(sql))
                .bind(status.map(|s| s.as_str()))
                .bind(before_seq.unwrap_or(i64::MAX))
                .bind(i64::from(limit))
                .fetch_all(db.reader())
                .await?;
            Ok(found.iter().map(rows::job).collect::<Result<_, _>>()?)
        })
    }

    /// Cancels a queued job at once, or flags a running one ([`StoreError::NotFound`] if
    /// there is no such job).
    pub async fn cancel_job(&self, id: &JobId) -> Result<Cancelled, StoreError> {
        let sql = format!(
            "UPDATE jobs SET status = CASE status WHEN 'queued' THEN 'cancelled' ELSE status END, \
             finished_ms = CASE status WHEN 'queued' THEN $2 ELSE finished_ms END, \
             cancel_requested = CASE WHEN status IN ('queued', 'running') THEN TRUE \
                                ELSE cancel_requested END, \
             updated_ms = $2 WHERE id = $1 RETURNING {JOB_COLUMNS}"
        );
        on_backend!(self, db => {
            let mut tx = db.write_tx().await?;
            // The RETURNING row shows the new values; the old status decides the outcome.
            let lock = format!("SELECT status FROM jobs WHERE id = $1{}", db.lock_row());
            let before: Option<String> = sqlx::query_scalar(sqlx::AssertSqlSafe(lock))
                .bind(id.to_string())
                .fetch_optional(&mut *tx)
                .await?;
            let Some(before) = before else {
                tx.rollback().await?;
                return Err(StoreError::NotFound(format!("job {id}")));
            };
            let row = sqlx::query(sqlx::AssertSqlSafe(sql))
                .bind(id.to_string())
                .bind(now_ms())
                .fetch_one(&mut *tx)
                .await?;
            let row = rows::job(&row)?;
            db.job_changed(&mut tx, &id.to_string()).await?;
            tx.commit().await?;
            Ok(rows::cancel_outcome(&before, row))
        })
    }

    /// Deletes a finished job and everything stored for it ([`StoreError::NotFound`]: no such
    /// job; [`StoreError::Conflict`]: not finished, or a run of a study).
    pub async fn delete_job(&self, id: &JobId) -> Result<(), StoreError> {
        on_backend!(self, db => {
            let mut tx = db.write_tx().await?;
            let lock = format!("SELECT status, study_id FROM jobs WHERE id = $1{}", db.lock_row());
            let row: Option<(String, Option<String>)> = sqlx::query_as(sqlx::AssertSqlSafe(lock))
                .bind(id.to_string())
                .fetch_optional(&mut *tx)
                .await?;
            let (status, study) = row.unzip();
            let out = rows::deletable(id, status.as_deref(), study.flatten().as_deref());
            if out.is_ok() {
                sqlx::query("DELETE FROM jobs WHERE id = $1")
                    .bind(id.to_string())
                    .execute(&mut *tx)
                    .await?;
                db.job_changed(&mut tx, &id.to_string()).await?;
            }
            tx.commit().await?;
            out
        })
    }

    /// Iteration summaries after `after`, in order.
    pub async fn list_iterations(
        &self,
        job_id: &JobId,
        after: i64,
        limit: u32,
    ) -> Result<Vec<IterationSummary>, StoreError> {
        let sql = format!(
            "SELECT {SUMMARY_COLUMNS} FROM iterations WHERE job_id = $1 AND iteration > $2 \
             ORDER BY iteration LIMIT $3"
        );
        on_backend!(self, db => {
            let found = sqlx::query(sqlx::AssertSqlSafe(sql))
                .bind(job_id.to_string())
                .bind(after)
                .bind(i64::from(limit))
                .fetch_all(db.reader())
                .await?;
            Ok(found.iter().map(rows::summary).collect::<Result<_, _>>()?)
        })
    }

    /// The stored `IterationResult` JSON of one iteration.
    pub async fn iteration_json(
        &self,
        job_id: &JobId,
        n: i64,
    ) -> Result<Option<String>, StoreError> {
        on_backend!(self, db => {
            Ok(sqlx::query_scalar(
                "SELECT result_json FROM iterations WHERE job_id = $1 AND iteration = $2",
            )
            .bind(job_id.to_string())
            .bind(n)
            .fetch_optional(db.reader())
            .await?)
        })
    }

    /// Spectra of every stored iteration, in order.
    pub async fn spectra(&self, job_id: &JobId) -> Result<Vec<SpectraRow>, StoreError> {
        let sql = format!(
            "SELECT {SPECTRA_COLUMNS} FROM iterations WHERE job_id = $1 ORDER BY iteration"
        );
        on_backend!(self, db => {
            let found = sqlx::query(sqlx::AssertSqlSafe(sql))
                .bind(job_id.to_string())
                .fetch_all(db.reader())
                .await?;
            Ok(found.iter().map(rows::spectra).collect::<Result<_, _>>()?)
        })
    }

    /// The window profile stored with iteration `n`.
    pub async fn profile(&self, job_id: &JobId, n: i64) -> Result<Option<ProfileRow>, StoreError> {
        on_backend!(self, db => {
            let row = sqlx::query(
                "SELECT window_x0_m, dx_m, window_profile FROM iterations \
                 WHERE job_id = $1 AND iteration = $2",
            )
            .bind(job_id.to_string())
            .bind(n)
            .fetch_optional(db.reader())
            .await?;
            Ok(row.as_ref().map(rows::profile).transpose()?)
        })
    }
}
