//! Scale-out on a real PostgreSQL server: one API node and three `railwear worker` processes
//! on one database (a worker SIGKILLed mid-job, the change listeners' backends terminated),
//! a study computed on PostgreSQL equal to the same study on SQLite, a database outage, and
//! the start-up errors. Skipped without `RAILWEAR_TEST_DATABASE_URL` (required in CI).

use std::collections::HashMap;
use std::process::Command;
use std::time::{Duration, Instant};

use railwear::engine::context::ContextCache;
use serde_json::{Value, json};

use crate::helpers::{
    Binary, Reference, Remote, TestApp, WAIT, WorkerProcess, assert_rows_match, done,
    reference_run_on, small_job, status,
};
use crate::jobs::read_events;
use crate::pg;

/// A small job with its own roughness seed (each job's result differs from the others').
fn seeded_job(seed: u64, iterations: u32) -> Value {
    let mut spec = small_job(iterations);
    spec["name"] = json!(format!("seed {seed}"));
    spec["initial_roughness"] = json!({ "seed": seed });
    spec
}

/// Reference runs of `specs` on one shared track context (off the async threads).
async fn references(specs: Vec<Value>) -> Vec<Reference> {
    tokio::task::spawn_blocking(move || {
        let contexts = ContextCache::new(2);
        specs
            .iter()
            .map(|s| reference_run_on(s, &contexts))
            .collect()
    })
    .await
    .expect("reference runs")
}

/// Waits (bounded) until `cond` holds on the text of `read()`.
fn wait_text(what: &str, read: impl Fn() -> String, cond: impl Fn(&str) -> bool) -> String {
    let start = Instant::now();
    loop {
        let text = read();
        if cond(&text) {
            return text;
        }
        assert!(
            start.elapsed() < WAIT,
            "timed out waiting for {what}: {text}"
        );
        std::thread::sleep(Duration::from_millis(20));
    }
}

#[tokio::test(flavor = "multi_thread", worker_threads = 2)]
async fn one_api_node_and_three_workers_share_one_queue_through_a_kill_and_lost_listeners() {
    let Some(url) = pg::fresh_database("multi-process").await else {
        return;
    };
    let dir = tempfile::tempdir().expect("dir");
    let api_log = dir.path().join("api.log");
    // The API node computes nothing (--workers 0) but serves every job's events.
    let api = Binary::start_logging(&url, &api_log, "info", &["--workers", "0"]);
    let remote = Remote::of(&api);
    let workers: Vec<WorkerProcess> = (0..3)
        .map(|i| WorkerProcess::start(&url, &dir.path().join(format!("worker{i}.log")), &[]))
        .collect();

    // The watched job first (6 iterations: it runs while the listeners are cut), then eleven.
    let mut specs = vec![seeded_job(100, 6)];
    specs.extend((1..=11).map(|s| seeded_job(s, 2)));
    let expected = tokio::spawn(references(specs.clone()));
    let mut ids = Vec::new();
    for s in &specs {
        ids.push(remote.submit(s).await);
    }
    let watched = ids[0].clone();
    let sse = remote
        .client
        .get(format!("{}/v1/jobs/{watched}/events", remote.base))
        .send()
        .await
        .expect("events");
    assert_eq!(sse.status().as_u16(), 200);
    let events = tokio::spawn(read_events(sse));

    // Once the watched job has its first iteration: terminate every change listener (the API
    // node's and the workers'); its remaining iterations are computed after that.
    let first = remote.wait_job(&watched, |j| done(j) >= 1).await;
    let admin = pg::pool(&url).await;
    let terminated = pg::terminate_listeners(&admin).await;
    assert!(terminated >= 4, "one listener per process: {terminated}");
    let at_termination = done(&first);
    // The API node reconnects its listener.
    let api_log_text = || std::fs::read_to_string(&api_log).unwrap_or_default();
    wait_text("the API node's listener to reconnect", api_log_text, |t| {
        t.matches("change listener connected").count() >= 2
    });
    let metrics = remote
        .client
        .get(format!("{}/metrics", remote.base))
        .send()
        .await
        .expect("metrics")
        .text()
        .await
        .expect("text");
    let connects: u64 = metrics
        .lines()
        .find_map(|l| l.strip_prefix("railwear_change_listener_connects_total "))
        .and_then(|v| v.trim().parse().ok())
        .expect("the listener's connection counter");
    assert!(
        connects >= 2,
        "connected once, and again after the termination: {metrics}"
    );

    // SIGKILL worker 0 right after it stored an iteration of a job that is not finished: it is
    // computing the next one.
    let mut workers = workers.into_iter();
    let victim = workers.next().expect("worker 0");
    wait_text(
        "worker 0 to store an iteration",
        || victim.log_text(),
        |t| t.contains("iteration finished"),
    );
    victim.kill();
    let survivors: Vec<WorkerProcess> = workers.collect();

    let mut finished = Vec::new();
    for id in &ids {
        finished.push(remote.wait_job(id, |j| status(j) == "succeeded").await);
    }
    let stream = tokio::time::timeout(WAIT, events)
        .await
        .expect("the event stream ends")
        .expect("events task");
    let expected = expected.await.expect("references");

    // Every job: iterations 1..N exactly once, bit-identical to a direct engine run.
    for (id, reference) in ids.iter().zip(&expected) {
        assert_rows_match(&pg::stored_rows(&admin, id).await, reference);
    }
    // Some job was picked up again after the kill (a second attempt), nothing failed.
    let attempts: Vec<i64> = finished
        .iter()
        .map(|j| j["attempts"].as_i64().unwrap_or(0))
        .collect();
    assert!(attempts.iter().any(|a| *a >= 2), "{attempts:?}");
    // The work was shared: every surviving worker claimed jobs.
    for w in &survivors {
        assert!(w.log_text().contains("job claimed"), "{}", w.log_text());
    }
    // The client on the API node saw every iteration of the watched job in order, then the
    // end, although the job was computed elsewhere and the listeners were cut meanwhile.
    let iterations: Vec<String> = stream
        .iter()
        .filter(|(e, _, _)| e == "iteration")
        .filter_map(|(_, id, _)| id.clone())
        .collect();
    let want: Vec<String> = (1..=6).map(|i: i64| i.to_string()).collect();
    assert_eq!(iterations, want, "{stream:?}");
    assert!(
        at_termination < 6,
        "iterations stored after the listeners were cut"
    );
    let (last, _, end) = stream.last().expect("events");
    assert_eq!(last, "end");
    let end: Value = serde_json::from_str(end).expect("end json");
    assert_eq!(end["status"], "succeeded");

    // SIGTERM: an idle worker stops cleanly (status 0) within its grace period.
    for w in survivors {
        let status = w.terminate_and_wait(WAIT);
        assert!(status.success(), "{status:?}");
    }
    api.kill();
    admin.close().await;
}

#[tokio::test(flavor = "multi_thread", worker_threads = 2)]
async fn a_study_on_postgres_has_the_results_of_the_same_study_on_sqlite() {
    let Some(url) = pg::fresh_database("study on postgres").await else {
        return;
    };
    let on_pg = TestApp::spawn_with(|c| c.database.url = Some(url.clone())).await;
    let on_sqlite = TestApp::spawn().await;
    let study = crate::studies::tiny_study();
    let mut results = HashMap::new();
    for (name, app) in [("postgres", &on_pg), ("sqlite", &on_sqlite)] {
        let r = app
            .client
            .post(app.url("/v1/studies"))
            .json(&study)
            .send()
            .await
            .expect("POST");
        assert_eq!(r.status().as_u16(), 201, "{name}");
        let created: Value = r.json().await.expect("json");
        let id = created["id"].as_str().expect("id").to_string();
        let start = Instant::now();
        loop {
            let (_, _, v) = app.get(&format!("/v1/studies/{id}")).await;
            if v["status"] == "succeeded" {
                break;
            }
            assert!(start.elapsed() < WAIT, "{name}: {v}");
            tokio::time::sleep(Duration::from_millis(50)).await;
        }
        let (code, _, res) = app
            .get_when_ready(&format!("/v1/studies/{id}/results"))
            .await;
        assert_eq!(code, 200, "{res}");
        assert!(
            res["rows"].as_array().is_some_and(|r| r.len() == 3),
            "{res}"
        );
        results.insert(name, res);
    }
    assert_eq!(results["postgres"], results["sqlite"]);
    on_pg.stop().await;
    on_sqlite.stop().await;
}

#[tokio::test(flavor = "multi_thread", worker_threads = 2)]
async fn a_database_outage_fails_readyz_and_the_job_finishes_when_it_returns() {
    let Some(url) = pg::fresh_database("outage").await else {
        return;
    };
    let proxy = pg::Proxy::start(pg::host_port(&url)).await;
    let through = pg::via(&url, proxy.addr);
    // A lease far longer than the outage can last (detection under load + 3 s): the job must
    // survive it on its first attempt whatever the machine's load; a 30 s lease let the
    // reaper re-queue it once when readyz took long to notice the cut.
    let app = TestApp::spawn_with(|c| {
        c.database.url = Some(through.clone());
        c.queue.lease_secs = 300;
    })
    .await;
    let spec = seeded_job(7, 4);
    let expected = tokio::spawn(references(vec![spec.clone()]));
    let id = app.submit_ok(&spec).await;
    app.wait_job(&id, |j| done(j) >= 1).await;

    // The network to the database goes away.
    proxy.cut();
    let start = Instant::now();
    loop {
        let (code, ct, body) = app.get("/readyz").await;
        if code == 503 {
            assert!(ct.starts_with("application/problem+json"), "{ct}");
            assert!(
                body["detail"].as_str().unwrap_or("").contains("store"),
                "{body}"
            );
            break;
        }
        assert!(start.elapsed() < WAIT, "readyz still {code}");
        tokio::time::sleep(Duration::from_millis(100)).await;
    }
    // Reads fail as unavailable (503), not as a server error; the process stays up.
    let (code, _, body) = app.get(&format!("/v1/jobs/{id}")).await;
    assert_eq!(code, 503, "{body}");
    assert_eq!(body["type"], "urn:railwear:problem:unavailable", "{body}");
    assert_eq!(app.get("/healthz").await.0, 200);
    // Long enough for the worker to finish computing an iteration and fail to store it.
    tokio::time::sleep(Duration::from_secs(3)).await;

    proxy.restore();
    let seen = app.wait_job(&id, |j| status(j) == "succeeded").await;
    let job = seen.last().expect("job");
    assert_eq!(done(job), 4);
    assert_eq!(
        job["attempts"], 1,
        "the write was retried, not the job: {job}"
    );
    assert_eq!(app.get("/readyz").await.0, 200);
    let admin = pg::pool(&url).await;
    let expected = expected.await.expect("reference");
    assert_rows_match(&pg::stored_rows(&admin, &id).await, &expected[0]);
    admin.close().await;
    app.stop().await;
}

/// Runs the binary with `args`; (exit code, stderr lines).
fn run(args: &[&str]) -> (Option<i32>, Vec<String>) {
    let out = Command::new(env!("CARGO_BIN_EXE_railwear"))
        .args(args)
        .output()
        .expect("run railwear");
    let err = String::from_utf8_lossy(&out.stderr);
    (out.status.code(), err.lines().map(str::to_string).collect())
}

#[test]
fn an_unreachable_database_or_a_worker_without_postgres_is_one_line_and_exit_2() {
    // Port 1 on the loopback: nothing listens, the connection is refused at once.
    let (code, lines) = run(&[
        "serve",
        "--db",
        "postgres://railwear:secret@127.0.0.1:1/railwear",
        "--bind",
        "127.0.0.1:0",
    ]);
    assert_eq!(code, Some(2), "{lines:?}");
    assert_eq!(lines.len(), 1, "{lines:?}");
    assert!(
        lines[0].starts_with("railwear: cannot open the database"),
        "{lines:?}"
    );
    assert!(
        !lines[0].contains("secret"),
        "the password is not shown: {lines:?}"
    );
    let (code, lines) = run(&[
        "worker",
        "--db",
        "postgres://railwear:secret@127.0.0.1:1/railwear",
    ]);
    assert_eq!((code, lines.len()), (Some(2), 1), "{lines:?}");
    // A worker needs the shared store; an API-only node on SQLite would run nothing.
    let (code, lines) = run(&["worker", "--db", "sqlite://never-created.db"]);
    assert_eq!((code, lines.len()), (Some(2), 1), "{lines:?}");
    assert!(lines[0].contains("PostgreSQL"), "{lines:?}");
    let (code, lines) = run(&["serve", "--workers", "0", "--db", "sqlite://never.db"]);
    assert_eq!((code, lines.len()), (Some(2), 1), "{lines:?}");
    assert!(!std::path::Path::new("never-created.db").exists());
    assert!(!std::path::Path::new("never.db").exists());
}
