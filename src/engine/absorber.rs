//! The absorber against temperature (`railwear damper`): for a track's rail damper, each
//! absorber mass's natural frequency and the elastomer's loss factor there over a range of
//! elastomer temperatures (the time–temperature shift of `physics::temperature` applied to
//! the elastomer tuned at the reference temperature).

use serde::Serialize;

use crate::physics::damper::{DamperDesign, Elastomer, rigid_rail_resonance_hz};
use crate::physics::temperature::{
    MAX_ELASTOMER_TEMPERATURE_C, MIN_ELASTOMER_TEMPERATURE_C, TemperatureShift,
};
use crate::physics::track::TrackParams;

/// Most temperatures of one sweep.
pub const MAX_SWEEP_POINTS: usize = 1001;

/// The temperatures of a sweep: `from_c`, `from_c + step_c`, … up to `to_c` (included when a
/// whole number of steps reaches it within 1e-9 of a step), °C.
#[derive(Clone, Copy, Debug, PartialEq, Serialize)]
pub struct TemperatureSweep {
    /// First temperature, °C (−40 to 60).
    pub from_c: f64,
    /// Last temperature, °C (−40 to 60, ≥ `from_c`).
    pub to_c: f64,
    /// Step, °C (> 0; at most [`MAX_SWEEP_POINTS`] temperatures).
    pub step_c: f64,
}

impl Default for TemperatureSweep {
    /// −30 to 50 °C every 5 K: a year at a European site.
    fn default() -> Self {
        Self {
            from_c: -30.0,
            to_c: 50.0,
            step_c: 5.0,
        }
    }
}

/// Why a report cannot be made: the field (snake_case, as the command line's flag without its
/// dashes) and what it allows.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
#[error("{field}: {message}")]
pub struct AbsorberReportError {
    /// The option at fault (`from_c`, `to_c`, `step_c`, `damper`).
    pub field: &'static str,
    /// What it allows.
    pub message: String,
}

fn invalid(field: &'static str, message: String) -> AbsorberReportError {
    AbsorberReportError { field, message }
}

impl TemperatureSweep {
    /// The temperatures, °C, each checked against the job range (−40 to 60 °C).
    pub fn temperatures_c(&self) -> Result<Vec<f64>, AbsorberReportError> {
        let range = MIN_ELASTOMER_TEMPERATURE_C..=MAX_ELASTOMER_TEMPERATURE_C;
        for (field, v) in [("from_c", self.from_c), ("to_c", self.to_c)] {
            if !(v.is_finite() && range.contains(&v)) {
                return Err(invalid(
                    field,
                    format!(
                        "must be a temperature from {MIN_ELASTOMER_TEMPERATURE_C} to {MAX_ELASTOMER_TEMPERATURE_C} °C (got {v})"
                    ),
                ));
            }
        }
        if self.to_c < self.from_c {
            return Err(invalid(
                "to_c",
                format!(
                    "must be at least from_c, {} °C (got {})",
                    self.from_c, self.to_c
                ),
            ));
        }
        let steps = (self.to_c - self.from_c) / self.step_c;
        if !(self.step_c.is_finite() && self.step_c > 0.0 && steps < MAX_SWEEP_POINTS as f64) {
            return Err(invalid(
                "step_c",
                format!(
                    "must be > 0 °C and give at most {MAX_SWEEP_POINTS} temperatures (got {})",
                    self.step_c
                ),
            ));
        }
        let n = (steps + 1e-9).floor() as usize;
        Ok((0..=n)
            .map(|i| self.from_c + i as f64 * self.step_c)
            .collect())
    }
}

/// One absorber mass of the damper and the elastomer it sits on at the reference temperature.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct Absorber {
    /// Mass per bay, kg.
    pub mass_kg: f64,
    /// Its natural frequency at the reference temperature, Hz (the tuning it has; `None` when
    /// 10 Hz–20 kHz holds no resonance).
    pub reference_natural_frequency_hz: Option<f64>,
    /// The elastomer it sits on at the reference temperature, per bay (tuned).
    pub elastomer: Elastomer,
}

/// The absorbers at one temperature.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct TemperatureRow {
    /// Elastomer temperature, °C.
    pub temperature_c: f64,
    /// Shift factor a_T of the relaxation times (1 at the reference temperature).
    pub shift_factor: f64,
    /// Factor on the static stiffness k_d (T/T_ref in kelvin with entropic elasticity).
    pub static_stiffness_ratio: f64,
    /// Natural frequency of each absorber mass on its shifted elastomer on a rigid rail, Hz:
    /// the root of Re k*_T(2πf) = m (2πf)² (`None`: none in 10 Hz–20 kHz).
    pub natural_frequency_hz: Vec<Option<f64>>,
    /// The elastomer's loss factor Im k*_T/k_d,T (the paper's definition, k_d at this
    /// temperature) at each absorber's natural frequency.
    pub loss_factor: Vec<Option<f64>>,
}

/// The absorbers of a track's damper against the elastomer temperature.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct AbsorberTemperatureReport {
    /// The damper design.
    pub damper: DamperDesign,
    /// The elastomer's temperature dependence (reference temperature, shift law, static
    /// stiffness).
    pub shift: TemperatureShift,
    /// The temperature the track itself sets (a job's `track.elastomer_temperature_c`), °C.
    pub track_temperature_c: f64,
    /// The absorber masses (one; two for `two_frequency`).
    pub absorbers: Vec<Absorber>,
    /// One row per temperature of the sweep.
    pub rows: Vec<TemperatureRow>,
}

/// The absorber masses of `track`'s damper with their elastomers tuned at the reference
/// temperature; an error naming `damper` for a track without one.
fn absorbers(track: &TrackParams) -> Result<Vec<Absorber>, AbsorberReportError> {
    let d = &track.damper;
    let bay = track.sleeper_spacing_m;
    let pairs: Vec<(f64, Elastomer)> = match d.design {
        DamperDesign::None => {
            return Err(invalid(
                "damper",
                "the track has no damper: give lumped_mass, discrete_beam, continuous_beam or \
                 two_frequency"
                    .to_string(),
            ));
        }
        DamperDesign::TwoFrequency => {
            let scales = d.two_frequency.elastomer_scales(&d.elastomer);
            d.two_frequency
                .masses_kg
                .iter()
                .zip(scales)
                .map(|(&m, s)| (m, d.elastomer.scaled(s)))
                .collect()
        }
        _ => d
            .absorber_mass_per_bay_kg(bay)
            .map(|m| vec![(m, d.reference_tuned_elastomer(bay))])
            .unwrap_or_default(),
    };
    Ok(pairs
        .into_iter()
        .map(|(mass_kg, elastomer)| Absorber {
            mass_kg,
            reference_natural_frequency_hz: rigid_rail_resonance_hz(&elastomer, mass_kg),
            elastomer,
        })
        .collect())
}

/// The report of `track`'s damper over `sweep` (the track validated first; its errors name
/// `track`).
pub fn absorber_temperature_report(
    track: &TrackParams,
    sweep: &TemperatureSweep,
) -> Result<AbsorberTemperatureReport, AbsorberReportError> {
    track
        .validate()
        .map_err(|e| invalid("track", e.to_string()))?;
    let temperatures = sweep.temperatures_c()?;
    let absorbers = absorbers(track)?;
    let shift = track.damper.elastomer_shift;
    let mut rows = Vec::with_capacity(temperatures.len());
    for t in temperatures {
        shift
            .check(t)
            .map_err(|e| invalid("from_c", e.to_string()))?;
        let (mut natural, mut loss) = (Vec::new(), Vec::new());
        for a in &absorbers {
            let e = a.elastomer.at_temperature(&shift, t);
            let f = rigid_rail_resonance_hz(&e, a.mass_kg);
            natural.push(f);
            loss.push(f.map(|f| e.loss_factor(2.0 * std::f64::consts::PI * f)));
        }
        rows.push(TemperatureRow {
            temperature_c: t,
            shift_factor: shift.shift_factor(t),
            static_stiffness_ratio: shift.static_stiffness_ratio(t),
            natural_frequency_hz: natural,
            loss_factor: loss,
        });
    }
    Ok(AbsorberTemperatureReport {
        damper: track.damper.design,
        shift,
        track_temperature_c: track.damper.elastomer_temperature_c,
        absorbers,
        rows,
    })
}
