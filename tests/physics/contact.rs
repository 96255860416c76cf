//! The non-steady tangential contact (docs/model.md §7a) against independent truth: Carter's
//! closed form at constant load, convergence under refinement of the strip, and the
//! long-wavelength limit in which it must agree with the quasi-steady route. Release mode.

use railwear::physics::transient::{
    NonSteadyContact, Zone, non_steady_wheel_wear, strip_reference_length_m,
};
use railwear::physics::wear::{
    RailSamples, TangentialModel, WearParams, WheelPassage, quasi_steady_wheel_wear,
};
use railwear::physics::wear_response::{harmonic_wear_response, steady_gain};

/// The strip element of the single-strip checks below, m: the one-grid element at which the
/// strip meets Carter's steady state and its own refinement (the job default, 0.25 mm, relies
/// on 8 shifted grids for a passage: `tests/engine/contact_passage.rs`).
const STRIP_ELEMENT_M: f64 = 0.125e-3;

const R: f64 = 0.46;

/// Carter's traction at ξ (m from the centre, forward positive), Pa.
fn carter_traction(w: &WearParams, force_n: f64, xi: f64) -> f64 {
    let c = w.contact(force_n, R);
    let (a, s) = (c.semi_length_m, c.stick_half_length_m);
    if xi.abs() >= a {
        return 0.0;
    }
    let full = w.friction * c.peak_pressure_pa * (1.0 - (xi / a).powi(2)).sqrt();
    let d = a - s;
    let inner = if s > 0.0 && (xi - d).abs() < s {
        w.friction * c.peak_pressure_pa * (s / a) * (1.0 - ((xi - d) / s).powi(2)).sqrt()
    } else {
        0.0
    };
    full - inner
}

/// Constant load: after the contact has rolled 4 semi-lengths from rest the traction, the
/// tangential force, the slip zone and the frictional work are Carter's, at the strip element
/// [`STRIP_ELEMENT_M`] (0.125 mm). Tolerances: 1 % for Q′ and the frictional power; the traction within
/// 1 % of μp₀ in rms over the contact and 3 % at worst (the worst element is the one at the
/// stick/slip boundary, where Carter's traction has a kink the element average cannot follow);
/// the slip zone — from the trailing edge −a to the rear edge of the first stick element —
/// within one element (0.125 mm, 0.8 % of 2a at 100 kN) of Carter's 2(a − c).
#[test]
fn constant_load_reproduces_carter() {
    for (force, creep) in [(100e3, 0.001), (60e3, 0.001), (40e3, 0.001), (100e3, 0.002)] {
        let w = WearParams {
            creepage: creep,
            ..WearParams::default()
        };
        let c = w.contact(force, R);
        let a = c.semi_length_m;
        let h = STRIP_ELEMENT_M;
        let l = strip_reference_length_m(w.contact_width_m, w.poisson);
        let mut strip = NonSteadyContact::new(&w, R, h, a, l);
        for _ in 0..(8.0 * a / h) as usize {
            let s = strip.step(force);
            assert!(!s.unconverged);
        }
        let mu_p0 = w.friction * c.peak_pressure_pa;
        let (mut worst, mut sum2, mut count) = (0.0_f64, 0.0, 0);
        for (i, q) in strip.traction_pa().iter().enumerate() {
            let x = strip.position_m(i);
            if x.abs() < a {
                let e = q - carter_traction(&w, force, x);
                worst = worst.max(e.abs());
                sum2 += e * e;
                count += 1;
            }
        }
        let rms = (sum2 / count as f64).sqrt();
        let q_total = strip.traction_per_width_n_m();
        let first_stick = strip
            .zones()
            .iter()
            .position(|z| *z == Zone::Stick)
            .expect("a stick zone");
        let slip_len = strip.position_m(first_stick) - 0.5 * h + a;
        let carter_slip = 2.0 * (a - c.stick_half_length_m);
        // Σ|q S| (J/m² per step over elements of width h, per step of length h) is the
        // frictional work per unit width and unit rolled distance; Carter: Q′ ξ_c.
        let power: f64 = (0..strip.len())
            .map(|i| strip.work_j_per_m2(i))
            .sum::<f64>();
        let carter_power = c.traction_per_width_n_m * creep;
        println!(
            "F {force} ξ {creep}: traction rms {:.4}, worst {:.4} of μp0; Q′/Carter {:.5}; \
             slip zone {:.3} vs {:.3} mm; power/Carter {:.5}",
            rms / mu_p0,
            worst / mu_p0,
            q_total / c.traction_per_width_n_m,
            slip_len * 1e3,
            carter_slip * 1e3,
            power / carter_power
        );
        assert!(rms <= 0.01 * mu_p0 && worst <= 0.03 * mu_p0, "traction");
        assert!(
            (q_total / c.traction_per_width_n_m - 1.0).abs() <= 0.01,
            "Q′"
        );
        assert!((slip_len - carter_slip).abs() <= h * 1.0001, "slip zone");
        assert!((power / carter_power - 1.0).abs() <= 0.01, "power");
    }
}

/// Constant load through the wear route: every sample loses (K/ρ) Q′ ξ_c (1 %), as the
/// quasi-steady route does exactly.
#[test]
fn constant_load_wear_is_carters() {
    let w = WearParams {
        tangential: TangentialModel::NonSteady,
        ..WearParams::default()
    };
    let f = vec![100e3; 2001];
    let passage = WheelPassage {
        force_n: &f,
        start_m: 0.0,
        step_m: 0.5e-3,
        speed_m_s: 30.0,
        radius_m: R,
    };
    let samples = RailSamples {
        x0_m: 0.2,
        dx_m: 0.5e-3,
        count: 600,
    };
    let dz = non_steady_wheel_wear(&w, &passage, samples);
    let quasi = quasi_steady_wheel_wear(&w, &passage, samples);
    for (d, q) in dz.iter().zip(&quasi) {
        assert!((d / q - 1.0).abs() <= 0.01, "{d} vs {q}");
    }
}

/// The wear response to a harmonic load at corrugation wavelengths converges as one strip grid
/// is refined (ε = 5 %): at 0.125 mm gain and phase are within 2 % and 1.5° of the
/// results at half of it, at the shortest corrugation band and one in the middle (measured
/// over 16–63 mm: worst 1.3 % and 0.9°; one grid of 0.25 mm is still up to 11 % off; the job
/// default, 8 shifted grids of 0.25 mm, is within 0.4 % and 2.2° of 8 of 0.125 mm at 16 mm).
#[test]
fn harmonic_response_converges_under_refinement() {
    let w = WearParams {
        non_steady_element_m: STRIP_ELEMENT_M,
        non_steady_offsets: 1,
        ..WearParams::default()
    };
    for lambda in [0.016, 0.04] {
        let at = |h: f64| {
            let w = WearParams {
                non_steady_element_m: h,
                ..w
            };
            harmonic_wear_response(&w, TangentialModel::NonSteady, 30.0, R, 100e3, lambda)
        };
        let (coarse, fine) = (at(w.non_steady_element_m), at(0.5 * w.non_steady_element_m));
        println!(
            "λ {lambda}: gain {:.4} / {:.4}, phase {:.2}° / {:.2}°",
            coarse.gain, fine.gain, coarse.phase_deg, fine.phase_deg
        );
        assert!((coarse.gain / fine.gain - 1.0).abs() <= 0.02);
        assert!((coarse.phase_deg - fine.phase_deg).abs() <= 1.5);
    }
}

/// Far above the contact length the load changes slowly and both models must give Carter's
/// steady response: gain d ln W / d ln F = 1 − (1 − β)/(2 − β) (β = ξ_c R/(μa), 0.553 at
/// 100 kN) within 2 % at λ = 2 m, and the two models' phases within 1.5° of each other.
/// The phases are not zero: a point is worn while the slip zone, centred c ≈ 6.4 mm behind
/// the contact centre, passes it (k·c = 1.2° at 2 m), and in the quasi-steady model the zone's
/// edges move with a(x), which modulates the time a point spends in it by ≈ (a k/2)/T (another
/// 1.3°); they differ in O(k a) (at 0.5 m: 9.8° quasi-steady, 5.8° non-steady).
#[test]
fn long_wavelengths_give_carters_steady_gain() {
    let w = WearParams::default();
    let steady = steady_gain(&w, R, 100e3);
    assert!((steady - 0.553).abs() < 0.001, "{steady}");
    let mut phases = Vec::new();
    for model in [TangentialModel::QuasiSteady, TangentialModel::NonSteady] {
        let r = harmonic_wear_response(&w, model, 30.0, R, 100e3, 2.0);
        println!(
            "{model:?}: gain {:.4} (steady {steady:.4}), phase {:.2}°",
            r.gain, r.phase_deg
        );
        assert!((r.gain / steady - 1.0).abs() <= 0.02);
        phases.push(r.phase_deg);
    }
    assert!((phases[0] - phases[1]).abs() <= 1.5, "{phases:?}");
}

/// The reference length of the 2D kernel (module docs of `physics::transient`): the default
/// is 9.0 mm for 2b = 8 mm, and the response depends on it — printed for docs/model.md,
/// asserted only to stay finite and to differ (the constant does act in a non-steady state).
/// Below a quarter of the contact length (≈ 4 mm at 100 kN) the discrete kernel is no longer
/// positive definite and the answer is meaningless; the factors stay above that.
#[test]
fn reference_length_default_and_sensitivity() {
    let w = WearParams::default();
    let l = strip_reference_length_m(w.contact_width_m, w.poisson);
    assert!((l - 9.035e-3).abs() < 0.005e-3, "{l}");
    let mut gains = Vec::new();
    for factor in [2.0 / 3.0, 1.0, 1.5, 3.0] {
        let wl = WearParams {
            reference_length_m: Some(l * factor),
            ..w
        };
        for lambda in [0.025, 0.063] {
            let r = harmonic_wear_response(&wl, TangentialModel::NonSteady, 30.0, R, 100e3, lambda);
            println!(
                "L = {:.2} mm, λ {lambda}: gain {:.4}, phase {:.2}°",
                l * factor * 1e3,
                r.gain,
                r.phase_deg
            );
            assert!(r.gain.is_finite() && r.phase_deg.is_finite());
            if lambda == 0.025 {
                gains.push(r.gain);
            }
        }
    }
    assert!((gains[0] - gains[3]).abs() > 1e-3);
}

/// The committed reference-length sweep (`docs/contact-model/reference-length.json`, written
/// by `examples/reference_length.rs`, quoted in docs/model.md §7.6) is what the 2D march
/// computes today: its best L's row and its default-L row at 63 and 16 mm, recomputed here,
/// to 1e-12 (the same route and inputs, so the same bits but for the JSON's decimal round
/// trip). A change to the 2D march fails here until the sweep is rerun.
#[test]
fn the_committed_reference_length_sweep_is_current() {
    use railwear::physics::wear_response::{HarmonicLoad, harmonic_wear_response_at};
    let path = concat!(
        env!("CARGO_MANIFEST_DIR"),
        "/docs/contact-model/reference-length.json"
    );
    let v: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(path).expect("sweep")).expect("json");
    let best_l = v["best"]["reference_length_m"].as_f64().expect("best L");
    for (l, rows) in [
        (Some(best_l), &v["best"]["rows"]),
        (None, &v["non_steady_2d_default_l"]["rows"]),
    ] {
        for i in [0, 6] {
            let row = &rows[i];
            let wavelength_m = row["wavelength_m"].as_f64().expect("wavelength");
            let w = WearParams {
                reference_length_m: l,
                ..WearParams::default()
            };
            let r = harmonic_wear_response_at(
                &w,
                TangentialModel::NonSteady,
                &HarmonicLoad::documented_case(wavelength_m, 0.05),
            );
            let gain = row["gain"].as_f64().expect("gain");
            let phase = row["phase_deg"].as_f64().expect("phase");
            assert!(
                (r.gain - gain).abs() < 1e-12 && (r.phase_deg - phase).abs() < 1e-9,
                "L {l:?}, {wavelength_m} m: now {} / {}°, committed {gain} / {phase}°; rerun the example reference_length",
                r.gain,
                r.phase_deg
            );
        }
    }
}

/// Unit checks of `railwear::physics::contact` (moved from the module itself).
mod unit {
    use core::f64::consts::TAU;
    use railwear::physics::contact::*;

    use railwear::physics::profile::Profile;

    /// Profile sampling of the filter tests, m.
    const DX: f64 = 0.5e-3;

    #[test]
    fn hertz_has_the_linear_tangent_at_the_static_load() {
        let p = 100e3;
        let law = ContactLaw::new(ContactKind::Hertz, 1.4e9, p);
        let d0 = law.compression(p);
        assert!((law.force(d0) / p - 1.0).abs() < 1e-12);
        assert!((law.stiffness(d0) / 1.4e9 - 1.0).abs() < 1e-12);
        // Finite-difference tangent (central, h = 1e-9 m: truncation ~ (h/δ₀)² ≈ 1e-8).
        let h = 1e-9;
        let fd = (law.force(d0 + h) - law.force(d0 - h)) / (2.0 * h);
        assert!((fd / 1.4e9 - 1.0).abs() < 1e-5);
        assert_eq!(law.force(-1e-6), 0.0);
        assert_eq!(law.stiffness(0.0), 0.0);
    }

    /// Hertz semi-length, docs/model.md §7: 7.97 mm at 100 kN, 8 mm width, R = 0.46 m, E = 2.1e11,
    /// ν = 0.3. Independent hand value: N = 1.25e7 N/m, E* = 1.1538e11 Pa,
    /// a = √(4·1.25e7·0.46/(π·1.1538e11)) = 7.966 mm. Tolerance ±0.01 mm (the docs/model.md figure is
    /// quoted to 0.01 mm).
    #[test]
    fn hertz_semi_length() {
        let a = hertz_line_contact_semi_length_m(100e3, 8e-3, 0.46, 2.1e11, 0.3);
        assert!((a - 7.97e-3).abs() <= 0.01e-3, "{a}");
        assert_eq!(
            hertz_line_contact_semi_length_m(0.0, 8e-3, 0.46, 2.1e11, 0.3),
            0.0
        );
        assert_eq!(
            hertz_line_contact_semi_length_m(-5.0, 8e-3, 0.46, 2.1e11, 0.3),
            0.0
        );
        assert!(hertz_line_contact_semi_length_m(1e5, 0.0, 0.46, 2.1e11, 0.3).is_nan());
        assert!(hertz_line_contact_semi_length_m(1e5, 8e-3, 0.46, 2.1e11, 1.0).is_nan());
        assert!(hertz_line_contact_semi_length_m(f64::NAN, 8e-3, 0.46, 2.1e11, 0.3).is_nan());
        // a ∝ √F: quadrupling the load doubles a (1e-12 relative: one sqrt rounding each)
        let a4 = hertz_line_contact_semi_length_m(400e3, 8e-3, 0.46, 2.1e11, 0.3);
        assert!((a4 / a - 2.0).abs() < 1e-12);
    }

    /// Gain function against tabulated J₁ (Abramowitz & Stegun table 9.1): J₁(1) = 0.4400505857,
    /// J₁(5) = −0.3275791376; H(1) = 0.8801011714, H(5) = −0.1310316550 (1e-9: table digits).
    #[test]
    fn gain_matches_table() {
        assert_eq!(contact_filter_gain(0.0), 1.0);
        assert!((contact_filter_gain(1.0) - 0.880_101_171_4).abs() < 1e-9);
        assert!((contact_filter_gain(5.0) + 0.131_031_655_0).abs() < 1e-9);
        // series / libm branch continuity at the switch (|z| = 1e-4): the series is exact there
        // to 1e-20, libm j1 to ~1 ulp, so the two agree to 1e-14.
        let z = 1e-4;
        assert!((2.0 * libm::j1(z) / z - contact_filter_gain(z * 0.999_999)).abs() < 1e-14);
    }

    /// Contact filter on a sine of wavelength λ over 6 m: more than 2a₀ = 16 mm from the ends (the
    /// averaging patch reaches a₀ past a point, so the mirror kink at the ends affects only the
    /// first and last a₀) the output equals H(2π a₀/λ)·input within 1 % of |H|·a (brief
    /// tolerance); λ chosen so that H spans 0.99 … −0.13 … 0.06, the sines deliberately not
    /// periodic in the record length. Measured: worst error / (|H| a) 2e-7 (λ = 0.2 m) to 2e-5
    /// (λ = 0.01 m) at 16 mm from the ends, 1e-10 … 6e-8 beyond 0.5 m.
    #[test]
    fn contact_filter_scales_sines() {
        let a0 = hertz_line_contact_semi_length_m(100e3, 8e-3, 0.46, 2.1e11, 0.3);
        let n = 12_001;
        for lambda in [0.2, 0.1, 0.04, 0.02, 0.01, 0.0063] {
            let k = TAU / lambda;
            let amp = 1e-6;
            let p = Profile {
                x0_m: 0.0,
                dx_m: DX,
                heights_m: (0..n)
                    .map(|i| amp * (k * i as f64 * DX + 0.3).sin())
                    .collect(),
            };
            let f = contact_filter(&p, a0);
            let h = contact_filter_gain(k * a0);
            let mut worst: f64 = 0.0;
            for i in 32..n - 32 {
                let expect = h * p.heights_m[i];
                worst = worst.max((f.heights_m[i] - expect).abs());
            }
            println!(
                "λ={lambda}: H={h:.4}, worst error / (|H| a) = {:.2e}",
                worst / (h.abs() * amp)
            );
            assert!(
                worst <= 0.01 * h.abs() * amp,
                "λ={lambda}: H={h}, worst {worst:e}"
            );
        }
    }

    /// A constant (plus nothing else) passes unchanged: H(0) = 1 exactly and the even extension has
    /// no jump; tolerance 1e-12 relative (FFT rounding of length 2(N−1)).
    #[test]
    fn contact_filter_passes_constant() {
        let p = Profile {
            x0_m: 3.0,
            dx_m: DX,
            heights_m: vec![25e-6; 5000],
        };
        let f = contact_filter(&p, 8e-3);
        assert_eq!(f.len(), p.len());
        assert_eq!(f.x0_m, 3.0);
        for &h in &f.heights_m {
            assert!((h / 25e-6 - 1.0).abs() < 1e-12);
        }
        // degenerate inputs: no panic
        let one = Profile {
            x0_m: 0.0,
            dx_m: DX,
            heights_m: vec![1.0],
        };
        assert_eq!(contact_filter(&one, 8e-3), one);
        assert!(
            contact_filter(&p, f64::NAN)
                .heights_m
                .iter()
                .all(|h| h.is_nan())
        );
        assert_eq!(contact_filter(&p, 0.0), p);
    }

    #[test]
    fn upsampled_filter_agrees_on_the_coarse_grid_and_interpolates_sines() {
        // A 3.5 mm sine (7 samples per wavelength at 0.5 mm) filtered and upsampled ×4: the
        // coarse-grid samples equal the plain filter's (1e-12 of the amplitude: rounding), and
        // every fine sample 5 cm or more from the ends equals the filtered sine H·a·sin(kx).
        let (dx, n) = (0.5e-3, 4001);
        let (k, a, a0) = (TAU / 3.5e-3, 1e-6, 2e-3);
        let heights: Vec<f64> = (0..n).map(|i| a * (k * i as f64 * dx).sin()).collect();
        let p = Profile::new(0.0, dx, heights).expect("profile");
        let coarse = contact_filter(&p, a0);
        let fine = contact_filter_upsampled(&p, a0, 4);
        assert_eq!(fine.len(), 4 * (n - 1) + 1);
        for i in 0..n {
            assert!((fine.heights_m[4 * i] - coarse.heights_m[i]).abs() < 1e-12 * a);
        }
        let g = contact_filter_gain(k * a0);
        let mut worst = 0.0f64;
        for i in 400..fine.len() - 400 {
            let x = fine.x_at(i);
            worst = worst.max((fine.heights_m[i] - g * a * (k * x).sin()).abs());
        }
        // The slope kinks of the mirrored extension at the ends ring slowly in the trigonometric
        // interpolant; 5 cm in, they are below 1e-3 of the amplitude (measured in the message).
        assert!(worst < 1e-3 * a, "worst {}", worst / a);
    }
}

/// A step of the normal load, 60 → 100 kN, at constant creepage: the transient the
/// quasi-steady model lacks (it jumps to the new Carter force at once). The non-steady traction
/// is carried by the material, so right after the step Q′ still lies far below Carter's value
/// at 100 kN (measured 0.78 of it). Measured after the step: 1.009 of it once the contact has
/// rolled a quarter of its length 2a, an overshoot to 1.013 around half of it, still 1.012
/// after 2a and 1.006 after 4a (the discrete steady state at constant load is within 0.7 %).
/// Asserted: below 0.85 at the step, within 1.5 % of Carter's from 2a on and within 1 % (the
/// constant-load tolerance) after 4a. (Not a published figure: docs/model.md §7.5 says which
/// published check is still missing.)
#[test]
fn a_load_step_settles_on_the_new_steady_state_after_about_one_contact_length() {
    let w = WearParams::default();
    let (f1, f2) = (60e3, 100e3);
    let (c1, c2) = (w.contact(f1, R), w.contact(f2, R));
    let h = STRIP_ELEMENT_M;
    let l = strip_reference_length_m(w.contact_width_m, w.poisson);
    let mut strip = NonSteadyContact::new(&w, R, h, c2.semi_length_m, l);
    for _ in 0..(8.0 * c1.semi_length_m / h) as usize {
        assert!(!strip.step(f1).unconverged);
    }
    let before = strip.traction_per_width_n_m();
    assert!((before / c1.traction_per_width_n_m - 1.0).abs() <= 0.01);
    let length_steps = (2.0 * c2.semi_length_m / h).ceil() as usize;
    let mut history = Vec::new();
    for _ in 0..2 * length_steps {
        assert!(!strip.step(f2).unconverged);
        history.push(strip.traction_per_width_n_m() / c2.traction_per_width_n_m);
    }
    let worst_from = |k: usize| {
        history[k..]
            .iter()
            .map(|r| (r - 1.0).abs())
            .fold(0.0_f64, f64::max)
    };
    let samples: Vec<String> = [
        0,
        length_steps / 4,
        length_steps / 2,
        length_steps,
        2 * length_steps - 1,
    ]
    .iter()
    .map(|&k| {
        format!(
            "{:.2}·2a {:.4}",
            (k + 1) as f64 / length_steps as f64,
            history[k]
        )
    })
    .collect();
    println!(
        "step 60 → 100 kN, Q′/Carter(100 kN): {}; worst from 2a {:.4}, last {:.4}",
        samples.join(", "),
        worst_from(length_steps),
        history[history.len() - 1]
    );
    assert!(history[0] < 0.85, "no lag at the step: {}", history[0]);
    assert!(worst_from(length_steps) <= 0.015, "not settled after 2a");
    assert!(
        (history[history.len() - 1] - 1.0).abs() <= 0.01,
        "not steady after 4a"
    );
}
