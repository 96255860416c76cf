//! Rolling noise of the TWINS kind (Thompson, Hemsworth & Vincent 1996, *J. Sound Vib.* 193(1)
//! 123–135 and 137–147; Thompson, *Railway Noise and Vibration*, 2009, ch. 5–7): per
//! one-third-octave band, the combined wheel + rail roughness, the contact filter, the wheel,
//! rail and contact receptances giving the vibration, and the sound power the rail and the
//! sleepers radiate; then the A-weighted pass-by level and a day's equivalent level
//! (docs/noise.md). Pure numerics: the engine (`engine::noise`) builds the track, its decay
//! rate and the roughness and calls [`train_noise`].
//!
//! Per quadrature frequency f (ω = 2πf, wavenumber k = ω/V), with the total roughness r of
//! the band spread over its quadrature by bandwidth, the contact filter |H(k a₀)|² and the
//! receptances α_R (rail at the contact, FE), α_W = −1/(m_w ω²) (the wheel as its unsprung
//! mass, **choice**: the wheel's own modes are not modelled) and α_C = 1/k_H (contact spring):
//!
//! ```text
//! F   = r H / (α_R + α_W + α_C)                contact force amplitude, N
//! v_R = iω α_R F,  v_W = −iω α_W F             rail and wheel velocity at the contact, m/s
//! W_R = ρ₀c₀ σ_R(f) π a ⟨v_R²⟩ · 2·(10·log10 e)/Δ      rail, W (both directions)
//! W_S = ρ₀c₀ σ_S(f) S Σₙ ⟨v_S,n²⟩                        sleepers, W
//! ```
//!
//! The rail term: v² decays along the rail as 10^(−Δ|x|/10) (Δ the track decay rate in dB/m),
//! so ∫ v² dx = v₀² · 2·10/(Δ ln 10) = v₀² · 8.686/Δ over both directions; with the power
//! per unit length ρ₀c₀ σ_R π a v² of [`radiation`], halving Δ doubles W_R (+3.01 dB).
//! The wheel's own radiation is **not modelled** (its modes are not), and every output says so.

pub mod error;
pub mod passby;
pub mod radiation;
pub mod track_response;
pub mod weighting;

use faer::c64;
use serde::{Deserialize, Serialize};

use crate::physics::bands::{BAND_COUNT, FIRST_BAND_NUMBER, ISO3095_LIMIT_DB};
use crate::physics::contact::contact_filter_gain;
use crate::physics::decay::TEN_LOG10_E;
pub use error::NoiseError;
use track_response::{BandResponse, TrackResponse};

/// Reference sound power of the levels, W.
pub const POWER_REFERENCE_W: f64 = 1e-12;

/// Reference velocity of the vibration levels, m/s (ISO 1683).
pub const VELOCITY_REFERENCE_M_S: f64 = 1e-9;

/// What the wheel component is: the label every noise output carries.
pub const WHEEL_COMPONENT: &str =
    "not modelled: the wheel is its unsprung mass (no modes), so its own radiation is left out";

/// Parameters of the noise model (docs/noise.md; each default a **choice** with its source).
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct NoiseParams {
    /// Air density ρ₀, kg/m³ (1.204: dry air at 20 °C, 101.325 kPa).
    pub air_density_kg_m3: f64,
    /// Speed of sound c₀, m/s (343.2 at 20 °C).
    pub sound_speed_m_s: f64,
    /// Radius a of the rail's equivalent cylinder, m (0.075: half the 150 mm foot width of
    /// UIC60, between half its 172 mm height and half its 72 mm head; [`radiation`]).
    pub rail_radius_m: f64,
    /// Radiating area S of the half-sleeper under one rail, m² (0.32: half of a 2.6 m × 0.25 m
    /// concrete monobloc sleeper's upper face).
    pub sleeper_area_m2: f64,
    /// Wheel roughness, dB re 1 µm, 20 bands from 0.25 m to 0.00315 m. Default: the
    /// ISO 3095:2013 limit curve, which keeps a reference track's roughness from dominating
    /// that of smooth (disc-braked) wheels, as a stand-in for such a wheel (**choice**, to be
    /// replaced by a measured spectrum).
    pub wheel_roughness_db: Vec<f64>,
    /// Distance of the pass-by receiver from the track centre line, m (7.5, ISO 3095).
    pub receiver_distance_m: f64,
    /// Axles per metre of train (0.17, **choice**: 100 axles in a 600 m freight train, 32 in a
    /// 200 m ICE 3, 8 in a 50 m two-car unit): sets the sound power per metre of train, so the
    /// pass-by level, but not a day's exposure, which counts axles.
    pub axles_per_m: f64,
    /// Length of the averaging period of the day's level, s (86 400: L_Aeq,24h).
    pub period_s: f64,
}

impl Default for NoiseParams {
    fn default() -> Self {
        Self {
            air_density_kg_m3: 1.204,
            sound_speed_m_s: 343.2,
            rail_radius_m: 0.075,
            sleeper_area_m2: 0.32,
            wheel_roughness_db: ISO3095_LIMIT_DB.to_vec(),
            receiver_distance_m: 7.5,
            axles_per_m: 0.17,
            period_s: 86_400.0,
        }
    }
}

fn check(
    field: &str,
    value: f64,
    lo: f64,
    hi: f64,
    allowed: &'static str,
) -> Result<(), NoiseError> {
    if value.is_finite() && (lo..=hi).contains(&value) {
        Ok(())
    } else {
        Err(NoiseError::OutOfRange {
            field: field.to_string(),
            value,
            allowed,
        })
    }
}

impl NoiseParams {
    /// Checks every field's range.
    pub fn validate(&self) -> Result<(), NoiseError> {
        check(
            "air_density_kg_m3",
            self.air_density_kg_m3,
            0.5,
            2.0,
            "0.5 to 2 kg/m³",
        )?;
        check(
            "sound_speed_m_s",
            self.sound_speed_m_s,
            300.0,
            400.0,
            "300 to 400 m/s",
        )?;
        check(
            "rail_radius_m",
            self.rail_radius_m,
            0.01,
            0.5,
            "0.01 to 0.5 m",
        )?;
        check(
            "sleeper_area_m2",
            self.sleeper_area_m2,
            0.0,
            5.0,
            "0 to 5 m²",
        )?;
        check(
            "receiver_distance_m",
            self.receiver_distance_m,
            1.0,
            1000.0,
            "1 to 1000 m",
        )?;
        check(
            "axles_per_m",
            self.axles_per_m,
            0.01,
            1.0,
            "0.01 to 1 axles per metre",
        )?;
        check("period_s", self.period_s, 1.0, 1e8, "1 to 1e8 s")?;
        if self.wheel_roughness_db.len() != BAND_COUNT {
            return Err(NoiseError::OutOfRange {
                field: "wheel_roughness_db".into(),
                value: self.wheel_roughness_db.len() as f64,
                allowed: "20 band levels, 0.25 m to 0.00315 m",
            });
        }
        for (i, l) in self.wheel_roughness_db.iter().enumerate() {
            // −400 dB stands for a smooth wheel.
            check(
                &format!("wheel_roughness_db[{i}]"),
                *l,
                -400.0,
                40.0,
                "−400 to 40 dB re 1 µm",
            )?;
        }
        Ok(())
    }
}

/// The train as the noise model sees it.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct NoiseTrain {
    /// Speed V, m/s.
    pub speed_m_s: f64,
    /// Unsprung mass per wheel m_w, kg (the wheel's receptance −1/(m_w ω²)).
    pub unsprung_mass_kg: f64,
    /// Static contact semi-length a₀ of the contact filter, m.
    pub contact_semi_length_m: f64,
    /// Contact stiffness k_H, N/m.
    pub contact_stiffness_n_per_m: f64,
}

/// Energy sum of two levels, dB: 10·log10(10^(a/10) + 10^(b/10)).
pub fn add_levels_db(a: f64, b: f64) -> f64 {
    10.0 * libm::log10(libm::pow(10.0, a / 10.0) + libm::pow(10.0, b / 10.0))
}

/// The level of a wavelength spectrum `levels_db` (20 bands, 0.25 m first, at their exact
/// centres 10^(−n/10) m) at `wavelength_m`: linear in dB against log wavelength between the
/// two neighbouring centres; `None` beyond the outermost centres (0.251 m and 0.00316 m).
pub fn level_at_wavelength(levels_db: &[f64], wavelength_m: f64) -> Option<f64> {
    let x = -10.0 * libm::log10(wavelength_m) - f64::from(FIRST_BAND_NUMBER);
    let last = (levels_db.len().min(BAND_COUNT) as f64) - 1.0;
    if !(x.is_finite() && (-1e-9..=last + 1e-9).contains(&x)) {
        return None;
    }
    let x = x.clamp(0.0, last);
    let i = (x.floor() as usize).min(last as usize - 1);
    let t = x - i as f64;
    Some(levels_db[i] * (1.0 - t) + levels_db[i + 1] * t)
}

/// One band of one train's noise, per wheel–rail contact.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct BandNoise {
    /// Nominal band centre, Hz.
    pub band_centre_hz: f64,
    /// Wavelength V/f_c of the band's exact centre, m.
    pub wavelength_m: f64,
    /// Whether the roughness spectrum covers that wavelength (otherwise every power is 0 and
    /// its level null).
    pub roughness_covered: bool,
    /// Combined (wheel + rail) roughness at the band's wavelength, before the contact filter,
    /// dB re 1 µm.
    pub roughness_db: Option<f64>,
    /// Band-averaged contact filter |H|², dB.
    pub contact_filter_db: f64,
    /// Decay rate of the band, dB/m.
    pub decay_rate_db_per_m: f64,
    /// Rail velocity at the contact, dB re 1e-9 m/s.
    pub rail_velocity_db: Option<f64>,
    /// Wheel velocity at the contact, dB re 1e-9 m/s.
    pub wheel_velocity_db: Option<f64>,
    /// Sound power radiated by the rail, W.
    pub rail_power_w: f64,
    /// Sound power radiated by the sleepers, W.
    pub sleeper_power_w: f64,
}

fn db(x: f64, reference: f64) -> Option<f64> {
    (x > 0.0).then(|| 10.0 * libm::log10(x / reference))
}

/// One band: the vibration and the radiated powers per contact for the total roughness level
/// `roughness_db` (dB re 1 µm over the band; `None`: not covered).
fn band_noise(
    response: &BandResponse,
    decay_rate_db_per_m: f64,
    roughness_db: Option<f64>,
    train: &NoiseTrain,
    params: &NoiseParams,
) -> BandNoise {
    let r2_band = roughness_db.map_or(0.0, roughness_power_m2);
    band_noise_of_power(
        response,
        decay_rate_db_per_m,
        roughness_db,
        r2_band,
        train,
        params,
    )
}

/// The roughness power r² of a band level `level_db` (dB re 1 µm), m².
pub fn roughness_power_m2(level_db: f64) -> f64 {
    1e-12 * libm::pow(10.0, level_db / 10.0)
}

/// [`band_noise`] for the band roughness power `r2_band` (m²; `roughness_db` is only
/// reported).
fn band_noise_of_power(
    response: &BandResponse,
    decay_rate_db_per_m: f64,
    roughness_db: Option<f64>,
    r2_band: f64,
    train: &NoiseTrain,
    params: &NoiseParams,
) -> BandNoise {
    let band = &response.band;
    let bandwidth = band.upper_hz - band.lower_hz;
    let rho_c = params.air_density_kg_m3 * params.sound_speed_m_s;
    let length = 2.0 * TEN_LOG10_E / decay_rate_db_per_m;
    let (mut v_r2, mut v_w2, mut w_r, mut w_s, mut filter) = (0.0, 0.0, 0.0, 0.0, 0.0);
    for q in &response.frequencies {
        let omega = core::f64::consts::TAU * q.frequency_hz;
        let k = omega / train.speed_m_s;
        let h2 = contact_filter_gain(k * train.contact_semi_length_m).powi(2);
        filter += h2 * q.weight_hz / bandwidth;
        let r2 = r2_band * q.weight_hz / bandwidth * h2;
        let alpha_w = c64::new(-1.0 / (train.unsprung_mass_kg * omega * omega), 0.0);
        let alpha_c = c64::new(1.0 / train.contact_stiffness_n_per_m, 0.0);
        let positions = q.at.len().max(1) as f64;
        let (mut vr, mut vw, mut vs) = (0.0, 0.0, 0.0);
        for p in &q.at {
            let total = p.rail_receptance + alpha_w + alpha_c;
            let f2 = r2 / total.norm_sqr();
            vr += omega * omega * p.rail_receptance.norm_sqr() * f2 / positions;
            vw += omega * omega * alpha_w.norm_sqr() * f2 / positions;
            vs += omega * omega * p.sleeper_receptance_sq * f2 / positions;
        }
        let sigma_r = radiation::cylinder_radiation_efficiency(
            q.frequency_hz,
            params.rail_radius_m,
            params.sound_speed_m_s,
        );
        let sigma_s = radiation::piston_radiation_efficiency(
            q.frequency_hz,
            params.sleeper_area_m2,
            params.sound_speed_m_s,
        );
        v_r2 += vr;
        v_w2 += vw;
        w_r += rho_c * sigma_r * core::f64::consts::PI * params.rail_radius_m * vr * length;
        w_s += rho_c * sigma_s * params.sleeper_area_m2 * vs;
    }
    BandNoise {
        band_centre_hz: band.nominal_hz,
        wavelength_m: train.speed_m_s / band.centre_hz,
        roughness_covered: roughness_db.is_some(),
        roughness_db,
        contact_filter_db: 10.0 * libm::log10(filter),
        decay_rate_db_per_m,
        rail_velocity_db: db(v_r2, VELOCITY_REFERENCE_M_S * VELOCITY_REFERENCE_M_S),
        wheel_velocity_db: db(v_w2, VELOCITY_REFERENCE_M_S * VELOCITY_REFERENCE_M_S),
        rail_power_w: w_r,
        sleeper_power_w: w_s,
    }
}

/// The noise of one train per band, per wheel–rail contact: the rail roughness
/// `rail_roughness_db` (20 wavelength bands, dB re 1 µm) and the wheel roughness of `params`
/// added as energies and read at λ = V/f_c ([`level_at_wavelength`]), the track's contact
/// response `response` and its decay rate per band `decay_rate_db_per_m` (same bands, dB/m,
/// each > 0).
pub fn train_noise(
    response: &TrackResponse,
    decay_rate_db_per_m: &[f64],
    rail_roughness_db: &[f64],
    train: &NoiseTrain,
    params: &NoiseParams,
) -> Result<Vec<BandNoise>, NoiseError> {
    check_train_inputs(response, decay_rate_db_per_m, train, params)?;
    if rail_roughness_db.len() != BAND_COUNT {
        return Err(NoiseError::OutOfRange {
            field: "rail_roughness_db".into(),
            value: rail_roughness_db.len() as f64,
            allowed: "20 band levels, 0.25 m to 0.00315 m",
        });
    }
    let total = combined_roughness_db(rail_roughness_db, &params.wheel_roughness_db);
    Ok(response
        .bands
        .iter()
        .zip(decay_rate_db_per_m)
        .map(|(b, d)| {
            let lambda = train.speed_m_s / b.band.centre_hz;
            band_noise(b, *d, level_at_wavelength(&total, lambda), train, params)
        })
        .collect())
}

/// The combined roughness: rail and wheel band levels (dB re 1 µm, same bands) added as
/// energies.
pub fn combined_roughness_db(rail_roughness_db: &[f64], wheel_roughness_db: &[f64]) -> Vec<f64> {
    rail_roughness_db
        .iter()
        .zip(wheel_roughness_db)
        .map(|(r, w)| add_levels_db(*r, *w))
        .collect()
}

/// One band of a train's noise per unit roughness: the sound powers per contact that
/// [`train_noise`] gives for a combined band roughness power r² of 1 m² at the band's
/// wavelength. Every power is linear in r² (the vibration is linear in the roughness), so a
/// band's power for any roughness is this times r² ([`NoiseTransfer::band_powers_w`]).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct BandTransfer {
    /// Wavelength V/f_c of the band's exact centre, m.
    pub wavelength_m: f64,
    /// Rail sound power per contact per unit roughness power, W/m².
    pub rail_w_per_m2: f64,
    /// Sleeper sound power per contact per unit roughness power, W/m².
    pub sleeper_w_per_m2: f64,
}

/// The track- and train-dependent part of one train's noise on one track (receptances,
/// contact filter, decay rate, radiation): per band, [`BandTransfer`].
#[derive(Clone, Debug, PartialEq)]
pub struct NoiseTransfer {
    /// Per band of the track response, in its order.
    pub bands: Vec<BandTransfer>,
}

/// The noise of one train per unit roughness on a track ([`NoiseTransfer`]), with the same
/// inputs and checks as [`train_noise`] but no roughness.
pub fn train_noise_transfer(
    response: &TrackResponse,
    decay_rate_db_per_m: &[f64],
    train: &NoiseTrain,
    params: &NoiseParams,
) -> Result<NoiseTransfer, NoiseError> {
    check_train_inputs(response, decay_rate_db_per_m, train, params)?;
    Ok(NoiseTransfer {
        bands: response
            .bands
            .iter()
            .zip(decay_rate_db_per_m)
            .map(|(b, d)| {
                let n = band_noise_of_power(b, *d, None, 1.0, train, params);
                BandTransfer {
                    wavelength_m: n.wavelength_m,
                    rail_w_per_m2: n.rail_power_w,
                    sleeper_w_per_m2: n.sleeper_power_w,
                }
            })
            .collect(),
    })
}

impl NoiseTransfer {
    /// Rail and sleeper sound power per contact of each band, W, for the combined roughness
    /// `combined_db` (20 wavelength bands, dB re 1 µm; [`combined_roughness_db`]) read at each
    /// band's wavelength ([`level_at_wavelength`]); 0 where the spectrum does not cover it.
    pub fn band_powers_w(&self, combined_db: &[f64]) -> Vec<(f64, f64)> {
        self.bands
            .iter()
            .map(|b| {
                let r2 = level_at_wavelength(combined_db, b.wavelength_m)
                    .map_or(0.0, roughness_power_m2);
                (b.rail_w_per_m2 * r2, b.sleeper_w_per_m2 * r2)
            })
            .collect()
    }
}

/// The checks of [`train_noise`] on everything but the roughness.
fn check_train_inputs(
    response: &TrackResponse,
    decay_rate_db_per_m: &[f64],
    train: &NoiseTrain,
    params: &NoiseParams,
) -> Result<(), NoiseError> {
    params.validate()?;
    if decay_rate_db_per_m.len() != response.bands.len() {
        return Err(NoiseError::OutOfRange {
            field: "decay_rate_db_per_m".into(),
            value: decay_rate_db_per_m.len() as f64,
            allowed: "one decay rate per band of the track response",
        });
    }
    for (i, d) in decay_rate_db_per_m.iter().enumerate() {
        check(
            &format!("decay_rate_db_per_m[{i}]"),
            *d,
            1e-3,
            1e4,
            "a decay rate above 0.001 dB/m",
        )?;
    }
    for (field, value) in [
        ("speed_m_s", train.speed_m_s),
        ("unsprung_mass_kg", train.unsprung_mass_kg),
        ("contact_semi_length_m", train.contact_semi_length_m),
        ("contact_stiffness_n_per_m", train.contact_stiffness_n_per_m),
    ] {
        check(field, value, 1e-9, 1e12, "finite and > 0")?;
    }
    Ok(())
}
