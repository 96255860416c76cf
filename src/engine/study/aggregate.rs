//! Aggregation of a study's run outcomes into its results table: one row per point with the
//! statistics of every metric column over the seeds, the difference from the point's
//! baseline, and the best point per metric.

use serde::Serialize;
use serde_json::Value;

use super::expand::Expanded;
use super::metrics::{Better, Column, RunMetrics, RunOutcome, TrackFacts, columns};
use crate::engine::stat::Stat;

/// A metric's statistics and its comparison with the baseline.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct MetricCell {
    /// Over the seeds (`None`: no run gave a value).
    pub stat: Option<Stat>,
    /// Mean minus the baseline's mean.
    pub difference: Option<f64>,
    /// Whether |difference| exceeds the seed spread, √(sd² + sd_baseline²).
    pub beyond_spread: Option<bool>,
}

/// One row of the results: a point with its metrics over the seeds.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct ResultRow {
    /// Point index.
    pub point: usize,
    /// Axis values.
    pub values: Vec<Value>,
    /// Whether this is a baseline point.
    pub baseline: bool,
    /// The point compared with.
    pub baseline_point: Option<usize>,
    /// Runs that succeeded / all runs.
    pub succeeded: usize,
    /// Runs of this point.
    pub runs: usize,
    /// Problems of the runs that did not succeed (`seed N: status: message`).
    pub problems: Vec<String>,
    /// Whether any run's passages to the limit were extrapolated.
    pub passes_to_limit_extrapolated: bool,
    /// The track's facts.
    pub track: TrackFacts,
    /// Metrics in column order ([`StudyResults::columns`]).
    pub metrics: Vec<MetricCell>,
}

/// The best point of one metric.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct Best {
    /// Metric name.
    pub metric: String,
    /// Lower or higher is better.
    pub better: Better,
    /// Point index (`None`: no point has a value).
    pub point: Option<usize>,
    /// Its mean.
    pub mean: Option<f64>,
}

/// The results table of a study.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct StudyResults {
    /// Axis paths.
    pub axes: Vec<String>,
    /// Seeds.
    pub seeds: Vec<u64>,
    /// Metric columns, in [`METRICS`](super::metrics::METRICS) order (serialised as `[name, unit, better]`).
    pub columns: Vec<Column>,
    /// One row per point.
    pub rows: Vec<ResultRow>,
    /// The best non-baseline point per metric (by mean).
    pub best: Vec<Best>,
}

/// Aggregates the outcomes of every run (any order) into the results table; `facts[p]` are the
/// track facts of point `p`.
pub fn aggregate(study: &Expanded, facts: &[TrackFacts], outcomes: &[RunOutcome]) -> StudyResults {
    let trains = facts.first().map(|f| f.trains.clone()).unwrap_or_default();
    let with_days = facts.iter().any(|f| f.wheel_passages_per_day.is_some());
    let columns = columns(&trains, with_days);
    let mut stats: Vec<Vec<Option<Stat>>> = Vec::with_capacity(study.points.len());
    let mut rows = Vec::with_capacity(study.points.len());
    for p in &study.points {
        let mut mine: Vec<&RunOutcome> = outcomes.iter().filter(|o| o.point == p.index).collect();
        mine.sort_by_key(|o| study.seeds.iter().position(|s| *s == o.seed));
        let f = &facts[p.index];
        let metrics: Vec<RunMetrics> = mine.iter().filter_map(|o| o.metrics(f)).collect();
        let per_column: Vec<Option<Stat>> = columns
            .iter()
            .map(|c| {
                let vals: Vec<f64> = metrics.iter().filter_map(|m| c.value(m, f)).collect();
                Stat::of(&vals)
            })
            .collect();
        let problems = mine
            .iter()
            .filter_map(|o| o.problem.as_ref().map(|e| format!("seed {}: {e}", o.seed)))
            .collect();
        rows.push(ResultRow {
            point: p.index,
            values: p.values.clone(),
            baseline: p.baseline,
            baseline_point: p.baseline_point,
            succeeded: metrics.len(),
            runs: study.seeds.len(),
            problems,
            passes_to_limit_extrapolated: metrics.iter().any(|m| m.passes_to_limit_extrapolated),
            track: f.clone(),
            metrics: vec![],
        });
        stats.push(per_column);
    }
    for (i, row) in rows.iter_mut().enumerate() {
        row.metrics = (0..columns.len())
            .map(|c| {
                let stat = stats[i][c];
                let base = row.baseline_point.and_then(|b| stats[b][c]);
                let (difference, beyond_spread) = match (stat, base) {
                    (Some(s), Some(b)) => {
                        let d = s.mean - b.mean;
                        (Some(d), Some(d.abs() > (s.sd * s.sd + b.sd * b.sd).sqrt()))
                    }
                    _ => (None, None),
                };
                MetricCell {
                    stat,
                    difference,
                    beyond_spread,
                }
            })
            .collect();
    }
    let best = columns
        .iter()
        .enumerate()
        .map(|(c, column)| {
            let better = &column.better;
            let mut pick: Option<(usize, f64)> = None;
            for (i, row) in rows.iter().enumerate() {
                if row.baseline && study.points.iter().any(|p| !p.baseline) && rows.len() > 1 {
                    continue;
                }
                if let Some(s) = stats[i][c] {
                    let better_than = |m: f64| match better {
                        Better::Lower => s.mean < m,
                        Better::Higher => s.mean > m,
                    };
                    if pick.is_none_or(|(_, m)| better_than(m)) {
                        pick = Some((row.point, s.mean));
                    }
                }
            }
            Best {
                metric: column.name.clone(),
                better: *better,
                point: pick.map(|p| p.0),
                mean: pick.map(|p| p.1),
            }
        })
        .collect();
    StudyResults {
        axes: study.axis_paths.clone(),
        seeds: study.seeds.clone(),
        columns,
        rows,
        best,
    }
}
