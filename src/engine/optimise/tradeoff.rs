//! The trade-off between an optimisation's objective and one of its metric constraints (e.g.
//! corrugation growth against the noise at fitting), from the points it evaluated — the
//! search's and the equal-budget reference grid's — without running anything: the Pareto
//! front of the two (each in its better direction), which is also the ε-constraint sweep over
//! those points (for every bound ε on the metric, the best objective among the evaluated
//! points with the metric within ε; docs/optimise.md).
//!
//! The traded constraint's own bound is ignored (it is what is swept); every other constraint
//! must be met, as it was for the search.

use serde::Serialize;

use super::result::{Evaluation, OptimisationResult};
use super::spec::{Constraint, Direction};
use crate::engine::study::{Better, METRICS};

/// Why a trade-off cannot be made.
#[derive(Debug, Clone, PartialEq, Eq, thiserror::Error)]
pub enum TradeOffError {
    /// The metric is not one of the optimisation's metric constraints.
    #[error("metric: {0}")]
    UnknownMetric(String),
}

/// One evaluated point of a trade-off.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct TradeOffPoint {
    /// Where it was evaluated: `search` or `grid` (the equal-budget reference grid).
    pub source: &'static str,
    /// Its index in the search's or the grid's evaluations.
    pub evaluation: usize,
    /// The variables' values, in variable order and their own units.
    pub variables: Vec<f64>,
    /// The objective's mean over the seeds, in its unit.
    pub objective: f64,
    /// The traded metric's mean over the seeds, in its unit.
    pub metric: f64,
    /// Whether every other constraint is met.
    pub feasible: bool,
    /// Whether it is on the Pareto front.
    pub on_front: bool,
}

/// One step of the ε-constraint sweep: for a bound ε on the traded metric from `epsilon` up
/// to the next step's (in the metric's better direction), the best evaluated point is
/// `point`.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct EpsilonStep {
    /// The bound ε on the traded metric, in its unit (the point's own value).
    pub epsilon: f64,
    /// The best objective of the points with the metric within ε, in its unit.
    pub objective: f64,
    /// That point, by index into [`TradeOff::points`].
    pub point: usize,
}

/// The trade-off of an optimisation's objective against one metric.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct TradeOff {
    /// The optimisation's name.
    pub name: String,
    /// Variable paths, in order.
    pub variables: Vec<String>,
    /// The objective metric.
    pub objective: String,
    /// Its unit.
    pub objective_unit: String,
    /// Minimise or maximise.
    pub direction: Direction,
    /// The traded metric (a metric constraint of the optimisation).
    pub metric: String,
    /// Its unit.
    pub metric_unit: String,
    /// Which way the traded metric is better.
    pub metric_better: Better,
    /// Every evaluated point with both values finite: the search's, then the grid's.
    pub points: Vec<TradeOffPoint>,
    /// The Pareto front of the feasible points, as the ε-constraint sweep: in the traded
    /// metric's order from its best value, each step worse in the metric and better in the
    /// objective than the one before.
    pub front: Vec<EpsilonStep>,
    /// Evaluations left out: not measured, or without a value of the objective or the metric.
    pub unmeasured: usize,
}

/// The unit and better direction of a results column by name (`noise_day_at_fitting_dba`,
/// `noise_passby_at_fitting_dba.freight`).
fn column_metric(name: &str) -> Option<(&'static str, Better)> {
    let base = name.split_once('.').map_or(name, |(b, _)| b);
    METRICS
        .iter()
        .find(|m| m.name == base)
        .map(|m| (m.unit, m.better))
}

/// Whether `a` is at least as good as `b` in `better`'s direction.
fn no_worse(better: Better, a: f64, b: f64) -> bool {
    match better {
        Better::Lower => a <= b,
        Better::Higher => a >= b,
    }
}

/// Whether the value `v` meets constraint `c`'s bounds.
fn meets(c: &Constraint, v: Option<f64>) -> bool {
    v.is_some_and(|v| c.min.is_none_or(|m| v >= m) && c.max.is_none_or(|m| v <= m))
}

/// The trade-off of `result`'s objective against its metric constraint `metric`.
/// [`TradeOffError::UnknownMetric`] (naming the allowed metrics) when `metric` is not one of
/// its metric constraints.
pub fn trade_off(result: &OptimisationResult, metric: &str) -> Result<TradeOff, TradeOffError> {
    let traded: Vec<&str> = result
        .constraints
        .iter()
        .filter_map(|c| c.metric.as_deref())
        .collect();
    let Some(k) = result
        .constraints
        .iter()
        .position(|c| c.metric.as_deref() == Some(metric))
    else {
        return Err(TradeOffError::UnknownMetric(if traded.is_empty() {
            format!(
                "{metric:?}: the optimisation has no metric constraint, so its evaluations \
                 did not record one; give the metric as a constraint (e.g. {{\"metric\": \
                 \"{metric}\", \"max\": …}})"
            )
        } else {
            format!(
                "{metric:?} is not a metric constraint of this optimisation; one of: {}",
                traded.join(", ")
            )
        }));
    };
    let (metric_unit, metric_better) = column_metric(metric).unwrap_or(("", Better::Lower));
    let objective_better = match result.direction {
        Direction::Minimise => Better::Lower,
        Direction::Maximise => Better::Higher,
    };
    let grid: &[Evaluation] = result
        .comparison
        .as_ref()
        .and_then(|c| c.grid.as_ref())
        .map_or(&[], |g| &g.evaluations);
    let mut points = Vec::new();
    let mut unmeasured = 0;
    for (source, evaluations) in [("search", &result.evaluations[..]), ("grid", grid)] {
        for (i, e) in evaluations.iter().enumerate() {
            let value = e.constraints.get(k).copied().flatten();
            let (Some(f), Some(m)) = (
                e.objective.filter(|f| f.is_finite()),
                value.filter(|m| m.is_finite()),
            ) else {
                unmeasured += 1;
                continue;
            };
            let feasible = e.problem.is_none()
                && result
                    .constraints
                    .iter()
                    .enumerate()
                    .filter(|(j, _)| *j != k)
                    .all(|(j, c)| meets(c, e.constraints.get(j).copied().flatten()));
            points.push(TradeOffPoint {
                source,
                evaluation: i,
                variables: e.variables.clone(),
                objective: f,
                metric: m,
                feasible,
                on_front: false,
            });
        }
    }
    // The sweep: the feasible points from the best metric on (ties: the best objective
    // first); a point is on the front when its objective beats every point before it.
    let mut order: Vec<usize> = (0..points.len()).filter(|&i| points[i].feasible).collect();
    order.sort_by(|&a, &b| {
        let (pa, pb) = (&points[a], &points[b]);
        let by_metric = match metric_better {
            Better::Lower => pa.metric.total_cmp(&pb.metric),
            Better::Higher => pb.metric.total_cmp(&pa.metric),
        };
        by_metric.then(match objective_better {
            Better::Lower => pa.objective.total_cmp(&pb.objective),
            Better::Higher => pb.objective.total_cmp(&pa.objective),
        })
    });
    let mut front: Vec<EpsilonStep> = Vec::new();
    for i in order {
        let p = &points[i];
        let improves = front
            .last()
            .is_none_or(|s| !no_worse(objective_better, s.objective, p.objective));
        if improves {
            front.push(EpsilonStep {
                epsilon: p.metric,
                objective: p.objective,
                point: i,
            });
        }
    }
    for s in &front {
        points[s.point].on_front = true;
    }
    Ok(TradeOff {
        name: result.name.clone(),
        variables: result.variables.clone(),
        objective: result.objective.clone(),
        objective_unit: result.objective_unit.clone(),
        direction: result.direction,
        metric: metric.to_string(),
        metric_unit: metric_unit.to_string(),
        metric_better,
        points,
        front,
        unmeasured,
    })
}

impl TradeOff {
    /// The best evaluated objective with the traded metric within `epsilon` (≤ for a metric
    /// where lower is better, ≥ otherwise): the ε-constraint optimum over the evaluated
    /// points, by index into [`TradeOff::points`] (`None`: no point meets it).
    pub fn best_within(&self, epsilon: f64) -> Option<usize> {
        self.front
            .iter()
            .rev()
            .find(|s| no_worse(self.metric_better, s.epsilon, epsilon))
            .map(|s| s.point)
    }
}
