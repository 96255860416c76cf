//! The absorber elastomer's temperature dependence (`railwear::physics::temperature`,
//! docs/model.md §2.4): the shift laws against their closed forms, the reference temperature
//! changing nothing (bit for bit), and a temperature sweep moving the absorber's natural
//! frequency as the stated parameters imply, computed here independently of the library.

use railwear::physics::damper::{DamperDesign, DamperParams, Elastomer};
use railwear::physics::temperature::{ShiftLaw, TemperatureShift};
use railwear::physics::track::{TrackError, TrackParams};

/// Ferry (1980) Table 11-II, polyisobutylene: C₁ᵍ = 16.6, C₂ᵍ = 104 K, T_g = 205 K, moved to
/// T_ref = 293.15 K (20 °C): C₂ = C₂ᵍ + T_ref − T_g, C₁ = C₁ᵍ C₂ᵍ / C₂.
const C2_K: f64 = 104.0 + 293.15 - 205.0;
const C1: f64 = 16.6 * 104.0 / C2_K;

/// log₁₀ a_T = −C₁ (T − 20) / (C₂ + T − 20), written out.
fn wlf(t_c: f64) -> f64 {
    10f64.powf(-C1 * (t_c - 20.0) / (C2_K + t_c - 20.0))
}

fn close(a: f64, b: f64, rel: f64) -> bool {
    (a / b - 1.0).abs() <= rel
}

#[test]
fn wlf_and_arrhenius_shifts_are_their_closed_forms() {
    let wlf_default = TemperatureShift::default();
    assert_eq!(wlf_default.reference_temperature_c, 20.0);
    for t in [
        -40.0, -30.0, -20.0, -5.5, 0.0, 10.0, 19.9, 20.0, 25.0, 40.0, 60.0,
    ] {
        let got = wlf_default.shift_factor(t);
        assert!(close(got, wlf(t), 1e-12), "{t} °C: {got} vs {}", wlf(t));
    }
    // Colder relaxes more slowly: a_T decreases with temperature, through 1 at 20 °C.
    assert!(wlf(-20.0) > 100.0 && wlf(40.0) < 0.2);
    // A user's WLF constants (the "universal" 8.86, 101.6 K about 0 °C).
    let universal = TemperatureShift {
        reference_temperature_c: 0.0,
        law: ShiftLaw::Wlf {
            c1: 8.86,
            c2_k: 101.6,
        },
        entropic_static_stiffness: true,
    };
    for t in [-30.0, 0.0, 35.0] {
        let want = 10f64.powf(-8.86 * t / (101.6 + t));
        assert!(close(universal.shift_factor(t), want, 1e-12), "{t}");
    }
    // Arrhenius with E_a = 120 kJ/mol about 20 °C: ln a_T = (E_a/R)(1/T − 1/T_ref), kelvin.
    let arrhenius = TemperatureShift {
        law: ShiftLaw::Arrhenius {
            activation_energy_j_per_mol: 120e3,
        },
        ..TemperatureShift::default()
    };
    for t in [-40.0f64, -10.0, 20.0, 45.0, 60.0] {
        let want = (120e3 / 8.314_462_618 * (1.0 / (t + 273.15) - 1.0 / 293.15)).exp();
        assert!(close(arrhenius.shift_factor(t), want, 1e-12), "{t}");
    }
    // Entropic static stiffness: T/T_ref in kelvin, or 1 when switched off.
    assert!(close(
        wlf_default.static_stiffness_ratio(-20.0),
        253.15 / 293.15,
        1e-15
    ));
    let off = TemperatureShift {
        entropic_static_stiffness: false,
        ..TemperatureShift::default()
    };
    assert_eq!(off.static_stiffness_ratio(-20.0), 1.0);
}

fn bits(e: &Elastomer) -> Vec<u64> {
    let mut v = vec![e.static_stiffness_n_per_m.to_bits()];
    for m in &e.maxwell {
        v.push(m.stiffness_n_per_m.to_bits());
        v.push(m.damping_n_s_per_m.to_bits());
    }
    v
}

#[test]
fn at_the_reference_temperature_nothing_changes_bit_for_bit() {
    let shift = TemperatureShift::default();
    let e = Elastomer::default().scaled(1.234_567);
    assert_eq!(bits(&e.at_temperature(&shift, 20.0)), bits(&e));
    assert_eq!(shift.shift_factor(20.0).to_bits(), 1.0f64.to_bits());
    assert_eq!(
        shift.static_stiffness_ratio(20.0).to_bits(),
        1.0f64.to_bits()
    );
    for design in DamperDesign::ALL {
        for tuning_hz in [None, Some(800.0)] {
            let today = DamperParams {
                tuning_hz: tuning_hz.filter(|_| design != DamperDesign::TwoFrequency),
                ..DamperParams::with_design(design)
            };
            let explicit = DamperParams {
                elastomer_temperature_c: 20.0,
                ..today
            };
            assert_eq!(today.elastomer_temperature_c, 20.0);
            assert_eq!(
                bits(&explicit.tuned_elastomer(0.6)),
                bits(&today.reference_tuned_elastomer(0.6)),
                "{design:?}"
            );
            assert_eq!(
                explicit.natural_frequency_hz(0.6).map(f64::to_bits),
                today.natural_frequency_hz(0.6).map(f64::to_bits)
            );
        }
    }
}

/// The natural frequency of `m` kg on the canonical elastomer at `t_c` °C, from the closed
/// form only: Re k*_T(ω) = k_d r + Σ k_i (ω a_T τ_i)² / (1 + (ω a_T τ_i)²), r = T/T_ref in
/// kelvin (entropic) or 1, with Re k*_T(ω) = m ω² solved by fixed-point iteration
/// ω ← √(Re k*_T(ω)/m) (a contraction: Re k* grows far slower than ω²).
fn expected_natural_frequency_hz(m: f64, t_c: f64, entropic: bool) -> f64 {
    let (kd, k1, c1, k2, c2) = (4.37e8, 2.67e8, 2.26e5, 2.60e8, 2.08e4);
    let a_t = wlf(t_c);
    let ratio = if entropic {
        (t_c + 273.15) / 293.15
    } else {
        1.0
    };
    let re_k = |w: f64| {
        let branch = |k: f64, c: f64| {
            let x = w * a_t * c / k;
            k * x * x / (1.0 + x * x)
        };
        kd * ratio + branch(k1, c1) + branch(k2, c2)
    };
    let mut w = 2.0 * std::f64::consts::PI * 1000.0;
    for _ in 0..200 {
        w = (re_k(w) / m).sqrt();
    }
    w / (2.0 * std::f64::consts::PI)
}

/// The lumped absorber from −40 to 60 °C: the library's natural frequency is the closed
/// form's at every temperature, with the static stiffness entropic (the default) and
/// constant. With a constant k_d, cold → longer relaxation times → the Maxwell branches
/// engaged → stiffer → higher, at every step. With the entropic k_d ∝ T the same holds from
/// 0 to 50 °C; colder than 0 °C the branches are fully engaged (a_T f beyond the fitted
/// 100 Hz–3 kHz window: the two-branch model has no more stiffness to give) and the entropic
/// k_d still softens with cold, so the frequency peaks at 0 °C on this grid; above 50 °C the
/// branches are relaxed and k_d ∝ T stiffens with heat (docs/model.md §2.4).
#[test]
fn a_temperature_sweep_moves_the_absorber_frequency_as_the_parameters_imply() {
    let temperatures = [
        -40.0, -30.0, -20.0, -10.0, 0.0, 10.0, 20.0, 30.0, 40.0, 50.0, 60.0,
    ];
    for entropic in [true, false] {
        let mut seen = Vec::new();
        for t in temperatures {
            let mut p = DamperParams {
                elastomer_temperature_c: t,
                ..DamperParams::with_design(DamperDesign::LumpedMass)
            };
            p.elastomer_shift.entropic_static_stiffness = entropic;
            let got = p.natural_frequency_hz(0.6).expect("a root");
            let want = expected_natural_frequency_hz(18.0, t, entropic);
            assert!(close(got, want, 1e-9), "{t} °C: {got} Hz vs {want} Hz");
            let w = 2.0 * std::f64::consts::PI * got;
            seen.push((t, got, p.tuned_elastomer(0.6).loss_factor(w)));
        }
        for (t, f, eta) in &seen {
            println!(
                "lumped 18 kg, entropic k_d {entropic}: {t:>5} °C {f:7.1} Hz, loss factor {eta:.3}"
            );
        }
        let f: Vec<f64> = seen.iter().map(|s| s.1).collect();
        let warmer_is_lower = |k: usize| f[k + 1] < f[k];
        if entropic {
            // 0 °C is index 4, 50 °C index 9.
            assert!((4..9).all(warmer_is_lower), "{seen:?}");
            assert!((0..4).all(|k| f[k + 1] > f[k]), "{seen:?}");
            assert!(f[10] > f[9], "{seen:?}");
        } else {
            assert!((0..10).all(warmer_is_lower), "{seen:?}");
        }
    }
    // The tuning holds at 20 °C and is moved from there: a 700 Hz absorber at −20 °C sits
    // where the closed form puts it (same scale s on every constant).
    let tuned = DamperParams {
        tuning_hz: Some(700.0),
        elastomer_temperature_c: -20.0,
        ..DamperParams::with_design(DamperDesign::LumpedMass)
    };
    let s = tuned
        .reference_tuned_elastomer(0.6)
        .static_stiffness_n_per_m
        / 4.37e8;
    let want = expected_natural_frequency_hz(18.0 / s, -20.0, true);
    let got = tuned.natural_frequency_hz(0.6).expect("root");
    assert!(close(got, want, 1e-9), "{got} vs {want}");
    assert!(got > 700.0, "{got}");
}

#[test]
fn the_shifted_elastomer_keeps_its_springs_and_scales_its_dashpots() {
    let shift = TemperatureShift::default();
    let e = Elastomer::default();
    let cold = e.at_temperature(&shift, -20.0);
    let a = wlf(-20.0);
    for (m, c) in e.maxwell.iter().zip(&cold.maxwell) {
        assert_eq!(m.stiffness_n_per_m, c.stiffness_n_per_m);
        assert!(close(
            c.relaxation_time_s(),
            a * m.relaxation_time_s(),
            1e-12
        ));
    }
    assert!(close(
        cold.static_stiffness_n_per_m,
        4.37e8 * 253.15 / 293.15,
        1e-15
    ));
}

#[test]
fn a_temperature_outside_the_law_is_refused_naming_the_field() {
    let mut p = TrackParams::default();
    p.damper.design = DamperDesign::LumpedMass;
    // The default WLF holds down to T_ref − C₂ = −172 °C; below it the law is singular.
    p.damper.elastomer_temperature_c = -180.0;
    match p.validate() {
        Err(TrackError::OutOfRange { field, .. }) => {
            assert_eq!(field, "damper.elastomer_temperature_c")
        }
        other => panic!("{other:?}"),
    }
    p.damper.elastomer_temperature_c = f64::NAN;
    assert!(matches!(
        p.validate(),
        Err(TrackError::OutOfRange {
            field: "damper.elastomer_temperature_c",
            ..
        })
    ));
    p.damper.elastomer_temperature_c = 0.0;
    p.damper.elastomer_shift.law = ShiftLaw::Wlf {
        c1: -1.0,
        c2_k: 100.0,
    };
    assert!(matches!(
        p.validate(),
        Err(TrackError::OutOfRange {
            field: "damper.elastomer_shift.law.c1",
            ..
        })
    ));
}
