//! The track a command or a canonical HTTP route computes on, chosen the same way everywhere:
//! the paper's canonical track with its pads, damper and the absorber's tuning and clip
//! ([`CanonicalTrack`]: the track options of `railwear receptance`, `decay` and `forces`, and
//! the query fields of `GET /v1/receptance` and `GET /v1/decay`), or the track of a job
//! specification (`--spec FILE`, a job's own routes).

use crate::physics::damper::{DamperDesign, MAX_TUNING_HZ, MIN_TUNING_HZ, TwoFrequencyParams};
use crate::physics::track::{Pads, TrackParams};

/// A track option out of range: the field (as the query names it; the command line writes
/// it with dashes) and the allowed range.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
#[error("{field}: {message}")]
pub struct TrackChoiceError {
    /// The option.
    pub field: &'static str,
    /// What it allows.
    pub message: String,
}

impl TrackChoiceError {
    fn new(field: &'static str, message: String) -> Self {
        Self { field, message }
    }
}

/// The canonical track (docs/model.md §1–§3) with the choices a user makes on it.
#[derive(Clone, Copy, Debug, PartialEq, Default)]
pub struct CanonicalTrack {
    /// Pads.
    pub pads: Pads,
    /// Damper design.
    pub damper: DamperDesign,
    /// Tuning of the single-frequency designs, Hz (100 to 5000; `None`: the canonical
    /// elastomer, which tunes the 18 kg lumped mass to ≈ 1027 Hz).
    pub tuning_hz: Option<f64>,
    /// The two tunings of the two-frequency design, Hz (each 100 to 5000; `None`: its
    /// defaults).
    pub tunings_hz: Option<[f64; 2]>,
    /// Length of rail the lumped or two-frequency absorber is clipped over, m (0 to the 0.6 m
    /// sleeper spacing; 0: on one rail node; `None`: the default 0.3 m).
    pub clip_length_m: Option<f64>,
}

impl CanonicalTrack {
    /// The track's parameters, every choice checked.
    pub fn params(&self) -> Result<TrackParams, TrackChoiceError> {
        let in_range = |f: f64| f.is_finite() && (MIN_TUNING_HZ..=MAX_TUNING_HZ).contains(&f);
        let mut params = TrackParams::canonical(self.pads, self.damper);
        if let Some(f) = self.tuning_hz {
            if !in_range(f) {
                return Err(TrackChoiceError::new(
                    "tuning_hz",
                    format!(
                        "must be a finite frequency from {MIN_TUNING_HZ} to {MAX_TUNING_HZ} Hz (got {f})"
                    ),
                ));
            }
            if self.damper == DamperDesign::TwoFrequency {
                return Err(TrackChoiceError::new(
                    "tuning_hz",
                    "does not apply to two_frequency (give tunings_hz)".to_string(),
                ));
            }
            params.damper.tuning_hz = Some(f);
        }
        if let Some(c) = self.clip_length_m {
            if !(c.is_finite() && (0.0..=params.sleeper_spacing_m).contains(&c)) {
                return Err(TrackChoiceError::new(
                    "clip_length_m",
                    format!(
                        "must be from 0 to the sleeper spacing, {} m (got {c})",
                        params.sleeper_spacing_m
                    ),
                ));
            }
            params.damper.clip_length_m = c;
        }
        if let Some(t) = self.tunings_hz {
            for f in t {
                if !in_range(f) {
                    return Err(TrackChoiceError::new(
                        "tunings_hz",
                        format!(
                            "each must be a finite frequency from {MIN_TUNING_HZ} to {MAX_TUNING_HZ} Hz (got {f})"
                        ),
                    ));
                }
            }
            if self.damper != DamperDesign::TwoFrequency {
                return Err(TrackChoiceError::new(
                    "tunings_hz",
                    "applies to two_frequency only (give tuning_hz)".to_string(),
                ));
            }
            params.damper.two_frequency = TwoFrequencyParams {
                tunings_hz: t,
                ..params.damper.two_frequency
            };
        }
        Ok(params)
    }
}
