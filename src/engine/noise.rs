//! Rolling noise of a track under a traffic mix, for a roughness spectrum: the one route the
//! command line, the HTTP API and the job history use (docs/noise.md). It builds the decay
//! track (the decay report's, [`crate::engine::decay`]), its decay rate per band and its
//! contact response ([`track_response`]) once ([`NoiseTrack`]), then evaluates any number of
//! roughness spectra on it ([`noise_report`]): per train its band powers (rail, sleepers; the
//! wheel is labelled as not modelled), the A-weighted pass-by level at the receiver, and — where
//! the traffic gives trains per day — the mix's equivalent level over the day.

use serde::{Deserialize, Serialize};

use crate::engine::decay::{DecayOptions, DecayReport, DecayReportError, track_decay_until};
use crate::engine::limit::IterationLevels;
use crate::engine::spec::{Scenario, default_axles_per_train};
use crate::physics::bands::FrequencyBand;
use crate::physics::contact::hertz_line_contact_semi_length_m;
use crate::physics::decay::bands_between;
use crate::physics::interrupt::Interrupt;
use crate::physics::noise::passby::{
    a_weighted_power_w, equivalent_level_db, passage_exposure_pa2_s, passby_level_db,
};
use crate::physics::noise::track_response::{TrackResponse, track_response};
use crate::physics::noise::{
    BandNoise, NoiseError, NoiseParams, NoiseTrain, POWER_REFERENCE_W, WHEEL_COMPONENT, train_noise,
};
use crate::physics::track::{TrackModel, TrackParams};
use crate::physics::vehicle::Train;

/// Why a noise report could not be made.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum NoiseReportError {
    /// An input is out of range.
    #[error("{field}: {message}")]
    Invalid {
        /// Field name (as in JSON).
        field: String,
        /// What is allowed.
        message: String,
    },
    /// The computation failed.
    #[error("{0}")]
    Failed(String),
    /// The caller's interrupt was set.
    #[error("interrupted")]
    Interrupted,
}

impl From<DecayReportError> for NoiseReportError {
    fn from(e: DecayReportError) -> Self {
        match e {
            DecayReportError::Invalid { field, message } => Self::Invalid { field, message },
            DecayReportError::Failed(m) => Self::Failed(m),
            DecayReportError::Interrupted => Self::Interrupted,
        }
    }
}

impl From<NoiseError> for NoiseReportError {
    fn from(e: NoiseError) -> Self {
        match e {
            NoiseError::OutOfRange {
                field,
                value,
                allowed,
            } => Self::Invalid {
                field,
                message: format!("must be {allowed} (got {value})"),
            },
            NoiseError::Interrupted => Self::Interrupted,
            e => Self::Failed(e.to_string()),
        }
    }
}

/// A track ready for noise: its decay rate and contact response per band, 100–5000 Hz.
#[derive(Clone, Debug, PartialEq)]
pub struct NoiseTrack {
    /// Nominal band centres, Hz.
    pub band_centre_hz: Vec<f64>,
    /// Decay rate per band, dB/m (the decay report's).
    pub decay_rate_db_per_m: Vec<f64>,
    /// The contact response on the same decay track.
    pub response: TrackResponse,
}

/// Builds the decay track of `params` (bays and elements per bay of `options`) and computes
/// its decay rate and contact response over 100–5000 Hz with the options' rail damping and
/// quadrature.
pub fn noise_track(
    params: &TrackParams,
    options: &DecayOptions,
    interrupt: &Interrupt,
    max_threads: usize,
) -> Result<NoiseTrack, NoiseReportError> {
    let decay = track_decay_until(params, options, interrupt, max_threads)?;
    noise_track_with_decay(params, options, &decay, interrupt, max_threads)
}

/// [`noise_track`] for a track whose decay report `decay` (of the same `params` and
/// `options`) is at hand: only the contact response is computed.
pub fn noise_track_with_decay(
    params: &TrackParams,
    options: &DecayOptions,
    decay: &DecayReport,
    interrupt: &Interrupt,
    max_threads: usize,
) -> Result<NoiseTrack, NoiseReportError> {
    let mut track = *params;
    track.bays = options.bays;
    track.elements_per_bay = options.elements_per_bay;
    let model = TrackModel::new(&track).map_err(|e| NoiseReportError::Failed(e.to_string()))?;
    let bands: Vec<FrequencyBand> =
        bands_between(100.0, 5000.0).map_err(|e| NoiseReportError::Failed(e.to_string()))?;
    let response = track_response(
        &model,
        &bands,
        options.frequencies_per_band,
        options.rail_damping,
        interrupt,
        max_threads,
    )?;
    Ok(NoiseTrack {
        band_centre_hz: decay.band_centre_hz.clone(),
        decay_rate_db_per_m: decay.decay_rate_db_per_m.clone(),
        response,
    })
}

/// One train of the traffic as the noise route needs it.
#[derive(Clone, Debug, PartialEq)]
pub struct NoiseTraffic {
    /// Label.
    pub label: String,
    /// The train.
    pub train: Train,
    /// Axles per train.
    pub axles_per_train: f64,
    /// Trains per day, when known.
    pub trains_per_day: Option<f64>,
}

/// The traffic of a scenario: its trains with their axles (the entry's or the named train's
/// default; 1 for a custom train without it, which then gives no day level) and trains per day.
pub fn scenario_traffic(scenario: &Scenario) -> Vec<NoiseTraffic> {
    scenario
        .trains
        .iter()
        .zip(&scenario.spec.traffic)
        .map(|(t, e)| {
            let axles = e
                .axles_per_train
                .or_else(|| default_axles_per_train(&e.train));
            NoiseTraffic {
                label: t.label.clone(),
                train: t.train,
                axles_per_train: axles.map_or(1.0, f64::from),
                trains_per_day: e.trains_per_day.filter(|_| axles.is_some()),
            }
        })
        .collect()
}

/// A named train of the paper with its default axles ([`default_axles_per_train`]) and
/// `trains_per_day` (0 to 10 000, when given).
pub fn named_traffic(
    kind: crate::physics::vehicle::TrainKind,
    trains_per_day: Option<f64>,
) -> Result<NoiseTraffic, NoiseReportError> {
    if let Some(n) = trains_per_day
        && !(n.is_finite() && (0.0..=10_000.0).contains(&n))
    {
        return Err(NoiseReportError::Invalid {
            field: "trains_per_day".into(),
            message: format!("must be from 0 to 10000 (got {n})"),
        });
    }
    let named = crate::engine::spec::TrainRef::Named(kind);
    Ok(NoiseTraffic {
        label: kind.name().to_string(),
        train: kind.train(),
        axles_per_train: default_axles_per_train(&named).map_or(1.0, f64::from),
        trains_per_day,
    })
}

/// How the contact of every train is modelled.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct ContactSpec {
    /// k_H, N/m.
    pub stiffness_n_per_m: f64,
    /// Line-contact width 2b, m.
    pub width_m: f64,
    /// Young's modulus of wheel and rail, Pa.
    pub youngs_modulus_pa: f64,
    /// Poisson ratio.
    pub poisson: f64,
}

impl Default for ContactSpec {
    /// The default job's contact: the paper's k_H, the 8 mm line contact, steel.
    fn default() -> Self {
        let wear = crate::physics::wear::WearParams::default();
        Self {
            stiffness_n_per_m: crate::physics::contact::PAPER_CONTACT_STIFFNESS_N_PER_M,
            width_m: wear.contact_width_m,
            youngs_modulus_pa: wear.youngs_modulus_pa,
            poisson: wear.poisson,
        }
    }
}

impl ContactSpec {
    /// The contact of a scenario (its k_H and wear geometry).
    pub fn of_scenario(s: &Scenario) -> Self {
        Self {
            stiffness_n_per_m: s.spec.contact_stiffness_n_per_m,
            width_m: s.spec.wear.contact_width_m,
            youngs_modulus_pa: s.spec.wear.youngs_modulus_pa,
            poisson: s.spec.wear.poisson,
        }
    }
}

/// One band of a train's noise as reported.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct BandLevels {
    /// The band's physics ([`BandNoise`]).
    #[serde(flatten)]
    pub noise: BandNoise,
    /// Rail sound power per contact, dB re 1 pW (null: no roughness at this band).
    pub rail_power_db: Option<f64>,
    /// Sleeper sound power per contact, dB re 1 pW.
    pub sleeper_power_db: Option<f64>,
    /// Rail + sleepers, dB re 1 pW.
    pub total_power_db: Option<f64>,
}

/// One train's noise.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct TrainNoiseReport {
    /// Label.
    pub label: String,
    /// Speed, m/s.
    pub speed_m_s: f64,
    /// Per band, 100–5000 Hz.
    pub bands: Vec<BandLevels>,
    /// A-weighted sound power per contact, rail, dB(A) re 1 pW.
    pub rail_power_dba: f64,
    /// A-weighted sound power per contact, sleepers, dB(A) re 1 pW.
    pub sleeper_power_dba: f64,
    /// Pass-by level L_pAeq,Tp at the receiver, rail component, dB(A).
    pub rail_passby_dba: f64,
    /// Pass-by level, sleeper component, dB(A).
    pub sleeper_passby_dba: f64,
    /// Pass-by level, rail + sleepers, dB(A).
    pub passby_dba: f64,
    /// Trains per day, when the traffic gives it.
    pub trains_per_day: Option<f64>,
    /// Axles per train.
    pub axles_per_train: f64,
    /// This train's share of the day's level, L_Aeq over the period, dB(A) (null without trains
    /// per day).
    pub day_level_dba: Option<f64>,
}

/// The noise of a traffic mix on one track for one rail roughness.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct NoiseReport {
    /// Nominal band centres, Hz.
    pub band_centre_hz: Vec<f64>,
    /// Decay rate per band, dB/m.
    pub decay_rate_db_per_m: Vec<f64>,
    /// The rail roughness used, dB re 1 µm, 20 wavelength bands (0.25 m first).
    pub rail_roughness_db: Vec<f64>,
    /// The wheel roughness used, dB re 1 µm.
    pub wheel_roughness_db: Vec<f64>,
    /// What the wheel component is ([`WHEEL_COMPONENT`]).
    pub wheel_component: String,
    /// Receiver distance, m.
    pub receiver_distance_m: f64,
    /// Averaging period of the day's level, s.
    pub period_s: f64,
    /// Per train.
    pub trains: Vec<TrainNoiseReport>,
    /// The mix's equivalent level over the period, rail + sleepers, dB(A) (null unless every
    /// train gives trains per day).
    pub day_level_dba: Option<f64>,
    /// The same, rail component only, dB(A).
    pub rail_day_level_dba: Option<f64>,
    /// The same, sleeper component only, dB(A).
    pub sleeper_day_level_dba: Option<f64>,
}

fn level(w: f64) -> Option<f64> {
    (w > 0.0).then(|| 10.0 * libm::log10(w / POWER_REFERENCE_W))
}

/// The level reported for no sound at all (zero power: a sleeper area of 0, no trains in a
/// day), dB: JSON has no −∞, and null means "not known" in these reports.
pub const SILENT_DB: f64 = -300.0;

fn level_or_floor(w: f64) -> f64 {
    level(w).unwrap_or(SILENT_DB)
}

/// `l` where finite, else [`SILENT_DB`] (the level of zero power is −∞).
fn floored(l: f64) -> f64 {
    if l.is_finite() { l } else { SILENT_DB }
}

/// The train of `t` as the noise model sees it, with the contact of `contact`.
fn noise_train(t: &NoiseTraffic, contact: &ContactSpec) -> NoiseTrain {
    NoiseTrain {
        speed_m_s: t.train.speed_m_s,
        unsprung_mass_kg: t.train.unsprung_mass_kg,
        contact_semi_length_m: hertz_line_contact_semi_length_m(
            t.train.static_load_n,
            contact.width_m,
            t.train.wheel_radius_m,
            contact.youngs_modulus_pa,
            contact.poisson,
        ),
        contact_stiffness_n_per_m: contact.stiffness_n_per_m,
    }
}

/// The noise of `traffic` on `track` for the rail roughness `rail_roughness_db` (20 bands,
/// dB re 1 µm).
pub fn noise_report(
    track: &NoiseTrack,
    traffic: &[NoiseTraffic],
    contact: &ContactSpec,
    rail_roughness_db: &[f64],
    params: &NoiseParams,
) -> Result<NoiseReport, NoiseReportError> {
    params.validate()?;
    let centres: Vec<f64> = track
        .response
        .bands
        .iter()
        .map(|b| b.band.centre_hz)
        .collect();
    let mut trains = Vec::with_capacity(traffic.len());
    // Day exposures, Pa² s: rail, sleepers.
    let mut day = [0.0, 0.0];
    for t in traffic {
        let nt = noise_train(t, contact);
        let bands = train_noise(
            &track.response,
            &track.decay_rate_db_per_m,
            rail_roughness_db,
            &nt,
            params,
        )?;
        let rail: Vec<f64> = bands.iter().map(|b| b.rail_power_w).collect();
        let sleeper: Vec<f64> = bands.iter().map(|b| b.sleeper_power_w).collect();
        let (rail_a, sleeper_a) = (
            a_weighted_power_w(&centres, &rail),
            a_weighted_power_w(&centres, &sleeper),
        );
        let exposure = |w: f64| passage_exposure_pa2_s(w, t.axles_per_train, nt.speed_m_s, params);
        let day_level = t.trains_per_day.map(|n| {
            day[0] += n * exposure(rail_a);
            day[1] += n * exposure(sleeper_a);
            floored(equivalent_level_db(
                n * exposure(rail_a + sleeper_a),
                params,
            ))
        });
        trains.push(TrainNoiseReport {
            label: t.label.clone(),
            speed_m_s: nt.speed_m_s,
            bands: bands
                .into_iter()
                .map(|b| BandLevels {
                    rail_power_db: level(b.rail_power_w),
                    sleeper_power_db: level(b.sleeper_power_w),
                    total_power_db: level(b.rail_power_w + b.sleeper_power_w),
                    noise: b,
                })
                .collect(),
            rail_power_dba: level_or_floor(rail_a),
            sleeper_power_dba: level_or_floor(sleeper_a),
            rail_passby_dba: floored(passby_level_db(rail_a, params)),
            sleeper_passby_dba: floored(passby_level_db(sleeper_a, params)),
            passby_dba: floored(passby_level_db(rail_a + sleeper_a, params)),
            trains_per_day: t.trains_per_day,
            axles_per_train: t.axles_per_train,
            day_level_dba: day_level,
        });
    }
    let every_day = !traffic.is_empty() && traffic.iter().all(|t| t.trains_per_day.is_some());
    let day_of = |e: f64| every_day.then(|| floored(equivalent_level_db(e, params)));
    Ok(NoiseReport {
        band_centre_hz: track.band_centre_hz.clone(),
        decay_rate_db_per_m: track.decay_rate_db_per_m.clone(),
        rail_roughness_db: rail_roughness_db.to_vec(),
        wheel_roughness_db: params.wheel_roughness_db.clone(),
        wheel_component: WHEEL_COMPONENT.to_string(),
        receiver_distance_m: params.receiver_distance_m,
        period_s: params.period_s,
        trains,
        day_level_dba: day_of(day[0] + day[1]),
        rail_day_level_dba: day_of(day[0]),
        sleeper_day_level_dba: day_of(day[1]),
    })
}

/// One iteration of a job's noise history.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct NoiseIteration {
    /// Iteration (0: the initial roughness).
    pub iteration: u32,
    /// Wheel passages after it.
    pub cumulative_passes: f64,
    /// The noise of the roughness after it.
    pub noise: NoiseReport,
}

/// When the day's level (or, without trains per day, the first train's pass-by level) first
/// rises `margin_db` above its initial value.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct NoiseRise {
    /// The rise looked for, dB.
    pub margin_db: f64,
    /// Which level is followed: `day_level_dba` or `passby_dba` of the first train.
    pub level: String,
    /// Wheel passages until the rise, interpolated linearly in dB between iterations (null:
    /// not reached in the stored iterations; no extrapolation).
    pub passes: Option<f64>,
    /// Wheel passages per day of the traffic, when known.
    pub wheel_passages_per_day: Option<f64>,
    /// Days until the rise: passages ÷ wheel passages per day.
    pub days: Option<f64>,
}

/// The level a rise is followed on: the day's level where known, else the first train's
/// pass-by level.
fn followed(r: &NoiseReport) -> f64 {
    r.day_level_dba
        .or_else(|| r.trains.first().map(|t| t.passby_dba))
        .unwrap_or(f64::NAN)
}

/// The first rise of the followed level by `margin_db` over the initial one, from a history
/// whose first entry is the initial roughness (iteration 0), interpolated as
/// [`crate::engine::limit::passes_to_limit`] interpolates the roughness limit.
pub fn noise_rise(
    history: &[NoiseIteration],
    margin_db: f64,
    wheel_passages_per_day: Option<f64>,
) -> NoiseRise {
    let level = match history.first() {
        Some(h) if h.noise.day_level_dba.is_some() => "day_level_dba",
        _ => "passby_dba",
    };
    let levels: Vec<(f64, f64)> = history
        .iter()
        .map(|h| (h.cumulative_passes, followed(&h.noise)))
        .collect();
    let passes = passes_to_rise(&levels, margin_db);
    NoiseRise {
        margin_db,
        level: level.to_string(),
        passes,
        wheel_passages_per_day,
        days: crate::engine::limit::days(passes, wheel_passages_per_day),
    }
}

/// Wheel passages until a followed level first rises `margin_db` (dB) above its first value,
/// from `(wheel passages, level dB)` in order (the first: the initial roughness): interpolated
/// linearly in dB between entries, not extrapolated (`None`: not reached). The logic of
/// [`noise_rise`], also used by the study metric `days_to_noise_plus_3_db`.
pub fn passes_to_rise(levels: &[(f64, f64)], margin_db: f64) -> Option<f64> {
    let (_, first) = *levels.first()?;
    let target = first + margin_db;
    levels.windows(2).find_map(|w| {
        let ((n0, l0), (n1, l1)) = (w[0], w[1]);
        (l1 >= target && l1 > l0).then(|| {
            let t = ((target - l0) / (l1 - l0)).clamp(0.0, 1.0);
            n0 + t * (n1 - n0)
        })
    })
}

/// The track-dependent part of a traffic's noise on one track, computed once (receptances,
/// contact filter, decay rate and radiation: [`physics::noise::NoiseTransfer`] per train), so
/// that the noise of any roughness is a cheap combination ([`TrafficTransfer::levels`]) equal
/// to [`noise_report`]'s levels for it (to rounding: the powers are linear in the band
/// roughness power). The study metrics keep one per point in their track facts.
///
/// [`physics::noise::NoiseTransfer`]: crate::physics::noise::NoiseTransfer
#[derive(Clone, Debug, PartialEq)]
pub struct TrafficTransfer {
    /// Exact band centres of the track response, Hz (the A-weighting's frequencies).
    centre_hz: Vec<f64>,
    /// Per train: its traffic entry and its noise per unit roughness.
    trains: Vec<(NoiseTraffic, crate::physics::noise::NoiseTransfer)>,
    /// The noise parameters (wheel roughness, receiver, period).
    params: NoiseParams,
}

/// The one-number levels of a traffic's noise for one roughness ([`TrafficTransfer::levels`]).
#[derive(Clone, Debug, PartialEq)]
pub struct NoiseLevels {
    /// Per train, in traffic order: the pass-by level L_pAeq,Tp at the receiver (7.5 m by
    /// default), rail + sleepers, dB(A) ([`TrainNoiseReport::passby_dba`]).
    pub passby_dba: Vec<f64>,
    /// The mix's equivalent level over the period (L_Aeq,24h), rail + sleepers, dB(A)
    /// ([`NoiseReport::day_level_dba`]; `None` unless every train gives trains per day).
    pub day_level_dba: Option<f64>,
}

impl NoiseLevels {
    /// The level a rise is followed on ([`noise_rise`]): the day's level where known, else the
    /// first train's pass-by level, dB(A).
    pub fn followed_dba(&self) -> f64 {
        self.day_level_dba
            .or_else(|| self.passby_dba.first().copied())
            .unwrap_or(f64::NAN)
    }
}

/// The transfer of `traffic` on `track` with `contact` and `params` ([`TrafficTransfer`]).
pub fn traffic_transfer(
    track: &NoiseTrack,
    traffic: &[NoiseTraffic],
    contact: &ContactSpec,
    params: &NoiseParams,
) -> Result<TrafficTransfer, NoiseReportError> {
    let trains = traffic
        .iter()
        .map(|t| {
            crate::physics::noise::train_noise_transfer(
                &track.response,
                &track.decay_rate_db_per_m,
                &noise_train(t, contact),
                params,
            )
            .map(|x| (t.clone(), x))
        })
        .collect::<Result<Vec<_>, _>>()?;
    Ok(TrafficTransfer {
        centre_hz: track
            .response
            .bands
            .iter()
            .map(|b| b.band.centre_hz)
            .collect(),
        trains,
        params: params.clone(),
    })
}

impl TrafficTransfer {
    /// The levels of the rail roughness `rail_roughness_db` (20 bands, dB re 1 µm): the same
    /// chain as [`noise_report`] from the band powers on.
    pub fn levels(&self, rail_roughness_db: &[f64]) -> Result<NoiseLevels, NoiseReportError> {
        if rail_roughness_db.len() != crate::physics::bands::BAND_COUNT {
            return Err(NoiseReportError::Invalid {
                field: "rail_roughness_db".into(),
                message: format!(
                    "must be 20 band levels, 0.25 m to 0.00315 m (got {})",
                    rail_roughness_db.len()
                ),
            });
        }
        let total = crate::physics::noise::combined_roughness_db(
            rail_roughness_db,
            &self.params.wheel_roughness_db,
        );
        let p = &self.params;
        let mut passby_dba = Vec::with_capacity(self.trains.len());
        let mut day = 0.0;
        for (t, x) in &self.trains {
            let powers = x.band_powers_w(&total);
            let rail: Vec<f64> = powers.iter().map(|w| w.0).collect();
            let sleeper: Vec<f64> = powers.iter().map(|w| w.1).collect();
            let a = a_weighted_power_w(&self.centre_hz, &rail)
                + a_weighted_power_w(&self.centre_hz, &sleeper);
            passby_dba.push(floored(passby_level_db(a, p)));
            if let Some(n) = t.trains_per_day {
                day += n * passage_exposure_pa2_s(a, t.axles_per_train, t.train.speed_m_s, p);
            }
        }
        let every_day =
            !self.trains.is_empty() && self.trains.iter().all(|(t, _)| t.trains_per_day.is_some());
        Ok(NoiseLevels {
            passby_dba,
            day_level_dba: every_day.then(|| floored(equivalent_level_db(day, p))),
        })
    }

    /// The trains of the traffic, in order.
    pub fn traffic(&self) -> impl Iterator<Item = &NoiseTraffic> {
        self.trains.iter().map(|(t, _)| t)
    }
}

/// The noise history of a job: its initial band levels `initial_db` (iteration 0: the
/// levels of the synthesised or measured initial profile, as the limit crossing starts from)
/// and every stored iteration (numbered from 1).
pub fn noise_history(
    track: &NoiseTrack,
    scenario: &Scenario,
    initial_db: &[f64],
    iterations: &[IterationLevels],
    params: &NoiseParams,
) -> Result<Vec<NoiseIteration>, NoiseReportError> {
    let traffic = scenario_traffic(scenario);
    let contact = ContactSpec::of_scenario(scenario);
    let initial = (0u32, initial_db.to_vec(), 0.0);
    std::iter::once(initial)
        .chain(
            (1u32..)
                .zip(iterations)
                .map(|(i, l)| (i, l.roughness_db.clone(), l.cumulative_passes)),
        )
        .map(|(iteration, levels, passes)| {
            Ok(NoiseIteration {
                iteration,
                cumulative_passes: passes,
                noise: noise_report(track, &traffic, &contact, &levels, params)?,
            })
        })
        .collect()
}
