//! One-third-octave bands — the wavelength bands of the roughness and growth spectra
//! (docs/model.md §5) and the frequency bands of the track decay rate (docs/decay.md) — with one
//! numbering and one edge convention.
//!
//! **The convention.** Band number n has the exact base-10 centre 10^(n/10) (Hz) or
//! 10^(−n/10) (m), and the base-10 edges 10^((2n ± 1)/20), the geometric midpoints between
//! neighbouring centres ([`third_octave_edge`], IEC 61260-1:2014): the frequency bands n = 20 ..= 37
//! (100 … 5000 Hz nominal, [`FrequencyBand`]) use these edges, and so does the assignment of a
//! wavelength to its band (n = 6 ..= 25, 0.25 m down to 0.00315 m nominal, ordered **longest
//! wavelength first**: array position `i` holds band number `n = i + 6`).
//!
//! **The one exception, and why.** A wavelength [`Band`] also carries the nominal base-2 edges
//! λ_c·2^(±1/6) (ratio 2^(1/3) = 1.2599 against the centres' 10^(1/10) = 1.2589, so neighbouring
//! base-2 bands overlap by 10^(−1/10)·2^(1/3) = 1.00079, 0.08 %). The roughness synthesis spaces
//! its sines inside them (`physics::roughness`), and the two outermost assignment edges (above
//! 0.25 m, below 0.00315 m) are base 2. The synthesis keeps a sine only where it lies inside
//! its band's base-10 assignment edges, so the 0.04 % between the two edges changes no band a
//! sine belongs to; it is kept because moving the sines would change every synthesised
//! profile, and so every committed result, to the last bit for no physical difference. For *assignment* (used by [`band_index_of_wavelength`], the
//! spectrum estimator and the roughness synthesis) see [`band_assignment_edges_m`].
//!
//! Powers of ten are evaluated with `libm::pow` (pure Rust) so that band edges, and therefore the
//! synthesised profiles that depend on them, are bit-identical on every platform.

/// The base-10 one-third-octave edge 10^(e/20) of the half-band number `e` (= 2n ± 1 for the
/// edges of band n; negative for wavelengths in m): the geometric midpoint between the exact
/// centres of band numbers (e − 1)/2 and (e + 1)/2. The one edge formula of both band families.
pub fn third_octave_edge(e: i32) -> f64 {
    pow10(f64::from(e) / 20.0)
}

/// Band number n of the lowest frequency band offered (100 Hz: centre 10^(n/10) Hz).
pub const FIRST_FREQUENCY_BAND_NUMBER: i32 = 20;

/// Band number n of the highest frequency band offered (5000 Hz).
pub const LAST_FREQUENCY_BAND_NUMBER: i32 = 37;

/// Nominal centres of frequency bands 20 ..= 37, Hz.
const NOMINAL_CENTRES_HZ: [f64; 18] = [
    100.0, 125.0, 160.0, 200.0, 250.0, 315.0, 400.0, 500.0, 630.0, 800.0, 1000.0, 1250.0, 1600.0,
    2000.0, 2500.0, 3150.0, 4000.0, 5000.0,
];

/// One one-third-octave frequency band (the track decay rate's).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct FrequencyBand {
    /// Band number n.
    pub n: i32,
    /// Nominal centre, Hz (100, 125, …, 5000).
    pub nominal_hz: f64,
    /// Exact centre 10^(n/10), Hz.
    pub centre_hz: f64,
    /// Lower edge 10^((2n−1)/20), Hz ([`third_octave_edge`]).
    pub lower_hz: f64,
    /// Upper edge 10^((2n+1)/20), Hz.
    pub upper_hz: f64,
}

impl FrequencyBand {
    /// Band number `n` (20 ..= 37), `None` outside.
    pub fn new(n: i32) -> Option<Self> {
        if !(FIRST_FREQUENCY_BAND_NUMBER..=LAST_FREQUENCY_BAND_NUMBER).contains(&n) {
            return None;
        }
        Some(Self {
            n,
            nominal_hz: NOMINAL_CENTRES_HZ[(n - FIRST_FREQUENCY_BAND_NUMBER) as usize],
            centre_hz: pow10(f64::from(n) / 10.0),
            lower_hz: third_octave_edge(2 * n - 1),
            upper_hz: third_octave_edge(2 * n + 1),
        })
    }

    /// The band whose nominal centre is `nominal_hz` (within 1 %), if offered.
    pub fn from_nominal(nominal_hz: f64) -> Option<Self> {
        NOMINAL_CENTRES_HZ
            .iter()
            .position(|&c| (nominal_hz / c - 1.0).abs() < 0.01)
            .and_then(|i| Self::new(FIRST_FREQUENCY_BAND_NUMBER + i as i32))
    }

    /// `count` frequencies (Hz) with their weights (Hz, summing to the bandwidth): the midpoints
    /// of `count` equal sub-intervals of the band in log f, each weighted by its width df.
    pub fn quadrature(&self, count: usize) -> Vec<(f64, f64)> {
        let (a, b) = (self.lower_hz.ln(), self.upper_hz.ln());
        let h = (b - a) / count as f64;
        (0..count)
            .map(|j| {
                let lo = (a + h * j as f64).exp();
                let hi = (a + h * (j + 1) as f64).exp();
                ((a + h * (j as f64 + 0.5)).exp(), hi - lo)
            })
            .collect()
    }
}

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
            let n = FIRST_BAND_NUMBER as i32 + j as i32 - 1;
            third_octave_edge(-(2 * n + 1))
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
