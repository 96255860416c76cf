//! The track decay-rate report shared by the command line, the HTTP API and studies: build the
//! track, compute its decay rate per one-third-octave band ([`crate::physics::decay`]) and the
//! single-figure metric (mean over the 500–2000 Hz bands).
//!
//! The decay rate is computed on a track longer than the 30 m of the time-domain runs
//! ([`DEFAULT_DECAY_BAYS`] bays) because a clamped rail end reflects: on the undamped track the
//! waves above 500 Hz decay by only ≈ 0.7–2 dB/m, and 15 m each side leave a 12 % error in the
//! 1 kHz band. The shortest track accepted, [`MIN_DECAY_BAYS`], is one the
//! length-convergence test in `tests/physics/decay.rs` shows converged. The mesh is finer than the
//! time-domain model's 4 elements per bay ([`DEFAULT_DECAY_ELEMENTS_PER_BAY`]): with 4 the
//! rates above 2.5 kHz are up to 20 % low against the infinite-track route (`docs/decay.md`).

use serde::{Deserialize, Serialize};

use crate::engine::track_choice::CanonicalTrack;
use crate::physics::bands::FrequencyBand;
use crate::physics::damper::DamperDesign;
use crate::physics::decay::{
    DecayError, DecayParams, MAX_DECAY_THREADS, Positions, decay_rate, decay_rate_until,
    timoshenko_cut_on_hz,
};
use crate::physics::interrupt::Interrupt;
use crate::physics::receptance::RailDamping;
use crate::physics::track::{Pads, TrackError, TrackModel, TrackParams};

/// Default length of the decay track, bays (of 0.6 m: 60 m, 30 m each side of the force).
pub const DEFAULT_DECAY_BAYS: usize = 100;

/// Shortest decay track accepted, bays (48 m): every band of the undamped canonical tracks is
/// then within 3 % (measured 0.7 %) of its value on a 400-bay track (`tests/physics/decay.rs`).
pub const MIN_DECAY_BAYS: usize = 80;

/// Default rail elements per bay of the decay track (0.0375 m elements, ≥ 12 per bending
/// wavelength at 5 kHz).
pub const DEFAULT_DECAY_ELEMENTS_PER_BAY: usize = 16;

/// Longest decay track accepted, bays (240 m; the track model's limit).
pub const MAX_DECAY_BAYS: usize = 400;

/// How to compute a decay rate (the track itself is given separately).
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct DecayOptions {
    /// Bays of the decay track (MIN_DECAY_BAYS to MAX_DECAY_BAYS); replaces the track's own
    /// `bays`.
    pub bays: usize,
    /// Rail elements per bay of the decay track (4, 8, 12, …, 32: a multiple of 4 so that
    /// every damper sits on nodes); replaces the track's own `elements_per_bay`.
    pub elements_per_bay: usize,
    /// Rail damping model of the frequency-domain solve (default the constant loss factor
    /// 0.02, [`RailDamping::default`]; `stiffness_proportional` for the viscous β K_r).
    pub rail_damping: RailDamping,
    /// Frequencies per one-third-octave band (1 to 64).
    pub frequencies_per_band: usize,
    /// Where the rail's cross-section starts to deform (foot flapping), Hz (1000 to 20000):
    /// a beam model has no such mode, so bands reaching above it — or above the Timoshenko
    /// second branch's cut-on, whichever is lower — are marked beyond the model's validity.
    /// Default 5000 Hz (**choice**: the vertical foot-flapping wave of a UIC60-type rail cuts
    /// on at about 5 kHz; measured rails vary).
    pub foot_flapping_hz: f64,
    /// Where the response is summed: every rail node (`dense`, default) or the 29 positions
    /// of EN 15461 (`en15461`, what a measurement to the standard would read).
    pub positions: Positions,
}

/// Default [`DecayOptions::foot_flapping_hz`], Hz.
pub const DEFAULT_FOOT_FLAPPING_HZ: f64 = 5000.0;

impl Default for DecayOptions {
    fn default() -> Self {
        Self {
            bays: DEFAULT_DECAY_BAYS,
            elements_per_bay: DEFAULT_DECAY_ELEMENTS_PER_BAY,
            rail_damping: RailDamping::default(),
            frequencies_per_band: DecayParams::default().frequencies_per_band,
            foot_flapping_hz: DEFAULT_FOOT_FLAPPING_HZ,
            positions: Positions::Dense,
        }
    }
}

/// A decay rate of the canonical track: pads, damper design and its tuning.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct DecayRequest {
    /// Pads.
    pub pads: Pads,
    /// Damper design.
    pub damper: DamperDesign,
    /// Tuning of the single-frequency designs, Hz (100 to 5000; null: the canonical elastomer,
    /// which tunes the 18 kg lumped mass to ≈ 1027 Hz).
    pub tuning_hz: Option<f64>,
    /// The two tunings of the two-frequency design, Hz (each 100 to 5000; null: its defaults).
    pub tunings_hz: Option<[f64; 2]>,
    /// Length of rail the lumped or two-frequency absorber is clipped over, m (0 to the
    /// 0.6 m sleeper spacing; 0: on one rail node; null: the default 0.3 m,
    /// [`DamperParams::clip_length_m`](crate::physics::damper::DamperParams::clip_length_m)).
    pub clip_length_m: Option<f64>,
    /// How to compute.
    pub options: DecayOptions,
}

impl Default for DecayRequest {
    fn default() -> Self {
        Self {
            pads: Pads::Soft,
            damper: DamperDesign::None,
            tuning_hz: None,
            tunings_hz: None,
            clip_length_m: None,
            options: DecayOptions::default(),
        }
    }
}

/// Why a decay report could not be made.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum DecayReportError {
    /// A request field is out of range.
    #[error("{field}: {message}")]
    Invalid {
        /// Field name (snake_case, as in JSON).
        field: String,
        /// What is allowed.
        message: String,
    },
    /// The computation failed.
    #[error("{0}")]
    Failed(String),
    /// The caller's [`Interrupt`] was set before the last band was done.
    #[error("interrupted")]
    Interrupted,
}

fn invalid(field: impl Into<String>, message: String) -> DecayReportError {
    DecayReportError::Invalid {
        field: field.into(),
        message,
    }
}

/// The decay rate of one track (the CLI's JSON).
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct DecayReport {
    /// Damper design name.
    pub damper: String,
    /// Rail damping model of the solve: `stiffness_proportional` or `hysteretic`.
    pub method: String,
    /// Rail loss factor: the constant η (hysteretic), or η_r at `rail_loss_reference_hz`
    /// (stiffness-proportional, η = η_r·f/f_ref).
    pub rail_loss_factor: f64,
    /// f_ref of the stiffness-proportional damping, Hz (null for hysteretic).
    pub rail_loss_reference_hz: Option<f64>,
    /// Bays of the decay track.
    pub bays: usize,
    /// Rail elements per bay of the decay track.
    pub elements_per_bay: usize,
    /// Length of rail a lumped or two-frequency absorber is clipped over, m (0: on one rail
    /// node; also given for the designs it does not apply to). Absent in reports made before
    /// it existed, which were all 0.
    #[serde(default)]
    pub clip_length_m: f64,
    /// Rail length of the decay track, m.
    pub track_length_m: f64,
    /// Excitation (mid-span) position, m.
    pub excitation_x_m: f64,
    /// Distance summed on each side of the excitation, m.
    pub summed_distance_m: f64,
    /// Frequencies per band.
    pub frequencies_per_band: usize,
    /// Where the response was summed: `dense` (every rail node) or `en15461`.
    pub positions: String,
    /// Positions summed on each side of the excitation, the excitation's included (every
    /// node to `summed_distance_m`, or those of the 29 EN 15461 positions within it).
    pub positions_used: usize,
    /// Nominal one-third-octave band centres, Hz (100 … 5000).
    pub band_centre_hz: Vec<f64>,
    /// Decay rate per band, dB/m.
    pub decay_rate_db_per_m: Vec<f64>,
    /// Arithmetic mean of the 500–2000 Hz band decay rates, dB/m: railwear's single-figure
    /// decay rate, the one the studies, the optimiser and the report use
    /// (`DecayRate::mean_500_2000_db_per_m` says why).
    pub mean_500_2000_db_per_m: f64,
    /// Harmonic mean of the 500–2000 Hz band decay rates, 1 / mean(1/DR), dB/m: the
    /// band-averaged radiating length (it goes as 1/DR) were every band's vibration power the
    /// same; reported, used for no decision. Null if a rate there is not positive.
    pub harmonic_mean_500_2000_db_per_m: Option<f64>,
    /// Upper limit of the model's validity, Hz: the lower of the rail's Timoshenko
    /// second-branch cut-on and [`DecayOptions::foot_flapping_hz`].
    pub validity_limit_hz: f64,
    /// Per band: whether its upper edge lies above `validity_limit_hz` (the value is outside
    /// what a beam model of the rail describes).
    pub beyond_validity: Vec<bool>,
}

impl DecayOptions {
    /// Checks the ranges.
    pub fn validate(&self) -> Result<(), DecayReportError> {
        if !(MIN_DECAY_BAYS..=MAX_DECAY_BAYS).contains(&self.bays) {
            return Err(invalid(
                "bays",
                format!(
                    "must be from {MIN_DECAY_BAYS} to {MAX_DECAY_BAYS} bays ({:.0} to {:.0} m of 0.6 m bays; a shorter clamped track does not give a converged decay rate) (got {})",
                    MIN_DECAY_BAYS as f64 * 0.6,
                    MAX_DECAY_BAYS as f64 * 0.6,
                    self.bays
                ),
            ));
        }
        if !((4..=32).contains(&self.elements_per_bay) && self.elements_per_bay.is_multiple_of(4)) {
            return Err(invalid(
                "elements_per_bay",
                format!(
                    "must be a multiple of 4 from 4 to 32 (got {})",
                    self.elements_per_bay
                ),
            ));
        }
        if let RailDamping::Hysteretic { loss_factor } = self.rail_damping
            && !crate::physics::receptance::is_loss_factor(loss_factor)
        {
            return Err(invalid(
                "loss_factor",
                format!("must be a finite number from 0 to 1 (got {loss_factor})"),
            ));
        }
        if !crate::physics::decay::FREQUENCIES_PER_BAND_RANGE.contains(&self.frequencies_per_band) {
            return Err(invalid(
                "frequencies_per_band",
                format!("must be from 1 to 64 (got {})", self.frequencies_per_band),
            ));
        }
        if !(self.foot_flapping_hz.is_finite()
            && (1000.0..=20000.0).contains(&self.foot_flapping_hz))
        {
            return Err(invalid(
                "foot_flapping_hz",
                format!(
                    "must be from 1000 to 20000 Hz (got {})",
                    self.foot_flapping_hz
                ),
            ));
        }
        Ok(())
    }
}

/// Decay rate of the track `params` (its `bays` and `elements_per_bay` replaced by those of
/// `options`), 100–5000 Hz.
pub fn track_decay(
    params: &TrackParams,
    options: &DecayOptions,
) -> Result<DecayReport, DecayReportError> {
    track_decay_until(params, options, &Interrupt::new(), MAX_DECAY_THREADS)
}

/// [`track_decay`] on at most `max_threads` threads (the service's on-demand pool passes 1:
/// one slot is one core), stopping with [`DecayReportError::Interrupted`] at the next
/// frequency after `interrupt` is set. Bit-identical for every thread count.
pub fn track_decay_until(
    params: &TrackParams,
    options: &DecayOptions,
    interrupt: &Interrupt,
    max_threads: usize,
) -> Result<DecayReport, DecayReportError> {
    options.validate()?;
    let mut track = *params;
    track.bays = options.bays;
    track.elements_per_bay = options.elements_per_bay;
    let model = TrackModel::new(&track).map_err(|e| match e {
        TrackError::OutOfRange {
            field,
            value,
            allowed,
        } => invalid(field, format!("must be {allowed} (got {value})")),
        e => DecayReportError::Failed(e.to_string()),
    })?;
    let dp = DecayParams {
        rail_damping: options.rail_damping,
        frequencies_per_band: options.frequencies_per_band,
        positions: options.positions,
        ..DecayParams::default()
    };
    let dr = decay_rate_until(&model, &dp, interrupt, max_threads).map_err(|e| match e {
        DecayError::Interrupted => DecayReportError::Interrupted,
        e => DecayReportError::Failed(e.to_string()),
    })?;
    let mean = dr
        .mean_500_2000_db_per_m()
        .ok_or_else(|| DecayReportError::Failed("no band between 500 and 2000 Hz".into()))?;
    let (rail_loss_factor, rail_loss_reference_hz) = match options.rail_damping {
        RailDamping::StiffnessProportional => {
            (track.rail.loss_factor, Some(track.rail.loss_reference_hz))
        }
        RailDamping::Hysteretic { loss_factor } => (loss_factor, None),
    };
    let harmonic = dr.harmonic_mean_500_2000_db_per_m();
    let validity_limit_hz = timoshenko_cut_on_hz(&track.rail).min(options.foot_flapping_hz);
    let beyond_validity = dr
        .band_centre_hz
        .iter()
        .map(|&f| FrequencyBand::from_nominal(f).map_or(f, |b| b.upper_hz) > validity_limit_hz)
        .collect();
    Ok(DecayReport {
        damper: track.damper.design.name().to_string(),
        method: options.rail_damping.name().to_string(),
        rail_loss_factor,
        rail_loss_reference_hz,
        bays: track.bays,
        elements_per_bay: track.elements_per_bay,
        clip_length_m: track.damper.clip_length_m,
        track_length_m: dr.track_length_m,
        excitation_x_m: dr.excitation_x_m,
        summed_distance_m: dr.summed_distance_m,
        frequencies_per_band: dr.frequencies_per_band,
        positions: dr.positions.name().to_string(),
        positions_used: dr.positions_used,
        band_centre_hz: dr.band_centre_hz,
        decay_rate_db_per_m: dr.decay_rate_db_per_m,
        mean_500_2000_db_per_m: mean,
        harmonic_mean_500_2000_db_per_m: harmonic,
        validity_limit_hz,
        beyond_validity,
    })
}

/// The canonical track of a request (pads, damper, tunings, clip), checked
/// ([`CanonicalTrack::params`]).
pub fn request_track(req: &DecayRequest) -> Result<TrackParams, DecayReportError> {
    CanonicalTrack {
        pads: req.pads,
        damper: req.damper,
        tuning_hz: req.tuning_hz,
        tunings_hz: req.tunings_hz,
        clip_length_m: req.clip_length_m,
    }
    .params()
    .map_err(|e| invalid(e.field, e.message))
}

/// Decay rate of the canonical track with the requested pads, damper and tuning.
pub fn decay_report(req: &DecayRequest) -> Result<DecayReport, DecayReportError> {
    let params = request_track(req)?;
    track_decay(&params, &req.options)
}

/// Per-band decay rate of the undamped `params` track by the independent infinite-track route:
/// an infinite Timoshenko beam (the track's own rail, the same rail damping) on discrete pad–sleeper–ballast
/// supports at the same sleeper positions (Green's functions, `physics::analytic`), with the
/// same force position, summation positions and band quadrature as the FE route on the decay
/// track of `options`; supports extend 30 m beyond the summed distance on each side (the beam
/// is infinite and free beyond). For the check of the FE route (`tests/physics/decay.rs`, the paper
/// report): only the undamped track has an analytic counterpart.
pub fn infinite_track_decay(
    params: &TrackParams,
    options: &DecayOptions,
) -> Result<Vec<f64>, DecayReportError> {
    use crate::physics::analytic::{
        Support, TimoshenkoBeam, discrete_support_receptances, stiffness_proportional_loss_factor,
    };
    use crate::physics::decay::{summation_decay_rate, two_sided_decay_rate};
    let failed = |e: &dyn std::fmt::Display| DecayReportError::Failed(e.to_string());
    options.validate()?;
    let mut track = *params;
    track.bays = options.bays;
    track.elements_per_bay = options.elements_per_bay;
    let model = TrackModel::new(&track).map_err(|e| failed(&e))?;
    let p = DecayParams {
        rail_damping: options.rail_damping,
        frequencies_per_band: options.frequencies_per_band,
        ..DecayParams::default()
    };
    let fe = decay_rate(&model, &p).map_err(|e| failed(&e))?;
    let (x0, d_max, h) = (
        fe.excitation_x_m,
        fe.summed_distance_m,
        model.element_length_m,
    );
    let n = (d_max / h).round() as usize;
    let distance: Vec<f64> = (0..=n).map(|i| h * i as f64).collect();
    let mut xs: Vec<f64> = distance.iter().map(|d| x0 + d).collect();
    xs.extend(distance.iter().map(|d| x0 - d));
    let spacing = track.sleeper_spacing_m;
    let support = Support {
        pad_stiffness_n_per_m: track.pad.stiffness_n_per_m,
        pad_damping_n_s_per_m: track.pad.damping_n_s_per_m,
        sleeper_mass_kg: track.sleeper_mass_kg,
        ballast_stiffness_n_per_m: track.ballast.stiffness_n_per_m,
        ballast_damping_n_s_per_m: track.ballast.damping_n_s_per_m,
    };
    // 30 m: no reflection from the end of the supports reaches the summed range.
    let extra_m = 30.0;
    let first = ((x0 - d_max - extra_m) / spacing).ceil() as i64;
    let last = ((x0 + d_max + extra_m) / spacing).floor() as i64;
    let supports: Vec<(f64, Support)> = (first..=last)
        .map(|j| (j as f64 * spacing, support))
        .collect();
    let bands = p.validate().map_err(|e| failed(&e))?;
    let rail = track.rail;
    let mut out = Vec::with_capacity(bands.len());
    for band in &bands {
        let mut energy = vec![0.0; xs.len()];
        for (f, w) in band.quadrature(p.frequencies_per_band) {
            let omega = 2.0 * std::f64::consts::PI * f;
            let eta = match options.rail_damping {
                RailDamping::StiffnessProportional => stiffness_proportional_loss_factor(
                    rail.loss_factor,
                    rail.loss_reference_hz,
                    omega,
                ),
                RailDamping::Hysteretic { loss_factor } => loss_factor,
            };
            let beam = TimoshenkoBeam::of_rail(&rail).with_loss_factor(eta);
            let a = discrete_support_receptances(&beam, &supports, omega, x0, &xs)
                .map_err(|e| failed(&e))?;
            for (e, a) in energy.iter_mut().zip(&a) {
                *e += w * a.norm_sqr();
            }
        }
        let (r, l) = energy.split_at(n + 1);
        let r: Vec<f64> = r.iter().map(|e| e / r[0]).collect();
        let l: Vec<f64> = l.iter().map(|e| e / l[0]).collect();
        out.push(two_sided_decay_rate(
            summation_decay_rate(&distance, &r),
            summation_decay_rate(&distance, &l),
        ));
    }
    Ok(out)
}
