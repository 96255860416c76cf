//! The real binary: SIGKILL mid-job at several points, and SIGTERM; the job always resumes
//! after its last stored iteration and ends bit-identical to an uninterrupted run.

use std::time::Duration;

use serde_json::json;

use crate::helpers::{
    Binary, Remote, assert_stored_matches, done, open_pool, reference_run, small_job, status,
};

#[tokio::test(flavor = "multi_thread", worker_threads = 2)]
async fn sigkill_at_several_points_then_resume_bit_identical() {
    let dir = tempfile::tempdir().expect("dir");
    let db = dir.path().join("crash.db");
    let log = dir.path().join("serve.log");
    let spec = small_job(4);
    let reference = tokio::task::spawn_blocking({
        let spec = spec.clone();
        move || reference_run(&spec)
    });

    // Kill 1: while the first attempt is building its engine or computing iteration 1.
    let bin = Binary::start(&db, &log, &[]);
    let remote = Remote::of(&bin);
    let id = remote.submit(&spec).await;
    remote.wait_job(&id, |j| status(j) == "running").await;
    bin.kill();

    // Kill 2: after at least two iterations are stored (the restart first waits for the
    // dead worker's lease to expire: only expired leases are re-queued).
    let bin = Binary::start(&db, &log, &[]);
    let remote = Remote::of(&bin);
    let job = remote
        .wait_job(&id, |j| done(j) >= 2 || status(j) == "succeeded")
        .await;
    assert!(done(&job) >= 2);
    bin.kill();

    // Kill 3: right after a restart, before it could claim anything.
    let bin = Binary::start(&db, &log, &[]);
    bin.kill();

    // Last start: the job completes.
    let bin = Binary::start(&db, &log, &[]);
    let remote = Remote::of(&bin);
    let job = remote.wait_job(&id, |j| status(j) == "succeeded").await;
    assert_eq!(done(&job), 4);
    assert!(job["attempts"].as_i64().unwrap_or(0) >= 2, "{job}");
    let (code, page) = remote.get(&format!("/v1/jobs/{id}/iterations")).await;
    assert_eq!(code, 200);
    let numbers: Vec<i64> = page["items"]
        .as_array()
        .expect("items")
        .iter()
        .map(|i| i["iteration"].as_i64().unwrap_or(0))
        .collect();
    assert_eq!(numbers, vec![1, 2, 3, 4]);
    bin.kill();

    let reference = reference.await.expect("reference");
    assert_stored_matches(&db, &id, &reference).await;
}

#[tokio::test(flavor = "multi_thread", worker_threads = 2)]
async fn sigterm_stops_claiming_hands_back_and_exits_within_grace() {
    let dir = tempfile::tempdir().expect("dir");
    let db = dir.path().join("term.db");
    let log = dir.path().join("serve.log");
    let spec = small_job(8);
    let reference = tokio::task::spawn_blocking({
        let spec = spec.clone();
        move || reference_run(&spec)
    });

    let mut bin = Binary::start(&db, &log, &["--grace-secs", "20"]);
    let remote = Remote::of(&bin);
    let id = remote.submit(&spec).await;
    let mut other = small_job(2);
    other["name"] = json!("waits in the queue");
    let second = remote.submit(&other).await;
    remote.wait_job(&id, |j| done(j) >= 1).await;
    bin.terminate();
    let (exit, took) = bin.wait_exit(Duration::from_secs(60));
    assert!(exit.success(), "clean exit expected, got {exit:?}");
    assert!(took < Duration::from_secs(20), "exited after {took:?}");

    // The running job was handed back (or had just finished) with no lease; the queued one
    // was never claimed.
    let pool = open_pool(&db).await;
    let (st, owner, it): (String, Option<String>, i64) =
        sqlx::query_as("SELECT status, lease_owner, iterations_done FROM jobs WHERE id = ?")
            .bind(&id)
            .fetch_one(&pool)
            .await
            .expect("job");
    assert!(st == "queued" || st == "succeeded", "{st}");
    assert_eq!(owner, None);
    assert!(it >= 1);
    let (st2, attempts2): (String, i64) =
        sqlx::query_as("SELECT status, attempts FROM jobs WHERE id = ?")
            .bind(&second)
            .fetch_one(&pool)
            .await
            .expect("second");
    assert_eq!((st2.as_str(), attempts2), ("queued", 0));
    pool.close().await;

    // The next start completes both without waiting for any lease.
    let bin = Binary::start(&db, &log, &[]);
    let remote = Remote::of(&bin);
    let job = remote.wait_job(&id, |j| status(j) == "succeeded").await;
    assert_eq!(done(&job), 8);
    assert_eq!(
        job["attempts"], 1,
        "a handed-back attempt is not counted: {job}"
    );
    remote.wait_job(&second, |j| status(j) == "succeeded").await;
    bin.kill();
    let reference = reference.await.expect("reference");
    assert_stored_matches(&db, &id, &reference).await;
}
