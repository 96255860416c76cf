//! The numbers behind every figure, computed only through the engine: per track (pads ×
//! damper design) one shared [`TrackContext`]; its receptance; each single-train case as one
//! engine step of a one-train scenario (share 1, one iteration of [`PAPER_PASSES`]); the mixed
//! cases as engine steps of the [`PAPER_TRAFFIC_MIX`] scenario; and the multi-iteration evolution. Every
//! roughness-dependent case is repeated over an ensemble of initial-roughness seeds.

use std::sync::Arc;
use std::time::Instant;

use serde::Serialize;

use crate::engine::context::TrackContext;
use crate::engine::evolution::{Engine, IterationResult, State, initial_levels_db};
use crate::engine::spec::{
    JobSpec, PAPER_TRAFFIC_MIX, Scenario, TrackSpec, TrafficEntry, TrainRef,
};
use crate::physics::bands::{ISO3095_LIMIT_DB, nominal_centres_m};
use crate::physics::damper::{DamperDesign, DamperParams};
use crate::physics::parallel::map_indexed;
use crate::physics::receptance::log_frequencies;
use crate::physics::track::Pads;
use crate::physics::vehicle::TrainKind;
use crate::physics::wear::TangentialModel;

/// Wheel passages of the paper's single wear step (1e5 two-wheel passages).
pub const PAPER_PASSES: f64 = 2e5;
/// Nominal loss factor of the damper rubber (paper §2.2).
pub const NOMINAL_LOSS_FACTOR: f64 = 0.34;
/// Above-sleeper receptance point, m.
pub const ABOVE_SLEEPER_M: f64 = 15.0;
/// Start of the sleeper bay drawn in Fig. 13, m (a sleeper at 15.0 m, the next at 15.6 m).
pub const BAY_START_M: f64 = 15.0;
/// Initial-roughness seeds of the full run: one seed is one sample of the random phases, and
/// band levels over the 6 m window scatter by 1–3 dB between seeds, so every verdict is
/// judged over this ensemble.
pub const FULL_SEEDS: [u64; 5] = [1, 2, 3, 4, 5];
/// Seeds of the `--quick` run (CI): two, enough to show a spread, not to judge it well.
pub const QUICK_SEEDS: [u64; 2] = [1, 2];
/// Independent tracks computed at once.
const TRACK_THREADS: usize = 2;

/// Fig. 5: the canonical elastomer (the 18 kg absorber on it resonates at ≈ 1027 Hz).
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

/// One seed of one train on one track: one engine step of [`PAPER_PASSES`] wheel passages.
#[derive(Debug, Clone, Serialize)]
pub struct TrainSeed {
    /// Initial-roughness seed.
    pub seed: u64,
    /// Dynamic force band levels of the leading wheel, dB re 1 N.
    pub force_leading_db: Vec<f64>,
    /// Dynamic force band levels of the trailing wheel, dB re 1 N.
    pub force_trailing_db: Vec<f64>,
    /// Growth rate per band, paper Eq. (4), per wheel passage.
    pub growth_rate_per_pass: Vec<f64>,
    /// Roughness band levels after the passages, dB re 1 µm.
    pub final_levels_db: Vec<f64>,
    /// Smallest and largest contact force, N.
    pub force_range_n: (f64, f64),
    /// Whether a wheel lost contact.
    pub contact_lost: bool,
    /// Mean wear depth over the window per wheel passage (the uniform part), m.
    pub mean_wear_per_pass_m: f64,
}

/// One train on one track over the seed ensemble.
#[derive(Debug, Clone, Serialize)]
pub struct TrainCase {
    /// Train name.
    pub train: String,
    /// Speed, m/s.
    pub speed_m_s: f64,
    /// Wavelength of this track's pinned–pinned frequency at this speed, V/f_pp, m.
    pub pinned_pinned_wavelength_m: f64,
    /// Ensemble mean of the leading-wheel force band levels, dB re 1 N (drawn in Figs. 7–8).
    pub force_leading_db: Vec<f64>,
    /// Ensemble mean of the growth rates, per wheel passage (drawn in Figs. 10–11).
    pub growth_rate_per_pass: Vec<f64>,
    /// Ensemble mean of the final band levels, dB re 1 µm (drawn in Fig. 12).
    pub final_levels_db: Vec<f64>,
    /// Final profile over the bay of Fig. 13 for the first seed, µm (freight only, else empty).
    pub bay_final_um: Vec<f64>,
    /// Every seed, in the order of [`PaperData::seeds`].
    pub seeds: Vec<TrainSeed>,
}

/// The freight step of one track with another tangential contact model than the default
/// (Carter's quasi-steady one, the default before 2026-12-24, and the paper's non-steady 2D
/// one, docs/model.md §7), beside the default case of the same seeds on the same track
/// context ([`TrainCase`] of freight).
#[derive(Debug, Clone, Serialize)]
pub struct ContactCase {
    /// The model (`wear.tangential`).
    pub model: TangentialModel,
    /// Growth rate per band of every seed, per wheel passage, in the order of
    /// [`PaperData::seeds`].
    pub seed_growth_rate_per_pass: Vec<Vec<f64>>,
    /// Ensemble mean of the growth rates, per wheel passage.
    pub growth_rate_per_pass: Vec<f64>,
    /// Time of these runs, s.
    pub elapsed_s: f64,
}

/// The contact models the report runs the freight step with beside the default: Carter's
/// quasi-steady one (the default before 2026-12-24) and the paper's own non-steady 2D one.
pub const OTHER_CONTACTS: [TangentialModel; 2] =
    [TangentialModel::QuasiSteady, TangentialModel::NonSteady];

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
    /// Pinned–pinned frequency (docs/model.md §3 definition), Hz.
    pub pinned_pinned_hz: f64,
    /// Receptance level at the pinned–pinned frequency, dB re 1 m/N.
    pub pinned_pinned_db: f64,
    /// Retained modal states.
    pub modal_states: usize,
    /// Trains run on this track.
    pub trains: Vec<TrainCase>,
    /// Freight under the other contact models of [`OTHER_CONTACTS`] (undamped and
    /// lumped-mass tracks; soft pads only with `--quick`), else empty.
    pub other_contacts: Vec<ContactCase>,
    /// Time to build the track context (model, basis, moving-load model), s.
    pub build_s: f64,
    /// Time of the single-train steps (all seeds), s.
    pub runs_s: f64,
}

/// The decay rate of one canonical track (`engine::decay`).
#[derive(Debug, Clone, Serialize)]
pub struct DecayCase {
    /// Pads name.
    pub pads: String,
    /// Damper design name.
    pub damper: String,
    /// Natural frequency of the absorber(s) on the elastomer, Hz (empty for none; two for the
    /// two-frequency design).
    pub tuning_hz: Vec<f64>,
    /// Nominal band centres, Hz.
    pub band_centre_hz: Vec<f64>,
    /// Decay rate per band with the stiffness-proportional rail damping, dB/m.
    pub decay_rate_db_per_m: Vec<f64>,
    /// The same with a constant rail loss factor 0.02, dB/m.
    pub hysteretic_db_per_m: Vec<f64>,
    /// Mean over the 500–2000 Hz bands (stiffness-proportional), dB/m.
    pub mean_500_2000_db_per_m: f64,
    /// Mean over the 500–2000 Hz bands with the default constant rail loss, dB/m (what the
    /// decay route and the studies report by default).
    pub constant_mean_500_2000_db_per_m: f64,
    /// Harmonic mean 1 / mean(1/DR) of the 500–2000 Hz bands with the constant loss factor,
    /// dB/m (reported beside the arithmetic mean, docs/decay.md "Two means"; `None` if a rate
    /// there is not positive).
    pub constant_harmonic_mean_500_2000_db_per_m: Option<f64>,
    /// The independent infinite-track route (undamped only, full run), dB/m.
    pub infinite_track_db_per_m: Option<Vec<f64>>,
}

/// Decay rates of every design on `pads_list` (the infinite-track check when `check`).
fn decay_cases(pads_list: &[Pads], check: bool) -> Result<Vec<DecayCase>, String> {
    use crate::engine::decay::{DecayOptions, infinite_track_decay, track_decay};
    use crate::physics::receptance::RailDamping;
    use crate::physics::track::TrackParams;
    let jobs: Vec<(Pads, DamperDesign)> = pads_list
        .iter()
        .flat_map(|p| DamperDesign::ALL.map(|d| (*p, d)))
        .collect();
    let hysteretic = DecayOptions {
        rail_damping: RailDamping::default(),
        ..DecayOptions::default()
    };
    // The viscous series: the stiffness-proportional rail loss (η 0.02 at 1 kHz, rising).
    let viscous = DecayOptions {
        rail_damping: RailDamping::StiffnessProportional,
        ..DecayOptions::default()
    };
    map_indexed(jobs.len(), TRACK_THREADS, |i| {
        let (pads, design) = jobs[i];
        let label = format!("decay {}/{}", pads.name(), design.name());
        let track = TrackParams::canonical(pads, design);
        let model = track_decay(&track, &viscous).map_err(|e| format!("{label}: {e}"))?;
        let constant = track_decay(&track, &hysteretic).map_err(|e| format!("{label}: {e}"))?;
        let infinite = if check && design == DamperDesign::None {
            Some(
                infinite_track_decay(&track, &viscous)
                    .map_err(|e| format!("{label} (infinite track): {e}"))?,
            )
        } else {
            None
        };
        let d = &track.damper;
        let tuning_hz = match design {
            DamperDesign::TwoFrequency => d.two_frequency.tunings_hz.to_vec(),
            _ => d
                .natural_frequency_hz(track.sleeper_spacing_m)
                .into_iter()
                .collect(),
        };
        Ok(DecayCase {
            pads: pads.name().to_string(),
            damper: design.name().to_string(),
            tuning_hz,
            band_centre_hz: model.band_centre_hz,
            decay_rate_db_per_m: model.decay_rate_db_per_m,
            hysteretic_db_per_m: constant.decay_rate_db_per_m,
            mean_500_2000_db_per_m: model.mean_500_2000_db_per_m,
            constant_mean_500_2000_db_per_m: constant.mean_500_2000_db_per_m,
            constant_harmonic_mean_500_2000_db_per_m: constant.harmonic_mean_500_2000_db_per_m,
            infinite_track_db_per_m: infinite,
        })
    })
    .into_iter()
    .collect()
}

/// Mixed traffic (44/22/34) through the engine on one track.
#[derive(Debug, Clone, Serialize)]
pub struct MixedCase {
    /// Pads name.
    pub pads: String,
    /// Damper design name.
    pub damper: String,
    /// Paper route (one iteration of [`PAPER_PASSES`]): ensemble mean growth rate per band,
    /// per wheel passage.
    pub growth_rate_per_pass: Vec<f64>,
    /// Paper route: ensemble mean band levels after the passages, dB re 1 µm.
    pub final_levels_db: Vec<f64>,
    /// Paper route, per seed (order of [`PaperData::seeds`]): growth rates per wheel passage.
    pub seed_growth_rate_per_pass: Vec<Vec<f64>>,
    /// Paper route, per seed: band levels after the passages, dB re 1 µm.
    pub seed_final_levels_db: Vec<Vec<f64>>,
    /// Evolution route: iterations (run for every seed of [`PaperData::seeds`]).
    pub iterations: u32,
    /// Evolution route: wheel passages per iteration.
    pub passes_per_iteration: f64,
    /// Evolution route: cumulative passages after each iteration (0 first).
    pub passes: Vec<f64>,
    /// Evolution route: ensemble mean band levels after each iteration (initial first),
    /// dB re 1 µm.
    pub levels_db: Vec<Vec<f64>>,
    /// Evolution route, per seed: band levels after each iteration (initial first), dB re 1 µm.
    pub seed_levels_db: Vec<Vec<Vec<f64>>>,
    /// Evolution route: ensemble mean growth rate per band at the end, per wheel passage.
    pub evolution_growth_rate_per_pass: Vec<f64>,
    /// Evolution route, per seed: growth rate per band at the end, per wheel passage.
    pub seed_evolution_growth_rate_per_pass: Vec<Vec<f64>>,
    /// Time of this case (all seeds and the evolution), s.
    pub elapsed_s: f64,
}

/// Everything the figures and the report need.
#[derive(Debug, Clone, Serialize)]
pub struct PaperData {
    /// Reduced run.
    pub quick: bool,
    /// Initial-roughness seeds of the ensemble.
    pub seeds: Vec<u64>,
    /// Nominal band centres, m, longest first.
    pub band_nominal_m: Vec<f64>,
    /// Ensemble mean of the initial roughness band levels over the window, dB re 1 µm.
    pub initial_levels_db: Vec<f64>,
    /// Initial band levels per seed, dB re 1 µm.
    pub seed_initial_levels_db: Vec<Vec<f64>>,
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
    /// Initial profile over the bay for the first seed, µm.
    pub bay_initial_um: Vec<f64>,
    /// Mixed traffic cases.
    pub mixed: Vec<MixedCase>,
    /// Track decay rates of every design (soft pads only with `--quick`).
    pub decay: Vec<DecayCase>,
    /// Wall time of the computation, s.
    pub compute_s: f64,
    /// The version and commit it was computed with.
    pub made_with: crate::provenance::MadeWith,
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

/// The validated default scenario for `pads`, `damper`, `traffic` (train, share) and the
/// initial-roughness `seed`, with `iterations` of `passes` wheel passages and the tangential
/// contact model `tangential` (the job field `wear.tangential`): the engine's own parameters,
/// exactly as a job with these fields would run.
pub fn paper_scenario(
    pads: Pads,
    damper: DamperDesign,
    traffic: &[(TrainKind, f64)],
    iterations: u32,
    passes: f64,
    seed: u64,
    tangential: TangentialModel,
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
    spec.initial_roughness.seed = seed;
    spec.wear.tangential = tangential;
    spec.traffic = traffic
        .iter()
        .map(|(k, share)| TrafficEntry::with_share(TrainRef::Named(*k), *share))
        .collect();
    spec.validate()
        .map_err(|e| format!("scenario {}/{}: {e}", pads.name(), damper.name()))
}

/// The shared context of the track of `pads` and `damper` (built once per track).
pub fn track_context(pads: Pads, damper: DamperDesign) -> Result<Arc<TrackContext>, String> {
    let s = paper_scenario(
        pads,
        damper,
        &PAPER_TRAFFIC_MIX,
        1,
        PAPER_PASSES,
        FULL_SEEDS[0],
        TangentialModel::default(),
    )?;
    TrackContext::build(&s.track, &s.spec.modal)
        .map(Arc::new)
        .map_err(|e| format!("{}/{}: {e}", pads.name(), damper.name()))
}

/// The paper's single step on `context`: one engine iteration of [`PAPER_PASSES`] wheel
/// passages of `traffic` from the initial profile of `seed`, with the tangential contact
/// model `tangential`. Returns the engine (for its initial profile and window), the iteration
/// result and the state after it.
pub fn paper_step(
    context: &Arc<TrackContext>,
    pads: Pads,
    damper: DamperDesign,
    traffic: &[(TrainKind, f64)],
    seed: u64,
    tangential: TangentialModel,
) -> Result<(Engine, IterationResult, State), String> {
    let label = format!("{}/{} seed {seed}", pads.name(), damper.name());
    let scenario = paper_scenario(pads, damper, traffic, 1, PAPER_PASSES, seed, tangential)?;
    let engine = Engine::with_context(scenario, Arc::clone(context))
        .map_err(|e| format!("{label}: engine: {e}"))?;
    let (result, state) = engine
        .step(&engine.initial_state(), 1)
        .map_err(|e| format!("{label}: engine: {e}"))?;
    Ok((engine, result, state))
}

/// The mixed-traffic paper step ([`PAPER_TRAFFIC_MIX`]) of `seed` on `context`: growth rates and final band
/// levels exactly as an engine job of the same spec.
pub fn mixed_step(
    context: &Arc<TrackContext>,
    pads: Pads,
    damper: DamperDesign,
    seed: u64,
) -> Result<IterationResult, String> {
    paper_step(
        context,
        pads,
        damper,
        &PAPER_TRAFFIC_MIX,
        seed,
        TangentialModel::default(),
    )
    .map(|(_, r, _)| r)
}

fn mean_of(rows: &[&[f64]]) -> Vec<f64> {
    let n = rows.first().map_or(0, |r| r.len());
    (0..n)
        .map(|k| rows.iter().map(|r| r[k]).sum::<f64>() / rows.len().max(1) as f64)
        .collect()
}

/// The Fig. 13 bay as a sample range of `engine`'s profile grid (both sleepers included).
fn bay_range(engine: &Engine) -> std::ops::Range<usize> {
    let spacing = engine.scenario().track.sleeper_spacing_m;
    let r = engine
        .initial_profile()
        .window_range(BAY_START_M, BAY_START_M + spacing);
    r.start..(r.end + 1).min(engine.initial_profile().heights_m.len())
}

/// The Fig. 13 bay of the first seed: positions, m, and initial heights, µm.
struct Bay {
    x_m: Vec<f64>,
    initial_um: Vec<f64>,
}

/// What one track job returns.
struct TrackOutput {
    track: TrackCase,
    mixed: Option<MixedCase>,
    bay: Option<Bay>,
}

/// What to compute on one track.
struct TrackJob {
    pads: Pads,
    damper: DamperDesign,
    trains: Vec<TrainKind>,
    /// Mixed traffic: `Some(iterations)` of the evolution route.
    mixed_iterations: Option<u32>,
    /// Freight also with the non-steady contact model.
    non_steady: bool,
}

fn track_job(job: &TrackJob, seeds: &[u64], freqs: &[f64]) -> Result<TrackOutput, String> {
    let (pads, damper) = (job.pads, job.damper);
    let label = format!("{}/{}", pads.name(), damper.name());
    let ctx = track_context(pads, damper)?;
    let rec = ctx
        .point_receptances(&[ABOVE_SLEEPER_M], freqs)
        .map_err(|e| format!("{label}: receptance: {e}"))?;
    let pp = ctx
        .pinned_pinned(ABOVE_SLEEPER_M)
        .map_err(|e| format!("{label}: receptance: {e}"))?
        .ok_or_else(|| format!("{label}: no antiresonance between 500 and 1400 Hz"))?;
    let t1 = Instant::now();
    let mut trains = Vec::new();
    let mut bay = None;
    for &kind in &job.trains {
        let mut per_seed = Vec::new();
        let mut bay_final_um = Vec::new();
        for (si, &seed) in seeds.iter().enumerate() {
            let (engine, r, state) = paper_step(
                &ctx,
                pads,
                damper,
                &[(kind, 1.0)],
                seed,
                TangentialModel::default(),
            )?;
            let t = r
                .trains
                .first()
                .ok_or_else(|| format!("{label}: the step returned no train"))?;
            if si == 0 && kind == TrainKind::Freight {
                let b = bay_range(&engine);
                bay_final_um = state.heights_m[b.clone()].iter().map(|h| h * 1e6).collect();
                let p = engine.initial_profile();
                bay = Some(Bay {
                    x_m: b.clone().map(|i| p.x_at(i)).collect(),
                    initial_um: p.heights_m[b].iter().map(|h| h * 1e6).collect(),
                });
            }
            per_seed.push(TrainSeed {
                seed,
                force_leading_db: t.force_level_db.leading.clone(),
                force_trailing_db: t.force_level_db.trailing.clone(),
                growth_rate_per_pass: r.growth_rate_per_pass.clone(),
                final_levels_db: r.roughness_level_db.clone(),
                force_range_n: (t.min_force_n, t.max_force_n),
                contact_lost: t.contact_lost,
                mean_wear_per_pass_m: t.mean_wear_per_pass_m,
            });
        }
        let lead: Vec<&[f64]> = per_seed
            .iter()
            .map(|s| s.force_leading_db.as_slice())
            .collect();
        let growth: Vec<&[f64]> = per_seed
            .iter()
            .map(|s| s.growth_rate_per_pass.as_slice())
            .collect();
        let fin: Vec<&[f64]> = per_seed
            .iter()
            .map(|s| s.final_levels_db.as_slice())
            .collect();
        let train = kind.train();
        trains.push(TrainCase {
            train: kind.name().to_string(),
            speed_m_s: train.speed_m_s,
            pinned_pinned_wavelength_m: train.speed_m_s / pp.frequency_hz,
            force_leading_db: mean_of(&lead),
            growth_rate_per_pass: mean_of(&growth),
            final_levels_db: mean_of(&fin),
            bay_final_um,
            seeds: per_seed,
        });
    }
    let runs_s = t1.elapsed().as_secs_f64();
    let mut other_contacts = Vec::new();
    for model in OTHER_CONTACTS.iter().copied().filter(|_| job.non_steady) {
        let t2 = Instant::now();
        let mut per_seed = Vec::new();
        for &seed in seeds {
            let (_, r, _) = paper_step(
                &ctx,
                pads,
                damper,
                &[(TrainKind::Freight, 1.0)],
                seed,
                model,
            )?;
            per_seed.push(r.growth_rate_per_pass);
        }
        other_contacts.push(ContactCase {
            model,
            growth_rate_per_pass: mean_of(&per_seed.iter().map(Vec::as_slice).collect::<Vec<_>>()),
            seed_growth_rate_per_pass: per_seed,
            elapsed_s: t2.elapsed().as_secs_f64(),
        });
    }
    let mixed = match job.mixed_iterations {
        Some(iterations) => Some(mixed_case(&ctx, pads, damper, seeds, iterations)?),
        None => None,
    };
    let track = TrackCase {
        pads: pads.name().to_string(),
        damper: damper.name().to_string(),
        frequency_hz: freqs.to_vec(),
        receptance_db: rec
            .first()
            .map(|c| c.iter().map(|h| 20.0 * h.norm().log10()).collect())
            .unwrap_or_default(),
        pinned_pinned_hz: pp.frequency_hz,
        pinned_pinned_db: pp.level_db,
        modal_states: ctx.moving().states(),
        trains,
        other_contacts,
        build_s: ctx.build_s(),
        runs_s,
    };
    Ok(TrackOutput { track, mixed, bay })
}

/// Mixed traffic on one track: for every seed the paper step, then `iterations` engine
/// iterations of `PAPER_PASSES / iterations` (forces recomputed on the worn profile each
/// time), so that the two routes are compared paired by seed.
fn mixed_case(
    ctx: &Arc<TrackContext>,
    pads: Pads,
    damper: DamperDesign,
    seeds: &[u64],
    iterations: u32,
) -> Result<MixedCase, String> {
    let t0 = Instant::now();
    let label = format!("{}/{}", pads.name(), damper.name());
    let mut growth = Vec::new();
    let mut levels = Vec::new();
    let mut evolutions = Vec::new();
    let per = PAPER_PASSES / iterations as f64;
    for &seed in seeds {
        let r = mixed_step(ctx, pads, damper, seed)?;
        growth.push(r.growth_rate_per_pass);
        levels.push(r.roughness_level_db);
        evolutions.push(
            evolution(ctx, pads, damper, seed, iterations, per)
                .map_err(|e| format!("{label}: {e}"))?,
        );
    }
    let as_rows = |v: &[Vec<f64>]| mean_of(&v.iter().map(Vec::as_slice).collect::<Vec<_>>());
    let steps = evolutions.first().map_or(0, |e| e.levels_db.len());
    let levels_db = (0..steps)
        .map(|i| {
            mean_of(
                &evolutions
                    .iter()
                    .map(|e| e.levels_db[i].as_slice())
                    .collect::<Vec<_>>(),
            )
        })
        .collect();
    let seed_growth: Vec<Vec<f64>> = evolutions.iter().map(|e| e.growth.clone()).collect();
    Ok(MixedCase {
        pads: pads.name().to_string(),
        damper: damper.name().to_string(),
        growth_rate_per_pass: as_rows(&growth),
        final_levels_db: as_rows(&levels),
        seed_growth_rate_per_pass: growth,
        seed_final_levels_db: levels,
        iterations,
        passes_per_iteration: per,
        passes: evolutions
            .first()
            .map(|e| e.passes.clone())
            .unwrap_or_default(),
        levels_db,
        seed_levels_db: evolutions.into_iter().map(|e| e.levels_db).collect(),
        evolution_growth_rate_per_pass: as_rows(&seed_growth),
        seed_evolution_growth_rate_per_pass: seed_growth,
        elapsed_s: t0.elapsed().as_secs_f64(),
    })
}

/// One seed's evolution route: cumulative passages, band levels after each iteration
/// (initial first) and the growth rate per band at the end.
struct Evolution {
    passes: Vec<f64>,
    levels_db: Vec<Vec<f64>>,
    growth: Vec<f64>,
}

/// `iterations` engine iterations of `per` wheel passages of the mixed traffic from `seed`.
fn evolution(
    ctx: &Arc<TrackContext>,
    pads: Pads,
    damper: DamperDesign,
    seed: u64,
    iterations: u32,
    per: f64,
) -> Result<Evolution, String> {
    let scenario = paper_scenario(
        pads,
        damper,
        &PAPER_TRAFFIC_MIX,
        iterations,
        per,
        seed,
        TangentialModel::default(),
    )?;
    let evo =
        Engine::with_context(scenario, Arc::clone(ctx)).map_err(|e| format!("engine: {e}"))?;
    let mut state = evo.initial_state();
    let mut out = Evolution {
        passes: vec![0.0],
        levels_db: vec![evo.initial_levels_db()],
        growth: vec![0.0; evo.initial_levels_db().len()],
    };
    for _ in 0..iterations {
        let (r, next) = evo.step(&state, 1).map_err(|e| format!("engine: {e}"))?;
        out.passes.push(r.cumulative_passes);
        out.levels_db.push(r.roughness_level_db);
        out.growth = r.growth_rate_per_pass;
        state = next;
    }
    Ok(out)
}

/// The tracks of the run, in the order of [`Pads::ALL`] × [`DamperDesign::ALL`]. Undamped
/// and lumped-mass tracks carry all three trains and the mixed traffic; the other designs
/// freight only; undamped and lumped-mass tracks also run freight with the non-steady contact.
/// `quick`: stiff pads only undamped and lumped mass, freight only, no mixed, no non-steady.
fn jobs(quick: bool) -> Vec<TrackJob> {
    let iterations = if quick { 4 } else { 20 };
    let mut out = Vec::new();
    for pads in Pads::ALL {
        for damper in DamperDesign::ALL {
            let main = matches!(damper, DamperDesign::None | DamperDesign::LumpedMass);
            let reduced = quick && pads == Pads::Stiff;
            if reduced && !main {
                continue;
            }
            let trains = if main && !reduced {
                TrainKind::ALL.to_vec()
            } else {
                vec![TrainKind::Freight]
            };
            out.push(TrackJob {
                pads,
                damper,
                trains,
                mixed_iterations: (main && !reduced).then_some(iterations),
                non_steady: main && !reduced,
            });
        }
    }
    out
}

/// Computes every figure's data over the seed ensemble ([`FULL_SEEDS`], or [`QUICK_SEEDS`]
/// with `quick`). Independent tracks run on two threads; each track's context is built once.
pub fn compute(quick: bool) -> Result<PaperData, String> {
    let t0 = Instant::now();
    let made_with = crate::provenance::MadeWith::here();
    let seeds: Vec<u64> = if quick {
        QUICK_SEEDS.to_vec()
    } else {
        FULL_SEEDS.to_vec()
    };
    let mut seed_initial_levels_db = Vec::new();
    for &seed in &seeds {
        let s = paper_scenario(
            Pads::Soft,
            DamperDesign::None,
            &PAPER_TRAFFIC_MIX,
            1,
            PAPER_PASSES,
            seed,
            TangentialModel::default(),
        )?;
        seed_initial_levels_db
            .push(initial_levels_db(&s).map_err(|e| format!("initial roughness: {e}"))?);
    }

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

    let jobs = jobs(quick);
    // Longest jobs first (the mixed-traffic tracks), so the two threads finish together;
    // results are put back in the canonical order below.
    let mut order: Vec<usize> = (0..jobs.len()).collect();
    order.sort_by_key(|&i| std::cmp::Reverse(jobs[i].mixed_iterations.is_some()));
    let outputs = map_indexed(order.len(), TRACK_THREADS, |k| {
        track_job(&jobs[order[k]], &seeds, &freqs)
    });
    let mut slots: Vec<Option<TrackOutput>> = (0..jobs.len()).map(|_| None).collect();
    for (k, out) in outputs.into_iter().enumerate() {
        slots[order[k]] = Some(out?);
    }
    let mut tracks = Vec::new();
    let mut mixed = Vec::new();
    let mut bay = None;
    for out in slots.into_iter().flatten() {
        tracks.push(out.track);
        mixed.extend(out.mixed);
        if bay.is_none() {
            bay = out.bay;
        }
    }
    let bay = bay.unwrap_or(Bay {
        x_m: Vec::new(),
        initial_um: Vec::new(),
    });
    let decay = if quick {
        decay_cases(&[Pads::Soft], false)?
    } else {
        decay_cases(&Pads::ALL, true)?
    };
    Ok(PaperData {
        quick,
        initial_levels_db: mean_of(
            &seed_initial_levels_db
                .iter()
                .map(Vec::as_slice)
                .collect::<Vec<_>>(),
        ),
        seeds,
        band_nominal_m: nominal_centres_m().to_vec(),
        seed_initial_levels_db,
        iso3095_limit_db: ISO3095_LIMIT_DB.to_vec(),
        passes: PAPER_PASSES,
        fig5,
        tracks,
        bay_x_m: bay.x_m,
        bay_initial_um: bay.initial_um,
        mixed,
        decay,
        compute_s: t0.elapsed().as_secs_f64(),
        made_with,
    })
}
