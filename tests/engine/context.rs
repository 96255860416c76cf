//! Unit checks of `railwear::engine::context` (moved from the module itself: one test binary per
//! layer, no second compile of the library for its own tests).

use railwear::engine::context::*;
use railwear::physics::damper::DamperDesign;
use railwear::physics::modal::ModalParams;
use railwear::physics::track::Pads;
use railwear::physics::track::TrackParams;
use std::sync::Arc;

#[test]
fn equal_parameters_give_equal_keys_and_any_change_a_new_one() {
    let a = TrackParams::canonical(Pads::Soft, DamperDesign::None);
    let m = ModalParams::default();
    assert_eq!(TrackKey::of(&a, &m), TrackKey::of(&a.clone(), &m));
    let mut b = a;
    b.sleeper_mass_kg = f64::from_bits(a.sleeper_mass_kg.to_bits() + 1);
    assert_ne!(TrackKey::of(&a, &m), TrackKey::of(&b, &m));
    let stiff = TrackParams::canonical(Pads::Stiff, DamperDesign::None);
    assert_ne!(TrackKey::of(&a, &m), TrackKey::of(&stiff, &m));
    let m2 = ModalParams {
        cutoff_hz: 6000.0,
        ..m
    };
    assert_ne!(TrackKey::of(&a, &m), TrackKey::of(&a, &m2));
}

#[test]
fn the_second_request_for_a_track_is_served_from_the_cache() {
    let cache = ContextCache::new(4);
    let t = TrackParams {
        bays: 20,
        ..TrackParams::canonical(Pads::Soft, DamperDesign::None)
    };
    let m = ModalParams::default();
    let (a, pa) = cache.get_or_build(&t, &m).expect("build");
    let (b, pb) = cache.get_or_build(&t, &m).expect("cached");
    assert_eq!((pa, pb), (Provenance::Built, Provenance::Cached));
    assert!(Arc::ptr_eq(&a, &b));
    assert_eq!((cache.builds(), cache.hits()), (1, 1));
}
