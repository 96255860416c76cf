//! Calibration of the wear coefficient K against two measurements of the same site
//! (docs/measured.md §Calibration).
//!
//! Two roughness records of one site, `before` and `after`, and the wheel passages between
//! them give a *measured growth* per band, ΔM_b = L_after,b − L_before,b (dB; each record's
//! EN 15610 spectrum). The engine predicts the growth of the same site: the job starts from
//! the `before` record (its processed profile over the result window, or its spectrum with
//! seeded phases), and one wear step of all the passages between the records gives the new
//! profile. Within one step the wear is linear in K (frictional work × K,
//! [`crate::physics::wear`]), so the profile predicted for any K is exactly
//! z(K) = z₀ + (K/K₀)·(z₁ − z₀), where z₁ is the step at the spec's K₀: one engine step per
//! seed serves every K tried. Both predicted profiles are analysed like the records (the
//! EN 15610 pre-filter, the curvature processing when the records had it, the segment-averaged
//! band spectrum; no spike removal — a model profile has no spikes) over the result window
//! (the pre-filter's end zones are taken from the rail beyond it), giving ΔL_b(K).
//!
//! K is fitted by least squares in dB over the corrugation bands and every seed,
//! S(K) = Σ_s Σ_b (ΔL_s,b(K) − ΔM_b)², minimised over ln K: a scan of a logarithmic grid over
//! K₀·10^±3 brackets the minimum, and Brent's method (argmin's `BrentOpt`) refines it. Its
//! 95 % interval is the regression interval of ln K: s² = S/(m − 1), var(ln K) = s²/ΣJ²
//! with J = ∂ΔL/∂ln K at the optimum (central difference), Student t with m − 1 degrees of
//! freedom (m residuals). It treats the band residuals as independent, which adjacent
//! one-third-octave bands are not quite: read it as the band-to-band consistency of the fit,
//! not a confidence bound on the site's K.
//!
//! **One step** (**choice**): the calibration assumes the forces do not change over the
//! interval, which holds while the growth is small (a few dB); it reports the largest
//! predicted change so a user sees when it does not.
//!
//! **One K for the mix.** A pair of records gives one growth spectrum; the trains' wear
//! spectra overlap in the corrugation bands, so separate K per train type are not
//! identifiable from one pair (the fit would trade one train's K against another's). The
//! result says so; per-train K needs records of sites with different traffic.

use std::ops::Range;

use argmin::core::{CostFunction, Error as ArgminError, Executor};
use argmin::solver::brent::BrentOpt;
use serde::{Deserialize, Serialize};

use super::context::ContextCache;
use super::error::EngineError;
use super::evolution::Engine;
use super::spec::{JobSpec, PROFILE_DX_M, SpecError};
use crate::physics::bands::{corrugation_bands, nominal_centres_m};
use crate::physics::interrupt::Interrupt;
use crate::physics::measured::{
    MeasuredError, ProcessingParams, band_spectrum, high_pass, wheel_envelope,
};

/// Most seeds of one calibration.
pub const MAX_CALIBRATION_SEEDS: usize = 10;

/// The search range of K around the spec's K₀: K₀·10^−3 to K₀·10^3.
pub const SEARCH_DECADES: f64 = 3.0;

/// Points of the logarithmic scan that brackets the minimum.
const SCAN_POINTS: usize = 61;

/// Why a calibration failed.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum CalibrationError {
    /// A field of the calibration or its job spec is out of range (`field` names it).
    #[error("{field}: {message}")]
    Invalid {
        /// JSON path of the field.
        field: String,
        /// What is wrong and what is allowed.
        message: String,
    },
    /// The engine failed.
    #[error("engine: {0}")]
    Engine(#[from] EngineError),
    /// The predicted profiles could not be analysed.
    #[error("analysis of the predicted profile: {0}")]
    Analysis(#[from] MeasuredError),
    /// The computation was abandoned.
    #[error("interrupted")]
    Interrupted,
}

impl From<SpecError> for CalibrationError {
    fn from(e: SpecError) -> Self {
        let field = if e.field.is_empty() {
            "spec".to_string()
        } else {
            format!("spec.{}", e.field)
        };
        CalibrationError::Invalid {
            field,
            message: e.message,
        }
    }
}

fn invalid(field: &str, message: impl Into<String>) -> CalibrationError {
    CalibrationError::Invalid {
        field: field.to_string(),
        message: message.into(),
    }
}

/// The measured side of a calibration: both records' band levels (dB re 1 µm; `None` where a
/// record did not estimate a band) and the processing parameters they share.
#[derive(Debug, Clone, PartialEq)]
pub struct MeasuredPair {
    /// Band levels of the earlier record, 20 bands (0.25 m first).
    pub before_db: Vec<Option<f64>>,
    /// Band levels of the later record.
    pub after_db: Vec<Option<f64>>,
    /// The processing of both records (the predictions are analysed the same way).
    pub processing: ProcessingParams,
}

/// One band of a calibration's fit.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct CalibrationBand {
    /// Nominal band centre, m.
    pub wavelength_m: f64,
    /// Measured growth L_after − L_before, dB.
    pub measured_growth_db: f64,
    /// Predicted growth at the fitted K, mean over the seeds, dB.
    pub predicted_growth_db: f64,
    /// Predicted minus measured, dB.
    pub residual_db: f64,
}

/// The fitted wear coefficient and how well it explains the measured growth.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Calibration {
    /// Fitted wear coefficient K, kg/(N m).
    pub coefficient_kg_per_n_m: f64,
    /// 95 % regression interval of K, kg/(N m) (module docs).
    pub interval_95_kg_per_n_m: [f64; 2],
    /// The spec's K₀ the engine step was computed with, kg/(N m).
    pub reference_coefficient_kg_per_n_m: f64,
    /// Wheel passages between the records.
    pub wheel_passages: f64,
    /// Roughness seeds of the predictions.
    pub seeds: Vec<u64>,
    /// Share of the measured growth's variance over the bands the fit explains,
    /// 1 − S/Σ(ΔM − mean ΔM)² (`None` when the measured growth is the same in every band).
    pub r_squared: Option<f64>,
    /// Rms of the residuals over bands and seeds, dB.
    pub rms_residual_db: f64,
    /// Largest |predicted growth| of any band at the fitted K, dB: the one-step assumption
    /// holds while this is a few dB.
    pub max_predicted_growth_db: f64,
    /// Whether the fit ended at the edge of the search range K₀·10^±3 (the data do not fix K).
    pub at_search_bound: bool,
    /// The corrugation bands fitted, with their residuals.
    pub bands: Vec<CalibrationBand>,
    /// Why K is not given per train type.
    pub per_train: String,
}

/// What [`calibrate`] needs besides the records.
#[derive(Debug, Clone, PartialEq)]
pub struct CalibrationInput {
    /// The site's track and traffic, and the model choices (its `initial_roughness` names the
    /// `before` record with its data filled in; `iterations` and `passes_per_iteration` are
    /// set by the calibration).
    pub spec: JobSpec,
    /// The records.
    pub measured: MeasuredPair,
    /// Wheel passages between the records (1 to 1e9).
    pub wheel_passages: f64,
    /// Roughness seeds of the predictions (1 to [`MAX_CALIBRATION_SEEDS`]).
    pub seeds: Vec<u64>,
}

/// One seed's prediction: the analysed band energies at K₀ are not enough (the band level of
/// z₀ + κ·Δz is not linear in κ), so the profiles themselves are kept.
struct SeedPrediction {
    /// Pre-filtered z₀ over the analysis range.
    base: Vec<f64>,
    /// Pre-filtered z₁ − z₀ (the step at K₀).
    delta: Vec<f64>,
    /// Band levels of the base, dB.
    base_db: Vec<Option<f64>>,
}

/// The least-squares problem over u = ln(K/K₀).
struct Fit<'a> {
    seeds: &'a [SeedPrediction],
    measured: &'a [(usize, f64)],
    processing: &'a ProcessingParams,
}

impl Fit<'_> {
    /// Predicted growth of every (seed, band) at κ = K/K₀, dB, seed-major.
    fn growth(&self, kappa: f64) -> Result<Vec<f64>, MeasuredError> {
        let mut out = Vec::with_capacity(self.seeds.len() * self.measured.len());
        for s in self.seeds {
            let z: Vec<f64> = s
                .base
                .iter()
                .zip(&s.delta)
                .map(|(b, d)| b + kappa * d)
                .collect();
            let levels = analyse(&z, self.processing)?;
            for (b, _) in self.measured {
                let (after, before) = (levels[*b], s.base_db[*b]);
                out.push(match (after, before) {
                    (Some(a), Some(b)) => a - b,
                    _ => f64::NAN,
                });
            }
        }
        Ok(out)
    }

    fn residuals(&self, u: f64) -> Result<Vec<f64>, MeasuredError> {
        let g = self.growth(u.exp())?;
        let m = self.measured.len();
        Ok(g.iter()
            .enumerate()
            .map(|(i, p)| p - self.measured[i % m].1)
            .collect())
    }

    fn sum_of_squares(&self, u: f64) -> f64 {
        match self.residuals(u) {
            Ok(r) if r.iter().all(|x| x.is_finite()) => r.iter().map(|x| x * x).sum(),
            _ => f64::INFINITY,
        }
    }
}

impl CostFunction for Fit<'_> {
    type Param = f64;
    type Output = f64;

    fn cost(&self, u: &f64) -> Result<f64, ArgminError> {
        Ok(self.sum_of_squares(*u))
    }
}

/// Band levels of a predicted profile analysed like the records: pre-filtered already; the
/// curvature processing when the records had it; the band spectrum.
fn analyse(z: &[f64], p: &ProcessingParams) -> Result<Vec<Option<f64>>, MeasuredError> {
    let spectrum = if p.curvature.enabled {
        band_spectrum(
            &wheel_envelope(z, PROFILE_DX_M, &p.curvature),
            PROFILE_DX_M,
            &p.spectrum,
        )?
    } else {
        band_spectrum(z, PROFILE_DX_M, &p.spectrum)?
    };
    Ok(spectrum.level_db)
}

/// The samples of the rail profile analysed: the result window, widened at each end by the
/// pre-filter's half-width so that the filtered profile covers exactly the window.
fn analysis_range(
    window: &Range<usize>,
    rail_samples: usize,
    p: &ProcessingParams,
) -> Result<Range<usize>, CalibrationError> {
    let half = p.pre_filter.end_zone_samples(PROFILE_DX_M) as usize;
    if window.start < half || window.end + half > rail_samples {
        return Err(invalid(
            "spec.window",
            format!(
                "the result window must leave {:.3} m of rail at each end for the \
                 pre-filter of the records' processing",
                half as f64 * PROFILE_DX_M
            ),
        ));
    }
    Ok(window.start - half..window.end + half)
}

/// The measured growth over the corrugation bands: (band position, ΔM dB).
fn measured_growth(m: &MeasuredPair) -> Result<Vec<(usize, f64)>, CalibrationError> {
    let centres = nominal_centres_m();
    corrugation_bands()
        .map(|b| {
            let (Some(Some(after)), Some(Some(before))) = (m.after_db.get(b), m.before_db.get(b))
            else {
                return Err(invalid(
                    "after",
                    format!(
                        "both records must estimate the {} m band (the corrugation bands \
                         0.063–0.016 m are fitted)",
                        centres[b]
                    ),
                ));
            };
            Ok((b, after - before))
        })
        .collect()
}

/// Fits K ([`Calibration`]; module docs) with at most `threads` trains computed at once,
/// track contexts from `contexts`; stops early with [`CalibrationError::Interrupted`] when
/// `interrupt` is set (checked between seeds and between evaluations).
pub fn calibrate(
    input: &CalibrationInput,
    contexts: &ContextCache,
    threads: usize,
    interrupt: &Interrupt,
) -> Result<Calibration, CalibrationError> {
    if !(input.wheel_passages.is_finite() && (1.0..=1e9).contains(&input.wheel_passages)) {
        return Err(invalid(
            "between",
            format!(
                "the wheel passages between the records must be from 1 to 1e9 (got {})",
                input.wheel_passages
            ),
        ));
    }
    if input.seeds.is_empty() || input.seeds.len() > MAX_CALIBRATION_SEEDS {
        return Err(invalid(
            "seeds",
            format!("must list 1 to {MAX_CALIBRATION_SEEDS} seeds"),
        ));
    }
    input
        .measured
        .processing
        .validate()
        .map_err(|e| invalid("after", e.to_string()))?;
    let measured = measured_growth(&input.measured)?;
    let k0 = input.spec.wear.coefficient;
    if !(k0.is_finite() && k0 > 0.0) {
        return Err(invalid(
            "spec.wear.coefficient",
            "the reference K₀ must be above 0 kg/(N m)",
        ));
    }
    let mut predictions = Vec::with_capacity(input.seeds.len());
    for seed in &input.seeds {
        if interrupt.is_set() {
            return Err(CalibrationError::Interrupted);
        }
        let mut spec = input.spec.clone();
        spec.initial_roughness.seed = *seed;
        spec.iterations = 1;
        spec.passes_per_iteration = input.wheel_passages;
        let scenario = spec.validate()?;
        let context = contexts
            .get_or_build(&scenario.track, &scenario.spec.modal)?
            .0;
        let engine = Engine::with_context(scenario, context)?;
        let state0 = engine.initial_state();
        let (_, state1) = engine.step(&state0, threads)?;
        let range = analysis_range(
            &engine.window(),
            state0.heights_m.len(),
            &input.measured.processing,
        )?;
        let pre = &input.measured.processing.pre_filter;
        let (base, _) = high_pass(&state0.heights_m[range.clone()], PROFILE_DX_M, pre);
        let (after, _) = high_pass(&state1.heights_m[range], PROFILE_DX_M, pre);
        let delta = after.iter().zip(&base).map(|(a, b)| a - b).collect();
        let base_db = analyse(&base, &input.measured.processing)?;
        predictions.push(SeedPrediction {
            base,
            delta,
            base_db,
        });
    }
    let make = || Fit {
        seeds: &predictions,
        measured: &measured,
        processing: &input.measured.processing,
    };
    let fit = make();
    // Scan ln(K/K₀) over ±3 decades to bracket the minimum, then Brent inside the bracket.
    let span = SEARCH_DECADES * std::f64::consts::LN_10;
    let grid: Vec<f64> = (0..SCAN_POINTS)
        .map(|i| -span + 2.0 * span * i as f64 / (SCAN_POINTS - 1) as f64)
        .collect();
    let mut best = (f64::INFINITY, 0usize);
    for (i, u) in grid.iter().enumerate() {
        if interrupt.is_set() {
            return Err(CalibrationError::Interrupted);
        }
        let s = fit.sum_of_squares(*u);
        if s < best.0 {
            best = (s, i);
        }
    }
    if !best.0.is_finite() {
        return Err(invalid(
            "after",
            "the predicted growth could not be compared with the measured one in any band",
        ));
    }
    let lo = grid[best.1.saturating_sub(1)];
    let hi = grid[(best.1 + 1).min(SCAN_POINTS - 1)];
    let u = if hi > lo {
        let solver = BrentOpt::new(lo, hi).set_tolerance(1e-10, 1e-9);
        let result = Executor::new(make(), solver)
            .configure(|s| s.max_iters(200))
            .run()
            .map_err(|e| invalid("after", format!("the fit did not converge: {e}")))?;
        let u = result.state().best_param.unwrap_or(grid[best.1]);
        // Brent's bracket ends are not evaluated: keep the scan's point if it is better.
        if fit.sum_of_squares(u) <= best.0 {
            u
        } else {
            grid[best.1]
        }
    } else {
        grid[best.1]
    };
    summarise(&fit, u, k0, input)
}

/// The result at the fitted u = ln(K/K₀): interval, residuals and fit quality.
fn summarise(
    fit: &Fit,
    u: f64,
    k0: f64,
    input: &CalibrationInput,
) -> Result<Calibration, CalibrationError> {
    let r = fit.residuals(u)?;
    let m = r.len();
    let nb = fit.measured.len();
    let sse: f64 = r.iter().map(|x| x * x).sum();
    let h = 1e-3;
    let (rp, rm) = (fit.residuals(u + h)?, fit.residuals(u - h)?);
    let sjj: f64 = rp
        .iter()
        .zip(&rm)
        .map(|(a, b)| ((a - b) / (2.0 * h)).powi(2))
        .sum();
    let k = k0 * u.exp();
    let interval = if m > 1 && sjj > 0.0 {
        let s2 = sse / (m - 1) as f64;
        let se = (s2 / sjj).sqrt();
        let t = crate::engine::stat::t_quantile(m - 1).unwrap_or(f64::NAN);
        [k * (-t * se).exp(), k * (t * se).exp()]
    } else {
        [k, k]
    };
    let mean_m = fit.measured.iter().map(|(_, v)| v).sum::<f64>() / nb as f64;
    let sst: f64 = (0..m)
        .map(|i| (fit.measured[i % nb].1 - mean_m).powi(2))
        .sum();
    let centres = nominal_centres_m();
    let seeds = fit.seeds.len().max(1) as f64;
    let bands = fit
        .measured
        .iter()
        .enumerate()
        .map(|(j, (b, meas))| {
            let mean_res = (0..fit.seeds.len()).map(|s| r[s * nb + j]).sum::<f64>() / seeds;
            CalibrationBand {
                wavelength_m: centres[*b],
                measured_growth_db: *meas,
                predicted_growth_db: meas + mean_res,
                residual_db: mean_res,
            }
        })
        .collect();
    let growth = fit.growth(u.exp())?;
    let span = SEARCH_DECADES * std::f64::consts::LN_10;
    Ok(Calibration {
        coefficient_kg_per_n_m: k,
        interval_95_kg_per_n_m: interval,
        reference_coefficient_kg_per_n_m: k0,
        wheel_passages: input.wheel_passages,
        seeds: input.seeds.clone(),
        r_squared: (sst > 1e-12).then(|| 1.0 - sse / sst),
        rms_residual_db: (sse / m.max(1) as f64).sqrt(),
        max_predicted_growth_db: growth.iter().fold(0.0f64, |a, g| a.max(g.abs())),
        at_search_bound: (u.abs() - span).abs() < 1e-6,
        bands,
        per_train: "one K for the whole traffic mix: a pair of records gives one growth \
                    spectrum, and the trains' wear spectra overlap in the corrugation bands, \
                    so separate K per train type cannot be identified from it (that needs \
                    records of sites with different traffic)"
            .to_string(),
    })
}
