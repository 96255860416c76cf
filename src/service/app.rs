//! The composition root: the shared state every handler and worker sees, and the router —
//! the API's resources ([`super::routes`]) and the dashboard ([`super::dashboard`]) merged
//! under one set of middleware. Nothing else mounts routes.
//!
//! Middleware, outermost first (each applied to every route, the dashboard's and the
//! fallback included): request metrics ([`super::metrics::track_http`], which sees the
//! matched route and the final status), tracing, the bearer-token check
//! ([`super::auth::require_token`]), the problem+json rewrite, the request timeout
//! (`--request-timeout-secs`, 408) and the body limit (`--body-limit`, 413).

use std::sync::Arc;
use std::sync::atomic::AtomicUsize;
use std::time::Duration;

use axum::Router;
use axum::http::StatusCode;
use axum::middleware::{from_fn_with_state, map_response};
use axum::routing::get;
use tokio::sync::Semaphore;
use tokio_util::sync::CancellationToken;
use tower_http::timeout::TimeoutLayer;
use tower_http::trace::TraceLayer;

use super::admission::{Admission, AdmissionError};
use super::auth::Auth;
use super::config::ServeArgs;
use super::error::{ApiError, ensure_problem};
use super::events::EventHub;
use super::metrics::Metrics;
use super::ratelimit::ClientLimits;
use super::reports::Reports;
use super::store::Store;
use crate::engine::context::ContextCache;

/// Everything a handler or worker needs (cheap to clone).
#[derive(Clone)]
pub struct AppState {
    /// The job store.
    pub store: Store,
    /// Change notifications.
    pub hub: EventHub,
    /// Settings.
    pub config: Arc<ServeArgs>,
    /// CPU permits of the job workers (`--workers`, at least one): job iterations and engine
    /// builds only; computation on request runs on [`Self::admission`].
    pub cpu: Arc<Semaphore>,
    /// The on-demand compute pool and its admission rule (receptance, decay, study results).
    pub admission: Arc<Admission>,
    /// Per-client rate limits of the costly routes.
    pub limits: Arc<ClientLimits>,
    /// Cancelled when the service shuts down.
    pub shutdown: CancellationToken,
    /// Worker loops running now.
    pub workers_alive: Arc<AtomicUsize>,
    /// Track contexts (FE model + modal basis) shared by jobs and receptance reports.
    pub contexts: Arc<ContextCache>,
    /// Computed reports (receptances, initial spectra), typed.
    pub reports: Arc<Reports>,
    /// Prometheus metrics.
    pub metrics: Arc<Metrics>,
    /// The bearer-token check.
    pub auth: Arc<Auth>,
}

impl AppState {
    /// The state of a service with settings `config` on `store`.
    pub fn new(
        store: Store,
        config: ServeArgs,
        shutdown: CancellationToken,
    ) -> Result<Self, AdmissionError> {
        let metrics = Arc::new(Metrics::new());
        let admission = Admission::new(config.admission.params(config.workers), metrics.clone())?;
        Ok(Self {
            store,
            hub: EventHub::new(),
            cpu: Arc::new(Semaphore::new(config.workers.max(1) as usize)),
            admission: Arc::new(admission),
            limits: Arc::new(ClientLimits::new(
                config.admission.rate_limit_burst,
                config.admission.rate_limit_per_minute,
            )),
            auth: Arc::new(Auth::from_config(&config)),
            contexts: Arc::new(ContextCache::new(
                config.caches.track_cache_entries as usize,
            )),
            reports: Arc::new(Reports::new(config.caches.report_cache_entries as usize)),
            config: Arc::new(config),
            shutdown,
            workers_alive: Arc::new(AtomicUsize::new(0)),
            metrics,
        })
    }
}

/// Every route of the service, with metrics, tracing, authentication, the request timeout,
/// the body limit and the problem+json catch-all. `GET /metrics` is here unless
/// `--metrics-bind` moves it to [`metrics_router`].
pub fn router(state: AppState) -> Router {
    let timeout = Duration::from_secs(state.config.api.request_timeout_secs.max(1));
    let limit = state.config.api.body_limit;
    let metrics_here = state.config.metrics_bind.is_none();
    let mut app = Router::new();
    if metrics_here {
        app = app.route("/metrics", get(super::metrics::metrics_handler));
    }
    app.merge(super::routes::routes(&state))
        .merge(super::dashboard::routes())
        .fallback(|| async { ApiError::NotFound("route".to_string()) })
        .layer(axum::extract::DefaultBodyLimit::max(limit))
        .layer(TimeoutLayer::with_status_code(
            StatusCode::REQUEST_TIMEOUT,
            timeout,
        ))
        .layer(map_response(ensure_problem))
        .layer(from_fn_with_state(
            state.clone(),
            super::auth::require_token,
        ))
        .layer(TraceLayer::new_for_http())
        .layer(from_fn_with_state(
            state.clone(),
            super::metrics::track_http,
        ))
        .with_state(state)
}

/// The health port of `railwear worker --health-bind`: `/healthz`, `/readyz` (the store
/// answers and every worker loop runs) and `/metrics`, without authentication.
pub fn health_router(state: AppState) -> Router {
    side_router(state, true)
}

/// The separate metrics listener of `--metrics-bind`: `GET /metrics` only, without
/// authentication (bind it to an address only the scraper reaches), counted in the request
/// metrics like the main listener.
pub fn metrics_router(state: AppState) -> Router {
    side_router(state, false)
}

/// `/metrics`, with the probes if `probes`, counted in the request metrics.
fn side_router(state: AppState, probes: bool) -> Router {
    let mut app = Router::new().route("/metrics", get(super::metrics::metrics_handler));
    if probes {
        app = app.merge(super::routes::health::probes());
    }
    app.fallback(|| async { ApiError::NotFound("route".to_string()) })
        .layer(map_response(ensure_problem))
        .layer(from_fn_with_state(
            state.clone(),
            super::metrics::track_http,
        ))
        .with_state(state)
}
