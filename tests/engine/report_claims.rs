//! Unit checks of `railwear::report::claims` (moved from the module itself: one test binary per
//! layer, no second compile of the library for its own tests).

use railwear::engine::stat::Stat;
use railwear::physics::bands::BAND_COUNT;
use railwear::report::claims::*;

#[test]
fn a_difference_inside_the_seed_spread_is_within_scatter_not_agreement() {
    // Mean 0.2, values of both signs: its 95 % interval holds zero.
    let inside = Stat::of_any(&[1.0, -0.8, 0.5, -0.3, 0.6]);
    assert!(!inside.called());
    assert_eq!(sign_verdict(&inside, true), Verdict::WithinScatter);
    // Same sign in every seed, but the mean (0.4) within t·sd/√n (≈ 0.81) of zero.
    let wide = Stat::of_any(&[0.05, 0.1, 0.1, 0.2, 1.55]);
    assert!(wide.mean < wide.sd);
    assert_eq!(sign_verdict(&wide, true), Verdict::WithinScatter);
}

#[test]
fn a_difference_outside_the_seed_spread_agrees_or_disagrees_by_its_sign() {
    let outside = Stat::of_any(&[2.0, 2.4, 1.8, 2.2, 2.1]);
    assert!(outside.called());
    assert_eq!(sign_verdict(&outside, true), Verdict::Agree);
    assert_eq!(sign_verdict(&outside, false), Verdict::Disagree);
    let neg = Stat::of_any(&[-2.0, -2.4, -1.8]);
    assert_eq!(sign_verdict(&neg, true), Verdict::Disagree);
    assert_eq!(sign_verdict(&Stat::of_any(&[]), true), Verdict::NotRun);
}

#[test]
fn stat_has_the_sample_standard_deviation() {
    let s = Stat::of_any(&[1.0, 2.0, 3.0, 4.0]);
    assert_eq!(s.mean, 2.5);
    // Σ(x − 2.5)² = 5, n − 1 = 3.
    assert!((s.sd - (5.0f64 / 3.0).sqrt()).abs() < 1e-15);
    assert_eq!((s.min, s.max, s.n), (1.0, 4.0, 4));
}

#[test]
fn verdicts_of_several_cases_combine_to_partly_when_they_differ() {
    use Verdict::*;
    assert_eq!(combine(&[Agree, Agree]), Agree);
    assert_eq!(combine(&[Disagree, Disagree, NotRun]), Disagree);
    assert_eq!(combine(&[WithinScatter, WithinScatter]), WithinScatter);
    assert_eq!(combine(&[Agree, WithinScatter]), Partly);
    assert_eq!(combine(&[Agree, Disagree]), Partly);
    // One case contradicts and none supports: a disagreement.
    assert_eq!(combine(&[Disagree, WithinScatter]), Disagree);
    assert_eq!(combine(&[]), NotRun);
}

#[test]
fn sub_claims_one_of_three_is_a_disagreement() {
    assert_eq!(by_subclaims(3, 3), Verdict::Agree);
    assert_eq!(by_subclaims(2, 3), Verdict::Partly);
    assert_eq!(by_subclaims(1, 3), Verdict::Disagree);
    assert_eq!(by_subclaims(0, 3), Verdict::Disagree);
}

#[test]
fn the_speed_progression_claim_can_come_out_either_way() {
    // Band indices: lower = longer wavelength; ordered freight, regional, ICE.
    assert!(is_progression(&[11, 10, 10]));
    assert!(is_progression(&[11, 10, 9]));
    assert!(!is_progression(&[11, 11, 11]));
    assert!(!is_progression(&[10, 11, 9]));
    assert_eq!(progression_verdict(10, 10), Verdict::Disagree);
    assert_eq!(progression_verdict(0, 10), Verdict::Agree);
    assert_eq!(progression_verdict(3, 10), Verdict::Partly);
}

#[test]
fn designs_are_significantly_different_only_when_resolved_and_large() {
    let large = Stat::of_any(&[0.20, 0.18, 0.22, 0.19, 0.21]);
    assert_eq!(designs_verdict(&large), Verdict::Disagree);
    let small = Stat::of_any(&[0.05, 0.04, 0.06, 0.05, 0.05]);
    assert_eq!(designs_verdict(&small), Verdict::Agree);
    let noisy = Stat::of_any(&[0.30, -0.10, 0.25, -0.2, 0.1]);
    assert_eq!(designs_verdict(&noisy), Verdict::WithinScatter);
}

#[test]
fn the_corrugation_peak_ignores_bands_outside_0063_to_0016_m() {
    // Positions 6 (0.063 m) to 12 (0.016 m); 0.08 m and 0.0125 m are outside.
    let mut levels = [0.0; BAND_COUNT];
    (levels[5], levels[6], levels[8], levels[12], levels[13]) = (50.0, 30.0, 40.0, 35.0, 60.0);
    assert_eq!(corrugation_peak(&levels), 40.0);
}

#[test]
fn an_antiresonance_is_found_with_its_prominence() {
    let f: Vec<f64> = (0..=60).map(|i| 1400.0 + 10.0 * i as f64).collect();
    // A 4 dB deep dip with its minimum at 1577 Hz: −200 + min(((f − 1577)/30)², 4) dB.
    let db: Vec<f64> = f
        .iter()
        .map(|x| -200.0 + ((x - 1577.0) / 30.0).powi(2).min(4.0))
        .collect();
    let (fmin, prom) = antiresonance(&f, &db, 1400.0, 2100.0).expect("minimum");
    assert!((fmin - 1580.0).abs() < 10.5, "{fmin}");
    assert!(prom > 3.0 && prom <= 4.0 + 1e-9, "{prom}");
    let (lo, hi) = JUST_BELOW_2000_HZ;
    assert!(!(lo..hi).contains(&fmin));
}
