//! Backups and restores with a job computing during the backup, on both stores: the real
//! binary's `railwear backup` / `railwear restore` on SQLite, `pg_dump` / `pg_restore` on
//! PostgreSQL (README, "Backups"). The restored store holds every job; the job that was
//! computing resumes from its last backed-up iteration to the same bits as an uninterrupted
//! engine run.

use std::process::{Command, Output};

use serde_json::{Value, json};

use crate::helpers::{
    Binary, Reference, Remote, StoredRow, assert_rows_match, assert_stored_matches, done,
    reference_run, small_job, status,
};

fn railwear(args: &[&str]) -> Output {
    Command::new(env!("CARGO_BIN_EXE_railwear"))
        .args(args)
        .output()
        .expect("railwear runs")
}

fn stderr(o: &Output) -> String {
    String::from_utf8_lossy(&o.stderr).into_owned()
}

/// A job that computes for several seconds: 20 iterations of 1e4 regional passages.
fn long_job() -> Value {
    let mut spec = small_job(20);
    spec["name"] = json!("computing during the backup");
    spec
}

/// The reference runs of the short and the long job (off the async threads).
async fn references() -> (Reference, Reference) {
    tokio::task::spawn_blocking(|| (reference_run(&small_job(2)), reference_run(&long_job())))
        .await
        .expect("reference runs")
}

/// Submits a short job (waits for it) and the long one (waits for its first iteration); the
/// two ids.
async fn finished_and_computing(remote: &Remote) -> (String, String) {
    let short = remote.submit(&small_job(2)).await;
    remote.wait_job(&short, |j| status(j) == "succeeded").await;
    let long = remote.submit(&long_job()).await;
    remote.wait_job(&long, |j| done(j) >= 1).await;
    (short, long)
}

/// The long job is still computing after the backup was taken: the backup was taken with a
/// job computing.
async fn assert_still_computing(remote: &Remote, id: &str) {
    let (_, job) = remote.get(&format!("/v1/jobs/{id}")).await;
    assert_eq!(status(&job), "running", "{job}");
    assert!(done(&job) < 20, "{job}");
}

#[tokio::test(flavor = "multi_thread", worker_threads = 2)]
async fn sqlite_backup_while_a_job_computes_restores_and_resumes_to_the_same_bits() {
    let dir = tempfile::tempdir().expect("dir");
    let live = dir.path().join("live.db");
    let copy = dir.path().join("backup.db");
    let bin = Binary::start(&live, &dir.path().join("live.log"), &[]);
    let remote = Remote::of(&bin);
    let (short, long) = finished_and_computing(&remote).await;

    let live_s = live.to_str().expect("utf-8");
    let copy_s = copy.to_str().expect("utf-8");
    let out = railwear(&["backup", "--db", live_s, "--out", copy_s]);
    assert!(out.status.success(), "{}", stderr(&out));
    assert_still_computing(&remote, &long).await;
    let contents: Value = serde_json::from_slice(&out.stdout).expect("JSON contents");
    assert_eq!(contents["rows"]["jobs"], 2, "{contents}");
    assert!(
        contents["rows"]["iterations"].as_i64() >= Some(3),
        "{contents}"
    );

    // What an operator can get wrong: exit status 2 and a line that says so.
    let again = railwear(&["backup", "--db", live_s, "--out", copy_s]);
    assert_eq!(again.status.code(), Some(2));
    assert!(stderr(&again).contains("exists"), "{}", stderr(&again));
    let busy = railwear(&["restore", copy_s, "--db", live_s, "--force"]);
    assert_eq!(busy.status.code(), Some(2));
    assert!(
        stderr(&busy).contains("open in another process"),
        "{}",
        stderr(&busy)
    );
    let over = railwear(&["restore", copy_s, "--db", live_s]);
    assert_eq!(over.status.code(), Some(2));
    assert!(stderr(&over).contains("--force"), "{}", stderr(&over));
    let pg = railwear(&["backup", "--db", "postgres://u@127.0.0.1/x", "--out", "x"]);
    assert_eq!(pg.status.code(), Some(2));
    assert!(stderr(&pg).contains("pg_dump"), "{}", stderr(&pg));
    let missing = railwear(&["restore", "no-such.db", "--db", "target.db"]);
    assert_eq!(missing.status.code(), Some(2));

    remote.wait_job(&long, |j| status(j) == "succeeded").await;
    drop(remote);
    bin.kill();

    // Restored into a new file, served: both jobs there, the computing one resumes.
    let restored = dir.path().join("restored.db");
    let restored_s = restored.to_str().expect("utf-8");
    let out = railwear(&["restore", copy_s, "--db", restored_s]);
    assert!(out.status.success(), "{}", stderr(&out));
    serve_restored(&restored, &dir.path().join("restored.log"), &long).await;

    let (want_short, want_long) = references().await;
    assert_stored_matches(&restored, &short, &want_short).await;
    assert_stored_matches(&restored, &long, &want_long).await;
    assert_stored_matches(&live, &long, &want_long).await;
}

/// Serves the restored store `db`: both jobs are there, and the one that was computing at
/// backup time resumes and finishes.
async fn serve_restored(db: impl AsRef<std::ffi::OsStr>, log: &std::path::Path, long: &str) {
    let bin = Binary::start(db, log, &[]);
    let remote = Remote::of(&bin);
    let (_, page) = remote.get("/v1/jobs").await;
    assert_eq!(page["items"].as_array().map(Vec::len), Some(2), "{page}");
    remote.wait_job(long, |j| status(j) == "succeeded").await;
    drop(remote);
    bin.kill();
}

fn tool(name: &str, args: &[&str]) {
    let out = Command::new(name)
        .args(args)
        .output()
        .unwrap_or_else(|e| panic!("{name} runs (PostgreSQL's client tools): {e}"));
    assert!(out.status.success(), "{name}: {}", stderr(&out));
}

async fn stored_rows(url: &str, job: &str) -> Vec<StoredRow> {
    let pool = crate::pg::pool(url).await;
    let rows = crate::pg::stored_rows(&pool, job).await;
    pool.close().await;
    rows
}

#[tokio::test(flavor = "multi_thread", worker_threads = 2)]
async fn postgres_pg_dump_while_a_job_computes_restores_and_resumes_to_the_same_bits() {
    let test = "postgres_pg_dump_while_a_job_computes_restores_and_resumes_to_the_same_bits";
    let Some(live) = crate::pg::fresh_database(test).await else {
        return;
    };
    let dir = tempfile::tempdir().expect("dir");
    let dump = dir.path().join("railwear.dump");
    let dump_s = dump.to_str().expect("utf-8");
    let bin = Binary::start(&live, &dir.path().join("live.log"), &[]);
    let remote = Remote::of(&bin);
    let (short, long) = finished_and_computing(&remote).await;
    // The README's commands.
    tool(
        "pg_dump",
        &["--format=custom", "--file", dump_s, "--dbname", &live],
    );
    assert_still_computing(&remote, &long).await;
    remote.wait_job(&long, |j| status(j) == "succeeded").await;
    drop(remote);
    bin.kill();

    let Some(restored) = crate::pg::fresh_database(test).await else {
        return;
    };
    tool(
        "pg_restore",
        &[
            "--no-owner",
            "--no-privileges",
            "--dbname",
            &restored,
            dump_s,
        ],
    );
    serve_restored(&restored, &dir.path().join("restored.log"), &long).await;

    let (want_short, want_long) = references().await;
    assert_rows_match(&stored_rows(&restored, &short).await, &want_short);
    assert_rows_match(&stored_rows(&restored, &long).await, &want_long);
}
