//! Unit checks of `railwear::engine::study::paired` (moved from the module itself: one test binary per
//! layer, no second compile of the library for its own tests).

use railwear::engine::study::paired::*;

#[test]
fn the_t_quantiles_match_the_tables() {
    // Two-sided 95 % values of any t table.
    for (dof, want) in [(1, 12.706), (2, 4.303), (4, 2.776), (7, 2.365), (30, 2.042)] {
        let q = t_quantile(dof).expect("quantile");
        assert!((q - want).abs() < 5e-4, "dof {dof}: {q}");
    }
    assert_eq!(t_quantile(0), None);
}

#[test]
fn unpaired_seeds_are_left_out_and_counted() {
    let a = [Some(3.0), None, Some(5.0), Some(f64::NAN), Some(7.0)];
    let b = [Some(1.0), Some(1.0), None, Some(1.0), Some(4.0)];
    // Pairs: seeds 0 and 4 → differences 2 and 3.
    let p = Paired::of(&a, &b).expect("paired");
    assert_eq!((p.pairs, p.mean), (2, 2.5));
    assert_eq!(Paired::of(&[None], &[Some(1.0)]), None);
    // One pair: a difference without an interval, never called.
    let one = Paired::of(&[Some(2.0)], &[Some(1.0)]).expect("one pair");
    assert_eq!((one.pairs, one.interval, one.called), (1, None, false));
}

#[test]
fn a_difference_is_called_only_when_its_interval_excludes_zero() {
    let p = Paired::of_differences(&[1.0, 2.0, 3.0]).expect("paired");
    let [lo, hi] = p.interval.expect("interval");
    // 2 ± 4.303 · 1/√3 = [−0.484, 4.484]: includes zero.
    let half = 4.302_652_7 / 3f64.sqrt();
    assert!((lo - (2.0 - half)).abs() < 1e-6, "{lo}");
    assert!((hi - (2.0 + half)).abs() < 1e-6, "{hi}");
    assert!(!p.called);
    let p = Paired::of_differences(&[2.0, 2.1, 1.9]).expect("paired");
    assert!(p.called, "{p:?}");
    // Identical runs: [0, 0] includes zero.
    let p = Paired::of_differences(&[0.0, 0.0]).expect("paired");
    assert_eq!((p.interval, p.called), (Some([0.0, 0.0]), false));
}
