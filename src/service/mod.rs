//! `railwear serve`: the HTTP job service. A durable SQLite queue of evolution jobs, workers
//! that run them on blocking threads and store every iteration exactly once, and a REST API
//! under `/v1` (problem+json errors, SSE progress, spectra matrices) described by
//! `api/openapi.yaml`.
//!
//! Depends on [`crate::engine`] and [`crate::physics`]; nothing depends on it.
//!
//! Layout: [`app`] (the composition root: state and router), [`config`] (flags and
//! environment), [`store`] (domain types and errors; the SQLite implementation), [`queue`]
//! (claim, heartbeat, fence, reap), [`worker`] (engine on blocking threads), [`events`]
//! (change notifications), [`routes`] (one module per resource), [`dashboard`] (pages and
//! charts), [`reports`] (typed caches of computed receptances and spectra), [`extract`]
//! (typed ids, pagination, problem+json extractors), [`error`] (problem+json), [`auth`]
//! (bearer token), [`metrics`] (Prometheus).

pub mod app;
pub mod auth;
pub mod config;
pub mod dashboard;
pub mod error;
pub mod events;
pub mod extract;
pub mod metrics;
pub mod queue;
pub mod reports;
pub mod routes;
pub mod store;
pub mod study_results;
pub mod worker;

use std::net::SocketAddr;
use std::process::ExitCode;
use std::sync::Arc;
use std::time::Duration;

use tokio::net::TcpListener;
use tokio_util::sync::CancellationToken;
use tokio_util::task::TaskTracker;

pub use app::AppState;
use config::{ConfigError, LogFormat, ServeArgs};
use metrics::Metrics;
use store::{Store, StoreError};

/// Why the service could not start.
#[derive(Debug, thiserror::Error)]
pub enum LaunchError {
    /// The settings are inconsistent.
    #[error(transparent)]
    Config(#[from] ConfigError),
    /// The store could not be opened or migrated.
    #[error(transparent)]
    Store(#[from] StoreError),
    /// Listening failed.
    #[error("cannot listen: {0}")]
    Io(#[from] std::io::Error),
}

/// A running service.
pub struct Service {
    addr: SocketAddr,
    metrics_addr: Option<SocketAddr>,
    tracker: TaskTracker,
    store: Store,
    metrics: Arc<Metrics>,
}

impl Service {
    /// The address the API listens on.
    pub fn addr(&self) -> SocketAddr {
        self.addr
    }

    /// The address of the separate metrics listener (`--metrics-bind`), if any.
    pub fn metrics_addr(&self) -> Option<SocketAddr> {
        self.metrics_addr
    }

    /// The metrics (tests read counters directly).
    pub fn metrics(&self) -> &Metrics {
        &self.metrics
    }

    /// The store (tests inspect it).
    pub fn store(&self) -> &Store {
        &self.store
    }

    /// Waits until the server, the workers and the reaper have stopped (after the shutdown
    /// token is cancelled), then closes the store.
    pub async fn wait(self) {
        self.tracker.wait().await;
        self.store.close().await;
    }
}

/// Starts the service on `listener`: checks the settings, opens and migrates the store,
/// re-queues expired leases, starts `--workers` workers, the reaper, the HTTP server and, with
/// `--metrics-bind`, the metrics listener. Everything stops when `shutdown` is cancelled:
/// workers stop claiming and hand back their job after the running iteration, SSE streams
/// end, the servers drain.
pub async fn launch(
    listener: TcpListener,
    config: ServeArgs,
    shutdown: CancellationToken,
) -> Result<Service, LaunchError> {
    config.validate()?;
    let addr = listener.local_addr()?;
    let metrics_listener = match config.metrics_bind {
        Some(a) => Some(TcpListener::bind(a).await?),
        None => None,
    };
    let metrics_addr = metrics_listener
        .as_ref()
        .map(TcpListener::local_addr)
        .transpose()?;
    let store = Store::open(&config).await?;
    let state = AppState::new(store.clone(), config, shutdown.clone());
    let metrics = state.metrics.clone();
    let tracker = TaskTracker::new();
    tracker.spawn(worker::reaper_loop(state.clone()));
    for i in 0..state.config.workers {
        tracker.spawn(worker::worker_loop(state.clone(), i));
    }
    if let Some(ml) = metrics_listener {
        let app = app::metrics_router(state.clone());
        tracker.spawn(serve(ml, app, shutdown.clone(), "metrics server"));
    }
    let app = app::router(state);
    tracker.spawn(serve(listener, app, shutdown.clone(), "server"));
    tracker.close();
    tracing::info!(%addr, metrics = ?metrics_addr, "railwear service listening");
    Ok(Service {
        addr,
        metrics_addr,
        tracker,
        store,
        metrics,
    })
}

/// Serves `app` on `listener` until `shutdown`, then drains.
async fn serve(
    listener: TcpListener,
    app: axum::Router,
    shutdown: CancellationToken,
    what: &'static str,
) {
    let served = axum::serve(listener, app)
        .with_graceful_shutdown(shutdown.cancelled_owned())
        .await;
    if let Err(e) = served {
        tracing::error!(error = %e, "{what} failed");
    }
}

async fn wait_for_signal() {
    let ctrl_c = async {
        if let Err(e) = tokio::signal::ctrl_c().await {
            tracing::error!(error = %e, "cannot listen for Ctrl-C");
            std::future::pending::<()>().await;
        }
    };
    #[cfg(unix)]
    let term = async {
        match tokio::signal::unix::signal(tokio::signal::unix::SignalKind::terminate()) {
            Ok(mut s) => {
                s.recv().await;
            }
            Err(e) => {
                tracing::error!(error = %e, "cannot listen for SIGTERM");
                std::future::pending::<()>().await;
            }
        }
    };
    #[cfg(not(unix))]
    let term = std::future::pending::<()>();
    tokio::select! {
        _ = ctrl_c => {}
        _ = term => {}
    }
}

/// A line on stderr outside the log filter (start-up address, fatal errors): `railwear: …`
/// as text, or with `--log-format json` an object shaped like the log lines
/// (`timestamp`, `level`, `fields.message`, `target`), so that every line stays JSON.
fn announce(format: LogFormat, level: &str, message: &str) {
    match format {
        LogFormat::Text => eprintln!("railwear: {message}"),
        LogFormat::Json => {
            let line = serde_json::json!({
                "timestamp": store::rfc3339(store::now_ms()),
                "level": level,
                "fields": { "message": format!("railwear: {message}") },
                "target": "railwear",
            });
            eprintln!("{line}");
        }
    }
}

/// Installs the global log subscriber: `--log` filter, `--log-format` lines on stderr. JSON
/// lines carry the current span's fields (`span`) and every enclosing span (`spans`), so a
/// line inside a job iteration names its `job_id`, `attempt` and `iteration`.
fn init_logs(args: &ServeArgs) {
    let filter = tracing_subscriber::EnvFilter::try_new(&args.log)
        .unwrap_or_else(|_| tracing_subscriber::EnvFilter::new("info"));
    let builder = tracing_subscriber::fmt()
        .with_env_filter(filter)
        .with_writer(std::io::stderr);
    let _ = match args.log_format {
        LogFormat::Text => builder.try_init(),
        LogFormat::Json => builder
            .json()
            .with_current_span(true)
            .with_span_list(true)
            .try_init(),
    };
}

/// `railwear serve`: runs until SIGTERM or Ctrl-C, then shuts down within `--grace-secs`.
/// Prints `railwear: listening on http://ADDR` on stderr once the API is up (as a JSON
/// object's `fields.message` with `--log-format json`). Inconsistent settings exit with
/// status 2 before anything starts.
pub fn run(args: ServeArgs) -> ExitCode {
    let format = args.log_format;
    if let Err(e) = args.validate() {
        announce(format, "ERROR", &e.to_string());
        return ExitCode::from(2);
    }
    init_logs(&args);
    let runtime = match tokio::runtime::Builder::new_multi_thread()
        .enable_all()
        .max_blocking_threads(args.workers as usize + 8)
        .build()
    {
        Ok(r) => r,
        Err(e) => {
            announce(
                format,
                "ERROR",
                &format!("cannot start the async runtime: {e}"),
            );
            return ExitCode::FAILURE;
        }
    };
    let grace = Duration::from_secs(args.grace_secs);
    let code = runtime.block_on(async move {
        let listener = match TcpListener::bind(args.bind).await {
            Ok(l) => l,
            Err(e) => {
                announce(
                    format,
                    "ERROR",
                    &format!("cannot listen on {}: {e}", args.bind),
                );
                return ExitCode::FAILURE;
            }
        };
        let shutdown = CancellationToken::new();
        let service = match launch(listener, args, shutdown.clone()).await {
            Ok(s) => s,
            Err(e) => {
                announce(format, "ERROR", &e.to_string());
                return ExitCode::FAILURE;
            }
        };
        if let Some(m) = service.metrics_addr() {
            announce(format, "INFO", &format!("metrics on http://{m}/metrics"));
        }
        announce(
            format,
            "INFO",
            &format!("listening on http://{}", service.addr()),
        );
        wait_for_signal().await;
        tracing::info!(grace_s = grace.as_secs(), "shutting down");
        shutdown.cancel();
        match tokio::time::timeout(grace, service.wait()).await {
            Ok(()) => {
                tracing::info!("stopped cleanly");
                ExitCode::SUCCESS
            }
            Err(_) => {
                tracing::warn!(
                    "grace period over; exiting with work in flight (leases will expire)"
                );
                ExitCode::from(3)
            }
        }
    });
    runtime.shutdown_background();
    code
}
