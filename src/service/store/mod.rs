//! The job store: the domain types of jobs and iterations, the one error type the store
//! reports ([`StoreError`]), the exact layouts of the stored spectra, and [`Store`] — one
//! interface on two dialects: the embedded SQLite file ([`sqlite`], the default) and a
//! PostgreSQL server shared by many processes on many machines ([`postgres`]).
//!
//! Every method is written once ([`jobs`], [`studies`], [`queue`], [`records`],
//! [`calibrations`], [`optimisations`]): its body is instantiated for each dialect by [`on_backend!`], with the
//! same SQL text (`$1, $2, …` placeholders, which sqlx binds on SQLite too). The dialects
//! differ only in what [`sqlite::SqliteStore`] and [`postgres::PgStore`] provide: the pools,
//! the kinds of transaction (write, submission, snapshot), the row lock of a locking read,
//! the claim statement, and the change hooks (`NOTIFY` on PostgreSQL, nothing on SQLite).
//! Each dialect has its own migrations (`migrations/sqlite/`, `migrations/postgres/`). Row
//! decoding and the replay rule are shared ([`rows`]). The store knows nothing of HTTP:
//! conflicts, a full queue, a lost lease and missing rows are [`StoreError`] variants, mapped
//! to statuses at the edge (`service::error`).

/// Runs the same body on whichever dialect this store is: `on_backend!(self, db => body)`
/// binds `db` to the [`sqlite::SqliteStore`] or the [`postgres::PgStore`] and instantiates
/// `body` for each (the one place the two are told apart).
macro_rules! on_backend {
    ($self:expr, $s:ident => $body:expr) => {
        match $self {
            Store::Sqlite($s) => $body,
            Store::Postgres($s) => $body,
        }
    };
}

pub mod backup;
pub mod calibrations;
pub mod id;
pub mod jobs;
pub mod lease;
pub mod migrations;
pub mod optimisations;
pub mod postgres;
pub mod queue;
pub mod records;
mod resource;
pub mod rows;
pub mod sqlite;
pub mod studies;

use std::time::{Duration, SystemTime, UNIX_EPOCH};

use serde::Serialize;

use crate::engine::evolution::TrainIteration;
use crate::engine::spec::{Scenario, SpecError, parse_spec};
use crate::physics::bands::BAND_COUNT;

pub use calibrations::{CalibrationRow, NewCalibration};
pub use id::{CalibrationId, Id, JobId, Kind, OptimisationId, RecordId, StudyId};
pub use lease::{AfterStore, Claimed, IterationRecord, Reaped};
pub use optimisations::{NewOptimisation, OptimisationInserted, OptimisationRow};
pub use postgres::PgStore;
pub use records::{NewRoughness, RoughnessRow};
pub use sqlite::SqliteStore;

/// What the store reports.
#[derive(Debug, thiserror::Error)]
pub enum StoreError {
    /// Connecting to or configuring the database failed.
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
    /// No such row (`what` names it, e.g. `job 5f…`).
    #[error("{0} not found")]
    NotFound(String),
    /// The request conflicts with what is stored (a reused idempotency key, a running job).
    #[error("{0}")]
    Conflict(String),
    /// The queue holds its limit of queued jobs.
    #[error("the queue is full ({queued} jobs queued, at most {max}): retry later")]
    QueueFull {
        /// Jobs queued now.
        queued: i64,
        /// The limit.
        max: u32,
    },
    /// A stored value does not decode (a corrupt or foreign row).
    #[error("stored data: {0}")]
    Corrupt(String),
    /// A fenced queue write did not happen: the lease is no longer the caller's (it expired
    /// and the job was re-queued, or the job was removed).
    #[error("lease lost")]
    LeaseLost,
    /// The database failed.
    #[error("database: {0}")]
    Database(#[from] sqlx::Error),
}

impl StoreError {
    /// Whether this is a database that is unreachable for now (see [`is_transient`]).
    pub fn is_transient(&self) -> bool {
        matches!(self, StoreError::Database(e) if is_transient(e))
    }
}

/// Whether `e` means the database is unreachable for now (a lost or refused connection, an
/// exhausted pool, a server shutting down or starting up) rather than a wrong request or
/// row: such a failure is retried by workers and answered 503 by the API.
pub fn is_transient(e: &sqlx::Error) -> bool {
    match e {
        sqlx::Error::Io(_) | sqlx::Error::PoolTimedOut | sqlx::Error::Tls(_) => true,
        sqlx::Error::Database(db) => db.code().is_some_and(|c| {
            // SQLSTATE class 08: connection exception; 57P01–57P03: admin shutdown, crash
            // shutdown, cannot connect now.
            c.starts_with("08") || matches!(c.as_ref(), "57P01" | "57P02" | "57P03")
        }),
        _ => false,
    }
}

/// Suggested wait before resubmitting after [`StoreError::QueueFull`], s: about the time a
/// worker needs to take the next job off a full queue (one small job).
pub const QUEUE_FULL_RETRY_AFTER_SECS: u64 = 10;

/// Unix time now, ms.
pub fn now_ms() -> i64 {
    SystemTime::now()
        .duration_since(UNIX_EPOCH)
        .map(|d| d.as_millis().min(i64::MAX as u128) as i64)
        .unwrap_or(0)
}

/// RFC 3339 UTC timestamp (millisecond precision) of a Unix time in ms.
pub fn rfc3339(ms: i64) -> String {
    let t = UNIX_EPOCH + Duration::from_millis(u64::try_from(ms).unwrap_or(0));
    humantime::format_rfc3339_millis(t).to_string()
}

/// The store's f64 BLOBs are the engine's exact byte form (little-endian f64).
pub use crate::engine::codec::{bytes_to_f64s as blob_to_f64s, f64s_to_bytes as f64s_to_blob};

/// Which wheel of a train's wheel pair.
#[derive(Clone, Copy, Debug, PartialEq, Eq, serde::Deserialize, Serialize, Default)]
#[serde(rename_all = "snake_case")]
pub enum Wheel {
    /// The leading wheel.
    #[default]
    Leading,
    /// The trailing wheel.
    Trailing,
}

/// The one definition of the force BLOB of an iteration row: for each train of the mix, in
/// the job's train order, the [`BAND_COUNT`] band levels (dB re 1 N) of the leading wheel,
/// then those of the trailing wheel.
pub mod force_layout {
    use super::{BAND_COUNT, TrainIteration, Wheel};

    /// The values of the BLOB for the trains of one iteration.
    pub fn encode(trains: &[TrainIteration]) -> Vec<f64> {
        let mut out = Vec::with_capacity(trains.len() * 2 * BAND_COUNT);
        for t in trains {
            out.extend_from_slice(&t.force_level_db.leading);
            out.extend_from_slice(&t.force_level_db.trailing);
        }
        out
    }

    /// The band levels of `train`'s `wheel` in decoded BLOB values (`None` if not stored).
    pub fn slice(values: &[f64], train: usize, wheel: Wheel) -> Option<&[f64]> {
        let offset = (2 * train + usize::from(wheel == Wheel::Trailing)) * BAND_COUNT;
        values.get(offset..offset + BAND_COUNT)
    }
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
    pub id: JobId,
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
    /// The study this job is a run of (such a job is deleted with its study, never alone).
    pub study_id: Option<StudyId>,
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
    /// Refuse the job ([`StoreError::QueueFull`]) when this many jobs are already queued
    /// (`None`: no limit).
    pub max_queued: Option<u32>,
}

impl NewJob {
    /// The job that computes `scenario` (validated and normalised): its spec JSON, train
    /// labels, iterations and passages — the one way a submission becomes a job row, for
    /// single jobs and study runs alike.
    pub fn of_scenario(
        scenario: &Scenario,
        max_attempts: u32,
        idempotency_key: Option<String>,
        max_queued: Option<u32>,
    ) -> Result<Self, StoreError> {
        let encode = |e: serde_json::Error| StoreError::Corrupt(format!("job spec: {e}"));
        let labels: Vec<&str> = scenario.trains.iter().map(|t| t.label.as_str()).collect();
        Ok(Self {
            name: scenario.spec.name.clone(),
            spec_json: serde_json::to_string(&scenario.spec).map_err(encode)?,
            train_labels_json: serde_json::to_string(&labels).map_err(encode)?,
            iterations: scenario.spec.iterations,
            passes_per_iteration: scenario.spec.passes_per_iteration,
            max_attempts,
            idempotency_key,
            max_queued,
        })
    }
}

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
    /// Force levels, dB re 1 N, in the [`force_layout`] order.
    pub force_db: Vec<f64>,
}

impl From<SpectraRow> for crate::engine::limit::IterationLevels {
    /// What the metrics and the limit crossing need of a stored iteration.
    fn from(r: SpectraRow) -> Self {
        Self {
            cumulative_passes: r.cumulative_passes,
            roughness_db: r.roughness_db,
            growth_per_pass: r.growth_per_pass,
        }
    }
}

impl SpectraRow {
    /// The force band levels of train `train`'s `wheel`, if stored.
    pub fn force(&self, train: usize, wheel: Wheel) -> Option<&[f64]> {
        force_layout::slice(&self.force_db, train, wheel)
    }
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

/// The scenario of a stored (normalised, validated at submission) spec: the one parse of a
/// stored spec, for job rows and claims alike.
pub fn scenario_of(spec_json: &str) -> Result<Scenario, SpecError> {
    parse_spec(spec_json).and_then(|s| s.validate())
}

/// A study to insert: its row and one run per (point, seed).
#[derive(Clone, Debug)]
pub struct NewStudy {
    /// Name.
    pub name: String,
    /// The normalised study spec JSON.
    pub spec_json: String,
    /// The expanded points JSON.
    pub points_json: String,
    /// Client's idempotency key.
    pub idempotency_key: Option<String>,
    /// The optimisation and batch number this study is (`None`: a study of its own). A batch
    /// is inserted once: inserting it again answers the stored study.
    pub batch_of: Option<(OptimisationId, usize)>,
    /// The runs.
    pub runs: Vec<NewStudyRun>,
}

/// One run of a new study.
#[derive(Clone, Debug)]
pub struct NewStudyRun {
    /// Point index.
    pub point: usize,
    /// Seed index.
    pub seed_index: usize,
    /// Roughness seed.
    pub seed: u64,
    /// SHA-256 of the run's normalised spec: runs with equal keys share one job.
    pub key: String,
    /// The job.
    pub job: NewJob,
}

/// One row of `studies`.
#[derive(Clone, Debug)]
pub struct StudyRow {
    /// Insertion order (list cursor).
    pub seq: i64,
    /// Public id.
    pub id: StudyId,
    /// Name.
    pub name: String,
    /// Normalised study spec JSON.
    pub spec_json: String,
    /// Expanded points JSON.
    pub points_json: String,
    /// Runs.
    pub runs: i64,
    /// Created, Unix ms.
    pub created_ms: i64,
    /// The optimisation this study is a batch of (such a study is deleted with it).
    pub optimisation_id: Option<OptimisationId>,
}

/// What `insert_study` did.
#[derive(Debug)]
pub enum StudyInserted {
    /// A new study and its jobs.
    Created(StudyRow),
    /// The idempotency key was used before with the same study: that study (nothing new).
    Existing(StudyRow),
}

/// One run of a stored study with its job.
#[derive(Clone, Debug)]
pub struct StudyRunRow {
    /// Point index.
    pub point: usize,
    /// Seed index.
    pub seed_index: usize,
    /// Roughness seed.
    pub seed: u64,
    /// The job computing it.
    pub job: JobRow,
}

impl JobRow {
    /// The stored spec, parsed and validated into the engine's scenario — the one parse of a
    /// stored spec. It was validated at submission, so a failure means the row is corrupt or
    /// from an incompatible version.
    pub fn scenario(&self) -> Result<Scenario, SpecError> {
        scenario_of(&self.spec_json)
    }

    /// What the job's `keep_profiles` keeps, in words.
    pub fn keep_profiles_text(&self) -> String {
        match self.scenario().map(|s| s.spec.keep_profiles) {
            Ok(crate::engine::spec::KeepProfiles::All) => "every iteration's".into(),
            Ok(crate::engine::spec::KeepProfiles::Last) => "the last iteration's".into(),
            Ok(crate::engine::spec::KeepProfiles::Every(n)) => {
                format!("every {n}-th and the last iteration's")
            }
            Err(_) => "an unknown set of".into(),
        }
    }

    /// The labels of the job's trains, in mix order.
    pub fn train_labels(&self) -> Result<Vec<String>, StoreError> {
        serde_json::from_str(&self.train_labels_json)
            .map_err(|e| StoreError::Corrupt(format!("train labels of job {}: {e}", self.id)))
    }
}

/// The job store: one of the two backends, chosen by the URL of `--db` (cheap to clone).
///
/// Both implement the same semantics — leases with fencing tokens, heartbeats, one
/// transaction per iteration keyed (job, iteration) and fenced on the previous one, the
/// reaper, bounded attempts, idempotent submissions, retention — and the same conformance
/// tests run on both (`tests/api/conformance.rs`).
#[derive(Clone, Debug)]
pub enum Store {
    /// The embedded SQLite file (one process).
    Sqlite(SqliteStore),
    /// A PostgreSQL server (any number of processes on any machines).
    Postgres(PgStore),
}

pub use crate::service::config::is_postgres_url;

impl Store {
    /// Opens the store `cfg.db` names (creating an SQLite file if needed) and applies that
    /// backend's migrations.
    pub async fn open(cfg: &crate::service::config::DatabaseArgs) -> Result<Self, StoreError> {
        if is_postgres_url(cfg.url()) {
            PgStore::open(cfg).await.map(Store::Postgres)
        } else {
            SqliteStore::open(cfg).await.map(Store::Sqlite)
        }
    }

    /// `sqlite` or `postgres` (for logs and metrics).
    pub fn backend(&self) -> &'static str {
        match self {
            Store::Sqlite(_) => "sqlite",
            Store::Postgres(_) => "postgres",
        }
    }

    /// The PostgreSQL store, if this is one (for its change notifications).
    pub fn postgres(&self) -> Option<&PgStore> {
        match self {
            Store::Postgres(p) => Some(p),
            Store::Sqlite(_) => None,
        }
    }

    /// Closes the connections (waits for them to be returned).
    pub async fn close(&self) {
        on_backend!(self, s => s.close().await)
    }

    /// Whether the database answers.
    pub async fn ping(&self) -> Result<(), StoreError> {
        on_backend!(self, db => {
            sqlx::query("SELECT 1").execute(db.reader()).await?;
            Ok(())
        })
    }
}
