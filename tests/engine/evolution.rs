//! Evolution engine: wear quadrature, growth rates, mixed traffic, determinism, resume and
//! cancellation (docs/model.md §7–8). Release mode.

use std::sync::atomic::{AtomicBool, Ordering};

use railwear::engine::evolution::{Engine, State, growth_rates};
use railwear::engine::spec::{PROFILE_DX_M, Scenario, parse_spec};
use railwear::physics::bands::{bands, default_initial_spectrum_db};
use railwear::physics::interaction::{InteractionParams, MovingLoadModel, felt_roughness, run};
use railwear::physics::modal::{ModalBasis, ModalParams};
use railwear::physics::passage::wheel_wear;
use railwear::physics::roughness::synthesize;
use railwear::physics::spectrum::{band_levels_db, band_rms};
use railwear::physics::track::{TrackModel, TrackParams};
use railwear::physics::vehicle::TrainKind;
use railwear::physics::wear::{RailSamples, TangentialModel, WearParams, WheelPassage};

fn scenario(json: &str) -> Scenario {
    parse_spec(json).expect("parse").validate().expect("valid")
}

#[test]
fn refining_the_wear_quadrature_changes_the_wear_spectrum_by_less_than_a_tenth_of_a_decibel() {
    // docs/model.md §7: freight on the default rough rail; Δz (detrended by the estimator) band
    // levels over [12, 18) m with the default sub-step (0.125 mm) against half of it. Under
    // Carter's contact: the sub-step is the quadrature of Carter's frictional-work integrand,
    // which the default (linear 3D) scales and corrects by a table identified with the same
    // sub-step; a sub-step other than the default's would identify two new tables here (≈ 10 s
    // each), and the table's own convergence is kalker3d's tests'.
    let model = TrackModel::new(&TrackParams::default()).expect("model");
    let basis = ModalBasis::new(&model, &ModalParams::default()).expect("basis");
    let moving = MovingLoadModel::new(&model, &basis);
    let train = TrainKind::Freight.train();
    let rough = synthesize(&default_initial_spectrum_db(), 30.0, PROFILE_DX_M, 1).expect("rough");
    let felt = felt_roughness(&rough, &train, 0.008, 2.1e11, 0.3);
    let r = run(&moving, &train, &felt, &InteractionParams::default()).expect("run");
    let levels = |q: f64| {
        let p = WearParams {
            quadrature_step_m: q,
            tangential: TangentialModel::QuasiSteady,
            ..WearParams::default()
        };
        let dz = wheel_wear(
            &p,
            &WheelPassage {
                force_n: &r.force_n[0],
                start_m: r.start_m,
                step_m: r.step_m,
                speed_m_s: train.speed_m_s,
                radius_m: 0.46,
            },
            RailSamples {
                x0_m: 12.0,
                dx_m: PROFILE_DX_M,
                count: 12_000,
            },
        );
        band_levels_db(&dz, PROFILE_DX_M, 1e-12)
    };
    let (a, b) = (levels(0.125e-3), levels(0.0625e-3));
    let worst = a
        .iter()
        .zip(&b)
        .map(|(x, y)| (x - y).abs())
        .fold(0.0, f64::max);
    let coarse = levels(0.5e-3);
    let worst_coarse = coarse
        .iter()
        .zip(&b)
        .map(|(x, y)| (x - y).abs())
        .fold(0.0, f64::max);
    println!(
        "wear quadrature: worst band change {worst:.4} dB (force held per 0.5 mm step: {worst_coarse:.2} dB)"
    );
    assert!(worst < 0.1, "{worst}");
}

#[test]
fn growth_rate_of_a_known_amplitude_change() {
    // A sine in the 0.04 m band whose amplitude grows from a₀ to a₀·e^{γn}: the estimator
    // (the same before and after) returns γ to 1e-9 relative, since A_n/A_0 is exact.
    let k = 2.0 * std::f64::consts::PI / 0.04;
    let (gamma, n): (f64, f64) = (3e-6, 2e5);
    let sine = |a: f64| {
        (0..12_000)
            .map(|i| a * (k * i as f64 * PROFILE_DX_M).sin())
            .collect::<Vec<_>>()
    };
    let a0 = band_rms(&sine(1e-6), PROFILE_DX_M);
    let an = band_rms(&sine(1e-6 * (gamma * n).exp()), PROFILE_DX_M);
    let g = growth_rates(&a0, &an, n);
    let band = bands()
        .iter()
        .position(|b| (b.nominal_m - 0.04).abs() < 1e-9)
        .expect("band");
    assert!((g[band] / gamma - 1.0).abs() < 1e-9, "{}", g[band]);
}

#[test]
fn mixed_traffic_wear_is_the_share_weighted_sum() {
    // One iteration of a 30/70 freight/ICE mix changes the profile by exactly 0.3·(freight
    // alone) + 0.7·(ICE alone): the combination is linear (1e-12 of the change).
    let base = r#""iterations": 1, "passes_per_iteration": 50000"#;
    let mix = Engine::new(scenario(&format!(
        r#"{{{base}, "traffic": [{{"train": "freight", "share": 0.3}}, {{"train": "ice", "share": 0.7}}]}}"#
    )))
    .expect("engine");
    let one = |t: &str| {
        let e = Engine::new(scenario(&format!(
            r#"{{{base}, "traffic": [{{"train": "{t}", "share": 1}}]}}"#
        )))
        .expect("engine");
        let s0 = e.initial_state();
        let (r, s1) = e.step(&s0, 1).expect("step");
        (
            r,
            s1.heights_m
                .iter()
                .zip(&s0.heights_m)
                .map(|(a, b)| a - b)
                .collect::<Vec<_>>(),
        )
    };
    let (rf, df) = one("freight");
    let (ri, di) = one("ice");
    let s0 = mix.initial_state();
    let (rm, s1) = mix.step(&s0, 2).expect("step");
    let scale = df.iter().chain(&di).fold(0.0f64, |m, v| m.max(v.abs()));
    assert!(scale > 0.0);
    for i in 0..s0.heights_m.len() {
        let got = s1.heights_m[i] - s0.heights_m[i];
        let expect = 0.3 * df[i] + 0.7 * di[i];
        assert!(
            (got - expect).abs() <= 1e-12 * scale,
            "{i}: {got} vs {expect}"
        );
    }
    let mean = 0.3 * rf.wear.mean_depth_m + 0.7 * ri.wear.mean_depth_m;
    assert!((rm.wear.mean_depth_m / mean - 1.0).abs() < 1e-12);
}

fn bytes_of(
    results: &[railwear::engine::evolution::IterationResult],
    state: &State,
) -> (Vec<u8>, Vec<u8>) {
    (
        serde_json::to_vec(results).expect("json"),
        state.profile_bytes(),
    )
}

#[test]
fn deterministic_resumable_and_cancellable() {
    let json =
        r#"{"iterations": 3, "passes_per_iteration": 30000, "track": {"damper": "lumped_mass"}}"#;
    let run_all = |threads: usize| {
        let e = Engine::new(scenario(json)).expect("engine");
        let mut results = Vec::new();
        let cancel = AtomicBool::new(false);
        let end = e
            .run(e.initial_state(), 3, threads, &cancel, |r, _| {
                results.push(r.clone())
            })
            .expect("run");
        bytes_of(&results, &end)
    };
    let a = run_all(1);
    let b = run_all(2);
    assert_eq!(
        a, b,
        "same spec → identical bytes, whatever the thread budget"
    );

    // Resume: stop after 1 iteration, keep only (spec, iteration, cumulative passes, profile
    // bytes), rebuild everything and continue.
    let e = Engine::new(scenario(json)).expect("engine");
    let cancel = AtomicBool::new(false);
    let mut results = Vec::new();
    let s1 = e
        .run(e.initial_state(), 1, 2, &cancel, |r, _| {
            results.push(r.clone())
        })
        .expect("run");
    let stored = (s1.iteration, s1.cumulative_passes, s1.profile_bytes());
    drop(e);
    let e = Engine::new(scenario(json)).expect("engine");
    let resumed = State::from_parts(stored.0, stored.1, &stored.2).expect("state");
    let end = e
        .run(resumed, 3, 2, &cancel, |r, _| results.push(r.clone()))
        .expect("run");
    assert_eq!(
        bytes_of(&results, &end),
        a,
        "resumed run equals the uninterrupted one bit for bit"
    );

    // Cancellation between iterations.
    let cancel = AtomicBool::new(false);
    let mut seen = 0;
    let end = e
        .run(e.initial_state(), 3, 2, &cancel, |r, _| {
            seen = r.iteration;
            cancel.store(true, Ordering::SeqCst);
        })
        .expect("run");
    assert_eq!((seen, end.iteration), (1, 1));
}

#[test]
fn freight_without_dampers_grows_fastest_near_the_pinned_pinned_wavelength() {
    // The paper (docs/model.md §8): freight on soft pads without dampers grows fastest near the
    // 0.025 m band, growth between 0.016 and 0.063 m. One iteration of 2e5 passages (the
    // paper's step). Asserted: the peak growth band lies within 0.0315–0.02 m.
    let e = Engine::new(scenario(
        r#"{"iterations": 1, "passes_per_iteration": 200000, "traffic": [{"train": "freight", "share": 1}]}"#,
    ))
    .expect("engine");
    let (r, _) = e.step(&e.initial_state(), 1).expect("step");
    let g = &r.growth_rate_per_pass;
    let peak = (0..g.len()).fold(0, |b, i| if g[i] > g[b] { i } else { b });
    let centre = bands()[peak].nominal_m;
    println!(
        "peak growth {:.2e} per pass at {centre} m; rates {:?}",
        g[peak], g
    );
    assert!((0.02..=0.0315).contains(&centre), "{centre}");
}

#[test]
fn initial_levels_without_the_engine_match_the_engine() {
    // The dashboard draws the initial spectrum from the spec alone; it must be the engine's.
    let s = scenario(
        r#"{"traffic":[{"train":"regional","share":1.0}],"initial_roughness":{"seed":7}}"#,
    );
    let cheap = railwear::engine::evolution::initial_levels_db(&s).expect("levels");
    let engine = Engine::new(s).expect("engine");
    assert_eq!(cheap, engine.initial_levels_db(), "bit-identical");
    assert_eq!(cheap.len(), 20);
    assert!(cheap.iter().all(|v| v.is_finite()));
}

/// A record file of the rail profile `heights` (0.5 mm samples) over samples `range`:
/// `distance_m,displacement_um`, every value printed exactly (shortest round trip).
fn record_csv(heights: &[f64], range: std::ops::Range<usize>) -> String {
    let mut s = String::from("distance_m,displacement_um\n");
    for i in range {
        s.push_str(&format!(
            "{},{}\n",
            i as f64 * PROFILE_DX_M,
            heights[i] * 1e6
        ));
    }
    s
}

#[test]
fn calibration_recovers_the_wear_coefficient_of_two_engine_made_measurements() {
    // docs/measured.md §Calibration. "Measurement" 1: the engine's synthetic rail (seed 7)
    // over the window and the pre-filter's zones each side, as a record file. "Measurement" 2:
    // that record as the initial profile of a freight job with K = 2.5 × the default, after
    // one wear step of 2e5 wheel passages, written out the same way. The calibration starts
    // from the default K and must find the true one within 2 % (the issue's tolerance; what
    // is left is the CSV round trip and the fit's tolerance, far below it).
    use railwear::engine::calibrate::{CalibrationInput, MeasuredPair, calibrate};
    use railwear::engine::context::ContextCache;
    use railwear::engine::record::{analyse, job_data};
    use railwear::engine::spec::{MeasuredMode, MeasuredRoughness};
    use railwear::physics::interrupt::Interrupt;
    use railwear::physics::measured::ProcessingParams;

    let params = ProcessingParams::default();
    let base = scenario(
        r#"{"traffic": [{"train": "freight", "share": 1}], "iterations": 1,
        "passes_per_iteration": 2e5, "initial_roughness": {"seed": 7}}"#,
    );
    let k_default = base.spec.wear.coefficient;
    let k_true = 2.5 * k_default;
    let synthetic = Engine::new(base.clone()).expect("engine");
    let window = synthetic.window();
    let zone = (0.75 * params.pre_filter.cutoff_m / PROFILE_DX_M).ceil() as usize;
    let range = window.start - zone..window.end + zone;
    let before_csv = record_csv(&synthetic.initial_profile().heights_m, range.clone());
    let (_, before, before_report) = analyse(before_csv.as_bytes(), &params).expect("before");
    let data = job_data(
        "before",
        &before,
        &params,
        MeasuredMode::Profile,
        base.spec.window_samples(),
    )
    .expect("job data");
    let mut spec = base.spec.clone();
    spec.initial_roughness.measured = Some(MeasuredRoughness {
        record: "before".into(),
        mode: MeasuredMode::Profile,
        data: Some(data),
    });
    let mut truth = spec.clone();
    truth.wear.coefficient = k_true;
    let engine = Engine::new(truth.validate().expect("truth")).expect("engine");
    let (_, after_state) = engine.step(&engine.initial_state(), 1).expect("step");
    let after_csv = record_csv(&after_state.heights_m, range);
    let (_, _, after_report) = analyse(after_csv.as_bytes(), &params).expect("after");

    let input = CalibrationInput {
        spec,
        measured: MeasuredPair {
            before_db: before_report.spectrum.level_db,
            after_db: after_report.spectrum.level_db,
            processing: params,
        },
        wheel_passages: 2e5,
        seeds: vec![7],
    };
    let fit = calibrate(&input, &ContextCache::new(2), 1, &Interrupt::new()).expect("fit");
    let k = fit.coefficient_kg_per_n_m;
    assert!(
        (k / k_true - 1.0).abs() < 0.02,
        "K = {k:e}, true {k_true:e} (default {k_default:e}); fit {fit:?}"
    );
    let [lo, hi] = fit.interval_95_kg_per_n_m;
    assert!(lo <= k && k <= hi, "{fit:?}");
    assert!(fit.rms_residual_db < 0.1, "{fit:?}");
    assert!(
        fit.bands.iter().any(|b| b.measured_growth_db.abs() > 0.5),
        "the test must have measurable growth: {fit:?}"
    );
    // Half the passages with the same growth means twice the K.
    let half = CalibrationInput {
        wheel_passages: 1e5,
        ..input
    };
    let fit2 = calibrate(&half, &ContextCache::new(2), 1, &Interrupt::new()).expect("fit");
    assert!(
        (fit2.coefficient_kg_per_n_m / (2.0 * k) - 1.0).abs() < 0.05,
        "{} vs 2 × {k}",
        fit2.coefficient_kg_per_n_m
    );
}
