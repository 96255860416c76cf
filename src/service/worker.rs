//! Workers: claim a job, build its engine and run its iterations on blocking threads (at most
//! `--workers` CPU tasks at once, shared with receptance requests), storing each iteration
//! through the fenced queue. Cancellation and shutdown are cooperative, between iterations.
//!
//! Logs: every line of a job run is inside a `job` span (`job_id`, `attempt`), every line of
//! an iteration inside an `iteration` span (`iteration`); each finished iteration logs
//! `iteration finished` with its compute and store times. Metrics: the compute time of each
//! iteration (`railwear_iteration_duration_seconds`) and each run that lost its lease
//! (`railwear_lease_losses_total`).

use std::ops::Range;
use std::sync::Arc;
use std::sync::atomic::{AtomicUsize, Ordering};
use std::time::{Duration, Instant};

use tokio::sync::Semaphore;
use tokio_util::sync::CancellationToken;
use tracing::Instrument;

use super::store::{AfterStore, Claimed, IterationRecord, Reaped, StoreError};
use super::store::{force_layout, scenario_of};
use crate::engine::evolution::{Engine, IterationResult, State};
use crate::engine::spec::PROFILE_DX_M;
use crate::service::state::AppState;
use crate::service::thread_time::ThreadTimes;

/// Why a CPU task did not return a value.
#[derive(Debug, thiserror::Error)]
pub enum CpuError {
    /// The CPU pool is closed (shutting down).
    #[error("the CPU pool is closed")]
    Closed,
    /// The task panicked.
    #[error("the computation panicked")]
    Panicked,
}

/// Runs `f` on the blocking pool once one of the `--workers` CPU permits is free, inside the
/// caller's tracing span.
pub async fn run_cpu<T, F>(cpu: &Arc<Semaphore>, f: F) -> Result<T, CpuError>
where
    T: Send + 'static,
    F: FnOnce() -> T + Send + 'static,
{
    let permit = cpu
        .clone()
        .acquire_owned()
        .await
        .map_err(|_| CpuError::Closed)?;
    let span = tracing::Span::current();
    tokio::task::spawn_blocking(move || {
        let _permit = permit;
        span.in_scope(f)
    })
    .await
    .map_err(|_| CpuError::Panicked)
}

/// Longest wait between retries while the database is unreachable.
const MAX_BACKOFF: Duration = Duration::from_secs(5);

/// Stores an iteration, retrying with backoff while the database is unreachable
/// ([`StoreError::is_transient`]) until it answers, the lease turns out lost, or the service shuts
/// down. The write is fenced, so a retry after the lease moved on changes nothing.
async fn store_with_retry(
    state: &AppState,
    claim: &Claimed,
    rec: &IterationRecord,
) -> Result<AfterStore, StoreError> {
    let lease_ms = state.config.queue.lease_ms();
    let mut backoff = Duration::from_millis(100);
    loop {
        match state.store.store_iteration(claim, rec, lease_ms).await {
            Err(e) if e.is_transient() && !state.shutdown.is_cancelled() => {
                tracing::warn!(error = %e, retry_ms = backoff.as_millis() as u64,
                    "database unreachable; retrying the iteration's write");
                tokio::select! {
                    _ = state.shutdown.cancelled() => return Err(e),
                    _ = tokio::time::sleep(backoff) => {}
                }
                backoff = (backoff * 2).min(MAX_BACKOFF);
            }
            other => return other,
        }
    }
}

/// Keeps `alive` counting the running worker loops (for `/readyz`).
struct AliveGuard(Arc<AtomicUsize>);

impl Drop for AliveGuard {
    fn drop(&mut self) {
        self.0.fetch_sub(1, Ordering::SeqCst);
    }
}

/// One worker loop: claim, run, repeat, until `shutdown`.
pub async fn worker_loop(state: AppState, index: u32) {
    state.workers_alive.fetch_add(1, Ordering::SeqCst);
    let _alive = AliveGuard(state.workers_alive.clone());
    let notify = state.hub.submitted();
    let poll = Duration::from_millis(state.config.queue.poll_ms.max(10));
    let lease_ms = state.config.queue.lease_ms();
    tracing::info!(worker = index, "worker started");
    // Wait after a failed claim: doubled per consecutive failure, up to MAX_BACKOFF.
    let mut backoff = poll;
    while !state.shutdown.is_cancelled() {
        let notified = notify.notified();
        tokio::pin!(notified);
        notified.as_mut().enable();
        let owner = format!("w{index}-{}", uuid::Uuid::new_v4());
        let wait = match state.store.claim(&owner, lease_ms).await {
            Ok(Some(claim)) => {
                backoff = poll;
                let span = tracing::info_span!("job", job_id = %claim.id, attempt = claim.attempt);
                run_job(&state, claim).instrument(span).await;
                continue;
            }
            Ok(None) => {
                backoff = poll;
                poll
            }
            Err(e) => {
                tracing::error!(error = %e, retry_ms = backoff.as_millis() as u64, "claim failed");
                let wait = backoff;
                backoff = (backoff * 2).min(MAX_BACKOFF);
                wait
            }
        };
        tokio::select! {
            _ = state.shutdown.cancelled() => break,
            _ = &mut notified => {}
            _ = tokio::time::sleep(wait) => {}
        }
    }
    tracing::info!(worker = index, "worker stopped");
}

/// The reaper loop: re-queues expired leases and applies retention, until `shutdown`.
pub async fn reaper_loop(state: AppState) {
    let period =
        Duration::from_millis((state.config.queue.lease_ms() / 2).clamp(200, 60_000) as u64);
    let retention = match state.config.queue.retention_hours {
        0 => None,
        h => Some(i64::try_from(h.saturating_mul(3_600_000)).unwrap_or(i64::MAX)),
    };
    loop {
        match state.store.reap(retention).await {
            Ok(r) if r != Reaped::default() => {
                tracing::info!(
                    requeued = r.requeued,
                    ended = r.ended,
                    purged = r.purged,
                    "reaper"
                );
                state.hub.job_submitted();
            }
            Ok(_) => {}
            Err(e) => tracing::error!(error = %e, "reaper failed"),
        }
        tokio::select! {
            _ = state.shutdown.cancelled() => break,
            _ = tokio::time::sleep(period) => {}
        }
    }
}

async fn heartbeat_loop(
    state: AppState,
    claim: Claimed,
    stop: CancellationToken,
    lost: CancellationToken,
) {
    let lease_ms = state.config.queue.lease_ms();
    let period = Duration::from_millis((lease_ms / 3).max(100) as u64);
    loop {
        tokio::select! {
            _ = stop.cancelled() => return,
            _ = tokio::time::sleep(period) => {}
        }
        match state
            .store
            .heartbeat(&claim.id, &claim.owner, lease_ms)
            .await
        {
            Ok(()) => {}
            Err(StoreError::LeaseLost) => {
                tracing::warn!("lease lost; stopping this job");
                lost.cancel();
                return;
            }
            Err(e) => tracing::warn!(error = %e, "heartbeat failed"),
        }
    }
}

/// How a job run ended (for the log).
#[derive(Debug)]
enum Ended {
    Succeeded,
    Cancelled,
    HandedBack,
    Failed(String),
    LeaseLost,
    Store(StoreError),
}

async fn run_job(state: &AppState, claim: Claimed) {
    tracing::info!(
        from = claim.iterations_done,
        of = claim.iterations,
        "job claimed"
    );
    state.hub.job_changed(&claim.id);
    let stop = CancellationToken::new();
    let lost = CancellationToken::new();
    let hb = tokio::spawn(
        heartbeat_loop(state.clone(), claim.clone(), stop.clone(), lost.clone())
            .instrument(tracing::Span::current()),
    );
    let ended = drive(state, &claim, &lost).await;
    stop.cancel();
    let _ = hb.await;
    let written = match &ended {
        Ended::Failed(msg) => state.store.fail(&claim, msg.clone()).await,
        Ended::Cancelled => state.store.finish_cancelled(&claim).await,
        Ended::HandedBack => state.store.hand_back(&claim).await,
        Ended::Succeeded | Ended::LeaseLost | Ended::Store(_) => Ok(()),
    };
    // One count per run that found its lease gone, whichever fenced write or heartbeat saw it.
    if matches!(ended, Ended::LeaseLost) || matches!(written, Err(StoreError::LeaseLost)) {
        state.metrics.lease_lost();
    }
    match (&ended, written) {
        (Ended::Store(e), _) => {
            tracing::error!(error = %e, "store failed; the lease will expire and the job be retried")
        }
        (_, Err(e)) => tracing::warn!(error = %e, ?ended, "could not record the job's end"),
        (_, Ok(())) => tracing::info!(?ended, "job run ended"),
    }
    state.hub.job_changed(&claim.id);
    if matches!(ended, Ended::HandedBack) {
        state.hub.job_submitted();
    }
}

fn record(
    result: &IterationResult,
    next: &State,
    window: Range<usize>,
    keep_profile: bool,
) -> Result<IterationRecord, String> {
    let result_json =
        serde_json::to_string(result).map_err(|e| format!("cannot serialise the result: {e}"))?;
    let w0 = window.start;
    let window_profile = if keep_profile {
        next.heights_m
            .get(window)
            .map(<[f64]>::to_vec)
            .unwrap_or_default()
    } else {
        Vec::new()
    };
    Ok(IterationRecord {
        iteration: result.iteration,
        cumulative_passes: result.cumulative_passes,
        result_json,
        roughness_db: result.roughness_level_db.clone(),
        growth_per_pass: result.growth_rate_per_pass.clone(),
        force_db: force_layout::encode(&result.trains),
        mean_depth_m: result.wear.mean_depth_m,
        rms_fluctuation_m: result.wear.rms_fluctuation_m,
        max_fluctuation_m: result.wear.max_fluctuation_m,
        contact_lost: result.trains.iter().any(|t| t.contact_lost),
        window_x0_m: w0 as f64 * PROFILE_DX_M,
        dx_m: PROFILE_DX_M,
        window_profile,
        resume_profile: next.profile_bytes(),
    })
}

async fn drive(state: &AppState, claim: &Claimed, lost: &CancellationToken) -> Ended {
    let scenario = match scenario_of(&claim.spec_json) {
        Ok(s) => s,
        Err(e) => return Ended::Failed(format!("stored spec is invalid: {e}")),
    };
    match state.store.cancel_requested(&claim.id, &claim.owner).await {
        Ok(true) => return Ended::Cancelled,
        Ok(false) => {}
        Err(StoreError::LeaseLost) => return Ended::LeaseLost,
        Err(e) => return Ended::Store(e),
    }
    let built = Instant::now();
    let engine = {
        let contexts = state.contexts.clone();
        let span = tracing::info_span!("build_engine");
        let made = run_cpu(&state.cpu, move || {
            let (ctx, provenance) = contexts.get_or_build(&scenario.track, &scenario.spec.modal)?;
            Engine::with_context(scenario, ctx).map(|e| (e, provenance))
        })
        .instrument(span)
        .await;
        match made {
            Ok(Ok((e, provenance))) => {
                state.metrics.track_context(provenance);
                tracing::info!(
                    ms = built.elapsed().as_millis() as u64,
                    track = %e.context().key(),
                    track_context = provenance.name(),
                    "engine ready"
                );
                Arc::new(e)
            }
            Ok(Err(e)) => return Ended::Failed(format!("engine: {e}")),
            Err(e) => return Ended::Failed(e.to_string()),
        }
    };
    let mut current = if claim.iterations_done == 0 {
        engine.initial_state()
    } else {
        match state.store.load_state(&claim.id).await {
            Ok(Some((i, passes, bytes))) if i == claim.iterations_done => {
                match State::from_parts(i, passes, &bytes) {
                    Ok(s) => s,
                    Err(e) => return Ended::Failed(format!("resume state: {e}")),
                }
            }
            Ok(_) => return Ended::Failed("resume state missing or stale".to_string()),
            Err(e) => return Ended::Store(e),
        }
    };
    let window = engine.window();
    while current.iteration < claim.iterations {
        if lost.is_cancelled() {
            return Ended::LeaseLost;
        }
        if state.shutdown.is_cancelled() {
            return Ended::HandedBack;
        }
        let n = current.iteration + 1;
        let span = tracing::info_span!("iteration", iteration = n);
        let eng = engine.clone();
        let from = current;
        // Timed on the blocking thread: the compute alone, not the wait for a CPU permit.
        // One train at a time, on this blocking thread itself (no thread is spawned for one
        // task), so the thread's scheduler account is the iteration's.
        let stepped = run_cpu(&state.cpu, move || {
            let t0 = Instant::now();
            let times0 = ThreadTimes::now();
            let stepped = eng.step(&from, 1);
            let times = times0.zip(ThreadTimes::now()).map(|(a, b)| b.since(a));
            (stepped, t0.elapsed(), times)
        })
        .instrument(span.clone())
        .await;
        let (result, next, compute, times) = match stepped {
            Ok((Ok((r, next)), compute, times)) => (r, next, compute, times),
            Ok((Err(e), _, _)) => return Ended::Failed(format!("engine, iteration {n}: {e}")),
            Err(e) => return Ended::Failed(format!("iteration {n}: {e}")),
        };
        state.metrics.observe_iteration(compute.as_secs_f64());
        if let Some(t) = times {
            state.metrics.observe_iteration_cpu(t.on_cpu, t.waiting);
        }
        let t1 = Instant::now();
        let keep = engine
            .scenario()
            .spec
            .keep_profiles
            .keeps(result.iteration, claim.iterations);
        let rec = match record(&result, &next, window.clone(), keep) {
            Ok(r) => r,
            Err(e) => return Ended::Failed(e),
        };
        let after = store_with_retry(state, claim, &rec)
            .instrument(span.clone())
            .await;
        let store = t1.elapsed();
        span.in_scope(|| match &after {
            Ok(_) => tracing::info!(
                duration_s = compute.as_secs_f64(),
                store_ms = store.as_secs_f64() * 1e3,
                cumulative_passes = result.cumulative_passes,
                "iteration finished"
            ),
            Err(e) => tracing::warn!(
                duration_s = compute.as_secs_f64(),
                error = %e,
                "iteration computed but not stored"
            ),
        });
        state.hub.job_changed(&claim.id);
        match after {
            Ok(AfterStore::Continue) => {}
            Ok(AfterStore::Finished) => return Ended::Succeeded,
            Ok(AfterStore::CancelRequested) => return Ended::Cancelled,
            Err(StoreError::LeaseLost) => return Ended::LeaseLost,
            Err(e) => return Ended::Store(e),
        }
        current = next;
    }
    // Nothing left to compute (e.g. all iterations stored before a crash): the fenced
    // progress update already marked the job succeeded, unless it was not ours any more.
    Ended::Succeeded
}
