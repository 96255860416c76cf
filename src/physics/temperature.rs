//! Time–temperature superposition of the absorber elastomer: how far its relaxation times move
//! with temperature (the shift factor a_T) and how its rubbery (static) stiffness follows the
//! absolute temperature. The elastomer itself applies them ([`crate::physics::damper::Elastomer::at_temperature`]).
//!
//! A viscoelastic solid's relaxation times all scale by one factor a_T(T) when its temperature
//! changes (thermorheological simplicity; Ferry, *Viscoelastic Properties of Polymers*, 3rd ed.
//! 1980, ch. 11): cold, the molecules relax slowly (a_T > 1) and a given frequency meets the
//! material closer to its glassy state (stiffer, the Maxwell branches engaged); warm, a_T < 1
//! and the branches relax (softer). Two laws:
//!
//! - WLF (Williams–Landel–Ferry 1955): log₁₀ a_T = −C₁ (T − T_ref) / (C₂ + T − T_ref), valid
//!   from the glass transition T_g to about T_g + 100 K;
//! - Arrhenius: ln a_T = (E_a / R) (1/T − 1/T_ref), T in kelvin, for materials (or ranges far
//!   above T_g) where the shift follows an activation energy.

use serde::{Deserialize, Serialize};

/// 0 °C in kelvin.
pub const ZERO_CELSIUS_K: f64 = 273.15;

/// Molar gas constant R, J/(mol K) (CODATA 2018, exact).
pub const GAS_CONSTANT_J_PER_MOL_K: f64 = 8.314_462_618;

/// Default reference temperature, °C: the temperature the elastomer's constants (and the
/// absorber's tuning) hold at. **Choice**: 20 °C, the room temperature a damper is designed
/// and tested at (EN ISO 291's standard atmosphere 23 °C is within 3 K of it).
pub const DEFAULT_REFERENCE_TEMPERATURE_C: f64 = 20.0;

/// Default WLF C₁ about [`DEFAULT_REFERENCE_TEMPERATURE_C`] (dimensionless).
///
/// **Choice**: a butyl-type (polyisobutylene backbone) damping elastomer, the classic
/// high-damping rubber of vibration absorbers. Ferry (1980) Table 11-II gives polyisobutylene
/// C₁ᵍ = 16.6, C₂ᵍ = 104 K about its glass transition T_g = 205 K (−68 °C). Moved to
/// T_ref = 20 °C (T_ref − T_g = 88.15 K) by the WLF identity C₂ = C₂ᵍ + (T_ref − T_g),
/// C₁ = C₁ᵍ C₂ᵍ / C₂: C₁ = 8.985, C₂ = 192.15 K. Why not the "universal" constants
/// C₁ = 8.86, C₂ = 101.6 K: they hold about T_s = T_g + 50 K, which for 20 °C means
/// T_g = −30 °C, a compound too close to its transition for a tuned absorber (they would
/// shift the relaxation times by 5.8 decades from 20 to −20 °C, against 2.4 here); a user
/// with a measured master curve sets both constants.
pub const DEFAULT_WLF_C1: f64 = 16.6 * 104.0 / (104.0 + (293.15 - 205.0));

/// Default WLF C₂ about [`DEFAULT_REFERENCE_TEMPERATURE_C`], K (see [`DEFAULT_WLF_C1`]).
pub const DEFAULT_WLF_C2_K: f64 = 104.0 + (293.15 - 205.0);

/// Lowest elastomer temperature a job accepts, °C (the coldest rail of a European winter;
/// above the default compound's T_g = −68 °C, where WLF holds).
pub const MIN_ELASTOMER_TEMPERATURE_C: f64 = -40.0;

/// Highest elastomer temperature a job accepts, °C (a rail in summer sun; T_g + 128 K for the
/// default compound, the upper end of WLF's range).
pub const MAX_ELASTOMER_TEMPERATURE_C: f64 = 60.0;

/// How the relaxation times shift with temperature.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case", tag = "law", deny_unknown_fields)]
pub enum ShiftLaw {
    /// WLF: log₁₀ a_T = −C₁ (T − T_ref) / (C₂ + T − T_ref).
    Wlf {
        /// C₁ (dimensionless, > 0).
        c1: f64,
        /// C₂, K (> 0; C₂ + T − T_ref must stay > 0).
        c2_k: f64,
    },
    /// Arrhenius: ln a_T = (E_a / R) (1/T − 1/T_ref), temperatures in kelvin.
    Arrhenius {
        /// Activation energy E_a, J/mol (> 0).
        activation_energy_j_per_mol: f64,
    },
}

impl std::fmt::Display for ShiftLaw {
    /// "WLF C1 = 8.985, C2 = 192.15 K" or "Arrhenius E_a = 120 kJ/mol".
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match self {
            ShiftLaw::Wlf { c1, c2_k } => write!(f, "WLF C1 = {c1:.4}, C2 = {c2_k:.2} K"),
            ShiftLaw::Arrhenius {
                activation_energy_j_per_mol: e,
            } => write!(f, "Arrhenius E_a = {} kJ/mol", e / 1e3),
        }
    }
}

impl Default for ShiftLaw {
    fn default() -> Self {
        ShiftLaw::Wlf {
            c1: DEFAULT_WLF_C1,
            c2_k: DEFAULT_WLF_C2_K,
        }
    }
}

/// The elastomer's temperature dependence: the shift law about a reference temperature and
/// whether the static (rubbery) stiffness follows entropic elasticity.
///
/// Applied to the elastomer k*(ω) = k_d + Σ k_i iωτ_i/(1 + iωτ_i) (paper Eq. 1–2) at
/// temperature T: every τ_i → a_T τ_i (c_i → a_T c_i, k_i unchanged) and, with
/// `entropic_static_stiffness`, k_d → k_d · T/T_ref (absolute temperatures: the equilibrium
/// modulus of a rubber network is proportional to its absolute temperature, G = n k_B T;
/// Treloar, *The Physics of Rubber Elasticity*, 1975). **Choice**: the Maxwell springs k_i
/// keep their value (Ferry's vertical shift ρT/ρ_ref T_ref, −20 % to +14 % over −40…60 °C,
/// is left off them, small beside a_T's decades; the static spring carries it as its
/// entropic factor).
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct TemperatureShift {
    /// Reference temperature T_ref, °C: where a_T = 1 and the constants hold as given.
    pub reference_temperature_c: f64,
    /// The shift law.
    pub law: ShiftLaw,
    /// Whether the static stiffness k_d scales with T/T_ref (absolute temperatures).
    pub entropic_static_stiffness: bool,
}

impl Default for TemperatureShift {
    fn default() -> Self {
        Self {
            reference_temperature_c: DEFAULT_REFERENCE_TEMPERATURE_C,
            law: ShiftLaw::default(),
            entropic_static_stiffness: true,
        }
    }
}

/// A parameter of a temperature shift (or the temperature it is evaluated at).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum ShiftField {
    /// The temperature the elastomer is shifted to.
    Temperature,
    /// [`TemperatureShift::reference_temperature_c`].
    ReferenceTemperature,
    /// WLF C₁.
    C1,
    /// WLF C₂.
    C2,
    /// Arrhenius activation energy.
    ActivationEnergy,
}

impl ShiftField {
    /// Its name in [`TemperatureShift`] (`law.c1`; `temperature_c` for the temperature).
    pub fn name(self) -> &'static str {
        match self {
            ShiftField::Temperature => "temperature_c",
            ShiftField::ReferenceTemperature => "reference_temperature_c",
            ShiftField::C1 => "law.c1",
            ShiftField::C2 => "law.c2_k",
            ShiftField::ActivationEnergy => "law.activation_energy_j_per_mol",
        }
    }
}

/// Why a shift cannot be evaluated.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum ShiftError {
    /// A parameter or temperature out of its range.
    #[error("{} = {value}: must be {allowed}", field.name())]
    OutOfRange {
        /// The parameter.
        field: ShiftField,
        /// Its value.
        value: f64,
        /// What is allowed.
        allowed: &'static str,
    },
}

impl TemperatureShift {
    /// Checks the parameters and that `temperature_c` is one the law holds at.
    pub fn check(&self, temperature_c: f64) -> Result<(), ShiftError> {
        let bad = |field, value, allowed| {
            Err(ShiftError::OutOfRange {
                field,
                value,
                allowed,
            })
        };
        let t_ref = self.reference_temperature_c;
        if !(t_ref.is_finite() && t_ref > -ZERO_CELSIUS_K) {
            return bad(
                ShiftField::ReferenceTemperature,
                t_ref,
                "finite and above −273.15 °C",
            );
        }
        if !(temperature_c.is_finite() && temperature_c > -ZERO_CELSIUS_K) {
            return bad(
                ShiftField::Temperature,
                temperature_c,
                "finite and above −273.15 °C",
            );
        }
        match self.law {
            ShiftLaw::Wlf { c1, c2_k } => {
                if !(c1.is_finite() && c1 > 0.0) {
                    return bad(ShiftField::C1, c1, "finite and > 0");
                }
                if !(c2_k.is_finite() && c2_k > 0.0) {
                    return bad(ShiftField::C2, c2_k, "finite and > 0 K");
                }
                if c2_k + temperature_c - t_ref <= 0.0 {
                    return bad(
                        ShiftField::Temperature,
                        temperature_c,
                        "above T_ref − C₂ (WLF's singularity, below the glass transition)",
                    );
                }
            }
            ShiftLaw::Arrhenius {
                activation_energy_j_per_mol: e,
            } => {
                if !(e.is_finite() && e > 0.0) {
                    return bad(ShiftField::ActivationEnergy, e, "finite and > 0 J/mol");
                }
            }
        }
        Ok(())
    }

    /// The shift factor a_T at `temperature_c` (dimensionless; 1 exactly at T_ref, > 1 colder):
    /// WLF 10^(−C₁ ΔT/(C₂ + ΔT)), ΔT = T − T_ref, or Arrhenius exp((E_a/R)(1/T − 1/T_ref)).
    /// Unchecked: call [`TemperatureShift::check`] first.
    pub fn shift_factor(&self, temperature_c: f64) -> f64 {
        if temperature_c == self.reference_temperature_c {
            return 1.0;
        }
        match self.law {
            ShiftLaw::Wlf { c1, c2_k } => {
                let dt = temperature_c - self.reference_temperature_c;
                10f64.powf(-c1 * dt / (c2_k + dt))
            }
            ShiftLaw::Arrhenius {
                activation_energy_j_per_mol: e,
            } => {
                let t = temperature_c + ZERO_CELSIUS_K;
                let t_ref = self.reference_temperature_c + ZERO_CELSIUS_K;
                (e / GAS_CONSTANT_J_PER_MOL_K * (1.0 / t - 1.0 / t_ref)).exp()
            }
        }
    }

    /// The factor on the static stiffness k_d at `temperature_c`: T/T_ref in kelvin with
    /// entropic elasticity, else 1 (exactly 1 at T_ref either way).
    pub fn static_stiffness_ratio(&self, temperature_c: f64) -> f64 {
        if !self.entropic_static_stiffness || temperature_c == self.reference_temperature_c {
            return 1.0;
        }
        (temperature_c + ZERO_CELSIUS_K) / (self.reference_temperature_c + ZERO_CELSIUS_K)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn default_constants_are_ferrys_polyisobutylene_moved_to_20_c() {
        assert!((DEFAULT_WLF_C1 - 8.985).abs() < 1e-3, "{DEFAULT_WLF_C1}");
        assert!(
            (DEFAULT_WLF_C2_K - 192.15).abs() < 1e-9,
            "{DEFAULT_WLF_C2_K}"
        );
        let s = TemperatureShift::default();
        assert_eq!(s.shift_factor(20.0), 1.0);
        assert_eq!(s.static_stiffness_ratio(20.0), 1.0);
        assert!(s.shift_factor(-20.0) > 100.0 && s.shift_factor(40.0) < 0.2);
    }
}
