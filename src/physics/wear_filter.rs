//! The 3D non-steady contact as a linear filter of the load history (docs/model.md §7.7,
//! `TangentialModel::Linear3d`): Carter's quasi-steady wear of the passage plus the difference
//! between the 3D march's and Carter's linear response to load fluctuations, applied by FFT.
//!
//! **Why linear.** At the load fluctuations a passage has (0.07–0.7 % rms per band) the wear
//! response of the converged march is linear in the fluctuation (docs/model.md §7.6: the 2D
//! response at 0.2, 1 and 5 % agrees within 1 %), so the non-steady wear of a passage is its
//! quasi-steady wear plus a linear filter of δF/F̄ — the Knothe/Gross-Thebing route, in the
//! space domain.
//!
//! **The route.** With H_m(k) = T_m(k)·e^{iφ_m(k)} model m's complex wear response (the
//! diagnostic's gain and phase, `physics::wear_response`: a component ε sin kx of the relative
//! load gives m̄·ε·T sin(kx + φ)), the wear of a passage is
//!
//! Δz(x) = r · {Δz_Carter(x) + m̄ · F⁻¹[(H_3D(k) − H_Carter(k)) · F[δF/F̄](k)](x)},
//!
//! m̄ the mean of Δz_Carter over the samples and F̄ the mean force over the passage, all times
//! the steady ratio r = W̄_3D/W̄_Carter of the two marches under the identification load
//! ([`WearTransfer::steady_ratio`]). So the mean wear is the 3D patch's (≈ 1.4 × Carter's at the
//! freight load: the elliptic pressure across the width slips more of the patch than Carter's
//! strip does) and the fluctuation is the 3D march's at every tabulated wavelength, to first
//! order in δF/F̄: the wear of the 3D time-domain march, at the cost of a Carter pass
//! (docs/model.md §7.7 says what r does to the wear coefficient, the calibration and the days).
//!
//! **The table.** H_3D and H_Carter are identified at [`TABLE_WAVELENGTHS`] wavelengths at once,
//! by one march under a multi-sine load (Schroeder phases, rms [`IDENTIFICATION_RMS`]) and a
//! least-squares fit of every component: a march under 3.5 % rms moves the stick/slip boundary
//! by many elements, so each component's response is that of the converged scheme (the other
//! components dither the boundary), while each component alone is only 1.2 %. Cached per
//! contact (wear parameters, wheel radius, mean load in 1 % bins); H − H_Carter is interpolated
//! in log λ, held beyond the longest tabulated wavelength and tapered to zero below the
//! shortest (where the contact filter leaves no wear fluctuation).

use std::f64::consts::{PI, TAU};
use std::sync::{Arc, OnceLock};

use nalgebra::{DMatrix, DVector};
use rustfft::num_complex::Complex;

use super::kalker3d::kalker3d_wheel_wear;
use super::wear::{RailSamples, WearParams, WheelPassage, quasi_steady_wheel_wear};

/// Wavelengths of the table: 27, one-sixth of an octave apart (10^(−j/20) m, j = 16 … 42:
/// 158 mm down to 7.9 mm), so every one-third-octave band centre 10^(−n/10) of the growth
/// spectra (docs/model.md §5.1) and the geometric middle between two centres is a table point.
/// **Choice** (2026-12-25; before: 16 log-spaced from 8 to 160 mm, a factor 1.22 apart): the
/// correction H_3D − H_Carter turns fast with λ near the contact length (Carter's phase moves
/// by ≈ 50° between 16 and 20 mm), and interpolating it across a factor 1.22 put the filter
/// 7.7 % above the 3D march at 16 mm; at the band centres the table is now exact, and between
/// them the factor is 1.12.
pub const TABLE_WAVELENGTHS: usize = 27;
const FIRST_TABLE_EXPONENT: i32 = 16;

/// Element along the rail of the identification's 3D march, m.
pub const IDENTIFICATION_ELEMENT_M: f64 = 0.25e-3;

/// Rms relative load fluctuation of the identification march.
pub const IDENTIFICATION_RMS: f64 = 0.035;

/// One contact's identified responses.
#[derive(Clone, Debug, PartialEq, serde::Serialize, serde::Deserialize)]
pub struct WearTransfer {
    /// Wavelengths, m, shortest first.
    pub wavelengths_m: Vec<f64>,
    /// H_3D at each wavelength (gain·e^{iφ}).
    #[serde(with = "complex_pairs")]
    pub kalker3d: Vec<Complex<f64>>,
    /// H_Carter at each wavelength.
    #[serde(with = "complex_pairs")]
    pub quasi_steady: Vec<Complex<f64>>,
    /// The 3D march's mean wear over Carter's under the same load history, W̄_3D/W̄_Carter
    /// (dimensionless; ≈ 1.4 at the freight load with the default parameters).
    pub steady_ratio: f64,
}

impl WearTransfer {
    /// H_3D − H_Carter at wavenumber `k` (rad/m): interpolated in log λ, held beyond the
    /// longest wavelength, tapered (cos²) to zero over the octave below the shortest; 0 at
    /// k = 0.
    pub fn correction(&self, k: f64) -> Complex<f64> {
        if k <= 0.0 {
            return Complex::new(0.0, 0.0);
        }
        let l = TAU / k;
        let n = self.wavelengths_m.len();
        let d = |i: usize| self.kalker3d[i] - self.quasi_steady[i];
        if l >= self.wavelengths_m[n - 1] {
            return d(n - 1);
        }
        if l <= self.wavelengths_m[0] {
            let t = (self.wavelengths_m[0] / l).log2();
            if t >= 1.0 {
                return Complex::new(0.0, 0.0);
            }
            let w = (0.5 * PI * t).cos().powi(2);
            return d(0) * w;
        }
        let i = self
            .wavelengths_m
            .windows(2)
            .position(|p| l >= p[0] && l < p[1])
            .unwrap_or(n - 2);
        let (l0, l1) = (self.wavelengths_m[i], self.wavelengths_m[i + 1]);
        let t = (l / l0).ln() / (l1 / l0).ln();
        d(i) * (1.0 - t) + d(i + 1) * t
    }
}

/// The wavelengths of the table, m, shortest first: 10^(−j/20) for j = 42 down to 16
/// ([`TABLE_WAVELENGTHS`]), evaluated with the portable `libm::pow`.
pub fn table_wavelengths_m() -> Vec<f64> {
    (0..TABLE_WAVELENGTHS as i32)
        .rev()
        .map(|i| libm::pow(10.0, -f64::from(FIRST_TABLE_EXPONENT + i) / 20.0))
        .collect()
}

/// Length of the identification's fit window in longest tabulated wavelengths. **Choice**:
/// 8 (1.27 m). The two longest table wavelengths, a factor 1.12 apart, then beat about once
/// over the window, as the 16-point table's did over 4; with 27 components over 4 the 63 mm
/// and 40 mm responses came out 2 % and 4 % lower than over 8 (75 kN, 0.46 m).
pub const FIT_LONGEST_WAVELENGTHS: f64 = 8.0;

/// Sample spacing of the identification, m (the job's profile spacing).
const DX_M: f64 = 0.5e-3;

/// Identifies the complex wear response of the route `wear_of` at `wavelengths` (m) for
/// mean load `mean_load_n` (N) on a wheel of radius `radius_m` (m): one march under
/// F₀(1 + Σ ε sin(k_i x + θ_i)), θ_i Schroeder phases, Σ rms [`IDENTIFICATION_RMS`], and a
/// least-squares fit of m + Σ (a_i cos k_i x + b_i sin k_i x) over [`FIT_LONGEST_WAVELENGTHS`] of the longest
/// wavelengths after a 0.1 m lead-in; H_i = (b_i + i a_i)/(m ε)·e^{−iθ_i}. Returns the mean
/// wear m (m) and the H_i.
pub fn identify_response(
    wear_of: &dyn Fn(&WheelPassage<'_>, RailSamples) -> Vec<f64>,
    radius_m: f64,
    mean_load_n: f64,
    wavelengths: &[f64],
) -> (f64, Vec<Complex<f64>>) {
    let n = wavelengths.len();
    let eps = IDENTIFICATION_RMS * (2.0 / n as f64).sqrt();
    let theta: Vec<f64> = (0..n)
        .map(|i| -PI * (i * (i + 1)) as f64 / n as f64)
        .collect();
    let longest = wavelengths.iter().copied().fold(0.0, f64::max);
    let fit_len = FIT_LONGEST_WAVELENGTHS * longest;
    let x0 = 0.1;
    let count = (fit_len / DX_M).floor() as usize + 1;
    let step = 0.125e-3;
    let end = x0 + fit_len + 0.05;
    let n_force = (end / step).ceil() as usize + 1;
    let force: Vec<f64> = (0..n_force)
        .map(|j| {
            let x = j as f64 * step;
            let s: f64 = wavelengths
                .iter()
                .zip(&theta)
                .map(|(&l, &t)| (TAU / l * x + t).sin())
                .sum();
            mean_load_n * (1.0 + eps * s)
        })
        .collect();
    let dz = wear_of(
        &WheelPassage {
            force_n: &force,
            start_m: 0.0,
            step_m: step,
            speed_m_s: 30.0,
            radius_m,
        },
        RailSamples {
            x0_m: x0,
            dx_m: DX_M,
            count,
        },
    );
    let cols = 1 + 2 * n;
    let design = DMatrix::from_fn(count, cols, |r, c| {
        let x = x0 + r as f64 * DX_M;
        if c == 0 {
            1.0
        } else {
            let k = TAU / wavelengths[(c - 1) / 2];
            if (c - 1) % 2 == 0 {
                (k * x).cos()
            } else {
                (k * x).sin()
            }
        }
    });
    let rhs = DVector::from_column_slice(&dz);
    let normal = design.transpose() * &design;
    let fit = normal
        .lu()
        .solve(&(design.transpose() * rhs))
        .unwrap_or_else(|| DVector::repeat(cols, f64::NAN));
    let m = fit[0];
    let responses = (0..n)
        .map(|i| {
            let (a, b) = (fit[1 + 2 * i], fit[2 + 2 * i]);
            Complex::new(b, a) / (m * eps) * Complex::from_polar(1.0, -theta[i])
        })
        .collect();
    (m, responses)
}

/// Complex numbers as `[re, im]` pairs in JSON (f64 round-trips exactly).
mod complex_pairs {
    use rustfft::num_complex::Complex;
    use serde::{Deserialize, Deserializer, Serialize, Serializer};

    pub fn serialize<S: Serializer>(v: &[Complex<f64>], s: S) -> Result<S::Ok, S::Error> {
        v.iter()
            .map(|c| [c.re, c.im])
            .collect::<Vec<_>>()
            .serialize(s)
    }

    pub fn deserialize<'de, D: Deserializer<'de>>(d: D) -> Result<Vec<Complex<f64>>, D::Error> {
        Ok(Vec::<[f64; 2]>::deserialize(d)?
            .into_iter()
            .map(|[re, im]| Complex::new(re, im))
            .collect())
    }
}

/// The contact a table belongs to: the bits of every wear parameter the responses depend on,
/// the wheel radius and the mean load's 1 % bin.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
struct Key {
    params: [u64; 6],
    shape: (usize, usize, bool, u8),
    radius: u64,
    load_bin: i64,
}

impl Key {
    fn of(wear: &WearParams, radius_m: f64, load_bin: i64) -> Self {
        Key {
            params: [
                wear.creepage.to_bits(),
                wear.friction.to_bits(),
                wear.contact_width_m.to_bits(),
                wear.youngs_modulus_pa.to_bits(),
                wear.poisson.to_bits(),
                wear.quadrature_step_m.to_bits(),
            ],
            shape: (
                wear.lateral_elements,
                0,
                wear.staggered_rows,
                wear.width_pressure as u8,
            ),
            radius: radius_m.to_bits(),
            load_bin,
        }
    }
}

/// The 1 % load bin of a mean load `mean_load_n` (N): round(ln F / ln 1.01).
pub fn load_bin(mean_load_n: f64) -> i64 {
    (mean_load_n.max(1.0).ln() / 1.01_f64.ln()).round() as i64
}

/// One entry of the committed tables: a wheel radius (m), a load bin ([`load_bin`]) and its
/// table.
#[derive(Clone, Debug, PartialEq, serde::Serialize, serde::Deserialize)]
pub struct CommittedTransfer {
    /// Wheel radius, m.
    pub radius_m: f64,
    /// The mean load's 1 % bin.
    pub load_bin: i64,
    /// The identified table.
    pub table: WearTransfer,
}

/// The tables of the default wear parameters for the three trains' wheels at the bins of
/// their static loads and one bin either side, identified by
/// `cargo run --release --example wear_transfer_table` and committed, so that a process
/// running default jobs does not spend the identification (≈ 3 s a contact) first. The test
/// `kalker3d::the_committed_transfer_tables_are_current` identifies them again and compares
/// every bit.
const COMMITTED_JSON: &str = include_str!("wear_transfer_default.json");

/// The committed tables ([`COMMITTED_JSON`]); empty if the file does not parse.
pub fn committed_transfers() -> &'static [CommittedTransfer] {
    static TABLES: OnceLock<Vec<CommittedTransfer>> = OnceLock::new();
    TABLES.get_or_init(|| serde_json::from_str(COMMITTED_JSON).unwrap_or_default())
}

fn cache() -> &'static quick_cache::sync::Cache<Key, Arc<WearTransfer>> {
    static CACHE: OnceLock<quick_cache::sync::Cache<Key, Arc<WearTransfer>>> = OnceLock::new();
    CACHE.get_or_init(|| quick_cache::sync::Cache::new(256))
}

/// The table for `wear` on a wheel of radius `radius_m` at mean load `mean_load_n`, built once
/// per contact and 1 % load bin (the bin's centre load is the one identified), shared by
/// every passage, train and job of the process.
pub fn wear_transfer(wear: &WearParams, radius_m: f64, mean_load_n: f64) -> Arc<WearTransfer> {
    let load_bin = load_bin(mean_load_n);
    let key = Key::of(wear, radius_m, load_bin);
    let build = || -> Result<Arc<WearTransfer>, std::convert::Infallible> {
        if key == Key::of(&WearParams::default(), radius_m, load_bin)
            && let Some(c) = committed_transfers()
                .iter()
                .find(|c| c.radius_m.to_bits() == radius_m.to_bits() && c.load_bin == load_bin)
        {
            return Ok(Arc::new(c.table.clone()));
        }
        Ok(Arc::new(identify_transfer(wear, radius_m, load_bin)))
    };
    match cache().get_or_insert_with(&key, build) {
        Ok(t) => t,
        Err(never) => match never {},
    }
}

/// Identifies the table of `wear` on a wheel of radius `radius_m` (m) at the centre load of
/// `load_bin` (N; [`load_bin`]): the 3D and the Carter march under the same multi-sine load.
pub fn identify_transfer(wear: &WearParams, radius_m: f64, load_bin: i64) -> WearTransfer {
    let load = 1.01_f64.powi(load_bin as i32);
    let wavelengths = table_wavelengths_m();
    // The 3D march at 0.25 mm (**choice**: with the row stagger and the multi-sine load
    // the response is converged there, docs/model.md §7.7; 0.125 mm costs eight times).
    let marched = WearParams {
        non_steady_element_m: IDENTIFICATION_ELEMENT_M,
        non_steady_offsets: 1,
        ..*wear
    };
    let (mean_3d, kalker3d) = identify_response(
        &|p, s| kalker3d_wheel_wear(&marched, p, s),
        radius_m,
        load,
        &wavelengths,
    );
    let (mean_carter, quasi_steady) = identify_response(
        &|p, s| quasi_steady_wheel_wear(wear, p, s),
        radius_m,
        load,
        &wavelengths,
    );
    WearTransfer {
        wavelengths_m: wavelengths,
        kalker3d,
        quasi_steady,
        steady_ratio: mean_3d / mean_carter,
    }
}

/// Wear depth Δz (m) at `samples` from one wheel's `passage` with the linear 3D route (see
/// the module docs): the same inputs and output as the other routes of
/// `physics::passage::wheel_wear`.
pub fn linear_3d_wheel_wear(
    wear: &WearParams,
    passage: &WheelPassage<'_>,
    samples: RailSamples,
) -> Vec<f64> {
    let mut dz = quasi_steady_wheel_wear(wear, passage, samples);
    let force = passage.force_n;
    if force.len() < 4 || samples.count == 0 {
        return dz;
    }
    let mean_f = force.iter().sum::<f64>() / force.len() as f64;
    let mean_dz = dz.iter().sum::<f64>() / dz.len() as f64;
    let positive = |v: f64| v.is_finite() && v > 0.0;
    if !positive(mean_f) || !positive(mean_dz) {
        return dz;
    }
    let table = wear_transfer(wear, passage.radius_m, mean_f);
    // δF/F̄ on the force grid, padded to a power of two at least twice its length (no wrap).
    let len = (2 * force.len()).next_power_of_two();
    let mut spectrum: Vec<Complex<f64>> = force
        .iter()
        .map(|&f| Complex::new(f / mean_f - 1.0, 0.0))
        .chain(std::iter::repeat(Complex::new(0.0, 0.0)))
        .take(len)
        .collect();
    super::fft::forward(len).process(&mut spectrum);
    let dk = TAU / (len as f64 * passage.step_m);
    for (j, s) in spectrum.iter_mut().enumerate() {
        // Bin j is e^{+i k_j x} with k_j = j·dk (j ≤ len/2) or −(len − j)·dk.
        let c = if j <= len / 2 {
            table.correction(j as f64 * dk)
        } else {
            table.correction((len - j) as f64 * dk).conj()
        };
        *s *= c;
    }
    super::fft::inverse(len).process(&mut spectrum);
    let scale = mean_dz / len as f64;
    let ratio = if positive(table.steady_ratio) {
        table.steady_ratio
    } else {
        1.0
    };
    for (i, d) in dz.iter_mut().enumerate() {
        let x = samples.x0_m + i as f64 * samples.dx_m;
        let pos = (x - passage.start_m) / passage.step_m;
        if pos < 0.0 || pos > (force.len() - 1) as f64 {
            *d *= ratio;
            continue;
        }
        let k0 = pos.floor() as usize;
        let k1 = (k0 + 1).min(force.len() - 1);
        let t = pos - k0 as f64;
        let v = spectrum[k0].re * (1.0 - t) + spectrum[k1].re * t;
        *d = ratio * (*d + scale * v);
    }
    dz
}
