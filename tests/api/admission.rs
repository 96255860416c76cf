//! Admission control of computation on request (`service::admission`, `service::ratelimit`):
//! cost bounds, fast refusal of a full pool, per-client rate limits, single flight, abandoned
//! work stopping, and the same on an API-only node over PostgreSQL. The hostile-load scenario
//! with the timed job is `tests/hostile.rs` (a binary of its own).

use std::time::{Duration, Instant};

use serde_json::{Value, json};

use crate::helpers::{TestApp, WAIT, small_job, split, status};
use crate::ops::{assert_problem, sample, scrape};

const TOKEN: &str = "admission-test-token-51c2";

/// A 2000-point direct receptance no other request shares (`n` makes it unique): about a
/// second of work.
fn slow_receptance(n: u32) -> String {
    format!(
        "/v1/receptance?method=direct&points=2000&to={}",
        4000.0 + f64::from(n) * 0.01
    )
}

/// Polls `/metrics` until `pred` holds on the samples (bounded by [`WAIT`]).
async fn wait_metrics(
    app: &TestApp,
    what: &str,
    pred: impl Fn(&[(crate::ops::SampleKey, f64)]) -> bool,
) {
    let start = Instant::now();
    loop {
        let s = scrape(app).await;
        if pred(&s) {
            return;
        }
        assert!(start.elapsed() < WAIT, "timed out waiting for {what}");
        tokio::time::sleep(Duration::from_millis(20)).await;
    }
}

fn running(s: &[(crate::ops::SampleKey, f64)]) -> f64 {
    sample(s, "railwear_compute_running", &[]).unwrap_or(-1.0)
}

fn refusals(s: &[(crate::ops::SampleKey, f64)], reason: &str) -> f64 {
    sample(s, "railwear_refusals_total", &[("reason", reason)]).unwrap_or(-1.0)
}

#[tokio::test(flavor = "multi_thread", worker_threads = 2)]
async fn receptance_points_are_bounded_on_the_service() {
    let app = TestApp::spawn().await;
    let (code, ct, body) = app.get("/v1/receptance?points=2001").await;
    assert_problem(code, &ct, &body, 422, "validation");
    assert_eq!(body["field"], "points", "{body}");
    assert!(
        body["detail"].as_str().unwrap_or("").contains("2000"),
        "{body}"
    );
    let (code, _, body) = app.get("/v1/receptance?points=2000&method=modal").await;
    assert_eq!(code, 200, "{body}");
    assert_eq!(body["frequency_hz"].as_array().map(Vec::len), Some(2000));
    app.stop().await;
}

#[tokio::test(flavor = "multi_thread", worker_threads = 2)]
async fn a_full_pool_refuses_at_once_with_503_and_retry_after() {
    let app = TestApp::spawn_with(|c| {
        c.admission.compute_slots = 1;
        c.admission.compute_queue = 0;
    })
    .await;
    // Warm the canonical track's context so that the slow request is the receptance alone.
    let (code, _, _) = app.get("/v1/receptance?points=1").await;
    assert_eq!(code, 200);
    let slow = {
        let client = app.client.clone();
        let url = app.url(&slow_receptance(1));
        tokio::spawn(async move { client.get(url).send().await.expect("GET").status().as_u16() })
    };
    wait_metrics(&app, "the slow request to compute", |s| running(s) == 1.0).await;
    let t0 = Instant::now();
    let r = app
        .client
        .get(app.url(&slow_receptance(2)))
        .send()
        .await
        .expect("GET");
    let took = t0.elapsed();
    let retry_after = r.headers().get("retry-after").cloned();
    let (code, ct, body) = split(r).await;
    assert_problem(code, &ct, &body, 503, "busy");
    assert_eq!(
        retry_after.as_ref().and_then(|v| v.to_str().ok()),
        Some("1")
    );
    assert!(took < Duration::from_secs(1), "refused in {took:?}");
    assert_eq!(
        slow.await.expect("slow"),
        200,
        "the running request still answers"
    );
    let s = scrape(&app).await;
    assert_eq!(refusals(&s, "compute_busy"), 1.0);
    app.stop().await;
}

#[tokio::test(flavor = "multi_thread", worker_threads = 2)]
async fn identical_concurrent_requests_share_one_computation() {
    let app = TestApp::spawn().await;
    let (code, _, _) = app.get("/v1/receptance?points=1").await;
    assert_eq!(code, 200);
    let before = sample(
        &scrape(&app).await,
        "railwear_compute_duration_seconds_count",
        &[],
    )
    .expect("count");
    let path = slow_receptance(3);
    let mut tasks = Vec::new();
    for _ in 0..4 {
        let client = app.client.clone();
        let url = app.url(&path);
        tasks.push(tokio::spawn(async move {
            let r = client.get(url).send().await.expect("GET");
            (r.status().as_u16(), r.bytes().await.expect("body"))
        }));
    }
    let mut bodies = Vec::new();
    for t in tasks {
        let (code, body) = t.await.expect("task");
        assert_eq!(code, 200);
        bodies.push(body);
    }
    assert!(
        bodies.windows(2).all(|w| w[0] == w[1]),
        "one answer for all"
    );
    let after = sample(
        &scrape(&app).await,
        "railwear_compute_duration_seconds_count",
        &[],
    )
    .expect("count");
    assert_eq!(
        after - before,
        1.0,
        "four identical requests, one computation"
    );
    app.stop().await;
}

#[tokio::test(flavor = "multi_thread", worker_threads = 2)]
async fn a_computation_whose_client_left_stops_within_a_second() {
    let app = TestApp::spawn().await;
    let (code, _, _) = app.get("/v1/receptance?points=1").await;
    assert_eq!(code, 200);
    let impatient = reqwest::Client::builder()
        .timeout(Duration::from_millis(200))
        .build()
        .expect("client");
    let gone = impatient.get(app.url(&slow_receptance(4))).send().await;
    assert!(gone.is_err(), "the client gave up before the answer");
    wait_metrics(&app, "the abandoned computation to stop", |s| {
        sample(s, "railwear_compute_abandoned_total", &[]) == Some(1.0) && running(s) == 0.0
    })
    .await;
    let s = scrape(&app).await;
    assert_eq!(
        sample(
            &s,
            "railwear_compute_overrun_seconds_bucket",
            &[("le", "1.0")]
        )
        .or_else(|| sample(
            &s,
            "railwear_compute_overrun_seconds_bucket",
            &[("le", "1")]
        )),
        Some(1.0),
        "stopped within 1 s of the client leaving"
    );
    app.stop().await;
}

#[tokio::test(flavor = "multi_thread", worker_threads = 2)]
async fn a_client_over_its_rate_gets_429_others_and_token_holders_do_not() {
    let app = TestApp::spawn_with(|c| {
        c.admission.rate_limit_burst = 2;
        c.admission.rate_limit_per_minute = 1;
        c.api.api_token = Some(railwear::service::config::ApiToken::new(TOKEN));
    })
    .await;
    for _ in 0..2 {
        let (code, _, body) = app.get("/v1/receptance?points=1").await;
        assert_eq!(code, 200, "{body}");
    }
    let r = app
        .client
        .get(app.url("/v1/decay"))
        .send()
        .await
        .expect("GET");
    let retry_after: u64 = r
        .headers()
        .get("retry-after")
        .and_then(|v| v.to_str().ok())
        .and_then(|v| v.parse().ok())
        .expect("Retry-After");
    let (code, ct, body) = split(r).await;
    assert_problem(code, &ct, &body, 429, "too-many-requests");
    assert!((1..=60).contains(&retry_after), "{retry_after}");
    // Cheap routes are not limited; the token holder is not limited.
    let (code, _, _) = app.get("/v1/jobs").await;
    assert_eq!(code, 200);
    let r = app
        .client
        .get(app.url("/v1/receptance?points=1"))
        .bearer_auth(TOKEN)
        .send()
        .await
        .expect("GET");
    assert_eq!(r.status().as_u16(), 200);
    let s = scrape(&app).await;
    assert_eq!(refusals(&s, "rate_limit"), 1.0);
    assert_eq!(refusals(&s, "compute_busy"), 0.0);
    app.stop().await;
}

#[tokio::test(flavor = "multi_thread", worker_threads = 2)]
async fn a_larger_job_track_is_bounded_by_its_cost_until_its_worker_built_the_basis() {
    let app = TestApp::spawn().await;
    // The only worker is busy with this job, so the larger one stays queued.
    let busy = app.submit_ok(&small_job(1000)).await;
    app.wait_job(&busy, |j| status(j) == "running").await;
    // 60 bays: about 540 DOFs, over the 500 a request may build a basis for.
    let mut larger = small_job(1);
    larger["track"] = json!({ "bays": 60 });
    let id = app.submit_ok(&larger).await;
    let receptance = |q: &str| format!("/v1/jobs/{id}/receptance?{q}");
    let (code, ct, body) = app.get(&receptance("method=modal&points=10")).await;
    assert_problem(code, &ct, &body, 422, "validation");
    assert_eq!(body["field"], "method", "{body}");
    // The direct route fits the budget at the dashboard's 400 points, not at 2000.
    let (code, _, body) = app.get(&receptance("method=direct&points=400")).await;
    assert_eq!(code, 200, "{body}");
    assert_eq!(body["method"], "direct");
    let (code, ct, body) = app.get(&receptance("method=direct&points=2000")).await;
    assert_problem(code, &ct, &body, 422, "validation");
    assert_eq!(body["field"], "points", "{body}");
    assert!(
        body["detail"].as_str().unwrap_or("").contains("at most"),
        "{body}"
    );
    // Once the job ran, its worker's basis serves the modal route.
    let r = app
        .client
        .post(app.url(&format!("/v1/jobs/{busy}/cancel")))
        .send()
        .await
        .expect("cancel");
    assert!(r.status().is_success());
    app.wait_job(&id, |j| status(j) == "succeeded").await;
    let (code, _, body) = app.get(&receptance("method=modal&points=10")).await;
    assert_eq!(code, 200, "{body}");
    assert_eq!(body["method"], "modal");
    app.stop().await;
}

#[tokio::test(flavor = "multi_thread", worker_threads = 2)]
async fn an_api_only_node_on_postgres_keeps_polls_and_events_fast_under_expensive_reads() {
    let Some(url) = crate::pg::fresh_database("admission_api_only_node").await else {
        return;
    };
    // The API-only node (no workers) and, in the same test process, a node with one worker on
    // the same database computing the job.
    let api = TestApp::spawn_with(|c| {
        c.database.url = Some(url.clone());
        c.workers = 0;
    })
    .await;
    let worker = TestApp::spawn_with(|c| c.database.url = Some(url.clone())).await;
    let id = api.submit_ok(&small_job(3)).await;
    let events = {
        let client = api.client.clone();
        let url = api.url(&format!("/v1/jobs/{id}/events"));
        tokio::spawn(async move {
            let r = client.get(url).send().await.expect("events");
            r.text().await.unwrap_or_default()
        })
    };
    let end = Instant::now() + Duration::from_secs(5);
    let mut attackers = Vec::new();
    for c in 0..6u32 {
        let client = api.client.clone();
        let base = api.base.clone();
        attackers.push(tokio::spawn(async move {
            let mut n = 0u32;
            let mut statuses = Vec::new();
            while Instant::now() < end {
                n += 1;
                let r = client
                    .get(format!("{base}{}", slow_receptance(1000 * c + n)))
                    .send()
                    .await
                    .expect("GET");
                statuses.push(r.status().as_u16());
                let _ = r.bytes().await;
            }
            statuses
        }));
    }
    let mut slowest = Duration::ZERO;
    while Instant::now() < end {
        let t0 = Instant::now();
        let (code, _, job) = api.get(&format!("/v1/jobs/{id}")).await;
        assert_eq!(code, 200, "{job}");
        let (ready, _, _) = api.get("/readyz").await;
        assert_eq!(ready, 200, "the database pool is not starved");
        slowest = slowest.max(t0.elapsed());
        tokio::time::sleep(Duration::from_millis(50)).await;
    }
    assert!(
        slowest < Duration::from_secs(1),
        "polls answered fast (slowest {slowest:?})"
    );
    for a in attackers {
        for s in a.await.expect("attacker") {
            // All attackers share 127.0.0.1, so the per-client limit refuses some too.
            assert!(matches!(s, 200 | 429 | 503), "status {s}");
        }
    }
    let finished = api.wait_job(&id, |j| status(j) == "succeeded").await;
    let last: &Value = finished.last().expect("job");
    assert_eq!(last["progress"]["iteration"], 3);
    let stream = events.await.expect("events");
    assert!(
        stream.contains("event: end"),
        "the event stream ran to its end: {stream}"
    );
    worker.stop().await;
    api.stop().await;
}
