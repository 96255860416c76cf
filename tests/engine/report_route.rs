//! The paper report computes only through the engine: its mixed-traffic numbers are
//! bit-identical to an independent engine job of the same spec (own track context, spec
//! written out here rather than taken from the report).

use railwear::engine::evolution::Engine;
use railwear::engine::spec::PAPER_TRAFFIC_MIX;
use railwear::engine::spec::{JobSpec, TrackSpec};
use railwear::physics::damper::DamperDesign;
use railwear::physics::track::Pads;
use railwear::physics::vehicle::TrainKind;
use railwear::physics::wear::TangentialModel;
use railwear::report::{PAPER_PASSES, mixed_step, paper_step, track_context};

#[test]
fn report_mixed_traffic_step_is_bit_identical_to_an_independent_engine_job() {
    let (pads, damper, seed) = (Pads::Soft, DamperDesign::None, 2);
    let ctx = track_context(pads, damper).expect("context");
    let report = mixed_step(&ctx, pads, damper, seed).expect("report step");

    let mut spec = JobSpec {
        track: TrackSpec {
            pads,
            damper,
            ..TrackSpec::default()
        },
        iterations: 1,
        passes_per_iteration: PAPER_PASSES,
        ..JobSpec::default()
    };
    spec.initial_roughness.seed = seed;
    // The default traffic is the paper's mix (one home: PAPER_TRAFFIC_MIX, which the report uses).
    let shares: Vec<f64> = spec.traffic.iter().filter_map(|t| t.share).collect();
    assert_eq!(
        shares,
        PAPER_TRAFFIC_MIX.iter().map(|m| m.1).collect::<Vec<_>>()
    );
    let engine = Engine::new(spec.validate().expect("spec")).expect("engine");
    let (job, _) = engine.step(&engine.initial_state(), 2).expect("step");

    assert_eq!(
        bits(&report.growth_rate_per_pass),
        bits(&job.growth_rate_per_pass)
    );
    assert_eq!(
        bits(&report.roughness_level_db),
        bits(&job.roughness_level_db)
    );
    assert_eq!(report.trains, job.trains);
    // A different seed gives a different sample (the seed reaches the engine).
    let other = mixed_step(&ctx, pads, damper, seed + 1).expect("report step");
    assert_ne!(
        bits(&other.roughness_level_db),
        bits(&report.roughness_level_db)
    );
}

/// The report's non-steady freight step (its "Tangential contact" section) goes through the
/// engine too: bit-identical to an independent job asking for `wear.tangential = non_steady`.
#[test]
fn report_non_steady_step_is_bit_identical_to_an_independent_engine_job() {
    // The undamped track of the section (the cheaper of its two: no absorber bodies).
    let (pads, damper, seed) = (Pads::Stiff, DamperDesign::None, 1);
    let ctx = track_context(pads, damper).expect("context");
    let step = |model| {
        paper_step(
            &ctx,
            pads,
            damper,
            &[(TrainKind::Freight, 1.0)],
            seed,
            model,
        )
        .expect("report step")
        .1
    };
    let report = step(TangentialModel::NonSteady);
    let spec: JobSpec = serde_json::from_value(serde_json::json!({
        "track": {"pads": "stiff", "damper": "none"},
        "traffic": [{"train": "freight", "share": 1.0}],
        "wear": {"tangential": "non_steady"},
        "initial_roughness": {"seed": seed},
        "iterations": 1,
        "passes_per_iteration": PAPER_PASSES,
    }))
    .expect("spec");
    let engine = Engine::new(spec.validate().expect("spec")).expect("engine");
    let (job, _) = engine.step(&engine.initial_state(), 1).expect("step");
    assert_eq!(
        bits(&report.growth_rate_per_pass),
        bits(&job.growth_rate_per_pass)
    );
    // And it is not the quasi-steady answer.
    let quasi = step(TangentialModel::QuasiSteady);
    assert_ne!(
        bits(&quasi.growth_rate_per_pass),
        bits(&report.growth_rate_per_pass)
    );
}

/// The bit patterns of `v`, for exact comparison.
fn bits(v: &[f64]) -> Vec<u64> {
    v.iter().map(|x| x.to_bits()).collect()
}
