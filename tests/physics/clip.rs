//! Absorbers clipped over a length of rail (docs/model.md §2.2): the mass and elastomer shared
//! by the rail nodes the clip covers.

use railwear::engine::decay::{DecayOptions, track_decay};
use railwear::physics::damper::{ClipModel, DamperBody, DamperDesign};
use railwear::physics::receptance::{
    DirectSolver, Route, find_pinned_pinned, log_frequencies, pinned_pinned_grid, point_receptances,
};
use railwear::physics::track::{DofKind, Pads, SymTriplets, TrackModel, TrackParams};

fn clipped(pads: Pads, design: DamperDesign, clip_m: f64) -> TrackParams {
    let mut p = TrackParams::canonical(pads, design);
    p.damper.clip_length_m = clip_m;
    p.damper.clip_model = ClipModel::Shares;
    p
}

fn modelled(pads: Pads, design: DamperDesign, clip_m: f64, model: ClipModel) -> TrackParams {
    let mut p = clipped(pads, design, clip_m);
    p.damper.clip_model = model;
    p
}

#[test]
fn a_clip_shares_the_mass_and_keeps_the_tuning() {
    // The shares of a 0.3 m clip on 0.15 m elements are ¼, ½, ¼ of the mass and of the
    // elastomer at the three nodes it covers; the total mass and the rigid-rail tuning
    // (Σk/Σm) are those of the point absorber (1e-12 relative: a sum of three shares).
    for design in [DamperDesign::LumpedMass, DamperDesign::TwoFrequency] {
        let point = clipped(Pads::Soft, design, 0.0);
        let clip = clipped(Pads::Soft, design, 0.3);
        let le = point.sleeper_spacing_m / point.elements_per_bay as f64;
        let lp = point
            .damper
            .layout(point.bays, point.elements_per_bay, le)
            .expect("layout");
        let lc = clip
            .damper
            .layout(clip.bays, clip.elements_per_bay, le)
            .expect("layout");
        let mass = |l: &railwear::physics::damper::DamperLayout| -> f64 {
            l.bodies
                .iter()
                .map(|b| match b {
                    DamperBody::Mass { mass_kg, .. } => *mass_kg,
                    DamperBody::Block { mass_kg, .. } => *mass_kg,
                    DamperBody::Beam { .. } => 0.0,
                })
                .sum()
        };
        let fractions = |l: &railwear::physics::damper::DamperLayout| -> f64 {
            l.attachments.iter().map(|a| a.fraction).sum()
        };
        assert_eq!(lc.bodies.len(), 3 * lp.bodies.len(), "{design:?}");
        assert!((mass(&lc) / mass(&lp) - 1.0).abs() < 1e-12, "{design:?}");
        assert!((fractions(&lc) / fractions(&lp) - 1.0).abs() < 1e-12);
        let per_bay = lc.bodies.len() / clip.bays;
        let shares: Vec<f64> = lc.bodies[..per_bay]
            .iter()
            .map(|b| match b {
                DamperBody::Mass { mass_kg, .. } => *mass_kg,
                DamperBody::Block { mass_kg, .. } => *mass_kg,
                DamperBody::Beam { .. } => 0.0,
            })
            .collect();
        println!("{design:?}: per-bay masses {shares:?}");
        // Every share has its point absorber's elastomer-to-mass ratio (so its tuning): the
        // point layout's joints, in order, repeat once per share.
        let shares_per_absorber = lc.attachments.len() / lp.attachments.len();
        assert_eq!(shares_per_absorber, 3);
        let ratio = |a: &railwear::physics::damper::Attachment, b: &DamperBody| match b {
            DamperBody::Mass { mass_kg, .. } => a.fraction / mass_kg,
            DamperBody::Block { .. } | DamperBody::Beam { .. } => f64::NAN,
        };
        let per_point_bay = lp.attachments.len() / point.bays;
        for (i, (a, b)) in lc.attachments.iter().zip(&lc.bodies).enumerate() {
            let j = i % per_point_bay;
            let expected = ratio(&lp.attachments[j], &lp.bodies[j]);
            assert!(
                (ratio(a, b) / expected - 1.0).abs() < 1e-12,
                "{design:?} joint {i}: {} vs {expected}",
                ratio(a, b)
            );
        }
        // A zero clip is the point absorber exactly.
        assert_eq!(
            clipped(Pads::Soft, design, 0.0)
                .damper
                .layout(point.bays, point.elements_per_bay, le),
            Ok(lp)
        );
    }
    // A clip that leaves the bay is an error naming the absorber.
    let bad = clipped(Pads::Soft, DamperDesign::LumpedMass, 0.6 + 1e-3);
    assert!(bad.validate().is_err());
}

#[test]
#[ignore = "a measurement printed for docs/model.md §2.2 (32 solves), not a check; run with --ignored"]
fn the_clip_length_on_decay_and_pinned_pinned() {
    // Measured, printed for docs/model.md §2.2: the 1000–1600 Hz decay rates and the
    // 500–2000 Hz mean (default decay options: 100 bays of 16 elements, so a 0.3 m clip
    // covers 9 nodes) and the pinned–pinned dip above a sleeper and at mid-span (50 bays, 4
    // elements per bay), for clips of 0, 0.15, 0.3 and 0.45 m.
    for pads in [Pads::Soft, Pads::Stiff] {
        for design in [DamperDesign::LumpedMass, DamperDesign::TwoFrequency] {
            for (clip, clip_model) in [
                (0.0, ClipModel::Shares),
                (0.15, ClipModel::Shares),
                (0.3, ClipModel::Shares),
                (0.45, ClipModel::Shares),
                (0.15, ClipModel::RigidBlock),
                (0.3, ClipModel::RigidBlock),
                (0.45, ClipModel::RigidBlock),
            ] {
                let p = modelled(pads, design, clip, clip_model);
                let d = track_decay(&p, &DecayOptions::default()).expect("decay");
                let band = |f: f64| {
                    d.band_centre_hz
                        .iter()
                        .position(|&c| (c - f).abs() < 1.0)
                        .map(|i| d.decay_rate_db_per_m[i])
                        .expect("band")
                };
                let model = TrackModel::new(&p).expect("model");
                let solver = DirectSolver::new(&model).expect("solver");
                let grid = pinned_pinned_grid();
                let nodes = [model.nearest_node(15.0), model.nearest_node(15.3)];
                let h = point_receptances(&model, Route::Direct(&solver), &nodes, &grid)
                    .expect("receptance");
                let pp: Vec<String> = h
                    .curves
                    .iter()
                    .map(|c| {
                        find_pinned_pinned(&grid, c).map_or("–".into(), |m| {
                            format!("{:.0} Hz ({:.1} dB)", m.frequency_hz, m.prominence_db)
                        })
                    })
                    .collect();
                println!(
                    "{pads:?} {design:?} clip {clip:.2} m {}: decay 1000 {:.2} 1250 {:.2} 1600 {:.2} mean {:.2} dB/m; pp sleeper {} mid-span {}",
                    clip_model.name(),
                    band(1000.0),
                    band(1250.0),
                    band(1600.0),
                    d.mean_500_2000_db_per_m,
                    pp[0],
                    pp[1]
                );
            }
        }
    }
}

/// The rigid clip blocks' elastomer branches of `p`: (branch, its body DOF) for every branch.
fn rigid(p: &TrackParams) -> TrackModel {
    let mut p = *p;
    p.damper.clip_model = ClipModel::RigidBlock;
    TrackModel::new(&p).expect("model")
}

/// The diagonal entry (dof, dof) of an assembled matrix.
fn diagonal(m: &SymTriplets, dof: usize) -> f64 {
    m.entries
        .iter()
        .filter(|&&(i, j, _)| i == dof && j == dof)
        .map(|e| e.2)
        .sum()
}

/// The pitch DOFs of the rigid blocks (a lumped or two-frequency layout has no beam, so every
/// damper rotation is a block's pitch).
fn block_pitch_dofs(model: &TrackModel) -> Vec<usize> {
    (0..model.ndof())
        .filter(|&d| matches!(model.kinds[d], DofKind::DamperTheta(_)))
        .collect()
}

#[test]
fn a_rigid_clip_block_sees_a_rigid_rail_motion_exactly() {
    // The block's elastomer acts on its heave minus the rail's mean displacement over the clip
    // (Maxwell branches) and its pitch minus the rail's mean slope (a Kelvin–Voigt element in
    // the stiffness and damping matrices; docs/model.md §2.2). The rail's interpolation
    // reproduces a rigid-body motion (w = u + φ(x − c), θ = φ) exactly, and so must the
    // projection: with the block at rest every heave branch reads −u, and the pitch joint's
    // force on the block's pitch DOF t is (K q)_t = K_tt·(0 − φ) (the pitch DOF enters no
    // other term), likewise for the damping, to rounding (1e-12 relative for a branch, 1e-11
    // for the pitch: a sum over the row's rail terms). Checked on the pass
    // mesh (0.15 m elements: the 0.3 m clip's ends on element midpoints) and on a clip whose
    // ends fall inside elements (0.25 m on 0.075 m elements), for both clipped designs.
    let (u, phi) = (1.3e-4, -2.1e-4);
    for (design, clip, epb) in [
        (DamperDesign::LumpedMass, 0.3, 4),
        (DamperDesign::LumpedMass, 0.25, 8),
        (DamperDesign::TwoFrequency, 0.3, 4),
    ] {
        let mut p = clipped(Pads::Soft, design, clip);
        p.elements_per_bay = epb;
        let model = rigid(&p);
        let le = model.element_length_m;
        let centres: Vec<f64> = (0..p.bays)
            .map(|b| b as f64 * p.sleeper_spacing_m + 0.3)
            .collect();
        let mut q = vec![0.0; model.ndof()];
        let field = |c: f64, q: &mut [f64]| {
            for node in 0..model.rail_nodes() {
                if let Some(w) = model.rail_w[node] {
                    q[w] = u + phi * (node as f64 * le - c);
                }
                if let Some(t) = model.rail_theta[node] {
                    q[t] = phi;
                }
            }
        };
        // Two-frequency: two blocks per bay, each with 2 Maxwell elements on its heave.
        let per_bay = model.branches.len() / p.bays;
        assert_eq!(per_bay % 2, 0, "{design:?}: {per_bay} branches per bay");
        for (b, c) in centres.iter().enumerate().skip(1).take(p.bays - 2) {
            field(*c, &mut q);
            for (i, br) in model.branches[b * per_bay..(b + 1) * per_bay]
                .iter()
                .enumerate()
            {
                let g = br.relative(|j| q[j]);
                assert!(
                    (g + u).abs() <= 1e-12 * u.abs(),
                    "{design:?} clip {clip} bay {b} branch {i}: {g} against {}",
                    -u
                );
            }
        }
        let pitch = block_pitch_dofs(&model);
        assert_eq!(
            pitch.len(),
            p.bays * per_bay / 2,
            "{design:?}: one pitch DOF a block"
        );
        let (kq, cq) = (model.stiffness.mul_vec(&q), model.damping.mul_vec(&q));
        for &t in &pitch {
            for (what, m, y) in [
                ("stiffness", &model.stiffness, &kq),
                ("damping", &model.damping, &cq),
            ] {
                let read = y[t] / diagonal(m, t);
                assert!(
                    (read + phi).abs() <= 1e-11 * phi.abs(),
                    "{design:?} clip {clip} pitch DOF {t} ({what}): {read} against {}",
                    -phi
                );
            }
        }
    }
}

#[test]
fn a_rigid_clip_block_keeps_the_tuning_and_pitches_at_it() {
    // A uniform block on a uniform elastomer: heave on the point absorber's Maxwell elastomer,
    // mass m; pitch inertia m ℓ²/12 on a Kelvin–Voigt element ℓ²/12 × (Re k*(ω_t),
    // Im k*(ω_t)/ω_t) at the rigid-rail tuning ω_t (the root of Re k*(ω) = m ω²). So on a rigid
    // rail the block pitches at the frequency it heaves at, with the elastomer's loss there
    // (exact ratios: 1e-12, the tuning's bisection to 1e-12).
    let p = clipped(Pads::Soft, DamperDesign::LumpedMass, 0.3);
    let model = rigid(&p);
    let per_bay = model.branches.len() / p.bays;
    assert_eq!(per_bay, 2);
    let point = TrackModel::new(&clipped(Pads::Soft, DamperDesign::LumpedMass, 0.0)).expect("m");
    let l2 = 0.3f64 * 0.3 / 12.0;
    for i in 0..2 {
        let heave = &model.branches[i];
        let k0 = point.branches[i].stiffness_n_per_m;
        let c0 = point.branches[i].damping_n_s_per_m;
        assert!((heave.stiffness_n_per_m / k0 - 1.0).abs() < 1e-12);
        assert!((heave.damping_n_s_per_m / c0 - 1.0).abs() < 1e-12);
    }
    let w = model.branches[0].coords[0].0;
    let t = block_pitch_dofs(&model)[0];
    assert!((diagonal(&model.mass, w) - 18.0).abs() < 1e-12);
    let inertia = diagonal(&model.mass, t);
    assert!((inertia / (18.0 * l2) - 1.0).abs() < 1e-12);
    assert!((model.total_mass_kg - point.total_mass_kg).abs() < 1e-9);
    let f_t = p
        .damper
        .natural_frequency_hz(p.sleeper_spacing_m)
        .expect("tuning");
    let w_t = 2.0 * std::f64::consts::PI * f_t;
    let pitch_stiffness = diagonal(&model.stiffness, t);
    assert!(
        (pitch_stiffness / (inertia * w_t * w_t) - 1.0).abs() < 1e-9,
        "pitch resonance {} Hz against the tuning {f_t} Hz",
        (pitch_stiffness / inertia).sqrt() / (2.0 * std::f64::consts::PI)
    );
    let k = p
        .damper
        .tuned_elastomer(p.sleeper_spacing_m)
        .complex_stiffness(w_t);
    let pitch_damping = diagonal(&model.damping, t);
    assert!((pitch_damping / (l2 * k.im / w_t) - 1.0).abs() < 1e-12);
}

#[test]
fn a_rigid_clip_block_converges_under_mesh_refinement() {
    // The shares model spreads the absorber over the nodes its clip covers, so it depends on
    // the mesh (a 0.15 m clip on 0.15 m elements is the point absorber); the rigid block
    // integrates the rail's interpolation over the clip and converges. Mid-span receptance of
    // the soft-pad lumped absorber, 800–1600 Hz (the pinned–pinned region the clip changes):
    // the 4-element mesh of the pass against 16 elements within 1 dB, and 8 closer than 4.
    let freqs = log_frequencies(800.0, 1600.0, 60);
    let curve = |epb: usize| {
        let mut p = clipped(Pads::Soft, DamperDesign::LumpedMass, 0.3);
        p.elements_per_bay = epb;
        let model = rigid(&p);
        let solver = DirectSolver::new(&model).expect("solver");
        let node = model.nearest_node(15.3);
        point_receptances(&model, Route::Direct(&solver), &[node], &freqs)
            .expect("h")
            .curves[0]
            .iter()
            .map(|h| 20.0 * h.norm().log10())
            .collect::<Vec<f64>>()
    };
    let (c4, c8, c16) = (curve(4), curve(8), curve(16));
    let worst = |a: &[f64], b: &[f64]| {
        a.iter()
            .zip(b)
            .map(|(x, y)| (x - y).abs())
            .fold(0.0, f64::max)
    };
    let (e4, e8) = (worst(&c4, &c16), worst(&c8, &c16));
    println!(
        "rigid block, mid-span 800-1600 Hz against 16 elements: 4 el {e4:.3} dB, 8 el {e8:.3} dB"
    );
    assert!(e4 < 1.0 && e8 < e4, "{e4} {e8}");
}
