//! Unit checks of `railwear::physics::track` (moved from the module itself: one test binary per
//! layer, no second compile of the library for its own tests).

use railwear::physics::damper::{DamperDesign, MaxwellFormulation};
use railwear::physics::track::*;

#[test]
fn the_dof_count_is_that_of_the_assembled_model() {
    for design in DamperDesign::ALL {
        for formulation in [
            MaxwellFormulation::FirstOrder {},
            MaxwellFormulation::InternalMass {
                mass_per_bay_kg: 0.2,
            },
        ] {
            for clamped_ends in [true, false] {
                let mut p = TrackParams::canonical(Pads::Stiff, design);
                p.damper.formulation = formulation;
                p.clamped_ends = clamped_ends;
                let model = TrackModel::new(&p).expect("model");
                assert_eq!(
                    p.dof_count(),
                    Ok(model.ndof()),
                    "{design:?} {formulation:?}"
                );
            }
        }
    }
    let mut bad = TrackParams::canonical(Pads::Soft, DamperDesign::None);
    bad.bays = 1;
    assert!(bad.dof_count().is_err());
}

#[test]
fn mass_sums_to_total_under_rigid_motion() {
    // Free ends so that the rigid vertical motion is admissible: uᵀMu = total mass
    // (rail + sleepers + dampers + internal masses), to rounding.
    for design in DamperDesign::ALL {
        for formulation in [
            MaxwellFormulation::FirstOrder {},
            MaxwellFormulation::InternalMass {
                mass_per_bay_kg: 0.2,
            },
        ] {
            let mut p = TrackParams::canonical(Pads::Soft, design);
            p.damper.formulation = formulation;
            p.clamped_ends = false;
            let t = TrackModel::new(&p).expect("model");
            let u: Vec<f64> = t
                .kinds
                .iter()
                .map(|k| match k {
                    DofKind::RailTheta(_) | DofKind::DamperTheta(_) => 0.0,
                    _ => 1.0,
                })
                .collect();
            let mu = t.mass.mul_vec(&u);
            let m: f64 = u.iter().zip(&mu).map(|(a, b)| a * b).sum();
            let expect = 60.34 * 30.0 // ρA·L, UIC60 (7850 × 7.687e-3 = 60.34 kg/m)
                + 49.0 * 147.0
                + match design {
                    DamperDesign::None => 0.0,
                    DamperDesign::LumpedMass
                    | DamperDesign::DiscreteBeam
                    | DamperDesign::TwoFrequency => 50.0 * 18.0,
                    DamperDesign::ContinuousBeam => 30.0 * 30.0,
                }
                + match (design, formulation) {
                    (DamperDesign::None, _) | (_, MaxwellFormulation::FirstOrder {}) => 0.0,
                    // Internal masses scale with the elastomer share (the internal resonance
                    // stays at 5.8 kHz): s₁ + s₂ per bay for the two-frequency masses.
                    (DamperDesign::TwoFrequency, _) => {
                        let s = p.damper.two_frequency.elastomer_scales(&p.damper.elastomer);
                        50.0 * 2.0 * 0.2 * (s[0] + s[1])
                    }
                    _ => 50.0 * 2.0 * 0.2 * if design == DamperDesign::ContinuousBeam { 201.0 / 200.0 } else { 1.0 },
                };
            assert!(
                (m - t.total_mass_kg).abs() < 1e-9 * m,
                "{design:?}: {m} vs {}",
                t.total_mass_kg
            );
            assert!(
                (m - expect).abs() < 0.01 * 60.34,
                "{design:?} {formulation:?}: {m} vs {expect}"
            );
        }
    }
}

#[test]
fn banded_numbering() {
    let t = TrackModel::new(&TrackParams::canonical(
        Pads::Soft,
        DamperDesign::ContinuousBeam,
    ))
    .expect("model");
    assert!(
        t.stiffness.half_bandwidth() <= 8,
        "{}",
        t.stiffness.half_bandwidth()
    );
    assert_eq!(t.rail_w.iter().filter(|d| d.is_some()).count(), 199);
    assert_eq!(t.sleeper.iter().filter(|d| d.is_some()).count(), 49);
}

#[test]
fn rejects_bad_parameters() {
    let mut p = TrackParams::default();
    p.pad.stiffness_n_per_m = -1.0;
    assert!(matches!(
        TrackModel::new(&p),
        Err(TrackError::OutOfRange {
            field: "pad.stiffness_n_per_m",
            ..
        })
    ));
    let mut p = TrackParams::default();
    p.rail.area_m2 = f64::NAN;
    assert!(TrackModel::new(&p).is_err());
    // A point absorber (clip 0) off a rail node is refused; the default clip shares it out.
    let mut p = TrackParams::canonical(Pads::Soft, DamperDesign::LumpedMass);
    p.elements_per_bay = 3;
    assert!(TrackModel::new(&p).is_ok());
    p.damper.clip_length_m = 0.0;
    assert!(matches!(TrackModel::new(&p), Err(TrackError::Layout(_))));
    // A clip that leaves the bay names the field.
    let mut p = TrackParams::canonical(Pads::Soft, DamperDesign::LumpedMass);
    p.damper.lumped_position_m = 0.1;
    assert!(matches!(
        TrackModel::new(&p),
        Err(TrackError::OutOfRange {
            field: "damper.clip_length_m",
            ..
        })
    ));
}
