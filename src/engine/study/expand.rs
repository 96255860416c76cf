//! Expansion of a study into points (grid or zip of the axes, then the baselines) and runs
//! (one ordinary job per point and seed), with the key that makes identical runs identical.

use serde::{Deserialize, Serialize};
use serde_json::Value;
use sha2::{Digest, Sha256};

use super::path::{check_path, get_path, is_numeric_path, set_path};
use super::robust::{Conditions, TEMPERATURE_PATH};
use super::spec::{AxisRange, Baseline, Combine, MAX_AXIS_VALUES, Scale, Seeds, StudySpec, err};
use super::traffic_share::{is_freight_share, set_freight_share};
use crate::engine::spec::{JobSpec, KeepProfiles, MAX_NAME_CHARS, Scenario, SpecError, parse_spec};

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
    /// For a point of a robust study that is one condition of a design: which design and
    /// which condition (`None` for the designs and baselines themselves, which are their
    /// nominal runs and the rows of the results).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub condition: Option<PointCondition>,
}

/// The design and condition a condition point runs ([`Point::condition`]).
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize)]
pub struct PointCondition {
    /// Index of the design point (a grid point or a baseline).
    pub design: usize,
    /// Index of the condition in [`Conditions::conditions`].
    pub condition: usize,
}

impl Point {
    /// A baseline point: no axis values, compared with nothing.
    fn baseline(index: usize, spec: JobSpec) -> Self {
        Self {
            index,
            values: vec![],
            baseline: true,
            baseline_point: None,
            spec,
            condition: None,
        }
    }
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
    /// The conditions of a robust study (`None` without a robust input); then the points
    /// after the designs are each design's conditions ([`Point::condition`]), design-major.
    pub robust: Option<Conditions>,
}

impl Expanded {
    /// The points that are rows of the results: every point but the conditions of a robust
    /// study.
    pub fn designs(&self) -> impl Iterator<Item = &Point> {
        self.points.iter().filter(|p| p.condition.is_none())
    }

    /// The index of the point that runs `condition` of `design`, if any.
    pub fn condition_point(&self, design: usize, condition: usize) -> Option<usize> {
        let want = PointCondition { design, condition };
        self.points.iter().position(|p| p.condition == Some(want))
    }
}

/// The values of a numeric range axis (`field` names it in errors).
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
///
/// The freight share ([`traffic.freight_share`](super::traffic_share::FREIGHT_SHARE_PATH)) is no JSON field: it is set on the parsed
/// spec's traffic after every other override, so that it scales the traffic the point ends
/// up with (an axis on `traffic[1].share` beside it is overruled by it).
pub(crate) fn point_spec(
    base: &Value,
    overrides: &[(&str, &Value, String)],
) -> Result<JobSpec, SpecError> {
    let mut doc = base.clone();
    let mut freight = None;
    for (path, value, field) in overrides {
        if is_freight_share(path) {
            freight = Some(*value);
            continue;
        }
        set_path(&mut doc, path, (*value).clone()).map_err(|m| err(field.clone(), m))?;
    }
    let text = doc.to_string();
    let mut spec = parse_spec(&text).map_err(|e| blame(e, overrides))?;
    if let Some(value) = freight {
        set_freight_share(&mut spec.traffic, value).map_err(|e| blame(e, overrides))?;
    }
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

impl Expanded {
    /// The indices of the runs in the order to compute them on `threads` workers that share
    /// track contexts (one process): `threads` points at a time, seed by seed within them, so
    /// the workers start on different points and build their contexts side by side. In run
    /// order (point by point) every worker but one would wait for the build of the context
    /// they all need, about a second per point with a clipped absorber. The order changes
    /// when a run is computed, never what it computes.
    pub fn computation_order(&self, threads: usize) -> Vec<usize> {
        let group = threads.max(1);
        let mut order: Vec<usize> = (0..self.runs.len()).collect();
        order.sort_by_key(|&i| {
            let r = &self.runs[i];
            (r.point / group, r.seed_index, r.point)
        });
        order
    }
}

impl StudySpec {
    /// The values of each axis, each axis checked: a known path, not twice, not the seed,
    /// exactly one of `values` (1 to [`MAX_AXIS_VALUES`]) and `range` (a numeric field).
    fn axis_values(&self) -> Result<Vec<Vec<serde_json::Value>>, SpecError> {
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
                (None, Some(r)) => {
                    if !is_numeric_path(&axis.path) {
                        return Err(err(
                            format!("{field}.range"),
                            format!(
                                "{:?} is not a numeric field: give its `values` instead",
                                axis.path
                            ),
                        ));
                    }
                    if r.steps == 1 {
                        // One step is the start alone; the stop must still be a value the
                        // field takes (the document says so), so that a typo there is named.
                        let stop = serde_json::json!(r.stop);
                        point_spec(
                            &self.base,
                            &[(axis.path.as_str(), &stop, format!("{field}.range.stop"))],
                        )?;
                    }
                    range_values(&format!("{field}.range"), r)?
                }
                _ => {
                    return Err(err(field, "give exactly one of `values` and `range`"));
                }
            };
            axis_values.push(values);
        }
        Ok(axis_values)
    }

    /// The points as indices into each axis's values: every combination (`grid`, cut short
    /// once past `max_jobs`) or the i-th value of every axis (`zip`, all axes as long).
    fn combinations(
        &self,
        axis_values: &[Vec<serde_json::Value>],
        max_jobs: usize,
    ) -> Result<Vec<Vec<usize>>, SpecError> {
        Ok(match self.combine {
            Combine::Grid => {
                let mut combos = vec![vec![]];
                for values in axis_values {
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
        })
    }

    /// Adds the baselines to the grid's `points` and points each grid point at its own: none
    /// given, the base spec (a point of its own); `point`, that grid point; `set`, each grid
    /// point with the fields of `set` changed (points with equal specs shared).
    fn add_baselines(
        &self,
        points: &mut Vec<Point>,
        combos: &[Vec<usize>],
        axis_values: &[Vec<Value>],
    ) -> Result<(), SpecError> {
        let grid = points.len();
        match &self.baseline {
            None => {
                let spec = point_spec(&self.base, &[])?;
                let index = grid;
                for p in points.iter_mut() {
                    p.baseline_point = Some(index);
                }
                points.push(Point::baseline(index, spec));
            }
            Some(Baseline::Point { point }) => {
                if *point >= grid {
                    return Err(err(
                        "baseline.point",
                        format!("must be a point index from 0 to {} (got {point})", grid - 1),
                    ));
                }
                for p in points.iter_mut() {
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
                            points.push(Point::baseline(index, spec));
                            index
                        }
                    };
                    points[i].baseline_point = Some(index);
                }
            }
        }
        Ok(())
    }

    /// With a robust input, adds each design's conditions as points of their own after the
    /// designs (design-major, then condition) and returns the conditions. The temperatures set
    /// `track.elastomer_temperature_c`, so an axis, the base or a baseline's `set` that sets it
    /// too is refused (it would be overruled silently).
    fn add_conditions(&self, points: &mut Vec<Point>) -> Result<Option<Conditions>, SpecError> {
        let Some(robust) = &self.robust else {
            return Ok(None);
        };
        if let Some(a) = self.axes.iter().position(|a| a.path == TEMPERATURE_PATH) {
            return Err(err(
                format!("axes[{a}].path"),
                format!("{TEMPERATURE_PATH} is set by robust.temperatures in a robust study"),
            ));
        }
        if get_path(&self.base, TEMPERATURE_PATH).is_some() {
            return Err(err(
                format!("base.{TEMPERATURE_PATH}"),
                "is set by robust.temperatures in a robust study: leave it out",
            ));
        }
        if let Some(Baseline::Set { set }) = &self.baseline
            && set.contains_key(TEMPERATURE_PATH)
        {
            return Err(err(
                format!("baseline.set.{TEMPERATURE_PATH}"),
                "is set by robust.temperatures in a robust study",
            ));
        }
        let conditions = robust.conditions("robust")?;
        let designs = points.len();
        for d in 0..designs {
            for (k, c) in conditions.conditions.iter().enumerate() {
                let spec = conditions.apply(&points[d].spec, c, "robust")?;
                points.push(Point {
                    index: points.len(),
                    values: points[d].values.clone(),
                    baseline: false,
                    baseline_point: None,
                    spec,
                    condition: Some(PointCondition {
                        design: d,
                        condition: k,
                    }),
                });
            }
        }
        Ok(Some(conditions))
    }

    /// Checks the study and expands it into points and runs; `max_jobs` caps points × seeds.
    pub fn expand(&self, max_jobs: usize) -> Result<Expanded, SpecError> {
        if self.name.chars().count() > MAX_NAME_CHARS {
            return Err(err("name", "at most 200 characters"));
        }
        if !self.base.is_object() {
            return Err(err("base", "must be a job spec (a JSON object)"));
        }
        if self.axes.is_empty() || self.axes.len() > 4 {
            return Err(err("axes", "must list 1 to 4 axes"));
        }
        let axis_values = self.axis_values()?;
        let seeds = Seeds::resolve(self.seeds.as_ref(), || {
            parse_spec(&self.base.to_string())
                .map(|spec| spec.initial_roughness.seed)
                .map_err(|e| blame(e, &[]))
        })?;
        // The combinations: indices into each axis's values.
        let combos = self.combinations(&axis_values, max_jobs)?;
        // Each design runs its nominal and every condition of a robust input.
        let per_design = match &self.robust {
            Some(r) => 1 + r.conditions("robust")?.conditions.len(),
            None => 1,
        };
        let jobs_at_least = combos
            .len()
            .saturating_mul(seeds.len())
            .saturating_mul(per_design);
        if jobs_at_least > max_jobs {
            let conditions = if per_design > 1 {
                format!(" × {per_design} nominal and conditions")
            } else {
                String::new()
            };
            return Err(err(
                "axes",
                format!(
                    "the study has at least {jobs_at_least} runs (points × {} seeds{conditions}); \
                     this service accepts 1 to {max_jobs}",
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
                condition: None,
            });
        }
        self.add_baselines(&mut points, &combos, &axis_values)?;
        let robust = self.add_conditions(&mut points)?;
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
                    spec.name = run_name(&self.name, p.index, *seed);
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
            robust,
        })
    }
}

/// A study run's job name: the study's name and ` #POINT seed SEED`, the study's part
/// shortened (with `…`) so that the whole stays within [`MAX_NAME_CHARS`]: a study may use all
/// of its own 200 characters without its runs failing the job's limit.
fn run_name(study: &str, point: usize, seed: u64) -> String {
    let tail = format!(" #{point} seed {seed}");
    let room = MAX_NAME_CHARS.saturating_sub(tail.chars().count());
    if study.chars().count() <= room {
        return format!("{study}{tail}");
    }
    let head: String = study.chars().take(room.saturating_sub(1)).collect();
    format!("{}…{tail}", head.trim_end())
}
