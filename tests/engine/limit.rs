//! Unit checks of `railwear::engine::limit` (moved from the module itself: one test binary per
//! layer, no second compile of the library for its own tests).

use railwear::engine::limit::*;
use railwear::physics::bands::{ISO3095_LIMIT_DB, nominal_centres_m};

fn it(passes: f64, levels: &[f64], growth: f64) -> IterationLevels {
    IterationLevels {
        cumulative_passes: passes,
        roughness_db: levels.to_vec(),
        growth_per_pass: vec![growth; levels.len()],
    }
}

#[test]
fn days_follow_from_the_passages_and_the_band_is_the_first_to_cross() {
    let mut below: Vec<f64> = ISO3095_LIMIT_DB.iter().map(|l| l - 4.0).collect();
    below[12] = ISO3095_LIMIT_DB[12] - 1.0;
    let mut after = below.clone();
    // Band 12 crosses after 1/3 of the iteration (−1 → +2 dB), band 3 at its end.
    after[12] = ISO3095_LIMIT_DB[12] + 2.0;
    after[3] = ISO3095_LIMIT_DB[3];
    let c = crossing(&below, &[it(3e5, &after, 1e-6)], Some(2000.0));
    assert_eq!(c.passes_to_limit, Some(1e5));
    assert_eq!(c.days_to_limit, Some(50.0));
    assert_eq!(c.band_m, Some(nominal_centres_m()[12]));
    assert!(!c.extrapolated);
    let none = crossing(&below, &[it(3e5, &below, 0.0)], Some(2000.0));
    assert_eq!((none.passes_to_limit, none.days_to_limit), (None, None));
    assert_eq!(days(Some(1e5), None), None);
}

#[test]
fn passages_to_the_limit_are_interpolated_or_extrapolated() {
    let lim = ISO3095_LIMIT_DB;
    let below: Vec<f64> = lim.iter().map(|l| l - 10.0).collect();
    // Band 5 crosses between the first (−4 dB) and second (+2 dB) iteration.
    let mut l1 = below.clone();
    l1[5] = lim[5] - 4.0;
    let mut l2 = below.clone();
    l2[5] = lim[5] + 2.0;
    let it = |n: f64, l: &Vec<f64>| IterationLevels {
        cumulative_passes: n,
        roughness_db: l.clone(),
        growth_per_pass: vec![1e-6; railwear::physics::bands::BAND_COUNT],
    };
    let (n, extrapolated) = passes_to_limit(&below, &[it(1e5, &l1), it(2e5, &l2)]);
    assert!(!extrapolated);
    // Level −4 → +2 dB over 1e5 passages crosses 0 after 4/6 of them.
    assert!((n.expect("crossed") - (1e5 + 1e5 * 4.0 / 6.0)).abs() < 1e-6);
    // Not crossed: band 5 is 4 dB below at 1e5 and grows at γ = 1e-6 (8.686e-6 dB/passage).
    let (n, extrapolated) = passes_to_limit(&below, &[it(1e5, &l1)]);
    assert!(extrapolated);
    assert!((n.expect("extrapolated") - (1e5 + 4.0 / (DB_PER_NEPER * 1e-6))).abs() < 1e-3);
}
