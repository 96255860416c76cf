//! `railwear noise` through the real binary: the JSON, CSV and table shapes, the day level
//! recomputed from the printed pass-by level, a job specification's traffic, determinism,
//! and bad options named with their range (exit status 2).

use super::cli::{json, railwear};

fn num(v: &serde_json::Value) -> f64 {
    v.as_f64().unwrap_or(f64::NAN)
}

#[test]
fn noise_json_csv_and_table_have_the_documented_shape() {
    let out = railwear(&["noise", "--trains-per-day", "40"]);
    let v = json(&out);
    assert_eq!(v["band_centre_hz"].as_array().map(Vec::len), Some(18));
    assert!(
        v["wheel_component"]
            .as_str()
            .unwrap_or("")
            .starts_with("not modelled")
    );
    let t = &v["trains"][0];
    assert_eq!(t["label"], "freight");
    assert_eq!(t["bands"].as_array().map(Vec::len), Some(18));
    // 100 Hz at 29.44 m/s is a 0.29 m wavelength, beyond the roughness spectrum's 0.25 m band.
    assert_eq!(t["bands"][0]["roughness_covered"], false);
    assert!(t["bands"][0]["rail_power_db"].is_null());
    assert_eq!(t["bands"][10]["roughness_covered"], true);
    let passby = num(&t["passby_dba"]);
    assert!((70.0..110.0).contains(&passby), "{passby}");
    // Rail and sleepers add as energies.
    let sum = 10.0
        * (10f64.powf(num(&t["rail_passby_dba"]) / 10.0)
            + 10f64.powf(num(&t["sleeper_passby_dba"]) / 10.0))
        .log10();
    assert!((sum - passby).abs() < 1e-9);
    // The day level from the pass-by level: L_day = L_pb + 10·log10(N·T_p / 86 400 s), with
    // T_p = axles / (0.17 axles/m · V).
    let tp = num(&t["axles_per_train"]) / (0.17 * num(&t["speed_m_s"]));
    let day = passby + 10.0 * (40.0 * tp / 86_400.0).log10();
    assert!((num(&v["day_level_dba"]) - day).abs() < 1e-9, "{day}");
    assert_eq!(v["day_level_dba"], t["day_level_dba"]);
    // Determinism: the same bytes again.
    assert_eq!(
        out.stdout,
        railwear(&["noise", "--trains-per-day", "40"]).stdout
    );
    // Without trains per day there is no day level.
    assert!(json(&railwear(&["noise"]))["day_level_dba"].is_null());
    let csv = railwear(&["noise", "--train", "ice", "--format", "csv"]);
    assert!(csv.status.success());
    let text = String::from_utf8_lossy(&csv.stdout);
    assert_eq!(text.lines().count(), 19);
    assert!(text.lines().nth(1).unwrap_or("").starts_with("ice,100,"));
    let table = railwear(&["noise", "--format", "table"]);
    assert!(String::from_utf8_lossy(&table.stdout).contains("pass-by at 7.5 m"));
}

#[test]
fn noise_dampers_and_a_smooth_wheel_lower_the_level() {
    let level = |args: &[&str]| {
        let mut all = vec!["noise"];
        all.extend_from_slice(args);
        num(&json(&railwear(&all))["trains"][0]["passby_dba"])
    };
    let bare = level(&[]);
    let damped = level(&["--damper", "two_frequency"]);
    let smooth = level(&["--smooth-wheel"]);
    println!("pass-by: bare {bare:.2}, two_frequency {damped:.2}, smooth wheel {smooth:.2} dB(A)");
    assert!(damped < bare - 3.0, "{damped} against {bare}");
    assert!(smooth < bare);
    // Twice the distance: −3.01 dB from a line source.
    let far = level(&["--receiver-distance-m", "15"]);
    assert!((bare - far - 10.0 * 2f64.log10()).abs() < 1e-9);
}

#[test]
fn noise_takes_a_job_spec_with_its_traffic() {
    let dir = std::env::temp_dir().join(format!("railwear-noise-{}", std::process::id()));
    std::fs::create_dir_all(&dir).expect("tmp");
    let job = dir.join("job.json");
    std::fs::write(
        &job,
        r#"{"track": {"pads": "stiff"}, "traffic": [
            {"train": "freight", "trains_per_day": 20},
            {"train": "ice", "trains_per_day": 60}]}"#,
    )
    .expect("write");
    let v = json(&railwear(&["noise", "--spec", job.to_str().expect("utf8")]));
    let trains = v["trains"].as_array().expect("trains");
    assert_eq!(trains.len(), 2);
    assert_eq!(trains[1]["label"], "ice");
    // The mix's day level is the energy sum of the trains'.
    let sum: f64 = trains
        .iter()
        .map(|t| 10f64.powf(num(&t["day_level_dba"]) / 10.0))
        .sum();
    assert!((10.0 * sum.log10() - num(&v["day_level_dba"])).abs() < 1e-9);
    // --spec excludes the canonical track's options and the single train's.
    let clash = railwear(&[
        "noise",
        "--spec",
        job.to_str().expect("utf8"),
        "--train",
        "ice",
    ]);
    assert_eq!(clash.status.code(), Some(2));
    let _ = std::fs::remove_dir_all(&dir);
}

#[test]
fn bad_noise_options_name_the_field_and_range() {
    for (args, needle) in [
        (
            &["noise", "--rail-roughness-db", "1,2"][..],
            "--rail-roughness-db",
        ),
        (
            &["noise", "--receiver-distance-m", "0"],
            "--receiver-distance-m",
        ),
        (&["noise", "--trains-per-day", "-1"], "--trains-per-day"),
        (
            &["noise", "--wheel-roughness-db", "0,0,0"],
            "--wheel-roughness-db",
        ),
        (
            &["noise", "--smooth-wheel", "--wheel-roughness-db", "0"],
            "--wheel-roughness-db",
        ),
        (&["noise", "--train", "tgv"], "tgv"),
        (
            &["noise", "--damper", "lumped_mass", "--tuning-hz", "50"],
            "tuning",
        ),
    ] {
        let out = railwear(args);
        assert_eq!(out.status.code(), Some(2), "{args:?}");
        let err = String::from_utf8_lossy(&out.stderr);
        assert_eq!(err.trim_end().lines().count(), 1, "{args:?}: {err}");
        assert!(err.contains(needle), "{args:?}: {err}");
    }
}
