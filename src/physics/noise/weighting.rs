//! The A frequency weighting of IEC 61672-1:2013 (its analytic form, normalised to 0 dB at
//! 1 kHz), used for every dB(A) of the noise model.

/// A-weighting in dB at `frequency_hz` (IEC 61672-1:2013, eq. E.6 with f₁ = 20.60 Hz,
/// f₂ = 107.7 Hz, f₃ = 737.9 Hz, f₄ = 12194 Hz and A₁₀₀₀ = −2.000 dB):
/// A(f) = 20·log10( f₄² f⁴ / ((f² + f₁²) √((f² + f₂²)(f² + f₃²)) (f² + f₄²)) ) − A₁₀₀₀.
/// At the nominal band centres this gives the standard's table to ±0.1 dB.
pub fn a_weighting_db(frequency_hz: f64) -> f64 {
    a_raw_db(frequency_hz) - a_raw_db(1000.0)
}

fn a_raw_db(f: f64) -> f64 {
    const F1: f64 = 20.598_997;
    const F2: f64 = 107.652_65;
    const F3: f64 = 737.862_23;
    const F4: f64 = 12_194.217;
    let f2 = f * f;
    let num = F4 * F4 * f2 * f2;
    let den = (f2 + F1 * F1) * ((f2 + F2 * F2) * (f2 + F3 * F3)).sqrt() * (f2 + F4 * F4);
    20.0 * libm::log10(num / den)
}
