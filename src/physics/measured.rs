//! Processing of a measured rail roughness record into its one-third-octave spectrum, after
//! the chain of EN 15610 (railway applications — rail and wheel roughness measurement):
//!
//! 1. [`remove_spikes`]: spike and pit removal by a **curvature criterion** (the choice made
//!    here, see the function): samples whose discrete second derivative is far outside the
//!    record's robust spread are replaced by linear interpolation; a clean record is returned
//!    bit-for-bit unchanged.
//! 2. [`high_pass`]: pre-filtering of long wavelengths with the Gaussian profile filter of
//!    ISO 16610-21 (cut-off 1 m by default): the record minus its Gaussian-weighted running
//!    mean. The filter's end zones (¾ of the cut-off at each end) are discarded.
//! 3. [`wheel_envelope`] (optional): curvature processing — the profile as seen by a rolling
//!    wheel of radius r, the envelope the wheel rests on (a pit narrower than the wheel can
//!    enter is bridged; smooth long waves are unchanged).
//! 4. [`band_spectrum`]: one-third-octave spectrum over the band set of [`super::bands`]
//!    (0.25 m … 0.00315 m), energy-averaged over the record: the record is cut into segments
//!    of 16 times the longest band's centre wavelength with 50 % overlap, each segment's band
//!    mean squares are estimated by [`super::spectrum::band_mean_square`] (detrended,
//!    Hann-windowed DFT), and the band mean squares are averaged over the segments (the
//!    energy average over the record length) before conversion to dB re 1 µm.
//!
//! [`process`] runs the chain with one [`ProcessingParams`] value and returns every
//! intermediate count beside the spectrum, so the parameters and their effect are part of the
//! result. Published comparisons of implementations show each step can move the result by
//! decibels; the defaults are stated on each params struct.

use rustfft::num_complex::Complex;
use serde::{Deserialize, Serialize};

use super::bands::{BAND_COUNT, bands, nominal_centres_m};
use super::profile::Profile;
use super::spectrum::{ROUGHNESS_REFERENCE_M, band_mean_square, mean_square_to_db};

/// What can go wrong when processing a record.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum MeasuredError {
    /// A processing parameter is out of its range.
    #[error("parameter {name} = {value} is out of range: {allowed}")]
    InvalidParam {
        /// Parameter path, e.g. `pre_filter.cutoff_m`.
        name: &'static str,
        /// The given value.
        value: f64,
        /// The allowed range, in words.
        allowed: &'static str,
    },
    /// The record's sample spacing is not finite and positive.
    #[error("sample spacing must be finite and > 0 m, got {0} m")]
    InvalidSpacing(f64),
    /// After the pre-filter's end zones are discarded the record is shorter than one
    /// averaging segment of the longest band asked for.
    #[error(
        "the record is {length_m:.3} m long; the longest band asked for ({longest_band_m} m) \
         needs at least {needed_m:.3} m ({segment_m:.3} m for one averaging segment plus \
         {end_zones_m:.3} m of pre-filter end zones)"
    )]
    TooShort {
        /// Length of the record as given, m.
        length_m: f64,
        /// Least record length, m.
        needed_m: f64,
        /// The longest band asked for, m.
        longest_band_m: f64,
        /// One averaging segment, m.
        segment_m: f64,
        /// Both pre-filter end zones together, m.
        end_zones_m: f64,
    },
}

/// Spike and pit detection (step 1). Defaults: threshold 8 robust standard deviations of the
/// curvature, at least 0.5 1/m, runs widened by 1 sample each side.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct SpikeParams {
    /// Whether the step runs at all.
    pub enabled: bool,
    /// Threshold in robust standard deviations of the curvature (σ̂ = 1.4826·MAD), 3 to 100.
    pub threshold_sigma: f64,
    /// Least curvature threshold, 1/m (≥ 0): keeps a record whose curvature is nearly zero
    /// everywhere (a flat or constant-slope test record) from having rounding flagged.
    pub min_curvature_per_m: f64,
    /// Samples added on each side of a run of flagged samples before it is replaced (0 to 20).
    pub guard_samples: usize,
}

impl Default for SpikeParams {
    fn default() -> Self {
        Self {
            enabled: true,
            threshold_sigma: 8.0,
            min_curvature_per_m: 0.5,
            guard_samples: 1,
        }
    }
}

/// Long-wavelength pre-filter (step 2). Default: Gaussian high-pass with cut-off 1 m, which
/// passes the upper edge of the 0.25 m band (0.281 m) with 0.999 85 of its amplitude
/// (−0.0013 dB).
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct PreFilterParams {
    /// Cut-off wavelength λc of the Gaussian filter (50 % transmission of the long-wave part),
    /// m, 0.5 to 5.
    pub cutoff_m: f64,
}

impl Default for PreFilterParams {
    fn default() -> Self {
        Self { cutoff_m: 1.0 }
    }
}

/// Curvature processing (step 3, optional). Default wheel radius 0.46 m (docs/model.md §4).
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct CurvatureParams {
    /// Whether the step runs (off by default, as in the standard).
    pub enabled: bool,
    /// Wheel radius r, m, 0.2 to 1.
    pub wheel_radius_m: f64,
}

impl Default for CurvatureParams {
    fn default() -> Self {
        Self {
            enabled: false,
            wheel_radius_m: 0.46,
        }
    }
}

/// Spectrum and averaging (step 4). Defaults: longest band 0.25 m, segments of 16 of its
/// wavelengths (4 m), 50 % overlap.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct SpectrumParams {
    /// Nominal centre of the longest band to estimate, m (one of 0.25 … 0.00315). Longer
    /// bands are reported as not estimated.
    pub longest_band_m: f64,
    /// Segment length in wavelengths of the longest band's centre (8 to 64): a segment holds
    /// about 16·ln(2^(1/3))·… ≈ 3.7 DFT bins of the longest band at the default.
    pub segment_wavelengths: f64,
}

impl Default for SpectrumParams {
    fn default() -> Self {
        Self {
            longest_band_m: 0.25,
            segment_wavelengths: 16.0,
        }
    }
}

/// The whole chain's parameters (stored beside every processed record).
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize, Default)]
#[serde(deny_unknown_fields, default)]
pub struct ProcessingParams {
    /// Step 1.
    pub spikes: SpikeParams,
    /// Step 2.
    pub pre_filter: PreFilterParams,
    /// Step 3.
    pub curvature: CurvatureParams,
    /// Step 4.
    pub spectrum: SpectrumParams,
}

impl ProcessingParams {
    /// Checks every range; the first parameter out of range.
    pub fn validate(&self) -> Result<(), MeasuredError> {
        let check = |name, v: f64, lo: f64, hi: f64, allowed| {
            if v.is_finite() && v >= lo && v <= hi {
                Ok(())
            } else {
                Err(MeasuredError::InvalidParam {
                    name,
                    value: v,
                    allowed,
                })
            }
        };
        let s = &self.spikes;
        check(
            "spikes.threshold_sigma",
            s.threshold_sigma,
            3.0,
            100.0,
            "3 to 100",
        )?;
        check(
            "spikes.min_curvature_per_m",
            s.min_curvature_per_m,
            0.0,
            1e6,
            "0 to 1e6 1/m",
        )?;
        check(
            "spikes.guard_samples",
            s.guard_samples as f64,
            0.0,
            20.0,
            "0 to 20",
        )?;
        check(
            "pre_filter.cutoff_m",
            self.pre_filter.cutoff_m,
            0.5,
            5.0,
            "0.5 to 5 m",
        )?;
        check(
            "curvature.wheel_radius_m",
            self.curvature.wheel_radius_m,
            0.2,
            1.0,
            "0.2 to 1 m",
        )?;
        check(
            "spectrum.segment_wavelengths",
            self.spectrum.segment_wavelengths,
            8.0,
            64.0,
            "8 to 64",
        )?;
        let l = self.spectrum.longest_band_m;
        if longest_band_index(l).is_none() {
            return Err(MeasuredError::InvalidParam {
                name: "spectrum.longest_band_m",
                value: l,
                allowed: "a nominal band centre from 0.25 to 0.00315 m",
            });
        }
        Ok(())
    }

    /// Length of one averaging segment, m: `segment_wavelengths` × the longest band's centre.
    pub fn segment_m(&self) -> f64 {
        self.spectrum.segment_wavelengths * self.spectrum.longest_band_m
    }

    /// Length discarded at each end by the pre-filter, m (¾ of the cut-off).
    pub fn end_zone_m(&self) -> f64 {
        GAUSS_HALF_WIDTH_CUTOFFS * self.pre_filter.cutoff_m
    }

    /// The least record length these parameters can process, m: one segment plus both
    /// pre-filter end zones.
    pub fn min_record_m(&self) -> f64 {
        self.segment_m() + 2.0 * self.end_zone_m()
    }
}

/// Position (0 = 0.25 m) of the band whose nominal centre is `nominal_m` (within 0.1 %).
fn longest_band_index(nominal_m: f64) -> Option<usize> {
    nominal_centres_m()
        .iter()
        .position(|&c| (nominal_m / c - 1.0).abs() < 1e-3)
}

/// What step 1 did.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct SpikeReport {
    /// Samples replaced by interpolation.
    pub samples_replaced: usize,
    /// Runs of replaced samples (each spike or pit is one run).
    pub runs: usize,
    /// The curvature threshold used, 1/m.
    pub threshold_per_m: f64,
}

/// Step 1, spike and pit removal by a curvature criterion (**choice**; EN 15610 leaves the
/// detection method to the implementer within its requirements).
///
/// Curvature c_i = (z_{i−1} − 2 z_i + z_{i+1}) / dx² (1/m) for the interior samples. Robust
/// spread σ̂ = 1.4826 · median|c − median c| (the MAD, unaffected by a few spikes). A sample
/// is flagged when |c_i| > T = max(`threshold_sigma`·σ̂, `min_curvature_per_m`): a spike of
/// height h on one sample has |c| = 2h/dx² there and h/dx² beside it, far outside the spread
/// of a roughness profile (a sine of amplitude a has max |c| = a k² ≈ 0.95 σ̂). Each run of
/// flagged samples, widened by `guard_samples` on both sides, is replaced by the straight line
/// between the nearest unflagged samples (held flat at an end of the record). Returns the
/// cleaned heights and what was done; with nothing flagged (or the step disabled) the output
/// is the input, bit for bit.
pub fn remove_spikes(heights_m: &[f64], dx_m: f64, p: &SpikeParams) -> (Vec<f64>, SpikeReport) {
    let n = heights_m.len();
    let mut report = SpikeReport {
        samples_replaced: 0,
        runs: 0,
        threshold_per_m: f64::INFINITY,
    };
    if !p.enabled || n < 3 || !dx_m.is_finite() || dx_m <= 0.0 {
        return (heights_m.to_vec(), report);
    }
    let inv = 1.0 / (dx_m * dx_m);
    let curvature: Vec<f64> = heights_m
        .windows(3)
        .map(|w| (w[0] - 2.0 * w[1] + w[2]) * inv)
        .collect();
    let mut work = curvature.clone();
    let med = median(&mut work);
    for (w, c) in work.iter_mut().zip(&curvature) {
        *w = (c - med).abs();
    }
    let sigma = 1.4826 * median(&mut work);
    let threshold = (p.threshold_sigma * sigma).max(p.min_curvature_per_m);
    report.threshold_per_m = threshold;
    let mut flagged = vec![false; n];
    let mut any = false;
    for (i, c) in curvature.iter().enumerate() {
        if c.abs() > threshold || !c.is_finite() {
            // c[i] belongs to sample i + 1
            let lo = (i + 1).saturating_sub(p.guard_samples);
            let hi = (i + 1 + p.guard_samples).min(n - 1);
            flagged[lo..=hi].iter_mut().for_each(|f| *f = true);
            any = true;
        }
    }
    if !any {
        return (heights_m.to_vec(), report);
    }
    let mut out = heights_m.to_vec();
    let mut i = 0;
    while i < n {
        if !flagged[i] {
            i += 1;
            continue;
        }
        let start = i;
        while i < n && flagged[i] {
            i += 1;
        }
        let end = i; // run is start..end
        report.runs += 1;
        report.samples_replaced += end - start;
        let left = start.checked_sub(1).map(|k| (k, heights_m[k]));
        let right = (end < n).then(|| (end, heights_m[end]));
        for (k, o) in out.iter_mut().enumerate().take(end).skip(start) {
            *o = match (left, right) {
                (Some((a, za)), Some((b, zb))) => {
                    let t = (k - a) as f64 / (b - a) as f64;
                    za + t * (zb - za)
                }
                (Some((_, za)), None) => za,
                (None, Some((_, zb))) => zb,
                (None, None) => 0.0,
            };
        }
    }
    (out, report)
}

/// Median of `v` (reorders it); 0 for an empty slice.
fn median(v: &mut [f64]) -> f64 {
    let n = v.len();
    if n == 0 {
        return 0.0;
    }
    let mid = n / 2;
    let (_, m, _) = v.select_nth_unstable_by(mid, f64::total_cmp);
    let upper = *m;
    if n % 2 == 1 {
        upper
    } else {
        let lower = v[..mid].iter().copied().fold(f64::NEG_INFINITY, f64::max);
        0.5 * (lower + upper)
    }
}

impl PreFilterParams {
    /// Samples the pre-filter drops at each end of a record sampled every `dx_m`:
    /// H = ⌈0.75 λc / dx⌉ ([`high_pass`]).
    pub fn end_zone_samples(&self, dx_m: f64) -> f64 {
        (GAUSS_HALF_WIDTH_CUTOFFS * self.cutoff_m / dx_m).ceil()
    }
}

/// Half-width of the truncated Gaussian weighting function, in cut-off wavelengths: at
/// |x| = 0.75 λc the weight is exp(−π (0.75/α)²) = 3.3e-4 of its peak (α = √(ln 2/π)).
pub const GAUSS_HALF_WIDTH_CUTOFFS: f64 = 0.75;

/// Step 2, long-wavelength pre-filter: the Gaussian profile filter of ISO 16610-21 used as a
/// high-pass. Weighting s(x) ∝ exp(−π (x / (α λc))²), α = √(ln 2 / π), truncated at
/// |x| ≤ 0.75 λc and normalised to unit sum; long-wave part w = s ∗ z (linear convolution by
/// zero-padded FFT); output z − w. The low-pass transmission is exp(−π (α λc / λ)²): 50 % at
/// λ = λc, so the high-pass passes a wavelength λ with amplitude 1 − exp(−π (α λc/λ)²)
/// (0.999 85 at 0.281 m for λc = 1 m). A straight line is removed exactly (symmetric kernel).
///
/// Returns the filtered heights of the samples whose kernel lies wholly inside the record:
/// `H` = ⌈0.75 λc / dx⌉ samples are dropped at each end (empty if the record is shorter than
/// 2H + 1 samples), and the index of the first kept sample (H).
pub fn high_pass(heights_m: &[f64], dx_m: f64, p: &PreFilterParams) -> (Vec<f64>, usize) {
    let n = heights_m.len();
    if !dx_m.is_finite() || dx_m <= 0.0 || !p.cutoff_m.is_finite() || p.cutoff_m <= 0.0 {
        return (Vec::new(), 0);
    }
    let half_f = p.end_zone_samples(dx_m);
    if !half_f.is_finite() || half_f >= n as f64 {
        return (Vec::new(), 0);
    }
    let half = half_f as usize;
    if n < 2 * half + 1 {
        return (Vec::new(), half);
    }
    let alpha = (core::f64::consts::LN_2 / core::f64::consts::PI).sqrt();
    let scale = alpha * p.cutoff_m;
    let mut kernel: Vec<f64> = (0..=2 * half)
        .map(|j| {
            let x = (j as f64 - half as f64) * dx_m / scale;
            (-core::f64::consts::PI * x * x).exp()
        })
        .collect();
    let sum: f64 = kernel.iter().sum();
    kernel.iter_mut().for_each(|k| *k /= sum);
    // Remove the mean first so the FFT works on small numbers (the mean passes the low-pass
    // unchanged and cancels in z − w).
    let mean = heights_m.iter().sum::<f64>() / n as f64;
    let len = (n + 2 * half + 1).next_power_of_two();
    let mut a: Vec<Complex<f64>> = (0..len)
        .map(|i| Complex::new(heights_m.get(i).map_or(0.0, |z| z - mean), 0.0))
        .collect();
    let mut b: Vec<Complex<f64>> = (0..len)
        .map(|i| Complex::new(kernel.get(i).copied().unwrap_or(0.0), 0.0))
        .collect();
    let forward = super::fft::forward(len);
    let inverse = super::fft::inverse(len);
    forward.process(&mut a);
    forward.process(&mut b);
    for (x, y) in a.iter_mut().zip(&b) {
        *x *= y;
    }
    inverse.process(&mut a);
    let norm = 1.0 / len as f64;
    // full convolution index m = i + 2·half ↔ kernel centred on sample i + half
    let out = (half..n - half)
        .map(|i| heights_m[i] - mean - a[i + half].re * norm)
        .collect();
    (out, half)
}

/// Step 3, curvature processing: the rail as a rolling wheel of radius r sees it — the
/// envelope the wheel rests on. At each sample the wheel, lowered onto the rail, touches the
/// highest point of z(x_i + u) − (r − √(r² − u²)) over |u| ≤ r; that height is the processed
/// profile e_i = max_j [z_{i+j} − (r − √(r² − (j dx)²))] (a morphological dilation by the
/// wheel's circle, sampled on the record's grid). So e ≥ z everywhere; a pit narrower than
/// 2√(2 r d) (d its depth) is bridged; a wave whose curvature a k² is well below 1/r is
/// followed, with a second-order change of order r a² k² / 2.
///
/// The search only needs |u| up to √(2 r (max z − min z)) (beyond it the circle drops below
/// every sample); it is capped at r.
pub fn wheel_envelope(heights_m: &[f64], dx_m: f64, p: &CurvatureParams) -> Vec<f64> {
    let r = p.wheel_radius_m;
    let n = heights_m.len();
    if n == 0 || !dx_m.is_finite() || dx_m <= 0.0 || !r.is_finite() || r <= 0.0 {
        return heights_m.to_vec();
    }
    let (lo, hi) = heights_m
        .iter()
        .fold((f64::INFINITY, f64::NEG_INFINITY), |(a, b), &z| {
            (a.min(z), b.max(z))
        });
    let range = (hi - lo).max(0.0);
    let reach_m = (2.0 * r * range).sqrt().min(r);
    let reach = ((reach_m / dx_m).ceil() as usize).min(n);
    let drop: Vec<f64> = (0..=reach)
        .map(|j| {
            let u = (j as f64 * dx_m).min(r);
            // r − √(r² − u²) written without cancellation
            u * u / (r + (r * r - u * u).max(0.0).sqrt())
        })
        .collect();
    (0..n)
        .map(|i| {
            let mut best = heights_m[i];
            for (j, d) in drop.iter().enumerate().skip(1) {
                if i >= j {
                    best = best.max(heights_m[i - j] - d);
                }
                if i + j < n {
                    best = best.max(heights_m[i + j] - d);
                }
            }
            best
        })
        .collect()
}

/// The one-third-octave spectrum of a processed record.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct BandSpectrum {
    /// Nominal band centre wavelengths, m, longest first (the 20 bands of [`super::bands`]).
    pub wavelength_m: Vec<f64>,
    /// Band level, dB re 1 µm; `None` for a band not estimated (longer than the longest band
    /// asked for, or with wavelengths below 2.5 samples).
    pub level_db: Vec<Option<f64>>,
    /// Segments averaged.
    pub segments: usize,
    /// Length of each segment, m.
    pub segment_m: f64,
}

impl BandSpectrum {
    /// All 20 levels, or the first band (position, nominal m) that was not estimated.
    pub fn complete_levels_db(&self) -> Result<[f64; BAND_COUNT], (usize, f64)> {
        let mut out = [0.0; BAND_COUNT];
        for (i, l) in self.level_db.iter().enumerate().take(BAND_COUNT) {
            match l {
                Some(v) => out[i] = *v,
                None => return Err((i, self.wavelength_m.get(i).copied().unwrap_or(0.0))),
            }
        }
        if self.level_db.len() < BAND_COUNT {
            return Err((self.level_db.len(), 0.0));
        }
        Ok(out)
    }
}

/// Step 4, the band spectrum energy-averaged over the record. Segments of
/// S = `segment_wavelengths`·λ_longest (rounded to whole samples) start at evenly spaced
/// offsets from the record's start to its end with at least 50 % overlap:
/// K = ⌈(N − S)/(S/2)⌉ + 1 segments, offset_k = round(k (N − S)/(K − 1)). Each segment's band
/// mean squares P_{k,b} come from [`band_mean_square`] (mean and trend removed, periodic Hann
/// window, power-normalised), the record's band level is L_b = 10 log10((1/K) Σ_k P_{k,b} /
/// (1 µm)²). Bands longer than the longest asked for, and bands whose lower edge is below
/// 2.5 dx (too few samples per wavelength), are `None`.
///
/// Errors: [`MeasuredError::TooShort`] when the record holds less than one segment.
pub fn band_spectrum(
    heights_m: &[f64],
    dx_m: f64,
    p: &SpectrumParams,
) -> Result<BandSpectrum, MeasuredError> {
    if !dx_m.is_finite() || dx_m <= 0.0 {
        return Err(MeasuredError::InvalidSpacing(dx_m));
    }
    let first = longest_band_index(p.longest_band_m).ok_or(MeasuredError::InvalidParam {
        name: "spectrum.longest_band_m",
        value: p.longest_band_m,
        allowed: "a nominal band centre from 0.25 to 0.00315 m",
    })?;
    let segment_m = p.segment_wavelengths * p.longest_band_m;
    let s = (segment_m / dx_m).round() as usize;
    let n = heights_m.len();
    if s < 3 || n < s {
        return Err(MeasuredError::TooShort {
            length_m: n as f64 * dx_m,
            needed_m: segment_m,
            longest_band_m: p.longest_band_m,
            segment_m,
            end_zones_m: 0.0,
        });
    }
    let k = if n == s {
        1
    } else {
        (2 * (n - s)).div_ceil(s) + 1
    };
    let mut sum = [0.0_f64; BAND_COUNT];
    for seg in 0..k {
        let offset = if k == 1 {
            0
        } else {
            ((seg as f64) * (n - s) as f64 / (k - 1) as f64).round() as usize
        };
        let offset = offset.min(n - s);
        let ms = band_mean_square(&heights_m[offset..offset + s], dx_m);
        for (a, b) in sum.iter_mut().zip(ms) {
            *a += b;
        }
    }
    let all = bands();
    let level_db = (0..BAND_COUNT)
        .map(|b| {
            (b >= first && all[b].lower_m >= 2.5 * dx_m)
                .then(|| mean_square_to_db(sum[b] / k as f64, ROUGHNESS_REFERENCE_M))
        })
        .collect();
    Ok(BandSpectrum {
        wavelength_m: nominal_centres_m().to_vec(),
        level_db,
        segments: k,
        segment_m: s as f64 * dx_m,
    })
}

/// A processed record: the profile after steps 1–3 and its spectrum (step 4), with what each
/// step did.
#[derive(Debug, Clone, PartialEq)]
pub struct Processed {
    /// The processed profile (the pre-filter's end zones removed: x0 moves in by one zone).
    pub profile: Profile,
    /// Step 1.
    pub spikes: SpikeReport,
    /// Step 4.
    pub spectrum: BandSpectrum,
}

/// The whole chain (module docs) on a uniformly sampled record (`record.dx_m` the spacing,
/// m; heights m). Errors: a parameter out of range, or a record shorter than
/// [`ProcessingParams::min_record_m`].
pub fn process(record: &Profile, params: &ProcessingParams) -> Result<Processed, MeasuredError> {
    params.validate()?;
    let dx = record.dx_m;
    if !dx.is_finite() || dx <= 0.0 {
        return Err(MeasuredError::InvalidSpacing(dx));
    }
    let length_m = record.len() as f64 * dx;
    let needed_m = params.min_record_m();
    let too_short = || MeasuredError::TooShort {
        length_m,
        needed_m,
        longest_band_m: params.spectrum.longest_band_m,
        segment_m: params.segment_m(),
        end_zones_m: 2.0 * params.end_zone_m(),
    };
    if length_m + 1e-9 < needed_m {
        return Err(too_short());
    }
    let (clean, spikes) = remove_spikes(&record.heights_m, dx, &params.spikes);
    let (filtered, first) = high_pass(&clean, dx, &params.pre_filter);
    let processed = if params.curvature.enabled {
        wheel_envelope(&filtered, dx, &params.curvature)
    } else {
        filtered
    };
    let spectrum = band_spectrum(&processed, dx, &params.spectrum).map_err(|e| match e {
        MeasuredError::TooShort { .. } => too_short(),
        other => other,
    })?;
    Ok(Processed {
        profile: Profile {
            x0_m: record.x0_m + first as f64 * dx,
            dx_m: dx,
            heights_m: processed,
        },
        spikes,
        spectrum,
    })
}
