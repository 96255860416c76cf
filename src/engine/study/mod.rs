//! Studies: a base job spec, axes that vary fields of it, and roughness seeds — expanded into
//! ordinary jobs (one per point and seed), then aggregated into one row per point with the mean
//! and spread over its seeds of the metrics a damper designer compares, each compared with the
//! point's baseline seed by seed (paired, with a 95 % interval; docs/studies.md).
//!
//! Expansion, metrics and aggregation are pure (only [`local`] runs jobs): the service and
//! `railwear study` expand the same spec into the same points and aggregate the same per-run
//! outcomes with [`aggregate()`], so both give the same numbers bit for bit.
//!
//! - An axis is a path into the job spec's JSON (`track.tuning_hz`, `track.pads`,
//!   `traffic[0].share`, `passes_per_iteration`, …) with `values` or a `range`.
//! - `traffic.freight_share` is an axis of the whole traffic mix: the freight entries get
//!   that share and the other trains keep their ratios ([`traffic_share`]).
//! - Axes combine as a grid (the first axis varies slowest) or zipped (all the same length).
//! - `seeds` is a list or a count (1..=n); each point runs once per seed with
//!   `initial_roughness.seed` set to it.
//! - The baseline of the differences is the base spec (default), a point of the study, or the
//!   base spec with some fields set (`{"set": {"track.damper": "none"}}`); with `set`, every
//!   point gets the baseline made from it by those overrides, so a pads axis keeps its own
//!   undamped baseline per pad (identical baselines are run once).
//!
//! - `robust` (optional) gives the site's temperatures with weights, the absorber's
//!   tolerances with N samples drawn alike for every design (common random numbers) and a
//!   statistic (`expected`, `quantile`, `worst`): each design then also runs every condition
//!   (temperature × sample) on every seed, and its row gets the robust value of each metric
//!   beside the nominal one ([`robust`], [`tolerance`], [`robust_stat`],
//!   [`robust_aggregate`]).
//!
//! One file per concept: [`spec`] (the study as submitted), [`path`] (the JSON-path editor of
//! the axes), [`expand`] (points and runs), [`metrics`] (run outcomes, track facts and the one
//! metric table [`METRICS`]), [`paired`] (paired comparisons over the seeds), [`aggregate`]
//! (the results table), [`render`] (CSV and Markdown) and [`local`] (the local runner of
//! `railwear study`).

pub mod aggregate;
pub mod expand;
pub mod local;
pub mod metrics;
pub mod paired;
pub mod path;
mod point_runs;
pub mod render;
pub mod robust;
pub mod robust_aggregate;
pub mod robust_stat;
pub mod spec;
pub mod tolerance;
pub mod traffic_share;

pub use crate::engine::limit::{IterationLevels, passes_to_limit};
pub use crate::engine::stat::{Mode, Stat};
pub use aggregate::{Best, MetricCell, ResultRow, RobustResults, StudyResults, aggregate};
pub use expand::{Expanded, Point, PointCondition, Run, spec_key};
pub use local::{facts_of, run_local, track_facts, undamped_track};
pub use metrics::{
    Better, Column, Extract, Kind, METRICS, Metric, RunMetrics, RunOutcome, TrackFacts, columns,
};
pub use paired::{CONFIDENCE, Paired, t_quantile};
pub use path::{nearby_paths, numeric_paths, valid_paths};
pub use robust::{Condition, Conditions, RobustSpec, SiteTemperature, Statistic};
pub use robust_aggregate::{RobustCell, robust_values};
pub use spec::{
    Axis, AxisRange, Baseline, Combine, DEFAULT_MAX_STUDY_JOBS, MAX_AXIS_VALUES, MAX_SEEDS, Scale,
    Seeds, StudySpec, parse_study,
};
