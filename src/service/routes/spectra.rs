//! `GET /v1/jobs/{id}/spectra?quantity=roughness|growth|force&train=…&wheel=…&format=json|csv`:
//! band × iteration matrices for heat maps and waterfall charts, decoded from the exact BLOBs.
//! Non-finite values (e.g. the level of an empty band) are sent as JSON `null` (empty in CSV).
//!
//! One answer can hold every series a dashboard needs: `quantity=force` with `train=all` (or
//! no `train` on a job of several trains) and `wheel=both` gives every train's leading and
//! trailing wheel, one entry of `series` each. A roughness answer also carries the job's
//! initial roughness (iteration 0) and the ISO 3095 limit, per band, so that a chart of the
//! rail against its limit needs one request. With `format=csv` the same numbers come as one
//! line per series, iteration and band (the initial roughness and the limit as series of
//! their own).
//!
//! The initial roughness is computed on request (on the admission-controlled pool, cached per
//! job), so this route is among the costly ones.

use axum::Router;
use axum::extract::State;
use axum::response::{IntoResponse, Response};
use axum::routing::get;
use serde::{Deserialize, Serialize};

use crate::physics::bands::{BAND_COUNT, ISO3095_LIMIT_DB, nominal_centres_m};
use crate::service::error::ApiError;
use crate::service::extract::{ApiQuery, Format, IdPath, JobIdPath, csv_answer};
use crate::service::state::AppState;
use crate::service::store::{JobId, SpectraRow, Wheel};

/// Routes of this resource (a roughness answer computes the initial roughness: behind the
/// per-client rate limit).
pub fn costly() -> Router<AppState> {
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

impl Quantity {
    fn name(self) -> &'static str {
        match self {
            Quantity::Roughness => "roughness",
            Quantity::Growth => "growth",
            Quantity::Force => "force",
        }
    }

    fn unit(self) -> &'static str {
        match self {
            Quantity::Roughness => "dB re 1 µm",
            Quantity::Growth => "1/wheel passage",
            Quantity::Force => "dB re 1 N",
        }
    }
}

/// `wheel=`: one wheel of the pair, or both.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Deserialize, Default)]
#[serde(rename_all = "snake_case")]
enum WheelChoice {
    #[default]
    Leading,
    Trailing,
    Both,
}

impl WheelChoice {
    fn wheels(self) -> &'static [Wheel] {
        match self {
            WheelChoice::Leading => &[Wheel::Leading],
            WheelChoice::Trailing => &[Wheel::Trailing],
            WheelChoice::Both => &[Wheel::Leading, Wheel::Trailing],
        }
    }
}

#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
struct SpectraQuery {
    quantity: Option<Quantity>,
    /// A train label of the job, or `all`.
    train: Option<String>,
    wheel: Option<WheelChoice>,
    format: Option<Format>,
}

/// The `train=` value that asks for every train of the job.
const ALL_TRAINS: &str = "all";

/// One band × iteration matrix of the answer.
#[derive(Serialize, Debug)]
pub struct Series {
    /// Train label (force only).
    #[serde(skip_serializing_if = "Option::is_none")]
    train: Option<String>,
    /// Wheel of the pair (force only).
    #[serde(skip_serializing_if = "Option::is_none")]
    wheel: Option<Wheel>,
    /// `values[band][column]`; non-finite values are `null`.
    values: Vec<Vec<Option<f64>>>,
}

/// The answer: the matrices of the asked quantity, sharing their row and column labels.
#[derive(Serialize, Debug)]
pub struct Matrix {
    job_id: JobId,
    quantity: Quantity,
    unit: &'static str,
    /// The one series' train, when the answer has one series (force).
    #[serde(skip_serializing_if = "Option::is_none")]
    train: Option<String>,
    /// The one series' wheel, when the answer has one series (force).
    #[serde(skip_serializing_if = "Option::is_none")]
    wheel: Option<Wheel>,
    /// Row labels: nominal band centre wavelengths, m (longest first).
    wavelength_m: Vec<f64>,
    /// Column labels: iteration numbers.
    iterations: Vec<i64>,
    /// Wheel passages after each iteration.
    cumulative_passes: Vec<f64>,
    /// The one series' `values[band][column]`, when the answer has one series.
    #[serde(skip_serializing_if = "Option::is_none")]
    values: Option<Vec<Vec<Option<f64>>>>,
    /// Every series of the answer (also when there is one).
    series: Vec<Series>,
    /// Roughness only: the job's initial roughness per band (iteration 0), dB re 1 µm.
    #[serde(skip_serializing_if = "Option::is_none")]
    initial_db: Option<Vec<Option<f64>>>,
    /// Roughness only: the ISO 3095:2013 limit per band, dB re 1 µm.
    #[serde(skip_serializing_if = "Option::is_none")]
    limit_db: Option<Vec<f64>>,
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

/// The (train index, label) pairs `train=` selects among the job's `labels`.
fn trains_of(train: Option<&str>, labels: &[String]) -> Result<Vec<(usize, String)>, ApiError> {
    let all = || labels.iter().cloned().enumerate().collect();
    match train {
        None | Some(ALL_TRAINS) => Ok(all()),
        Some(t) => labels
            .iter()
            .position(|l| l == t)
            .map(|i| vec![(i, t.to_string())])
            .ok_or_else(|| {
                ApiError::BadRequest(format!(
                    "train {t:?} is not in this job (trains: {}, or {ALL_TRAINS})",
                    labels.join(", ")
                ))
            }),
    }
}

async fn spectra(
    State(state): State<AppState>,
    IdPath(id): JobIdPath,
    ApiQuery(q): ApiQuery<SpectraQuery>,
) -> Result<Response, ApiError> {
    let job = state.store.job(&id).await?;
    let quantity = q.quantity.unwrap_or_default();
    if quantity != Quantity::Force && (q.train.is_some() || q.wheel.is_some()) {
        return Err(ApiError::BadRequest(
            "train and wheel apply to quantity=force only".to_string(),
        ));
    }
    let rows = state.store.spectra(&id).await?;
    let mut series = Vec::new();
    let mut columns = None;
    let mut push = |train, wheel, (its, passes, values)| {
        columns.get_or_insert((its, passes));
        series.push(Series {
            train,
            wheel,
            values,
        });
    };
    match quantity {
        Quantity::Roughness => push(None, None, matrix(&rows, |r| Some(&r.roughness_db[..]))),
        Quantity::Growth => push(None, None, matrix(&rows, |r| Some(&r.growth_per_pass[..]))),
        Quantity::Force => {
            let labels = job.train_labels()?;
            for (t, label) in trains_of(q.train.as_deref(), &labels)? {
                for &w in q.wheel.unwrap_or_default().wheels() {
                    push(
                        Some(label.clone()),
                        Some(w),
                        matrix(&rows, |r| r.force(t, w)),
                    );
                }
            }
        }
    }
    let (iterations, cumulative_passes) = columns.unwrap_or_default();
    let (initial_db, limit_db) = if quantity == Quantity::Roughness {
        let initial = crate::service::reports::initial_levels(&state, &job).await?;
        (
            Some(initial.iter().copied().map(finite).collect()),
            Some(ISO3095_LIMIT_DB.to_vec()),
        )
    } else {
        (None, None)
    };
    let answer = Matrix {
        job_id: id,
        quantity,
        unit: quantity.unit(),
        train: None,
        wheel: None,
        wavelength_m: nominal_centres_m().to_vec(),
        iterations,
        cumulative_passes,
        values: None,
        series,
        initial_db,
        limit_db,
    };
    Ok(match q.format.unwrap_or_default() {
        Format::Json => axum::Json(answer.with_single_series()).into_response(),
        Format::Csv => csv_answer(answer.to_csv()),
    })
}

impl Matrix {
    /// With one series, its train, wheel and values also at the top (the answer's shape
    /// before `series` existed).
    fn with_single_series(mut self) -> Self {
        if let [one] = self.series.as_slice() {
            self.train = one.train.clone();
            self.wheel = one.wheel;
            self.values = Some(one.values.clone());
        }
        self
    }

    /// One line per series, iteration and band: `series,train,wheel,iteration,
    /// cumulative_passes,wavelength_m,value,unit`; the initial roughness is `initial`
    /// at iteration 0, the limit is `iso3095_limit` with empty iteration columns.
    pub fn to_csv(&self) -> String {
        let mut out = String::from(
            "series,train,wheel,iteration,cumulative_passes,wavelength_m,value,unit\n",
        );
        let num = |v: Option<f64>| v.map(|x| x.to_string()).unwrap_or_default();
        let name = self.quantity.name();
        let unit = self.unit;
        if let Some(initial) = &self.initial_db {
            for (b, v) in initial.iter().enumerate() {
                let l = self.wavelength_m[b];
                out += &format!("initial,,,0,0,{l},{},{unit}\n", num(*v));
            }
        }
        for s in &self.series {
            let train = s.train.as_deref().unwrap_or("");
            let wheel = match s.wheel {
                Some(Wheel::Leading) => "leading",
                Some(Wheel::Trailing) => "trailing",
                None => "",
            };
            for (c, (it, passes)) in self
                .iterations
                .iter()
                .zip(&self.cumulative_passes)
                .enumerate()
            {
                for (b, row) in s.values.iter().enumerate() {
                    let l = self.wavelength_m[b];
                    let v = num(row.get(c).copied().flatten());
                    out += &format!("{name},{train},{wheel},{it},{passes},{l},{v},{unit}\n");
                }
            }
        }
        if let Some(limit) = &self.limit_db {
            for (b, v) in limit.iter().enumerate() {
                let l = self.wavelength_m[b];
                out += &format!("iso3095_limit,,,,,{l},{v},{unit}\n");
            }
        }
        out
    }
}
