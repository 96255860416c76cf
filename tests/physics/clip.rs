//! Absorbers clipped over a length of rail (docs/model.md §2.2): the mass and elastomer shared
//! by the rail nodes the clip covers.

use railwear::engine::decay::{DecayOptions, track_decay};
use railwear::physics::damper::{DamperBody, DamperDesign};
use railwear::physics::receptance::{
    DirectSolver, Route, find_pinned_pinned, pinned_pinned_grid, point_receptances,
};
use railwear::physics::track::{Pads, TrackModel, TrackParams};

fn clipped(pads: Pads, design: DamperDesign, clip_m: f64) -> TrackParams {
    let mut p = TrackParams::canonical(pads, design);
    p.damper.clip_length_m = clip_m;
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
            DamperBody::Beam { .. } => f64::NAN,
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
            for clip in [0.0, 0.15, 0.3, 0.45] {
                let p = clipped(pads, design, clip);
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
                    "{pads:?} {design:?} clip {clip:.2} m: decay 1000 {:.2} 1250 {:.2} 1600 {:.2} mean {:.2} dB/m; pp sleeper {} mid-span {}",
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
