//! A stored study's results: each run's outcome read from the store (the exact f64 BLOBs of
//! its iterations), each point's track facts from the shared track contexts, aggregated by
//! the engine's [`aggregate`] — the same function `railwear study` uses, so both give the
//! same numbers bit for bit.
//!
//! The CPU work (track facts, the initial roughness of every run, the aggregation) runs on
//! the on-demand pool ([`super::admission`]), one thread per slot; the results are cached by the study's progress
//! (every run's status and stored iterations), so re-reading an unchanged study — the
//! dashboard does on every event — costs one query, and concurrent readers share one
//! computation.

use std::sync::{Arc, OnceLock};
use std::time::Duration;

use tokio::sync::Semaphore;

use super::caches::ProgressKey;
use super::error::ApiError;
use super::reports::stored_scenario;
use super::store::{JobStatus, SpectraRow, StudyId, StudyRow, StudyRunRow, Wheel};
use crate::engine::evolution::initial_levels_db;
use crate::engine::study::{
    Expanded, IterationLevels, RunOutcome, StudyResults, TrackFacts, aggregate, facts_of,
    parse_study,
};
use crate::physics::interrupt::Interrupt;
use crate::service::state::AppState;

/// The study's expansion again from its stored spec (deterministic: the same points).
pub fn expanded(row: &StudyRow) -> Result<Expanded, ApiError> {
    parse_study(&row.spec_json)
        .and_then(|s| s.expand(usize::MAX))
        .map_err(|e| ApiError::Internal(format!("stored spec of study {}: {e}", row.id)))
}

/// The outcome of one run from its job and stored iterations (CPU: synthesises the run's
/// initial roughness).
pub fn outcome(run: &StudyRunRow, rows: Vec<SpectraRow>) -> Result<RunOutcome, ApiError> {
    let job = &run.job;
    let problem = match job.status {
        JobStatus::Succeeded => None,
        other => Some(match &job.error {
            Some(e) => format!("{}: {e}", other.as_str()),
            None => other.as_str().to_string(),
        }),
    };
    let scenario = stored_scenario(job)?;
    let initial_db = initial_levels_db(&scenario)
        .map_err(|e| ApiError::Internal(format!("initial roughness of job {}: {e}", job.id)))?;
    let force_leading_db = rows
        .last()
        .map(|r| {
            (0..scenario.trains.len())
                .map(|t| {
                    r.force(t, Wheel::Leading)
                        .map(<[f64]>::to_vec)
                        .unwrap_or_default()
                })
                .collect()
        })
        .unwrap_or_default();
    Ok(RunOutcome {
        point: run.point,
        seed: run.seed,
        problem,
        initial_db,
        iterations: rows.into_iter().map(IterationLevels::from).collect(),
        force_leading_db,
    })
}

/// How long a request for a study's results waits for the study's track facts before it
/// answers 503 (below the service's default 30 s request timeout, so the answer is a 503 with
/// `Retry-After`, not a 408).
const FACTS_WAIT: Duration = Duration::from_secs(20);

/// The track facts of `study` (a decay rate and a pinned–pinned search per point's track:
/// ≈ 0.3–0.6 s a point, so tens of seconds for the committed 44-point tuning study): computed
/// once per study on the compute pool, in a task of its own, so that a request that stops
/// waiting leaves it running and a later request finds it cached (a computation tied to the
/// request was abandoned with it, and a study of many tracks never got results: found
/// measuring the tuning study through the service). A request waits [`FACTS_WAIT`], then
/// answers 503 with `Retry-After` (the dashboard retries those).
async fn study_facts(
    state: &AppState,
    id: &StudyId,
    study: &Expanded,
) -> Result<Arc<Vec<TrackFacts>>, ApiError> {
    if let Some(f) = state.reports.study_facts.get(id) {
        return Ok(f);
    }
    let task = facts_task(state, id, study);
    match tokio::time::timeout(FACTS_WAIT, task).await {
        Ok(Ok(facts)) => facts,
        Ok(Err(e)) => Err(ApiError::Internal(format!("track facts task: {e}"))),
        Err(_) => Err(ApiError::Busy {
            message: format!(
                "the track facts of the study's {} points are still being computed; retry \
                 in 10 s",
                study.points.len()
            ),
            retry_after_secs: 10,
        }),
    }
}

/// Starts computing the track facts of a study just queued, beside its jobs, so that its
/// results are there when its last run ends (`railwear study` computes them after the runs;
/// on a 2-core machine the committed 44-point tuning study's facts took 30 s after its jobs
/// when left to the first request). One study's at a time, on a blocking thread of its own
/// rather than the on-demand pool (which answers interactive requests: a prefetch holding its
/// slot for 30 s made them 503); a study queued while another's facts are being prefetched
/// leaves its facts to its first results request.
pub fn prefetch_study_facts(state: &AppState, row: &StudyRow) {
    static ONE_AT_A_TIME: OnceLock<Arc<Semaphore>> = OnceLock::new();
    let gate = ONE_AT_A_TIME.get_or_init(|| Arc::new(Semaphore::new(1)));
    let Ok(permit) = gate.clone().try_acquire_owned() else {
        return;
    };
    let Ok(study) = expanded(row) else {
        return;
    };
    let (state, id) = (state.clone(), row.id);
    tokio::spawn(async move {
        let _permit = permit;
        let contexts = state.contexts.clone();
        // The outcome is cached on success; a failure is left to the first request, which
        // computes (and reports) it again.
        let _ = state
            .reports
            .study_facts
            .get_or_insert_async(&id, async {
                let interrupt = Interrupt::new();
                tokio::task::spawn_blocking(move || facts_of(&study, &contexts, &interrupt, 1))
                    .await
                    .map_err(|e| ApiError::Internal(format!("track facts task: {e}")))
                    .and_then(facts_answer)
            })
            .await;
    });
}

/// The task computing (or finding cached) the facts of `study` into the service's cache.
fn facts_task(
    state: &AppState,
    id: &StudyId,
    study: &Expanded,
) -> tokio::task::JoinHandle<Result<Arc<Vec<TrackFacts>>, ApiError>> {
    let (state, id, study) = (state.clone(), *id, study.clone());
    tokio::spawn(async move {
        let contexts = state.contexts.clone();
        state
            .reports
            .study_facts
            .get_or_insert_async(&id, async {
                let computed = state
                    .admission
                    .run(move |interrupt| facts_of(&study, &contexts, interrupt, 1))
                    .await?;
                facts_answer(computed)
            })
            .await
    })
}

/// What [`facts_of`] gave, as the cache holds it: the facts, or why there are none.
fn facts_answer(
    computed: Result<Option<Vec<TrackFacts>>, crate::engine::error::EngineError>,
) -> Result<Arc<Vec<TrackFacts>>, ApiError> {
    match computed {
        Ok(Some(f)) => Ok(Arc::new(f)),
        Ok(None) => Err(ApiError::Unavailable(
            "the computation was interrupted".to_string(),
        )),
        Err(e) => Err(ApiError::Internal(format!("track facts: {e}"))),
    }
}

/// The results of a stored study (unfinished runs show as problems of their point).
pub async fn study_results(
    state: &AppState,
    row: &StudyRow,
) -> Result<Arc<StudyResults>, ApiError> {
    let study = expanded(row)?;
    let runs = state.store.study_runs(&row.id).await?;
    let key = ProgressKey::of(&row.id, &runs);
    let compute = async {
        let spectra = state.store.study_spectra(&row.id).await?;
        // Runs sharing a job share its spectra.
        let stored: Vec<(StudyRunRow, Vec<SpectraRow>)> = runs
            .into_iter()
            .map(|run| {
                let rows = spectra.get(&run.job.id).cloned().unwrap_or_default();
                (run, rows)
            })
            .collect();
        let facts = study_facts(state, &row.id, &study).await?;
        let results = state
            .admission
            .run(move |_| {
                let outcomes = stored
                    .into_iter()
                    .map(|(run, rows)| outcome(&run, rows))
                    .collect::<Result<Vec<_>, ApiError>>()?;
                Ok::<_, ApiError>(aggregate(&study, &facts, &outcomes))
            })
            .await??;
        Ok::<_, ApiError>(Arc::new(results))
    };
    state
        .reports
        .study_results
        .get_or_insert_async(&key, compute)
        .await
}
