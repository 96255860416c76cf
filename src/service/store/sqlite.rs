//! The SQLite dialect of the store: one writer connection (every write transaction `BEGIN
//! IMMEDIATE`, which also serialises submissions) and a read pool, WAL journal,
//! `synchronous = NORMAL`, an explicit busy timeout; migrations from `migrations/sqlite/`
//! embedded and applied at start-up. No change notifications (one process: the in-process
//! event hub sees every change). The store's methods themselves are written once for both
//! dialects (`jobs`, `studies`, `queue`, `records`, `calibrations`).

use std::str::FromStr;
use std::time::Duration;

use sqlx::sqlite::{
    SqliteConnectOptions, SqliteJournalMode, SqlitePool, SqlitePoolOptions, SqliteSynchronous,
};
use sqlx::{Sqlite, Transaction};

use super::StoreError;
use crate::service::config::DatabaseArgs;

/// The SQLite store (cheap to clone).
#[derive(Clone, Debug)]
pub struct SqliteStore {
    /// The single writer connection.
    writer: SqlitePool,
    /// Read-only connections for the API.
    reader: SqlitePool,
}

/// A transaction of this dialect.
pub type Tx = Transaction<'static, Sqlite>;

fn connect_options(cfg: &DatabaseArgs) -> Result<SqliteConnectOptions, StoreError> {
    let url = cfg.url();
    let base = if url.starts_with("sqlite:") {
        SqliteConnectOptions::from_str(url).map_err(|source| StoreError::Open {
            url: url.to_string(),
            source,
        })?
    } else {
        SqliteConnectOptions::new().filename(url)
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
    pub async fn open(cfg: &DatabaseArgs) -> Result<Self, StoreError> {
        let opts = connect_options(cfg)?;
        let open_err = |source| StoreError::Open {
            url: cfg.url().to_string(),
            source,
        };
        let writer = SqlitePoolOptions::new()
            .max_connections(1)
            .min_connections(1)
            .acquire_timeout(Duration::from_secs(60))
            .connect_with(opts.clone())
            .await
            .map_err(open_err)?;
        super::migrations::migrator(super::migrations::SQLITE)
            .run(&writer)
            .await?;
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

    /// Connections for reads.
    pub(super) fn reader(&self) -> &SqlitePool {
        &self.reader
    }

    /// The connection for single-statement writes.
    pub(super) fn writer(&self) -> &SqlitePool {
        &self.writer
    }

    /// A write transaction: `BEGIN IMMEDIATE` on the one writer connection, so writers never
    /// interleave.
    pub(super) async fn write_tx(&self) -> Result<Tx, sqlx::Error> {
        self.writer.begin_with("BEGIN IMMEDIATE").await
    }

    /// A submission transaction (idempotency check and queue limit): a write transaction,
    /// serialised like every other.
    pub(super) async fn submit_tx(&self) -> Result<Tx, sqlx::Error> {
        self.write_tx().await
    }

    /// A read transaction: one snapshot (WAL readers see the last commit at their start).
    pub(super) async fn snapshot_tx(&self) -> Result<Tx, sqlx::Error> {
        self.reader.begin().await
    }

    /// What a transaction appends to a read to lock the row it reads: nothing (the write
    /// transaction already excludes every other writer).
    pub(super) fn lock_row(&self) -> &'static str {
        ""
    }

    /// The claim statement: the oldest queued job, on the single writer connection (so claims
    /// are serialised). Binds: `$1` owner, `$2` now (ms), `$3` lease (ms).
    pub(super) fn claim_sql(&self) -> &'static str {
        "UPDATE jobs SET status = 'running', lease_owner = $1, lease_expires_ms = $2 + $3, \
         attempts = attempts + 1, started_ms = COALESCE(started_ms, $2), updated_ms = $2 \
         WHERE id = (SELECT id FROM jobs WHERE status = 'queued' ORDER BY seq LIMIT 1) \
         RETURNING id, spec_json, iterations, iterations_done, cumulative_passes, attempts"
    }

    /// This dialect's half of a row decoder.
    pub(super) fn pick<T>(
        &self,
        d: &super::resource::Decoder<T>,
    ) -> fn(&sqlx::sqlite::SqliteRow) -> Result<T, sqlx::Error> {
        d.sqlite
    }

    /// A job changed (no notification on SQLite: one process sees its own changes).
    pub(super) async fn job_changed(&self, _tx: &mut Tx, _id: &str) -> Result<(), sqlx::Error> {
        Ok(())
    }

    /// The queue changed (no notification on SQLite).
    pub(super) async fn queue_changed(&self, _tx: &mut Tx) -> Result<(), sqlx::Error> {
        Ok(())
    }
}
