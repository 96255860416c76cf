//! `GET /v1/jobs/{id}/spectra?quantity=roughness|growth|force&train=…&wheel=leading|trailing`:
//! a band × iteration matrix for heat maps and waterfall charts, decoded from the exact BLOBs.
//! Non-finite values (e.g. the level of an empty band) are sent as JSON `null`.

use axum::Router;
use axum::extract::State;
use axum::response::{IntoResponse, Response};
use axum::routing::get;
use serde::{Deserialize, Serialize};

use crate::physics::bands::{BAND_COUNT, nominal_centres_m};
use crate::service::error::ApiError;
use crate::service::extract::{ApiQuery, IdPath, JobIdPath};
use crate::service::state::AppState;
use crate::service::store::{JobId, SpectraRow, Wheel};

/// Routes of this resource.
pub fn routes() -> Router<AppState> {
    Router::new().route("/v1/jobs/{id}/spectra", get(spectra))
}

/// Which spectrum.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Deserialize, Serialize, Default)]
#[serde(rename_all = "snake_case")]
pub enum Quantity {
    /// Roughness band levels, dB re 1 µm.
    #[default]
    Roughness,
    /// Growth rates since the start, per wheel passage.
    Growth,
    /// Dynamic contact force band levels, dB re 1 N.
    Force,
}

#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
struct SpectraQuery {
    quantity: Option<Quantity>,
    train: Option<String>,
    wheel: Option<Wheel>,
}

/// A band × iteration matrix.
#[derive(Serialize, Debug)]
pub struct Matrix {
    job_id: JobId,
    quantity: Quantity,
    unit: &'static str,
    #[serde(skip_serializing_if = "Option::is_none")]
    train: Option<String>,
    #[serde(skip_serializing_if = "Option::is_none")]
    wheel: Option<Wheel>,
    /// Row labels: nominal band centre wavelengths, m (longest first).
    wavelength_m: Vec<f64>,
    /// Column labels: iteration numbers.
    iterations: Vec<i64>,
    /// Wheel passages after each iteration.
    cumulative_passes: Vec<f64>,
    /// `values[band][column]`; non-finite values are `null`.
    values: Vec<Vec<Option<f64>>>,
}

fn finite(v: f64) -> Option<f64> {
    v.is_finite().then_some(v)
}

/// Builds the matrix: `pick(row)` returns the 20 band values of one iteration.
pub fn matrix(
    rows: &[SpectraRow],
    pick: impl Fn(&SpectraRow) -> Option<&[f64]>,
) -> (Vec<i64>, Vec<f64>, Vec<Vec<Option<f64>>>) {
    let mut values: Vec<Vec<Option<f64>>> = (0..BAND_COUNT)
        .map(|_| Vec::with_capacity(rows.len()))
        .collect();
    let mut iterations = Vec::with_capacity(rows.len());
    let mut passes = Vec::with_capacity(rows.len());
    for r in rows {
        let bands = pick(r);
        iterations.push(r.iteration);
        passes.push(r.cumulative_passes);
        for (b, col) in values.iter_mut().enumerate() {
            col.push(bands.and_then(|v| v.get(b)).copied().and_then(finite));
        }
    }
    (iterations, passes, values)
}

async fn spectra(
    State(state): State<AppState>,
    IdPath(id): JobIdPath,
    ApiQuery(q): ApiQuery<SpectraQuery>,
) -> Result<Response, ApiError> {
    let job = state.store.job(&id).await?;
    let quantity = q.quantity.unwrap_or_default();
    let (train, wheel, unit) = match quantity {
        Quantity::Roughness | Quantity::Growth => {
            if q.train.is_some() || q.wheel.is_some() {
                return Err(ApiError::BadRequest(
                    "train and wheel apply to quantity=force only".to_string(),
                ));
            }
            let unit = if quantity == Quantity::Roughness {
                "dB re 1 µm"
            } else {
                "1/wheel passage"
            };
            (None, None, unit)
        }
        Quantity::Force => {
            let labels = job.train_labels()?;
            let index = match &q.train {
                Some(t) => labels.iter().position(|l| l == t).ok_or_else(|| {
                    ApiError::BadRequest(format!(
                        "train {t:?} is not in this job (trains: {})",
                        labels.join(", ")
                    ))
                })?,
                None if labels.len() == 1 => 0,
                None => {
                    return Err(ApiError::BadRequest(format!(
                        "quantity=force needs train= (one of: {})",
                        labels.join(", ")
                    )));
                }
            };
            (
                Some((index, labels[index].clone())),
                Some(q.wheel.unwrap_or_default()),
                "dB re 1 N",
            )
        }
    };
    let rows = state.store.spectra(&id).await?;
    let (iterations, cumulative_passes, values) = match (&train, wheel) {
        (Some((t, _)), Some(w)) => matrix(&rows, |r| r.force(*t, w)),
        _ if quantity == Quantity::Growth => matrix(&rows, |r| Some(r.growth_per_pass.as_slice())),
        _ => matrix(&rows, |r| Some(r.roughness_db.as_slice())),
    };
    Ok(axum::Json(Matrix {
        job_id: id,
        quantity,
        unit,
        train: train.map(|(_, l)| l),
        wheel,
        wavelength_m: nominal_centres_m().to_vec(),
        iterations,
        cumulative_passes,
        values,
    })
    .into_response())
}
