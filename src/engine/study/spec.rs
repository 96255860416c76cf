//! The study spec as submitted: a base job spec, axes that vary fields of it, how they
//! combine, the seeds and the baseline (docs/studies.md).

use serde::{Deserialize, Serialize};
use serde_json::Value;

use super::robust::RobustSpec;
use crate::engine::spec::{SpecError, parse_with_path};

/// Default cap on the jobs (points × seeds, baselines included) of one study.
pub const DEFAULT_MAX_STUDY_JOBS: usize = 400;

/// Most values one axis may list or one range may make.
pub const MAX_AXIS_VALUES: usize = 1000;

/// Most seeds of a study.
pub const MAX_SEEDS: usize = 100;

pub(super) fn err(field: impl Into<String>, message: impl Into<String>) -> SpecError {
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
    /// Number of values (1 to 1000; one is `start` alone). A whole number, read as
    /// [`Seeds`] are (`11.0` is eleven).
    #[serde(deserialize_with = "whole_usize")]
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
///
/// Read as JSON Schema reads an integer: a number with no fractional part, so `5` and `5.0`
/// are both the count five (a client computing seeds in floating point need not convert
/// them). Anything else is refused naming what `seeds` takes.
#[derive(Clone, Debug, PartialEq, Serialize)]
#[serde(untagged)]
pub enum Seeds {
    /// A count.
    Count(usize),
    /// Explicit seeds.
    List(Vec<u64>),
}

/// A whole number from 0 to 2⁵³ (where every integer is exactly a float), written with or
/// without a zero fraction.
fn whole_number(v: &Value) -> Option<u64> {
    const EXACT: f64 = 9_007_199_254_740_992.0; // 2^53
    v.as_u64().or_else(|| {
        v.as_f64()
            .filter(|f| f.fract() == 0.0 && (0.0..=EXACT).contains(f))
            .map(|f| f as u64)
    })
}

/// A `usize` written as a whole number, with or without a zero fraction.
fn whole_usize<'de, D: serde::Deserializer<'de>>(d: D) -> Result<usize, D::Error> {
    use serde::de::Error;
    let v = Value::deserialize(d)?;
    whole_number(&v)
        .and_then(|n| usize::try_from(n).ok())
        .ok_or_else(|| D::Error::custom(format!("must be a whole number (got {v})")))
}

impl<'de> Deserialize<'de> for Seeds {
    fn deserialize<D: serde::Deserializer<'de>>(d: D) -> Result<Self, D::Error> {
        use serde::de::Error;
        let v = Value::deserialize(d)?;
        let refused = || {
            D::Error::custom(format!(
                "must be a count (a whole number from 1 to {MAX_SEEDS}) or a list of whole-number \
                 seeds (got {v})"
            ))
        };
        match &v {
            Value::Array(items) => items
                .iter()
                .map(whole_number)
                .collect::<Option<Vec<u64>>>()
                .map(Seeds::List)
                .ok_or_else(refused),
            _ => whole_number(&v)
                .and_then(|n| usize::try_from(n).ok())
                .map(Seeds::Count)
                .ok_or_else(refused),
        }
    }
}

impl Seeds {
    /// The seeds in run order, checked: a count from 1 to [`MAX_SEEDS`] means 1..=n; a list
    /// has 1 to [`MAX_SEEDS`] distinct seeds. Without seeds (`None`), the one seed of the base
    /// spec, which `base_seed` reads. Errors name `seeds` or `seeds[i]`.
    pub fn resolve(
        seeds: Option<&Seeds>,
        base_seed: impl FnOnce() -> Result<u64, SpecError>,
    ) -> Result<Vec<u64>, SpecError> {
        match seeds {
            None => Ok(vec![base_seed()?]),
            Some(Seeds::Count(n)) => {
                if !(1..=MAX_SEEDS).contains(n) {
                    return Err(err(
                        "seeds",
                        format!("must be from 1 to {MAX_SEEDS} (got {n})"),
                    ));
                }
                Ok((1..=*n as u64).collect())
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
                Ok(list.clone())
            }
        }
    }
}

/// The baseline of the differences (an object with exactly one of its fields).
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(untagged, deny_unknown_fields)]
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
    /// The site's temperatures, the absorber's tolerances and the statistic to judge the
    /// designs by over them (default none: each point runs once per seed, as it always did).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub robust: Option<RobustSpec>,
}

pub(super) fn empty_object() -> Value {
    Value::Object(serde_json::Map::new())
}

/// Parses a study spec, naming the path of a malformed or unknown field.
pub fn parse_study(json: &str) -> Result<StudySpec, SpecError> {
    parse_with_path(json)
}
