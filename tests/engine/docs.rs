//! One truth per number: every figure a document quotes from a committed result is either
//! listed in `docs/figures.json` with the result it comes from, or stands in a generated block
//! rendered from that result ([`blocks`]); this test renders both and finds them in the
//! document. A figure changed by hand in the document, or a result regenerated without its
//! document, fails here, naming both places.
//!
//! A registry entry: `{"doc": "docs/model.md", "text": "… {} (none), {} (lumped mass) …",
//! "values": [VALUE, …]}`; each `{}` of `text` is replaced by its VALUE (the value language of
//! [`eval`]: a JSON path into a result file, a cell of a CSV, a point of a study's results, a
//! statistic of per-seed values through `engine::stat`, with its `format`), white space is
//! folded (the documents wrap lines), and the result must stand in the document.
//!
//! A generated block: `<!-- generated: KIND ARGS -->` … `<!-- end generated -->`, whose
//! content must equal its rendering; `RAILWEAR_BLESS_DOCS=1 cargo test --release --test engine
//! docs::` writes the renderings into the documents.

mod blocks;
mod eval;

use serde_json::Value;

use eval::{root, value};

fn fold(text: &str) -> String {
    text.split_whitespace().collect::<Vec<_>>().join(" ")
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
            Err(why) if why.contains(eval::UNAVAILABLE) => {
                eprintln!("{doc}: not checked: {why}");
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
        let passage = match rendered(e) {
            Ok(p) => p,
            Err(why) if why.contains(eval::UNAVAILABLE) => continue,
            Err(why) => panic!("{doc}: {why}"),
        };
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

/// Every Markdown document: README.md and docs/**/*.md, relative to the crate root.
fn documents() -> Vec<String> {
    let mut docs = vec!["README.md".to_string()];
    let mut dirs = vec![root().join("docs")];
    while let Some(dir) = dirs.pop() {
        for entry in std::fs::read_dir(&dir).expect("docs").flatten() {
            let p = entry.path();
            if p.is_dir() {
                dirs.push(p);
            } else if p.extension().is_some_and(|e| e == "md") {
                let rel = p.strip_prefix(root()).expect("below the root");
                docs.push(rel.to_string_lossy().into_owned());
            }
        }
    }
    docs.sort();
    docs
}

#[test]
fn every_generated_block_is_its_rendering() {
    let bless = std::env::var_os("RAILWEAR_BLESS_DOCS").is_some();
    let mut problems = Vec::new();
    let mut count = 0;
    for doc in documents() {
        let text = read_doc(&doc);
        count += blocks::blocks(&text).map_or(0, |b| b.len());
        if bless {
            let new = blocks::blessed(&text).unwrap_or_else(|e| panic!("{doc}: {e}"));
            if new != text {
                std::fs::write(root().join(&doc), new).expect("write the document");
            }
        } else {
            problems.extend(blocks::stale(&doc, &text));
        }
    }
    assert!(
        count >= 5,
        "the documents carry their generated blocks ({count})"
    );
    assert!(problems.is_empty(), "{}", problems.join("\n\n"));
}

#[test]
fn a_block_changed_by_hand_is_found() {
    // Each block with one digit changed (in memory) is reported; the untouched one is not.
    let mut checked = 0;
    for doc in documents() {
        let text = read_doc(&doc);
        let before = blocks::stale(&doc, &text).len();
        for b in blocks::blocks(&text).expect("blocks") {
            let content = &text[b.content.clone()];
            let Some(pos) = content.find(|c: char| c.is_ascii_digit()) else {
                continue;
            };
            let at = b.content.start + pos;
            let d = text.as_bytes()[at];
            let new = if d == b'9' { '0' } else { (d + 1) as char };
            let mut edited = text.clone();
            edited.replace_range(at..=at, &new.to_string());
            assert_eq!(
                blocks::stale(&doc, &edited).len(),
                before + 1,
                "{doc}: a hand edit of the block `{}` went unnoticed",
                b.args
            );
            checked += 1;
        }
    }
    assert!(checked >= 5, "{checked} blocks checked");
}

/// Every study document names what its results were made with: a `setup` block, rendered
/// from the results' own provenance.json (traffic, model choices, passages, seeds, commit).
#[test]
fn every_study_doc_names_its_setup() {
    for doc in documents() {
        if !doc.starts_with("docs/studies/") || doc.matches('/').count() != 2 {
            continue;
        }
        let text = read_doc(&doc);
        let setups = blocks::blocks(&text)
            .expect("blocks")
            .iter()
            .filter(|b| b.args.starts_with("setup "))
            .count();
        assert!(setups >= 1, "{doc} has no `setup` block");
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
    let mut stale = Vec::new();
    for doc in documents() {
        let text = read_doc(&doc);
        for (i, _) in text.match_indices(".rs") {
            let start = text[..i]
                .rfind(|c: char| !(c.is_ascii_alphanumeric() || c == '_' || c == '/'))
                .map_or(0, |s| s + 1);
            let path = &text[start..i + 3];
            if (path.starts_with("src/") || path.starts_with("tests/"))
                && !root().join(path).exists()
            {
                stale.push(format!("{doc}: {path}"));
            }
        }
    }
    assert!(
        stale.is_empty(),
        "named files that do not exist:\n{}",
        stale.join("\n")
    );
}
