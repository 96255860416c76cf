//! The dashboard served at `/`: a job list with a submit form, a job page (`/ui/jobs/{id}`)
//! with live progress, charts and the ISO 3095 limit crossing, a study page, an optimisation
//! page (`/ui/optimisations/{id}`: live evaluations, the best point, the charts), and the measured
//! roughness page (`/ui/roughness`: upload records, calibrate the wear coefficient to two of
//! them). Everything is embedded in the binary (no
//! CDN, works offline); the charts are SVG rendered on the server ([`crate::service::routes::charts`]).
//!
//! The HTML shells, the stylesheet, the script and the form defaults under `/ui/` carry no job
//! data, so they stay public under `--protect-reads`; the script sends the bearer token the
//! user typed in (kept in the tab's `sessionStorage`) with every API request, and reads the
//! event stream with `fetch` so it can send it there too.

use axum::Router;
use axum::http::{HeaderValue, StatusCode, header};
use axum::response::{IntoResponse, Response};
use axum::routing::get;

use super::extract::{IdPath, JobIdPath, StudyIdPath};
use crate::engine::spec::JobSpec;
use crate::service::error::ApiError;
use crate::service::state::AppState;

const INDEX_HTML: &str = include_str!("assets/index.html");
const JOB_HTML: &str = include_str!("assets/job.html");
const STUDY_HTML: &str = include_str!("assets/study.html");
const OPTIMISATION_HTML: &str = include_str!("assets/optimisation.html");
const ROUGHNESS_HTML: &str = include_str!("assets/roughness.html");
const APP_JS: &str = include_str!("assets/app.js");
const STYLE_CSS: &str = include_str!("assets/style.css");

/// Content Security Policy of the pages: only this origin's script, style and requests.
const CSP: &str = "default-src 'none'; script-src 'self'; style-src 'self'; img-src 'self' data:; \
                   connect-src 'self'; form-action 'self'; base-uri 'none'; frame-ancestors 'none'";

/// Routes of the dashboard (its chart routes are among the costly API routes).
pub fn routes() -> Router<AppState> {
    Router::new()
        .route("/", get(|| async { page(INDEX_HTML) }))
        .route("/ui/jobs/{id}", get(job_page))
        .route("/ui/studies/{id}", get(study_page))
        .route("/ui/optimisations/{id}", get(optimisation_page))
        .route("/ui/roughness", get(|| async { page(ROUGHNESS_HTML) }))
        .route(
            "/ui/app.js",
            get(|| async { asset("text/javascript; charset=utf-8", APP_JS) }),
        )
        .route(
            "/ui/style.css",
            get(|| async { asset("text/css; charset=utf-8", STYLE_CSS) }),
        )
        .route("/ui/defaults.json", get(defaults))
        .route("/ui/labels.json", get(labels))
}

fn page(html: &'static str) -> Response {
    (
        StatusCode::OK,
        [
            (
                header::CONTENT_TYPE,
                HeaderValue::from_static("text/html; charset=utf-8"),
            ),
            (
                header::CONTENT_SECURITY_POLICY,
                HeaderValue::from_static(CSP),
            ),
            (
                header::X_CONTENT_TYPE_OPTIONS,
                HeaderValue::from_static("nosniff"),
            ),
            (header::CACHE_CONTROL, HeaderValue::from_static("no-cache")),
        ],
        html,
    )
        .into_response()
}

fn asset(content_type: &'static str, body: &'static str) -> Response {
    (
        StatusCode::OK,
        [
            (header::CONTENT_TYPE, HeaderValue::from_static(content_type)),
            (
                header::X_CONTENT_TYPE_OPTIONS,
                HeaderValue::from_static("nosniff"),
            ),
            (header::CACHE_CONTROL, HeaderValue::from_static("no-cache")),
        ],
        body,
    )
        .into_response()
}

/// The job page shell; the script reads the id from the URL. Ids are UUIDs: anything else is
/// refused here (404, by the extractor) rather than by the API calls the page would make.
async fn job_page(IdPath(_): JobIdPath) -> Response {
    page(JOB_HTML)
}

/// The study page shell (the script reads the id from the URL; a non-UUID id is a 404).
async fn study_page(IdPath(_): StudyIdPath) -> Response {
    page(STUDY_HTML)
}

/// The optimisation page shell (the script reads the id from the URL; a non-UUID id is a
/// 404).
async fn optimisation_page(IdPath(_): IdPath<crate::service::store::id::Optimisation>) -> Response {
    page(OPTIMISATION_HTML)
}

/// The form's defaults: the engine's default job spec (the paper's mixed traffic), so the
/// page never drifts from the engine.
async fn defaults() -> Response {
    match serde_json::to_string(&JobSpec::default()) {
        Ok(json) => (
            StatusCode::OK,
            [
                (
                    header::CONTENT_TYPE,
                    HeaderValue::from_static("application/json"),
                ),
                (header::CACHE_CONTROL, HeaderValue::from_static("no-cache")),
            ],
            json,
        )
            .into_response(),
        Err(e) => ApiError::Internal(format!("default spec: {e}")).into_response(),
    }
}

/// The names the pages show for metrics and spec fields, with their units
/// ([`crate::chart::labels`], the table the charts use too).
async fn labels() -> Response {
    (
        StatusCode::OK,
        [
            (
                header::CONTENT_TYPE,
                HeaderValue::from_static("application/json"),
            ),
            (header::CACHE_CONTROL, HeaderValue::from_static("no-cache")),
        ],
        crate::chart::labels::labels_json().to_string(),
    )
        .into_response()
}
