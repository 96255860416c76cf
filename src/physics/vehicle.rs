//! Trains (docs/model.md §4, the paper's Table 1): speed, unsprung mass, static load, wheel spacing.

use serde::{Deserialize, Serialize};

/// One train type as the interaction model sees it: two uncoupled unsprung wheel masses on the
/// same rail, each under its static load.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Train {
    /// Speed V, m/s.
    pub speed_m_s: f64,
    /// Unsprung mass per wheel m_w, kg.
    pub unsprung_mass_kg: f64,
    /// Static wheel load P, N.
    pub static_load_n: f64,
    /// Distance between the two wheels on the rail, m.
    pub wheel_spacing_m: f64,
    /// Wheel rolling radius R, m (contact geometry and wear).
    #[serde(default = "default_radius")]
    pub wheel_radius_m: f64,
}

fn default_radius() -> f64 {
    0.46
}

/// The paper's three trains.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum TrainKind {
    /// Freight: 29.44 m/s, 488.5 kg, 100 kN, 1.8 m.
    Freight,
    /// Regional: 37.78 m/s, 702.5 kg, 60 kN, 2.5 m.
    Regional,
    /// ICE: 43.06 m/s, 782 kg, 60 kN, 2.5 m.
    Ice,
}

impl TrainKind {
    /// All three, in the paper's order.
    pub const ALL: [TrainKind; 3] = [TrainKind::Freight, TrainKind::Regional, TrainKind::Ice];

    /// The train's parameters (docs/model.md §4).
    pub fn train(self) -> Train {
        let (v, m, p, s) = match self {
            TrainKind::Freight => (29.44, 488.5, 100e3, 1.8),
            TrainKind::Regional => (37.78, 702.5, 60e3, 2.5),
            TrainKind::Ice => (43.06, 782.0, 60e3, 2.5),
        };
        Train {
            speed_m_s: v,
            unsprung_mass_kg: m,
            static_load_n: p,
            wheel_spacing_m: s,
            wheel_radius_m: default_radius(),
        }
    }

    /// Name on the command line and in JSON.
    pub fn name(self) -> &'static str {
        match self {
            TrainKind::Freight => "freight",
            TrainKind::Regional => "regional",
            TrainKind::Ice => "ice",
        }
    }
}

/// Why a train is not usable.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
#[error("{field} = {value} is out of range: must be finite and > 0")]
pub struct TrainError {
    /// Field name.
    pub field: &'static str,
    /// Value given.
    pub value: f64,
}

impl Train {
    /// Checks that every field is finite and positive.
    pub fn validate(&self) -> Result<(), TrainError> {
        for (field, value) in [
            ("speed_m_s", self.speed_m_s),
            ("unsprung_mass_kg", self.unsprung_mass_kg),
            ("static_load_n", self.static_load_n),
            ("wheel_spacing_m", self.wheel_spacing_m),
            ("wheel_radius_m", self.wheel_radius_m),
        ] {
            if !(value.is_finite() && value > 0.0) {
                return Err(TrainError { field, value });
            }
        }
        Ok(())
    }
}
