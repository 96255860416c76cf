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
    assert!(!e.resolved(1.0));
    assert_eq!(e.show(1.0, 1), "NaN");
}

#[test]
fn a_sign_is_resolved_only_by_a_consistent_ensemble() {
    assert!(Stat::of_any(&[0.20, 0.18, 0.22]).resolved(1.0));
    assert!(!Stat::of_any(&[0.3, -0.1, 0.25]).resolved(1.0));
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
