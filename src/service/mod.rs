//! `railwear serve`: the HTTP job service. A durable SQLite queue of evolution jobs, workers
//! that run them on blocking threads and store every iteration exactly once, and a REST API
//! under `/v1` (problem+json errors, SSE progress, spectra matrices) described by
//! `api/openapi.yaml`.
//!
//! Depends on [`crate::engine`] and [`crate::physics`]; nothing depends on it.
//!
//! Layout: [`config`] (flags and environment), [`store`] (pools, migrations, API queries),
//! [`queue`] (claim, heartbeat, fence, reap), [`worker`] (engine on blocking threads),
//! [`events`] (change notifications), [`routes`] (one module per resource), [`error`]
//! (problem+json).

pub mod config;
pub mod dashboard;
pub mod error;
pub mod events;
pub mod queue;
pub mod routes;
pub mod store;
pub mod worker;

use std::collections::HashMap;
use std::net::SocketAddr;
use std::process::ExitCode;
use std::sync::atomic::AtomicUsize;
use std::sync::{Arc, Mutex};
use std::time::Duration;

use tokio::net::TcpListener;
use tokio::sync::Semaphore;
use tokio_util::sync::CancellationToken;
use tokio_util::task::TaskTracker;

use config::ServeArgs;
use events::EventHub;
use store::{Store, StoreError};

/// Everything a handler or worker needs (cheap to clone).
#[derive(Clone)]
pub struct AppState {
    /// The job store.
    pub store: Store,
    /// Change notifications.
    pub hub: EventHub,
    /// Settings.
    pub config: Arc<ServeArgs>,
    /// CPU permits (`--workers`) shared by job iterations and receptance requests.
    pub cpu: Arc<Semaphore>,
    /// Cancelled when the service shuts down.
    pub shutdown: CancellationToken,
    /// Worker loops running now.
    pub workers_alive: Arc<AtomicUsize>,
    /// Receptance reports (JSON) by request.
    pub receptance_cache: Arc<Mutex<HashMap<String, Arc<str>>>>,
}

/// Why the service could not start.
#[derive(Debug, thiserror::Error)]
pub enum LaunchError {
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
    tracker: TaskTracker,
    store: Store,
}

impl Service {
    /// The address the API listens on.
    pub fn addr(&self) -> SocketAddr {
        self.addr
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

/// Starts the service on `listener`: opens and migrates the store, re-queues expired leases,
/// starts `--workers` workers, the reaper and the HTTP server. Everything stops when
/// `shutdown` is cancelled: workers stop claiming and hand back their job after the running
/// iteration, SSE streams end, the server drains.
pub async fn launch(
    listener: TcpListener,
    config: ServeArgs,
    shutdown: CancellationToken,
) -> Result<Service, LaunchError> {
    let addr = listener.local_addr()?;
    let store = Store::open(&config).await?;
    let state = AppState {
        store: store.clone(),
        hub: EventHub::new(),
        cpu: Arc::new(Semaphore::new(config.workers as usize)),
        config: Arc::new(config),
        shutdown: shutdown.clone(),
        workers_alive: Arc::new(AtomicUsize::new(0)),
        receptance_cache: Arc::new(Mutex::new(HashMap::new())),
    };
    let tracker = TaskTracker::new();
    tracker.spawn(worker::reaper_loop(state.clone()));
    for i in 0..state.config.workers {
        tracker.spawn(worker::worker_loop(state.clone(), i));
    }
    let app = routes::router(state);
    let token = shutdown.clone();
    tracker.spawn(async move {
        let served = axum::serve(listener, app)
            .with_graceful_shutdown(token.cancelled_owned())
            .await;
        if let Err(e) = served {
            tracing::error!(error = %e, "server failed");
        }
    });
    tracker.close();
    tracing::info!(%addr, "railwear service listening");
    Ok(Service {
        addr,
        tracker,
        store,
    })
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

/// `railwear serve`: runs until SIGTERM or Ctrl-C, then shuts down within `--grace-secs`.
/// Prints `railwear: listening on http://ADDR` on stderr once the API is up.
pub fn run(args: ServeArgs) -> ExitCode {
    let filter = tracing_subscriber::EnvFilter::try_new(&args.log)
        .unwrap_or_else(|_| tracing_subscriber::EnvFilter::new("info"));
    let _ = tracing_subscriber::fmt()
        .with_env_filter(filter)
        .with_writer(std::io::stderr)
        .try_init();
    let runtime = match tokio::runtime::Builder::new_multi_thread()
        .enable_all()
        .max_blocking_threads(args.workers as usize + 8)
        .build()
    {
        Ok(r) => r,
        Err(e) => {
            eprintln!("railwear: cannot start the async runtime: {e}");
            return ExitCode::FAILURE;
        }
    };
    let grace = Duration::from_secs(args.grace_secs);
    let code = runtime.block_on(async move {
        let listener = match TcpListener::bind(args.bind).await {
            Ok(l) => l,
            Err(e) => {
                eprintln!("railwear: cannot listen on {}: {e}", args.bind);
                return ExitCode::FAILURE;
            }
        };
        let shutdown = CancellationToken::new();
        let service = match launch(listener, args, shutdown.clone()).await {
            Ok(s) => s,
            Err(e) => {
                eprintln!("railwear: {e}");
                return ExitCode::FAILURE;
            }
        };
        eprintln!("railwear: listening on http://{}", service.addr());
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
