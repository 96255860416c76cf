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

/// A cache bounded in memory keeps what fits its budget: with room for one context of two it
/// holds one, and asking for both in turn builds again; with room for both, both stay. The
/// weight is the context's heap size, at least its mode shapes.
#[test]
fn a_memory_budget_keeps_what_fits() {
    let m = ModalParams::default();
    let soft = TrackParams {
        bays: 20,
        ..TrackParams::canonical(Pads::Soft, DamperDesign::None)
    };
    let stiff = TrackParams {
        bays: 20,
        ..TrackParams::canonical(Pads::Stiff, DamperDesign::None)
    };
    let probe = ContextCache::new(2);
    let (a, _) = probe.get_or_build(&soft, &m).expect("soft");
    let (b, _) = probe.get_or_build(&stiff, &m).expect("stiff");
    let shapes = |c: &TrackContext| {
        let s = &c.basis().output_shapes;
        s.nrows() * s.ncols() * 16
    };
    assert!(a.heap_bytes() >= shapes(&a) && b.heap_bytes() >= shapes(&b));
    let larger = a.heap_bytes().max(b.heap_bytes()) as u64;
    let both = (a.heap_bytes() + b.heap_bytes()) as u64;

    let one = ContextCache::with_budget_bytes(larger + larger / 4);
    for t in [&soft, &stiff, &soft, &stiff] {
        one.get_or_build(t, &m).expect("build");
        assert!(one.len() <= 1, "{} contexts held", one.len());
    }
    assert!(one.builds() >= 3, "{} builds", one.builds());

    let two = ContextCache::with_budget_bytes(both + both / 4);
    two.get_or_build(&soft, &m).expect("soft");
    two.get_or_build(&stiff, &m).expect("stiff");
    let (_, again) = two.get_or_build(&soft, &m).expect("soft again");
    assert_eq!((again, two.builds(), two.len()), (Provenance::Cached, 2, 2));

    // A budget below one context: built and returned, never kept.
    let none = ContextCache::with_budget_bytes(1);
    let (c, p) = none.get_or_build(&soft, &m).expect("soft");
    assert_eq!((p, none.len()), (Provenance::Built, 0));
    assert_eq!(c.key(), a.key());
}
