//! Unit checks of `railwear::physics::analytic` (moved from the module itself: one test binary per
//! layer, no second compile of the library for its own tests).

use railwear::physics::analytic::*;
use std::f64::consts::PI;

/// Angular frequency of `f` Hz.
fn omega(f: f64) -> f64 {
    2.0 * PI * f
}

/// Relative difference `|a − b| / |b|`.
fn rel(a: C64, b: C64) -> f64 {
    (a - b).norm() / b.norm()
}

/// UIC60 with the FE model's stiffness-proportional rail damping at `w` (rad/s).
fn fe_damped_rail(w: f64) -> TimoshenkoBeam {
    TimoshenkoBeam::uic60().with_loss_factor(stiffness_proportional_loss_factor(0.02, 1000.0, w))
}

/// docs/model.md geometry: 49 identical supports at 0.6 m … 29.4 m.
fn track(support: Support) -> Vec<(f64, Support)> {
    uniform_supports(0.6, 0.6, 49, support)
}

/// An Euler–Bernoulli surrogate of UIC60: EI and ρA unchanged, rotary inertia ρI reduced
/// 1e8-fold (E×1e8, I×1e−8) and shear stiffness κGA raised 1e10-fold. The Timoshenko
/// corrections are of order EI k²/κGA and (I/A) k², below 3e−9 up to 3 kHz.
fn euler_surrogate(loss_factor: f64) -> TimoshenkoBeam {
    let rail = TimoshenkoBeam::uic60();
    TimoshenkoBeam {
        youngs_modulus_pa: rail.youngs_modulus_pa * 1e8,
        second_moment_m4: rail.second_moment_m4 * 1e-8,
        shear_modulus_pa: rail.shear_modulus_pa * 1e10,
        loss_factor,
        ..rail
    }
}

/// Winkler (Euler beam on a continuous foundation) static point receptance β/(2s),
/// β = (s/4EI)^¼, m/N.
fn winkler_static(s: f64) -> f64 {
    let ei = 2.1e11 * 3.055e-5;
    let beta = (s / (4.0 * ei)).powf(0.25);
    beta / (2.0 * s)
}

/// The pinned–pinned frequency by the docs/model.md §3 definition: on the 1 Hz grid of
/// `levels` (frequency Hz, level dB), the local minimum with the greatest prominence
/// (highest level in the 100 Hz below it minus its own level). Returns (f, level, prominence).
fn most_prominent_minimum(levels: &[(f64, f64)]) -> (f64, f64, f64) {
    let mut best = (f64::NAN, f64::NAN, f64::NEG_INFINITY);
    for i in 1..levels.len() - 1 {
        let (f, level) = levels[i];
        if level < levels[i - 1].1 && level <= levels[i + 1].1 {
            let highest = levels[..i]
                .iter()
                .filter(|(g, _)| *g >= f - 100.0)
                .map(|(_, l)| *l)
                .fold(f64::NEG_INFINITY, f64::max);
            if highest - level > best.2 {
                best = (f, level, highest - level);
            }
        }
    }
    best
}

/// Above-sleeper (x = 15.0 m) receptance levels, dB re 1 m/N, on a 1 Hz grid 500–1400 Hz,
/// with the FE-equivalent rail damping η = 0.02·f/1000 Hz.
fn above_sleeper_levels(support: Support) -> Vec<(f64, f64)> {
    let supports = track(support);
    (500..=1400)
        .map(|f| {
            let f = f64::from(f);
            let w = omega(f);
            let h = discrete_support_receptance(&fe_damped_rail(w), &supports, w, 15.0, 15.0)
                .expect("valid canonical track");
            (f, 20.0 * h.norm().log10())
        })
        .collect()
}

#[test]
fn uic60_parameters() {
    let rail = TimoshenkoBeam::uic60();
    assert!((rail.shear_modulus_pa - 8.0769e10).abs() < 1e6);
    assert!((rail.mass_per_length() - 60.34).abs() < 0.01);
    assert!((rail.shear_cut_on_omega() / (2.0 * PI) - 5121.7).abs() < 1.0);
    assert_eq!(rail.validate(), Ok(()));
    assert_eq!(Support::soft_pad().validate(), Ok(()));
    assert_eq!(Support::stiff_pad().pad_stiffness_n_per_m, 8e8);
}

/// D(ω) equals pad in series with (ballast − sleeper inertia), 1/D = 1/k_p* + 1/(k_b* − mω²),
/// an algebraically independent form (round-off only: 1e-12), and the series static
/// stiffness at ω → 0.
#[test]
fn support_dynamic_stiffness() {
    let s = Support::soft_pad();
    for f in [1.0, 60.0, 250.0, 1000.0] {
        let w = omega(f);
        let kp = C64::new(2e8, w * 5e3);
        let lower = C64::new(5e7, w * 1e5) - 147.0 * w * w;
        let series = 1.0 / (1.0 / kp + 1.0 / lower);
        assert!(rel(s.dynamic_stiffness(w), series) < 1e-12, "f = {f}");
    }
    let d0 = s.dynamic_stiffness(1e-9);
    assert!(rel(d0, C64::from(4e7)) < 1e-9, "{d0}");
    assert_eq!(s.static_stiffness(), 4e7);
}

/// Euler–Bernoulli limit of the free beam: G(0) = −(1+i)/(4EIk³) and
/// G(x) = −(i e^{−ik|x|} + e^{−k|x|})/(4EIk³), k = (mω²/EI*)^¼ (principal root, Im k ≤ 0).
/// Tolerance 1e-6: the surrogate's Timoshenko corrections are < 3e-9.
#[test]
fn euler_bernoulli_limit() {
    for eta in [0.0, 0.02] {
        let beam = euler_surrogate(eta);
        let ei = beam.bending_stiffness();
        let m = beam.mass_per_length();
        for f in [10.0, 100.0, 1000.0, 3000.0] {
            let w = omega(f);
            let k = (m * w * w / ei).powf(0.25);
            let scale = -1.0 / (4.0 * ei * k * k * k);
            let green = FreeBeamGreen::new(&beam, w, 0.0);
            let g0 = green.at(0.0);
            let expected = scale * C64::new(1.0, 1.0);
            assert!(
                rel(g0, expected) < 1e-6,
                "eta {eta} f {f}: {g0} vs {expected}"
            );
            assert_eq!(g0, free_beam_green(&beam, w, 0.0, 0.0));
            for x in [0.3, -2.0] {
                let r: f64 = x;
                let r = r.abs();
                let expected = scale * (C64::i() * (-C64::i() * k * r).exp() + (-k * r).exp());
                let diff = (green.at(x) - expected).norm() / expected.norm().max(1e-3 * g0.norm());
                assert!(diff < 1e-6, "eta {eta} f {f} x {x}: {diff}");
            }
        }
    }
}

/// Static Timoshenko beam on a Winkler foundation, closed form: the wavenumber integral
/// G(0) = (1/π)∫₀^∞ (1 + εk²)/(s(1 + εk² + k⁴/α⁴)) dk with ε = EI/κGA, α = (s/EI)^¼ gives
/// G(0) = α(1+e)/(2s√(2+e)), e = εα² (using ∫₀^∞ dt/(t⁴+2ct²+1) = ∫₀^∞ t²dt/(…) =
/// π/(2√(2+2c))). With e = 0 this is the Winkler value β/(2s). Tolerance 1e-6 for the
/// closed form (ω = 1e-3 rad/s: mω²/s ≈ 1e-12), 1e-6 for the Euler surrogate against β/(2s).
///
/// Measured: the UIC60 rail (κ = 0.4) is 6.14 % above β/(2s) (e = 0.083) — shear
/// flexibility, not an error; the brief's "within 1 %" holds only in the Euler limit.
#[test]
fn winkler_static_limit() {
    let s = Support::soft_pad().static_stiffness() / 0.6;
    let w = 1e-3;
    let rail = TimoshenkoBeam::uic60().with_loss_factor(0.0);
    let ei = rail.bending_stiffness().re;
    let alpha = (s / ei).powf(0.25);
    let e = ei / rail.shear_stiffness().re * alpha * alpha;
    let closed_form = alpha * (1.0 + e) / (2.0 * s * (2.0 + e).sqrt());
    let g = free_beam_green(&rail, w, s, 0.0);
    assert!(
        rel(g, C64::from(closed_form)) < 1e-6,
        "{g} vs {closed_form}"
    );
    let ratio = g.re / winkler_static(s);
    assert!(
        (ratio - 1.0614).abs() < 5e-4,
        "Timoshenko / Winkler = {ratio}"
    );

    let euler = free_beam_green(&euler_surrogate(0.0), w, s, 0.0);
    assert!(rel(euler, C64::from(winkler_static(s))) < 1e-6, "{euler}");
}

/// G(x) against a direct numerical inverse Fourier transform of the wavenumber-domain
/// receptance H(k) = (EI*k² + κGA* − ρIω²)/P(k) (P the dispersion polynomial; it follows
/// from the beam equations alone, not from the residue formulas):
/// G(x) = (1/π)∫₀^∞ H(k) cos(kx) dk. The 1/(κGA k²) tail is subtracted analytically
/// (∫ of 1/(κGA(k²+1)) is e^{−|x|}/(2κGA)), the remainder (O(k⁻⁴)) integrated by Simpson's
/// rule, h = 1e-3 rad/m to 100 rad/m and 0.02 rad/m to 5000 rad/m. Quadrature and
/// truncation errors are below 1e-6 of |G(0)|; tolerance 1e-5. Covers root selection with a
/// damped foundation and above the shear cut-on (8 kHz), where both waves propagate.
#[test]
fn green_matches_wavenumber_integral() {
    let rail = TimoshenkoBeam::uic60();
    let cases = [
        (rail.with_loss_factor(0.1), 300.0, C64::from(0.0)),
        (rail.with_loss_factor(0.1), 8000.0, C64::from(0.0)),
        (rail, 200.0, C64::new(6.67e7, 2e7)),
        (rail, 50.0, C64::new(6.67e7, 2e6)),
    ];
    let xs = [0.0, 0.3, 1.0];
    for (beam, f, s) in cases {
        let w = omega(f);
        let ei = beam.bending_stiffness();
        let kga = beam.shear_stiffness();
        let rho_i_w2 = beam.rotary_inertia_per_length() * w * w;
        let mu = beam.mass_per_length() * w * w - s;
        let remainder = |k: f64| {
            let k2 = k * k;
            let p = kga * ei * k2 * k2 - (kga * rho_i_w2 + mu * ei) * k2 - mu * (kga - rho_i_w2);
            (ei * k2 + kga - rho_i_w2) / p - 1.0 / (kga * (k2 + 1.0))
        };
        let mut integrals = [C64::new(0.0, 0.0); 3];
        for (start, end, intervals) in [(0.0, 100.0, 100_000_usize), (100.0, 5000.0, 245_000)] {
            let h = (end - start) / intervals as f64;
            for i in 0..=intervals {
                let k = start + h * i as f64;
                let weight = if i == 0 || i == intervals {
                    1.0
                } else if i % 2 == 1 {
                    4.0
                } else {
                    2.0
                };
                let r = remainder(k) * (weight * h / 3.0);
                for (sum, x) in integrals.iter_mut().zip(xs) {
                    *sum += r * (k * x).cos();
                }
            }
        }
        let green = FreeBeamGreen::new(&beam, w, s);
        let g0 = green.at(0.0);
        for (integral, x) in integrals.iter().zip(xs) {
            let numeric = integral / PI + (-x).exp() / (2.0 * kga);
            let diff = (green.at(x) - numeric).norm() / g0.norm();
            assert!(
                diff < 1e-5,
                "f {f} s {s} x {x}: {} vs {numeric} ({diff})",
                green.at(x)
            );
        }
    }
}

/// Root selection: decaying/outgoing waves (Im k_p ≤ 0, Re k_d ≥ 0), finite through and
/// above the shear cut-on, and the undamped tie-break equals the η → 0 limit
/// (η = 1e-9: the difference is O(η), tolerance 1e-6).
#[test]
fn root_selection_and_cut_on() {
    let rail = TimoshenkoBeam::uic60();
    let cut_on = rail.shear_cut_on_omega();
    for factor in [0.5, 0.99, 1.0, 1.01, 1.5, 3.0] {
        let w = cut_on * factor;
        let green = FreeBeamGreen::new(&rail, w, 0.0);
        assert!(green.is_finite(), "{factor}: {green:?}");
        assert!(
            green.k_p.im <= 0.0 && green.k_d.re >= 0.0,
            "{factor}: {green:?}"
        );
        let undamped = FreeBeamGreen::new(&rail.with_loss_factor(0.0), w, 0.0);
        let limit = FreeBeamGreen::new(&rail.with_loss_factor(1e-9), w, 0.0);
        if factor != 1.0 {
            for x in [0.0, 0.5, 3.0] {
                let diff = (undamped.at(x) - limit.at(x)).norm() / limit.at(0.0).norm();
                assert!(diff < 1e-6, "{factor} x {x}: {diff}");
            }
        }
    }
    // Above the cut-on the second wave propagates: k_d nearly imaginary.
    let above = FreeBeamGreen::new(&rail, 1.5 * cut_on, 0.0);
    assert!(above.k_d.im > 10.0 * above.k_d.re, "{above:?}");
    let below = FreeBeamGreen::new(&rail, 0.5 * cut_on, 0.0);
    assert!(below.k_d.re > 10.0 * below.k_d.im.abs(), "{below:?}");
}

/// Reciprocity u(x_b; F at x_a) = u(x_a; F at x_b) on irregular, non-identical supports.
/// Exact in theory (D(I+GD)⁻¹ is symmetric); tolerance 1e-9 covers round-off.
#[test]
fn reciprocity() {
    let supports: Vec<(f64, Support)> = (1..=49)
        .map(|j| {
            let jitter = 0.05 * f64::from(j % 7) - 0.15;
            let support = if j % 3 == 0 {
                Support::stiff_pad()
            } else {
                Support::soft_pad()
            };
            (0.6 * f64::from(j) + jitter, support)
        })
        .collect();
    let points = [14.73, 15.3, 31.0];
    for f in [100.0, 1100.0, 3000.0, 6000.0] {
        let w = omega(f);
        let beam = fe_damped_rail(w);
        for (i, &xa) in points.iter().enumerate() {
            for &xb in &points[i + 1..] {
                let ab = discrete_support_receptance(&beam, &supports, w, xa, xb).unwrap();
                let ba = discrete_support_receptance(&beam, &supports, w, xb, xa).unwrap();
                assert!(rel(ab, ba) < 1e-9, "f {f} {xa}->{xb}: {ab} vs {ba}");
            }
        }
    }
}

/// The multi-point version returns the same numbers as single calls (same solve).
#[test]
fn several_response_points() {
    let supports = track(Support::soft_pad());
    let w = omega(700.0);
    let beam = fe_damped_rail(w);
    let xs = [15.0, 15.3, 2.0];
    let many = discrete_support_receptances(&beam, &supports, w, 15.0, &xs).unwrap();
    assert_eq!(many.len(), 3);
    for (h, x) in many.iter().zip(xs) {
        let single = discrete_support_receptance(&beam, &supports, w, 15.0, x).unwrap();
        assert!(rel(*h, single) < 1e-14);
    }
    // No supports: the free beam.
    let free = discrete_support_receptance(&beam, &[], w, 1.0, 1.5).unwrap();
    assert_eq!(free, free_beam_green(&beam, w, 0.0, 0.5));
}

/// 5 Hz, above the middle sleeper (15.0 m), 49 supports: close to the static Winkler estimate
/// β/(2s), s = k_series/0.6 (0.952 mm per 100 kN soft, 0.843 mm stiff), within 8 % as the FE
/// check of docs/model.md §1 (discreteness and shear both raise it; the FE gives ≈ 1.00 / 0.89 mm).
/// Measured: 9.977e-9 m/N (+4.8 %) soft, 8.854e-9 m/N (+5.0 %) stiff.
#[test]
fn low_frequency_discrete_matches_winkler() {
    let w = omega(5.0);
    for support in [Support::soft_pad(), Support::stiff_pad()] {
        let h = discrete_support_receptance(&fe_damped_rail(w), &track(support), w, 15.0, 15.0)
            .unwrap();
        let winkler = winkler_static(support.static_stiffness() / 0.6);
        let ratio = h.norm() / winkler;
        assert!((ratio - 1.0).abs() < 0.08, "ratio {ratio}");
        assert!(h.re > 0.0 && h.arg().abs() < 0.1, "{h}");
    }
}

/// Pinned–pinned antiresonance by the docs/model.md §3 definition, with η = 0.02·f/1000 Hz.
/// Asserted: 1000–1200 Hz for both pads; within 2.5 % of the FE values of docs/model.md §3
/// (1105 Hz soft, 1160 Hz stiff; the tolerance §3 sets for this comparison, the 4-element FE
/// mesh being ≈ 1 % stiff); higher and deeper with stiff pads (§3 trend).
/// Measured: soft 1091 Hz (−198.6 dB, prominence 14.0 dB), stiff 1149 Hz (−208.2 dB, 20.2 dB).
#[test]
fn pinned_pinned_antiresonance() {
    let (f_soft, _, prominence_soft) =
        most_prominent_minimum(&above_sleeper_levels(Support::soft_pad()));
    let (f_stiff, _, prominence_stiff) =
        most_prominent_minimum(&above_sleeper_levels(Support::stiff_pad()));
    for (f, fe) in [(f_soft, 1105.0), (f_stiff, 1160.0)] {
        assert!((1000.0..=1200.0).contains(&f), "pinned-pinned at {f} Hz");
        assert!((f / fe - 1.0).abs() < 0.025, "{f} Hz vs FE {fe} Hz");
    }
    assert!(f_stiff > f_soft && prominence_stiff > prominence_soft);
}

/// Invalid input gives a typed error, never a panic.
#[test]
fn invalid_input_is_an_error() {
    let rail = TimoshenkoBeam::uic60();
    let supports = track(Support::soft_pad());
    let w = omega(100.0);
    for bad in [0.0, -1.0, f64::NAN, f64::INFINITY] {
        let result = discrete_support_receptance(&rail, &supports, bad, 15.0, 15.0);
        assert!(matches!(
            result,
            Err(AnalyticError::InvalidParameter { name: "omega", .. })
        ));
    }
    let result = discrete_support_receptance(&rail, &supports, w, f64::NAN, 15.0);
    assert!(matches!(
        result,
        Err(AnalyticError::InvalidPosition { what: "force", .. })
    ));
    let result = discrete_support_receptances(&rail, &supports, w, 15.0, &[1.0, f64::INFINITY]);
    assert!(matches!(
        result,
        Err(AnalyticError::InvalidPosition {
            what: "response",
            index: 1,
            ..
        })
    ));
    let mut bad_supports = supports.clone();
    bad_supports[7].0 = f64::NAN;
    let result = discrete_support_receptance(&rail, &bad_supports, w, 15.0, 15.0);
    assert!(matches!(
        result,
        Err(AnalyticError::InvalidPosition {
            what: "support",
            index: 7,
            ..
        })
    ));
    bad_supports[7].0 = 4.8;
    bad_supports[3].1.sleeper_mass_kg = -1.0;
    let result = discrete_support_receptance(&rail, &bad_supports, w, 15.0, 15.0);
    assert!(matches!(
        result,
        Err(AnalyticError::InvalidParameter {
            name: "sleeper_mass_kg",
            ..
        })
    ));
    let bad_beam = TimoshenkoBeam {
        youngs_modulus_pa: -2.1e11,
        ..rail
    };
    let result = discrete_support_receptance(&bad_beam, &supports, w, 15.0, 15.0);
    assert!(matches!(
        result,
        Err(AnalyticError::InvalidParameter {
            name: "youngs_modulus_pa",
            ..
        })
    ));
    let result =
        discrete_support_receptance(&rail.with_loss_factor(-0.1), &supports, w, 15.0, 15.0);
    assert!(result.is_err());

    // Undamped support exactly at its sleeper resonance: D(ω) = ∞.
    let resonant = Support {
        pad_stiffness_n_per_m: 1e8,
        pad_damping_n_s_per_m: 0.0,
        sleeper_mass_kg: 100.0,
        ballast_stiffness_n_per_m: 0.0,
        ballast_damping_n_s_per_m: 0.0,
    };
    let result = discrete_support_receptance(&rail, &[(0.0, resonant)], 1000.0, 0.0, 0.0);
    assert!(
        matches!(result, Err(AnalyticError::NonFiniteResult { .. })),
        "{result:?}"
    );

    // The infallible Green's function returns non-finite values instead of panicking.
    assert!(!free_beam_green(&rail, f64::NAN, 0.0, 0.0).is_finite());
    assert!(!free_beam_green(&rail, 0.0, 0.0, 0.0).is_finite());
    assert!(!FreeBeamGreen::new(&rail, w, 0.0).at(f64::NAN).is_finite());
    let message = AnalyticError::SingularSystem { omega: 1.0 }.to_string();
    assert!(message.contains("singular"));
}
