//! The middleware and the `/metrics` handler: what runs on the shared state
//! ([`super::state::AppState`]) around the routes — request metrics, the bearer-token check
//! and the per-client limit of the costly routes. The types they apply (the metrics registry,
//! the token check, the client limits) live in their own modules and know nothing of the
//! state.

use std::net::{IpAddr, Ipv4Addr, SocketAddr};
use std::time::Instant;

use axum::extract::{ConnectInfo, MatchedPath, Request, State};
use axum::http::{HeaderValue, Method, header};
use axum::middleware::Next;
use axum::response::{IntoResponse, Response};

use super::error::ApiError;
use super::metrics::{HttpLabels, Refusal};
use super::state::AppState;

/// `GET /metrics`.
pub async fn metrics_handler(State(state): State<AppState>) -> Result<Response, ApiError> {
    let counts = state
        .store
        .job_counts()
        .await
        .map_err(|e| ApiError::Unavailable(format!("store unreachable: {e}")))?;
    let body = state
        .metrics
        .encode_with(&counts)
        .map_err(|e| ApiError::Internal(format!("encode metrics: {e}")))?;
    Ok((
        [(
            header::CONTENT_TYPE,
            HeaderValue::from_static(prometheus_client::encoding::prometheus_text::CONTENT_TYPE),
        )],
        body,
    )
        .into_response())
}

/// The `method` label: a standard method's name, otherwise `other` (bounded cardinality).
fn method_label(m: &Method) -> &'static str {
    match *m {
        Method::GET => "GET",
        Method::POST => "POST",
        Method::PUT => "PUT",
        Method::PATCH => "PATCH",
        Method::DELETE => "DELETE",
        Method::HEAD => "HEAD",
        Method::OPTIONS => "OPTIONS",
        Method::TRACE => "TRACE",
        Method::CONNECT => "CONNECT",
        _ => "other",
    }
}

/// Middleware: counts every request and times it until its response head, labelled by method,
/// matched route (`unmatched` for the fallback) and final status. Installed outermost so the
/// status is the one the client sees (after the auth check, the timeout and the problem+json
/// rewrite). Streams (SSE) are timed until their head only.
pub async fn track_http(State(state): State<AppState>, req: Request, next: Next) -> Response {
    let start = Instant::now();
    let method = method_label(req.method());
    let route = req
        .extensions()
        .get::<MatchedPath>()
        .map(|p| p.as_str().to_string())
        .unwrap_or_else(|| "unmatched".to_string());
    let response = next.run(req).await;
    if let Some(reason) = response.extensions().get::<Refusal>() {
        state.metrics.refused(*reason);
    }
    let labels = HttpLabels {
        method,
        route,
        status: response.status().as_u16(),
    };
    state
        .metrics
        .observe_http(labels, start.elapsed().as_secs_f64());
    response
}
/// Middleware of the costly routes: refuses a client over its rate with 429 and
/// `Retry-After`. A request with the service's token passes unlimited; one without a known
/// peer address (never on a real socket) is limited as `0.0.0.0`.
pub async fn limit_costly(State(state): State<AppState>, req: Request, next: Next) -> Response {
    if state.auth.trusted(req.headers()) {
        return next.run(req).await;
    }
    let addr = req
        .extensions()
        .get::<ConnectInfo<SocketAddr>>()
        .map_or(IpAddr::V4(Ipv4Addr::UNSPECIFIED), |c| c.0.ip());
    match state.limits.check(addr) {
        Ok(()) => next.run(req).await,
        Err(retry_after_secs) => ApiError::TooManyRequests {
            message: format!(
                "this client sent more costly requests (receptance, decay, charts, study \
                 results) than its limit of {} at once and {} a minute; retry in \
                 {retry_after_secs} s",
                state.config.admission.rate_limit_burst,
                state.config.admission.rate_limit_per_minute
            ),
            retry_after_secs,
            reason: Refusal::RateLimit,
        }
        .into_response(),
    }
}

/// Middleware: answers 401 problem+json when the request needs the token and does not carry
/// it; otherwise passes it on.
pub async fn require_token(State(state): State<AppState>, req: Request, next: Next) -> Response {
    let auth = &state.auth;
    if auth.required(req.method(), req.uri().path()) && !auth.accepts(req.headers()) {
        let detail = if req.headers().contains_key(header::AUTHORIZATION) {
            "the bearer token is not valid for this service"
        } else {
            "this request needs an Authorization: Bearer token"
        };
        return ApiError::Unauthorized(detail.to_string()).into_response();
    }
    next.run(req).await
}
