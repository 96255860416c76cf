//! A stored study's results: each run's outcome read from the store (the exact f64 BLOBs of
//! its iterations), each point's track facts from the shared track contexts, aggregated by
//! the engine's [`aggregate`] — the same function `railwear study` uses, so both give the
//! same numbers bit for bit.

use std::sync::Arc;

use super::app::AppState;
use super::error::ApiError;
use super::reports::stored_scenario;
use super::store::{JobStatus, StudyRow, StudyRunRow, Wheel};
use super::worker::run_cpu;
use crate::engine::evolution::initial_levels_db;
use crate::engine::study::{
    Expanded, IterationLevels, RunOutcome, StudyResults, TrackFacts, aggregate, facts_of,
    parse_study,
};

/// The study's expansion again from its stored spec (deterministic: the same points).
pub fn expanded(row: &StudyRow) -> Result<Expanded, ApiError> {
    parse_study(&row.spec_json)
        .and_then(|s| s.expand(usize::MAX))
        .map_err(|e| ApiError::Internal(format!("stored spec of study {}: {e}", row.id)))
}

/// The outcome of one run from its job and stored iterations.
async fn outcome(state: &AppState, run: &StudyRunRow) -> Result<RunOutcome, ApiError> {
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
    let rows = state.store.spectra(&job.id).await?;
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
        iterations: rows
            .into_iter()
            .map(|r| IterationLevels {
                cumulative_passes: r.cumulative_passes,
                roughness_db: r.roughness_db,
                growth_per_pass: r.growth_per_pass,
            })
            .collect(),
        force_leading_db,
    })
}

/// The track facts of every point (built on the CPU pool from the shared contexts).
async fn facts(state: &AppState, study: Expanded) -> Result<(Expanded, Vec<TrackFacts>), ApiError> {
    let contexts = state.contexts.clone();
    run_cpu(&state.cpu, move || {
        let facts = facts_of(&study, &contexts);
        facts.map(|f| (study, f))
    })
    .await
    .map_err(|e| ApiError::Internal(e.to_string()))?
    .map_err(|e| ApiError::Internal(format!("track facts: {e}")))
}

/// The results of a stored study (unfinished runs show as problems of their point).
pub async fn study_results(
    state: &AppState,
    row: &StudyRow,
) -> Result<Arc<StudyResults>, ApiError> {
    let study = expanded(row)?;
    let runs = state.store.study_runs(&row.id).await?;
    let mut outcomes = Vec::with_capacity(runs.len());
    for run in &runs {
        outcomes.push(outcome(state, run).await?);
    }
    let (study, facts) = match state.reports.study_facts.get(&row.id) {
        Some(f) => (study, f),
        None => {
            let (study, f) = facts(state, study).await?;
            let f = Arc::new(f);
            state.reports.study_facts.insert(row.id, f.clone());
            (study, f)
        }
    };
    Ok(Arc::new(aggregate(&study, &facts, &outcomes)))
}
