//! Unit checks of `railwear::service::routes::spectra` (moved from the module itself: one test binary per
//! layer, no second compile of the library for its own tests).

use railwear::physics::bands::BAND_COUNT;
use railwear::service::routes::spectra::*;
use railwear::service::store::SpectraRow;

#[test]
fn non_finite_values_become_null() {
    let mut r = vec![1.0; BAND_COUNT];
    r[3] = f64::NEG_INFINITY;
    r[4] = f64::NAN;
    let rows = vec![SpectraRow {
        iteration: 1,
        cumulative_passes: 1e4,
        roughness_db: r,
        growth_per_pass: vec![],
        force_db: vec![],
    }];
    let (_, _, values) = matrix(&rows, |r| Some(r.roughness_db.as_slice()));
    assert_eq!(values[2], vec![Some(1.0)]);
    assert_eq!(values[3], vec![None]);
    assert_eq!(values[4], vec![None]);
    let json = serde_json::to_string(&values[3]).expect("json");
    assert_eq!(json, "[null]");
    // A missing spectrum (short BLOB) is null too, never a panic.
    let (_, _, values) = matrix(&rows, |r| Some(r.growth_per_pass.as_slice()));
    assert_eq!(values[0], vec![None]);
}
