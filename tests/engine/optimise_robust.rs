//! A robust optimisation through the real binary: its objective is each seed's statistic over
//! the site's conditions, the same numbers bit for bit as a robust study of the points it
//! evaluated.

use serde_json::{Value, json};

fn run(command: &str, spec: &Value, file: &str) -> Value {
    let dir = tempfile::tempdir().expect("temp dir");
    let path = dir.path().join("spec.json");
    std::fs::write(&path, spec.to_string()).expect("spec written");
    let out = dir.path().join("out");
    let done = std::process::Command::new(env!("CARGO_BIN_EXE_railwear"))
        .args([command, path.to_str().expect("utf-8"), "--quiet", "--out"])
        .arg(&out)
        .output()
        .expect("binary runs");
    assert!(
        done.status.success(),
        "railwear {command}: {}",
        String::from_utf8_lossy(&done.stderr)
    );
    serde_json::from_str(&std::fs::read_to_string(out.join(file)).expect("output")).expect("parses")
}

#[test]
fn a_robust_optimisation_reads_the_statistic_over_the_conditions_as_a_study_does() {
    let base = json!({
        "track": { "damper": "lumped_mass", "clip_length_m": 0 },
        "traffic": [{ "train": "freight", "share": 1 }],
        "iterations": 1,
        "passes_per_iteration": 1000
    });
    let robust = json!({
        "temperatures": [{ "temperature_c": 0, "weight": 1 }],
        "tolerances": { "absorber_mass": { "uniform": { "plus_minus": 0.2 } } },
        "samples": 1,
        "statistic": "worst"
    });
    let o = run(
        "optimise",
        &json!({
            "base": base, "robust": robust,
            "variables": [{ "path": "track.tuning_hz", "min": 700, "max": 1100 }],
            "objective": { "metric": "peak_corrugation_growth_per_pass" },
            "seeds": [5], "budget": 2, "algorithm": "nelder_mead"
        }),
        "optimisation.json",
    );
    let evaluations = o["evaluations"].as_array().expect("evaluations");
    assert_eq!(evaluations.len(), 2);
    let tunings: Vec<Value> = evaluations
        .iter()
        .map(|e| e["variables"][0].clone())
        .collect();
    let s = run(
        "study",
        &json!({
            "base": base, "robust": robust, "seeds": [5],
            "axes": [{ "path": "track.tuning_hz", "values": tunings }],
            "baseline": { "point": 0 }
        }),
        "results.json",
    );
    let c = s["columns"]
        .as_array()
        .expect("columns")
        .iter()
        .position(|c| c[0] == "peak_corrugation_growth_per_pass")
        .expect("column");
    let rows = s["rows"].as_array().expect("rows");
    for (e, row) in evaluations.iter().zip(rows) {
        assert_eq!(e["objective_per_seed"], row["robust"][c]["by_seed"], "{e}");
        assert_ne!(
            e["objective_per_seed"], row["metrics"][c]["by_seed"],
            "a cold, off-mass absorber is not the nominal one"
        );
    }
}
