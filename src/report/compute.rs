//! The numbers behind every figure: receptances, force spectra, growth rates, roughness
//! spectra and profiles, mixed traffic through the engine, and the multi-iteration evolution.

use std::sync::Mutex;
use std::sync::atomic::{AtomicUsize, Ordering};
use std::time::Instant;

use serde::Serialize;

use crate::engine::evolution::{Engine, growth_rates};
use crate::engine::spec::{JobSpec, PROFILE_DX_M, Scenario, TrackSpec};
use crate::physics::bands::{ISO3095_LIMIT_DB, nominal_centres_m};
use crate::physics::damper::{DamperDesign, DamperParams};
use crate::physics::interaction::{MovingLoadModel, felt_roughness, run};
use crate::physics::modal::ModalBasis;
use crate::physics::profile::Profile;
use crate::physics::receptance::{
    Route, find_pinned_pinned, log_frequencies, pinned_pinned_grid, point_receptances,
};
use crate::physics::roughness::synthesize;
use crate::physics::spectrum::{ROUGHNESS_REFERENCE_M, band_rms, rms_to_db};
use crate::physics::track::{Pads, TrackModel, TrackParams};
use crate::physics::vehicle::TrainKind;
use crate::physics::wear::wheel_wear;

/// Wheel passages of the paper's single wear step (1e5 two-wheel passages).
pub const PAPER_PASSES: f64 = 2e5;
/// Nominal loss factor of the damper rubber (paper §2.2).
pub const NOMINAL_LOSS_FACTOR: f64 = 0.34;
/// Above-sleeper receptance point, m.
pub const ABOVE_SLEEPER_M: f64 = 15.0;
/// Start of the sleeper bay drawn in Fig. 13, m (a sleeper at 15.0 m, the next at 15.6 m).
pub const BAY_START_M: f64 = 15.0;

/// Fig. 5: the canonical elastomer (tuned to 1050 Hz).
#[derive(Debug, Clone, Serialize)]
pub struct Fig5 {
    /// Frequencies, Hz.
    pub frequency_hz: Vec<f64>,
    /// Im k*/k_d (dimensionless).
    pub loss_factor: Vec<f64>,
    /// Re k*/k_d (dimensionless).
    pub stiffness_ratio: Vec<f64>,
    /// The rubber's nominal loss factor.
    pub nominal_loss_factor: f64,
}

/// One train on one track, single step of [`PAPER_PASSES`] wheel passages.
#[derive(Debug, Clone, Serialize)]
pub struct TrainCase {
    /// Train name.
    pub train: String,
    /// Speed, m/s.
    pub speed_m_s: f64,
    /// Wavelength of this track's pinned–pinned frequency at this speed, V/f_pp, m.
    pub pinned_pinned_wavelength_m: f64,
    /// Dynamic force band levels of the leading wheel, dB re 1 N.
    pub force_leading_db: Vec<f64>,
    /// Dynamic force band levels of the trailing wheel, dB re 1 N.
    pub force_trailing_db: Vec<f64>,
    /// Largest and smallest contact force, N.
    pub force_range_n: (f64, f64),
    /// Whether a wheel lost contact.
    pub contact_lost: bool,
    /// Growth rate per band, paper Eq. (4), per wheel passage.
    pub growth_rate_per_pass: Vec<f64>,
    /// Roughness band levels after the passages, dB re 1 µm.
    pub final_levels_db: Vec<f64>,
    /// Final profile over the bay of Fig. 13, µm (freight only, else empty).
    pub bay_final_um: Vec<f64>,
    /// Wear of one wheel passage over the window (before mean removal), m: per-sample values
    /// are not stored; this is their mean (the uniform wear).
    pub mean_wear_per_pass_m: f64,
}

/// One track (pads × damper design).
#[derive(Debug, Clone, Serialize)]
pub struct TrackCase {
    /// Pads name.
    pub pads: String,
    /// Damper design name.
    pub damper: String,
    /// Frequencies of the receptance, Hz.
    pub frequency_hz: Vec<f64>,
    /// Above-sleeper receptance level 20 log10|H|, dB re 1 m/N (modal route).
    pub receptance_db: Vec<f64>,
    /// Pinned–pinned frequency (MODEL.md §3 definition), Hz.
    pub pinned_pinned_hz: f64,
    /// Receptance level at the pinned–pinned frequency, dB re 1 m/N.
    pub pinned_pinned_db: f64,
    /// Retained modal states.
    pub modal_states: usize,
    /// Trains run on this track.
    pub trains: Vec<TrainCase>,
    /// Time to build the model, basis and moving-load model, s.
    pub build_s: f64,
    /// Time of the train runs, s.
    pub runs_s: f64,
}

/// Mixed traffic (44/22/34) through the engine.
#[derive(Debug, Clone, Serialize)]
pub struct MixedCase {
    /// Pads name.
    pub pads: String,
    /// Damper design name.
    pub damper: String,
    /// Paper route: one iteration of [`PAPER_PASSES`]: growth rate per band, per wheel passage.
    pub growth_rate_per_pass: Vec<f64>,
    /// Paper route: band levels after the passages, dB re 1 µm.
    pub final_levels_db: Vec<f64>,
    /// Largest |difference| between the engine's one-step levels and the share-weighted
    /// combination of the single-train steps computed here, dB (a consistency check; NaN when
    /// the single-train cases were not all run).
    pub engine_vs_combination_db: f64,
    /// Evolution route: iterations.
    pub iterations: u32,
    /// Evolution route: wheel passages per iteration.
    pub passes_per_iteration: f64,
    /// Evolution route: cumulative passages after each iteration (0 first).
    pub passes: Vec<f64>,
    /// Evolution route: band levels after each iteration (initial first), dB re 1 µm.
    pub levels_db: Vec<Vec<f64>>,
    /// Evolution route: growth rate per band at the end, per wheel passage.
    pub evolution_growth_rate_per_pass: Vec<f64>,
    /// Time of this case, s.
    pub elapsed_s: f64,
}

/// Everything the figures and the report need.
#[derive(Debug, Clone, Serialize)]
pub struct PaperData {
    /// Reduced run.
    pub quick: bool,
    /// Nominal band centres, m, longest first.
    pub band_nominal_m: Vec<f64>,
    /// Initial roughness band levels over the window, dB re 1 µm.
    pub initial_levels_db: Vec<f64>,
    /// ISO 3095 / TSI limit, dB re 1 µm.
    pub iso3095_limit_db: Vec<f64>,
    /// Wheel passages of the single step.
    pub passes: f64,
    /// Fig. 5.
    pub fig5: Fig5,
    /// Tracks.
    pub tracks: Vec<TrackCase>,
    /// Positions of the Fig. 13 bay samples, m.
    pub bay_x_m: Vec<f64>,
    /// Initial profile over the bay, µm.
    pub bay_initial_um: Vec<f64>,
    /// Mixed traffic cases.
    pub mixed: Vec<MixedCase>,
    /// Wall time of the computation, s.
    pub compute_s: f64,
}

impl PaperData {
    /// The track case for `pads` and `damper`, if it was run.
    pub fn track(&self, pads: Pads, damper: DamperDesign) -> Option<&TrackCase> {
        self.tracks
            .iter()
            .find(|t| t.pads == pads.name() && t.damper == damper.name())
    }

    /// The mixed case for `pads` and `damper`, if it was run.
    pub fn mixed(&self, pads: Pads, damper: DamperDesign) -> Option<&MixedCase> {
        self.mixed
            .iter()
            .find(|t| t.pads == pads.name() && t.damper == damper.name())
    }
}

impl TrackCase {
    /// The train case named `train`, if it was run.
    pub fn train(&self, train: TrainKind) -> Option<&TrainCase> {
        self.trains.iter().find(|t| t.train == train.name())
    }
}

/// Runs `jobs` on at most two threads, returning results in job order.
fn parallel<J: Sync, R: Send>(jobs: &[J], f: impl Fn(&J) -> R + Sync) -> Vec<R> {
    let next = AtomicUsize::new(0);
    let slots: Vec<Mutex<Option<R>>> = jobs.iter().map(|_| Mutex::new(None)).collect();
    std::thread::scope(|s| {
        for _ in 0..2 {
            s.spawn(|| {
                loop {
                    let i = next.fetch_add(1, Ordering::SeqCst);
                    if i >= jobs.len() {
                        break;
                    }
                    let r = f(&jobs[i]);
                    if let Ok(mut slot) = slots[i].lock() {
                        *slot = Some(r);
                    }
                }
            });
        }
    });
    slots
        .into_iter()
        .filter_map(|m| m.into_inner().ok().flatten())
        .collect()
}

/// The validated default scenario for `pads`, `damper` and `traffic` (shares), with
/// `iterations` of `passes` wheel passages: the engine's own parameters.
fn scenario(
    pads: Pads,
    damper: DamperDesign,
    traffic: Option<&[(TrainKind, f64)]>,
    iterations: u32,
    passes: f64,
) -> Result<Scenario, String> {
    let mut spec = JobSpec {
        name: format!("paper {} {}", pads.name(), damper.name()),
        track: TrackSpec {
            pads,
            damper,
            ..TrackSpec::default()
        },
        iterations,
        passes_per_iteration: passes,
        ..JobSpec::default()
    };
    if let Some(t) = traffic {
        spec.traffic = t
            .iter()
            .map(|(k, share)| crate::engine::spec::TrafficEntry {
                train: crate::engine::spec::TrainRef::Named(*k),
                share: *share,
                label: None,
            })
            .collect();
    }
    spec.validate()
        .map_err(|e| format!("scenario {}/{}: {e}", pads.name(), damper.name()))
}

/// Per-train wear of one wheel passage over the window (m per sample), in run order.
type TrainWears = Vec<(TrainKind, Vec<f64>)>;

/// Shared inputs of every single-train step.
struct Common {
    scenario: Scenario,
    initial: Profile,
    window: (usize, usize),
    initial_rms: Vec<f64>,
    bay: (usize, usize),
}

/// One track: model, basis, receptance, then each train's single step (the engine's recipe).
fn track_case(
    common: &Common,
    pads: Pads,
    damper: DamperDesign,
    trains: &[TrainKind],
    freqs: &[f64],
) -> Result<(TrackCase, TrainWears), String> {
    let t0 = Instant::now();
    let label = format!("{}/{}", pads.name(), damper.name());
    let params = TrackParams::canonical(pads, damper);
    let model = TrackModel::new(&params).map_err(|e| format!("{label}: track: {e}"))?;
    let basis = ModalBasis::new(&model, &common.scenario.spec.modal)
        .map_err(|e| format!("{label}: modal basis: {e}"))?;
    let moving = MovingLoadModel::new(&model, &basis);
    let build_s = t0.elapsed().as_secs_f64();
    let node = model.nearest_node(ABOVE_SLEEPER_M);
    let rec = point_receptances(&model, Route::Modal(&basis), &[node], freqs)
        .map_err(|e| format!("{label}: receptance: {e}"))?;
    let grid = pinned_pinned_grid();
    let pp_rec = point_receptances(&model, Route::Modal(&basis), &[node], &grid)
        .map_err(|e| format!("{label}: receptance: {e}"))?;
    let pp = find_pinned_pinned(&grid, &pp_rec.curves[0])
        .ok_or_else(|| format!("{label}: no antiresonance between 500 and 1400 Hz"))?;
    let t1 = Instant::now();
    let spec = &common.scenario.spec;
    let (w0, w1) = common.window;
    let n = w1 - w0;
    let x0 = w0 as f64 * PROFILE_DX_M;
    let mut cases = Vec::new();
    let mut wears = Vec::new();
    for &kind in trains {
        let train = kind.train();
        let felt = felt_roughness(
            &common.initial,
            &train,
            spec.wear.contact_width_m,
            spec.wear.youngs_modulus_pa,
            spec.wear.poisson,
        );
        let r = run(&moving, &train, &felt, &common.scenario.interaction)
            .map_err(|e| format!("{label}/{}: interaction: {e}", kind.name()))?;
        let wheels = r.force_n.len();
        let mut dz = vec![0.0; n];
        for w in 0..wheels {
            let d = wheel_wear(
                &spec.wear,
                &r.force_n[w],
                r.start_m + r.offsets_m[w],
                r.step_m,
                train.speed_m_s,
                train.wheel_radius_m,
                x0,
                PROFILE_DX_M,
                n,
            );
            for (a, b) in dz.iter_mut().zip(d) {
                *a += b / wheels as f64;
            }
        }
        let heights = apply_wear(
            &common.initial.heights_m,
            &dz,
            common.window,
            spec.window.taper_m,
            PAPER_PASSES,
        );
        let rms = band_rms(&heights[w0..w1], PROFILE_DX_M);
        let bay_final_um = if kind == TrainKind::Freight {
            heights[common.bay.0..common.bay.1]
                .iter()
                .map(|h| h * 1e6)
                .collect()
        } else {
            Vec::new()
        };
        let lead = if wheels == 2 { 1 } else { 0 };
        cases.push(TrainCase {
            train: kind.name().to_string(),
            speed_m_s: train.speed_m_s,
            pinned_pinned_wavelength_m: train.speed_m_s / pp.frequency_hz,
            force_leading_db: r.band_levels_db(lead).to_vec(),
            force_trailing_db: r.band_levels_db(0).to_vec(),
            force_range_n: (r.min_force_n(), r.max_force_n()),
            contact_lost: r.contact_lost,
            growth_rate_per_pass: growth_rates(&common.initial_rms, &rms, PAPER_PASSES),
            final_levels_db: rms
                .iter()
                .map(|a| rms_to_db(*a, ROUGHNESS_REFERENCE_M))
                .collect(),
            bay_final_um,
            mean_wear_per_pass_m: dz.iter().sum::<f64>() / n.max(1) as f64,
        });
        wears.push((kind, dz));
    }
    Ok((
        TrackCase {
            pads: pads.name().to_string(),
            damper: damper.name().to_string(),
            frequency_hz: freqs.to_vec(),
            receptance_db: rec.curves[0]
                .iter()
                .map(|h| 20.0 * h.norm().log10())
                .collect(),
            pinned_pinned_hz: pp.frequency_hz,
            pinned_pinned_db: pp.level_db,
            modal_states: moving.states(),
            trains: cases,
            build_s,
            runs_s: t1.elapsed().as_secs_f64(),
        },
        wears,
    ))
}

/// The engine's profile update: the wear per wheel passage `dz` over the window, its mean
/// (uniform wear) removed, faded in and out over `taper_m` with a raised cosine, times
/// `passes`, subtracted from `heights`.
fn apply_wear(
    heights: &[f64],
    dz: &[f64],
    window: (usize, usize),
    taper_m: f64,
    passes: f64,
) -> Vec<f64> {
    let n = dz.len();
    let mean = dz.iter().sum::<f64>() / n.max(1) as f64;
    let mut out = heights.to_vec();
    for (k, d) in dz.iter().enumerate() {
        let from_end = (k.min(n - 1 - k)) as f64 * PROFILE_DX_M;
        let w = if taper_m > 0.0 && from_end < taper_m {
            0.5 * (1.0 - (std::f64::consts::PI * from_end / taper_m).cos())
        } else {
            1.0
        };
        out[window.0 + k] -= passes * w * (d - mean);
    }
    out
}

/// The paper's traffic mix by wheel passages (§5).
pub const MIX: [(TrainKind, f64); 3] = [
    (TrainKind::Freight, 0.44),
    (TrainKind::Regional, 0.22),
    (TrainKind::Ice, 0.34),
];

/// Mixed traffic on one track through the engine: one step of [`PAPER_PASSES`], then
/// `iterations` of `PAPER_PASSES / iterations`.
fn mixed_case(pads: Pads, damper: DamperDesign, iterations: u32) -> Result<MixedCase, String> {
    let t0 = Instant::now();
    let label = format!("{}/{}", pads.name(), damper.name());
    let one = Engine::new(scenario(pads, damper, Some(&MIX), 1, PAPER_PASSES)?)
        .map_err(|e| format!("{label}: engine: {e}"))?;
    let (paper, _) = one
        .step(&one.initial_state(), 1)
        .map_err(|e| format!("{label}: engine: {e}"))?;
    let per = PAPER_PASSES / iterations as f64;
    let evo = Engine::new(scenario(pads, damper, Some(&MIX), iterations, per)?)
        .map_err(|e| format!("{label}: engine: {e}"))?;
    let mut state = evo.initial_state();
    let mut passes = vec![0.0];
    let mut levels_db = vec![evo.initial_levels_db()];
    let mut growth = vec![0.0; paper.growth_rate_per_pass.len()];
    for _ in 0..iterations {
        let (r, next) = evo
            .step(&state, 1)
            .map_err(|e| format!("{label}: engine: {e}"))?;
        passes.push(r.cumulative_passes);
        levels_db.push(r.roughness_level_db.clone());
        growth = r.growth_rate_per_pass.clone();
        state = next;
    }
    Ok(MixedCase {
        pads: pads.name().to_string(),
        damper: damper.name().to_string(),
        growth_rate_per_pass: paper.growth_rate_per_pass,
        final_levels_db: paper.roughness_level_db,
        engine_vs_combination_db: f64::NAN,
        iterations,
        passes_per_iteration: per,
        passes,
        levels_db,
        evolution_growth_rate_per_pass: growth,
        elapsed_s: t0.elapsed().as_secs_f64(),
    })
}

/// Computes every figure's data. `quick`: soft pads only for the damper variants and Fig. 7,
/// freight only on the stiff track, and a 4-iteration evolution on soft pads only.
pub fn compute(quick: bool) -> Result<PaperData, String> {
    let t0 = Instant::now();
    let base = scenario(Pads::Soft, DamperDesign::None, None, 1, PAPER_PASSES)?;
    let initial = synthesize(
        &base.initial_levels_db,
        base.track.rail_length_m(),
        PROFILE_DX_M,
        base.spec.initial_roughness.seed,
    )
    .map_err(|e| format!("initial roughness: {e}"))?;
    let w = base.spec.window;
    let r = initial.window_range(w.start_m, w.end_m);
    let window = (r.start, r.end);
    let b = initial.window_range(BAY_START_M, BAY_START_M + base.track.sleeper_spacing_m);
    let bay = (b.start, b.end + 1);
    let initial_rms = band_rms(&initial.heights_m[window.0..window.1], PROFILE_DX_M).to_vec();
    let common = Common {
        scenario: base,
        initial,
        window,
        initial_rms,
        bay,
    };

    let freqs = log_frequencies(50.0, 5000.0, 400);
    let elastomer = DamperParams::default().tuned_elastomer(0.6);
    let kd = elastomer.static_stiffness_n_per_m;
    let fig5 = Fig5 {
        loss_factor: freqs
            .iter()
            .map(|f| elastomer.loss_factor(std::f64::consts::TAU * f))
            .collect(),
        stiffness_ratio: freqs
            .iter()
            .map(|f| elastomer.complex_stiffness(std::f64::consts::TAU * f).re / kd)
            .collect(),
        frequency_hz: freqs.clone(),
        nominal_loss_factor: NOMINAL_LOSS_FACTOR,
    };

    let all = TrainKind::ALL.to_vec();
    let freight = vec![TrainKind::Freight];
    let mut jobs: Vec<(Pads, DamperDesign, Vec<TrainKind>)> = Vec::new();
    for pads in Pads::ALL {
        for design in DamperDesign::ALL {
            let trains = match design {
                DamperDesign::None | DamperDesign::LumpedMass
                    if !(quick && pads == Pads::Stiff) =>
                {
                    all.clone()
                }
                _ => freight.clone(),
            };
            if quick
                && pads == Pads::Stiff
                && !matches!(design, DamperDesign::None | DamperDesign::LumpedMass)
            {
                continue;
            }
            jobs.push((pads, design, trains));
        }
    }
    let results = parallel(&jobs, |(p, d, t)| track_case(&common, *p, *d, t, &freqs));
    let mut tracks = Vec::new();
    let mut wears = Vec::new();
    for r in results {
        let (t, w) = r?;
        tracks.push(t);
        wears.push(w);
    }

    let iterations = if quick { 4 } else { 20 };
    let mut mixed_jobs = Vec::new();
    for pads in Pads::ALL {
        if quick && pads == Pads::Stiff {
            continue;
        }
        for d in [DamperDesign::None, DamperDesign::LumpedMass] {
            mixed_jobs.push((pads, d));
        }
    }
    let mixed_results = parallel(&mixed_jobs, |(p, d)| mixed_case(*p, *d, iterations));
    let mut mixed = Vec::new();
    for m in mixed_results {
        let mut m = m?;
        // Consistency: combine the single-train wear of this track by share and compare.
        if let Some(i) = tracks
            .iter()
            .position(|t| t.pads == m.pads && t.damper == m.damper)
        {
            let per_train = &wears[i];
            if per_train.len() == MIX.len() {
                let n = common.window.1 - common.window.0;
                let mut dz = vec![0.0; n];
                for ((kind, share), (k2, d)) in MIX.iter().zip(per_train) {
                    if kind == k2 {
                        for (a, b) in dz.iter_mut().zip(d) {
                            *a += share * b;
                        }
                    }
                }
                let h = apply_wear(
                    &common.initial.heights_m,
                    &dz,
                    common.window,
                    common.scenario.spec.window.taper_m,
                    PAPER_PASSES,
                );
                let rms = band_rms(&h[common.window.0..common.window.1], PROFILE_DX_M);
                m.engine_vs_combination_db = rms
                    .iter()
                    .zip(&m.final_levels_db)
                    .map(|(a, l)| (rms_to_db(*a, ROUGHNESS_REFERENCE_M) - l).abs())
                    .fold(0.0, f64::max);
            }
        }
        mixed.push(m);
    }

    let bay_x_m = (common.bay.0..common.bay.1)
        .map(|i| common.initial.x_at(i))
        .collect();
    let bay_initial_um = common.initial.heights_m[common.bay.0..common.bay.1]
        .iter()
        .map(|h| h * 1e6)
        .collect();
    Ok(PaperData {
        quick,
        band_nominal_m: nominal_centres_m().to_vec(),
        initial_levels_db: common
            .initial_rms
            .iter()
            .map(|a| rms_to_db(*a, ROUGHNESS_REFERENCE_M))
            .collect(),
        iso3095_limit_db: ISO3095_LIMIT_DB.to_vec(),
        passes: PAPER_PASSES,
        fig5,
        tracks,
        bay_x_m,
        bay_initial_um,
        mixed,
        compute_s: t0.elapsed().as_secs_f64(),
    })
}
