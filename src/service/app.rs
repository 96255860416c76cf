//! The composition root: the router of the shared state ([`super::state::AppState`]) —
//! the API's resources ([`super::routes`]) and the dashboard ([`super::dashboard`]) merged
//! under one set of middleware. Nothing else mounts routes.
//!
//! Middleware, outermost first (each applied to every route, the dashboard's and the
//! fallback included): request metrics ([`super::middleware::track_http`], which sees the
//! matched route and the final status), tracing, the bearer-token check
//! ([`super::middleware::require_token`]), the problem+json rewrite, the request timeout
//! (`--request-timeout-secs`, 408) and the body limit (`--body-limit`, 413). With
//! `--cors-origin`, CORS sits between the metrics and the tracing: it answers the preflights of
//! the allowed origins before the token check (a preflight carries no token), marks their
//! responses (401s included), and any other origin's response carries no CORS header at all.

use std::time::Duration;

use axum::Router;
use axum::extract::Request;
use axum::http::{HeaderName, HeaderValue, Method, StatusCode, header};
use axum::middleware::{Next, from_fn, from_fn_with_state, map_response};
use axum::response::Response;
use axum::routing::get;
use tower_http::cors::{AllowOrigin, CorsLayer};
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
    let mut app = app
        .merge(super::routes::routes(&state))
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
        .layer(TraceLayer::new_for_http());
    if let Some((cors, allowed)) = cors(&state.config.api.cors_origins) {
        app = app
            .layer(cors)
            .layer(from_fn(move |req: Request, next: Next| {
                let allowed = allowed.clone();
                async move { only_allowed_origins(&allowed, req, next).await }
            }));
    }
    app.layer(from_fn_with_state(
        state.clone(),
        super::middleware::track_http,
    ))
    .with_state(state)
}

/// The CORS layer of `--cors-origin` with the origins it allows (`None` without any: no CORS).
/// Preflights may ask for the API's methods and the headers the dashboard sends (the token,
/// JSON bodies, the event stream's resume id); scripts may read `Retry-After` and `Location`.
fn cors(origins: &[String]) -> Option<(CorsLayer, std::sync::Arc<Vec<HeaderValue>>)> {
    let allowed: Vec<HeaderValue> = origins
        .iter()
        .filter_map(|o| HeaderValue::from_str(o).ok())
        .collect();
    if allowed.is_empty() {
        return None;
    }
    let layer = CorsLayer::new()
        .allow_origin(AllowOrigin::list(allowed.clone()))
        .allow_methods([
            Method::GET,
            Method::HEAD,
            Method::POST,
            Method::PUT,
            Method::PATCH,
            Method::DELETE,
        ])
        .allow_headers([
            header::AUTHORIZATION,
            header::CONTENT_TYPE,
            header::ACCEPT,
            HeaderName::from_static("last-event-id"),
            HeaderName::from_static("idempotency-key"),
        ])
        .expose_headers([header::RETRY_AFTER, header::LOCATION])
        .max_age(Duration::from_secs(600));
    Some((layer, std::sync::Arc::new(allowed)))
}

/// Middleware outside the CORS layer: the response to a request from an origin that is not
/// allowed (or from none) carries no `Access-Control-*` header. tower-http's layer leaves out
/// only `Access-Control-Allow-Origin` there and still lists the methods and headers on a
/// preflight; the browser refuses either way, but nothing about the API's CORS rules is told
/// to an origin that may not use them.
async fn only_allowed_origins(allowed: &[HeaderValue], req: Request, next: Next) -> Response {
    let ok = req
        .headers()
        .get(header::ORIGIN)
        .is_some_and(|o| allowed.contains(o));
    let mut response = next.run(req).await;
    if !ok {
        let names: Vec<HeaderName> = response
            .headers()
            .keys()
            .filter(|k| k.as_str().starts_with("access-control-"))
            .cloned()
            .collect();
        for name in names {
            response.headers_mut().remove(name);
        }
    }
    response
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
