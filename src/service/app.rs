//! The composition root: the router of the shared state ([`super::state::AppState`]) —
//! the API's resources ([`super::routes`]) and the dashboard ([`super::dashboard`]) merged
//! under one set of middleware. Nothing else mounts routes.
//!
//! Middleware, outermost first (each applied to every route, the dashboard's and the
//! fallback included): request metrics ([`super::middleware::track_http`], which sees the
//! matched route and the final status), tracing, the bearer-token check
//! ([`super::middleware::require_token`]), the problem+json rewrite, the request timeout
//! (`--request-timeout-secs`, 408) and the body limit (`--body-limit`, 413).

use std::time::Duration;

use axum::Router;
use axum::http::StatusCode;
use axum::middleware::{from_fn_with_state, map_response};
use axum::routing::get;
use tower_http::timeout::TimeoutLayer;
use tower_http::trace::TraceLayer;

use super::error::{ApiError, ensure_problem};
use super::state::AppState;

/// Every route of the service, with metrics, tracing, authentication, the request timeout,
/// the body limit and the problem+json catch-all. `GET /metrics` is here unless
/// `--metrics-bind` moves it to [`metrics_router`].
pub fn router(state: AppState) -> Router {
    let timeout = Duration::from_secs(state.config.api.request_timeout_secs.max(1));
    let limit = state.config.api.body_limit;
    let metrics_here = state.config.metrics_bind.is_none();
    let mut app = Router::new();
    if metrics_here {
        app = app.route("/metrics", get(super::middleware::metrics_handler));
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
            super::middleware::require_token,
        ))
        .layer(TraceLayer::new_for_http())
        .layer(from_fn_with_state(
            state.clone(),
            super::middleware::track_http,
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
    let mut app = Router::new().route("/metrics", get(super::middleware::metrics_handler));
    if probes {
        app = app.merge(super::routes::health::probes());
    }
    app.fallback(|| async { ApiError::NotFound("route".to_string()) })
        .layer(map_response(ensure_problem))
        .layer(from_fn_with_state(
            state.clone(),
            super::middleware::track_http,
        ))
        .with_state(state)
}
