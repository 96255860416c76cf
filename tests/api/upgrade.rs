//! Upgrades: a database written by the previous release — an SQLite file and a PostgreSQL
//! dump, committed under `tests/fixtures/upgrade/` — opens with this release, which runs its
//! migrations, shows every job, iteration, study, optimisation and roughness record as the
//! previous release showed them (each stored answer is a subset of today's: a release may
//! add fields, never change or drop one), and resumes the job that was left queued to the
//! same bits as a fresh engine run.
//!
//! The fixtures are written by `cargo test --release --test api -- --ignored
//! write_upgrade_fixtures` (PostgreSQL: with `RAILWEAR_TEST_DATABASE_URL` set). Write them
//! again only with the release that is about to become the previous one: a new release must
//! pass on the old files. The committed ones were written at schema version 20261218000000
//! (the migrations of release f24762e, unchanged since).

use std::path::{Path, PathBuf};
use std::process::Command;
use std::time::Duration;

use railwear::engine::spec::parse_spec;
use railwear::service::config::DatabaseArgs;
use railwear::service::store::{Inserted, NewJob, Store};
use serde_json::{Value, json};

use crate::helpers::{
    Binary, Remote, WAIT, assert_rows_match, assert_stored_matches, reference_run, small_job,
    status,
};

fn fixtures() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join("tests/fixtures/upgrade")
}

/// The job left queued in the fixtures (a study or optimisation run is never left queued).
/// The previous release stored it normalised, with the default tangential contact of its
/// time, quasi-steady Carter: an upgrade keeps the model a job was submitted with.
fn queued_job() -> Value {
    let mut spec = small_job(2);
    spec["name"] = json!("queued before the upgrade");
    spec["initial_roughness"] = json!({ "seed": 5 });
    spec["wear"] = json!({ "tangential": "quasi_steady" });
    spec
}

/// Every resource the fixtures hold, as paths of GET answers, in a stable order.
async fn answer_paths(remote: &Remote) -> Vec<String> {
    let mut paths = vec![
        "/v1/jobs?limit=100".to_string(),
        "/v1/studies?limit=100".to_string(),
        "/v1/optimisations?limit=100".to_string(),
        "/v1/roughness?limit=100".to_string(),
    ];
    let (_, jobs) = remote.get("/v1/jobs?limit=100").await;
    for job in jobs["items"].as_array().into_iter().flatten() {
        let id = job["id"].as_str().unwrap_or("");
        paths.push(format!("/v1/jobs/{id}"));
        paths.push(format!("/v1/jobs/{id}/iterations"));
        let n = job["progress"]["iteration"].as_i64().unwrap_or(0);
        for i in 1..=n {
            paths.push(format!("/v1/jobs/{id}/iterations/{i}"));
        }
        if n > 0 {
            // Every 100th sample of the stored window profile (the whole answer is 0.5 MB).
            paths.push(format!("/v1/jobs/{id}/profile?decimate=100"));
        }
    }
    let (_, studies) = remote.get("/v1/studies?limit=100").await;
    for s in studies["items"].as_array().into_iter().flatten() {
        let id = s["id"].as_str().unwrap_or("");
        paths.push(format!("/v1/studies/{id}"));
        paths.push(format!("/v1/studies/{id}/results"));
    }
    let (_, opts) = remote.get("/v1/optimisations?limit=100").await;
    for o in opts["items"].as_array().into_iter().flatten() {
        let id = o["id"].as_str().unwrap_or("");
        paths.push(format!("/v1/optimisations/{id}"));
        paths.push(format!("/v1/optimisations/{id}/result"));
    }
    let (_, records) = remote.get("/v1/roughness?limit=100").await;
    for r in records["items"].as_array().into_iter().flatten() {
        let id = r["id"].as_str().unwrap_or("");
        paths.push(format!("/v1/roughness/{id}"));
    }
    paths
}

/// `{path: answer}` of every resource.
async fn answers(remote: &Remote) -> serde_json::Map<String, Value> {
    let mut out = serde_json::Map::new();
    for path in answer_paths(remote).await {
        let (code, body) = remote.get(&path).await;
        assert_eq!(code, 200, "{path}: {body}");
        out.insert(path, body);
    }
    out
}

/// The arrays of a study's results indexed by its columns (`columns`, each row's `metrics`
/// and `robust`, `best`): a release may add a results column (a new metric of
/// `engine::study::METRICS`, appended after the old ones), so they may grow at the end.
const COLUMN_ARRAYS: [&str; 4] = [".columns", ".metrics", ".robust", ".best"];

/// `old` is contained in `new`: every key of an object with a contained value, arrays of the
/// same length element by element (a results column array may grow at its end), everything
/// else equal.
fn assert_contained(old: &Value, new: &Value, at: &str) {
    match (old, new) {
        (Value::Object(o), Value::Object(n)) => {
            for (k, v) in o {
                let Some(w) = n.get(k) else {
                    panic!("{at}.{k}: gone after the upgrade (was {v})");
                };
                assert_contained(v, w, &format!("{at}.{k}"));
            }
        }
        (Value::Array(o), Value::Array(n)) => {
            if COLUMN_ARRAYS.iter().any(|a| at.ends_with(a)) && at.contains("/results") {
                assert!(o.len() <= n.len(), "{at}: columns dropped");
            } else {
                assert_eq!(o.len(), n.len(), "{at}: length changed");
            }
            for (i, (v, w)) in o.iter().zip(n).enumerate() {
                assert_contained(v, w, &format!("{at}[{i}]"));
            }
        }
        _ => assert_eq!(old, new, "{at} changed"),
    }
}

/// Puts a queued job into the store at `url` directly (no service running, so none picks it
/// up); its id.
async fn insert_queued(url: &str) -> String {
    let store = Store::open(&DatabaseArgs::at(url)).await.expect("store");
    let scenario = parse_spec(&queued_job().to_string())
        .expect("spec")
        .validate()
        .expect("valid");
    let job = NewJob::of_scenario(&scenario, 5, None, None).expect("new job");
    let id = match store.insert_job(job).await.expect("insert") {
        Inserted::Created(row) => row.id.to_string(),
        Inserted::Existing(row) => row.id.to_string(),
    };
    store.close().await;
    id
}

/// Fills the store behind `bin` with a finished job, a study, an optimisation and a
/// roughness record; then stops it, leaves a job queued and writes `{store}-answers.json`.
async fn fill_and_record(bin: Binary, url: &str, store: &str) {
    let remote = Remote::of(&bin);
    let job = remote.submit(&small_job(2)).await;
    remote.wait_job(&job, |j| status(j) == "succeeded").await;
    let post = |path: &'static str, body: Value| {
        let (client, base) = (remote.client.clone(), remote.base.clone());
        async move {
            let r = client
                .post(format!("{base}{path}"))
                .json(&body)
                .send()
                .await
                .expect("POST");
            let (code, _, v) = crate::helpers::split(r).await;
            assert_eq!(code, 201, "{path}: {v}");
            v["id"].as_str().expect("id").to_string()
        }
    };
    let study = post("/v1/studies", crate::studies::tiny_study()).await;
    let mut optimisation = crate::optimisations::tiny_optimisation();
    optimisation["seeds"] = json!([1]);
    let opt = post("/v1/optimisations", optimisation).await;
    let csv = crate::roughness::synthetic_csv(6.0, 7);
    let r = remote
        .client
        .post(format!("{}/v1/roughness?name=site%20A", remote.base))
        .header("content-type", "text/csv")
        .body(csv)
        .send()
        .await
        .expect("POST record");
    assert_eq!(r.status().as_u16(), 201);
    for (path, want) in [
        (format!("/v1/studies/{study}"), "succeeded"),
        (format!("/v1/optimisations/{opt}"), "succeeded"),
    ] {
        let start = std::time::Instant::now();
        loop {
            let (_, v) = remote.get(&path).await;
            if status(&v) == want {
                break;
            }
            assert!(start.elapsed() < 3 * WAIT, "{path}: {v}");
            tokio::time::sleep(Duration::from_millis(200)).await;
        }
    }
    let recorded = answers(&remote).await;
    drop(remote);
    bin.kill();
    let queued = insert_queued(url).await;
    let file = json!({ "queued_job": queued, "answers": recorded });
    std::fs::write(
        fixtures().join(format!("{store}-answers.json")),
        serde_json::to_string_pretty(&file).expect("json") + "\n",
    )
    .expect("write answers");
}

#[tokio::test(flavor = "multi_thread", worker_threads = 2)]
#[ignore = "writes the committed fixtures; run with the release that becomes the previous one"]
async fn write_upgrade_fixtures() {
    let dir = tempfile::tempdir().expect("dir");
    let live = dir.path().join("live.db");
    let url = format!("sqlite://{}", live.display());
    let bin = Binary::start(&url, &dir.path().join("sqlite.log"), &[]);
    fill_and_record(bin, &url, "sqlite").await;
    let out = fixtures().join("sqlite.db");
    let _ = std::fs::remove_file(&out);
    railwear::service::store::backup::backup(&url, &out)
        .await
        .expect("compact copy");

    let Some(pg) = crate::pg::fresh_database("write_upgrade_fixtures").await else {
        return;
    };
    let bin = Binary::start(&pg, &dir.path().join("pg.log"), &[]);
    fill_and_record(bin, &pg, "postgres").await;
    let sql = fixtures().join("postgres.sql");
    let out = Command::new("pg_dump")
        .args(["--format=plain", "--no-owner", "--no-privileges", "--file"])
        .arg(&sql)
        .args(["--dbname", &pg])
        .output()
        .expect("pg_dump runs");
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
}

fn recorded(store: &str) -> (String, serde_json::Map<String, Value>) {
    let text = std::fs::read_to_string(fixtures().join(format!("{store}-answers.json")))
        .expect("the committed answers");
    let v: Value = serde_json::from_str(&text).expect("answers JSON");
    let queued = v["queued_job"].as_str().expect("queued_job").to_string();
    let answers = v["answers"].as_object().expect("answers").clone();
    (queued, answers)
}

/// Starts this release on the old database: every recorded answer is contained in today's;
/// the queued job runs; its id.
async fn upgrade_and_compare(db: &str, log: &Path, store: &str) -> String {
    let (queued, old) = recorded(store);
    let bin = Binary::start(db, log, &[]);
    let remote = Remote::of(&bin);
    remote.wait_job(&queued, |j| status(j) == "succeeded").await;
    for (path, was) in &old {
        let (code, now) = remote.get_when_ready(path).await;
        assert_eq!(code, 200, "{path}: {now}");
        if path.starts_with("/v1/jobs?") {
            // The list now also holds the queued job, finished: newest first.
            let items = now["items"].as_array().expect("items");
            assert_eq!(items[0]["id"], queued.as_str());
            let rest = json!({ "items": items[1..].to_vec() });
            assert_contained(&json!({ "items": was["items"] }), &rest, path);
            continue;
        }
        assert_contained(was, &now, path);
    }
    drop(remote);
    bin.kill();
    queued
}

#[tokio::test(flavor = "multi_thread", worker_threads = 2)]
async fn an_sqlite_database_of_the_previous_release_upgrades_keeps_everything_and_resumes() {
    let dir = tempfile::tempdir().expect("dir");
    let db = dir.path().join("old.db");
    std::fs::copy(fixtures().join("sqlite.db"), &db).expect("copy the fixture");
    let queued = upgrade_and_compare(
        db.to_str().expect("utf-8"),
        &dir.path().join("serve.log"),
        "sqlite",
    )
    .await;
    let want = tokio::task::spawn_blocking(|| reference_run(&queued_job()))
        .await
        .expect("reference");
    assert_stored_matches(&db, &queued, &want).await;
}

#[tokio::test(flavor = "multi_thread", worker_threads = 2)]
async fn a_postgres_dump_of_the_previous_release_upgrades_keeps_everything_and_resumes() {
    let test = "a_postgres_dump_of_the_previous_release_upgrades_keeps_everything_and_resumes";
    let Some(url) = crate::pg::fresh_database(test).await else {
        return;
    };
    let out = Command::new("psql")
        .args(["--quiet", "--set", "ON_ERROR_STOP=1", "--file"])
        .arg(fixtures().join("postgres.sql"))
        .args(["--dbname", &url])
        .output()
        .expect("psql runs (PostgreSQL's client tools)");
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    let dir = tempfile::tempdir().expect("dir");
    let queued = upgrade_and_compare(&url, &dir.path().join("serve.log"), "postgres").await;
    let want = tokio::task::spawn_blocking(|| reference_run(&queued_job()))
        .await
        .expect("reference");
    let pool = crate::pg::pool(&url).await;
    let rows = crate::pg::stored_rows(&pool, &queued).await;
    pool.close().await;
    assert_rows_match(&rows, &want);
}
