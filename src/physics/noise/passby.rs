//! From sound power per wheel–rail contact to the pass-by level and a day's equivalent level
//! (docs/noise.md §4).
//!
//! Every axle has two contacts, one on each rail, radiating alike (**choice**: the model has
//! one rail). The sources are incoherent monopoles on a rigid ground, radiating into the half
//! space: a point of power W gives I = W/(2π r²). A train is a line of them with power per
//! metre W′ = n_a · 2 W (n_a axles per metre); at distance d from an infinite line
//! p² = ρ₀c₀ W′/(2d). A train of N axles passing at speed V gives the exposure
//! ∫ p² dt = ρ₀c₀ N · 2W / (2 d V) — exactly, for a train of any length — which is also the
//! infinite line's p² over the pass-by time T_p = N/(n_a V): so the pass-by level
//! L_pAeq,Tp is the line's level and a day's level sums exposures.

use super::NoiseParams;
use super::weighting::a_weighting_db;

/// Reference sound pressure, Pa.
pub const PRESSURE_REFERENCE_PA: f64 = 2e-5;

/// Contacts per axle (two rails).
pub const CONTACTS_PER_AXLE: f64 = 2.0;

/// The A-weighted power of per-band powers `power_w` at exact band centres `centre_hz`: Σ W·10^(A(f)/10), W.
pub fn a_weighted_power_w(centre_hz: &[f64], power_w: &[f64]) -> f64 {
    centre_hz
        .iter()
        .zip(power_w)
        .map(|(f, w)| w * libm::pow(10.0, a_weighting_db(*f) / 10.0))
        .sum()
}

/// Mean-square pressure at the receiver while a train with contact power `power_per_contact_w`
/// passes (the infinite line's p², Pa²): ρ₀c₀ n_a · 2W / (2d).
pub fn passby_pressure_sq(power_per_contact_w: f64, params: &NoiseParams) -> f64 {
    let rho_c = params.air_density_kg_m3 * params.sound_speed_m_s;
    rho_c * params.axles_per_m * CONTACTS_PER_AXLE * power_per_contact_w
        / (2.0 * params.receiver_distance_m)
}

/// A pressure level from a mean-square pressure, dB re 20 µPa (−∞ for 0).
pub fn pressure_level_db(p2_pa2: f64) -> f64 {
    10.0 * libm::log10(p2_pa2 / (PRESSURE_REFERENCE_PA * PRESSURE_REFERENCE_PA))
}

/// The pass-by level L_pAeq,Tp at the receiver, dB: [`pressure_level_db`] of
/// [`passby_pressure_sq`].
pub fn passby_level_db(power_per_contact_w: f64, params: &NoiseParams) -> f64 {
    pressure_level_db(passby_pressure_sq(power_per_contact_w, params))
}

/// The exposure ∫ p² dt of one passage of `axles` axles at `speed_m_s` with contact power
/// `power_per_contact_w`, Pa² s: ρ₀c₀ N · 2W / (2 d V).
pub fn passage_exposure_pa2_s(
    power_per_contact_w: f64,
    axles: f64,
    speed_m_s: f64,
    params: &NoiseParams,
) -> f64 {
    let rho_c = params.air_density_kg_m3 * params.sound_speed_m_s;
    rho_c * axles * CONTACTS_PER_AXLE * power_per_contact_w
        / (2.0 * params.receiver_distance_m * speed_m_s)
}

/// The equivalent level of a total exposure over the period of `params`, dB:
/// 10·log10(E / (T p_ref²)).
pub fn equivalent_level_db(exposure_pa2_s: f64, params: &NoiseParams) -> f64 {
    pressure_level_db(exposure_pa2_s / params.period_s)
}
