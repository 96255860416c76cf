//! The wheel–rail contact: the Hertz line-contact geometry (docs/model.md §7), the contact
//! filter of the roughness the wheel feels (§5), and the normal contact law (§6).
//!
//! Compression δ = z_w − w_r(x_w) + r_f(x_w) (m, positive = pressed together); F = 0 for δ ≤ 0
//! (loss of contact). The paper's linear Hertzian spring F = k_H δ, or the non-linear Hertz law
//! F = C_H δ^{3/2} with C_H chosen so that dF/dδ = k_H at the static load P.

use core::f64::consts::{PI, TAU};

use rustfft::num_complex::Complex;
use serde::{Deserialize, Serialize};

use super::profile::Profile;

/// Which contact law.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, Serialize, Deserialize, Default)]
#[serde(rename_all = "snake_case")]
pub enum ContactKind {
    /// F = k_H δ (the paper's linearised Hertzian spring).
    #[default]
    Linear,
    /// F = C_H δ^{3/2}, tangent stiffness k_H at the static load.
    Hertz,
}

/// The paper's contact stiffness k_H, N/m.
pub const PAPER_CONTACT_STIFFNESS_N_PER_M: f64 = 1.4e9;

/// A contact law ready to evaluate.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum ContactLaw {
    /// F = k δ.
    Linear {
        /// k_H, N/m.
        stiffness_n_per_m: f64,
    },
    /// F = C δ^{3/2}.
    Hertz {
        /// C_H, N/m^{3/2}.
        coefficient: f64,
    },
}

impl ContactLaw {
    /// The law of `kind` with tangent stiffness `k_h` at static load `p`:
    /// Hertz: δ₀ = 3P/(2k_H), C_H = P/δ₀^{3/2}.
    pub fn new(kind: ContactKind, k_h: f64, static_load_n: f64) -> Self {
        match kind {
            ContactKind::Linear => ContactLaw::Linear {
                stiffness_n_per_m: k_h,
            },
            ContactKind::Hertz => {
                let d0 = 1.5 * static_load_n / k_h;
                ContactLaw::Hertz {
                    coefficient: static_load_n / d0.powf(1.5),
                }
            }
        }
    }

    /// Force F(δ), N (0 for δ ≤ 0).
    pub fn force(&self, delta_m: f64) -> f64 {
        if delta_m <= 0.0 {
            return 0.0;
        }
        match *self {
            ContactLaw::Linear { stiffness_n_per_m } => stiffness_n_per_m * delta_m,
            ContactLaw::Hertz { coefficient } => coefficient * delta_m * delta_m.sqrt(),
        }
    }

    /// Tangent stiffness dF/dδ, N/m (0 for δ ≤ 0).
    pub fn stiffness(&self, delta_m: f64) -> f64 {
        if delta_m <= 0.0 {
            return 0.0;
        }
        match *self {
            ContactLaw::Linear { stiffness_n_per_m } => stiffness_n_per_m,
            ContactLaw::Hertz { coefficient } => 1.5 * coefficient * delta_m.sqrt(),
        }
    }

    /// Compression at force F ≥ 0, m (inverse of [`ContactLaw::force`]).
    pub fn compression(&self, force_n: f64) -> f64 {
        if force_n <= 0.0 {
            return 0.0;
        }
        match *self {
            ContactLaw::Linear { stiffness_n_per_m } => force_n / stiffness_n_per_m,
            ContactLaw::Hertz { coefficient } => (force_n / coefficient).powf(2.0 / 3.0),
        }
    }
}

/// Contact filter transfer function H(z) = 2 J₁(z)/z with z = k·a₀ (k in rad/m); H(0) = 1.
/// For |z| < 1e-4 the series 1 − z²/8 + z⁴/192 is used (error < 1e-20).
pub fn contact_filter_gain(z: f64) -> f64 {
    if z.abs() < 1e-4 {
        let z2 = z * z;
        1.0 - z2 / 8.0 + z2 * z2 / 192.0
    } else {
        2.0 * libm::j1(z) / z
    }
}

/// Contact filter (docs/model.md §5 **choice**): the roughness the wheel feels, averaged over the
/// contact patch with the elliptical Hertz pressure of semi-length a₀ (m):
///
/// r_f(x) = ∫ r(x + ξ) √(1 − ξ²/a₀²) dξ / (π a₀/2), |ξ| ≤ a₀,
///
/// i.e. in wavenumber H(k) = 2 J₁(k a₀)/(k a₀) (k in rad/m, H(0) = 1, so a constant passes
/// unchanged).
///
/// Implementation: the N samples are extended evenly to the 2(N−1)-periodic sequence
/// r_0 … r_{N−1}, r_{N−2} … r_1 (mirror about both end samples), which is continuous at the
/// ends, so the FFT's implied periodicity introduces no jump (wrap-around discontinuity) — only a
/// slope kink at the ends whose effect is confined to within a₀ of them (measured on sines:
/// < 0.1 % of |H|·amplitude from a₀ on, < 1e-4 from 1.5 a₀ on). The extension is
/// transformed with rustfft, bin j (wavenumber k_j = 2π min(j, M−j)/(M dx), M = 2(N−1)) multiplied by
/// H(k_j a₀), transformed back and the first N samples kept. Because the extension and H are even,
/// the result is real to rounding. Within a₀ of the ends the result is the average of the
/// mirrored profile, not of the (unknown) rail beyond the ends.
///
/// Profiles with fewer than 2 samples, and a₀ = 0, are returned unchanged; H is even in a₀, so a
/// negative a₀ acts like |a₀|. A non-finite a₀ or a profile whose dx is not finite and positive
/// gives NaN heights (no panic).
pub fn contact_filter(profile: &Profile, a0_m: f64) -> Profile {
    contact_filter_upsampled(profile, a0_m, 1)
}

/// H(k_j a₀) at bins j = 0 … m/2 of an m-point transform of spacing `dx` (m): made once per
/// process for each (m, dx, a₀) (a job's every iteration filters profiles of one length with
/// its trains' few a₀; the Bessel function per bin was 4 % of a study's time).
fn filter_gains(m: usize, dx: f64, a0_m: f64) -> std::sync::Arc<Vec<f64>> {
    use std::sync::{Arc, OnceLock};
    type Key = (usize, u64, u64);
    static CACHE: OnceLock<quick_cache::sync::Cache<Key, Arc<Vec<f64>>>> = OnceLock::new();
    // One entry is ≈ 0.5 MB for a 30 m rail.
    let cache = CACHE.get_or_init(|| quick_cache::sync::Cache::new(16));
    let build = || -> Result<_, std::convert::Infallible> {
        let dk = TAU / (m as f64 * dx);
        Ok(Arc::new(
            (0..=m / 2)
                .map(|jj| contact_filter_gain(jj as f64 * dk * a0_m))
                .collect(),
        ))
    };
    match cache.get_or_insert_with(&(m, dx.to_bits(), a0_m.to_bits()), build) {
        Ok(g) => g,
        Err(never) => match never {},
    }
}

/// [`contact_filter`] returning the filtered profile on a grid `factor` times finer
/// (dx/factor), by band-limited (spectral, zero-padding) interpolation of the mirrored
/// extension. The samples at the original positions equal those of [`contact_filter`] (to
/// rounding); the ones between are the exact trigonometric interpolant, so a moving wheel that
/// reads the profile by linear interpolation on the fine grid sees sines down to 3.15 mm with
/// a loss below 0.07 dB (midpoint of a 0.125 mm interval) instead of the 1.1 dB of linear
/// interpolation between 0.5 mm samples. `factor` = 0 is treated as 1.
pub fn contact_filter_upsampled(profile: &Profile, a0_m: f64, factor: usize) -> Profile {
    let factor = factor.max(1);
    let n = profile.len();
    let dx = profile.dx_m;
    if !a0_m.is_finite() || !dx.is_finite() || dx <= 0.0 {
        return Profile {
            heights_m: vec![f64::NAN; n],
            ..profile.clone()
        };
    }
    if n < 2 || (a0_m == 0.0 && factor == 1) {
        return profile.clone();
    }
    let m = 2 * (n - 1);
    let mut buffer: Vec<Complex<f64>> = Vec::with_capacity(m);
    buffer.extend(profile.heights_m.iter().map(|&h| Complex::new(h, 0.0)));
    buffer.extend(
        profile.heights_m[1..n - 1]
            .iter()
            .rev()
            .map(|&h| Complex::new(h, 0.0)),
    );
    let forward = super::fft::forward(m);
    let mut scratch = vec![Complex::new(0.0, 0.0); forward.get_inplace_scratch_len()];
    forward.process_with_scratch(&mut buffer, &mut scratch);
    let gains = filter_gains(m, dx, a0_m);
    for (j, value) in buffer.iter_mut().enumerate() {
        *value *= gains[j.min(m - j)];
    }
    let mf = m * factor;
    let mut fine = if factor == 1 {
        buffer
    } else {
        // Zero-pad: bins 0..m/2 stay at the front, m/2+1..m go to the end; the Nyquist bin
        // (m is even) is split between +m/2 and −m/2 so that the result stays real.
        let mut fine = vec![Complex::new(0.0, 0.0); mf];
        let half = m / 2;
        fine[..half].copy_from_slice(&buffer[..half]);
        fine[mf - half + 1..].copy_from_slice(&buffer[half + 1..]);
        fine[half] = buffer[half] * 0.5;
        fine[mf - half] = buffer[half] * 0.5;
        fine
    };
    let inverse = super::fft::inverse(mf);
    let mut scratch = vec![Complex::new(0.0, 0.0); inverse.get_inplace_scratch_len()];
    inverse.process_with_scratch(&mut fine, &mut scratch);
    let scale = 1.0 / m as f64;
    let count = (n - 1) * factor + 1;
    Profile {
        x0_m: profile.x0_m,
        dx_m: dx / factor as f64,
        heights_m: fine[..count].iter().map(|c| c.re * scale).collect(),
    }
}

/// Hertz line-contact semi-length (docs/model.md §7), m:
///
/// a = √(4 N R / (π E*)), N = F / w (load per unit width, N/m), E* = E / (2 (1 − ν²)),
///
/// with `load_n` F (N), `contact_width_m` w = 2b (m), `wheel_radius_m` R (m),
/// `youngs_modulus_pa` E (Pa, both bodies), `poisson` ν. Example: F = 100 kN, w = 8 mm,
/// R = 0.46 m, E = 2.1e11 Pa, ν = 0.3 → a = 7.97 mm.
///
/// A load F ≤ 0 (loss of contact) gives 0. Non-finite arguments, w ≤ 0, R ≤ 0, E ≤ 0 or ν outside
/// (−1, 0.5] give NaN.
pub fn hertz_line_contact_semi_length_m(
    load_n: f64,
    contact_width_m: f64,
    wheel_radius_m: f64,
    youngs_modulus_pa: f64,
    poisson: f64,
) -> f64 {
    let finite = [
        load_n,
        contact_width_m,
        wheel_radius_m,
        youngs_modulus_pa,
        poisson,
    ]
    .iter()
    .all(|v| v.is_finite());
    if !finite
        || contact_width_m <= 0.0
        || wheel_radius_m <= 0.0
        || youngs_modulus_pa <= 0.0
        || poisson <= -1.0
        || poisson > 0.5
    {
        return f64::NAN;
    }
    if load_n <= 0.0 {
        return 0.0;
    }
    let n_per_m = load_n / contact_width_m;
    let e_star = youngs_modulus_pa / (2.0 * (1.0 - poisson * poisson));
    (4.0 * n_per_m * wheel_radius_m / (PI * e_star)).sqrt()
}
