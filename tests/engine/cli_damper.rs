//! `railwear damper` through the real binary: the JSON shape, the default sweep, the
//! reference row equal to the absorber's tuning, a job specification's track, the table and
//! the chart, and bad options named with their range (exit status 2).

use super::cli::{json, railwear};

fn num(v: &serde_json::Value) -> f64 {
    v.as_f64().unwrap_or(f64::NAN)
}

#[test]
fn damper_json_has_the_documented_shape() {
    let v = json(&railwear(&["damper", "--damper", "lumped_mass", "--json"]));
    assert_eq!(v["damper"], "lumped_mass");
    assert_eq!(v["track_temperature_c"], 20.0);
    assert_eq!(v["shift"]["reference_temperature_c"], 20.0);
    assert_eq!(v["shift"]["law"]["law"], "wlf");
    assert!((num(&v["shift"]["law"]["c2_k"]) - 192.15).abs() < 1e-9);
    assert_eq!(v["shift"]["entropic_static_stiffness"], true);
    let absorbers = v["absorbers"].as_array().expect("absorbers");
    assert_eq!(absorbers.len(), 1);
    assert_eq!(absorbers[0]["mass_kg"], 18.0);
    let f_ref = num(&absorbers[0]["reference_natural_frequency_hz"]);
    assert!((1020.0..1035.0).contains(&f_ref), "{f_ref}");
    let rows = v["rows"].as_array().expect("rows");
    // −30 to 50 °C every 5 K.
    assert_eq!(rows.len(), 17);
    assert_eq!(rows[0]["temperature_c"], -30.0);
    assert_eq!(rows[16]["temperature_c"], 50.0);
    let at_ref = &rows[10];
    assert_eq!(at_ref["temperature_c"], 20.0);
    assert_eq!(at_ref["shift_factor"], 1.0);
    assert_eq!(at_ref["static_stiffness_ratio"], 1.0);
    assert_eq!(num(&at_ref["natural_frequency_hz"][0]), f_ref);
    let f: Vec<f64> = rows
        .iter()
        .map(|r| num(&r["natural_frequency_hz"][0]))
        .collect();
    // Stiffer at 0 °C, softer at 40 °C (rows 6 and 14; docs/model.md §2.4 for the shape).
    assert!(f[6] > f_ref && f[14] < f_ref, "{f:?}");
    for r in rows {
        let eta = num(&r["loss_factor"][0]);
        assert!(eta > 0.0 && eta < 1.0, "{r}");
    }
    // Two masses for the two-frequency damper, each with its own column.
    let two = json(&railwear(&[
        "damper",
        "--damper",
        "two_frequency",
        "--from-c",
        "0",
        "--to-c",
        "40",
        "--step-c",
        "20",
        "--json",
    ]));
    assert_eq!(two["absorbers"].as_array().map(Vec::len), Some(2));
    assert_eq!(two["rows"].as_array().map(Vec::len), Some(3));
    assert_eq!(
        two["rows"][1]["natural_frequency_hz"]
            .as_array()
            .map(Vec::len),
        Some(2)
    );
    let lower = num(&two["rows"][1]["natural_frequency_hz"][0]);
    assert!((lower - 600.0).abs() < 1e-6, "{lower}");
}

#[test]
fn damper_takes_a_spec_prints_a_table_and_draws_a_chart() {
    let dir = std::env::temp_dir().join(format!("railwear-damper-{}", std::process::id()));
    std::fs::create_dir_all(&dir).expect("dir");
    let spec = dir.join("job.json");
    std::fs::write(
        &spec,
        r#"{"track": {"damper": "lumped_mass", "tuning_hz": 800, "elastomer_temperature_c": -10}}"#,
    )
    .expect("spec");
    let chart = dir.join("damper.svg");
    let spec_arg = spec.to_string_lossy().to_string();
    let chart_arg = chart.to_string_lossy().to_string();
    let v = json(&railwear(&[
        "damper", "--spec", &spec_arg, "--json", "--chart", &chart_arg,
    ]));
    assert_eq!(v["track_temperature_c"], -10.0);
    // The tuning holds at the reference temperature.
    let f_ref = num(&v["absorbers"][0]["reference_natural_frequency_hz"]);
    assert!((f_ref - 800.0).abs() < 1e-6, "{f_ref}");
    let svg = std::fs::read_to_string(&chart).expect("chart written");
    assert!(
        svg.starts_with("<svg") || svg.starts_with("<?xml"),
        "{}",
        &svg[..40]
    );
    assert_eq!(railwear::chart::curve_lines(&svg), 4);
    let table = railwear(&["damper", "--spec", &spec_arg]);
    assert!(table.status.success());
    let text = String::from_utf8_lossy(&table.stdout);
    // A header line, the column heads and 17 rows.
    assert_eq!(text.lines().count(), 19, "{text}");
    assert!(text.contains("WLF"), "{text}");
    let _ = std::fs::remove_dir_all(&dir);
}

#[test]
fn bad_damper_options_name_the_flag_and_exit_2() {
    for (args, flag) in [
        (&["damper"][..], "--damper"),
        (&["damper", "--damper", "none"], "--damper"),
        (
            &["damper", "--damper", "lumped_mass", "--from-c", "-50"],
            "--from-c",
        ),
        (
            &["damper", "--damper", "lumped_mass", "--to-c", "70"],
            "--to-c",
        ),
        (
            &[
                "damper",
                "--damper",
                "lumped_mass",
                "--from-c",
                "10",
                "--to-c",
                "0",
            ],
            "--to-c",
        ),
        (
            &["damper", "--damper", "lumped_mass", "--step-c", "0"],
            "--step-c",
        ),
        (
            &["damper", "--damper", "lumped_mass", "--step-c", "-5"],
            "--step-c",
        ),
        (
            &["damper", "--damper", "lumped_mass", "--step-c", "warm"],
            "--step-c",
        ),
        (
            &["damper", "--damper", "lumped_mass", "--tuning-hz", "20"],
            "--tuning-hz",
        ),
    ] {
        let out = railwear(args);
        assert_eq!(out.status.code(), Some(2), "{args:?}");
        let err = String::from_utf8_lossy(&out.stderr);
        assert_eq!(err.trim_end().lines().count(), 1, "{args:?}: {err}");
        assert!(err.contains(flag), "{args:?}: {err}");
    }
}

/// The material options: the "universal" WLF constants shift further than the default
/// compound's, Arrhenius is taken in kJ/mol, a constant static stiffness leaves k_d alone, and
/// each bad value names its flag.
#[test]
fn damper_takes_the_elastomer_s_shift_from_options() {
    let row_at = |args: &[&str], t: f64| {
        let mut all = vec![
            "damper",
            "--damper",
            "lumped_mass",
            "--from-c",
            "-20",
            "--to-c",
            "40",
            "--step-c",
            "20",
            "--json",
        ];
        all.extend_from_slice(args);
        let v = json(&railwear(&all));
        let rows = v["rows"].as_array().expect("rows").clone();
        rows.into_iter()
            .find(|r| r["temperature_c"] == t)
            .expect("the row")
    };
    let default = row_at(&[], -20.0);
    let universal = row_at(&["--wlf-c1", "8.86", "--wlf-c2-k", "101.6"], -20.0);
    let want = 10f64.powf(8.86 * 40.0 / (101.6 - 40.0));
    assert!((num(&universal["shift_factor"]) / want - 1.0).abs() < 1e-12);
    assert!(num(&universal["shift_factor"]) > num(&default["shift_factor"]));
    let arrhenius = row_at(&["--activation-energy-kj-per-mol", "120"], 0.0);
    let want = (120e3 / 8.314_462_618 * (1.0 / 273.15 - 1.0 / 293.15f64)).exp();
    assert!((num(&arrhenius["shift_factor"]) / want - 1.0).abs() < 1e-12);
    let constant = row_at(&["--constant-static-stiffness"], -20.0);
    assert_eq!(constant["static_stiffness_ratio"], 1.0);
    let shifted_ref = row_at(&["--reference-temperature-c", "0"], 0.0);
    assert_eq!(shifted_ref["shift_factor"], 1.0);
    for (args, flag) in [
        (&["--wlf-c1", "-1", "--wlf-c2-k", "100"][..], "--wlf-c1"),
        (&["--wlf-c1", "9", "--wlf-c2-k", "0"], "--wlf-c2-k"),
        (&["--wlf-c1", "9"], "--wlf-c2-k"),
        (
            &["--activation-energy-kj-per-mol", "-3"],
            "--activation-energy-kj-per-mol",
        ),
        (
            &["--reference-temperature-c", "-300"],
            "--reference-temperature-c",
        ),
    ] {
        let mut all = vec!["damper", "--damper", "lumped_mass"];
        all.extend_from_slice(args);
        let out = railwear(&all);
        assert_eq!(out.status.code(), Some(2), "{args:?}");
        let err = String::from_utf8_lossy(&out.stderr);
        assert_eq!(err.trim_end().lines().count(), 1, "{args:?}: {err}");
        assert!(err.contains(flag), "{args:?}: {err}");
    }
}
