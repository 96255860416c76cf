//! The queue itself: leases, fencing, the reaper and bounded attempts, on a real file.

use railwear::service::config::ServeArgs;
use railwear::service::queue::{self, IterationRecord, QueueError};
use railwear::service::store::{Inserted, JobId, NewJob, Store, now_ms};

use crate::helpers::open_pool;

fn new_job(name: &str, max_attempts: u32) -> NewJob {
    NewJob {
        name: name.to_string(),
        spec_json: "{}".to_string(),
        train_labels_json: "[\"a\"]".to_string(),
        iterations: 2,
        passes_per_iteration: 1.0,
        max_attempts,
        idempotency_key: None,
        max_queued: None,
    }
}

fn record(iteration: u32) -> IterationRecord {
    IterationRecord {
        iteration,
        cumulative_passes: f64::from(iteration),
        result_json: "{}".to_string(),
        roughness_db: vec![0.0; 20],
        growth_per_pass: vec![0.0; 20],
        force_db: vec![0.0; 40],
        mean_depth_m: 0.0,
        rms_fluctuation_m: 0.0,
        max_fluctuation_m: 0.0,
        contact_lost: false,
        window_x0_m: 0.0,
        dx_m: 5e-4,
        window_profile: vec![0.0; 4],
        resume_profile: vec![0; 32],
    }
}

async fn insert(store: &Store, name: &str, max_attempts: u32) -> JobId {
    match store
        .insert_job(new_job(name, max_attempts))
        .await
        .expect("insert")
    {
        Inserted::Created(r) => r.id,
        Inserted::Existing(_) => panic!("no key, no existing job"),
    }
}

#[tokio::test(flavor = "multi_thread", worker_threads = 2)]
async fn leases_fence_writes_and_the_reaper_requeues_only_expired_ones() {
    let dir = tempfile::tempdir().expect("dir");
    let path = dir.path().join("q.db");
    let store = Store::open(&ServeArgs::with_db(path.display().to_string()))
        .await
        .expect("open");
    let a = insert(&store, "a", 5).await;
    let b = insert(&store, "b", 1).await;

    // Claims go oldest first, one job per claim.
    let ca = queue::claim(&store, "owner-a", 60_000)
        .await
        .expect("claim")
        .expect("a");
    let cb = queue::claim(&store, "owner-b", 60_000)
        .await
        .expect("claim")
        .expect("b");
    assert_eq!((ca.id, cb.id), (a, b));
    assert!(
        queue::claim(&store, "owner-c", 60_000)
            .await
            .expect("claim")
            .is_none()
    );

    // Both leases are live: the reaper touches neither.
    let r = queue::reap(&store, None).await.expect("reap");
    assert_eq!((r.requeued, r.ended), (0, 0));

    // Iterations are fenced on the previous one: 2 before 1 is refused, 1 twice is refused.
    assert!(matches!(
        queue::store_iteration(&store, &ca, &record(2), 60_000).await,
        Err(QueueError::LeaseLost)
    ));
    queue::store_iteration(&store, &ca, &record(1), 60_000)
        .await
        .expect("store 1");
    assert!(matches!(
        queue::store_iteration(&store, &ca, &record(1), 60_000).await,
        Err(QueueError::LeaseLost)
    ));

    // Expire a's lease (its worker "died"): the reaper re-queues a, and only a.
    let pool = open_pool(&path).await;
    sqlx::query("UPDATE jobs SET lease_expires_ms = ? WHERE id = ?")
        .bind(now_ms() - 1)
        .bind(a.to_string())
        .execute(&pool)
        .await
        .expect("expire");
    let r = queue::reap(&store, None).await.expect("reap");
    assert_eq!((r.requeued, r.ended), (1, 0));
    // The old owner is fenced out of every write.
    assert!(matches!(
        queue::heartbeat(&store, &a, "owner-a", 60_000).await,
        Err(QueueError::LeaseLost)
    ));
    assert!(matches!(
        queue::store_iteration(&store, &ca, &record(2), 60_000).await,
        Err(QueueError::LeaseLost)
    ));
    assert!(matches!(
        queue::fail(&store, &ca, "x".to_string()).await,
        Err(QueueError::LeaseLost)
    ));
    // b's live lease still renews.
    queue::heartbeat(&store, &b, "owner-b", 60_000)
        .await
        .expect("b heartbeat");

    // A new claim resumes after the stored iteration and counts a second attempt.
    let ca2 = queue::claim(&store, "owner-a2", 60_000)
        .await
        .expect("claim")
        .expect("a again");
    assert_eq!((ca2.id, ca2.iterations_done, ca2.attempt), (a, 1, 2));
    let (i, passes, bytes) = queue::load_state(&store, &a)
        .await
        .expect("state")
        .expect("stored");
    assert_eq!((i, passes, bytes.len()), (1, 1.0, 32));
    let after = queue::store_iteration(&store, &ca2, &record(2), 60_000)
        .await
        .expect("store 2");
    assert_eq!(after, queue::AfterStore::Finished);
    let (status, done): (String, i64) =
        sqlx::query_as("SELECT status, iterations_done FROM jobs WHERE id = ?")
            .bind(a.to_string())
            .fetch_one(&pool)
            .await
            .expect("a");
    assert_eq!((status.as_str(), done), ("succeeded", 2));

    // b is out of attempts (max 1): an expired lease fails it instead of re-queuing.
    sqlx::query("UPDATE jobs SET lease_expires_ms = ? WHERE id = ?")
        .bind(now_ms() - 1)
        .bind(b.to_string())
        .execute(&pool)
        .await
        .expect("expire");
    let r = queue::reap(&store, None).await.expect("reap");
    assert_eq!((r.requeued, r.ended), (0, 1));
    let (status, error): (String, Option<String>) =
        sqlx::query_as("SELECT status, error FROM jobs WHERE id = ?")
            .bind(b.to_string())
            .fetch_one(&pool)
            .await
            .expect("b");
    assert_eq!(status, "failed");
    assert!(error.unwrap_or_default().contains("attempt 1 of 1"));

    // Retention removes finished jobs older than the limit, with their iterations.
    sqlx::query("UPDATE jobs SET finished_ms = finished_ms - 10000")
        .execute(&pool)
        .await
        .expect("age");
    let r = queue::reap(&store, Some(5_000)).await.expect("reap");
    assert_eq!(r.purged, 2);
    let left: i64 = sqlx::query_scalar("SELECT COUNT(*) FROM iterations")
        .fetch_one(&pool)
        .await
        .expect("count");
    assert_eq!(left, 0);
    pool.close().await;
    store.close().await;
}
