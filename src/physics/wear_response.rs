//! The wear response of a tangential contact model to a harmonic normal load (docs/model.md
//! §7.5): the diagnostic that tells the quasi-steady and the non-steady model apart at
//! corrugation wavelengths, in the form the rolling-contact literature uses (amplitude and
//! phase of the wear fluctuation per unit load fluctuation).
//!
//! A wheel rolls over a smooth rail at speed V under F(x) = F₀(1 + ε sin kx), k = 2π/λ (x the
//! contact centre's position, forward positive). Its wear Δz(x) is fitted by least squares with
//! m + A cos kx + B sin kx over a whole number of wavelengths (≥ 0.3 m) well inside the run, and
//! reported as Δz(x) ≈ m (1 + T ε sin(kx + φ)):
//! gain T = √(A² + B²)/(m ε), phase φ = atan2(A, B). φ > 0: the wear maximum lies φ/k behind
//! (at smaller x than) the load maximum, i.e. the wear lags the load in the rolling direction.

use std::f64::consts::{PI, TAU};

use nalgebra::{Matrix3, Vector3};

use super::passage::wheel_wear;
use super::wear::{RailSamples, TangentialModel, WearParams, WheelPassage};

/// The fitted response at one wavelength.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct HarmonicWearResponse {
    /// Wavelength λ, m.
    pub wavelength_m: f64,
    /// Mean wear per passage m, m.
    pub mean_wear_m: f64,
    /// Gain T: relative wear fluctuation per relative load fluctuation (dimensionless).
    pub gain: f64,
    /// Phase φ, degrees (positive: the wear maximum lags the load maximum).
    pub phase_deg: f64,
}

/// Relative load fluctuation ε of [`harmonic_wear_response`] (small: the linear response).
pub const LOAD_FLUCTUATION: f64 = 0.05;

/// Sample spacing of the rail in the diagnostic, m (the job's profile spacing).
const DX_M: f64 = 0.5e-3;

/// The wear response of `model` with `wear`'s contact parameters at speed `speed_m_s`, wheel
/// radius `radius_m`, mean load `mean_load_n` (N) and wavelength `wavelength_m` (m), for
/// ε = [`LOAD_FLUCTUATION`].
pub fn harmonic_wear_response(
    wear: &WearParams,
    model: TangentialModel,
    speed_m_s: f64,
    radius_m: f64,
    mean_load_n: f64,
    wavelength_m: f64,
) -> HarmonicWearResponse {
    harmonic_wear_response_at(
        wear,
        model,
        &HarmonicLoad {
            speed_m_s,
            radius_m,
            mean_load_n,
            wavelength_m,
            load_fluctuation: LOAD_FLUCTUATION,
        },
    )
}

/// The harmonic load of [`harmonic_wear_response_at`]: F(x) = F₀(1 + ε sin kx) on a wheel of
/// radius R at speed V. Units in the names.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct HarmonicLoad {
    /// Rolling speed V, m/s.
    pub speed_m_s: f64,
    /// Wheel radius R, m.
    pub radius_m: f64,
    /// Mean load F₀, N.
    pub mean_load_n: f64,
    /// Wavelength λ = 2π/k, m.
    pub wavelength_m: f64,
    /// Relative load fluctuation ε (dimensionless; the tests use 0.002 to 0.05).
    pub load_fluctuation: f64,
}

impl HarmonicLoad {
    /// The case the convergence and 3D comparisons of docs/model.md §7.5–7.6 are measured on
    /// (the and the independent transient check's): 75 kN on a 0.46 m wheel at
    /// 22.2 m/s, at `wavelength_m` (m) and relative fluctuation `load_fluctuation`.
    pub fn documented_case(wavelength_m: f64, load_fluctuation: f64) -> Self {
        Self {
            speed_m_s: 22.2,
            radius_m: 0.46,
            mean_load_n: 75e3,
            wavelength_m,
            load_fluctuation,
        }
    }
}

/// The wear response of `model` to the harmonic `load` (see the module docs).
pub fn harmonic_wear_response_at(
    wear: &WearParams,
    model: TangentialModel,
    load: &HarmonicLoad,
) -> HarmonicWearResponse {
    let HarmonicLoad {
        speed_m_s,
        radius_m,
        mean_load_n,
        wavelength_m,
        load_fluctuation: eps,
    } = *load;
    let params = WearParams {
        tangential: model,
        ..*wear
    };
    let k = TAU / wavelength_m;
    let waves = (0.3 / wavelength_m).ceil().max(4.0);
    let fit_len = waves * wavelength_m;
    // Lead-in of 0.1 m before the fitted window (many contact lengths: the start transient
    // has died out) and 0.05 m after it.
    let x0 = 0.1;
    let count = (fit_len / DX_M).floor() as usize + 1;
    let step = 0.125e-3;
    let start = 0.0;
    let end = x0 + fit_len + 0.05;
    let n_force = (end / step).ceil() as usize + 1;
    let force: Vec<f64> = (0..n_force)
        .map(|n| mean_load_n * (1.0 + eps * (k * (start + n as f64 * step)).sin()))
        .collect();
    let dz = wheel_wear(
        &params,
        &WheelPassage {
            force_n: &force,
            start_m: start,
            step_m: step,
            speed_m_s,
            radius_m,
        },
        RailSamples {
            x0_m: x0,
            dx_m: DX_M,
            count,
        },
    );
    // Least squares m + A cos kx + B sin kx over samples covering a whole number of waves
    // (the last sample, one wavelength after the first of its phase, is left out).
    let used = count - 1;
    let mut ata = Matrix3::<f64>::zeros();
    let mut atb = Vector3::<f64>::zeros();
    for (i, &d) in dz.iter().enumerate().take(used) {
        let x = x0 + i as f64 * DX_M;
        let row = Vector3::new(1.0, (k * x).cos(), (k * x).sin());
        atb += row * d;
        ata += row * row.transpose();
    }
    let fit = ata
        .lu()
        .solve(&atb)
        .unwrap_or_else(|| Vector3::repeat(f64::NAN));
    let (m, a, b) = (fit[0], fit[1], fit[2]);
    HarmonicWearResponse {
        wavelength_m,
        mean_wear_m: m,
        gain: (a * a + b * b).sqrt() / (m * eps),
        phase_deg: a.atan2(b) * 180.0 / PI,
    }
}

/// The long-wavelength limit of the gain of Carter's model, d ln W / d ln F with
/// W ∝ N(1 − (c/a)²): with β = ξ_c R/(μa) (a ∝ √F), T = 1 − (1 − β)/(2 − β) in partial slip
/// (β < 1) and 1 in full slip. 0.553 at 100 kN with the default parameters.
pub fn steady_gain(wear: &WearParams, radius_m: f64, mean_load_n: f64) -> f64 {
    let a = wear.contact(mean_load_n, radius_m).semi_length_m;
    let beta = wear.creepage * radius_m / (wear.friction * a);
    if beta >= 1.0 {
        1.0
    } else {
        1.0 - (1.0 - beta) / (2.0 - beta)
    }
}
