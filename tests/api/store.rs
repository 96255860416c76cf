//! Unit checks of `railwear::service::store` (moved from the module itself: one test binary per
//! layer, no second compile of the library for its own tests).

use railwear::service::store::*;

#[test]
fn rfc3339_matches_known_dates() {
    assert_eq!(rfc3339(0), "1970-01-01T00:00:00.000Z");
    assert_eq!(rfc3339(951_782_400_123), "2000-02-29T00:00:00.123Z");
    assert_eq!(rfc3339(1_798_761_599_999), "2026-12-31T23:59:59.999Z");
}

#[test]
fn blobs_are_exact_and_keep_non_finite_values() {
    let v = [0.1, -0.0, f64::MIN_POSITIVE, f64::NAN, f64::INFINITY, 1e300];
    let back = blob_to_f64s(&f64s_to_blob(&v));
    assert_eq!(v.len(), back.len());
    for (a, b) in v.iter().zip(&back) {
        assert_eq!(a.to_bits(), b.to_bits());
    }
}

#[test]
fn job_ids_round_trip_and_refuse_other_text() {
    let id = JobId::new();
    assert_eq!(id.to_string().parse::<JobId>().ok(), Some(id));
    assert!("no-such-job".parse::<JobId>().is_err());
}
