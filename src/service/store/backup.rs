//! Online backup and restore of the embedded SQLite store (`railwear backup`, `railwear
//! restore`). A PostgreSQL store is backed up with PostgreSQL's own tools (`pg_dump` /
//! `pg_restore` or `psql`; README, "Backups"), which already give a consistent snapshot of a
//! live database.
//!
//! **Backup** copies a live database while the service computes: SQLite's `VACUUM INTO`
//! writes the database as one read transaction sees it — every committed iteration, none
//! half-written — into a new file, without blocking the service's writer (WAL readers do not
//! block the writer). It is SQLite's documented alternative to the page-by-page backup API
//! (sqlite3_backup_*), which sqlx does not expose; the copy is also compacted. It is written
//! beside the target as `FILE.partial`, checked with `PRAGMA integrity_check`, and renamed
//! into place, so an interrupted backup never leaves a file that looks complete.
//!
//! **Restore** puts a backup in place of a database that no process has open: the backup
//! must pass the integrity check and carry only migrations this release knows (a backup of
//! a newer release is refused); the target's stale `-wal` and `-shm` files are removed (they
//! belong to the old database and would be replayed onto the restored one), the copy is
//! renamed into place, and this release's migrations run, so an older backup is upgraded
//! the way `serve` upgrades an older database. Jobs that were running at backup time resume
//! from their last stored iteration when a service starts on it (their lease has expired).

use std::path::{Path, PathBuf};
use std::time::Duration;

use serde::Serialize;
use sqlx::Connection;
use sqlx::sqlite::{SqliteConnectOptions, SqliteConnection, SqliteJournalMode};

use super::migrations::SQLITE;

/// What can go wrong; [`BackupError::is_usage`] tells the CLI's exit status 2 apart.
#[derive(Debug, thiserror::Error)]
pub enum BackupError {
    /// `--db` is a PostgreSQL URL.
    #[error(
        "{0} is a PostgreSQL database: back it up with pg_dump (e.g. `pg_dump --format=custom \
         --file railwear.dump URL`) and restore it with pg_restore (README, \"Backups\")"
    )]
    Postgres(String),
    /// The source of a backup or restore does not exist.
    #[error("{0} does not exist")]
    Missing(PathBuf),
    /// The output of a backup, or the target of a restore without `--force`, exists.
    #[error("{0} exists: {1}")]
    Exists(PathBuf, &'static str),
    /// Another process has the target open.
    #[error(
        "{0} is open in another process (a running `railwear serve`?): stop it before restoring"
    )]
    InUse(PathBuf),
    /// The file is not a railwear database this release can restore.
    #[error("{path} cannot be restored: {why}")]
    NotRestorable {
        /// The backup.
        path: PathBuf,
        /// Why.
        why: String,
    },
    /// The database failed.
    #[error("database {path}: {source}")]
    Database {
        /// The file.
        path: PathBuf,
        /// Cause.
        source: sqlx::Error,
    },
    /// Applying the migrations to the restored database failed.
    #[error("migrations of the restored database: {0}")]
    Migrate(#[from] super::StoreError),
    /// A file operation failed.
    #[error("{path}: {source}")]
    Io {
        /// The file.
        path: PathBuf,
        /// Cause.
        source: std::io::Error,
    },
}

impl BackupError {
    /// Whether the command line was at fault (exit status 2) rather than the run.
    pub fn is_usage(&self) -> bool {
        matches!(
            self,
            BackupError::Postgres(_)
                | BackupError::Missing(_)
                | BackupError::Exists(..)
                | BackupError::InUse(_)
                | BackupError::NotRestorable { .. }
        )
    }
}

/// What a backup or restore holds, printed as JSON by the CLI.
#[derive(Debug, Clone, PartialEq, Eq, Serialize)]
pub struct Contents {
    /// The file written.
    pub path: String,
    /// Its size, bytes.
    pub bytes: u64,
    /// The newest migration applied to it.
    pub schema_version: i64,
    /// Rows per table: jobs, iterations, studies, optimisations, roughness records,
    /// calibrations.
    pub rows: std::collections::BTreeMap<String, i64>,
}

/// The tables counted in [`Contents::rows`].
const COUNTED: [&str; 6] = [
    "jobs",
    "iterations",
    "studies",
    "optimisations",
    "roughness_records",
    "calibrations",
];

/// The file of an SQLite `--db` value (`sqlite://PATH`, `sqlite:PATH` or a plain path).
pub fn sqlite_path(url: &str) -> Result<PathBuf, BackupError> {
    if super::is_postgres_url(url) {
        return Err(BackupError::Postgres(url.to_string()));
    }
    let bare = url
        .strip_prefix("sqlite://")
        .or_else(|| url.strip_prefix("sqlite:"))
        .unwrap_or(url);
    let bare = bare.split('?').next().unwrap_or(bare);
    Ok(PathBuf::from(bare))
}

fn db_err(path: &Path) -> impl FnOnce(sqlx::Error) -> BackupError + '_ {
    move |source| BackupError::Database {
        path: path.to_path_buf(),
        source,
    }
}

fn io_err(path: &Path) -> impl FnOnce(std::io::Error) -> BackupError + '_ {
    move |source| BackupError::Io {
        path: path.to_path_buf(),
        source,
    }
}

/// Opens an existing file; `busy_ms` is the busy timeout.
async fn connect(path: &Path, busy_ms: u64) -> Result<SqliteConnection, BackupError> {
    if !path.exists() {
        return Err(BackupError::Missing(path.to_path_buf()));
    }
    let opts = SqliteConnectOptions::new()
        .filename(path)
        .create_if_missing(false)
        .busy_timeout(Duration::from_millis(busy_ms));
    SqliteConnection::connect_with(&opts)
        .await
        .map_err(db_err(path))
}

/// The integrity check, the newest migration and the row counts of an open database.
async fn inspect(conn: &mut SqliteConnection, path: &Path) -> Result<Contents, BackupError> {
    let integrity: String = sqlx::query_scalar("PRAGMA integrity_check")
        .fetch_one(&mut *conn)
        .await
        .map_err(db_err(path))?;
    if integrity != "ok" {
        return Err(BackupError::NotRestorable {
            path: path.to_path_buf(),
            why: format!("integrity check: {integrity}"),
        });
    }
    let versions: Vec<i64> =
        sqlx::query_scalar("SELECT version FROM _sqlx_migrations WHERE success ORDER BY version")
            .fetch_all(&mut *conn)
            .await
            .map_err(|e| BackupError::NotRestorable {
                path: path.to_path_buf(),
                why: format!("not a railwear database (no migration table: {e})"),
            })?;
    if let Some(unknown) = versions
        .iter()
        .find(|v| !SQLITE.iter().any(|(known, _, _)| known == *v))
    {
        return Err(BackupError::NotRestorable {
            path: path.to_path_buf(),
            why: format!("it was written by a newer release (migration {unknown})"),
        });
    }
    let mut rows = std::collections::BTreeMap::new();
    for table in COUNTED {
        // A table of a later migration is missing from an older database: 0 rows.
        let n: i64 =
            sqlx::query_scalar(sqlx::AssertSqlSafe(format!("SELECT count(*) FROM {table}")))
                .fetch_one(&mut *conn)
                .await
                .unwrap_or(0);
        rows.insert(table.to_string(), n);
    }
    let bytes = std::fs::metadata(path).map_err(io_err(path))?.len();
    Ok(Contents {
        path: path.display().to_string(),
        bytes,
        schema_version: versions.last().copied().unwrap_or(0),
        rows,
    })
}

/// `PATH.partial`, where a backup or restore writes before renaming into place.
fn partial(path: &Path) -> PathBuf {
    let mut s = path.as_os_str().to_os_string();
    s.push(".partial");
    PathBuf::from(s)
}

/// Copies the live database `db` (an SQLite URL or path) to the new file `out`.
pub async fn backup(db: &str, out: &Path) -> Result<Contents, BackupError> {
    let source = sqlite_path(db)?;
    if out.exists() {
        return Err(BackupError::Exists(
            out.to_path_buf(),
            "a backup never overwrites a file",
        ));
    }
    let tmp = partial(out);
    let _ = std::fs::remove_file(&tmp);
    // The service's writer holds its lock only for one short transaction at a time.
    let mut conn = connect(&source, 30_000).await?;
    let target = tmp.to_str().ok_or_else(|| BackupError::Io {
        path: tmp.clone(),
        source: std::io::Error::other("the path is not UTF-8"),
    })?;
    sqlx::query("VACUUM INTO ?")
        .bind(target)
        .execute(&mut conn)
        .await
        .map_err(db_err(&source))?;
    conn.close().await.map_err(db_err(&source))?;
    let mut copy = connect(&tmp, 0).await?;
    let checked = inspect(&mut copy, &tmp).await;
    copy.close().await.map_err(db_err(&tmp))?;
    if let Err(e) = checked {
        let _ = std::fs::remove_file(&tmp);
        return Err(e);
    }
    std::fs::rename(&tmp, out).map_err(io_err(out))?;
    let mut done = connect(out, 0).await?;
    let contents = inspect(&mut done, out).await;
    done.close().await.map_err(db_err(out))?;
    contents
}

/// Fails with [`BackupError::InUse`] if another connection has `path` open: an exclusive
/// lock cannot be had while any other connection (of a WAL database: even a reader) holds
/// its shared lock.
async fn ensure_unused(path: &Path) -> Result<(), BackupError> {
    let opts = SqliteConnectOptions::new()
        .filename(path)
        .create_if_missing(false)
        .journal_mode(SqliteJournalMode::Wal)
        .locking_mode(sqlx::sqlite::SqliteLockingMode::Exclusive)
        .busy_timeout(Duration::ZERO);
    let mut conn = match SqliteConnection::connect_with(&opts).await {
        Ok(c) => c,
        Err(e) if is_busy(&e) => return Err(BackupError::InUse(path.to_path_buf())),
        Err(e) => return Err(db_err(path)(e)),
    };
    let locked = sqlx::query("BEGIN EXCLUSIVE").execute(&mut conn).await;
    let result = match locked {
        Ok(_) => sqlx::query("COMMIT")
            .execute(&mut conn)
            .await
            .map(|_| ())
            .map_err(db_err(path)),
        Err(e) if is_busy(&e) => Err(BackupError::InUse(path.to_path_buf())),
        Err(e) => Err(db_err(path)(e)),
    };
    conn.close().await.map_err(db_err(path))?;
    result
}

fn is_busy(e: &sqlx::Error) -> bool {
    match e {
        sqlx::Error::Database(d) => {
            let code = d.code();
            let code = code.as_deref().unwrap_or("");
            // SQLITE_BUSY (5), SQLITE_LOCKED (6) and their extended codes.
            code == "5"
                || code == "6"
                || code.ends_with("05")
                || code.ends_with("06")
                || d.message().contains("locked")
        }
        _ => false,
    }
}

/// Puts the backup `from` in place of the database `db` (an SQLite URL or path); an existing
/// database is replaced only with `force`, and never while a process has it open. Applies
/// this release's migrations to the result.
pub async fn restore(from: &Path, db: &str, force: bool) -> Result<Contents, BackupError> {
    let target = sqlite_path(db)?;
    let mut source = connect(from, 0).await?;
    let checked = inspect(&mut source, from).await;
    source.close().await.map_err(db_err(from))?;
    checked?;
    if target.exists() {
        if !force {
            return Err(BackupError::Exists(
                target,
                "pass --force to replace it (stop every process that uses it first)",
            ));
        }
        ensure_unused(&target).await?;
    }
    let tmp = partial(&target);
    std::fs::copy(from, &tmp).map_err(io_err(&tmp))?;
    std::fs::File::open(&tmp)
        .and_then(|f| f.sync_all())
        .map_err(io_err(&tmp))?;
    for suffix in ["-wal", "-shm"] {
        let mut side = target.as_os_str().to_os_string();
        side.push(suffix);
        match std::fs::remove_file(PathBuf::from(&side)) {
            Ok(()) => {}
            Err(e) if e.kind() == std::io::ErrorKind::NotFound => {}
            Err(e) => return Err(io_err(Path::new(&side))(e)),
        }
    }
    std::fs::rename(&tmp, &target).map_err(io_err(&target))?;
    // This release's migrations, as `serve` would apply them at start-up.
    let cfg = crate::service::config::DatabaseArgs::at(target.display().to_string());
    let store = super::SqliteStore::open(&cfg).await?;
    store.close().await;
    let mut done = connect(&target, 5_000).await?;
    let contents = inspect(&mut done, &target).await;
    done.close().await.map_err(db_err(&target))?;
    contents
}
