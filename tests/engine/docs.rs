//! One truth per number: every figure a document quotes from a committed result is listed in
//! `docs/figures.json` with the result it comes from, and this test renders each quoted
//! passage from that source and finds it in the document. A figure changed by hand in the
//! document, or a result regenerated without its document, fails here, naming both places.
//!
//! An entry: `{"doc": "docs/model.md", "text": "… {} (none), {} (lumped mass) …", "values":
//! [VALUE, …]}`; each `{}` of `text` is replaced by its VALUE, white space is folded (the
//! documents wrap lines), and the result must stand in the document. A VALUE is
//! `{"file": F, "path": P, "format": FMT}` (a JSON result: P is `key.key[field=value,…].key`
//! or a list index; FMT `int` rounds, `.N` gives N decimals, `%.N` is 100× with N decimals,
//! `text` takes a string as it is, default the shortest form of the number; a leading `−`
//! writes a negative number with the typographic minus) or
//! `{"file": F, "find": [A, B]}` (a generated text file such as REPORT.md: the text between
//! the first A and the B after it).

use std::path::PathBuf;

use serde_json::Value;

fn root() -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR"))
}

fn fold(text: &str) -> String {
    text.split_whitespace().collect::<Vec<_>>().join(" ")
}

/// The element of `v` at `path` (see the module docs).
fn at<'a>(v: &'a Value, path: &str) -> Result<&'a Value, String> {
    let mut cur = v;
    for seg in path.split('.') {
        let (key, select) = match seg.split_once('[') {
            Some((k, rest)) => (k, Some(rest.trim_end_matches(']'))),
            None => (seg, None),
        };
        if !key.is_empty() {
            cur = match key.parse::<usize>() {
                Ok(i) => cur.get(i),
                Err(_) => cur.get(key),
            }
            .ok_or_else(|| format!("no {key:?} in {path}"))?;
        }
        if let Some(select) = select {
            let wanted: Vec<(&str, &str)> = select
                .split(',')
                .filter_map(|kv| kv.split_once('='))
                .collect();
            cur = cur
                .as_array()
                .and_then(|items| {
                    items.iter().find(|item| {
                        wanted.iter().all(|(k, want)| match &item[*k] {
                            Value::String(s) => s == want,
                            other => serde_json::from_str::<Value>(want).is_ok_and(|w| &w == other),
                        })
                    })
                })
                .ok_or_else(|| format!("no element [{select}] in {path}"))?;
        }
    }
    Ok(cur)
}

fn formatted(v: &Value, format: &str) -> Result<String, String> {
    if format == "text" {
        return v.as_str().map(str::to_string).ok_or("not a string".into());
    }
    // A leading "−" asks for the typographic minus sign of the documents' tables.
    if let Some(rest) = format.strip_prefix('−') {
        return formatted(v, rest).map(|s| match s.strip_prefix('-') {
            Some(abs) => format!("−{abs}"),
            None => s,
        });
    }
    let x = v.as_f64().ok_or_else(|| format!("not a number: {v}"))?;
    Ok(match format {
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
    })
}

/// The value of one VALUE of an entry.
fn value(spec: &Value) -> Result<String, String> {
    let file = spec["file"].as_str().ok_or("a value names its file")?;
    let text = std::fs::read_to_string(root().join(file)).map_err(|e| format!("{file}: {e}"))?;
    if let Some(find) = spec["find"].as_array() {
        let (a, b) = match (
            find.first().and_then(Value::as_str),
            find.get(1).and_then(Value::as_str),
        ) {
            (Some(a), Some(b)) => (a, b),
            _ => return Err(format!("{file}: find takes two strings")),
        };
        let start = text.find(a).ok_or_else(|| format!("{file}: no {a:?}"))? + a.len();
        let len = text[start..]
            .find(b)
            .ok_or_else(|| format!("{file}: no {b:?} after {a:?}"))?;
        return Ok(text[start..start + len].to_string());
    }
    let json: Value = serde_json::from_str(&text).map_err(|e| format!("{file}: {e}"))?;
    let path = spec["path"]
        .as_str()
        .ok_or("a value has a path or a find")?;
    let v = at(&json, path).map_err(|e| format!("{file}: {e}"))?;
    formatted(v, spec["format"].as_str().unwrap_or("")).map_err(|e| format!("{file} {path}: {e}"))
}

/// The passage of `entry` rendered from its sources.
fn rendered(entry: &Value) -> Result<String, String> {
    let text = entry["text"].as_str().ok_or("an entry has a text")?;
    let values = entry["values"].as_array().ok_or("an entry has values")?;
    let parts: Vec<&str> = text.split("{}").collect();
    if parts.len() != values.len() + 1 {
        return Err(format!(
            "{} placeholders, {} values: {text}",
            parts.len() - 1,
            values.len()
        ));
    }
    let mut out = parts[0].to_string();
    for (v, rest) in values.iter().zip(&parts[1..]) {
        out += &value(v)?;
        out += rest;
    }
    Ok(fold(&out))
}

/// Every entry whose rendered passage is missing from its document: (doc, passage).
fn missing(entries: &[Value], read: impl Fn(&str) -> String) -> Vec<String> {
    let mut out = Vec::new();
    for e in entries {
        let doc = e["doc"].as_str().unwrap_or("?");
        match rendered(e) {
            Ok(passage) => {
                if !fold(&read(doc)).contains(&passage) {
                    out.push(format!("{doc} does not say (from its sources): {passage}"));
                }
            }
            Err(why) => out.push(format!("{doc}: {why}")),
        }
    }
    out
}

fn entries() -> Vec<Value> {
    let text =
        std::fs::read_to_string(root().join("docs/figures.json")).expect("docs/figures.json");
    let v: Value = serde_json::from_str(&text).expect("docs/figures.json parses");
    v.as_array().expect("a list of entries").clone()
}

fn read_doc(doc: &str) -> String {
    std::fs::read_to_string(root().join(doc)).unwrap_or_else(|e| panic!("{doc}: {e}"))
}

#[test]
fn every_quoted_figure_is_its_sources() {
    let entries = entries();
    assert!(entries.len() >= 4, "the registry lists the quoted figures");
    let problems = missing(&entries, read_doc);
    assert!(problems.is_empty(), "{}", problems.join("\n"));
}

#[test]
fn a_figure_changed_by_hand_is_found() {
    // Each registered passage, with one digit of its first figure changed in the document
    // (in memory), is reported; the untouched document is not.
    let entries = entries();
    for e in &entries {
        let doc = e["doc"].as_str().expect("doc");
        let passage = rendered(e).expect("renders");
        let first = value(&e["values"][0]).expect("value");
        let Some(pos) = first.find(|c: char| c.is_ascii_digit()) else {
            continue;
        };
        let mut changed = first.clone();
        let d = changed.as_bytes()[pos];
        let new = if d == b'9' { '0' } else { (d + 1) as char };
        changed.replace_range(pos..=pos, &new.to_string());
        let edited_passage = passage.replacen(&first, &changed, 1);
        assert_ne!(edited_passage, passage);
        let original = fold(&read_doc(doc));
        let edited = original.replacen(&passage, &edited_passage, 1);
        let found = missing(std::slice::from_ref(e), |_| edited.clone());
        assert_eq!(
            found.len(),
            1,
            "{doc}: a hand edit of {first} went unnoticed"
        );
        assert!(missing(std::slice::from_ref(e), |_| original.clone()).is_empty());
    }
}

/// Every JSON block a document introduces as an example file (the block right after a line
/// that names `examples/….json` and ends with a colon or the name itself) is that file.
#[test]
fn every_example_block_is_its_file() {
    let mut checked = 0;
    for doc in ["docs/optimise.md", "docs/studies.md", "README.md"] {
        let text = read_doc(doc);
        let lines: Vec<&str> = text.lines().collect();
        for (i, line) in lines.iter().enumerate() {
            if lines.get(i + 2).is_none_or(|l| l.trim() != "```json") || !lines[i + 1].is_empty() {
                continue;
            }
            let Some(start) = line.rfind("`examples/") else {
                continue;
            };
            let name = &line[start + 1..];
            let Some(end) = name.find('`') else { continue };
            let name = &name[..end];
            if !name.ends_with(".json") {
                continue;
            }
            let block: Vec<&str> = lines[i + 3..]
                .iter()
                .take_while(|l| l.trim() != "```")
                .copied()
                .collect();
            let shown: Value = serde_json::from_str(&block.join("\n"))
                .unwrap_or_else(|e| panic!("{doc}:{}: the example is not JSON: {e}", i + 3));
            let file: Value =
                serde_json::from_str(&read_doc(name)).unwrap_or_else(|e| panic!("{name}: {e}"));
            assert_eq!(shown, file, "{doc}:{} shows {name} other than it is", i + 3);
            checked += 1;
        }
    }
    assert!(checked >= 1, "no example block found");
}

/// Every source or test file a document names (`src/….rs`, `tests/….rs`) exists.
#[test]
fn every_named_source_file_exists() {
    let mut docs = vec![root().join("README.md")];
    let mut dirs = vec![root().join("docs")];
    while let Some(dir) = dirs.pop() {
        for entry in std::fs::read_dir(&dir).expect("docs").flatten() {
            let p = entry.path();
            if p.is_dir() {
                dirs.push(p);
            } else if p.extension().is_some_and(|e| e == "md") {
                docs.push(p);
            }
        }
    }
    let mut stale = Vec::new();
    for doc in docs {
        let text = std::fs::read_to_string(&doc).expect("doc");
        for (i, _) in text.match_indices(".rs") {
            let start = text[..i]
                .rfind(|c: char| !(c.is_ascii_alphanumeric() || c == '_' || c == '/'))
                .map_or(0, |s| s + 1);
            let path = &text[start..i + 3];
            if (path.starts_with("src/") || path.starts_with("tests/"))
                && !root().join(path).exists()
            {
                stale.push(format!("{}: {path}", doc.display()));
            }
        }
    }
    assert!(
        stale.is_empty(),
        "named files that do not exist:\n{}",
        stale.join("\n")
    );
}
