//! The HTTP API: one module per resource, merged in [`router`]. Every error body is
//! problem+json, including axum's own rejections (wrapped extractors plus a catch-all
//! response middleware).
//!
//! Middleware, outermost first (each applied to every route, the dashboard's and the
//! fallback included): request metrics ([`crate::service::metrics::track_http`], which sees
//! the matched route and the final status), tracing, the bearer-token check
//! ([`crate::service::auth::require_token`]), the problem+json rewrite, the request timeout
//! (`--request-timeout-secs`, 408) and the body limit (`--body-limit`, 413).

use std::time::Duration;

use axum::Router;
use axum::extract::{FromRequestParts, Path, Query};
use axum::http::StatusCode;
use axum::http::request::Parts;
use axum::middleware::{from_fn_with_state, map_response};
use axum::routing::get;
use serde::de::DeserializeOwned;
use tower_http::timeout::TimeoutLayer;
use tower_http::trace::TraceLayer;

use super::AppState;
use super::error::{ApiError, ensure_problem};

pub mod events;
pub mod health;
pub mod iterations;
pub mod jobs;
pub mod receptance;
pub mod reference;
pub mod spectra;

/// `Query<T>` with problem+json rejections (400).
pub struct ApiQuery<T>(pub T);

impl<T: DeserializeOwned + Send, S: Send + Sync> FromRequestParts<S> for ApiQuery<T> {
    type Rejection = ApiError;

    async fn from_request_parts(parts: &mut Parts, state: &S) -> Result<Self, Self::Rejection> {
        let Query(v) = Query::<T>::from_request_parts(parts, state).await?;
        Ok(ApiQuery(v))
    }
}

/// `Path<T>` with problem+json rejections (400).
pub struct ApiPath<T>(pub T);

impl<T: DeserializeOwned + Send, S: Send + Sync> FromRequestParts<S> for ApiPath<T> {
    type Rejection = ApiError;

    async fn from_request_parts(parts: &mut Parts, state: &S) -> Result<Self, Self::Rejection> {
        let Path(v) = Path::<T>::from_request_parts(parts, state).await?;
        Ok(ApiPath(v))
    }
}

/// Every route of the service, with metrics, tracing, authentication, the request timeout,
/// the body limit and the problem+json catch-all. `GET /metrics` is here unless
/// `--metrics-bind` moves it to [`metrics_router`].
pub fn router(state: AppState) -> Router {
    let timeout = Duration::from_secs(state.config.request_timeout_secs.max(1));
    let limit = state.config.body_limit;
    let metrics_here = state.config.metrics_bind.is_none();
    let mut app = Router::new();
    if metrics_here {
        app = app.route("/metrics", get(crate::service::metrics::metrics_handler));
    }
    app.merge(jobs::routes())
        .merge(events::routes())
        .merge(iterations::routes())
        .merge(spectra::routes())
        .merge(receptance::routes())
        .merge(reference::routes())
        .merge(health::routes())
        .merge(crate::service::dashboard::routes())
        .fallback(|| async { ApiError::NotFound("route".to_string()) })
        .layer(axum::extract::DefaultBodyLimit::max(limit))
        .layer(TimeoutLayer::with_status_code(
            StatusCode::REQUEST_TIMEOUT,
            timeout,
        ))
        .layer(map_response(ensure_problem))
        .layer(from_fn_with_state(
            state.clone(),
            crate::service::auth::require_token,
        ))
        .layer(TraceLayer::new_for_http())
        .layer(from_fn_with_state(
            state.clone(),
            crate::service::metrics::track_http,
        ))
        .with_state(state)
}

/// The separate metrics listener of `--metrics-bind`: `GET /metrics` only, without
/// authentication (bind it to an address only the scraper reaches), counted in the request
/// metrics like the main listener.
pub fn metrics_router(state: AppState) -> Router {
    Router::new()
        .route("/metrics", get(crate::service::metrics::metrics_handler))
        .fallback(|| async { ApiError::NotFound("route".to_string()) })
        .layer(map_response(ensure_problem))
        .layer(from_fn_with_state(
            state.clone(),
            crate::service::metrics::track_http,
        ))
        .with_state(state)
}
