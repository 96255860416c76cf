//! What the optimum is worth, seed by seed: against the reference design (`baseline`, a
//! `set` applied to the optimum's job spec) and against the best point of a grid that cost
//! the same budget (`reference_grid`). Both comparisons are paired over the problem's seeds
//! (common random numbers), with the 95 % Student-t interval of the mean difference, as a
//! study compares its points (`engine::study::paired`).

use super::evaluate::{Evaluate, Measured};
use super::problem::Problem;
use super::result::{BaselineComparison, Comparison, Evaluation, GridComparison};
use super::score::{best_of, evaluation};
use crate::engine::study::{Baseline, Paired};

/// Runs the comparisons `problem` asks for around `optimum` (the search's best feasible
/// point; without one there is nothing to compare and only the grid is run).
pub fn compare(
    problem: &Problem,
    evaluator: &dyn Evaluate,
    searched: &[Evaluation],
    optimum: Option<&Evaluation>,
) -> Comparison {
    let baseline = match (&problem.spec.baseline, optimum) {
        (Some(Baseline::Set { set }), Some(o)) => {
            let m = evaluator.evaluate_baseline(problem, &o.variables);
            let e = evaluation(problem, 0, 0, &o.variables, m);
            Some(BaselineComparison {
                set: set.clone(),
                optimum_minus_baseline: Paired::of(&o.objective_per_seed, &e.objective_per_seed),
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
                        .unwrap_or_else(|| Measured::failed(problem, "not measured"));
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
    Comparison { baseline, grid }
}
