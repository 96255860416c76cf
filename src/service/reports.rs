//! Computed reports the API and the dashboard serve, cached as typed values (never
//! serialised and parsed back): receptance curves of the canonical tracks and of each job's
//! track, decay rates, and each job's initial roughness spectrum. Every computation runs on
//! the on-demand pool ([`super::admission`]: bounded, jobs first, refused fast when full,
//! stopped when its client leaves), on the track context shared with the jobs
//! (`AppState::contexts`), so a job page's receptance reuses the modal basis its worker built.
//! Identical concurrent requests share one computation: the caches' `get_or_insert_async`
//! lets the first caller compute and the others wait for its value.

use std::sync::Arc;

use quick_cache::sync::Cache;
use tracing::Instrument;

use super::admission::{
    DIRECT_BUDGET_S, MAX_ON_DEMAND_BASIS_DOFS, MAX_RECEPTANCE_POINTS, direct_solve_s,
    max_direct_points,
};
use super::error::ApiError;
use super::store::JobRow;
use crate::engine::context::TrackKey;
use crate::engine::decay::{
    DecayOptions, DecayReport, DecayReportError, DecayRequest, request_track, track_decay_until,
};
use crate::engine::evolution::initial_levels_db;
use crate::engine::receptance::{
    ReceptanceReport, ReceptanceReportError, ReceptanceRequest, TrackReceptance, TrackSource,
    canonical_track, receptance_report_on, track_receptance,
};
use crate::physics::interrupt::Interrupt;
use crate::physics::receptance::{Method, log_frequencies};
use crate::physics::track::TrackModel;
use crate::service::state::AppState;

/// Frequencies of a job's receptance (the defaults of [`ReceptanceRequest`] apply).
#[derive(Clone, Copy, Debug, PartialEq, Default)]
pub struct FrequencyQuery {
    /// Route.
    pub method: Option<Method>,
    /// Lowest frequency, Hz.
    pub from_hz: Option<f64>,
    /// Highest frequency, Hz.
    pub to_hz: Option<f64>,
    /// Number of log-spaced frequencies.
    pub points: Option<usize>,
}

/// Maps a receptance failure to the edge: a request field out of range is 422 naming it.
pub fn receptance_error(e: ReceptanceReportError) -> ApiError {
    match e {
        ReceptanceReportError::Invalid { field, message } => ApiError::Validation {
            field: field.to_string(),
            message,
        },
        ReceptanceReportError::Failed(m) => ApiError::Internal(format!("receptance: {m}")),
        ReceptanceReportError::Interrupted => abandoned(),
    }
}

/// The answer of a computation stopped because its client left (nobody reads it).
fn abandoned() -> ApiError {
    ApiError::Unavailable("the computation was abandoned: its client left".to_string())
}

/// The API's own bound on a receptance request's cost (the command line has none): at most
/// [`MAX_RECEPTANCE_POINTS`] frequencies.
fn check_cost(req: &ReceptanceRequest) -> Result<(), ApiError> {
    if req.points > MAX_RECEPTANCE_POINTS {
        return Err(ApiError::Validation {
            field: "points".to_string(),
            message: format!(
                "must be from 1 to {MAX_RECEPTANCE_POINTS} on this service (got {}; the \
                 command line `railwear receptance` computes more)",
                req.points
            ),
        });
    }
    Ok(())
}

fn request_key(prefix: &str, req: &ReceptanceRequest) -> String {
    format!(
        "{prefix}|{:?}|{:?}|{:?}|{:?}|{:?}|{:?}|{:x}|{:x}|{}",
        req.pads,
        req.damper,
        req.tuning_hz.map(f64::to_bits),
        req.tunings_hz.map(|t| t.map(f64::to_bits)),
        req.clip_length_m.map(f64::to_bits),
        req.method,
        req.from_hz.to_bits(),
        req.to_hz.to_bits(),
        req.points
    )
}

/// `compute` on the on-demand pool ([`super::admission`]) once per `key`: concurrent callers
/// with the same key share the one computation, and its value is cached; a failure (mapped
/// by `error`) is not.
async fn computed<K, V, E>(
    state: &AppState,
    cache: &Cache<K, Arc<V>>,
    key: K,
    span: tracing::Span,
    compute: impl FnOnce(&Interrupt) -> Result<V, E> + Send + 'static,
    error: fn(E) -> ApiError,
) -> Result<Arc<V>, ApiError>
where
    K: Eq + std::hash::Hash + Clone,
    V: Send + Sync + 'static,
    E: Send + 'static,
{
    let make = async {
        let value = state
            .admission
            .run(compute)
            .instrument(span)
            .await?
            .map_err(error)?;
        Ok::<_, ApiError>(Arc::new(value))
    };
    cache.get_or_insert_async(&key, make).await
}

/// Refuses a direct-route receptance of `points` frequencies on an `ndof`-DOF track that
/// would exceed the per-request budget (422 naming `points`, with the most that fit).
fn direct_fits(ndof: usize, points: usize) -> Result<(), ReceptanceReportError> {
    let max = max_direct_points(ndof);
    if points <= max {
        return Ok(());
    }
    let per_solve_ms = direct_solve_s(ndof) * 1e3;
    let message = if max == 0 {
        format!(
            "the direct route on this {ndof}-DOF track costs about {per_solve_ms:.1} ms per \
             frequency, and its pinned–pinned search alone exceeds the service's per-request \
             budget of {DIRECT_BUDGET_S} s: use method=modal"
        )
    } else {
        format!(
            "the direct route on this {ndof}-DOF track costs about {per_solve_ms:.1} ms per \
             frequency: at most {max} points fit the service's per-request budget of \
             {DIRECT_BUDGET_S} s (got {points}); ask fewer, or method=modal"
        )
    };
    Err(ReceptanceReportError::Invalid {
        field: "points",
        message,
    })
}

/// The receptance report of a canonical track (`GET /v1/receptance`).
pub async fn canonical_receptance(
    state: &AppState,
    req: ReceptanceRequest,
) -> Result<Arc<ReceptanceReport>, ApiError> {
    // Non-finite or out-of-range numbers (`from=NaN`, `to=inf`) are refused here, by name.
    req.validate().map_err(receptance_error)?;
    check_cost(&req)?;
    let key = request_key("canonical", &req);
    let contexts = state.contexts.clone();
    let span = tracing::info_span!("receptance", ?req.pads, ?req.damper, ?req.method);
    computed(
        state,
        &state.reports.canonical,
        key,
        span,
        move |interrupt| {
            let (track, modal) = canonical_track(&req)?;
            let failed = |e: &dyn std::fmt::Display| ReceptanceReportError::Failed(e.to_string());
            match req.method {
                // The direct route needs the FE model only (the context if cached).
                Method::Direct => {
                    let cached = contexts.get(&track, &modal);
                    let own;
                    let source = match &cached {
                        Some(ctx) => TrackSource::Context(ctx),
                        None => {
                            own = TrackModel::new(&track).map_err(|e| failed(&e))?;
                            TrackSource::Model(&own)
                        }
                    };
                    let ndof = match source {
                        TrackSource::Context(c) => c.model().ndof(),
                        TrackSource::Model(m) => m.ndof(),
                    };
                    direct_fits(ndof, req.points)?;
                    receptance_report_on(source, &req, interrupt)
                }
                // A basis is built on request only for small tracks (a job on the same
                // canonical track builds and caches the larger ones).
                Method::Modal => {
                    if contexts.get(&track, &modal).is_none() {
                        let ndof = track.dof_count().map_err(|e| failed(&e))?;
                        if ndof > MAX_ON_DEMAND_BASIS_DOFS {
                            return Err(ReceptanceReportError::Invalid {
                                field: "method",
                                message: format!(
                                    "the modal basis of the {ndof}-DOF {} track is not built \
                                     yet and takes too long to build for a request (over \
                                     {MAX_ON_DEMAND_BASIS_DOFS} DOFs); a job on this track \
                                     builds it, or use `railwear receptance`",
                                    req.damper.name()
                                ),
                            });
                        }
                    }
                    let (ctx, _) = contexts
                        .get_or_build(&track, &modal)
                        .map_err(|e| failed(&e))?;
                    receptance_report_on(TrackSource::Context(&ctx), &req, interrupt)
                }
            }
        },
        receptance_error,
    )
    .await
}

/// The receptance of `job`'s own track (50 Hz to 5 kHz, 400 log-spaced frequencies by
/// default; the direct route unless the client chose, or unless it would exceed the
/// per-request budget on this track, then the modal route), computed once per job and query.
pub async fn job_receptance(
    state: &AppState,
    job: &JobRow,
    q: FrequencyQuery,
) -> Result<Arc<TrackReceptance>, ApiError> {
    let d = ReceptanceRequest::default();
    // The frequency fields are checked by the same rules as the canonical route.
    let req = ReceptanceRequest {
        method: q.method.unwrap_or(d.method),
        from_hz: q.from_hz.unwrap_or(d.from_hz),
        to_hz: q.to_hz.unwrap_or(d.to_hz),
        points: q.points.unwrap_or(d.points),
        ..d
    };
    req.validate().map_err(receptance_error)?;
    check_cost(&req)?;
    let key = request_key(&format!("job:{}", job.id), &req);
    let scenario = stored_scenario(job)?;
    let contexts = state.contexts.clone();
    let span = tracing::info_span!("job_receptance", job_id = %job.id, ?req.method);
    let chosen = q.method;
    computed(
        state,
        &state.reports.job_receptance,
        key,
        span,
        move |interrupt| {
            let (track, modal) = (&scenario.track, &scenario.spec.modal);
            let freqs = log_frequencies(req.from_hz, req.to_hz, req.points);
            let failed = |e: &dyn std::fmt::Display| ReceptanceReportError::Failed(e.to_string());
            // The job's worker usually built the context already; otherwise the FE
            // model alone (milliseconds to assemble) serves the direct route.
            let cached = contexts.get(track, modal);
            let own;
            let model = match &cached {
                Some(ctx) => ctx.model(),
                None => {
                    own = TrackModel::new(track).map_err(|e| failed(&e))?;
                    &own
                }
            };
            let ndof = model.ndof();
            // Unless the client chose, the direct route where it fits the budget.
            let method = chosen.unwrap_or(if req.points <= max_direct_points(ndof) {
                Method::Direct
            } else {
                Method::Modal
            });
            match (method, &cached) {
                (Method::Direct, _) => {
                    direct_fits(ndof, req.points)?;
                    let source = match &cached {
                        Some(ctx) => TrackSource::Context(ctx),
                        None => TrackSource::Model(model),
                    };
                    track_receptance(source, method, &freqs, interrupt)
                }
                (Method::Modal, Some(ctx)) => {
                    track_receptance(TrackSource::Context(ctx), method, &freqs, interrupt)
                }
                (Method::Modal, None) if ndof <= MAX_ON_DEMAND_BASIS_DOFS => {
                    let (ctx, _) = contexts
                        .get_or_build(track, modal)
                        .map_err(|e| failed(&e))?;
                    track_receptance(TrackSource::Context(&ctx), method, &freqs, interrupt)
                }
                (Method::Modal, None) => Err(ReceptanceReportError::Invalid {
                    field: "method",
                    message: format!(
                        "the modal basis of this job's {ndof}-DOF track is built when the \
                             job runs (over {MAX_ON_DEMAND_BASIS_DOFS} DOFs it takes tens of \
                             seconds, too long for a request): retry once the job has started, \
                             or use method=direct with at most {} points",
                        max_direct_points(ndof)
                    ),
                }),
            }
        },
        receptance_error,
    )
    .await
}

/// The roughness band levels of `job`'s initial profile over its window, dB re 1 µm (no
/// track model is built; ≈ 0.2 s of synthesis once per job on the on-demand pool, then kept
/// in the report cache; concurrent readers share one computation).
pub async fn initial_levels(state: &AppState, job: &JobRow) -> Result<Arc<Vec<f64>>, ApiError> {
    let scenario = stored_scenario(job)?;
    let id = job.id;
    let span = tracing::info_span!("initial_roughness", job_id = %id);
    computed(
        state,
        &state.reports.initial,
        id,
        span,
        move |_| initial_levels_db(&scenario),
        |e| ApiError::Internal(format!("initial roughness: {e}")),
    )
    .await
}

/// The stored spec of `job` as a scenario; it was validated at submission, so failing now is
/// an internal error.
pub fn stored_scenario(job: &JobRow) -> Result<crate::engine::spec::Scenario, ApiError> {
    job.scenario()
        .map_err(|e| ApiError::Internal(format!("stored spec of job {}: {e}", job.id)))
}

/// Maps a decay-rate failure to the edge: a request field out of range is 422 naming it.
pub fn decay_error(e: DecayReportError) -> ApiError {
    match e {
        DecayReportError::Invalid { field, message } => ApiError::Validation { field, message },
        DecayReportError::Failed(m) => ApiError::Internal(format!("decay rate: {m}")),
        DecayReportError::Interrupted => abandoned(),
    }
}

/// The decay rate of `track` computed with `options`, cached by the track's canonical key and
/// the options (the decay track is longer and finer than a job's, so it has no context).
async fn cached_decay(
    state: &AppState,
    track: crate::physics::track::TrackParams,
    options: DecayOptions,
) -> Result<Arc<DecayReport>, ApiError> {
    options.validate().map_err(decay_error)?;
    let key = format!(
        "{}|{}",
        TrackKey::of(&track, &crate::physics::modal::ModalParams::default()).as_str(),
        serde_json::to_string(&options).unwrap_or_default()
    );
    let span = tracing::info_span!("decay_rate", track = %key.get(..12).unwrap_or(""));
    computed(
        state,
        &state.reports.decay,
        key,
        span,
        move |interrupt| track_decay_until(&track, &options, interrupt, 1),
        decay_error,
    )
    .await
}

/// The decay rate of a canonical track (`GET /v1/decay`).
pub async fn canonical_decay(
    state: &AppState,
    req: DecayRequest,
) -> Result<Arc<DecayReport>, ApiError> {
    let track = request_track(&req).map_err(decay_error)?;
    cached_decay(state, track, req.options).await
}

/// The decay rate of `job`'s own track (`GET /v1/jobs/{id}/decay`, the job page's chart).
pub async fn job_decay(
    state: &AppState,
    job: &JobRow,
    options: DecayOptions,
) -> Result<Arc<DecayReport>, ApiError> {
    let scenario = stored_scenario(job)?;
    cached_decay(state, scenario.track, options).await
}

/// Maps a noise failure to the edge: a field out of range is 422 naming it.
pub fn noise_error(e: crate::engine::noise::NoiseReportError) -> ApiError {
    use crate::engine::noise::NoiseReportError as E;
    match e {
        E::Invalid { field, message } => ApiError::Validation { field, message },
        E::Failed(m) => ApiError::Internal(format!("noise: {m}")),
        E::Interrupted => abandoned(),
    }
}

/// The decay rate and contact response of `job`'s own track on the default decay track
/// ([`crate::engine::noise::noise_track`]), cached by the track's canonical key.
pub async fn job_noise_track(
    state: &AppState,
    job: &JobRow,
) -> Result<Arc<crate::engine::noise::NoiseTrack>, ApiError> {
    let track = stored_scenario(job)?.track;
    let options = DecayOptions::default();
    let key = TrackKey::of(&track, &crate::physics::modal::ModalParams::default())
        .as_str()
        .to_string();
    let span = tracing::info_span!("noise_track", job_id = %job.id);
    computed(
        state,
        &state.reports.noise_track,
        key,
        span,
        move |interrupt| crate::engine::noise::noise_track(&track, &options, interrupt, 1),
        noise_error,
    )
    .await
}

/// The noise history of `job` ([`crate::engine::noise::noise_history`]): its initial levels
/// (iteration 0) and every stored iteration, on its track's cached decay rate and contact
/// response, with the default noise parameters; also the wheel passages per day of its
/// traffic. One home for the noise route and the job page's chart.
pub async fn job_noise_history(
    state: &AppState,
    job: &JobRow,
) -> Result<
    (
        Arc<crate::engine::noise::NoiseTrack>,
        Vec<crate::engine::noise::NoiseIteration>,
        Option<f64>,
    ),
    ApiError,
> {
    let scenario = stored_scenario(job)?;
    let initial = initial_levels(state, job).await?;
    let iterations: Vec<crate::engine::limit::IterationLevels> = state
        .store
        .spectra(&job.id)
        .await?
        .into_iter()
        .map(crate::engine::limit::IterationLevels::from)
        .collect();
    let track = job_noise_track(state, job).await?;
    let history = crate::engine::noise::noise_history(
        &track,
        &scenario,
        &initial,
        &iterations,
        &crate::physics::noise::NoiseParams::default(),
    )
    .map_err(noise_error)?;
    Ok((track, history, scenario.wheel_passages_per_day))
}
