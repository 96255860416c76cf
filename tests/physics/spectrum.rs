//! Unit checks of `railwear::physics::spectrum` (moved from the module itself: one test binary per
//! layer, no second compile of the library for its own tests).

use core::f64::consts::{SQRT_2, TAU};
use railwear::physics::bands::bands;
use railwear::physics::bands::{BAND_COUNT, band_assignment_edges_m};
use railwear::physics::spectrum::*;

const DX: f64 = 0.5e-3;
/// 6 m sampled every 0.5 mm: 12000 samples covering x ∈ [0, 6) m.
const N6: usize = 12_000;

fn sine(n: usize, dx: f64, amp: f64, lambda: f64, phase: f64) -> Vec<f64> {
    (0..n)
        .map(|i| amp * (TAU * i as f64 * dx / lambda + phase).sin())
        .collect()
}

/// Wavelength at log-fraction `f` between the assignment edges of band `k` (f = 0: long edge).
fn lambda_at(k: usize, f: f64) -> f64 {
    let e = band_assignment_edges_m();
    e[k] * (e[k + 1] / e[k]).powf(f)
}

/// Log-fraction range of band `k` whose wavenumber is ≥ `margin_bins` bins from both edges.
fn safe_fraction_range(k: usize, record_m: f64, margin_bins: f64) -> (f64, f64) {
    let e = band_assignment_edges_m();
    let m_lo = record_m / e[k] + margin_bins; // bin index near the long-wavelength edge
    let m_hi = record_m / e[k + 1] - margin_bins;
    let span = (e[k] / e[k + 1]).ln();
    let f0 = (e[k] / (record_m / m_lo)).ln() / span;
    let f1 = (e[k] / (record_m / m_hi)).ln() / span;
    (f0, f1)
}

/// docs/model.md §5 check: a pure sine of amplitude a gives 20 log10(a/√2/1 µm) ± 0.2 dB in its band
/// and ≤ that − 20 dB in every non-adjacent band. Sweeps 21 positions across the part of the
/// band that lies ≥ 1.5 bins from both edges (see module docs: within ~1 bin of an edge the
/// record cannot resolve the side), three phases each, in the 0.25 m, 0.1 m, 0.0315 m, 0.01 m
/// and 0.00315 m bands, 6 m sampled every 0.5 mm. Tolerance 0.2 dB is the docs/model.md figure;
/// the measured worst case is reported in the assertion message.
#[test]
fn pure_sine_lands_in_its_band() {
    let record = N6 as f64 * DX;
    let a = 2.5e-6;
    let truth = 20.0 * (a / SQRT_2 / 1e-6).log10();
    let mut worst: f64 = 0.0;
    let mut worst_leak = f64::NEG_INFINITY;
    for k in [0usize, 4, 9, 14, 19] {
        let (f0, f1) = safe_fraction_range(k, record, 1.5);
        assert!(f0 < f1, "band {k} narrower than 3 bins");
        for j in 0..=20 {
            let f = f0 + (f1 - f0) * j as f64 / 20.0;
            let lam = lambda_at(k, f);
            for phase in [0.0, 1.0, 2.5] {
                let lv = band_levels_db(&sine(N6, DX, a, lam, phase), DX, 1e-6);
                let err = lv[k] - truth;
                worst = worst.max(err.abs());
                assert!(err.abs() <= 0.2, "band {k} f={f:.3} err {err:.3} dB");
                for (b, &l) in lv.iter().enumerate() {
                    if b.abs_diff(k) > 1 {
                        worst_leak = worst_leak.max(l - truth);
                        assert!(l <= truth - 20.0, "band {k}: leak {l:.1} dB into band {b}");
                    }
                }
            }
        }
    }
    println!(
        "worst in-band error {worst:.4} dB, worst non-adjacent band {worst_leak:.1} dB re in-band"
    );
}

/// The nominal labelled wavelengths (0.25 m, 0.0315 m, 0.00315 m …) themselves, every band:
/// same tolerance as above (0.2 dB, docs/model.md).
#[test]
fn sine_at_nominal_centres() {
    let a = 1e-6;
    let truth = 20.0 * (a / SQRT_2 / 1e-6).log10();
    for band in bands() {
        let k = band.array_index();
        let lv = band_levels_db(&sine(N6, DX, a, band.nominal_m, 0.7), DX, 1e-6);
        assert!(
            (lv[k] - truth).abs() <= 0.2,
            "{}: {}",
            band.nominal_m,
            lv[k]
        );
    }
}

/// Mean offset (50 µm, the order of uniform wear) plus a linear trend (30 µm over the window)
/// added to a 1 µm sine: least-squares detrending removes them exactly up to rounding, so every
/// band whose level is above −100 dB (everything physically meaningful; the sine's own band is
/// at −3 dB) must change by less than 0.05 dB.
#[test]
fn mean_and_trend_are_removed() {
    for lam in [0.25, 0.0315, 0.00315] {
        let s = sine(N6, DX, 1e-6, lam, 0.4);
        let base = band_levels_db(&s, DX, 1e-6);
        let t: Vec<f64> = s
            .iter()
            .enumerate()
            .map(|(i, &y)| y + 50e-6 + 30e-6 * i as f64 / N6 as f64)
            .collect();
        let with = band_levels_db(&t, DX, 1e-6);
        let change = (0..BAND_COUNT)
            .filter(|&b| base[b] > -100.0)
            .map(|b| (with[b] - base[b]).abs())
            .fold(0.0, f64::max);
        println!("λ={lam}: largest change {change:.2e} dB");
        for b in 0..BAND_COUNT {
            if base[b] > -100.0 {
                assert!((with[b] - base[b]).abs() < 0.05, "λ={lam} band {b}");
            }
        }
    }
}

/// Force use: samples in N on the x = V t axis. A 1000 N amplitude force at 500 Hz, V = 20 m/s
/// (λ = 0.04 m), dt = 25 µs (dx = 0.5 mm): 20 log10(1000/√2) = 56.99 dB re 1 N ± 0.2 dB.
#[test]
fn force_levels_use_position_axis() {
    let v = 20.0;
    let dt = 25e-6;
    let f: Vec<f64> = (0..N6)
        .map(|i| 1000.0 * (TAU * 500.0 * i as f64 * dt).sin())
        .collect();
    let lv = band_levels_db(&f, v * dt, FORCE_REFERENCE_N);
    let truth = 20.0 * (1000.0 / SQRT_2).log10();
    let k = railwear::physics::bands::band_index_of_wavelength(0.04).unwrap_or(usize::MAX);
    assert!((lv[k] - truth).abs() < 0.2);
}

#[test]
fn empty_and_zero_give_floor() {
    // zero signal: zero power everywhere → floor
    let z = vec![0.0; 1000];
    assert!(
        band_levels_db(&z, DX, 1e-6)
            .iter()
            .all(|&l| l == LEVEL_FLOOR_DB)
    );
    // 0.1 m record cannot hold a bin in the 0.25 m band → empty → floor, rms 0
    let s = sine(200, DX, 1e-6, 0.01, 0.0);
    let lv = band_levels_db(&s, DX, 1e-6);
    assert_eq!(lv[0], LEVEL_FLOOR_DB);
    assert_eq!(band_rms(&s, DX)[0], 0.0);
    assert!(lv.iter().all(|l| l.is_finite()));
    // too few samples / empty input
    assert!(
        band_levels_db(&[], DX, 1e-6)
            .iter()
            .all(|&l| l == LEVEL_FLOOR_DB)
    );
    assert!(
        band_levels_db(&[1.0, 2.0], DX, 1e-6)
            .iter()
            .all(|&l| l == LEVEL_FLOOR_DB)
    );
    // invalid spacing / reference → NaN, no panic
    assert!(band_rms(&s, 0.0).iter().all(|l| l.is_nan()));
    assert!(band_rms(&s, f64::NAN).iter().all(|l| l.is_nan()));
    assert!(band_levels_db(&s, DX, 0.0).iter().all(|l| l.is_nan()));
    assert_eq!(rms_to_db(0.0, 1.0), LEVEL_FLOOR_DB);
    // db_to_rms inverts rms_to_db (1e-12 relative: two rounded transcendental calls)
    assert!((db_to_rms(rms_to_db(3.7e-6, 1e-6), 1e-6) / 3.7e-6 - 1.0).abs() < 1e-12);
}

/// The rms is the square root of the band power: a sine exactly on a bin (λ = 6 m / 24) with the
/// rectangular-leakage-free condition has rms a/√2 in its band to 1e-3 relative (Hann keeps
/// all three bins of the line inside the 0.25 m band: bins 23–25 of 22–26).
#[test]
fn rms_of_on_bin_sine() {
    let a = 3e-6;
    let r = band_rms(&sine(N6, DX, a, 0.25, 0.0), DX);
    assert!((r[0] / (a / SQRT_2) - 1.0).abs() < 1e-3, "{}", r[0]);
}
