//! The receptance report shared by the command line and the HTTP API: above-sleeper and
//! mid-span point receptances of a canonical track, with its pinned–pinned antiresonance.

use crate::engine::track_choice::CanonicalTrack;
use std::time::Instant;

use serde::{Deserialize, Serialize};

use super::context::TrackContext;
use crate::physics::damper::DamperDesign;
use crate::physics::interrupt::Interrupt;
use crate::physics::modal::ModalParams;
use crate::physics::receptance::{
    DirectSolver, Method, Route, find_pinned_pinned, log_frequencies, pinned_pinned_grid,
    point_receptances,
};
use crate::physics::track::{Pads, TrackModel, TrackParams};

/// What to compute.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct ReceptanceRequest {
    /// Pads.
    pub pads: Pads,
    /// Damper design.
    pub damper: DamperDesign,
    /// Route.
    pub method: Method,
    /// Lowest frequency, Hz (> 0).
    pub from_hz: f64,
    /// Highest frequency, Hz (> from_hz, ≤ 20 kHz).
    pub to_hz: f64,
    /// Number of log-spaced frequencies (1 to 100 000).
    pub points: usize,
    /// Tuning of the single-frequency absorbers, Hz ([`CanonicalTrack::tuning_hz`]).
    pub tuning_hz: Option<f64>,
    /// The two tunings of the two-frequency absorber, Hz ([`CanonicalTrack::tunings_hz`]).
    pub tunings_hz: Option<[f64; 2]>,
    /// Length of rail the absorber is clipped over, m ([`CanonicalTrack::clip_length_m`]).
    pub clip_length_m: Option<f64>,
}

impl Default for ReceptanceRequest {
    fn default() -> Self {
        Self {
            pads: Pads::Soft,
            damper: DamperDesign::None,
            method: Method::Direct,
            from_hz: 50.0,
            to_hz: 5000.0,
            points: 400,
            tuning_hz: None,
            tunings_hz: None,
            clip_length_m: None,
        }
    }
}

/// Why a receptance report could not be made.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum ReceptanceReportError {
    /// A request field is out of range.
    #[error("{field}: {message}")]
    Invalid {
        /// Field name.
        field: &'static str,
        /// Allowed range.
        message: String,
    },
    /// The computation failed.
    #[error("{0}")]
    Failed(String),
    /// The caller's [`Interrupt`] was set before the last frequency was done.
    #[error("interrupted")]
    Interrupted,
}

/// Frequencies solved between two looks at the [`Interrupt`] (each frequency is solved on its
/// own, so the split changes no bit of the result; 32 direct solves of the canonical track
/// take about 10 ms).
const FREQUENCIES_PER_CHECKPOINT: usize = 32;

/// One receptance curve.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct Curve {
    /// Position of force and response, m.
    pub x_m: f64,
    /// |H|, m/N.
    pub magnitude_m_per_n: Vec<f64>,
    /// arg H, rad.
    pub phase_rad: Vec<f64>,
}

/// The report (the CLI's JSON).
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct ReceptanceReport {
    /// `direct` or `modal`.
    pub method: String,
    /// `soft` or `stiff`.
    pub pads: String,
    /// Damper design name.
    pub damper: String,
    /// Frequencies, Hz.
    pub frequency_hz: Vec<f64>,
    /// Point receptance above a sleeper (x = 15.0 m).
    pub above_sleeper: Curve,
    /// Point receptance at the neighbouring mid-span (x = 15.3 m).
    pub mid_span: Curve,
    /// Pinned–pinned frequency (docs/model.md §3 definition), Hz.
    pub pinned_pinned_hz: f64,
    /// Its level, dB re 1 m/N.
    pub pinned_pinned_level_db: f64,
    /// Retained modal roots (0 for the direct route).
    pub modes: usize,
    /// Wall-clock time, s.
    pub elapsed_s: f64,
}

impl ReceptanceRequest {
    /// Checks the ranges.
    pub fn validate(&self) -> Result<(), ReceptanceReportError> {
        let invalid =
            |field, message: String| Err(ReceptanceReportError::Invalid { field, message });
        if !(self.from_hz.is_finite() && self.from_hz > 0.0) {
            return invalid(
                "from",
                format!("must be a finite frequency > 0 Hz (got {})", self.from_hz),
            );
        }
        if !(self.to_hz.is_finite() && self.to_hz > self.from_hz && self.to_hz <= 20_000.0) {
            return invalid(
                "to",
                format!(
                    "must be finite, greater than from = {} Hz and at most 20000 Hz (got {})",
                    self.from_hz, self.to_hz
                ),
            );
        }
        if !(1..=100_000).contains(&self.points) {
            return invalid(
                "points",
                format!("must be between 1 and 100000 (got {})", self.points),
            );
        }
        self.track()
            .params()
            .map_err(|e| ReceptanceReportError::Invalid {
                field: e.field,
                message: e.message,
            })?;
        Ok(())
    }

    /// The canonical track this request computes on.
    pub fn track(&self) -> CanonicalTrack {
        CanonicalTrack {
            pads: self.pads,
            damper: self.damper,
            tuning_hz: self.tuning_hz,
            tunings_hz: self.tunings_hz,
            clip_length_m: self.clip_length_m,
        }
    }
}

/// Receptances of an arbitrary track: above the sleeper nearest the rail's middle and at the
/// neighbouring mid-span, with the pinned–pinned antiresonance when the docs/model.md §3 search
/// (500–1400 Hz, for 0.6 m bays) finds one.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct TrackReceptance {
    /// `direct` or `modal`.
    pub method: String,
    /// Frequencies, Hz.
    pub frequency_hz: Vec<f64>,
    /// Point receptance above the middle sleeper.
    pub above_sleeper: Curve,
    /// Point receptance at the neighbouring mid-span.
    pub mid_span: Curve,
    /// Pinned–pinned frequency, Hz (None: no antiresonance in the search range).
    pub pinned_pinned_hz: Option<f64>,
    /// Its level, dB re 1 m/N.
    pub pinned_pinned_level_db: Option<f64>,
    /// Retained modal roots (0 for the direct route).
    pub modes: usize,
}

/// The track a receptance is computed on: its FE model, and for the modal route its shared
/// context (the direct route needs no modal basis, so the command line does not build one).
#[derive(Clone, Copy)]
pub enum TrackSource<'a> {
    /// A model alone: the direct route only.
    Model(&'a TrackModel),
    /// A built context (model and modal basis): either route.
    Context(&'a TrackContext),
}

impl TrackSource<'_> {
    fn model(&self) -> &TrackModel {
        match self {
            TrackSource::Model(m) => m,
            TrackSource::Context(c) => c.model(),
        }
    }
}

/// Frequency solves of a receptance of `points` frequencies: the curve and the pinned–pinned
/// search grid (the cost of the direct route is this many sparse solves).
pub fn solves(points: usize) -> usize {
    points + pinned_pinned_grid().len()
}

/// [`point_receptances`] at `freqs`, [`FREQUENCIES_PER_CHECKPOINT`] at a time, looking at
/// `interrupt` before each chunk; one curve per node.
fn chunked(
    model: &TrackModel,
    route: Route<'_>,
    nodes: &[usize],
    freqs: &[f64],
    interrupt: &Interrupt,
) -> Result<Vec<Vec<faer::c64>>, ReceptanceReportError> {
    let mut curves = vec![Vec::with_capacity(freqs.len()); nodes.len()];
    for chunk in freqs.chunks(FREQUENCIES_PER_CHECKPOINT) {
        if interrupt.is_set() {
            return Err(ReceptanceReportError::Interrupted);
        }
        let part = point_receptances(model, route, nodes, chunk)
            .map_err(|e| ReceptanceReportError::Failed(e.to_string()))?;
        for (whole, piece) in curves.iter_mut().zip(part.curves) {
            whole.extend(piece);
        }
    }
    Ok(curves)
}

/// Computes the receptances of the track of `source` at `freqs` by `method`, stopping with
/// [`ReceptanceReportError::Interrupted`] at the next checkpoint after `interrupt` is set.
pub fn track_receptance(
    source: TrackSource<'_>,
    method: Method,
    freqs: &[f64],
    interrupt: &Interrupt,
) -> Result<TrackReceptance, ReceptanceReportError> {
    let failed = |e: &dyn std::fmt::Display| ReceptanceReportError::Failed(e.to_string());
    let model = source.model();
    let params = &model.params;
    let spacing = params.sleeper_spacing_m;
    let x_sleeper = (params.bays / 2) as f64 * spacing;
    let above = model.nearest_node(x_sleeper);
    let mid = model.nearest_node(x_sleeper + 0.5 * spacing);
    let grid = pinned_pinned_grid();
    let solver;
    let (route, modes) = match (method, source) {
        (Method::Direct, _) => {
            solver = DirectSolver::new(model).map_err(|e| failed(&e))?;
            (Route::Direct(&solver), 0)
        }
        (Method::Modal, TrackSource::Context(c)) => (Route::Modal(c.basis()), c.basis().modes()),
        (Method::Modal, TrackSource::Model(_)) => {
            return Err(ReceptanceReportError::Failed(
                "the modal route needs the track's modal basis".into(),
            ));
        }
    };
    let curves = chunked(model, route, &[above, mid], freqs, interrupt)?;
    let pp = chunked(model, route, &[above], &grid, interrupt)?;
    let pinned = find_pinned_pinned(&grid, &pp[0]);
    let curve = |node: usize, h: &[faer::c64]| Curve {
        x_m: model.node_x_m(node),
        magnitude_m_per_n: h.iter().map(|v| v.norm()).collect(),
        phase_rad: h.iter().map(|v| v.arg()).collect(),
    };
    Ok(TrackReceptance {
        method: method.name().to_string(),
        frequency_hz: freqs.to_vec(),
        above_sleeper: curve(above, &curves[0]),
        mid_span: curve(mid, &curves[1]),
        pinned_pinned_hz: pinned.as_ref().map(|p| p.frequency_hz),
        pinned_pinned_level_db: pinned.as_ref().map(|p| p.level_db),
        modes,
    })
}

/// The canonical track of a request (pads and damper presets, default modal controls).
pub fn canonical_track(
    req: &ReceptanceRequest,
) -> Result<(TrackParams, ModalParams), ReceptanceReportError> {
    let params = req
        .track()
        .params()
        .map_err(|e| ReceptanceReportError::Invalid {
            field: e.field,
            message: e.message,
        })?;
    Ok((params, ModalParams::default()))
}

/// The receptances of any track (a job specification's, `railwear receptance --spec`) at
/// `freqs` by `method`, building what the route needs: the FE model for the direct route, the
/// model and its modal basis (`modal`) for the modal one. A job's `GET
/// /v1/jobs/{id}/receptance` computes the same numbers on the same route.
pub fn receptance_of_track(
    track: &TrackParams,
    modal: &ModalParams,
    method: Method,
    freqs: &[f64],
    interrupt: &Interrupt,
) -> Result<TrackReceptance, ReceptanceReportError> {
    let failed = |e: &dyn std::fmt::Display| ReceptanceReportError::Failed(e.to_string());
    match method {
        Method::Direct => {
            let model = TrackModel::new(track).map_err(|e| failed(&e))?;
            track_receptance(TrackSource::Model(&model), method, freqs, interrupt)
        }
        Method::Modal => {
            let ctx = TrackContext::build(track, modal).map_err(|e| failed(&e))?;
            track_receptance(TrackSource::Context(&ctx), method, freqs, interrupt)
        }
    }
}

/// Computes the report for the canonical track with the requested pads and damper, building
/// what the route needs (the model; the modal basis only for the modal route).
pub fn receptance_report(
    req: &ReceptanceRequest,
) -> Result<ReceptanceReport, ReceptanceReportError> {
    req.validate()?;
    let failed = |e: &dyn std::fmt::Display| ReceptanceReportError::Failed(e.to_string());
    let (params, modal) = canonical_track(req)?;
    match req.method {
        Method::Direct => {
            let model = TrackModel::new(&params).map_err(|e| failed(&e))?;
            receptance_report_on(TrackSource::Model(&model), req, &Interrupt::new())
        }
        Method::Modal => {
            let ctx = TrackContext::build(&params, &modal).map_err(|e| failed(&e))?;
            receptance_report_on(TrackSource::Context(&ctx), req, &Interrupt::new())
        }
    }
}

/// The report of `req` on the already built canonical track `source` (the service passes its
/// cached context), stopping early if `interrupt` is set.
pub fn receptance_report_on(
    source: TrackSource<'_>,
    req: &ReceptanceRequest,
    interrupt: &Interrupt,
) -> Result<ReceptanceReport, ReceptanceReportError> {
    req.validate()?;
    let start = Instant::now();
    let freqs = log_frequencies(req.from_hz, req.to_hz, req.points);
    let r = track_receptance(source, req.method, &freqs, interrupt)?;
    let (Some(pinned_pinned_hz), Some(pinned_pinned_level_db)) =
        (r.pinned_pinned_hz, r.pinned_pinned_level_db)
    else {
        return Err(ReceptanceReportError::Failed(
            "no antiresonance between 500 and 1400 Hz".into(),
        ));
    };
    Ok(ReceptanceReport {
        method: r.method,
        pads: req.pads.name().to_string(),
        damper: req.damper.name().to_string(),
        frequency_hz: r.frequency_hz,
        above_sleeper: r.above_sleeper,
        mid_span: r.mid_span,
        pinned_pinned_hz,
        pinned_pinned_level_db,
        modes: r.modes,
        elapsed_s: start.elapsed().as_secs_f64(),
    })
}
