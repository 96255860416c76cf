//! The typed caches of computed reports (receptance curves, decay rates, noise tracks, initial spectra,
//! study facts and results) and the key of a study's results: what the shared state holds,
//! apart from the functions that fill them ([`super::reports`], [`super::study_results`]).

use std::sync::Arc;

use quick_cache::sync::Cache;

use super::store::{JobId, JobStatus, StudyId, StudyRunRow};
use crate::engine::decay::DecayReport;
use crate::engine::receptance::{ReceptanceReport, TrackReceptance};
use crate::engine::study::StudyResults;

/// The typed report caches (each bounded, least recently used first out).
pub struct Reports {
    pub(super) canonical: Cache<String, Arc<ReceptanceReport>>,
    pub(super) job_receptance: Cache<String, Arc<TrackReceptance>>,
    pub(super) initial: Cache<JobId, Arc<Vec<f64>>>,
    pub(super) decay: Cache<String, Arc<DecayReport>>,
    /// Decay rate and contact response of each track the noise route was asked for.
    pub(super) noise_track: Cache<String, Arc<crate::engine::noise::NoiseTrack>>,
    /// Track facts (pinned–pinned, decay rate) of each study's points, by study.
    pub study_facts: Cache<StudyId, Arc<Vec<crate::engine::study::TrackFacts>>>,
    /// Results of each study, by study and progress.
    pub study_results: Cache<ProgressKey, Arc<StudyResults>>,
}

impl Reports {
    /// Caches of about `capacity` reports each.
    pub fn new(capacity: usize) -> Self {
        let n = capacity.max(1);
        Self {
            canonical: Cache::new(n),
            job_receptance: Cache::new(n),
            initial: Cache::new(n),
            decay: Cache::new(n),
            noise_track: Cache::new(n),
            study_facts: Cache::new(n),
            study_results: Cache::new(n),
        }
    }
}

/// What the results of a study depend on besides its spec: per run, its job's status and
/// stored iterations (both only move forward), summed into a cache key.
#[derive(Clone, Debug, PartialEq, Eq, Hash)]
pub struct ProgressKey {
    study: StudyId,
    iterations_done: i64,
    by_status: [usize; 5],
}

impl ProgressKey {
    pub fn of(study: &StudyId, runs: &[StudyRunRow]) -> Self {
        let mut by_status = [0; 5];
        for r in runs {
            let i = match r.job.status {
                JobStatus::Queued => 0,
                JobStatus::Running => 1,
                JobStatus::Succeeded => 2,
                JobStatus::Failed => 3,
                JobStatus::Cancelled => 4,
            };
            by_status[i] += 1;
        }
        Self {
            study: *study,
            iterations_done: runs.iter().map(|r| r.job.iterations_done).sum(),
            by_status,
        }
    }
}
