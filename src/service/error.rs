//! The one error type at the HTTP edge, rendered as RFC 9457 `application/problem+json`.
//! Internal failures are logged with their cause and answered with a generic 500.

use axum::Json;
use axum::extract::rejection::{BytesRejection, PathRejection, QueryRejection};
use axum::http::{HeaderValue, StatusCode, header};
use axum::response::{IntoResponse, Response};
use serde::Serialize;

use super::metrics::Refusal;
use super::store::{QUEUE_FULL_RETRY_AFTER_SECS, StoreError};

/// Media type of every error body.
pub const PROBLEM_JSON: &str = "application/problem+json";

/// Why a request failed.
#[derive(Debug, thiserror::Error)]
pub enum ApiError {
    /// The body is not well-formed JSON (400).
    #[error("malformed JSON: {0}")]
    MalformedJson(String),
    /// A header, path or query parameter is invalid (400).
    #[error("{0}")]
    BadRequest(String),
    /// The body is well-formed but a field is wrong (422), with the field's JSON path.
    #[error("{field}: {message}")]
    Validation {
        /// JSON path of the field (`traffic[1].share`; empty for the whole document).
        field: String,
        /// What is wrong and what is allowed.
        message: String,
    },
    /// An uploaded file is bad (422), at a 1-based line and column.
    #[error("line {line}, column {column}: {message}")]
    BadFile {
        /// Line, 1-based.
        line: usize,
        /// Column (field), 1-based.
        column: usize,
        /// What is wrong.
        message: String,
    },
    /// The resource does not exist (404).
    #[error("{0} not found")]
    NotFound(String),
    /// The request conflicts with the resource's state (409).
    #[error("{0}")]
    Conflict(String),
    /// The body is not `application/json` (415).
    #[error("the body must be application/json (got {0})")]
    UnsupportedMediaType(String),
    /// The body exceeds the configured limit (413).
    #[error("{0}")]
    PayloadTooLarge(String),
    /// The request needs `Authorization: Bearer TOKEN` and has none or a wrong one (401,
    /// with `WWW-Authenticate: Bearer`).
    #[error("{0}")]
    Unauthorized(String),
    /// A limit of this client or of the service is reached for now (429, with `Retry-After`).
    #[error("{message}")]
    TooManyRequests {
        /// Which limit and how to proceed.
        message: String,
        /// Suggested wait before retrying, s (the `Retry-After` header).
        retry_after_secs: u64,
        /// Which limit (counted in `railwear_refusals_total`).
        reason: Refusal,
    },
    /// The on-demand compute pool is full (503, with `Retry-After`).
    #[error("{message}")]
    Busy {
        /// What is full and how to proceed.
        message: String,
        /// Suggested wait before retrying, s (the `Retry-After` header).
        retry_after_secs: u64,
    },
    /// The service cannot serve now (503).
    #[error("{0}")]
    Unavailable(String),
    /// A store failure that is not the client's doing (500, logged).
    #[error("store: {0}")]
    Store(StoreError),
    /// Any other internal failure (500, logged).
    #[error("internal: {0}")]
    Internal(String),
}

/// An RFC 9457 problem document.
#[derive(Debug, Serialize)]
pub struct Problem {
    /// A URI naming the problem type.
    #[serde(rename = "type")]
    pub kind: String,
    /// Short summary of the problem type.
    pub title: String,
    /// HTTP status code.
    pub status: u16,
    /// What went wrong in this occurrence.
    pub detail: String,
    /// For validation problems: the JSON path of the offending field.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub field: Option<String>,
    /// For a bad uploaded file: the 1-based line of the problem.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub line: Option<usize>,
    /// For a bad uploaded file: the 1-based column (field) of the problem.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub column: Option<usize>,
}

impl ApiError {
    /// The HTTP status.
    pub fn status(&self) -> StatusCode {
        match self {
            ApiError::MalformedJson(_) | ApiError::BadRequest(_) => StatusCode::BAD_REQUEST,
            ApiError::Validation { .. } | ApiError::BadFile { .. } => {
                StatusCode::UNPROCESSABLE_ENTITY
            }
            ApiError::NotFound(_) => StatusCode::NOT_FOUND,
            ApiError::Conflict(_) => StatusCode::CONFLICT,
            ApiError::UnsupportedMediaType(_) => StatusCode::UNSUPPORTED_MEDIA_TYPE,
            ApiError::PayloadTooLarge(_) => StatusCode::PAYLOAD_TOO_LARGE,
            ApiError::Unauthorized(_) => StatusCode::UNAUTHORIZED,
            ApiError::TooManyRequests { .. } => StatusCode::TOO_MANY_REQUESTS,
            ApiError::Unavailable(_) | ApiError::Busy { .. } => StatusCode::SERVICE_UNAVAILABLE,
            ApiError::Store(_) | ApiError::Internal(_) => StatusCode::INTERNAL_SERVER_ERROR,
        }
    }

    fn slug(&self) -> &'static str {
        match self {
            ApiError::MalformedJson(_) => "malformed-json",
            ApiError::BadRequest(_) => "bad-request",
            ApiError::Validation { .. } => "validation",
            ApiError::BadFile { .. } => "bad-file",
            ApiError::NotFound(_) => "not-found",
            ApiError::Conflict(_) => "conflict",
            ApiError::UnsupportedMediaType(_) => "unsupported-media-type",
            ApiError::PayloadTooLarge(_) => "payload-too-large",
            ApiError::Unauthorized(_) => "unauthorized",
            ApiError::TooManyRequests { .. } => "too-many-requests",
            ApiError::Unavailable(_) => "unavailable",
            ApiError::Busy { .. } => "busy",
            ApiError::Store(_) | ApiError::Internal(_) => "internal",
        }
    }

    /// The problem document (internal causes are not disclosed).
    pub fn problem(&self) -> Problem {
        let status = self.status();
        let detail = match self {
            ApiError::Store(_) | ApiError::Internal(_) => {
                "an internal error occurred; it has been logged".to_string()
            }
            other => other.to_string(),
        };
        let field = match self {
            ApiError::Validation { field, .. } => Some(field.clone()),
            ApiError::BadFile { line, column, .. } => Some(format!("line {line}, column {column}")),
            _ => None,
        };
        let (line, column) = match self {
            ApiError::BadFile { line, column, .. } => (Some(*line), Some(*column)),
            _ => (None, None),
        };
        Problem {
            kind: format!("urn:railwear:problem:{}", self.slug()),
            title: status.canonical_reason().unwrap_or("Error").to_string(),
            status: status.as_u16(),
            detail,
            field,
            line,
            column,
        }
    }
}

/// A problem+json response for any status (used for rejections from outside the handlers).
pub fn problem_response(status: StatusCode, slug: &str, detail: String) -> Response {
    let p = Problem {
        kind: format!("urn:railwear:problem:{slug}"),
        title: status.canonical_reason().unwrap_or("Error").to_string(),
        status: status.as_u16(),
        detail,
        field: None,
        line: None,
        column: None,
    };
    with_problem_type(status, Json(p).into_response())
}

fn with_problem_type(status: StatusCode, mut r: Response) -> Response {
    *r.status_mut() = status;
    r.headers_mut()
        .insert(header::CONTENT_TYPE, HeaderValue::from_static(PROBLEM_JSON));
    r
}

impl IntoResponse for ApiError {
    fn into_response(self) -> Response {
        if matches!(self, ApiError::Store(_) | ApiError::Internal(_)) {
            tracing::error!(error = %self, "request failed");
        }
        let status = self.status();
        let mut r = with_problem_type(status, Json(self.problem()).into_response());
        match &self {
            ApiError::Unauthorized(_) => {
                r.headers_mut().insert(
                    header::WWW_AUTHENTICATE,
                    HeaderValue::from_static("Bearer realm=\"railwear\""),
                );
            }
            ApiError::TooManyRequests {
                retry_after_secs,
                reason,
                ..
            } => {
                r.headers_mut()
                    .insert(header::RETRY_AFTER, HeaderValue::from(*retry_after_secs));
                r.extensions_mut().insert(*reason);
            }
            ApiError::Busy {
                retry_after_secs, ..
            } => {
                r.headers_mut()
                    .insert(header::RETRY_AFTER, HeaderValue::from(*retry_after_secs));
                r.extensions_mut().insert(Refusal::ComputeBusy);
            }
            _ => {}
        }
        r
    }
}

/// The store's domain errors at the edge: a missing row is 404, a conflict 409, a full queue
/// 429 with `Retry-After`; anything else is the service's fault (500, logged).
impl From<StoreError> for ApiError {
    fn from(e: StoreError) -> Self {
        match e {
            StoreError::NotFound(what) => ApiError::NotFound(what),
            StoreError::Conflict(message) => ApiError::Conflict(message),
            full @ StoreError::QueueFull { .. } => ApiError::TooManyRequests {
                message: full.to_string(),
                retry_after_secs: QUEUE_FULL_RETRY_AFTER_SECS,
                reason: Refusal::JobQueueFull,
            },
            StoreError::Database(e) if super::store::is_transient(&e) => {
                ApiError::Unavailable(format!("the database is unreachable: {e}"))
            }
            other => ApiError::Store(other),
        }
    }
}

impl From<BytesRejection> for ApiError {
    fn from(r: BytesRejection) -> Self {
        if r.status() == StatusCode::PAYLOAD_TOO_LARGE {
            ApiError::PayloadTooLarge(format!("request body too large: {}", r.body_text()))
        } else {
            ApiError::BadRequest(r.body_text())
        }
    }
}

impl From<QueryRejection> for ApiError {
    fn from(r: QueryRejection) -> Self {
        ApiError::BadRequest(r.body_text())
    }
}

impl From<PathRejection> for ApiError {
    fn from(r: PathRejection) -> Self {
        ApiError::BadRequest(r.body_text())
    }
}

/// Middleware: any error response that is not already problem+json (axum's 404/405, the
/// body limit, the timeout layer) is rewritten as one, so clients see a single error format.
pub async fn ensure_problem(response: Response) -> Response {
    let status = response.status();
    if !(status.is_client_error() || status.is_server_error()) {
        return response;
    }
    let is_problem = response
        .headers()
        .get(header::CONTENT_TYPE)
        .and_then(|v| v.to_str().ok())
        .is_some_and(|v| v.starts_with(PROBLEM_JSON));
    if is_problem {
        return response;
    }
    let (parts, body) = response.into_parts();
    let text = axum::body::to_bytes(body, 16 * 1024)
        .await
        .unwrap_or_default();
    let text = String::from_utf8_lossy(&text).trim().to_string();
    let detail = if text.is_empty() {
        status.canonical_reason().unwrap_or("error").to_string()
    } else {
        text
    };
    let slug = match status {
        StatusCode::NOT_FOUND => "not-found",
        StatusCode::METHOD_NOT_ALLOWED => "method-not-allowed",
        StatusCode::PAYLOAD_TOO_LARGE => "payload-too-large",
        StatusCode::REQUEST_TIMEOUT => "timeout",
        StatusCode::UNSUPPORTED_MEDIA_TYPE => "unsupported-media-type",
        StatusCode::UNAUTHORIZED => "unauthorized",
        StatusCode::TOO_MANY_REQUESTS => "too-many-requests",
        s if s.is_server_error() => "internal",
        _ => "bad-request",
    };
    let mut r = problem_response(status, slug, detail);
    *r.extensions_mut() = parts.extensions;
    for (k, v) in parts.headers.iter() {
        if k != header::CONTENT_TYPE && k != header::CONTENT_LENGTH {
            r.headers_mut().insert(k.clone(), v.clone());
        }
    }
    r
}
