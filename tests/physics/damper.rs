//! Unit checks of `railwear::physics::damper` (moved from the module itself: one test binary per
//! layer, no second compile of the library for its own tests).

use railwear::physics::damper::*;

/// The requested tuning is the absorber's natural frequency: the closed-form scale and an
/// independent bisection for the root of Re k*(2πf) = m(2πf)² agree within 1 % (in fact
/// to rounding) for every single-frequency design, where the old (f/1050 Hz)² rule was
/// off by several per cent at 500 Hz.
#[test]
fn requested_tunings_are_the_natural_frequencies() {
    for design in [
        DamperDesign::LumpedMass,
        DamperDesign::DiscreteBeam,
        DamperDesign::ContinuousBeam,
    ] {
        for f in [500.0, 800.0, 1100.0] {
            let p = DamperParams {
                tuning_hz: Some(f),
                ..DamperParams::with_design(design)
            };
            let actual = p.natural_frequency_hz(0.6).expect("a root");
            assert!(
                (actual / f - 1.0).abs() < 0.01,
                "{design:?} {f} Hz: {actual} Hz"
            );
            assert!(
                (actual / f - 1.0).abs() < 1e-9,
                "{design:?} {f} Hz: {actual} Hz"
            );
        }
    }
    // The old rule's error, for the record: 18 kg on the canonical elastomer scaled by
    // (500/1050)² resonates well away from 500 Hz.
    let e = Elastomer::default().scaled((500.0f64 / CANONICAL_TUNING_HZ).powi(2));
    let w = |f: f64| 2.0 * std::f64::consts::PI * f;
    let g = |f: f64| e.complex_stiffness(w(f)).re - 18.0 * w(f) * w(f);
    assert!(g(500.0) < 0.0, "the old rule tuned 18 kg below 500 Hz");
    let canonical = DamperParams::with_design(DamperDesign::LumpedMass);
    let f0 = canonical.natural_frequency_hz(0.6).expect("root");
    // The figure the docs and the report quote ("≈ 1027 Hz"), to its rounding.
    assert!((1026.5..1027.5).contains(&f0), "{f0}");
    assert_eq!(DamperParams::default().natural_frequency_hz(0.6), None);
}
use std::f64::consts::PI;

#[test]
fn canonical_elastomer_matches_model_md() {
    // docs/model.md §2: Im k*/k_d = 0.28, 0.36, 0.35, 0.31 at 100, 300, 1000, 3000 Hz and
    // Re k*/k_d from 1.14 to 2.02 (quoted to 2 digits: tolerance 0.01).
    let e = Elastomer::default();
    for (f, eta) in [(100.0, 0.28), (300.0, 0.36), (1000.0, 0.35), (3000.0, 0.31)] {
        let got = e.loss_factor(2.0 * PI * f);
        assert!((got - eta).abs() < 0.01, "{f} Hz: {got}");
    }
    let re100 = e.complex_stiffness(2.0 * PI * 100.0).re / e.static_stiffness_n_per_m;
    let re3k = e.complex_stiffness(2.0 * PI * 3000.0).re / e.static_stiffness_n_per_m;
    assert!((re100 - 1.14).abs() < 0.01, "{re100}");
    assert!((re3k - 2.02).abs() < 0.01, "{re3k}");
}

#[test]
fn two_frequency_masses_tune_to_their_frequencies() {
    // The tuning rule solved back: mass i on s_i·k* has Re(s_i k*(ω_i)) = m_i ω_i² at its
    // tuning (to rounding), and the canonical 18 kg at 1050 Hz needs s ≈ 1: the canonical
    // elastomer tunes 18 kg to 1027 Hz (docs/model.md §2), i.e. s within
    // (1050/1027)² − 1 = 4.5 % of 1, plus 0.5 % for rounding.
    let e = Elastomer::default();
    let tf = TwoFrequencyParams::default();
    let s = tf.elastomer_scales(&e);
    for ((&scale, &f), &m) in s.iter().zip(&tf.tunings_hz).zip(&tf.masses_kg) {
        let w = 2.0 * PI * f;
        let k = e.scaled(scale).complex_stiffness(w).re;
        assert!((k / (m * w * w) - 1.0).abs() < 1e-12);
    }
    assert!(s[0] < s[1], "{s:?}");
    let canonical = TwoFrequencyParams {
        masses_kg: [18.0, 18.0],
        tunings_hz: [CANONICAL_TUNING_HZ; 2],
        position_m: 0.3,
    };
    let s = canonical.elastomer_scales(&e)[0];
    assert!((s - 1.0).abs() < 0.05, "{s}");
}

#[test]
fn maxwell_limits() {
    // ω → 0: k·iωτ (a dashpot, no static force); ω → ∞: the spring alone.
    let m = MaxwellParams {
        stiffness_n_per_m: 2.0e8,
        damping_n_s_per_m: 1.0e5,
    };
    let low = m.complex_stiffness(1e-6);
    assert!((low.im / (2.0e8 * 1e-6 * 5e-4) - 1.0).abs() < 1e-6 && low.re.abs() < 1e-9);
    assert!((m.complex_stiffness(1e9).re / 2.0e8 - 1.0).abs() < 1e-6);
}

#[test]
fn layouts_sit_on_nodes_and_share_the_elastomer() {
    let p = DamperParams::with_design(DamperDesign::DiscreteBeam);
    let l = p.layout(50, 4, 0.15).expect("layout");
    assert_eq!(l.bodies.len(), 50);
    let total: f64 = l.attachments.iter().map(|a| a.fraction).sum();
    assert!((total - 50.0).abs() < 1e-12);
    assert_eq!(l.attachments[0].rail_node, 1);
    assert_eq!(l.attachments[1].rail_node, 3);
    let c = DamperParams::with_design(DamperDesign::ContinuousBeam).layout(50, 4, 0.15);
    let c = c.expect("layout");
    assert_eq!(c.attachments.len(), 201);
    // Point absorbers (clip 0): one rail node each, which must be a node.
    let point = |design| DamperParams {
        clip_length_m: 0.0,
        ..DamperParams::with_design(design)
    };
    let tf = point(DamperDesign::TwoFrequency);
    let l = tf.layout(50, 4, 0.15).expect("layout");
    assert_eq!(l.bodies.len(), 100);
    assert_eq!(l.attachments[0].rail_node, 2);
    assert_eq!(l.attachments[1].rail_node, 2);
    assert_eq!(l.attachments[3].body, 3);
    let lm = point(DamperDesign::LumpedMass);
    assert!(lm.layout(50, 3, 0.2).is_err());
    assert_eq!(
        lm.layout(50, 8, 0.075).expect("layout").attachments[1].rail_node,
        12
    );
    // The default 0.3 m clip, rigid blocks (the default clip model): one block a mass and bay,
    // centred at mid-span on its nearest node, its elastomer on the block (no point joint).
    let block = DamperParams::with_design(DamperDesign::LumpedMass);
    assert_eq!(block.clip_model, ClipModel::RigidBlock);
    let l = block.layout(50, 4, 0.15).expect("layout");
    assert_eq!(l.bodies.len(), 50);
    assert!(l.attachments.is_empty());
    assert!(matches!(
        l.bodies[1],
        DamperBody::Block { node: 6, centre_m, length_m, mass_kg, .. }
            if (centre_m - 0.9).abs() < 1e-12 && length_m == 0.3 && mass_kg == 18.0
    ));
    let l = DamperParams::with_design(DamperDesign::TwoFrequency)
        .layout(50, 4, 0.15)
        .expect("layout");
    assert_eq!(l.bodies.len(), 100);
    // The 0.3 m clip as shares at mid-span on 0.15 m elements: ¼, ½, ¼ at nodes 1, 2, 3 of
    // each bay, mass and elastomer alike; both two-frequency masses on the same three nodes.
    let shared = |design| DamperParams {
        clip_model: ClipModel::Shares,
        ..DamperParams::with_design(design)
    };
    let lm = shared(DamperDesign::LumpedMass);
    assert_eq!(lm.clip_length_m, 0.3);
    let l = lm.layout(50, 4, 0.15).expect("layout");
    assert_eq!(l.bodies.len(), 150);
    let first: Vec<(usize, f64)> = l.attachments[..3]
        .iter()
        .map(|a| (a.rail_node, a.fraction))
        .collect();
    let nodes: Vec<usize> = first.iter().map(|a| a.0).collect();
    assert_eq!(nodes, vec![1, 2, 3]);
    for ((_, got), want) in first.iter().zip([0.25, 0.5, 0.25]) {
        assert!((got - want).abs() < 1e-12, "{first:?}");
    }
    let mass: f64 = l
        .bodies
        .iter()
        .map(|b| match b {
            DamperBody::Mass { mass_kg, .. } => *mass_kg,
            _ => 0.0,
        })
        .sum();
    assert!((mass - 50.0 * 18.0).abs() < 1e-9, "{mass}");
    let tf = shared(DamperDesign::TwoFrequency);
    let l = tf.layout(50, 4, 0.15).expect("layout");
    assert_eq!(l.bodies.len(), 300);
    // A clip needs no node at its centre: 0.3 m on 0.2 m elements covers half of each of the
    // nodes at 0.2 and 0.4 m.
    let shares: Vec<(usize, f64)> = lm.layout(50, 3, 0.2).expect("layout").attachments[..2]
        .iter()
        .map(|a| (a.rail_node, a.fraction))
        .collect();
    assert_eq!(shares.len(), 2);
    assert!(
        shares.iter().all(|&(_, f)| (f - 0.5).abs() < 1e-12),
        "{shares:?}"
    );
}
