//! Robust studies and the freight-share axis through the real service: every bad value a 422
//! naming its field (as the API document says, nothing stored), a robust optimisation refused
//! the same way, and a small robust study whose view and results carry the conditions and the
//! robust cells the document describes.

use std::time::{Duration, Instant};

use serde_json::{Value, json};

use crate::contract::{check, document};
use crate::helpers::{TestApp, WAIT};
use crate::optimisations::cli_optimise;

/// A one-design study of a lumped absorber on one rail node (cheap), freight only, one
/// iteration of 1000 passages, two seeds, the undamped track as baseline, two site
/// temperatures.
fn robust_study() -> Value {
    json!({
        "name": "robust",
        "base": {
            "track": { "damper": "lumped_mass", "clip_length_m": 0 },
            "traffic": [{ "train": "freight", "share": 1.0 }],
            "iterations": 1,
            "passes_per_iteration": 1000
        },
        "axes": [{ "path": "track.tuning_hz", "values": [900] }],
        "seeds": [1, 2],
        "baseline": { "set": { "track.damper": "none", "track.tuning_hz": null } },
        "robust": {
            "temperatures": [
                { "temperature_c": 0, "weight": 1 },
                { "temperature_c": 30, "weight": 3 }
            ],
            "statistic": "expected"
        }
    })
}

async fn post(app: &TestApp, path: &str, body: &Value) -> (u16, Value) {
    let r = app
        .client
        .post(app.url(path))
        .json(body)
        .send()
        .await
        .expect("POST");
    let code = r.status().as_u16();
    (code, r.json().await.unwrap_or(Value::Null))
}

#[tokio::test(flavor = "multi_thread", worker_threads = 2)]
async fn bad_robust_inputs_and_freight_shares_are_422s_naming_the_field() {
    let app = TestApp::spawn().await;
    let doc = document();
    let cases: Vec<(&str, Value)> = vec![
        (
            "robust.temperatures[1].weight",
            json!([{ "temperature_c": 0, "weight": 1 }, { "temperature_c": 5, "weight": -2 }]),
        ),
        (
            "robust.temperatures[0].temperature_c",
            json!([{ "temperature_c": -41, "weight": 1 }]),
        ),
        (
            "robust.temperatures",
            json!([{ "temperature_c": 10, "weight": 0 }]),
        ),
    ];
    for (field, temperatures) in cases {
        let mut bad = robust_study();
        bad["robust"]["temperatures"] = temperatures;
        let (code, problem) = post(&app, "/v1/studies", &bad).await;
        assert_eq!(code, 422, "{field}: {problem}");
        assert_eq!(problem["field"], field, "{problem}");
        check(
            &doc,
            "post",
            "/v1/studies",
            422,
            "application/problem+json",
            &problem,
        );
    }
    let mut bad = robust_study();
    bad["robust"]["tolerances"] =
        json!({ "elastomer_stiffness": { "uniform": { "plus_minus": 2 } } });
    let (code, problem) = post(&app, "/v1/studies", &bad).await;
    assert_eq!(
        (code, problem["field"].as_str()),
        (
            422,
            Some("robust.tolerances.elastomer_stiffness.uniform.plus_minus")
        )
    );
    let mut bad = robust_study();
    bad["robust"]["statistic"] = json!({ "quantile": 2 });
    let (code, problem) = post(&app, "/v1/studies", &bad).await;
    assert_eq!(
        (code, problem["field"].as_str()),
        (422, Some("robust.statistic.quantile"))
    );
    // The freight share: out of range, and a traffic without freight.
    let mut bad = robust_study();
    bad["base"]["traffic"] = json!([
        { "train": "freight", "share": 0.5 },
        { "train": "regional", "share": 0.5 }
    ]);
    bad["axes"] = json!([{ "path": "traffic.freight_share", "values": [0.5, 1.5] }]);
    let (code, problem) = post(&app, "/v1/studies", &bad).await;
    assert_eq!(
        (code, problem["field"].as_str()),
        (422, Some("axes[0].values[1]")),
        "{problem}"
    );
    assert!(
        problem["detail"]
            .as_str()
            .unwrap_or("")
            .contains("traffic.freight_share"),
        "{problem}"
    );
    check(
        &doc,
        "post",
        "/v1/studies",
        422,
        "application/problem+json",
        &problem,
    );
    let mut bad = robust_study();
    bad["base"]["traffic"] = json!([{ "train": "ice", "share": 1.0 }]);
    bad["axes"] = json!([{ "path": "traffic.freight_share", "values": [0.5] }]);
    let (code, problem) = post(&app, "/v1/studies", &bad).await;
    assert_eq!(
        (code, problem["field"].as_str()),
        (422, Some("axes[0].values[0]"))
    );
    assert!(
        problem["detail"]
            .as_str()
            .unwrap_or("")
            .contains("no freight entry"),
        "{problem}"
    );
    // An optimisation's robust input is checked alike.
    let optimisation = json!({
        "base": robust_study()["base"].clone(),
        "variables": [{ "path": "track.tuning_hz", "min": 600, "max": 1200 }],
        "objective": { "metric": "peak_corrugation_growth_per_pass" },
        "budget": 2,
        "robust": { "temperatures": [{ "temperature_c": 70, "weight": 1 }] }
    });
    let (code, problem) = post(&app, "/v1/optimisations", &optimisation).await;
    assert_eq!(
        (code, problem["field"].as_str()),
        (422, Some("robust.temperatures[0].temperature_c")),
        "{problem}"
    );
    check(
        &doc,
        "post",
        "/v1/optimisations",
        422,
        "application/problem+json",
        &problem,
    );
    assert_eq!(app.job_rows().await, 0, "nothing stored");
}

#[tokio::test(flavor = "multi_thread", worker_threads = 2)]
async fn a_robust_study_runs_in_the_service_with_its_conditions_and_robust_cells() {
    let app = TestApp::spawn_with(|c| c.workers = 2).await;
    let doc = document();
    let (code, study) = post(&app, "/v1/studies", &robust_study()).await;
    assert_eq!(code, 201, "{study}");
    check(&doc, "post", "/v1/studies", 201, "application/json", &study);
    // Design and baseline, then two conditions of each, × two seeds; the undamped baseline's
    // conditions are its own runs.
    assert_eq!(study["progress"]["runs"], 12);
    assert_eq!(study["progress"]["jobs"], 8);
    let points = study["points"].as_array().expect("points");
    assert_eq!(points.len(), 6);
    assert_eq!(
        points[2]["condition"],
        json!({ "design": 0, "condition": 0 })
    );
    assert!(points[0].get("condition").is_none());
    let id = study["id"].as_str().expect("id").to_string();
    let start = Instant::now();
    let results = loop {
        let (code, ct, v) = app.get(&format!("/v1/studies/{id}/results")).await;
        if code == 200
            && v["rows"][0]["succeeded"] == 2
            && v["rows"][0]["robust"][0]["stat"].is_object()
        {
            check(&doc, "get", "/v1/studies/{id}/results", 200, &ct, &v);
            break v;
        }
        assert!(start.elapsed() < 2 * WAIT, "results of {id}: {code} {v}");
        tokio::time::sleep(Duration::from_millis(200)).await;
    };
    let (code, ct, view) = app.get(&format!("/v1/studies/{id}")).await;
    check(&doc, "get", "/v1/studies/{id}", code, &ct, &view);
    let rows = results["rows"].as_array().expect("rows");
    assert_eq!(rows.len(), 2, "one row per design");
    let conditions = results["robust"]["conditions"]
        .as_array()
        .expect("conditions");
    assert_eq!(conditions.len(), 2);
    assert_eq!(conditions[0]["weight"], 0.25);
    assert_eq!(conditions[1]["temperature_c"], 30.0);
    let c = results["columns"]
        .as_array()
        .expect("columns")
        .iter()
        .position(|c| c[0] == "peak_corrugation_growth_per_pass")
        .expect("column");
    let cell = &rows[0]["robust"][c];
    let by_condition: Vec<f64> = cell["by_condition"]
        .as_array()
        .expect("by condition")
        .iter()
        .map(|v| v.as_f64().expect("a value"))
        .collect();
    // The expected value of each seed is 0.25 × (0 °C) + 0.75 × (30 °C): so is their mean.
    let mean = cell["stat"]["mean"].as_f64().expect("mean");
    let want = 0.25 * by_condition[0] + 0.75 * by_condition[1];
    assert!((mean - want).abs() <= 1e-12 * want.abs(), "{mean} {want}");
    assert_ne!(by_condition[0], by_condition[1], "the temperatures differ");
    assert_eq!(cell["paired"]["pairs"], 2, "{cell}");
    assert!(
        rows[1]["robust"][c]["paired"].is_null(),
        "the baseline's own row"
    );
}

/// A robust optimisation: two evaluations of a lumped absorber's tuning judged by the worst of
/// a cold site and an off-mass part.
fn robust_optimisation() -> Value {
    json!({
        "name": "robust optimisation",
        "base": robust_study()["base"].clone(),
        "variables": [{ "path": "track.tuning_hz", "min": 700, "max": 1100 }],
        "objective": { "metric": "peak_corrugation_growth_per_pass" },
        "seeds": [5],
        "budget": 2,
        "algorithm": "nelder_mead",
        "robust": {
            "temperatures": [{ "temperature_c": 0, "weight": 1 }],
            "tolerances": { "absorber_mass": { "uniform": { "plus_minus": 0.2 } } },
            "samples": 1,
            "statistic": "worst"
        }
    })
}

/// The service's robust optimisation (each batch a robust study of stored jobs) gives the
/// result `railwear optimise` gives, bit for bit.
#[tokio::test(flavor = "multi_thread", worker_threads = 2)]
async fn a_robust_optimisation_in_the_service_equals_the_cli() {
    let app = TestApp::spawn_with(|c| c.workers = 2).await;
    let doc = document();
    let (code, o) = post(&app, "/v1/optimisations", &robust_optimisation()).await;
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
    let start = Instant::now();
    loop {
        let (code, _, v) = app.get(&format!("/v1/optimisations/{id}")).await;
        assert_eq!(code, 200, "{v}");
        if v["status"] == "succeeded" {
            break;
        }
        assert!(start.elapsed() < 3 * WAIT, "optimisation {id}: {v}");
        tokio::time::sleep(Duration::from_millis(100)).await;
    }
    let (code, ct, got) = app.get(&format!("/v1/optimisations/{id}/result")).await;
    assert_eq!(code, 200, "{got}");
    check(&doc, "get", "/v1/optimisations/{id}/result", 200, &ct, &got);
    let want = tokio::task::spawn_blocking(|| cli_optimise(&robust_optimisation()).0)
        .await
        .expect("the CLI");
    assert_eq!(got, want, "service and CLI results differ");
    assert_eq!(got["evaluations"].as_array().map(Vec::len), Some(2));
}
