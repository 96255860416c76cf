//! Lifecycle, results, events, cancel, delete, idempotency and concurrency.

use std::collections::HashSet;
use std::time::{Duration, Instant};

use serde_json::{Value, json};

use crate::helpers::{TestApp, WAIT, done, small_job, status};

/// Reads an SSE stream until it ends (bounded); returns (event, id, data) triples.
pub(crate) async fn read_events(resp: reqwest::Response) -> Vec<(String, Option<String>, String)> {
    let mut resp = resp;
    let mut buf = String::new();
    let start = Instant::now();
    while let Some(chunk) = tokio::time::timeout(WAIT, resp.chunk())
        .await
        .expect("stream stalls")
        .expect("chunk")
    {
        buf.push_str(&String::from_utf8_lossy(&chunk));
        assert!(start.elapsed() < WAIT, "event stream did not end");
    }
    parse_events(&buf)
}

pub(crate) fn parse_events(text: &str) -> Vec<(String, Option<String>, String)> {
    let mut out = Vec::new();
    for block in text.split("\n\n") {
        let (mut ev, mut id, mut data) = (String::new(), None, String::new());
        for line in block.lines() {
            if let Some(v) = line.strip_prefix("event:") {
                ev = v.trim().to_string();
            } else if let Some(v) = line.strip_prefix("id:") {
                id = Some(v.trim().to_string());
            } else if let Some(v) = line.strip_prefix("data:") {
                data.push_str(v.trim_start());
            }
        }
        if !ev.is_empty() {
            out.push((ev, id, data));
        }
    }
    out
}

#[tokio::test(flavor = "multi_thread", worker_threads = 2)]
async fn lifecycle_submit_run_succeed_with_contiguous_iterations() {
    let app = TestApp::spawn().await;
    let n = 3;
    let (code, _, job) = app.submit(&small_job(n)).await;
    assert_eq!(code, 201, "{job}");
    let id = job["id"].as_str().expect("id").to_string();
    assert_eq!(status(&job), "queued");
    assert_eq!(job["spec"]["iterations"], n);
    // The normalised spec has every default filled in.
    assert!(job["spec"]["track"]["bays"].is_u64(), "{}", job["spec"]);

    // Follow live: the SSE stream delivers 1..N then a terminal event.
    let sse = app
        .client
        .get(app.url(&format!("/v1/jobs/{id}/events")))
        .send()
        .await
        .expect("sse");
    assert_eq!(sse.status(), 200);
    let follow = tokio::spawn(read_events(sse));

    let seen = app.wait_job(&id, |j| status(j) == "succeeded").await;
    let mut last = -1;
    for j in &seen {
        assert!(done(j) >= last, "progress went back: {j}");
        last = done(j);
        assert!(
            ["queued", "running", "succeeded"].contains(&status(j)),
            "{j}"
        );
    }
    let fin = &seen[seen.len() - 1];
    assert_eq!(done(fin), i64::from(n));
    assert_eq!(fin["progress"]["cumulative_passes"], 3e4);
    assert_eq!(fin["attempts"], 1);
    assert!(fin["started_at"].is_string() && fin["finished_at"].is_string());

    let events = tokio::time::timeout(WAIT, follow)
        .await
        .expect("stream ends")
        .expect("join");
    let ids: Vec<_> = events
        .iter()
        .filter(|e| e.0 == "iteration")
        .map(|e| e.1.clone().unwrap_or_default())
        .collect();
    assert_eq!(ids, vec!["1", "2", "3"]);
    let end = events.last().expect("events");
    assert_eq!(end.0, "end");
    let end_job: Value = serde_json::from_str(&end.2).expect("end data");
    assert_eq!(status(&end_job), "succeeded");

    // Reconnect after event 1: only 2, 3 and the end.
    let sse = app
        .client
        .get(app.url(&format!("/v1/jobs/{id}/events")))
        .header("Last-Event-ID", "1")
        .send()
        .await
        .expect("sse");
    let events = read_events(sse).await;
    let kinds: Vec<_> = events.iter().map(|e| (e.0.as_str(), e.1.clone())).collect();
    assert_eq!(
        kinds,
        vec![
            ("iteration", Some("2".to_string())),
            ("iteration", Some("3".to_string())),
            ("end", None)
        ]
    );

    // Iterations: paged, contiguous.
    let (code, _, page) = app.get(&format!("/v1/jobs/{id}/iterations?limit=2")).await;
    assert_eq!(code, 200);
    let cursor = page["next_cursor"].as_str().expect("cursor").to_string();
    let (_, _, page2) = app
        .get(&format!("/v1/jobs/{id}/iterations?limit=2&cursor={cursor}"))
        .await;
    let mut numbers: Vec<i64> = page["items"]
        .as_array()
        .expect("items")
        .iter()
        .map(|i| i["iteration"].as_i64().unwrap_or(0))
        .collect();
    numbers.extend(
        page2["items"]
            .as_array()
            .expect("items")
            .iter()
            .map(|i| i["iteration"].as_i64().unwrap_or(0)),
    );
    assert_eq!(numbers, vec![1, 2, 3]);
    assert!(page2["next_cursor"].is_null());

    let (code, _, it) = app.get(&format!("/v1/jobs/{id}/iterations/2")).await;
    assert_eq!(code, 200);
    assert_eq!(it["iteration"], 2);
    assert_eq!(it["trains"][0]["train"], "regional");
    assert_eq!(it["roughness_level_db"].as_array().map(Vec::len), Some(20));

    // Spectra: 20 bands × 3 iterations; the roughness row matches the iteration detail.
    let (code, _, m) = app
        .get(&format!("/v1/jobs/{id}/spectra?quantity=roughness"))
        .await;
    assert_eq!(code, 200, "{m}");
    assert_eq!(m["iterations"], json!([1, 2, 3]));
    assert_eq!(m["values"].as_array().map(Vec::len), Some(20));
    assert_eq!(m["values"][5][1], it["roughness_level_db"][5]);
    let (code, _, f) = app
        .get(&format!(
            "/v1/jobs/{id}/spectra?quantity=force&train=regional&wheel=trailing"
        ))
        .await;
    assert_eq!(code, 200, "{f}");
    assert_eq!(
        f["values"][7][1],
        it["trains"][0]["force_level_db"]["trailing"][7]
    );
    // Every train and wheel in one answer: one series each, no top-level `values` then.
    let (code, _, both) = app
        .get(&format!(
            "/v1/jobs/{id}/spectra?quantity=force&train=all&wheel=both"
        ))
        .await;
    assert_eq!(code, 200, "{both}");
    assert!(both.get("values").is_none(), "{both}");
    let series = both["series"].as_array().expect("series");
    let labels: Vec<(&str, &str)> = series
        .iter()
        .map(|s| {
            (
                s["train"].as_str().unwrap_or(""),
                s["wheel"].as_str().unwrap_or(""),
            )
        })
        .collect();
    assert_eq!(labels, [("regional", "leading"), ("regional", "trailing")]);
    assert_eq!(series[1]["values"], f["values"]);
    assert_eq!(
        series[0]["values"][7][1],
        it["trains"][0]["force_level_db"]["leading"][7]
    );
    // The roughness answer carries the initial roughness and the ISO 3095 limit.
    assert_eq!(m["series"][0]["values"], m["values"]);
    assert_eq!(
        m["limit_db"],
        json!(railwear::physics::bands::ISO3095_LIMIT_DB)
    );
    let initial = m["initial_db"].as_array().expect("initial_db");
    assert_eq!(initial.len(), 20);
    assert!(
        initial[0].as_f64() > Some(-60.0) && initial[0].as_f64() < Some(40.0),
        "{initial:?}"
    );
    // The same numbers as CSV: the initial, 3 iterations and the limit, 20 bands each.
    let csv = app
        .client
        .get(app.url(&format!("/v1/jobs/{id}/spectra?format=csv")))
        .send()
        .await
        .expect("csv");
    assert!(
        csv.headers()["content-type"]
            .to_str()
            .unwrap_or("")
            .starts_with("text/csv")
    );
    let csv = csv.text().await.expect("csv text");
    let lines: Vec<&str> = csv.lines().collect();
    assert_eq!(
        lines[0],
        "series,train,wheel,iteration,cumulative_passes,wavelength_m,value,unit"
    );
    assert_eq!(lines.len(), 1 + 20 * 5, "{csv}");
    let cell = |line: &str, col: usize| line.split(',').nth(col).unwrap_or("").to_string();
    assert_eq!(cell(lines[1], 0), "initial");
    assert_eq!(cell(lines[1], 6).parse::<f64>().ok(), initial[0].as_f64());
    // Iteration 2, band 5: line 1 + 20 (initial) + 20 (iteration 1) + 5.
    let row = lines[1 + 20 + 20 + 5];
    assert_eq!(
        (cell(row, 0), cell(row, 3)),
        ("roughness".into(), "2".into())
    );
    assert_eq!(
        cell(row, 6).parse::<f64>().ok(),
        it["roughness_level_db"][5].as_f64()
    );
    assert_eq!(cell(lines[100], 0), "iso3095_limit");
    assert_eq!(cell(lines[100], 6), "-11");
    let (code, _, g) = app
        .get(&format!("/v1/jobs/{id}/spectra?quantity=growth"))
        .await;
    assert_eq!(code, 200);
    assert_eq!(g["values"][0][2], it_growth(&app, &id, 3, 0).await);
    let (code, _, bad) = app
        .get(&format!("/v1/jobs/{id}/spectra?quantity=force&train=ice"))
        .await;
    assert_eq!(code, 400, "{bad}");

    // Profile: full and decimated.
    let (code, _, p) = app.get(&format!("/v1/jobs/{id}/profile?iteration=3")).await;
    assert_eq!(code, 200);
    let full = p["heights_m"].as_array().expect("heights").len();
    assert!(full >= 1000, "window profile has {full} samples");
    let (_, _, p10) = app
        .get(&format!("/v1/jobs/{id}/profile?iteration=3&decimate=10"))
        .await;
    assert_eq!(
        p10["heights_m"].as_array().map(Vec::len),
        Some(full.div_ceil(10))
    );
    assert_eq!(p10["heights_m"][3], p["heights_m"][30]);
    let (code, _, _) = app.get(&format!("/v1/jobs/{id}/profile?iteration=9")).await;
    assert_eq!(code, 404);

    // Delete a finished job: gone, with its iterations.
    let r = app
        .client
        .delete(app.url(&format!("/v1/jobs/{id}")))
        .send()
        .await
        .expect("delete");
    assert_eq!(r.status(), 204);
    let (code, ct, _) = app.get(&format!("/v1/jobs/{id}")).await;
    assert_eq!((code, ct.as_str()), (404, "application/problem+json"));
    let (code, _, _) = app.get(&format!("/v1/jobs/{id}/iterations/1")).await;
    assert_eq!(code, 404);
    app.stop().await;
}

async fn it_growth(app: &TestApp, id: &str, n: i64, band: usize) -> Value {
    let (_, _, it) = app.get(&format!("/v1/jobs/{id}/iterations/{n}")).await;
    it["growth_rate_per_pass"][band].clone()
}

#[tokio::test(flavor = "multi_thread", worker_threads = 2)]
async fn cancel_queued_and_running_jobs_delete_and_unknown_ids() {
    let app = TestApp::spawn().await;
    // One worker: the long job runs, the second waits in the queue.
    let long = app.submit_ok(&small_job(500)).await;
    let queued = app.submit_ok(&small_job(2)).await;
    app.wait_job(&long, |j| status(j) == "running").await;

    let (code, _, _) = app.get(&format!("/v1/jobs/{queued}")).await;
    assert_eq!(code, 200);
    let r = app
        .client
        .post(app.url(&format!("/v1/jobs/{queued}/cancel")))
        .send()
        .await
        .expect("cancel");
    assert_eq!(r.status(), 200);
    let (_, _, q) = app.get(&format!("/v1/jobs/{queued}")).await;
    assert_eq!(status(&q), "cancelled");
    assert_eq!(q["attempts"], 0, "a cancelled queued job never ran");

    // Deleting a running job is refused.
    let r = app
        .client
        .delete(app.url(&format!("/v1/jobs/{long}")))
        .send()
        .await
        .expect("delete");
    assert_eq!(r.status(), 409);
    assert_eq!(r.headers()["content-type"], "application/problem+json");

    let r = app
        .client
        .post(app.url(&format!("/v1/jobs/{long}/cancel")))
        .send()
        .await
        .expect("cancel");
    assert_eq!(r.status(), 202);
    let seen = app.wait_job(&long, |j| status(j) == "cancelled").await;
    let fin = &seen[seen.len() - 1];
    assert!(done(fin) < 500, "stopped early: {fin}");
    // No iteration is stored after the cancel took effect.
    let stored = done(fin);
    let (_, _, page) = app
        .get(&format!("/v1/jobs/{long}/iterations?limit=1000"))
        .await;
    assert_eq!(
        page["items"].as_array().map(Vec::len),
        Some(stored as usize)
    );
    // Cancelling again is harmless; a finished job cannot be cancelled into another state.
    let r = app
        .client
        .post(app.url(&format!("/v1/jobs/{long}/cancel")))
        .send()
        .await
        .expect("cancel");
    assert_eq!(r.status(), 200);

    for id in [&long, &queued] {
        let r = app
            .client
            .delete(app.url(&format!("/v1/jobs/{id}")))
            .send()
            .await
            .expect("delete");
        assert_eq!(r.status(), 204);
    }
    assert_eq!(app.job_rows().await, 0);

    let unknown = "00000000-0000-4000-8000-000000000000";
    for path in [
        "",
        "/iterations",
        "/iterations/1",
        "/spectra",
        "/profile",
        "/events",
    ] {
        let (code, ct, body) = app.get(&format!("/v1/jobs/{unknown}{path}")).await;
        assert_eq!(code, 404, "{path}: {body}");
        assert_eq!(ct, "application/problem+json");
        assert_eq!(body["status"], 404);
    }
    let r = app
        .client
        .post(app.url(&format!("/v1/jobs/{unknown}/cancel")))
        .send()
        .await
        .expect("cancel");
    assert_eq!(r.status(), 404);
    let r = app
        .client
        .delete(app.url(&format!("/v1/jobs/{unknown}")))
        .send()
        .await
        .expect("delete");
    assert_eq!(r.status(), 404);
    app.stop().await;
}

#[tokio::test(flavor = "multi_thread", worker_threads = 2)]
async fn idempotency_key_and_fifty_concurrent_submissions() {
    let app = TestApp::spawn().await;
    // Same key + same body → same job; same key + another body → 409.
    let post = |key: &'static str, body: Value| {
        let req = app
            .client
            .post(app.url("/v1/jobs"))
            .header("Idempotency-Key", key)
            .json(&body);
        async move { crate::helpers::split(req.send().await.expect("POST")).await }
    };
    let (c1, _, j1) = post("key-1", small_job(2)).await;
    let (c2, _, j2) = post("key-1", small_job(2)).await;
    assert_eq!((c1, c2), (201, 200));
    assert_eq!(j1["id"], j2["id"]);
    let (c3, ct, p) = post("key-1", small_job(3)).await;
    assert_eq!((c3, ct.as_str()), (409, "application/problem+json"), "{p}");
    let (c4, _, _) = post("", small_job(2)).await;
    assert_eq!(c4, 400, "an empty key is refused");

    // 50 concurrent submissions: 50 distinct jobs, none refused.
    let mut tasks = Vec::new();
    for i in 0..50 {
        let client = app.client.clone();
        let url = app.url("/v1/jobs");
        tasks.push(tokio::spawn(async move {
            let mut body = small_job(1);
            body["name"] = json!(format!("concurrent {i}"));
            let r = client.post(url).json(&body).send().await.expect("POST");
            crate::helpers::split(r).await
        }));
    }
    let mut ids = HashSet::new();
    for t in tasks {
        let (code, _, body) = t.await.expect("join");
        assert_eq!(code, 201, "{body}");
        ids.insert(body["id"].as_str().expect("id").to_string());
    }
    assert_eq!(ids.len(), 50);
    assert_eq!(app.job_rows().await, 51);

    // Cursor pagination visits every job exactly once, newest first.
    let mut cursor = String::new();
    let mut listed = Vec::new();
    for _ in 0..20 {
        let (code, _, page) = app.get(&format!("/v1/jobs?limit=7&cursor={cursor}")).await;
        assert_eq!(code, 200, "{page}");
        for j in page["items"].as_array().expect("items") {
            listed.push(j["id"].as_str().expect("id").to_string());
            assert!(j.get("spec").is_none(), "list items carry no spec");
        }
        match page["next_cursor"].as_str() {
            Some(c) => cursor = c.to_string(),
            None => break,
        }
    }
    assert_eq!(listed.len(), 51);
    assert_eq!(listed.iter().collect::<HashSet<_>>().len(), 51);
    assert_eq!(listed[50], j1["id"].as_str().expect("id"));
    let (_, _, page) = app.get("/v1/jobs?status=cancelled").await;
    assert_eq!(page["items"], json!([]));
    app.stop().await;
}

#[tokio::test(flavor = "multi_thread", worker_threads = 2)]
async fn event_streams_end_on_shutdown() {
    let app = TestApp::spawn().await;
    let id = app.submit_ok(&small_job(1000)).await;
    app.wait_job(&id, |j| done(j) >= 1).await;
    let mut sse = app
        .client
        .get(app.url(&format!("/v1/jobs/{id}/events")))
        .send()
        .await
        .expect("sse");
    assert_eq!(sse.status(), 200);
    let first = tokio::time::timeout(WAIT, sse.chunk())
        .await
        .expect("first event")
        .expect("chunk");
    assert!(first.is_some());
    let stopping = Instant::now();
    let shutdown = app.shutdown.clone();
    shutdown.cancel();
    // The stream closes (no terminal event: the job is not finished) and the service stops.
    let reader = tokio::spawn(async move {
        let mut rest = String::new();
        while let Some(c) = sse.chunk().await.ok().flatten() {
            rest.push_str(&String::from_utf8_lossy(&c));
        }
        rest
    });
    let rest = tokio::time::timeout(WAIT, reader)
        .await
        .expect("stream ends")
        .expect("join");
    assert!(!rest.contains("event: end"), "{rest}");
    let db = app.db_path.clone();
    let _dir = app.stop().await;
    assert!(stopping.elapsed() < Duration::from_secs(30));
    // The running job was handed back to the queue with its iterations.
    let pool = crate::helpers::open_pool(&db).await;
    let (st, owner): (String, Option<String>) =
        sqlx::query_as("SELECT status, lease_owner FROM jobs WHERE id = ?")
            .bind(&id)
            .fetch_one(&pool)
            .await
            .expect("row");
    assert_eq!((st.as_str(), owner), ("queued", None));
    pool.close().await;
}
