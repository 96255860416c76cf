//! The runs of one point of a study by seed index, with their metrics and the problems of
//! those that failed: what the results table and the robust values read.

use super::expand::Expanded;
use super::metrics::{RunMetrics, RunOutcome, TrackFacts};

/// The runs of one point by seed index, and its problems.
pub(super) struct PointRuns {
    pub(super) runs: Vec<Option<RunMetrics>>,
    pub(super) problems: Vec<String>,
}

/// The runs of point `point` (track facts `f`) by seed index, from the outcomes in any order.
pub(super) fn point_runs(
    study: &Expanded,
    point: usize,
    f: &TrackFacts,
    outcomes: &[RunOutcome],
) -> PointRuns {
    let mut mine: Vec<(usize, &RunOutcome)> = outcomes
        .iter()
        .filter(|o| o.point == point)
        .filter_map(|o| {
            study
                .seeds
                .iter()
                .position(|s| *s == o.seed)
                .map(|i| (i, o))
        })
        .collect();
    mine.sort_by_key(|(i, _)| *i);
    let mut runs: Vec<Option<RunMetrics>> = vec![None; study.seeds.len()];
    let mut problems = Vec::new();
    for (i, o) in mine {
        if let Some(e) = &o.problem {
            problems.push(format!("seed {}: {e}", o.seed));
        }
        if runs[i].is_none() {
            runs[i] = o.metrics(f);
        }
    }
    PointRuns { runs, problems }
}
