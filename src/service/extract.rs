//! Request extractors with problem+json rejections, the typed job id of a path, and the one
//! cursor pagination of every list route.

use std::collections::HashMap;

use axum::body::Bytes;
use axum::extract::{FromRequest, FromRequestParts, Path, Query, Request};
use axum::http::request::Parts;
use axum::http::{HeaderMap, header};
use serde::de::DeserializeOwned;

use super::error::ApiError;
use super::store::Id;
use super::store::id::{Job, Kind, Study};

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

/// The `{id}` segment of a route as the id of a `K`. Text that is not a UUID names nothing:
/// 404, the same answer as an unknown UUID.
pub struct IdPath<K>(pub Id<K>);

/// The `{id}` of a job route.
pub type JobIdPath = IdPath<Job>;
/// The `{id}` of a study route.
pub type StudyIdPath = IdPath<Study>;

impl<S: Send + Sync, K: Kind> FromRequestParts<S> for IdPath<K> {
    type Rejection = ApiError;

    async fn from_request_parts(parts: &mut Parts, state: &S) -> Result<Self, Self::Rejection> {
        let Path(params) =
            Path::<HashMap<String, String>>::from_request_parts(parts, state).await?;
        let raw = params.get("id").map(String::as_str).unwrap_or_default();
        raw.parse()
            .map(IdPath)
            .map_err(|_| ApiError::NotFound(format!("{} {raw}", K::NAME)))
    }
}

/// Whether a Content-Type is JSON (`application/json` or `application/*+json`, any params).
pub fn is_json(content_type: &str) -> bool {
    let essence = content_type
        .split(';')
        .next()
        .unwrap_or("")
        .trim()
        .to_ascii_lowercase();
    essence == "application/json"
        || (essence.starts_with("application/") && essence.ends_with("+json"))
}

/// 415 unless the request declares a JSON body.
fn require_json(headers: &HeaderMap) -> Result<(), ApiError> {
    let content_type = headers
        .get(header::CONTENT_TYPE)
        .and_then(|v| v.to_str().ok())
        .unwrap_or("");
    if is_json(content_type) {
        return Ok(());
    }
    let shown = if content_type.is_empty() {
        "no Content-Type"
    } else {
        content_type
    };
    Err(ApiError::UnsupportedMediaType(shown.to_string()))
}

/// The largest accepted Idempotency-Key, bytes.
const MAX_KEY_LEN: usize = 255;

/// The `Idempotency-Key` header, if any (1 to 255 visible ASCII characters).
fn idempotency_key(headers: &HeaderMap) -> Result<Option<String>, ApiError> {
    let Some(v) = headers.get("idempotency-key") else {
        return Ok(None);
    };
    let bad = || {
        ApiError::BadRequest(format!(
            "Idempotency-Key must be 1 to {MAX_KEY_LEN} visible ASCII characters"
        ))
    };
    let s = v.to_str().map_err(|_| bad())?.trim();
    if s.is_empty() || s.len() > MAX_KEY_LEN || !s.bytes().all(|b| b.is_ascii_graphic()) {
        return Err(bad());
    }
    Ok(Some(s.to_string()))
}

/// A JSON request body: 415 unless the request declares JSON (`application/json` or
/// `application/*+json`), 413 over the body limit, else its bytes (parsed by the route, which
/// names the field of any error).
pub struct JsonBody(pub Bytes);

impl<S: Send + Sync> FromRequest<S> for JsonBody {
    type Rejection = ApiError;

    async fn from_request(req: Request, state: &S) -> Result<Self, Self::Rejection> {
        require_json(req.headers())?;
        Ok(JsonBody(Bytes::from_request(req, state).await?))
    }
}

/// The optional `Idempotency-Key` header of a submission (400 if malformed).
pub struct IdempotencyKey(pub Option<String>);

impl<S: Send + Sync> FromRequestParts<S> for IdempotencyKey {
    type Rejection = ApiError;

    async fn from_request_parts(parts: &mut Parts, _: &S) -> Result<Self, Self::Rejection> {
        idempotency_key(&parts.headers).map(IdempotencyKey)
    }
}

/// A page request: at most `limit` items strictly after `cursor` (an opaque position the
/// service issued in `next_cursor`, here a non-negative integer).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Page {
    /// Items in this page (1 to the route's maximum).
    pub limit: u32,
    /// Position after which the page starts (`None`: from the beginning).
    pub cursor: Option<i64>,
}

impl Page {
    /// Parses the `limit` and `cursor` query parameters of a list route whose pages hold
    /// `default` items unless asked, and at most `max`.
    pub fn parse(
        limit: Option<u32>,
        cursor: Option<&str>,
        default: u32,
        max: u32,
    ) -> Result<Self, ApiError> {
        let limit = limit.unwrap_or(default);
        if !(1..=max).contains(&limit) {
            return Err(ApiError::BadRequest(format!(
                "limit must be from 1 to {max} (got {limit})"
            )));
        }
        let cursor = match cursor {
            None | Some("") => None,
            Some(c) => Some(c.parse::<i64>().ok().filter(|v| *v >= 0).ok_or_else(|| {
                ApiError::BadRequest("cursor is not one this service issued".to_string())
            })?),
        };
        Ok(Self { limit, cursor })
    }

    /// The cursor of the next page: the position of the last item when the page is full
    /// (there may be more), else `None`.
    pub fn next_cursor<T>(&self, items: &[T], position: impl Fn(&T) -> i64) -> Option<String> {
        if items.len() == self.limit as usize {
            items.last().map(|i| position(i).to_string())
        } else {
            None
        }
    }
}

/// The query of a plain list route: `limit` and `cursor` ([`Page::parse`]).
#[derive(Debug, serde::Deserialize)]
#[serde(deny_unknown_fields)]
pub struct PageQuery {
    /// Items per page.
    pub limit: Option<u32>,
    /// The `next_cursor` of the previous page.
    pub cursor: Option<String>,
}

impl PageQuery {
    /// The page asked for (`default` items unless asked, at most `max`).
    pub fn page(&self, default: u32, max: u32) -> Result<Page, ApiError> {
        Page::parse(self.limit, self.cursor.as_deref(), default, max)
    }
}

/// One page of a list: its items and the cursor of the next page (`null` on the last).
#[derive(Debug, serde::Serialize)]
pub struct Listed<T> {
    /// The items, newest first.
    pub items: Vec<T>,
    /// Pass as `cursor` for the next page.
    pub next_cursor: Option<String>,
}

/// The same rows as a page: `view` of each row, the next cursor from `position`.
pub fn listed<R, T, E>(
    page: &Page,
    rows: &[R],
    position: impl Fn(&R) -> i64,
    view: impl Fn(&R) -> Result<T, E>,
) -> Result<Listed<T>, E> {
    Ok(Listed {
        next_cursor: page.next_cursor(rows, position),
        items: rows.iter().map(view).collect::<Result<_, _>>()?,
    })
}

/// Output format of a results resource: JSON (the default) or CSV.
#[derive(Clone, Copy, Debug, PartialEq, Eq, serde::Deserialize, Default)]
#[serde(rename_all = "snake_case")]
pub enum Format {
    #[default]
    Json,
    Csv,
}

/// `?format=json|csv` of a study's results and an optimisation's result.
#[derive(serde::Deserialize)]
#[serde(deny_unknown_fields)]
pub struct FormatQuery {
    pub format: Option<Format>,
}

/// The answer of a `?format=csv` request: `body` as `text/csv; charset=utf-8`, 200.
pub fn csv_answer(body: String) -> axum::response::Response {
    use axum::response::IntoResponse;
    (
        [(
            header::CONTENT_TYPE,
            axum::http::HeaderValue::from_static("text/csv; charset=utf-8"),
        )],
        body,
    )
        .into_response()
}
