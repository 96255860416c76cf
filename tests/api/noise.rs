//! `GET /v1/jobs/{id}/noise` on both stores: the history has iteration 0 and every stored
//! iteration, each the engine's own noise report of that iteration's stored roughness (bit
//! for bit: the one route), with day levels from the job's trains per day; the rise by a
//! margin is consistent with the traffic; a bad margin is a 422 naming it.

use serde_json::{Value, json};

use crate::helpers::{TestApp, status};
use railwear::engine::decay::DecayOptions;
use railwear::engine::noise::{ContactSpec, noise_report, noise_track, scenario_traffic};
use railwear::engine::spec::parse_spec;
use railwear::physics::interrupt::Interrupt;
use railwear::physics::noise::NoiseParams;

fn noisy_job() -> Value {
    json!({
        "name": "noise job",
        "traffic": [
            { "train": "regional", "trains_per_day": 50 },
            { "train": "freight", "trains_per_day": 10 }
        ],
        "iterations": 2,
        "passes_per_iteration": 1e4
    })
}

async fn job_noise_history(app: &TestApp) {
    let spec = noisy_job();
    let id = app.submit_ok(&spec).await;
    app.wait_job(&id, |j| status(j) == "succeeded").await;
    let (code, _, noise) = app.get(&format!("/v1/jobs/{id}/noise")).await;
    assert_eq!(code, 200, "{noise}");
    assert_eq!(noise["iterations_stored"], 2);
    let its = noise["iterations"].as_array().expect("iterations");
    assert_eq!(its.len(), 3);
    assert_eq!(its[0]["iteration"], 0);
    assert_eq!(its[2]["cumulative_passes"], 20000.0);
    assert!(
        noise["wheel_component"]
            .as_str()
            .unwrap_or("")
            .starts_with("not modelled")
    );
    // Iteration 2 is the engine's report of its stored roughness, to the bit.
    let (_, _, second) = app.get(&format!("/v1/jobs/{id}/iterations/2")).await;
    let levels: Vec<f64> = second["roughness_level_db"]
        .as_array()
        .map(|a| a.iter().filter_map(Value::as_f64).collect())
        .unwrap_or_default();
    assert_eq!(levels.len(), 20, "{second}");
    let scenario = parse_spec(&spec.to_string())
        .expect("spec")
        .validate()
        .expect("valid");
    let track = noise_track(
        &scenario.track,
        &DecayOptions::default(),
        &Interrupt::new(),
        1,
    )
    .expect("track");
    let report = noise_report(
        &track,
        &scenario_traffic(&scenario),
        &ContactSpec::of_scenario(&scenario),
        &levels,
        &NoiseParams::default(),
    )
    .expect("report");
    assert_eq!(its[2]["day_level_dba"].as_f64(), report.day_level_dba);
    assert_eq!(
        its[2]["trains"][1]["passby_dba"].as_f64(),
        Some(report.trains[1].passby_dba)
    );
    // The rise: passes ÷ wheel passages per day (50 × 8 + 10 × 100 = 1400 a day).
    let rise = &noise["rise"];
    assert_eq!(rise["margin_db"], 3.0);
    assert_eq!(rise["level"], "day_level_dba");
    assert_eq!(rise["wheel_passages_per_day"], 1400.0);
    if let (Some(p), Some(d)) = (rise["passes"].as_f64(), rise["days"].as_f64()) {
        assert!((p / 1400.0 - d).abs() < 1e-9);
    } else {
        assert!(rise["days"].is_null());
    }
    assert_eq!(noise["days_until_noise_rises_by_3_db"], rise["days"]);
    // The same bytes again (cached track, deterministic arithmetic).
    let (_, _, again) = app.get(&format!("/v1/jobs/{id}/noise")).await;
    assert_eq!(again, noise);
    // A bad margin names the field.
    let (code, _, problem) = app.get(&format!("/v1/jobs/{id}/noise?margin_db=50")).await;
    assert_eq!(code, 422, "{problem}");
    assert!(problem.to_string().contains("margin_db"), "{problem}");
    let (code, _, _) = app.get("/v1/jobs/nope/noise").await;
    assert!(code == 404 || code == 400, "{code}");
}

#[tokio::test(flavor = "multi_thread", worker_threads = 2)]
async fn job_noise_history_sqlite() {
    let app = TestApp::spawn().await;
    job_noise_history(&app).await;
    app.stop().await;
}

#[tokio::test(flavor = "multi_thread", worker_threads = 2)]
async fn job_noise_history_postgres() {
    let Some(url) = crate::pg::fresh_database("job_noise_history").await else {
        return;
    };
    let app = TestApp::spawn_with(|c| c.database.url = Some(url)).await;
    job_noise_history(&app).await;
    app.stop().await;
}
