//! Wheel–rail interaction checks (docs/model.md §6) against independent truth. Release mode.

use faer::prelude::*;
use num_complex::Complex64;
use railwear::physics::bands::{bands, default_initial_spectrum_db, nominal_centres_m};
use railwear::physics::damper::{ClipModel, DamperDesign};
use railwear::physics::interaction::{
    InteractionParams, InteractionResult, MovingLoadModel, felt_roughness, run,
};
use railwear::physics::modal::{ModalBasis, ModalParams};
use railwear::physics::profile::Profile;
use railwear::physics::receptance::{
    DirectSolver, Route, find_pinned_pinned, pinned_pinned_grid, point_receptances,
};
use railwear::physics::roughness::synthesize;
use railwear::physics::track::{Pads, TrackModel, TrackParams};
use railwear::physics::transient::non_steady_wheel_wear;
use railwear::physics::vehicle::{Train, TrainKind};
use railwear::physics::wear::{RailSamples, TangentialModel, WearParams, WheelPassage};

struct Track {
    model: TrackModel,
    moving: MovingLoadModel,
}

fn track(params: &TrackParams) -> Track {
    let model = TrackModel::new(params).expect("model");
    let basis = ModalBasis::new(&model, &ModalParams::default()).expect("basis");
    let moving = MovingLoadModel::new(&model, &basis);
    Track { model, moving }
}

fn flat() -> Profile {
    Profile::new(0.0, 0.5e-3, vec![0.0; 60_001]).expect("profile")
}

fn sine(amplitude_m: f64, wavelength_m: f64) -> Profile {
    let k = 2.0 * std::f64::consts::PI / wavelength_m;
    let h = (0..240_001)
        .map(|i| amplitude_m * (k * i as f64 * 0.125e-3).sin())
        .collect();
    Profile::new(0.0, 0.125e-3, h).expect("profile")
}

/// Complex amplitude of the component e^{ikx} of the dynamic force of wheel `w` over the
/// window: (2/N) Σ (F_n − F_smooth,n) e^{−ikx_n} (the window holds whole wavelengths).
fn amplitude(
    rough: &InteractionResult,
    smooth: &InteractionResult,
    w: usize,
    wavelength_m: f64,
) -> Complex64 {
    let k = 2.0 * std::f64::consts::PI / wavelength_m;
    let fr = rough.window_forces(w);
    let fs = smooth.window_forces(w);
    let dx = rough.step_m * rough.decimation as f64;
    let x0 = rough.window_m.0;
    let mut acc = Complex64::new(0.0, 0.0);
    for (n, (a, b)) in fr.iter().zip(&fs).enumerate() {
        acc += (a - b) * Complex64::from_polar(1.0, -k * (x0 + n as f64 * dx));
    }
    acc * (2.0 / fr.len() as f64)
}

/// Mean over one bay (24 positions from x₀) of the FE receptance between x and x + offset:
/// N(x)ᵀ D(ω)⁻¹ N(x + offset), plus the local static flexibility when offset = 0.
fn mean_receptance(model: &TrackModel, omega: f64, x0: f64, offset: f64) -> Complex64 {
    let solver = DirectSolver::new(model).expect("solver");
    let n = model.ndof();
    let positions: Vec<f64> = (0..24).map(|i| x0 + i as f64 * 0.025).collect();
    let mut rhs = Mat::<c64>::zeros(n, positions.len());
    for (c, &x) in positions.iter().enumerate() {
        let (dofs, nv) = model.rail_interpolation(x + offset);
        for (d, v) in dofs.iter().zip(nv) {
            if let Some(d) = d {
                rhs[(*d, c)] += c64::new(v, 0.0);
            }
        }
    }
    let u = solver.solve(omega, rhs.as_ref()).expect("solve");
    let mut sum = Complex64::new(0.0, 0.0);
    for (c, &x) in positions.iter().enumerate() {
        let (dofs, nv) = model.rail_interpolation(x);
        for (d, v) in dofs.iter().zip(nv) {
            if let Some(d) = d {
                sum += u[(*d, c)] * v;
            }
        }
        if offset == 0.0 {
            sum += model.local_flexibility(x);
        }
    }
    sum / positions.len() as f64
}

fn one_wheel() -> InteractionParams {
    InteractionParams {
        wheels: 1,
        ..Default::default()
    }
}

#[test]
fn smooth_rail_at_low_speed_gives_the_static_load() {
    // docs/model.md §6: within 0.5 % (at 1 m/s the sleeper-passing frequency is 1.7 Hz, far below
    // every track resonance, so the force is quasi-static).
    let t = track(&TrackParams::default());
    let train = Train {
        speed_m_s: 1.0,
        ..TrainKind::Freight.train()
    };
    let r = run(&t.moving, &train, &flat(), &InteractionParams::default()).expect("run");
    for w in 0..2 {
        let f = r.window_forces(w);
        let worst = f
            .iter()
            .map(|v| (v / train.static_load_n - 1.0).abs())
            .fold(0.0, f64::max);
        println!("wheel {w}: worst deviation {:.4} %", 100.0 * worst);
        assert!(worst < 0.005, "{worst}");
    }
}

#[test]
fn one_wheel_over_a_sine_matches_the_receptance_route() {
    // docs/model.md §6: |F| = |r| / |ᾱ_rail + α_wheel + 1/k_H| within 1.5 dB at λ = 0.1 and 0.05 m,
    // ᾱ the mean FE receptance over one bay (the receptance varies along the bay, which is
    // what the tolerance allows for); the smooth-rail run is subtracted.
    let t = track(&TrackParams::default());
    let train = TrainKind::Freight.train();
    let smooth = run(&t.moving, &train, &flat(), &one_wheel()).expect("run");
    let a = 1e-6;
    for lambda in [0.1, 0.05] {
        let rough = run(&t.moving, &train, &sine(a, lambda), &one_wheel()).expect("run");
        let f_td = amplitude(&rough, &smooth, 0, lambda).norm();
        let omega = 2.0 * std::f64::consts::PI * train.speed_m_s / lambda;
        let alpha_r = mean_receptance(&t.model, omega, 15.0, 0.0);
        let alpha_w = -1.0 / (train.unsprung_mass_kg * omega * omega);
        let f_rec = a / (alpha_r + alpha_w + 1.0 / 1.4e9).norm();
        let diff = 20.0 * (f_td / f_rec).log10();
        println!(
            "λ = {lambda} m: time domain {f_td:.1} N, receptance route {f_rec:.1} N, {diff:+.2} dB"
        );
        assert!(diff.abs() < 1.5, "{lambda}: {diff}");
    }
}

#[test]
fn two_wheels_match_the_two_by_two_receptance_form() {
    // docs/model.md §6: the rail couples the wheels; compare with
    // (Ā + (α_w + 1/k_H) I) F = r e^{ik x_b}, Ā the bay-mean 2×2 point and cross receptances,
    // within 1.5 dB for each wheel. The single-wheel formula is printed to show the coupling.
    let t = track(&TrackParams::default());
    let train = TrainKind::Freight.train();
    let params = InteractionParams::default();
    let smooth = run(&t.moving, &train, &flat(), &params).expect("run");
    let a = 1e-6;
    let s = train.wheel_spacing_m;
    for lambda in [0.1, 0.05] {
        let rough = run(&t.moving, &train, &sine(a, lambda), &params).expect("run");
        let k = 2.0 * std::f64::consts::PI / lambda;
        let omega = train.speed_m_s * k;
        let a11 = mean_receptance(&t.model, omega, 15.0, 0.0);
        let a22 = mean_receptance(&t.model, omega, 15.0 + s, 0.0);
        let a12 = mean_receptance(&t.model, omega, 15.0, s);
        let d = 1.0 / 1.4e9 - 1.0 / (train.unsprung_mass_kg * omega * omega);
        let (m11, m12, m21, m22) = (a11 + d, a12, a12, a22 + d);
        let r1 = Complex64::new(a, 0.0);
        let r2 = Complex64::from_polar(a, k * s);
        let det = m11 * m22 - m12 * m21;
        let f1 = (m22 * r1 - m12 * r2) / det;
        let f2 = (m11 * r2 - m21 * r1) / det;
        let single = a / (a11 + d).norm();
        for (w, expect) in [(0, f1.norm()), (1, f2.norm())] {
            let got = amplitude(&rough, &smooth, w, lambda).norm();
            let diff = 20.0 * (got / expect).log10();
            println!(
                "λ = {lambda} m wheel {w}: time domain {got:.1} N, 2×2 {expect:.1} N ({diff:+.2} dB), single-wheel formula {single:.1} N ({:+.2} dB)",
                20.0 * (expect / single).log10()
            );
            assert!(diff.abs() < 1.5, "{lambda} {w}: {diff}");
        }
    }
}

#[test]
fn large_roughness_loses_contact_and_force_never_goes_negative() {
    // A 1 mm, 0.05 m sine (1 µm gives ≈ 370 N dynamic force, so 1 mm would give ≈ 370 kN in a
    // linear model: far beyond the 100 kN static load).
    let t = track(&TrackParams::default());
    let train = TrainKind::Freight.train();
    let r = run(
        &t.moving,
        &train,
        &sine(1e-3, 0.05),
        &InteractionParams::default(),
    )
    .expect("run");
    assert!(r.contact_lost);
    assert!(r.min_force_n() >= 0.0, "{}", r.min_force_n());
    assert_eq!(r.min_force_n(), 0.0);
    let small = run(
        &t.moving,
        &train,
        &sine(1e-6, 0.05),
        &InteractionParams::default(),
    )
    .expect("run");
    assert!(!small.contact_lost);
}

fn default_roughness() -> Profile {
    synthesize(&default_initial_spectrum_db(), 30.0, 0.5e-3, 1).expect("synthesis")
}

#[test]
fn halving_the_step_changes_every_band_by_less_than_a_tenth_of_a_decibel() {
    // docs/model.md §6: the stated accuracy of the integrator.
    for design in [DamperDesign::None, DamperDesign::LumpedMass] {
        let t = track(&TrackParams::canonical(Pads::Soft, design));
        for kind in [TrainKind::Freight, TrainKind::Ice] {
            let train = kind.train();
            let rf = felt_roughness(&default_roughness(), &train, 0.008, 2.1e11, 0.3);
            let coarse = run(&t.moving, &train, &rf, &InteractionParams::default()).expect("run");
            let fine = run(
                &t.moving,
                &train,
                &rf,
                &InteractionParams {
                    step_m: 0.25e-3,
                    ..Default::default()
                },
            )
            .expect("run");
            let mut worst = 0.0f64;
            for w in 0..2 {
                for (a, b) in coarse.band_levels_db(w).iter().zip(fine.band_levels_db(w)) {
                    worst = worst.max((a - b).abs());
                }
            }
            println!("{design:?} {kind:?}: worst band change {worst:.3} dB");
            assert!(worst < 0.1, "{design:?} {kind:?}: {worst}");
        }
    }
}

#[test]
fn the_mesh_artefact_is_removed() {
    // docs/model.md §6: smooth rail, freight, soft pads, no dampers: the 0.16 m band force within
    // 3 dB of a 16-elements-per-bay run. Without the local correction the 4-element mesh puts a
    // spurious line there (independently measured 65.9 dB vs 49.5 dB): asserted > 6 dB off.
    let train = TrainKind::Freight.train();
    let band = bands()
        .iter()
        .position(|b| (b.nominal_m - 0.16).abs() < 1e-9)
        .expect("0.16 m band");
    let level = |epb: usize, local: bool| {
        let t = track(&TrackParams {
            elements_per_bay: epb,
            ..TrackParams::default()
        });
        let p = InteractionParams {
            local_correction: local,
            ..Default::default()
        };
        run(&t.moving, &train, &flat(), &p)
            .expect("run")
            .band_levels_db(0)[band]
    };
    let fine = level(16, true);
    let coarse = level(4, true);
    let uncorrected = level(4, false);
    println!(
        "0.16 m band: 4/bay corrected {coarse:.1} dB, uncorrected {uncorrected:.1} dB, 16/bay {fine:.1} dB"
    );
    assert!((coarse - fine).abs() < 3.0, "{coarse} vs {fine}");
    assert!(uncorrected - fine > 6.0, "{uncorrected} vs {fine}");
}

#[test]
fn same_seed_gives_bit_identical_forces() {
    let t = track(&TrackParams::default());
    let train = TrainKind::Regional.train();
    let go = || {
        let rf = felt_roughness(&default_roughness(), &train, 0.008, 2.1e11, 0.3);
        run(&t.moving, &train, &rf, &InteractionParams::default()).expect("run")
    };
    let (a, b) = (go(), go());
    for w in 0..2 {
        let bits =
            |r: &InteractionResult| r.force_n[w].iter().map(|f| f.to_bits()).collect::<Vec<_>>();
        assert_eq!(bits(&a), bits(&b));
    }
}

/// FNV-1a over the bits of `v`.
fn bits_digest(v: impl IntoIterator<Item = f64>) -> u64 {
    v.into_iter().fold(0xcbf2_9ce4_8422_2325, |h, x| {
        (h ^ x.to_bits()).wrapping_mul(0x0100_0000_01b3)
    })
}

/// The freight pass (forces of both wheels; no dampers and lumped-mass dampers, soft pads,
/// roughness seed 1) and the non-steady wear of each wheel over the first 0.5 m of the window
/// keep the bits of the reference route: the digests were taken from the scalar complex loop
/// and the one-row-at-a-time strip sums of commit 08c7e99 (x86-64; libm's exp and asin enter
/// both); the wear digests were retaken when the march's settling run grew from 4 to 16
/// semi-lengths (`transient::SETTLE_SEMI_LENGTHS`, a change of physics: the start transient no
/// longer reaches the first samples). A change of rounding in the loops (a reassociated sum,
/// an FMA) fails here; a change of physics must say so and take new digests.
#[test]
fn freight_pass_and_its_non_steady_wear_keep_the_reference_bits() {
    let train = TrainKind::Freight.train();
    let rough = synthesize(&default_initial_spectrum_db(), 30.0, 0.5e-3, 1).expect("roughness");
    let felt = felt_roughness(&rough, &train, 0.008, 2.1e11, 0.3);
    // One strip grid of 0.125 mm (the settings the digests were taken with; the job default
    // averages 8 grids of 0.25 mm over the same loops).
    let wear = WearParams {
        tangential: TangentialModel::NonSteady,
        non_steady_element_m: 0.125e-3,
        non_steady_offsets: 1,
        ..WearParams::default()
    };
    let reference: [(DamperDesign, u64, [u64; 2]); 2] = [
        (
            DamperDesign::None,
            0xe6f6_1330_c044_abda,
            [0x1e9a_1527_c456_445d, 0x7f6c_fe9b_20f0_5674],
        ),
        (
            DamperDesign::LumpedMass,
            0xb86d_a5b9_7c18_c6ba,
            [0x0a17_235c_6361_9c87, 0xefb7_f66b_76cb_3b2a],
        ),
    ];
    let mut mismatches = Vec::new();
    for (design, forces, wear_digests) in reference {
        // The clip as shares, the clip model the digests were taken with (the default since
        // 2026-12-25 is the rigid block, a different track, not a different loop).
        let mut params = TrackParams::canonical(Pads::Soft, design);
        params.damper.clip_model = ClipModel::Shares;
        let t = track(&params);
        let r = run(&t.moving, &train, &felt, &InteractionParams::default()).expect("run");
        let got = bits_digest(r.force_n.iter().flatten().copied());
        assert_eq!(got, forces, "{} forces: {got:#018x}", design.name());
        for (w, &expected) in wear_digests.iter().enumerate() {
            let dz = non_steady_wheel_wear(
                &wear,
                &WheelPassage {
                    force_n: &r.force_n[w],
                    start_m: r.start_m + r.offsets_m[w],
                    step_m: r.step_m,
                    speed_m_s: train.speed_m_s,
                    radius_m: train.wheel_radius_m,
                },
                RailSamples {
                    x0_m: 12.0,
                    dx_m: 0.5e-3,
                    count: 1000,
                },
            );
            assert!(
                dz.iter().any(|&d| d > 0.0),
                "{} wheel {w}: no wear",
                design.name()
            );
            let got = bits_digest(dz);
            if got != expected {
                mismatches.push(format!("{} wheel {w} wear: {got:#018x}", design.name()));
            }
        }
    }
    assert!(mismatches.is_empty(), "{mismatches:?}");
}

/// Power-weighted mean of log10(wavelength) over the bands of 0.1 m and shorter (the
/// short-pitch corrugation range; the longer bands hold the track resonance and sleeper
/// passing, which dampers barely touch).
fn short_pitch_centroid(levels: &[f64; 20]) -> f64 {
    let c = nominal_centres_m();
    let (mut num, mut den) = (0.0, 0.0);
    for (l, lv) in c.iter().zip(levels) {
        if *l <= 0.1 + 1e-9 {
            let p = 10f64.powf(lv / 10.0);
            num += p * l.log10();
            den += p;
        }
    }
    num / den
}

#[test]
fn lumped_mass_dampers_reduce_the_force_at_the_pinned_pinned_wavelength() {
    // The paper's trend (docs/model.md §8): with lumped-mass dampers the band force in the band
    // holding the undamped pinned–pinned wavelength λ = V/f_pp is lower than without, for each
    // train and pad, and the short-pitch force spectrum moves to longer wavelengths. Only the
    // two designs compared are run (the other designs' force spectra are the paper report's,
    // `railwear paper`); the table of both (peak band, centroid) is printed.
    let rough = default_roughness();
    let centres = nominal_centres_m();
    let designs = [DamperDesign::None, DamperDesign::LumpedMass];
    for pads in Pads::ALL {
        let mut tracks = Vec::new();
        for design in designs {
            tracks.push(track(&TrackParams::canonical(pads, design)));
        }
        let none = &tracks[0].model;
        let solver = DirectSolver::new(none).expect("solver");
        let grid = pinned_pinned_grid();
        let h = point_receptances(
            none,
            Route::Direct(&solver),
            &[none.nearest_node(15.0)],
            &grid,
        )
        .expect("h");
        let f_pp = find_pinned_pinned(&grid, &h.curves[0])
            .expect("pp")
            .frequency_hz;
        for kind in TrainKind::ALL {
            let train = kind.train();
            let rf = felt_roughness(&rough, &train, 0.008, 2.1e11, 0.3);
            let lambda_pp = train.speed_m_s / f_pp;
            let band = bands()
                .iter()
                .position(|b| lambda_pp >= b.lower_m && lambda_pp < b.upper_m)
                .expect("band");
            let mut rows = Vec::new();
            for (design, t) in designs.iter().zip(&tracks) {
                let r = run(&t.moving, &train, &rf, &InteractionParams::default()).expect("run");
                let lv = r.band_levels_db(0);
                let (peak, peak_db) =
                    lv.iter()
                        .enumerate()
                        .fold(
                            (0, f64::NEG_INFINITY),
                            |b, (i, v)| if *v > b.1 { (i, *v) } else { b },
                        );
                println!(
                    "{pads:?} {kind:?} {design:?}: λ_pp {lambda_pp:.4} m band {} → {:.1} dB; peak {:.1} dB at {} m; short-pitch centroid {:.4} m",
                    centres[band],
                    lv[band],
                    peak_db,
                    centres[peak],
                    10f64.powf(short_pitch_centroid(&lv))
                );
                rows.push(lv);
            }
            assert!(
                rows[1][band] < rows[0][band],
                "{pads:?} {kind:?}: {} vs {}",
                rows[1][band],
                rows[0][band]
            );
            assert!(
                short_pitch_centroid(&rows[1]) > short_pitch_centroid(&rows[0]),
                "{pads:?} {kind:?}: centroid did not move longer"
            );
        }
    }
}

/// Unit checks of `railwear::physics::interaction` (moved from the module itself).
mod unit {
    use num_complex::Complex64 as c64;
    use railwear::physics::interaction::*;

    use railwear::physics::contact::{ContactKind, ContactLaw};

    #[test]
    fn foh_is_exact_for_linear_input() {
        // ζ' = λζ + (u0 + (u1−u0) t/h) from ζ(0)=0, against a fine RK4 integration
        // (error ~ (dt)⁴: < 1e-9 relative).
        for lambda in [
            c64::new(-50.0, 6000.0),
            c64::new(-3000.0, 0.0),
            c64::new(-1e-3, 10.0),
        ] {
            let h = 2e-5;
            let (_, g0, g1) = foh(lambda, h);
            let (u0, u1) = (1.0, -0.5);
            let mut zeta = c64::new(0.0, 0.0);
            let n = 2000;
            let dt = h / n as f64;
            let u = |t: f64| u0 + (u1 - u0) * t / h;
            for i in 0..n {
                let t = i as f64 * dt;
                let k1 = lambda * zeta + u(t);
                let k2 = lambda * (zeta + k1 * (dt / 2.0)) + u(t + dt / 2.0);
                let k3 = lambda * (zeta + k2 * (dt / 2.0)) + u(t + dt / 2.0);
                let k4 = lambda * (zeta + k3 * dt) + u(t + dt);
                zeta += (k1 + k2 * 2.0 + k3 * 2.0 + k4) * (dt / 6.0);
            }
            let got = g0 * u0 + g1 * u1;
            assert!(
                (got - zeta).norm() < 1e-9 * zeta.norm(),
                "{lambda}: {got} vs {zeta}"
            );
        }
    }

    #[test]
    fn newton_handles_loss_of_contact() {
        let law = ContactLaw::new(ContactKind::Linear, 1.4e9, 1e5);
        let g = [[1e-9, 0.0], [0.0, 1e-9]];
        let f = solve_contact(&law, &g, &[-1e-4, 1e-4], &[1e5, 1e5], 2, 1e5).expect("converges");
        assert_eq!(f[0], 0.0);
        // F = k(r − G F) → F = k r/(1 + k G)
        let exact = 1.4e9 * 1e-4 / (1.0 + 1.4e9 * 1e-9);
        assert!((f[1] / exact - 1.0).abs() < 1e-9);
    }
}
