//! Optimisations: the damper (or any job-spec field) that is best for an objective metric
//! under constraints, found by argmin's particle swarm over 1–4 variables, each evaluation an
//! ordinary study point run on a fixed seed set (docs/optimise.md); argmin's Nelder–Mead is
//! the alternative (`algorithm`), kept to measure which serves the objective better.
//!
//! One file per concept: [`spec`] (the optimisation as submitted), [`problem`] (its
//! validation and the unit cube of the variables), [`evaluate`] (measuring a batch of points:
//! the engine through the study machinery, or a synthetic function in tests), [`rule`] (the
//! feasibility-first constraint rule), [`search`] (the swarm loop, the cache and the budget),
//! [`score`] (a measured point as an evaluation; the best of several), [`compare`] (running
//! the optimum's comparisons: the baseline and an equal-budget grid) and [`result`] (every
//! evaluation, the best feasible point, the convergence, the comparisons; JSON and CSV) and
//! [`tradeoff`] (the objective against a metric constraint over the evaluated points: the
//! Pareto front as an ε-constraint sweep).

pub mod compare;
pub mod evaluate;
pub mod problem;
pub mod result;
pub mod rule;
pub mod score;
pub mod search;
pub mod spec;
pub mod tradeoff;

pub use evaluate::{
    EngineEvaluator, Evaluate, Measured, baseline_point, batch_points, measure_study,
};
pub use problem::Problem;
pub use result::{
    BaselineComparison, Comparison, Evaluation, GridComparison, OptimisationResult, SearchRun,
};
pub use score::assemble;
pub use search::optimise;
pub use spec::{
    Algorithm, Constraint, Direction, MAX_BUDGET, MAX_SWARM, MAX_VARIABLES, Objective,
    OptimiseSpec, Variable, parse_optimisation,
};
pub use tradeoff::{EpsilonStep, TradeOff, TradeOffError, TradeOffPoint, trade_off};
