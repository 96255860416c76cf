//! `GET /v1/jobs/{id}/noise?margin_db=`: the rolling noise of a job's rail over its history
//! ([`crate::engine::noise`], docs/noise.md) — per iteration (0: the initial roughness),
//! per train, per band and component (rail, sleepers; the wheel is labelled as not
//! modelled) — and when the noise first rises by `margin_db` (default 3 dB) over its initial
//! level, in wheel passages and, where the traffic gives trains per day, days. Computed on
//! request from the stored roughness spectra (nothing is stored: the noise is a deterministic
//! function of them and of the job's spec), with the track's decay rate and contact response
//! computed once per track on the admission-controlled pool and cached.

use axum::Router;
use axum::extract::State;
use axum::response::{IntoResponse, Response};
use axum::routing::get;
use serde::{Deserialize, Serialize};

use crate::engine::noise::{NoiseIteration, NoiseRise, noise_rise};
use crate::physics::noise::{NoiseParams, WHEEL_COMPONENT};
use crate::service::error::ApiError;
use crate::service::extract::{ApiQuery, IdPath, JobIdPath};
use crate::service::reports::job_noise_history;
use crate::service::state::AppState;
use crate::service::store::JobId;

/// Routes of this resource (they compute: behind the per-client rate limit).
pub fn costly() -> Router<AppState> {
    Router::new().route("/v1/jobs/{id}/noise", get(show))
}

#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
struct NoiseQuery {
    /// The rise looked for, dB (0.1 to 30; default 3).
    margin_db: Option<f64>,
}

/// Allowed range of `margin_db`, dB.
const MARGIN_RANGE_DB: (f64, f64) = (0.1, 30.0);

/// One train at one iteration: levels per band (null where the roughness spectrum does not
/// reach the band's wavelength) and its A-weighted single figures.
#[derive(Serialize)]
struct TrainView {
    label: String,
    rail_power_db: Vec<Option<f64>>,
    sleeper_power_db: Vec<Option<f64>>,
    total_power_db: Vec<Option<f64>>,
    rail_passby_dba: f64,
    sleeper_passby_dba: f64,
    passby_dba: f64,
    day_level_dba: Option<f64>,
}

#[derive(Serialize)]
struct IterationView {
    iteration: u32,
    cumulative_passes: f64,
    day_level_dba: Option<f64>,
    rail_day_level_dba: Option<f64>,
    sleeper_day_level_dba: Option<f64>,
    trains: Vec<TrainView>,
}

#[derive(Serialize)]
struct NoiseView {
    job_id: JobId,
    /// Iterations stored (the history has one more: iteration 0).
    iterations_stored: usize,
    wheel_component: &'static str,
    receiver_distance_m: f64,
    period_s: f64,
    band_centre_hz: Vec<f64>,
    decay_rate_db_per_m: Vec<f64>,
    iterations: Vec<IterationView>,
    /// The rise by `margin_db`.
    rise: NoiseRise,
    /// Days until the followed level rises by 3 dB (whatever `margin_db`).
    days_until_noise_rises_by_3_db: Option<f64>,
}

fn view(h: NoiseIteration) -> IterationView {
    let n = h.noise;
    IterationView {
        iteration: h.iteration,
        cumulative_passes: h.cumulative_passes,
        day_level_dba: n.day_level_dba,
        rail_day_level_dba: n.rail_day_level_dba,
        sleeper_day_level_dba: n.sleeper_day_level_dba,
        trains: n
            .trains
            .into_iter()
            .map(|t| TrainView {
                label: t.label,
                rail_power_db: t.bands.iter().map(|b| b.rail_power_db).collect(),
                sleeper_power_db: t.bands.iter().map(|b| b.sleeper_power_db).collect(),
                total_power_db: t.bands.iter().map(|b| b.total_power_db).collect(),
                rail_passby_dba: t.rail_passby_dba,
                sleeper_passby_dba: t.sleeper_passby_dba,
                passby_dba: t.passby_dba,
                day_level_dba: t.day_level_dba,
            })
            .collect(),
    }
}

async fn show(
    State(state): State<AppState>,
    IdPath(id): JobIdPath,
    ApiQuery(q): ApiQuery<NoiseQuery>,
) -> Result<Response, ApiError> {
    let margin = q.margin_db.unwrap_or(3.0);
    if !(margin.is_finite() && (MARGIN_RANGE_DB.0..=MARGIN_RANGE_DB.1).contains(&margin)) {
        return Err(ApiError::Validation {
            field: "margin_db".into(),
            message: format!(
                "must be from {} to {} dB (got {margin})",
                MARGIN_RANGE_DB.0, MARGIN_RANGE_DB.1
            ),
        });
    }
    let job = state.store.job(&id).await?;
    let (track, history, per_day) = job_noise_history(&state, &job).await?;
    let params = NoiseParams::default();
    let rise = noise_rise(&history, margin, per_day);
    let three = noise_rise(&history, 3.0, per_day).days;
    Ok(axum::Json(NoiseView {
        job_id: id,
        iterations_stored: history.len().saturating_sub(1),
        wheel_component: WHEEL_COMPONENT,
        receiver_distance_m: params.receiver_distance_m,
        period_s: params.period_s,
        band_centre_hz: track.band_centre_hz.clone(),
        decay_rate_db_per_m: track.decay_rate_db_per_m.clone(),
        iterations: history.into_iter().map(view).collect(),
        rise,
        days_until_noise_rises_by_3_db: three,
    })
    .into_response())
}
