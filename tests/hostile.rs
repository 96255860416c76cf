//! Heavy and hostile load on the real `railwear serve` binary with its default settings
//! (open, SQLite, one worker): while a job computes, 16 anonymous clients ask for 15 s for
//! expensive reads that miss every cache (`examples/hostile/attack.rs`). The job must not be
//! starved of CPU (the scheduler's own account of its iterations), every refusal must be fast
//! and say when to retry, nothing may time out, and no computation may outlive its client.
//!
//! A test binary of its own: cargo runs test binaries one after another, so no other test
//! shares the machine's two cores with the timed job.

#[path = "../examples/hostile/attack.rs"]
mod attack;

use std::path::Path;
use std::time::{Duration, Instant};

use attack::{
    AttackConfig, Server, attack, cpu_account, job_spec, metric, poll_latencies, quantile, run_job,
};

/// Iterations of the timed job (≈ 0.8 s each undisturbed on a 2-core machine).
const ITERATIONS: u32 = 5;

#[tokio::test(flavor = "multi_thread", worker_threads = 2)]
async fn sixteen_anonymous_clients_cannot_starve_the_job_or_outlive_their_requests() {
    let server = Server::start(Path::new(env!("CARGO_BIN_EXE_railwear")), &[]).expect("serve");
    let base = server.base.clone();
    let client = reqwest::Client::new();
    // Warm-up: the probe track's context (modal basis) is built once, by this job.
    run_job(&client, &base, &job_spec(1, 1))
        .await
        .expect("warm-up job");
    let before = cpu_account(&client, &base).await;
    let undisturbed = run_job(&client, &base, &job_spec(ITERATIONS, 2))
        .await
        .expect("undisturbed job");
    let (cpu_undisturbed, wait_undisturbed) = since(cpu_account(&client, &base).await, before);

    // Half the example's 30 s: the timed job (about 5 s under attack, 8 s on a loaded CI
    // machine) still runs inside it with room to spare, and the attack's other checks
    // (refusals, timeouts, abandoned computations) see some 2 000 requests.
    let cfg = AttackConfig {
        duration: Duration::from_secs(15),
        ..AttackConfig::default()
    };
    let started = Instant::now();
    let attacking = {
        let base = base.clone();
        let cfg = cfg.clone();
        tokio::spawn(async move { attack(&base, &cfg).await })
    };
    // The timed job is submitted while the attack runs (it lasts 15 s, the job about 4 s).
    let polls = {
        let client = client.clone();
        let base = base.clone();
        tokio::spawn(async move {
            // Job polls are cheap reads of a job that exists: the warm-up job.
            let list: serde_json::Value = client
                .get(format!("{base}/v1/jobs?limit=1"))
                .send()
                .await
                .expect("list")
                .json()
                .await
                .expect("list body");
            let id = list["items"][0]["id"]
                .as_str()
                .unwrap_or_default()
                .to_string();
            poll_latencies(&client, &base, &id, started + Duration::from_secs(12)).await
        })
    };
    let before = cpu_account(&client, &base).await;
    let disturbed = run_job(&client, &base, &job_spec(ITERATIONS, 3))
        .await
        .expect("job under attack");
    let (cpu_disturbed, wait_disturbed) = since(cpu_account(&client, &base).await, before);
    let during_attack = started.elapsed() < cfg.duration;
    let report = attacking.await.expect("attack");
    let polls = polls.await.expect("polls");

    // Wall time per second of the job's own CPU work: what starvation adds.
    let stretch_undisturbed = undisturbed / cpu_undisturbed;
    let stretch_disturbed = disturbed / cpu_disturbed;
    eprintln!(
        "job: undisturbed {undisturbed:.2} s wall, {cpu_undisturbed:.2} s on a CPU, \
         {wait_undisturbed:.3} s waiting; under attack {disturbed:.2} s wall, \
         {cpu_disturbed:.2} s on a CPU, {wait_disturbed:.3} s waiting (wall ratio {:.2}, \
         wall per CPU-second {stretch_undisturbed:.3} → {stretch_disturbed:.3}); \
         answers {:?}; gave up {}; refusals p99 {:.1} ms; polls p99 {:.1} ms",
        disturbed / undisturbed,
        report.by_status,
        report.gave_up,
        quantile(&report.refusal_latencies, 0.99) * 1e3,
        quantile(&polls, 0.99) * 1e3
    );
    assert!(during_attack, "the timed job ran while the attack lasted");
    // The job's guarantee is the CPU: under attack it may wait for one at most a quarter of
    // the time it computes more than it waited undisturbed, and its wall time per second of its own work grows at most
    // 1.25×. Its raw wall time is not asserted: on a shared VM the CPU time of the same
    // iterations varies by ±25 % from run to run, undisturbed, and rises further when the
    // other core computes, through the caches and memory the cores share (measured on this
    // machine type: 0.62–1.07 s per iteration undisturbed, 1.03–1.13 s under attack, with
    // 0.05 s of waiting). No scheduling policy removes that; the wall ratio is reported
    // above and by `examples/hostile_load.rs`.
    assert!(
        cpu_disturbed > 0.0 && cpu_undisturbed > 0.0,
        "the scheduler accounted the job's iterations"
    );
    // The waiting the attack adds: on a machine some other process keeps busy the job waits
    // for a CPU undisturbed too (measured 8.2 s in 2.0 s of computing at a load of 7), and
    // that waiting is not the attack's.
    assert!(
        wait_disturbed <= wait_undisturbed + 0.25 * cpu_disturbed,
        "under attack the job waited {wait_disturbed:.2} s for a CPU in {cpu_disturbed:.2} s \
         of computing ({wait_undisturbed:.2} s undisturbed)"
    );
    assert!(
        stretch_disturbed <= 1.25 * stretch_undisturbed,
        "wall time per CPU-second {stretch_disturbed:.3} under attack, \
         {stretch_undisturbed:.3} undisturbed"
    );
    assert_eq!(
        report.count(408),
        0,
        "no request timed out: {:?}",
        report.by_status
    );
    let refused = report.count(429) + report.count(503);
    assert!(
        refused > 0,
        "the attack was refused in part: {:?}",
        report.by_status
    );
    assert!(
        report.count(200) > 0,
        "some requests were computed: {:?}",
        report.by_status
    );
    for (status, n) in &report.by_status {
        assert!(
            matches!(status, 200 | 429 | 503),
            "{n} answers with status {status}: {:?}",
            report.by_status
        );
    }
    assert_eq!(
        report.refusals_without_retry_after, 0,
        "every refusal says when to retry"
    );
    let slowest = quantile(&report.refusal_latencies, 1.0);
    assert!(
        slowest <= 1.0,
        "every refusal within 1 s (slowest {slowest:.3} s)"
    );
    assert!(!polls.is_empty());

    // Every client has left. What was computing for a client that left stops soon after it
    // left: the pool's overrun histogram has nothing above its 5 s bucket. (Typically all
    // stop within 0.1 s — checkpoints are a few ms of CPU apart — but the pool runs at nice 19
    // beside the job's nice-0 thread, so on a loaded 2-core machine the CPU-milliseconds to
    // the next checkpoint can take over a second of wall time: a fresh-clone CI run saw one
    // of 42 at 1–2 s. The bound says "the computation ended with its client", not a latency.)
    // (How many were abandoned depends on the machine's speed; the deterministic check that
    // an abandoned computation stops is `tests/api/admission.rs`.)
    let abandoned = metric(&client, &base, "railwear_compute_abandoned_total")
        .await
        .expect("abandoned counter");
    eprintln!("abandoned computations: {abandoned}");
    let within = metric(
        &client,
        &base,
        "railwear_compute_overrun_seconds_bucket{le=\"5\"}",
    )
    .await
    .expect("overrun bucket");
    let all = metric(&client, &base, "railwear_compute_overrun_seconds_count")
        .await
        .expect("overrun count");
    assert_eq!(
        within, all,
        "every abandoned computation stopped within 5 s"
    );
    // And nothing computes any more once the last answer is out.
    let deadline = Instant::now() + Duration::from_secs(2);
    loop {
        let running = metric(&client, &base, "railwear_compute_running")
            .await
            .expect("running gauge");
        if running == 0.0 {
            break;
        }
        assert!(
            Instant::now() < deadline,
            "{running} computations still running"
        );
        tokio::time::sleep(Duration::from_millis(20)).await;
    }
}

/// What the scheduler account gained since `before` (both must have been read).
fn since(now: Option<(f64, f64)>, before: Option<(f64, f64)>) -> (f64, f64) {
    let ((c1, w1), (c0, w0)) = now.zip(before).expect("the iteration CPU counters");
    (c1 - c0, w1 - w0)
}
