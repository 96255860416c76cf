//! `GET /v1/decay?pads=&damper=&tuning_hz=&rail_damping=&loss_factor=`: the vertical track
//! decay rate per one-third-octave band of a canonical track (the JSON of `railwear decay`);
//! `GET /v1/jobs/{id}/decay?rail_damping=&loss_factor=`: the same for the track of a job.
//! Computed on the blocking pool and cached by [`crate::service::reports`].

use axum::Router;
use axum::extract::State;
use axum::response::{IntoResponse, Response};
use axum::routing::get;
use serde::Deserialize;

use crate::engine::decay::{DecayOptions, DecayRequest};
use crate::physics::damper::DamperDesign;
use crate::physics::decay::Positions;
use crate::physics::receptance::RailDamping;
use crate::physics::track::{Pads, RailParams};
use crate::service::error::ApiError;
use crate::service::extract::{ApiQuery, IdPath, JobIdPath};
use crate::service::reports::{canonical_decay, job_decay, stored_scenario};
use crate::service::state::AppState;

/// Routes of this resource.
pub fn routes() -> Router<AppState> {
    Router::new()
        .route("/v1/decay", get(decay))
        .route("/v1/jobs/{id}/decay", get(job_track_decay))
}

/// Rail damping of the frequency-domain solve.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Deserialize, Default)]
#[serde(rename_all = "snake_case")]
enum DampingName {
    StiffnessProportional,
    #[default]
    Hysteretic,
}

/// The options of a query: the rail damping (a hysteretic loss factor, default
/// `default_loss_factor`: the canonical 0.02, or a job's own `track.rail.loss_factor`).
fn options(
    damping: Option<DampingName>,
    loss_factor: Option<f64>,
    positions: Option<Positions>,
    default_loss_factor: f64,
) -> Result<DecayOptions, ApiError> {
    let rail_damping = match (damping.unwrap_or_default(), loss_factor) {
        (DampingName::StiffnessProportional, None) => RailDamping::StiffnessProportional,
        (DampingName::StiffnessProportional, Some(_)) => {
            return Err(ApiError::Validation {
                field: "loss_factor".into(),
                message: "applies to rail_damping=hysteretic only".into(),
            });
        }
        (DampingName::Hysteretic, eta) => {
            let eta = eta.unwrap_or(default_loss_factor);
            if !crate::physics::receptance::is_loss_factor(eta) {
                return Err(ApiError::Validation {
                    field: "loss_factor".into(),
                    message: format!("must be a finite loss factor from 0 to 1 (got {eta})"),
                });
            }
            RailDamping::Hysteretic { loss_factor: eta }
        }
    };
    Ok(DecayOptions {
        rail_damping,
        positions: positions.unwrap_or_default(),
        ..DecayOptions::default()
    })
}

#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
struct DecayQuery {
    pads: Option<Pads>,
    damper: Option<DamperDesign>,
    /// Tuning of a single-frequency damper, Hz.
    tuning_hz: Option<f64>,
    /// Clip length of a lumped or two-frequency absorber, m.
    clip_length_m: Option<f64>,
    rail_damping: Option<DampingName>,
    loss_factor: Option<f64>,
    /// Response positions: `dense` (default) or `en15461`.
    positions: Option<Positions>,
}

async fn decay(
    State(state): State<AppState>,
    ApiQuery(q): ApiQuery<DecayQuery>,
) -> Result<Response, ApiError> {
    let d = DecayRequest::default();
    let req = DecayRequest {
        pads: q.pads.unwrap_or(d.pads),
        damper: q.damper.unwrap_or(d.damper),
        tuning_hz: q.tuning_hz,
        tunings_hz: None,
        clip_length_m: q.clip_length_m,
        options: options(
            q.rail_damping,
            q.loss_factor,
            q.positions,
            RailParams::default().loss_factor,
        )?,
    };
    let report = canonical_decay(&state, req).await?;
    Ok(axum::Json(&*report).into_response())
}

#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
struct JobDecayQuery {
    rail_damping: Option<DampingName>,
    loss_factor: Option<f64>,
    /// Response positions: `dense` (default) or `en15461`.
    positions: Option<Positions>,
}

async fn job_track_decay(
    State(state): State<AppState>,
    IdPath(id): JobIdPath,
    ApiQuery(q): ApiQuery<JobDecayQuery>,
) -> Result<Response, ApiError> {
    let job = state.store.job(&id).await?;
    let own_loss_factor = stored_scenario(&job)?.track.rail.loss_factor;
    let report = job_decay(
        &state,
        &job,
        options(q.rail_damping, q.loss_factor, q.positions, own_loss_factor)?,
    )
    .await?;
    Ok(axum::Json(&*report).into_response())
}
