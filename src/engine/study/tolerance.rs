//! Manufacturing tolerances of the absorber and their samples with common random numbers
//! (docs/studies.md, "Robust designs"): each tolerance is a relative distribution of one
//! parameter (the elastomer's stiffness, the absorber's mass), and sample j of a study draws
//! its factors from the tolerance seed and j alone — never from the design point — so that
//! every design of a study meets the same N manufactured copies and their comparison stays
//! paired.

use rand::{Rng, SeedableRng};
use rand_chacha::ChaCha20Rng;
use serde::{Deserialize, Serialize};
use statrs::distribution::{ContinuousCDF, Normal};

use crate::engine::spec::{SpecError, spec_error as err};

/// Largest relative half-width of a uniform tolerance (±90 %: the factor stays ≥ 0.1).
pub const MAX_PLUS_MINUS: f64 = 0.9;

/// Largest relative standard deviation of a normal tolerance (25 %; truncated at
/// ±[`NORMAL_TRUNCATION_SD`] sd the factor stays ≥ 0.25).
pub const MAX_SD: f64 = 0.25;

/// Where a normal tolerance is truncated, in standard deviations (**choice**: a part outside
/// ±3 sd fails its incoming inspection; it also keeps every factor positive).
pub const NORMAL_TRUNCATION_SD: f64 = 3.0;

/// Largest number of tolerance samples of a study (each is a run per design, seed and
/// temperature).
pub const MAX_SAMPLES: usize = 64;

/// Samples when tolerances are given without `samples` (**choice**: eight copies resolve a
/// ±10 % stiffness tolerance's effect on the mean growth to a few per cent at eight times the
/// nominal cost).
pub const DEFAULT_SAMPLES: usize = 8;

/// Half-width of a uniform tolerance.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct PlusMinus {
    /// Relative half-width (0 to [`MAX_PLUS_MINUS`]; 0.1 = ±10 %).
    pub plus_minus: f64,
}

/// Standard deviation of a normal tolerance.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Sd {
    /// Relative standard deviation (0 to [`MAX_SD`]; 0.05 = 5 %).
    pub sd: f64,
}

/// A relative tolerance of one parameter: the parameter is multiplied by a factor drawn from
/// it (mean 1).
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case", deny_unknown_fields)]
pub enum Distribution {
    /// Factor 1 + a (2u − 1), u uniform on (0, 1): uniform on [1 − a, 1 + a].
    Uniform(PlusMinus),
    /// Factor 1 + sd · z, z standard normal truncated at ±[`NORMAL_TRUNCATION_SD`].
    Normal(Sd),
}

impl Distribution {
    /// Checks the distribution's width; errors name `field` (`….uniform.plus_minus`,
    /// `….normal.sd`).
    pub fn check(&self, field: &str) -> Result<(), SpecError> {
        let (name, v, max) = match self {
            Self::Uniform(p) => ("uniform.plus_minus", p.plus_minus, MAX_PLUS_MINUS),
            Self::Normal(s) => ("normal.sd", s.sd, MAX_SD),
        };
        if v.is_finite() && (0.0..=max).contains(&v) {
            Ok(())
        } else {
            Err(err(
                format!("{field}.{name}"),
                format!("must be a relative width from 0 to {max} (got {v})"),
            ))
        }
    }

    /// The factor at the uniform draw `u` in (0, 1) (inverse-CDF sampling, so one draw per
    /// parameter whatever its distribution).
    pub fn factor(&self, u: f64) -> f64 {
        match self {
            Self::Uniform(p) => 1.0 + p.plus_minus * (2.0 * u - 1.0),
            Self::Normal(s) => {
                let z = Normal::standard()
                    .inverse_cdf(u)
                    .clamp(-NORMAL_TRUNCATION_SD, NORMAL_TRUNCATION_SD);
                1.0 + s.sd * z
            }
        }
    }
}

/// The tolerances of the absorber (each optional: a parameter without one is nominal).
#[derive(Clone, Copy, Debug, Default, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Tolerances {
    /// The elastomer's stiffness: every constant of the tuned elastomer (k_d, k_i, c_i) times
    /// the factor, as a stiffer or softer batch of the compound (the relaxation times kept).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub elastomer_stiffness: Option<Distribution>,
    /// The absorber's mass (the lumped mass, or the damper beam's mass per length) times the
    /// factor, the elastomer kept as tuned for the nominal mass (so the absorber detunes).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub absorber_mass: Option<Distribution>,
}

impl Tolerances {
    /// Whether any tolerance is given.
    pub fn any(&self) -> bool {
        self.elastomer_stiffness.is_some() || self.absorber_mass.is_some()
    }

    /// Checks every distribution; errors name `field.elastomer_stiffness…` and so on.
    pub fn check(&self, field: &str) -> Result<(), SpecError> {
        if let Some(d) = &self.elastomer_stiffness {
            d.check(&format!("{field}.elastomer_stiffness"))?;
        }
        if let Some(d) = &self.absorber_mass {
            d.check(&format!("{field}.absorber_mass"))?;
        }
        Ok(())
    }

    /// Sample `j`'s factors with tolerance seed `seed`: the same for every design point.
    pub fn sample(&self, seed: u64, j: usize) -> Factors {
        let [u_stiffness, u_mass] = draws(seed, j);
        Factors {
            elastomer_stiffness: self
                .elastomer_stiffness
                .map_or(1.0, |d| d.factor(u_stiffness)),
            absorber_mass: self.absorber_mass.map_or(1.0, |d| d.factor(u_mass)),
        }
    }
}

/// The factors of one tolerance sample (1 = nominal), dimensionless.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub struct Factors {
    /// Factor on the tuned elastomer's constants.
    pub elastomer_stiffness: f64,
    /// Factor on the absorber mass.
    pub absorber_mass: f64,
}

impl Factors {
    /// The nominal part.
    pub const NOMINAL: Self = Self {
        elastomer_stiffness: 1.0,
        absorber_mass: 1.0,
    };
}

/// The two uniform draws of sample `j` (stiffness, then mass), each in (0, 1): ChaCha20 seeded
/// with a SplitMix64 mix of `seed` and `j`. Both are drawn whatever tolerances are given, in
/// that order, so adding a mass tolerance leaves the stiffness factors as they were.
fn draws(seed: u64, j: usize) -> [f64; 2] {
    let mut rng = ChaCha20Rng::seed_from_u64(splitmix(seed ^ splitmix(j as u64 + 1)));
    // (k + ½)·2⁻⁵³ for k the top 53 bits: never 0 or 1, so the normal's inverse is finite.
    let mut next = || ((rng.next_u64() >> 11) as f64 + 0.5) * (1.0 / (1u64 << 53) as f64);
    [next(), next()]
}

/// SplitMix64's finaliser (a bijection of u64 that spreads nearby inputs).
fn splitmix(x: u64) -> u64 {
    let mut z = x.wrapping_add(0x9E37_79B9_7F4A_7C15);
    z = (z ^ (z >> 30)).wrapping_mul(0xBF58_476D_1CE4_E5B9);
    z = (z ^ (z >> 27)).wrapping_mul(0x94D0_49BB_1331_11EB);
    z ^ (z >> 31)
}
