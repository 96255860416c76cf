//! Rail roughness synthesis from a one-third-octave band spectrum (docs/model.md §5): sums of
//! sines with ChaCha20 random phases at whole wavenumber multiples of the rail length, into a
//! [`Profile`].

use core::f64::consts::{SQRT_2, TAU};

use rand::{Rng, SeedableRng};
use rand_chacha::ChaCha20Rng;

use super::bands::{BAND_COUNT, Band, band_assignment_edges_m, band_index_with_edges, bands};
use super::profile::Profile;

/// Largest number of samples [`synthesize`] will allocate (10⁸ samples = 800 MB); larger requests
/// return [`RoughnessError::TooManySamples`] instead of aborting on allocation failure.
pub const MAX_SAMPLES: usize = 100_000_000;

/// Largest accepted `sines_per_band` ([`RoughnessError::TooManySines`] above it).
pub const MAX_SINES_PER_BAND: usize = 100_000;

/// Samples between exact re-evaluations of a sine's phase in the synthesis recurrence.
const ANCHOR_SPACING: usize = 256;

/// Invalid arguments to the roughness functions.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum RoughnessError {
    /// Rail length not finite or not > 0.
    #[error("rail length must be finite and > 0 m, got {0} m")]
    InvalidRailLength(f64),
    /// Sample spacing not finite or not > 0.
    #[error("sample spacing must be finite and > 0 m, got {0} m")]
    InvalidSpacing(f64),
    /// `sines_per_band` is zero.
    #[error("sines_per_band must be at least 1")]
    ZeroSinesPerBand,
    /// `sines_per_band` exceeds [`MAX_SINES_PER_BAND`].
    #[error("sines_per_band {0} exceeds the limit {MAX_SINES_PER_BAND}")]
    TooManySines(usize),
    /// A band level is not finite, or so large that its amplitude overflows.
    #[error(
        "level of band {band} ({nominal_m} m) must be finite and representable, got {level_db} dB"
    )]
    InvalidLevel {
        /// Band position (0 = 0.25 m).
        band: usize,
        /// Nominal band wavelength, m.
        nominal_m: f64,
        /// The offending level, dB re 1 µm.
        level_db: f64,
    },
    /// The profile would need more than [`MAX_SAMPLES`] samples.
    #[error("rail length / dx needs {requested} samples, more than the limit {limit}")]
    TooManySamples {
        /// Samples the request needs (saturating).
        requested: usize,
        /// [`MAX_SAMPLES`].
        limit: usize,
    },
    /// No whole multiple of 1/rail_length falls inside the band below the Nyquist wavenumber, so
    /// the band's target rms cannot be represented.
    #[error(
        "band {band} ({nominal_m} m) holds no wavenumber m/L with L = {rail_length_m} m and \
         wavelength > 2 dx = {min_wavelength_m} m"
    )]
    EmptyBand {
        /// Band position (0 = 0.25 m).
        band: usize,
        /// Nominal band wavelength, m.
        nominal_m: f64,
        /// Rail length, m.
        rail_length_m: f64,
        /// Shortest representable wavelength 2·dx, m.
        min_wavelength_m: f64,
    },
}

/// Parameters of the random-phase synthesis (docs/model.md §5).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct SynthesisParams {
    /// Candidate sines per band before rounding to whole wavenumber multiples (default 30).
    pub sines_per_band: usize,
    /// Sample spacing, m (default 0.5e-3 m).
    pub dx_m: f64,
}

impl Default for SynthesisParams {
    fn default() -> Self {
        Self {
            sines_per_band: 30,
            dx_m: 0.5e-3,
        }
    }
}

/// Wavenumber multiples m (wavenumber m/L cycles/m, wavelength L/m) that the synthesis uses in
/// `band` for a rail of length `rail_length_m`, ascending (longest wavelength first), distinct.
///
/// Admissible multiples are those with L/m assigned to this band
/// ([`super::bands::band_index_of_wavelength`]) and L/m > 2·dx (below Nyquist). With S =
/// `sines_per_band`:
/// - if the band holds at most S admissible multiples, all of them are used ("use all that fit",
///   docs/model.md §5: the 0.25 m band holds 28 on a 30 m rail);
/// - otherwise candidate j = 0 … S−1 has wavelength λ_j = λ_upper·(λ_lower/λ_upper)^((j + ½)/S)
///   (uniform in log-wavelength across the band's nominal edges λ_c·2^(±1/6)) and is rounded to
///   m_j = round(L/λ_j); admissible, distinct m_j are kept (with more than S admissible multiples
///   the candidates are more than one multiple apart, so normally all S are kept).
///
/// Empty if the arguments are invalid (including `sines_per_band` > [`MAX_SINES_PER_BAND`]) or
/// the band holds no admissible multiple.
pub fn band_wavenumber_multiples(
    band: &Band,
    rail_length_m: f64,
    params: &SynthesisParams,
) -> Vec<u64> {
    let edges = band_assignment_edges_m();
    band_multiples_with_edges(&edges, band, rail_length_m, params)
}

fn band_multiples_with_edges(
    edges: &[f64; BAND_COUNT + 1],
    band: &Band,
    rail_length_m: f64,
    params: &SynthesisParams,
) -> Vec<u64> {
    let s = params.sines_per_band;
    let dx = params.dx_m;
    if !rail_length_m.is_finite()
        || rail_length_m <= 0.0
        || !dx.is_finite()
        || dx <= 0.0
        || s > MAX_SINES_PER_BAND
    {
        return Vec::new();
    }
    let position = band.array_index();
    let admissible = |m: u64| -> bool {
        let lambda_m = rail_length_m / m as f64;
        m >= 1 && lambda_m > 2.0 * dx && band_index_with_edges(edges, lambda_m) == Some(position)
    };
    // Admissible multiples form one contiguous run (band ∩ below Nyquist) inside
    // [⌊L/edge_long⌋, min(⌈L/edge_short⌉, ⌊L/(2dx)⌋) + 1]; the bounds are widened by one against
    // rounding and then filtered exactly by `admissible`.
    let lo = (rail_length_m / edges[position]).floor().max(1.0);
    let hi = (rail_length_m / edges[position + 1])
        .ceil()
        .min((rail_length_m / (2.0 * dx)).floor())
        + 1.0;
    if hi.is_nan() || hi >= 1e15 {
        // out of reach for inputs that pass the sample-count limit (L/dx < 1e8); guards the cast
        return Vec::new();
    }
    let (lo, hi) = (lo as u64, hi as u64);
    // The run is contiguous, so `take` stops after at most a couple of rejected leading values
    // plus S + 1 accepted ones.
    let count = (lo..=hi).filter(|&m| admissible(m)).take(s + 1).count();
    if count <= s {
        return (lo..=hi).filter(|&m| admissible(m)).collect();
    }
    let ratio = band.lower_m / band.upper_m;
    let mut kept: Vec<u64> = Vec::with_capacity(s);
    for j in 0..s {
        let lambda = band.upper_m * libm::pow(ratio, (j as f64 + 0.5) / s as f64);
        // 1 ≤ L/λ < 1e15 here (λ within the band's nominal edges, L/edge < hi)
        let m = (rail_length_m / lambda).round() as u64;
        if admissible(m) && !kept.contains(&m) {
            kept.push(m);
        }
    }
    kept.sort_unstable();
    kept
}

/// Synthesise a rail roughness profile from band levels, with 30 sines per band and spacing
/// `dx_m` (see [`synthesize_with_params`] for the equations).
///
/// `levels_db`: target band rms, dB re 1 µm, longest band first; `rail_length_m`: L, m; `dx_m`:
/// sample spacing, m; `seed`: seed of the ChaCha20 phase generator.
pub fn synthesize(
    levels_db: &[f64; BAND_COUNT],
    rail_length_m: f64,
    dx_m: f64,
    seed: u64,
) -> Result<Profile, RoughnessError> {
    let params = SynthesisParams {
        dx_m,
        ..SynthesisParams::default()
    };
    synthesize_with_params(levels_db, rail_length_m, &params, seed)
}

/// Synthesise a rail roughness profile from band levels (docs/model.md §5, paper §3):
///
/// r(x) = Σ_bands Σ_{m ∈ M_b} a_b sin(2π m x / L + φ_{b,m}),
/// a_b = √2 · A_b / √|M_b|, A_b = 1e-6 m · 10^(L_b/20),
///
/// where M_b are the distinct wavenumber multiples of band b from [`band_wavenumber_multiples`]
/// (whole multiples of 1/L, so the profile is periodic in L and leakage-free over the whole rail;
/// the band rms over [0, L) is exactly A_b whatever |M_b| ≤ S is), and the phases are
/// φ = 2π·u, u = (next_u64 ≫ 11)·2⁻⁵³ ∈ [0, 1) drawn from `ChaCha20Rng::seed_from_u64(seed)`:
/// exactly S = `sines_per_band` draws per band in band order (longest first); the first |M_b|
/// draws go to the multiples in ascending order, the rest are discarded, so each band's phases do
/// not depend on how many multiples other bands kept.
///
/// Over the whole rail the band rms is exact. Over a shorter window the lines of a long band are
/// not resolved (spacing 1/L against the window's resolution 1/T) and their random phases beat,
/// so one profile's windowed band levels scatter about the target: measured with the default
/// estimator over x ∈ [12, 18) m of a 30 m rail (40 seeds), 3.4 dB rms in the 0.25 m band,
/// 1.0–2.6 dB rms in 0.2–0.063 m, ≤ 0.66 dB rms from 0.05 m down and ≤ 0.01 dB from 0.016 m down.
///
/// The profile starts at x0 = 0 and has n + 1 samples x_i = i·dx, n = round(L/dx) if L/dx is
/// within 1e-9 (relative) of an integer, else ⌈L/dx⌉, so it covers [0, L] inclusive of both ends.
///
/// Each sine is evaluated by exact rotation recurrence (sin, cos of θ + k·dx from sin, cos of θ)
/// restarted from `libm::sincos` every 256 samples; sines are accumulated in a fixed order and
/// all transcendental functions are from the pure-Rust `libm`, so the same inputs give
/// bit-identical output on every platform.
///
/// Errors: non-finite or non-positive `rail_length_m` or `params.dx_m`; `sines_per_band` zero or
/// above [`MAX_SINES_PER_BAND`]; a non-finite level (or one whose amplitude overflows); more than
/// [`MAX_SAMPLES`] samples; a band with no admissible wavenumber ([`RoughnessError::EmptyBand`], e.g. L shorter than the band's
/// wavelengths or 2·dx longer than them).
pub fn synthesize_with_params(
    levels_db: &[f64; BAND_COUNT],
    rail_length_m: f64,
    params: &SynthesisParams,
    seed: u64,
) -> Result<Profile, RoughnessError> {
    let dx = params.dx_m;
    if !rail_length_m.is_finite() || rail_length_m <= 0.0 {
        return Err(RoughnessError::InvalidRailLength(rail_length_m));
    }
    if !dx.is_finite() || dx <= 0.0 {
        return Err(RoughnessError::InvalidSpacing(dx));
    }
    if params.sines_per_band == 0 {
        return Err(RoughnessError::ZeroSinesPerBand);
    }
    if params.sines_per_band > MAX_SINES_PER_BAND {
        return Err(RoughnessError::TooManySines(params.sines_per_band));
    }
    let all_bands = bands();
    let mut band_rms = [0.0_f64; BAND_COUNT];
    for (b, (&level_db, band)) in levels_db.iter().zip(all_bands.iter()).enumerate() {
        let rms = 1e-6 * libm::pow(10.0, level_db / 20.0);
        if !level_db.is_finite() || !rms.is_finite() {
            return Err(RoughnessError::InvalidLevel {
                band: b,
                nominal_m: band.nominal_m,
                level_db,
            });
        }
        band_rms[b] = rms;
    }

    // Sample count: n intervals covering [0, L].
    let t = rail_length_m / dx;
    let limit_f = MAX_SAMPLES as f64;
    if t.is_nan() || t >= limit_f {
        return Err(RoughnessError::TooManySamples {
            requested: if t.is_finite() {
                t as usize
            } else {
                usize::MAX
            },
            limit: MAX_SAMPLES,
        });
    }
    let tr = t.round();
    let intervals = if (t - tr).abs() <= 1e-9 * t.max(1.0) {
        tr
    } else {
        t.ceil()
    } as usize; // 0 ≤ t < 1e8, exact in usize
    let n = intervals + 1;
    if n > MAX_SAMPLES {
        return Err(RoughnessError::TooManySamples {
            requested: n,
            limit: MAX_SAMPLES,
        });
    }

    // Lines: (wavenumber rad/m, amplitude m, phase rad), fixed order.
    let edges = band_assignment_edges_m();
    let mut rng = ChaCha20Rng::seed_from_u64(seed);
    let mut sines: Vec<Line> = Vec::new();
    for (b, band) in all_bands.iter().enumerate() {
        let multiples = band_multiples_with_edges(&edges, band, rail_length_m, params);
        if multiples.is_empty() {
            return Err(RoughnessError::EmptyBand {
                band: b,
                nominal_m: band.nominal_m,
                rail_length_m,
                min_wavelength_m: 2.0 * dx,
            });
        }
        let amp = SQRT_2 * band_rms[b] / (multiples.len() as f64).sqrt();
        // Exactly S draws per band (see doc); the first |M_b| go to the multiples in order.
        let mut draws = (0..params.sines_per_band)
            .map(|_| TAU * ((rng.next_u64() >> 11) as f64 * (1.0 / (1u64 << 53) as f64)));
        for &m in &multiples {
            // |M_b| ≤ S by construction, so a draw is always available; 0 is a safe fallback.
            let phase = draws.next().unwrap_or(0.0);
            sines.push((TAU * m as f64 / rail_length_m, amp, phase));
        }
        // consume the remaining draws so the next band's stream position is fixed
        draws.for_each(drop);
    }

    let mut heights = vec![0.0_f64; n];
    add_sines(&mut heights, dx, &sines);
    Ok(Profile {
        x0_m: 0.0,
        dx_m: dx,
        heights_m: heights,
    })
}

/// Lines of the synthesis: (wavenumber k rad/m, amplitude m, phase rad).
pub type Line = (f64, f64, f64);

/// `heights[i] += Σ_j amp_j·sin(k_j·(i·dx) + phase_j)`, summed in the order of `lines` for every
/// sample. Lines are processed four at a time (independent recurrences, for instruction-level
/// parallelism) with the per-sample additions still in line order, so the result is
/// bit-identical to calling [`add_sine`] for each line in turn.
pub fn add_sines(heights: &mut [f64], dx: f64, lines: &[Line]) {
    let mut groups = lines.chunks_exact(4);
    for group in groups.by_ref() {
        add_sine_group(heights, dx, [group[0], group[1], group[2], group[3]]);
    }
    for &(k, amp, phase) in groups.remainder() {
        add_sine(heights, dx, k, amp, phase);
    }
}

/// Four lines at once; same recurrence and anchoring as [`add_sine`].
fn add_sine_group(heights: &mut [f64], dx: f64, group: [Line; 4]) {
    let step: [(f64, f64); 4] = core::array::from_fn(|j| libm::sincos(group[j].0 * dx));
    let amp: [f64; 4] = core::array::from_fn(|j| group[j].1);
    for (block, chunk) in heights.chunks_mut(ANCHOR_SPACING).enumerate() {
        let x0 = (block * ANCHOR_SPACING) as f64 * dx;
        let mut s = [0.0_f64; 4];
        let mut c = [0.0_f64; 4];
        for j in 0..4 {
            (s[j], c[j]) = libm::sincos(group[j].0 * x0 + group[j].2);
        }
        for h in chunk {
            let mut acc = *h;
            for j in 0..4 {
                acc += amp[j] * s[j];
            }
            *h = acc;
            for j in 0..4 {
                let (step_s, step_c) = step[j];
                let s_next = s[j] * step_c + c[j] * step_s;
                c[j] = c[j] * step_c - s[j] * step_s;
                s[j] = s_next;
            }
        }
    }
}

/// `heights[i] += amp·sin(k·(i·dx) + phase)`, by the rotation recurrence
/// (s, c) ← (s·C + c·S, c·C − s·S), (S, C) = (sin k·dx, cos k·dx), restarted exactly from
/// `libm::sincos(k·(i₀·dx) + phase)` every [`ANCHOR_SPACING`] samples so rounding drift stays
/// below ~1e-13 of the amplitude.
pub fn add_sine(heights: &mut [f64], dx: f64, k: f64, amp: f64, phase: f64) {
    let (step_s, step_c) = libm::sincos(k * dx);
    for (block, chunk) in heights.chunks_mut(ANCHOR_SPACING).enumerate() {
        let x0 = (block * ANCHOR_SPACING) as f64 * dx;
        let (mut s, mut c) = libm::sincos(k * x0 + phase);
        for h in chunk {
            *h += amp * s;
            let s_next = s * step_c + c * step_s;
            c = c * step_c - s * step_s;
            s = s_next;
        }
    }
}
