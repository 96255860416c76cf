//! Unit checks of `railwear::engine::spec` (moved from the module itself: one test binary per
//! layer, no second compile of the library for its own tests).

use railwear::engine::spec::*;
use railwear::physics::track::TrackParams;

fn field_of(json: &str) -> String {
    match parse_spec(json).and_then(|s| s.validate().map(|_| ())) {
        Ok(()) => "ok".to_string(),
        Err(e) => e.field,
    }
}

#[test]
fn defaults_are_the_paper_mixed_traffic_case() {
    let s = parse_spec("{}").expect("parse").validate().expect("valid");
    assert_eq!(s.trains.len(), 3);
    assert_eq!(s.trains[0].share, 0.44);
    assert_eq!(s.track, TrackParams::default());
    assert_eq!(s.interaction.start_m, 4.8);
    // The normalised spec round-trips.
    let json = serde_json::to_string(&s.spec).expect("json");
    assert_eq!(parse_spec(&json).expect("parse"), s.spec);
}

#[test]
fn track_errors_name_the_job_spec_field_whether_the_spec_or_the_model_checks_them() {
    let cases = [
        // TRACK_LIMITS (the job API's own ranges).
        (
            r#"{"track": {"rail": {"poisson": 0.495}}}"#,
            "track.rail.poisson",
        ),
        (r#"{"track": {"bays": 19}}"#, "track.bays"),
        (
            r#"{"track": {"elements_per_bay": 3}}"#,
            "track.elements_per_bay",
        ),
        (
            r#"{"track": {"sleeper_spacing_m": 3}}"#,
            "track.sleeper_spacing_m",
        ),
        (
            r#"{"track": {"maxwell_formulation": {"kind": "internal_mass", "mass_per_bay_kg": 20}}}"#,
            "track.maxwell_formulation.mass_per_bay_kg",
        ),
        // The model's invariants (TrackParams::validate), mapped to the spec's fields.
        (
            r#"{"track": {"rail": {"area_m2": -1}}}"#,
            "track.rail.area_m2",
        ),
        (r#"{"track": {"tuning_hz": 50}}"#, "track.tuning_hz"),
        (
            r#"{"track": {"elastomer": {"static_stiffness_n_per_m": 4e8, "maxwell": [{"stiffness_n_per_m": 1e8, "damping_n_s_per_m": 1e4}, {"stiffness_n_per_m": 0, "damping_n_s_per_m": 1e4}]}}}"#,
            "track.elastomer.maxwell[1].stiffness_n_per_m",
        ),
        (
            r#"{"track": {"continuous_beam": {"mass_per_length_kg_m": 0, "bending_stiffness_n_m2": 1, "shear_stiffness_n": 1, "radius_of_gyration_m": 0}}}"#,
            "track.continuous_beam.mass_per_length_kg_m",
        ),
        (
            r#"{"track": {"pad": {"stiffness_n_per_m": 0, "damping_n_s_per_m": 1}}}"#,
            "track.pad.stiffness_n_per_m",
        ),
    ];
    for (json, field) in cases {
        let e = parse_spec(json)
            .and_then(|s| s.validate().map(|_| ()))
            .expect_err(json);
        assert_eq!(e.field, field, "{json}: {e}");
        assert!(e.message.contains("got"), "{json}: {e}");
    }
}

#[test]
fn every_rule_names_its_field() {
    assert_eq!(field_of(r#"{"iterations": 0}"#), "iterations");
    assert_eq!(field_of(r#"{"iterations": 10001}"#), "iterations");
    assert_eq!(
        field_of(r#"{"passes_per_iteration": 0.5}"#),
        "passes_per_iteration"
    );
    assert_eq!(
        field_of(r#"{"passes_per_iteration": 2e8}"#),
        "passes_per_iteration"
    );
    assert_eq!(field_of(r#"{"bogus": 1}"#), "bogus");
    assert_eq!(field_of(r#"{"track": {"padz": "soft"}}"#), "track.padz");
    assert_eq!(field_of(r#"{"track": {"pads": "medium"}}"#), "track.pads");
    assert_eq!(
        field_of(r#"{"track": {"sleeper_mass_kg": -1}}"#),
        "track.sleeper_mass_kg"
    );
    assert_eq!(
        field_of(r#"{"track": {"ballast": {"stiffness_n_per_m": 0, "damping_n_s_per_m": 1}}}"#),
        "track.ballast.stiffness_n_per_m"
    );
    assert_eq!(
        field_of(r#"{"traffic": [{"train": "freight", "share": 0.5}]}"#),
        "traffic"
    );
    assert_eq!(
        field_of(r#"{"wear": {"non_steady_element_m": 0.0003}}"#),
        "wear.non_steady_element_m"
    );
    assert_eq!(
        field_of(r#"{"wear": {"reference_length_m": 0.001}}"#),
        "wear.reference_length_m"
    );
    // A clip longer than the bay, and one that leaves it around its position.
    assert_eq!(
        field_of(r#"{"track": {"damper": "lumped_mass", "clip_length_m": 0.7}}"#),
        "track.clip_length_m"
    );
    assert_eq!(
        field_of(
            r#"{"track": {"damper": "two_frequency", "clip_length_m": 0.6, "two_frequency": {"position_m": 0.15}}}"#
        ),
        "track.clip_length_m"
    );
    assert_eq!(
        field_of(r#"{"wear": {"tangential": "transient"}}"#),
        "wear.tangential"
    );
    assert_eq!(
        field_of(
            r#"{"traffic": [{"train": "freight", "share": -0.5}, {"train": "ice", "share": 1.5}]}"#
        ),
        "traffic[0].share"
    );
    assert_eq!(
        field_of(
            r#"{"traffic": [{"train": {"speed_m_s": -3, "unsprung_mass_kg": 500, "static_load_n": 1e5, "wheel_spacing_m": 2}, "share": 1}]}"#
        ),
        "traffic[0].train.speed_m_s"
    );
    assert_eq!(
        field_of(r#"{"initial_roughness": {"levels_db": [1, 2, 3]}}"#),
        "initial_roughness.levels_db"
    );
    assert_eq!(field_of(r#"{"iterations": "ten"}"#), "iterations");
    assert_eq!(field_of(r#"{"step_m": 3e-4}"#), "step_m");
    assert_eq!(field_of(r#"{"contact": "soft"}"#), "contact");
    assert_eq!(field_of(r#"{"wear": {"friction": 5}}"#), "wear.friction");
    assert_eq!(
        field_of(r#"{"passes_per_iteration": 1e400}"#),
        "passes_per_iteration"
    );
    assert_eq!(field_of(r#"{"track": {"damper": "lumped_mass"}}"#), "ok");
    assert_eq!(field_of(r#"{"track": {"damper": "two_frequency"}}"#), "ok");
    assert_eq!(
        field_of(r#"{"track": {"damper": "two_frequency", "tuning_hz": 800}}"#),
        "track.tuning_hz"
    );
    assert_eq!(
        field_of(r#"{"track": {"two_frequency": {"tunings_hz": [500, 6000]}}}"#),
        "track.two_frequency.tunings_hz[1]"
    );
    assert_eq!(
        field_of(r#"{"track": {"two_frequency": {"masses_kg": [0, 9]}}}"#),
        "track.two_frequency.masses_kg[0]"
    );
    assert_eq!(field_of("{"), "");
}

#[test]
fn measured_roughness_is_checked_and_gives_the_initial_levels() {
    let both = r#"{"initial_roughness": {"levels_db": [0,0,0,0,0,0,0,0,0,0,0,0,0,0,0,0,0,0,0,0],
        "measured": {"record": "r1"}}}"#;
    assert_eq!(field_of(both), "initial_roughness.measured");
    // unresolved: valid (the service resolves it), default levels meanwhile
    assert_eq!(
        field_of(r#"{"initial_roughness": {"measured": {"record": "r1"}}}"#),
        "ok"
    );
    let levels: Vec<f64> = (0..20).map(|i| -10.0 - i as f64).collect();
    let resolved = serde_json::json!({"initial_roughness": {"measured": {"record": "r1",
        "data": {"record": "r1", "levels_db": levels}}}});
    let s = parse_spec(&resolved.to_string())
        .expect("parse")
        .validate()
        .expect("valid");
    assert_eq!(s.initial_levels_db.to_vec(), levels);
    let mut wrong = resolved.clone();
    wrong["initial_roughness"]["measured"]["data"]["record"] = "r2".into();
    assert_eq!(
        field_of(&wrong.to_string()),
        "initial_roughness.measured.data.record"
    );
    let mut profile = resolved.clone();
    profile["initial_roughness"]["measured"]["mode"] = "profile".into();
    let profile = profile.to_string();
    assert_eq!(
        field_of(&profile),
        "initial_roughness.measured.data.profile_m"
    );
}

/// `track.elastomer_temperature_c`: outside −40…60 °C a 422 names the field and the range; a
/// spec without it (a job stored before the field existed) reads as 20 °C, the reference
/// temperature, and describes the very same track as one that sets 20 °C.
#[test]
fn the_elastomer_temperature_is_checked_and_defaults_to_the_reference() {
    for t in ["-40.5", "60.01", "-300", "1e9"] {
        let e = parse_spec(&format!(
            r#"{{"track": {{"damper": "lumped_mass", "elastomer_temperature_c": {t}}}}}"#
        ))
        .expect("parse")
        .validate()
        .expect_err("out of range");
        assert_eq!(e.field, "track.elastomer_temperature_c", "{t}");
        assert!(
            e.message.contains("-40") && e.message.contains("60") && e.message.contains("°C"),
            "{t}: {}",
            e.message
        );
    }
    assert_eq!(
        field_of(r#"{"track": {"elastomer_temperature_c": "warm"}}"#),
        "track.elastomer_temperature_c"
    );
    for t in ["-40", "60", "-12.5"] {
        assert_eq!(
            field_of(&format!(
                r#"{{"track": {{"damper": "two_frequency", "elastomer_temperature_c": {t}}}}}"#
            )),
            "ok"
        );
    }
    let old = parse_spec(r#"{"track": {"damper": "lumped_mass"}}"#).expect("parse");
    let explicit =
        parse_spec(r#"{"track": {"damper": "lumped_mass", "elastomer_temperature_c": 20}}"#)
            .expect("parse");
    assert_eq!(old.track.elastomer_temperature_c, 20.0);
    assert_eq!(old, explicit);
    assert_eq!(
        old.validate().expect("valid").track,
        explicit.validate().expect("valid").track
    );
}
