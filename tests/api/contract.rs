//! The OpenAPI contract: every served route is documented, every documented operation is
//! served, and the main responses validate against the document's schemas (a small JSON
//! Schema subset: $ref, type, enum, const, required, properties, additionalProperties: false,
//! items, minItems/maxItems, minimum/maximum, oneOf, anyOf, and contentMediaType
//! `application/json` with contentSchema for JSON carried in a string, as in the SSE events).

use serde_json::{Value, json};

use crate::helpers::{TestApp, small_job, status};

/// Every route the router serves, by hand next to `railwear::service::routes::router`.
const SERVED: &[(&str, &str)] = &[
    ("post", "/v1/jobs"),
    ("get", "/v1/jobs"),
    ("get", "/v1/jobs/{id}"),
    ("delete", "/v1/jobs/{id}"),
    ("post", "/v1/jobs/{id}/cancel"),
    ("get", "/v1/jobs/{id}/events"),
    ("get", "/v1/jobs/{id}/iterations"),
    ("get", "/v1/jobs/{id}/iterations/{n}"),
    ("get", "/v1/jobs/{id}/spectra"),
    ("get", "/v1/jobs/{id}/profile"),
    ("get", "/v1/jobs/{id}/receptance"),
    ("get", "/v1/jobs/{id}/charts/{chart}"),
    ("post", "/v1/studies"),
    ("get", "/v1/studies"),
    ("get", "/v1/studies/{id}"),
    ("delete", "/v1/studies/{id}"),
    ("post", "/v1/studies/{id}/cancel"),
    ("get", "/v1/studies/{id}/events"),
    ("get", "/v1/studies/{id}/results"),
    ("get", "/v1/studies/{id}/charts/{chart}"),
    ("get", "/ui/studies/{id}"),
    ("post", "/v1/optimisations"),
    ("get", "/v1/optimisations"),
    ("get", "/v1/optimisations/{id}"),
    ("delete", "/v1/optimisations/{id}"),
    ("post", "/v1/optimisations/{id}/cancel"),
    ("get", "/v1/optimisations/{id}/events"),
    ("get", "/v1/optimisations/{id}/result"),
    ("get", "/v1/optimisations/{id}/charts/{chart}"),
    ("get", "/ui/optimisations/{id}"),
    ("get", "/v1/decay"),
    ("get", "/v1/jobs/{id}/decay"),
    ("get", "/v1/receptance"),
    ("get", "/v1/reference/roughness-limit"),
    ("post", "/v1/roughness"),
    ("get", "/v1/roughness"),
    ("get", "/v1/roughness/{id}"),
    ("delete", "/v1/roughness/{id}"),
    ("get", "/v1/roughness/{id}/chart.svg"),
    ("post", "/v1/calibrations"),
    ("get", "/v1/calibrations"),
    ("get", "/v1/calibrations/{id}"),
    ("delete", "/v1/calibrations/{id}"),
    ("get", "/v1/calibrations/{id}/chart.svg"),
    ("get", "/v1/jobs/{id}/limit"),
    ("get", "/v1/jobs/{id}/noise"),
    ("get", "/"),
    ("get", "/ui/jobs/{id}"),
    ("get", "/ui/roughness"),
    ("get", "/ui/app.js"),
    ("get", "/ui/style.css"),
    ("get", "/ui/defaults.json"),
    ("get", "/ui/labels.json"),
    ("get", "/healthz"),
    ("get", "/readyz"),
    ("get", "/openapi.yaml"),
    ("get", "/metrics"),
];

pub fn document() -> Value {
    let text = include_str!("../../api/openapi.yaml");
    let yaml: serde_yaml_ng::Value = serde_yaml_ng::from_str(text).expect("openapi.yaml parses");
    serde_json::to_value(yaml).expect("as JSON")
}

fn resolve<'a>(doc: &'a Value, schema: &'a Value) -> &'a Value {
    match schema.get("$ref").and_then(Value::as_str) {
        Some(r) => {
            let ptr = r.trim_start_matches('#');
            let target = doc
                .pointer(ptr)
                .unwrap_or_else(|| panic!("dangling $ref {r}"));
            resolve(doc, target)
        }
        None => schema,
    }
}

fn type_ok(t: &str, v: &Value) -> bool {
    match t {
        "null" => v.is_null(),
        "boolean" => v.is_boolean(),
        "integer" => v.is_i64() || v.is_u64(),
        "number" => v.is_number(),
        "string" => v.is_string(),
        "array" => v.is_array(),
        "object" => v.is_object(),
        other => panic!("unknown type {other}"),
    }
}

/// Errors of `v` against `schema`, with JSON paths.
fn validate(doc: &Value, schema: &Value, v: &Value, path: &str, errors: &mut Vec<String>) {
    let s = resolve(doc, schema);
    if let Some(one) = s.get("oneOf").and_then(Value::as_array) {
        let ok = one.iter().filter(|alt| {
            let mut e = Vec::new();
            validate(doc, alt, v, path, &mut e);
            e.is_empty()
        });
        if ok.count() != 1 {
            errors.push(format!("{path}: matches not exactly one of oneOf"));
        }
    }
    if let Some(any) = s.get("anyOf").and_then(Value::as_array) {
        let ok = any.iter().any(|alt| {
            let mut e = Vec::new();
            validate(doc, alt, v, path, &mut e);
            e.is_empty()
        });
        if !ok {
            errors.push(format!("{path}: matches none of anyOf"));
        }
    }
    if let Some(c) = s.get("const")
        && c != v
    {
        errors.push(format!("{path}: {v} is not {c}"));
    }
    if let (Some(text), Some(inner)) = (v.as_str(), s.get("contentSchema"))
        && s.get("contentMediaType").and_then(Value::as_str) == Some("application/json")
    {
        match serde_json::from_str::<Value>(text) {
            Ok(parsed) => validate(doc, inner, &parsed, &format!("{path}(json)"), errors),
            Err(e) => errors.push(format!("{path}: not JSON ({e})")),
        }
    }
    match s.get("type") {
        Some(Value::String(t)) if !type_ok(t, v) => errors.push(format!("{path}: {v} is not {t}")),
        Some(Value::Array(ts)) if !ts.iter().filter_map(Value::as_str).any(|t| type_ok(t, v)) => {
            errors.push(format!("{path}: {v} is none of {ts:?}"))
        }
        _ => {}
    }
    if let Some(e) = s.get("enum").and_then(Value::as_array)
        && !e.contains(v)
    {
        errors.push(format!("{path}: {v} not in {e:?}"));
    }
    if let (Some(x), Some(min)) = (v.as_f64(), s.get("minimum").and_then(Value::as_f64))
        && x < min
    {
        errors.push(format!("{path}: {x} < {min}"));
    }
    if let (Some(x), Some(max)) = (v.as_f64(), s.get("maximum").and_then(Value::as_f64))
        && x > max
    {
        errors.push(format!("{path}: {x} > {max}"));
    }
    if let Some(obj) = v.as_object() {
        for r in s
            .get("required")
            .and_then(Value::as_array)
            .into_iter()
            .flatten()
        {
            let k = r.as_str().unwrap_or("");
            if !obj.contains_key(k) {
                errors.push(format!("{path}: missing {k}"));
            }
        }
        let props = s.get("properties").and_then(Value::as_object);
        for (k, val) in obj {
            match props.and_then(|p| p.get(k)) {
                Some(ps) => validate(doc, ps, val, &format!("{path}.{k}"), errors),
                None if s.get("additionalProperties") == Some(&Value::Bool(false)) => {
                    errors.push(format!("{path}: undocumented property {k}"))
                }
                None if props.is_some() => {
                    errors.push(format!("{path}: undocumented property {k}"))
                }
                None => {}
            }
        }
    }
    if let Some(arr) = v.as_array() {
        if let Some(min) = s.get("minItems").and_then(Value::as_u64)
            && (arr.len() as u64) < min
        {
            errors.push(format!("{path}: {} items < {min}", arr.len()));
        }
        if let Some(max) = s.get("maxItems").and_then(Value::as_u64)
            && (arr.len() as u64) > max
        {
            errors.push(format!("{path}: {} items > {max}", arr.len()));
        }
        if let Some(items) = s.get("items") {
            for (i, x) in arr.iter().enumerate() {
                validate(doc, items, x, &format!("{path}[{i}]"), errors);
            }
        }
    }
}

/// Checks a response against the documented schema of (method, path template, status).
pub fn check(
    doc: &Value,
    method: &str,
    template: &str,
    code: u16,
    content_type: &str,
    body: &Value,
) {
    let op = &doc["paths"][template][method];
    assert!(op.is_object(), "{method} {template} is not documented");
    let resp = resolve(doc, &op["responses"][code.to_string()]);
    assert!(
        resp.is_object(),
        "{method} {template}: status {code} is not documented"
    );
    let media = content_type.split(';').next().unwrap_or("").trim();
    let schema = &resp["content"][media]["schema"];
    assert!(
        schema.is_object(),
        "{method} {template} {code}: media type {media} is not documented"
    );
    let mut errors = Vec::new();
    validate(doc, schema, body, "$", &mut errors);
    assert!(
        errors.is_empty(),
        "{method} {template} {code}: {errors:#?}\n{body}"
    );
}

/// The study axis paths of the document are exactly the paths the service accepts (those of
/// the job spec, without the seed, which `seeds` varies): the schema lets a generator pick a
/// real field, and says what a client may name.
#[test]
fn the_documented_study_paths_are_the_job_spec_fields() {
    let doc = document();
    let mut documented: Vec<String> = doc["components"]["schemas"]["StudyPath"]["enum"]
        .as_array()
        .expect("StudyPath has an enum")
        .iter()
        .map(|v| v.as_str().expect("a path is a string").to_string())
        .collect();
    documented.sort();
    let mut served: Vec<String> = railwear::engine::study::valid_paths()
        .into_iter()
        .filter(|p| p != "initial_roughness.seed")
        .collect();
    served.sort();
    served.dedup();
    let missing: Vec<&String> = served.iter().filter(|p| !documented.contains(p)).collect();
    let extra: Vec<&String> = documented.iter().filter(|p| !served.contains(p)).collect();
    assert!(
        missing.is_empty() && extra.is_empty(),
        "StudyPath: not documented {missing:?}; documented but not accepted {extra:?}"
    );
}

/// The numeric study paths of the document (where an axis may give a `range`) are the ones
/// the engine names ([`railwear::engine::study::numeric_paths`]), all of them study paths.
#[test]
fn the_documented_numeric_study_paths_are_the_numeric_spec_fields() {
    let doc = document();
    let mut documented: Vec<String> = doc["components"]["schemas"]["NumericStudyPath"]["enum"]
        .as_array()
        .expect("NumericStudyPath has an enum")
        .iter()
        .map(|v| v.as_str().expect("a path is a string").to_string())
        .collect();
    documented.sort();
    let mut served: Vec<String> = railwear::engine::study::numeric_paths()
        .into_iter()
        .filter(|p| p != "initial_roughness.seed")
        .collect();
    served.sort();
    assert_eq!(documented, served);
    let all = doc["components"]["schemas"]["StudyPath"]["enum"]
        .as_array()
        .expect("StudyPath has an enum");
    for p in &documented {
        assert!(all.iter().any(|a| a == p), "{p} is not a StudyPath");
    }
}

/// Each study path has its own `values` variant of `StudyAxis` (written by
/// `tools/study_axes.py`, with one `range` variant per range path beside) whose values are
/// that field's own schema: the default spec's value of every field it
/// holds is valid there, and values the service refuses (a tuning below 100 Hz, a train
/// that does not exist, a fractional bay count) are invalid there too.
#[test]
fn each_study_path_has_an_axis_variant_typed_like_its_field() {
    let doc = document();
    let paths: Vec<&str> = doc["components"]["schemas"]["StudyPath"]["enum"]
        .as_array()
        .expect("StudyPath has an enum")
        .iter()
        .map(|v| v.as_str().expect("a path is a string"))
        .collect();
    let variants = doc["components"]["schemas"]["StudyAxis"]["oneOf"]
        .as_array()
        .expect("StudyAxis has a oneOf");
    let items_of = |path: &str| -> &Value {
        let found: Vec<&Value> = variants
            .iter()
            .filter(|v| {
                v["properties"]["path"]["const"] == path
                    && v["properties"]["values"]["type"] == "array"
            })
            .collect();
        assert_eq!(found.len(), 1, "{path}: {} `values` variants", found.len());
        &found[0]["properties"]["values"]["items"]
    };
    let default = serde_json::to_value(railwear::engine::spec::JobSpec::default())
        .expect("the default spec as JSON");
    let mut checked = 0;
    for path in &paths {
        let items = items_of(path);
        if let Some(value) = railwear::engine::study::path::get_path(&default, path) {
            let mut errors = Vec::new();
            validate(&doc, items, value, path, &mut errors);
            assert!(errors.is_empty(), "{path} = {value}: {errors:?}");
            checked += 1;
        }
    }
    assert!(checked > 60, "only {checked} default values checked");
    for (path, bad) in [
        ("track.tuning_hz", json!(50.0)),
        ("traffic[0].train", json!("tram")),
        ("track.bays", json!(12.5)),
        ("track.pads", json!(3)),
        ("wear.friction", json!(-0.1)),
    ] {
        let mut errors = Vec::new();
        validate(&doc, items_of(path), &bad, path, &mut errors);
        assert!(!errors.is_empty(), "{path} = {bad} is valid in its variant");
    }
}

#[test]
fn every_route_is_documented_and_every_documented_operation_is_served() {
    let doc = document();
    assert_eq!(doc["openapi"], "3.1.0");
    let mut documented = Vec::new();
    for (path, item) in doc["paths"].as_object().expect("paths") {
        for m in ["get", "post", "put", "patch", "delete"] {
            if item.get(m).is_some() {
                documented.push((m.to_string(), path.clone()));
            }
        }
    }
    let mut served: Vec<(String, String)> = SERVED
        .iter()
        .map(|(m, p)| (m.to_string(), p.to_string()))
        .collect();
    documented.sort();
    served.sort();
    assert_eq!(documented, served);
    // The validator itself works.
    let event = json!({ "$ref": "#/components/schemas/JobEvent" });
    for bad in [
        json!({ "event": "iteration", "id": "1", "data": "not json" }),
        json!({ "event": "iteration", "id": "1", "data": "{\"iteration\": 1}" }),
        json!({ "event": "end", "data": "{\"deleted\": false}" }),
        json!({ "event": "progress", "data": "{}" }),
    ] {
        let mut e = Vec::new();
        validate(&doc, &event, &bad, "$", &mut e);
        assert!(!e.is_empty(), "{bad} passed");
    }
    let mut e = Vec::new();
    validate(
        &doc,
        &event,
        &json!({ "event": "end", "data": "{\"deleted\": true}" }),
        "$",
        &mut e,
    );
    assert!(e.is_empty(), "{e:?}");
    let mut e = Vec::new();
    validate(
        &doc,
        &json!({ "$ref": "#/components/schemas/Problem" }),
        &json!({ "type": 1 }),
        "$",
        &mut e,
    );
    assert!(e.len() >= 4, "{e:?}");
}

/// Readable without a token even with `--protect-reads` (documented with `security: []`).
const PUBLIC: &[&str] = &[
    "/healthz",
    "/readyz",
    "/openapi.yaml",
    "/",
    "/ui/jobs/{id}",
    "/ui/studies/{id}",
    "/ui/optimisations/{id}",
    "/ui/roughness",
    "/ui/app.js",
    "/ui/style.css",
    "/ui/defaults.json",
    "/ui/labels.json",
];

#[test]
fn authentication_and_limits_are_documented() {
    let doc = document();
    let scheme = &doc["components"]["securitySchemes"]["bearerAuth"];
    assert_eq!(scheme["type"], "http");
    assert_eq!(scheme["scheme"], "bearer");
    // The default service is open, so no operation requires the token unconditionally:
    // every non-public one lists it as optional, and `x-railwear-auth` says when it is needed.
    let optional = json!([{}, { "bearerAuth": [] }]);
    for (method, path) in SERVED {
        let op = &doc["paths"][path][method];
        let security = &op["security"];
        let unauthorized = &op["responses"]["401"];
        if PUBLIC.contains(path) {
            assert_eq!(security, &json!([]), "{method} {path}");
            assert!(unauthorized.is_null(), "{method} {path} is public");
            continue;
        }
        assert_eq!(
            unauthorized["$ref"], "#/components/responses/Unauthorized",
            "{method} {path} must document 401"
        );
        assert_eq!(
            security, &optional,
            "{method} {path}: the token is optional on the default (open) service"
        );
        let when = if *method == "get" {
            "protect-reads"
        } else {
            "api-token"
        };
        assert_eq!(
            op["x-railwear-auth"], when,
            "{method} {path}: reads need the token with --protect-reads, writes with --api-token"
        );
    }
    let www = &doc["components"]["responses"]["Unauthorized"]["headers"]["WWW-Authenticate"];
    assert!(www.is_object(), "401 documents WWW-Authenticate");
    let submit = &doc["paths"]["/v1/jobs"]["post"]["responses"];
    for code in ["413", "415", "422", "429"] {
        assert!(submit[code].is_object(), "POST /v1/jobs documents {code}");
    }
    let too_many = resolve(&doc, &submit["429"]);
    assert!(
        too_many["headers"]["Retry-After"].is_object(),
        "429 documents Retry-After"
    );
    let metrics = &doc["paths"]["/metrics"]["get"]["responses"]["200"]["content"];
    assert!(metrics["text/plain"].is_object(), "/metrics is text/plain");
}

#[tokio::test(flavor = "multi_thread", worker_threads = 2)]
async fn refusals_and_metrics_match_the_document() {
    let doc = document();
    let app = TestApp::spawn_with(|c| {
        c.api.api_token = Some(railwear::service::config::ApiToken::new("contract-token"));
        c.api.protect_reads = true;
    })
    .await;
    let (code, ct, body) = app.submit(&small_job(1)).await;
    assert_eq!(code, 401);
    check(&doc, "post", "/v1/jobs", code, &ct, &body);
    let (code, ct, body) = app.get("/v1/jobs").await;
    check(&doc, "get", "/v1/jobs", code, &ct, &body);
    let (code, ct, body) = app.get("/metrics").await;
    check(&doc, "get", "/metrics", code, &ct, &body);
    let r = app
        .client
        .get(app.url("/metrics"))
        .bearer_auth("contract-token")
        .send()
        .await
        .expect("metrics");
    assert_eq!(r.status(), 200);
    let ct = r.headers()["content-type"]
        .to_str()
        .unwrap_or("")
        .to_string();
    let text = r.text().await.expect("text");
    check(&doc, "get", "/metrics", 200, &ct, &json!(text));
    app.stop().await;
}

#[tokio::test(flavor = "multi_thread", worker_threads = 2)]
async fn responses_match_the_documented_schemas() {
    let doc = document();
    let app = TestApp::spawn().await;

    // Every documented operation is served: none answers with the router's fallback or 405.
    let id = app.submit_ok(&small_job(2)).await;
    for (method, template) in SERVED {
        let path = template.replace("{id}", &id).replace("{n}", "1");
        let m = reqwest::Method::from_bytes(method.to_uppercase().as_bytes()).expect("method");
        let req = app.client.request(m, app.url(&path));
        // Do not really delete or cancel the job here.
        let req = if *method == "delete" || template.ends_with("/cancel") {
            app.client.request(
                reqwest::Method::from_bytes(method.to_uppercase().as_bytes()).expect("m"),
                app.url(&template.replace("{id}", "unknown")),
            )
        } else if *template == "/v1/jobs/{id}/events" {
            req.header("Last-Event-ID", "999999")
        } else if *method == "post" {
            req.json(&small_job(1))
        } else {
            req
        };
        let r = if *template == "/v1/jobs/{id}/events" {
            // The stream stays open: only look at the head.
            let r = req.send().await.expect("send");
            assert_eq!(r.status(), 200);
            assert!(
                r.headers()["content-type"]
                    .to_str()
                    .unwrap_or("")
                    .starts_with("text/event-stream")
            );
            continue;
        } else {
            req.send().await.expect("send")
        };
        let (code, _, body) = crate::helpers::split(r).await;
        assert_ne!(code, 405, "{method} {template}");
        if code == 404 {
            assert_ne!(
                body["detail"], "route not found",
                "{method} {template} is not served"
            );
        }
    }

    // Main responses against their schemas.
    let (code, ct, job) = app.submit(&small_job(2)).await;
    check(&doc, "post", "/v1/jobs", code, &ct, &job);
    let id2 = job["id"].as_str().expect("id").to_string();
    app.wait_job(&id, |j| status(j) == "succeeded").await;
    app.wait_job(&id2, |j| status(j) == "succeeded").await;
    let cases = [
        ("/v1/jobs/{id}", format!("/v1/jobs/{id}")),
        ("/v1/jobs", "/v1/jobs?limit=2".to_string()),
        (
            "/v1/jobs/{id}/iterations",
            format!("/v1/jobs/{id}/iterations"),
        ),
        (
            "/v1/jobs/{id}/iterations/{n}",
            format!("/v1/jobs/{id}/iterations/2"),
        ),
        ("/v1/jobs/{id}/spectra", format!("/v1/jobs/{id}/spectra")),
        (
            "/v1/jobs/{id}/spectra",
            format!("/v1/jobs/{id}/spectra?quantity=force&wheel=trailing"),
        ),
        (
            "/v1/jobs/{id}/spectra",
            format!("/v1/jobs/{id}/spectra?quantity=growth"),
        ),
        (
            "/v1/jobs/{id}/profile",
            format!("/v1/jobs/{id}/profile?decimate=100"),
        ),
        (
            "/v1/reference/roughness-limit",
            "/v1/reference/roughness-limit".to_string(),
        ),
        ("/v1/receptance", "/v1/receptance?points=50".to_string()),
        (
            "/v1/receptance",
            "/v1/receptance?points=50&pads=stiff&damper=lumped_mass".to_string(),
        ),
        ("/healthz", "/healthz".to_string()),
        ("/readyz", "/readyz".to_string()),
        ("/v1/jobs/{id}", "/v1/jobs/nope".to_string()),
        (
            "/v1/jobs/{id}/iterations/{n}",
            format!("/v1/jobs/{id}/iterations/7"),
        ),
        ("/v1/receptance", "/v1/receptance?to=inf".to_string()),
        (
            "/v1/jobs/{id}/receptance",
            format!("/v1/jobs/{id}/receptance?points=50"),
        ),
        (
            "/v1/jobs/{id}/receptance",
            format!("/v1/jobs/{id}/receptance?from=0"),
        ),
        (
            "/v1/jobs/{id}/charts/{chart}",
            "/v1/jobs/nope/charts/growth.svg".to_string(),
        ),
        ("/ui/defaults.json", "/ui/defaults.json".to_string()),
        ("/ui/labels.json", "/ui/labels.json".to_string()),
        (
            "/v1/decay",
            "/v1/decay?damper=lumped_mass&rail_damping=hysteretic".to_string(),
        ),
        ("/v1/decay", "/v1/decay?tuning_hz=1e9".to_string()),
        (
            "/v1/decay",
            "/v1/decay?damper=lumped_mass&clip_length_m=0".to_string(),
        ),
        ("/v1/decay", "/v1/decay?clip_length_m=0.9".to_string()),
        ("/v1/jobs/{id}/decay", format!("/v1/jobs/{id}/decay")),
        ("/v1/jobs/{id}/noise", format!("/v1/jobs/{id}/noise")),
        (
            "/v1/jobs/{id}/noise",
            format!("/v1/jobs/{id}/noise?margin_db=0"),
        ),
    ];
    for (template, path) in cases {
        let (code, ct, body) = app.get(&path).await;
        check(&doc, "get", template, code, &ct, &body);
    }
    // A job's decay rate takes the job's own rail loss factor unless the query gives one.
    let mut lossy = small_job(1);
    lossy["track"] = serde_json::json!({"rail": {"loss_factor": 0.03}});
    let lossy_id = app.submit_ok(&lossy).await;
    let (code, _, d) = app.get(&format!("/v1/jobs/{lossy_id}/decay")).await;
    assert_eq!(code, 200, "{d}");
    assert_eq!(d["method"], "hysteretic");
    assert_eq!(d["rail_loss_factor"], 0.03);
    let (_, _, d) = app
        .get(&format!("/v1/jobs/{lossy_id}/decay?loss_factor=0.02"))
        .await;
    assert_eq!(d["rail_loss_factor"], 0.02);
    // The absorber's clip: 0.3 m by default, 0 the point absorber, whose 1250 Hz band
    // collapses (docs/model.md §2.2: 1.41 against 6.75 dB/m on soft pads); out of range is
    // refused naming the field.
    let (code, _, clipped) = app.get("/v1/decay?damper=lumped_mass").await;
    assert_eq!(code, 200, "{clipped}");
    assert_eq!(clipped["clip_length_m"], 0.3);
    let (code, _, point) = app
        .get("/v1/decay?damper=lumped_mass&clip_length_m=0")
        .await;
    assert_eq!(code, 200, "{point}");
    assert_eq!(point["clip_length_m"], 0.0);
    let band_1250 = |d: &serde_json::Value| {
        let i = d["band_centre_hz"]
            .as_array()
            .and_then(|b| b.iter().position(|f| f.as_f64() == Some(1250.0)))
            .expect("a 1250 Hz band");
        d["decay_rate_db_per_m"][i].as_f64().expect("a rate")
    };
    assert!(
        band_1250(&point) < 2.0 && band_1250(&clipped) > 5.0,
        "point {} clipped {}",
        band_1250(&point),
        band_1250(&clipped)
    );
    let (code, _, refused) = app.get("/v1/decay?clip_length_m=0.9").await;
    assert!(matches!(code, 400 | 422), "{code} {refused}");
    assert!(refused.to_string().contains("clip_length_m"), "{refused}");
    // A cached receptance answers the same JSON.
    let (_, _, a) = app.get("/v1/receptance?points=50").await;
    let (_, _, b) = app.get("/v1/receptance?points=50").await;
    assert_eq!(a, b);
    assert_eq!(a["pads"], "soft");
    assert_eq!(a["frequency_hz"].as_array().map(Vec::len), Some(50));

    let r = app
        .client
        .post(app.url(&format!("/v1/jobs/{id}/cancel")))
        .send()
        .await
        .expect("cancel");
    let (code, ct, body) = crate::helpers::split(r).await;
    check(&doc, "post", "/v1/jobs/{id}/cancel", code, &ct, &body);
    let (code, ct, body) = app
        .post_raw(
            "/v1/jobs",
            Some("application/json"),
            b"{\"iterations\": -1}".to_vec(),
        )
        .await;
    check(&doc, "post", "/v1/jobs", code, &ct, &body);
    let r = app
        .client
        .get(app.url("/openapi.yaml"))
        .send()
        .await
        .expect("yaml");
    assert_eq!(r.status(), 200);
    assert_eq!(
        r.text().await.expect("text"),
        include_str!("../../api/openapi.yaml")
    );
    app.stop().await;
}

/// Parses a complete `text/event-stream` body as a client does: events separated by blank
/// lines, `event`, `data` (lines joined by newlines) and `id` fields, comments ignored.
pub(crate) fn parse_events(text: &str) -> Vec<Value> {
    let mut events = Vec::new();
    let mut fields = serde_json::Map::new();
    let mut data: Vec<&str> = Vec::new();
    for line in text.lines().chain(std::iter::once("")) {
        if line.is_empty() {
            if !data.is_empty() {
                fields.insert("data".into(), json!(data.join("\n")));
                fields.entry("event").or_insert_with(|| json!("message"));
                events.push(Value::Object(std::mem::take(&mut fields)));
            }
            fields.clear();
            data.clear();
            continue;
        }
        if line.starts_with(':') {
            continue;
        }
        let (name, value) = line.split_once(':').unwrap_or((line, ""));
        let value = value.strip_prefix(' ').unwrap_or(value);
        match name {
            "data" => data.push(value),
            "event" | "id" => {
                fields.insert(name.into(), json!(value));
            }
            _ => {}
        }
    }
    events
}

#[tokio::test(flavor = "multi_thread", worker_threads = 2)]
async fn event_stream_and_document_match_their_schemas() {
    let doc = document();
    let app = TestApp::spawn().await;
    let id = app.submit_ok(&small_job(2)).await;
    app.wait_job(&id, |j| status(j) == "succeeded").await;

    // A finished job's stream: every iteration, then `end`, then it closes.
    let r = app
        .client
        .get(app.url(&format!("/v1/jobs/{id}/events")))
        .send()
        .await
        .expect("events");
    assert_eq!(r.status(), 200);
    let ct = r.headers()["content-type"]
        .to_str()
        .unwrap_or("")
        .to_string();
    let text = r.text().await.expect("stream closes after end");
    let events = parse_events(&text);
    let kinds: Vec<&str> = events
        .iter()
        .map(|e| e["event"].as_str().unwrap_or(""))
        .collect();
    assert_eq!(kinds, ["iteration", "iteration", "end"], "{text}");
    assert_eq!(events[1]["id"], "2");
    for e in &events {
        check(&doc, "get", "/v1/jobs/{id}/events", 200, &ct, e);
    }

    // The document itself, parsed, against the schema of its own response.
    let r = app
        .client
        .get(app.url("/openapi.yaml"))
        .send()
        .await
        .expect("yaml");
    let ct = r.headers()["content-type"]
        .to_str()
        .unwrap_or("")
        .to_string();
    let text = r.text().await.expect("text");
    let yaml: serde_yaml_ng::Value = serde_yaml_ng::from_str(&text).expect("served YAML parses");
    let parsed = serde_json::to_value(yaml).expect("as JSON");
    check(&doc, "get", "/openapi.yaml", 200, &ct, &parsed);
    app.stop().await;
}
