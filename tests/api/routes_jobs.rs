//! Unit checks of `railwear::service::routes::jobs` (moved from the module itself: one test binary per
//! layer, no second compile of the library for its own tests).

use railwear::service::error::ApiError;
use railwear::service::routes::jobs::*;

#[test]
fn non_finite_inputs_are_refused() {
    assert!(matches!(
        parse_job_body(br#"{"passes_per_iteration": NaN}"#),
        Err(ApiError::MalformedJson(_))
    ));
    assert!(matches!(
        parse_job_body(br#"{"passes_per_iteration": Infinity}"#),
        Err(ApiError::MalformedJson(_))
    ));
    match parse_job_body(br#"{"passes_per_iteration": 1e400}"#) {
        Err(ApiError::Validation { field, .. }) => assert_eq!(field, "passes_per_iteration"),
        other => panic!("expected 422, got {other:?}"),
    }
    match parse_job_body(br#"{"passes_per_iteration": "inf"}"#) {
        Err(ApiError::Validation { field, .. }) => assert_eq!(field, "passes_per_iteration"),
        other => panic!("expected 422, got {other:?}"),
    }
}
