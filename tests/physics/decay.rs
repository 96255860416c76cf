//! Track decay rate (EN 15461 summation) against independent truth: convergence in track
//! length and band quadrature, the infinite track of the Green's-function route, the free-rail
//! wavenumber for the rail damping models, and the damper trends. Release mode
//! (`cargo test --release --test physics decay`).

use railwear::engine::decay::{
    DEFAULT_DECAY_BAYS, DEFAULT_DECAY_ELEMENTS_PER_BAY, DecayOptions, MIN_DECAY_BAYS,
    infinite_track_decay, track_decay,
};
use railwear::physics::analytic::{
    FreeBeamGreen, Support, TimoshenkoBeam, stiffness_proportional_loss_factor,
};
use railwear::physics::bands::FrequencyBand;
use railwear::physics::damper::DamperDesign;
use railwear::physics::decay::{DecayParams, DecayRate, Positions, decay_rate};
use railwear::physics::receptance::RailDamping;
use railwear::physics::track::{Pads, TrackModel, TrackParams};

const STIFFNESS_PROPORTIONAL: RailDamping = RailDamping::StiffnessProportional;
const HYSTERETIC: RailDamping = RailDamping::Hysteretic { loss_factor: 0.02 };

/// The canonical track with `bays` bays and the decay mesh.
fn params(pads: Pads, design: DamperDesign, bays: usize) -> TrackParams {
    let mut p = TrackParams::canonical(pads, design);
    p.bays = bays;
    p.elements_per_bay = DEFAULT_DECAY_ELEMENTS_PER_BAY;
    p
}

fn dr_of(p: &TrackParams, rail: RailDamping, per_band: usize) -> DecayRate {
    let model = TrackModel::new(p).expect("model");
    decay_rate(
        &model,
        &DecayParams {
            rail_damping: rail,
            frequencies_per_band: per_band,
            ..DecayParams::default()
        },
    )
    .expect("decay rate")
}

fn dr(pads: Pads, design: DamperDesign, bays: usize, rail: RailDamping) -> DecayRate {
    dr_of(&params(pads, design, bays), rail, 9)
}

fn row(label: &str, v: &[f64]) {
    let v: Vec<String> = v.iter().map(|x| format!("{x:6.2}")).collect();
    println!("{label:<30} {}", v.join(" "));
}

fn header(d: &DecayRate) {
    let v: Vec<String> = d
        .band_centre_hz
        .iter()
        .map(|x| format!("{x:6.0}"))
        .collect();
    println!("{:<30} {}", "band (Hz)", v.join(" "));
}

fn worst_relative(a: &[f64], b: &[f64]) -> (f64, usize) {
    a.iter()
        .zip(b)
        .enumerate()
        .map(|(i, (x, y))| ((x / y - 1.0).abs(), i))
        .fold((0.0, 0), |m, v| if v.0 > m.0 { v } else { m })
}

#[test]
fn decay_rate_converges_with_track_length() {
    // The undamped tracks decay slowest (0.6–1.5 dB/m above 500 Hz), so their clamped ends
    // reflect most: if they converge, the damped tracks (faster decay) do too. Reference: 400
    // bays (240 m, the model's longest). Tolerance 3 % per band for the default (100 bays)
    // and the shortest accepted (80 bays) track: a sixth of the hysteretic-vs-viscous
    // difference the option exists to show at 2 kHz, and well inside the 10 % repeatability
    // usually quoted for measured decay rates. The residual is not monotonic in length: it is
    // the band-averaged interference of the wave reflected at the clamped ends, largest in the
    // 1000 Hz band whose upper edge (1122 Hz) meets the pinned–pinned stop band. The canonical
    // 30 m track (50 bays) must *fail* the tolerance somewhere (it does on soft pads, where
    // the decay is slowest), which is why the decay rate uses a longer one.
    let mut failures = Vec::new();
    let mut canonical_worst = 0.0f64;
    for pads in Pads::ALL {
        for rail in [STIFFNESS_PROPORTIONAL, HYSTERETIC] {
            let reference = dr(pads, DamperDesign::None, 400, rail);
            header(&reference);
            row(
                &format!("{pads:?} {} 400", rail.name()),
                &reference.decay_rate_db_per_m,
            );
            for bays in [50, MIN_DECAY_BAYS, DEFAULT_DECAY_BAYS] {
                let d = dr(pads, DamperDesign::None, bays, rail);
                let (worst, band) =
                    worst_relative(&d.decay_rate_db_per_m, &reference.decay_rate_db_per_m);
                row(
                    &format!("{pads:?} {} {bays}", rail.name()),
                    &d.decay_rate_db_per_m,
                );
                println!(
                    "  {bays} bays: worst {:.2} % at {} Hz",
                    100.0 * worst,
                    d.band_centre_hz[band]
                );
                if bays < MIN_DECAY_BAYS {
                    canonical_worst = canonical_worst.max(worst);
                } else if worst >= 0.03 {
                    failures.push((pads, rail, bays, worst, band));
                }
            }
        }
    }
    assert!(failures.is_empty(), "{failures:?}");
    assert!(canonical_worst > 0.03, "{canonical_worst}");
}

#[test]
fn band_quadrature_converges() {
    // 9 frequencies per band against 27: each band within 3 % (the undamped track's
    // pinned–pinned stop-band edge at ≈ 1105 Hz sits on the 1000/1250 Hz band edge (1122 Hz),
    // where the band energy varies fastest; elsewhere the change is < 1 %).
    for pads in Pads::ALL {
        for design in [DamperDesign::None, DamperDesign::LumpedMass] {
            let p = params(pads, design, DEFAULT_DECAY_BAYS);
            let a = dr_of(&p, STIFFNESS_PROPORTIONAL, 9);
            let b = dr_of(&p, STIFFNESS_PROPORTIONAL, 27);
            let (worst, band) = worst_relative(&a.decay_rate_db_per_m, &b.decay_rate_db_per_m);
            println!(
                "{pads:?} {design:?}: 9 vs 27 per band, worst {:.2} % at {} Hz",
                100.0 * worst,
                a.band_centre_hz[band]
            );
            assert!(worst < 0.03, "{pads:?} {design:?}: {worst} at {band}");
        }
    }
}

/// The rail's loss factor at `omega` under each damping model (0.02 at 1 kHz).
fn rail_loss(rail: RailDamping, omega: f64) -> f64 {
    match rail {
        RailDamping::StiffnessProportional => {
            stiffness_proportional_loss_factor(0.02, 1000.0, omega)
        }
        RailDamping::Hysteretic { loss_factor } => loss_factor,
    }
}

fn support_of(pads: Pads) -> Support {
    match pads {
        Pads::Soft => Support::soft_pad(),
        Pads::Stiff => Support::stiff_pad(),
    }
}

#[test]
fn undamped_fe_matches_the_infinite_track_soft() {
    undamped_fe_matches_the_infinite_track(Pads::Soft);
}

#[test]
fn undamped_fe_matches_the_infinite_track_stiff() {
    undamped_fe_matches_the_infinite_track(Pads::Stiff);
}

/// One pad stiffness of the check (two tests, so that the two halves run side by side).
fn undamped_fe_matches_the_infinite_track(pads: Pads) {
    // The FE decay track (100 bays, 16 elements per bay, clamped ends) against the infinite
    // Timoshenko beam on the same discrete supports, continued 30 m beyond the summed range
    // (so that no end reflection reaches it). What differs between the routes: (a) the clamped
    // ends, < 3 % by the convergence test (measured 2.5 % at 1 kHz, soft pads); (b) the FE
    // mesh, which makes the rail slightly too stiff at short wavelengths, so the FE rates are
    // low at 3.15–5 kHz: refining 16 → 32 elements per bay still raises them by ≈ 2 %
    // (hysteretic, soft: 1.09 → 1.11, 1.28 → 1.30, 1.54 → 1.57 dB/m). Tolerance: 5 % in every
    // band (with 4 elements per bay, the time-domain mesh, the 5 kHz band is 21 % low).
    {
        for rail in [STIFFNESS_PROPORTIONAL, HYSTERETIC] {
            let p = params(pads, DamperDesign::None, DEFAULT_DECAY_BAYS);
            let fe = dr_of(&p, rail, 9);
            let options = DecayOptions {
                rail_damping: rail,
                ..DecayOptions::default()
            };
            let an = infinite_track_decay(&p, &options).expect("infinite track");
            header(&fe);
            row(
                &format!("{pads:?} {} FE", rail.name()),
                &fe.decay_rate_db_per_m,
            );
            row(&format!("{pads:?} {} infinite", rail.name()), &an);
            let (worst, band) = worst_relative(&fe.decay_rate_db_per_m, &an);
            println!(
                "  worst {:.2} % at {} Hz",
                100.0 * worst,
                fe.band_centre_hz[band]
            );
            assert!(worst < 0.05, "{pads:?} {rail:?}: {worst} at {band}");
        }
    }
}

#[test]
fn rail_damping_models_differ_as_the_free_rail_wavenumber_says() {
    // A bending wave e^{−ik x} loses 20·log10(e)·|Im k| dB/m, so DR = 8.686·|Im k_p| for the
    // propagating wave. In the bands where the rail is nearly free (the support's dynamic
    // stiffness per length is < 5 % of ρAω²: from 2 kHz on soft pads, from 4 kHz on stiff
    // ones) the decay-rate difference between the two rail damping models is that of the
    // rail alone: ΔDR = 8.686·(|Im k_p(η = 0.02 f/1 kHz)| − |Im k_p(η = 0.02)|),
    // with k_p the Timoshenko wavenumber on the pad-and-sleeper support smeared per length
    // (FreeBeamGreen), band-averaged. Tolerance 15 % of ΔDR: the supports are discrete and
    // partly reflect (their band-to-band effect on |Im k| is what the FE–infinite check above
    // measures), and the wavenumber ignores the near field around the force. Below 1 kHz,
    // η = 0.02 f/1 kHz < 0.02, so the viscous model must give the lower decay rate.
    let mut failures = Vec::new();
    let mut checked = 0;
    for pads in Pads::ALL {
        let sp = dr(
            pads,
            DamperDesign::None,
            DEFAULT_DECAY_BAYS,
            STIFFNESS_PROPORTIONAL,
        );
        let hy = dr(pads, DamperDesign::None, DEFAULT_DECAY_BAYS, HYSTERETIC);
        let support = support_of(pads);
        for (i, &centre) in sp.band_centre_hz.iter().enumerate() {
            let delta = sp.decay_rate_db_per_m[i] - hy.decay_rate_db_per_m[i];
            if centre < 1000.0 && delta >= 0.0 {
                failures.push((pads, centre, delta, 0.0));
            }
            let band = FrequencyBand::from_nominal(centre).expect("band");
            let wc = 2.0 * std::f64::consts::PI * band.lower_hz;
            let rail_mass = TimoshenkoBeam::uic60().mass_per_length();
            if support.dynamic_stiffness(wc).norm() / 0.6 > 0.05 * rail_mass * wc * wc {
                continue;
            }
            checked += 1;
            let q = band.quadrature(9);
            let mut expect = 0.0;
            for (f, _) in &q {
                let w = 2.0 * std::f64::consts::PI * f;
                let s = support.dynamic_stiffness(w) / 0.6;
                let im = |eta: f64| {
                    let beam = TimoshenkoBeam::uic60().with_loss_factor(eta);
                    FreeBeamGreen::new(&beam, w, s).k_p.im.abs()
                };
                expect += 20.0
                    * std::f64::consts::LOG10_E
                    * (im(rail_loss(STIFFNESS_PROPORTIONAL, w)) - im(0.02))
                    / q.len() as f64;
            }
            println!(
                "{pads:?} {centre} Hz: viscous {:.2}, hysteretic {:.2} dB/m; difference {delta:.3}, free-rail wavenumber {expect:.3} dB/m",
                sp.decay_rate_db_per_m[i], hy.decay_rate_db_per_m[i]
            );
            if (delta / expect - 1.0).abs() >= 0.15 {
                failures.push((pads, centre, delta, expect));
            }
        }
    }
    assert!(checked >= 6, "{checked} bands checked");
    assert!(failures.is_empty(), "{failures:?}");
}

/// Increase of the decay rate over the undamped track, per band.
fn raise(d: &DecayRate, none: &DecayRate) -> Vec<f64> {
    d.decay_rate_db_per_m
        .iter()
        .zip(&none.decay_rate_db_per_m)
        .map(|(a, b)| a - b)
        .collect()
}

/// Index of the band holding `f_hz`.
fn band_of(d: &DecayRate, f_hz: f64) -> usize {
    d.band_centre_hz
        .iter()
        .position(|&c| {
            let b = FrequencyBand::from_nominal(c).expect("band");
            f_hz >= b.lower_hz && f_hz < b.upper_hz
        })
        .expect("in range")
}

/// Band of the largest value among bands `from..=to`.
fn argmax(v: &[f64], from: usize, to: usize) -> usize {
    (from..=to).fold(from, |m, i| if v[i] > v[m] { i } else { m })
}

#[test]
fn dampers_raise_the_decay_rate_most_near_their_tuning() {
    // Soft pads (where the undamped rail decays slowest). A tuned absorber adds the most
    // damping near its tuning; with the elastomer's high loss factor (≈ 0.35) and below its
    // tuning the absorber also adds its dynamically amplified mass, so the largest increase
    // falls in the tuning's band or the one below it (measured: lumped 1050 Hz → 800 Hz band,
    // 600 Hz → 630 Hz band). Asserted: the band of largest increase among 315–2000 Hz is the
    // tuning's or the one below, for the lumped mass at 600 Hz and 1050 Hz and, for the
    // two-frequency design, each tuning within its own half of the range (split at √(f₁f₂)).
    let none = dr(
        Pads::Soft,
        DamperDesign::None,
        DEFAULT_DECAY_BAYS,
        STIFFNESS_PROPORTIONAL,
    );
    let lo = band_of(&none, 315.0);
    let hi = band_of(&none, 2000.0);
    for tuning in [600.0, 1050.0] {
        let mut p = params(Pads::Soft, DamperDesign::LumpedMass, DEFAULT_DECAY_BAYS);
        p.damper.tuning_hz = Some(tuning);
        let d = dr_of(&p, STIFFNESS_PROPORTIONAL, 9);
        let r = raise(&d, &none);
        row(&format!("lumped {tuning} Hz: increase"), &r);
        let best = argmax(&r, lo, hi);
        let t = band_of(&d, tuning);
        println!("  largest in the {} Hz band", d.band_centre_hz[best]);
        assert!(best == t || best + 1 == t, "{tuning}: {best} vs {t}");
    }
    let p = params(Pads::Soft, DamperDesign::TwoFrequency, DEFAULT_DECAY_BAYS);
    let [f1, f2] = p.damper.two_frequency.tunings_hz;
    let d = dr_of(&p, STIFFNESS_PROPORTIONAL, 9);
    let r = raise(&d, &none);
    row("two-frequency: increase", &r);
    let split = band_of(&d, (f1 * f2).sqrt());
    for (f, from, to) in [(f1, lo, split), (f2, split + 1, hi)] {
        let best = argmax(&r, from, to);
        let t = band_of(&d, f);
        println!(
            "  tuning {f} Hz: largest in the {} Hz band",
            d.band_centre_hz[best]
        );
        assert!(best == t || best + 1 == t, "{f}: {best} vs {t}");
    }
    // Its lower mass raises the decay rate near f₁ well above what the single 1050 Hz mass
    // does there (an absorber far above a band barely acts in it): by more than 3 dB/m.
    let lumped = dr(
        Pads::Soft,
        DamperDesign::LumpedMass,
        DEFAULT_DECAY_BAYS,
        STIFFNESS_PROPORTIONAL,
    );
    let b1 = band_of(&d, f1);
    println!(
        "  {} Hz band: two-frequency {:.2}, lumped {:.2} dB/m",
        d.band_centre_hz[b1], d.decay_rate_db_per_m[b1], lumped.decay_rate_db_per_m[b1]
    );
    assert!(d.decay_rate_db_per_m[b1] > lumped.decay_rate_db_per_m[b1] + 3.0);
}

#[test]
fn every_design_raises_the_mean_decay_rate_and_the_report_says_how() {
    // The engine's report for each design: the 500–2000 Hz mean is above the undamped track's
    // for every design and pad (each adds ≥ 18 kg per bay through a lossy elastomer), the
    // metadata names the method and length, and the report is deterministic (bit-identical).
    for pads in Pads::ALL {
        let mut base = None;
        for design in DamperDesign::ALL {
            let p = TrackParams::canonical(pads, design);
            let r = track_decay(&p, &DecayOptions::default()).expect("report");
            assert_eq!(
                r.method, "hysteretic",
                "the default: a constant loss factor"
            );
            assert_eq!(r.bays, DEFAULT_DECAY_BAYS);
            assert!((r.track_length_m - 0.6 * DEFAULT_DECAY_BAYS as f64).abs() < 1e-9);
            assert_eq!(r.band_centre_hz.len(), 18);
            println!(
                "{pads:?} {:<16} mean 500–2000 Hz {:.2} dB/m",
                design.name(),
                r.mean_500_2000_db_per_m
            );
            match base {
                None => base = Some(r.mean_500_2000_db_per_m),
                Some(b) => assert!(r.mean_500_2000_db_per_m > b, "{pads:?} {design:?}"),
            }
            if design == DamperDesign::TwoFrequency {
                let again = track_decay(&p, &DecayOptions::default()).expect("report");
                assert_eq!(again, r);
            }
        }
    }
}

#[test]
#[ignore = "a parameter study for docs/decay.md, not a check; run with --ignored"]
fn two_frequency_tuning_study() {
    // Mean 500–2000 Hz decay rate of the two-frequency design over a grid of tunings (2 × 9 kg),
    // against the lumped 18 kg at its default tuning, both pads, with the defaults of the
    // decay route (0.3 m clip, hysteretic rail loss η_r = 0.02).
    for pads in Pads::ALL {
        let lumped = dr(
            pads,
            DamperDesign::LumpedMass,
            DEFAULT_DECAY_BAYS,
            HYSTERETIC,
        );
        println!(
            "{pads:?} lumped: {:.2}",
            lumped.mean_500_2000_db_per_m().expect("m")
        );
        for f1 in [400.0, 500.0, 600.0, 700.0] {
            let mut line = format!("{pads:?} f1 {f1:>4}:");
            for f2 in [900.0, 1000.0, 1100.0, 1200.0, 1400.0] {
                let mut p = params(pads, DamperDesign::TwoFrequency, DEFAULT_DECAY_BAYS);
                p.damper.two_frequency.tunings_hz = [f1, f2];
                let d = dr_of(&p, HYSTERETIC, 9);
                line += &format!("  {f2:>4} → {:5.2}", d.mean_500_2000_db_per_m().expect("m"));
            }
            println!("{line}");
        }
    }
}

#[test]
fn hysteretic_solve_at_the_matching_loss_factor_is_the_viscous_solve() {
    // At one frequency f the viscous β K_r is exactly the hysteretic iη K_r with
    // η = ωβ = 0.02·f/1 kHz: the two solvers must then agree to rounding (1e-9 relative), for
    // a track with Maxwell branches too; at another frequency they must differ.
    use railwear::physics::receptance::DirectSolver;
    let model = TrackModel::new(&TrackParams::canonical(
        Pads::Soft,
        DamperDesign::TwoFrequency,
    ))
    .expect("model");
    let dofs = [
        model.rail_w[model.nearest_node(15.0)].expect("free"),
        model.rail_w[model.nearest_node(17.1)].expect("free"),
    ];
    let viscous = DirectSolver::with_rail_damping(&model, RailDamping::StiffnessProportional)
        .expect("solver");
    for f in [300.0, 2000.0, 4500.0] {
        let w = 2.0 * std::f64::consts::PI * f;
        let matching = DirectSolver::with_rail_damping(
            &model,
            RailDamping::Hysteretic {
                loss_factor: stiffness_proportional_loss_factor(0.02, 1000.0, w),
            },
        )
        .expect("solver");
        let a = viscous.receptance_matrix(w, &dofs).expect("a");
        let b = matching.receptance_matrix(w, &dofs).expect("b");
        let other = matching.receptance_matrix(1.5 * w, &dofs).expect("c");
        let reference = viscous.receptance_matrix(1.5 * w, &dofs).expect("d");
        for i in 0..2 {
            for j in 0..2 {
                let rel = (a[(i, j)] - b[(i, j)]).norm() / a[(i, j)].norm();
                assert!(rel < 1e-9, "{f} Hz ({i},{j}): {rel}");
                let moved = (other[(i, j)] - reference[(i, j)]).norm() / reference[(i, j)].norm();
                assert!(moved > 1e-4, "{f} Hz ({i},{j}): {moved}");
            }
        }
    }
}

#[test]
fn en15461_positions_read_the_dense_summation_where_the_grid_resolves_the_decay() {
    // The 29 positions of EN 15461 sample the same |A(x)|² as the dense summation, so where
    // the grid resolves the decay the two agree. On a 140-bay track (84 m; every position
    // through 66 bays = 39.6 m lies within reach) the bands decaying at 3 dB/m or more agree
    // within 8 %: measured worst stiff 800 Hz −6.7 % (the within-bay variation of the
    // response next to the pinned–pinned region, which the quarter-bay grid samples at four
    // points), stiff 5 kHz +4.9 %, stiff 315 Hz −3.9 %; the grid alone reads a pure
    // exponential 4–8 % low at 20–30 dB/m (unit test `en15461_grid_reads_an_exponential_decay`).
    // Where the rail decays slowly (below 2 dB/m, 630–2500 Hz) the coarse far grid and the
    // support interference differ by up to ±40 % (soft 1 kHz −25 %, stiff 1600 Hz +40 %),
    // which is not tested band by band; the 500–2000 Hz mean within 10 % (measured −1.1 %
    // soft, −0.8 % stiff).
    for pads in Pads::ALL {
        let p = params(pads, DamperDesign::None, 140);
        let model = TrackModel::new(&p).expect("model");
        let run = |positions| {
            decay_rate(
                &model,
                &DecayParams {
                    positions,
                    ..DecayParams::default()
                },
            )
            .expect("decay rate")
        };
        let dense = run(Positions::Dense);
        let en = run(Positions::En15461);
        header(&dense);
        row(&format!("{pads:?} dense"), &dense.decay_rate_db_per_m);
        row(&format!("{pads:?} EN 15461"), &en.decay_rate_db_per_m);
        assert_eq!(en.positions_used, 29);
        assert!((en.summed_distance_m - 66.0 * 0.6).abs() < 1e-9);
        for (i, (d, e)) in dense
            .decay_rate_db_per_m
            .iter()
            .zip(&en.decay_rate_db_per_m)
            .enumerate()
        {
            if *d >= 3.0 {
                assert!(
                    (e / d - 1.0).abs() < 0.08,
                    "{pads:?} {} Hz: dense {d}, EN {e}",
                    dense.band_centre_hz[i]
                );
            }
        }
        let (md, me) = (
            dense.mean_500_2000_db_per_m().expect("mean"),
            en.mean_500_2000_db_per_m().expect("mean"),
        );
        assert!((me / md - 1.0).abs() < 0.10, "{pads:?}: mean {md} vs {me}");
    }
}

/// Unit checks of `railwear::physics::decay` (moved from the module itself).
mod unit {
    use railwear::physics::bands::FrequencyBand;
    use railwear::physics::decay::*;

    use railwear::physics::receptance::RailDamping;

    #[test]
    fn harmonic_mean_averages_the_radiating_lengths() {
        // Bands 400 … 2500 Hz; the 500–2000 Hz ones hold 2, 4, 4, 8, 8, 8, 16 dB/m (7 bands).
        // Arithmetic mean 50/7 = 7.143; harmonic 7 / (1/2 + 2/4 + 3/8 + 1/16) = 7/1.4375 =
        // 4.870 (exact to rounding, 1e-12); a non-positive rate in range gives None.
        let band_centre_hz = vec![
            400.0, 500.0, 630.0, 800.0, 1000.0, 1250.0, 1600.0, 2000.0, 2500.0,
        ];
        let mut dr = DecayRate {
            band_centre_hz,
            decay_rate_db_per_m: vec![1.0, 2.0, 4.0, 4.0, 8.0, 8.0, 8.0, 16.0, 1.0],
            rail_damping: RailDamping::StiffnessProportional,
            frequencies_per_band: 9,
            excitation_x_m: 0.0,
            summed_distance_m: 0.0,
            track_length_m: 0.0,
            positions: Positions::Dense,
            positions_used: 0,
        };
        let a = dr.mean_500_2000_db_per_m().expect("bands");
        let h = dr.harmonic_mean_500_2000_db_per_m().expect("bands");
        assert!((a - 50.0 / 7.0).abs() < 1e-12, "{a}");
        assert!((h - 7.0 / 1.4375).abs() < 1e-12, "{h}");
        dr.decay_rate_db_per_m[3] = 0.0;
        assert_eq!(dr.harmonic_mean_500_2000_db_per_m(), None);
    }

    #[test]
    fn en15461_grid_reads_an_exponential_decay() {
        // |A|² = e^{−αx} on the standard's 29 positions (0.6 m bays, to 39.6 m) with its A.2
        // weights. The grid is fine near the excitation and coarse far away, so it reads a
        // pure exponential to within 1.5 % from 0.5 to 10 dB/m (computed by hand: +0.1 % at
        // 0.5, −0.7 % at 1 and 2, −0.6 % at 5, −1.1 % at 10 dB/m); at 20 and 30 dB/m the
        // quarter-bay spacing is no longer fine (−3.8 %, −8.1 %). A.2 differs from the
        // trapezoid rule only at the last position (its interval is the whole spacing before
        // it): with one interval the two differ by that half spacing.
        let x: Vec<f64> = EN15461_POSITIONS_BAYS.iter().map(|k| k * 0.6).collect();
        for (dr, expected) in [
            (0.5, 0.0011),
            (1.0, -0.0073),
            (2.0, -0.0075),
            (5.0, -0.0062),
            (10.0, -0.0112),
            (20.0, -0.0381),
            (30.0, -0.0808),
        ] {
            let alpha = dr / TEN_LOG10_E;
            let r: Vec<f64> = x.iter().map(|x| (-alpha * x).exp()).collect();
            let got = en15461_decay_rate(&x, &r);
            let err = got / dr - 1.0;
            assert!(
                (err - expected).abs() < 1e-3,
                "{dr} dB/m: {got} ({err:+.4})"
            );
            if dr <= 10.0 {
                assert!(err.abs() < 0.015, "{dr} dB/m: {err:+.4}");
            }
        }
        // Two positions 0 and 1 m, ratios 1 and 1: A.2 sums 0.5 + 1.0, the trapezoid 0.5 + 0.5.
        assert!((en15461_decay_rate(&[0.0, 1.0], &[1.0, 1.0]) - TEN_LOG10_E / 1.5).abs() < 1e-12);
        assert!((summation_decay_rate(&[0.0, 1.0], &[1.0, 1.0]) - TEN_LOG10_E).abs() < 1e-12);
        assert!(en15461_decay_rate(&[0.0], &[1.0]).is_nan());
    }

    #[test]
    fn timoshenko_cut_on_of_the_canonical_rail() {
        // UIC60 as in docs/model.md: κ G A / (ρ I) by hand, G = E / 2.6.
        let rail = railwear::physics::track::TrackParams::canonical(
            railwear::physics::track::Pads::Soft,
            railwear::physics::damper::DamperDesign::None,
        )
        .rail;
        let g = rail.youngs_modulus_pa / 2.6;
        let hand = (rail.shear_coefficient * g * rail.area_m2
            / (rail.density_kg_m3 * rail.second_moment_m4))
            .sqrt()
            / std::f64::consts::TAU;
        let f = timoshenko_cut_on_hz(&rail);
        assert!((f - hand).abs() < 1e-9 * hand, "{f} {hand}");
        assert!((4500.0..6000.0).contains(&f), "cut-on {f} Hz");
    }

    #[test]
    fn summation_of_an_exponential_is_its_decay() {
        // |A|² = e^{−αx} sampled every h = 0.15 m to 450 m: the trapezoid sum of the infinite
        // series is (h/2)·coth(αh/2) = (1/α)(1 + (αh)²/12 + …), so the rule reads DR low by
        // (αh)²/12: 0.01 % at 1 dB/m, 1 % at 10 dB/m (the stop-band rates below 250 Hz). The
        // tail beyond 450 m is below e^{−20} of the sum at 0.2 dB/m. Tolerance 1e-4 against
        // the closed form, and the rule within (αh)²/12 + 1e-4 of the exact DR.
        let h = 0.15;
        for dr in [0.2, 1.0, 10.0] {
            let alpha = dr / TEN_LOG10_E;
            let x: Vec<f64> = (0..=3000).map(|i| h * f64::from(i)).collect();
            let r: Vec<f64> = x.iter().map(|x| (-alpha * x).exp()).collect();
            let got = summation_decay_rate(&x, &r);
            let closed = TEN_LOG10_E / (0.5 * h / (0.5 * alpha * h).tanh());
            assert!((got / closed - 1.0).abs() < 1e-4, "{dr}: {got} vs {closed}");
            let bias = (alpha * h).powi(2) / 12.0;
            assert!((got / dr - 1.0).abs() < bias + 1e-4, "{dr}: {got}");
        }
        assert!(summation_decay_rate(&[0.0], &[1.0]).is_nan());
    }

    #[test]
    fn bands_are_one_third_octaves() {
        let b = FrequencyBand::new(30).expect("1 kHz");
        assert_eq!(b.nominal_hz, 1000.0);
        assert!((b.centre_hz - 1000.0).abs() < 1e-9);
        assert!((b.upper_hz / b.lower_hz - libm::pow(10.0, 0.1)).abs() < 1e-12);
        let q = b.quadrature(9);
        let width: f64 = q.iter().map(|(_, w)| w).sum();
        assert!((width - (b.upper_hz - b.lower_hz)).abs() < 1e-9);
        assert!(q.iter().all(|(f, _)| *f > b.lower_hz && *f < b.upper_hz));
        assert_eq!(bands_between(100.0, 5000.0).expect("bands").len(), 18);
        assert!(bands_between(110.0, 5000.0).is_err());
        assert!(bands_between(1000.0, 500.0).is_err());
        assert!(FrequencyBand::new(38).is_none());
    }
}
