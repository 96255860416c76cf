//! `GET /v1/jobs/{id}/charts/{chart}.svg`, `GET /v1/studies/{id}/charts/{chart}.svg` and
//! `GET /v1/optimisations/{id}/charts/{chart}.svg`: the figures of a job's page
//! ([`crate::chart::job`], from its stored iterations and its track's reports), of a study's
//! results ([`crate::chart::study`]) and of an optimisation ([`crate::chart::optimise`]),
//! drawn as SVG.

use axum::Router;
use axum::extract::State;
use axum::http::{HeaderValue, StatusCode, header};
use axum::response::{IntoResponse, Response};
use axum::routing::get;

use crate::chart::Figure;
use crate::chart::job::{
    IterationSpectra, decay_figure, force_figure, growth_figure, noise_figure, receptance_figure,
    roughness_figure,
};
use crate::chart::optimise::{convergence_figure, variable_figure};
use crate::chart::render_svg;
use crate::chart::study::{StudyChartError, difference_figure, heatmap_svg, metric_figure};
use crate::engine::decay::DecayOptions;
use crate::physics::bands::nominal_centres_m;
use crate::physics::receptance::RailDamping;
use crate::service::error::ApiError;
use crate::service::extract::{ApiPath, IdPath, JobIdPath, StudyIdPath};
use crate::service::optimiser::current_result;
use crate::service::reports::{
    FrequencyQuery, initial_levels, job_decay, job_noise_history, job_receptance,
};
use crate::service::routes::optimisations::OptimisationIdPath;
use crate::service::state::AppState;
use crate::service::store::{JobId, SpectraRow, Wheel};
use crate::service::study_results::study_results;

/// Width and height of a chart, px.
const SIZE: (u32, u32) = (640, 420);

/// A chart of the job page.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum ChartKind {
    /// Roughness band levels per iteration.
    Roughness,
    /// Growth rates per iteration.
    Growth,
    /// Force band levels per train (last iteration).
    Force,
    /// Receptance of the job's track.
    Receptance,
    /// Decay rate of the job's track.
    Decay,
    /// Rolling noise (track component) per train, initial and latest iteration.
    Noise,
}

impl ChartKind {
    /// Every chart, in page order.
    pub const ALL: [ChartKind; 6] = [
        ChartKind::Roughness,
        ChartKind::Growth,
        ChartKind::Force,
        ChartKind::Receptance,
        ChartKind::Decay,
        ChartKind::Noise,
    ];

    /// The file name in the URL (`roughness.svg`, …).
    pub fn file_name(self) -> &'static str {
        match self {
            ChartKind::Roughness => "roughness.svg",
            ChartKind::Growth => "growth.svg",
            ChartKind::Force => "force.svg",
            ChartKind::Receptance => "receptance.svg",
            ChartKind::Decay => "decay.svg",
            ChartKind::Noise => "noise.svg",
        }
    }

    /// The chart of a file name.
    pub fn parse(name: &str) -> Option<Self> {
        Self::ALL.into_iter().find(|k| k.file_name() == name)
    }
}

/// Routes of the charts.
pub fn routes() -> Router<AppState> {
    Router::new()
        .route("/v1/jobs/{id}/charts/{chart}", get(chart))
        .route("/v1/studies/{id}/charts/{chart}", get(study_chart))
        .route(
            "/v1/optimisations/{id}/charts/{chart}",
            get(optimisation_chart),
        )
}

/// An SVG chart response (never cached: the charts follow the stored iterations).
fn svg_response(svg: String) -> Response {
    (
        StatusCode::OK,
        [
            (
                header::CONTENT_TYPE,
                HeaderValue::from_static("image/svg+xml"),
            ),
            (header::CACHE_CONTROL, HeaderValue::from_static("no-store")),
        ],
        svg,
    )
        .into_response()
}

/// `GET /v1/studies/{id}/charts/{metric}.svg`: the metric (a results column) against the first
/// axis, one curve per value of the second axis (if any), mean ± 1 sd over the seeds — the
/// figure `railwear study` writes ([`crate::chart::study::metric_figure`]).
/// `{metric}.difference.svg`: the paired difference of the metric from each point's baseline
/// with its 95 % interval ([`crate::chart::study::difference_figure`]; 404 for a metric that
/// does not vary with the seed or is a band).
/// `{metric}.heatmap.svg`: for a study of two or more axes, the heat map of the metric over
/// the first two ([`crate::chart::study::heatmap_svg`]; 404 for a one-axis study).
async fn study_chart(
    State(state): State<AppState>,
    IdPath(id): StudyIdPath,
    ApiPath((_, name)): ApiPath<(String, String)>,
) -> Result<Response, ApiError> {
    let not_found = |e: &dyn std::fmt::Display| ApiError::NotFound(format!("chart {name:?}: {e}"));
    let stem = name.strip_suffix(".svg").ok_or_else(|| {
        ApiError::NotFound(format!(
            "chart {name:?} (charts are METRIC.svg, METRIC.difference.svg or METRIC.heatmap.svg)"
        ))
    })?;
    let row = state.store.study(&id).await?;
    let results = study_results(&state, &row).await?;
    let svg = match stem.strip_suffix(".heatmap") {
        Some(metric) => heatmap_svg(&results, metric, 0, 1, 720, 440).map_err(|e| match e {
            StudyChartError::Render(m) => ApiError::Internal(format!("chart {name}: {m}")),
            other => not_found(&other),
        })?,
        None => {
            let group = (results.axes.len() > 1).then_some(1);
            let fig = match stem.strip_suffix(".difference") {
                Some(metric) => difference_figure(&results, metric, 0, group),
                None => metric_figure(&results, stem, 0, group),
            }
            .map_err(|e| not_found(&e))?;
            render_svg(&fig, &[], 720, 440)
                .map_err(|e| ApiError::Internal(format!("chart {name}: {e}")))?
        }
    };
    Ok(svg_response(svg))
}

/// `GET /v1/optimisations/{id}/charts/convergence.svg` (each evaluation's objective and the
/// best feasible so far, [`convergence_figure`]) and `variable-I.svg` (the objective against
/// variable I, [`variable_figure`]; 404 for a variable that does not exist): the figures
/// `railwear optimise` writes, drawn from the result so far.
async fn optimisation_chart(
    State(state): State<AppState>,
    IdPath(id): OptimisationIdPath,
    ApiPath((_, name)): ApiPath<(String, String)>,
) -> Result<Response, ApiError> {
    let unknown = || {
        ApiError::NotFound(format!(
            "chart {name:?} (charts are convergence.svg and variable-I.svg)"
        ))
    };
    let row = state.store.optimisation(&id).await?;
    let result = current_result(&row, state.config.api.max_study_runs as usize)
        .map_err(ApiError::Internal)?;
    let fig = if name == "convergence.svg" {
        convergence_figure(&result)
    } else {
        let index: usize = name
            .strip_prefix("variable-")
            .and_then(|r| r.strip_suffix(".svg"))
            .and_then(|i| i.parse().ok())
            .ok_or_else(unknown)?;
        variable_figure(&result, index)
            .map_err(|e| ApiError::NotFound(format!("chart {name:?}: {e}")))?
    };
    let svg = render_svg(&fig, &[], 720, 440)
        .map_err(|e| ApiError::Internal(format!("chart {name}: {e}")))?;
    Ok(svg_response(svg))
}

/// The figure `kind` of job `id`.
async fn build(state: &AppState, id: &JobId, kind: ChartKind) -> Result<Figure, ApiError> {
    let job = state.store.job(id).await?;
    match kind {
        ChartKind::Receptance => {
            let r = job_receptance(state, &job, FrequencyQuery::default()).await?;
            Ok(receptance_figure(&r))
        }
        ChartKind::Roughness => {
            let initial = initial_levels(state, &job).await?;
            let rows = state.store.spectra(id).await?;
            Ok(roughness_figure(&initial, &rows))
        }
        ChartKind::Growth => Ok(growth_figure(&state.store.spectra(id).await?)),
        ChartKind::Decay => {
            let viscous = DecayOptions {
                rail_damping: RailDamping::StiffnessProportional,
                ..DecayOptions::default()
            };
            let model = job_decay(state, &job, viscous).await?;
            let hysteretic = DecayOptions {
                rail_damping: RailDamping::default(),
                ..DecayOptions::default()
            };
            let constant = job_decay(state, &job, hysteretic).await?;
            Ok(decay_figure(&model, &constant))
        }
        ChartKind::Force => {
            let labels = job.train_labels()?;
            Ok(force_figure(&labels, &state.store.spectra(id).await?))
        }
        ChartKind::Noise => {
            let (_, history, _) = job_noise_history(state, &job).await?;
            Ok(noise_figure(&history))
        }
    }
}

async fn chart(
    State(state): State<AppState>,
    IdPath(id): JobIdPath,
    ApiPath((_, name)): ApiPath<(String, String)>,
) -> Result<Response, ApiError> {
    let kind = ChartKind::parse(&name).ok_or_else(|| {
        let names: Vec<&str> = ChartKind::ALL.iter().map(|k| k.file_name()).collect();
        ApiError::NotFound(format!("chart {name:?} (charts: {})", names.join(", ")))
    })?;
    let fig = build(&state, &id, kind).await?;
    let nominal = nominal_centres_m();
    let svg = render_svg(&fig, &nominal, SIZE.0, SIZE.1)
        .map_err(|e| ApiError::Internal(format!("chart {name}: {e}")))?;
    Ok(svg_response(svg))
}

impl IterationSpectra for SpectraRow {
    fn iteration(&self) -> i64 {
        self.iteration
    }
    fn cumulative_passes(&self) -> f64 {
        self.cumulative_passes
    }
    fn roughness_db(&self) -> &[f64] {
        &self.roughness_db
    }
    fn growth_per_pass(&self) -> &[f64] {
        &self.growth_per_pass
    }
    fn force_db(&self, train: usize, leading: bool) -> Option<&[f64]> {
        let wheel = if leading {
            Wheel::Leading
        } else {
            Wheel::Trailing
        };
        self.force(train, wheel)
    }
}
