//! One-third-octave wavelength bands (docs/model.md §5).
//!
//! The model uses the 20 one-third-octave bands with exact centre wavelengths
//! λ_c = 10^(−n/10) m for band numbers n = 6 ..= 25 (0.25 m down to 0.00315 m nominal), ordered
//! **longest wavelength first**: array position `i` holds band number `n = i + 6`.
//!
//! Edges (docs/model.md §5): λ_lower = λ_c·2^(−1/6), λ_upper = λ_c·2^(+1/6). Because the centres are
//! base-10 (ratio 10^(1/10) = 1.2589) but the edges are base-2 (ratio 2^(1/3) = 1.2599), the
//! nominal edges of neighbouring bands overlap by a factor 10^(−1/10)·2^(1/3) = 1.00079 (0.08 %).
//! A wavelength must belong to exactly one band, so for *assignment* (used by
//! [`band_index_of_wavelength`], the spectrum estimator and the roughness synthesis) every overlap
//! is split at its geometric midpoint, which is the base-10 edge √(λ_c,n · λ_c,n+1) =
//! 10^(−(2n+1)/20) m. The outer edges (upper edge of 0.25 m, lower edge of 0.00315 m) are the
//! nominal base-2 edges. See [`band_assignment_edges_m`].
//!
//! Powers of ten are evaluated with `libm::pow` (pure Rust) so that band edges, and therefore the
//! synthesised profiles that depend on them, are bit-identical on every platform.

/// Number of one-third-octave bands in the model (band numbers 6 ..= 25).
pub const BAND_COUNT: usize = 20;

/// Band number n of the longest band (0.25 m): centre 10^(−6/10) m.
pub const FIRST_BAND_NUMBER: u32 = 6;

/// Band number n of the shortest band (0.00315 m): centre 10^(−25/10) m.
pub const LAST_BAND_NUMBER: u32 = 25;

/// Nominal centre wavelengths, m, longest first (the labels of the bands; docs/model.md §5).
const NOMINAL_CENTRES_M: [f64; BAND_COUNT] = [
    0.25, 0.2, 0.16, 0.125, 0.1, 0.08, 0.063, 0.05, 0.04, 0.0315, 0.025, 0.02, 0.016, 0.0125, 0.01,
    0.008, 0.0063, 0.005, 0.004, 0.00315,
];

/// ISO 3095:2013 / TSI rail roughness limit, dB re 1 µm rms, per band, longest wavelength first
/// (0.25 m … 0.00315 m), as listed in docs/model.md §5. Served as a reference curve.
pub const ISO3095_LIMIT_DB: [f64; BAND_COUNT] = [
    13.0, 11.0, 9.0, 7.0, 4.9, 2.9, 0.9, -1.1, -3.2, -5.0, -5.6, -6.2, -6.8, -7.4, -8.0, -8.6,
    -9.2, -9.8, -10.4, -11.0,
];

/// Offset of the default initial spectrum below the ISO 3095 limit, dB (docs/model.md §5 **choice**).
pub const DEFAULT_INITIAL_OFFSET_DB: f64 = -5.0;

/// One one-third-octave wavelength band.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Band {
    /// Band number n (6 ..= 25); exact centre wavelength 10^(−n/10) m.
    pub n: u32,
    /// Exact centre wavelength λ_c = 10^(−n/10), m.
    pub centre_m: f64,
    /// Nominal label of the band, m (0.25, 0.2, …, 0.00315).
    pub nominal_m: f64,
    /// Nominal lower (short-wavelength) edge λ_c·2^(−1/6), m.
    pub lower_m: f64,
    /// Nominal upper (long-wavelength) edge λ_c·2^(+1/6), m.
    pub upper_m: f64,
}

impl Band {
    /// Position of this band in [`bands`] (0 = 0.25 m … 19 = 0.00315 m): `n − 6`.
    pub const fn array_index(&self) -> usize {
        (self.n - FIRST_BAND_NUMBER) as usize
    }

    /// Exact centre wavenumber 2π/λ_c, rad/m.
    pub fn centre_wavenumber_rad_per_m(&self) -> f64 {
        core::f64::consts::TAU / self.centre_m
    }
}

/// 10^(e), evaluated with the portable `libm::pow`.
fn pow10(e: f64) -> f64 {
    libm::pow(10.0, e)
}

/// 2^(1/6): half a one-third octave in base 2.
fn two_pow_sixth() -> f64 {
    libm::pow(2.0, 1.0 / 6.0)
}

/// All 20 bands, longest wavelength first (position i ↔ band number n = i + 6).
///
/// centre_m = 10^(−n/10), lower_m = centre_m·2^(−1/6), upper_m = centre_m·2^(+1/6) (m).
pub fn bands() -> [Band; BAND_COUNT] {
    let half = two_pow_sixth();
    core::array::from_fn(|i| {
        let n = FIRST_BAND_NUMBER + i as u32;
        let centre_m = pow10(-(n as f64) / 10.0);
        Band {
            n,
            centre_m,
            nominal_m: NOMINAL_CENTRES_M[i],
            lower_m: centre_m / half,
            upper_m: centre_m * half,
        }
    })
}

/// Nominal centre wavelengths (band labels), m, longest first: 0.25, 0.2, …, 0.00315.
pub fn nominal_centres_m() -> [f64; BAND_COUNT] {
    NOMINAL_CENTRES_M
}

/// The corrugation range of the paper's Fig. 12, nominal band centres, m (longest, shortest):
/// where short-pitch corrugation grows and the absorber acts.
pub const CORRUGATION_RANGE_M: (f64, f64) = (0.063, 0.016);

/// Positions of the bands of [`CORRUGATION_RANGE_M`] (0.063 m to 0.016 m: positions 6 to 12).
pub fn corrugation_bands() -> core::ops::RangeInclusive<usize> {
    let c = NOMINAL_CENTRES_M;
    let first = c
        .iter()
        .position(|x| *x <= CORRUGATION_RANGE_M.0 * 1.001)
        .unwrap_or(0);
    let last = c
        .iter()
        .rposition(|x| *x >= CORRUGATION_RANGE_M.1 * 0.999)
        .unwrap_or(BAND_COUNT - 1);
    first..=last
}

/// The band of the largest of `levels` and that level, one value per band (any quantity): the
/// first of equal ones; a NaN never wins; `(0, −∞)` for no values. The one definition of "the
/// peak band" for studies, the report and charts.
pub fn peak(levels: &[f64]) -> (usize, f64) {
    levels
        .iter()
        .enumerate()
        .fold((0, f64::NEG_INFINITY), |(bi, bv), (i, x)| {
            if *x > bv { (i, *x) } else { (bi, bv) }
        })
}

/// The band of the largest of `levels` ([`peak`]).
pub fn peak_band(levels: &[f64]) -> usize {
    peak(levels).0
}

/// The largest of `levels` over the corrugation bands ([`corrugation_bands`]); −∞ for none.
pub fn corrugation_peak(levels: &[f64]) -> f64 {
    corrugation_bands()
        .filter_map(|i| levels.get(i).copied())
        .fold(f64::NEG_INFINITY, f64::max)
}

/// Default initial roughness spectrum, dB re 1 µm rms per band (longest first):
/// `L_k = ISO3095_LIMIT_DB[k] − 5` dB (docs/model.md §5 **choice**).
pub fn default_initial_spectrum_db() -> [f64; BAND_COUNT] {
    core::array::from_fn(|i| ISO3095_LIMIT_DB[i] + DEFAULT_INITIAL_OFFSET_DB)
}

/// Wavelength boundaries used to assign a wavelength to exactly one band, m, decreasing.
///
/// `edges[0]` is the nominal upper edge of the 0.25 m band (10^(−0.6)·2^(1/6)); `edges[BAND_COUNT]`
/// the nominal lower edge of the 0.00315 m band (10^(−2.5)·2^(−1/6)); the inner boundary between
/// band numbers n and n+1 is `edges[n − 5]` = 10^(−(2n+1)/20), the geometric midpoint of the
/// 0.08 % overlap of their nominal edges. Band at position i owns
/// `edges[i + 1] <= λ < edges[i]` (the 0.25 m band also owns `λ == edges[0]`).
pub fn band_assignment_edges_m() -> [f64; BAND_COUNT + 1] {
    let half = two_pow_sixth();
    core::array::from_fn(|j| {
        if j == 0 {
            pow10(-(FIRST_BAND_NUMBER as f64) / 10.0) * half
        } else if j == BAND_COUNT {
            pow10(-(LAST_BAND_NUMBER as f64) / 10.0) / half
        } else {
            // boundary between band numbers n = 5 + j and n + 1: 10^(−(2n+1)/20)
            let n = FIRST_BAND_NUMBER as f64 + j as f64 - 1.0;
            pow10(-(2.0 * n + 1.0) / 20.0)
        }
    })
}

/// Band position (0 = 0.25 m … 19 = 0.00315 m) of wavelength `lambda_m` (m) using precomputed
/// `edges` from [`band_assignment_edges_m`]; `None` outside `[edges[20], edges[0]]` or for a
/// non-finite / non-positive wavelength. Rule: position i ⇔ `edges[i+1] ≤ λ < edges[i]`
/// (`λ == edges[0]` belongs to position 0).
pub fn band_index_with_edges(edges: &[f64; BAND_COUNT + 1], lambda_m: f64) -> Option<usize> {
    if !lambda_m.is_finite() || lambda_m <= 0.0 {
        return None;
    }
    if lambda_m > edges[0] || lambda_m < edges[BAND_COUNT] {
        return None;
    }
    if lambda_m == edges[0] {
        return Some(0);
    }
    (0..BAND_COUNT).find(|&i| lambda_m >= edges[i + 1] && lambda_m < edges[i])
}

/// Band position (0 = 0.25 m … 19 = 0.00315 m) containing wavelength `lambda_m` (m), or `None`
/// if it lies outside all bands (or is not finite and positive). Overlapping nominal edges are
/// resolved as described in [`band_assignment_edges_m`]. For many look-ups precompute the edges
/// and use [`band_index_with_edges`].
pub fn band_index_of_wavelength(lambda_m: f64) -> Option<usize> {
    band_index_with_edges(&band_assignment_edges_m(), lambda_m)
}
