//! Unit checks of `railwear::physics::roughness` (moved from the module itself: one test binary per
//! layer, no second compile of the library for its own tests).

use core::f64::consts::TAU;
use railwear::physics::bands::{BAND_COUNT, band_assignment_edges_m, bands};
use railwear::physics::bands::{band_index_of_wavelength, default_initial_spectrum_db};
use railwear::physics::profile::Profile;
use railwear::physics::roughness::*;
use railwear::physics::spectrum::{Window, band_levels_db, band_mean_square_windowed};

const L: f64 = 30.0;
const DX: f64 = 0.5e-3;

fn default_profile(seed: u64) -> Profile {
    match synthesize(&default_initial_spectrum_db(), L, DX, seed) {
        Ok(p) => p,
        Err(e) => panic!("synthesis failed: {e}"),
    }
}

#[test]
fn profile_covers_rail_inclusive() {
    let p = default_profile(1);
    assert_eq!(p.len(), 60_001);
    assert_eq!(p.x_at(0), 0.0);
    assert!((p.x_at(p.len() - 1) - L).abs() < 1e-12);
    // periodic in L: r(0) = r(L) up to the recurrence/rounding error (1e-12 of the ~5 µm rms)
    let h = &p.heights_m;
    assert!(
        (h[0] - h[h.len() - 1]).abs() < 1e-17,
        "{} {}",
        h[0],
        h[h.len() - 1]
    );
}

/// docs/model.md §5: the 0.25 m band on a 30 m rail holds 28 distinct multiples of 1/L
/// (independent count: wavelengths 0.2227…0.2806 m ⇔ m = 30/λ ∈ [106.9, 134.7] → 107..=134).
#[test]
fn distinct_wavenumbers_in_longest_band() {
    let b = bands();
    let params = SynthesisParams::default();
    let m0 = band_wavenumber_multiples(&b[0], L, &params);
    assert_eq!(m0.len(), 28);
    assert_eq!(m0.iter().min(), Some(&107));
    assert_eq!(m0.iter().max(), Some(&134));
    // every kept multiple lies in its band
    for (i, band) in b.iter().enumerate() {
        for &m in &band_wavenumber_multiples(band, L, &params) {
            assert_eq!(band_index_of_wavelength(L / m as f64), Some(i));
        }
    }
    // short bands keep all 30
    assert_eq!(band_wavenumber_multiples(&b[19], L, &params).len(), 30);
}

/// Level deviation (dB) of band power `p` from the target level `target_db`.
fn deviation_db(p: f64, target_db: f64) -> f64 {
    10.0 * (p / 1e-12).log10() - target_db
}

/// Full 30 m rail, x ∈ [0, L) = 60000 samples: every synthesis line completes a whole number of
/// periods, so the rectangular-window DFT is an exact orthogonal decomposition and must return
/// each band's target rms. Only the least-squares trend removal takes out the lines'
/// projection on a ramp (relative power ~3/(π m)² ≲ 3e-5 for m ≥ 107), so the tolerance is
/// ±0.05 dB, well inside the brief's ±0.5 dB; measured |deviation| < 0.005 dB (seeds 1–3).
///
/// With the default Hann estimator the lines of a band are no longer orthogonal when they are
/// fewer than 3 bins apart (w² has Fourier components at ±1 and ±2 bins, relative −2/3 and
/// 1/6), so random phases beat: measured up to ±0.74 dB in the 0.25–0.125 m bands for seeds
/// 1–3 (−2.5 dB worst, 0.96 dB rms in the 0.25 m band over 40 seeds). Where all lines are ≥ 3
/// bins apart the Hann estimate is exact too, apart from 1/6 of an edge line spilling across a
/// band edge (≤ 2·(1/6)/28 of the band power, 0.03 dB): asserted ±0.05 dB for those bands.
#[test]
fn synthesis_reproduces_target_over_full_rail() {
    let target = default_initial_spectrum_db();
    let params = SynthesisParams::default();
    let all = bands();
    let mut worst_rect: f64 = 0.0;
    let mut hann_checked = 0;
    for seed in 1..=3 {
        let p = default_profile(seed);
        let record = &p.heights_m[..60_000];
        let rect = band_mean_square_windowed(record, DX, Window::Rectangular);
        let hann = band_levels_db(record, DX, 1e-6);
        for b in 0..BAND_COUNT {
            let d = deviation_db(rect[b], target[b]);
            worst_rect = worst_rect.max(d.abs());
            assert!(d.abs() <= 0.05, "rect: seed {seed} band {b}: {d:+.3} dB");
            let m = band_wavenumber_multiples(&all[b], L, &params);
            let min_gap = m.windows(2).map(|w| w[1] - w[0]).min().unwrap_or(u64::MAX);
            if min_gap >= 3 {
                hann_checked += 1;
                let d = hann[b] - target[b];
                assert!(d.abs() <= 0.05, "hann: seed {seed} band {b}: {d:+.3} dB");
            }
        }
    }
    // bands 0.063 m and shorter have all lines ≥ 3 bins apart on a 30 m rail
    assert!(hann_checked >= 3 * 14, "{hann_checked}");
    println!("full rail, rectangular: worst |deviation| {worst_rect:.4} dB");
}

/// Middle window x ∈ [12, 18) m (docs/model.md default result window), default Hann estimator.
/// The synthesis lines are 1/30 cycles/m apart, i.e. 0.2 bins of the 6 m window, so a band's
/// lines are not resolved and their random phases beat: the estimate of one profile behaves
/// like a χ² variable with ν ≈ 2·W/1.5 degrees of freedom (W = band width in bins of the
/// window, 1.5 = Hann noise bandwidth), i.e. ν ≈ 7 in the 0.25 m band. Assertions, per seed 1–3:
/// - bands 0.0315 m and shorter (≥ 44 bins wide; lines ≥ 1.5 bins apart): ±1.5 dB (brief);
///   measured worst 0.78 dB (seeds 1–3), 1.36 dB over seeds 0–39;
/// - bands 0.25 … 0.04 m: the two-sided 99.9 % range of χ²_ν/ν (Wilson–Hilferty) widened by
///   1 dB for the power the 0.25 m band loses across its unpopulated long-wavelength edge
///   (measured −0.96 dB mean over 40 seeds); e.g. −11.9 / +6.3 dB for the 0.25 m band.
///   Measured for seeds 1–3: worst −3.07 dB (0.25 m, seed 1), −3.12 dB (0.2 m, seed 2);
///   rms scatter over 40 seeds 3.4 dB (0.25 m), 2.6 (0.2 m), 1.2–2.3 (0.16–0.08 m).
#[test]
fn synthesis_in_middle_window() {
    let target = default_initial_spectrum_db();
    let edges = band_assignment_edges_m();
    let window_m = 6.0;
    let mut worst_short: f64 = 0.0;
    for seed in 1..=3 {
        let p = default_profile(seed);
        let w = p.window(12.0, 18.0);
        assert_eq!(w.len(), 12_000);
        let lv = band_levels_db(w, DX, 1e-6);
        for b in 0..BAND_COUNT {
            let d = lv[b] - target[b];
            if b >= 9 {
                worst_short = worst_short.max(d.abs());
                assert!(d.abs() <= 1.5, "seed {seed} band {b}: {d:+.3} dB");
            } else {
                let bins = window_m * (1.0 / edges[b + 1] - 1.0 / edges[b]);
                let nu = 2.0 * bins / 1.5;
                let c = 2.0 / (9.0 * nu);
                let z = 3.09; // 99.9 % two-sided → 0.05 % per tail
                let lo = 10.0 * (1.0 - c - z * c.sqrt()).max(1e-6).powi(3).log10() - 1.0;
                let hi = 10.0 * (1.0 - c + z * c.sqrt()).powi(3).log10() + 1.0;
                assert!(
                    d >= lo && d <= hi,
                    "seed {seed} band {b}: {d:+.3} dB not in [{lo:.1}, {hi:.1}]"
                );
            }
        }
    }
    println!("window [12,18), bands ≤ 0.0315 m: worst |deviation| {worst_short:.3} dB");
}

#[test]
fn deterministic_and_seed_dependent() {
    let a = default_profile(42);
    let b = default_profile(42);
    let c = default_profile(43);
    let bits = |p: &Profile| p.heights_m.iter().map(|h| h.to_bits()).collect::<Vec<_>>();
    assert_eq!(bits(&a), bits(&b));
    assert_ne!(bits(&a), bits(&c));
    // different seeds differ substantially, not in a few samples: rms difference > 1 µm
    let diff: f64 = a
        .heights_m
        .iter()
        .zip(&c.heights_m)
        .map(|(x, y)| (x - y) * (x - y))
        .sum::<f64>()
        / a.len() as f64;
    assert!(diff.sqrt() > 1e-6);
}

/// Golden values (seed 1, default spectrum, 30 m, 0.5 mm), recorded on x86_64 Linux. The
/// synthesis uses only IEEE-754 basic operations and pure-Rust `libm`, so these bits must be
/// the same on every platform; a failure here means the synthesis changed (update the values
/// only for an intended change of the algorithm).
#[test]
fn golden_values() {
    let p = default_profile(1);
    assert_eq!(p.heights_m[0].to_bits(), 0x3ee4_d2fd_7983_253f);
    assert_eq!(p.heights_m[12_345].to_bits(), 0x3e73_5e80_36f7_83f8);
    assert_eq!(p.heights_m[60_000].to_bits(), 0x3ee4_d2fd_7983_2413);
}

/// Recurrence accuracy: compare with direct `sin` for a single 0.00315 m sine (≈ 9500 periods,
/// the worst case for drift).
#[test]
fn recurrence_matches_direct_sine() {
    let n = 60_001;
    let mut h = vec![0.0; n];
    let k = TAU * 9524.0 / L;
    add_sine(&mut h, DX, k, 1.0, 0.7);
    let worst = (0..n)
        .map(|i| (h[i] - (k * (i as f64 * DX) + 0.7).sin()).abs())
        .fold(0.0, f64::max);
    // Both sides round the ~6e4 rad argument differently (k·(i·dx) vs the recurrence's
    // accumulated k·dx steps): |θ|·ε ≈ 6e4·2.2e-16 ≈ 1.3e-11 rad each, so allow 5e-11.
    assert!(worst < 5e-11, "{worst}");
}

/// The grouped evaluation must be bit-identical to one line at a time (fixed summation order).
#[test]
fn grouped_lines_match_sequential_bitwise() {
    let lines: Vec<Line> = (0..7)
        .map(|j| {
            (
                TAU * (107 + 37 * j) as f64 / L,
                1e-6 * (1.0 + j as f64),
                0.3 * j as f64,
            )
        })
        .collect();
    let mut grouped = vec![0.0; 3001];
    add_sines(&mut grouped, DX, &lines);
    let mut sequential = vec![0.0; 3001];
    for &(k, a, p) in &lines {
        add_sine(&mut sequential, DX, k, a, p);
    }
    let bits = |v: &[f64]| v.iter().map(|h| h.to_bits()).collect::<Vec<_>>();
    assert_eq!(bits(&grouped), bits(&sequential));
}

#[test]
fn bad_arguments_give_err() {
    let lv = default_initial_spectrum_db();
    assert!(matches!(
        synthesize(&lv, 0.0, DX, 0),
        Err(RoughnessError::InvalidRailLength(_))
    ));
    assert!(synthesize(&lv, -1.0, DX, 0).is_err());
    assert!(synthesize(&lv, f64::NAN, DX, 0).is_err());
    assert!(synthesize(&lv, f64::INFINITY, DX, 0).is_err());
    assert!(matches!(
        synthesize(&lv, L, 0.0, 0),
        Err(RoughnessError::InvalidSpacing(_))
    ));
    assert!(synthesize(&lv, L, -DX, 0).is_err());
    assert!(synthesize(&lv, L, f64::NAN, 0).is_err());
    let mut bad = lv;
    bad[3] = f64::NAN;
    assert!(matches!(
        synthesize(&bad, L, DX, 0),
        Err(RoughnessError::InvalidLevel { band: 3, .. })
    ));
    bad[3] = 1e6; // 10^(50000) overflows
    assert!(synthesize(&bad, L, DX, 0).is_err());
    let zero = SynthesisParams {
        sines_per_band: 0,
        ..SynthesisParams::default()
    };
    assert_eq!(
        synthesize_with_params(&lv, L, &zero, 0),
        Err(RoughnessError::ZeroSinesPerBand)
    );
    let huge = SynthesisParams {
        sines_per_band: usize::MAX,
        ..SynthesisParams::default()
    };
    assert!(matches!(
        synthesize_with_params(&lv, L, &huge, 0),
        Err(RoughnessError::TooManySines(_))
    ));
    assert!(band_wavenumber_multiples(&bands()[0], L, &huge).is_empty());
    assert!(
        band_wavenumber_multiples(&bands()[0], f64::NAN, &SynthesisParams::default()).is_empty()
    );
    assert!(band_wavenumber_multiples(&bands()[0], 1e300, &SynthesisParams::default()).is_empty());
    assert!(matches!(
        synthesize(&lv, 1e6, 1e-6, 0),
        Err(RoughnessError::TooManySamples { .. })
    ));
    // rail too short for the 0.25 m band
    assert!(matches!(
        synthesize(&lv, 0.1, DX, 0),
        Err(RoughnessError::EmptyBand { band: 0, .. })
    ));
    // dx too coarse for the 0.00315 m band (Nyquist 4 mm)
    assert!(matches!(
        synthesize(&lv, L, 2e-3, 0),
        Err(RoughnessError::EmptyBand { band: 19, .. })
    ));
    assert!(Profile::new(f64::NAN, DX, vec![]).is_err());
    assert!(Profile::new(0.0, 0.0, vec![]).is_err());
    assert!(Profile::new(0.0, DX, vec![0.0, f64::INFINITY]).is_err());
    // non-multiple length: ceil, covering [0, L]
    let p = synthesize(&lv, 30.0003, DX, 0);
    assert!(matches!(&p, Ok(p) if p.len() == 60_002));
}
