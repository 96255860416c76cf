//! The rail's constant loss factor in the time domain (docs/model.md §1.4): the per-mode
//! damping of the modal basis against η_r, measured over 100–5000 Hz as the loss factor a
//! harmonic response sees, and against the exact hysteretic receptance; the
//! stiffness-proportional rail (η_r f/f_ref, 5 η_r at 5 kHz) is the control of both.

use faer::c64;
use railwear::physics::damper::DamperDesign;
use railwear::physics::loss_factor::harmonic_rail_loss_factor;
use railwear::physics::modal::{ModalBasis, ModalParams};
use railwear::physics::rail_loss::RailLossModel;
use railwear::physics::receptance::DirectSolver;
use railwear::physics::track::{Pads, TrackModel, TrackParams};

fn track(pads: Pads, damper: Damper, loss: RailLossModel) -> TrackModel {
    let mut p = TrackParams::canonical(pads, damper.design());
    p.rail.loss_model = loss;
    if damper == Damper::PointLumped {
        p.damper.clip_length_m = 0.0;
    }
    TrackModel::new(&p).expect("model")
}

/// The tracks the rail's loss is judged on: bare; the lumped absorber on one rail node (the
/// hardest case for the approximation: the rail's own loss sets more of the response at
/// 1–3 kHz); and the lumped absorber on its default 0.3 m clip, which damps the 1–1.3 kHz
/// bands itself (docs/model.md §2.2), so that there the rail's share — and the per-mode
/// loss a response sees — is smaller.
#[derive(Clone, Copy, Debug, PartialEq)]
enum Damper {
    None,
    PointLumped,
    ClippedLumped,
}

impl Damper {
    const ALL: [Damper; 3] = [Damper::None, Damper::PointLumped, Damper::ClippedLumped];

    fn design(self) -> DamperDesign {
        match self {
            Damper::None => DamperDesign::None,
            _ => DamperDesign::LumpedMass,
        }
    }
}

#[test]
fn per_mode_rail_damping_holds_a_constant_loss_factor() {
    // η_eff(f) = ω Re(qᴴD̃_r q)/Re(qᴴK̃_r q) of the response to a unit force above a sleeper,
    // at mid-span and over one bay (energies of the bay's nodes summed), at the one-third-
    // octave centres 100–5000 Hz, all printed. Asserted on the bay: within ±20 % of η_r (the
    // issue's bound) where the response is resonant — measured 0.85–1.05 — and not below the
    // rail-on-pad resonance, where the response is quasi-static, made of modes above the
    // forcing frequency, each damped at η_r ω/ω_n: 0.33–0.8 η_r there (docs/model.md §1.4).
    // The stiffness-proportional rail is the control: η_r f/1000 Hz exactly.
    let centres: Vec<f64> = (0..=17)
        .map(|k| 100.0 * 10f64.powf(k as f64 / 10.0))
        .collect();
    let params = ModalParams::default();
    for pads in [Pads::Soft, Pads::Stiff] {
        for damper in Damper::ALL {
            let eta = TrackParams::default().rail.loss_factor;
            // The control is an identity of the damping matrix (C_r = η_r K_r/ω_ref), true of
            // any response: the bare track checks it.
            let losses: &[RailLossModel] = if damper == Damper::None {
                &[
                    RailLossModel::Constant,
                    RailLossModel::StiffnessProportional,
                ]
            } else {
                &[RailLossModel::Constant]
            };
            for &loss in losses {
                let model = track(pads, damper, loss);
                let base = model.nearest_node(15.0);
                let per_bay = model.params.elements_per_bay;
                // One solve for the bay's nodes; the sleeper and mid-span figures are the
                // energies of one of its forces.
                let dofs: Vec<usize> = (0..per_bay)
                    .map(|i| model.rail_w[base + i].expect("free node"))
                    .collect();
                let r = harmonic_rail_loss_factor(&model, &params, &dofs, &centres)
                    .expect("loss factor");
                let bay: Vec<usize> = (0..per_bay).collect();
                // The subset sum of every force is the summed figure (same terms, same order).
                assert_eq!(r.loss_factor_of(&bay).as_ref(), Some(&r.loss_factor));
                for (label, forces) in [
                    ("sleeper", vec![0]),
                    ("mid-span", vec![per_bay / 2]),
                    ("bay", bay),
                ] {
                    let ratio: Vec<f64> = r
                        .loss_factor_of(&forces)
                        .expect("forces in range")
                        .iter()
                        .map(|l| l / eta)
                        .collect();
                    let (lo, hi) = ratio
                        .iter()
                        .fold((f64::MAX, f64::MIN), |(a, b), &v| (a.min(v), b.max(v)));
                    println!(
                        "{pads:?} {damper:?} {} {label}: η_eff/η_r {lo:.3}…{hi:.3}: {}",
                        loss.name(),
                        ratio
                            .iter()
                            .zip(&centres)
                            .map(|(v, f)| format!("{f:.0}:{v:.2}"))
                            .collect::<Vec<_>>()
                            .join(" ")
                    );
                    for (v, &f) in ratio.iter().zip(&centres) {
                        match loss {
                            RailLossModel::Constant => {
                                // Held where the response is resonant: the 1250–5000 Hz
                                // bands on every track (the short-wavelength corrugation
                                // bands of the regional and ICE trains), and from the rail-on-
                                // pad resonance up on the bare track (module docs of
                                // physics::rail_loss for why it is lower below).
                                let from = match (damper, pads) {
                                    (Damper::None, Pads::Soft) => 390.0,
                                    (Damper::None, _) => 790.0,
                                    (Damper::PointLumped, _) => 1250.0,
                                    // 0.75–0.80 η_r at 1000–1259 Hz on soft pads, where the
                                    // clipped absorber, not the rail, damps the response.
                                    (Damper::ClippedLumped, _) => 1580.0,
                                };
                                if label == "bay" && f >= from {
                                    assert!(
                                        (0.8..=1.2).contains(v),
                                        "{pads:?} {damper:?} {f} Hz: η_eff/η_r = {v}"
                                    );
                                }
                            }
                            RailLossModel::StiffnessProportional => {
                                // η_r f/f_ref exactly: 0.1 to 5 over the band.
                                assert!((v / (f / 1000.0) - 1.0).abs() < 1e-6, "{f} Hz: {v}");
                            }
                        }
                    }
                }
            }
        }
    }
}

#[test]
fn modal_constant_loss_follows_the_exact_hysteretic_receptance() {
    // Two routes for the constant-loss rail: the direct solve with the exact K_r(1 + iη_r)
    // and the modal basis with the per-mode damping; point receptances above a sleeper and at
    // mid-span, 100–4000 Hz in 2 % steps. The modal route has its own truncation error
    // (5 kHz cutoff with static residual: up to 1.6 dB near the 3.1 kHz resonance, measured
    // with the same viscous rail on both routes), so the damping approximation is judged on
    // the ratio of the two errors: per-mode-vs-exact over viscous-modal-vs-viscous-direct,
    // within 1.5 dB (measured worst 1.24 dB, lumped mass on stiff pads above a sleeper, at the
    // lightly damped 3.1 kHz resonance whose height the rail's loss alone sets; 0.4–0.8 dB
    // on the other tracks). Control: the stiffness-proportional rail differs from the exact
    // constant loss by more than 2.5 dB on every track but the clipped absorber's, and by more
    // than 0.6 dB there (measured 0.83 dB on soft pads with the default rigid clip block, 1.59
    // dB with the clip as shares: the block's damping leaves the rail's loss less of the
    // response to set); and on every track by more than 1.5 × the approximation's own worst
    // (0.83 against 0.43 dB there).
    for pads in [Pads::Soft, Pads::Stiff] {
        for damper in Damper::ALL {
            let model = track(pads, damper, RailLossModel::Constant);
            let viscous = track(pads, damper, RailLossModel::StiffnessProportional);
            let basis = ModalBasis::new(&model, &ModalParams::default()).expect("basis");
            let vbasis = ModalBasis::new(&viscous, &ModalParams::default()).expect("basis");
            let exact = DirectSolver::new(&model).expect("solver");
            let vdirect = DirectSolver::new(&viscous).expect("solver");
            let base = model.nearest_node(15.0);
            let nodes = [base, base + model.params.elements_per_bay / 2];
            let dofs = nodes.map(|n| model.rail_w[n].expect("free"));
            let modes = dofs.map(|d| basis.index_of(d).expect("kept"));
            // Per node: (worst, its frequency, control). Both nodes from one factorisation a
            // frequency (the solves' columns), the same numbers as one solve per node.
            let mut per_node = [(0.0_f64, 0.0, 0.0_f64); 2];
            let mut f = 100.0;
            while f <= 4000.0 {
                let w = 2.0 * std::f64::consts::PI * f;
                let db = |a: c64, b: c64| 20.0 * (a.norm() / b.norm()).log10();
                let he = exact.receptance_matrix(w, &dofs).expect("direct");
                let hv = vdirect.receptance_matrix(w, &dofs).expect("direct");
                for (i, (worst, worst_f, control)) in per_node.iter_mut().enumerate() {
                    let k = modes[i];
                    let approximation = db(basis.receptance_at(w, k, k), he[(i, i)]);
                    let truncation = db(vbasis.receptance_at(w, k, k), hv[(i, i)]);
                    let d = approximation - truncation;
                    if d.abs() > *worst {
                        (*worst, *worst_f) = (d.abs(), f);
                    }
                    *control = control.max(db(hv[(i, i)], he[(i, i)]).abs());
                }
                f *= 1.02;
            }
            for (node, (worst, worst_f, control)) in nodes.into_iter().zip(per_node) {
                println!(
                    "{pads:?} {damper:?} node {node}: per-mode vs exact (truncation removed) worst {worst:.3} dB at {worst_f:.0} Hz; stiffness-proportional vs exact {control:.2} dB"
                );
                assert!(
                    worst <= 1.5,
                    "{pads:?} {damper:?} node {node}: {worst} dB at {worst_f} Hz"
                );
                let floor = if damper == Damper::ClippedLumped {
                    0.6
                } else {
                    2.5
                };
                assert!(control > floor, "{pads:?} {damper:?}: control {control} dB");
                // The control must stand above the approximation's own error, or the check
                // could not tell the two rail losses apart on this track.
                assert!(
                    control > 1.5 * worst,
                    "{pads:?} {damper:?} node {node}: control {control} dB, worst {worst} dB"
                );
            }
        }
    }
}
