//! Unit checks of `railwear::physics::parallel` (moved from the module itself: one test binary per
//! layer, no second compile of the library for its own tests).

use railwear::physics::parallel::*;

#[test]
fn results_come_back_in_task_order_for_any_thread_count() {
    for threads in [0, 1, 2, 5, 40] {
        let out = map_indexed(17, threads, |i| i * i);
        assert_eq!(out, (0..17).map(|i| i * i).collect::<Vec<_>>());
    }
    assert!(map_indexed(0, 2, |i| i).is_empty());
}
