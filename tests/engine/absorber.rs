//! The elastomer temperature in a job (`track.elastomer_temperature_c`): at the reference
//! temperature a job computes exactly what it computed before the field existed, and away from
//! it the absorber's track is a different one.

use railwear::engine::evolution::Engine;
use railwear::engine::spec::parse_spec;

fn one_iteration(json: &str) -> Vec<u8> {
    let e =
        Engine::new(parse_spec(json).expect("parse").validate().expect("valid")).expect("engine");
    let (r, s) = e.step(&e.initial_state(), 1).expect("step");
    let mut out = serde_json::to_vec(&r).expect("json");
    out.extend(s.profile_bytes());
    out
}

/// One iteration of freight over the lumped absorber: a spec without the field and one that
/// sets 20 °C give the same bytes (result and profile); 0 °C gives others.
#[test]
fn a_job_at_the_reference_temperature_is_bit_identical_to_one_without_the_field() {
    let base = r#""iterations": 1, "passes_per_iteration": 20000, "traffic": [{"train": "freight", "share": 1}]"#;
    let without = one_iteration(&format!(
        r#"{{{base}, "track": {{"damper": "lumped_mass"}}}}"#
    ));
    let at_20 = one_iteration(&format!(
        r#"{{{base}, "track": {{"damper": "lumped_mass", "elastomer_temperature_c": 20.0}}}}"#
    ));
    assert!(without == at_20, "the results differ at 20 °C");
    let at_0 = one_iteration(&format!(
        r#"{{{base}, "track": {{"damper": "lumped_mass", "elastomer_temperature_c": 0.0}}}}"#
    ));
    assert!(without != at_0, "0 °C changed nothing");
}
