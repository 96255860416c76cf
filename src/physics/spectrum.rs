//! One-third-octave band spectrum estimator (docs/model.md §5).
//!
//! The same estimator serves roughness (samples in m, reference 1e-6 m → dB re 1 µm) and
//! interaction force (samples in N on the position axis x = V·t, so `dx_m = V·dt`; reference 1 N).
//!
//! Algorithm, for N samples y_i spaced `dx_m` apart:
//! 1. remove the least-squares mean and linear trend: r_i = y_i − ȳ − β (i − (N−1)/2);
//! 2. apply a periodic Hann window w_i = ½ − ½ cos(2π i/N);
//! 3. X_m = Σ_i w_i r_i e^(−2π j i m/N), j = √−1 (rustfft, forward, unnormalised);
//! 4. one-sided power per bin, normalised by the window power S₂ = Σ w_i²:
//!    P_m = c_m |X_m|² / (N S₂), c_m = 2 for 0 < m < N/2 and 1 at the Nyquist bin m = N/2,
//!    so that the powers of all bins add up to the mean square of the (windowed, re-normalised)
//!    signal and a pure sine of amplitude a gives Σ_m P_m = a²/2;
//! 5. bin m has wavelength λ_m = N·dx/m; the band power is the sum of P_m over the bins whose
//!    wavelength is assigned to that band by [`band_index_with_edges`] (nominal edges
//!    λ_c·2^(∓1/6), overlaps split at their midpoint, see [`super::bands`]);
//! 6. band rms A = √P, level L = 10 log10(P / reference²) = 20 log10(A / reference).
//!
//! **Window choice: Hann (periodic), power-normalised** (a rectangular window is available as
//! [`Window::Rectangular`] through [`band_mean_square_windowed`]). A tone that does not complete
//! a whole number of cycles in the record spreads over neighbouring bins. With a rectangular
//! window the leakage decays only as 1/Δm² in power: in the 0.25 m band of a 6 m record (a band
//! only 5.5 bins wide, bins 21.3–26.8) a tone half-way between two bins loses up to 0.55 dB even
//! near the band centre (measured: −0.55 dB at bin 22.54, −0.34 dB at bins 23.61 and 24.44), so
//! the 0.2 dB check of docs/model.md §5 cannot be met. The Hann window's main lobe is ±2 bins wide but
//! its leakage decays as 1/Δm⁶. Measured error of the in-band level against the distance d from
//! the tone to the nearest bin *outside* the band (worst over phases): −0.79 dB at d = 1.0 bin,
//! −0.31 at 1.25, −0.15 at 1.4, −0.09 at 1.5, −0.01 at 1.75, < 0.003 dB from d = 2 on. So the
//! check holds for every tone at least 1.35 bins (1 bin = 1/(N dx) cycles/m) from its band's
//! edges: the central 51 % (in log-wavelength) of the 0.25 m band on a 6 m record, 94 % of the
//! 0.0315 m band, > 99 % of the 0.00315 m band; in units of bins every band behaves the same.
//! Within about a bin of an edge no window can tell which side a tone is on (the bin spacing is
//! the resolution of an N·dx long record); the power is then split between the two neighbouring
//! bands, whose sum still equals a²/2.
//!
//! Price of the Hann window: for lines lying exactly on bins (a synthesised profile estimated over
//! its whole rail length) lines fewer than 3 bins apart are no longer orthogonal (w² has Fourier
//! components at ±1 and ±2 bins, relative −2/3 and 1/6), so random phases beat: on a 30 m rail
//! measured 0.96 dB rms (−2.5 dB worst over 40 seeds) in the 0.25 m band, 0.4–0.7 dB rms in the
//! 0.2–0.125 m bands, < 0.2 dB from 0.1 m down; [`Window::Rectangular`] is exact there.
//! Over the 6 m result window neither window resolves the synthesis lines of the long bands, and
//! Hann is the better of the two in the short bands (less leakage from the louder long bands).
//!
//! Empty bands (no bin inside, e.g. a record shorter than the band's wavelength or a band above the
//! Nyquist wavenumber) and zero power give rms 0 and the finite level [`LEVEL_FLOOR_DB`].

use rustfft::num_complex::Complex;

use super::bands::{BAND_COUNT, band_assignment_edges_m, band_index_with_edges};

/// Level returned for a band with zero power or no bins, dB (finite, instead of −∞).
/// Levels below it are clamped to it.
pub const LEVEL_FLOOR_DB: f64 = -200.0;

/// Reference for roughness levels: 1 µm = 1e-6 m (dB re 1 µm rms).
pub const ROUGHNESS_REFERENCE_M: f64 = 1e-6;

/// Reference for force levels: 1 N (dB re 1 N rms).
pub const FORCE_REFERENCE_N: f64 = 1.0;

/// Mean-square value per band, in (sample unit)², longest band first.
///
/// P_k = Σ_{m: λ_m ∈ band k} c_m |X_m|² / (N S₂) with the detrended, Hann-windowed DFT X_m
/// described in the [module docs](self); λ_m = N·dx/m. A sine a·sin(2πx/λ) with λ well inside
/// band k gives P_k ≈ a²/2.
///
/// `dx_m` is the sample spacing along x (m; for a time signal at speed V, dx = V·dt). A
/// non-finite or non-positive `dx_m` returns NaN in every band. Fewer than 3 samples leave
/// nothing after removing the trend and give 0 in every band. Non-finite samples propagate to
/// NaN.
pub fn band_mean_square(samples: &[f64], dx_m: f64) -> [f64; BAND_COUNT] {
    band_mean_square_windowed(samples, dx_m, Window::Hann)
}

/// Data window applied before the FFT (see the [module docs](self) for the choice).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub enum Window {
    /// Periodic Hann w_i = ½ − ½ cos(2π i/N), power-normalised (the default estimator).
    #[default]
    Hann,
    /// Rectangular w_i = 1: exact for records holding a whole number of periods of every component
    /// (e.g. a synthesised profile over its whole rail length), but leaks ≈ 0.3–0.55 dB for
    /// off-bin tones in narrow bands.
    Rectangular,
}

/// [`band_mean_square`] with a chosen data window: P_k = Σ_{m ∈ band k} c_m |X_m|² / (N S₂),
/// S₂ = Σ w_i² (S₂ = N for [`Window::Rectangular`]).
pub fn band_mean_square_windowed(samples: &[f64], dx_m: f64, window: Window) -> [f64; BAND_COUNT] {
    if !dx_m.is_finite() || dx_m <= 0.0 {
        return [f64::NAN; BAND_COUNT];
    }
    let n = samples.len();
    let mut power = [0.0_f64; BAND_COUNT];
    if n < 3 {
        return power;
    }
    let nf = n as f64;

    // 1. Least-squares mean and slope about the centre index tc = (N−1)/2; with centred
    //    abscissae the two normal equations decouple: β = Σ t y / Σ t², Σ t² = N(N²−1)/12.
    let mean = samples.iter().sum::<f64>() / nf;
    let tc = (nf - 1.0) / 2.0;
    let stt = nf * (nf * nf - 1.0) / 12.0;
    let sty: f64 = samples
        .iter()
        .enumerate()
        .map(|(i, &y)| (i as f64 - tc) * (y - mean))
        .sum();
    let slope = sty / stt;

    // 2.–3. Window and forward FFT.
    let mut s2 = 0.0_f64;
    let mut buffer: Vec<Complex<f64>> = samples
        .iter()
        .enumerate()
        .map(|(i, &y)| {
            let w = match window {
                Window::Hann => 0.5 - 0.5 * (core::f64::consts::TAU * i as f64 / nf).cos(),
                Window::Rectangular => 1.0,
            };
            s2 += w * w;
            let r = y - mean - slope * (i as f64 - tc);
            Complex::new(w * r, 0.0)
        })
        .collect();
    let fft = super::fft::forward(n);
    fft.process(&mut buffer);

    // 4.–5. One-sided, window-power-normalised bin powers summed per band.
    let edges = band_assignment_edges_m();
    let record_m = nf * dx_m;
    let norm = 1.0 / (nf * s2);
    for (m, x) in buffer.iter().enumerate().take(n / 2 + 1).skip(1) {
        let lambda_m = record_m / m as f64;
        if let Some(k) = band_index_with_edges(&edges, lambda_m) {
            let c = if 2 * m == n { 1.0 } else { 2.0 };
            power[k] += c * x.norm_sqr() * norm;
        }
    }
    power
}

/// Rms per band, in the unit of the samples, longest band first: A_k = √P_k with P_k from
/// [`band_mean_square`] (a sine of amplitude a well inside band k gives A_k ≈ a/√2).
/// Empty bands give 0; invalid `dx_m` gives NaN.
pub fn band_rms(samples: &[f64], dx_m: f64) -> [f64; BAND_COUNT] {
    band_mean_square(samples, dx_m).map(f64::sqrt)
}

/// Band levels, dB re `reference` (in the unit of the samples), longest band first:
/// L_k = 10 log10(P_k / reference²) with P_k from [`band_mean_square`], clamped below at
/// [`LEVEL_FLOOR_DB`] (so an empty band or zero power gives −200 dB, never −∞).
///
/// Roughness: samples in m, `reference` = [`ROUGHNESS_REFERENCE_M`] (1e-6 m).
/// Force: samples in N with dx = V·dt, `reference` = [`FORCE_REFERENCE_N`] (1 N).
/// A non-finite or non-positive `reference` or `dx_m`, or non-finite samples, give NaN.
pub fn band_levels_db(samples: &[f64], dx_m: f64, reference: f64) -> [f64; BAND_COUNT] {
    band_mean_square(samples, dx_m).map(|p| mean_square_to_db(p, reference))
}

/// Level of a mean square `p` (unit²): 10 log10(p / reference²) dB, clamped below at
/// [`LEVEL_FLOOR_DB`]; NaN for NaN `p` or a non-finite / non-positive `reference`.
pub fn mean_square_to_db(p: f64, reference: f64) -> f64 {
    if !reference.is_finite() || reference <= 0.0 || p.is_nan() {
        return f64::NAN;
    }
    let ratio = p / (reference * reference);
    if ratio > 0.0 {
        (10.0 * ratio.log10()).max(LEVEL_FLOOR_DB)
    } else {
        LEVEL_FLOOR_DB
    }
}

/// Level of an rms value `rms` (unit): 20 log10(rms / reference) dB, clamped below at
/// [`LEVEL_FLOOR_DB`]; NaN for NaN `rms` or a non-finite / non-positive `reference`.
pub fn rms_to_db(rms: f64, reference: f64) -> f64 {
    mean_square_to_db(rms * rms, reference)
}

/// Rms value of a level: A = reference·10^(L/20) (unit of `reference`).
pub fn db_to_rms(level_db: f64, reference: f64) -> f64 {
    reference * 10f64.powf(level_db / 20.0)
}
