//! Operations: `/metrics`, bearer-token authentication, service limits (queue, caps, body
//! size, request timeout), start-up checks and JSON logs of the real binary.

use std::collections::BTreeMap;
use std::process::Command;
use std::time::{Duration, Instant};

use railwear::physics::damper::DamperDesign;
use railwear::physics::track::{Pads, TrackModel, TrackParams};
use railwear::service::config::{ApiToken, ServeArgs};
use railwear::service::{LaunchError, launch};
use serde_json::{Value, json};
use tokio::io::{AsyncReadExt, AsyncWriteExt};
use tokio_util::sync::CancellationToken;

use crate::helpers::{Binary, TestApp, WAIT, done, open_pool, small_job, split, status};

const TOKEN: &str = "ops-test-token-7f3a9c";

/// One sample of the exposition: (metric name, labels).
pub type SampleKey = (String, BTreeMap<String, String>);

/// Parses the Prometheus text format (0.0.4) strictly enough to catch malformed output:
/// every line is `# HELP`, `# TYPE` or `name{label="value",...} number`.
pub fn parse_exposition(text: &str) -> Vec<(SampleKey, f64)> {
    let mut out = Vec::new();
    for line in text.lines() {
        if line.is_empty() {
            continue;
        }
        if let Some(rest) = line.strip_prefix("# ") {
            assert!(
                rest.starts_with("HELP ") || rest.starts_with("TYPE "),
                "unexpected comment: {line}"
            );
            continue;
        }
        let (series, value) = line.rsplit_once(' ').expect("name and value");
        let value: f64 = match value {
            "+Inf" => f64::INFINITY,
            "-Inf" => f64::NEG_INFINITY,
            v => v.parse().unwrap_or_else(|_| panic!("bad value in {line}")),
        };
        let (name, labels) = match series.split_once('{') {
            None => (series.to_string(), BTreeMap::new()),
            Some((name, rest)) => {
                let body = rest.strip_suffix('}').expect("closing brace");
                let mut labels = BTreeMap::new();
                for pair in body.split("\",").filter(|p| !p.is_empty()) {
                    let (k, v) = pair.split_once("=\"").expect("label=\"value\"");
                    labels.insert(k.to_string(), v.trim_end_matches('"').to_string());
                }
                (name.to_string(), labels)
            }
        };
        assert!(
            name.chars()
                .all(|c| c.is_ascii_alphanumeric() || c == '_' || c == ':'),
            "bad metric name {name}"
        );
        out.push(((name, labels), value));
    }
    out
}

/// The value of `name` with exactly `labels` (None if absent).
pub fn sample(samples: &[(SampleKey, f64)], name: &str, labels: &[(&str, &str)]) -> Option<f64> {
    let want: BTreeMap<String, String> = labels
        .iter()
        .map(|(k, v)| (k.to_string(), v.to_string()))
        .collect();
    samples
        .iter()
        .find(|((n, l), _)| n == name && *l == want)
        .map(|(_, v)| *v)
}

/// GET `url` with an optional bearer token: (status, content type, body text, headers).
async fn get_text(
    client: &reqwest::Client,
    url: &str,
    token: Option<&str>,
) -> (u16, String, String, reqwest::header::HeaderMap) {
    let mut req = client.get(url);
    if let Some(t) = token {
        req = req.bearer_auth(t);
    }
    let r = req.send().await.expect("GET");
    let code = r.status().as_u16();
    let headers = r.headers().clone();
    let ct = headers
        .get("content-type")
        .and_then(|v| v.to_str().ok())
        .unwrap_or("")
        .to_string();
    (code, ct, r.text().await.expect("text"), headers)
}

pub async fn scrape(app: &TestApp) -> Vec<(SampleKey, f64)> {
    let (code, ct, text, _) = get_text(&app.client, &app.url("/metrics"), None).await;
    assert_eq!(code, 200, "{text}");
    assert_eq!(ct, "text/plain; version=0.0.4; charset=utf-8");
    parse_exposition(&text)
}

pub fn assert_problem(code: u16, ct: &str, body: &Value, want: u16, slug: &str) {
    assert_eq!(code, want, "{body}");
    assert_eq!(ct, "application/problem+json", "{body}");
    assert_eq!(body["status"], want, "{body}");
    assert_eq!(
        body["type"],
        format!("urn:railwear:problem:{slug}"),
        "{body}"
    );
    assert!(body["detail"].is_string(), "{body}");
}

#[tokio::test(flavor = "multi_thread", worker_threads = 2)]
async fn metrics_cover_jobs_iterations_and_requests_with_bounded_labels() {
    let app = TestApp::spawn().await;
    // Before any job: every status is listed, at zero.
    let s = scrape(&app).await;
    for st in ["queued", "running", "succeeded", "failed", "cancelled"] {
        assert_eq!(
            sample(&s, "railwear_jobs", &[("status", st)]),
            Some(0.0),
            "{st}"
        );
    }
    assert_eq!(sample(&s, "railwear_queue_depth", &[]), Some(0.0));
    assert_eq!(sample(&s, "railwear_iterations_stored", &[]), Some(0.0));
    assert_eq!(sample(&s, "railwear_lease_losses_total", &[]), Some(0.0));
    assert_eq!(
        sample(&s, "railwear_iteration_duration_seconds_count", &[]),
        Some(0.0)
    );

    let id = app.submit_ok(&small_job(2)).await;
    app.wait_job(&id, |j| status(j) == "succeeded").await;
    let (code, _, _) = app.get("/v1/nothing/here").await;
    assert_eq!(code, 404);
    let (code, _, _) = app.get("/v1/jobs/no-such-job").await;
    assert_eq!(code, 404);

    let (_, _, text, _) = get_text(&app.client, &app.url("/metrics"), None).await;
    assert!(
        !text.contains(&id) && !text.contains("no-such-job") && !text.contains("/v1/nothing"),
        "raw paths must not become labels:\n{text}"
    );
    let s = parse_exposition(&text);
    assert_eq!(
        sample(&s, "railwear_jobs", &[("status", "succeeded")]),
        Some(1.0)
    );
    assert_eq!(
        sample(&s, "railwear_jobs", &[("status", "queued")]),
        Some(0.0)
    );
    assert_eq!(sample(&s, "railwear_queue_depth", &[]), Some(0.0));
    assert_eq!(sample(&s, "railwear_iterations_stored", &[]), Some(2.0));
    assert_eq!(
        sample(&s, "railwear_iteration_duration_seconds_count", &[]),
        Some(2.0)
    );
    let sum = sample(&s, "railwear_iteration_duration_seconds_sum", &[]).unwrap_or(0.0);
    assert!(sum > 0.0, "{sum}");
    assert_eq!(
        sample(
            &s,
            "railwear_iteration_duration_seconds_bucket",
            &[("le", "+Inf")]
        ),
        Some(2.0)
    );
    assert_eq!(sample(&s, "railwear_lease_losses_total", &[]), Some(0.0));

    // Requests by method, route template and status.
    let post = [("method", "POST"), ("route", "/v1/jobs"), ("status", "201")];
    assert_eq!(sample(&s, "railwear_http_requests_total", &post), Some(1.0));
    let polled = sample(
        &s,
        "railwear_http_requests_total",
        &[
            ("method", "GET"),
            ("route", "/v1/jobs/{id}"),
            ("status", "200"),
        ],
    )
    .unwrap_or(0.0);
    assert!(polled >= 1.0, "{polled}");
    let missing = [
        ("method", "GET"),
        ("route", "/v1/jobs/{id}"),
        ("status", "404"),
    ];
    assert_eq!(
        sample(&s, "railwear_http_requests_total", &missing),
        Some(1.0)
    );
    let unmatched = [("method", "GET"), ("route", "unmatched"), ("status", "404")];
    assert_eq!(
        sample(&s, "railwear_http_requests_total", &unmatched),
        Some(1.0)
    );
    // The latency histogram has the same label sets, with `le` buckets.
    let mut post_count = post.to_vec();
    assert_eq!(
        sample(
            &s,
            "railwear_http_request_duration_seconds_count",
            &post_count
        ),
        Some(1.0)
    );
    post_count.push(("le", "+Inf"));
    assert_eq!(
        sample(
            &s,
            "railwear_http_request_duration_seconds_bucket",
            &post_count
        ),
        Some(1.0)
    );
    // The scrapes so far were counted too.
    let scrapes = sample(
        &s,
        "railwear_http_requests_total",
        &[("method", "GET"), ("route", "/metrics"), ("status", "200")],
    )
    .unwrap_or(0.0);
    assert!(scrapes >= 1.0);
    // Every route label is a template or "unmatched".
    for ((name, labels), _) in &s {
        if let Some(route) = labels.get("route") {
            assert!(
                route == "unmatched" || route.starts_with('/'),
                "{name}: {route}"
            );
        }
    }
    app.stop().await;
}

#[tokio::test(flavor = "multi_thread", worker_threads = 2)]
async fn a_stolen_lease_is_counted() {
    let app = TestApp::spawn().await;
    // Long enough that it is still computing when its lease is taken away.
    let id = app.submit_ok(&small_job(1000)).await;
    app.wait_job(&id, |j| status(j) == "running" && done(j) >= 1)
        .await;
    // Another owner takes the lease (as after an expiry and a re-claim elsewhere): the
    // worker's next fenced write fails.
    let pool = open_pool(&app.db_path).await;
    sqlx::query("UPDATE jobs SET lease_owner = 'another-worker' WHERE id = ?")
        .bind(&id)
        .execute(&pool)
        .await
        .expect("steal");
    pool.close().await;
    let start = Instant::now();
    loop {
        let s = scrape(&app).await;
        let lost = sample(&s, "railwear_lease_losses_total", &[]).unwrap_or(0.0);
        if lost >= 1.0 {
            assert_eq!(lost, 1.0, "one count per run");
            assert_eq!(
                sample(&s, "railwear_jobs", &[("status", "running")]),
                Some(1.0)
            );
            break;
        }
        assert!(start.elapsed() < WAIT, "the lease loss was never counted");
        tokio::time::sleep(Duration::from_millis(50)).await;
    }
    app.stop().await;
}

#[tokio::test(flavor = "multi_thread", worker_threads = 2)]
async fn a_separate_metrics_listener_serves_metrics_only_there_and_openly() {
    let app = TestApp::spawn_with(|c| {
        c.metrics_bind = Some("127.0.0.1:0".parse().expect("addr"));
        c.api.api_token = Some(ApiToken::new(TOKEN));
        c.api.protect_reads = true;
    })
    .await;
    let metrics = app.metrics_base.clone().expect("metrics listener");
    assert_ne!(metrics, app.base);
    let (code, ct, text, _) = get_text(&app.client, &format!("{metrics}/metrics"), None).await;
    assert_eq!(code, 200, "{text}");
    assert_eq!(ct, "text/plain; version=0.0.4; charset=utf-8");
    let s = parse_exposition(&text);
    assert_eq!(sample(&s, "railwear_queue_depth", &[]), Some(0.0));
    // Not on the main listener, with or without the token.
    let (code, _, _, _) = get_text(&app.client, &app.url("/metrics"), Some(TOKEN)).await;
    assert_eq!(code, 404);
    // Nothing else on the metrics listener.
    let (code, ct, _, _) = get_text(&app.client, &format!("{metrics}/v1/jobs"), None).await;
    assert_eq!((code, ct.as_str()), (404, "application/problem+json"));
    app.stop().await;
}

/// A request with `method`, optional token and optional JSON body: (status, content type,
/// JSON body or Null, headers).
async fn send(
    app: &TestApp,
    method: reqwest::Method,
    path: &str,
    token: Option<&str>,
    body: Option<&Value>,
) -> (u16, String, Value, reqwest::header::HeaderMap) {
    let mut req = app.client.request(method, app.url(path));
    if let Some(t) = token {
        req = req.bearer_auth(t);
    }
    if let Some(b) = body {
        req = req.json(b);
    }
    let r = req.send().await.expect("send");
    let headers = r.headers().clone();
    let (code, ct, v) = split(r).await;
    (code, ct, v, headers)
}

fn assert_unauthorized(code: u16, ct: &str, body: &Value, headers: &reqwest::header::HeaderMap) {
    assert_problem(code, ct, body, 401, "unauthorized");
    let www = headers
        .get("www-authenticate")
        .and_then(|v| v.to_str().ok())
        .unwrap_or("");
    assert!(www.starts_with("Bearer"), "WWW-Authenticate: {www:?}");
    assert!(
        !body.to_string().contains(TOKEN),
        "the token is never echoed"
    );
}

#[tokio::test(flavor = "multi_thread", worker_threads = 2)]
async fn a_token_guards_every_write_and_leaves_reads_open() {
    use reqwest::Method;
    let app = TestApp::spawn_with(|c| c.api.api_token = Some(ApiToken::new(TOKEN))).await;
    let job = small_job(1);
    let wrong = format!("{TOKEN}x");
    let short = &TOKEN[..TOKEN.len() - 1];
    for token in [None, Some(wrong.as_str()), Some(short), Some("")] {
        let (code, ct, body, headers) =
            send(&app, Method::POST, "/v1/jobs", token, Some(&job)).await;
        assert_unauthorized(code, &ct, &body, &headers);
    }
    // Another scheme with the right secret is refused too.
    let r = app
        .client
        .post(app.url("/v1/jobs"))
        .header("authorization", format!("Basic {TOKEN}"))
        .json(&job)
        .send()
        .await
        .expect("POST");
    let headers = r.headers().clone();
    let (code, ct, body) = split(r).await;
    assert_unauthorized(code, &ct, &body, &headers);
    assert_eq!(app.job_rows().await, 0, "no refused write wrote a row");

    // Every write method, on any path (known, unknown, even a read-only one).
    for (m, path) in [
        (Method::POST, "/v1/jobs/x/cancel"),
        (Method::DELETE, "/v1/jobs/x"),
        (Method::PUT, "/v1/jobs"),
        (Method::PATCH, "/v1/jobs/x"),
        (Method::POST, "/healthz"),
        (Method::POST, "/v1/nothing"),
    ] {
        let (code, ct, body, headers) = send(&app, m.clone(), path, None, None).await;
        assert_unauthorized(code, &ct, &body, &headers);
        // With the token the request gets past authentication to the route's own answer.
        let (code, _, body, _) = send(&app, m.clone(), path, Some(TOKEN), None).await;
        assert_ne!(code, 401, "{m} {path}: {body}");
    }

    // The right token: accepted (scheme case-insensitive).
    let (code, _, created, _) = send(&app, Method::POST, "/v1/jobs", Some(TOKEN), Some(&job)).await;
    assert_eq!(code, 201, "{created}");
    let id = created["id"].as_str().expect("id").to_string();
    let r = app
        .client
        .post(app.url(&format!("/v1/jobs/{id}/cancel")))
        .header("authorization", format!("bearer {TOKEN}"))
        .send()
        .await
        .expect("cancel");
    assert!(
        matches!(r.status().as_u16(), 200 | 202 | 409),
        "{}",
        r.status()
    );

    // Reads need no token without --protect-reads.
    for path in [
        "/v1/jobs".to_string(),
        format!("/v1/jobs/{id}"),
        "/metrics".to_string(),
        "/healthz".to_string(),
        "/v1/reference/roughness-limit".to_string(),
    ] {
        let (code, _, _, _) = get_text(&app.client, &app.url(&path), None).await;
        assert_eq!(code, 200, "{path}");
    }
    // Refusals are counted like any answer.
    let s = scrape(&app).await;
    let refused = sample(
        &s,
        "railwear_http_requests_total",
        &[("method", "POST"), ("route", "/v1/jobs"), ("status", "401")],
    );
    assert_eq!(refused, Some(5.0));
    app.stop().await;
}

#[tokio::test(flavor = "multi_thread", worker_threads = 2)]
async fn protect_reads_guards_reads_except_the_public_paths() {
    use reqwest::Method;
    let app = TestApp::spawn_with(|c| {
        c.api.api_token = Some(ApiToken::new(TOKEN));
        c.api.protect_reads = true;
    })
    .await;
    let (code, _, created, _) = send(
        &app,
        Method::POST,
        "/v1/jobs",
        Some(TOKEN),
        Some(&small_job(1)),
    )
    .await;
    assert_eq!(code, 201, "{created}");
    let id = created["id"].as_str().expect("id").to_string();
    let guarded = [
        "/v1/jobs".to_string(),
        format!("/v1/jobs/{id}"),
        format!("/v1/jobs/{id}/iterations"),
        format!("/v1/jobs/{id}/spectra"),
        format!("/v1/jobs/{id}/events"),
        "/v1/receptance?points=5".to_string(),
        "/v1/reference/roughness-limit".to_string(),
        "/metrics".to_string(),
        "/v1/nothing".to_string(),
        "/ui".to_string(),
        "/healthz/extra".to_string(),
    ];
    for path in &guarded {
        let (code, ct, body, headers) = send(&app, Method::GET, path, None, None).await;
        assert_unauthorized(code, &ct, &body, &headers);
        let (code, ct, body, headers) = send(&app, Method::GET, path, Some("nope"), None).await;
        assert_unauthorized(code, &ct, &body, &headers);
    }
    // With the token: the route's own answer.
    for path in [
        "/v1/jobs".to_string(),
        format!("/v1/jobs/{id}"),
        "/metrics".to_string(),
    ] {
        let (code, _, _, _) = get_text(&app.client, &app.url(&path), Some(TOKEN)).await;
        assert_eq!(code, 200, "{path}");
    }
    let r = app
        .client
        .get(app.url(&format!("/v1/jobs/{id}/events")))
        .bearer_auth(TOKEN)
        .header("Last-Event-ID", "999999")
        .send()
        .await
        .expect("events");
    assert_eq!(r.status(), 200);
    // The always-public paths answer without a token (the dashboard's `/` and `/ui/...` may
    // not be routed yet: whatever they answer, it is not a 401).
    for path in ["/healthz", "/readyz", "/openapi.yaml"] {
        let (code, _, _, _) = get_text(&app.client, &app.url(path), None).await;
        assert_eq!(code, 200, "{path}");
    }
    for path in ["/", "/ui/", "/ui/app.js", "/ui/jobs/x"] {
        let (code, _, _, _) = get_text(&app.client, &app.url(path), None).await;
        assert_ne!(code, 401, "{path}");
    }
    // Writes still need the token, public path or not.
    let (code, ct, body, headers) = send(&app, Method::POST, "/healthz", None, None).await;
    assert_unauthorized(code, &ct, &body, &headers);
    app.stop().await;
}

#[tokio::test(flavor = "multi_thread", worker_threads = 2)]
async fn protect_reads_without_a_token_is_refused_at_start_up() {
    let dir = tempfile::tempdir().expect("dir");
    let db = dir.path().join("r.db");
    let mut cfg = ServeArgs::with_db(format!("sqlite://{}", db.display()));
    cfg.api.protect_reads = true;
    let listener = tokio::net::TcpListener::bind("127.0.0.1:0")
        .await
        .expect("bind");
    match launch(listener, cfg, CancellationToken::new()).await {
        Err(LaunchError::Config(e)) => {
            let msg = e.to_string();
            assert!(
                msg.contains("--protect-reads") && msg.contains("--api-token"),
                "{msg}"
            );
        }
        Err(other) => panic!("expected a configuration error, got {other}"),
        Ok(_) => panic!("the service started without a token"),
    }
    assert!(!db.exists(), "nothing was opened");
    // A CORS origin must be an origin (no path, no wildcard); a good list starts.
    for bad in [
        "https://dash.example.org/",
        "*",
        "dash.example.org",
        "http://a b",
    ] {
        let mut cfg = ServeArgs::with_db(format!("sqlite://{}", db.display()));
        cfg.api.cors_origins = vec!["http://127.0.0.1:3000".to_string(), bad.to_string()];
        let listener = tokio::net::TcpListener::bind("127.0.0.1:0")
            .await
            .expect("bind");
        match launch(listener, cfg, CancellationToken::new()).await {
            Err(LaunchError::Config(e)) => {
                let msg = e.to_string();
                assert!(msg.contains("--cors-origin") && msg.contains(bad), "{msg}");
            }
            Err(other) => panic!("expected a configuration error, got {other}"),
            Ok(_) => panic!("the service started with the CORS origin {bad:?}"),
        }
    }
    assert!(!db.exists(), "nothing was opened");
    for good in [
        "https://dash.example.org",
        "http://127.0.0.1:3000",
        "http://[::1]:8080",
    ] {
        assert!(railwear::service::config::is_origin(good), "{good}");
    }

    // The binary: exit status 2 and one clear line, by flag or by environment.
    let bin = env!("CARGO_BIN_EXE_railwear");
    let db_arg = db.display().to_string();
    let by_flag = Command::new(bin)
        .args([
            "serve",
            "--protect-reads",
            "--bind",
            "127.0.0.1:0",
            "--db",
            &db_arg,
        ])
        .env_remove("RAILWEAR_API_TOKEN")
        .output()
        .expect("run");
    let by_env = Command::new(bin)
        .args(["serve", "--bind", "127.0.0.1:0", "--db", &db_arg])
        .env("RAILWEAR_PROTECT_READS", "true")
        .env_remove("RAILWEAR_API_TOKEN")
        .output()
        .expect("run");
    for out in [by_flag, by_env] {
        assert_eq!(out.status.code(), Some(2));
        let err = String::from_utf8_lossy(&out.stderr);
        assert!(err.contains("needs --api-token"), "{err}");
    }
    // A malformed token is refused without being shown.
    let bad = Command::new(bin)
        .args(["serve", "--bind", "127.0.0.1:0", "--db", &db_arg])
        .env("RAILWEAR_API_TOKEN", "has a space-9d1e")
        .output()
        .expect("run");
    assert_eq!(bad.status.code(), Some(2));
    let err = String::from_utf8_lossy(&bad.stderr);
    assert!(
        err.contains("--api-token") && !err.contains("space-9d1e"),
        "{err}"
    );
    assert!(!db.exists(), "nothing was opened");
}

#[test]
fn help_documents_every_operations_flag_and_hides_the_token() {
    let out = Command::new(env!("CARGO_BIN_EXE_railwear"))
        .args(["serve", "--help"])
        .env("RAILWEAR_API_TOKEN", "help-must-not-show-3b7c")
        .output()
        .expect("help");
    assert!(out.status.success());
    let help = String::from_utf8_lossy(&out.stdout);
    for (flag, env) in [
        ("--api-token", "RAILWEAR_API_TOKEN"),
        ("--protect-reads", "RAILWEAR_PROTECT_READS"),
        ("--cors-origin", "RAILWEAR_CORS_ORIGINS"),
        ("--metrics-bind", "RAILWEAR_METRICS_BIND"),
        ("--max-queued-jobs", "RAILWEAR_MAX_QUEUED_JOBS"),
        ("--max-iterations", "RAILWEAR_MAX_ITERATIONS"),
        ("--max-track-dofs", "RAILWEAR_MAX_TRACK_DOFS"),
        ("--log-format", "RAILWEAR_LOG_FORMAT"),
        ("--body-limit", "RAILWEAR_BODY_LIMIT"),
        ("--request-timeout-secs", "RAILWEAR_REQUEST_TIMEOUT_SECS"),
    ] {
        assert!(help.contains(flag), "{flag} missing from --help");
        assert!(help.contains(env), "{env} missing from --help");
    }
    assert!(!help.contains("help-must-not-show-3b7c"), "{help}");
}

#[tokio::test(flavor = "multi_thread", worker_threads = 2)]
async fn a_full_queue_answers_429_with_retry_after() {
    let app = TestApp::spawn_with(|c| c.api.max_queued_jobs = 2).await;
    // The only worker is busy for minutes with this job, so later ones stay queued.
    let busy = app.submit_ok(&small_job(1000)).await;
    app.wait_job(&busy, |j| status(j) == "running").await;
    let mut keyed = small_job(1);
    keyed["name"] = json!("queued 1");
    let r = app
        .client
        .post(app.url("/v1/jobs"))
        .header("Idempotency-Key", "queued-1")
        .json(&keyed)
        .send()
        .await
        .expect("POST");
    let (code, _, first) = split(r).await;
    assert_eq!(code, 201, "{first}");
    let second = app.submit_ok(&small_job(1)).await;

    let s = scrape(&app).await;
    assert_eq!(sample(&s, "railwear_queue_depth", &[]), Some(2.0));
    assert_eq!(
        sample(&s, "railwear_jobs", &[("status", "queued")]),
        Some(2.0)
    );
    assert_eq!(
        sample(&s, "railwear_jobs", &[("status", "running")]),
        Some(1.0)
    );

    let r = app
        .client
        .post(app.url("/v1/jobs"))
        .json(&small_job(1))
        .send()
        .await
        .expect("POST");
    let retry = r
        .headers()
        .get("retry-after")
        .and_then(|v| v.to_str().ok())
        .and_then(|v| v.parse::<u64>().ok());
    let (code, ct, p) = split(r).await;
    assert_problem(code, &ct, &p, 429, "too-many-requests");
    assert!(retry.is_some_and(|s| s >= 1), "Retry-After: {retry:?}");
    assert!(
        p["detail"].as_str().unwrap_or("").contains("at most 2"),
        "{p}"
    );
    assert_eq!(app.job_rows().await, 3, "the refused job was not stored");

    // An idempotent replay is answered even when the queue is full.
    let r = app
        .client
        .post(app.url("/v1/jobs"))
        .header("Idempotency-Key", "queued-1")
        .json(&keyed)
        .send()
        .await
        .expect("POST");
    let (code, _, again) = split(r).await;
    assert_eq!(code, 200, "{again}");
    assert_eq!(again["id"], first["id"]);

    // Room again once a queued job leaves the queue.
    let r = app
        .client
        .post(app.url(&format!("/v1/jobs/{second}/cancel")))
        .send()
        .await
        .expect("cancel");
    assert_eq!(r.status(), 200);
    app.submit_ok(&small_job(1)).await;
    app.stop().await;
}

#[tokio::test(flavor = "multi_thread", worker_threads = 2)]
async fn service_caps_name_the_field_and_the_allowed_range() {
    // A cap exactly at the canonical track without dampers: that track fits, a damped one
    // (more degrees of freedom on the same rail) does not.
    let plain = TrackModel::new(&TrackParams::canonical(Pads::Soft, DamperDesign::None))
        .expect("track")
        .ndof();
    let damped = TrackModel::new(&TrackParams::canonical(
        Pads::Soft,
        DamperDesign::ContinuousBeam,
    ))
    .expect("track")
    .ndof();
    assert!(damped > plain);
    let cap = u32::try_from(plain).expect("small");
    let app = TestApp::spawn_with(|c| {
        c.api.max_iterations = 5;
        c.api.max_track_dofs = cap;
    })
    .await;
    let mut over = small_job(6);
    let (code, ct, p) = app.submit(&over).await;
    assert_problem(code, &ct, &p, 422, "validation");
    assert_eq!(p["field"], "iterations", "{p}");
    assert!(
        p["detail"].as_str().unwrap_or("").contains("from 1 to 5"),
        "{p}"
    );
    // The engine's own range still comes first.
    over["iterations"] = json!(10_001);
    let (code, _, p) = app.submit(&over).await;
    assert_eq!(
        (code, p["field"].as_str()),
        (422, Some("iterations")),
        "{p}"
    );

    // Too many degrees of freedom: by the cheap bound (long rail) and by the assembled model
    // (the damper's own degrees of freedom).
    for track in [
        json!({ "bays": 400, "elements_per_bay": 16 }),
        json!({ "damper": "continuous_beam" }),
    ] {
        let mut job = small_job(1);
        job["track"] = track.clone();
        let (code, ct, p) = app.submit(&job).await;
        assert_problem(code, &ct, &p, 422, "validation");
        assert_eq!(p["field"], "track", "{track}: {p}");
        let detail = p["detail"].as_str().unwrap_or("");
        assert!(detail.contains(&format!("1 to {cap}")), "{detail}");
        assert!(detail.contains("track.bays"), "{detail}");
    }
    assert_eq!(app.job_rows().await, 0, "nothing over a cap was stored");

    // At the caps: accepted.
    let id = app.submit_ok(&small_job(5)).await;
    let (code, _, job) = app.get(&format!("/v1/jobs/{id}")).await;
    assert_eq!(code, 200);
    assert_eq!(job["progress"]["iterations"], 5);
    app.stop().await;
}

/// Writes `request` on a fresh connection (leaving it open) and reads until the problem body
/// with status `code` has arrived or the server closes (bounded by [`WAIT`]).
async fn raw_exchange(addr: &str, request: &[u8], code: u16) -> String {
    let mut stream = tokio::net::TcpStream::connect(addr).await.expect("connect");
    stream.write_all(request).await.expect("write");
    let marker = format!("\"status\":{code}");
    let mut response = Vec::new();
    let mut buf = [0u8; 4096];
    let read = tokio::time::timeout(WAIT, async {
        loop {
            let n = stream.read(&mut buf).await.unwrap_or(0);
            if n == 0 {
                break;
            }
            response.extend_from_slice(&buf[..n]);
            if String::from_utf8_lossy(&response).contains(&marker) {
                break;
            }
        }
    })
    .await;
    assert!(read.is_ok(), "no answer within {WAIT:?}");
    String::from_utf8_lossy(&response).to_ascii_lowercase()
}

#[tokio::test(flavor = "multi_thread", worker_threads = 2)]
async fn the_body_limit_and_the_request_timeout_are_applied() {
    let app = TestApp::spawn_with(|c| {
        c.api.body_limit = 2048;
        c.api.request_timeout_secs = 1;
    })
    .await;
    // 413: a declared length over the limit, and a chunked body that grows over it.
    let big = format!("{{\"name\": \"{}\"}}", "x".repeat(4000));
    let (code, ct, p) = app
        .post_raw(
            "/v1/jobs",
            Some("application/json"),
            big.clone().into_bytes(),
        )
        .await;
    assert_problem(code, &ct, &p, 413, "payload-too-large");
    let addr = app.base.trim_start_matches("http://").to_string();
    let mut chunked = b"POST /v1/jobs HTTP/1.1\r\nHost: test\r\nContent-Type: application/json\r\n\
                        Transfer-Encoding: chunked\r\n\r\n"
        .to_vec();
    for c in big.as_bytes().chunks(500) {
        chunked.extend_from_slice(format!("{:x}\r\n", c.len()).as_bytes());
        chunked.extend_from_slice(c);
        chunked.extend_from_slice(b"\r\n");
    }
    chunked.extend_from_slice(b"0\r\n\r\n");
    let text = raw_exchange(&addr, &chunked, 413).await;
    assert!(text.starts_with("http/1.1 413"), "{text}");
    assert!(text.contains("application/problem+json"), "{text}");

    // 408: a body that never arrives is cut off by the request timeout.
    let stalled = b"POST /v1/jobs HTTP/1.1\r\nHost: test\r\nContent-Type: application/json\r\n\
                    Content-Length: 100\r\n\r\n{\"iterations\"";
    let text = raw_exchange(&addr, stalled, 408).await;
    assert!(text.starts_with("http/1.1 408"), "{text}");
    assert!(text.contains("application/problem+json"), "{text}");
    assert_eq!(app.job_rows().await, 0);
    app.stop().await;
}

#[tokio::test(flavor = "multi_thread", worker_threads = 2)]
async fn json_logs_are_json_with_job_and_iteration_span_fields() {
    let dir = tempfile::tempdir().expect("dir");
    let db = dir.path().join("logs.db");
    let log = dir.path().join("serve.log");
    let mut bin = Binary::start_logging(
        &db,
        &log,
        "info,railwear=debug,tower_http=debug",
        &["--log-format", "json", "--api-token", TOKEN],
    );
    let client = reqwest::Client::new();
    let r = client
        .post(format!("{}/v1/jobs", bin.base))
        .bearer_auth(TOKEN)
        .json(&small_job(2))
        .send()
        .await
        .expect("POST");
    let (code, _, job) = split(r).await;
    assert_eq!(code, 201, "{job}");
    let id = job["id"].as_str().expect("id").to_string();
    let remote = crate::helpers::Remote::of(&bin);
    remote.wait_job(&id, |j| status(j) == "succeeded").await;
    bin.terminate();
    let (exit, _) = bin.wait_exit(WAIT);
    assert!(exit.success(), "{exit:?}");

    let text = std::fs::read_to_string(&log).expect("log");
    assert!(!text.contains(TOKEN), "the token is never logged");
    let lines: Vec<Value> = text
        .lines()
        .filter(|l| !l.trim().is_empty())
        .map(|l| {
            let v: Value =
                serde_json::from_str(l).unwrap_or_else(|e| panic!("not JSON ({e}): {l}"));
            assert!(v.is_object(), "not an object: {l}");
            assert!(v["level"].is_string() && v["fields"].is_object(), "{l}");
            v
        })
        .collect();
    assert!(
        lines.iter().any(|v| v["fields"]["message"]
            .as_str()
            .is_some_and(|m| m.starts_with("railwear: listening on http://"))),
        "the start-up line is JSON too"
    );
    let finished: Vec<&Value> = lines
        .iter()
        .filter(|v| v["fields"]["message"] == "iteration finished")
        .collect();
    assert_eq!(
        finished.len(),
        2,
        "one line per finished iteration:\n{text}"
    );
    for (k, v) in finished.iter().enumerate() {
        assert!(
            v["fields"]["duration_s"].as_f64().is_some_and(|d| d > 0.0),
            "{v}"
        );
        assert_eq!(v["span"]["name"], "iteration", "{v}");
        assert_eq!(v["span"]["iteration"], k as u64 + 1, "{v}");
        let spans = v["spans"].as_array().expect("span list");
        let job_span = spans
            .iter()
            .find(|s| s["name"] == "job")
            .unwrap_or_else(|| panic!("no job span: {v}"));
        assert_eq!(job_span["job_id"], id.as_str(), "{v}");
        assert_eq!(job_span["attempt"], 1, "{v}");
    }
    // Every line of the job run carries the job span (claim, engine, end).
    for msg in ["job claimed", "engine ready", "job run ended"] {
        let line = lines
            .iter()
            .find(|v| v["fields"]["message"] == msg)
            .unwrap_or_else(|| panic!("no {msg:?} line:\n{text}"));
        let spans = line["spans"].as_array().expect("span list");
        assert!(
            spans
                .iter()
                .any(|s| s["name"] == "job" && s["job_id"] == id.as_str()),
            "{line}"
        );
    }
}

/// Jobs on the same track share its context: the second job (another seed, other traffic
/// passages) starts without building the FE model and modal basis again, and its job page's
/// receptance reuses the same context too. Counted by `railwear_track_contexts_total`.
#[tokio::test(flavor = "multi_thread", worker_threads = 2)]
async fn the_second_job_on_a_track_reuses_its_modal_basis() {
    let app = TestApp::spawn().await;
    let mut first = small_job(1);
    first["initial_roughness"] = json!({ "seed": 7 });
    let mut second = small_job(2);
    second["initial_roughness"] = json!({ "seed": 8 });
    let mut other_track = small_job(1);
    other_track["track"] = json!({ "pads": "stiff" });
    for job in [&first, &second, &other_track] {
        let id = app.submit_ok(job).await;
        app.wait_job(&id, |j| j["status"] == "succeeded").await;
    }
    let samples = scrape(&app).await;
    let built = sample(
        &samples,
        "railwear_track_contexts_total",
        &[("provenance", "built")],
    );
    let cached = sample(
        &samples,
        "railwear_track_contexts_total",
        &[("provenance", "cached")],
    );
    assert_eq!((built, cached), (Some(2.0), Some(1.0)));
    app.stop().await;
}
