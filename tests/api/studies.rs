//! Studies through the real service: expansion into jobs (identical runs shared), idempotent
//! replay, bad input with nothing stored, results against statistics computed by hand from the
//! jobs' own iterations, the same results from `railwear study` (bit for bit), a run that does
//! not finish shown in its point's row, cancel and delete reaching every job.

use std::process::Command;

use serde_json::{Value, json};

use crate::contract::{check, document};
use crate::helpers::{TestApp, WAIT};

/// Two pad types × two seeds on a one-train, one-iteration job; the base (soft pads) is the
/// baseline, identical to the soft point, so its runs share the soft point's jobs.
pub(crate) fn tiny_study() -> Value {
    json!({
        "name": "tiny",
        "base": {
            "traffic": [{ "train": "regional", "share": 1.0 }],
            "iterations": 2,
            "passes_per_iteration": 1e4
        },
        "axes": [{ "path": "track.pads", "values": ["soft", "stiff"] }],
        "seeds": 2
    })
}

async fn post_study(app: &TestApp, body: &Value, key: Option<&str>) -> (u16, Value) {
    let mut req = app.client.post(app.url("/v1/studies")).json(body);
    if let Some(k) = key {
        req = req.header("idempotency-key", k);
    }
    let r = req.send().await.expect("POST");
    let code = r.status().as_u16();
    (code, r.json().await.unwrap_or(Value::Null))
}

async fn wait_study(app: &TestApp, id: &str, status: &str) -> Value {
    let start = std::time::Instant::now();
    loop {
        let (code, _, v) = app.get(&format!("/v1/studies/{id}")).await;
        assert_eq!(code, 200, "{v}");
        if v["status"] == status {
            return v;
        }
        assert!(start.elapsed() < WAIT, "study {id} not {status}: {v}");
        tokio::time::sleep(std::time::Duration::from_millis(50)).await;
    }
}

fn stat(row: &Value, column: usize) -> &Value {
    &row["metrics"][column]["stat"]
}

#[tokio::test(flavor = "multi_thread", worker_threads = 2)]
async fn a_study_runs_its_points_and_its_results_match_hand_statistics_and_the_cli() {
    let app = TestApp::spawn().await;
    // Bad input: nothing stored.
    let mut bad = tiny_study();
    bad["axes"][0]["path"] = json!("track.padz");
    let (code, problem) = post_study(&app, &bad, None).await;
    assert_eq!(code, 422, "{problem}");
    check(
        &document(),
        "post",
        "/v1/studies",
        422,
        "application/problem+json",
        &problem,
    );
    assert_eq!(problem["field"], "axes[0].path");
    assert!(
        problem["detail"]
            .as_str()
            .unwrap_or("")
            .contains("track.pads"),
        "{problem}"
    );
    let mut bad = tiny_study();
    bad["axes"][0]["values"] = json!(["soft", "hard"]);
    let (code, problem) = post_study(&app, &bad, None).await;
    assert_eq!(
        (code, problem["field"].as_str()),
        (422, Some("axes[0].values[1]"))
    );
    assert_eq!(app.job_rows().await, 0);

    // Submission and idempotent replay.
    let doc = document();
    let (code, study) = post_study(&app, &tiny_study(), Some("tiny-1")).await;
    assert_eq!(code, 201, "{study}");
    check(&doc, "post", "/v1/studies", 201, "application/json", &study);
    let id = study["id"].as_str().expect("id").to_string();
    assert_eq!(study["progress"]["runs"], 6);
    assert_eq!(
        study["progress"]["jobs"], 4,
        "the baseline shares the soft point's jobs"
    );
    let (code, again) = post_study(&app, &tiny_study(), Some("tiny-1")).await;
    assert_eq!((code, again["id"].as_str()), (200, Some(id.as_str())));
    assert_eq!(app.job_rows().await, 4);
    // Its jobs are ordinary jobs.
    let (code, _, jobs) = app.get("/v1/jobs?limit=100").await;
    assert_eq!(
        (code, jobs["items"].as_array().map(Vec::len)),
        (200, Some(4))
    );

    let done = wait_study(&app, &id, "succeeded").await;
    assert_eq!(done["progress"]["fraction"], 1.0);
    check(
        &doc,
        "get",
        "/v1/studies/{id}",
        200,
        "application/json",
        &done,
    );
    let (code, ct, results) = app
        .get_when_ready(&format!("/v1/studies/{id}/results"))
        .await;
    assert_eq!(code, 200, "{results}");
    check(&doc, "get", "/v1/studies/{id}/results", 200, &ct, &results);
    let (code, ct, page) = app.get("/v1/studies").await;
    check(&doc, "get", "/v1/studies", code, &ct, &page);
    let rows = results["rows"].as_array().expect("rows");
    assert_eq!(rows.len(), 3);

    // Peak growth (column 0) by hand from the jobs' last iterations.
    let runs = app.get(&format!("/v1/studies/{id}")).await.2["links"]["jobs"]
        .as_array()
        .expect("jobs")
        .clone();
    let mut by_pads: std::collections::BTreeMap<String, Vec<f64>> = Default::default();
    let mut by_seed: std::collections::BTreeMap<(String, u64), f64> = Default::default();
    for job in &runs {
        let job = job.as_str().expect("job id");
        let (_, _, j) = app.get(&format!("/v1/jobs/{job}")).await;
        let pads = j["spec"]["track"]["pads"]
            .as_str()
            .expect("pads")
            .to_string();
        let (_, _, it) = app.get(&format!("/v1/jobs/{job}/iterations/2")).await;
        let peak = it["growth_rate_per_pass"]
            .as_array()
            .expect("growth")
            .iter()
            .filter_map(Value::as_f64)
            .fold(f64::NEG_INFINITY, f64::max);
        let seed = j["spec"]["initial_roughness"]["seed"]
            .as_u64()
            .expect("seed");
        by_seed.insert((pads.clone(), seed), peak);
        by_pads.entry(pads).or_default().push(peak);
    }
    for (row, pads) in rows.iter().zip(["soft", "stiff", "soft"]) {
        let v = &by_pads[pads];
        assert_eq!(v.len(), 2);
        let mean = (v[0] + v[1]) / 2.0;
        let sd = ((v[0] - mean).powi(2) + (v[1] - mean).powi(2)).sqrt();
        let s = stat(row, 0);
        // Same arithmetic up to summation order: 1e-12 relative.
        assert!(
            (s["mean"].as_f64().expect("mean") - mean).abs() <= 1e-12 * mean.abs(),
            "{s}"
        );
        assert!(
            (s["sd"].as_f64().expect("sd") - sd).abs() <= 1e-12 * mean.abs(),
            "{s}"
        );
        assert_eq!(s["min"].as_f64(), Some(v[0].min(v[1])));
        assert_eq!(s["max"].as_f64(), Some(v[0].max(v[1])));
    }
    // The baseline (row 2) equals the soft point: a paired difference of zero over both
    // seeds, [0, 0], not called.
    assert_eq!(rows[0]["baseline_point"], 2);
    assert_eq!(rows[0]["metrics"][0]["difference"], 0.0);
    assert_eq!(
        rows[0]["metrics"][0]["paired"],
        json!({"pairs": 2, "mean": 0.0, "sd": 0.0, "interval": [0.0, 0.0], "called": false})
    );
    // Stiff against the baseline, seed by seed, by hand: differences d₁, d₂; mean ± t₀.₉₇₅,₁ ·
    // sd/√2 with t₀.₉₇₅,₁ = 12.706 (a t table) and sd = |d₁ − d₂|/√2.
    let d: Vec<f64> = [1, 2]
        .iter()
        .map(|s| by_seed[&("stiff".to_string(), *s)] - by_seed[&("soft".to_string(), *s)])
        .collect();
    let mean = (d[0] + d[1]) / 2.0;
    let half = 12.706_204_736_174_705 * ((d[0] - d[1]).abs() / 2f64.sqrt()) / 2f64.sqrt();
    let p = &rows[1]["metrics"][0]["paired"];
    assert_eq!(p["pairs"], 2, "{p}");
    let got = |v: &Value| v.as_f64().expect("number");
    let tol = 1e-9 * mean.abs().max(half);
    assert!((got(&p["mean"]) - mean).abs() <= tol, "{p} vs {mean}");
    assert!((got(&p["interval"][0]) - (mean - half)).abs() <= tol, "{p}");
    assert!((got(&p["interval"][1]) - (mean + half)).abs() <= tol, "{p}");
    assert_eq!(
        p["called"],
        json!(mean - half > 0.0 || mean + half < 0.0),
        "{p}"
    );
    // The band metric is the band most seeds peak in, never a mean; the decay rate is the
    // same for every seed: no paired interval.
    let kinds: Vec<&str> = results["columns"]
        .as_array()
        .expect("columns")
        .iter()
        .filter_map(|c| c[3].as_str())
        .collect();
    let band = kinds
        .iter()
        .position(|k| *k == "band")
        .expect("a band column");
    let decay = kinds
        .iter()
        .position(|k| *k == "deterministic")
        .expect("a deterministic column");
    assert_eq!(rows[1]["metrics"][band]["stat"], Value::Null);
    assert!(rows[1]["metrics"][band]["mode"]["seeds"].as_u64() >= Some(1));
    assert_eq!(rows[1]["metrics"][decay]["paired"], Value::Null);
    assert!(rows[1]["extrapolated_seeds"].as_u64().is_some());
    assert!(rows[0]["track"]["pinned_pinned_hz"].as_f64().is_some());
    let (code, ct, _) = app
        .get(&format!("/v1/studies/{id}/results?format=csv"))
        .await;
    assert_eq!((code, ct.starts_with("text/csv")), (200, true));
    let csv = app
        .client
        .get(app.url(&format!("/v1/studies/{id}/results?format=csv")))
        .send()
        .await
        .expect("GET csv")
        .text()
        .await
        .expect("csv");
    let header = csv.lines().next().unwrap_or("");
    for field in [
        "peak_growth_per_pass.paired_low",
        "peak_growth_per_pass.called",
        "passes_to_limit.extrapolated",
        "peak_growth_band_m.mode_seeds",
        "extrapolated_seeds",
    ] {
        assert!(header.contains(field), "{field} in {header}");
    }
    // The paired difference chart; none for the decay rate (it does not vary with the seed).
    let (code, _, _) = app
        .get(&format!(
            "/v1/studies/{id}/charts/peak_growth_per_pass.difference.svg"
        ))
        .await;
    assert_eq!(code, 200);
    let (code, _, body) = app
        .get(&format!(
            "/v1/studies/{id}/charts/decay_rate_500_2000_db_per_m.difference.svg"
        ))
        .await;
    assert_eq!(code, 404, "{body}");

    // `railwear study` on the same file: the same results, bit for bit.
    let dir = tempfile::tempdir().expect("dir");
    let file = dir.path().join("tiny.json");
    std::fs::write(&file, tiny_study().to_string()).expect("write");
    let out = Command::new(env!("CARGO_BIN_EXE_railwear"))
        .args(["study", "--quiet", "--threads", "2"])
        .arg(&file)
        .output()
        .expect("railwear study");
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    let local: Value = serde_json::from_slice(&out.stdout).expect("json");
    assert_eq!(local, results);

    // Delete reaches every job.
    let r = app
        .client
        .delete(app.url(&format!("/v1/studies/{id}")))
        .send()
        .await
        .expect("DELETE");
    assert_eq!(r.status(), 204);
    assert_eq!(app.job_rows().await, 0);
    let (code, _, _) = app.get(&format!("/v1/studies/{id}")).await;
    assert_eq!(code, 404);
    app.stop().await;
}

#[tokio::test(flavor = "multi_thread", worker_threads = 2)]
async fn an_unfinished_run_shows_in_its_row_and_cancel_reaches_every_job() {
    let app = TestApp::spawn().await;
    let mut study = tiny_study();
    study["base"]["iterations"] = json!(3);
    let (code, s) = post_study(&app, &study, None).await;
    assert_eq!(code, 201, "{s}");
    let id = s["id"].as_str().expect("id").to_string();
    let jobs: Vec<String> = s["links"]["jobs"]
        .as_array()
        .expect("jobs")
        .iter()
        .filter_map(|j| j.as_str().map(str::to_string))
        .collect();
    // Cancel one run's job: the study goes on with the others.
    let last = jobs.last().expect("a job");
    let r = app
        .client
        .post(app.url(&format!("/v1/jobs/{last}/cancel")))
        .send()
        .await
        .expect("cancel");
    assert!(r.status().is_success());
    let done = wait_study(&app, &id, "cancelled").await;
    assert_eq!(done["progress"]["by_status"]["succeeded"], 3, "{done}");
    let (_, _, results) = app
        .get_when_ready(&format!("/v1/studies/{id}/results"))
        .await;
    let stiff = &results["rows"][1];
    assert_eq!(
        (stiff["succeeded"].as_u64(), stiff["runs"].as_u64()),
        (Some(1), Some(2))
    );
    assert!(
        stiff["problems"][0]
            .as_str()
            .unwrap_or("")
            .contains("cancelled"),
        "{stiff}"
    );
    assert_eq!(stat(stiff, 0)["n"], 1);
    // A study job cannot be deleted on its own.
    let r = app
        .client
        .delete(app.url(&format!("/v1/jobs/{last}")))
        .send()
        .await
        .expect("DELETE job");
    assert_eq!(r.status(), 409);

    // Cancel reaches every job of a running study.
    let (code, s) = post_study(&app, &study, None).await;
    assert_eq!(code, 201);
    let id = s["id"].as_str().expect("id").to_string();
    let r = app
        .client
        .post(app.url(&format!("/v1/studies/{id}/cancel")))
        .send()
        .await
        .expect("cancel study");
    assert_eq!(r.status(), 202);
    let done = wait_study(&app, &id, "cancelled").await;
    let by = &done["progress"]["by_status"];
    assert_eq!(by["queued"], Value::Null, "{done}");
    assert_eq!(by["running"], Value::Null, "{done}");
    app.stop().await;
}

#[tokio::test(flavor = "multi_thread", worker_threads = 2)]
async fn a_two_axis_study_has_heat_maps_and_a_one_axis_study_has_none() {
    let app = TestApp::spawn_with(|c| c.workers = 2).await;
    let study = json!({
        "name": "two axes",
        "base": {
            "traffic": [{ "train": "regional", "share": 1.0 }],
            "iterations": 1,
            "passes_per_iteration": 1e4
        },
        "axes": [
            { "path": "track.pads", "values": ["soft", "stiff"] },
            { "path": "passes_per_iteration", "values": [1e4, 2e4] }
        ],
        "seeds": 1
    });
    let (code, created) = post_study(&app, &study, None).await;
    assert_eq!(code, 201, "{created}");
    let id = created["id"].as_str().expect("id").to_string();
    wait_study(&app, &id, "succeeded").await;
    let r = app
        .client
        .get(app.url(&format!(
            "/v1/studies/{id}/charts/peak_growth_per_pass.heatmap.svg"
        )))
        .send()
        .await
        .expect("GET");
    assert_eq!(r.status().as_u16(), 200);
    assert_eq!(
        r.headers()
            .get("content-type")
            .and_then(|v| v.to_str().ok()),
        Some("image/svg+xml")
    );
    let svg = r.text().await.expect("svg");
    assert!(svg.starts_with("<svg"));
    for text in [
        "Rail pads",
        "Wheel passages per iteration",
        "soft",
        "stiff",
        " ± ",
    ] {
        assert!(svg.contains(text), "{text} in the heat map");
    }
    // Every one of the 2 × 2 points has a value: no grey (empty) cell.
    assert!(!svg.contains("#DCDCDC"), "no empty cell");
    // The line chart of the same metric is there too; an unknown metric is a 404.
    assert_eq!(
        app.get(&format!("/v1/studies/{id}/charts/peak_growth_per_pass.svg"))
            .await
            .0,
        200
    );
    let (code, ct, body) = app
        .get(&format!("/v1/studies/{id}/charts/nope.heatmap.svg"))
        .await;
    assert_eq!(code, 404, "{body}");
    assert!(ct.starts_with("application/problem+json"));

    // A study of one axis has no heat map (404 naming why).
    let (code, created) = post_study(&app, &tiny_study(), None).await;
    assert_eq!(code, 201, "{created}");
    let one = created["id"].as_str().expect("id").to_string();
    let (code, _, body) = app
        .get(&format!(
            "/v1/studies/{one}/charts/peak_growth_per_pass.heatmap.svg"
        ))
        .await;
    assert_eq!(code, 404, "{body}");
    assert!(
        body["detail"]
            .as_str()
            .unwrap_or("")
            .contains("two different axes"),
        "{body}"
    );
    app.stop().await;
}

/// A point whose track passes the spec's ranges but whose model cannot be built (a sleeper of
/// 1e-300 kg: the modal basis fails) is a failed point of a study that still has results: the
/// results are a 200 with that point's runs counted failed and its problem named, and the
/// other point intact (found by schemathesis: the results were a 500 "track facts").
#[tokio::test(flavor = "multi_thread", worker_threads = 2)]
async fn a_point_whose_track_cannot_be_built_fails_alone() {
    let app = TestApp::spawn().await;
    let study = json!({
        "name": "unbuildable point",
        "base": {
            "traffic": [{ "train": "regional", "share": 1.0 }],
            "iterations": 1,
            "passes_per_iteration": 1e4
        },
        "axes": [{ "path": "track.sleeper_mass_kg", "values": [147.0, 1e-300] }],
        "seeds": 1
    });
    let (code, created) = post_study(&app, &study, None).await;
    assert_eq!(code, 201, "{created}");
    let id = created["id"].as_str().expect("id").to_string();
    // A study with a failed run ends failed.
    wait_study(&app, &id, "failed").await;
    let (code, _, results) = app
        .get_when_ready(&format!("/v1/studies/{id}/results"))
        .await;
    assert_eq!(code, 200, "{results}");
    let rows = results["rows"].as_array().expect("rows");
    let row = |mass: f64| {
        rows.iter()
            .find(|r| r["values"][0].as_f64() == Some(mass) && r["baseline"] == false)
            .unwrap_or_else(|| panic!("no row of {mass} kg: {results}"))
    };
    let (good, bad) = (row(147.0), row(1e-300));
    assert_eq!(good["succeeded"], 1, "{good}");
    assert_eq!(bad["succeeded"], 0, "{bad}");
    assert!(bad["track"]["pinned_pinned_hz"].is_null(), "{bad}");
    let problems = bad["problems"].to_string();
    assert!(problems.contains("modal basis"), "{problems}");
}
