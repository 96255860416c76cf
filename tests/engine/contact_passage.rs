//! The tangential contact models in a real freight passage through the engine (one iteration
//! of 1e5 passages, soft pads, undamped, roughness seed 1): the default (linear 3D) against the
//! 3D time-domain march, and the 2D march under refinement. Both checks compare the growth
//! rate per corrugation band (0.063–0.016 m) with a tolerance of 5 % of the reference's peak
//! band: the growth rates of the weaker bands are small differences of large wear terms, so a
//! relative tolerance per band would ask more of them than of the peak the verdicts read.

use railwear::engine::evolution::Engine;
use railwear::engine::spec::JobSpec;
use railwear::physics::bands::corrugation_bands;

/// Growth per band after one freight iteration with the `wear` overrides, on a window of
/// `window_m` metres from 12 m.
fn freight_growth(wear: serde_json::Value, window_m: f64) -> Vec<f64> {
    let spec: JobSpec = serde_json::from_value(serde_json::json!({
        "track": {"pads": "soft", "damper": "none"},
        "traffic": [{"train": "freight", "share": 1.0}],
        "wear": wear,
        "initial_roughness": {"seed": 1},
        "iterations": 1,
        "passes_per_iteration": 1e5,
        "window": {"start_m": 12.0, "end_m": 12.0 + window_m, "taper_m": 0.1},
    }))
    .expect("spec");
    let engine = Engine::new(spec.validate().expect("valid spec")).expect("engine");
    let (result, _) = engine.step(&engine.initial_state(), 1).expect("step");
    result.growth_rate_per_pass
}

/// The largest per-band difference over the corrugation bands, in parts of `reference`'s peak
/// there, and that peak.
fn worst_over_peak(got: &[f64], reference: &[f64]) -> (f64, f64) {
    let peak = corrugation_bands()
        .map(|i| reference[i].abs())
        .fold(0.0, f64::max);
    let worst = corrugation_bands()
        .map(|i| (got[i] - reference[i]).abs())
        .fold(0.0, f64::max);
    (worst / peak, peak)
}

/// The default tangential model (linear 3D: Carter's wear, the 3D steady ratio and the 3D
/// march's linear response by FFT) against the 3D time-domain march itself (0.25 mm × 8
/// staggered rows, one grid: within 2.5 % of the peak band of 0.125 mm on a 6 m window,
/// docs/model.md §7.7) on the same forces. Measured: 3.7 % on this 2 m window's 3 m
/// neighbour, 4.2 % on the 6 m window. The default is not Carter's: its peak is ≥ 1.2× lower.
#[test]
fn the_default_contact_follows_the_3d_march_in_a_freight_passage() {
    let window = 2.0;
    let default = freight_growth(serde_json::json!({}), window);
    let march = freight_growth(
        serde_json::json!({"tangential": "kalker3d", "non_steady_element_m": 0.25e-3,
                           "non_steady_offsets": 1}),
        window,
    );
    let (worst, peak) = worst_over_peak(&default, &march);
    for i in corrugation_bands() {
        eprintln!(
            "band {i}: default {:.3e}, 3D march {:.3e}",
            default[i], march[i]
        );
    }
    eprintln!("worst {:.2} % of the peak {peak:.3e}", 100.0 * worst);
    assert!(
        worst < 0.05,
        "default against the 3D march: {:.1} % of the peak {peak:e}",
        100.0 * worst
    );
    let carter = freight_growth(serde_json::json!({"tangential": "quasi_steady"}), window);
    let carter_peak = corrugation_bands().map(|i| carter[i]).fold(0.0, f64::max);
    assert!(
        carter_peak > 1.2 * peak,
        "Carter {carter_peak:e}, 3D {peak:e}"
    );
}

/// The 2D march at its default element and grids (0.25 mm × 8 shifted grids) against half the
/// element (0.125 mm × 8): within 5 % of the peak band (measured 0.7 % on the 6 m window);
/// one grid of 0.125 mm, the default before, is 8 % off the refined answer there.
#[test]
fn the_2d_march_converges_in_a_freight_passage() {
    let window = 2.0;
    let h = freight_growth(serde_json::json!({"tangential": "non_steady"}), window);
    let half = freight_growth(
        serde_json::json!({"tangential": "non_steady", "non_steady_element_m": 0.125e-3}),
        window,
    );
    let (worst, peak) = worst_over_peak(&h, &half);
    assert!(
        worst < 0.05,
        "h against h/2: {:.1} % of the peak {peak:e}",
        100.0 * worst
    );
}
