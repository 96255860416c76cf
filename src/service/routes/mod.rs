//! The HTTP API: one module per resource, merged in [`router`]. Every error body is
//! problem+json, including axum's own rejections (wrapped extractors plus a catch-all
//! response middleware).

use std::time::Duration;

use axum::Router;
use axum::extract::{FromRequestParts, Path, Query};
use axum::http::StatusCode;
use axum::http::request::Parts;
use axum::middleware::map_response;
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

/// Every route of the service, with tracing, the request timeout, the body limit and the
/// problem+json catch-all.
pub fn router(state: AppState) -> Router {
    let timeout = Duration::from_secs(state.config.request_timeout_secs.max(1));
    let limit = state.config.body_limit;
    Router::new()
        .merge(jobs::routes())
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
        .layer(TraceLayer::new_for_http())
        .with_state(state)
}
