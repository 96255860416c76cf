//! `/v1/calibrations`: the wear coefficient K fitted to two measured records of one site
//! ([`crate::engine::calibrate`]). `POST` a JSON request naming the two stored records, the
//! traffic between them (wheel passages, or days of the spec's trains per day) and the site's
//! track and traffic spec; the fit is computed on the admission-controlled pool and stored.
//! `GET /v1/calibrations/{id}` (the fit), `/chart.svg` (measured and predicted growth per
//! band), `GET /v1/calibrations` (list), `DELETE`. A job uses a calibration's K through
//! `wear_calibration: {"id": …}` ([`resolve_calibration`]).

use axum::Router;
use axum::extract::State;
use axum::http::{HeaderValue, StatusCode, header};
use axum::response::{IntoResponse, Response};
use axum::routing::get;
use serde::{Deserialize, Serialize};

use crate::chart::{Figure, LegendCorner, Panel, Series, XAxis};
use crate::engine::calibrate::{
    Calibration, CalibrationError, CalibrationInput, MAX_CALIBRATION_SEEDS, MeasuredPair, calibrate,
};
use crate::engine::spec::{JobSpec, MeasuredMode, MeasuredRoughness, parse_with_path};
use crate::physics::bands::nominal_centres_m;
use crate::physics::measured::ProcessingParams;
use crate::service::error::ApiError;
use crate::service::extract::{ApiPath, ApiQuery, JsonBody, PageQuery, listed};
use crate::service::state::AppState;
use crate::service::store::{
    CalibrationId, CalibrationRow, NewCalibration, RecordId, StoreError, rfc3339,
};

/// Routes that compute (the POST): behind the per-client rate limit.
pub fn costly() -> Router<AppState> {
    Router::new().route("/v1/calibrations", axum::routing::post(submit))
}

/// The other routes of this resource.
pub fn routes() -> Router<AppState> {
    Router::new()
        .route("/v1/calibrations", get(list))
        .route("/v1/calibrations/{id}", get(show).delete(remove))
        .route("/v1/calibrations/{id}/chart.svg", get(chart))
}

/// The traffic between the two records: wheel passages, or days of the spec's traffic (which
/// must then give trains per day).
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Between {
    /// Wheel passages over the site between the records (1 to 1e9).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub wheel_passages: Option<f64>,
    /// Days between the records (0 to 36 500); the passages are days × the spec's wheel
    /// passages per day.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub days: Option<f64>,
}

/// A calibration request.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct CalibrationRequest {
    /// Name (at most 200 characters; default `calibration`).
    #[serde(default)]
    pub name: Option<String>,
    /// Id of the earlier record (`/v1/roughness/{id}`).
    pub before: String,
    /// Id of the later record (processed with the same parameters).
    pub after: String,
    /// The traffic between them.
    pub between: Between,
    /// How the prediction starts from the earlier record: `profile` (default: its processed
    /// profile over the result window, which needs a record at least as long as the window
    /// and its pre-filter zones) or `spectrum` (its spectrum with seeded random phases).
    #[serde(default)]
    pub mode: Option<MeasuredMode>,
    /// Roughness seeds of the predictions (1 to 10; default the spec's seed in mode
    /// `profile`, seeds 1–3 in mode `spectrum`).
    #[serde(default)]
    pub seeds: Option<Vec<u64>>,
    /// The site's track, traffic and model choices (every field optional; its
    /// `wear.coefficient` is the reference K₀ of the search; `initial_roughness`,
    /// `iterations` and `passes_per_iteration` are set by the calibration).
    #[serde(default)]
    pub spec: JobSpec,
}

#[derive(Serialize)]
struct CalibrationView {
    id: CalibrationId,
    name: String,
    created_at: String,
    before: String,
    after: String,
    mode: MeasuredMode,
    between: Between,
    #[serde(flatten)]
    fit: Calibration,
    links: Links,
}

#[derive(Serialize)]
struct Links {
    #[serde(rename = "self")]
    this: String,
    chart: String,
}

/// The stored request and fit of a calibration row.
fn parts(row: &CalibrationRow) -> Result<(CalibrationRequest, Calibration), ApiError> {
    let bad = |what: &str, e: serde_json::Error| {
        ApiError::Internal(format!("stored {what} of calibration {}: {e}", row.id))
    };
    let req = serde_json::from_str(&row.request_json).map_err(|e| bad("request", e))?;
    let fit = serde_json::from_str(&row.result_json).map_err(|e| bad("fit", e))?;
    Ok((req, fit))
}

fn view(row: &CalibrationRow) -> Result<CalibrationView, ApiError> {
    let (req, fit) = parts(row)?;
    let this = format!("/v1/calibrations/{}", row.id);
    Ok(CalibrationView {
        id: row.id,
        name: row.name.clone(),
        created_at: rfc3339(row.created_ms),
        before: req.before,
        after: req.after,
        mode: req.mode.unwrap_or(MeasuredMode::Profile),
        between: req.between,
        fit,
        links: Links {
            chart: format!("{this}/chart.svg"),
            this,
        },
    })
}

fn field_error(field: &str, message: impl Into<String>) -> ApiError {
    ApiError::Validation {
        field: field.to_string(),
        message: message.into(),
    }
}

/// The band levels and processing parameters of a stored record (422 naming `field` if it
/// is not stored).
async fn record_levels(
    state: &AppState,
    field: &str,
    raw_id: &str,
) -> Result<(Vec<Option<f64>>, ProcessingParams), ApiError> {
    let id: RecordId = raw_id.parse().map_err(|_| {
        field_error(
            field,
            format!("{raw_id:?} is not the id of a stored record"),
        )
    })?;
    let row = match state.store.roughness(&id).await {
        Ok(r) => r,
        Err(StoreError::NotFound(_)) => {
            return Err(field_error(
                field,
                format!("no stored roughness record {id}"),
            ));
        }
        Err(e) => return Err(e.into()),
    };
    #[derive(Deserialize)]
    struct Report {
        spectrum: Spectrum,
        params: ProcessingParams,
    }
    #[derive(Deserialize)]
    struct Spectrum {
        level_db: Vec<Option<f64>>,
    }
    let rep: Report = serde_json::from_str(&row.report_json)
        .map_err(|e| ApiError::Internal(format!("stored report of record {id}: {e}")))?;
    Ok((rep.spectrum.level_db, rep.params))
}

/// Parses and checks a request body: the request, normalised (mode and seeds filled in).
fn parse_request(body: &[u8]) -> Result<CalibrationRequest, ApiError> {
    let text = std::str::from_utf8(body).map_err(|_| field_error("", "the body is not UTF-8"))?;
    let mut req: CalibrationRequest = parse_with_path(text).map_err(|e| ApiError::Validation {
        field: e.field,
        message: e.message,
    })?;
    let name = req.name.get_or_insert_with(|| "calibration".to_string());
    if name.chars().count() > 200 {
        return Err(field_error("name", "at most 200 characters"));
    }
    let mode = *req.mode.get_or_insert(MeasuredMode::Profile);
    let seeds = req.seeds.get_or_insert_with(|| match mode {
        MeasuredMode::Profile => vec![req.spec.initial_roughness.seed],
        MeasuredMode::Spectrum => vec![1, 2, 3],
    });
    if seeds.is_empty() || seeds.len() > MAX_CALIBRATION_SEEDS {
        return Err(field_error(
            "seeds",
            format!("must list 1 to {MAX_CALIBRATION_SEEDS} seeds"),
        ));
    }
    match (req.between.wheel_passages, req.between.days) {
        (Some(_), Some(_)) | (None, None) => {
            return Err(field_error(
                "between",
                "give exactly one of wheel_passages and days",
            ));
        }
        (Some(n), None) if !(n.is_finite() && (1.0..=1e9).contains(&n)) => {
            return Err(field_error(
                "between.wheel_passages",
                format!("must be from 1 to 1e9 (got {n})"),
            ));
        }
        (None, Some(d)) if !(d.is_finite() && d > 0.0 && d <= 36_500.0) => {
            return Err(field_error(
                "between.days",
                format!("must be above 0 and at most 36500 (got {d})"),
            ));
        }
        _ => {}
    }
    if req.before == req.after {
        return Err(field_error(
            "after",
            "must be a different record from before (the growth between them is fitted)",
        ));
    }
    Ok(req)
}

async fn submit(
    State(state): State<AppState>,
    JsonBody(body): JsonBody,
) -> Result<Response, ApiError> {
    let req = parse_request(&body)?;
    let (before_db, before_params) = record_levels(&state, "before", &req.before).await?;
    let (after_db, after_params) = record_levels(&state, "after", &req.after).await?;
    if before_params != after_params {
        return Err(field_error(
            "after",
            "the two records must be processed with the same parameters (upload them with \
             the same query options), so that their difference is the growth",
        ));
    }
    let mut spec = req.spec.clone();
    let mode = req.mode.unwrap_or(MeasuredMode::Profile);
    spec.initial_roughness.measured = Some(MeasuredRoughness {
        record: req.before.clone(),
        mode,
        data: None,
    });
    spec.initial_roughness.levels_db = None;
    let scenario = spec.validate().map_err(|e| ApiError::Validation {
        field: format!("spec.{}", e.field),
        message: e.message,
    })?;
    let scenario =
        super::resolve::resolve_stored(&state, scenario, &mut super::resolve::Resolved::default())
            .await
            .map_err(|e| match e {
                ApiError::Validation { field, message }
                    if field.starts_with("initial_roughness") =>
                {
                    field_error("before", message)
                }
                ApiError::Validation { field, message } => {
                    field_error(&format!("spec.{field}"), message)
                }
                other => other,
            })?;
    let wheel_passages = match (req.between.wheel_passages, req.between.days) {
        (Some(n), _) => n,
        (None, Some(d)) => match scenario.wheel_passages_per_day {
            Some(p) => d * p,
            None => {
                return Err(field_error(
                    "between.days",
                    "days need the traffic per day: give every spec.traffic entry \
                     trains_per_day (or give between.wheel_passages)",
                ));
            }
        },
        (None, None) => {
            return Err(field_error(
                "between",
                "give exactly one of wheel_passages and days",
            ));
        }
    };
    let input = CalibrationInput {
        spec: scenario.spec,
        measured: MeasuredPair {
            before_db,
            after_db,
            processing: before_params,
        },
        wheel_passages,
        seeds: req.seeds.clone().unwrap_or_default(),
    };
    let contexts = state.contexts.clone();
    let fit = state
        .admission
        .run(move |interrupt| calibrate(&input, &contexts, 1, interrupt))
        .await?
        .map_err(|e| match e {
            CalibrationError::Invalid { field, message } => ApiError::Validation { field, message },
            other => ApiError::Internal(format!("calibration: {other}")),
        })?;
    let request_json =
        serde_json::to_string(&req).map_err(|e| ApiError::Internal(format!("request: {e}")))?;
    let result_json =
        serde_json::to_string(&fit).map_err(|e| ApiError::Internal(format!("fit: {e}")))?;
    let row = state
        .store
        .insert_calibration(NewCalibration {
            name: req.name.clone().unwrap_or_default(),
            request_json,
            result_json,
            coefficient: fit.coefficient_kg_per_n_m,
        })
        .await?;
    let mut r = (StatusCode::CREATED, axum::Json(view(&row)?)).into_response();
    if let Ok(v) = HeaderValue::from_str(&format!("/v1/calibrations/{}", row.id)) {
        r.headers_mut().insert(header::LOCATION, v);
    }
    Ok(r)
}

/// The calibration id of a path (text that is not a UUID names no calibration: 404).
fn calibration_id(raw: &str) -> Result<CalibrationId, ApiError> {
    raw.parse()
        .map_err(|_| ApiError::NotFound(format!("calibration {raw}")))
}

async fn list(
    State(state): State<AppState>,
    ApiQuery(q): ApiQuery<PageQuery>,
) -> Result<Response, ApiError> {
    let page = q.page(20, 100)?;
    let rows = state
        .store
        .list_calibrations(page.cursor, page.limit)
        .await?;
    Ok(axum::Json(listed(&page, &rows, |r| r.seq, view)?).into_response())
}

async fn show(
    State(state): State<AppState>,
    ApiPath(id): ApiPath<String>,
) -> Result<Response, ApiError> {
    let row = state.store.calibration(&calibration_id(&id)?).await?;
    Ok(axum::Json(view(&row)?).into_response())
}

async fn remove(
    State(state): State<AppState>,
    ApiPath(id): ApiPath<String>,
) -> Result<Response, ApiError> {
    state
        .store
        .delete_calibration(&calibration_id(&id)?)
        .await?;
    Ok(StatusCode::NO_CONTENT.into_response())
}

/// Measured and predicted growth per fitted band.
fn figure(name: &str, fit: &Calibration) -> Figure {
    let centres = nominal_centres_m();
    let index = |w: f64| {
        centres
            .iter()
            .position(|c| (c / w - 1.0).abs() < 1e-6)
            .unwrap_or(0) as f64
    };
    let series =
        |label: &str, colour, f: &dyn Fn(&crate::engine::calibrate::CalibrationBand) -> f64| {
            Series {
                label: label.into(),
                points: fit
                    .bands
                    .iter()
                    .map(|b| (index(b.wavelength_m), f(b)))
                    .collect(),
                colour,
            }
        };
    Figure {
        name: "calibration".into(),
        title: String::new(),
        panels: vec![Panel {
            caption: format!(
                "Calibration {name}: K = {:.3e} kg/(N m), growth over {:.3e} wheel passages",
                fit.coefficient_kg_per_n_m, fit.wheel_passages
            ),
            x_axis: XAxis::Wavelength,
            x_desc: "Wavelength (m), one-third-octave bands".into(),
            y_desc: "Roughness growth (dB)".into(),
            series: vec![
                series("measured", 2, &|b| b.measured_growth_db),
                series("predicted at the fitted K", 0, &|b| b.predicted_growth_db),
            ],
            markers: vec![],
            y_floor: None,
            legend: LegendCorner::UpperRight,
            overlay: Default::default(),
        }],
    }
}

async fn chart(
    State(state): State<AppState>,
    ApiPath(id): ApiPath<String>,
) -> Result<Response, ApiError> {
    let id = calibration_id(&id)?;
    let row = state.store.calibration(&id).await?;
    let (_, fit) = parts(&row)?;
    super::svg::band_chart(&figure(&row.name, &fit), &format!("calibration {id}"))
}
