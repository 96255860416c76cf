//! The value language of `docs/figures.json` and of the generated blocks: a VALUE is a JSON
//! object naming a committed result and the number (or text) in it, evaluated to a JSON value
//! and then formatted.
//!
//! Sources:
//! - `{"file": F, "path": P}`: the element of the JSON file F at the path P (below);
//! - `{"file": F, "find": [A, B]}`: in a text file (REPORT.md), the text between the first A
//!   and the B after it;
//! - `{"file": F.csv, "row": {COLUMN: VALUE, …}, "column": C}`: the cell C of the first row of
//!   the CSV file F whose cells equal the given ones (a number if it parses as one; `"rows"`
//!   instead of `"row"`: of every such row, as a list);
//! - `{"study": D, "at": {AXIS: VALUE, …}, "metric": M, "path": P}`: in a study's
//!   `D/results.json` (or D itself if it ends in `.json`), the point whose axis values are
//!   those (`"baseline_of"` instead of `"at"`: that point's baseline; `"best_of"`: the best
//!   point by M's mean among those with these axis values), then P within its cell of the
//!   metric M (`stat.mean`, `paired.interval.0`, `by_seed`, `mode.value`, …; the computed
//!   `pct`, `pct_low`, `pct_high` are the paired difference and its interval in percent of the
//!   baseline's mean) or, without a metric or with a P that starts with `@`, within the row
//!   (`@values.0`, `track.…`).
//!
//! Operations on values: `{"list": [V, …]}` (an array), `{"flat": V}` (nested arrays as one),
//! `{"count": V}` (its length; with `"where": X` the elements equal to X), `{"first": V,
//! "below": X}` or `{"first": V, "within": [C, TOL]}` (the 1-based position of the first
//! element below X, or within TOL of C), `{"nth": V, "at": N}` (its N-th element, from 1),
//! `{"running_best": [KEYS, VALUES]}` (at each position
//! the value at the lowest key so far: an optimisation's best-so-far), `{"for": [X, …], "each": V}` (V with
//! every `{}` of its strings replaced by each X, as an array), `{"stat": V, "of": S}` (the
//! statistic S of an array through `engine::stat::Stat`: `mean`, `sd`, `min`, `max`, `n`,
//! `low`, `high` — the bounds of its 95 % interval — or `called`), `{"paired": [A, B], "of":
//! S}` (the same of the per-seed differences A − B; with `"relative": true` of
//! (A − B)/B), `{"div"|"sub"|"mul": [A, B]}` on numbers. Any VALUE may carry `"scale": K`
//! (numbers, or each number of an array, times K).
//!
//! A file F (or a study D) of an earlier commit is `F@COMMIT`, read with `git show`; where that
//! history is not at hand, what quotes it is skipped with a message.
//!
//! A path P is `key.key[field=value,…].key` with list indices as keys; a key with dots or
//! slashes is quoted, `'0.025'`. In a file's path a key `*` stands for every element (and
//! `[*field=value]` for every matching one), giving a list; a selector value `@P` is the value
//! at P of the same file (`evaluations[index=@best]`).

use std::collections::HashMap;
use std::path::PathBuf;
use std::sync::{Arc, Mutex, OnceLock};

use railwear::engine::stat::Stat;
use serde_json::Value;

pub fn root() -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR"))
}

/// The prefix of the error of a source that is not here: a file of an earlier commit
/// (`FILE@COMMIT`) without git or without that history (a shallow clone). Whatever quotes it
/// is skipped with a message, not failed.
pub const UNAVAILABLE: &str = "unavailable: ";

/// A committed file: `FILE` in the working tree, or `FILE@COMMIT` as it was at that commit
/// (`git show`), for the figures a document quotes from an earlier version. Read once per test
/// process: the registry quotes the same few result files hundreds of times.
pub fn read(file: &str) -> Result<Arc<str>, String> {
    type Texts = Mutex<HashMap<String, Result<Arc<str>, String>>>;
    static TEXTS: OnceLock<Texts> = OnceLock::new();
    let texts = TEXTS.get_or_init(Default::default);
    if let Some(hit) = texts.lock().unwrap_or_else(|p| p.into_inner()).get(file) {
        return hit.clone();
    }
    let got = read_uncached(file).map(Arc::from);
    texts
        .lock()
        .unwrap_or_else(|p| p.into_inner())
        .insert(file.to_string(), got.clone());
    got
}

fn read_uncached(file: &str) -> Result<String, String> {
    if let Some((path, commit)) = file.rsplit_once('@') {
        let out = std::process::Command::new("git")
            .arg("-C")
            .arg(root())
            .args(["show", &format!("{commit}:{path}")])
            .stderr(std::process::Stdio::null())
            .output();
        return match out {
            Ok(o) if o.status.success() => {
                String::from_utf8(o.stdout).map_err(|e| format!("{file}: {e}"))
            }
            _ => Err(format!("{UNAVAILABLE}{file} (git show {commit}:{path})")),
        };
    }
    std::fs::read_to_string(root().join(file)).map_err(|e| format!("{file}: {e}"))
}

/// A committed JSON file ([`read`]), parsed once per test process.
pub fn read_json(file: &str) -> Result<Arc<Value>, String> {
    static PARSED: OnceLock<Mutex<HashMap<String, Arc<Value>>>> = OnceLock::new();
    let parsed = PARSED.get_or_init(Default::default);
    if let Some(hit) = parsed.lock().unwrap_or_else(|p| p.into_inner()).get(file) {
        return Ok(hit.clone());
    }
    let v: Arc<Value> =
        Arc::new(serde_json::from_str(&read(file)?).map_err(|e| format!("{file}: {e}"))?);
    parsed
        .lock()
        .unwrap_or_else(|p| p.into_inner())
        .insert(file.to_string(), v.clone());
    Ok(v)
}

/// The segments of a path: (key, selector).
fn segments(path: &str) -> Result<Vec<(String, Option<String>)>, String> {
    let mut out = Vec::new();
    let mut chars = path.chars().peekable();
    while chars.peek().is_some() {
        let mut key = String::new();
        let mut select = None;
        while let Some(&c) = chars.peek() {
            match c {
                '.' => {
                    chars.next();
                    break;
                }
                '\'' => {
                    chars.next();
                    for q in chars.by_ref() {
                        if q == '\'' {
                            break;
                        }
                        key.push(q);
                    }
                }
                '[' => {
                    chars.next();
                    let mut s = String::new();
                    for q in chars.by_ref() {
                        if q == ']' {
                            break;
                        }
                        s.push(q);
                    }
                    select = Some(s);
                }
                _ => {
                    key.push(c);
                    chars.next();
                }
            }
        }
        if key.is_empty() && select.is_none() {
            return Err(format!("empty segment in {path}"));
        }
        out.push((key, select));
    }
    Ok(out)
}

/// Whether `have` is the value `want` (text from a selector or a JSON value): numbers compare
/// as numbers, strings as text.
fn matches(have: &Value, want: &Value) -> bool {
    match (have, want) {
        (Value::Number(a), Value::Number(b)) => a.as_f64() == b.as_f64(),
        (Value::Number(a), Value::String(b)) => b.parse::<f64>().ok() == a.as_f64(),
        (Value::String(a), Value::String(b)) => a == b,
        (a, b) => a == b,
    }
}

/// The elements of `v` at `path`, where a key `*` stands for every element of a list (or
/// value of an object) and a selector `[*field=value]` for every matching element: a list of
/// what each gives, nested as the wildcards are.
pub fn at_all(v: &Value, path: &str) -> Result<Value, String> {
    let segs = segments(path)?;
    let Some(i) = segs
        .iter()
        .position(|(k, sel)| k == "*" || sel.as_deref().is_some_and(|s| s.starts_with('*')))
    else {
        return at(v, path).cloned();
    };
    let join = |s: &[(String, Option<String>)]| {
        s.iter()
            .map(|(k, sel)| {
                let k = if k.contains(['.', '[', ']', '/']) {
                    format!("'{k}'")
                } else {
                    k.clone()
                };
                match sel {
                    Some(sel) => format!("{k}[{sel}]"),
                    None => k,
                }
            })
            .collect::<Vec<_>>()
            .join(".")
    };
    let (key, sel) = &segs[i];
    // The list (or object) the wildcard ranges over.
    let mut head = segs[..i].to_vec();
    if key != "*" {
        head.push((key.clone(), None));
    }
    let base = if head.is_empty() {
        v.clone()
    } else {
        at(v, &join(&head))?.clone()
    };
    let items: Vec<Value> = match &base {
        Value::Array(a) => a.clone(),
        Value::Object(o) => o.values().cloned().collect(),
        other => return Err(format!("{path}: * over {other}")),
    };
    let filter = sel.as_deref().and_then(|s| s.strip_prefix('*'));
    let rest = join(&segs[i + 1..]);
    let mut out = Vec::new();
    for item in items {
        if let Some(f) = filter {
            let wanted: Vec<(&str, Value)> = f
                .split(',')
                .filter_map(|kv| kv.split_once('='))
                .map(|(k, w)| {
                    (
                        k,
                        serde_json::from_str(w).unwrap_or(Value::String(w.into())),
                    )
                })
                .collect();
            if !wanted.iter().all(|(k, w)| matches(&item[*k], w)) {
                continue;
            }
        }
        out.push(if rest.is_empty() {
            item
        } else {
            at_all(&item, &rest)?
        });
    }
    Ok(Value::Array(out))
}

/// Every value of `v`, nested lists flattened.
fn flat(v: &Value, out: &mut Vec<Value>) {
    match v {
        Value::Array(a) => a.iter().for_each(|x| flat(x, out)),
        x => out.push(x.clone()),
    }
}

/// The element of `v` at `path` (see the module docs).
pub fn at<'a>(v: &'a Value, path: &str) -> Result<&'a Value, String> {
    at_in(v, v, path)
}

/// [`at`] from `v` inside the document `root`: a selector value `@P` is the value at P of the
/// document (`evaluations[index=@best]`).
fn at_in<'a>(root: &Value, v: &'a Value, path: &str) -> Result<&'a Value, String> {
    let mut cur = v;
    for (key, select) in segments(path)? {
        if !key.is_empty() {
            cur = match key.parse::<usize>() {
                Ok(i) if cur.is_array() => cur.get(i),
                _ => cur.get(&key),
            }
            .ok_or_else(|| format!("no {key:?} in {path}"))?;
        }
        if let Some(select) = select {
            let wanted: Vec<(&str, Value)> = select
                .split(',')
                .filter_map(|kv| kv.split_once('='))
                .map(|(k, w)| {
                    let w = match w.strip_prefix('@') {
                        Some(p) => at(root, p).cloned().unwrap_or(Value::Null),
                        None => serde_json::from_str(w).unwrap_or(Value::String(w.to_string())),
                    };
                    (k, w)
                })
                .collect();
            cur = cur
                .as_array()
                .and_then(|items| {
                    items
                        .iter()
                        .find(|item| wanted.iter().all(|(k, w)| matches(&item[*k], w)))
                })
                .ok_or_else(|| format!("no element [{select}] in {path}"))?;
        }
    }
    Ok(cur)
}

/// The cells of one CSV line (double-quoted cells may hold commas).
fn csv_cells(line: &str) -> Vec<String> {
    let mut out = vec![String::new()];
    let mut quoted = false;
    for c in line.chars() {
        match c {
            '"' => quoted = !quoted,
            ',' if !quoted => out.push(String::new()),
            _ => out.last_mut().expect("a cell").push(c),
        }
    }
    out
}

/// The cell `column` of the first row of the CSV `file` whose cells equal those of `row` (with
/// `all`, of every such row, as a list).
fn csv_value(file: &str, row: &Value, column: &str, all: bool) -> Result<Value, String> {
    let text = read(file)?;
    let mut lines = text.lines();
    let header = csv_cells(lines.next().ok_or_else(|| format!("{file}: empty"))?);
    let col = |name: &str| {
        header
            .iter()
            .position(|h| h == name)
            .ok_or_else(|| format!("{file}: no column {name}"))
    };
    let want = row.as_object().ok_or("a CSV value has a row object")?;
    let keys: Vec<(usize, &Value)> = want
        .iter()
        .map(|(k, v)| col(k).map(|i| (i, v)))
        .collect::<Result<_, _>>()?;
    let c = col(column)?;
    let mut found = Vec::new();
    for line in lines {
        let cells = csv_cells(line);
        let cell = |i: usize| {
            let s = cells.get(i).cloned().unwrap_or_default();
            s.parse::<f64>()
                .ok()
                .and_then(serde_json::Number::from_f64)
                .map_or(Value::String(s), Value::Number)
        };
        if keys.iter().all(|(i, w)| matches(&cell(*i), w)) {
            if !all {
                return Ok(cell(c));
            }
            found.push(cell(c));
        }
    }
    if all && !found.is_empty() {
        return Ok(Value::Array(found));
    }
    Err(format!("{file}: no row {row}"))
}

/// A study's `results.json` (`dir` or the file itself).
pub fn study_file(dir: &str) -> String {
    let (path, commit) = dir
        .rsplit_once('@')
        .map_or((dir, None), |(p, c)| (p, Some(c)));
    let file = if path.ends_with(".json") {
        path.to_string()
    } else {
        format!("{path}/results.json")
    };
    match commit {
        Some(c) => format!("{file}@{c}"),
        None => file,
    }
}

/// The row of `results` at the axis values `at` (a JSON object path → value).
pub fn study_row<'a>(results: &'a Value, at: &Value) -> Result<&'a Value, String> {
    let axes: Vec<&str> = results["axes"]
        .as_array()
        .map(|a| a.iter().filter_map(Value::as_str).collect())
        .unwrap_or_default();
    let want = at.as_object().ok_or("\"at\" is an object of axis values")?;
    let idx: Vec<(usize, &Value)> = want
        .iter()
        .map(|(k, v)| {
            axes.iter()
                .position(|a| a == k)
                .map(|i| (i, v))
                .ok_or_else(|| format!("no axis {k}"))
        })
        .collect::<Result<_, _>>()?;
    results["rows"]
        .as_array()
        .and_then(|rows| {
            rows.iter().find(|r| {
                r["baseline"] == Value::Bool(false)
                    && idx.iter().all(|(i, w)| matches(&r["values"][*i], w))
            })
        })
        .ok_or_else(|| format!("no point at {at}"))
}

/// The best point (by the mean of `metric`, in its direction) among the points whose axis
/// values include those of `group` (an object of axis values; `{}` for every point).
pub fn best_row<'a>(results: &'a Value, group: &Value, metric: &str) -> Result<&'a Value, String> {
    let axes: Vec<&str> = results["axes"]
        .as_array()
        .map(|a| a.iter().filter_map(Value::as_str).collect())
        .unwrap_or_default();
    let want = group
        .as_object()
        .ok_or("best_of is an object of axis values")?;
    let lower = results["columns"]
        .as_array()
        .and_then(|c| c.iter().find(|c| c[0] == metric))
        .is_none_or(|c| c[2] != "higher");
    let mut best: Option<(&Value, f64)> = None;
    for r in results["rows"].as_array().into_iter().flatten() {
        if r["baseline"] == Value::Bool(true) {
            continue;
        }
        let inside = want.iter().all(|(k, w)| {
            axes.iter()
                .position(|a| a == k)
                .is_some_and(|i| matches(&r["values"][i], w))
        });
        let m = study_cell(results, r, metric)?["stat"]["mean"].as_f64();
        if let (true, Some(m)) = (inside, m) {
            let better = best.is_none_or(|(_, b)| if lower { m < b } else { m > b });
            if better {
                best = Some((r, m));
            }
        }
    }
    best.map(|(r, _)| r)
        .ok_or_else(|| format!("no point in {group}"))
}

/// The cell of `metric` in `row` of `results`.
pub fn study_cell<'a>(
    results: &'a Value,
    row: &'a Value,
    metric: &str,
) -> Result<&'a Value, String> {
    let i = results["columns"]
        .as_array()
        .and_then(|c| c.iter().position(|c| c[0] == metric))
        .ok_or_else(|| format!("no metric {metric}"))?;
    Ok(&row["metrics"][i])
}

fn study_value(spec: &Value) -> Result<Value, String> {
    let dir = spec["study"].as_str().ok_or("study names a directory")?;
    let file = study_file(dir);
    let results = read_json(&file)?;
    let rows = results["rows"].as_array().ok_or("no rows")?;
    let row = if let Some(group) = spec.get("best_of") {
        let metric = spec["metric"].as_str().ok_or("best_of ranks by a metric")?;
        best_row(&results, group, metric)?
    } else if let Some(of) = spec.get("baseline_of") {
        let point = study_row(&results, of)?;
        let b = point["baseline_point"]
            .as_u64()
            .ok_or("the point has no baseline")?;
        rows.get(b as usize).ok_or("no baseline row")?
    } else {
        study_row(&results, spec.get("at").unwrap_or(&Value::Null))?
    };
    let path = spec["path"].as_str().unwrap_or("");
    if let Some(row_path) = path.strip_prefix('@') {
        return at(row, row_path)
            .cloned()
            .map_err(|e| format!("{file}: {e}"));
    }
    let Some(metric) = spec["metric"].as_str() else {
        return at(row, path).cloned().map_err(|e| format!("{file}: {e}"));
    };
    let cell = study_cell(&results, row, metric)?;
    let pct = |key: &str| -> Result<Value, String> {
        let b = row["baseline_point"].as_u64().ok_or("no baseline")? as usize;
        let base = study_cell(&results, &rows[b], metric)?["stat"]["mean"]
            .as_f64()
            .ok_or("no baseline mean")?;
        let d = at(cell, key)?.as_f64().ok_or("no paired value")?;
        Ok(Value::from(100.0 * d / base))
    };
    match path {
        "pct" => pct("paired.mean"),
        "pct_low" => pct("paired.interval.0"),
        "pct_high" => pct("paired.interval.1"),
        p => at(cell, p)
            .cloned()
            .map_err(|e| format!("{file} {metric}: {e}")),
    }
}

fn numbers(v: &Value) -> Result<Vec<f64>, String> {
    v.as_array()
        .ok_or_else(|| format!("not an array: {v}"))?
        .iter()
        .map(|x| x.as_f64().ok_or_else(|| format!("not a number: {x}")))
        .collect()
}

fn stat_of(values: &[f64], of: &str) -> Result<Value, String> {
    let s = Stat::of_any(values);
    let iv = s.interval();
    Ok(match of {
        "mean" => Value::from(s.mean),
        "sd" => Value::from(s.sd),
        "min" => Value::from(s.min),
        "max" => Value::from(s.max),
        "n" => Value::from(s.n),
        "low" => Value::from(iv.ok_or("no interval")?[0]),
        "high" => Value::from(iv.ok_or("no interval")?[1]),
        "called" => Value::Bool(s.called()),
        o => return Err(format!("unknown statistic {o}")),
    })
}

/// `template` with every `{}` of its strings replaced by `x`.
fn substituted(template: &Value, x: &Value) -> Value {
    match template {
        Value::String(s) => {
            let x = x.as_str().map_or_else(|| x.to_string(), str::to_string);
            Value::String(s.replace("{}", &x))
        }
        Value::Array(a) => Value::Array(a.iter().map(|t| substituted(t, x)).collect()),
        Value::Object(o) => Value::Object(
            o.iter()
                .map(|(k, t)| (k.clone(), substituted(t, x)))
                .collect(),
        ),
        other => other.clone(),
    }
}

fn pair(spec: &Value, key: &str) -> Result<(Value, Value), String> {
    match spec[key].as_array().map(Vec::as_slice) {
        Some([a, b]) => Ok((eval(a)?, eval(b)?)),
        _ => Err(format!("{key} takes two values")),
    }
}

fn unscaled(spec: &Value) -> Result<Value, String> {
    if !spec.is_object() {
        return Ok(spec.clone());
    }
    if let Some(items) = spec.get("list") {
        let items = items.as_array().ok_or("list takes an array")?;
        return items
            .iter()
            .map(eval)
            .collect::<Result<Vec<_>, _>>()
            .map(Value::Array);
    }
    if let Some(xs) = spec.get("for") {
        let xs = xs.as_array().ok_or("for takes an array")?;
        return xs
            .iter()
            .map(|x| eval(&substituted(&spec["each"], x)))
            .collect::<Result<Vec<_>, _>>()
            .map(Value::Array);
    }
    if let Some(v) = spec.get("count") {
        let v = eval(v)?;
        let items = v.as_array().ok_or("count takes an array")?;
        return Ok(Value::from(match spec.get("where") {
            Some(w) => items.iter().filter(|x| matches(x, w)).count(),
            None => items.len(),
        }));
    }
    if let Some(v) = spec.get("first") {
        let xs = numbers(&eval(v)?)?;
        let test: Box<dyn Fn(f64) -> bool> = if let Some(b) = spec.get("below") {
            let b = eval(b)?.as_f64().ok_or("below takes a number")?;
            Box::new(move |x| x < b)
        } else if let Some(w) = spec["within"].as_array() {
            let (c, tol) = (
                eval(&w[0])?.as_f64().ok_or("within takes numbers")?,
                eval(&w[1])?.as_f64().ok_or("within takes numbers")?,
            );
            Box::new(move |x| (x - c).abs() <= tol)
        } else {
            return Err("first takes below or within".into());
        };
        return xs
            .iter()
            .position(|x| test(*x))
            .map(|i| Value::from(i + 1))
            .ok_or_else(|| "no element qualifies".into());
    }
    if let Some(v) = spec.get("nth") {
        let v = eval(v)?;
        let n = spec["at"]
            .as_u64()
            .ok_or("nth takes a 1-based position at")?;
        return v
            .as_array()
            .and_then(|a| a.get((n as usize).wrapping_sub(1)))
            .cloned()
            .ok_or_else(|| format!("no element {n}"));
    }
    if spec.get("running_best").is_some() {
        // The value at the lowest key so far, for each position.
        let (keys, values) = pair(spec, "running_best")?;
        let (keys, values) = (numbers(&keys)?, numbers(&values)?);
        let mut best: Option<(f64, f64)> = None;
        let mut out = Vec::new();
        for (k, v) in keys.iter().zip(&values) {
            if best.is_none_or(|(b, _)| *k < b) {
                best = Some((*k, *v));
            }
            out.push(Value::from(best.map_or(f64::NAN, |(_, v)| v)));
        }
        return Ok(Value::Array(out));
    }
    if let Some(v) = spec.get("flat") {
        let mut out = Vec::new();
        flat(&eval(v)?, &mut out);
        return Ok(Value::Array(out));
    }
    if let Some(v) = spec.get("stat") {
        return stat_of(&numbers(&eval(v)?)?, spec["of"].as_str().unwrap_or("mean"));
    }
    if spec.get("paired").is_some() {
        let (a, b) = pair(spec, "paired")?;
        let (a, b) = (numbers(&a)?, numbers(&b)?);
        if a.len() != b.len() {
            return Err(format!("paired: {} against {} values", a.len(), b.len()));
        }
        let relative = spec["relative"].as_bool().unwrap_or(false);
        let d: Vec<f64> = a
            .iter()
            .zip(&b)
            .map(|(x, y)| if relative { (x - y) / y } else { x - y })
            .collect();
        return stat_of(&d, spec["of"].as_str().unwrap_or("mean"));
    }
    for op in ["div", "sub", "mul"] {
        if spec.get(op).is_some() {
            let (a, b) = pair(spec, op)?;
            let (a, b) = (
                a.as_f64().ok_or("not a number")?,
                b.as_f64().ok_or("not a number")?,
            );
            return Ok(Value::from(match op {
                "div" => a / b,
                "sub" => a - b,
                _ => a * b,
            }));
        }
    }
    if spec.get("study").is_some() {
        return study_value(spec);
    }
    let file = spec["file"].as_str().ok_or("a value names its source")?;
    if let Some(find) = spec["find"].as_array() {
        let (a, b) = match (
            find.first().and_then(Value::as_str),
            find.get(1).and_then(Value::as_str),
        ) {
            (Some(a), Some(b)) => (a, b),
            _ => return Err(format!("{file}: find takes two strings")),
        };
        let text = read(file)?;
        let start = text.find(a).ok_or_else(|| format!("{file}: no {a:?}"))? + a.len();
        let len = text[start..]
            .find(b)
            .ok_or_else(|| format!("{file}: no {b:?} after {a:?}"))?;
        return Ok(Value::String(text[start..start + len].to_string()));
    }
    if file.split('@').next().is_some_and(|f| f.ends_with(".csv")) {
        let column = spec["column"]
            .as_str()
            .ok_or("a CSV value names its column")?;
        return match spec.get("rows") {
            Some(rows) => csv_value(file, rows, column, true),
            None => csv_value(file, &spec["row"], column, false),
        };
    }
    let json = read_json(file)?;
    let path = spec["path"]
        .as_str()
        .ok_or("a value has a path or a find")?;
    at_all(&json, path).map_err(|e| format!("{file}: {e}"))
}

/// The value of `spec` (see the module docs).
pub fn eval(spec: &Value) -> Result<Value, String> {
    let v = unscaled(spec)?;
    let Some(k) = spec.get("scale").and_then(Value::as_f64) else {
        return Ok(v);
    };
    let scale = |x: &Value| x.as_f64().map_or(x.clone(), |x| Value::from(x * k));
    Ok(match &v {
        Value::Array(a) => Value::Array(a.iter().map(scale).collect()),
        x => scale(x),
    })
}

/// `v` as the documents write it. FMT: `text` (a string as it is), `bool:YES|NO`, or a number
/// format — `int` rounds, `.N` gives N decimals, `%.N` is 100× with N decimals, empty the
/// shortest form — after optional flags: `+` writes the sign of a positive number too, `−`
/// writes a negative one with the typographic minus.
pub fn format(v: &Value, fmt: &str) -> Result<String, String> {
    if fmt == "text" || (fmt.is_empty() && v.is_string()) {
        return match v {
            Value::String(s) => Ok(s.clone()),
            Value::Number(n) => Ok(n.to_string()),
            _ => Err(format!("not a string: {v}")),
        };
    }
    if let Some(words) = fmt.strip_prefix("bool:") {
        let (yes, no) = words.split_once('|').ok_or("bool:YES|NO")?;
        return v
            .as_bool()
            .map(|b| if b { yes } else { no }.to_string())
            .ok_or_else(|| format!("not a boolean: {v}"));
    }
    let mut body = fmt;
    let (mut plus, mut minus) = (false, false);
    loop {
        if let Some(rest) = body.strip_prefix('+') {
            plus = true;
            body = rest;
        } else if let Some(rest) = body.strip_prefix('−') {
            minus = true;
            body = rest;
        } else {
            break;
        }
    }
    let x = v.as_f64().ok_or_else(|| format!("not a number: {v}"))?;
    let mut s = match body {
        "" => format!("{x}"),
        "int" => format!("{}", x.round() as i64),
        f if f.starts_with("%.") => {
            let p: usize = f[2..].parse().map_err(|_| format!("format {f}"))?;
            format!("{:.p$}", 100.0 * x)
        }
        f if f.starts_with('.') => {
            let p: usize = f[1..].parse().map_err(|_| format!("format {f}"))?;
            format!("{x:.p$}")
        }
        f => return Err(format!("unknown format {f}")),
    };
    if plus && !s.starts_with('-') {
        s.insert(0, '+');
    }
    if minus && let Some(abs) = s.strip_prefix('-') {
        s = format!("−{abs}");
    }
    Ok(s)
}

/// The formatted value of one VALUE of an entry (its `format`, default the shortest form).
pub fn value(spec: &Value) -> Result<String, String> {
    let v = eval(spec)?;
    format(&v, spec["format"].as_str().unwrap_or("")).map_err(|e| format!("{spec}: {e}"))
}
