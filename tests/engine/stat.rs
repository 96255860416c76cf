//! Unit checks of `railwear::engine::stat` (moved from the module itself: one test binary per
//! layer, no second compile of the library for its own tests).

use railwear::engine::stat::*;

#[test]
fn statistics_match_hand_values() {
    let s = Stat::of(&[1.0, 2.0, 6.0]).expect("stat");
    assert_eq!((s.n, s.mean, s.min, s.max), (3, 3.0, 1.0, 6.0));
    // sd = sqrt(((−2)² + (−1)² + 3²)/2) = sqrt(7).
    assert!((s.sd - 7f64.sqrt()).abs() < 1e-15);
    assert_eq!(Stat::of(&[]), None);
    assert_eq!(Stat::of(&[1.0, f64::NAN]), None);
    assert_eq!(Stat::of(&[1.0]).map(|s| s.sd), Some(0.0));
    assert_eq!(Stat::of_any(&[1.0, 2.0, 6.0]), s);
}

#[test]
fn the_empty_case_of_of_any_is_nan_with_an_empty_range() {
    let e = Stat::of_any(&[]);
    assert_eq!(
        (e.n, e.sd, e.min, e.max),
        (0, 0.0, f64::INFINITY, f64::NEG_INFINITY)
    );
    assert!(e.mean.is_nan());
    assert!(!e.called());
    assert_eq!(e.show(1.0, 1), "NaN");
}

#[test]
fn a_sign_is_called_only_when_its_interval_excludes_zero() {
    // 0.20 ± 0.02 over 3 seeds: t₀.₉₇₅,₂ = 4.303, half-width 4.303 · 0.02 / √3 = 0.0497.
    let s = Stat::of_any(&[0.20, 0.18, 0.22]);
    let [lo, hi] = s.interval().expect("an interval");
    assert!(
        (0.2 - lo - 4.302_652_729_911_275 * 0.02 / 3f64.sqrt()).abs() < 1e-9,
        "{lo}"
    );
    assert!((hi - 0.2 - (0.2 - lo)).abs() < 1e-12);
    assert!(s.called());
    assert!(!Stat::of_any(&[0.3, -0.1, 0.25]).called());
    // One seed: no interval, never called.
    assert!(!Stat::of_any(&[5.0]).called());
    // The report's rule is the studies' rule: the same call on the same differences.
    for d in [
        &[0.3, 0.1, 0.25][..],
        &[0.5, -0.1, 0.2, 0.4],
        &[1.0, 1.1, 0.9, 1.0, 1.2],
    ] {
        let paired = railwear::engine::study::Paired::of_differences(d).expect("paired");
        assert_eq!(Stat::of_any(d).called(), paired.called, "{d:?}");
        assert_eq!(Stat::of_any(d).interval(), paired.interval, "{d:?}");
    }
    assert_eq!(Stat::of_any(&[1.0, 3.0]).show(10.0, 0), "20 ± 14 (10…30)");
}

#[test]
fn the_mode_counts_seeds_and_breaks_ties_towards_the_largest_value() {
    let m = Mode::of(&[0.04, 0.05, 0.04, 0.063, 0.04]).expect("mode");
    assert_eq!((m.value, m.seeds, m.of), (0.04, 3, 5));
    // Two each: the longer wavelength wins, whatever the order.
    assert_eq!(
        Mode::of(&[0.04, 0.05, 0.05, 0.04]).map(|m| m.value),
        Some(0.05)
    );
    assert_eq!(
        Mode::of(&[0.05, 0.04, 0.04, 0.05]).map(|m| m.value),
        Some(0.05)
    );
    assert_eq!(Mode::of(&[]), None);
    assert_eq!(Mode::of(&[0.04, f64::NAN]), None);
}
