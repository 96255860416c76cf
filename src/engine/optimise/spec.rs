//! The optimisation as submitted: a base job spec, the variables, the objective, the
//! constraints, the seeds and the budget (docs/optimise.md).

use serde::{Deserialize, Serialize};
use serde_json::Value;

use crate::engine::spec::{SpecError, parse_with_path};
pub use crate::engine::study::Scale;
use crate::engine::study::{Baseline, RobustSpec, Seeds};

/// Most variables of one optimisation.
pub const MAX_VARIABLES: usize = 4;

/// Most evaluations (points) one optimisation may ask for.
pub const MAX_BUDGET: usize = 1000;

/// Most particles of one swarm generation (one parallel batch).
pub const MAX_SWARM: usize = 64;

/// One variable: a numeric field of the job spec searched between two bounds.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Variable {
    /// Path of the job-spec field, as for a study axis (`track.tuning_hz`,
    /// `track.lumped_mass_kg`, `traffic[0].share`, …).
    pub path: String,
    /// Lower bound, in the field's own unit (Hz, kg, …).
    pub min: f64,
    /// Upper bound (> `min`), in the field's own unit.
    pub max: f64,
    /// How the bounds map to the search's unit interval: `linear` (default) or `log`
    /// (equal ratios; both bounds > 0).
    #[serde(default)]
    pub scale: Scale,
    /// Whether the field takes whole numbers (rounded to the nearest; sent as a JSON integer).
    #[serde(default)]
    pub integer: bool,
}

/// Which way the objective is better.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum Direction {
    /// Smaller is better.
    Minimise,
    /// Larger is better.
    Maximise,
}

/// The objective: one study metric over the mean of the seeds.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Objective {
    /// A column of a study's results (`peak_corrugation_growth_per_pass`,
    /// `pp_band_growth_per_pass.freight`, `decay_rate_500_2000_db_per_m`, …; see
    /// [`METRICS`](crate::engine::study::METRICS)), in that metric's unit.
    pub metric: String,
    /// Minimise or maximise (default: the metric's better direction).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub direction: Option<Direction>,
}

/// One constraint: a metric (mean over the seeds) or a field of the point's job spec between
/// optional bounds, in that metric's or field's unit.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Constraint {
    /// A study metric (as for the objective); exactly one of `metric` and `field`.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub metric: Option<String>,
    /// Or a numeric field of the point's normalised job spec (`track.lumped_mass_kg`).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub field: Option<String>,
    /// The value must be ≥ this.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub min: Option<f64>,
    /// The value must be ≤ this.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub max: Option<f64>,
}

impl Constraint {
    /// The metric or field this constraint reads (`metric:` / `field:` are implied by which
    /// of the two is given).
    pub fn name(&self) -> &str {
        self.metric
            .as_deref()
            .or(self.field.as_deref())
            .unwrap_or("")
    }
}

/// The search method (both argmin 0.11 solvers, driven through the same cached, budgeted
/// cost function).
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum Algorithm {
    /// `ParticleSwarm`: global; each generation of `swarm` particles is one parallel batch.
    #[default]
    ParticleSwarm,
    /// `NelderMead`: local, one point at a time, from the simplex of the box's centre and the
    /// centre moved a quarter of the range along each variable (a careful default for a
    /// bounded search that knows nothing of the objective's shape).
    NelderMead,
}

impl Algorithm {
    /// The solver's name and version, as the result reports it.
    pub fn label(self) -> &'static str {
        match self {
            Self::ParticleSwarm => "argmin 0.11 ParticleSwarm (feasibility-first costs)",
            Self::NelderMead => "argmin 0.11 NelderMead (feasibility-first costs)",
        }
    }
}

/// An optimisation as submitted.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct OptimiseSpec {
    /// Free-text name (at most 200 characters).
    #[serde(default)]
    pub name: String,
    /// The base job spec (every field optional, as for a job).
    #[serde(default = "empty_object")]
    pub base: Value,
    /// The variables (1 to 4).
    pub variables: Vec<Variable>,
    /// What to minimise or maximise.
    pub objective: Objective,
    /// Constraints (any number, each met for a point to be feasible).
    #[serde(default)]
    pub constraints: Vec<Constraint>,
    /// The roughness seeds every evaluation runs (common random numbers): a list, or a count
    /// n meaning 1..=n (default: the base spec's seed alone).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub seeds: Option<Seeds>,
    /// Most evaluations (distinct points run), 1 to [`MAX_BUDGET`]; each costs one job per seed.
    pub budget: usize,
    /// Particles per swarm generation, evaluated as one parallel batch (2 to [`MAX_SWARM`];
    /// default 4 + 2 × variables, at most the budget).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub swarm: Option<usize>,
    /// Seed of the swarm's own random numbers (default 1): the same spec searches the same
    /// points. (Nelder–Mead draws none.)
    #[serde(default = "one")]
    pub search_seed: u64,
    /// The search method (default `particle_swarm`).
    #[serde(default)]
    pub algorithm: Algorithm,
    /// The reference design the optimum is compared with, seed by seed: `{"set": {path:
    /// value, …}}` applied to the optimum's job spec (as a study's baseline), e.g.
    /// `{"set": {"track.damper": "none", "track.tuning_hz": null}}` for the undamped track.
    /// Costs one run per seed. Default: none.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub baseline: Option<Baseline>,
    /// Also run a grid of the same budget (k points per variable, the largest k with
    /// k^variables ≤ budget, both bounds included) and compare the optimum with its best
    /// point, seed by seed: what the optimiser bought over a sweep that cost as much. Costs
    /// up to the budget again. Default: false.
    #[serde(default)]
    pub reference_grid: bool,
    /// The site's temperatures, the absorber's tolerances and the statistic over them, as a
    /// study's `robust` (docs/optimise.md): every evaluation then runs each condition on each
    /// seed, and the objective and the metric constraints are read as the statistic over the
    /// conditions, seed by seed, before the mean over the seeds. Default none.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub robust: Option<RobustSpec>,
}

fn empty_object() -> Value {
    Value::Object(serde_json::Map::new())
}

fn one() -> u64 {
    1
}

/// Parses an optimisation spec, naming the path of a malformed or unknown field.
pub fn parse_optimisation(json: &str) -> Result<OptimiseSpec, SpecError> {
    parse_with_path(json)
}
