//! Bearer-token authentication (`--api-token`, `--protect-reads`).
//!
//! With a token configured, every write (any method but GET, HEAD and OPTIONS: POST, PUT,
//! PATCH, DELETE and unknown methods alike) needs `Authorization: Bearer TOKEN`; with
//! `--protect-reads` so does every read except the always-public [`is_public`] paths. A missing
//! or wrong token is answered 401 problem+json (`urn:railwear:problem:unauthorized`) with
//! `WWW-Authenticate: Bearer`.
//!
//! The comparison is in constant time: both the presented and the configured token are hashed
//! with SHA-256 and the two 32-byte digests compared with [`subtle::ConstantTimeEq`], so
//! neither the content nor the length of the configured token shows in the response time.
//! Only the digest is kept; the token is never logged.

use axum::http::{HeaderMap, Method, header};
use sha2::{Digest, Sha256};
use subtle::ConstantTimeEq;

use super::config::ServeArgs;

/// What the middleware enforces (built once at start-up).
#[derive(Clone)]
pub struct Auth {
    /// SHA-256 of the configured token; `None`: authentication is off.
    digest: Option<[u8; 32]>,
    /// Whether reads need the token too.
    protect_reads: bool,
}

impl std::fmt::Debug for Auth {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.debug_struct("Auth")
            .field("enabled", &self.digest.is_some())
            .field("protect_reads", &self.protect_reads)
            .finish()
    }
}

fn sha256(bytes: &[u8]) -> [u8; 32] {
    Sha256::digest(bytes).into()
}

/// Whether a path is readable without a token even with `--protect-reads`: the health and
/// readiness probes, the OpenAPI document, and the dashboard shell (`/`) and its static
/// assets (`/ui/...`), which carry no data (the dashboard sends the token on its data
/// requests).
pub fn is_public(path: &str) -> bool {
    matches!(path, "/healthz" | "/readyz" | "/openapi.yaml" | "/") || path.starts_with("/ui/")
}

/// Whether a method only reads (GET, HEAD, OPTIONS); every other method is a write.
fn is_read(method: &Method) -> bool {
    matches!(*method, Method::GET | Method::HEAD | Method::OPTIONS)
}

impl Auth {
    /// From the settings (the token is hashed here and not kept).
    pub fn from_config(cfg: &ServeArgs) -> Self {
        Self {
            digest: cfg
                .api
                .api_token
                .as_ref()
                .map(|t| sha256(t.expose().as_bytes())),
            protect_reads: cfg.api.protect_reads,
        }
    }

    /// Whether a request of `method` on `path` needs the token.
    pub fn required(&self, method: &Method, path: &str) -> bool {
        if self.digest.is_none() {
            return false;
        }
        if !is_read(method) {
            return true;
        }
        self.protect_reads && !is_public(path)
    }

    /// Whether the headers carry `Authorization: Bearer TOKEN` with the configured token
    /// (scheme case-insensitive; compared in constant time).
    pub fn accepts(&self, headers: &HeaderMap) -> bool {
        let Some(want) = &self.digest else {
            return true;
        };
        let Some(value) = headers.get(header::AUTHORIZATION) else {
            return false;
        };
        let bytes = value.as_bytes();
        let Some((scheme, rest)) = split_scheme(bytes) else {
            return false;
        };
        if !scheme.eq_ignore_ascii_case(b"bearer") {
            return false;
        }
        let presented = sha256(rest.trim_ascii());
        bool::from(presented.ct_eq(want))
    }
}

impl Auth {
    /// Whether the request carries the service's token (false when authentication is off):
    /// such a client is the operator's, and the per-client rate limit does not apply to it.
    pub fn trusted(&self, headers: &HeaderMap) -> bool {
        self.digest.is_some() && self.accepts(headers)
    }
}

/// `SCHEME SP credentials` → (scheme, credentials).
fn split_scheme(value: &[u8]) -> Option<(&[u8], &[u8])> {
    let value = value.trim_ascii_start();
    let at = value.iter().position(|b| *b == b' ')?;
    Some((&value[..at], &value[at + 1..]))
}
