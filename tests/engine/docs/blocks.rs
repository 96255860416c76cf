//! Generated blocks: a table a document shows between
//! `<!-- generated: KIND ARGS -->` and `<!-- end generated -->` is rendered here from the
//! committed results it names, and must equal that rendering. `RAILWEAR_BLESS_DOCS=1 cargo test
//! --release --test engine docs::` writes the renderings into the documents instead.
//!
//! Kinds:
//! - `setup DIR…`: what each study or optimisation was run with, from `DIR/provenance.json`
//!   (written by `railwear study --out` and `railwear optimise --out`): the traffic, the model
//!   choices, the passages, the seeds and the commit;
//! - `best-table METRIC rows=TITLE baseline=NAME LABEL=DIR…`: a metric's mean per point of each
//!   study (rows: the first axis; columns: each study × the values of its second axis), with
//!   the best per column, the points tied with it and the points not resolved from their
//!   baseline, all by the paired rule of `engine::stat`;
//! - `best-summary METRIC baseline=NAME LABEL=DIR…`: per study and value of its second axis,
//!   the best point with its mean ± sd and paired difference from its baseline, the points
//!   not told apart from it, those called worse, and those not resolved from the baseline;
//! - `mode-ranges METRIC LABEL=DIR…`: per study and value of its second axis, the runs of
//!   neighbouring points that share the mode of a categorical metric (the peak band);
//! - `best-reduction METRIC columns=A|B [cell=tied] LABEL=FILE_A,FILE_B…`: per study and value
//!   of its second axis, the best point of each file and its paired difference from the
//!   baseline in percent of the baseline's mean (with `cell=tied`: its mean and the points
//!   tied with it); a file of an earlier commit is `FILE@COMMIT`;
//! - `axis-pair METRIC AXIS=A|B LABEL=DIR…`: per study, every point whose AXIS is A beside the
//!   point that differs from it only in AXIS = B: each one's paired reduction of METRIC against
//!   its baseline (percent per seed, with its interval), their paired difference B − A, and
//!   both points' 500–2000 Hz decay rate and pinned–pinned frequency;
//! - `robust-summary METRIC LABEL=DIR…`: per robust study and group of its later axes, the
//!   best design by its nominal mean and the best by its robust mean (first axis value and
//!   reduction against the baseline, paired per seed, in percent), the nominal best's robust
//!   loss against the robust best (paired per seed, percent of the robust best) and the
//!   conditions' spread of both;
//! - `noise-designs DIR`: per point of a noise study (axes pads, damper, tuning), the mean
//!   day level at fitting and after the run, and the days until it rises 3 dB, each with its
//!   paired difference from the point's baseline (95 % interval, over the seeds both have);
//! - `tradeoff-front FILE`: the Pareto front of a `railwear tradeoff` result (its
//!   `tradeoff.json`): per step of the ε-constraint sweep, the point's variables, where it
//!   was evaluated, the traded metric (the bound ε it is best from) and the objective;
//! - `freight-benefit DIR`: per point of that study, the baseline's and the point's means and
//!   their paired difference, absolute and per seed relative;
//! - `decay-undamped FILE`, `decay-means FILE`, `decay-bands FILE`: the decay rates of the
//!   paper report's data (`docs/paper/paper_data.json`): the undamped tracks under both rail
//!   damping models, the 500–2000 Hz means of every design, and every band of every design;
//! - `growth-table FILE FIRST SECOND` and `growth-verdict FILE FIRST SECOND`: from the JSON
//!   `tools/contact_growth.py` writes, the mean growth per band of both options of a model
//!   choice, and the lumped absorber's reduction of the corrugation peak under each.

use railwear::engine::stat::{GROWTH_DISPLAY_SCALE, Stat};
use railwear::provenance::MadeWith;
use serde_json::Value;

use std::sync::Arc;

use super::eval::{UNAVAILABLE, best_row, format, read_json, study_cell, study_file};

/// One generated block of a document: its arguments, the byte range of its content and the
/// indentation of its start marker (a block inside a list item), which every line of the
/// rendering carries.
pub struct Block {
    pub args: String,
    pub content: std::ops::Range<usize>,
    pub indent: String,
}

const START: &str = "<!-- generated: ";
const END: &str = "<!-- end generated -->";

/// Every generated block of `text` (a start marker begins its line, after any indentation).
pub fn blocks(text: &str) -> Result<Vec<Block>, String> {
    let mut out = Vec::new();
    let mut from = 0;
    while let Some(i) = text[from..].find(START) {
        let head = from + i;
        let line_start = text[..head].rfind('\n').map_or(0, |j| j + 1);
        if !text[line_start..head].trim().is_empty() {
            // A marker quoted inside a line of prose, not a block.
            from = head + START.len();
            continue;
        }
        let line_end = text[head..]
            .find('\n')
            .map(|j| head + j)
            .ok_or("a start marker ends its line")?;
        let args = text[head + START.len()..line_end]
            .trim()
            .strip_suffix("-->")
            .ok_or("a start marker ends with -->")?
            .trim()
            .to_string();
        let end = text[line_end..]
            .find(END)
            .map(|j| line_end + j)
            .ok_or_else(|| format!("no end marker after {args}"))?;
        out.push(Block {
            args,
            content: line_end + 1..end,
            indent: text[line_start..head].to_string(),
        });
        from = end + END.len();
    }
    Ok(out)
}

/// The arguments of a block: words, `key=value` and `key="value with spaces"`.
fn words(args: &str) -> Vec<String> {
    let mut out = Vec::new();
    let mut cur = String::new();
    let mut quoted = false;
    for c in args.chars() {
        match c {
            '"' => quoted = !quoted,
            c if c.is_whitespace() && !quoted => {
                if !cur.is_empty() {
                    out.push(std::mem::take(&mut cur));
                }
            }
            c => cur.push(c),
        }
    }
    if !cur.is_empty() {
        out.push(cur);
    }
    out
}

/// The content of `block`: its rendering, each line indented as its start marker, and the
/// indentation of the end marker.
pub fn content(block: &Block) -> Result<String, String> {
    let r = render(&block.args)?;
    let mut out: String = r
        .lines()
        .map(|l| format!("{}{l}\n", block.indent))
        .collect();
    out += &block.indent;
    Ok(out)
}

/// The rendering of the block with these arguments.
pub fn render(args: &str) -> Result<String, String> {
    let w = words(args);
    let (kind, rest) = w.split_first().ok_or("a block names its kind")?;
    let rest: Vec<&str> = rest.iter().map(String::as_str).collect();
    match kind.as_str() {
        "setup" => setup(&rest),
        "best-table" => best_table(&rest),
        "best-summary" => best_summary(&rest),
        "mode-ranges" => mode_ranges(&rest),
        "decay-undamped" => decay_undamped(&rest),
        "decay-means" => decay_means(&rest),
        "decay-bands" => decay_bands(&rest),
        "best-reduction" => best_reduction(&rest),
        "freight-benefit" => freight_benefit(&rest),
        "noise-designs" => noise_designs(&rest),
        "tradeoff-front" => tradeoff_front(&rest),
        "axis-pair" => axis_pair(&rest),
        "robust-summary" => robust_summary(&rest),
        "growth-table" => growth_table(&rest),
        "growth-verdict" => growth_verdict(&rest),
        k => Err(format!("unknown block kind {k}")),
    }
}

/// `key=value` arguments, in order, and the plain words.
fn keyed<'a>(args: &[&'a str]) -> (Vec<(&'a str, &'a str)>, Vec<&'a str>) {
    let mut kv = Vec::new();
    let mut plain = Vec::new();
    for a in args {
        match a.split_once('=') {
            Some((k, v)) => kv.push((k, v)),
            None => plain.push(*a),
        }
    }
    (kv, plain)
}

fn get<'a>(kv: &[(&str, &'a str)], key: &str) -> Result<&'a str, String> {
    kv.iter()
        .find(|(k, _)| *k == key)
        .map(|(_, v)| *v)
        .ok_or_else(|| format!("the block needs {key}="))
}

/// A number as the documents write a count or a setting: integers without decimals, powers
/// of ten times a small integer as `2e5`.
fn count(x: f64) -> String {
    if x >= 1e4 && x.fract() == 0.0 {
        let e = x.log10().floor() as i32;
        let m = x / 10f64.powi(e);
        if m.fract() == 0.0 {
            return format!("{m}e{e}");
        }
    }
    format!("{x}")
}

fn plain(v: &Value) -> String {
    match v {
        Value::String(s) => s.clone(),
        Value::Number(n) => n.as_f64().map_or(n.to_string(), count),
        Value::Null => "null".into(),
        other => other.to_string(),
    }
}

fn train_name(t: &Value) -> String {
    match t.as_str() {
        Some("ice") => "ICE".into(),
        Some(s) => s.to_string(),
        None => t["name"].as_str().unwrap_or("custom").to_string(),
    }
}

fn percent(x: f64) -> String {
    let p = 100.0 * x;
    if (p - p.round()).abs() < 1e-9 {
        format!("{:.0} %", p)
    } else {
        format!("{p:.1} %")
    }
}

/// The paths a study or an optimisation varies.
fn varied_paths(spec: &Value) -> Vec<String> {
    spec["axes"]
        .as_array()
        .or(spec["variables"].as_array())
        .map(|a| {
            a.iter()
                .filter_map(|x| x["path"].as_str().map(str::to_string))
                .collect()
        })
        .unwrap_or_default()
}

/// `value` of the job field `path`, or "varied" where the study or optimisation varies it.
fn field(varied: &[String], path: &str, value: String) -> String {
    if varied.iter().any(|v| v == path) {
        format!("varied (`{path}`)")
    } else {
        value
    }
}

fn axis_text(a: &Value) -> String {
    let path = a["path"].as_str().unwrap_or("?");
    if let Some(values) = a["values"].as_array() {
        let v: Vec<String> = values.iter().map(plain).collect();
        return format!("`{path}` {}", v.join(", "));
    }
    let r = &a["range"];
    if r.is_object() {
        return format!(
            "`{path}` {} to {} in {} steps{}",
            plain(&r["start"]),
            plain(&r["stop"]),
            plain(&r["steps"]),
            match r["scale"].as_str() {
                Some("log") => ", log",
                _ => "",
            }
        );
    }
    // An optimisation variable.
    format!(
        "`{path}` {} to {}{}{}",
        plain(&a["min"]),
        plain(&a["max"]),
        match a["scale"].as_str() {
            Some("log") => ", log",
            _ => "",
        },
        if a["integer"].as_bool() == Some(true) {
            ", integer"
        } else {
            ""
        }
    )
}

fn baseline_text(b: &Value) -> String {
    if let Some(set) = b["set"].as_object() {
        let v: Vec<String> = set
            .iter()
            .map(|(k, v)| format!("`{k}` = {}", plain(v)))
            .collect();
        return format!("each point with {}", v.join(", "));
    }
    if let Some(p) = b["point"].as_u64() {
        return format!("point {p}");
    }
    "the base spec".into()
}

fn seeds_text(s: &Value) -> String {
    let v: Vec<u64> = s
        .as_array()
        .map(|a| a.iter().filter_map(Value::as_u64).collect())
        .unwrap_or_default();
    let consecutive = v.windows(2).all(|w| w[1] == w[0] + 1);
    match (v.first(), v.last()) {
        (Some(a), Some(b)) if consecutive && v.len() > 2 => format!("{a}–{b} ({} seeds)", v.len()),
        _ => v.iter().map(u64::to_string).collect::<Vec<_>>().join(", "),
    }
}

fn damper_text(varied: &[String], t: &Value) -> String {
    let design = t["damper"].as_str().unwrap_or("?");
    let design_text = field(varied, "track.damper", design.to_string());
    let clip = field(
        varied,
        "track.clip_length_m",
        format!("clip {} m", plain(&t["clip_length_m"])),
    );
    match design {
        "lumped_mass" => format!(
            "{design_text}: mass {}, tuning {}, {clip}",
            field(
                varied,
                "track.lumped_mass_kg",
                format!("{} kg per bay", plain(&t["lumped_mass_kg"]))
            ),
            field(
                varied,
                "track.tuning_hz",
                match t["tuning_hz"].as_f64() {
                    Some(f) => format!("{f} Hz"),
                    None => "the canonical elastomer's".into(),
                }
            )
        ),
        "two_frequency" => format!(
            "{design_text}: {} kg tuned to {} Hz, {clip}",
            plain(&t["two_frequency"]["masses_kg"]),
            plain(&t["two_frequency"]["tunings_hz"])
        ),
        "none" => design_text,
        _ => format!(
            "{design_text} (canonical beam, tuning {})",
            match t["tuning_hz"].as_f64() {
                Some(f) => format!("{f} Hz"),
                None => "the canonical elastomer's".into(),
            }
        ),
    }
}

/// The rows of one setup column: (label, text).
fn setup_rows(p: &Value) -> Vec<(&'static str, String)> {
    let spec = &p["spec"];
    let base = &p["base"];
    let varied = varied_paths(spec);
    let mut rows = vec![("name", spec["name"].as_str().unwrap_or("").to_string())];
    if p["command"] == "optimise" {
        let v: Vec<String> = spec["variables"]
            .as_array()
            .map(|a| a.iter().map(axis_text).collect())
            .unwrap_or_default();
        rows.push(("variables", v.join("; ")));
        let c: Vec<String> = spec["constraints"]
            .as_array()
            .map(|a| {
                a.iter()
                    .map(|c| {
                        let m = c["metric"].as_str().or(c["field"].as_str()).unwrap_or("?");
                        match (c["min"].as_f64(), c["max"].as_f64()) {
                            (Some(lo), None) => format!("`{m}` ≥ {lo}"),
                            (None, Some(hi)) => format!("`{m}` ≤ {hi}"),
                            (Some(lo), Some(hi)) => format!("{lo} ≤ `{m}` ≤ {hi}"),
                            _ => format!("`{m}`"),
                        }
                    })
                    .collect()
            })
            .unwrap_or_default();
        rows.push((
            "search",
            format!(
                "{} `{}`{}; budget {} evaluations; {}{}",
                spec["objective"]["direction"]
                    .as_str()
                    .unwrap_or("minimise"),
                spec["objective"]["metric"].as_str().unwrap_or("?"),
                if c.is_empty() {
                    String::new()
                } else {
                    format!(" with {}", c.join(", "))
                },
                plain(&spec["budget"]),
                spec["algorithm"].as_str().unwrap_or("particle_swarm"),
                if spec["reference_grid"].as_bool() == Some(true) {
                    ", with the reference grid of the same budget"
                } else {
                    ""
                }
            ),
        ));
    } else {
        let axes: Vec<String> = spec["axes"]
            .as_array()
            .map(|a| a.iter().map(axis_text).collect())
            .unwrap_or_default();
        let join = if spec["combine"] == "zip" {
            " with "
        } else {
            " × "
        };
        rows.push((
            "axes",
            format!(
                "{}{}",
                axes.join(join),
                if spec["combine"] == "zip" {
                    " (zipped)"
                } else {
                    ""
                }
            ),
        ));
    }
    if spec.get("baseline").is_some_and(|b| !b.is_null()) {
        rows.push(("baseline", baseline_text(&spec["baseline"])));
    }
    let traffic: Vec<String> = base["traffic"]
        .as_array()
        .map(|a| {
            a.iter()
                .map(|e| {
                    let amount = match (e["share"].as_f64(), e["trains_per_day"].as_f64()) {
                        (Some(s), _) => percent(s),
                        (None, Some(d)) => format!("{d} trains/day"),
                        _ => "?".into(),
                    };
                    format!("{} {amount}", train_name(&e["train"]))
                })
                .collect()
        })
        .unwrap_or_default();
    let traffic_varied = varied.iter().any(|v| v.starts_with("traffic"));
    rows.push((
        "traffic",
        format!(
            "{}{}",
            traffic.join(", "),
            if traffic_varied { " (varied)" } else { "" }
        ),
    ));
    let t = &base["track"];
    rows.push((
        "track",
        format!(
            "pads {}; damper {}; rail loss {} η = {}",
            field(&varied, "track.pads", plain(&t["pads"])),
            damper_text(&varied, t),
            plain(&t["rail"]["loss_model"]),
            plain(&t["rail"]["loss_factor"]),
        ),
    ));
    rows.push((
        "contact",
        format!(
            "{} contact law; {} tangential contact",
            plain(&base["contact"]),
            plain(&base["wear"]["tangential"]).replace('_', "-")
        ),
    ));
    let (n, per) = (
        base["iterations"].as_f64().unwrap_or(f64::NAN),
        base["passes_per_iteration"].as_f64().unwrap_or(f64::NAN),
    );
    rows.push((
        "passages",
        field(
            &varied,
            "iterations",
            field(
                &varied,
                "passes_per_iteration",
                format!(
                    "{} iteration{} × {} = {} wheel passages",
                    count(n),
                    if n == 1.0 { "" } else { "s" },
                    count(per),
                    count(n * per)
                ),
            ),
        ),
    ));
    rows.push(("seeds", seeds_text(&spec["seeds"])));
    let made: Option<MadeWith> = serde_json::from_value(p["made_with"].clone()).ok();
    rows.push((
        "made with",
        made.map_or("(unknown)".into(), |m| m.describe()),
    ));
    rows
}

fn setup(dirs: &[&str]) -> Result<String, String> {
    if dirs.is_empty() {
        return Err("setup names at least one result directory".into());
    }
    let columns: Vec<Vec<(&str, String)>> = dirs
        .iter()
        .map(|d| read_json(&format!("{d}/provenance.json")).map(|p| setup_rows(&p)))
        .collect::<Result<_, _>>()?;
    let name = |d: &str| {
        d.trim_end_matches('/')
            .rsplit('/')
            .next()
            .unwrap_or(d)
            .to_string()
    };
    let mut s = format!(
        "| setup | {} |\n|---|{}\n",
        dirs.iter()
            .map(|d| format!("`{}`", name(d)))
            .collect::<Vec<_>>()
            .join(" | "),
        "---|".repeat(dirs.len())
    );
    for (i, (label, _)) in columns[0].iter().enumerate() {
        let cells: Vec<&str> = columns
            .iter()
            .map(|c| c.get(i).map_or("", |(_, t)| t.as_str()))
            .collect();
        s += &format!("| {label} | {} |\n", cells.join(" | "));
    }
    Ok(s)
}

/// A study's points of one group (its second axis, if any): (first-axis value, row).
struct Group<'a> {
    /// The values of every axis after the first (empty for a one-axis study).
    values: Vec<Value>,
    points: Vec<(&'a Value, &'a Value)>,
}

impl Group<'_> {
    /// The group's values after the first axis, ", "-joined (None for a one-axis study).
    fn name(&self) -> Option<String> {
        (!self.values.is_empty())
            .then(|| self.values.iter().map(plain).collect::<Vec<_>>().join(", "))
    }

    /// ", VALUES" of the group's values after the first axis (empty without one), after a
    /// study's label.
    fn suffix(&self) -> String {
        self.name().map_or(String::new(), |n| format!(", {n}"))
    }
}

/// The points of a study grouped by the values of every axis after the first, each group's
/// points in the order of the first axis.
fn groups(results: &Value) -> Vec<Group<'_>> {
    let mut out: Vec<Group> = Vec::new();
    for r in results["rows"].as_array().into_iter().flatten() {
        if r["baseline"] == Value::Bool(true) {
            continue;
        }
        let values = r["values"].as_array().map_or(&[][..], |v| &v[..]);
        let g: Vec<Value> = values.iter().skip(1).cloned().collect();
        let x = &r["values"][0];
        match out.iter_mut().find(|o| o.values == g) {
            Some(o) => o.points.push((x, r)),
            None => out.push(Group {
                values: g,
                points: vec![(x, r)],
            }),
        }
    }
    out
}

fn by_seed(cell: &Value) -> Vec<f64> {
    cell["by_seed"]
        .as_array()
        .map(|a| a.iter().map(|x| x.as_f64().unwrap_or(f64::NAN)).collect())
        .unwrap_or_default()
}

fn mean(cell: &Value) -> f64 {
    cell["stat"]["mean"].as_f64().unwrap_or(f64::NAN)
}

/// The best point of a group (by the metric's mean, `eval::best_row`) and, per point,
/// whether its paired difference from the best is within scatter (tied).
fn best_of<'a>(
    results: &'a Value,
    g: &Group<'a>,
    metric: &str,
) -> Result<(usize, Vec<bool>), String> {
    let axes = results["axes"].as_array().ok_or("no axes")?;
    let mut group = serde_json::Map::new();
    for (v, axis) in g.values.iter().zip(axes.iter().skip(1)) {
        if let Some(axis) = axis.as_str() {
            group.insert(axis.to_string(), v.clone());
        }
    }
    let best_row = best_row(results, &Value::Object(group), metric)?;
    let best = g
        .points
        .iter()
        .position(|(_, r)| std::ptr::eq(*r, best_row))
        .ok_or("the best point is not in its group")?;
    let b = by_seed(study_cell(results, best_row, metric)?);
    let tied = g
        .points
        .iter()
        .map(|(_, r)| {
            let d: Vec<f64> = by_seed(study_cell(results, r, metric)?)
                .iter()
                .zip(&b)
                .map(|(x, y)| x - y)
                .collect();
            Ok(!Stat::of_any(&d).called())
        })
        .collect::<Result<_, String>>()?;
    Ok((best, tied))
}

fn best_table(args: &[&str]) -> Result<String, String> {
    let (kv, plain_words) = keyed(args);
    let metric = *plain_words.first().ok_or("best-table names its metric")?;
    let title = get(&kv, "rows")?;
    let baseline_label = get(&kv, "baseline")?;
    let studies: Vec<(&str, Arc<Value>)> = kv
        .iter()
        .filter(|(k, _)| !matches!(*k, "rows" | "baseline"))
        .map(|(k, d)| read_json(&study_file(d)).map(|r| (*k, r)))
        .collect::<Result<_, _>>()?;
    // Columns: (study label, group, the group's cells by first-axis value, baseline mean).
    let mut header = vec![title.to_string()];
    let mut columns: Vec<Vec<(String, String)>> = Vec::new();
    let mut baseline_cells = vec![baseline_label.to_string()];
    let mut row_keys: Vec<String> = Vec::new();
    for (label, results) in &studies {
        for g in groups(results) {
            header.push(match g.name() {
                Some(n) => format!("{label}, {n}"),
                None => label.to_string(),
            });
            let (best, tied) = best_of(results, &g, metric)?;
            let mut col = Vec::new();
            for (i, (x, r)) in g.points.iter().enumerate() {
                let cell = study_cell(results, r, metric)?;
                let mut text = format!("{:.2}", mean(cell) * GROWTH_DISPLAY_SCALE);
                if i == best {
                    text += " **best**";
                } else if tied[i] {
                    text += " ≈";
                }
                if cell["paired"]["called"] == Value::Bool(false) {
                    text += " (n.s.)";
                }
                let key = plain(x);
                if !row_keys.contains(&key) {
                    row_keys.push(key.clone());
                }
                col.push((key, text));
            }
            columns.push(col);
            let (_, r) = g.points[best];
            let b = r["baseline_point"].as_u64().ok_or("no baseline")? as usize;
            let base = &results["rows"][b];
            baseline_cells.push(format!(
                "{:.2}",
                mean(study_cell(results, base, metric)?) * GROWTH_DISPLAY_SCALE
            ));
        }
    }
    let mut s = format!(
        "| {} |\n|{}\n",
        header.join(" | "),
        "---|".repeat(header.len())
    );
    for key in &row_keys {
        let cells: Vec<&str> = columns
            .iter()
            .map(|c| {
                c.iter()
                    .find(|(k, _)| k == key)
                    .map_or("", |(_, t)| t.as_str())
            })
            .collect();
        s += &format!("| {key} | {} |\n", cells.join(" | "));
    }
    s += &format!("| {} |\n", baseline_cells.join(" | "));
    Ok(s)
}

/// The unit an axis path carries in its name, as a suffix of its values (" Hz", " kg").
fn axis_unit(path: &str) -> &'static str {
    if path.ends_with("_hz") {
        " Hz"
    } else if path.ends_with("_kg") {
        " kg"
    } else if path.ends_with("_m") {
        " m"
    } else {
        ""
    }
}

/// The values at the `chosen` positions of `xs`, runs of neighbours written as "a–b".
fn ranges(xs: &[String], chosen: &[bool], unit: &str) -> String {
    let mut out = Vec::new();
    let mut i = 0;
    while i < xs.len() {
        if !chosen[i] {
            i += 1;
            continue;
        }
        let start = i;
        while i + 1 < xs.len() && chosen[i + 1] {
            i += 1;
        }
        out.push(if i == start {
            xs[start].clone()
        } else {
            format!("{}–{}", xs[start], xs[i])
        });
        i += 1;
    }
    if out.is_empty() {
        "none".into()
    } else {
        format!("{}{unit}", out.join(", "))
    }
}

fn best_summary(args: &[&str]) -> Result<String, String> {
    let (kv, plain_words) = keyed(args);
    let metric = *plain_words.first().ok_or("best-summary names its metric")?;
    let baseline = get(&kv, "baseline")?;
    let k = GROWTH_DISPLAY_SCALE;
    let signed = |x: f64| format(&Value::from(x), "+−.2");
    let mut s = String::new();
    for (label, dir) in kv.iter().filter(|(k, _)| *k != "baseline") {
        let results = read_json(&study_file(dir))?;
        let unit = axis_unit(results["axes"][0].as_str().unwrap_or(""));
        for g in groups(&results) {
            let (best, tied) = best_of(&results, &g, metric)?;
            let xs: Vec<String> = g.points.iter().map(|(x, _)| plain(x)).collect();
            let (_, r) = g.points[best];
            let cell = study_cell(&results, r, metric)?;
            let b = r["baseline_point"].as_u64().ok_or("no baseline")? as usize;
            let base = mean(study_cell(&results, &results["rows"][b], metric)?);
            let p = &cell["paired"];
            let iv = |i: usize| p["interval"][i].as_f64().unwrap_or(f64::NAN) * k;
            let others: Vec<bool> = (0..xs.len()).map(|i| i != best && tied[i]).collect();
            let worse: Vec<bool> = (0..xs.len()).map(|i| i != best && !tied[i]).collect();
            let unresolved: Vec<bool> = g
                .points
                .iter()
                .map(|(_, r)| {
                    study_cell(&results, r, metric)
                        .is_ok_and(|c| c["paired"]["called"] == Value::Bool(false))
                })
                .collect();
            let name = g.suffix();
            s += &format!(
                "- **{label}{name}**: best **{}{unit}**, {:.2} ± {:.2}, {} [{}, {}] against {baseline} ({} %); not told apart from it: {}; called worse: {}; not resolved from {baseline}: {}.\n",
                xs[best],
                mean(cell) * k,
                cell["stat"]["sd"].as_f64().unwrap_or(f64::NAN) * k,
                signed(p["mean"].as_f64().unwrap_or(f64::NAN) * k)?,
                signed(iv(0))?,
                signed(iv(1))?,
                format(
                    &Value::from(100.0 * p["mean"].as_f64().unwrap_or(f64::NAN) / base),
                    "+−int"
                )?,
                ranges(&xs, &others, unit),
                ranges(&xs, &worse, unit),
                ranges(&xs, &unresolved, unit),
            );
        }
    }
    Ok(s)
}

/// Per study and value of its second axis: the runs of neighbouring first-axis values whose
/// categorical `METRIC` (a band) has the same mode over the seeds.
fn mode_ranges(args: &[&str]) -> Result<String, String> {
    let (kv, plain_words) = keyed(args);
    let metric = *plain_words.first().ok_or("mode-ranges names its metric")?;
    let mut s = String::new();
    for (label, dir) in &kv {
        let results = read_json(&study_file(dir))?;
        let unit = axis_unit(results["axes"][0].as_str().unwrap_or(""));
        for g in groups(&results) {
            let xs: Vec<String> = g.points.iter().map(|(x, _)| plain(x)).collect();
            let modes: Vec<String> = g
                .points
                .iter()
                .map(|(_, r)| study_cell(&results, r, metric).map(|c| plain(&c["mode"]["value"])))
                .collect::<Result<_, _>>()?;
            let mut parts = Vec::new();
            let mut i = 0;
            while i < modes.len() {
                let start = i;
                while i + 1 < modes.len() && modes[i + 1] == modes[start] {
                    i += 1;
                }
                let at = if i == start {
                    xs[start].clone()
                } else {
                    format!("{}–{}", xs[start], xs[i])
                };
                parts.push(format!("{} m at {at}{unit}", modes[start]));
                i += 1;
            }
            let name = g.suffix();
            s += &format!("- {label}{name}: {}.\n", parts.join("; "));
        }
    }
    Ok(s)
}

/// The decay cases of the paper data (`docs/paper/paper_data.json`'s `decay`).
fn decay_cases(file: &str) -> Result<Vec<Value>, String> {
    read_json(file)?["decay"]
        .as_array()
        .cloned()
        .ok_or_else(|| format!("{file}: no decay cases"))
}

fn band_values(case: &Value, key: &str, bands: &[f64]) -> Result<Vec<String>, String> {
    let centres = case["band_centre_hz"].as_array().ok_or("no band centres")?;
    bands
        .iter()
        .map(|b| {
            let i = centres
                .iter()
                .position(|c| c.as_f64() == Some(*b))
                .ok_or_else(|| format!("no {b} Hz band"))?;
            Ok(format!("{:.1}", case[key][i].as_f64().unwrap_or(f64::NAN)))
        })
        .collect()
}

/// `decay-undamped FILE`: the undamped tracks' band rates 500–5000 Hz under both rail
/// damping models.
fn decay_undamped(args: &[&str]) -> Result<String, String> {
    let file = *args.first().ok_or("decay-undamped FILE")?;
    let bands = [
        500.0, 1000.0, 1600.0, 2000.0, 2500.0, 3150.0, 4000.0, 5000.0,
    ];
    let mut s = String::from(
        "| pads | rail damping | 500 | 1000 | 1600 | 2000 | 2500 | 3150 | 4000 | 5000 Hz |\n|---|---|---|---|---|---|---|---|---|---|\n",
    );
    for c in decay_cases(file)?.iter().filter(|c| c["damper"] == "none") {
        let pads = c["pads"].as_str().unwrap_or("?");
        for (name, key) in [
            ("viscous 0.02·f/1 kHz", "decay_rate_db_per_m"),
            ("hysteretic 0.02", "hysteretic_db_per_m"),
        ] {
            s += &format!(
                "| {pads} | {name} | {} |\n",
                band_values(c, key, &bands)?.join(" | ")
            );
        }
    }
    Ok(s)
}

/// `decay-means FILE`: per design the 500–2000 Hz means (viscous, hysteretic) and the
/// harmonic mean of the hysteretic rates.
fn decay_means(args: &[&str]) -> Result<String, String> {
    let file = *args.first().ok_or("decay-means FILE")?;
    let mut s = String::from(
        "| pads | damper | mean 500–2000 Hz, viscous (dB/m) | hysteretic η = 0.02 (dB/m) | harmonic mean, hysteretic (dB/m) |\n|---|---|---|---|---|\n",
    );
    for c in decay_cases(file)? {
        let harmonic = c["constant_harmonic_mean_500_2000_db_per_m"]
            .as_f64()
            .map_or("–".into(), |h| format!("{h:.2}"));
        s += &format!(
            "| {} | {} | {:.2} | {:.2} | {harmonic} |\n",
            c["pads"].as_str().unwrap_or("?"),
            c["damper"].as_str().unwrap_or("?"),
            c["mean_500_2000_db_per_m"].as_f64().unwrap_or(f64::NAN),
            c["constant_mean_500_2000_db_per_m"]
                .as_f64()
                .unwrap_or(f64::NAN),
        );
    }
    Ok(s)
}

/// `decay-bands FILE`: per design every band's hysteretic rate, 100–5000 Hz.
fn decay_bands(args: &[&str]) -> Result<String, String> {
    let file = *args.first().ok_or("decay-bands FILE")?;
    let cases = decay_cases(file)?;
    let bands: Vec<f64> = cases
        .first()
        .and_then(|c| c["band_centre_hz"].as_array())
        .map(|b| b.iter().filter_map(Value::as_f64).collect())
        .unwrap_or_default();
    let mut s = format!(
        "| pads | damper | {} |\n|---|---|{}\n",
        bands
            .iter()
            .map(|b| count(*b))
            .collect::<Vec<_>>()
            .join(" | "),
        "---|".repeat(bands.len())
    );
    for c in &cases {
        s += &format!(
            "| {} | {} | {} |\n",
            c["pads"].as_str().unwrap_or("?"),
            c["damper"].as_str().unwrap_or("?"),
            band_values(c, "hysteretic_db_per_m", &bands)?.join(" | ")
        );
    }
    Ok(s)
}

/// The unit of a study's first axis, with its leading space (" Hz" for a tuning).
fn first_axis_unit(results: &Value) -> &'static str {
    results["axes"]
        .get(0)
        .and_then(Value::as_str)
        .map_or("", axis_unit)
}

/// "value Hz, −22 % [−28, −17]": the best point of a group and its paired difference from
/// its baseline in percent of the baseline's mean (the unit the first axis's).
fn best_cell(results: &Value, g: &Group, metric: &str) -> Result<String, String> {
    let (best, _) = best_of(results, g, metric)?;
    let (x, r) = g.points[best];
    let cell = study_cell(results, r, metric)?;
    let b = r["baseline_point"].as_u64().ok_or("no baseline")? as usize;
    let base = mean(study_cell(results, &results["rows"][b], metric)?);
    let pct = |key: &str| -> Result<String, String> {
        let d = super::eval::at(cell, key)?
            .as_f64()
            .ok_or("no paired value")?;
        format(&Value::from(100.0 * d / base), "−int")
    };
    Ok(format!(
        "{}{}, {} % [{}, {}]",
        plain(x),
        first_axis_unit(results),
        pct("paired.mean")?,
        pct("paired.interval.0")?,
        pct("paired.interval.1")?
    ))
}

/// "value Hz, 3.00; tied 700, 800–900": the best point of a group, its mean and the points
/// not told apart from it.
fn best_tied_cell(results: &Value, g: &Group, metric: &str) -> Result<String, String> {
    let (best, tied) = best_of(results, g, metric)?;
    let (x, r) = g.points[best];
    let xs: Vec<String> = g.points.iter().map(|(x, _)| plain(x)).collect();
    let others: Vec<bool> = (0..xs.len()).map(|i| i != best && tied[i]).collect();
    Ok(format!(
        "{}{}, {:.2}; tied {}",
        plain(x),
        first_axis_unit(results),
        mean(study_cell(results, r, metric)?) * GROWTH_DISPLAY_SCALE,
        ranges(&xs, &others, "")
    ))
}

fn best_reduction(args: &[&str]) -> Result<String, String> {
    let (kv, plain_words) = keyed(args);
    let metric = *plain_words
        .first()
        .ok_or("best-reduction names its metric")?;
    let columns: Vec<&str> = get(&kv, "columns")?.split('|').collect();
    let cell = match kv.iter().find(|(k, _)| *k == "cell").map(|(_, v)| *v) {
        Some("tied") => best_tied_cell,
        _ => best_cell,
    };
    let kv: Vec<(&str, &str)> = kv.into_iter().filter(|(k, _)| *k != "cell").collect();
    let mut s = format!(
        "| traffic, pads | {} |\n|---|{}\n",
        columns.join(" | "),
        "---|".repeat(columns.len())
    );
    for (label, files) in kv.iter().filter(|(k, _)| *k != "columns") {
        let studies: Vec<Arc<Value>> = files
            .split(',')
            .map(|f| read_json(&study_file(f)))
            .collect::<Result<_, _>>()?;
        let first = groups(&studies[0]);
        for (gi, g) in first.iter().enumerate() {
            let mut cells = Vec::new();
            for results in &studies {
                let gs = groups(results);
                let other = gs.get(gi).ok_or("the files have different groups")?;
                cells.push(cell(results, other, metric)?);
            }
            let name = g.suffix();
            s += &format!("| {label}{name} | {} |\n", cells.join(" | "));
        }
    }
    Ok(s)
}

fn freight_benefit(args: &[&str]) -> Result<String, String> {
    let dir = *args.first().ok_or("freight-benefit names its study")?;
    let metric = "peak_corrugation_growth_per_pass";
    let results = read_json(&study_file(dir))?;
    let axes: Vec<&str> = results["axes"]
        .as_array()
        .map(|a| a.iter().filter_map(Value::as_str).collect())
        .unwrap_or_default();
    let axis = |name: &str, r: &Value| {
        axes.iter()
            .position(|a| *a == name)
            .map_or(Value::Null, |i| r["values"][i].clone())
    };
    let show = |st: &Stat| {
        format!(
            "{:.2} ± {:.2}",
            st.mean * GROWTH_DISPLAY_SCALE,
            st.sd * GROWTH_DISPLAY_SCALE
        )
    };
    let signed = |x: f64, p: usize| format(&Value::from(x), &format!("+−.{p}"));
    let mut s = String::from(
        "| iterations × passages | tuning | undamped | damped | damped − undamped, paired | reduction per seed, % | 1 − ratio of the means, % |\n|---|---|---|---|---|---|---|\n",
    );
    for r in results["rows"].as_array().into_iter().flatten() {
        if r["baseline"] == Value::Bool(true) {
            continue;
        }
        let b = r["baseline_point"].as_u64().ok_or("no baseline")? as usize;
        let (d, u) = (
            by_seed(study_cell(&results, r, metric)?),
            by_seed(study_cell(&results, &results["rows"][b], metric)?),
        );
        let (sd, su) = (Stat::of_any(&d), Stat::of_any(&u));
        let diff: Vec<f64> = d.iter().zip(&u).map(|(x, y)| x - y).collect();
        let rel: Vec<f64> = d
            .iter()
            .zip(&u)
            .map(|(x, y)| 100.0 * (1.0 - x / y))
            .collect();
        let (sdiff, srel) = (Stat::of_any(&diff), Stat::of_any(&rel));
        let [lo, hi] = sdiff.interval().ok_or("no interval")?;
        let [rlo, rhi] = srel.interval().ok_or("no interval")?;
        let k = GROWTH_DISPLAY_SCALE;
        let tuning = match (
            axis("track.tuning_hz", r).as_f64(),
            r["track"]["absorber_natural_frequency_hz"].as_f64(),
        ) {
            (Some(f), _) => format!("{} Hz", count(f)),
            (None, Some(f)) => format!("canonical ({f:.0} Hz)"),
            _ => "?".into(),
        };
        s += &format!(
            "| {} × {} | {tuning} | {} | {} | {} [{}, {}]{} | {:.0} ± {:.0} [{:.0}, {:.0}] | {:.0} |\n",
            plain(&axis("iterations", r)),
            plain(&axis("passes_per_iteration", r)),
            show(&su),
            show(&sd),
            signed(sdiff.mean * k, 2)?,
            signed(lo * k, 2)?,
            signed(hi * k, 2)?,
            if sdiff.called() {
                ", called"
            } else {
                ", not called"
            },
            srel.mean,
            srel.sd,
            rlo,
            rhi,
            100.0 * (1.0 - sd.mean / su.mean),
        );
    }
    Ok(s)
}

/// The runs of a growth file: key "train/pads/damper/option/seed" → band → growth per pass.
fn growth_runs(file: &str) -> Result<(Arc<Value>, Vec<u64>), String> {
    let g = read_json(file)?;
    let mut seeds: Vec<u64> = g["runs"]
        .as_object()
        .ok_or("no runs")?
        .keys()
        .filter_map(|k| k.rsplit('/').next().and_then(|s| s.parse().ok()))
        .collect();
    seeds.sort_unstable();
    seeds.dedup();
    Ok((g, seeds))
}

fn growth_table(args: &[&str]) -> Result<String, String> {
    let [file, first, second] = args else {
        return Err("growth-table FILE FIRST SECOND".into());
    };
    let g = read_json(file)?;
    let rows = g["summary"].as_array().ok_or("no summary")?;
    let bands: Vec<String> = rows
        .first()
        .and_then(|r| r["bands_m"].as_array())
        .map(|b| b.iter().map(plain).collect())
        .unwrap_or_default();
    let mut s = format!(
        "| train | pads | damper | model | {} | peak band (m) |\n|---|---|---|---|{}---|\n",
        bands.join(" | "),
        "---|".repeat(bands.len())
    );
    for r in rows {
        for m in [first, second] {
            let values: Vec<String> = r[format!("{m}_mean_per_pass")]
                .as_array()
                .ok_or_else(|| format!("no {m} means"))?
                .iter()
                .map(|v| format!("{:.1}", v.as_f64().unwrap_or(f64::NAN) * 1e7))
                .collect();
            s += &format!(
                "| {} | {} | {} | {} | {} | {} |\n",
                r["train"].as_str().unwrap_or("?"),
                r["pads"].as_str().unwrap_or("?"),
                r["damper"].as_str().unwrap_or("?"),
                m.replace('_', "-"),
                values.join(" | "),
                plain(&r["peak_band_m"][*m])
            );
        }
    }
    Ok(s)
}

fn growth_verdict(args: &[&str]) -> Result<String, String> {
    let [file, first, second] = args else {
        return Err("growth-verdict FILE FIRST SECOND".into());
    };
    let (g, seeds) = growth_runs(file)?;
    let corrugation = ["0.063", "0.05", "0.04", "0.0315", "0.025", "0.02", "0.016"];
    let peak = |key: &str| -> Result<f64, String> {
        let run = g["runs"]
            .get(key)
            .ok_or_else(|| format!("{file}: no run {key}"))?;
        Ok(corrugation
            .iter()
            .filter_map(|b| run[*b].as_f64())
            .fold(f64::NEG_INFINITY, f64::max))
    };
    let mut s = format!(
        "| train | pads | {} | {} |\n|---|---|---|---|\n",
        first.replace('_', "-"),
        second.replace('_', "-")
    );
    let mut cases: Vec<(String, String)> = Vec::new();
    for r in g["summary"].as_array().into_iter().flatten() {
        let case = (
            r["train"].as_str().unwrap_or("?").to_string(),
            r["pads"].as_str().unwrap_or("?").to_string(),
        );
        if !cases.contains(&case) {
            cases.push(case);
        }
    }
    for (train, pads) in &cases {
        let mut cells = Vec::new();
        for m in [first, second] {
            let red: Vec<f64> = seeds
                .iter()
                .map(|seed| {
                    let u = peak(&format!("{train}/{pads}/none/{m}/{seed}"))?;
                    let d = peak(&format!("{train}/{pads}/lumped_mass/{m}/{seed}"))?;
                    Ok(100.0 * (1.0 - d / u))
                })
                .collect::<Result<_, String>>()?;
            let st = Stat::of_any(&red);
            let [lo, hi] = st.interval().ok_or("no interval")?;
            let f = |x: f64| format(&Value::from(x.round()), "+−int");
            cells.push(format!(
                "{} [{}, {}] %, {}",
                f(st.mean)?,
                f(lo)?,
                f(hi)?,
                if st.called() {
                    "resolved"
                } else {
                    "within scatter"
                }
            ));
        }
        s += &format!(
            "| {} | {pads} | {} |\n",
            train_name(&Value::String(train.clone())),
            cells.join(" | ")
        );
    }
    Ok(s)
}

/// Every generated block of `doc` whose content is not its rendering: (doc, message).
pub fn stale(doc: &str, text: &str) -> Vec<String> {
    let mut out = Vec::new();
    match blocks(text) {
        Ok(bs) => {
            for b in bs {
                match content(&b) {
                    Ok(r) if r == text[b.content.clone()] => {}
                    Err(e) if e.starts_with(UNAVAILABLE) => {
                        eprintln!("{doc}: block `{}` not checked: {e}", b.args);
                    }
                    Ok(r) => out.push(format!(
                        "{doc}: the block `{}` is not its rendering from the committed results:\n{}\nrendered:\n{r}",
                        b.args,
                        &text[b.content.clone()]
                    )),
                    Err(e) => out.push(format!("{doc}: block `{}`: {e}", b.args)),
                }
            }
        }
        Err(e) => out.push(format!("{doc}: {e}")),
    }
    out
}

/// `text` with every block replaced by its rendering.
pub fn blessed(text: &str) -> Result<String, String> {
    let mut out = String::new();
    let mut from = 0;
    for b in blocks(text)? {
        out += &text[from..b.content.start];
        out += &content(&b)?;
        from = b.content.end;
    }
    out += &text[from..];
    Ok(out)
}

/// A seed-paired reduction in percent of the baseline per seed: "r [lo, hi] %".
fn reduction_cell(point: &[f64], base: &[f64]) -> Result<String, String> {
    let rel: Vec<f64> = point
        .iter()
        .zip(base)
        .map(|(x, u)| 100.0 * (1.0 - x / u))
        .collect();
    let st = Stat::of_any(&rel);
    let [lo, hi] = st.interval().ok_or("no interval")?;
    Ok(format!("{:.1} % [{lo:.1}, {hi:.1}]", st.mean))
}

fn axis_pair(args: &[&str]) -> Result<String, String> {
    let (kv, words) = keyed(args);
    let metric = *words.first().ok_or("axis-pair names its metric")?;
    let (axis, pair) = kv.first().ok_or("axis-pair needs AXIS=A|B")?;
    let (a, b) = pair.split_once('|').ok_or("axis-pair needs AXIS=A|B")?;
    let k = GROWTH_DISPLAY_SCALE;
    let signed = |x: f64| format(&Value::from(x * k), "+−.3");
    let mut s = format!(
        "| traffic | point | reduction, {a} | reduction, {b} | {b} − {a} (10⁻⁶/passage), paired | decay 500–2000 Hz (dB/m), {a} / {b} | pinned–pinned (Hz), {a} / {b} |\n|---|---|---|---|---|---|---|\n"
    );
    for (label, dir) in &kv[1..] {
        let results = read_json(&study_file(dir))?;
        let axes: Vec<&str> = results["axes"]
            .as_array()
            .map(|x| x.iter().filter_map(Value::as_str).collect())
            .unwrap_or_default();
        let at = axes
            .iter()
            .position(|x| x == axis)
            .ok_or_else(|| format!("{dir} has no axis {axis}"))?;
        let rows = results["rows"].as_array().ok_or("no rows")?;
        let others = |r: &Value| -> Vec<Value> {
            let v = r["values"].as_array().cloned().unwrap_or_default();
            v.into_iter()
                .enumerate()
                .filter(|(i, _)| *i != at)
                .map(|(_, x)| x)
                .collect()
        };
        let real = |r: &&Value| r["baseline"] != Value::Bool(true);
        for ra in rows.iter().filter(real).filter(|r| r["values"][at] == *a) {
            let rb = rows
                .iter()
                .filter(real)
                .find(|r| r["values"][at] == *b && others(r) == others(ra))
                .ok_or_else(|| format!("{dir}: no {axis} = {b} beside point {}", ra["point"]))?;
            let seeds = |r: &Value| -> Result<Vec<f64>, String> {
                Ok(by_seed(study_cell(&results, r, metric)?))
            };
            let base = |r: &Value| -> Result<Vec<f64>, String> {
                let i = r["baseline_point"].as_u64().ok_or("no baseline")? as usize;
                seeds(&rows[i])
            };
            let (xa, xb) = (seeds(ra)?, seeds(rb)?);
            let diff: Vec<f64> = xb.iter().zip(&xa).map(|(y, x)| y - x).collect();
            let d = Stat::of_any(&diff);
            let [lo, hi] = d.interval().ok_or("no interval")?;
            let fact = |r: &Value, key: &str, p: usize| {
                r["track"][key]
                    .as_f64()
                    .map_or("–".to_string(), |x| format!("{x:.p$}"))
            };
            let name: Vec<String> = others(ra).iter().map(plain).collect();
            s += &format!(
                "| {label} | {} | {} | {} | {} [{}, {}]{} | {} / {} | {} / {} |\n",
                name.join(", "),
                reduction_cell(&xa, &base(ra)?)?,
                reduction_cell(&xb, &base(rb)?)?,
                signed(d.mean)?,
                signed(lo)?,
                signed(hi)?,
                if d.called() { ", called" } else { "" },
                fact(ra, "decay_rate_500_2000_db_per_m", 2),
                fact(rb, "decay_rate_500_2000_db_per_m", 2),
                fact(ra, "pinned_pinned_hz", 0),
                fact(rb, "pinned_pinned_hz", 0),
            );
        }
    }
    Ok(s)
}

/// The robust cell of `metric` in `row` of a robust study.
fn robust_cell<'a>(results: &'a Value, row: &'a Value, metric: &str) -> Result<&'a Value, String> {
    let i = results["columns"]
        .as_array()
        .and_then(|c| c.iter().position(|c| c[0] == metric))
        .ok_or_else(|| format!("no metric {metric}"))?;
    let cell = &row["robust"][i];
    if cell.is_null() {
        return Err(format!("point {} has no robust {metric}", row["point"]));
    }
    Ok(cell)
}

/// The design of `g` with the lowest mean of `values(row)` (a lower-is-better metric).
fn lowest<'a>(
    g: &Group<'a>,
    values: impl Fn(&Value) -> Result<Vec<f64>, String>,
) -> Result<(&'a Value, &'a Value), String> {
    let mut best: Option<((&Value, &Value), f64)> = None;
    for &(x, r) in &g.points {
        let m = Stat::of_any(&values(r)?).mean;
        if best.is_none_or(|(_, b)| m < b) {
            best = Some(((x, r), m));
        }
    }
    best.map(|(p, _)| p)
        .ok_or_else(|| "an empty group".to_string())
}

/// "low–high" of a robust cell's conditions (10⁻⁶/passage).
fn spread_cell(cell: &Value) -> String {
    let k = GROWTH_DISPLAY_SCALE;
    match (
        cell["spread"]["low"].as_f64(),
        cell["spread"]["high"].as_f64(),
    ) {
        (Some(lo), Some(hi)) => format!("{:.2}–{:.2}", lo * k, hi * k),
        _ => "–".into(),
    }
}

fn robust_summary(args: &[&str]) -> Result<String, String> {
    let (kv, words) = keyed(args);
    let metric = *words.first().ok_or("robust-summary names its metric")?;
    let mut s = String::from(
        "| traffic, pads | nominal best | its reduction, nominal | robust best | its reduction, robust | nominal best's robust loss | conditions' range, nominal best / robust best (10⁻⁶/passage) |\n|---|---|---|---|---|---|---|\n",
    );
    for (label, dir) in &kv {
        let results = read_json(&study_file(dir))?;
        let rows = results["rows"].as_array().ok_or("no rows")?;
        let unit = first_axis_unit(&results);
        for g in groups(&results) {
            let nominal = |r: &Value| Ok(by_seed(study_cell(&results, r, metric)?));
            let robust = |r: &Value| Ok(by_seed(robust_cell(&results, r, metric)?));
            let base_of = |r: &Value| -> Result<&Value, String> {
                let b = r["baseline_point"].as_u64().ok_or("no baseline")? as usize;
                rows.get(b).ok_or_else(|| "no baseline row".to_string())
            };
            let (xn, rn) = lowest(&g, nominal)?;
            let (xr, rr) = lowest(&g, robust)?;
            let loss: Vec<f64> = robust(rn)?
                .iter()
                .zip(&robust(rr)?)
                .map(|(n, r)| 100.0 * (n / r - 1.0))
                .collect();
            let l = Stat::of_any(&loss);
            let loss_cell = match l.interval() {
                Some([lo, hi]) if xn != xr => format!(
                    "+{:.1} % [{lo:.1}, {hi:.1}]{}",
                    l.mean,
                    if l.called() { ", called" } else { "" }
                ),
                _ => "0 (the same design)".into(),
            };
            s += &format!(
                "| {label}{} | {}{unit} | {} | {}{unit} | {} | {loss_cell} | {} / {} |\n",
                g.suffix(),
                plain(xn),
                reduction_cell(&nominal(rn)?, &nominal(base_of(rn)?)?)?,
                plain(xr),
                reduction_cell(&robust(rr)?, &robust(base_of(rr)?)?)?,
                spread_cell(robust_cell(&results, rn, metric)?),
                spread_cell(robust_cell(&results, rr, metric)?),
            );
        }
    }
    Ok(s)
}

/// A design of a noise study by its damper and tuning: `undamped`, `lumped mass, 1100 Hz`,
/// `continuous beam`.
fn design_name(damper: &Value, tuning: &Value) -> String {
    let d = plain(damper).replace('_', " ");
    match (d.as_str(), tuning.as_f64()) {
        ("none", _) => "undamped".to_string(),
        (_, Some(f)) => format!("{d}, {} Hz", count(f)),
        _ => d,
    }
}

/// The mean of `point`'s values and their paired difference from `base`'s over the seeds
/// both have (finite), as "MEAN | DIFF [LO, HI]" with `p` decimals (the difference "—" for a
/// baseline row, "n/a" with fewer than two pairs); the seeds with a value are counted where
/// some have none.
fn paired_cells(point: &[f64], base: Option<&[f64]>, p: usize) -> Result<String, String> {
    let values: Vec<f64> = point.iter().copied().filter(|x| x.is_finite()).collect();
    let mut mean = if values.is_empty() {
        "not reached".to_string()
    } else {
        format!("{:.p$}", Stat::of_any(&values).mean)
    };
    if values.len() < point.len() {
        mean += &format!(" ({}/{} seeds)", values.len(), point.len());
    }
    let Some(base) = base else {
        return Ok(format!("{mean} | —"));
    };
    let d: Vec<f64> = point
        .iter()
        .zip(base)
        .filter(|(x, y)| x.is_finite() && y.is_finite())
        .map(|(x, y)| x - y)
        .collect();
    if d.len() < 2 {
        return Ok(format!("{mean} | n/a"));
    }
    let st = Stat::of_any(&d);
    let [lo, hi] = st.interval().ok_or("no interval")?;
    let signed = |x: f64| format(&Value::from(x), &format!("+−.{p}"));
    Ok(format!(
        "{mean} | {} [{}, {}]{}",
        signed(st.mean)?,
        signed(lo)?,
        signed(hi)?,
        if st.called() { "" } else { " (n.s.)" }
    ))
}

fn noise_designs(args: &[&str]) -> Result<String, String> {
    let dir = *args.first().ok_or("noise-designs names its study")?;
    let results = read_json(&study_file(dir))?;
    let rows = results["rows"].as_array().ok_or("no rows")?;
    let mut s = String::from(
        "| pads | design | day level at fitting, dB(A) | − undamped, dB, paired | day level after the run, dB(A) | − undamped, dB, paired | days until +3 dB | − undamped, days, paired |\n|---|---|---|---|---|---|---|---|\n",
    );
    for r in rows {
        if r["baseline"] == Value::Bool(true) {
            continue;
        }
        let base_row = r["baseline_point"]
            .as_u64()
            .and_then(|b| rows.iter().find(|x| x["point"].as_u64() == Some(b)))
            .filter(|b| b["point"] != r["point"] && r["values"][1] != "none");
        let mut cells = Vec::new();
        for (metric, p) in [
            ("noise_day_at_fitting_dba", 1),
            ("noise_day_after_dba", 1),
            ("days_to_noise_plus_3_db", 0),
        ] {
            let point = by_seed(study_cell(&results, r, metric)?);
            let base = match base_row {
                Some(b) => Some(by_seed(study_cell(&results, b, metric)?)),
                None => None,
            };
            cells.push(paired_cells(&point, base.as_deref(), p)?);
        }
        s += &format!(
            "| {} | {} | {} |\n",
            plain(&r["values"][0]),
            design_name(&r["values"][1], &r["values"][2]),
            cells.join(" | ")
        );
    }
    Ok(s)
}

fn tradeoff_front(args: &[&str]) -> Result<String, String> {
    let file = *args
        .first()
        .ok_or("tradeoff-front names its tradeoff.json")?;
    let t = read_json(file)?;
    let variables: Vec<String> = t["variables"]
        .as_array()
        .ok_or("no variables")?
        .iter()
        .map(plain)
        .collect();
    let k = if t["objective_unit"] == "1/wheel passage" {
        GROWTH_DISPLAY_SCALE
    } else {
        1.0
    };
    let unit = |u: &Value| {
        if k == 1.0 {
            plain(u)
        } else {
            "10⁻⁶/passage".to_string()
        }
    };
    let mut s = format!(
        "| {} | evaluated by | {} ({}): ε from | {} ({}) |\n|{}---|---|---|\n",
        variables
            .iter()
            .map(|v| format!("`{v}`"))
            .collect::<Vec<_>>()
            .join(" | "),
        plain(&t["metric"]),
        plain(&t["metric_unit"]),
        plain(&t["objective"]),
        unit(&t["objective_unit"]),
        "---|".repeat(variables.len())
    );
    let points = t["points"].as_array().ok_or("no points")?;
    for step in t["front"].as_array().ok_or("no front")? {
        let i = step["point"].as_u64().ok_or("a step names its point")? as usize;
        let p = points.get(i).ok_or("no such point")?;
        let x: Vec<String> = p["variables"]
            .as_array()
            .ok_or("no variables")?
            .iter()
            .map(|v| format!("{:.1}", v.as_f64().unwrap_or(f64::NAN)))
            .collect();
        s += &format!(
            "| {} | {} | {:.2} | {:.3} |\n",
            x.join(" | "),
            plain(&p["source"]),
            step["epsilon"].as_f64().ok_or("no epsilon")?,
            step["objective"].as_f64().ok_or("no objective")? * k
        );
    }
    Ok(s)
}
