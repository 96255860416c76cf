//! How a batch of points is measured: the [`Evaluate`] interface the search calls (so the
//! search can be tested on a cheap synthetic function), and [`EngineEvaluator`], which runs
//! every point as ordinary jobs through the study machinery.

use super::problem::Problem;
use crate::engine::context::ContextCache;
use crate::engine::study::{
    Expanded, RunOutcome, StudySpec, TrackFacts, columns, facts_of, robust_values, run_local,
};
use crate::physics::decay::MAX_DECAY_THREADS;
use crate::physics::interrupt::Interrupt;

/// What one point measured.
#[derive(Clone, Debug, PartialEq)]
pub struct Measured {
    /// `values[m][s]`: metric `m` of [`Problem::metrics`] on seed `s` of [`Problem::seeds`],
    /// in the metric's unit (`None`: that run gave no value).
    pub values: Vec<Vec<Option<f64>>>,
    /// Why the point could not be measured (a failed run), if so.
    pub problem: Option<String>,
}

/// Measures a batch of points of a problem.
pub trait Evaluate: Sync {
    /// Measures every point of `points` (each the variables' values in their own units, in
    /// variable order) on every seed; one [`Measured`] per point, in order. A batch is the
    /// unit of parallel work.
    fn evaluate(&self, problem: &Problem, points: &[Vec<f64>]) -> Vec<Measured>;

    /// Measures the baseline of the point `x` ([`Problem::baseline_study`]'s point 1) on every
    /// seed. An evaluator that cannot (a synthetic function) says so in `problem`.
    fn evaluate_baseline(&self, problem: &Problem, x: &[f64]) -> Measured {
        let _ = x;
        Measured::failed(problem, "this evaluator cannot run a baseline")
    }
}

impl Measured {
    /// A point that could not be measured, for `why`.
    pub fn failed(problem: &Problem, why: impl Into<String>) -> Self {
        Self {
            values: vec![vec![None; problem.seeds.len()]; problem.metrics.len()],
            problem: Some(why.into()),
        }
    }
}

/// Any `Fn(&[f64]) -> Vec<f64>` giving the metrics' values of one point is an evaluator
/// that gives the same values on every seed: a synthetic objective for tests.
impl<F: Fn(&[f64]) -> Vec<f64> + Sync> Evaluate for F {
    fn evaluate(&self, problem: &Problem, points: &[Vec<f64>]) -> Vec<Measured> {
        points
            .iter()
            .map(|x| Measured {
                values: self(x)
                    .into_iter()
                    .map(|v| vec![Some(v); problem.seeds.len()])
                    .collect(),
                problem: None,
            })
            .collect()
    }
}

/// Runs each batch as one study on this machine: the batch's points as a zipped study of the
/// base spec ([`Problem::batch_study`]), its jobs by [`run_local`] on `threads` threads (every
/// point × seed of the batch in parallel), the track facts by [`facts_of`], the metrics read
/// from the study's own columns — the same numbers a study of those points would give.
pub struct EngineEvaluator<'a> {
    /// Jobs computed in parallel.
    pub threads: usize,
    /// Track contexts shared between batches.
    pub contexts: ContextCache,
    /// Called after every iteration of any job (progress).
    pub on_iteration: &'a (dyn Fn() + Sync),
}

impl EngineEvaluator<'_> {
    /// Every point of `study` (its own and its baselines), in the study's point order.
    fn measure(&self, problem: &Problem, study: &StudySpec) -> Result<Vec<Measured>, String> {
        let study = study.expand(usize::MAX).map_err(|e| e.to_string())?;
        let outcomes = run_local(&study, self.threads, &self.contexts, self.on_iteration);
        let facts = facts_of(&study, &self.contexts, &Interrupt::new(), MAX_DECAY_THREADS)
            .map_err(|e| format!("track facts: {e}"))?
            .ok_or("track facts: interrupted")?;
        Ok(measure_study(problem, &study, &facts, &outcomes))
    }
}

/// What every point of `study` measured (its own points and its baselines, in the study's
/// point order): each run's metrics from its outcome and its point's track facts, read from
/// the study's own columns — the one reading of a study an optimisation makes, on this machine
/// ([`EngineEvaluator`]) and in the service (from the stored runs), so both give the same
/// numbers bit for bit. A run missing from `outcomes` or failed makes its point failed.
pub fn measure_study(
    problem: &Problem,
    study: &Expanded,
    facts: &[TrackFacts],
    outcomes: &[RunOutcome],
) -> Vec<Measured> {
    study
        .designs()
        .map(|p| {
            let Some(f) = facts.get(p.index) else {
                return Measured::failed(problem, format!("no track facts of point {}", p.index));
            };
            let cols = columns(&f.trains, f.wheel_passages_per_day.is_some());
            let mut failed = None;
            let per_seed: Vec<_> = problem
                .seeds
                .iter()
                .map(|seed| {
                    let o = outcomes
                        .iter()
                        .find(|o| o.point == p.index && o.seed == *seed);
                    match o {
                        None => failed = Some(format!("seed {seed}: not run")),
                        Some(RunOutcome {
                            problem: Some(e), ..
                        }) => failed = Some(format!("seed {seed}: {e}")),
                        Some(_) => {}
                    }
                    o.and_then(|o| o.metrics(f))
                })
                .collect();
            if let Some(why) = failed_condition(problem, study, p.index, outcomes) {
                failed = Some(why);
            }
            let values = problem
                .metrics
                .iter()
                .map(|name| {
                    let col = cols.iter().find(|c| &c.name == name);
                    // A robust optimisation reads each seed's statistic over the conditions.
                    if let Some(robust) =
                        col.and_then(|c| robust_values(study, facts, outcomes, p.index, c))
                    {
                        return robust;
                    }
                    per_seed
                        .iter()
                        .map(|m| col?.value(m.as_ref()?, f))
                        .collect()
                })
                .collect();
            Measured {
                values,
                problem: failed,
            }
        })
        .collect()
}

/// Why a condition of the design point `design` of a robust study did not measure (a run
/// missing or failed), if one did not: the point is then failed as for its own runs.
fn failed_condition(
    problem: &Problem,
    study: &Expanded,
    design: usize,
    outcomes: &[RunOutcome],
) -> Option<String> {
    let conditions = study.robust.as_ref()?;
    for k in 0..conditions.conditions.len() {
        let Some(point) = study.condition_point(design, k) else {
            return Some(format!("condition {k}: not expanded"));
        };
        for seed in &problem.seeds {
            match outcomes
                .iter()
                .find(|o| o.point == point && o.seed == *seed)
            {
                None => return Some(format!("condition {k}, seed {seed}: not run")),
                Some(RunOutcome {
                    problem: Some(e), ..
                }) => return Some(format!("condition {k}, seed {seed}: {e}")),
                Some(_) => {}
            }
        }
    }
    None
}

impl Evaluate for EngineEvaluator<'_> {
    fn evaluate(&self, problem: &Problem, points: &[Vec<f64>]) -> Vec<Measured> {
        if points.is_empty() {
            return vec![];
        }
        batch_points(
            problem,
            points.len(),
            self.measure(problem, &problem.batch_study(points)),
        )
    }

    fn evaluate_baseline(&self, problem: &Problem, x: &[f64]) -> Measured {
        baseline_point(problem, self.measure(problem, &problem.baseline_study(x)))
    }
}

/// The measured points of a batch study ([`Problem::batch_study`]): its first `n` points (the
/// points asked for), or each of them failed with the batch's error. Every evaluator, local or
/// stored, answers a batch through this.
pub fn batch_points(
    problem: &Problem,
    n: usize,
    measured: Result<Vec<Measured>, String>,
) -> Vec<Measured> {
    match measured {
        Ok(mut all) => {
            all.truncate(n);
            all
        }
        Err(e) => (0..n).map(|_| Measured::failed(problem, &e)).collect(),
    }
}

/// The baseline of a baseline study ([`Problem::baseline_study`]: the optimum, then its
/// baseline), or failed with the study's error.
pub fn baseline_point(problem: &Problem, measured: Result<Vec<Measured>, String>) -> Measured {
    match measured {
        Ok(all) => all
            .into_iter()
            .nth(1)
            .unwrap_or_else(|| Measured::failed(problem, "the study has no baseline point")),
        Err(e) => Measured::failed(problem, e),
    }
}
