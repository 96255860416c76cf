//! Settings of `railwear serve`: every flag is also an environment variable, and `--help`
//! documents them all. [`ServeArgs::validate`] checks the combinations clap cannot (a token
//! is required by `--protect-reads`) before anything starts.

use std::net::SocketAddr;

/// The bearer token of `--api-token`. Its `Debug` form is redacted and it is never logged;
/// requests are checked against its SHA-256 digest in constant time (see
/// [`crate::service::auth`]).
#[derive(Clone, PartialEq, Eq)]
pub struct ApiToken(String);

impl ApiToken {
    /// The longest accepted token, characters.
    pub const MAX_LEN: usize = 1024;

    /// Wraps a token (checked by [`ServeArgs::validate`], not here, so that clap never echoes
    /// a malformed token in an error message).
    pub fn new(token: impl Into<String>) -> Self {
        Self(token.into())
    }

    /// The token itself (to compute its digest; never log it).
    pub fn expose(&self) -> &str {
        &self.0
    }
}

impl std::fmt::Debug for ApiToken {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.write_str("ApiToken(<redacted>)")
    }
}

/// Log line format of `--log-format`.
#[derive(clap::ValueEnum, Clone, Copy, Debug, Default, PartialEq, Eq)]
pub enum LogFormat {
    /// Human-readable lines.
    #[default]
    Text,
    /// One JSON object per line, with the fields of the enclosing spans (`job_id`,
    /// `attempt`, `iteration`).
    Json,
}

/// A combination of settings the service refuses to start with.
#[derive(Debug, Clone, PartialEq, Eq, thiserror::Error)]
#[error("{0}")]
pub struct ConfigError(pub String);

/// Every flag's default, read from its clap attribute (one source of truth; the environment
/// is not consulted): the defaults of `--help`.
pub fn defaults<T: clap::Args + clap::FromArgMatches>() -> T {
    let cmd = T::augment_args(clap::Command::new("defaults")).mut_args(|a| a.env(None::<&str>));
    let matches = cmd
        .try_get_matches_from(["defaults"])
        .expect("every flag of a settings group has a default");
    T::from_arg_matches(&matches).expect("the defaults parse")
}

/// Whether `s` is a browser origin as a page sends it in `Origin`: `http://` or `https://`,
/// a host of letters, digits, `.`, `-` (or a bracketed IPv6 address) and an optional port, and
/// nothing after it (no path, not even `/`).
pub fn is_origin(s: &str) -> bool {
    let Some(rest) = s
        .strip_prefix("http://")
        .or_else(|| s.strip_prefix("https://"))
    else {
        return false;
    };
    let (host_ok, port) = match rest.strip_prefix('[') {
        Some(v6) => match v6.split_once(']') {
            Some((addr, tail)) => (
                !addr.is_empty() && addr.bytes().all(|b| b.is_ascii_hexdigit() || b == b':'),
                tail,
            ),
            None => return false,
        },
        None => {
            let cut = rest.find(':').unwrap_or(rest.len());
            let host = &rest[..cut];
            (
                !host.is_empty()
                    && host
                        .bytes()
                        .all(|b| b.is_ascii_alphanumeric() || b == b'.' || b == b'-'),
                &rest[cut..],
            )
        }
    };
    let port_ok = port.is_empty()
        || port.strip_prefix(':').is_some_and(|p| {
            !p.is_empty() && p.bytes().all(|b| b.is_ascii_digit()) && p.parse::<u16>().is_ok()
        });
    host_ok && port_ok
}

/// Whether `url` names a PostgreSQL server (`postgres://` or `postgresql://`); anything else
/// is an SQLite URL or file path.
pub fn is_postgres_url(url: &str) -> bool {
    url.starts_with("postgres://") || url.starts_with("postgresql://")
}

/// The database URL of `serve` when `--db` is not given: an SQLite file in the working
/// directory.
pub const DEFAULT_DB: &str = "sqlite://railwear.db";

/// Where the store lives and how this process connects to it (`serve` and `worker`); the
/// store opens from this group alone.
#[derive(clap::Args, Debug, Clone, PartialEq, Eq)]
#[command(next_help_heading = "Database")]
pub struct DatabaseArgs {
    /// The store: an SQLite URL or path (`serve`'s default `sqlite://railwear.db`, created if
    /// missing) or a PostgreSQL URL `postgres://USER:PASSWORD@HOST:PORT/DB` shared by any
    /// number of `serve` and `worker` processes (a worker needs one). The backend's
    /// migrations run at start-up.
    #[arg(id = "db", long = "db", env = "RAILWEAR_DB", value_name = "URL")]
    pub url: Option<String>,
    /// SQLite: read connections of the read pool (1 to 64); writes use one connection.
    #[arg(long, env = "RAILWEAR_READ_CONNECTIONS", default_value_t = 4,
          value_parser = clap::value_parser!(u32).range(1..=64))]
    pub read_connections: u32,
    /// PostgreSQL: connections of this process's pool (2 to 256; API requests, worker writes,
    /// heartbeats and the reaper share it, and the change listener keeps one of them).
    #[arg(long, env = "RAILWEAR_DB_CONNECTIONS", default_value_t = 8,
          value_parser = clap::value_parser!(u32).range(2..=256))]
    pub db_connections: u32,
    /// SQLite busy timeout, ms.
    #[arg(long, env = "RAILWEAR_BUSY_TIMEOUT_MS", default_value_t = 5000)]
    pub busy_timeout_ms: u64,
}

impl DatabaseArgs {
    /// The defaults with the database `url`.
    pub fn at(url: impl Into<String>) -> Self {
        Self {
            url: Some(url.into()),
            ..defaults()
        }
    }

    /// The URL (`--db`, or [`DEFAULT_DB`]).
    pub fn url(&self) -> &str {
        self.url.as_deref().unwrap_or(DEFAULT_DB)
    }
}

/// The queue's timing (`serve` and `worker`; use one set of values for every process on a
/// database).
#[derive(clap::Args, Debug, Clone, PartialEq, Eq)]
#[command(next_help_heading = "Queue")]
pub struct QueueArgs {
    /// Lease of a running job, s: renewed by a heartbeat every third of it; a job whose
    /// lease expired (its worker died) is re-queued by the reaper (1 to 3600).
    #[arg(long, env = "RAILWEAR_LEASE_SECS", default_value_t = 30,
          value_parser = clap::value_parser!(u64).range(1..=3600))]
    pub lease_secs: u64,
    /// Finished jobs (succeeded, failed, cancelled) are deleted this many hours after they
    /// finished by this process's reaper; 0 keeps them forever.
    #[arg(long, env = "RAILWEAR_RETENTION_HOURS", default_value_t = 168)]
    pub retention_hours: u64,
    /// On SIGTERM or Ctrl-C: seconds to let running iterations finish (and hand the jobs
    /// back) before exiting anyway (an unfinished job is then recovered through its lease).
    #[arg(long, env = "RAILWEAR_GRACE_SECS", default_value_t = 10)]
    pub grace_secs: u64,
    /// Idle poll interval of a worker with nothing to claim, ms (new jobs wake it at once).
    #[arg(long, env = "RAILWEAR_POLL_MS", default_value_t = 1000)]
    pub poll_ms: u64,
}

impl QueueArgs {
    /// The lease duration, ms.
    pub fn lease_ms(&self) -> i64 {
        (self.lease_secs.saturating_mul(1000)).min(i64::MAX as u64) as i64
    }
}

/// In-memory caches (`serve` and `worker`).
#[derive(clap::Args, Debug, Clone, PartialEq, Eq)]
#[command(next_help_heading = "Caches")]
pub struct CacheArgs {
    /// Track contexts (FE model + modal basis, 5–40 MB each) kept in memory, shared by jobs
    /// and receptance requests on the same track (1 to 1024).
    #[arg(long, env = "RAILWEAR_TRACK_CACHE_ENTRIES", default_value_t = 16,
          value_parser = clap::value_parser!(u32).range(1..=1024))]
    pub track_cache_entries: u32,
    /// Computed reports (receptance curves, initial spectra, study results) kept in memory
    /// (1 to 100000).
    #[arg(long, env = "RAILWEAR_REPORT_CACHE_ENTRIES", default_value_t = 256,
          value_parser = clap::value_parser!(u32).range(1..=100_000))]
    pub report_cache_entries: u32,
}

/// Logging (`serve` and `worker`).
#[derive(clap::Args, Debug, Clone, PartialEq, Eq)]
#[command(next_help_heading = "Logging")]
pub struct LogArgs {
    /// Log filter: a default level and `target=level` directives, comma-separated (tracing's
    /// `Targets` syntax), e.g. `info,railwear=debug`; an unparsable filter logs at `info`.
    #[arg(long = "log", env = "RAILWEAR_LOG", default_value = "info")]
    pub filter: String,
    /// Log line format on stderr: `text` or `json` (one object per line, with the job and
    /// iteration span fields).
    #[arg(long = "log-format", env = "RAILWEAR_LOG_FORMAT", value_enum,
          default_value_t = LogFormat::Text)]
    pub format: LogFormat,
}

/// The HTTP API of `serve`: listener, request limits, authentication and what submissions
/// may ask for.
#[derive(clap::Args, Debug, Clone)]
#[command(next_help_heading = "API")]
pub struct ApiArgs {
    /// Address to listen on.
    #[arg(long, env = "RAILWEAR_BIND", default_value = "127.0.0.1:8080")]
    pub bind: SocketAddr,
    /// Largest accepted request body, bytes.
    #[arg(long, env = "RAILWEAR_BODY_LIMIT", default_value_t = 256 * 1024)]
    pub body_limit: usize,
    /// Time limit of one request until its response starts, s (SSE streams then run on).
    #[arg(long, env = "RAILWEAR_REQUEST_TIMEOUT_SECS", default_value_t = 30)]
    pub request_timeout_secs: u64,
    /// Bearer token required for every write (POST, PUT, PATCH, DELETE; any method but GET,
    /// HEAD and OPTIONS) as `Authorization: Bearer TOKEN`; unset: no authentication. 1 to
    /// 1024 visible ASCII characters; prefer the environment variable (command lines are
    /// visible to other users).
    #[arg(long, env = "RAILWEAR_API_TOKEN", hide_env_values = true, value_name = "TOKEN",
          value_parser = clap::builder::TypedValueParser::map(
              clap::builder::StringValueParser::new(), ApiToken::new))]
    pub api_token: Option<ApiToken>,
    /// Also require the token for reads, except the always-public `/healthz`, `/readyz`,
    /// `/openapi.yaml`, `/` and `/ui/...` (needs --api-token). `/metrics` on the main
    /// listener follows this flag.
    #[arg(long, env = "RAILWEAR_PROTECT_READS",
          value_parser = clap::builder::BoolishValueParser::new())]
    pub protect_reads: bool,
    /// Attempts (claims) a submitted job may use before it is failed (1 to 100).
    #[arg(long, env = "RAILWEAR_MAX_ATTEMPTS", default_value_t = 5,
          value_parser = clap::value_parser!(u32).range(1..=100))]
    pub max_attempts: u32,
    /// Submissions are refused with 429 (and `Retry-After`) while this many jobs are queued
    /// (1 to 1000000).
    #[arg(long, env = "RAILWEAR_MAX_QUEUED_JOBS", default_value_t = 100,
          value_parser = clap::value_parser!(u32).range(1..=1_000_000))]
    pub max_queued_jobs: u32,
    /// Largest `iterations` of a job this service accepts (1 to 10000; the engine allows
    /// 10000); larger is refused with 422.
    #[arg(long, env = "RAILWEAR_MAX_ITERATIONS", default_value_t = 1000,
          value_parser = clap::value_parser!(u32).range(1..=10_000))]
    pub max_iterations: u32,
    /// Largest track model this service accepts, in degrees of freedom of the finite-element
    /// track (rail, sleepers, damper bodies; grows with `track.bays` × `track.elements_per_bay`
    /// and the damper): the modal basis is a dense eigenproblem of this size, so its memory
    /// grows with the square and its time with the cube (100 to 100000); larger is refused
    /// with 422.
    #[arg(long, env = "RAILWEAR_MAX_TRACK_DOFS", default_value_t = 2000,
          value_parser = clap::value_parser!(u32).range(100..=100_000))]
    pub max_track_dofs: u32,
    /// Largest study this service accepts, in runs (points with their baselines × seeds; 1 to
    /// 100000); larger is refused with 422.
    #[arg(long, env = "RAILWEAR_MAX_STUDY_RUNS",
          default_value_t = crate::engine::study::DEFAULT_MAX_STUDY_JOBS as u32,
          value_parser = clap::value_parser!(u32).range(1..=100_000))]
    pub max_study_runs: u32,
    /// Origins (`scheme://host[:port]`, e.g. `https://dash.example.org`) whose pages may call
    /// the API from a browser (CORS): their preflights are answered and their responses carry
    /// `Access-Control-Allow-Origin`; any other origin gets no CORS headers (its browser
    /// refuses the response). Repeat the flag or separate them with commas; unset: no CORS,
    /// only the service's own dashboard can call it from a browser. No wildcard.
    #[arg(
        long = "cors-origin",
        env = "RAILWEAR_CORS_ORIGINS",
        value_name = "ORIGIN",
        value_delimiter = ','
    )]
    pub cors_origins: Vec<String>,
}

/// `railwear serve`: the HTTP job service (REST API under /v1, live progress) on an SQLite
/// file or a PostgreSQL database shared with other processes.
#[derive(clap::Args, Debug, Clone)]
pub struct ServeArgs {
    /// Jobs computed at once by this process (0 to 64; 0: an API-only node, the jobs are
    /// computed by `railwear worker` processes on the same PostgreSQL database); also the
    /// bound on blocking CPU threads (at least one, for receptance and decay requests).
    #[arg(long, env = "RAILWEAR_WORKERS", default_value_t = 1,
          value_parser = clap::value_parser!(u32).range(0..=64))]
    pub workers: u32,
    /// Serve `GET /metrics` (Prometheus text format) on this separate address only, without
    /// authentication; unset: on the main listener.
    #[arg(long, env = "RAILWEAR_METRICS_BIND", value_name = "ADDR")]
    pub metrics_bind: Option<SocketAddr>,
    /// The store.
    #[command(flatten)]
    pub database: DatabaseArgs,
    /// The queue's timing.
    #[command(flatten)]
    pub queue: QueueArgs,
    /// Caches.
    #[command(flatten)]
    pub caches: CacheArgs,
    /// Logging.
    #[command(flatten)]
    pub logs: LogArgs,
    /// The HTTP API.
    #[command(flatten)]
    pub api: ApiArgs,
    /// Admission control of computation on request and per-client rate limits.
    #[command(flatten)]
    pub admission: AdmissionArgs,
}

/// Computation on request (receptance, decay rates, charts, study results) and per-client
/// limits: what keeps any client's reads from taking the job workers hostage (see
/// [`crate::service::admission`]).
#[derive(clap::Args, Debug, Clone, PartialEq, Eq)]
#[command(next_help_heading = "Computation on request and rate limits")]
pub struct AdmissionArgs {
    /// Threads of the on-demand compute pool (0 to 64; 0: the cores the job workers leave
    /// free, at least one). Separate from the `--workers` permits: a request never delays a
    /// job's iteration.
    #[arg(long, env = "RAILWEAR_COMPUTE_SLOTS", default_value_t = 0,
          value_parser = clap::value_parser!(u32).range(0..=64))]
    pub compute_slots: u32,
    /// Requests that may wait for a busy pool at once (0 to 1000); more are refused at once
    /// with 503 and `Retry-After`.
    #[arg(long, env = "RAILWEAR_COMPUTE_QUEUE", default_value_t = 4,
          value_parser = clap::value_parser!(u32).range(0..=1000))]
    pub compute_queue: u32,
    /// Longest wait of a request for a pool slot, ms (0 to 30000); then 503 with
    /// `Retry-After`.
    #[arg(long, env = "RAILWEAR_COMPUTE_WAIT_MS", default_value_t = 500,
          value_parser = clap::value_parser!(u64).range(0..=30_000))]
    pub compute_wait_ms: u64,
    /// OS niceness of the pool's threads (0 to 19; jobs run at 0): the higher, the more of a
    /// core both want goes to the job workers (Linux weights: 10 gives the job about 90 %,
    /// 19 about 98.5 %). Each slot computes on one thread.
    #[arg(long, env = "RAILWEAR_COMPUTE_NICE", default_value_t = 19,
          value_parser = clap::value_parser!(u32).range(0..=19))]
    pub compute_nice: u32,
    /// Costly requests (receptance, decay, charts, study results) one client address may
    /// send at once (0 to 100000; 0 turns the per-client limit off); refilled at
    /// `--rate-limit-per-minute`. Requests with the API token are not limited.
    #[arg(long, env = "RAILWEAR_RATE_LIMIT_BURST", default_value_t = 60,
          value_parser = clap::value_parser!(u32).range(0..=100_000))]
    pub rate_limit_burst: u32,
    /// Sustained rate of costly requests per client address, per minute (1 to 1000000).
    #[arg(long, env = "RAILWEAR_RATE_LIMIT_PER_MINUTE", default_value_t = 300,
          value_parser = clap::value_parser!(u32).range(1..=1_000_000))]
    pub rate_limit_per_minute: u32,
}

impl Default for AdmissionArgs {
    /// The defaults of `--help`.
    fn default() -> Self {
        defaults()
    }
}

impl ServeArgs {
    /// The defaults of `--help` with another database (for tests and embedding).
    pub fn with_db(db: impl Into<String>) -> Self {
        Self {
            database: DatabaseArgs::at(db),
            ..defaults()
        }
    }

    /// Checks what clap cannot: `--protect-reads` needs `--api-token`, and the token is 1 to
    /// [`ApiToken::MAX_LEN`] visible ASCII characters (the message never shows the token).
    pub fn validate(&self) -> Result<(), ConfigError> {
        if let Some(t) = &self.api.api_token {
            let s = t.expose();
            if s.is_empty()
                || s.len() > ApiToken::MAX_LEN
                || !s.bytes().all(|b| b.is_ascii_graphic())
            {
                return Err(ConfigError(format!(
                    "--api-token (RAILWEAR_API_TOKEN) must be 1 to {} visible ASCII characters, \
                     without spaces",
                    ApiToken::MAX_LEN
                )));
            }
        }
        if self.workers == 0 && !is_postgres_url(self.database.url()) {
            return Err(ConfigError(
                "--workers 0 (RAILWEAR_WORKERS) is an API-only node: it needs a PostgreSQL \
                 --db shared with `railwear worker` processes (on SQLite nothing would run \
                 the jobs)"
                    .to_string(),
            ));
        }
        for origin in &self.api.cors_origins {
            if !is_origin(origin) {
                return Err(ConfigError(format!(
                    "--cors-origin (RAILWEAR_CORS_ORIGINS) must be origins like \
                     https://dash.example.org or http://127.0.0.1:3000 (http or https, a host, \
                     an optional port, no path, no wildcard); got {origin:?}"
                )));
            }
        }
        if self.api.protect_reads && self.api.api_token.is_none() {
            return Err(ConfigError(
                "--protect-reads (RAILWEAR_PROTECT_READS) needs --api-token \
                 (RAILWEAR_API_TOKEN): there would be no token to read with"
                    .to_string(),
            ));
        }
        Ok(())
    }
}

/// `railwear worker`: claims and computes jobs of a shared PostgreSQL store, with no API.
/// Run any number of these, on any machines, beside one or more `railwear serve` nodes on the
/// same database; SIGTERM hands the running jobs back, and a worker that dies is recovered
/// by lease expiry on another.
#[derive(clap::Args, Debug, Clone)]
pub struct WorkerArgs {
    /// Jobs computed at once by this process (1 to 64); also the bound on its blocking CPU
    /// threads.
    #[arg(long, env = "RAILWEAR_CONCURRENCY", default_value_t = 1,
          value_parser = clap::value_parser!(u32).range(1..=64))]
    pub concurrency: u32,
    /// Serve `GET /healthz`, `/readyz` and `/metrics` on this address (no API); unset: no
    /// listener at all.
    #[arg(long, env = "RAILWEAR_HEALTH_BIND", value_name = "ADDR")]
    pub health_bind: Option<SocketAddr>,
    /// The store (a PostgreSQL URL: the one the API nodes use).
    #[command(flatten)]
    pub database: DatabaseArgs,
    /// The queue's timing.
    #[command(flatten)]
    pub queue: QueueArgs,
    /// Caches.
    #[command(flatten)]
    pub caches: CacheArgs,
    /// Logging.
    #[command(flatten)]
    pub logs: LogArgs,
}

impl WorkerArgs {
    /// Checks what clap cannot: a worker needs a PostgreSQL store (an SQLite file belongs to
    /// the one `serve` process that opened it).
    pub fn validate(&self) -> Result<(), ConfigError> {
        if !self.database.url.as_deref().is_some_and(is_postgres_url) {
            return Err(ConfigError(
                "--db (RAILWEAR_DB) of `railwear worker` must be a PostgreSQL URL \
                 (postgres://USER:PASSWORD@HOST:PORT/DB) shared with the API nodes; with an \
                 SQLite file, run `railwear serve --workers N` instead"
                    .to_string(),
            ));
        }
        Ok(())
    }

    /// The settings of the shared service core for this worker (the API's settings keep
    /// their defaults and are not used).
    pub fn serve_args(&self) -> ServeArgs {
        ServeArgs {
            workers: self.concurrency,
            metrics_bind: self.health_bind,
            database: self.database.clone(),
            queue: self.queue.clone(),
            caches: self.caches.clone(),
            logs: self.logs.clone(),
            ..defaults()
        }
    }
}
