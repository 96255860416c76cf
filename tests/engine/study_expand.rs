//! Unit checks of `railwear::engine::study::expand` (moved from the module itself: one test binary per
//! layer, no second compile of the library for its own tests).

use railwear::engine::study::spec::StudySpec;
use railwear::engine::study::spec::parse_study;

fn study(json: &str) -> StudySpec {
    parse_study(json).expect("parses")
}

#[test]
fn grid_zip_and_seeds_expand_in_a_stable_order() {
    let s = study(
        r#"{"base": {"iterations": 1, "traffic": [{"train": "regional", "share": 1}]},
            "axes": [{"path": "track.pads", "values": ["soft", "stiff"]},
                     {"path": "passes_per_iteration", "range": {"start": 1e3, "stop": 1e5, "steps": 3, "scale": "log"}}],
            "seeds": 2}"#,
    );
    let e = s.expand(100).expect("expands");
    // 2 × 3 grid points + the base baseline, × 2 seeds.
    assert_eq!(e.points.len(), 7);
    assert_eq!(e.runs.len(), 14);
    assert_eq!(e.points[1].values[1], serde_json::json!(1e4));
    assert_eq!(e.points[3].values[0], serde_json::json!("stiff"));
    assert!(e.points[6].baseline);
    assert_eq!(e.points[0].baseline_point, Some(6));
    assert_eq!(
        (
            e.runs[3].point,
            e.runs[3].seed,
            e.runs[3].scenario.spec.initial_roughness.seed
        ),
        (1, 2, 2)
    );
    // Same spec twice: identical keys (a replay runs nothing new).
    let again = s.expand(100).expect("expands");
    assert_eq!(
        e.runs.iter().map(|r| &r.key).collect::<Vec<_>>(),
        again.runs.iter().map(|r| &r.key).collect::<Vec<_>>()
    );
    let zipped = study(
        r#"{"axes": [{"path": "track.pads", "values": ["soft", "stiff"]},
                     {"path": "iterations", "values": [1, 2]}], "combine": "zip"}"#,
    )
    .expand(100)
    .expect("zip");
    assert_eq!(zipped.points.len(), 3);
    assert_eq!(zipped.points[1].spec.iterations, 2);
}

#[test]
fn set_baselines_follow_the_other_axes_and_are_shared() {
    let e = study(
        r#"{"base": {"track": {"damper": "lumped_mass"}},
            "axes": [{"path": "track.tuning_hz", "values": [500, 700, 900]},
                     {"path": "track.pads", "values": ["soft", "stiff"]}],
            "baseline": {"set": {"track.damper": "none", "track.tuning_hz": null}}}"#,
    )
    .expand(100)
    .expect("expands");
    // 6 grid points, one undamped baseline per pad.
    assert_eq!(e.points.len(), 8);
    let soft = e.points[0].baseline_point.expect("baseline");
    assert_eq!(e.points[2].baseline_point, Some(soft));
    assert_ne!(e.points[1].baseline_point, Some(soft));
    assert_eq!(
        e.points[soft].spec.track.damper,
        railwear::physics::damper::DamperDesign::None
    );
}

#[test]
fn bad_studies_name_the_field_and_the_allowed_range() {
    let field = |json: &str| match study(json).expand(50) {
        Err(e) => (e.field, e.message),
        Ok(_) => ("ok".into(), String::new()),
    };
    let (f, m) = field(r#"{"axes": [{"path": "track.tunning_hz", "values": [500]}]}"#);
    assert_eq!(f, "axes[0].path");
    assert!(m.contains("track.tuning_hz"), "{m}");
    let (f, m) =
        field(r#"{"axes": [{"path": "track.tuning_hz", "values": [500, 600, 700, 1e6]}]}"#);
    assert_eq!(f, "axes[0].values[3]");
    assert!(m.contains("100") && m.contains("5000"), "{m}");
    let (f, _) = field(r#"{"axes": [{"path": "track.pads", "values": [3]}]}"#);
    assert_eq!(f, "axes[0].values[0]");
    assert_eq!(field(r#"{"axes": []}"#).0, "axes");
    assert_eq!(
        field(r#"{"axes": [{"path": "iterations", "values": []}]}"#).0,
        "axes[0].values"
    );
    assert_eq!(
        field(r#"{"axes": [{"path": "iterations", "values": [1]}, {"path": "iterations", "values": [2]}]}"#).0,
        "axes[1].path"
    );
    assert_eq!(
        field(
            r#"{"axes": [{"path": "iterations", "range": {"start": 1, "stop": 60, "steps": 60}}]}"#
        )
        .0,
        "axes"
    );
    // A range only spans a numeric field (any list index of one).
    let (f, m) = field(
        r#"{"axes": [{"path": "track.pads", "range": {"start": 1, "stop": 2, "steps": 2}}]}"#,
    );
    assert_eq!(f, "axes[0].range");
    assert!(m.contains("not a numeric field"), "{m}");
    assert_eq!(
        field(r#"{"axes": [{"path": "track.tuning_hz", "range": {"start": 500, "stop": 600, "steps": 2}}]}"#).0,
        "ok"
    );
    let (_, m) = field(
        r#"{"axes": [{"path": "traffic[1].share", "range": {"start": 0.1, "stop": 0.2, "steps": 2}}]}"#,
    );
    assert!(!m.contains("not a numeric field"), "{m}");
}

#[test]
fn a_study_may_use_its_whole_name_and_its_runs_still_fit_a_job_name() {
    // A study's runs are named after it with " #POINT seed SEED"; a study named with its
    // full 200 characters (here 199 'a' and a two-byte 'é') expanded to runs whose names
    // failed the job's own 200-character limit, reported as a bad `seeds`.
    let name = format!("{}é", "a".repeat(199));
    let s = study(&format!(
        r#"{{"name": "{name}", "axes": [{{"path": "track.pads", "values": ["soft", "stiff"]}}],
            "seeds": [1, 4000000000]}}"#
    ));
    let e = s.expand(100).expect("a 200-character study name expands");
    for r in &e.runs {
        let n = &r.scenario.spec.name;
        assert!(
            n.chars().count() <= 200,
            "{} characters: {n}",
            n.chars().count()
        );
        assert!(n.ends_with(&format!(" seed {}", r.seed)), "{n}");
        assert!(n.starts_with("aaaa") && n.contains('…'), "{n}");
    }
    // A short name is kept whole.
    let short = study(r#"{"name": "pads", "axes": [{"path": "track.pads", "values": ["soft"]}]}"#)
        .expand(100)
        .expect("expands");
    assert_eq!(short.runs[0].scenario.spec.name, "pads #0 seed 1");
    // 201 characters is still refused, naming the field.
    let long = study(&format!(
        r#"{{"name": "{}", "axes": [{{"path": "track.pads", "values": ["soft"]}}]}}"#,
        "a".repeat(201)
    ));
    let e = long.expand(100).expect_err("too long");
    assert!(e.to_string().contains("name"), "{e}");
}
