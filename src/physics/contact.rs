//! The wheel–rail contact: the Hertz line-contact geometry (docs/model.md §7), the contact
//! filter of the roughness the wheel feels (§5), and the normal contact law (§6).
//!
//! Compression δ = z_w − w_r(x_w) + r_f(x_w) (m, positive = pressed together); F = 0 for δ ≤ 0
//! (loss of contact). The paper's linear Hertzian spring F = k_H δ, or the non-linear Hertz law
//! F = C_H δ^{3/2} with C_H chosen so that dF/dδ = k_H at the static load P.

use core::f64::consts::{PI, TAU};

use rustfft::FftPlanner;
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
    let mut planner = FftPlanner::<f64>::new();
    let forward = planner.plan_fft_forward(m);
    let mut scratch = vec![Complex::new(0.0, 0.0); forward.get_inplace_scratch_len()];
    forward.process_with_scratch(&mut buffer, &mut scratch);
    let dk = TAU / (m as f64 * dx);
    for (j, value) in buffer.iter_mut().enumerate() {
        let jj = j.min(m - j);
        let gain = contact_filter_gain(jj as f64 * dk * a0_m);
        *value *= gain;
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
    let inverse = planner.plan_fft_inverse(mf);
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

#[cfg(test)]
mod tests {
    use super::*;

    /// Profile sampling of the filter tests, m.
    const DX: f64 = 0.5e-3;

    #[test]
    fn hertz_has_the_linear_tangent_at_the_static_load() {
        let p = 100e3;
        let law = ContactLaw::new(ContactKind::Hertz, 1.4e9, p);
        let d0 = law.compression(p);
        assert!((law.force(d0) / p - 1.0).abs() < 1e-12);
        assert!((law.stiffness(d0) / 1.4e9 - 1.0).abs() < 1e-12);
        // Finite-difference tangent (central, h = 1e-9 m: truncation ~ (h/δ₀)² ≈ 1e-8).
        let h = 1e-9;
        let fd = (law.force(d0 + h) - law.force(d0 - h)) / (2.0 * h);
        assert!((fd / 1.4e9 - 1.0).abs() < 1e-5);
        assert_eq!(law.force(-1e-6), 0.0);
        assert_eq!(law.stiffness(0.0), 0.0);
    }

    /// Hertz semi-length, docs/model.md §7: 7.97 mm at 100 kN, 8 mm width, R = 0.46 m, E = 2.1e11,
    /// ν = 0.3. Independent hand value: N = 1.25e7 N/m, E* = 1.1538e11 Pa,
    /// a = √(4·1.25e7·0.46/(π·1.1538e11)) = 7.966 mm. Tolerance ±0.01 mm (the docs/model.md figure is
    /// quoted to 0.01 mm).
    #[test]
    fn hertz_semi_length() {
        let a = hertz_line_contact_semi_length_m(100e3, 8e-3, 0.46, 2.1e11, 0.3);
        assert!((a - 7.97e-3).abs() <= 0.01e-3, "{a}");
        assert_eq!(
            hertz_line_contact_semi_length_m(0.0, 8e-3, 0.46, 2.1e11, 0.3),
            0.0
        );
        assert_eq!(
            hertz_line_contact_semi_length_m(-5.0, 8e-3, 0.46, 2.1e11, 0.3),
            0.0
        );
        assert!(hertz_line_contact_semi_length_m(1e5, 0.0, 0.46, 2.1e11, 0.3).is_nan());
        assert!(hertz_line_contact_semi_length_m(1e5, 8e-3, 0.46, 2.1e11, 1.0).is_nan());
        assert!(hertz_line_contact_semi_length_m(f64::NAN, 8e-3, 0.46, 2.1e11, 0.3).is_nan());
        // a ∝ √F: quadrupling the load doubles a (1e-12 relative: one sqrt rounding each)
        let a4 = hertz_line_contact_semi_length_m(400e3, 8e-3, 0.46, 2.1e11, 0.3);
        assert!((a4 / a - 2.0).abs() < 1e-12);
    }

    /// Gain function against tabulated J₁ (Abramowitz & Stegun table 9.1): J₁(1) = 0.4400505857,
    /// J₁(5) = −0.3275791376; H(1) = 0.8801011714, H(5) = −0.1310316550 (1e-9: table digits).
    #[test]
    fn gain_matches_table() {
        assert_eq!(contact_filter_gain(0.0), 1.0);
        assert!((contact_filter_gain(1.0) - 0.880_101_171_4).abs() < 1e-9);
        assert!((contact_filter_gain(5.0) + 0.131_031_655_0).abs() < 1e-9);
        // series / libm branch continuity at the switch (|z| = 1e-4): the series is exact there
        // to 1e-20, libm j1 to ~1 ulp, so the two agree to 1e-14.
        let z = 1e-4;
        assert!((2.0 * libm::j1(z) / z - contact_filter_gain(z * 0.999_999)).abs() < 1e-14);
    }

    /// Contact filter on a sine of wavelength λ over 6 m: more than 2a₀ = 16 mm from the ends (the
    /// averaging patch reaches a₀ past a point, so the mirror kink at the ends affects only the
    /// first and last a₀) the output equals H(2π a₀/λ)·input within 1 % of |H|·a (brief
    /// tolerance); λ chosen so that H spans 0.99 … −0.13 … 0.06, the sines deliberately not
    /// periodic in the record length. Measured: worst error / (|H| a) 2e-7 (λ = 0.2 m) to 2e-5
    /// (λ = 0.01 m) at 16 mm from the ends, 1e-10 … 6e-8 beyond 0.5 m.
    #[test]
    fn contact_filter_scales_sines() {
        let a0 = hertz_line_contact_semi_length_m(100e3, 8e-3, 0.46, 2.1e11, 0.3);
        let n = 12_001;
        for lambda in [0.2, 0.1, 0.04, 0.02, 0.01, 0.0063] {
            let k = TAU / lambda;
            let amp = 1e-6;
            let p = Profile {
                x0_m: 0.0,
                dx_m: DX,
                heights_m: (0..n)
                    .map(|i| amp * (k * i as f64 * DX + 0.3).sin())
                    .collect(),
            };
            let f = contact_filter(&p, a0);
            let h = contact_filter_gain(k * a0);
            let mut worst: f64 = 0.0;
            for i in 32..n - 32 {
                let expect = h * p.heights_m[i];
                worst = worst.max((f.heights_m[i] - expect).abs());
            }
            println!(
                "λ={lambda}: H={h:.4}, worst error / (|H| a) = {:.2e}",
                worst / (h.abs() * amp)
            );
            assert!(
                worst <= 0.01 * h.abs() * amp,
                "λ={lambda}: H={h}, worst {worst:e}"
            );
        }
    }

    /// A constant (plus nothing else) passes unchanged: H(0) = 1 exactly and the even extension has
    /// no jump; tolerance 1e-12 relative (FFT rounding of length 2(N−1)).
    #[test]
    fn contact_filter_passes_constant() {
        let p = Profile {
            x0_m: 3.0,
            dx_m: DX,
            heights_m: vec![25e-6; 5000],
        };
        let f = contact_filter(&p, 8e-3);
        assert_eq!(f.len(), p.len());
        assert_eq!(f.x0_m, 3.0);
        for &h in &f.heights_m {
            assert!((h / 25e-6 - 1.0).abs() < 1e-12);
        }
        // degenerate inputs: no panic
        let one = Profile {
            x0_m: 0.0,
            dx_m: DX,
            heights_m: vec![1.0],
        };
        assert_eq!(contact_filter(&one, 8e-3), one);
        assert!(
            contact_filter(&p, f64::NAN)
                .heights_m
                .iter()
                .all(|h| h.is_nan())
        );
        assert_eq!(contact_filter(&p, 0.0), p);
    }

    #[test]
    fn upsampled_filter_agrees_on_the_coarse_grid_and_interpolates_sines() {
        // A 3.5 mm sine (7 samples per wavelength at 0.5 mm) filtered and upsampled ×4: the
        // coarse-grid samples equal the plain filter's (1e-12 of the amplitude: rounding), and
        // every fine sample 5 cm or more from the ends equals the filtered sine H·a·sin(kx).
        let (dx, n) = (0.5e-3, 4001);
        let (k, a, a0) = (TAU / 3.5e-3, 1e-6, 2e-3);
        let heights: Vec<f64> = (0..n).map(|i| a * (k * i as f64 * dx).sin()).collect();
        let p = Profile::new(0.0, dx, heights).expect("profile");
        let coarse = contact_filter(&p, a0);
        let fine = contact_filter_upsampled(&p, a0, 4);
        assert_eq!(fine.len(), 4 * (n - 1) + 1);
        for i in 0..n {
            assert!((fine.heights_m[4 * i] - coarse.heights_m[i]).abs() < 1e-12 * a);
        }
        let g = contact_filter_gain(k * a0);
        let mut worst = 0.0f64;
        for i in 400..fine.len() - 400 {
            let x = fine.x_at(i);
            worst = worst.max((fine.heights_m[i] - g * a * (k * x).sin()).abs());
        }
        // The slope kinks of the mirrored extension at the ends ring slowly in the trigonometric
        // interpolant; 5 cm in, they are below 1e-3 of the amplitude (measured in the message).
        assert!(worst < 1e-3 * a, "worst {}", worst / a);
    }
}
