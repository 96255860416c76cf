//! The robust input of a study or an optimisation (docs/studies.md, "Robust designs"): the
//! site's temperatures with their weights, the absorber's tolerances and their samples, and
//! the statistic a design is judged by over these conditions. A condition is one temperature
//! with one tolerance sample; every design point runs every condition on every seed, and the
//! conditions and seeds are the same for every design (common random numbers), so designs
//! stay paired condition by condition and seed by seed.

use serde::{Deserialize, Serialize};

use super::tolerance::{DEFAULT_SAMPLES, Factors, MAX_SAMPLES, Tolerances};
use crate::engine::spec::{JobSpec, SpecError, spec_error as err};
use crate::physics::damper::DamperDesign;
use crate::physics::temperature::{
    DEFAULT_REFERENCE_TEMPERATURE_C, MAX_ELASTOMER_TEMPERATURE_C, MIN_ELASTOMER_TEMPERATURE_C,
};

/// Most site temperatures of one robust input (24: half-monthly means of a year).
pub const MAX_TEMPERATURES: usize = 24;

/// Most conditions (temperatures × samples) of one robust input.
pub const MAX_CONDITIONS: usize = 256;

/// The path every condition sets: the absorber elastomer's temperature.
pub const TEMPERATURE_PATH: &str = "track.elastomer_temperature_c";

/// One temperature of the site and how much of the traffic sees it.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct SiteTemperature {
    /// Elastomer temperature, °C (−40 to 60): applied as `track.elastomer_temperature_c`.
    pub temperature_c: f64,
    /// Weight (≥ 0; the weights are normalised to sum to 1): e.g. the share of the year's
    /// traffic that runs at this temperature, or the days of its month.
    pub weight: f64,
}

/// The statistic over the conditions a design is judged by.
#[derive(Clone, Copy, Debug, Default, PartialEq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case", deny_unknown_fields)]
pub enum Statistic {
    /// The weighted mean over the conditions.
    #[default]
    Expected,
    /// The weighted p-quantile over the conditions (0 ≤ p ≤ 1, of the metric's values as they
    /// are, not of its badness: 0.9 of a growth rate is its high, bad tail, 0.1 of a decay
    /// rate its low, bad one): the smallest value whose cumulative normalised weight reaches
    /// p (the inverse of the weighted empirical distribution, no interpolation).
    Quantile(f64),
    /// The worst condition: the largest value of a lower-is-better metric, the smallest of a
    /// higher-is-better one.
    Worst,
}

/// The robust input as submitted.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct RobustSpec {
    /// The site's temperatures with their weights (1 to [`MAX_TEMPERATURES`]; default: the
    /// reference 20 °C alone).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub temperatures: Option<Vec<SiteTemperature>>,
    /// The absorber's tolerances (default none).
    #[serde(default)]
    pub tolerances: Tolerances,
    /// Tolerance samples N (1 to [`MAX_SAMPLES`]; default [`DEFAULT_SAMPLES`] with tolerances,
    /// 1 without, when it must be 1).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub samples: Option<usize>,
    /// Seed of the tolerance draws (default 1): sample j's factors come from it and j alone.
    #[serde(default = "one")]
    pub seed: u64,
    /// The statistic a design is judged by (default `expected`).
    #[serde(default)]
    pub statistic: Statistic,
    /// The two quantiles of the spread reported over the conditions, each 0 to 1 (default
    /// [0.05, 0.95]; weighted, as [`Statistic::Quantile`]).
    #[serde(default = "default_spread")]
    pub spread: [f64; 2],
}

fn one() -> u64 {
    1
}

fn default_spread() -> [f64; 2] {
    [0.05, 0.95]
}

/// One condition a design runs under.
#[derive(Clone, Copy, Debug, PartialEq, Serialize)]
pub struct Condition {
    /// Index of its temperature in the robust input's list (0 for the default reference).
    pub temperature: usize,
    /// The elastomer's temperature, °C.
    pub temperature_c: f64,
    /// Its tolerance sample (`None` without tolerances).
    pub sample: Option<usize>,
    /// The sample's factors (1 without tolerances).
    pub factors: Factors,
    /// Its weight: the temperature's normalised weight over the samples (all sum to 1).
    pub weight: f64,
}

/// A checked robust input: its conditions, in temperature-major order.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct Conditions {
    /// The conditions.
    pub conditions: Vec<Condition>,
    /// The statistic.
    pub statistic: Statistic,
    /// The spread's quantiles.
    pub spread: [f64; 2],
    /// Whether tolerances are applied (then every condition's absorber is frozen at its
    /// nominal tuning before the factors, [`Conditions::apply`]).
    pub toleranced: bool,
}

fn in_unit(field: &str, p: f64) -> Result<(), SpecError> {
    if p.is_finite() && (0.0..=1.0).contains(&p) {
        Ok(())
    } else {
        Err(err(
            field,
            format!("must be a number from 0 to 1 (got {p})"),
        ))
    }
}

impl RobustSpec {
    /// Checks the input (errors name `field.temperatures[i].weight` and so on) and makes its
    /// conditions.
    pub fn conditions(&self, field: &str) -> Result<Conditions, SpecError> {
        let reference = [SiteTemperature {
            temperature_c: DEFAULT_REFERENCE_TEMPERATURE_C,
            weight: 1.0,
        }];
        let temps: &[SiteTemperature] = match &self.temperatures {
            Some(t) => t,
            None => &reference,
        };
        if temps.is_empty() || temps.len() > MAX_TEMPERATURES {
            return Err(err(
                format!("{field}.temperatures"),
                format!("must list 1 to {MAX_TEMPERATURES} temperatures"),
            ));
        }
        let mut total = 0.0;
        for (i, t) in temps.iter().enumerate() {
            let (lo, hi) = (MIN_ELASTOMER_TEMPERATURE_C, MAX_ELASTOMER_TEMPERATURE_C);
            if !(t.temperature_c.is_finite() && (lo..=hi).contains(&t.temperature_c)) {
                return Err(err(
                    format!("{field}.temperatures[{i}].temperature_c"),
                    format!("must be from {lo} to {hi} °C (got {})", t.temperature_c),
                ));
            }
            if !(t.weight.is_finite() && t.weight >= 0.0) {
                return Err(err(
                    format!("{field}.temperatures[{i}].weight"),
                    format!("must be a finite number ≥ 0 (got {})", t.weight),
                ));
            }
            total += t.weight;
        }
        if !(total > 0.0 && total.is_finite()) {
            return Err(err(
                format!("{field}.temperatures"),
                "the weights must sum to more than 0 (and be finite)",
            ));
        }
        self.tolerances.check(&format!("{field}.tolerances"))?;
        let toleranced = self.tolerances.any();
        let samples = match (self.samples, toleranced) {
            (None, true) => DEFAULT_SAMPLES,
            (None, false) => 1,
            (Some(n), true) if (1..=MAX_SAMPLES).contains(&n) => n,
            (Some(1), false) => 1,
            (Some(n), true) => {
                return Err(err(
                    format!("{field}.samples"),
                    format!("must be from 1 to {MAX_SAMPLES} (got {n})"),
                ));
            }
            (Some(n), false) => {
                return Err(err(
                    format!("{field}.samples"),
                    format!(
                        "without tolerances every sample is the nominal part: give tolerances \
                         or leave samples out (got {n})"
                    ),
                ));
            }
        };
        if temps.len() * samples > MAX_CONDITIONS {
            return Err(err(
                format!("{field}.samples"),
                format!(
                    "{} temperatures × {samples} samples is more than {MAX_CONDITIONS} conditions",
                    temps.len()
                ),
            ));
        }
        if let Statistic::Quantile(p) = self.statistic {
            in_unit(&format!("{field}.statistic.quantile"), p)?;
        }
        for (i, p) in self.spread.iter().enumerate() {
            in_unit(&format!("{field}.spread[{i}]"), *p)?;
        }
        if self.spread[0] > self.spread[1] {
            return Err(err(
                format!("{field}.spread"),
                "the lower quantile must not exceed the upper one",
            ));
        }
        let mut conditions = Vec::with_capacity(temps.len() * samples);
        for (i, t) in temps.iter().enumerate() {
            for j in 0..samples {
                conditions.push(Condition {
                    temperature: i,
                    temperature_c: t.temperature_c,
                    sample: toleranced.then_some(j),
                    factors: if toleranced {
                        self.tolerances.sample(self.seed, j)
                    } else {
                        Factors::NOMINAL
                    },
                    weight: t.weight / total / samples as f64,
                });
            }
        }
        Ok(Conditions {
            conditions,
            statistic: self.statistic,
            spread: self.spread,
            toleranced,
        })
    }
}

impl Conditions {
    /// The job spec of the design `spec` under condition `c`: its elastomer temperature set to
    /// the condition's, and with tolerances its absorber frozen and then made off-nominal —
    /// the elastomer replaced by the one tuned at 20 °C for the nominal mass
    /// ([`DamperParams::reference_tuned_elastomer`](crate::physics::damper::DamperParams::reference_tuned_elastomer))
    /// with `tuning_hz` cleared (so that nothing re-tunes it), then its constants × the
    /// stiffness factor ([`Elastomer::scaled`](crate::physics::damper::Elastomer::scaled)) and
    /// the absorber mass × the mass factor. Without tolerances nothing but the temperature
    /// changes, so the 20 °C condition of an input without tolerances is the nominal design
    /// bit for bit (the same run key). The two-frequency design tunes each of its masses on the elastomer when
    /// its track is built, which would tune a stiffness factor away: tolerances on it are
    /// refused (`field` names the tolerances).
    ///
    /// A track without a damper has no elastomer to warm or tolerate: its conditions are the
    /// design itself (the same runs, computed once).
    pub fn apply(&self, spec: &JobSpec, c: &Condition, field: &str) -> Result<JobSpec, SpecError> {
        let mut s = spec.clone();
        if s.track.damper == DamperDesign::None {
            return Ok(s);
        }
        s.track.elastomer_temperature_c = c.temperature_c;
        if !self.toleranced {
            return Ok(s);
        }
        let t = &mut s.track;
        if t.damper == DamperDesign::TwoFrequency {
            return Err(err(
                format!("{field}.tolerances"),
                "tolerances are not supported for the two_frequency damper (it tunes each mass \
                 on the elastomer as its track is built, which would tune a stiffness factor \
                 away)",
            ));
        }
        let params = spec.track.params();
        let frozen = params
            .damper
            .reference_tuned_elastomer(params.sleeper_spacing_m);
        t.elastomer = frozen.scaled(c.factors.elastomer_stiffness);
        t.tuning_hz = None;
        let m = c.factors.absorber_mass;
        match t.damper {
            DamperDesign::LumpedMass => t.lumped_mass_kg *= m,
            DamperDesign::DiscreteBeam => t.discrete_beam.mass_per_length_kg_m *= m,
            DamperDesign::ContinuousBeam => t.continuous_beam.mass_per_length_kg_m *= m,
            DamperDesign::None | DamperDesign::TwoFrequency => {}
        }
        Ok(s)
    }
}
