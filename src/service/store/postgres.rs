//! The PostgreSQL dialect of the store: one connection pool shared by the API and the workers
//! of this process, and any number of processes on any machines against the same database.
//! Migrations from `migrations/postgres/` are embedded and applied at start-up (sqlx takes an
//! advisory lock, so processes starting together migrate once). The store's methods
//! themselves are written once for both dialects (`jobs`, `studies`, `queue`, `records`,
//! `calibrations`).
//!
//! Concurrency: every transaction runs at `READ COMMITTED`. Submissions (jobs and studies)
//! serialise on one transaction-scoped advisory lock ([`SUBMIT_LOCK`]), so the idempotency
//! check and the queue limit hold across processes; a cancel or delete locks the row it
//! reads (`FOR UPDATE`); the claim skips rows other claimers hold (`FOR UPDATE SKIP
//! LOCKED`); the other queue writes are single fenced `UPDATE`s.
//!
//! Change notifications: every write that changes a job sends `NOTIFY` [`JOB_CHANNEL`] with
//! the job id as payload, and a submission or re-queue sends [`QUEUE_CHANNEL`], both inside
//! the writing transaction (delivered at commit). They carry ids only; the rows are the
//! durable record (`crate::service::notify` turns them into in-process wake-ups).

use std::str::FromStr;
use std::time::Duration;

use sqlx::postgres::{PgConnectOptions, PgPool, PgPoolOptions};
use sqlx::{Postgres, Transaction};

use super::StoreError;
use crate::service::config::DatabaseArgs;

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
    pool: PgPool,
}

/// A transaction of this dialect.
pub type Tx = Transaction<'static, Postgres>;

impl PgStore {
    /// Connects (`--db-connections` pooled connections at most) and applies the migrations.
    /// An unreachable server fails here, within the acquire timeout.
    pub async fn open(cfg: &DatabaseArgs) -> Result<Self, StoreError> {
        let open_err = |source| StoreError::Open {
            url: redact(cfg.url()),
            source,
        };
        let opts = PgConnectOptions::from_str(cfg.url())
            .map_err(open_err)?
            .application_name("railwear");
        let pool = PgPoolOptions::new()
            .max_connections(cfg.db_connections)
            .acquire_timeout(ACQUIRE_TIMEOUT)
            .connect_with(opts)
            .await
            .map_err(open_err)?;
        super::migrations::migrator(super::migrations::POSTGRES)
            .run(&pool)
            .await?;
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

    /// Connections for reads.
    pub(super) fn reader(&self) -> &PgPool {
        &self.pool
    }

    /// Connections for single-statement writes.
    pub(super) fn writer(&self) -> &PgPool {
        &self.pool
    }

    /// A write transaction on a pooled connection (rows it changes are locked until commit).
    pub(super) async fn write_tx(&self) -> Result<Tx, sqlx::Error> {
        self.pool.begin().await
    }

    /// A transaction holding the submission lock.
    pub(super) async fn submit_tx(&self) -> Result<Tx, sqlx::Error> {
        let mut tx = self.pool.begin().await?;
        sqlx::query("SELECT pg_advisory_xact_lock($1)")
            .bind(SUBMIT_LOCK)
            .execute(&mut *tx)
            .await?;
        Ok(tx)
    }

    /// A read transaction on one snapshot (`REPEATABLE READ READ ONLY`).
    pub(super) async fn snapshot_tx(&self) -> Result<Tx, sqlx::Error> {
        let mut tx = self.pool.begin().await?;
        sqlx::query("SET TRANSACTION ISOLATION LEVEL REPEATABLE READ READ ONLY")
            .execute(&mut *tx)
            .await?;
        Ok(tx)
    }

    /// What a transaction appends to a read to lock the row it reads until commit.
    pub(super) fn lock_row(&self) -> &'static str {
        " FOR UPDATE"
    }

    /// The claim statement: the oldest queued job with `FOR UPDATE SKIP LOCKED` (concurrent
    /// claimers on any machine skip each other's rows instead of waiting). Binds: `$1`
    /// owner, `$2` now (ms), `$3` lease (ms).
    pub(super) fn claim_sql(&self) -> &'static str {
        "WITH next AS (SELECT id FROM jobs WHERE status = 'queued' ORDER BY seq LIMIT 1 \
         FOR UPDATE SKIP LOCKED) \
         UPDATE jobs j SET status = 'running', lease_owner = $1, lease_expires_ms = $2 + $3, \
         attempts = j.attempts + 1, started_ms = COALESCE(j.started_ms, $2), updated_ms = $2 \
         FROM next WHERE j.id = next.id \
         RETURNING j.id, j.spec_json, j.iterations, j.iterations_done, j.cumulative_passes, \
         j.attempts"
    }

    /// This dialect's half of a row decoder.
    pub(super) fn pick<T>(
        &self,
        d: &super::resource::Decoder<T>,
    ) -> fn(&sqlx::postgres::PgRow) -> Result<T, sqlx::Error> {
        d.postgres
    }

    /// A job changed: `NOTIFY` [`JOB_CHANNEL`] at the commit of `tx`.
    pub(super) async fn job_changed(&self, tx: &mut Tx, id: &str) -> Result<(), sqlx::Error> {
        sqlx::query("SELECT pg_notify($1, $2)")
            .bind(JOB_CHANNEL)
            .bind(id.to_string())
            .execute(&mut **tx)
            .await
            .map(|_| ())
    }

    /// The queue changed: `NOTIFY` [`QUEUE_CHANNEL`] at the commit of `tx`.
    pub(super) async fn queue_changed(&self, tx: &mut Tx) -> Result<(), sqlx::Error> {
        sqlx::query("SELECT pg_notify($1, '')")
            .bind(QUEUE_CHANNEL)
            .execute(&mut **tx)
            .await
            .map(|_| ())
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
