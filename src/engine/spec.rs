//! Job specification (JSON, every field optional) and its validation into a [`Scenario`].
//!
//! "Parse, don't validate": [`parse_spec`] turns JSON into a [`JobSpec`] (unknown fields are
//! rejected with their path), [`JobSpec::validate`] checks every range once and yields the
//! [`Scenario`] the engine runs. The track's physical invariants are the model's own
//! ([`TrackParams::validate`], its errors named by the job-spec field); the job API's narrower
//! track limits are one table, [`TRACK_LIMITS`]. Defaults are the paper's mixed-traffic case on
//! soft pads without dampers.

use serde::{Deserialize, Serialize};

use crate::physics::bands::{BAND_COUNT, default_initial_spectrum_db};
use crate::physics::contact::{ContactKind, PAPER_CONTACT_STIFFNESS_N_PER_M};
use crate::physics::damper::{
    ClipModel, DamperBeam, DamperDesign, DamperParams, Elastomer, LayoutError, MaxwellFormulation,
    TwoFrequencyParams,
};
use crate::physics::interaction::InteractionParams;
use crate::physics::modal::ModalParams;
use crate::physics::temperature::{MAX_ELASTOMER_TEMPERATURE_C, MIN_ELASTOMER_TEMPERATURE_C};
use crate::physics::track::{Pads, RailParams, SpringDamper, TrackError, TrackParams};
use crate::physics::vehicle::{Train, TrainKind};
use crate::physics::wear::WearParams;

/// A validation failure: the JSON path of the offending field and what is allowed.
#[derive(Debug, Clone, PartialEq, Eq, thiserror::Error, Serialize)]
#[error("{field}: {message}")]
pub struct SpecError {
    /// Path of the field, e.g. `traffic[1].share` (empty for the whole document).
    pub field: String,
    /// What is wrong and the allowed range.
    pub message: String,
}

fn err(field: impl Into<String>, message: impl Into<String>) -> SpecError {
    spec_error(field, message)
}

/// A validation failure of `field` saying `message` (for the layers that check inputs of
/// their own against a job spec's conventions: a study's robust input, its tolerances).
pub fn spec_error(field: impl Into<String>, message: impl Into<String>) -> SpecError {
    SpecError {
        field: field.into(),
        message: message.into(),
    }
}

/// The track of a job: pads and damper presets plus any parameter override.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct TrackSpec {
    /// Pad preset: `soft` (2e8 N/m) or `stiff` (8e8 N/m), unless `pad` is given.
    pub pads: Pads,
    /// Damper design: `none`, `lumped_mass`, `discrete_beam`, `continuous_beam` or
    /// `two_frequency`.
    pub damper: DamperDesign,
    /// Explicit pad (overrides `pads`).
    pub pad: Option<SpringDamper>,
    /// Rail material and section (any field may be given; the rest default to UIC60).
    pub rail: RailParams,
    /// Sleeper spacing, m (0.1 to 2).
    pub sleeper_spacing_m: f64,
    /// Number of bays (20 to 400; the rail must hold the run).
    pub bays: usize,
    /// Rail elements per bay (2 to 16, even; the damper positions must fall on nodes).
    pub elements_per_bay: usize,
    /// Half-sleeper mass, kg (> 0).
    pub sleeper_mass_kg: f64,
    /// Ballast spring and dashpot under each half-sleeper.
    pub ballast: SpringDamper,
    /// Per-bay damper elastomer (k_d and two Maxwell elements).
    pub elastomer: Elastomer,
    /// Tuning frequency, Hz: the elastomer constants scaled by the factor that makes the
    /// absorber mass resonate at it on a rigid rail (null: canonical constants, ≈ 1027 Hz for
    /// 18 kg).
    pub tuning_hz: Option<f64>,
    /// Lumped damper mass per bay, kg.
    pub lumped_mass_kg: f64,
    /// Discrete damper beam.
    pub discrete_beam: DamperBeam,
    /// Continuous damper beam.
    pub continuous_beam: DamperBeam,
    /// Two-frequency damper: two masses per bay (each 0.1 to 100 kg) and their tunings (each
    /// 100 to 5000 Hz; `tuning_hz` must then be null).
    pub two_frequency: TwoFrequencyParams,
    /// Maxwell formulation (first order by default).
    pub maxwell_formulation: MaxwellFormulation,
    /// Length of rail a lumped or two-frequency absorber is clipped over, m (0 to the sleeper
    /// spacing and inside the bay; 0 = on one rail node; default 0.3 m, what a clip-on product
    /// spans): its mass and elastomer shared by the rail nodes it covers
    /// ([`DamperParams::clip_length_m`]).
    pub clip_length_m: f64,
    /// How a clipped absorber moves on its clip: `rigid_block` (default: one rigid block per
    /// absorber mass, heave and pitch on its elastomer spread along the clip) or `shares` (the
    /// mass and elastomer shared among the covered rail nodes, each share on its own; the
    /// default before 2026-12-25), docs/model.md §2.2 ([`DamperParams::clip_model`]).
    pub clip_model: ClipModel,
    /// Temperature of the absorber elastomer, °C (−40 to 60; default 20 °C, the reference
    /// temperature the elastomer's constants and `tuning_hz` hold at, where nothing changes):
    /// the tuned elastomer is shifted to it by time–temperature superposition (WLF for a
    /// butyl-type compound, docs/model.md §2.4; [`DamperParams::elastomer_temperature_c`]).
    pub elastomer_temperature_c: f64,
}

impl Default for TrackSpec {
    fn default() -> Self {
        let t = TrackParams::default();
        let d = DamperParams::default();
        Self {
            pads: Pads::Soft,
            damper: DamperDesign::None,
            pad: None,
            rail: t.rail,
            sleeper_spacing_m: t.sleeper_spacing_m,
            bays: t.bays,
            elements_per_bay: t.elements_per_bay,
            sleeper_mass_kg: t.sleeper_mass_kg,
            ballast: t.ballast,
            elastomer: d.elastomer,
            tuning_hz: d.tuning_hz,
            lumped_mass_kg: d.lumped_mass_kg,
            discrete_beam: d.discrete_beam,
            continuous_beam: d.continuous_beam,
            two_frequency: d.two_frequency,
            maxwell_formulation: d.formulation,
            clip_length_m: d.clip_length_m,
            clip_model: d.clip_model,
            elastomer_temperature_c: d.elastomer_temperature_c,
        }
    }
}

impl TrackSpec {
    /// The track parameters this spec describes.
    pub fn params(&self) -> TrackParams {
        TrackParams {
            rail: self.rail,
            sleeper_spacing_m: self.sleeper_spacing_m,
            bays: self.bays,
            elements_per_bay: self.elements_per_bay,
            sleeper_mass_kg: self.sleeper_mass_kg,
            pad: self.pad.unwrap_or(self.pads.spring()),
            ballast: self.ballast,
            damper: DamperParams {
                design: self.damper,
                elastomer: self.elastomer,
                tuning_hz: self.tuning_hz,
                lumped_mass_kg: self.lumped_mass_kg,
                discrete_beam: self.discrete_beam,
                continuous_beam: self.continuous_beam,
                two_frequency: self.two_frequency,
                formulation: self.maxwell_formulation,
                clip_length_m: self.clip_length_m,
                clip_model: self.clip_model,
                elastomer_temperature_c: self.elastomer_temperature_c,
                ..DamperParams::default()
            },
            clamped_ends: true,
        }
    }
}

/// A train of the traffic mix: one of the paper's by name, or custom.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(untagged)]
pub enum TrainRef {
    /// `"freight"`, `"regional"` or `"ice"`.
    Named(TrainKind),
    /// A custom train with its Table-1 fields.
    Custom(Train),
}

/// Axles of a typical train of each named kind (**choice**; the paper gives none): freight
/// 100 (a locomotive and about 24 four-axle wagons of a 600 m European freight train),
/// regional 8 (a two- or three-car multiple unit), ICE 32 (an eight-car ICE 3 / ICE T).
/// `None` for a custom train, which must give its own.
pub fn default_axles_per_train(train: &TrainRef) -> Option<u32> {
    match train {
        TrainRef::Named(TrainKind::Freight) => Some(100),
        TrainRef::Named(TrainKind::Regional) => Some(8),
        TrainRef::Named(TrainKind::Ice) => Some(32),
        TrainRef::Custom(_) => None,
    }
}

impl TrafficEntry {
    /// An entry with a share of the wheel passages and no traffic per day.
    pub fn with_share(train: TrainRef, share: f64) -> Self {
        Self {
            train,
            share: Some(share),
            trains_per_day: None,
            axles_per_train: None,
            label: None,
        }
    }

    /// Wheel passages per day over the modelled rail: trains per day × axles per train
    /// (`None` without `trains_per_day`, or for a custom train without `axles_per_train`).
    pub fn wheel_passages_per_day(&self) -> Option<f64> {
        let axles = self
            .axles_per_train
            .or_else(|| default_axles_per_train(&self.train))?;
        self.trains_per_day.map(|t| t * f64::from(axles))
    }
}

impl TrainRef {
    /// The train's parameters.
    pub fn train(&self) -> Train {
        match self {
            TrainRef::Named(k) => k.train(),
            TrainRef::Custom(t) => *t,
        }
    }

    /// A display name (`custom` for custom trains).
    pub fn name(&self) -> String {
        match self {
            TrainRef::Named(k) => k.name().to_string(),
            TrainRef::Custom(_) => "custom".to_string(),
        }
    }
}

/// One entry of the traffic mix.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct TrafficEntry {
    /// The train.
    pub train: TrainRef,
    /// Share of the wheel passages (0 to 1; the shares sum to 1). May be left out when every
    /// entry gives `trains_per_day`: it is then derived as this entry's wheel passages per day
    /// over the total ([`TrafficEntry::wheel_passages_per_day`]); given beside them it must
    /// agree with that within 1e-6.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub share: Option<f64>,
    /// Trains of this entry per day over the site (0 to 10 000), when known: every output
    /// that counts wheel passages to the ISO 3095 limit then also gives days. Either every
    /// entry gives it or none.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub trains_per_day: Option<f64>,
    /// Axles per train (1 to 1000): each axle is one wheel passage over the modelled rail.
    /// Default for the named trains ([`default_axles_per_train`]); required for a custom train
    /// with `trains_per_day`.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub axles_per_train: Option<u32>,
    /// Optional label (defaults to the train's name).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub label: Option<String>,
}

/// The named initial spectra.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize, Default)]
#[serde(rename_all = "snake_case")]
pub enum SpectrumKind {
    /// ISO 3095:2013 / TSI limit minus 5 dB (docs/model.md §5 default).
    #[default]
    Iso3095Minus5db,
}

/// The initial rail roughness.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct RoughnessSpec {
    /// A named spectrum (used unless `levels_db` or `measured` is given).
    pub spectrum: SpectrumKind,
    /// Explicit band levels, dB re 1 µm, 20 values from the 0.25 m band to the 0.00315 m band
    /// (each −60 to +40 dB).
    pub levels_db: Option<Vec<f64>>,
    /// Seed of the random phases (ChaCha20).
    pub seed: u64,
    /// A stored measured record to start from (the service fills in its data at submission).
    #[serde(skip_serializing_if = "Option::is_none")]
    pub measured: Option<MeasuredRoughness>,
}

impl Default for RoughnessSpec {
    fn default() -> Self {
        Self {
            spectrum: SpectrumKind::Iso3095Minus5db,
            levels_db: None,
            seed: 1,
            measured: None,
        }
    }
}

/// How a measured record starts a job.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, Serialize, Deserialize, Default)]
#[serde(rename_all = "snake_case")]
pub enum MeasuredMode {
    /// Its one-third-octave spectrum, synthesised with the job's seeded random phases over the
    /// whole rail (the default: works for any record length).
    #[default]
    Spectrum,
    /// Its processed profile placed over the result window (resampled to 0.5 mm, faded into
    /// the synthesised spectrum over `window.taper_m` at each end); the rail outside the
    /// window is synthesised from its spectrum. Needs a processed record at least as long as
    /// the window.
    Profile,
}

/// A measured record as the initial roughness.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct MeasuredRoughness {
    /// Id of the stored record (`/v1/roughness/{id}`).
    pub record: String,
    /// Spectrum (default) or profile.
    #[serde(default)]
    pub mode: MeasuredMode,
    /// The record's processed data, filled in by the service at submission from the stored
    /// record (so a job never depends on the record staying stored).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub data: Option<MeasuredData>,
}

/// The data of a measured record a job starts from.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct MeasuredData {
    /// The record the data was taken from.
    pub record: String,
    /// Its band levels, dB re 1 µm, 20 values (0.25 m first).
    pub levels_db: Vec<f64>,
    /// Mode `profile`: its processed heights, m, every 0.5 mm from the start of the result
    /// window (at least as many samples as the window holds).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub profile_m: Option<Vec<f64>>,
}

/// A calibration of the wear coefficient a job uses.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct WearCalibration {
    /// Id of the stored calibration (`/v1/calibrations/{id}`).
    pub id: String,
    /// Its fitted K, kg/(N m), filled in by the service at submission (then also
    /// `wear.coefficient`).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub coefficient_kg_per_n_m: Option<f64>,
}

/// The wear and result window.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct WindowSpec {
    /// Start, m (default 12: the middle 10 bays).
    pub start_m: f64,
    /// End, m (default 18).
    pub end_m: f64,
    /// Raised-cosine taper at each end of the wear window, m (default 0.1 m, **choice**):
    /// the fluctuating wear is faded in and out so no step or kink appears at the ends.
    pub taper_m: f64,
}

impl Default for WindowSpec {
    fn default() -> Self {
        Self {
            start_m: 12.0,
            end_m: 18.0,
            taper_m: 0.1,
        }
    }
}

/// The longest name of a job, a study or an optimisation, in characters.
pub const MAX_NAME_CHARS: usize = 200;

/// A job: track, traffic, iterations and model choices. Every field is optional.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct JobSpec {
    /// Free-text name (at most 200 characters).
    pub name: String,
    /// The track.
    pub track: TrackSpec,
    /// The traffic mix by wheel passages (default freight 0.44, regional 0.22, ICE 0.34).
    pub traffic: Vec<TrafficEntry>,
    /// Number of iterations (1 to 10 000).
    pub iterations: u32,
    /// Wheel passages represented by each iteration (1 to 1e8).
    pub passes_per_iteration: f64,
    /// Initial roughness.
    pub initial_roughness: RoughnessSpec,
    /// Contact law: `linear` (default) or `hertz`.
    pub contact: ContactKind,
    /// Contact stiffness k_H at the static load, N/m (1e7 to 1e11).
    pub contact_stiffness_n_per_m: f64,
    /// Wear model.
    pub wear: WearParams,
    /// A stored calibration of the wear coefficient to use (`{"id": …}`; the service sets
    /// `wear.coefficient` to its fitted K at submission and records it here).
    #[serde(skip_serializing_if = "Option::is_none")]
    pub wear_calibration: Option<WearCalibration>,
    /// Distance per interaction time step, m (1e-4 to 1e-3; must divide 0.5 mm).
    pub step_m: f64,
    /// Wear and result window.
    pub window: WindowSpec,
    /// Modal basis controls.
    pub modal: ModalParams,
    /// Which iterations keep the rail profile over the result window in the store (`all`,
    /// `last`, or `{"every": n}`: every n-th and the last). Spectra, growth rates and forces
    /// are kept for every iteration whatever this says; the profile is 96 KB per iteration
    /// for the default 6 m window. Default `all`; a study's runs default to `last`.
    pub keep_profiles: KeepProfiles,
}

/// Which iterations keep their window profile (see [`JobSpec::keep_profiles`]).
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize, Default)]
#[serde(rename_all = "snake_case")]
pub enum KeepProfiles {
    /// Every iteration.
    #[default]
    All,
    /// The last iteration only.
    Last,
    /// Every n-th iteration (n ≥ 1) and the last.
    Every(u32),
}

impl KeepProfiles {
    /// Whether iteration `n` (1-based) of `of` keeps its profile.
    pub fn keeps(self, n: u32, of: u32) -> bool {
        match self {
            KeepProfiles::All => true,
            KeepProfiles::Last => n == of,
            KeepProfiles::Every(k) => n == of || (k > 0 && n.is_multiple_of(k)),
        }
    }
}

/// The paper's traffic mix by wheel passages (§5): freight 44 %, regional 22 %, ICE 34 % —
/// the default traffic of a job and the mixed-traffic case of the paper report.
pub const PAPER_TRAFFIC_MIX: [(TrainKind, f64); 3] = [
    (TrainKind::Freight, 0.44),
    (TrainKind::Regional, 0.22),
    (TrainKind::Ice, 0.34),
];

impl Default for JobSpec {
    fn default() -> Self {
        Self {
            name: "railwear job".to_string(),
            track: TrackSpec::default(),
            traffic: PAPER_TRAFFIC_MIX
                .iter()
                .map(|&(kind, share)| TrafficEntry::with_share(TrainRef::Named(kind), share))
                .collect(),
            iterations: 10,
            passes_per_iteration: 20_000.0,
            initial_roughness: RoughnessSpec::default(),
            contact: ContactKind::Linear,
            contact_stiffness_n_per_m: PAPER_CONTACT_STIFFNESS_N_PER_M,
            wear: WearParams::default(),
            wear_calibration: None,
            step_m: 0.5e-3,
            window: WindowSpec::default(),
            modal: ModalParams::default(),
            keep_profiles: KeepProfiles::All,
        }
    }
}

/// One train of a validated scenario.
#[derive(Clone, Debug, PartialEq)]
pub struct ScenarioTrain {
    /// Label used in results.
    pub label: String,
    /// Parameters.
    pub train: Train,
    /// Share of wheel passages.
    pub share: f64,
}

/// A validated job, ready for the engine.
#[derive(Clone, Debug, PartialEq)]
pub struct Scenario {
    /// The normalised spec (defaults filled in).
    pub spec: JobSpec,
    /// Track parameters.
    pub track: TrackParams,
    /// Trains and shares.
    pub trains: Vec<ScenarioTrain>,
    /// Initial band levels, dB re 1 µm.
    pub initial_levels_db: [f64; BAND_COUNT],
    /// Wheel passages per day over the modelled rail, when the traffic gives trains per day.
    pub wheel_passages_per_day: Option<f64>,
    /// Interaction controls.
    pub interaction: InteractionParams,
}

/// Sampling of every job's profile grid along the whole rail, m (docs/model.md §5
/// **choice**).
pub const PROFILE_DX_M: f64 = 0.5e-3;

/// Least distance between any wheel and either clamped end of the rail during a run, m
/// (**choice**: five 0.6 m bays). The clamped ends reflect bending waves; near them the track
/// is stiffer than the track it models, so no wheel runs closer than this.
pub const END_CLEARANCE_M: f64 = 3.0;

/// Lead-in of a run before the result window, m (12 bays): the wheels start at their static
/// deflection and their start transient has decayed before the window (it is shortened, down
/// to [`MIN_LEAD_IN_M`], when the window starts closer to the end).
pub const LEAD_IN_M: f64 = 7.2;

/// The shortest lead-in accepted, m (three bays).
pub const MIN_LEAD_IN_M: f64 = 1.8;

/// Distance the trailing wheel runs past the end of the window, m, so the force is known up to
/// the window's end.
pub const RUN_OVERRUN_M: f64 = 0.02;

/// Parses JSON into a [`JobSpec`], naming the path of any malformed or unknown field.
pub fn parse_spec(json: &str) -> Result<JobSpec, SpecError> {
    parse_with_path(json)
}

/// Parses JSON into `T`, naming the path of a malformed or unknown field in the error.
pub fn parse_with_path<T: serde::de::DeserializeOwned>(json: &str) -> Result<T, SpecError> {
    let de = &mut serde_json::Deserializer::from_str(json);
    serde_path_to_error::deserialize(de).map_err(|e| {
        let path = e.path().to_string();
        let field = if path == "." || path == "?" {
            String::new()
        } else {
            path
        };
        err(field, e.into_inner().to_string())
    })
}

/// A value as a message shows it: at most 12 significant digits, so that a sum of decimal
/// inputs reads as typed (`1.46`, not `1.4600000000000002`); non-finite values as they are.
pub fn shown(v: f64) -> String {
    if !v.is_finite() {
        return format!("{v}");
    }
    let rounded: f64 = format!("{v:.11e}").parse().unwrap_or(v);
    format!("{rounded}")
}

fn finite_in(field: &str, v: f64, lo: f64, hi: f64, unit: &str) -> Result<(), SpecError> {
    if v.is_finite() && v >= lo && v <= hi {
        Ok(())
    } else {
        Err(err(
            field,
            format!(
                "must be a finite number from {lo} to {hi} {unit} (got {})",
                shown(v)
            ),
        ))
    }
}

fn positive(field: &str, v: f64, unit: &str) -> Result<(), SpecError> {
    if v.is_finite() && v > 0.0 {
        Ok(())
    } else {
        Err(err(
            field,
            format!("must be a finite number > 0 {unit} (got {})", shown(v)),
        ))
    }
}

/// How a value of [`TRACK_LIMITS`] is read and what kind of number it is.
#[derive(Clone, Copy, Debug)]
pub enum LimitValue {
    /// A real number in `unit` (`None`: the field is not given, nothing to check).
    Real(fn(&TrackSpec) -> Option<f64>, &'static str),
    /// A whole number.
    Count(fn(&TrackSpec) -> usize),
    /// An even whole number.
    EvenCount(fn(&TrackSpec) -> usize),
}

/// One limit of the job API on the track, narrower than the track model accepts.
#[derive(Clone, Copy, Debug)]
pub struct TrackLimit {
    /// The job-spec field.
    pub field: &'static str,
    /// Least value allowed.
    pub min: f64,
    /// Largest value allowed.
    pub max: f64,
    /// Its value.
    pub value: LimitValue,
    /// Why the service holds jobs to this range.
    pub why: &'static str,
}

/// The job API's own limits on the track, checked before the model's invariants (every
/// other range of a track — positive stiffnesses and masses, the mesh, the damper tunings
/// and masses — is the physics' own, checked once by
/// [`TrackParams::validate`](crate::physics::track::TrackParams::validate)).
pub const TRACK_LIMITS: [TrackLimit; 7] = [
    TrackLimit {
        field: "track.rail.poisson",
        min: 0.0,
        max: 0.49,
        value: LimitValue::Real(|t| Some(t.rail.poisson), ""),
        why: "a rail steel, not any elastic solid (the model takes −1 < ν < 0.5)",
    },
    TrackLimit {
        field: "track.rail.loss_factor",
        min: crate::physics::receptance::LOSS_FACTOR_RANGE.0,
        max: crate::physics::receptance::LOSS_FACTOR_RANGE.1,
        value: LimitValue::Real(|t| Some(t.rail.loss_factor), ""),
        why: "a rail's damping; a loss factor above 1 is no rail",
    },
    TrackLimit {
        field: "track.sleeper_spacing_m",
        min: 0.1,
        max: 2.0,
        value: LimitValue::Real(|t| Some(t.sleeper_spacing_m), "m"),
        why: "a ballasted track's sleeper spacing",
    },
    TrackLimit {
        field: "track.bays",
        min: 20.0,
        max: 400.0,
        value: LimitValue::Count(|t| t.bays),
        why: "the rail must hold a run and its clearances; at most 400 bays keep a job's \
              model small",
    },
    TrackLimit {
        field: "track.elements_per_bay",
        min: 2.0,
        max: 16.0,
        value: LimitValue::EvenCount(|t| t.elements_per_bay),
        why: "the damper positions must fall on nodes (mid-bay); at most 16 keep a job's \
              model small",
    },
    TrackLimit {
        field: "track.maxwell_formulation.mass_per_bay_kg",
        min: 1e-4,
        max: 10.0,
        value: LimitValue::Real(
            |t| match t.maxwell_formulation {
                MaxwellFormulation::InternalMass { mass_per_bay_kg } => Some(mass_per_bay_kg),
                MaxwellFormulation::FirstOrder {} => None,
            },
            "kg",
        ),
        why: "a small internal mass only regularises the Maxwell element",
    },
    TrackLimit {
        field: "track.elastomer_temperature_c",
        min: MIN_ELASTOMER_TEMPERATURE_C,
        max: MAX_ELASTOMER_TEMPERATURE_C,
        value: LimitValue::Real(|t| Some(t.elastomer_temperature_c), "°C"),
        why: "a rail's temperature over a European year, inside the range where the default \
              compound's WLF shift holds (its glass transition is −68 °C)",
    },
];

/// Checks [`TRACK_LIMITS`] in order.
fn check_track_limits(t: &TrackSpec) -> Result<(), SpecError> {
    for l in &TRACK_LIMITS {
        let in_range = |n: usize| (l.min..=l.max).contains(&(n as f64));
        match l.value {
            LimitValue::Real(value, unit) => {
                if let Some(v) = value(t) {
                    finite_in(l.field, v, l.min, l.max, unit)?;
                }
            }
            LimitValue::Count(value) => {
                let n = value(t);
                if !in_range(n) {
                    return Err(err(
                        l.field,
                        format!("must be from {} to {} (got {n})", l.min, l.max),
                    ));
                }
            }
            LimitValue::EvenCount(value) => {
                let n = value(t);
                if !in_range(n) || !n.is_multiple_of(2) {
                    return Err(err(
                        l.field,
                        format!(
                            "must be an even number from {} to {} (got {n})",
                            l.min, l.max
                        ),
                    ));
                }
            }
        }
    }
    Ok(())
}

/// The job-spec field of a track-model parameter path (`rail.poisson` → `track.rail.poisson`,
/// `damper.elastomer.…` → `track.elastomer.…`, `damper.formulation.…` →
/// `track.maxwell_formulation.…`, `damper.x` → `track.x`); `None` for a model parameter a
/// job cannot set.
fn track_field(model_field: &str) -> Option<String> {
    const PREFIXES: [(&str, &str); 6] = [
        ("rail.", "track.rail."),
        ("pad.", "track.pad."),
        ("ballast.", "track.ballast."),
        ("damper.elastomer.", "track.elastomer."),
        ("damper.formulation.", "track.maxwell_formulation."),
        ("damper.", "track."),
    ];
    const FIELDS: [&str; 4] = [
        "sleeper_spacing_m",
        "sleeper_mass_kg",
        "bays",
        "elements_per_bay",
    ];
    const NOT_IN_A_JOB: [&str; 8] = [
        "damper.two_frequency.position_m",
        "damper.lumped_position_m",
        "damper.discrete_beam_length_m",
        "damper.discrete_beam_start_m",
        "damper.elastomer_shift.reference_temperature_c",
        "damper.elastomer_shift.law.c1",
        "damper.elastomer_shift.law.c2_k",
        "damper.elastomer_shift.law.activation_energy_j_per_mol",
    ];
    if NOT_IN_A_JOB.contains(&model_field) {
        return None;
    }
    if FIELDS.contains(&model_field) {
        return Some(format!("track.{model_field}"));
    }
    PREFIXES
        .iter()
        .find(|(model, _)| model_field.starts_with(model))
        .map(|(model, spec)| format!("{spec}{}", &model_field[model.len()..]))
}

/// A track-model error as the job-spec field it concerns.
fn track_error(e: TrackError) -> SpecError {
    match e {
        TrackError::OutOfRange {
            field,
            value,
            allowed,
        } => match track_field(field) {
            Some(f) => err(f, format!("must be {allowed} (got {value})")),
            None => err("track", e.to_string()),
        },
        TrackError::Layout(LayoutError::ClipOutsideBay { .. }) => {
            err("track.clip_length_m", e.to_string())
        }
        TrackError::Layout(_) => err("track", e.to_string()),
    }
}

impl JobSpec {
    /// Number of profile samples (every [`PROFILE_DX_M`]) in the result window
    /// [start_m, end_m) (0 for an invalid window).
    pub fn window_samples(&self) -> usize {
        let w = &self.window;
        if !(w.start_m.is_finite() && w.end_m.is_finite() && w.end_m > w.start_m && w.end_m < 1e4) {
            return 0;
        }
        let n = (w.end_m / PROFILE_DX_M).ceil() as usize + 2;
        let grid = crate::physics::profile::Profile {
            x0_m: 0.0,
            dx_m: PROFILE_DX_M,
            heights_m: vec![0.0; n],
        };
        grid.window_range(w.start_m, w.end_m).len()
    }

    /// Checks `initial_roughness.measured`: its levels when its data is filled in.
    fn validate_measured(&self) -> Result<Option<[f64; BAND_COUNT]>, SpecError> {
        let Some(m) = &self.initial_roughness.measured else {
            return Ok(None);
        };
        if self.initial_roughness.levels_db.is_some() {
            return Err(err(
                "initial_roughness.measured",
                "give either levels_db or measured, not both",
            ));
        }
        if m.record.is_empty() || m.record.chars().count() > 64 {
            return Err(err(
                "initial_roughness.measured.record",
                "the id of a stored roughness record (1 to 64 characters)",
            ));
        }
        let Some(d) = &m.data else {
            return Ok(None);
        };
        if d.record != m.record {
            return Err(err(
                "initial_roughness.measured.data.record",
                format!(
                    "the data belongs to record {} but record is {}: leave data out, the service fills it in",
                    d.record, m.record
                ),
            ));
        }
        if d.levels_db.len() != BAND_COUNT {
            return Err(err(
                "initial_roughness.measured.data.levels_db",
                format!(
                    "must hold {BAND_COUNT} band levels (got {})",
                    d.levels_db.len()
                ),
            ));
        }
        let mut out = [0.0; BAND_COUNT];
        for (i, v) in d.levels_db.iter().enumerate() {
            finite_in(
                &format!("initial_roughness.measured.data.levels_db[{i}]"),
                *v,
                -200.0,
                60.0,
                "dB re 1 µm",
            )?;
            out[i] = *v;
        }
        match (m.mode, &d.profile_m) {
            (MeasuredMode::Profile, None) => {
                return Err(err(
                    "initial_roughness.measured.data.profile_m",
                    "mode profile needs the record's profile (the service fills it in)",
                ));
            }
            (MeasuredMode::Profile, Some(p)) => {
                let need = self.window_samples();
                if p.len() < need {
                    return Err(err(
                        "initial_roughness.measured.data.profile_m",
                        format!(
                            "holds {} samples, the result window needs {need} (every 0.5 mm)",
                            p.len()
                        ),
                    ));
                }
                if let Some(i) = p.iter().position(|h| !h.is_finite() || h.abs() > 0.01) {
                    return Err(err(
                        format!("initial_roughness.measured.data.profile_m[{i}]"),
                        "must be a finite height within ±0.01 m",
                    ));
                }
            }
            (MeasuredMode::Spectrum, _) => {}
        }
        Ok(Some(out))
    }

    /// Checks that the result window leaves every wheel of `trains` clear of the clamped ends
    /// of the `rail_length` (m) rail, with a lead-in before it.
    fn validate_window_span(
        &self,
        trains: &[ScenarioTrain],
        rail_length: f64,
    ) -> Result<(), SpecError> {
        let win = &self.window;
        let longest_spacing = trains
            .iter()
            .map(|t| t.train.wheel_spacing_m)
            .fold(0.0, f64::max);
        let last_end = rail_length - END_CLEARANCE_M - RUN_OVERRUN_M - longest_spacing;
        let first_start = END_CLEARANCE_M + MIN_LEAD_IN_M;
        if !(win.start_m.is_finite() && win.start_m >= first_start && win.start_m < last_end) {
            return Err(err(
                "window.start_m",
                format!(
                    "must be from {first_start} m to below {last_end} m (got {}): every wheel \
                     stays at least {END_CLEARANCE_M} m from both clamped rail ends and the \
                     run has a lead-in of at least {MIN_LEAD_IN_M} m before the window",
                    win.start_m
                ),
            ));
        }
        if !(win.end_m.is_finite() && win.end_m >= win.start_m + 0.5 && win.end_m <= last_end) {
            return Err(err(
                "window.end_m",
                format!(
                    "must be from window.start_m + 0.5 = {} m to {last_end} m (got {}): the \
                     leading wheel ({longest_spacing} m ahead) must end the run at least \
                     {END_CLEARANCE_M} m from the clamped end of the {rail_length} m rail",
                    win.start_m + 0.5,
                    win.end_m
                ),
            ));
        }
        Ok(())
    }

    /// Checks the wear parameters (and that a calibration's K is the coefficient used).
    fn validate_wear(&self) -> Result<(), SpecError> {
        let w = &self.wear;
        if let Some(c) = &self.wear_calibration
            && let Some(k) = c.coefficient_kg_per_n_m
            && k != w.coefficient
        {
            return Err(err(
                "wear.coefficient",
                format!(
                    "must equal the K of wear_calibration {} ({k} kg/(N m)); leave the \
                     coefficient out",
                    c.id
                ),
            ));
        }
        finite_in("wear.coefficient", w.coefficient, 0.0, 1e-6, "kg/(N m)")?;
        finite_in("wear.creepage", w.creepage, 0.0, 0.1, "")?;
        finite_in("wear.friction", w.friction, 0.01, 1.0, "")?;
        finite_in("wear.contact_width_m", w.contact_width_m, 1e-3, 0.05, "m")?;
        positive("wear.rail_density_kg_m3", w.rail_density_kg_m3, "kg/m³")?;
        positive("wear.youngs_modulus_pa", w.youngs_modulus_pa, "Pa")?;
        finite_in("wear.poisson", w.poisson, 0.0, 0.49, "")?;
        finite_in(
            "wear.quadrature_step_m",
            w.quadrature_step_m,
            1e-6,
            1e-3,
            "m",
        )?;
        // Any element the diagnostic allows (0.5 mm / n, n = 1 to 16): a user must be able to
        // check convergence in a job. The cost grows as 1/h² to 1/h³.
        finite_in(
            "wear.non_steady_element_m",
            w.non_steady_element_m,
            0.03125e-3,
            0.5e-3,
            "m",
        )?;
        let per_sample = PROFILE_DX_M / w.non_steady_element_m;
        if (per_sample - per_sample.round()).abs() > 1e-6 {
            return Err(err(
                "wear.non_steady_element_m",
                "must divide 0.5 mm into a whole number of elements (0.5 mm / n, n = 1 to 16)",
            ));
        }
        let (lo, hi) = crate::physics::transient::OFFSETS_RANGE;
        if !(lo..=hi).contains(&w.non_steady_offsets) {
            return Err(err(
                "wear.non_steady_offsets",
                format!("must be a whole number from {lo} to {hi}"),
            ));
        }
        let (lo, hi) = crate::physics::kalker3d::LATERAL_ELEMENTS_RANGE;
        if !(lo..=hi).contains(&w.lateral_elements) {
            return Err(err(
                "wear.lateral_elements",
                format!("must be a whole number from {lo} to {hi}"),
            ));
        }
        if let Some(l) = w.reference_length_m {
            let (lo, hi) = crate::physics::transient::REFERENCE_LENGTH_RANGE_M;
            finite_in("wear.reference_length_m", l, lo, hi, "m")?;
        }
        Ok(())
    }

    /// Checks the traffic: the trains, their labels and their shares — given, or derived from
    /// trains per day × axles per train. Returns the trains, the wheel passages per day (when
    /// known) and the share of each entry.
    #[allow(clippy::type_complexity)]
    fn validate_traffic(&self) -> Result<(Vec<ScenarioTrain>, Option<f64>, Vec<f64>), SpecError> {
        if self.traffic.is_empty() || self.traffic.len() > 10 {
            return Err(err("traffic", "must list 1 to 10 trains"));
        }
        let per_day_given = self
            .traffic
            .iter()
            .filter(|e| e.trains_per_day.is_some())
            .count();
        if per_day_given != 0 && per_day_given != self.traffic.len() {
            let i = self
                .traffic
                .iter()
                .position(|e| e.trains_per_day.is_none())
                .unwrap_or(0);
            return Err(err(
                format!("traffic[{i}].trains_per_day"),
                "either every traffic entry gives trains_per_day or none does",
            ));
        }
        let mut per_day = Vec::with_capacity(self.traffic.len());
        for (i, e) in self.traffic.iter().enumerate() {
            if let Some(t) = e.trains_per_day {
                finite_in(
                    &format!("traffic[{i}].trains_per_day"),
                    t,
                    0.0,
                    10_000.0,
                    "trains per day",
                )?;
            }
            if let Some(a) = e.axles_per_train
                && !(1..=1000).contains(&a)
            {
                return Err(err(
                    format!("traffic[{i}].axles_per_train"),
                    format!("must be from 1 to 1000 (got {a})"),
                ));
            }
            if e.trains_per_day.is_some() {
                match e.wheel_passages_per_day() {
                    Some(p) => per_day.push(p),
                    None => {
                        return Err(err(
                            format!("traffic[{i}].axles_per_train"),
                            "a custom train with trains_per_day must give axles_per_train (1 to 1000)",
                        ));
                    }
                }
            }
        }
        let total_per_day: f64 = per_day.iter().sum();
        let derived = !per_day.is_empty();
        if derived && total_per_day <= 0.0 {
            return Err(err(
                "traffic[0].trains_per_day",
                "the traffic must have some trains per day (all are 0)",
            ));
        }
        let mut trains = Vec::new();
        let mut shares = Vec::new();
        let mut total = 0.0;
        for (i, e) in self.traffic.iter().enumerate() {
            let train = e.train.train();
            let f = |name: &str| format!("traffic[{i}].train.{name}");
            finite_in(&f("speed_m_s"), train.speed_m_s, 1.0, 150.0, "m/s")?;
            finite_in(
                &f("unsprung_mass_kg"),
                train.unsprung_mass_kg,
                10.0,
                10_000.0,
                "kg",
            )?;
            finite_in(&f("static_load_n"), train.static_load_n, 1e3, 5e5, "N")?;
            finite_in(&f("wheel_spacing_m"), train.wheel_spacing_m, 0.5, 5.0, "m")?;
            finite_in(&f("wheel_radius_m"), train.wheel_radius_m, 0.2, 1.0, "m")?;
            let field = format!("traffic[{i}].share");
            let share = match (e.share, derived) {
                (Some(s), false) => {
                    finite_in(&field, s, 0.0, 1.0, "")?;
                    s
                }
                (None, false) => {
                    return Err(err(
                        field,
                        "is required (0 to 1) unless every entry gives trains_per_day",
                    ));
                }
                (given, true) => {
                    let s = per_day[i] / total_per_day;
                    if let Some(g) = given
                        && !(g.is_finite() && (g - s).abs() <= 1e-6)
                    {
                        return Err(err(
                            field,
                            format!(
                                "must agree with trains_per_day × axles_per_train ({s:.6}; got \
                                 {g}); leave it out to derive it"
                            ),
                        ));
                    }
                    s
                }
            };
            total += share;
            let label = e.label.clone().unwrap_or_else(|| e.train.name());
            if label.is_empty() || label.chars().count() > 50 {
                return Err(err(format!("traffic[{i}].label"), "1 to 50 characters"));
            }
            if trains.iter().any(|t: &ScenarioTrain| t.label == label) {
                return Err(err(
                    format!("traffic[{i}].label"),
                    format!("duplicate train label {label:?}: give each entry a distinct label"),
                ));
            }
            trains.push(ScenarioTrain {
                label,
                train,
                share,
            });
            shares.push(share);
        }
        if !derived && (total - 1.0).abs() > 1e-6 {
            return Err(err(
                "traffic",
                format!("the shares must sum to 1 (got {})", shown(total)),
            ));
        }
        Ok((trains, derived.then_some(total_per_day), shares))
    }

    /// Checks every field and builds the [`Scenario`].
    pub fn validate(&self) -> Result<Scenario, SpecError> {
        if self.name.chars().count() > MAX_NAME_CHARS {
            return Err(err("name", "at most 200 characters"));
        }
        let t = &self.track;
        check_track_limits(t)?;
        let track = t.params();
        track.validate().map_err(track_error)?;
        let rail_length = track.rail_length_m();

        if self.traffic.is_empty() || self.traffic.len() > 10 {
            return Err(err("traffic", "must list 1 to 10 trains"));
        }
        let (trains, wheel_passages_per_day, shares) = self.validate_traffic()?;
        if !(1..=10_000).contains(&self.iterations) {
            return Err(err(
                "iterations",
                format!("must be from 1 to 10000 (got {})", self.iterations),
            ));
        }
        finite_in(
            "passes_per_iteration",
            self.passes_per_iteration,
            1.0,
            1e8,
            "wheel passages",
        )?;
        let measured_levels = self.validate_measured()?;
        let initial_levels_db = match &self.initial_roughness.levels_db {
            None if measured_levels.is_some() => measured_levels.unwrap_or_default(),
            None => match self.initial_roughness.spectrum {
                SpectrumKind::Iso3095Minus5db => default_initial_spectrum_db(),
            },
            Some(levels) => {
                if levels.len() != BAND_COUNT {
                    return Err(err(
                        "initial_roughness.levels_db",
                        format!(
                            "must hold {BAND_COUNT} band levels, 0.25 m to 0.00315 m (got {})",
                            levels.len()
                        ),
                    ));
                }
                let mut out = [0.0; BAND_COUNT];
                for (i, v) in levels.iter().enumerate() {
                    finite_in(
                        &format!("initial_roughness.levels_db[{i}]"),
                        *v,
                        -60.0,
                        40.0,
                        "dB re 1 µm",
                    )?;
                    out[i] = *v;
                }
                out
            }
        };
        finite_in(
            "contact_stiffness_n_per_m",
            self.contact_stiffness_n_per_m,
            1e7,
            1e11,
            "N/m",
        )?;
        self.validate_wear()?;
        finite_in("step_m", self.step_m, 1e-4, 1e-3, "m")?;
        let ratio = PROFILE_DX_M / self.step_m;
        if (ratio - ratio.round()).abs() > 1e-6 {
            return Err(err(
                "step_m",
                "must divide 0.5 mm into a whole number of steps (0.5, 0.25, 0.125 … mm)",
            ));
        }
        self.validate_window_span(&trains, rail_length)?;
        let win = &self.window;
        finite_in(
            "window.taper_m",
            win.taper_m,
            0.0,
            0.25 * (win.end_m - win.start_m),
            "m",
        )?;
        finite_in(
            "modal.cutoff_hz",
            self.modal.cutoff_hz,
            500.0,
            20_000.0,
            "Hz",
        )?;
        finite_in(
            "modal.reduction_cutoff_hz",
            self.modal.reduction_cutoff_hz,
            self.modal.cutoff_hz,
            40_000.0,
            "Hz",
        )?;
        if let KeepProfiles::Every(0) = self.keep_profiles {
            return Err(err(
                "keep_profiles.every",
                "must be a whole number of iterations ≥ 1 (got 0)",
            ));
        }
        let interaction = InteractionParams {
            start_m: (win.start_m - LEAD_IN_M).max(END_CLEARANCE_M),
            end_m: win.end_m,
            overrun_m: RUN_OVERRUN_M,
            step_m: self.step_m,
            window_start_m: win.start_m,
            window_end_m: win.end_m,
            contact_stiffness_n_per_m: self.contact_stiffness_n_per_m,
            contact: self.contact,
            ..InteractionParams::default()
        };
        for (i, t) in trains.iter().enumerate() {
            if let Err(e) = interaction.validate(rail_length, &t.train) {
                return Err(err(
                    format!("traffic[{i}].train"),
                    format!("does not fit the track: {e}"),
                ));
            }
        }
        let mut spec = self.clone();
        for (e, share) in spec.traffic.iter_mut().zip(shares) {
            e.share = Some(share);
        }
        Ok(Scenario {
            spec,
            track,
            trains,
            initial_levels_db,
            wheel_passages_per_day,
            interaction,
        })
    }
}
