//! Aggregation of a study's run outcomes into its results table: one row per point with the
//! statistics of every metric column over the seeds, the paired comparison with the point's
//! baseline seed by seed, and the best point per metric with the points that cannot be told
//! apart from it (docs/studies.md).

use serde::Serialize;
use serde_json::Value;

use super::expand::Expanded;
use super::metrics::{Better, Column, Kind, RunMetrics, RunOutcome, TrackFacts, columns};
use super::paired::Paired;
use super::point_runs::{PointRuns, point_runs};
use super::robust::{Condition, Statistic};
use super::robust_aggregate::{RobustCell, compare, robust_cells};
use crate::engine::stat::{Mode, Stat};

/// A metric's statistics at one point and its comparison with the point's baseline; every
/// value in the column's unit.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct MetricCell {
    /// Over the seeds with a value (`None`: no run gave one, or any is not finite; always
    /// `None` for a band metric, which is not averaged — see [`MetricCell::mode`]).
    pub stat: Option<Stat>,
    /// For a band metric ([`Kind::Band`]): the band most seeds have, with their count.
    pub mode: Option<Mode>,
    /// Each seed's value, in [`StudyResults::seeds`] order (`None`: its run did not succeed
    /// or gave no value): the data of every paired comparison.
    pub by_seed: Vec<Option<f64>>,
    /// Mean minus the baseline's mean, each over its own seeds (for a deterministic metric
    /// the exact difference); `None` for a baseline row and for a band metric.
    pub difference: Option<f64>,
    /// The paired comparison with the baseline point (this − baseline) over the seeds both
    /// ran; `None` for a baseline row, a deterministic or band metric, or no common seed.
    pub paired: Option<Paired>,
    /// For a metric that may be extrapolated (passages and days to the limit): how many of
    /// the seeds with a value are extrapolated at the last growth rates; `None` otherwise.
    pub extrapolated: Option<usize>,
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
    /// How many of the succeeded runs' passages to the limit are extrapolated.
    pub extrapolated_seeds: usize,
    /// The track's facts.
    pub track: TrackFacts,
    /// Metrics in column order ([`StudyResults::columns`]). In a robust study these are the
    /// nominal design's (the reference 20 °C, the nominal part).
    pub metrics: Vec<MetricCell>,
    /// In a robust study: each column's robust value over the conditions, in column order
    /// (`None` for a band column, which is not averaged); absent otherwise.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub robust: Option<Vec<Option<RobustCell>>>,
}

/// The best point of one metric, and the points that cannot be told apart from it.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct Best {
    /// Metric name.
    pub metric: String,
    /// Lower or higher is better.
    pub better: Better,
    /// Point index (`None`: no point has a value).
    pub point: Option<usize>,
    /// Its mean over the seeds, in the metric's unit.
    pub mean: Option<f64>,
    /// The other candidate points that cannot be told apart from the best, in point order:
    /// their paired difference from it is not called (its interval includes zero, or fewer
    /// than two seeds pair). For a deterministic metric: the points with the same value.
    pub tied: Vec<usize>,
}

/// The results table of a study.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct StudyResults {
    /// Axis paths.
    pub axes: Vec<String>,
    /// Seeds.
    pub seeds: Vec<u64>,
    /// Metric columns, in [`METRICS`](super::metrics::METRICS) order (serialised as
    /// `[name, unit, better, kind]`).
    pub columns: Vec<Column>,
    /// One row per point.
    pub rows: Vec<ResultRow>,
    /// The best non-baseline point per ranked metric (by mean; band metrics are not
    /// ranked), in column order.
    pub best: Vec<Best>,
    /// A robust study's conditions, statistic and best designs by their robust values;
    /// absent without a robust input.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub robust: Option<RobustResults>,
}

impl StudyResults {
    /// The best entry of column `name`, if the column is ranked.
    pub fn best_of(&self, name: &str) -> Option<&Best> {
        self.best.iter().find(|b| b.metric == name)
    }
}

/// Aggregates the outcomes of every run (any order) into the results table; `facts[p]` are the
/// track facts of point `p`. Outcomes of seeds that are not the study's are ignored.
pub fn aggregate(study: &Expanded, facts: &[TrackFacts], outcomes: &[RunOutcome]) -> StudyResults {
    let trains = facts.first().map(|f| f.trains.clone()).unwrap_or_default();
    let with_days = facts.iter().any(|f| f.wheel_passages_per_day.is_some());
    let columns = columns(&trains, with_days);
    let mut rows = Vec::with_capacity(study.points.len());
    for (p, f) in study
        .points
        .iter()
        .zip(facts)
        .filter(|(p, _)| p.condition.is_none())
    {
        let PointRuns { runs, problems } = point_runs(study, p.index, f, outcomes);
        let metrics = columns
            .iter()
            .map(|c| {
                let by_seed: Vec<Option<f64>> = runs
                    .iter()
                    .map(|m| m.as_ref().and_then(|m| c.value(m, f)))
                    .collect();
                let values: Vec<f64> = by_seed.iter().flatten().copied().collect();
                let band = c.kind() == Kind::Band;
                let extrapolated = c.extrapolates().then(|| {
                    runs.iter()
                        .zip(&by_seed)
                        .filter(|(m, v)| {
                            v.is_some()
                                && m.as_ref().is_some_and(|m| m.passes_to_limit_extrapolated)
                        })
                        .count()
                });
                MetricCell {
                    stat: if band { None } else { Stat::of(&values) },
                    mode: if band { Mode::of(&values) } else { None },
                    by_seed,
                    difference: None,
                    paired: None,
                    extrapolated,
                }
            })
            .collect();
        let done: Vec<&RunMetrics> = runs.iter().flatten().collect();
        let extrapolated_seeds = done
            .iter()
            .filter(|m| m.passes_to_limit_extrapolated)
            .count();
        rows.push(ResultRow {
            point: p.index,
            values: p.values.clone(),
            baseline: p.baseline,
            baseline_point: p.baseline_point,
            succeeded: done.len(),
            runs: study.seeds.len(),
            problems,
            passes_to_limit_extrapolated: extrapolated_seeds > 0,
            extrapolated_seeds,
            track: f.clone(),
            metrics,
            robust: None,
        });
    }
    for i in 0..rows.len() {
        let Some(b) = rows[i]
            .baseline_point
            .and_then(|b| rows.iter().position(|r| r.point == b))
        else {
            continue;
        };
        for (c, column) in columns.iter().enumerate() {
            let (base, cell) = (&rows[b].metrics[c], &rows[i].metrics[c]);
            let difference = match (cell.stat, base.stat) {
                (Some(s), Some(t)) => Some(s.mean - t.mean),
                _ => None,
            };
            let paired = match column.kind() {
                Kind::Seeded => Paired::of(&cell.by_seed, &base.by_seed),
                Kind::Deterministic | Kind::Band => None,
            };
            let cell = &mut rows[i].metrics[c];
            cell.difference = difference;
            cell.paired = paired;
        }
    }
    let candidates: Vec<usize> = {
        let ranked_alone = !study.designs().any(|p| !p.baseline) || rows.len() <= 1;
        (0..rows.len())
            .filter(|&i| ranked_alone || !rows[i].baseline)
            .collect()
    };
    let best = columns
        .iter()
        .enumerate()
        .filter(|(_, column)| column.kind() != Kind::Band)
        .map(|(c, column)| best_of(&rows, &candidates, c, column))
        .collect();
    let robust = robust_results(study, facts, outcomes, &columns, &candidates, &mut rows);
    StudyResults {
        axes: study.axis_paths.clone(),
        seeds: study.seeds.clone(),
        columns,
        rows,
        best,
        robust,
    }
}

/// The best of `candidates` (row indices) in column `c` by mean, the first in point order
/// among equal means, and the candidates that cannot be told apart from it.
fn best_of(rows: &[ResultRow], candidates: &[usize], c: usize, column: &Column) -> Best {
    let better = column.better;
    let mut pick: Option<(usize, f64)> = None;
    for &i in candidates {
        if let Some(s) = rows[i].metrics[c].stat {
            let better_than = |m: f64| match better {
                Better::Lower => s.mean < m,
                Better::Higher => s.mean > m,
            };
            if pick.is_none_or(|(_, m)| better_than(m)) {
                pick = Some((i, s.mean));
            }
        }
    }
    let tied = match pick {
        None => vec![],
        Some((b, mean)) => candidates
            .iter()
            .filter(|&&i| i != b)
            .filter(|&&i| {
                let cell = &rows[i].metrics[c];
                match (cell.stat, column.kind()) {
                    (None, _) | (_, Kind::Band) => false,
                    (Some(s), Kind::Deterministic) => s.mean == mean,
                    (Some(_), Kind::Seeded) => {
                        Paired::of(&cell.by_seed, &rows[b].metrics[c].by_seed)
                            .is_none_or(|p| !p.called)
                    }
                }
            })
            .map(|&i| rows[i].point)
            .collect(),
    };
    Best {
        metric: column.name.clone(),
        better,
        point: pick.map(|(i, _)| rows[i].point),
        mean: pick.map(|(_, m)| m),
        tied,
    }
}

/// The robust part of a study's results.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct RobustResults {
    /// The conditions, in the order of every [`RobustCell::by_condition`].
    pub conditions: Vec<Condition>,
    /// The statistic of the robust values.
    pub statistic: Statistic,
    /// The spread's quantiles.
    pub spread: [f64; 2],
    /// The best design per ranked metric by its robust mean (as [`StudyResults::best`] by the
    /// nominal one), in column order.
    pub best: Vec<Best>,
}

/// Fills every row's robust cells, compares each with its baseline's, and returns the robust
/// part of the results (`None` without a robust input); `candidates` are the rows ranked, as
/// for the nominal best.
fn robust_results(
    study: &Expanded,
    facts: &[TrackFacts],
    outcomes: &[RunOutcome],
    columns: &[Column],
    candidates: &[usize],
    rows: &mut [ResultRow],
) -> Option<RobustResults> {
    let conditions = study.robust.as_ref()?;
    for row in rows.iter_mut() {
        row.robust = robust_cells(study, facts, outcomes, columns, row.point);
    }
    for i in 0..rows.len() {
        let Some(b) = rows[i]
            .baseline_point
            .and_then(|b| rows.iter().position(|r| r.point == b))
        else {
            continue;
        };
        let base = rows[b].robust.clone().unwrap_or_default();
        if let Some(cells) = rows[i].robust.as_mut() {
            for ((cell, base), column) in cells.iter_mut().zip(&base).zip(columns) {
                if let (Some(cell), Some(base)) = (cell.as_mut(), base.as_ref()) {
                    compare(cell, base, column.kind());
                }
            }
        }
    }
    // The best by the robust values: the rows with their robust cells in place of the
    // nominal ones, ranked as the nominal best is.
    let robust_rows: Vec<ResultRow> = rows
        .iter()
        .map(|r| ResultRow {
            metrics: r
                .metrics
                .iter()
                .enumerate()
                .map(
                    |(c, m)| match r.robust.as_ref().and_then(|x| x[c].as_ref()) {
                        Some(x) => MetricCell {
                            stat: x.stat,
                            mode: None,
                            by_seed: x.by_seed.clone(),
                            difference: x.difference,
                            paired: x.paired,
                            extrapolated: None,
                        },
                        None => m.clone(),
                    },
                )
                .collect(),
            ..r.clone()
        })
        .collect();
    let best = columns
        .iter()
        .enumerate()
        .filter(|(_, column)| column.kind() != Kind::Band)
        .map(|(c, column)| best_of(&robust_rows, candidates, c, column))
        .collect();
    Some(RobustResults {
        conditions: conditions.conditions.clone(),
        statistic: conditions.statistic,
        spread: conditions.spread,
        best,
    })
}
