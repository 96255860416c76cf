//! Settings of `railwear serve`: every flag is also an environment variable, and `--help`
//! documents them all.

use std::net::SocketAddr;

/// `railwear serve`: the HTTP job service (SQLite queue, REST API under /v1, live progress).
#[derive(clap::Args, Debug, Clone)]
pub struct ServeArgs {
    /// SQLite database URL or path (created if missing; migrations run at start-up).
    #[arg(long, env = "RAILWEAR_DB", default_value = "sqlite://railwear.db")]
    pub db: String,
    /// Address to listen on.
    #[arg(long, env = "RAILWEAR_BIND", default_value = "127.0.0.1:8080")]
    pub bind: SocketAddr,
    /// Jobs computed at once; also the bound on blocking CPU threads (1 to 64).
    #[arg(long, env = "RAILWEAR_WORKERS", default_value_t = 1,
          value_parser = clap::value_parser!(u32).range(1..=64))]
    pub workers: u32,
    /// Lease of a running job, s: renewed by a heartbeat every third of it; a job whose
    /// lease expired (its worker died) is re-queued by the reaper (1 to 3600).
    #[arg(long, env = "RAILWEAR_LEASE_SECS", default_value_t = 30,
          value_parser = clap::value_parser!(u64).range(1..=3600))]
    pub lease_secs: u64,
    /// Attempts (claims) a job may use before it is failed (1 to 100).
    #[arg(long, env = "RAILWEAR_MAX_ATTEMPTS", default_value_t = 5,
          value_parser = clap::value_parser!(u32).range(1..=100))]
    pub max_attempts: u32,
    /// Finished jobs (succeeded, failed, cancelled) are deleted this many hours after they
    /// finished; 0 keeps them forever.
    #[arg(long, env = "RAILWEAR_RETENTION_HOURS", default_value_t = 168)]
    pub retention_hours: u64,
    /// On SIGTERM or Ctrl-C: seconds to let running iterations finish before exiting anyway
    /// (an unfinished job is then recovered through its lease on the next start).
    #[arg(long, env = "RAILWEAR_GRACE_SECS", default_value_t = 10)]
    pub grace_secs: u64,
    /// Largest accepted request body, bytes.
    #[arg(long, env = "RAILWEAR_BODY_LIMIT", default_value_t = 256 * 1024)]
    pub body_limit: usize,
    /// Time limit of one request until its response starts, s (SSE streams then run on).
    #[arg(long, env = "RAILWEAR_REQUEST_TIMEOUT_SECS", default_value_t = 30)]
    pub request_timeout_secs: u64,
    /// Read connections of the SQLite read pool (1 to 64); writes use one connection.
    #[arg(long, env = "RAILWEAR_READ_CONNECTIONS", default_value_t = 4,
          value_parser = clap::value_parser!(u32).range(1..=64))]
    pub read_connections: u32,
    /// SQLite busy timeout, ms.
    #[arg(long, env = "RAILWEAR_BUSY_TIMEOUT_MS", default_value_t = 5000)]
    pub busy_timeout_ms: u64,
    /// Idle poll interval of a worker with nothing to claim, ms (new jobs wake it at once).
    #[arg(long, env = "RAILWEAR_POLL_MS", default_value_t = 1000)]
    pub poll_ms: u64,
    /// Log filter (tracing `EnvFilter` syntax), e.g. `info,railwear=debug`.
    #[arg(long, env = "RAILWEAR_LOG", default_value = "info")]
    pub log: String,
}

impl ServeArgs {
    /// The defaults of `--help` with another database (for tests and embedding).
    pub fn with_db(db: impl Into<String>) -> Self {
        Self {
            db: db.into(),
            bind: SocketAddr::from(([127, 0, 0, 1], 8080)),
            workers: 1,
            lease_secs: 30,
            max_attempts: 5,
            retention_hours: 168,
            grace_secs: 10,
            body_limit: 256 * 1024,
            request_timeout_secs: 30,
            read_connections: 4,
            busy_timeout_ms: 5000,
            poll_ms: 1000,
            log: "info".to_string(),
        }
    }

    /// The lease duration, ms.
    pub fn lease_ms(&self) -> i64 {
        (self.lease_secs.saturating_mul(1000)).min(i64::MAX as u64) as i64
    }
}
