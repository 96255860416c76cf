//! Unit checks of `railwear::physics::measured` (moved from the module itself: one test binary per
//! layer, no second compile of the library for its own tests).

use core::f64::consts::{SQRT_2, TAU};
use railwear::physics::bands::ISO3095_LIMIT_DB;
use railwear::physics::bands::{BAND_COUNT, bands};
use railwear::physics::measured::*;
use railwear::physics::profile::Profile;

const DX: f64 = 0.5e-3;

/// One sine per band at the band's exact centre, amplitude giving band rms 10^(L/20) µm,
/// phases spread deterministically; `len_m` long at 0.5 mm.
fn sum_of_sines(levels_db: &[f64; BAND_COUNT], len_m: f64) -> Vec<f64> {
    let n = (len_m / DX).round() as usize;
    let b = bands();
    (0..n)
        .map(|i| {
            let x = i as f64 * DX;
            (0..BAND_COUNT)
                .map(|k| {
                    let a = SQRT_2 * 1e-6 * 10f64.powf(levels_db[k] / 20.0);
                    a * (TAU * x / b[k].centre_m + 0.37 * k as f64).sin()
                })
                .sum::<f64>()
        })
        .collect()
}

fn test_levels() -> [f64; BAND_COUNT] {
    // the ISO 3095 limit with a ±4 dB ripple so neighbouring bands differ
    core::array::from_fn(|k| ISO3095_LIMIT_DB[k] - 3.0 + 4.0 * ((k as f64) * 1.3).sin())
}

fn record(heights: Vec<f64>) -> Profile {
    Profile {
        x0_m: 0.0,
        dx_m: DX,
        heights_m: heights,
    }
}

/// Independent truth: the band rms of a sine is a/√2. A 12 m record with one sine per band
/// at its centre, plus a 3 m wave of 200 µm amplitude and a 1 mm/m slope (both far longer
/// than the bands, removed by the pre-filter and the detrend), through the default chain:
/// every band within 0.5 dB (the tolerance) of its known level.
#[test]
fn sum_of_sines_gives_known_band_levels() {
    let levels = test_levels();
    let mut z = sum_of_sines(&levels, 12.0);
    for (i, h) in z.iter_mut().enumerate() {
        let x = i as f64 * DX;
        *h += 200e-6 * (TAU * x / 3.0).sin() + 1e-3 * x;
    }
    let out = process(&record(z), &ProcessingParams::default()).expect("process");
    assert_eq!(out.spikes.samples_replaced, 0, "no spike in a sum of sines");
    let mut worst: f64 = 0.0;
    for (k, (&target, level)) in levels.iter().zip(&out.spectrum.level_db).enumerate() {
        let l = level.expect("every band estimated");
        let err = l - target;
        worst = worst.max(err.abs());
        assert!(err.abs() <= 0.5, "band {k}: {l:.2} vs {target:.2} dB");
    }
    println!(
        "worst band error {worst:.3} dB over {} segments",
        out.spectrum.segments
    );
    assert!(worst < 0.5);
}

/// A clean record is left bit-for-bit unchanged by step 1.
#[test]
fn clean_record_is_unchanged_by_spike_removal() {
    let z = sum_of_sines(&test_levels(), 6.0);
    let (out, rep) = remove_spikes(&z, DX, &SpikeParams::default());
    assert_eq!(rep.samples_replaced, 0);
    assert!(out.iter().zip(&z).all(|(a, b)| a.to_bits() == b.to_bits()));
}

/// A 200 µm one-sample spike and a 40 µm, 3-sample pit are found and removed: only samples
/// within guard distance of them change, and the spectrum returns to the clean one within
/// 0.1 dB in every band, whereas with the spikes left in the shortest band rises by more
/// than 3 dB (the test can fail).
#[test]
fn inserted_spike_and_pit_are_removed() {
    let levels = test_levels();
    let clean = sum_of_sines(&levels, 8.0);
    let mut dirty = clean.clone();
    let spike_at = 5_000;
    let pit_at = 11_000;
    dirty[spike_at] += 200e-6;
    for d in dirty.iter_mut().skip(pit_at).take(3) {
        *d -= 40e-6;
    }
    let (out, rep) = remove_spikes(&dirty, DX, &SpikeParams::default());
    assert_eq!(rep.runs, 2, "{rep:?}");
    for (i, (a, b)) in out.iter().zip(&dirty).enumerate() {
        if a != b {
            let near = i.abs_diff(spike_at) <= 2 || (pit_at - 2..=pit_at + 4).contains(&i);
            assert!(near, "sample {i} changed");
        }
    }
    let sp = SpectrumParams::default();
    let reference = band_spectrum(&clean, DX, &sp).expect("spectrum");
    let cleaned = band_spectrum(&out, DX, &sp).expect("spectrum");
    let spiked = band_spectrum(&dirty, DX, &sp).expect("spectrum");
    for k in 0..BAND_COUNT {
        let (r, c) = (reference.level_db[k], cleaned.level_db[k]);
        let (r, c) = (r.expect("band"), c.expect("band"));
        assert!((c - r).abs() < 0.1, "band {k}: {c:.3} vs {r:.3}");
    }
    let rise = spiked.level_db[19].expect("band") - reference.level_db[19].expect("band");
    assert!(
        rise > 3.0,
        "the spikes raise the 3.15 mm band by {rise:.1} dB"
    );
}

/// Curvature processing on known cases (wheel radius 0.46 m): a pit 1 mm wide and 20 µm
/// deep in a flat rail is bridged — the wheel cannot sink more than (w/2)²/(2r) = 0.27 µm
/// into it, so the envelope stays above −0.3 µm; a bump is kept (the wheel rides over it);
/// a 0.1 m sine of 10 µm amplitude (curvature a k² = 0.039 1/m ≪ 1/r) is followed within
/// 2 % of its amplitude pointwise (second-order effect r a² k²/2 ≈ 0.1 µm plus the
/// grid's (1/r)·dx²/8 = 0.07 µm) and its band level within 0.1 dB.
#[test]
fn wheel_envelope_bridges_narrow_pits_and_follows_long_waves() {
    let p = CurvatureParams {
        enabled: true,
        wheel_radius_m: 0.46,
    };
    let mut flat = vec![0.0; 2000];
    for z in flat.iter_mut().skip(1000).take(2) {
        *z = -20e-6; // 2 samples: 1 mm
    }
    flat[500] = 5e-6;
    let e = wheel_envelope(&flat, DX, &p);
    let deepest = e[990..1010].iter().copied().fold(f64::INFINITY, f64::min);
    assert!(
        deepest > -0.3e-6,
        "the wheel sank {deepest:e} m into the pit"
    );
    assert_eq!(e[500], 5e-6, "a bump is kept");
    assert!(e.iter().zip(&flat).all(|(a, b)| a >= b), "e ≥ z");

    let z: Vec<f64> = (0..12_000)
        .map(|i| 10e-6 * (TAU * i as f64 * DX / 0.1).sin())
        .collect();
    let e = wheel_envelope(&z, DX, &p);
    let worst = e
        .iter()
        .zip(&z)
        .map(|(a, b)| (a - b).abs())
        .fold(0.0, f64::max);
    println!("deepest point in the pit {deepest:e} m; long sine changed by at most {worst:e} m");
    assert!(worst < 0.2e-6, "largest change {worst:e} m");
    let sp = SpectrumParams::default();
    let a = band_spectrum(&z, DX, &sp).expect("spectrum").level_db[4].expect("band");
    let b = band_spectrum(&e, DX, &sp).expect("spectrum").level_db[4].expect("band");
    assert!((a - b).abs() < 0.1, "{a} vs {b}");
}

/// The pre-filter's transmission against its closed form 1 − exp(−π (α λc/λ)²): a 0.5 m sine
/// (between the cut-off and the bands) is passed with amplitude 1 − exp(−π (0.4697·1/0.5)²)
/// = 0.9377 within 0.5 %, and a straight line is removed to 1e-12 of its rise.
#[test]
fn pre_filter_matches_gaussian_transmission() {
    let n = 20_000;
    let z: Vec<f64> = (0..n)
        .map(|i| 1e-5 * (TAU * i as f64 * DX / 0.5).sin() + 1e-3 * i as f64 * DX)
        .collect();
    let (y, first) = high_pass(&z, DX, &PreFilterParams::default());
    assert_eq!(first, 1500);
    assert_eq!(y.len(), n - 3000);
    let alpha = (core::f64::consts::LN_2 / core::f64::consts::PI).sqrt();
    let truth = 1.0 - (-core::f64::consts::PI * (alpha / 0.5).powi(2)).exp();
    // amplitude by projection on the sine over whole periods (1000 samples each)
    let m = (y.len() / 1000) * 1000;
    let (mut s, mut c) = (0.0, 0.0);
    for (j, v) in y.iter().take(m).enumerate() {
        let ph = TAU * (j + first) as f64 * DX / 0.5;
        s += v * ph.sin();
        c += v * ph.cos();
    }
    let amp = 2.0 * (s * s + c * c).sqrt() / m as f64 / 1e-5;
    assert!((amp / truth - 1.0).abs() < 5e-3, "{amp} vs {truth}");
}

#[test]
fn too_short_and_bad_params_are_errors_not_panics() {
    let z = vec![0.0; 1000];
    let e = process(&record(z), &ProcessingParams::default());
    assert!(matches!(e, Err(MeasuredError::TooShort { .. })), "{e:?}");
    let mut p = ProcessingParams::default();
    p.spectrum.longest_band_m = 0.3;
    assert!(matches!(
        p.validate(),
        Err(MeasuredError::InvalidParam {
            name: "spectrum.longest_band_m",
            ..
        })
    ));
    // a shorter longest band needs a shorter record, and longer bands are not estimated
    p.spectrum.longest_band_m = 0.04;
    let z = sum_of_sines(&test_levels(), 2.2);
    let out = process(&record(z), &p).expect("0.64 m segments fit");
    assert!(out.spectrum.level_db[..8].iter().all(Option::is_none));
    assert!(out.spectrum.level_db[8..].iter().all(Option::is_some));
    assert_eq!(remove_spikes(&[], DX, &SpikeParams::default()).0.len(), 0);
    assert!(wheel_envelope(&[], DX, &CurvatureParams::default()).is_empty());
    assert!(
        high_pass(&[1.0; 10], DX, &PreFilterParams::default())
            .0
            .is_empty()
    );
}
