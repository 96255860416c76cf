//! What the optimum is worth, seed by seed: against the reference design (`baseline`, a
//! `set` applied to the optimum's job spec) and against the best point of a grid that cost
//! the same budget (`reference_grid`). Both comparisons are paired over the problem's seeds
//! (common random numbers), with the 95 % Student-t interval of the mean difference, as a
//! study compares its points (`engine::study::paired`).

use serde::Serialize;
use serde_json::{Map, Value};

use super::evaluate::Evaluate;
use super::problem::Problem;
use super::result::Evaluation;
use super::search::{best_of, evaluation};
use crate::engine::study::{Baseline, Paired};

/// The optimum against its baseline.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct BaselineComparison {
    /// The fields set on the optimum's job spec (path → value).
    pub set: Map<String, Value>,
    /// The baseline's objective, mean over the seeds, in the objective's unit.
    pub objective: Option<f64>,
    /// Its objective on each seed, in seed order.
    pub objective_per_seed: Vec<Option<f64>>,
    /// Optimum − baseline, paired by seed, in the objective's unit (`called`: the interval
    /// excludes zero). Negative is better when minimising.
    pub optimum_minus_baseline: Option<Paired>,
    /// Why the baseline could not be measured, if so.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub problem: Option<String>,
}

/// The optimum against the best point of the equal-budget grid.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct GridComparison {
    /// Points per variable (k; the grid has k^variables points, both bounds included).
    pub points_per_variable: usize,
    /// Every grid point, evaluated as the search's points are (`index` counts grid points;
    /// a point the search had already run is taken from it).
    pub evaluations: Vec<Evaluation>,
    /// Index of the best feasible grid point (`None`: none is feasible).
    pub best: Option<usize>,
    /// Optimum − best grid point, paired by seed, in the objective's unit (`called`: the
    /// interval excludes zero).
    pub optimum_minus_best: Option<Paired>,
}

/// Both comparisons (each present when the spec asked for it).
#[derive(Clone, Debug, Default, PartialEq, Serialize)]
pub struct Comparison {
    /// Against the baseline.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub baseline: Option<BaselineComparison>,
    /// Against the equal-budget grid.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub grid: Option<GridComparison>,
}

impl Comparison {
    /// Runs the comparisons `problem` asks for around `optimum` (the search's best feasible
    /// point; without one there is nothing to compare and only the grid is run).
    pub fn run(
        problem: &Problem,
        evaluator: &dyn Evaluate,
        searched: &[Evaluation],
        optimum: Option<&Evaluation>,
    ) -> Self {
        let baseline = match (&problem.spec.baseline, optimum) {
            (Some(Baseline::Set { set }), Some(o)) => {
                let m = evaluator.evaluate_baseline(problem, &o.variables);
                let e = evaluation(problem, 0, 0, &o.variables, m);
                Some(BaselineComparison {
                    set: set.clone(),
                    optimum_minus_baseline: Paired::of(
                        &o.objective_per_seed,
                        &e.objective_per_seed,
                    ),
                    objective: e.objective,
                    objective_per_seed: e.objective_per_seed,
                    problem: e.problem,
                })
            }
            _ => None,
        };
        let grid = problem.spec.reference_grid.then(|| {
            let points = problem.grid_points();
            let same = |a: &[f64], b: &[f64]| {
                a.len() == b.len() && a.iter().zip(b).all(|(x, y)| x.to_bits() == y.to_bits())
            };
            let known = |x: &[f64]| searched.iter().find(|e| same(&e.variables, x));
            let new: Vec<Vec<f64>> = points
                .iter()
                .filter(|x| known(x).is_none())
                .cloned()
                .collect();
            let mut measured = evaluator.evaluate(problem, &new).into_iter();
            let evaluations: Vec<Evaluation> = points
                .iter()
                .enumerate()
                .map(|(i, x)| match known(x) {
                    Some(e) => Evaluation {
                        index: i,
                        generation: 0,
                        ..e.clone()
                    },
                    None => {
                        let m = measured
                            .next()
                            .unwrap_or_else(|| super::Measured::failed(problem, "not measured"));
                        evaluation(problem, i, 0, x, m)
                    }
                })
                .collect();
            let best = best_of(problem, &evaluations);
            let optimum_minus_best = optimum.zip(best).and_then(|(o, b)| {
                Paired::of(&o.objective_per_seed, &evaluations[b].objective_per_seed)
            });
            GridComparison {
                points_per_variable: problem.grid_size(),
                evaluations,
                best,
                optimum_minus_best,
            }
        });
        Self { baseline, grid }
    }
}
