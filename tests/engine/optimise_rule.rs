//! Unit checks of `railwear::engine::optimise::rule` (moved from the module itself: one test binary per
//! layer, no second compile of the library for its own tests).

use railwear::engine::optimise::rule::*;
use railwear::engine::optimise::spec::Direction;

#[test]
fn feasible_beats_infeasible_and_the_order_is_kept() {
    let min = Direction::Minimise;
    assert!(cost(min, Some(1e12), 0.0) < cost(min, Some(-1e12), 1e-9));
    assert!(cost(min, Some(1e-7), 0.0) < cost(min, Some(2e-7), 0.0));
    assert!(cost(Direction::Maximise, Some(2e8), 0.0) < cost(Direction::Maximise, Some(1e8), 0.0));
    assert!(cost(min, Some(0.0), 0.1) < cost(min, Some(0.0), 0.2));
    assert!(cost(min, Some(0.0), 1e6) < cost(min, None, 0.0));
    assert_eq!(violation(Some(3.0), Some(4.0), None), 0.25);
    assert_eq!(violation(Some(30.0), None, Some(20.0)), 0.5);
    assert_eq!(violation(Some(5.0), Some(4.0), Some(6.0)), 0.0);
    assert_eq!(violation(None, Some(4.0), None), f64::INFINITY);
}
