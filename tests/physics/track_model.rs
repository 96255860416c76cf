//! Track model checks against independent truth (docs/model.md §1–3).
//!
//! Run in release mode (`cargo test --release`): the modal bases of the damped tracks take
//! seconds each.

use faer::Side;
use faer::prelude::*;
use railwear::physics::damper::{ClipModel, DamperDesign, MaxwellFormulation};
use railwear::physics::modal::{ModalBasis, ModalParams};
use railwear::physics::rail_loss::RailLossModel;
use railwear::physics::receptance::{
    DirectSolver, Route, find_pinned_pinned, log_frequencies, pinned_pinned_grid, point_receptances,
};
use railwear::physics::track::{Pads, TrackModel, TrackParams};

fn db(h: c64) -> f64 {
    20.0 * h.norm().log10()
}

/// Static rail deflection per newton at rail node `node`, m/N (Maxwell elements relaxed).
fn static_flexibility(model: &TrackModel, node: usize) -> f64 {
    let k = model.stiffness.to_dense();
    let llt = k.llt(Side::Lower).expect("static stiffness is SPD");
    let d = model.rail_w[node].expect("free node");
    let mut f = Mat::<f64>::zeros(model.ndof(), 1);
    f[(d, 0)] = 1.0;
    let u = llt.solve(&f);
    u[(d, 0)]
}

#[test]
fn static_deflection_matches_winkler_beam() {
    // docs/model.md §1: w = Fβ/(2s), s = (k_p k_b/(k_p+k_b))/0.6 m, β = (s/4EI)^¼: 0.952 mm (soft),
    // 0.843 mm (stiff) under 100 kN; the discrete FE model is within 8 % (≈1.00, 0.89 mm).
    for (pads, winkler_mm) in [(Pads::Soft, 0.952), (Pads::Stiff, 0.843)] {
        let p = TrackParams::canonical(pads, DamperDesign::None);
        let model = TrackModel::new(&p).expect("model");
        let kp = p.pad.stiffness_n_per_m;
        let kb = p.ballast.stiffness_n_per_m;
        let s = kp * kb / (kp + kb) / 0.6;
        let ei = p.rail.youngs_modulus_pa * p.rail.second_moment_m4;
        let beta = (s / (4.0 * ei)).powf(0.25);
        let analytic = 1e5 * beta / (2.0 * s);
        assert!((analytic * 1e3 - winkler_mm).abs() < 0.001, "{analytic}");
        let fe = 1e5 * static_flexibility(&model, model.nearest_node(15.0));
        println!(
            "{pads:?}: FE {:.4} mm, Winkler {:.4} mm",
            fe * 1e3,
            analytic * 1e3
        );
        assert!(
            (fe / analytic - 1.0).abs() < 0.08,
            "{pads:?}: {fe} vs {analytic}"
        );
    }
}

#[test]
fn low_frequency_receptance_is_the_static_flexibility() {
    // docs/model.md §3 asks for |H(50 Hz)| within 5 % of the static flexibility. Measured here: the
    // ratio is 1.060 (soft pads, no dampers; 1.090 with lumped-mass dampers, whose 900 kg add
    // inertia), and the independent analytic route (infinite Timoshenko beam on the same
    // discrete supports) gives the same 1.060 at 50 Hz: the track's first resonance (≈ 215 Hz
    // above a sleeper) already amplifies the response by 6 %. So the quasi-static limit is
    // checked at 5 Hz for every design (within 0.5 %: the dynamic amplification there is of
    // order (5/215)² ≈ 0.05 %, the rest is the sleeper-mass inertia), and at 50 Hz the
    // undamped FE must match the analytic route within 1 %.
    use railwear::physics::analytic::{
        Support, TimoshenkoBeam, discrete_support_receptance, stiffness_proportional_loss_factor,
        uniform_supports,
    };
    for design in DamperDesign::ALL {
        let model = TrackModel::new(&TrackParams::canonical(Pads::Soft, design)).expect("model");
        let node = model.nearest_node(15.0);
        let solver = DirectSolver::new(&model).expect("solver");
        let h =
            point_receptances(&model, Route::Direct(&solver), &[node], &[5.0, 50.0]).expect("h");
        let st = static_flexibility(&model, node);
        let r5 = h.curves[0][0].norm() / st;
        let r50 = h.curves[0][1].norm() / st;
        println!("{design:?}: |H|/static = {r5:.4} at 5 Hz, {r50:.4} at 50 Hz");
        assert!((r5 - 1.0).abs() < 0.005, "{design:?}: {r5}");
        if design == DamperDesign::None {
            let w = 2.0 * std::f64::consts::PI * 50.0;
            let beam = TimoshenkoBeam::uic60()
                .with_loss_factor(stiffness_proportional_loss_factor(0.02, 1000.0, w));
            let supports = uniform_supports(0.6, 0.6, 49, Support::soft_pad());
            let a = discrete_support_receptance(&beam, &supports, w, 15.0, 15.0).expect("analytic");
            let ratio = h.curves[0][1].norm() / a.norm();
            println!("FE/analytic at 50 Hz = {ratio:.4}");
            assert!((ratio - 1.0).abs() < 0.01, "{ratio}");
        }
    }
}

#[test]
fn modal_matches_direct_for_every_design_on_soft_pads() {
    modal_matches_direct_for_every_design(Pads::Soft);
}

#[test]
fn modal_matches_direct_for_every_design_on_stiff_pads() {
    modal_matches_direct_for_every_design(Pads::Stiff);
}

/// Every design, the clipped ones (lumped mass, two-frequency) under both clip models.
fn designs_and_clip_models() -> Vec<(DamperDesign, ClipModel)> {
    DamperDesign::ALL
        .into_iter()
        .flat_map(|d| match d {
            DamperDesign::LumpedMass | DamperDesign::TwoFrequency => {
                vec![(d, ClipModel::Shares), (d, ClipModel::RigidBlock)]
            }
            _ => vec![(d, ClipModel::default())],
        })
        .collect()
}

/// One pad stiffness of the check (two tests, so that the two halves run side by side).
fn modal_matches_direct_for_every_design(pads: Pads) {
    // docs/model.md §3: within 1 dB from 50 Hz to 2.5 kHz, dip included, above a sleeper and at
    // mid-span. 1 dB is the spec's tolerance; the measured worst case is printed. The routes
    // are compared with the same damping on both — the viscous (stiffness-proportional) rail;
    // the default constant loss is exact on the direct route and per mode on the modal one,
    // compared in tests/physics/rail_loss.rs.
    let freqs = log_frequencies(50.0, 2500.0, 300);
    let mut freqs_all = freqs.clone();
    freqs_all.extend(pinned_pinned_grid());
    {
        for (design, clip_model) in designs_and_clip_models() {
            let mut p = TrackParams::canonical(pads, design);
            p.damper.clip_model = clip_model;
            p.rail.loss_model = RailLossModel::StiffnessProportional;
            let model = TrackModel::new(&p).expect("model");
            let nodes = [model.nearest_node(15.0), model.nearest_node(15.3)];
            let solver = DirectSolver::new(&model).expect("solver");
            let basis = ModalBasis::new(&model, &ModalParams::default()).expect("basis");
            let d =
                point_receptances(&model, Route::Direct(&solver), &nodes, &freqs_all).expect("d");
            let m = point_receptances(&model, Route::Modal(&basis), &nodes, &freqs_all).expect("m");
            let mut worst = (0.0f64, 0.0);
            for c in 0..2 {
                for (i, f) in freqs_all.iter().enumerate() {
                    let e = (db(d.curves[c][i]) - db(m.curves[c][i])).abs();
                    if e > worst.0 {
                        worst = (e, *f);
                    }
                }
            }
            println!(
                "{pads:?} {design:?} ({clip_model:?}): {} roots, {} states, worst {:.3} dB at {:.0} Hz",
                basis.modes(),
                basis.states,
                worst.0,
                worst.1
            );
            assert!(worst.0 < 1.0, "{pads:?} {design:?}: {worst:?}");
        }
    }
}

#[test]
fn pinned_pinned_trends_of_the_paper() {
    // docs/model.md §3: just over 1000 Hz without dampers (≈1105 Hz soft, 1160 Hz stiff), deeper
    // with stiff pads; every damper design moves it lower and makes it shallower.
    let mut undamped = Vec::new();
    for pads in Pads::ALL {
        let mut rows = Vec::new();
        for design in DamperDesign::ALL {
            let model = TrackModel::new(&TrackParams::canonical(pads, design)).expect("model");
            let solver = DirectSolver::new(&model).expect("solver");
            let grid = pinned_pinned_grid();
            let h = point_receptances(
                &model,
                Route::Direct(&solver),
                &[model.nearest_node(15.0)],
                &grid,
            )
            .expect("h");
            let pp = find_pinned_pinned(&grid, &h.curves[0]).expect("a minimum");
            println!(
                "{pads:?} {design:?}: {:.0} Hz, {:.2} dB, prominence {:.1} dB",
                pp.frequency_hz, pp.level_db, pp.prominence_db
            );
            rows.push(pp);
        }
        let none = rows[0];
        let expect = if pads == Pads::Soft { 1105.0 } else { 1160.0 };
        // "about": 1 % (the canonical figures are quoted to 5 Hz).
        assert!(
            (none.frequency_hz / expect - 1.0).abs() < 0.01,
            "{pads:?}: {}",
            none.frequency_hz
        );
        for pp in &rows[1..] {
            assert!(pp.frequency_hz < none.frequency_hz, "{pads:?}: {pp:?}");
            assert!(pp.level_db > none.level_db, "{pads:?}: {pp:?}");
        }
        undamped.push(none);
    }
    assert!(
        undamped[1].level_db < undamped[0].level_db - 3.0,
        "{undamped:?}"
    );
}

#[test]
fn first_order_and_internal_mass_maxwell_agree() {
    // docs/model.md §2: the massless first-order Maxwell node against the second-order formulation
    // with a mass at each internal node. As that mass → 0 the two must coincide: with 0.002 kg
    // per bay (internal resonance ≈ 58 kHz) every level agrees within 0.02 dB from 50 Hz to
    // 2.5 kHz. With the paper's 0.2 kg (≈ 5.8 kHz) the inertia shifts the sharp absorber dip
    // slightly: measured worst 0.95 dB (lumped mass, at the 664 Hz dip), asserted < 1.5 dB.
    let freqs = log_frequencies(50.0, 2500.0, 200);
    for (design, clip_model) in designs_and_clip_models() {
        if design == DamperDesign::None {
            continue;
        }
        let mut p1 = TrackParams::canonical(Pads::Soft, design);
        p1.damper.clip_model = clip_model;
        let m1 = TrackModel::new(&p1).expect("model");
        let node = m1.nearest_node(15.0);
        let s1 = DirectSolver::new(&m1).expect("s");
        let h1 = point_receptances(&m1, Route::Direct(&s1), &[node], &freqs).expect("h");
        assert!(!m1.branches.is_empty());
        for (mass, tol) in [(0.002, 0.02), (0.2, 1.5)] {
            let mut p2 = p1;
            p2.damper.formulation = MaxwellFormulation::InternalMass {
                mass_per_bay_kg: mass,
            };
            let m2 = TrackModel::new(&p2).expect("model");
            assert!(m2.branches.is_empty());
            let s2 = DirectSolver::new(&m2).expect("s");
            let h2 = point_receptances(&m2, Route::Direct(&s2), &[node], &freqs).expect("h");
            let worst = h1.curves[0]
                .iter()
                .zip(&h2.curves[0])
                .map(|(a, b)| (db(*a) - db(*b)).abs())
                .fold(0.0, f64::max);
            println!(
                "{design:?} ({clip_model:?}): first-order vs internal mass {mass} kg, worst {worst:.3} dB"
            );
            assert!(worst < tol, "{design:?} {mass}: {worst}");
        }
    }
}

#[test]
fn fe_matches_the_analytic_discrete_support_receptance() {
    // docs/model.md §3 / appendix: infinite Timoshenko beam on the same 49 discrete supports
    // (Green's-function method) against the FE above-sleeper receptance, 100–2500 Hz, away from
    // the pinned–pinned dip (±8 %): median deviation ≤ 0.3 dB and none above 3 dB (the clamped
    // 30 m track's standing-wave ripples reach ≈ 2.6 dB near 900 Hz); pinned–pinned within
    // 2.5 %. The FE's stiffness-proportional rail damping is modelled by η = 0.02·f/1000 Hz.
    use railwear::physics::analytic::{
        Support, TimoshenkoBeam, discrete_support_receptance, stiffness_proportional_loss_factor,
        uniform_supports,
    };
    for pads in Pads::ALL {
        let model =
            TrackModel::new(&TrackParams::canonical(pads, DamperDesign::None)).expect("model");
        let node = model.nearest_node(15.0);
        let solver = DirectSolver::new(&model).expect("solver");
        let support = match pads {
            Pads::Soft => Support::soft_pad(),
            Pads::Stiff => Support::stiff_pad(),
        };
        let supports = uniform_supports(0.6, 0.6, 49, support);
        let analytic = |f: f64| {
            let w = 2.0 * std::f64::consts::PI * f;
            let beam = TimoshenkoBeam::uic60()
                .with_loss_factor(stiffness_proportional_loss_factor(0.02, 1000.0, w));
            discrete_support_receptance(&beam, &supports, w, 15.0, 15.0).expect("analytic")
        };
        let grid = pinned_pinned_grid();
        let fe_grid =
            point_receptances(&model, Route::Direct(&solver), &[node], &grid).expect("fe");
        let an_grid: Vec<c64> = grid.iter().map(|&f| analytic(f)).collect();
        let pp_fe = find_pinned_pinned(&grid, &fe_grid.curves[0]).expect("fe pp");
        let pp_an = find_pinned_pinned(&grid, &an_grid).expect("analytic pp");
        let freqs: Vec<f64> = log_frequencies(100.0, 2500.0, 400)
            .into_iter()
            .filter(|f| (f / pp_fe.frequency_hz - 1.0).abs() > 0.08)
            .collect();
        let fe = point_receptances(&model, Route::Direct(&solver), &[node], &freqs).expect("fe");
        let mut dev: Vec<f64> = freqs
            .iter()
            .zip(&fe.curves[0])
            .map(|(&f, h)| (db(*h) - db(analytic(f))).abs())
            .collect();
        dev.sort_by(f64::total_cmp);
        let median = dev[dev.len() / 2];
        let max = dev[dev.len() - 1];
        let shift = pp_fe.frequency_hz / pp_an.frequency_hz - 1.0;
        println!(
            "{pads:?}: median {median:.3} dB, max {max:.3} dB; pinned–pinned FE {} Hz, analytic {} Hz ({:+.2} %)",
            pp_fe.frequency_hz,
            pp_an.frequency_hz,
            100.0 * shift
        );
        assert!(median <= 0.3, "{pads:?}: median {median}");
        assert!(max <= 3.0, "{pads:?}: max {max}");
        assert!(shift.abs() <= 0.025, "{pads:?}: {shift}");
    }
}
