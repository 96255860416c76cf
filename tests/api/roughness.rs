//! Measured roughness over HTTP: upload a record, read its spectrum (JSON, CSV, chart), list
//! and delete; every bad-file class is a 422 naming line and column, with nothing stored.

use railwear::physics::bands::default_initial_spectrum_db;
use railwear::physics::roughness::synthesize;
use serde_json::Value;

use crate::helpers::TestApp;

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
