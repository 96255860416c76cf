//! Bad input: each answered with problem+json, and no row written.

use serde_json::Value;

use crate::helpers::TestApp;

fn assert_problem(code: u16, ct: &str, body: &Value, want: u16) {
    assert_eq!(code, want, "{body}");
    assert_eq!(ct, "application/problem+json", "{body}");
    assert_eq!(body["status"], want, "{body}");
    for k in ["type", "title", "detail"] {
        assert!(body[k].is_string(), "problem without {k}: {body}");
    }
}

#[tokio::test(flavor = "multi_thread", worker_threads = 2)]
async fn bad_submissions_are_problems_and_write_nothing() {
    let app = TestApp::spawn_with(|c| c.api.body_limit = 4096).await;
    let json = Some("application/json");

    // 400: not JSON at all, including the non-finite tokens JSON does not have.
    for body in [
        &b"{\"iterations\": "[..],
        b"not json",
        b"{\"passes_per_iteration\": NaN}",
        b"{\"step_m\": -Infinity}",
        b"\xff\xfe",
    ] {
        let (code, ct, p) = app.post_raw("/v1/jobs", json, body.to_vec()).await;
        assert_problem(code, &ct, &p, 400);
        assert!(p.get("field").is_none(), "{p}");
    }

    // 422 naming the field path: wrong types, out of range, overflowing (non-finite) numbers,
    // unknown fields.
    let cases = [
        (r#"{"iterations": "ten"}"#, "iterations"),
        (r#"{"iterations": 2.5}"#, "iterations"),
        (r#"{"iterations": 0}"#, "iterations"),
        (r#"{"passes_per_iteration": 1e400}"#, "passes_per_iteration"),
        (
            r#"{"passes_per_iteration": -1e400}"#,
            "passes_per_iteration",
        ),
        (
            r#"{"traffic": [{"train": "freight", "share": 0.5}, {"train": "ice", "share": 1.5}]}"#,
            "traffic[1].share",
        ),
        (
            r#"{"traffic": [{"train": "tram", "share": 1}]}"#,
            "traffic[0].train",
        ),
        (r#"{"traffic": [{"train": "freight"}]}"#, "traffic[0].share"),
        (
            r#"{"traffic": [{"train": "freight", "trains_per_day": 10}, {"train": "ice", "share": 0.5}]}"#,
            "traffic[1].trains_per_day",
        ),
        (
            r#"{"traffic": [{"train": "freight", "trains_per_day": 10, "share": 0.5}, {"train": "ice", "trains_per_day": 10}]}"#,
            "traffic[0].share",
        ),
        (
            r#"{"traffic": [{"train": "freight", "trains_per_day": -1}]}"#,
            "traffic[0].trains_per_day",
        ),
        (
            r#"{"traffic": [{"train": "freight", "trains_per_day": 5, "axles_per_train": 0}]}"#,
            "traffic[0].axles_per_train",
        ),
        (
            r#"{"traffic": [{"train": {"speed_m_s": 30, "unsprung_mass_kg": 500, "static_load_n": 1e5, "wheel_spacing_m": 2}, "trains_per_day": 5}]}"#,
            "traffic[0].axles_per_train",
        ),
        (r#"{"track": {"padz": "soft"}}"#, "track.padz"),
        (r#"{"bogus": 1}"#, "bogus"),
        // A tagged choice refuses unknown fields beside its tag, the fieldless one too.
        (
            r#"{"track": {"maxwell_formulation": {"kind": "first_order", "extra": 1}}}"#,
            "track.maxwell_formulation",
        ),
        (r#"{"wear": {"friction": 5}}"#, "wear.friction"),
        (r#"[1, 2]"#, ""),
    ];
    for (body, field) in cases {
        let (code, ct, p) = app
            .post_raw("/v1/jobs", json, body.as_bytes().to_vec())
            .await;
        assert_problem(code, &ct, &p, 422);
        assert_eq!(p["field"], field, "{body}: {p}");
    }

    // 413: over the body limit.
    let big = format!("{{\"name\": \"{}\"}}", "x".repeat(10_000));
    let (code, ct, p) = app.post_raw("/v1/jobs", json, big.into_bytes()).await;
    assert_problem(code, &ct, &p, 413);

    // 415: wrong or missing content type.
    for ct_sent in [
        Some("text/plain"),
        Some("application/x-www-form-urlencoded"),
        None,
    ] {
        let (code, ct, p) = app.post_raw("/v1/jobs", ct_sent, b"{}".to_vec()).await;
        assert_problem(code, &ct, &p, 415);
    }

    // Bad query and path parameters, unknown routes and methods: problem+json too.
    for (path, want) in [
        ("/v1/jobs?limit=0", 400),
        ("/v1/jobs?limit=x", 400),
        ("/v1/jobs?status=lost", 400),
        ("/v1/jobs?cursor=abc", 400),
        ("/v1/jobs?unknown=1", 400),
        ("/v1/nothing", 404),
        ("/v1/receptance?pads=medium", 400),
        ("/v1/receptance?from=NaN", 422),
        ("/v1/receptance?to=inf", 422),
        ("/v1/receptance?points=0", 422),
    ] {
        let (code, ct, p) = app.get(path).await;
        assert_problem(code, &ct, &p, want);
    }
    let (_, _, p) = app.get("/v1/receptance?from=NaN").await;
    assert_eq!(p["field"], "from");
    let r = app
        .client
        .put(app.url("/v1/jobs"))
        .send()
        .await
        .expect("PUT");
    let (code, ct, p) = crate::helpers::split(r).await;
    assert_problem(code, &ct, &p, 405);

    assert_eq!(app.job_rows().await, 0, "no bad request wrote a row");
    let (code, _, page) = app.get("/v1/jobs").await;
    assert_eq!(code, 200);
    assert_eq!(page["items"], serde_json::json!([]));
    app.stop().await;
}
