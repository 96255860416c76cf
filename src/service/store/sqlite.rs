//! The SQLite store: one writer connection (every write transaction `BEGIN IMMEDIATE`) and a
//! read pool, WAL journal, `synchronous = NORMAL`, an explicit busy timeout; migrations from
//! `migrations/sqlite/` embedded and applied at start-up. Queries are checked at run time (no
//! compile-time macros needing a live database).

use std::str::FromStr;
use std::time::Duration;

use sqlx::sqlite::{
    SqliteConnectOptions, SqliteJournalMode, SqlitePool, SqlitePoolOptions, SqliteSynchronous,
};
use sqlx::{Sqlite, Transaction};

use super::rows::{
    self, JOB_COLUMNS, SPECTRA_COLUMNS, STUDY_COLUMNS, SUMMARY_COLUMNS, job_columns_of_j, same_body,
};
use super::{
    Cancelled, Inserted, IterationSummary, JobCounts, JobId, JobRow, JobStatus, NewJob, NewStudy,
    ProfileRow, SpectraRow, StoreError, StudyInserted, StudyRow, StudyRunRow, now_ms,
};
use crate::service::config::ServeArgs;

/// The SQLite store (cheap to clone).
#[derive(Clone, Debug)]
pub struct SqliteStore {
    /// The single writer connection.
    pub(crate) writer: SqlitePool,
    /// Read-only connections for the API.
    pub(crate) reader: SqlitePool,
}

/// The row stored earlier under an idempotency key (`sql` selects by it), if any.
async fn replayed<T>(
    tx: &mut Transaction<'static, Sqlite>,
    sql: String,
    key: &str,
    decode: fn(&sqlx::sqlite::SqliteRow) -> Result<T, sqlx::Error>,
) -> Result<Option<T>, StoreError> {
    let existing = sqlx::query(sqlx::AssertSqlSafe(sql))
        .bind(key.to_string())
        .fetch_optional(&mut **tx)
        .await?;
    Ok(existing.as_ref().map(decode).transpose()?)
}

/// Inserts a queued job (a run of study `study_id`, if given) at time `now`; the new row.
async fn insert_job_row(
    tx: &mut Transaction<'static, Sqlite>,
    job: NewJob,
    study_id: Option<&str>,
    now: i64,
) -> Result<JobRow, StoreError> {
    let sql = format!(
        "INSERT INTO jobs (id, name, status, spec_json, train_labels_json, iterations, \
         passes_per_iteration, max_attempts, idempotency_key, created_ms, updated_ms, study_id) \
         VALUES (?1, ?2, 'queued', ?3, ?4, ?5, ?6, ?7, ?8, ?9, ?9, ?10) RETURNING {JOB_COLUMNS}"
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

/// [`StoreError::NotFound`] unless study `id` exists.
async fn study_exists(tx: &mut Transaction<'static, Sqlite>, id: &JobId) -> Result<(), StoreError> {
    let seq: Option<i64> = sqlx::query_scalar("SELECT seq FROM studies WHERE id = ?")
        .bind(id.to_string())
        .fetch_optional(&mut **tx)
        .await?;
    seq.map(|_| ())
        .ok_or_else(|| StoreError::NotFound(format!("study {id}")))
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

impl SqliteStore {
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
        sqlx::migrate!("./migrations/sqlite").run(&writer).await?;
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
    /// existing job; same key and another spec: [`StoreError::Conflict`]) and the queue limit
    /// ([`StoreError::QueueFull`] when `max_queued` jobs are already queued; checked in the
    /// same write transaction, so concurrent submissions cannot overshoot it; a replayed
    /// idempotent submission is answered even when the queue is full).
    pub async fn insert_job(&self, job: NewJob) -> Result<Inserted, StoreError> {
        let mut tx = self.write_tx().await?;
        if let Some(key) = &job.idempotency_key {
            let sql = format!("SELECT {JOB_COLUMNS} FROM jobs WHERE idempotency_key = ?");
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

    /// One job, if it exists.
    pub async fn find_job(&self, id: &JobId) -> Result<Option<JobRow>, StoreError> {
        let sql = format!("SELECT {JOB_COLUMNS} FROM jobs WHERE id = ?");
        let row = sqlx::query(sqlx::AssertSqlSafe(sql))
            .bind(id.to_string())
            .fetch_optional(&self.reader)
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
            "SELECT {JOB_COLUMNS} FROM jobs WHERE (?1 IS NULL OR status = ?1) \
             AND (?2 IS NULL OR seq < ?2) ORDER BY seq DESC LIMIT ?3"
        );
        let found = sqlx::query(sqlx::AssertSqlSafe(sql))
            .bind(status.map(|s| s.as_str()))
            .bind(before_seq)
            .bind(i64::from(limit))
            .fetch_all(&self.reader)
            .await?;
        Ok(found.iter().map(rows::job).collect::<Result<_, _>>()?)
    }

    /// Cancels a queued job at once, or flags a running one ([`StoreError::NotFound`] if
    /// there is no such job).
    pub async fn cancel_job(&self, id: &JobId) -> Result<Cancelled, StoreError> {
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
            return Err(StoreError::NotFound(format!("job {id}")));
        };
        let row = sqlx::query(sqlx::AssertSqlSafe(sql))
            .bind(id.to_string())
            .bind(now)
            .fetch_one(&mut *tx)
            .await?;
        let row = rows::job(&row)?;
        tx.commit().await?;
        Ok(rows::cancel_outcome(&before, row))
    }

    /// Deletes a finished job and everything stored for it ([`StoreError::NotFound`]: no such
    /// job; [`StoreError::Conflict`]: not finished).
    pub async fn delete_job(&self, id: &JobId) -> Result<(), StoreError> {
        let mut tx = self.write_tx().await?;
        let row: Option<(String, Option<String>)> =
            sqlx::query_as("SELECT status, study_id FROM jobs WHERE id = ?")
                .bind(id.to_string())
                .fetch_optional(&mut *tx)
                .await?;
        let (status, study) = row.unzip();
        let out = rows::deletable(id, status.as_deref(), study.flatten().as_deref());
        if out.is_ok() {
            sqlx::query("DELETE FROM jobs WHERE id = ?")
                .bind(id.to_string())
                .execute(&mut *tx)
                .await?;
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
            "SELECT {SUMMARY_COLUMNS} FROM iterations WHERE job_id = ? AND iteration > ? \
             ORDER BY iteration LIMIT ?"
        );
        let found = sqlx::query(sqlx::AssertSqlSafe(sql))
            .bind(job_id.to_string())
            .bind(after)
            .bind(i64::from(limit))
            .fetch_all(&self.reader)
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
            "SELECT result_json FROM iterations WHERE job_id = ? AND iteration = ?",
        )
        .bind(job_id.to_string())
        .bind(n)
        .fetch_optional(&self.reader)
        .await?)
    }

    /// Spectra BLOBs of every stored iteration, in order.
    pub async fn spectra(&self, job_id: &JobId) -> Result<Vec<SpectraRow>, StoreError> {
        let sql =
            format!("SELECT {SPECTRA_COLUMNS} FROM iterations WHERE job_id = ? ORDER BY iteration");
        let found = sqlx::query(sqlx::AssertSqlSafe(sql))
            .bind(job_id.to_string())
            .fetch_all(&self.reader)
            .await?;
        Ok(found.iter().map(rows::spectra).collect::<Result<_, _>>()?)
    }

    /// The window profile stored with iteration `n`.
    pub async fn profile(&self, job_id: &JobId, n: i64) -> Result<Option<ProfileRow>, StoreError> {
        let row = sqlx::query(
            "SELECT window_x0_m, dx_m, window_profile FROM iterations \
             WHERE job_id = ? AND iteration = ?",
        )
        .bind(job_id.to_string())
        .bind(n)
        .fetch_optional(&self.reader)
        .await?;
        Ok(row.as_ref().map(rows::profile).transpose()?)
    }

    /// Inserts a study and all its jobs in one transaction. The idempotency key works as for
    /// jobs (same key and same study: the existing study, nothing inserted; another study:
    /// [`StoreError::Conflict`]). Runs with equal keys share one job. The queue limit of
    /// single jobs does not apply: the study's own cap was checked at expansion.
    pub async fn insert_study(&self, study: NewStudy) -> Result<StudyInserted, StoreError> {
        let mut tx = self.write_tx().await?;
        if let Some(key) = &study.idempotency_key {
            let sql = format!("SELECT {STUDY_COLUMNS} FROM studies WHERE idempotency_key = ?");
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
             created_ms) VALUES (?, ?, ?, ?, ?, ?, ?) RETURNING {STUDY_COLUMNS}"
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
                 job_id) VALUES (?, ?, ?, ?, ?, ?)",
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
        tx.commit().await?;
        Ok(StudyInserted::Created(row))
    }

    /// One study ([`StoreError::NotFound`] if there is none).
    pub async fn study(&self, id: &JobId) -> Result<StudyRow, StoreError> {
        let sql = format!("SELECT {STUDY_COLUMNS} FROM studies WHERE id = ?");
        let row = sqlx::query(sqlx::AssertSqlSafe(sql))
            .bind(id.to_string())
            .fetch_optional(&self.reader)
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
            "SELECT {STUDY_COLUMNS} FROM studies WHERE (?1 IS NULL OR seq < ?1) \
             ORDER BY seq DESC LIMIT ?2"
        );
        let found = sqlx::query(sqlx::AssertSqlSafe(sql))
            .bind(before_seq)
            .bind(i64::from(limit))
            .fetch_all(&self.reader)
            .await?;
        Ok(found.iter().map(rows::study).collect::<Result<_, _>>()?)
    }

    /// Every run of a study with its job, in (point, seed) order.
    pub async fn study_runs(&self, id: &JobId) -> Result<Vec<StudyRunRow>, StoreError> {
        let sql = format!(
            "SELECT r.point_index, r.seed_index, r.seed, {} FROM study_runs r \
             JOIN jobs j ON j.id = r.job_id WHERE r.study_id = ? \
             ORDER BY r.point_index, r.seed_index",
            job_columns_of_j()
        );
        let found = sqlx::query(sqlx::AssertSqlSafe(sql))
            .bind(id.to_string())
            .fetch_all(&self.reader)
            .await?;
        Ok(found
            .iter()
            .map(rows::study_run)
            .collect::<Result<_, _>>()?)
    }

    /// Cancels every queued job of a study at once and flags its running ones; the number of
    /// jobs affected.
    pub async fn cancel_study(&self, id: &JobId) -> Result<u64, StoreError> {
        let mut tx = self.write_tx().await?;
        if let Err(e) = study_exists(&mut tx, id).await {
            tx.rollback().await?;
            return Err(e);
        }
        let now = now_ms();
        let n = sqlx::query(
            "UPDATE jobs SET status = CASE status WHEN 'queued' THEN 'cancelled' ELSE status END, \
             finished_ms = CASE status WHEN 'queued' THEN ?2 ELSE finished_ms END, \
             cancel_requested = 1, updated_ms = ?2 \
             WHERE study_id = ?1 AND status IN ('queued', 'running')",
        )
        .bind(id.to_string())
        .bind(now)
        .execute(&mut *tx)
        .await?
        .rows_affected();
        tx.commit().await?;
        Ok(n)
    }

    /// Deletes a study whose jobs have all finished, with its jobs and everything stored for
    /// them ([`StoreError::Conflict`] while a job is queued or running: cancel it first).
    pub async fn delete_study(&self, id: &JobId) -> Result<(), StoreError> {
        let mut tx = self.write_tx().await?;
        if let Err(e) = study_exists(&mut tx, id).await {
            tx.rollback().await?;
            return Err(e);
        }
        let active: i64 = sqlx::query_scalar(
            "SELECT COUNT(*) FROM jobs WHERE study_id = ? AND status IN ('queued', 'running')",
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
        sqlx::query("DELETE FROM studies WHERE id = ?")
            .bind(id.to_string())
            .execute(&mut *tx)
            .await?;
        tx.commit().await?;
        Ok(())
    }
}
