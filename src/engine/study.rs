//! Studies: a base job spec, axes that vary fields of it, and roughness seeds — expanded into
//! ordinary jobs (one per point and seed), then aggregated into one row per point with the mean
//! and spread over its seeds of the metrics a damper designer compares (docs/studies.md).
//!
//! Everything here is pure: the service and `railwear study` expand the same spec into the
//! same points and aggregate the same per-run outcomes with [`aggregate`], so both give the
//! same numbers bit for bit.
//!
//! - An axis is a path into the job spec's JSON (`track.tuning_hz`, `track.pads`,
//!   `traffic[0].share`, `passes_per_iteration`, …) with `values` or a `range`.
//! - Axes combine as a grid (the first axis varies slowest) or zipped (all the same length).
//! - `seeds` is a list or a count (1..=n); each point runs once per seed with
//!   `initial_roughness.seed` set to it.
//! - The baseline of the differences is the base spec (default), a point of the study, or the
//!   base spec with some fields set (`{"set": {"track.damper": "none"}}`); with `set`, every
//!   point gets the baseline made from it by those overrides, so a pads axis keeps its own
//!   undamped baseline per pad (identical baselines are run once).

use serde::{Deserialize, Serialize};
use serde_json::Value;
use sha2::{Digest, Sha256};

pub use super::limit::{IterationLevels, passes_to_limit};
use super::spec::{JobSpec, KeepProfiles, Scenario, SpecError, parse_spec, parse_with_path};
use crate::physics::bands::{ISO3095_LIMIT_DB, corrugation_bands, nominal_centres_m};

/// Default cap on the jobs (points × seeds, baselines included) of one study.
pub const DEFAULT_MAX_STUDY_JOBS: usize = 400;

/// Most values one axis may list or one range may make.
pub const MAX_AXIS_VALUES: usize = 1000;

/// Most seeds of a study.
pub const MAX_SEEDS: usize = 100;

fn err(field: impl Into<String>, message: impl Into<String>) -> SpecError {
    SpecError {
        field: field.into(),
        message: message.into(),
    }
}

/// How axis values are spaced in a range.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize, Default)]
#[serde(rename_all = "snake_case")]
pub enum Scale {
    /// Equal steps.
    #[default]
    Linear,
    /// Equal ratios (start and stop > 0).
    Log,
}

/// `steps` values from `start` to `stop` (both included).
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct AxisRange {
    /// First value.
    pub start: f64,
    /// Last value.
    pub stop: f64,
    /// Number of values (1 to 1000).
    pub steps: usize,
    /// Spacing.
    #[serde(default)]
    pub scale: Scale,
}

/// One axis of a study.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Axis {
    /// Path of the job-spec field (`track.tuning_hz`, `traffic[0].share`, …).
    pub path: String,
    /// The values (JSON of the field's type).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub values: Option<Vec<Value>>,
    /// Or a numeric range.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub range: Option<AxisRange>,
}

/// How axes combine.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize, Default)]
#[serde(rename_all = "snake_case")]
pub enum Combine {
    /// Every combination (first axis slowest).
    #[default]
    Grid,
    /// The i-th values of every axis together.
    Zip,
}

/// The seeds: a list, or a count n meaning 1..=n.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(untagged)]
pub enum Seeds {
    /// A count.
    Count(usize),
    /// Explicit seeds.
    List(Vec<u64>),
}

/// The baseline of the differences.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(untagged)]
pub enum Baseline {
    /// A point of the study by index.
    Point {
        /// Point index.
        point: usize,
    },
    /// Each point with these fields set (paths as for axes).
    Set {
        /// Path → value.
        set: serde_json::Map<String, Value>,
    },
}

/// A study as submitted.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct StudySpec {
    /// Free-text name (at most 200 characters).
    #[serde(default)]
    pub name: String,
    /// The base job spec (every field optional, as for a job).
    #[serde(default = "empty_object")]
    pub base: Value,
    /// The axes (1 to 4).
    pub axes: Vec<Axis>,
    /// Grid (default) or zip.
    #[serde(default)]
    pub combine: Combine,
    /// Seeds (default: the base spec's seed alone).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub seeds: Option<Seeds>,
    /// Baseline of the differences (default: the base spec).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub baseline: Option<Baseline>,
}

fn empty_object() -> Value {
    Value::Object(serde_json::Map::new())
}

/// One point of an expanded study.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct Point {
    /// Stable index (grid order, then baselines).
    pub index: usize,
    /// The axis values of this point, in axis order (empty for a `set` baseline).
    pub values: Vec<Value>,
    /// Whether this point is a baseline.
    pub baseline: bool,
    /// Index of the point this one is compared with (`None` for baselines).
    pub baseline_point: Option<usize>,
    /// The point's normalised job spec without its seed (the seed is set per run).
    pub spec: JobSpec,
}

/// One run of a point (one job).
#[derive(Clone, Debug, PartialEq)]
pub struct Run {
    /// Point index.
    pub point: usize,
    /// Seed index.
    pub seed_index: usize,
    /// The roughness seed.
    pub seed: u64,
    /// Its scenario (validated).
    pub scenario: Scenario,
    /// SHA-256 (hex) of the normalised spec JSON: identical runs have identical keys.
    pub key: String,
}

/// An expanded study.
#[derive(Clone, Debug, PartialEq)]
pub struct Expanded {
    /// The normalised study spec (the seeds as a list).
    pub spec: StudySpec,
    /// Axis paths.
    pub axis_paths: Vec<String>,
    /// Points (grid points first, then baselines).
    pub points: Vec<Point>,
    /// Seeds.
    pub seeds: Vec<u64>,
    /// Runs, point-major then seed.
    pub runs: Vec<Run>,
}

/// Every leaf and inner path of the default job spec's JSON (`track`, `track.tuning_hz`,
/// `traffic`, `traffic[0].share`, …) and of its optional fields (a measured record,
/// trains per day, a wear calibration): the paths an axis may name.
pub fn valid_paths() -> Vec<String> {
    let mut full = JobSpec::default();
    full.initial_roughness.measured = Some(super::spec::MeasuredRoughness {
        record: String::new(),
        mode: super::spec::MeasuredMode::default(),
        data: None,
    });
    for e in &mut full.traffic {
        e.trains_per_day = Some(0.0);
        e.axles_per_train = Some(1);
    }
    full.wear_calibration = Some(super::spec::WearCalibration {
        id: String::new(),
        coefficient_kg_per_n_m: None,
    });
    let mut out = Vec::new();
    if let Ok(v) = serde_json::to_value(full) {
        collect_paths(&v, String::new(), &mut out);
    }
    out
}

fn collect_paths(v: &Value, prefix: String, out: &mut Vec<String>) {
    match v {
        Value::Object(map) => {
            for (k, child) in map {
                let p = if prefix.is_empty() {
                    k.clone()
                } else {
                    format!("{prefix}.{k}")
                };
                out.push(p.clone());
                collect_paths(child, p, out);
            }
        }
        Value::Array(items) => {
            for (i, child) in items.iter().enumerate() {
                let p = format!("{prefix}[{i}]");
                out.push(p.clone());
                collect_paths(child, p, out);
            }
        }
        _ => {}
    }
}

/// Levenshtein distance (paths are short).
fn distance(a: &str, b: &str) -> usize {
    let b: Vec<char> = b.chars().collect();
    let mut row: Vec<usize> = (0..=b.len()).collect();
    for (i, ca) in a.chars().enumerate() {
        let mut prev = row[0];
        row[0] = i + 1;
        for (j, cb) in b.iter().enumerate() {
            let cur = row[j + 1];
            row[j + 1] = (prev + usize::from(ca != *cb))
                .min(row[j] + 1)
                .min(row[j + 1] + 1);
            prev = cur;
        }
    }
    row[b.len()]
}

/// Up to five valid paths nearest to `path` (by edit distance, then by shared last segment).
pub fn nearby_paths(path: &str) -> Vec<String> {
    let last = path.rsplit('.').next().unwrap_or(path);
    let mut scored: Vec<(usize, String)> = valid_paths()
        .into_iter()
        .map(|p| {
            let tail = p.rsplit('.').next().unwrap_or(&p).to_string();
            let d = distance(path, &p).min(distance(last, &tail) + 1);
            (d, p)
        })
        .collect();
    scored.sort();
    scored.into_iter().take(5).map(|(_, p)| p).collect()
}

/// One segment of a path: a key, then optional array indices.
fn segments(path: &str) -> Option<Vec<(String, Vec<usize>)>> {
    let mut out = Vec::new();
    for part in path.split('.') {
        let (key, rest) = match part.find('[') {
            Some(i) => (&part[..i], &part[i..]),
            None => (part, ""),
        };
        if key.is_empty() {
            return None;
        }
        let mut idx = Vec::new();
        let mut rest = rest;
        while !rest.is_empty() {
            let close = rest.find(']')?;
            if !rest.starts_with('[') {
                return None;
            }
            idx.push(rest[1..close].parse().ok()?);
            rest = &rest[close + 1..];
        }
        out.push((key.to_string(), idx));
    }
    Some(out)
}

/// Sets the field at `path` of the JSON object `doc` to `value`, creating missing objects along
/// the way (the base spec may omit them); array indices must exist. `Err` if the path is
/// malformed or crosses a non-object.
fn set_path(doc: &mut Value, path: &str, value: Value) -> Result<(), String> {
    let segs = segments(path).ok_or_else(|| format!("{path:?} is not a field path"))?;
    let mut cur = doc;
    let n = segs.len();
    for (i, (key, idx)) in segs.into_iter().enumerate() {
        let obj = cur
            .as_object_mut()
            .ok_or_else(|| format!("{path:?}: {key} is not inside an object"))?;
        let last = i + 1 == n && idx.is_empty();
        if last {
            obj.insert(key, value);
            return Ok(());
        }
        let mut next = obj.entry(key.clone()).or_insert_with(|| {
            if idx.is_empty() {
                empty_object()
            } else {
                Value::Array(Vec::new())
            }
        });
        for (k, j) in idx.iter().enumerate() {
            let arr = next
                .as_array_mut()
                .ok_or_else(|| format!("{path:?}: {key} is not a list"))?;
            let len = arr.len();
            let slot = arr
                .get_mut(*j)
                .ok_or_else(|| format!("{path:?}: index {j} is beyond the {len} entries"))?;
            if i + 1 == n && k + 1 == idx.len() {
                *slot = value;
                return Ok(());
            }
            next = slot;
        }
        cur = next;
    }
    Ok(())
}

/// The path must name a field of the job spec (or an element of one of its lists).
fn check_path(field: &str, path: &str) -> Result<(), SpecError> {
    let normalised = normalise_indices(path);
    let known = valid_paths()
        .iter()
        .any(|p| normalise_indices(p) == normalised);
    if segments(path).is_some() && known {
        return Ok(());
    }
    Err(err(
        field,
        format!(
            "{path:?} is not a field of the job spec; nearby valid paths: {}",
            nearby_paths(path).join(", ")
        ),
    ))
}

/// `traffic[2].share` → `traffic[].share` (any index of a list is a field of the spec).
fn normalise_indices(p: &str) -> String {
    let mut out = String::with_capacity(p.len());
    let mut skipping = false;
    for c in p.chars() {
        match c {
            '[' => {
                skipping = true;
                out.push('[');
            }
            ']' => {
                skipping = false;
                out.push(']');
            }
            _ if skipping => {}
            _ => out.push(c),
        }
    }
    out
}

fn range_values(field: &str, r: &AxisRange) -> Result<Vec<Value>, SpecError> {
    if !(1..=MAX_AXIS_VALUES).contains(&r.steps) {
        return Err(err(
            format!("{field}.steps"),
            format!("must be from 1 to {MAX_AXIS_VALUES} (got {})", r.steps),
        ));
    }
    if !r.start.is_finite() || !r.stop.is_finite() {
        return Err(err(field, "start and stop must be finite numbers"));
    }
    if r.scale == Scale::Log && !(r.start > 0.0 && r.stop > 0.0) {
        return Err(err(
            format!("{field}.scale"),
            "a log range needs start > 0 and stop > 0",
        ));
    }
    let n = r.steps;
    Ok((0..n)
        .map(|i| {
            let t = if n == 1 {
                0.0
            } else {
                i as f64 / (n - 1) as f64
            };
            let v = match r.scale {
                Scale::Linear => r.start + (r.stop - r.start) * t,
                Scale::Log => r.start * (r.stop / r.start).powf(t),
            };
            serde_json::json!(v)
        })
        .collect())
}

/// SHA-256 (hex) of a normalised spec's JSON without its name (the name does not change what
/// is computed): runs with equal keys compute the same thing.
pub fn spec_key(spec: &JobSpec) -> String {
    let unnamed = JobSpec {
        name: String::new(),
        ..spec.clone()
    };
    let json = serde_json::to_vec(&unnamed).unwrap_or_default();
    Sha256::digest(&json)
        .iter()
        .map(|b| format!("{b:02x}"))
        .collect()
}

/// Builds the point spec from the base with `overrides` (path, value, field to blame).
fn point_spec(base: &Value, overrides: &[(&str, &Value, String)]) -> Result<JobSpec, SpecError> {
    let mut doc = base.clone();
    for (path, value, field) in overrides {
        set_path(&mut doc, path, (*value).clone()).map_err(|m| err(field.clone(), m))?;
    }
    let text = doc.to_string();
    let spec = parse_spec(&text).map_err(|e| blame(e, overrides))?;
    spec.validate().map_err(|e| blame(e, overrides))?;
    Ok(spec)
}

/// Names the axis value responsible for a spec error (the override whose path the failing
/// field lies in), keeping the field's own message and allowed range; otherwise the field of
/// the base spec.
fn blame(e: SpecError, overrides: &[(&str, &Value, String)]) -> SpecError {
    for (path, _, field) in overrides {
        if e.field == *path
            || e.field.starts_with(&format!("{path}."))
            || e.field.starts_with(&format!("{path}["))
        {
            return err(field.clone(), format!("{}: {}", e.field, e.message));
        }
    }
    err(
        if e.field.is_empty() {
            "base".to_string()
        } else {
            format!("base.{}", e.field)
        },
        e.message,
    )
}

impl StudySpec {
    /// Checks the study and expands it into points and runs; `max_jobs` caps points × seeds.
    pub fn expand(&self, max_jobs: usize) -> Result<Expanded, SpecError> {
        if self.name.chars().count() > 200 {
            return Err(err("name", "at most 200 characters"));
        }
        if !self.base.is_object() {
            return Err(err("base", "must be a job spec (a JSON object)"));
        }
        if self.axes.is_empty() || self.axes.len() > 4 {
            return Err(err("axes", "must list 1 to 4 axes"));
        }
        let mut axis_values = Vec::with_capacity(self.axes.len());
        for (a, axis) in self.axes.iter().enumerate() {
            let field = format!("axes[{a}]");
            check_path(&format!("{field}.path"), &axis.path)?;
            if let Some(b) = self.axes[..a].iter().position(|o| o.path == axis.path) {
                return Err(err(
                    format!("{field}.path"),
                    format!("duplicate axis: axes[{b}] varies {:?} already", axis.path),
                ));
            }
            if axis.path == "initial_roughness.seed" {
                return Err(err(
                    format!("{field}.path"),
                    "the roughness seed is varied by `seeds`, not by an axis",
                ));
            }
            let values = match (&axis.values, &axis.range) {
                (Some(v), None) => {
                    if v.is_empty() || v.len() > MAX_AXIS_VALUES {
                        return Err(err(
                            format!("{field}.values"),
                            format!("must list 1 to {MAX_AXIS_VALUES} values"),
                        ));
                    }
                    v.clone()
                }
                (None, Some(r)) => range_values(&format!("{field}.range"), r)?,
                _ => {
                    return Err(err(field, "give exactly one of `values` and `range`"));
                }
            };
            axis_values.push(values);
        }
        let seeds: Vec<u64> = match &self.seeds {
            None => {
                let spec = parse_spec(&self.base.to_string()).map_err(|e| blame(e, &[]))?;
                vec![spec.initial_roughness.seed]
            }
            Some(Seeds::Count(n)) => {
                if !(1..=MAX_SEEDS).contains(n) {
                    return Err(err(
                        "seeds",
                        format!("must be from 1 to {MAX_SEEDS} (got {n})"),
                    ));
                }
                (1..=*n as u64).collect()
            }
            Some(Seeds::List(list)) => {
                if list.is_empty() || list.len() > MAX_SEEDS {
                    return Err(err("seeds", format!("must list 1 to {MAX_SEEDS} seeds")));
                }
                for (i, s) in list.iter().enumerate() {
                    if list[..i].contains(s) {
                        return Err(err(format!("seeds[{i}]"), format!("duplicate seed {s}")));
                    }
                }
                list.clone()
            }
        };
        // The combinations: indices into each axis's values.
        let combos: Vec<Vec<usize>> = match self.combine {
            Combine::Grid => {
                let mut combos = vec![vec![]];
                for values in &axis_values {
                    let mut next = Vec::with_capacity(combos.len() * values.len());
                    for c in &combos {
                        for j in 0..values.len() {
                            let mut c = c.clone();
                            c.push(j);
                            next.push(c);
                        }
                        if next.len() > max_jobs {
                            break;
                        }
                    }
                    combos = next;
                    if combos.len() > max_jobs {
                        break;
                    }
                }
                combos
            }
            Combine::Zip => {
                let n = axis_values[0].len();
                if let Some(a) = axis_values.iter().position(|v| v.len() != n) {
                    return Err(err(
                        format!("axes[{a}]"),
                        format!(
                            "zipped axes must all have {n} values (axes[0] has {n}, axes[{a}] has {})",
                            axis_values[a].len()
                        ),
                    ));
                }
                (0..n).map(|j| vec![j; axis_values.len()]).collect()
            }
        };
        let jobs_at_least = combos.len().saturating_mul(seeds.len());
        if jobs_at_least > max_jobs {
            return Err(err(
                "axes",
                format!(
                    "the study has at least {jobs_at_least} runs (points × {} seeds); this \
                     service accepts 1 to {max_jobs}",
                    seeds.len()
                ),
            ));
        }
        let mut points = Vec::with_capacity(combos.len() + 1);
        for combo in &combos {
            let overrides: Vec<(&str, &Value, String)> = combo
                .iter()
                .enumerate()
                .map(|(a, &j)| {
                    let field = match &self.axes[a].values {
                        Some(_) => format!("axes[{a}].values[{j}]"),
                        None => format!("axes[{a}].range"),
                    };
                    (self.axes[a].path.as_str(), &axis_values[a][j], field)
                })
                .collect();
            let spec = point_spec(&self.base, &overrides)?;
            points.push(Point {
                index: points.len(),
                values: overrides.iter().map(|(_, v, _)| (*v).clone()).collect(),
                baseline: false,
                baseline_point: None,
                spec,
            });
        }
        let grid = points.len();
        match &self.baseline {
            None => {
                let spec = point_spec(&self.base, &[])?;
                let index = grid;
                for p in &mut points {
                    p.baseline_point = Some(index);
                }
                points.push(Point {
                    index,
                    values: vec![],
                    baseline: true,
                    baseline_point: None,
                    spec,
                });
            }
            Some(Baseline::Point { point }) => {
                if *point >= grid {
                    return Err(err(
                        "baseline.point",
                        format!("must be a point index from 0 to {} (got {point})", grid - 1),
                    ));
                }
                for p in &mut points {
                    if p.index != *point {
                        p.baseline_point = Some(*point);
                    }
                }
                points[*point].baseline = true;
            }
            Some(Baseline::Set { set }) => {
                for path in set.keys() {
                    check_path(&format!("baseline.set.{path}"), path)?;
                }
                for i in 0..grid {
                    let mut overrides: Vec<(&str, &Value, String)> = combos[i]
                        .iter()
                        .enumerate()
                        .filter(|(a, _)| !set.contains_key(&self.axes[*a].path))
                        .map(|(a, &j)| {
                            (
                                self.axes[a].path.as_str(),
                                &axis_values[a][j],
                                format!("axes[{a}]"),
                            )
                        })
                        .collect();
                    for (path, value) in set {
                        overrides.push((path.as_str(), value, format!("baseline.set.{path}")));
                    }
                    let spec = point_spec(&self.base, &overrides)?;
                    let key = spec_key(&spec);
                    let existing = points[grid..]
                        .iter()
                        .find(|p| spec_key(&p.spec) == key)
                        .map(|p| p.index);
                    let index = match existing {
                        Some(j) => j,
                        None => {
                            let index = points.len();
                            points.push(Point {
                                index,
                                values: vec![],
                                baseline: true,
                                baseline_point: None,
                                spec,
                            });
                            index
                        }
                    };
                    points[i].baseline_point = Some(index);
                }
            }
        }
        let total = points.len() * seeds.len();
        if total > max_jobs {
            return Err(err(
                "axes",
                format!(
                    "the study has {total} runs ({} points with baselines × {} seeds); this \
                     service accepts 1 to {max_jobs}",
                    points.len(),
                    seeds.len()
                ),
            ));
        }
        let base_keeps_profiles = self.base.get("keep_profiles").is_some();
        let mut runs = Vec::with_capacity(total);
        for p in &points {
            for (s, seed) in seeds.iter().enumerate() {
                let mut spec = p.spec.clone();
                spec.initial_roughness.seed = *seed;
                if !base_keeps_profiles {
                    // Study runs keep only the last profile unless the base says otherwise
                    // (the results use spectra only; 96 KB per iteration saved).
                    spec.keep_profiles = KeepProfiles::Last;
                }
                if spec.name.is_empty() || spec.name == JobSpec::default().name {
                    spec.name = format!("{} #{} seed {seed}", self.name, p.index);
                }
                let scenario = spec.validate().map_err(|e| err("seeds", e.to_string()))?;
                let key = spec_key(&scenario.spec);
                runs.push(Run {
                    point: p.index,
                    seed_index: s,
                    seed: *seed,
                    scenario,
                    key,
                });
            }
        }
        let mut spec = self.clone();
        spec.seeds = Some(Seeds::List(seeds.clone()));
        Ok(Expanded {
            spec,
            axis_paths: self.axes.iter().map(|a| a.path.clone()).collect(),
            points,
            seeds,
            runs,
        })
    }
}

/// Parses a study spec, naming the path of a malformed or unknown field.
pub fn parse_study(json: &str) -> Result<StudySpec, SpecError> {
    parse_with_path(json)
}

// ---------------------------------------------------------------------------------------------
// Outcomes and metrics
// ---------------------------------------------------------------------------------------------

/// What one finished (or failed) run produced.
#[derive(Clone, Debug, PartialEq)]
pub struct RunOutcome {
    /// Point index.
    pub point: usize,
    /// Seed.
    pub seed: u64,
    /// `None` when it succeeded; else the status and message (failed, cancelled, running …).
    pub problem: Option<String>,
    /// Initial roughness band levels, dB re 1 µm.
    pub initial_db: Vec<f64>,
    /// Every stored iteration, in order.
    pub iterations: Vec<IterationLevels>,
    /// Leading-wheel force band levels of each train in the last iteration, dB re 1 N.
    pub force_leading_db: Vec<Vec<f64>>,
}

/// Per-point track facts (the same for every seed).
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct TrackFacts {
    /// Pinned–pinned frequency of the point's track, Hz (`None`: no minimum in 500–1400 Hz).
    pub pinned_pinned_hz: Option<f64>,
    /// Its receptance level, dB re 1 m/N.
    pub pinned_pinned_level_db: Option<f64>,
    /// Its prominence (depth of the dip), dB.
    pub pinned_pinned_depth_db: Option<f64>,
    /// Pinned–pinned frequency of the same track without dampers, Hz (the band the metrics
    /// at "the pinned–pinned band" use).
    pub undamped_pinned_pinned_hz: Option<f64>,
    /// Train labels and speeds, m/s.
    pub trains: Vec<(String, f64)>,
    /// Natural frequency of one bay's absorber on its elastomer (rigid rail), Hz: the actual
    /// tuning (`None` without a single absorber mass).
    pub absorber_natural_frequency_hz: Option<f64>,
    /// Mean track decay rate over the 500–2000 Hz bands, dB/m (`docs/decay.md`).
    pub decay_rate_500_2000_db_per_m: Option<f64>,
    /// Decay rate per one-third-octave band 100–5000 Hz, dB/m.
    pub decay_rate_db_per_m: Vec<f64>,
    /// Wheel passages per day of the point's traffic, when its entries give trains per day
    /// (then the results have a `days_to_limit` column).
    #[serde(skip_serializing_if = "Option::is_none")]
    pub wheel_passages_per_day: Option<f64>,
}

/// The band (index) holding wavelength `lambda_m`, or `None` outside the 20 bands.
fn band_of(lambda_m: f64) -> Option<usize> {
    crate::physics::bands::band_index_of_wavelength(lambda_m)
}

/// The metrics of one successful run.
#[derive(Clone, Debug, PartialEq)]
pub struct RunMetrics {
    /// Largest growth rate over the bands at the end, per wheel passage.
    pub peak_growth_per_pass: f64,
    /// Its band's nominal wavelength, m.
    pub peak_growth_band_m: f64,
    /// Largest growth rate over the corrugation bands 0.063–0.016 m, per wheel passage.
    pub peak_corrugation_growth_per_pass: f64,
    /// Growth rate in the band of each train's undamped pinned–pinned wavelength, per passage.
    pub pp_band_growth_per_pass: Vec<Option<f64>>,
    /// Largest (final level − ISO 3095 limit) over the bands, dB.
    pub final_exceedance_db: f64,
    /// Passages until a band first reaches the limit.
    pub passes_to_limit: Option<f64>,
    /// Whether [`RunMetrics::passes_to_limit`] is extrapolated at the last growth rates.
    pub passes_to_limit_extrapolated: bool,
    /// Leading-wheel force level in each train's undamped pinned–pinned band, dB re 1 N.
    pub pp_band_force_db: Vec<Option<f64>>,
}

impl RunOutcome {
    /// The metrics of this run on a track with `facts`; `None` if it did not succeed or
    /// stored nothing.
    pub fn metrics(&self, facts: &TrackFacts) -> Option<RunMetrics> {
        if self.problem.is_some() {
            return None;
        }
        let last = self.iterations.last()?;
        let g = &last.growth_per_pass;
        let (mut peak, mut peak_band) = (f64::NEG_INFINITY, 0);
        for (b, v) in g.iter().enumerate() {
            if *v > peak {
                peak = *v;
                peak_band = b;
            }
        }
        let corr = corrugation_bands()
            .filter_map(|b| g.get(b).copied())
            .fold(f64::NEG_INFINITY, f64::max);
        let pp_bands: Vec<Option<usize>> = facts
            .trains
            .iter()
            .map(|(_, v)| facts.undamped_pinned_pinned_hz.and_then(|f| band_of(v / f)))
            .collect();
        let final_exceedance_db = last
            .roughness_db
            .iter()
            .zip(&ISO3095_LIMIT_DB)
            .map(|(l, lim)| l - lim)
            .fold(f64::NEG_INFINITY, f64::max);
        let (passes, extrapolated) = passes_to_limit(&self.initial_db, &self.iterations);
        Some(RunMetrics {
            peak_growth_per_pass: peak,
            peak_growth_band_m: nominal_centres_m()[peak_band],
            peak_corrugation_growth_per_pass: corr,
            pp_band_growth_per_pass: pp_bands
                .iter()
                .map(|b| b.and_then(|b| g.get(b).copied()))
                .collect(),
            final_exceedance_db,
            passes_to_limit: passes,
            passes_to_limit_extrapolated: extrapolated,
            pp_band_force_db: pp_bands
                .iter()
                .enumerate()
                .map(|(t, b)| {
                    b.and_then(|b| self.force_leading_db.get(t).and_then(|f| f.get(b).copied()))
                })
                .collect(),
        })
    }
}

// ---------------------------------------------------------------------------------------------
// Statistics and rows
// ---------------------------------------------------------------------------------------------

/// Mean and spread of one metric over a point's seeds.
#[derive(Clone, Copy, Debug, PartialEq, Serialize)]
pub struct Stat {
    /// Runs that gave a value.
    pub n: usize,
    /// Mean.
    pub mean: f64,
    /// Sample standard deviation (n − 1; 0 for one run).
    pub sd: f64,
    /// Smallest value.
    pub min: f64,
    /// Largest value.
    pub max: f64,
}

impl Stat {
    /// The statistics of `values` (`None` if empty or any is not finite).
    pub fn of(values: &[f64]) -> Option<Self> {
        if values.is_empty() || values.iter().any(|v| !v.is_finite()) {
            return None;
        }
        let n = values.len();
        let mean = values.iter().sum::<f64>() / n as f64;
        let sd = if n > 1 {
            (values.iter().map(|v| (v - mean).powi(2)).sum::<f64>() / (n - 1) as f64).sqrt()
        } else {
            0.0
        };
        Some(Self {
            n,
            mean,
            sd,
            min: values.iter().copied().fold(f64::INFINITY, f64::min),
            max: values.iter().copied().fold(f64::NEG_INFINITY, f64::max),
        })
    }
}

/// Which way a metric is better.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize)]
#[serde(rename_all = "snake_case")]
pub enum Better {
    /// Smaller is better (growth, exceedance, force).
    Lower,
    /// Larger is better (passages to the limit, decay rate).
    Higher,
}

/// A metric's statistics and its comparison with the baseline.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct MetricCell {
    /// Over the seeds (`None`: no run gave a value).
    pub stat: Option<Stat>,
    /// Mean minus the baseline's mean.
    pub difference: Option<f64>,
    /// Whether |difference| exceeds the seed spread, √(sd² + sd_baseline²).
    pub beyond_spread: Option<bool>,
}

/// The metric names of a result row, in column order, and which way each is better
/// (`days_to_limit` only `with_days`: when some point's traffic gives trains per day).
pub fn metric_columns(trains: &[(String, f64)], with_days: bool) -> Vec<(String, String, Better)> {
    let mut cols = vec![
        (
            "peak_growth_per_pass".into(),
            "1/wheel passage".into(),
            Better::Lower,
        ),
        ("peak_growth_band_m".into(), "m".into(), Better::Lower),
        (
            "peak_corrugation_growth_per_pass".into(),
            "1/wheel passage".into(),
            Better::Lower,
        ),
    ];
    for (t, _) in trains {
        cols.push((
            format!("pp_band_growth_per_pass.{t}"),
            "1/wheel passage".into(),
            Better::Lower,
        ));
    }
    cols.push(("final_exceedance_db".into(), "dB".into(), Better::Lower));
    cols.push((
        "passes_to_limit".into(),
        "wheel passages".into(),
        Better::Higher,
    ));
    if with_days {
        cols.push(("days_to_limit".into(), "days".into(), Better::Higher));
    }
    for (t, _) in trains {
        cols.push((
            format!("pp_band_force_db.{t}"),
            "dB re 1 N".into(),
            Better::Lower,
        ));
    }
    cols.push((
        "decay_rate_500_2000_db_per_m".into(),
        "dB/m".into(),
        Better::Higher,
    ));
    cols
}

fn metric_values(m: &RunMetrics, facts: &TrackFacts, with_days: bool) -> Vec<Option<f64>> {
    let mut v = vec![
        Some(m.peak_growth_per_pass),
        Some(m.peak_growth_band_m),
        Some(m.peak_corrugation_growth_per_pass),
    ];
    v.extend(m.pp_band_growth_per_pass.iter().copied());
    v.push(Some(m.final_exceedance_db));
    v.push(m.passes_to_limit);
    if with_days {
        v.push(super::limit::days(
            m.passes_to_limit,
            facts.wheel_passages_per_day,
        ));
    }
    v.extend(m.pp_band_force_db.iter().copied());
    v.push(facts.decay_rate_500_2000_db_per_m);
    v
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
    /// The track's facts.
    pub track: TrackFacts,
    /// Metrics in [`metric_columns`] order.
    pub metrics: Vec<MetricCell>,
}

/// The best point of one metric.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct Best {
    /// Metric name.
    pub metric: String,
    /// Lower or higher is better.
    pub better: Better,
    /// Point index (`None`: no point has a value).
    pub point: Option<usize>,
    /// Its mean.
    pub mean: Option<f64>,
}

/// The results table of a study.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct StudyResults {
    /// Axis paths.
    pub axes: Vec<String>,
    /// Seeds.
    pub seeds: Vec<u64>,
    /// Metric columns: (name, unit, better).
    pub columns: Vec<(String, String, Better)>,
    /// One row per point.
    pub rows: Vec<ResultRow>,
    /// The best non-baseline point per metric (by mean).
    pub best: Vec<Best>,
}

/// Aggregates the outcomes of every run (any order) into the results table; `facts[p]` are the
/// track facts of point `p`.
pub fn aggregate(study: &Expanded, facts: &[TrackFacts], outcomes: &[RunOutcome]) -> StudyResults {
    let trains = facts.first().map(|f| f.trains.clone()).unwrap_or_default();
    let with_days = facts.iter().any(|f| f.wheel_passages_per_day.is_some());
    let columns = metric_columns(&trains, with_days);
    let mut stats: Vec<Vec<Option<Stat>>> = Vec::with_capacity(study.points.len());
    let mut rows = Vec::with_capacity(study.points.len());
    for p in &study.points {
        let mut mine: Vec<&RunOutcome> = outcomes.iter().filter(|o| o.point == p.index).collect();
        mine.sort_by_key(|o| study.seeds.iter().position(|s| *s == o.seed));
        let f = &facts[p.index];
        let metrics: Vec<RunMetrics> = mine.iter().filter_map(|o| o.metrics(f)).collect();
        let per_column: Vec<Option<Stat>> = (0..columns.len())
            .map(|c| {
                let vals: Vec<f64> = metrics
                    .iter()
                    .filter_map(|m| metric_values(m, f, with_days)[c])
                    .collect();
                Stat::of(&vals)
            })
            .collect();
        let problems = mine
            .iter()
            .filter_map(|o| o.problem.as_ref().map(|e| format!("seed {}: {e}", o.seed)))
            .collect();
        rows.push(ResultRow {
            point: p.index,
            values: p.values.clone(),
            baseline: p.baseline,
            baseline_point: p.baseline_point,
            succeeded: metrics.len(),
            runs: study.seeds.len(),
            problems,
            passes_to_limit_extrapolated: metrics.iter().any(|m| m.passes_to_limit_extrapolated),
            track: f.clone(),
            metrics: vec![],
        });
        stats.push(per_column);
    }
    for (i, row) in rows.iter_mut().enumerate() {
        row.metrics = (0..columns.len())
            .map(|c| {
                let stat = stats[i][c];
                let base = row.baseline_point.and_then(|b| stats[b][c]);
                let (difference, beyond_spread) = match (stat, base) {
                    (Some(s), Some(b)) => {
                        let d = s.mean - b.mean;
                        (Some(d), Some(d.abs() > (s.sd * s.sd + b.sd * b.sd).sqrt()))
                    }
                    _ => (None, None),
                };
                MetricCell {
                    stat,
                    difference,
                    beyond_spread,
                }
            })
            .collect();
    }
    let best = columns
        .iter()
        .enumerate()
        .map(|(c, (name, _, better))| {
            let mut pick: Option<(usize, f64)> = None;
            for (i, row) in rows.iter().enumerate() {
                if row.baseline && study.points.iter().any(|p| !p.baseline) && rows.len() > 1 {
                    continue;
                }
                if let Some(s) = stats[i][c] {
                    let better_than = |m: f64| match better {
                        Better::Lower => s.mean < m,
                        Better::Higher => s.mean > m,
                    };
                    if pick.is_none_or(|(_, m)| better_than(m)) {
                        pick = Some((row.point, s.mean));
                    }
                }
            }
            Best {
                metric: name.clone(),
                better: *better,
                point: pick.map(|p| p.0),
                mean: pick.map(|p| p.1),
            }
        })
        .collect();
    StudyResults {
        axes: study.axis_paths.clone(),
        seeds: study.seeds.clone(),
        columns,
        rows,
        best,
    }
}

impl StudyResults {
    /// The table as CSV: one line per point; for each metric its mean, sd, min, max,
    /// difference from the baseline and whether that exceeds the seed spread.
    pub fn to_csv(&self) -> String {
        let mut out = String::from("point,baseline,baseline_point");
        for a in &self.axes {
            out.push(',');
            out.push_str(a);
        }
        out.push_str(",succeeded,runs,pinned_pinned_hz,pinned_pinned_depth_db");
        for (name, _, _) in &self.columns {
            for s in ["mean", "sd", "min", "max", "difference", "beyond_spread"] {
                out.push_str(&format!(",{name}.{s}"));
            }
        }
        out.push('\n');
        let num = |v: Option<f64>| v.map(|x| format!("{x:e}")).unwrap_or_default();
        for r in &self.rows {
            out.push_str(&format!(
                "{},{},{}",
                r.point,
                r.baseline,
                r.baseline_point.map(|b| b.to_string()).unwrap_or_default()
            ));
            for i in 0..self.axes.len() {
                let v = r.values.get(i).map(csv_value).unwrap_or_default();
                out.push(',');
                out.push_str(&v);
            }
            out.push_str(&format!(
                ",{},{},{},{}",
                r.succeeded,
                r.runs,
                num(r.track.pinned_pinned_hz),
                num(r.track.pinned_pinned_depth_db)
            ));
            for m in &r.metrics {
                let s = m.stat;
                out.push_str(&format!(
                    ",{},{},{},{},{},{}",
                    num(s.map(|s| s.mean)),
                    num(s.map(|s| s.sd)),
                    num(s.map(|s| s.min)),
                    num(s.map(|s| s.max)),
                    num(m.difference),
                    m.beyond_spread.map(|b| b.to_string()).unwrap_or_default()
                ));
            }
            out.push('\n');
        }
        out
    }
}

impl StudyResults {
    /// A Markdown table of the key metrics (mean ± standard deviation over the seeds; `*`
    /// marks a difference from the baseline larger than the seed spread).
    pub fn to_markdown(&self) -> String {
        let col = |name: &str| self.columns.iter().position(|c| c.0 == name);
        let picks: Vec<(&str, Option<usize>, f64)> = vec![
            (
                "peak growth (10⁻⁶/passage)",
                col("peak_growth_per_pass"),
                1e6,
            ),
            (
                "peak 0.063–0.016 m (10⁻⁶/passage)",
                col("peak_corrugation_growth_per_pass"),
                1e6,
            ),
            ("ISO 3095 exceedance (dB)", col("final_exceedance_db"), 1.0),
            ("passages to limit (10⁶)", col("passes_to_limit"), 1e-6),
            ("days to limit", col("days_to_limit"), 1.0),
            (
                "decay 500–2000 Hz (dB/m)",
                col("decay_rate_500_2000_db_per_m"),
                1.0,
            ),
        ];
        let picks: Vec<_> = picks
            .into_iter()
            .filter(|(h, c, _)| c.is_some() || *h != "days to limit")
            .collect();
        let mut out = String::from("| point |");
        for a in &self.axes {
            out.push_str(&format!(" {a} |"));
        }
        out.push_str(" baseline | actual tuning (Hz) | pinned–pinned (Hz) |");
        for (h, _, _) in &picks {
            out.push_str(&format!(" {h} |"));
        }
        out.push('\n');
        out.push_str(&"|---".repeat(self.axes.len() + 4 + picks.len()));
        out.push_str("|\n");
        let f1 = |v: Option<f64>| v.map_or("–".to_string(), |x| format!("{x:.0}"));
        for r in &self.rows {
            out.push_str(&format!("| {} |", r.point));
            for i in 0..self.axes.len() {
                out.push_str(&format!(
                    " {} |",
                    r.values
                        .get(i)
                        .map(csv_value)
                        .unwrap_or_else(|| "(baseline)".into())
                ));
            }
            out.push_str(&format!(
                " {} | {} | {} |",
                r.baseline_point.map_or("–".to_string(), |b| b.to_string()),
                f1(r.track.absorber_natural_frequency_hz),
                f1(r.track.pinned_pinned_hz)
            ));
            for (_, c, scale) in &picks {
                let cell = c.and_then(|c| r.metrics.get(c));
                let text = match cell.and_then(|m| m.stat) {
                    Some(s) => {
                        let star = if cell.and_then(|m| m.beyond_spread) == Some(true) {
                            " *"
                        } else {
                            ""
                        };
                        format!("{:.3} ± {:.3}{star}", s.mean * scale, s.sd * scale)
                    }
                    None => "–".into(),
                };
                out.push_str(&format!(" {text} |"));
            }
            out.push('\n');
        }
        out
    }
}

fn csv_value(v: &Value) -> String {
    let s = match v {
        Value::String(s) => s.clone(),
        other => other.to_string(),
    };
    if s.contains([',', '"', '\n']) {
        format!("\"{}\"", s.replace('"', "\"\""))
    } else {
        s
    }
}

/// The track facts of a point from its track context and the context of the same track
/// without dampers: the pinned–pinned antiresonance above the sleeper nearest the middle of
/// the rail (docs/model.md §3), its depth, and the trains of the scenario.
pub fn track_facts(
    scenario: &Scenario,
    ctx: &super::context::TrackContext,
    undamped: &super::context::TrackContext,
    decay: Option<&super::decay::DecayReport>,
) -> TrackFacts {
    let p = &scenario.track;
    let x = (p.bays / 2) as f64 * p.sleeper_spacing_m;
    let pp = ctx.pinned_pinned(x).ok().flatten();
    let upp = undamped.pinned_pinned(x).ok().flatten();
    TrackFacts {
        pinned_pinned_hz: pp.as_ref().map(|p| p.frequency_hz),
        pinned_pinned_level_db: pp.as_ref().map(|p| p.level_db),
        pinned_pinned_depth_db: pp.as_ref().map(|p| p.prominence_db),
        undamped_pinned_pinned_hz: upp.as_ref().map(|p| p.frequency_hz),
        trains: scenario
            .trains
            .iter()
            .map(|t| (t.label.clone(), t.train.speed_m_s))
            .collect(),
        absorber_natural_frequency_hz: p.damper.natural_frequency_hz(p.sleeper_spacing_m),
        decay_rate_500_2000_db_per_m: decay.map(|d| d.mean_500_2000_db_per_m),
        decay_rate_db_per_m: decay
            .map(|d| d.decay_rate_db_per_m.clone())
            .unwrap_or_default(),
        wheel_passages_per_day: scenario.wheel_passages_per_day,
    }
}

/// The track of `scenario` without dampers (same pads, rail and supports).
pub fn undamped_track(scenario: &Scenario) -> crate::physics::track::TrackParams {
    let mut t = scenario.track;
    t.damper = crate::physics::damper::DamperParams {
        design: crate::physics::damper::DamperDesign::None,
        ..crate::physics::damper::DamperParams::default()
    };
    t
}

/// Runs every distinct run of `study` on this machine: jobs in parallel on at most `threads`
/// threads (each job computes its trains one after the other, so the work per thread is one
/// whole job), track contexts shared through `contexts`; `on_iteration` is called after every
/// iteration of any job. Returns one outcome per run, in run order. Identical runs (equal
/// keys) are computed once.
pub fn run_local(
    study: &Expanded,
    threads: usize,
    contexts: &super::context::ContextCache,
    on_iteration: &(dyn Fn() + Sync),
) -> Vec<RunOutcome> {
    let mut distinct: Vec<usize> = Vec::new();
    for (i, r) in study.runs.iter().enumerate() {
        if !distinct.iter().any(|&d| study.runs[d].key == r.key) {
            distinct.push(i);
        }
    }
    let computed = super::parallel::map_indexed(distinct.len(), threads, |k| {
        let run = &study.runs[distinct[k]];
        run_one(run, contexts, on_iteration)
    });
    study
        .runs
        .iter()
        .map(|r| {
            let k = distinct
                .iter()
                .position(|&d| study.runs[d].key == r.key)
                .unwrap_or(0);
            let mut o = computed[k].clone();
            o.point = r.point;
            o.seed = r.seed;
            o
        })
        .collect()
}

fn run_one(
    run: &Run,
    contexts: &super::context::ContextCache,
    on_iteration: &(dyn Fn() + Sync),
) -> RunOutcome {
    let failed = |e: String| RunOutcome {
        point: run.point,
        seed: run.seed,
        problem: Some(format!("failed: {e}")),
        initial_db: vec![],
        iterations: vec![],
        force_leading_db: vec![],
    };
    let s = &run.scenario;
    let engine = match contexts
        .get_or_build(&s.track, &s.spec.modal)
        .and_then(|(ctx, _)| super::evolution::Engine::with_context(s.clone(), ctx))
    {
        Ok(e) => e,
        Err(e) => return failed(format!("engine: {e}")),
    };
    let mut iterations = Vec::with_capacity(s.spec.iterations as usize);
    let mut force_leading_db = Vec::new();
    let cancel = std::sync::atomic::AtomicBool::new(false);
    let ran = engine.run(
        engine.initial_state(),
        s.spec.iterations,
        1,
        &cancel,
        |r, _| {
            iterations.push(IterationLevels {
                cumulative_passes: r.cumulative_passes,
                roughness_db: r.roughness_level_db.clone(),
                growth_per_pass: r.growth_rate_per_pass.clone(),
            });
            force_leading_db = r
                .trains
                .iter()
                .map(|t| t.force_level_db.leading.clone())
                .collect();
            on_iteration();
        },
    );
    if let Err(e) = ran {
        return failed(format!("engine, iteration {}: {e}", iterations.len() + 1));
    }
    RunOutcome {
        point: run.point,
        seed: run.seed,
        problem: None,
        initial_db: engine.initial_levels_db(),
        iterations,
        force_leading_db,
    }
}

/// The track facts of every point of `study`, from contexts shared through `contexts`;
/// `None` if `interrupt` was set before the last point was done (checked between points and
/// inside each point's decay rate); each decay rate on at most `max_threads` threads.
pub fn facts_of(
    study: &Expanded,
    contexts: &super::context::ContextCache,
    interrupt: &crate::physics::interrupt::Interrupt,
    max_threads: usize,
) -> Result<Option<Vec<TrackFacts>>, super::evolution::EngineError> {
    let facts: Result<Vec<TrackFacts>, _> = study
        .points
        .iter()
        .map(|p| {
            if interrupt.is_set() {
                return Err(None);
            }
            let s = p
                .spec
                .validate()
                .map_err(|e| Some(super::evolution::EngineError::BadState(e.to_string())))?;
            let (ctx, _) = contexts
                .get_or_build(&s.track, &s.spec.modal)
                .map_err(Some)?;
            let (undamped, _) = contexts
                .get_or_build(&undamped_track(&s), &s.spec.modal)
                .map_err(Some)?;
            // The decay rate of the point's track (its own 60 m decay model); a track it
            // cannot be computed for leaves the metric empty rather than failing the study.
            let decay = match super::decay::track_decay_until(
                &s.track,
                &super::decay::DecayOptions::default(),
                interrupt,
                max_threads,
            ) {
                Ok(d) => Some(d),
                Err(super::decay::DecayReportError::Interrupted) => return Err(None),
                Err(_) => None,
            };
            Ok(track_facts(&s, &ctx, &undamped, decay.as_ref()))
        })
        .collect();
    match facts {
        Ok(f) => Ok(Some(f)),
        Err(None) => Ok(None),
        Err(Some(e)) => Err(e),
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn study(json: &str) -> StudySpec {
        parse_study(json).expect("parses")
    }

    #[test]
    fn grid_zip_and_seeds_expand_in_a_stable_order() {
        let s = study(
            r#"{"base": {"iterations": 1, "traffic": [{"train": "regional", "share": 1}]},
                "axes": [{"path": "track.pads", "values": ["soft", "stiff"]},
                         {"path": "passes_per_iteration", "range": {"start": 1e3, "stop": 1e5, "steps": 3, "scale": "log"}}],
                "seeds": 2}"#,
        );
        let e = s.expand(100).expect("expands");
        // 2 × 3 grid points + the base baseline, × 2 seeds.
        assert_eq!(e.points.len(), 7);
        assert_eq!(e.runs.len(), 14);
        assert_eq!(e.points[1].values[1], serde_json::json!(1e4));
        assert_eq!(e.points[3].values[0], serde_json::json!("stiff"));
        assert!(e.points[6].baseline);
        assert_eq!(e.points[0].baseline_point, Some(6));
        assert_eq!(
            (
                e.runs[3].point,
                e.runs[3].seed,
                e.runs[3].scenario.spec.initial_roughness.seed
            ),
            (1, 2, 2)
        );
        // Same spec twice: identical keys (a replay runs nothing new).
        let again = s.expand(100).expect("expands");
        assert_eq!(
            e.runs.iter().map(|r| &r.key).collect::<Vec<_>>(),
            again.runs.iter().map(|r| &r.key).collect::<Vec<_>>()
        );
        let zipped = study(
            r#"{"axes": [{"path": "track.pads", "values": ["soft", "stiff"]},
                         {"path": "iterations", "values": [1, 2]}], "combine": "zip"}"#,
        )
        .expand(100)
        .expect("zip");
        assert_eq!(zipped.points.len(), 3);
        assert_eq!(zipped.points[1].spec.iterations, 2);
    }

    #[test]
    fn set_baselines_follow_the_other_axes_and_are_shared() {
        let e = study(
            r#"{"base": {"track": {"damper": "lumped_mass"}},
                "axes": [{"path": "track.tuning_hz", "values": [500, 700, 900]},
                         {"path": "track.pads", "values": ["soft", "stiff"]}],
                "baseline": {"set": {"track.damper": "none", "track.tuning_hz": null}}}"#,
        )
        .expand(100)
        .expect("expands");
        // 6 grid points, one undamped baseline per pad.
        assert_eq!(e.points.len(), 8);
        let soft = e.points[0].baseline_point.expect("baseline");
        assert_eq!(e.points[2].baseline_point, Some(soft));
        assert_ne!(e.points[1].baseline_point, Some(soft));
        assert_eq!(
            e.points[soft].spec.track.damper,
            crate::physics::damper::DamperDesign::None
        );
    }

    #[test]
    fn bad_studies_name_the_field_and_the_allowed_range() {
        let field = |json: &str| match study(json).expand(50) {
            Err(e) => (e.field, e.message),
            Ok(_) => ("ok".into(), String::new()),
        };
        let (f, m) = field(r#"{"axes": [{"path": "track.tunning_hz", "values": [500]}]}"#);
        assert_eq!(f, "axes[0].path");
        assert!(m.contains("track.tuning_hz"), "{m}");
        let (f, m) =
            field(r#"{"axes": [{"path": "track.tuning_hz", "values": [500, 600, 700, 1e6]}]}"#);
        assert_eq!(f, "axes[0].values[3]");
        assert!(m.contains("100") && m.contains("5000"), "{m}");
        let (f, _) = field(r#"{"axes": [{"path": "track.pads", "values": [3]}]}"#);
        assert_eq!(f, "axes[0].values[0]");
        assert_eq!(field(r#"{"axes": []}"#).0, "axes");
        assert_eq!(
            field(r#"{"axes": [{"path": "iterations", "values": []}]}"#).0,
            "axes[0].values"
        );
        assert_eq!(
            field(r#"{"axes": [{"path": "iterations", "values": [1]}, {"path": "iterations", "values": [2]}]}"#).0,
            "axes[1].path"
        );
        assert_eq!(
            field(r#"{"axes": [{"path": "iterations", "range": {"start": 1, "stop": 60, "steps": 60}}]}"#).0,
            "axes"
        );
    }

    #[test]
    fn statistics_match_hand_values() {
        let s = Stat::of(&[1.0, 2.0, 6.0]).expect("stat");
        assert_eq!((s.n, s.mean, s.min, s.max), (3, 3.0, 1.0, 6.0));
        // sd = sqrt(((−2)² + (−1)² + 3²)/2) = sqrt(7).
        assert!((s.sd - 7f64.sqrt()).abs() < 1e-15);
        assert_eq!(Stat::of(&[]), None);
        assert_eq!(Stat::of(&[1.0]).map(|s| s.sd), Some(0.0));
    }

    #[test]
    fn passages_to_the_limit_are_interpolated_or_extrapolated() {
        let lim = ISO3095_LIMIT_DB;
        let below: Vec<f64> = lim.iter().map(|l| l - 10.0).collect();
        // Band 5 crosses between the first (−4 dB) and second (+2 dB) iteration.
        let mut l1 = below.clone();
        l1[5] = lim[5] - 4.0;
        let mut l2 = below.clone();
        l2[5] = lim[5] + 2.0;
        let it = |n: f64, l: &Vec<f64>| IterationLevels {
            cumulative_passes: n,
            roughness_db: l.clone(),
            growth_per_pass: vec![1e-6; crate::physics::bands::BAND_COUNT],
        };
        let (n, extrapolated) = passes_to_limit(&below, &[it(1e5, &l1), it(2e5, &l2)]);
        assert!(!extrapolated);
        // Level −4 → +2 dB over 1e5 passages crosses 0 after 4/6 of them.
        assert!((n.expect("crossed") - (1e5 + 1e5 * 4.0 / 6.0)).abs() < 1e-6);
        // Not crossed: band 5 is 4 dB below at 1e5 and grows at γ = 1e-6 (8.686e-6 dB/passage).
        let (n, extrapolated) = passes_to_limit(&below, &[it(1e5, &l1)]);
        assert!(extrapolated);
        assert!(
            (n.expect("extrapolated") - (1e5 + 4.0 / (crate::engine::limit::DB_PER_NEPER * 1e-6)))
                .abs()
                < 1e-3
        );
    }
}
