//! Radiation efficiencies of the rail and the sleepers (docs/noise.md §3).
//!
//! The radiation efficiency σ of a vibrating surface is its radiated power over ρ₀c₀ S ⟨v_n²⟩
//! (S the surface, ⟨v_n²⟩ the mean-square normal velocity over it).
//!
//! * **Rail** (**choice**): a rigid circular cylinder of radius a oscillating transversely,
//!   the two-dimensional n = 1 radiator (the textbook cylinder result, e.g. Junger & Feit,
//!   *Sound, Structures and Their Interaction*; TWINS uses efficiencies computed for the real
//!   rail section, Thompson, *Railway Noise and Vibration*, 2009, ch. 6, which this
//!   approximates):
//!   σ₁(ka) = 2 / (π ka |H₁⁽²⁾′(ka)|²), so σ₁ → (π/2)(ka)³ for ka ≪ 1 and → 1 for ka ≫ 1.
//!   With a rigid-body velocity of rms v, ⟨v_n²⟩ = v²/2 over the perimeter 2πa, and the power
//!   per unit length is W′ = ρ₀c₀ σ₁ π a v².
//! * **Sleeper** (**choice**): a baffled piston of area S; σ interpolates its two asymptotes,
//!   σ = (ka)² / (2 + (ka)²) with a = √(S/π) the radius of the equal-area circle
//!   (low frequency (ka)²/2, the baffled circular piston; high frequency 1).

/// Radiation efficiency σ₁ of a rigid circular cylinder of radius `radius_m` oscillating
/// transversely at `frequency_hz` in air of sound speed `sound_speed_m_s`:
/// σ₁ = 2 / (π ka |H₁′(ka)|²), H₁′(x) = H₀(x) − H₁(x)/x (H = J − iY). 0 for f ≤ 0.
pub fn cylinder_radiation_efficiency(
    frequency_hz: f64,
    radius_m: f64,
    sound_speed_m_s: f64,
) -> f64 {
    let ka = core::f64::consts::TAU * frequency_hz * radius_m / sound_speed_m_s;
    if !(ka.is_finite() && ka > 0.0) {
        return 0.0;
    }
    let dj = libm::j0(ka) - libm::j1(ka) / ka;
    let dy = libm::y0(ka) - libm::y1(ka) / ka;
    2.0 / (core::f64::consts::PI * ka * (dj * dj + dy * dy))
}

/// Radiation efficiency of a baffled piston of area `area_m2` at `frequency_hz`:
/// σ = (ka)²/(2 + (ka)²), a = √(S/π). 0 for f ≤ 0.
pub fn piston_radiation_efficiency(frequency_hz: f64, area_m2: f64, sound_speed_m_s: f64) -> f64 {
    let a = (area_m2 / core::f64::consts::PI).sqrt();
    let ka = core::f64::consts::TAU * frequency_hz * a / sound_speed_m_s;
    if !(ka.is_finite() && ka > 0.0) {
        return 0.0;
    }
    let ka2 = ka * ka;
    ka2 / (2.0 + ka2)
}
