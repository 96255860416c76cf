//! The robust values of a robust study's designs (docs/studies.md, "Robust designs"): for
//! each design and metric, every seed's statistic over the conditions, their mean and spread
//! over the seeds, the spread of the conditions, the paired comparison with the design's
//! baseline seed by seed (the conditions being the same for both), and the best design by its
//! robust value (the last two in [`aggregate`](super::aggregate)).

use serde::Serialize;

use super::expand::Expanded;
use super::metrics::{Column, Kind, RunMetrics, RunOutcome, TrackFacts};
use super::paired::Paired;
use super::point_runs::point_runs;
use super::robust::Conditions;
use super::robust_stat::Spread;
use crate::engine::stat::Stat;

/// One metric's robust value at one design, in the metric's unit.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct RobustCell {
    /// Each seed's robust value: the statistic over the conditions of that seed's values,
    /// in [`StudyResults::seeds`](super::aggregate::StudyResults::seeds) order (`None`: some
    /// condition of that seed gave no value).
    pub by_seed: Vec<Option<f64>>,
    /// Mean and spread of the robust values over the seeds (`None`: no seed has one).
    pub stat: Option<Stat>,
    /// Each condition's mean over the seeds that gave a value, in condition order.
    pub by_condition: Vec<Option<f64>>,
    /// The spread of the conditions' means (`None` if any condition has no value).
    pub spread: Option<Spread>,
    /// The robust mean minus the baseline's robust mean (`None` for a baseline row).
    pub difference: Option<f64>,
    /// The paired comparison with the baseline's robust values, seed by seed (`None` for a
    /// baseline row, a deterministic metric, or no seed with both).
    pub paired: Option<Paired>,
}

/// The stored runs of each condition of `design` by seed, with the condition point's facts
/// (`None` when the facts are missing).
fn design_conditions<'a>(
    study: &Expanded,
    facts: &'a [TrackFacts],
    outcomes: &[RunOutcome],
    conditions: &Conditions,
    design: usize,
) -> Vec<(Vec<Option<RunMetrics>>, Option<&'a TrackFacts>)> {
    (0..conditions.conditions.len())
        .map(|k| match study.condition_point(design, k) {
            Some(p) => match facts.get(p) {
                Some(f) => (point_runs(study, p, f, outcomes).runs, Some(f)),
                None => (vec![None; study.seeds.len()], None),
            },
            None => (vec![None; study.seeds.len()], None),
        })
        .collect()
}

/// `values[k][s]`: column `column` of condition k on seed s.
fn column_values(
    runs: &[(Vec<Option<RunMetrics>>, Option<&TrackFacts>)],
    column: &Column,
) -> Vec<Vec<Option<f64>>> {
    runs.iter()
        .map(|(by_seed, f)| {
            by_seed
                .iter()
                .map(|m| column.value(m.as_ref()?, f.as_ref()?))
                .collect()
        })
        .collect()
}

/// Each seed's robust value from `values[k][s]`: the statistic over the conditions with
/// their weights (`None` for a seed where some condition has no value: a robust value over
/// part of the site would not compare with the others).
fn robust_by_seed(
    conditions: &Conditions,
    values: &[Vec<Option<f64>>],
    column: &Column,
    seeds: usize,
) -> Vec<Option<f64>> {
    (0..seeds)
        .map(|s| {
            let weighted: Option<Vec<(f64, f64)>> = conditions
                .conditions
                .iter()
                .zip(values)
                .map(|(c, v)| v.get(s).copied().flatten().map(|x| (x, c.weight)))
                .collect();
            conditions.statistic.of(&weighted?, column.better)
        })
        .collect()
}

/// The robust values of every seed of column `column` at design point `design` (`None`
/// without a robust input): the optimiser's objective and constraints of a robust
/// optimisation, read from the same stored runs as the study's results.
pub fn robust_values(
    study: &Expanded,
    facts: &[TrackFacts],
    outcomes: &[RunOutcome],
    design: usize,
    column: &Column,
) -> Option<Vec<Option<f64>>> {
    let conditions = study.robust.as_ref()?;
    let runs = design_conditions(study, facts, outcomes, conditions, design);
    let values = column_values(&runs, column);
    Some(robust_by_seed(
        conditions,
        &values,
        column,
        study.seeds.len(),
    ))
}

/// The robust cell of one column at one design (before the baseline comparison).
fn cell(
    conditions: &Conditions,
    values: &[Vec<Option<f64>>],
    column: &Column,
    seeds: usize,
) -> RobustCell {
    let by_seed = robust_by_seed(conditions, values, column, seeds);
    let present: Vec<f64> = by_seed.iter().flatten().copied().collect();
    let by_condition: Vec<Option<f64>> = values
        .iter()
        .map(|v| {
            let x: Vec<f64> = v.iter().flatten().copied().collect();
            Stat::of(&x).map(|s| s.mean)
        })
        .collect();
    let spread = by_condition
        .iter()
        .zip(&conditions.conditions)
        .map(|(m, c)| m.map(|m| (m, c.weight)))
        .collect::<Option<Vec<_>>>()
        .and_then(|w| Spread::of(&w, conditions.spread));
    RobustCell {
        stat: Stat::of(&present),
        by_seed,
        by_condition,
        spread,
        difference: None,
        paired: None,
    }
}

/// The robust cells of every column at design point `design`, in column order (`None` for a
/// band column); `None` without a robust input.
pub fn robust_cells(
    study: &Expanded,
    facts: &[TrackFacts],
    outcomes: &[RunOutcome],
    columns: &[Column],
    design: usize,
) -> Option<Vec<Option<RobustCell>>> {
    let conditions = study.robust.as_ref()?;
    let runs = design_conditions(study, facts, outcomes, conditions, design);
    Some(
        columns
            .iter()
            .map(|c| {
                (c.kind() != Kind::Band)
                    .then(|| cell(conditions, &column_values(&runs, c), c, study.seeds.len()))
            })
            .collect(),
    )
}

/// Compares `cell` with its baseline's `base` (this − baseline): the difference of the
/// robust means, and for a seeded metric the paired comparison seed by seed.
pub fn compare(cell: &mut RobustCell, base: &RobustCell, kind: Kind) {
    cell.difference = match (cell.stat, base.stat) {
        (Some(s), Some(t)) => Some(s.mean - t.mean),
        _ => None,
    };
    cell.paired = match kind {
        Kind::Seeded => Paired::of(&cell.by_seed, &base.by_seed),
        Kind::Deterministic | Kind::Band => None,
    };
}
