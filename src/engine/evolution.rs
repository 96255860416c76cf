//! The evolution loop (docs/model.md §8): per iteration, for every train of the traffic mix, the
//! interaction forces on the *current* profile and the wear they cause; the wear combined by
//! share (Δz = Σ share_t Δz_t per wheel passage), scaled by the passages of the iteration and
//! applied to the profile; then the new roughness spectrum and growth rates.
//!
//! An iteration is a pure function of (scenario, state): resuming from a stored state gives
//! results bit-identical to an uninterrupted run, and trains run in parallel within an
//! explicit thread budget without changing any result (each train is computed alone and the
//! combination is done in a fixed order).

use std::ops::Range;
use std::sync::atomic::{AtomicBool, Ordering};
use std::sync::{Arc, OnceLock};

use serde::{Deserialize, Serialize};

use super::error::EngineError;

use super::codec::{bytes_to_f64s, f64s_to_bytes};
use super::context::{TrackContext, TrackKey};
use super::spec::{MeasuredMode, PROFILE_DX_M, Scenario, ScenarioTrain};
use crate::physics::bands::BAND_COUNT;
use crate::physics::interaction::{InteractionResult, felt_roughness, run};
use crate::physics::parallel::map_indexed;
use crate::physics::passage::wheel_wear;
use crate::physics::profile::Profile;
use crate::physics::roughness::synthesize;
use crate::physics::spectrum::{ROUGHNESS_REFERENCE_M, band_rms, rms_to_db};
use crate::physics::wear::{RailSamples, WheelPassage};

/// What is needed to continue a job after `iteration` iterations.
#[derive(Clone, Debug, PartialEq)]
pub struct State {
    /// Iterations done.
    pub iteration: u32,
    /// Wheel passages represented so far.
    pub cumulative_passes: f64,
    /// Rail profile heights r(x), m, every 0.5 mm from x = 0 over the whole rail.
    pub heights_m: Vec<f64>,
}

impl State {
    /// The profile as little-endian f64 bytes (exact).
    pub fn profile_bytes(&self) -> Vec<u8> {
        f64s_to_bytes(&self.heights_m)
    }

    /// Rebuilds a state from its parts (`bytes` from [`State::profile_bytes`]).
    pub fn from_parts(
        iteration: u32,
        cumulative_passes: f64,
        bytes: &[u8],
    ) -> Result<Self, EngineError> {
        if !bytes.len().is_multiple_of(8) {
            return Err(EngineError::BadState(format!(
                "profile blob of {} bytes",
                bytes.len()
            )));
        }
        let heights_m = bytes_to_f64s(bytes);
        Ok(Self {
            iteration,
            cumulative_passes,
            heights_m,
        })
    }
}

/// Force levels of one wheel pair.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct WheelLevels {
    /// Leading wheel, dB re 1 N per band.
    pub leading: Vec<f64>,
    /// Trailing wheel, dB re 1 N per band.
    pub trailing: Vec<f64>,
}

/// The result of one train in one iteration.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct TrainIteration {
    /// Train label.
    pub train: String,
    /// Share of the wheel passages.
    pub share: f64,
    /// Dynamic force band levels over the window, dB re 1 N.
    pub force_level_db: WheelLevels,
    /// Largest contact force, N.
    pub max_force_n: f64,
    /// Smallest contact force, N.
    pub min_force_n: f64,
    /// Whether a wheel lost contact.
    pub contact_lost: bool,
    /// Mean wear depth over the window per wheel passage (the uniform part), m.
    pub mean_wear_per_pass_m: f64,
}

/// Wear statistics of one iteration (whole mix, all its passages).
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct WearStats {
    /// Uniform wear depth removed over the window in this iteration, m (not applied to the
    /// profile: it lowers the whole rail and says nothing of roughness).
    pub mean_depth_m: f64,
    /// Rms of the fluctuating wear applied in this iteration, m.
    pub rms_fluctuation_m: f64,
    /// Largest |fluctuating wear| applied in this iteration, m.
    pub max_fluctuation_m: f64,
}

/// Everything one iteration produces (besides the new state). Deterministic: no timings.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct IterationResult {
    /// Iteration number (1-based).
    pub iteration: u32,
    /// Wheel passages represented after this iteration.
    pub cumulative_passes: f64,
    /// Roughness band levels after this iteration, window, dB re 1 µm.
    pub roughness_level_db: Vec<f64>,
    /// Growth rate per band since the start, γ = ln(A_n/A_0)/n, per wheel passage.
    pub growth_rate_per_pass: Vec<f64>,
    /// Per-train results (forces computed on the profile at the start of the iteration).
    pub trains: Vec<TrainIteration>,
    /// Wear statistics.
    pub wear: WearStats,
}

/// A job's engine: the scenario on its shared [`TrackContext`], the initial profile and the
/// result window; then iterations.
pub struct Engine {
    scenario: Scenario,
    context: Arc<TrackContext>,
    initial: Profile,
    initial_rms: [f64; BAND_COUNT],
    window: Range<usize>,
}

fn window_rms(heights: &[f64], window: &Range<usize>) -> [f64; BAND_COUNT] {
    band_rms(&heights[window.clone()], PROFILE_DX_M)
}

/// The initial rail profile of `scenario` and the sample range of its result window (cheap:
/// no track model is built): the initial spectrum synthesised with the job's seed over the
/// whole rail; with a measured record in mode `profile`, its processed profile placed over the
/// result window, faded in and out of the synthesis with a raised cosine over `window.taper_m`
/// at each end of the window (h = (1 − w)·synthesis + w·measured).
fn initial_profile(scenario: &Scenario) -> Result<(Profile, Range<usize>), EngineError> {
    let measured = scenario.spec.initial_roughness.measured.as_ref();
    if let Some(m) = measured
        && m.data.is_none()
    {
        return Err(EngineError::UnresolvedRecord(m.record.clone()));
    }
    let mut initial = synthesized(
        &scenario.initial_levels_db,
        scenario.track.rail_length_m(),
        scenario.spec.initial_roughness.seed,
    )?;
    let w = &scenario.spec.window;
    let range = initial.window_range(w.start_m, w.end_m);
    let placed = measured
        .filter(|m| m.mode == MeasuredMode::Profile)
        .and_then(|m| m.data.as_ref())
        .and_then(|d| d.profile_m.as_ref());
    if let Some(p) = placed {
        let n = range.len();
        if p.len() < n {
            return Err(EngineError::BadState(format!(
                "measured profile of {} samples for a window of {n}",
                p.len()
            )));
        }
        for (k, (h, m)) in initial.heights_m[range.clone()]
            .iter_mut()
            .zip(p)
            .enumerate()
        {
            let from_end = (k.min(n - 1 - k)) as f64 * PROFILE_DX_M;
            let fade = if w.taper_m > 0.0 && from_end < w.taper_m {
                0.5 * (1.0 - (std::f64::consts::PI * from_end / w.taper_m).cos())
            } else {
                1.0
            };
            *h = (1.0 - fade) * *h + fade * m;
        }
    }
    Ok((initial, range))
}

/// The synthesised rail profile of `levels_db` over `rail_length_m` (m) with `seed`, sampled
/// every [`PROFILE_DX_M`]: made once per process for each (levels, length, seed) and copied
/// from there, since the points of a study (and the batches of an optimisation) share their
/// seeds: of the committed damper-tuning study's 220 runs, 215 synthesised one of five
/// profiles again (≈ 30 ms each). The copy is the synthesis's bits.
fn synthesized(
    levels_db: &[f64; BAND_COUNT],
    rail_length_m: f64,
    seed: u64,
) -> Result<Profile, EngineError> {
    type Key = ([u64; BAND_COUNT], u64, u64);
    static CACHE: OnceLock<quick_cache::sync::Cache<Key, Arc<Profile>>> = OnceLock::new();
    // 16 profiles of a 30 m rail are ≈ 8 MB.
    let cache = CACHE.get_or_init(|| quick_cache::sync::Cache::new(16));
    let key = (levels_db.map(f64::to_bits), rail_length_m.to_bits(), seed);
    let profile = cache.get_or_insert_with(&key, || {
        synthesize(levels_db, rail_length_m, PROFILE_DX_M, seed).map(Arc::new)
    })?;
    Ok(Profile::clone(&profile))
}

/// Roughness band levels of the initial profile of `scenario` over its result window,
/// dB re 1 µm — the same values as [`Engine::initial_levels_db`], without building the track
/// model or the modal basis (the dashboard draws them before the first iteration).
pub fn initial_levels_db(scenario: &Scenario) -> Result<Vec<f64>, EngineError> {
    let (initial, window) = initial_profile(scenario)?;
    Ok(levels_db(&window_rms(&initial.heights_m, &window)))
}

fn levels_db(rms: &[f64]) -> Vec<f64> {
    rms.iter()
        .map(|a| rms_to_db(*a, ROUGHNESS_REFERENCE_M))
        .collect()
}

/// Global growth rate per band, paper Eq. (4): γ_k = (1/n) ln(A_{k,n}/A_{k,0}), per wheel
/// passage; 0 before any passage or where a band is empty.
pub fn growth_rates(initial_rms: &[f64], rms: &[f64], passes: f64) -> Vec<f64> {
    initial_rms
        .iter()
        .zip(rms)
        .map(|(a0, an)| {
            if passes > 0.0 && *a0 > 0.0 && *an > 0.0 {
                (an / a0).ln() / passes
            } else {
                0.0
            }
        })
        .collect()
}

/// The wear of one wheel passage of a train mix: Δz(x) = Σ_t share_t · Δz_t(x), m per sample
/// of the window (docs/model.md §8). `wears[t]` belongs to `trains[t]`; the sum runs in train
/// order, so the result is independent of how the trains were scheduled.
pub fn mix_wear(trains: &[ScenarioTrain], wears: &[Vec<f64>]) -> Vec<f64> {
    let n = wears.first().map_or(0, Vec::len);
    let mut dz = vec![0.0; n];
    for (t, wear) in trains.iter().zip(wears) {
        for (d, w) in dz.iter_mut().zip(wear) {
            *d += t.share * w;
        }
    }
    dz
}

/// Applies `passes` wheel passages of the per-passage wear `dz` (m per window sample) to
/// `heights` over `window`: the mean over the window (uniform wear, which lowers the rail but
/// is not roughness) is removed, and the fluctuating part is faded in and out over `taper_m`
/// at each end with a raised cosine (**choice**, docs/model.md §8) so no step appears.
/// Returns the wear statistics of the update.
pub fn apply_wear(
    heights: &mut [f64],
    window: Range<usize>,
    dz: &[f64],
    taper_m: f64,
    passes: f64,
) -> WearStats {
    let n = dz.len();
    let mean = dz.iter().sum::<f64>() / n.max(1) as f64;
    let (mut sum2, mut maxabs) = (0.0f64, 0.0f64);
    for (k, (h, d)) in heights[window].iter_mut().zip(dz).enumerate() {
        let from_end = (k.min(n - 1 - k)) as f64 * PROFILE_DX_M;
        let w = if taper_m > 0.0 && from_end < taper_m {
            0.5 * (1.0 - (std::f64::consts::PI * from_end / taper_m).cos())
        } else {
            1.0
        };
        let applied = passes * w * (d - mean);
        *h -= applied;
        sum2 += applied * applied;
        maxabs = maxabs.max(applied.abs());
    }
    WearStats {
        mean_depth_m: passes * mean,
        rms_fluctuation_m: (sum2 / n.max(1) as f64).sqrt(),
        max_fluctuation_m: maxabs,
    }
}

/// One train's contribution to an iteration: its result and the wear of one of its wheel
/// passages over the window (mean of its wheels), m per sample.
#[derive(Clone, Debug, PartialEq)]
pub struct TrainWear {
    /// Forces and wear summary.
    pub result: TrainIteration,
    /// Wear depth per wheel passage at each window sample, m (uniform part included).
    pub wear_per_pass_m: Vec<f64>,
}

impl Engine {
    /// Builds the track context, the initial profile and the window of `scenario`.
    pub fn new(scenario: Scenario) -> Result<Self, EngineError> {
        let context = TrackContext::build(&scenario.track, &scenario.spec.modal)?;
        Self::with_context(scenario, Arc::new(context))
    }

    /// The engine of `scenario` on an already built `context`, which must be the context of
    /// the scenario's track and modal controls (same [`TrackKey`]).
    pub fn with_context(
        scenario: Scenario,
        context: Arc<TrackContext>,
    ) -> Result<Self, EngineError> {
        let key = TrackKey::of(&scenario.track, &scenario.spec.modal);
        if &key != context.key() {
            return Err(EngineError::BadState(format!(
                "track context {} does not belong to this scenario's track {key}",
                context.key()
            )));
        }
        if let Some(c) = &scenario.spec.wear_calibration
            && c.coefficient_kg_per_n_m.is_none()
        {
            return Err(EngineError::UnresolvedCalibration(c.id.clone()));
        }
        let (initial, window) = initial_profile(&scenario)?;
        let initial_rms = window_rms(&initial.heights_m, &window);
        Ok(Self {
            scenario,
            context,
            initial,
            initial_rms,
            window,
        })
    }

    /// The scenario.
    pub fn scenario(&self) -> &Scenario {
        &self.scenario
    }

    /// The shared track context.
    pub fn context(&self) -> &Arc<TrackContext> {
        &self.context
    }

    /// Number of retained modal states of the interaction (pairs once).
    pub fn modal_states(&self) -> usize {
        self.context.moving().states()
    }

    /// The initial rail profile (whole rail, x0 = 0, every 0.5 mm).
    pub fn initial_profile(&self) -> &Profile {
        &self.initial
    }

    /// The sample range of the result and wear window on the whole-rail profile grid.
    pub fn window(&self) -> Range<usize> {
        self.window.clone()
    }

    /// Roughness band levels of the initial profile over the window, dB re 1 µm.
    pub fn initial_levels_db(&self) -> Vec<f64> {
        levels_db(&self.initial_rms)
    }

    /// The state before the first iteration.
    pub fn initial_state(&self) -> State {
        State {
            iteration: 0,
            cumulative_passes: 0.0,
            heights_m: self.initial.heights_m.clone(),
        }
    }

    /// The rail profile of `state` (checked against this job's grid).
    pub fn profile_of(&self, state: &State) -> Result<Profile, EngineError> {
        if state.heights_m.len() != self.initial.heights_m.len() {
            return Err(EngineError::BadState(format!(
                "profile of {} samples, expected {}",
                state.heights_m.len(),
                self.initial.heights_m.len()
            )));
        }
        Ok(Profile {
            heights_m: state.heights_m.clone(),
            ..self.initial.clone()
        })
    }

    /// One iteration from `state`, with at most `threads` trains computed at once: each
    /// train's wear on the current profile ([`Engine::train_wear`]), mixed by share
    /// ([`mix_wear`]), applied for the iteration's passages ([`apply_wear`]).
    pub fn step(
        &self,
        state: &State,
        threads: usize,
    ) -> Result<(IterationResult, State), EngineError> {
        let profile = self.profile_of(state)?;
        let trains = &self.scenario.trains;
        let outcomes = map_indexed(trains.len(), threads, |i| self.train_wear(&profile, i));
        let mut results = Vec::with_capacity(trains.len());
        let mut wears = Vec::with_capacity(trains.len());
        for outcome in outcomes {
            let TrainWear {
                result,
                wear_per_pass_m,
            } = outcome?;
            results.push(result);
            wears.push(wear_per_pass_m);
        }
        let dz = mix_wear(trains, &wears);
        let passes = self.scenario.spec.passes_per_iteration;
        let mut heights = profile.heights_m;
        let wear = apply_wear(
            &mut heights,
            self.window(),
            &dz,
            self.scenario.spec.window.taper_m,
            passes,
        );
        let cumulative = state.cumulative_passes + passes;
        let rms = window_rms(&heights, &self.window);
        let result = IterationResult {
            iteration: state.iteration + 1,
            cumulative_passes: cumulative,
            roughness_level_db: levels_db(&rms),
            growth_rate_per_pass: growth_rates(&self.initial_rms, &rms, cumulative),
            trains: results,
            wear,
        };
        let next = State {
            iteration: state.iteration + 1,
            cumulative_passes: cumulative,
            heights_m: heights,
        };
        Ok((result, next))
    }

    /// The time-domain interaction of train `i` of the mix with `profile` (the contact
    /// filter applied first): contact forces of both wheels over the run.
    pub fn train_forces(
        &self,
        profile: &Profile,
        i: usize,
    ) -> Result<InteractionResult, EngineError> {
        let st = self.scenario.trains.get(i).ok_or_else(|| {
            EngineError::BadState(format!(
                "train {i} of a mix of {}",
                self.scenario.trains.len()
            ))
        })?;
        let wear = &self.scenario.spec.wear;
        let felt = felt_roughness(
            profile,
            &st.train,
            wear.contact_width_m,
            wear.youngs_modulus_pa,
            wear.poisson,
        );
        run(
            self.context.moving(),
            &st.train,
            &felt,
            &self.scenario.interaction,
        )
        .map_err(|source| EngineError::Interaction {
            train: st.label.clone(),
            source,
        })
    }

    /// Forces of train `i` on `profile` and the wear of one of its wheel passages over the
    /// window: the frictional-work wear of each wheel (docs/model.md §7), averaged over the
    /// wheels.
    pub fn train_wear(&self, profile: &Profile, i: usize) -> Result<TrainWear, EngineError> {
        let r = self.train_forces(profile, i)?;
        let st = &self.scenario.trains[i];
        let wear = &self.scenario.spec.wear;
        let Range { start: w0, end: w1 } = self.window;
        let x0 = w0 as f64 * PROFILE_DX_M;
        let mut dz = vec![0.0; w1 - w0];
        let wheels = r.force_n.len();
        for w in 0..wheels {
            let d = wheel_wear(
                wear,
                &WheelPassage {
                    force_n: &r.force_n[w],
                    start_m: r.start_m + r.offsets_m[w],
                    step_m: r.step_m,
                    speed_m_s: st.train.speed_m_s,
                    radius_m: st.train.wheel_radius_m,
                },
                RailSamples {
                    x0_m: x0,
                    dx_m: PROFILE_DX_M,
                    count: w1 - w0,
                },
            );
            for (a, b) in dz.iter_mut().zip(d) {
                *a += b / wheels as f64;
            }
        }
        let mean = dz.iter().sum::<f64>() / dz.len().max(1) as f64;
        let levels = |w: usize| r.band_levels_db(w).to_vec();
        let result = TrainIteration {
            train: st.label.clone(),
            share: st.share,
            force_level_db: WheelLevels {
                leading: if wheels == 2 { levels(1) } else { levels(0) },
                trailing: levels(0),
            },
            max_force_n: r.max_force_n(),
            min_force_n: r.min_force_n(),
            contact_lost: r.contact_lost,
            mean_wear_per_pass_m: mean,
        };
        Ok(TrainWear {
            result,
            wear_per_pass_m: dz,
        })
    }

    /// Runs iterations from `state` until `until` iterations are done or `cancel` is set
    /// (checked between iterations), calling `on_iteration` after each one with its result and
    /// the new state. Returns the last state.
    pub fn run(
        &self,
        mut state: State,
        until: u32,
        threads: usize,
        cancel: &AtomicBool,
        mut on_iteration: impl FnMut(&IterationResult, &State),
    ) -> Result<State, EngineError> {
        while state.iteration < until {
            if cancel.load(Ordering::SeqCst) {
                break;
            }
            let (result, next) = self.step(&state, threads)?;
            on_iteration(&result, &next);
            state = next;
        }
        Ok(state)
    }
}
