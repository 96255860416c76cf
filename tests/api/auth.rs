//! Unit checks of `railwear::service::auth` (moved from the module itself: one test binary per
//! layer, no second compile of the library for its own tests).

use axum::http::HeaderValue;
use axum::http::{HeaderMap, Method, header};
use railwear::service::auth::*;
use railwear::service::config::ApiToken;
use railwear::service::config::ServeArgs;

fn auth(token: Option<&str>, protect_reads: bool) -> Auth {
    let mut cfg = ServeArgs::with_db("x");
    cfg.api.api_token = token.map(ApiToken::new);
    cfg.api.protect_reads = protect_reads;
    Auth::from_config(&cfg)
}

fn with(value: &str) -> HeaderMap {
    let mut h = HeaderMap::new();
    if let Ok(v) = HeaderValue::from_str(value) {
        h.insert(header::AUTHORIZATION, v);
    }
    h
}

#[test]
fn tokens_are_compared_exactly() {
    let a = auth(Some("s3cret-token"), false);
    assert!(a.accepts(&with("Bearer s3cret-token")));
    assert!(a.accepts(&with("bearer s3cret-token")));
    assert!(a.accepts(&with("BEARER  s3cret-token ")));
    for wrong in [
        "Bearer s3cret-toke",
        "Bearer s3cret-token2",
        "Bearer ",
        "Bearer",
        "Basic s3cret-token",
        "s3cret-token",
        "",
    ] {
        assert!(!a.accepts(&with(wrong)), "{wrong:?}");
    }
    assert!(!a.accepts(&HeaderMap::new()));
    assert!(auth(None, false).accepts(&HeaderMap::new()));
}

#[test]
fn what_needs_the_token() {
    let off = auth(None, false);
    assert!(!off.required(&Method::POST, "/v1/jobs"));
    let writes = auth(Some("t"), false);
    for m in [Method::POST, Method::PUT, Method::PATCH, Method::DELETE] {
        assert!(writes.required(&m, "/v1/jobs"));
        assert!(writes.required(&m, "/healthz"), "writes are never public");
    }
    assert!(writes.required(
        &Method::from_bytes(b"PURGE").unwrap_or(Method::POST),
        "/v1/jobs"
    ));
    assert!(!writes.required(&Method::GET, "/v1/jobs"));
    assert!(!writes.required(&Method::GET, "/metrics"));
    let reads = auth(Some("t"), true);
    for p in [
        "/v1/jobs",
        "/v1/jobs/x",
        "/metrics",
        "/ui",
        "/uix/a",
        "/healthz/x",
    ] {
        assert!(reads.required(&Method::GET, p), "{p}");
    }
    for p in [
        "/healthz",
        "/readyz",
        "/openapi.yaml",
        "/",
        "/ui/",
        "/ui/app.js",
    ] {
        assert!(!reads.required(&Method::GET, p), "{p}");
        assert!(!reads.required(&Method::HEAD, p), "{p}");
    }
}

#[test]
fn debug_never_shows_the_token() {
    let a = auth(Some("do-not-print-me"), true);
    assert!(!format!("{a:?}").contains("do-not-print-me"));
    let mut cfg = ServeArgs::with_db("x");
    cfg.api.api_token = Some(ApiToken::new("do-not-print-me"));
    assert!(!format!("{cfg:?}").contains("do-not-print-me"));
}
