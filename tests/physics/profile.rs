//! Unit checks of `railwear::physics::profile` (moved from the module itself: one test binary per
//! layer, no second compile of the library for its own tests).

use railwear::physics::profile::*;

#[test]
fn interpolation_and_windows() {
    let p = Profile {
        x0_m: 1.0,
        dx_m: 0.5,
        heights_m: vec![0.0, 2.0, 4.0, 1.0],
    };
    assert_eq!(p.height_at(1.25), 1.0);
    assert_eq!(p.height_at(2.0), 4.0);
    assert_eq!(p.height_at(2.25), 2.5);
    assert_eq!(p.height_at(-10.0), 0.0);
    assert_eq!(p.height_at(10.0), 1.0);
    assert!(p.height_at(f64::NAN).is_nan());
    assert_eq!(p.height_at(f64::INFINITY), 1.0);
    assert_eq!(p.window(1.5, 2.5), &[2.0, 4.0]);
    assert_eq!(p.window(1.4, 2.6), &[2.0, 4.0, 1.0]);
    assert_eq!(p.window(-5.0, 1.0), &[] as &[f64]);
    assert_eq!(p.window(0.0, 100.0).len(), 4);
    assert_eq!(p.window(2.0, 1.0).len(), 0);
    assert_eq!(p.window(f64::NAN, 1.0).len(), 0);
    let e = Profile {
        x0_m: 0.0,
        dx_m: 1.0,
        heights_m: vec![],
    };
    assert!(e.is_empty());
    assert!(e.height_at(0.0).is_nan());
    assert_eq!(e.window(0.0, 1.0).len(), 0);
    let bad = Profile {
        x0_m: 0.0,
        dx_m: 0.0,
        heights_m: vec![1.0],
    };
    assert!(bad.height_at(0.0).is_nan());
    // resampling: own spacing is exact, half spacing interpolates, too far is None
    assert_eq!(p.resampled(0.5, 4), Some(vec![0.0, 2.0, 4.0, 1.0]));
    assert_eq!(p.resampled(0.25, 3), Some(vec![0.0, 1.0, 2.0]));
    assert_eq!(p.resampled(0.5, 5), None);
    assert_eq!(p.resampled(0.0, 2), None);
    assert_eq!(bad.window(0.0, 1.0).len(), 0);
}
