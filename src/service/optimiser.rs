//! The optimisation driver: runs the engine's search ([`optimise`]) for a stored optimisation,
//! each batch of evaluations an ordinary study of ordinary jobs, computed by the same queue
//! and the same workers as every other job, on either store.
//!
//! Every `serve` and `worker` process runs one [`driver_loop`]: it claims optimisations no
//! live driver holds (a lease like a job's, renewed every third of `--lease-secs`, every
//! driver write fenced on it) and drives up to [`MAX_DRIVERS`] at once, each on a blocking
//! thread (the search is synchronous and cheap; it waits for its batches).
//!
//! **Resume.** The search is deterministic — common random numbers make the objective a
//! function of the point and the swarm's random numbers come from `search_seed` — so it asks
//! for the same batches in the same order every time it runs. Batch `n` is the study with
//! `(optimisation_id, optimisation_batch) = (id, n)`: inserting it again answers the stored
//! one. A driver that died (SIGKILL, a lost machine) loses nothing: when its lease expires,
//! another driver (or the same process restarted) replays the search from the start, finds
//! every finished batch in the store at once, and waits only for the jobs still queued or
//! running, which the workers and the job reaper recover as always.
//!
//! **Equal to the CLI.** A batch's metrics are read by the engine's [`measure_study`] from the
//! runs' stored iterations (the exact f64 BLOBs) and the points' track facts, as
//! `railwear optimise` reads them from the runs it computed: both give the same result bit
//! for bit.

use std::collections::HashSet;
use std::sync::Mutex;
use std::time::{Duration, Instant};

use tokio::runtime::Handle;
use tokio::task::JoinSet;
use tokio_util::sync::CancellationToken;

use super::events::{Woken, wait_for_change};
use super::routes::studies::prepare_study;
use super::state::AppState;
use super::store::{
    JobStatus, OptimisationId, OptimisationRow, StoreError, StudyInserted, StudyRunRow,
};
use super::study_results::outcome;
use crate::engine::optimise::{
    Evaluate, Evaluation, Measured, OptimisationResult, Problem, SearchRun, assemble,
    baseline_point, batch_points, measure_study, optimise, parse_optimisation,
};
use crate::engine::study::{StudySpec, facts_of};
use crate::physics::interrupt::Interrupt;

/// Optimisations one process drives at once (each is a blocking thread that mostly waits).
pub const MAX_DRIVERS: usize = 4;

/// Fallback re-read of a batch's jobs when no change notification arrives.
const POLL: Duration = Duration::from_secs(2);

/// Wait before retrying a store call that failed transiently.
const RETRY: Duration = Duration::from_millis(500);

/// The problem of a stored optimisation spec (validated at submission; `max_jobs` as then).
pub fn problem_of(spec_json: &str, max_jobs: usize) -> Result<Problem, String> {
    parse_optimisation(spec_json)
        .and_then(|s| s.check(max_jobs))
        .map_err(|e| format!("stored spec: {e}"))
}

/// The evaluations stored so far with a running optimisation.
pub fn stored_evaluations(row: &OptimisationRow) -> Result<Vec<Evaluation>, String> {
    serde_json::from_str(&row.evaluations_json)
        .map_err(|e| format!("stored evaluations of optimisation {}: {e}", row.id))
}

/// The result of an optimisation as it stands: the stored result once finished, else the
/// evaluations so far assembled as a result (`stopped`: `running` or `queued`).
pub fn current_result(
    row: &OptimisationRow,
    max_jobs: usize,
) -> Result<OptimisationResult, String> {
    if let Some(json) = &row.result_json {
        return serde_json::from_str(json)
            .map_err(|e| format!("stored result of optimisation {}: {e}", row.id));
    }
    let problem = problem_of(&row.spec_json, max_jobs)?;
    let evaluations = stored_evaluations(row)?;
    let run = SearchRun {
        generations: evaluations
            .last()
            .map_or(0, |e: &Evaluation| e.generation + 1),
        stopped: row.status.as_str().to_string(),
        cache_hits: 0,
    };
    Ok(assemble(&problem, evaluations, run, None))
}

/// Claims and drives optimisations until `shutdown`: at most [`MAX_DRIVERS`] at once, a new
/// claim whenever one is submitted, one finishes, or [`POLL`] passes.
pub async fn driver_loop(state: AppState) {
    let notify = state.hub.submitted();
    let lease_ms = state.config.queue.lease_ms();
    let mut drivers: JoinSet<()> = JoinSet::new();
    while !state.shutdown.is_cancelled() {
        let notified = notify.notified();
        tokio::pin!(notified);
        notified.as_mut().enable();
        if drivers.len() < MAX_DRIVERS {
            let owner = format!("d-{}", uuid::Uuid::new_v4());
            match state.store.claim_optimisation(&owner, lease_ms).await {
                Ok(Some(row)) => {
                    let span = tracing::info_span!("optimisation", optimisation_id = %row.id);
                    let s = state.clone();
                    drivers.spawn(tracing::Instrument::instrument(drive(s, row, owner), span));
                    continue;
                }
                Ok(None) => {}
                Err(e) => tracing::warn!(error = %e, "optimisation claim failed"),
            }
        }
        tokio::select! {
            _ = state.shutdown.cancelled() => break,
            _ = &mut notified => {}
            Some(_) = drivers.join_next(), if !drivers.is_empty() => {}
            _ = tokio::time::sleep(POLL) => {}
        }
    }
    while drivers.join_next().await.is_some() {}
}

/// Why a driver stopped before the search ended.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
enum Stop {
    /// A client cancelled the optimisation.
    Cancelled,
    /// The lease is no longer ours (another driver holds it, or the row is gone).
    LeaseLost,
    /// This process is shutting down: hand the optimisation back.
    Shutdown,
}

/// Records why the search stopped, the first reason only.
fn set_stop(why: &Mutex<Option<Stop>>, s: Stop) {
    if let Ok(mut w) = why.lock() {
        w.get_or_insert(s);
    }
}

/// The driver's heartbeat: renews the lease of optimisation `id`, and stops the search
/// (`stop`, with the reason in `why`) on a cancel, the shutdown or a lost lease.
fn spawn_heartbeat(
    state: &AppState,
    id: OptimisationId,
    owner: &str,
    stop: &CancellationToken,
    why: &std::sync::Arc<Mutex<Option<Stop>>>,
) -> tokio::task::JoinHandle<()> {
    let (state, stop, why, owner) = (state.clone(), stop.clone(), why.clone(), owner.to_string());
    let period = Duration::from_millis((state.config.queue.lease_ms() / 3).max(100) as u64);
    tokio::spawn(async move {
        loop {
            tokio::select! {
                _ = stop.cancelled() => return,
                _ = state.shutdown.cancelled() => {
                    set_stop(&why, Stop::Shutdown);
                    stop.cancel();
                    return;
                }
                _ = tokio::time::sleep(period) => {}
            }
            let lease_ms = state.config.queue.lease_ms();
            match state
                .store
                .heartbeat_optimisation(&id, &owner, lease_ms)
                .await
            {
                Ok(false) => {}
                Ok(true) => {
                    set_stop(&why, Stop::Cancelled);
                    stop.cancel();
                    return;
                }
                Err(StoreError::LeaseLost) => {
                    set_stop(&why, Stop::LeaseLost);
                    stop.cancel();
                    return;
                }
                // A transient outage: the lease outlives a few missed beats.
                Err(e) => tracing::warn!(error = %e, "optimisation heartbeat failed"),
            }
        }
    })
}

/// Drives one claimed optimisation to its end (or until it must stop).
async fn drive(state: AppState, row: OptimisationRow, owner: String) {
    let id = row.id;
    let max_jobs = state.config.api.max_study_runs as usize;
    let problem = match problem_of(&row.spec_json, max_jobs) {
        Ok(p) => p,
        Err(e) => {
            let _ = state
                .store
                .finish_optimisation(&id, &owner, JobStatus::Failed, None, Some(e))
                .await;
            return;
        }
    };
    tracing::info!(budget = problem.spec.budget, "optimisation driver started");
    let stop = CancellationToken::new();
    let why: std::sync::Arc<Mutex<Option<Stop>>> = std::sync::Arc::new(Mutex::new(None));
    let beat = spawn_heartbeat(&state, id, &owner, &stop, &why);
    let searched = {
        let (state, stop, owner) = (state.clone(), stop.clone(), owner.clone());
        let problem = problem.clone();
        let handle = Handle::current();
        tokio::task::spawn_blocking(move || {
            let evaluator = StoreEvaluator {
                handle: handle.clone(),
                state: state.clone(),
                id,
                batch: std::sync::atomic::AtomicUsize::new(0),
                stop: stop.clone(),
            };
            let so_far: Mutex<Vec<Evaluation>> = Mutex::new(Vec::new());
            let result = optimise(&problem, &evaluator, &|batch| {
                if stop.is_cancelled() {
                    return;
                }
                let Ok(mut all) = so_far.lock() else { return };
                all.extend_from_slice(batch);
                let Ok(json) = serde_json::to_string(&*all) else {
                    return;
                };
                let n = all.len();
                drop(all);
                let saved = handle.block_on(retrying(&stop, || {
                    state
                        .store
                        .save_optimisation_progress(&id, &owner, &json, n)
                }));
                if let Some(Err(StoreError::LeaseLost)) = saved {
                    stop.cancel();
                }
            });
            let so_far = so_far.into_inner().unwrap_or_default();
            (result, so_far)
        })
        .await
    };
    let stopped = {
        let w = why.lock().ok().and_then(|w| *w);
        if w.is_none() && stop.is_cancelled() {
            Some(Stop::LeaseLost)
        } else {
            w
        }
    };
    stop.cancel();
    let _ = beat.await;
    let store = &state.store;
    // A cancel stored after the last heartbeat still ends the optimisation cancelled: its
    // jobs were cancelled at once, so the search may already have ended on them (their points
    // unmeasurable) before a heartbeat could notice, and "succeeded" would misreport it.
    let stopped = match stopped {
        None => match store
            .heartbeat_optimisation(&id, &owner, state.config.queue.lease_ms())
            .await
        {
            Ok(true) => Some(Stop::Cancelled),
            Err(StoreError::LeaseLost) => Some(Stop::LeaseLost),
            _ => None,
        },
        s => s,
    };
    let ended = match (stopped, searched) {
        (Some(Stop::LeaseLost), _) => {
            tracing::warn!("optimisation lease lost: another driver continues it");
            return;
        }
        (Some(Stop::Shutdown), _) => {
            tracing::info!("optimisation handed back at shutdown");
            let _ = store.release_optimisation(&id, &owner).await;
            return;
        }
        (Some(Stop::Cancelled), Ok((_, so_far))) => {
            let run = SearchRun {
                generations: so_far.last().map_or(0, |e| e.generation + 1),
                stopped: "cancelled".into(),
                cache_hits: 0,
            };
            let result = assemble(&problem, so_far, run, None);
            let json = serde_json::to_string(&result).ok();
            store
                .finish_optimisation(&id, &owner, JobStatus::Cancelled, json, None)
                .await
        }
        (None, Ok((Ok(result), _))) => match serde_json::to_string(&result) {
            Ok(json) => {
                tracing::info!(
                    evaluations = result.evaluations.len(),
                    best = ?result.best_evaluation().map(|b| &b.variables),
                    "optimisation succeeded"
                );
                store
                    .finish_optimisation(&id, &owner, JobStatus::Succeeded, Some(json), None)
                    .await
            }
            Err(e) => {
                store
                    .finish_optimisation(&id, &owner, JobStatus::Failed, None, Some(e.to_string()))
                    .await
            }
        },
        (_, Ok((Err(e), _))) => {
            store
                .finish_optimisation(&id, &owner, JobStatus::Failed, None, Some(e))
                .await
        }
        (_, Err(panicked)) => {
            store
                .finish_optimisation(
                    &id,
                    &owner,
                    JobStatus::Failed,
                    None,
                    Some(format!("the search stopped: {panicked}")),
                )
                .await
        }
    };
    if let Err(e) = ended {
        tracing::warn!(error = %e, "optimisation end not stored: another driver continues it");
    }
}

/// Runs `call` until it succeeds or fails for good, retrying transient store failures (an
/// outage of the database); `None` when `stop` was cancelled first.
async fn retrying<T, F, Fut>(stop: &CancellationToken, mut call: F) -> Option<Result<T, StoreError>>
where
    F: FnMut() -> Fut,
    Fut: std::future::Future<Output = Result<T, StoreError>>,
{
    loop {
        match call().await {
            Err(e) if e.is_transient() => {
                tracing::warn!(error = %e, "store unavailable: retrying");
                tokio::select! {
                    _ = stop.cancelled() => return None,
                    _ = tokio::time::sleep(RETRY) => {}
                }
            }
            other => return Some(other),
        }
    }
}

/// Sets its interrupt when dropped: stops a batch's track-facts task when the batch ends early.
struct InterruptOnDrop(Interrupt);

impl Drop for InterruptOnDrop {
    fn drop(&mut self) {
        self.0.set();
    }
}

/// Measures each batch of the search as a stored study (see the module documentation).
struct StoreEvaluator {
    handle: Handle,
    state: AppState,
    id: OptimisationId,
    /// The next batch number.
    batch: std::sync::atomic::AtomicUsize,
    stop: CancellationToken,
}

impl StoreEvaluator {
    /// Every point of `study` (batch `batch` of this optimisation), once all its runs ended.
    async fn measure(
        &self,
        problem: &Problem,
        study: StudySpec,
        batch: usize,
    ) -> Result<Vec<Measured>, String> {
        let stopped = || "the optimisation was stopped".to_string();
        if self.stop.is_cancelled() {
            return Err(stopped());
        }
        let state = &self.state;
        let expanded = study.expand(usize::MAX).map_err(|e| e.to_string())?;
        let new = prepare_study(state, expanded.clone(), None, Some((self.id, batch)))
            .await
            .map_err(|e| e.to_string())?;
        let inserted = retrying(&self.stop, || state.store.insert_study(new.clone()))
            .await
            .ok_or_else(stopped)?
            .map_err(|e| e.to_string())?;
        let row = match inserted {
            StudyInserted::Created(row) => {
                tracing::info!(study_id = %row.id, batch, runs = row.runs, "batch queued");
                state.hub.job_submitted();
                row
            }
            StudyInserted::Existing(row) => row,
        };
        // The track facts (a decay rate per point's track, the costliest part of measuring a
        // batch: ~0.3 s a point) are computed while the batch's jobs run, on one blocking
        // thread, so that the core the jobs leave idle at a batch's tail does it instead of
        // every worker waiting for the driver afterwards. Interrupted if this batch ends early.
        let interrupt = Interrupt::new();
        let _interrupt_on_exit = InterruptOnDrop(interrupt.clone());
        let facts_task = {
            let (expanded, contexts, interrupt) =
                (expanded.clone(), state.contexts.clone(), interrupt.clone());
            tokio::task::spawn_blocking(move || facts_of(&expanded, &contexts, &interrupt, 1))
        };
        let waiting = Instant::now();
        let mut rx = state.hub.subscribe();
        let runs: Vec<StudyRunRow> = loop {
            let runs = retrying(&self.stop, || state.store.study_runs(&row.id))
                .await
                .ok_or_else(stopped)?
                .map_err(|e| e.to_string())?;
            if runs.iter().all(|r| r.job.status.is_terminal()) {
                break runs;
            }
            let jobs: HashSet<_> = runs.iter().map(|r| r.job.id).collect();
            tokio::select! {
                _ = self.stop.cancelled() => return Err(stopped()),
                w = wait_for_change(&mut rx, |j| jobs.contains(j), POLL, &state.shutdown) => {
                    if w == Woken::Stop {
                        return Err(stopped());
                    }
                }
            }
        };
        let waited = waiting.elapsed();
        let measuring = Instant::now();
        let spectra = retrying(&self.stop, || state.store.study_spectra(&row.id))
            .await
            .ok_or_else(stopped)?
            .map_err(|e| e.to_string())?;
        let outcomes = runs
            .iter()
            // Runs sharing a job share its rows.
            .map(|run| outcome(run, spectra.get(&run.job.id).cloned().unwrap_or_default()))
            .collect::<Result<Vec<_>, _>>()
            .map_err(|e| e.to_string())?;
        let facts = facts_task
            .await
            .map_err(|e| format!("track facts: {e}"))?
            .map_err(|e| format!("track facts: {e}"))?
            .ok_or("track facts: interrupted")?;
        let measured = measure_study(problem, &expanded, &facts, &outcomes);
        // The driver's own cost per batch (its overhead beside the jobs), for the logs.
        tracing::info!(
            study_id = %row.id,
            batch,
            points = expanded.points.len(),
            waited_s = waited.as_secs_f64(),
            measured_s = measuring.elapsed().as_secs_f64(),
            "batch measured"
        );
        Ok(measured)
    }

    fn next_batch(&self) -> usize {
        self.batch.fetch_add(1, std::sync::atomic::Ordering::SeqCst)
    }
}

impl Evaluate for StoreEvaluator {
    fn evaluate(&self, problem: &Problem, points: &[Vec<f64>]) -> Vec<Measured> {
        if points.is_empty() {
            return vec![];
        }
        let batch = self.next_batch();
        let measured =
            self.handle
                .block_on(self.measure(problem, problem.batch_study(points), batch));
        batch_points(problem, points.len(), measured)
    }

    fn evaluate_baseline(&self, problem: &Problem, x: &[f64]) -> Measured {
        let batch = self.next_batch();
        let measured =
            self.handle
                .block_on(self.measure(problem, problem.baseline_study(x), batch));
        baseline_point(problem, measured)
    }
}
