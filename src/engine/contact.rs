//! The contact diagnostic (`railwear contact`, docs/model.md §7.5): the wear response of the
//! quasi-steady and the non-steady tangential contact to a harmonic normal load, side by side,
//! at one wavelength or over the corrugation bands.

use serde::Serialize;

use crate::physics::bands::{corrugation_bands, nominal_centres_m};
use crate::physics::kalker3d::LATERAL_ELEMENTS_RANGE;
use crate::physics::transient::{
    OFFSETS_RANGE, REFERENCE_LENGTH_RANGE_M, strip_reference_length_m,
};
use crate::physics::wear::{TangentialModel, WearParams};
use crate::physics::wear_response::{
    HarmonicLoad, HarmonicWearResponse, LOAD_FLUCTUATION, harmonic_wear_response_at, steady_gain,
};

/// What to compute. Units in the names.
#[derive(Clone, Debug, PartialEq)]
pub struct ContactRequest {
    /// One wavelength, m (0.003 to 1), or `None` for the nominal corrugation band centres
    /// (0.063 to 0.016 m).
    pub wavelength_m: Option<f64>,
    /// Rolling speed V, m/s (1 to 100).
    pub speed_m_s: f64,
    /// Mean wheel load F₀, N (1e3 to 5e5).
    pub mean_load_n: f64,
    /// Wheel radius R, m (0.2 to 0.7).
    pub radius_m: f64,
    /// Contact parameters (friction, creepage, width, E, ν, the non-steady element and
    /// reference length); the tangential model field is ignored (both are computed).
    pub wear: WearParams,
    /// Relative load fluctuation ε of the harmonic load (0.001 to 0.2; default 0.05).
    pub load_fluctuation: f64,
    /// Element along the rail of the 3D model, m (0.1 to 1 mm, 0.5 mm divided by a whole
    /// number), or `None` to leave the 3D model out (it costs seconds per wavelength).
    pub kalker3d_element_m: Option<f64>,
}

impl Default for ContactRequest {
    fn default() -> Self {
        Self {
            wavelength_m: None,
            speed_m_s: 30.0,
            mean_load_n: 100e3,
            radius_m: 0.46,
            wear: WearParams::default(),
            load_fluctuation: LOAD_FLUCTUATION,
            kalker3d_element_m: None,
        }
    }
}

/// A request field out of its range.
#[derive(Debug, thiserror::Error)]
#[error("{field} {message}")]
pub struct ContactRequestError {
    /// The field, as the CLI option without dashes (e.g. `wavelength_m`).
    pub field: &'static str,
    /// What is allowed.
    pub message: String,
}

/// One model's response (see [`HarmonicWearResponse`]).
#[derive(Clone, Copy, Debug, PartialEq, Serialize)]
pub struct ModelResponse {
    /// Gain T: relative wear fluctuation per relative load fluctuation.
    pub gain: f64,
    /// Phase φ, degrees; positive: the wear maximum lags (lies behind) the load maximum.
    pub phase_deg: f64,
    /// Mean wear per passage, m.
    pub mean_wear_per_pass_m: f64,
}

impl From<HarmonicWearResponse> for ModelResponse {
    fn from(r: HarmonicWearResponse) -> Self {
        Self {
            gain: r.gain,
            phase_deg: r.phase_deg,
            mean_wear_per_pass_m: r.mean_wear_m,
        }
    }
}

/// Both models at one wavelength.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct ContactRow {
    /// Wavelength λ, m.
    pub wavelength_m: f64,
    /// λ over the contact length 2a at the mean load.
    pub wavelength_over_contact_length: f64,
    /// Carter's quasi-steady model.
    pub quasi_steady: ModelResponse,
    /// The non-steady 2D model.
    pub non_steady: ModelResponse,
    /// Kalker's exact 3D non-steady theory on the model's patch, when asked for.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub kalker3d: Option<ModelResponse>,
    /// The 3D response as a linear filter around Carter's wear (`linear_3d`), with the 3D
    /// model.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub linear_3d: Option<ModelResponse>,
}

/// The diagnostic's answer.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct ContactReport {
    /// Rolling speed, m/s.
    pub speed_m_s: f64,
    /// Mean wheel load, N.
    pub mean_load_n: f64,
    /// Wheel radius, m.
    pub radius_m: f64,
    /// Relative load fluctuation ε of the harmonic load.
    pub load_fluctuation: f64,
    /// Contact semi-length a at the mean load, m.
    pub semi_length_m: f64,
    /// Carter's stick half-length c at the mean load, m.
    pub stick_half_length_m: f64,
    /// Strip element of the non-steady model, m.
    pub non_steady_element_m: f64,
    /// Reference length L of the 2D kernel, m.
    pub reference_length_m: f64,
    /// Shifted strip grids the 2D model averages.
    pub non_steady_offsets: usize,
    /// Element along the rail of the 3D model, m, and its elements across the width, when
    /// the 3D model was computed.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub kalker3d_element_m: Option<f64>,
    #[serde(skip_serializing_if = "Option::is_none")]
    pub kalker3d_lateral_elements: Option<usize>,
    /// The long-wavelength gain of both models, d ln W / d ln F (Carter).
    pub steady_gain: f64,
    /// One row per wavelength, longest first.
    pub rows: Vec<ContactRow>,
}

fn check(
    field: &'static str,
    v: f64,
    lo: f64,
    hi: f64,
    unit: &str,
) -> Result<(), ContactRequestError> {
    if v.is_finite() && (lo..=hi).contains(&v) {
        Ok(())
    } else {
        Err(ContactRequestError {
            field,
            message: format!("must be from {lo} to {hi} {unit} (got {v})"),
        })
    }
}

/// [`check`] for a whole number within `range` (inclusive).
fn check_count(
    field: &'static str,
    v: usize,
    (lo, hi): (usize, usize),
) -> Result<(), ContactRequestError> {
    check(field, v as f64, lo as f64, hi as f64, "")
}

/// The diagnostic: both models at `req.wavelength_m` or at every corrugation band centre.
pub fn contact_report(req: &ContactRequest) -> Result<ContactReport, ContactRequestError> {
    if let Some(l) = req.wavelength_m {
        check("wavelength_m", l, 0.003, 1.0, "m")?;
    }
    check("speed_m_s", req.speed_m_s, 1.0, 100.0, "m/s")?;
    check("mean_load_n", req.mean_load_n, 1e3, 5e5, "N")?;
    check("radius_m", req.radius_m, 0.2, 0.7, "m")?;
    check(
        "element_m",
        req.wear.non_steady_element_m,
        0.03125e-3,
        0.5e-3,
        "m",
    )?;
    if let Some(l) = req.wear.reference_length_m {
        let (lo, hi) = REFERENCE_LENGTH_RANGE_M;
        check("reference_length_m", l, lo, hi, "m")?;
    }
    check("load_fluctuation", req.load_fluctuation, 0.001, 0.2, "")?;
    check_count("offsets", req.wear.non_steady_offsets, OFFSETS_RANGE)?;
    if let Some(h) = req.kalker3d_element_m {
        check("element_3d_m", h, 0.1e-3, 1e-3, "m")?;
        check_count(
            "lateral_elements",
            req.wear.lateral_elements,
            LATERAL_ELEMENTS_RANGE,
        )?;
    }
    let wavelengths: Vec<f64> = match req.wavelength_m {
        Some(l) => vec![l],
        None => {
            let centres = nominal_centres_m();
            corrugation_bands().map(|i| centres[i]).collect()
        }
    };
    let contact = req.wear.contact(req.mean_load_n, req.radius_m);
    let rows = wavelengths
        .iter()
        .map(|&l| {
            let load = HarmonicLoad {
                speed_m_s: req.speed_m_s,
                radius_m: req.radius_m,
                mean_load_n: req.mean_load_n,
                wavelength_m: l,
                load_fluctuation: req.load_fluctuation,
            };
            let at =
                |wear: &WearParams, model| harmonic_wear_response_at(wear, model, &load).into();
            ContactRow {
                wavelength_m: l,
                wavelength_over_contact_length: l / (2.0 * contact.semi_length_m),
                quasi_steady: at(&req.wear, TangentialModel::QuasiSteady),
                non_steady: at(&req.wear, TangentialModel::NonSteady),
                kalker3d: req.kalker3d_element_m.map(|h| {
                    let wear = WearParams {
                        non_steady_element_m: h,
                        ..req.wear
                    };
                    at(&wear, TangentialModel::Kalker3d)
                }),
                linear_3d: req
                    .kalker3d_element_m
                    .map(|_| at(&req.wear, TangentialModel::Linear3d)),
            }
        })
        .collect();
    Ok(ContactReport {
        speed_m_s: req.speed_m_s,
        mean_load_n: req.mean_load_n,
        radius_m: req.radius_m,
        load_fluctuation: req.load_fluctuation,
        semi_length_m: contact.semi_length_m,
        stick_half_length_m: contact.stick_half_length_m,
        non_steady_element_m: req.wear.non_steady_element_m,
        reference_length_m: req.wear.reference_length_m.unwrap_or_else(|| {
            strip_reference_length_m(req.wear.contact_width_m, req.wear.poisson)
        }),
        non_steady_offsets: req.wear.non_steady_offsets,
        kalker3d_element_m: req.kalker3d_element_m,
        kalker3d_lateral_elements: req.kalker3d_element_m.map(|_| req.wear.lateral_elements),
        steady_gain: steady_gain(&req.wear, req.radius_m, req.mean_load_n),
        rows,
    })
}
