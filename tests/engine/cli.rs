//! The command line, driven through the real binary.

use std::process::Command;

/// Runs the real binary with `args` (shared with the other command tests).
pub(crate) fn railwear(args: &[&str]) -> std::process::Output {
    Command::new(env!("CARGO_BIN_EXE_railwear"))
        .args(args)
        .output()
        .expect("binary runs")
}

/// The JSON a successful run printed (shared with the other command tests).
pub(crate) fn json(out: &std::process::Output) -> serde_json::Value {
    assert!(
        out.status.success(),
        "stderr: {}",
        String::from_utf8_lossy(&out.stderr)
    );
    serde_json::from_slice(&out.stdout).expect("JSON on stdout")
}

#[test]
fn receptance_json_has_the_documented_shape() {
    let out = railwear(&["receptance", "--points", "20", "--to", "2000"]);
    let v = json(&out);
    assert_eq!(v["method"], "direct");
    assert_eq!(v["frequency_hz"].as_array().map(Vec::len), Some(20));
    assert_eq!(v["above_sleeper"]["x_m"], 15.0);
    assert!((v["mid_span"]["x_m"].as_f64().unwrap_or(0.0) - 15.3).abs() < 1e-9);
    let pp = v["pinned_pinned_hz"].as_f64().unwrap_or(0.0);
    assert!((1090.0..1120.0).contains(&pp), "{pp}");
    assert_eq!(v["modes"], 0);
    let modal = json(&railwear(&[
        "receptance",
        "--method",
        "modal",
        "--points",
        "5",
    ]));
    assert!(modal["modes"].as_u64().unwrap_or(0) > 100);
    let csv = railwear(&["receptance", "--points", "3", "--format", "csv"]);
    assert!(csv.status.success());
    assert_eq!(String::from_utf8_lossy(&csv.stdout).lines().count(), 4);
}

#[test]
fn bad_options_give_one_line_and_status_2() {
    for args in [
        &["receptance", "--pads", "medium"][..],
        &["receptance", "--damper", "springs"],
        &["receptance", "--from", "500", "--to", "100"],
        &["receptance", "--points", "0"],
        &["receptance", "--points", "-3"],
        &["forces", "--train", "tgv"],
        &["run", "/nonexistent/job.json"],
    ] {
        let out = railwear(args);
        assert_eq!(out.status.code(), Some(2), "{args:?}");
        let err = String::from_utf8_lossy(&out.stderr);
        assert_eq!(err.trim_end().lines().count(), 1, "{args:?}: {err}");
    }
    let err =
        String::from_utf8_lossy(&railwear(&["receptance", "--pads", "medium"]).stderr).to_string();
    assert!(err.contains("soft") && err.contains("stiff"), "{err}");
}

#[test]
fn decay_json_and_csv_have_the_documented_shape() {
    let v = json(&railwear(&[
        "decay",
        "--pads",
        "stiff",
        "--damper",
        "two_frequency",
    ]));
    assert_eq!(v["damper"], "two_frequency");
    // The default rail damping of a decay rate is the constant loss factor (docs/decay.md).
    assert_eq!(v["method"], "hysteretic");
    assert_eq!(v["rail_loss_factor"], 0.02);
    assert_eq!(v["bays"], 100);
    assert_eq!(v["track_length_m"], 60.0);
    let centres = v["band_centre_hz"].as_array().expect("centres");
    assert_eq!(centres.len(), 18);
    assert_eq!(centres[0], 100.0);
    assert_eq!(centres[17], 5000.0);
    let rates = v["decay_rate_db_per_m"].as_array().expect("rates");
    assert_eq!(rates.len(), 18);
    assert!(rates.iter().all(|r| r.as_f64().is_some_and(|r| r > 0.0)));
    // The harmonic mean over the 500–2000 Hz bands (nominal centres 500 … 2000: indices 7 to
    // 13) recomputed from the printed rates, to rounding; never above the arithmetic mean.
    let r: Vec<f64> = rates.iter().filter_map(|r| r.as_f64()).collect();
    let harmonic = 7.0 / r[7..=13].iter().map(|d| 1.0 / d).sum::<f64>();
    let printed = v["harmonic_mean_500_2000_db_per_m"]
        .as_f64()
        .expect("harmonic");
    assert!(
        (printed - harmonic).abs() < 1e-9 * harmonic,
        "{printed} {harmonic}"
    );
    assert!(printed <= v["mean_500_2000_db_per_m"].as_f64().expect("mean"));
    // The beam model's limit: the Timoshenko cut-on of UIC60 (≈ 5.1 kHz) is above the
    // 5 kHz foot-flapping default, so the limit is 5000 Hz and only the 5 kHz band (upper edge
    // 5623 Hz) reaches beyond it.
    assert_eq!(v["validity_limit_hz"], 5000.0);
    let beyond: Vec<bool> = v["beyond_validity"]
        .as_array()
        .expect("marks")
        .iter()
        .map(|b| b.as_bool().expect("bool"))
        .collect();
    assert_eq!(beyond.len(), 18);
    assert!(beyond[17] && beyond[..17].iter().all(|b| !b), "{beyond:?}");
    let h = json(&railwear(&[
        "decay",
        "--rail-damping",
        "hysteretic",
        "--loss-factor",
        "0.03",
        "--bays",
        "80",
    ]));
    assert_eq!(h["method"], "hysteretic");
    assert_eq!(h["rail_loss_factor"], 0.03);
    assert!(h["rail_loss_reference_hz"].is_null());
    assert_eq!(h["bays"], 80);
    // The EN 15461 grid: all 29 positions within reach of a 140-bay track, 27 of the default
    // 100 bays (the 54- and 66-bay ones lie beyond its 29.7 m).
    let en = json(&railwear(&[
        "decay",
        "--positions",
        "en15461",
        "--bays",
        "140",
    ]));
    assert_eq!(en["positions"], "en15461");
    assert_eq!(en["positions_used"], 29);
    let en = json(&railwear(&["decay", "--positions", "en15461"]));
    assert_eq!(en["positions_used"], 27);
    assert_eq!(v["positions"], "dense");
    let csv = railwear(&["decay", "--damper", "lumped_mass", "--format", "csv"]);
    assert!(csv.status.success());
    let text = String::from_utf8_lossy(&csv.stdout).to_string();
    assert_eq!(text.lines().count(), 19);
    assert_eq!(
        text.lines().next(),
        Some("band_centre_hz,decay_rate_db_per_m,beyond_validity")
    );
    assert!(text.lines().last().is_some_and(|l| l.ends_with(",true")));
    assert!(text.lines().nth(17).is_some_and(|l| l.ends_with(",false")));
    // The absorber's clip: the report names it (0.3 m by default); `--clip-length-m 0` is the
    // point absorber, whose 1250 Hz band collapses (docs/model.md §2.2).
    let clipped = json(&railwear(&["decay", "--damper", "lumped_mass"]));
    let point = json(&railwear(&[
        "decay",
        "--damper",
        "lumped_mass",
        "--clip-length-m",
        "0",
    ]));
    assert_eq!(clipped["clip_length_m"], 0.3);
    assert_eq!(point["clip_length_m"], 0.0);
    let at_1250 = |d: &serde_json::Value| d["decay_rate_db_per_m"][11].as_f64().expect("rate");
    assert_eq!(clipped["band_centre_hz"][11], 1250.0);
    assert!(
        at_1250(&point) < 2.0 && at_1250(&clipped) > 5.0,
        "{} {}",
        at_1250(&point),
        at_1250(&clipped)
    );
}

#[test]
fn bad_decay_options_name_the_field_and_range() {
    for (args, needle) in [
        (&["decay", "--damper", "springs"][..], "two_frequency"),
        (
            &[
                "decay",
                "--damper",
                "two_frequency",
                "--tunings-hz",
                "500,6000",
            ],
            "--tunings-hz",
        ),
        (
            &["decay", "--damper", "lumped_mass", "--tuning-hz", "50"],
            "100",
        ),
        (&["decay", "--tunings-hz", "500,1000"], "--tunings-hz"),
        (&["decay", "--bays", "50"], "80 to 400"),
        (&["decay", "--bays", "-1"], "--bays"),
        (
            &[
                "decay",
                "--rail-damping",
                "hysteretic",
                "--loss-factor",
                "2",
            ],
            "--loss-factor",
        ),
        (
            &["decay", "--damper", "lumped_mass", "--clip-length-m", "0.7"],
            "--clip-length-m must be from 0 to the sleeper spacing, 0.6 m",
        ),
        (&["decay", "--clip-length-m", "-0.1"], "--clip-length-m"),
    ] {
        let out = railwear(args);
        assert_eq!(out.status.code(), Some(2), "{args:?}");
        let err = String::from_utf8_lossy(&out.stderr);
        assert_eq!(err.trim_end().lines().count(), 1, "{args:?}: {err}");
        assert!(err.contains(needle), "{args:?}: {err}");
    }
}

#[test]
fn two_frequency_dampers_run_forces_and_growth() {
    // The two-frequency design goes through the modal basis, the moving-load interaction and
    // the wear step like the others: one growth iteration of a job, its forces and growth.
    // (One process: its modal basis is the costliest of the designs, ≈ 10 CPU-s.)
    let dir = std::env::temp_dir().join(format!("railwear-cli-tf-{}", std::process::id()));
    std::fs::create_dir_all(&dir).expect("tmp");
    let job = dir.join("job.json");
    std::fs::write(
        &job,
        r#"{"track": {"damper": "two_frequency", "two_frequency": {"tunings_hz": [500, 1000]}},
            "iterations": 1, "traffic": [{"train": "freight", "share": 1.0}]}"#,
    )
    .expect("write job");
    let out = json(&railwear(&["run", job.to_str().expect("utf8"), "--quiet"]));
    assert_eq!(out["spec"]["track"]["damper"], "two_frequency");
    let levels = out["iterations"][0]["trains"][0]["force_level_db"]["leading"]
        .as_array()
        .expect("levels");
    assert_eq!(levels.len(), 20);
    assert!(
        levels
            .iter()
            .all(|l| l.as_f64().is_some_and(f64::is_finite))
    );
    let growth = out["iterations"][0]["growth_rate_per_pass"]
        .as_array()
        .expect("growth");
    assert_eq!(growth.len(), 20);
    assert!(
        growth
            .iter()
            .all(|g| g.as_f64().is_some_and(f64::is_finite))
    );
    let _ = std::fs::remove_dir_all(&dir);
}

#[test]
fn forces_json_and_history() {
    let dir = std::env::temp_dir().join(format!("railwear-cli-{}", std::process::id()));
    std::fs::create_dir_all(&dir).expect("tmp");
    let history = dir.join("h.csv");
    let out = railwear(&[
        "forces",
        "--train",
        "ice",
        "--history",
        history.to_str().expect("utf8"),
    ]);
    let v = json(&out);
    assert_eq!(v["train"], "ice");
    assert_eq!(v["static_load_n"], 60000.0);
    assert_eq!(
        v["force_level_db"]["leading"].as_array().map(Vec::len),
        Some(20)
    );
    assert_eq!(v["band_centre_m"][0], 0.25);
    let lines = std::fs::read_to_string(&history)
        .expect("history")
        .lines()
        .count();
    assert_eq!(lines as u64, v["steps"].as_u64().unwrap_or(0) + 2);
    let _ = std::fs::remove_dir_all(&dir);
}

#[test]
fn spec_example_runs_and_a_bad_spec_names_its_field() {
    let example = railwear(&["spec", "--example"]);
    let spec: serde_json::Value = json(&example);
    assert_eq!(spec["iterations"], 10);
    let dir = std::env::temp_dir().join(format!("railwear-spec-{}", std::process::id()));
    std::fs::create_dir_all(&dir).expect("tmp");
    let job = dir.join("job.json");
    std::fs::write(&job, r#"{"iterations": 2, "passes_per_iteration": 1e4, "traffic": [{"train": "freight", "share": 1}]}"#)
        .expect("write");
    let out_file = dir.join("result.json");
    let out = railwear(&[
        "run",
        job.to_str().expect("utf8"),
        "--quiet",
        "--out",
        out_file.to_str().expect("utf8"),
    ]);
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    let result: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(&out_file).expect("result")).expect("json");
    assert_eq!(result["iterations"].as_array().map(Vec::len), Some(2));
    assert_eq!(result["iterations"][1]["cumulative_passes"], 20000.0);
    assert_eq!(result["spec"]["traffic"][0]["share"], 1.0);
    // Determinism through the binary: a second run writes the same bytes.
    let again = dir.join("again.json");
    let out = railwear(&[
        "run",
        job.to_str().expect("utf8"),
        "--quiet",
        "--out",
        again.to_str().expect("utf8"),
    ]);
    assert!(out.status.success());
    assert_eq!(
        std::fs::read(&out_file).expect("a"),
        std::fs::read(&again).expect("b")
    );
    std::fs::write(&job, r#"{"traffic": [{"train": "freight", "share": 0.4}]}"#).expect("write");
    let bad = railwear(&["run", job.to_str().expect("utf8")]);
    assert_eq!(bad.status.code(), Some(2));
    assert!(
        String::from_utf8_lossy(&bad.stderr).contains("traffic"),
        "{}",
        String::from_utf8_lossy(&bad.stderr)
    );
    let _ = std::fs::remove_dir_all(&dir);
}

/// `railwear contact`: both models per corrugation band in JSON (the diagnostic of
/// docs/model.md §7.5), one wavelength in the table, and bad options named with their range.
#[test]
fn contact_diagnostic_reports_both_models_and_names_bad_options() {
    let report = json(&railwear(&["contact", "--format", "json"]));
    let rows = report["rows"].as_array().expect("rows");
    let wavelengths: Vec<f64> = rows
        .iter()
        .map(|r| r["wavelength_m"].as_f64().expect("λ"))
        .collect();
    assert_eq!(wavelengths, [0.063, 0.05, 0.04, 0.0315, 0.025, 0.02, 0.016]);
    for r in rows {
        for model in ["quasi_steady", "non_steady"] {
            let gain = r[model]["gain"].as_f64().expect("gain");
            let phase = r[model]["phase_deg"].as_f64().expect("phase");
            assert!(gain > 0.0 && gain < 5.0 && phase.abs() <= 180.0, "{r}");
        }
    }
    // The two models differ at corrugation wavelengths (docs/model.md §7.5: 1.1–2.9× in gain).
    let at_16mm = &rows[6];
    let ratio = at_16mm["quasi_steady"]["gain"].as_f64().unwrap()
        / at_16mm["non_steady"]["gain"].as_f64().unwrap();
    assert!(ratio > 2.0, "{ratio}");
    assert!((report["steady_gain"].as_f64().unwrap() - 0.553).abs() < 0.001);

    let table = railwear(&["contact", "--wavelength-m", "0.025"]);
    assert!(table.status.success());
    let text = String::from_utf8_lossy(&table.stdout);
    assert_eq!(text.lines().count(), 3, "{text}");
    assert!(text.contains("0.025"), "{text}");

    for (args, needle) in [
        (
            &["contact", "--wavelength-m", "-1"][..],
            "--wavelength-m must be from 0.003 to 1",
        ),
        (&["contact", "--mean-load-n", "0"], "--mean-load-n"),
        (
            &["contact", "--reference-length-m", "0.001"],
            "--reference-length-m",
        ),
        (&["contact", "--element-m", "0.01"], "--element-m"),
        (
            &["contact", "--offsets", "0"],
            "--offsets must be from 1 to 128",
        ),
        (
            &["contact", "--load-fluctuation", "0.5"],
            "--load-fluctuation must be from 0.001 to 0.2",
        ),
        (&["contact", "--element-3d-m", "0.01"], "--element-3d-m"),
    ] {
        let out = railwear(args);
        assert_eq!(out.status.code(), Some(2), "{args:?}");
        let err = String::from_utf8_lossy(&out.stderr);
        assert_eq!(err.trim_end().lines().count(), 1, "{args:?}: {err}");
        assert!(err.contains(needle), "{args:?}: {err}");
    }
}

/// `railwear contact --spec job.json --train N`: the job's contact parameters and the train's
/// speed, static wheel load and radius, the same answer as the options giving them; the
/// 3D and linear-3D columns when asked for; a train out of range named with its range.
#[test]
fn contact_takes_a_job_spec() {
    let dir = std::env::temp_dir().join(format!("railwear-contact-spec-{}", std::process::id()));
    std::fs::create_dir_all(&dir).expect("dir");
    let spec = dir.join("job.json");
    std::fs::write(
        &spec,
        r#"{"wear": {"creepage": 0.002, "non_steady_element_m": 0.00025}}"#,
    )
    .expect("spec");
    let path = spec.to_str().expect("utf-8 path");
    let from_spec = json(&railwear(&[
        "contact",
        "--spec",
        path,
        "--train",
        "0",
        "--wavelength-m",
        "0.04",
        "--format",
        "json",
    ]));
    let scenario = railwear::engine::spec::parse_spec("{}")
        .and_then(|s| s.validate())
        .expect("the default job");
    let train = &scenario.trains[0].train;
    let number = |v: f64| serde_json::Value::from(v).to_string();
    let (speed, load, radius) = (
        number(train.speed_m_s),
        number(train.static_load_n),
        number(train.wheel_radius_m),
    );
    // The same contact through the options: creepage has no option, so compare the fields the
    // options set and the creepage's effect (Carter's stick half-length).
    assert_eq!(from_spec["speed_m_s"].to_string(), speed);
    assert_eq!(from_spec["mean_load_n"].to_string(), load);
    assert_eq!(from_spec["radius_m"].to_string(), radius);
    assert_eq!(from_spec["non_steady_element_m"].as_f64(), Some(0.00025));
    let by_options = json(&railwear(&[
        "contact",
        "--speed-m-s",
        &speed,
        "--mean-load-n",
        &load,
        "--radius-m",
        &radius,
        "--element-m",
        "0.00025",
        "--wavelength-m",
        "0.04",
        "--format",
        "json",
    ]));
    let a = |r: &serde_json::Value| r["semi_length_m"].as_f64().expect("a");
    let c = |r: &serde_json::Value| r["stick_half_length_m"].as_f64().expect("c");
    assert_eq!(a(&from_spec), a(&by_options));
    assert!(
        c(&from_spec) < c(&by_options),
        "doubled creepage, shorter stick zone"
    );
    let bad = railwear(&["contact", "--spec", path, "--train", "7"]);
    assert_eq!(bad.status.code(), Some(2));
    assert!(String::from_utf8_lossy(&bad.stderr).contains("--train must be from 0 to"));
    let _ = std::fs::remove_dir_all(&dir);
}
