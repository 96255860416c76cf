//! The JSON-path editor of study axes: the paths an axis may name (those of the job spec),
//! the nearest valid paths for a typo, and setting a field of a spec document by its path
//! (`track.tuning_hz`, `traffic[0].share`).

use serde_json::Value;

use super::spec::{empty_object, err};
use super::traffic_share::FREIGHT_SHARE_PATH;
use crate::engine::spec::{JobSpec, MeasuredMode, MeasuredRoughness, SpecError, WearCalibration};

/// Every leaf and inner path of the default job spec's JSON (`track`, `track.tuning_hz`,
/// `traffic`, `traffic[0].share`, …) and of its optional fields (a measured record,
/// trains per day, a wear calibration): the paths an axis may name.
pub fn valid_paths() -> Vec<String> {
    let mut out = Vec::new();
    if let Some(v) = full_spec() {
        collect_paths(&v, String::new(), &mut out);
    }
    out.push(FREIGHT_SHARE_PATH.to_string());
    out
}

/// The paths of [`valid_paths`] that hold a number, which a `range` axis may span: the numeric
/// leaves of the full spec, `track.tuning_hz`, the one numeric field whose default is
/// null, and the freight share of the traffic ([`FREIGHT_SHARE_PATH`]). The API document lists them (`NumericStudyPath`), checked equal by a contract test.
pub fn numeric_paths() -> Vec<String> {
    let mut all = Vec::new();
    let Some(v) = full_spec() else {
        return all;
    };
    collect_paths(&v, String::new(), &mut all);
    let mut out: Vec<String> = all
        .into_iter()
        .filter(|p| get_path(&v, p).is_some_and(Value::is_number))
        .collect();
    out.push("track.tuning_hz".to_string());
    out.push(FREIGHT_SHARE_PATH.to_string());
    out
}

/// Whether `path` names a numeric field ([`numeric_paths`], any list index).
pub fn is_numeric_path(path: &str) -> bool {
    let normalised = normalise_indices(path);
    numeric_paths()
        .iter()
        .any(|p| normalise_indices(p) == normalised)
}

/// The default spec with every optional part filled in (a measured record, trains per day,
/// a wear calibration), as JSON.
fn full_spec() -> Option<Value> {
    let mut full = JobSpec::default();
    full.initial_roughness.measured = Some(MeasuredRoughness {
        record: String::new(),
        mode: MeasuredMode::default(),
        data: None,
    });
    for e in &mut full.traffic {
        e.trains_per_day = Some(0.0);
        e.axles_per_train = Some(1);
    }
    full.wear_calibration = Some(WearCalibration {
        id: String::new(),
        coefficient_kg_per_n_m: None,
    });
    serde_json::to_value(full).ok()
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
pub(crate) fn segments(path: &str) -> Option<Vec<(String, Vec<usize>)>> {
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
pub fn set_path(doc: &mut Value, path: &str, value: Value) -> Result<(), String> {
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

/// The value at `path` of the JSON document `doc` (`None` if the path is malformed or names
/// nothing there): the reading side of [`set_path`], for the optimiser's field constraints
/// (and for the contract test that every field's value fits its documented axis schema).
pub fn get_path<'a>(doc: &'a Value, path: &str) -> Option<&'a Value> {
    let mut cur = doc;
    for (key, idx) in segments(path)? {
        cur = cur.as_object()?.get(&key)?;
        for j in idx {
            cur = cur.as_array()?.get(j)?;
        }
    }
    Some(cur)
}

/// The path must name a field of the job spec (or an element of one of its lists).
pub fn check_path(field: &str, path: &str) -> Result<(), SpecError> {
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
