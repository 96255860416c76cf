//! Unit checks of `railwear::physics::interrupt` (moved from the module itself: one test binary per
//! layer, no second compile of the library for its own tests).

use railwear::physics::interrupt::*;

#[test]
fn every_clone_sees_the_flag() {
    let a = Interrupt::new();
    let b = a.clone();
    assert!(!b.is_set());
    a.set();
    assert!(b.is_set());
}
