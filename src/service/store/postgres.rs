//! The PostgreSQL store: one connection pool shared by the API and the workers of this
//! process, and any number of processes on any machines against the same database.
//! Migrations from `migrations/postgres/` are embedded and applied at start-up (sqlx takes an
//! advisory lock, so processes starting together migrate once).
//!
//! Concurrency: every transaction runs at `READ COMMITTED`. Submissions (jobs and studies)
//! serialise on one transaction-scoped advisory lock ([`SUBMIT_LOCK`]), so the idempotency
//! check and the queue limit hold across processes; a cancel or delete locks its job row
//! (`FOR UPDATE`); the queue's writes are single fenced `UPDATE`s (see [`super::postgres_queue`]).
//!
//! Change notifications: every write that changes a job sends `NOTIFY` [`JOB_CHANNEL`] with
//! the job id as payload, and a submission or re-queue sends [`QUEUE_CHANNEL`], both inside
//! the writing transaction (delivered at commit). They carry ids only; the rows are the
//! durable record (`crate::service::notify` turns them into in-process wake-ups).

use std::str::FromStr;
use std::time::Duration;

use sqlx::postgres::{PgConnectOptions, PgPool, PgPoolOptions};
use sqlx::{Postgres, Transaction};

use super::rows::{
    self, JOB_COLUMNS, SPECTRA_COLUMNS, STUDY_COLUMNS, SUMMARY_COLUMNS, job_columns_of_j, same_body,
};
use super::{
    Cancelled, Inserted, IterationSummary, JobCounts, JobId, JobRow, JobStatus, NewJob, NewStudy,
    ProfileRow, SpectraRow, StoreError, StudyInserted, StudyRow, StudyRunRow, now_ms,
};
use crate::service::config::ServeArgs;

/// `NOTIFY` channel of job changes (payload: the job id).
pub const JOB_CHANNEL: &str = "railwear_job";
/// `NOTIFY` channel of queue changes: a job was queued or re-queued (empty payload).
pub const QUEUE_CHANNEL: &str = "railwear_queue";
/// Key of the transaction-scoped advisory lock that serialises submissions ("rail").
pub const SUBMIT_LOCK: i64 = 0x7261_696c;

/// How long a request waits for a pooled connection before it fails (and `/readyz` with it).
const ACQUIRE_TIMEOUT: Duration = Duration::from_secs(5);

/// The PostgreSQL store (cheap to clone).
#[derive(Clone, Debug)]
pub struct PgStore {
    /// The pool (API reads, submissions, worker writes).
    pub(crate) pool: PgPool,
}

/// The row stored earlier under an idempotency key (`sql` selects by it), if any.
async fn replayed<T>(
    tx: &mut Transaction<'static, Postgres>,
    sql: String,
    key: &str,
    decode: fn(&sqlx::postgres::PgRow) -> Result<T, sqlx::Error>,
) -> Result<Option<T>, StoreError> {
    let existing = sqlx::query(sqlx::AssertSqlSafe(sql))
        .bind(key.to_string())
        .fetch_optional(&mut **tx)
        .await?;
    Ok(existing.as_ref().map(decode).transpose()?)
}

/// Inserts a queued job (a run of study `study_id`, if given) at time `now`; the new row.
async fn insert_job_row(
    tx: &mut Transaction<'static, Postgres>,
    job: NewJob,
    study_id: Option<&str>,
    now: i64,
) -> Result<JobRow, StoreError> {
    let sql = format!(
        "INSERT INTO jobs (id, name, status, spec_json, train_labels_json, iterations, \
         passes_per_iteration, max_attempts, idempotency_key, created_ms, updated_ms, study_id) \
         VALUES ($1, $2, 'queued', $3, $4, $5, $6, $7, $8, $9, $9, $10) RETURNING {JOB_COLUMNS}"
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
        .bind(now)
        .bind(study_id.map(str::to_string))
        .fetch_one(&mut **tx)
        .await?;
    Ok(rows::job(&row)?)
}

/// [`StoreError::NotFound`] unless study `id` exists (its row locked until the end of `tx`).
async fn study_exists(
    tx: &mut Transaction<'static, Postgres>,
    id: &JobId,
) -> Result<(), StoreError> {
    let seq: Option<i64> = sqlx::query_scalar("SELECT seq FROM studies WHERE id = $1 FOR UPDATE")
        .bind(id.to_string())
        .fetch_optional(&mut **tx)
        .await?;
    seq.map(|_| ())
        .ok_or_else(|| StoreError::NotFound(format!("study {id}")))
}

/// Sends a job-change notification at the commit of `tx`.
pub(crate) async fn notify_job(
    tx: &mut Transaction<'static, Postgres>,
    id: &str,
) -> Result<(), sqlx::Error> {
    sqlx::query("SELECT pg_notify($1, $2)")
        .bind(JOB_CHANNEL)
        .bind(id.to_string())
        .execute(&mut **tx)
        .await
        .map(|_| ())
}

/// Sends a queue-change notification at the commit of `tx`.
pub(crate) async fn notify_queue(
    tx: &mut Transaction<'static, Postgres>,
) -> Result<(), sqlx::Error> {
    sqlx::query("SELECT pg_notify($1, '')")
        .bind(QUEUE_CHANNEL)
        .execute(&mut **tx)
        .await
        .map(|_| ())
}

impl PgStore {
    /// Connects (`--db-connections` pooled connections at most) and applies the migrations.
    /// An unreachable server fails here, within the acquire timeout.
    pub async fn open(cfg: &ServeArgs) -> Result<Self, StoreError> {
        let open_err = |source| StoreError::Open {
            url: redact(&cfg.db),
            source,
        };
        let opts = PgConnectOptions::from_str(&cfg.db)
            .map_err(open_err)?
            .application_name("railwear");
        let pool = PgPoolOptions::new()
            .max_connections(cfg.db_connections)
            .acquire_timeout(ACQUIRE_TIMEOUT)
            .connect_with(opts)
            .await
            .map_err(open_err)?;
        sqlx::migrate!("./migrations/postgres").run(&pool).await?;
        Ok(Self { pool })
    }

    /// The pool (the notification listener and tests use it).
    pub fn pool(&self) -> &PgPool {
        &self.pool
    }

    /// Closes the pool (waits for connections to be returned).
    pub async fn close(&self) {
        self.pool.close().await;
    }

    /// A transaction on a pooled connection.
    pub async fn tx(&self) -> Result<Transaction<'static, Postgres>, sqlx::Error> {
        self.pool.begin().await
    }

    /// A transaction holding the submission lock.
    async fn submit_tx(&self) -> Result<Transaction<'static, Postgres>, sqlx::Error> {
        let mut tx = self.tx().await?;
        sqlx::query("SELECT pg_advisory_xact_lock($1)")
            .bind(SUBMIT_LOCK)
            .execute(&mut *tx)
            .await?;
        Ok(tx)
    }

    /// Whether the database answers.
    pub async fn ping(&self) -> Result<(), sqlx::Error> {
        sqlx::query("SELECT 1")
            .execute(&self.pool)
            .await
            .map(|_| ())
    }

    /// See [`super::Store::insert_job`].
    pub async fn insert_job(&self, job: NewJob) -> Result<Inserted, StoreError> {
        let mut tx = self.submit_tx().await?;
        if let Some(key) = &job.idempotency_key {
            let sql = format!("SELECT {JOB_COLUMNS} FROM jobs WHERE idempotency_key = $1");
            if let Some(row) = replayed(&mut tx, sql, key, |r| rows::job(r)).await? {
                tx.rollback().await?;
                return same_body(row, &job.spec_json, |r| &r.spec_json).map(Inserted::Existing);
            }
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
        let row = insert_job_row(&mut tx, job, None, now_ms()).await?;
        notify_queue(&mut tx).await?;
        notify_job(&mut tx, &row.id.to_string()).await?;
        tx.commit().await?;
        Ok(Inserted::Created(row))
    }

    /// Jobs by status and stored iterations, read in one snapshot (`REPEATABLE READ`).
    pub async fn job_counts(&self) -> Result<JobCounts, sqlx::Error> {
        let mut tx = self.tx().await?;
        sqlx::query("SET TRANSACTION ISOLATION LEVEL REPEATABLE READ READ ONLY")
            .execute(&mut *tx)
            .await?;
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
    }

    /// One job, if it exists.
    pub async fn find_job(&self, id: &JobId) -> Result<Option<JobRow>, StoreError> {
        let sql = format!("SELECT {JOB_COLUMNS} FROM jobs WHERE id = $1");
        let row = sqlx::query(sqlx::AssertSqlSafe(sql))
            .bind(id.to_string())
            .fetch_optional(&self.pool)
            .await?;
        Ok(row.as_ref().map(rows::job).transpose()?)
    }

    /// Jobs newest first, optionally of one status, strictly older than `before_seq`.
    pub async fn list_jobs(
        &self,
        status: Option<JobStatus>,
        before_seq: Option<i64>,
        limit: u32,
    ) -> Result<Vec<JobRow>, StoreError> {
        let sql = format!(
            "SELECT {JOB_COLUMNS} FROM jobs WHERE ($1::TEXT IS NULL OR status = $1) \
             AND ($2::BIGINT IS NULL OR seq < $2) ORDER BY seq DESC LIMIT $3"
        );
        let found = sqlx::query(sqlx::AssertSqlSafe(sql))
            .bind(status.map(|s| s.as_str()))
            .bind(before_seq)
            .bind(i64::from(limit))
            .fetch_all(&self.pool)
            .await?;
        Ok(found.iter().map(rows::job).collect::<Result<_, _>>()?)
    }

    /// Cancels a queued job at once, or flags a running one.
    pub async fn cancel_job(&self, id: &JobId) -> Result<Cancelled, StoreError> {
        let mut tx = self.tx().await?;
        let before: Option<String> =
            sqlx::query_scalar("SELECT status FROM jobs WHERE id = $1 FOR UPDATE")
                .bind(id.to_string())
                .fetch_optional(&mut *tx)
                .await?;
        let Some(before) = before else {
            tx.rollback().await?;
            return Err(StoreError::NotFound(format!("job {id}")));
        };
        let sql = format!(
            "UPDATE jobs SET status = CASE status WHEN 'queued' THEN 'cancelled' ELSE status END, \
             finished_ms = CASE status WHEN 'queued' THEN $2 ELSE finished_ms END, \
             cancel_requested = CASE WHEN status IN ('queued', 'running') THEN TRUE \
                                ELSE cancel_requested END, \
             updated_ms = $2 WHERE id = $1 RETURNING {JOB_COLUMNS}"
        );
        let row = sqlx::query(sqlx::AssertSqlSafe(sql))
            .bind(id.to_string())
            .bind(now_ms())
            .fetch_one(&mut *tx)
            .await?;
        let row = rows::job(&row)?;
        notify_job(&mut tx, &id.to_string()).await?;
        tx.commit().await?;
        Ok(rows::cancel_outcome(&before, row))
    }

    /// Deletes a finished job and everything stored for it.
    pub async fn delete_job(&self, id: &JobId) -> Result<(), StoreError> {
        let mut tx = self.tx().await?;
        let row: Option<(String, Option<String>)> =
            sqlx::query_as("SELECT status, study_id FROM jobs WHERE id = $1 FOR UPDATE")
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
            notify_job(&mut tx, &id.to_string()).await?;
        }
        tx.commit().await?;
        out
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
        let found = sqlx::query(sqlx::AssertSqlSafe(sql))
            .bind(job_id.to_string())
            .bind(after)
            .bind(i64::from(limit))
            .fetch_all(&self.pool)
            .await?;
        Ok(found.iter().map(rows::summary).collect::<Result<_, _>>()?)
    }

    /// The stored `IterationResult` JSON of one iteration.
    pub async fn iteration_json(
        &self,
        job_id: &JobId,
        n: i64,
    ) -> Result<Option<String>, StoreError> {
        Ok(sqlx::query_scalar(
            "SELECT result_json FROM iterations WHERE job_id = $1 AND iteration = $2",
        )
        .bind(job_id.to_string())
        .bind(n)
        .fetch_optional(&self.pool)
        .await?)
    }

    /// Spectra of every stored iteration, in order.
    pub async fn spectra(&self, job_id: &JobId) -> Result<Vec<SpectraRow>, StoreError> {
        let sql = format!(
            "SELECT {SPECTRA_COLUMNS} FROM iterations WHERE job_id = $1 ORDER BY iteration"
        );
        let found = sqlx::query(sqlx::AssertSqlSafe(sql))
            .bind(job_id.to_string())
            .fetch_all(&self.pool)
            .await?;
        Ok(found.iter().map(rows::spectra).collect::<Result<_, _>>()?)
    }

    /// The window profile stored with iteration `n`.
    pub async fn profile(&self, job_id: &JobId, n: i64) -> Result<Option<ProfileRow>, StoreError> {
        let row = sqlx::query(
            "SELECT window_x0_m, dx_m, window_profile FROM iterations \
             WHERE job_id = $1 AND iteration = $2",
        )
        .bind(job_id.to_string())
        .bind(n)
        .fetch_optional(&self.pool)
        .await?;
        Ok(row.as_ref().map(rows::profile).transpose()?)
    }

    /// See [`super::Store::insert_study`].
    pub async fn insert_study(&self, study: NewStudy) -> Result<StudyInserted, StoreError> {
        let mut tx = self.submit_tx().await?;
        if let Some(key) = &study.idempotency_key {
            let sql = format!("SELECT {STUDY_COLUMNS} FROM studies WHERE idempotency_key = $1");
            if let Some(row) = replayed(&mut tx, sql, key, |r| rows::study(r)).await? {
                tx.rollback().await?;
                return same_body(row, &study.spec_json, |r| &r.spec_json)
                    .map(StudyInserted::Existing);
            }
        }
        let now = now_ms();
        let study_id = JobId::new().to_string();
        let sql = format!(
            "INSERT INTO studies (id, name, spec_json, points_json, runs, idempotency_key, \
             created_ms) VALUES ($1, $2, $3, $4, $5, $6, $7) RETURNING {STUDY_COLUMNS}"
        );
        let row = sqlx::query(sqlx::AssertSqlSafe(sql))
            .bind(study_id.clone())
            .bind(study.name)
            .bind(study.spec_json)
            .bind(study.points_json)
            .bind(i64::try_from(study.runs.len()).unwrap_or(i64::MAX))
            .bind(study.idempotency_key)
            .bind(now)
            .fetch_one(&mut *tx)
            .await?;
        let row = rows::study(&row)?;
        let mut by_key: std::collections::HashMap<String, String> = Default::default();
        for run in study.runs {
            let job_id = match by_key.get(&run.key) {
                Some(id) => id.clone(),
                None => {
                    let id = insert_job_row(&mut tx, run.job, Some(&study_id), now)
                        .await?
                        .id
                        .to_string();
                    by_key.insert(run.key.clone(), id.clone());
                    id
                }
            };
            sqlx::query(
                "INSERT INTO study_runs (study_id, point_index, seed_index, seed, point_key, \
                 job_id) VALUES ($1, $2, $3, $4, $5, $6)",
            )
            .bind(study_id.clone())
            .bind(i64::try_from(run.point).unwrap_or(i64::MAX))
            .bind(i64::try_from(run.seed_index).unwrap_or(i64::MAX))
            .bind(i64::try_from(run.seed).unwrap_or(i64::MAX))
            .bind(run.key)
            .bind(job_id)
            .execute(&mut *tx)
            .await?;
        }
        notify_queue(&mut tx).await?;
        tx.commit().await?;
        Ok(StudyInserted::Created(row))
    }

    /// One study ([`StoreError::NotFound`] if there is none).
    pub async fn study(&self, id: &JobId) -> Result<StudyRow, StoreError> {
        let sql = format!("SELECT {STUDY_COLUMNS} FROM studies WHERE id = $1");
        let row = sqlx::query(sqlx::AssertSqlSafe(sql))
            .bind(id.to_string())
            .fetch_optional(&self.pool)
            .await?;
        match row {
            Some(r) => Ok(rows::study(&r)?),
            None => Err(StoreError::NotFound(format!("study {id}"))),
        }
    }

    /// Studies newest first, strictly older than `before_seq`.
    pub async fn list_studies(
        &self,
        before_seq: Option<i64>,
        limit: u32,
    ) -> Result<Vec<StudyRow>, StoreError> {
        let sql = format!(
            "SELECT {STUDY_COLUMNS} FROM studies WHERE ($1::BIGINT IS NULL OR seq < $1) \
             ORDER BY seq DESC LIMIT $2"
        );
        let found = sqlx::query(sqlx::AssertSqlSafe(sql))
            .bind(before_seq)
            .bind(i64::from(limit))
            .fetch_all(&self.pool)
            .await?;
        Ok(found.iter().map(rows::study).collect::<Result<_, _>>()?)
    }

    /// Every run of a study with its job, in (point, seed) order.
    pub async fn study_runs(&self, id: &JobId) -> Result<Vec<StudyRunRow>, StoreError> {
        let sql = format!(
            "SELECT r.point_index, r.seed_index, r.seed, {} FROM study_runs r \
             JOIN jobs j ON j.id = r.job_id WHERE r.study_id = $1 \
             ORDER BY r.point_index, r.seed_index",
            job_columns_of_j()
        );
        let found = sqlx::query(sqlx::AssertSqlSafe(sql))
            .bind(id.to_string())
            .fetch_all(&self.pool)
            .await?;
        Ok(found
            .iter()
            .map(rows::study_run)
            .collect::<Result<_, _>>()?)
    }

    /// Cancels every queued job of a study and flags its running ones; the jobs affected.
    pub async fn cancel_study(&self, id: &JobId) -> Result<u64, StoreError> {
        let mut tx = self.tx().await?;
        if let Err(e) = study_exists(&mut tx, id).await {
            tx.rollback().await?;
            return Err(e);
        }
        let changed: Vec<String> = sqlx::query_scalar(
            "UPDATE jobs SET status = CASE status WHEN 'queued' THEN 'cancelled' ELSE status END, \
             finished_ms = CASE status WHEN 'queued' THEN $2 ELSE finished_ms END, \
             cancel_requested = TRUE, updated_ms = $2 \
             WHERE study_id = $1 AND status IN ('queued', 'running') RETURNING id",
        )
        .bind(id.to_string())
        .bind(now_ms())
        .fetch_all(&mut *tx)
        .await?;
        for job in &changed {
            notify_job(&mut tx, job).await?;
        }
        tx.commit().await?;
        Ok(changed.len() as u64)
    }

    /// Deletes a study whose jobs have all finished, with its jobs.
    pub async fn delete_study(&self, id: &JobId) -> Result<(), StoreError> {
        let mut tx = self.tx().await?;
        if let Err(e) = study_exists(&mut tx, id).await {
            tx.rollback().await?;
            return Err(e);
        }
        let active: i64 = sqlx::query_scalar(
            "SELECT COUNT(*) FROM jobs WHERE study_id = $1 AND status IN ('queued', 'running')",
        )
        .bind(id.to_string())
        .fetch_one(&mut *tx)
        .await?;
        if active > 0 {
            tx.rollback().await?;
            return Err(StoreError::Conflict(format!(
                "study {id} has {active} unfinished jobs: cancel it first"
            )));
        }
        sqlx::query("DELETE FROM studies WHERE id = $1")
            .bind(id.to_string())
            .execute(&mut *tx)
            .await?;
        tx.commit().await?;
        Ok(())
    }
}

/// `url` without its password (for error messages and logs).
pub fn redact(url: &str) -> String {
    match (url.find("://"), url.rfind('@')) {
        (Some(s), Some(at)) if at > s + 3 && url[s + 3..at].contains(':') => {
            let userinfo = &url[s + 3..at];
            let user = userinfo.split(':').next().unwrap_or("");
            format!("{}{user}:***{}", &url[..s + 3], &url[at..])
        }
        _ => url.to_string(),
    }
}

#[cfg(test)]
mod tests {
    #[test]
    fn passwords_are_redacted_from_urls() {
        assert_eq!(
            super::redact("postgres://u:secret@h:5432/db"),
            "postgres://u:***@h:5432/db"
        );
        assert_eq!(super::redact("postgres://h/db"), "postgres://h/db");
        assert_eq!(super::redact("postgres://u@h/db"), "postgres://u@h/db");
    }
}
