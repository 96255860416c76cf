//! `/v1/optimisations` end to end: bad input is a 422 naming the field with nothing stored;
//! an optimisation runs its batches as ordinary studies of ordinary jobs and its result equals
//! `railwear optimise` on the same spec bit for bit; cancel and delete reach its batches; the
//! real binary killed with SIGKILL mid-search resumes and ends with the same result — on the
//! SQLite file and, with a server configured, on PostgreSQL with a separate worker process.

use std::sync::OnceLock;
use std::time::{Duration, Instant};

use serde_json::{Value, json};

use crate::contract::{check, document};
use crate::helpers::{Binary, TestApp, WAIT, WorkerProcess};

/// A cheap one-variable optimisation: the lumped absorber's tuning on a one-train,
/// one-iteration job, two seeds, four evaluations in two generations of two, a decay-rate
/// constraint and the undamped baseline. The absorber sits on one rail node
/// (`clip_length_m: 0`): one body per bay instead of the clip's three, which halves each
/// evaluation (CLI, 1 thread: 6.2 s against 13.6 s for the four); these tests are about the
/// service's search, not the absorber's attachment.
pub(crate) fn tiny_optimisation() -> Value {
    json!({
        "name": "tiny optimisation",
        "base": {
            "track": { "damper": "lumped_mass", "clip_length_m": 0.0 },
            "traffic": [{ "train": "regional", "share": 1.0 }],
            "iterations": 1,
            "passes_per_iteration": 1e4
        },
        "variables": [{ "path": "track.tuning_hz", "min": 600, "max": 1400 }],
        "objective": { "metric": "peak_corrugation_growth_per_pass" },
        "constraints": [{ "metric": "decay_rate_500_2000_db_per_m", "min": 0.1 }],
        "seeds": [1, 2],
        "budget": 4,
        "swarm": 2,
        "baseline": { "set": { "track.damper": "none", "track.tuning_hz": null } }
    })
}

/// `railwear optimise` on `spec` through the real binary: (result JSON, evaluations CSV).
pub(crate) fn cli_optimise(spec: &Value) -> (Value, String) {
    let dir = tempfile::tempdir().expect("dir");
    let path = dir.path().join("spec.json");
    std::fs::write(&path, spec.to_string()).expect("spec");
    let out = dir.path().join("out");
    let run = std::process::Command::new(env!("CARGO_BIN_EXE_railwear"))
        .args(["optimise", "--quiet", "--threads", "2", "--out"])
        .arg(&out)
        .arg(&path)
        .output()
        .expect("railwear optimise runs");
    assert!(
        run.status.success(),
        "{}",
        String::from_utf8_lossy(&run.stderr)
    );
    let json = std::fs::read_to_string(out.join("optimisation.json")).expect("json");
    let csv = std::fs::read_to_string(out.join("evaluations.csv")).expect("csv");
    (serde_json::from_str(&json).expect("parses"), csv)
}

/// `railwear optimise` on [`tiny_optimisation`], once per test binary: (result JSON, CSV).
pub(crate) fn cli_reference() -> &'static (Value, String) {
    static REFERENCE: OnceLock<(Value, String)> = OnceLock::new();
    REFERENCE.get_or_init(|| cli_optimise(&tiny_optimisation()))
}

/// The CLI reference computed on a blocking thread (it runs the binary).
async fn reference() -> (Value, String) {
    tokio::task::spawn_blocking(|| cli_reference().clone())
        .await
        .expect("reference")
}

async fn post(
    client: &reqwest::Client,
    base: &str,
    body: &Value,
    key: Option<&str>,
) -> (u16, Value) {
    let mut req = client.post(format!("{base}/v1/optimisations")).json(body);
    if let Some(k) = key {
        req = req.header("idempotency-key", k);
    }
    let r = req.send().await.expect("POST");
    let code = r.status().as_u16();
    (code, r.json().await.unwrap_or(Value::Null))
}

async fn get(client: &reqwest::Client, base: &str, path: &str) -> (u16, Value) {
    let r = client
        .get(format!("{base}{path}"))
        .send()
        .await
        .expect("GET");
    let code = r.status().as_u16();
    (code, r.json().await.unwrap_or(Value::Null))
}

/// Polls the optimisation until `pred` (bounded by three times [`WAIT`]: it runs several
/// batches of jobs).
async fn wait_for(
    client: &reqwest::Client,
    base: &str,
    id: &str,
    pred: impl Fn(&Value) -> bool,
) -> Value {
    let start = Instant::now();
    loop {
        let (code, v) = get(client, base, &format!("/v1/optimisations/{id}")).await;
        assert_eq!(code, 200, "{v}");
        if pred(&v) {
            return v;
        }
        assert!(
            start.elapsed() < 3 * WAIT,
            "optimisation {id} timed out: {v}"
        );
        tokio::time::sleep(Duration::from_millis(100)).await;
    }
}

/// The stored result of a finished optimisation equals the CLI's, JSON and CSV.
async fn assert_equals_cli(client: &reqwest::Client, base: &str, id: &str) {
    let (want_json, want_csv) = reference().await;
    let (code, got) = get(client, base, &format!("/v1/optimisations/{id}/result")).await;
    assert_eq!(code, 200, "{got}");
    // serde_json writes the shortest text that reads back to the same f64: equal values are
    // equal bits.
    assert_eq!(got, want_json, "service and CLI results differ");
    let csv = client
        .get(format!("{base}/v1/optimisations/{id}/result?format=csv"))
        .send()
        .await
        .expect("GET csv")
        .text()
        .await
        .expect("csv");
    assert_eq!(csv, want_csv);
}

#[tokio::test(flavor = "multi_thread", worker_threads = 2)]
async fn an_optimisation_runs_as_studies_equals_the_cli_and_refuses_bad_input() {
    let app = TestApp::spawn_with(|c| c.workers = 2).await;
    let doc = document();
    let client = app.client.clone();
    let base = app.base.clone();
    // Bad input: a 422 naming the field, nothing stored.
    // (field named, JSON pointer spoiled, value).
    let cases = [
        (
            "variables[0].path",
            "/variables/0/path",
            json!("track.tuning_hx"),
        ),
        ("variables[0].max", "/variables/0/max", json!(600)),
        ("budget", "/budget", json!(100_000)),
        ("constraints[0].max", "/constraints/0/max", json!(0.05)),
        (
            "objective.metric",
            "/objective/metric",
            json!("peak_growth_per_passage"),
        ),
        ("base.iterations", "/base/iterations", json!(100_000)),
    ];
    for (field, pointer, value) in &cases {
        let mut bad = tiny_optimisation();
        let (parent, leaf) = pointer.rsplit_once('/').expect("a pointer");
        bad.pointer_mut(parent).expect("parent")[leaf] = value.clone();
        let (code, problem) = post(&client, &base, &bad, None).await;
        assert_eq!(code, 422, "{field}: {problem}");
        assert_eq!(problem["field"], *field, "{problem}");
        check(
            &doc,
            "post",
            "/v1/optimisations",
            422,
            "application/problem+json",
            &problem,
        );
    }
    // A noise constraint (the ε of minimising growth under a noise bound) outside 0–200 dB(A),
    // or a day level without trains per day: a 422 naming the bound or the metric.
    for (constraint, field, says) in [
        (
            json!({ "metric": "noise_passby_at_fitting_dba.regional", "max": 250 }),
            "constraints[0].max",
            "0 to 200 dB(A)",
        ),
        (
            json!({ "metric": "noise_day_at_fitting_dba", "max": 70 }),
            "constraints[0].metric",
            "noise_passby_at_fitting_dba.regional",
        ),
    ] {
        let mut bad = tiny_optimisation();
        bad["constraints"] = json!([constraint]);
        let (code, problem) = post(&client, &base, &bad, None).await;
        assert_eq!(code, 422, "{field}: {problem}");
        assert_eq!(problem["field"], field, "{problem}");
        assert!(problem.to_string().contains(says), "{problem}");
    }
    let (code, page) = get(&client, &base, "/v1/optimisations").await;
    assert_eq!(
        (code, page["items"].as_array().map(Vec::len)),
        (200, Some(0))
    );
    assert_eq!(app.job_rows().await, 0);

    // Submission and idempotent replay.
    let (code, o) = post(&client, &base, &tiny_optimisation(), Some("opt-1")).await;
    assert_eq!(code, 201, "{o}");
    check(
        &doc,
        "post",
        "/v1/optimisations",
        201,
        "application/json",
        &o,
    );
    let id = o["id"].as_str().expect("id").to_string();
    // Its progress streamed from the start: read until the stream closes after `end`.
    let stream = {
        let (client, url) = (
            client.clone(),
            format!("{base}/v1/optimisations/{id}/events"),
        );
        tokio::spawn(async move {
            let r = client.get(url).send().await.expect("events");
            let ct = r.headers()["content-type"]
                .to_str()
                .unwrap_or("")
                .to_string();
            (r.status().as_u16(), ct, r.text().await.expect("stream"))
        })
    };
    let (code, again) = post(&client, &base, &tiny_optimisation(), Some("opt-1")).await;
    assert_eq!((code, again["id"].as_str()), (200, Some(id.as_str())));

    let done = wait_for(&client, &base, &id, |v| v["status"] == "succeeded").await;
    check(
        &doc,
        "get",
        "/v1/optimisations/{id}",
        200,
        "application/json",
        &done,
    );
    assert_eq!(done["progress"]["evaluations"], 4, "{done}");
    assert!(done["best"].is_object(), "{done}");
    // The stream: `progress` events with non-decreasing evaluation counts up to the budget,
    // then `end` carrying the final optimisation.
    let (code, ct, text) = tokio::time::timeout(WAIT, stream)
        .await
        .expect("the stream closes after its end event")
        .expect("stream task");
    assert_eq!(code, 200);
    let events = crate::contract::parse_events(&text);
    for e in &events {
        check(&doc, "get", "/v1/optimisations/{id}/events", 200, &ct, e);
    }
    let kinds: Vec<&str> = events.iter().filter_map(|e| e["event"].as_str()).collect();
    assert_eq!(kinds.last(), Some(&"end"), "{text}");
    assert!(kinds.len() >= 3, "at least two progress events: {text}");
    assert!(
        kinds[..kinds.len() - 1].iter().all(|k| *k == "progress"),
        "{text}"
    );
    let ids: Vec<u64> = events[..events.len() - 1]
        .iter()
        .map(|e| {
            e["id"]
                .as_str()
                .and_then(|i| i.parse().ok())
                .expect("an id")
        })
        .collect();
    assert!(ids.windows(2).all(|w| w[0] <= w[1]), "{ids:?}");
    assert!(ids.iter().all(|n| *n <= 4), "{ids:?}");
    let end: Value = serde_json::from_str(events[events.len() - 1]["data"].as_str().expect("data"))
        .expect("end data is JSON");
    assert_eq!(end["status"], "succeeded", "{end}");
    assert_eq!(end["best"], done["best"]);
    assert_eq!(end["evaluations"], done["evaluations"]);
    assert_eq!(
        done["links"]["events"],
        format!("/v1/optimisations/{id}/events")
    );
    // Two generations and the baseline: three batches, each an ordinary study of its own.
    let studies = done["links"]["studies"]
        .as_array()
        .expect("studies")
        .clone();
    assert_eq!(studies.len(), 3, "{done}");
    for s in &studies {
        let (code, study) = get(&client, &base, s.as_str().expect("link")).await;
        assert_eq!((code, study["status"].as_str()), (200, Some("succeeded")));
        assert_eq!(
            study["links"]["optimisation"],
            format!("/v1/optimisations/{id}")
        );
    }
    let (code, result) = get(&client, &base, &format!("/v1/optimisations/{id}/result")).await;
    assert_eq!(code, 200);
    check(
        &doc,
        "get",
        "/v1/optimisations/{id}/result",
        200,
        "application/json",
        &result,
    );
    assert_equals_cli(&client, &base, &id).await;
    let (code, page) = get(&client, &base, "/v1/optimisations").await;
    assert_eq!(code, 200);
    check(
        &doc,
        "get",
        "/v1/optimisations",
        200,
        "application/json",
        &page,
    );

    // A batch goes with its optimisation, never alone.
    let first = studies[0].as_str().expect("link");
    let r = client
        .delete(format!("{base}{first}"))
        .send()
        .await
        .expect("DELETE");
    assert_eq!(r.status().as_u16(), 409);

    // Cancel a second one at once: it ends cancelled, its batch's jobs with it.
    let mut other = tiny_optimisation();
    other["budget"] = json!(40);
    other["name"] = json!("cancelled");
    let (code, o2) = post(&client, &base, &other, None).await;
    assert_eq!(code, 201, "{o2}");
    let id2 = o2["id"].as_str().expect("id").to_string();
    wait_for(&client, &base, &id2, |v| v["progress"]["batches"] == 1).await;
    let r = client
        .delete(format!("{base}/v1/optimisations/{id2}"))
        .send()
        .await
        .expect("DELETE");
    assert_eq!(r.status().as_u16(), 409, "unfinished: cancel first");
    let r = client
        .post(format!("{base}/v1/optimisations/{id2}/cancel"))
        .send()
        .await
        .expect("cancel");
    assert_eq!(r.status().as_u16(), 202);
    let cancelled = wait_for(&client, &base, &id2, |v| v["status"] == "cancelled").await;
    assert!(cancelled["progress"]["evaluations"].as_u64() < Some(40));

    // Delete both: their studies and jobs go with them.
    for i in [&id, &id2] {
        let r = client
            .delete(format!("{base}/v1/optimisations/{i}"))
            .send()
            .await
            .expect("DELETE");
        assert_eq!(r.status().as_u16(), 204);
    }
    let (code, _) = get(&client, &base, first).await;
    assert_eq!(code, 404);
    let (code, _) = get(&client, &base, &format!("/v1/optimisations/{id}/events")).await;
    assert_eq!(code, 404, "a deleted optimisation has no stream");
    assert_eq!(app.job_rows().await, 0);
    app.stop().await;
}

/// Submits [`tiny_optimisation`] to `base` and waits until its first batch is stored (the
/// second has started); its id.
async fn submit_and_wait_first_batch(client: &reqwest::Client, base: &str) -> String {
    let (code, o) = post(client, base, &tiny_optimisation(), None).await;
    assert_eq!(code, 201, "{o}");
    let id = o["id"].as_str().expect("id").to_string();
    let seen = wait_for(client, base, &id, |v| {
        v["progress"]["evaluations"].as_u64() >= Some(2) || v["status"] == "succeeded"
    })
    .await;
    // Mid-search: the second generation and the baseline are still to come (seconds of jobs;
    // this poll sees the first batch within 100 ms).
    assert_eq!(seen["status"], "running", "{seen}");
    id
}

/// Waits for the end of optimisation `id`: succeeded, three batches (none run twice), the
/// CLI's result.
async fn assert_resumed(client: &reqwest::Client, base: &str, id: &str) {
    let done = wait_for(client, base, id, |v| {
        matches!(v["status"].as_str(), Some("succeeded" | "failed"))
    })
    .await;
    assert_eq!(done["status"], "succeeded", "{done}");
    assert_eq!(done["progress"]["batches"], 3, "no batch run twice: {done}");
    assert_equals_cli(client, base, id).await;
}

#[tokio::test(flavor = "multi_thread", worker_threads = 2)]
async fn sigkill_mid_search_resumes_to_the_cli_result_on_sqlite() {
    let dir = tempfile::tempdir().expect("dir");
    let db = dir.path().join("opt.db");
    let log = dir.path().join("serve.log");
    let client = reqwest::Client::new();
    let first = Binary::start(&db, &log, &["--workers", "2"]);
    let id = submit_and_wait_first_batch(&client, &first.base).await;
    first.kill();
    // The restart waits for the dead driver's lease (2 s) and replays the search.
    let second = Binary::start(&db, &log, &["--workers", "2"]);
    assert_resumed(&client, &second.base, &id).await;
    second.kill();
}

#[tokio::test(flavor = "multi_thread", worker_threads = 2)]
async fn sigkill_of_a_worker_mid_search_resumes_to_the_cli_result_on_postgres() {
    let Some(url) = crate::pg::fresh_database("optimisation_on_postgres").await else {
        return;
    };
    let dir = tempfile::tempdir().expect("dir");
    // An API-only node and a worker process; one of them drives the optimisation, the worker
    // computes its jobs. Both are killed mid-search; a new pair takes over.
    let log = |name: &str| dir.path().join(name);
    let api = Binary::start(&url, &log("api1.log"), &["--workers", "0"]);
    let worker = WorkerProcess::start(&url, &log("w1.log"), &["--concurrency", "2"]);
    let client = reqwest::Client::new();
    let id = submit_and_wait_first_batch(&client, &api.base).await;
    worker.kill();
    api.kill();
    let api = Binary::start(&url, &log("api2.log"), &["--workers", "0"]);
    let worker = WorkerProcess::start(&url, &log("w2.log"), &["--concurrency", "2"]);
    assert_resumed(&client, &api.base, &id).await;
    worker.kill();
    api.kill();
}
