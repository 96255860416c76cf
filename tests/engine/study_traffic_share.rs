//! The freight share of the traffic as a study axis (`traffic.freight_share`): the scaled
//! shares, the errors naming the field, and a small study over it through the real binary.

use railwear::engine::spec::{JobSpec, TrafficEntry, TrainRef};
use railwear::engine::study::spec::parse_study;
use railwear::engine::study::traffic_share::{freight_share, set_freight_share};
use railwear::physics::vehicle::TrainKind;
use serde_json::json;

fn shares(t: &[TrafficEntry]) -> Vec<f64> {
    t.iter().map(|e| e.share.expect("a share")).collect()
}

#[test]
fn the_freight_share_scales_the_other_trains_in_their_ratios() {
    let mut traffic = JobSpec::default().traffic;
    set_freight_share(&mut traffic, &json!(0.64)).expect("sets");
    let s = shares(&traffic);
    assert_eq!(s[0], 0.64);
    // Regional and ICE keep 0.22 : 0.34 and share 1 − 0.64 = 0.36.
    assert!((s[1] - 0.36 * 0.22 / 0.56).abs() < 1e-15, "{s:?}");
    assert!((s[2] - 0.36 * 0.34 / 0.56).abs() < 1e-15, "{s:?}");
    assert!((s[1] / s[2] - 0.22 / 0.34).abs() < 1e-12, "{s:?}");
    assert!((s[1] - 0.141_428_6).abs() < 1e-7 && (s[2] - 0.218_571_4).abs() < 1e-7);
    assert!((s.iter().sum::<f64>() - 1.0).abs() < 1e-12);
    assert_eq!(freight_share(&traffic), Some(0.64));
    // Deterministic, and the ends: all freight, no freight.
    let mut again = JobSpec::default().traffic;
    set_freight_share(&mut again, &json!(0.64)).expect("sets");
    assert_eq!(shares(&again), s);
    let mut all = JobSpec::default().traffic;
    set_freight_share(&mut all, &json!(1)).expect("sets");
    assert_eq!(shares(&all), vec![1.0, 0.0, 0.0]);
    let mut none = JobSpec::default().traffic;
    set_freight_share(&mut none, &json!(0.0)).expect("sets");
    let n = shares(&none);
    assert_eq!(n[0], 0.0);
    assert!((n[1] - 0.22 / 0.56).abs() < 1e-15 && (n[2] - 0.34 / 0.56).abs() < 1e-15);
    // Two freight entries share f in their own ratio.
    let mut two = vec![
        TrafficEntry::with_share(TrainRef::Named(TrainKind::Freight), 0.1),
        TrafficEntry::with_share(TrainRef::Named(TrainKind::Freight), 0.3),
        TrafficEntry::with_share(TrainRef::Named(TrainKind::Ice), 0.6),
    ];
    two[1].label = Some("heavy".into());
    set_freight_share(&mut two, &json!(0.8)).expect("sets");
    let t = shares(&two);
    assert!(
        (t[0] - 0.2).abs() < 1e-15 && (t[1] - 0.6).abs() < 1e-15,
        "{t:?}"
    );
    assert!((t[2] - 0.2).abs() < 1e-15, "{t:?}");
}

#[test]
fn a_bad_freight_share_or_a_traffic_without_freight_is_refused_naming_the_field() {
    let refused = |json: &str| match parse_study(json).expect("parses").expand(50) {
        Err(e) => (e.field, e.message),
        Ok(_) => ("ok".into(), String::new()),
    };
    for bad in ["1.2", "-0.1", "\"half\""] {
        let (f, m) = refused(&format!(
            r#"{{"axes": [{{"path": "traffic.freight_share", "values": [0.5, {bad}]}}]}}"#
        ));
        assert_eq!(f, "axes[0].values[1]", "{bad}: {m}");
        assert!(
            m.contains("traffic.freight_share") && m.contains("0 to 1"),
            "{bad}: {m}"
        );
    }
    let (f, m) = refused(
        r#"{"base": {"traffic": [{"train": "regional", "share": 0.5}, {"train": "ice", "share": 0.5}]},
            "axes": [{"path": "traffic.freight_share", "values": [0.5]}]}"#,
    );
    assert_eq!(f, "axes[0].values[0]");
    assert!(
        m.contains("traffic.freight_share") && m.contains("no freight entry"),
        "{m}"
    );
    let (f, m) = refused(
        r#"{"base": {"traffic": [{"train": "freight", "trains_per_day": 20}, {"train": "ice", "trains_per_day": 40}]},
            "axes": [{"path": "traffic.freight_share", "values": [0.5]}]}"#,
    );
    assert_eq!(f, "axes[0].values[0]");
    assert!(m.contains("trains per day"), "{m}");
    let (f, m) = refused(
        r#"{"base": {"traffic": [{"train": "freight", "share": 1}]},
            "axes": [{"path": "traffic.freight_share", "values": [0.5]}]}"#,
    );
    assert_eq!(f, "axes[0].values[0]");
    assert!(m.contains("only freight"), "{m}");
    // A range past 1 names the range.
    let (f, _) = refused(
        r#"{"axes": [{"path": "traffic.freight_share", "range": {"start": 0.2, "stop": 1.5, "steps": 3}}]}"#,
    );
    assert_eq!(f, "axes[0].range");
}

#[test]
fn a_freight_share_axis_expands_into_scaled_traffic_and_a_baseline_may_set_it() {
    let e = parse_study(
        r#"{"base": {"iterations": 1},
            "axes": [{"path": "traffic.freight_share", "range": {"start": 0.2, "stop": 0.8, "steps": 3}}],
            "baseline": {"set": {"traffic.freight_share": 0.44}}}"#,
    )
    .expect("parses")
    .expand(50)
    .expect("expands");
    assert_eq!(e.points.len(), 4);
    for (p, f) in e.points.iter().zip([0.2, 0.5, 0.8]) {
        let s: Vec<f64> = p
            .spec
            .traffic
            .iter()
            .map(|t| t.share.unwrap_or(-1.0))
            .collect();
        assert!((s[0] - f).abs() < 1e-12, "{s:?}");
        assert!((s[1] / s[2] - 0.22 / 0.34).abs() < 1e-12, "{s:?}");
        let shares: Vec<f64> = e.runs[p.index]
            .scenario
            .trains
            .iter()
            .map(|t| t.share)
            .collect();
        assert_eq!(shares, s);
    }
    // The baseline at the default 0.44 is the default mix (within rounding).
    let b = &e.points[3];
    assert!(b.baseline);
    let s: Vec<f64> = b
        .spec
        .traffic
        .iter()
        .map(|t| t.share.unwrap_or(-1.0))
        .collect();
    for (got, want) in s.iter().zip([0.44, 0.22, 0.34]) {
        assert!((got - want).abs() < 1e-15, "{s:?}");
    }
}

/// A small study over the freight share through the real binary: each point's per-train
/// metrics exist and the baseline comparison is made.
#[test]
fn a_study_over_the_freight_share_runs() {
    let dir = tempfile::tempdir().expect("temp dir");
    let spec = dir.path().join("study.json");
    std::fs::write(
        &spec,
        r#"{"base": {"track": {"clip_length_m": 0}, "iterations": 1, "passes_per_iteration": 1000},
            "axes": [{"path": "traffic.freight_share", "values": [0.2, 0.8]}],
            "seeds": [1]}"#,
    )
    .expect("spec written");
    let out = dir.path().join("out");
    let run = std::process::Command::new(env!("CARGO_BIN_EXE_railwear"))
        .args(["study", spec.to_str().expect("utf-8"), "--out"])
        .arg(&out)
        .arg("--quiet")
        .output()
        .expect("binary runs");
    assert!(
        run.status.success(),
        "{}",
        String::from_utf8_lossy(&run.stderr)
    );
    let v: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(out.join("results.json")).expect("json"))
            .expect("parses");
    assert_eq!(v["axes"], json!(["traffic.freight_share"]));
    let rows = v["rows"].as_array().expect("rows");
    assert_eq!(rows.len(), 3);
    assert_eq!(rows[0]["values"], json!([0.2]));
    for r in rows {
        assert_eq!(r["succeeded"], 1, "{r}");
    }
    let col = v["columns"]
        .as_array()
        .expect("columns")
        .iter()
        .position(|c| c[0] == "peak_growth_per_pass")
        .expect("column");
    // Traffic with more freight grows differently: the two points differ.
    let g = |r: usize| {
        rows[r]["metrics"][col]["by_seed"][0]
            .as_f64()
            .expect("value")
    };
    assert_ne!(g(0), g(1));
}
