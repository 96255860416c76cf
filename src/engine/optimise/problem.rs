//! Validation of an optimisation spec into a [`Problem`]: every bad input is a [`SpecError`]
//! naming the field and the allowed range, as for a study (unknown path or metric, empty or
//! inverted bounds, a log scale with a bound ≤ 0, a budget over the cap, a constraint no point
//! can meet); and the search space of the problem: the unit cube of the variables.

use serde_json::Value;

use super::spec::{
    Constraint, Direction, MAX_BUDGET, MAX_SWARM, MAX_VARIABLES, OptimiseSpec, Scale, Variable,
};
use crate::engine::spec::TrafficEntry;
use crate::engine::spec::{MAX_NAME_CHARS, SpecError, parse_spec};
use crate::engine::study::expand::point_spec;
use crate::engine::study::path::{check_path, get_path};
use crate::engine::study::traffic_share::{freight_share, is_freight_share};
use crate::engine::study::{Axis, Baseline, Better, Combine, Seeds, StudySpec, columns};

fn err(field: impl Into<String>, message: impl Into<String>) -> SpecError {
    SpecError {
        field: field.into(),
        message: message.into(),
    }
}

/// A checked optimisation: the spec with its seeds, swarm size, objective direction and the
/// metrics every evaluation must measure resolved.
#[derive(Clone, Debug, PartialEq)]
pub struct Problem {
    /// The spec as submitted (seeds normalised to a list).
    pub spec: OptimiseSpec,
    /// The seeds every evaluation runs, in order.
    pub seeds: Vec<u64>,
    /// Particles per generation.
    pub swarm: usize,
    /// The objective's direction (given, or the metric's better direction).
    pub direction: Direction,
    /// The objective's unit.
    pub objective_unit: &'static str,
    /// The metrics each evaluation measures: the objective first, then the metric
    /// constraints in constraint order.
    pub metrics: Vec<String>,
}

/// The column names (and units, directions) a study of `base` would have.
fn known_columns(base: &Value) -> Result<Vec<(String, &'static str, Better)>, SpecError> {
    let spec = parse_spec(&base.to_string()).map_err(|e| base_err(&e))?;
    let scenario = spec.validate().map_err(|e| base_err(&e))?;
    let trains: Vec<(String, f64)> = scenario
        .trains
        .iter()
        .map(|t| (t.label.clone(), t.train.speed_m_s))
        .collect();
    Ok(columns(&trains, scenario.wheel_passages_per_day.is_some())
        .into_iter()
        .map(|c| (c.name, c.unit, c.better))
        .collect())
}

fn base_err(e: &SpecError) -> SpecError {
    err(
        if e.field.is_empty() {
            "base".to_string()
        } else {
            format!("base.{}", e.field)
        },
        e.message.clone(),
    )
}

fn check_metric(
    field: &str,
    name: &str,
    known: &[(String, &'static str, Better)],
) -> Result<usize, SpecError> {
    known.iter().position(|(n, _, _)| n == name).ok_or_else(|| {
        err(
            field,
            format!(
                "{name:?} is not a metric of this traffic; one of: {}",
                known
                    .iter()
                    .map(|(n, _, _)| n.as_str())
                    .collect::<Vec<_>>()
                    .join(", ")
            ),
        )
    })
}

impl Variable {
    /// The variable's value at `u` in [0, 1] of its unit interval, in its own unit: linear or
    /// log between the bounds, rounded to 6 significant digits (a continuous field) or to the
    /// nearest whole number within the bounds (an integer one). The rounding makes nearby
    /// points of the swarm one cached evaluation.
    pub fn at(&self, u: f64) -> f64 {
        let u = if u.is_finite() {
            u.clamp(0.0, 1.0)
        } else {
            0.0
        };
        let x = match self.scale {
            Scale::Linear => self.min + (self.max - self.min) * u,
            Scale::Log => self.min * (self.max / self.min).powf(u),
        };
        if self.integer {
            x.round().clamp(self.min.ceil(), self.max.floor())
        } else {
            format!("{x:.5e}")
                .parse::<f64>()
                .unwrap_or(x)
                .clamp(self.min, self.max)
        }
    }

    /// The JSON value of `x` for this field (an integer for an integer variable).
    pub fn json(&self, x: f64) -> Value {
        if self.integer {
            serde_json::json!(x as i64)
        } else {
            serde_json::json!(x)
        }
    }
}

impl Problem {
    /// Number of variables (the dimension of the search).
    pub fn dimension(&self) -> usize {
        self.spec.variables.len()
    }

    /// The variables' values (their own units) at the unit-cube point `u`.
    pub fn point(&self, u: &[f64]) -> Vec<f64> {
        self.spec
            .variables
            .iter()
            .zip(u)
            .map(|(v, u)| v.at(*u))
            .collect()
    }

    /// The study of one batch of points: the base spec, one zipped axis per variable holding
    /// the batch's values, the seeds; the first point is its own baseline (no extra runs).
    /// Expanding it gives each point's job spec by the study's path editor and one ordinary
    /// job per point and seed.
    pub fn batch_study(&self, points: &[Vec<f64>]) -> StudySpec {
        StudySpec {
            name: self.spec.name.clone(),
            base: self.spec.base.clone(),
            axes: self
                .spec
                .variables
                .iter()
                .enumerate()
                .map(|(i, v)| Axis {
                    path: v.path.clone(),
                    values: Some(points.iter().map(|p| v.json(p[i])).collect()),
                    range: None,
                })
                .collect(),
            combine: Combine::Zip,
            seeds: Some(Seeds::List(self.seeds.clone())),
            baseline: Some(Baseline::Point { point: 0 }),
            robust: self.spec.robust.clone(),
        }
    }

    /// The study of the point `x` and its baseline (`spec.baseline`, a `set`): point 0 is
    /// `x`, point 1 the baseline with the same seeds.
    pub fn baseline_study(&self, x: &[f64]) -> StudySpec {
        StudySpec {
            baseline: self.spec.baseline.clone(),
            ..self.batch_study(&[x.to_vec()])
        }
    }

    /// Points per variable of the equal-budget reference grid: the largest k with
    /// k^dimension ≤ budget.
    pub fn grid_size(&self) -> usize {
        let d = self.dimension() as u32;
        let mut k = 1usize;
        while (k + 1)
            .checked_pow(d)
            .is_some_and(|n| n <= self.spec.budget)
        {
            k += 1;
        }
        k
    }

    /// The reference grid's points (variables' own units): k values per variable, both bounds
    /// included, evenly spaced on each variable's scale, the first variable slowest.
    pub fn grid_points(&self) -> Vec<Vec<f64>> {
        let k = self.grid_size();
        if k < 2 {
            return vec![];
        }
        let d = self.dimension();
        let n = k.pow(d as u32);
        (0..n)
            .map(|mut i| {
                let mut u = vec![0.0; d];
                for j in (0..d).rev() {
                    u[j] = (i % k) as f64 / (k - 1) as f64;
                    i /= k;
                }
                self.point(&u)
            })
            .collect()
    }

    /// The normalised job spec (JSON, defaults filled) of the point with values `x`.
    /// Built by the study's own point editor, so a variable that is no JSON field (the
    /// freight share of the traffic) sets what a study sets.
    pub fn point_document(&self, x: &[f64]) -> Result<Value, String> {
        let values: Vec<Value> = self
            .spec
            .variables
            .iter()
            .zip(x)
            .map(|(v, x)| v.json(*x))
            .collect();
        let overrides: Vec<(&str, &Value, String)> = self
            .spec
            .variables
            .iter()
            .zip(&values)
            .enumerate()
            .map(|(i, (v, value))| (v.path.as_str(), value, format!("variables[{i}]")))
            .collect();
        let spec = point_spec(&self.spec.base, &overrides).map_err(|e| e.to_string())?;
        serde_json::to_value(spec).map_err(|e| e.to_string())
    }

    /// The value of each field constraint (`None` for metric constraints, or when the field
    /// is not a number) at the point with values `x`.
    pub fn field_values(&self, x: &[f64]) -> Vec<Option<f64>> {
        let doc = self.point_document(x).ok();
        self.spec
            .constraints
            .iter()
            .map(|c| {
                let field = c.field.as_deref()?;
                let doc = doc.as_ref()?;
                if is_freight_share(field) {
                    let traffic: Vec<TrafficEntry> =
                        serde_json::from_value(doc.get("traffic")?.clone()).ok()?;
                    return freight_share(&traffic);
                }
                get_path(doc, field)?.as_f64()
            })
            .collect()
    }
}

impl OptimiseSpec {
    /// Checks each variable: a known path, not twice, not the seed, finite bounds with
    /// max > min (log: min > 0; integer: a whole number between them).
    fn check_variables(&self) -> Result<(), SpecError> {
        for (i, v) in self.variables.iter().enumerate() {
            let field = format!("variables[{i}]");
            check_path(&format!("{field}.path"), &v.path)?;
            if let Some(j) = self.variables[..i].iter().position(|o| o.path == v.path) {
                return Err(err(
                    format!("{field}.path"),
                    format!(
                        "duplicate variable: variables[{j}] varies {:?} already",
                        v.path
                    ),
                ));
            }
            if v.path == "initial_roughness.seed" {
                return Err(err(
                    format!("{field}.path"),
                    "the roughness seeds are fixed by `seeds` (common random numbers), not searched",
                ));
            }
            if !v.min.is_finite() {
                return Err(err(format!("{field}.min"), "must be a finite number"));
            }
            if !v.max.is_finite() {
                return Err(err(format!("{field}.max"), "must be a finite number"));
            }
            if v.min >= v.max {
                return Err(err(
                    format!("{field}.max"),
                    format!(
                        "the bounds are empty or inverted: max must be > min ({})",
                        v.min
                    ),
                ));
            }
            if v.scale == Scale::Log && v.min <= 0.0 {
                return Err(err(
                    format!("{field}.min"),
                    format!("a log scale needs min > 0 (got {})", v.min),
                ));
            }
            if v.integer && v.min.ceil() > v.max.floor() {
                return Err(err(
                    format!("{field}.max"),
                    format!("no whole number lies from {} to {}", v.min, v.max),
                ));
            }
        }
        Ok(())
    }

    /// Checks the optimisation; `max_jobs` caps budget × seeds (the jobs it may run).
    pub fn check(&self, max_jobs: usize) -> Result<Problem, SpecError> {
        if self.name.chars().count() > MAX_NAME_CHARS {
            return Err(err("name", "at most 200 characters"));
        }
        if !self.base.is_object() {
            return Err(err("base", "must be a job spec (a JSON object)"));
        }
        if self.variables.is_empty() || self.variables.len() > MAX_VARIABLES {
            return Err(err(
                "variables",
                format!("must list 1 to {MAX_VARIABLES} variables"),
            ));
        }
        self.check_variables()?;
        let seeds = Seeds::resolve(self.seeds.as_ref(), || {
            parse_spec(&self.base.to_string())
                .map(|spec| spec.initial_roughness.seed)
                .map_err(|e| base_err(&e))
        })?;
        // A robust evaluation runs its nominal and every condition on every seed.
        let per_seed = match &self.robust {
            Some(r) => 1 + r.conditions("robust")?.conditions.len(),
            None => 1,
        };
        let jobs_per_evaluation = seeds.len() * per_seed;
        let max_budget = MAX_BUDGET.min(max_jobs / jobs_per_evaluation);
        if !(1..=max_budget).contains(&self.budget) {
            return Err(err(
                "budget",
                format!(
                    "must be from 1 to {max_budget} evaluations ({jobs_per_evaluation} jobs \
                     each; at most {max_jobs} jobs and {MAX_BUDGET} evaluations; got {})",
                    self.budget
                ),
            ));
        }
        let swarm = match self.swarm {
            Some(s) => {
                if !(2..=MAX_SWARM).contains(&s) {
                    return Err(err(
                        "swarm",
                        format!("must be from 2 to {MAX_SWARM} particles (got {s})"),
                    ));
                }
                s
            }
            None => (4 + 2 * self.variables.len()).min(self.budget.max(2)),
        };
        let known = known_columns(&self.base)?;
        let o = check_metric("objective.metric", &self.objective.metric, &known)?;
        let (_, objective_unit, better) = known[o];
        let direction = self.objective.direction.unwrap_or(match better {
            Better::Lower => Direction::Minimise,
            Better::Higher => Direction::Maximise,
        });
        let mut metrics = vec![self.objective.metric.clone()];
        for (i, c) in self.constraints.iter().enumerate() {
            let field = format!("constraints[{i}]");
            check_constraint(&field, c)?;
            if let Some(m) = &c.metric {
                let k = check_metric(&format!("{field}.metric"), m, &known)?;
                check_noise_bounds(&field, c, known[k].1)?;
                metrics.push(m.clone());
            }
        }
        let mut spec = self.clone();
        spec.seeds = Some(Seeds::List(seeds.clone()));
        let problem = Problem {
            spec,
            seeds,
            swarm,
            direction,
            objective_unit,
            metrics,
        };
        // Both corners of the box must make valid job specs (the path editor and the job
        // spec's own ranges), blamed on the bound responsible.
        for (corner, bound) in [(0.0, "min"), (1.0, "max")] {
            let us = vec![corner; problem.dimension()];
            let x = problem.point(&us);
            let batch = problem.batch_study(std::slice::from_ref(&x));
            if let Err(e) = batch.expand(usize::MAX) {
                return Err(blame(e, bound));
            }
        }
        check_fields_feasible(&problem)?;
        match &problem.spec.baseline {
            None => {}
            Some(Baseline::Point { .. }) => {
                return Err(err(
                    "baseline",
                    "must be {\"set\": {path: value, …}}: an optimisation has no points to \
                     name",
                ));
            }
            Some(Baseline::Set { .. }) => {
                let centre = problem.point(&vec![0.5; problem.dimension()]);
                problem.baseline_study(&centre).expand(usize::MAX)?;
            }
        }
        if problem.spec.reference_grid && problem.grid_size() < 2 {
            return Err(err(
                "reference_grid",
                format!(
                    "needs a budget of at least 2^{} = {} evaluations (two points per \
                     variable; got {})",
                    problem.dimension(),
                    1usize << problem.dimension(),
                    problem.spec.budget
                ),
            ));
        }
        Ok(problem)
    }
}

/// `axes[i]…` of the batch study → `variables[i].min` / `.max`.
fn blame(e: SpecError, bound: &str) -> SpecError {
    if let Some(i) = e
        .field
        .strip_prefix("axes[")
        .and_then(|rest| rest.split(']').next())
    {
        return err(format!("variables[{i}].{bound}"), e.message);
    }
    e
}

fn check_constraint(field: &str, c: &Constraint) -> Result<(), SpecError> {
    match (&c.metric, &c.field) {
        (Some(_), None) => {}
        (None, Some(path)) => check_path(&format!("{field}.field"), path)?,
        _ => return Err(err(field, "give exactly one of `metric` and `field`")),
    }
    for (name, b) in [("min", c.min), ("max", c.max)] {
        if b.is_some_and(|b| !b.is_finite()) {
            return Err(err(format!("{field}.{name}"), "must be a finite number"));
        }
    }
    match (c.min, c.max) {
        (None, None) => Err(err(field, "give `min`, `max` or both")),
        (Some(lo), Some(hi)) if lo > hi => Err(err(
            format!("{field}.max"),
            format!("the constraint is empty: max must be ≥ min ({lo})"),
        )),
        _ => Ok(()),
    }
}

/// Bounds of a noise level (a metric in dB(A)), dB(A): from the threshold of hearing to far
/// above any rolling noise; a bound outside them is a slip (a level in dB re 1 pW, or a
/// growth rate's bound on the wrong metric).
pub const NOISE_BOUNDS_DBA: (f64, f64) = (0.0, 200.0);

/// A constraint on a noise metric (unit dB(A)) must bound it within [`NOISE_BOUNDS_DBA`].
fn check_noise_bounds(field: &str, c: &Constraint, unit: &str) -> Result<(), SpecError> {
    if unit != "dB(A)" {
        return Ok(());
    }
    let (lo, hi) = NOISE_BOUNDS_DBA;
    for (name, b) in [("min", c.min), ("max", c.max)] {
        if let Some(b) = b
            && !(lo..=hi).contains(&b)
        {
            return Err(err(
                format!("{field}.{name}"),
                format!("a noise level must be from {lo} to {hi} dB(A) (got {b})"),
            ));
        }
    }
    Ok(())
}

/// A field constraint no point of the box can meet is bad input: a field that is not a
/// variable has the base spec's value everywhere; a variable's field ranges over its bounds.
fn check_fields_feasible(problem: &Problem) -> Result<(), SpecError> {
    let lo = problem.field_values(&problem.point(&vec![0.0; problem.dimension()]));
    let hi = problem.field_values(&problem.point(&vec![1.0; problem.dimension()]));
    for (i, c) in problem.spec.constraints.iter().enumerate() {
        let Some(path) = &c.field else { continue };
        let field = format!("constraints[{i}].field");
        let (Some(a), Some(b)) = (lo[i], hi[i]) else {
            return Err(err(
                field,
                format!("{path:?} is not a number in the job spec (null or not numeric)"),
            ));
        };
        let (a, b) = (a.min(b), a.max(b));
        let empty = c.min.is_some_and(|m| b < m) || c.max.is_some_and(|m| a > m);
        if empty {
            let is_variable = problem.spec.variables.iter().any(|v| &v.path == path);
            let why = if is_variable {
                format!("the variable's bounds give {a} to {b}")
            } else {
                format!("{path} is {a} at every point (not a variable)")
            };
            return Err(err(
                field,
                format!(
                    "infeasible: no point meets it ({why}; allowed {} to {})",
                    c.min.map_or("−∞".to_string(), |m| m.to_string()),
                    c.max.map_or("∞".to_string(), |m| m.to_string())
                ),
            ));
        }
    }
    Ok(())
}
