//! Rolling noise (docs/noise.md) against identities and hand calculations: the decay rate's
//! exact 10·log10 law on the rail component, the wheel/rail vibration split by the receptance
//! ratio, an undamped smooth-wheel case worked by hand at three frequencies, the speed law
//! for a roughness fixed in wavelength, and where a damper's benefit falls. Release mode
//! (`cargo test --release --test physics noise`).

use faer::c64;
use railwear::engine::decay::DecayOptions;
use railwear::engine::noise::{NoiseTrack, noise_track};
use railwear::physics::bands::{BAND_COUNT, FrequencyBand};
use railwear::physics::damper::DamperDesign;
use railwear::physics::interrupt::Interrupt;
use railwear::physics::noise::passby::a_weighted_power_w;
use railwear::physics::noise::radiation::{
    cylinder_radiation_efficiency, piston_radiation_efficiency,
};
use railwear::physics::noise::track_response::{
    BandResponse, FrequencyResponse, PointResponse, TrackResponse, contact_nodes,
};
use railwear::physics::noise::weighting::a_weighting_db;
use railwear::physics::noise::{BandNoise, NoiseParams, NoiseTrain, train_noise};
use railwear::physics::receptance::{DirectSolver, RailDamping};
use railwear::physics::track::{Pads, TrackModel, TrackParams};

fn track(pads: Pads, design: DamperDesign, options: &DecayOptions) -> NoiseTrack {
    noise_track(
        &TrackParams::canonical(pads, design),
        options,
        &Interrupt::new(),
        2,
    )
    .expect("noise track")
}

fn freight() -> NoiseTrain {
    NoiseTrain {
        speed_m_s: 29.44,
        unsprung_mass_kg: 488.5,
        contact_semi_length_m: 7.97e-3,
        contact_stiffness_n_per_m: 1.4e9,
    }
}

fn db(w: f64) -> f64 {
    10.0 * w.log10()
}

#[test]
fn noise_a_weighting_matches_the_iec_table() {
    // IEC 61672-1:2013 Table 3, nominal 100 … 5000 Hz.
    let table = [
        -19.1, -16.1, -13.4, -10.9, -8.6, -6.6, -4.8, -3.2, -1.9, -0.8, 0.0, 0.6, 1.0, 1.2, 1.3,
        1.2, 1.0, 0.5,
    ];
    for (i, a) in table.iter().enumerate() {
        let band = FrequencyBand::new(20 + i as i32).expect("band");
        let got = a_weighting_db(band.centre_hz);
        assert!(
            (got - a).abs() <= 0.1,
            "{} Hz: {got:.2} against {a}",
            band.nominal_hz
        );
    }
    assert!(a_weighting_db(1000.0).abs() < 1e-9);
}

#[test]
fn noise_radiation_efficiencies_have_their_asymptotes() {
    let (a, c) = (0.075, 343.2);
    // ka = 0.05 and 0.1: σ₁ → (π/2)(ka)³ (next term is O((ka)²) relative).
    for ka in [0.05_f64, 0.1] {
        let f = ka * c / (std::f64::consts::TAU * a);
        let expected = std::f64::consts::PI / 2.0 * ka.powi(3);
        let got = cylinder_radiation_efficiency(f, a, c);
        assert!(
            (got / expected - 1.0).abs() < 0.02,
            "ka {ka}: {got} against {expected}"
        );
    }
    // ka = 40: σ₁ → 1.
    let f = 40.0 * c / (std::f64::consts::TAU * a);
    assert!((cylinder_radiation_efficiency(f, a, c) - 1.0).abs() < 0.02);
    assert!((piston_radiation_efficiency(1e5, 0.32, c) - 1.0).abs() < 1e-3);
    let low = piston_radiation_efficiency(10.0, 0.32, c);
    let ka = std::f64::consts::TAU * 10.0 * (0.32 / std::f64::consts::PI).sqrt() / c;
    assert!((low / (ka * ka / 2.0) - 1.0).abs() < 0.01);
}

#[test]
fn noise_decay_rate_alone_moves_the_rail_component_by_ten_log_its_ratio() {
    let t = track(Pads::Soft, DamperDesign::None, &DecayOptions::default());
    let params = NoiseParams::default();
    let rough = vec![0.0; BAND_COUNT];
    let before = train_noise(
        &t.response,
        &t.decay_rate_db_per_m,
        &rough,
        &freight(),
        &params,
    )
    .expect("noise");
    // Every band's rate changed by its own factor, 0.5 to 4.
    let changed: Vec<f64> = t
        .decay_rate_db_per_m
        .iter()
        .enumerate()
        .map(|(i, d)| d * (0.5 + 3.5 * i as f64 / 17.0))
        .collect();
    let after = train_noise(&t.response, &changed, &rough, &freight(), &params).expect("noise");
    for ((b, a), (d0, d1)) in before
        .iter()
        .zip(&after)
        .zip(t.decay_rate_db_per_m.iter().zip(&changed))
    {
        if !b.roughness_covered {
            assert_eq!((a.rail_power_w, b.rail_power_w), (0.0, 0.0));
            continue;
        }
        let step = db(a.rail_power_w) - db(b.rail_power_w);
        let law = 10.0 * (d0 / d1).log10();
        assert!(
            (step - law).abs() < 1e-9,
            "{} Hz: {step} against {law}",
            b.band_centre_hz
        );
        assert_eq!(a.sleeper_power_w, b.sleeper_power_w);
        assert_eq!(a.rail_velocity_db, b.rail_velocity_db);
    }
}

/// A synthetic track whose rail receptance is `ratio` times the wheel's at every frequency.
fn proportional_track(ratio: f64, train: &NoiseTrain) -> TrackResponse {
    let bands = (20..=37)
        .filter_map(FrequencyBand::new)
        .map(|band| BandResponse {
            band,
            frequencies: band
                .quadrature(3)
                .into_iter()
                .map(|(f, w)| {
                    let omega = std::f64::consts::TAU * f;
                    let wheel = -1.0 / (train.unsprung_mass_kg * omega * omega);
                    FrequencyResponse {
                        frequency_hz: f,
                        weight_hz: w,
                        at: vec![PointResponse {
                            rail_receptance: c64::new(ratio * wheel, 0.0),
                            sleeper_receptance_sq: 0.0,
                        }],
                    }
                })
                .collect(),
        })
        .collect();
    TrackResponse {
        contact_x_m: vec![0.0],
        bands,
    }
}

#[test]
fn noise_wheel_and_rail_vibration_split_by_the_receptance_ratio() {
    let train = freight();
    let params = NoiseParams::default();
    let rough = vec![0.0; BAND_COUNT];
    let rates = vec![1.0; 18];
    for ratio in [1.0, 2.0, 0.25] {
        let t = proportional_track(ratio, &train);
        let bands = train_noise(&t, &rates, &rough, &train, &params).expect("noise");
        for b in bands.iter().filter(|b| b.roughness_covered) {
            let (r, w) = (
                b.rail_velocity_db.expect("rail"),
                b.wheel_velocity_db.expect("wheel"),
            );
            let expected = 20.0 * f64::log10(ratio);
            assert!(
                (r - w - expected).abs() < 1e-9,
                "ratio {ratio}, {} Hz: rail − wheel = {} dB, expected {expected}",
                b.band_centre_hz,
                r - w
            );
        }
    }
}

/// The hand calculation of one band with one quadrature frequency (the band centre, weight the
/// bandwidth) for a rail roughness of 0 dB re 1 µm and a smooth wheel: W_R, W_S (W) and the
/// rail velocity level.
fn by_hand(
    solver: &DirectSolver,
    dofs: &[usize],
    sleepers: &[usize],
    band: &FrequencyBand,
    decay_rate: f64,
) -> (f64, f64, f64) {
    let (rho_c, a, s) = (1.204 * 343.2, 0.075, 0.32);
    let (m, kh, a0, v) = (488.5, 1.4e9, 7.97e-3, 29.44);
    let f = band.centre_hz;
    let omega = std::f64::consts::TAU * f;
    // Roughness 1 µm rms at λ = V/f, through the contact filter 2J₁(ka₀)/(ka₀).
    let z = omega / v * a0;
    let h = 2.0 * libm::j1(z) / z;
    let r = 1e-6 * h;
    let (mut v_r2, mut v_s2) = (0.0, 0.0);
    for &dof in dofs {
        let mut rhs = faer::Mat::<c64>::zeros(solver.ndof(), 1);
        rhs[(dof, 0)] = c64::new(1.0, 0.0);
        let u = solver.solve(omega, rhs.as_ref()).expect("solve");
        let alpha_r = u[(dof, 0)];
        let total = alpha_r + c64::new(-1.0 / (m * omega * omega) + 1.0 / kh, 0.0);
        let force = r / total.norm();
        v_r2 += (omega * alpha_r.norm() * force).powi(2) / dofs.len() as f64;
        let sum: f64 = sleepers.iter().map(|&d| u[(d, 0)].norm_sqr()).sum();
        v_s2 += omega * omega * sum * force * force / dofs.len() as f64;
    }
    let sigma_r = cylinder_radiation_efficiency(f, a, 343.2);
    let sigma_s = piston_radiation_efficiency(f, s, 343.2);
    let length = 2.0 * 10.0 / (decay_rate * std::f64::consts::LN_10);
    let w_r = rho_c * sigma_r * std::f64::consts::PI * a * v_r2 * length;
    let w_s = rho_c * sigma_s * s * v_s2;
    (w_r, w_s, 10.0 * (v_r2 / 1e-18).log10())
}

#[test]
fn noise_undamped_smooth_wheel_case_matches_a_hand_calculation() {
    let options = DecayOptions {
        frequencies_per_band: 1,
        ..DecayOptions::default()
    };
    let t = track(Pads::Soft, DamperDesign::None, &options);
    let params = NoiseParams {
        wheel_roughness_db: vec![-400.0; BAND_COUNT],
        ..NoiseParams::default()
    };
    let bands = train_noise(
        &t.response,
        &t.decay_rate_db_per_m,
        &[0.0; BAND_COUNT],
        &freight(),
        &params,
    )
    .expect("noise");
    let mut p = TrackParams::canonical(Pads::Soft, DamperDesign::None);
    p.bays = options.bays;
    p.elements_per_bay = options.elements_per_bay;
    let model = TrackModel::new(&p).expect("model");
    let solver = DirectSolver::with_rail_damping(&model, RailDamping::default()).expect("solver");
    let dofs: Vec<usize> = contact_nodes(&model)
        .iter()
        .map(|&n| model.rail_w[n].expect("free"))
        .collect();
    let sleepers: Vec<usize> = model.sleeper.iter().flatten().copied().collect();
    for nominal in [250.0, 1000.0, 3150.0] {
        let i = bands
            .iter()
            .position(|b| b.band_centre_hz == nominal)
            .expect("band");
        let band = FrequencyBand::from_nominal(nominal).expect("band");
        let (w_r, w_s, v_db) = by_hand(&solver, &dofs, &sleepers, &band, t.decay_rate_db_per_m[i]);
        let b: &BandNoise = &bands[i];
        println!(
            "{nominal} Hz: W_R {:.4e} (hand {w_r:.4e}) W_S {:.4e} (hand {w_s:.4e}) v_R {:.2} dB (hand {v_db:.2})",
            b.rail_power_w,
            b.sleeper_power_w,
            b.rail_velocity_db.unwrap_or(f64::NAN)
        );
        assert!(
            (db(b.rail_power_w) - db(w_r)).abs() < 0.01,
            "{nominal} Hz rail"
        );
        assert!(
            (db(b.sleeper_power_w) - db(w_s)).abs() < 0.01,
            "{nominal} Hz sleeper"
        );
        assert!((b.rail_velocity_db.expect("v") - v_db).abs() < 0.01);
    }
}

/// A-weighted total (rail + sleepers) over the bands both runs cover, dB(A) re 1 pW.
fn a_total(bands: &[BandNoise], covered: &[bool]) -> f64 {
    let (f, w): (Vec<f64>, Vec<f64>) = bands
        .iter()
        .zip(covered)
        .filter(|(_, c)| **c)
        .map(|(b, _)| {
            let band = FrequencyBand::from_nominal(b.band_centre_hz).expect("band");
            (band.centre_hz, b.rail_power_w + b.sleeper_power_w)
        })
        .unzip();
    db(a_weighted_power_w(&f, &w) / 1e-12)
}

#[test]
fn noise_rises_thirty_log_speed_for_a_roughness_rising_as_wavelength_cubed() {
    let t = track(Pads::Soft, DamperDesign::None, &DecayOptions::default());
    let speeds = [20.0, 40.0];
    // r² ∝ λ³ (+3 dB per band towards long wavelengths), a negligible contact patch and a
    // smooth wheel: at a fixed frequency the roughness, and so every power, goes as V³.
    let rough: Vec<f64> = (0..BAND_COUNT).map(|i| -3.0 * i as f64).collect();
    let params = NoiseParams {
        wheel_roughness_db: vec![-400.0; BAND_COUNT],
        ..NoiseParams::default()
    };
    let run = |v: f64, a0: f64, rough: &[f64], params: &NoiseParams| {
        let train = NoiseTrain {
            speed_m_s: v,
            contact_semi_length_m: a0,
            ..freight()
        };
        train_noise(&t.response, &t.decay_rate_db_per_m, rough, &train, params).expect("noise")
    };
    let (slow, fast) = (
        run(speeds[0], 1e-7, &rough, &params),
        run(speeds[1], 1e-7, &rough, &params),
    );
    let law = 30.0 * (speeds[1] / speeds[0]).log10();
    let covered: Vec<bool> = slow
        .iter()
        .zip(&fast)
        .map(|(a, b)| a.roughness_covered && b.roughness_covered)
        .collect();
    for ((a, b), c) in slow.iter().zip(&fast).zip(&covered) {
        if *c {
            let step = db(b.rail_power_w) - db(a.rail_power_w);
            assert!(
                (step - law).abs() < 0.01,
                "{} Hz: {step:.3} dB",
                a.band_centre_hz
            );
        }
    }
    let step = a_total(&fast, &covered) - a_total(&slow, &covered);
    assert!(
        (step - law).abs() < 0.01,
        "A-weighted: {step:.3} dB against {law:.3}"
    );
    // The default spectra (ISO 3095 limit − 5 dB on the rail, the limit on the wheel) with the
    // freight contact patch: the slope measured, printed for docs/noise.md.
    let iso: Vec<f64> = railwear::physics::bands::default_initial_spectrum_db().to_vec();
    let default = NoiseParams::default();
    let (slow, fast) = (
        run(speeds[0], 7.97e-3, &iso, &default),
        run(speeds[1], 7.97e-3, &iso, &default),
    );
    let covered: Vec<bool> = slow
        .iter()
        .zip(&fast)
        .map(|(a, b)| a.roughness_covered && b.roughness_covered)
        .collect();
    let slope =
        (a_total(&fast, &covered) - a_total(&slow, &covered)) / (speeds[1] / speeds[0]).log10();
    println!(
        "default roughness: {slope:.1}·log10(V) between {} and {} m/s",
        speeds[0], speeds[1]
    );
    assert!((10.0..=40.0).contains(&slope), "slope {slope}");
}

#[test]
fn noise_damper_benefit_on_the_rail_is_largest_where_the_decay_rate_rises_most() {
    let options = DecayOptions::default();
    let params = NoiseParams::default();
    let rough = railwear::physics::bands::default_initial_spectrum_db().to_vec();
    for design in [DamperDesign::LumpedMass, DamperDesign::TwoFrequency] {
        let bare = track(Pads::Soft, DamperDesign::None, &options);
        let damped = track(Pads::Soft, design, &options);
        let run = |t: &NoiseTrack| {
            train_noise(
                &t.response,
                &t.decay_rate_db_per_m,
                &rough,
                &freight(),
                &params,
            )
            .expect("noise")
        };
        let (a, b) = (run(&bare), run(&damped));
        let benefit: Vec<f64> = a
            .iter()
            .zip(&b)
            .map(|(x, y)| db(x.rail_power_w) - db(y.rail_power_w))
            .collect();
        let rise: Vec<f64> = bare
            .decay_rate_db_per_m
            .iter()
            .zip(&damped.decay_rate_db_per_m)
            .map(|(x, y)| 10.0 * (y / x).log10())
            .collect();
        let (best, _) = railwear::physics::bands::peak(&benefit);
        let (most, top) = railwear::physics::bands::peak(&rise);
        println!(
            "{design:?}: largest rail benefit {:.1} dB at {} Hz (decay-rate term {:.1} dB); \
             largest 10·log10 DR ratio {top:.1} dB at {} Hz",
            benefit[best], a[best].band_centre_hz, rise[best], a[most].band_centre_hz
        );
        // The largest benefit falls among the bands where the decay rate rises by at least
        // half its largest rise (in dB) ...
        assert!(
            rise[best] >= 0.5 * top,
            "{design:?}: best band {best}, rise there {}",
            rise[best]
        );
        // ... and where the decay rate barely moves (by < 1 dB), the contact vibration moves
        // by < 1 dB too: the benefit there is the decay-rate term within 1 dB.
        for (i, (r, g)) in rise.iter().zip(&benefit).enumerate() {
            if r.abs() < 1.0 && g.is_finite() {
                assert!(
                    (g - r).abs() < 1.0,
                    "{design:?} band {i}: rise {r:.2} dB, benefit {g:.2} dB"
                );
            }
        }
    }
}
