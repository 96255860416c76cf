//! Measured roughness over HTTP: upload a record, read its spectrum (JSON, CSV, chart), list
//! and delete; every bad-file class is a 422 naming line and column, with nothing stored.

use railwear::physics::bands::default_initial_spectrum_db;
use railwear::physics::roughness::synthesize;
use serde_json::Value;

use crate::helpers::{TestApp, split};

/// A realistic synthetic record: the default spectrum (ISO 3095 limit − 5 dB) synthesised with
/// random phases (seed 7) over `length_m`, sampled every 0.5 mm, written with the header
/// `distance_m,displacement_um`.
pub fn synthetic_csv(length_m: f64, seed: u64) -> String {
    let p = synthesize(&default_initial_spectrum_db(), length_m, 0.5e-3, seed).expect("synth");
    let mut s = String::from("# synthetic record (railwear test)\ndistance_m,displacement_um\n");
    for (i, h) in p.heights_m.iter().enumerate() {
        s.push_str(&format!("{},{}\n", p.x_at(i), h * 1e6));
    }
    s
}

async fn upload(app: &TestApp, query: &str, body: &str) -> (u16, String, Value) {
    app.post_raw(
        &format!("/v1/roughness{query}"),
        Some("text/csv"),
        body.as_bytes().to_vec(),
    )
    .await
}

async fn stored_count(app: &TestApp) -> usize {
    let (status, _, page) = app.get("/v1/roughness?limit=100").await;
    assert_eq!(status, 200, "{page}");
    page["items"].as_array().map_or(0, Vec::len)
}

/// Upload → 201 with Location; the spectrum of a record synthesised at the ISO limit − 5 dB
/// comes back within 1.5 dB of it in every band from 0.1 m down (random phases scatter the
/// long bands of a 12 m record: ±3 dB allowed at 0.25–0.125 m), CSV with 20 bands, an SVG
/// chart with the limit, the list, and delete (then 404).
#[tokio::test(flavor = "multi_thread", worker_threads = 2)]
async fn upload_read_chart_list_delete() {
    let app = TestApp::spawn().await;
    let csv = synthetic_csv(12.0, 7);
    let (status, _, rec) = upload(&app, "?name=site%20A", &csv).await;
    assert_eq!(status, 201, "{rec}");
    let id = rec["id"].as_str().expect("id").to_string();
    assert_eq!(rec["name"], "site A");
    assert_eq!(rec["samples"], 24_001);
    let levels = rec["report"]["spectrum"]["level_db"]
        .as_array()
        .expect("levels")
        .clone();
    assert_eq!(levels.len(), 20);
    let target = default_initial_spectrum_db();
    for (k, l) in levels.iter().enumerate() {
        let l = l.as_f64().expect("estimated");
        let tol = if k < 4 { 3.0 } else { 1.5 };
        assert!(
            (l - target[k]).abs() < tol,
            "band {k}: {l} vs {}",
            target[k]
        );
    }
    let exceed = rec["max_exceedance_db"].as_f64().expect("exceedance");
    assert!(exceed < 0.0 && exceed > -9.0, "{exceed}");

    let (status, _, shown) = app.get(&format!("/v1/roughness/{id}")).await;
    assert_eq!(status, 200);
    assert_eq!(
        shown["report"]["spectrum"]["level_db"],
        Value::Array(levels)
    );
    assert_eq!(shown["report"]["params"]["pre_filter"]["cutoff_m"], 1.0);

    let r = app
        .client
        .get(app.url(&format!("/v1/roughness/{id}?format=csv")))
        .send()
        .await
        .expect("csv");
    assert_eq!(r.status(), 200);
    let text = r.text().await.expect("text");
    let lines: Vec<&str> = text.lines().collect();
    assert_eq!(
        lines[0],
        "wavelength_m,level_db,iso3095_limit_db,exceedance_db"
    );
    assert_eq!(lines.len(), 21);
    assert!(lines[1].starts_with("0.25,"));

    let r = app
        .client
        .get(app.url(&format!("/v1/roughness/{id}/chart.svg")))
        .send()
        .await
        .expect("chart");
    assert_eq!(r.status(), 200);
    let svg = r.text().await.expect("svg");
    assert!(svg.starts_with("<svg") && svg.contains("ISO 3095 limit"));

    assert_eq!(stored_count(&app).await, 1);
    let r = app
        .client
        .delete(app.url(&format!("/v1/roughness/{id}")))
        .send()
        .await
        .expect("delete");
    assert_eq!(r.status(), 204);
    let (status, ct, _) = app.get(&format!("/v1/roughness/{id}")).await;
    assert_eq!(status, 404);
    assert!(ct.starts_with("application/problem+json"));
    assert_eq!(stored_count(&app).await, 0);
    app.stop().await;
}

/// Every bad-file class is a 422 problem naming the line and column, and nothing is stored.
#[tokio::test(flavor = "multi_thread", worker_threads = 2)]
async fn every_bad_file_class_is_422_naming_line_and_column() {
    let app = TestApp::spawn().await;
    let good = synthetic_csv(6.0, 3);
    let lines: Vec<&str> = good.lines().collect();
    let with_line = |n: usize, text: &str| {
        let mut l: Vec<String> = lines.iter().map(|s| s.to_string()).collect();
        l[n - 1] = text.to_string();
        l.join("\n")
    };
    // file line 3 is the first sample (comment, header); line k holds sample k − 3
    let cases: Vec<(&str, String, usize, usize)> = vec![
        (
            "missing unit",
            good.replacen("displacement_um", "displacement", 1),
            2,
            2,
        ),
        (
            "wrong unit",
            good.replacen("distance_m", "distance_ft", 1),
            2,
            1,
        ),
        ("not a number", with_line(50, "0.0235,12abc"), 50, 2),
        ("non-increasing", with_line(60, "0.0,0.1"), 60, 1),
        (
            "gap",
            lines
                .iter()
                .enumerate()
                .filter(|(i, _)| !(200..220).contains(i))
                .map(|(_, l)| *l)
                .collect::<Vec<_>>()
                .join("\n"),
            201,
            1,
        ),
        ("too short", lines[..2002].join("\n"), 2002, 1),
        ("field count", with_line(70, "0.0335,1,2"), 70, 3),
        (
            "too large",
            "x_m,z_um\n".to_string() + &"0.0005,1\n".repeat(8 * 1024 * 1024 / 9 + 10),
            932_068,
            1,
        ),
    ];
    for (what, body, line, column) in cases {
        let (status, ct, p) = upload(&app, "", &body).await;
        assert_eq!(status, 422, "{what}: {p}");
        assert!(ct.starts_with("application/problem+json"), "{what}");
        assert_eq!(p["line"], line, "{what}: {p}");
        assert_eq!(p["column"], column, "{what}: {p}");
        let detail = p["detail"].as_str().unwrap_or_default();
        assert!(
            detail.starts_with(&format!("line {line}, column {column}: ")),
            "{what}: {detail}"
        );
    }
    // a bad parameter is a 422 naming the parameter
    let (status, _, p) = upload(&app, "?longest_band_m=0.3", &good).await;
    assert_eq!(status, 422, "{p}");
    assert_eq!(p["field"], "spectrum.longest_band_m");
    assert_eq!(stored_count(&app).await, 0, "nothing stored");
    app.stop().await;
}

/// Import → job → spectra, on one store: a record uploaded, then a job in mode `profile` and
/// one in mode `spectrum` start from it. The service fills the record's data into the stored
/// spec: its 20 levels exactly as the record reports them and (mode `profile`) the processed
/// profile exactly as the processing chain gives it locally; the job's window profile after one
/// iteration of 100 passages is that profile (the wear of 100 passages changes it by < 1 % rms
/// away from the 0.1 m fades); every stored iteration is bit-identical to an independent
/// engine run of the stored spec (same input + seed → same output); the spectra come back; an
/// unknown record is a 422 naming `initial_roughness.measured.record` with no job stored.
async fn import_job_spectra_round_trip(app: &TestApp) {
    use railwear::engine::record::analyse;
    use railwear::physics::measured::ProcessingParams;
    let csv = synthetic_csv(12.0, 11);
    let (status, _, rec) = upload(app, "?name=round%20trip", &csv).await;
    assert_eq!(status, 201, "{rec}");
    let record = rec["id"].as_str().expect("id").to_string();
    let levels = rec["report"]["spectrum"]["level_db"].clone();
    let (_, processed, _) = analyse(csv.as_bytes(), &ProcessingParams::default()).expect("local");

    let mut ids = Vec::new();
    for mode in ["profile", "spectrum"] {
        let mut spec = crate::helpers::small_job(1);
        spec["passes_per_iteration"] = 100.0.into();
        spec["initial_roughness"] =
            serde_json::json!({ "seed": 5, "measured": { "record": record, "mode": mode } });
        let id = app.submit_ok(&spec).await;
        ids.push(id);
    }
    for id in &ids {
        app.wait_job(id, |j| crate::helpers::status(j) == "succeeded")
            .await;
    }
    for (id, mode) in ids.iter().zip(["profile", "spectrum"]) {
        let (_, _, job) = app.get(&format!("/v1/jobs/{id}")).await;
        let data = &job["spec"]["initial_roughness"]["measured"]["data"];
        assert_eq!(data["record"], record.as_str());
        assert_eq!(data["levels_db"], levels, "{mode}: the record's levels");
        if mode == "profile" {
            let placed: Vec<f64> = data["profile_m"]
                .as_array()
                .expect("profile")
                .iter()
                .map(|v| v.as_f64().expect("number"))
                .collect();
            assert_eq!(placed.len(), 12_000);
            assert_eq!(placed[..], processed.profile.heights_m[..12_000]);
            let (status, _, p) = app.get(&format!("/v1/jobs/{id}/profile?iteration=1")).await;
            assert_eq!(status, 200, "{p}");
            let after: Vec<f64> = p["heights_m"]
                .as_array()
                .expect("heights")
                .iter()
                .map(|v| v.as_f64().expect("number"))
                .collect();
            assert_eq!(after.len(), 12_000);
            let inner = 200..11_800; // beyond the 0.1 m fades
            let (mut d2, mut p2) = (0.0, 0.0);
            for k in inner {
                d2 += (after[k] - placed[k]).powi(2);
                p2 += placed[k].powi(2);
            }
            let rel = (d2 / p2).sqrt();
            println!("profile mode: window after 100 passages differs by {rel:.2e} rms");
            assert!(rel < 0.01, "{rel}");
        } else {
            assert!(data["profile_m"].is_null());
        }
        let (status, _, m) = app.get(&format!("/v1/jobs/{id}/spectra")).await;
        assert_eq!(status, 200, "{m}");
        assert_eq!(m["values"].as_array().map(Vec::len), Some(20));
        // bit-identical to an independent run of the stored (resolved) spec
        let reference = crate::helpers::reference_run(&job["spec"]);
        let (_, _, it) = app.get(&format!("/v1/jobs/{id}/iterations/1")).await;
        let stored: railwear::engine::evolution::IterationResult =
            serde_json::from_value(it["result"].clone())
                .or_else(|_| serde_json::from_value(it.clone()))
                .expect("iteration result");
        assert_eq!(stored, reference.results[0], "{mode}: same input + seed");
        let band = |v: &Value, k: usize| {
            v.as_f64().unwrap_or(f64::NAN) - levels[k].as_f64().unwrap_or(0.0)
        };
        // spectrum mode synthesises the record's levels: the short bands, which a 6 m window
        // resolves, land within 1.5 dB of them (0.05 m and shorter)
        if mode == "spectrum" {
            for k in 7..20 {
                let diff = band(&m["values"][k][0], k);
                assert!(diff.abs() < 1.5, "band {k}: {diff:.2} dB from the record");
            }
        }
    }
    let jobs = |v: Value| v["items"].as_array().map_or(0, Vec::len);
    let before = jobs(app.get("/v1/jobs?limit=100").await.2);
    let mut bad = crate::helpers::small_job(1);
    bad["initial_roughness"] =
        serde_json::json!({ "measured": { "record": uuid::Uuid::new_v4().to_string() } });
    let (status, _, p) = app.submit(&bad).await;
    assert_eq!(status, 422, "{p}");
    assert_eq!(p["field"], "initial_roughness.measured.record");
    assert_eq!(jobs(app.get("/v1/jobs?limit=100").await.2), before);
}

#[tokio::test(flavor = "multi_thread", worker_threads = 2)]
async fn import_job_spectra_round_trip_sqlite() {
    let app = TestApp::spawn().await;
    import_job_spectra_round_trip(&app).await;
    app.stop().await;
}

#[tokio::test(flavor = "multi_thread", worker_threads = 2)]
async fn import_job_spectra_round_trip_postgres() {
    let Some(url) = crate::pg::fresh_database("import_job_spectra_round_trip").await else {
        return;
    };
    let app = TestApp::spawn_with(|c| c.database.url = Some(url)).await;
    import_job_spectra_round_trip(&app).await;
    app.stop().await;
}

/// The two committed records of the worked example (docs/measured.md): the synthetic site and
/// the same site 30 days later (made by `examples/site_after.rs` with K = 0.6 × the default in
/// three steps, plus trolley noise).
fn example_record(name: &str) -> String {
    let path = format!("{}/examples/roughness/{name}", env!("CARGO_MANIFEST_DIR"));
    std::fs::read_to_string(&path).unwrap_or_else(|e| panic!("{path}: {e}"))
}

/// The site's traffic per day (examples/roughness/site.json): 30 freight (100 axles), 50
/// regional (8) and 40 ICE (32) trains a day = 4680 wheel passages a day.
fn site_traffic() -> Value {
    serde_json::json!([
        { "train": "freight", "trains_per_day": 30 },
        { "train": "regional", "trains_per_day": 50 },
        { "train": "ice", "trains_per_day": 40 }
    ])
}

async fn calibrations_count(app: &TestApp) -> usize {
    let (status, _, page) = app.get("/v1/calibrations?limit=100").await;
    assert_eq!(status, 200, "{page}");
    page["items"].as_array().map_or(0, Vec::len)
}

/// Records → calibration → job → days to the limit → a study over the records, on one store:
/// the calibration of the committed pair finds K within the one-step bias of the truth
/// (1.5e-9; the fit's own interval, not the truth, brackets it), with R² > 0.9 over the 7
/// corrugation bands, and equals the CLI's `railwear calibrate` bit for bit; bad requests are
/// 422s naming the field with nothing stored; a job that names the calibration runs with its
/// K; its limit crossing is given in days at 4680 wheel passages a day; a study may take the
/// record as an axis and then has a `days_to_limit` column.
async fn calibrate_job_days_and_study(app: &TestApp) {
    let mut ids = Vec::new();
    for name in ["synthetic-site.csv", "synthetic-site-after.csv"] {
        let (status, _, rec) = upload(app, "", &example_record(name)).await;
        assert_eq!(status, 201, "{rec}");
        ids.push(rec["id"].as_str().expect("id").to_string());
    }
    let request = serde_json::json!({
        "name": "site A, 30 days",
        "before": ids[0], "after": ids[1],
        "between": { "days": 30 },
        "spec": { "traffic": site_traffic() }
    });
    let doc = crate::contract::document();
    let (status, ct, fit) = split(
        app.client
            .post(app.url("/v1/calibrations"))
            .json(&request)
            .send()
            .await
            .expect("POST"),
    )
    .await;
    assert_eq!(status, 201, "{fit}");
    crate::contract::check(&doc, "post", "/v1/calibrations", 201, &ct, &fit);
    let k = fit["coefficient_kg_per_n_m"].as_f64().expect("K");
    assert!((1.5e-9..1.8e-9).contains(&k), "K = {k:e}: {fit}");
    let interval = &fit["interval_95_kg_per_n_m"];
    assert!(
        interval[0].as_f64() < Some(k) && interval[1].as_f64() > Some(k),
        "{fit}"
    );
    assert!(fit["r_squared"].as_f64() > Some(0.9), "{fit}");
    assert_eq!(fit["wheel_passages"], 30.0 * 4680.0);
    assert_eq!(fit["bands"].as_array().map(Vec::len), Some(7));
    assert_eq!(fit["mode"], "profile");
    let cal = fit["id"].as_str().expect("id").to_string();
    let (status, _, shown) = app.get(&format!("/v1/calibrations/{cal}")).await;
    assert_eq!((status, &shown), (200, &fit));
    let r = app
        .client
        .get(app.url(&format!("/v1/calibrations/{cal}/chart.svg")))
        .send()
        .await
        .expect("chart");
    assert_eq!(r.status(), 200);
    assert!(r.text().await.expect("svg").contains("measured"));

    // The CLI gives the same K from the files.
    let dir = tempfile::tempdir().expect("dir");
    let spec = dir.path().join("site.json");
    std::fs::write(
        &spec,
        serde_json::json!({ "traffic": site_traffic() }).to_string(),
    )
    .expect("spec");
    let examples = format!("{}/examples/roughness", env!("CARGO_MANIFEST_DIR"));
    let out = std::process::Command::new(env!("CARGO_BIN_EXE_railwear"))
        .arg("calibrate")
        .arg(format!("{examples}/synthetic-site.csv"))
        .arg(format!("{examples}/synthetic-site-after.csv"))
        .args(["--days", "30", "--threads", "1", "--spec"])
        .arg(&spec)
        .output()
        .expect("railwear calibrate");
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    let cli: Value = serde_json::from_slice(&out.stdout).expect("json");
    assert_eq!(cli["coefficient_kg_per_n_m"], fit["coefficient_kg_per_n_m"]);
    assert_eq!(cli["bands"], fit["bands"]);

    // Bad requests: 422 naming the field, nothing stored.
    let bad = |patch: Value| {
        let mut r = request.clone();
        for (k, v) in patch.as_object().expect("object") {
            r[k] = v.clone();
        }
        r
    };
    for (body, field) in [
        (
            bad(serde_json::json!({ "before": uuid::Uuid::new_v4().to_string() })),
            "before",
        ),
        (bad(serde_json::json!({ "after": ids[0] })), "after"),
        (
            bad(serde_json::json!({ "between": { "days": 30, "wheel_passages": 1e5 } })),
            "between",
        ),
        (bad(serde_json::json!({ "spec": {} })), "between.days"),
        (
            bad(serde_json::json!({ "between": { "wheel_passages": -1 } })),
            "between.wheel_passages",
        ),
        (bad(serde_json::json!({ "seeds": [] })), "seeds"),
    ] {
        let r = app
            .client
            .post(app.url("/v1/calibrations"))
            .json(&body)
            .send()
            .await
            .expect("POST");
        let (status, _, p) = split(r).await;
        assert_eq!((status, p["field"].as_str()), (422, Some(field)), "{p}");
    }
    assert_eq!(calibrations_count(app).await, 1);

    // A job that uses the calibration, with traffic per day: its limit in days.
    let job = serde_json::json!({
        "name": "site A with its K",
        "traffic": site_traffic(),
        "iterations": 2,
        "passes_per_iteration": 5e4,
        "wear_calibration": { "id": cal }
    });
    let id = app.submit_ok(&job).await;
    app.wait_job(&id, |j| crate::helpers::status(j) == "succeeded")
        .await;
    let (_, _, stored) = app.get(&format!("/v1/jobs/{id}")).await;
    assert_eq!(
        stored["spec"]["wear"]["coefficient"],
        fit["coefficient_kg_per_n_m"]
    );
    assert_eq!(
        stored["spec"]["wear_calibration"]["coefficient_kg_per_n_m"],
        fit["coefficient_kg_per_n_m"]
    );
    assert_eq!(stored["spec"]["traffic"][0]["share"], 3000.0 / 4680.0);
    let (status, ct, limit) = app.get(&format!("/v1/jobs/{id}/limit")).await;
    assert_eq!(status, 200, "{limit}");
    crate::contract::check(&doc, "get", "/v1/jobs/{id}/limit", 200, &ct, &limit);
    let (_, ct, page) = app.get("/v1/calibrations").await;
    crate::contract::check(&doc, "get", "/v1/calibrations", 200, &ct, &page);
    assert_eq!(limit["wheel_passages_per_day"], 4680.0);
    assert_eq!(limit["iterations_stored"], 2);
    let passes = limit["passes_to_limit"].as_f64().expect("passes");
    let days = limit["days_to_limit"].as_f64().expect("days");
    assert_eq!(days, passes / 4680.0);
    // The default rail (the limit − 5 dB) gets there after some passages.
    assert!(passes > 0.0, "{limit}");
    let mut unknown = job.clone();
    unknown["wear_calibration"]["id"] = uuid::Uuid::new_v4().to_string().into();
    let (status, _, p) = app.submit(&unknown).await;
    assert_eq!(
        (status, p["field"].as_str()),
        (422, Some("wear_calibration.id")),
        "{p}"
    );

    // A study over the two records (before and after) with the site's traffic per day.
    let study = serde_json::json!({
        "name": "before and after",
        "base": { "traffic": site_traffic(), "iterations": 1, "passes_per_iteration": 2e4 },
        "axes": [{ "path": "initial_roughness.measured.record", "values": ids }],
        "seeds": 1
    });
    let r = app
        .client
        .post(app.url("/v1/studies"))
        .json(&study)
        .send()
        .await
        .expect("POST");
    let (status, _, s) = split(r).await;
    assert_eq!(status, 201, "{s}");
    let sid = s["id"].as_str().expect("id").to_string();
    let start = std::time::Instant::now();
    loop {
        let (_, _, v) = app.get(&format!("/v1/studies/{sid}")).await;
        if v["status"] == "succeeded" {
            break;
        }
        assert!(start.elapsed() < std::time::Duration::from_secs(300), "{v}");
        tokio::time::sleep(std::time::Duration::from_millis(100)).await;
    }
    let (status, ct, results) = app
        .get_when_ready(&format!("/v1/studies/{sid}/results"))
        .await;
    assert_eq!(status, 200, "{results}");
    crate::contract::check(&doc, "get", "/v1/studies/{id}/results", 200, &ct, &results);
    let columns: Vec<&str> = results["columns"]
        .as_array()
        .expect("columns")
        .iter()
        .filter_map(|c| c[0].as_str())
        .collect();
    assert!(columns.contains(&"days_to_limit"), "{columns:?}");
    // the two records and the base spec's own roughness (the baseline point)
    assert_eq!(results["rows"].as_array().map(Vec::len), Some(3));
}

#[tokio::test(flavor = "multi_thread", worker_threads = 2)]
async fn calibrate_job_days_and_study_sqlite() {
    let app = TestApp::spawn().await;
    calibrate_job_days_and_study(&app).await;
    app.stop().await;
}

#[tokio::test(flavor = "multi_thread", worker_threads = 2)]
async fn calibrate_job_days_and_study_postgres() {
    let Some(url) = crate::pg::fresh_database("calibrate_job_days_and_study").await else {
        return;
    };
    let app = TestApp::spawn_with(|c| c.database.url = Some(url)).await;
    calibrate_job_days_and_study(&app).await;
    app.stop().await;
}
