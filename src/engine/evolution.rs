//! The evolution loop (MODEL.md §8): per iteration, for every train of the traffic mix, the
//! interaction forces on the *current* profile and the wear they cause; the wear combined by
//! share (Δz = Σ share_t Δz_t per wheel passage), scaled by the passages of the iteration and
//! applied to the profile; then the new roughness spectrum and growth rates.
//!
//! An iteration is a pure function of (scenario, state): resuming from a stored state gives
//! results bit-identical to an uninterrupted run, and trains run in parallel within an
//! explicit thread budget without changing any result (each train is computed alone and the
//! combination is done in a fixed order).

use std::sync::Mutex;
use std::sync::atomic::{AtomicBool, AtomicUsize, Ordering};

use serde::{Deserialize, Serialize};

use super::spec::{PROFILE_DX_M, Scenario};
use crate::physics::bands::BAND_COUNT;
use crate::physics::interaction::{InteractionError, MovingLoadModel, felt_roughness, run};
use crate::physics::modal::{ModalBasis, ModalError};
use crate::physics::roughness::{Profile, RoughnessError, synthesize};
use crate::physics::spectrum::{ROUGHNESS_REFERENCE_M, band_rms, rms_to_db};
use crate::physics::track::{TrackError, TrackModel};
use crate::physics::wear::wheel_wear;

/// Why the engine failed.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum EngineError {
    /// The track model could not be built.
    #[error("track model: {0}")]
    Track(#[from] TrackError),
    /// The modal basis could not be formed.
    #[error("modal basis: {0}")]
    Modal(#[from] ModalError),
    /// The initial roughness could not be synthesised.
    #[error("roughness: {0}")]
    Roughness(#[from] RoughnessError),
    /// The interaction failed.
    #[error("interaction ({train}): {source}")]
    Interaction {
        /// Train label.
        train: String,
        /// Cause.
        source: InteractionError,
    },
    /// A state does not belong to this scenario.
    #[error("state does not fit this job: {0}")]
    BadState(String),
}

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
        self.heights_m
            .iter()
            .flat_map(|h| h.to_le_bytes())
            .collect()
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
        let heights_m = bytes
            .chunks_exact(8)
            .map(|c| {
                let mut b = [0u8; 8];
                b.copy_from_slice(c);
                f64::from_le_bytes(b)
            })
            .collect();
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

/// A job's engine: the track and modal basis built once, then iterations.
pub struct Engine {
    scenario: Scenario,
    moving: MovingLoadModel,
    initial: Profile,
    initial_rms: [f64; BAND_COUNT],
    window: (usize, usize),
}

fn window_rms(heights: &[f64], window: (usize, usize)) -> [f64; BAND_COUNT] {
    band_rms(&heights[window.0..window.1], PROFILE_DX_M)
}

/// The synthesised initial rail profile of `scenario` and the sample range of its result
/// window (cheap: no track model is built).
fn initial_profile(scenario: &Scenario) -> Result<(Profile, (usize, usize)), EngineError> {
    let initial = synthesize(
        &scenario.initial_levels_db,
        scenario.track.rail_length_m(),
        PROFILE_DX_M,
        scenario.spec.initial_roughness.seed,
    )?;
    let w = &scenario.spec.window;
    let range = initial.window_range(w.start_m, w.end_m);
    Ok((initial, (range.start, range.end)))
}

/// Roughness band levels of the initial profile of `scenario` over its result window,
/// dB re 1 µm — the same values as [`Engine::initial_levels_db`], without building the track
/// model or the modal basis (the dashboard draws them before the first iteration).
pub fn initial_levels_db(scenario: &Scenario) -> Result<Vec<f64>, EngineError> {
    let (initial, window) = initial_profile(scenario)?;
    Ok(window_rms(&initial.heights_m, window)
        .iter()
        .map(|a| rms_to_db(*a, ROUGHNESS_REFERENCE_M))
        .collect())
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

impl Engine {
    /// Builds the track, the modal basis and the initial profile.
    pub fn new(scenario: Scenario) -> Result<Self, EngineError> {
        let model = TrackModel::new(&scenario.track)?;
        let basis = ModalBasis::new(&model, &scenario.spec.modal)?;
        let moving = MovingLoadModel::new(&model, &basis);
        let (initial, window) = initial_profile(&scenario)?;
        let initial_rms = window_rms(&initial.heights_m, window);
        Ok(Self {
            scenario,
            moving,
            initial,
            initial_rms,
            window,
        })
    }

    /// The scenario.
    pub fn scenario(&self) -> &Scenario {
        &self.scenario
    }

    /// Number of retained modal states of the interaction (pairs once).
    pub fn modal_states(&self) -> usize {
        self.moving.states()
    }

    /// Roughness band levels of the initial profile over the window, dB re 1 µm.
    pub fn initial_levels_db(&self) -> Vec<f64> {
        self.initial_rms
            .iter()
            .map(|a| rms_to_db(*a, ROUGHNESS_REFERENCE_M))
            .collect()
    }

    /// The state before the first iteration.
    pub fn initial_state(&self) -> State {
        State {
            iteration: 0,
            cumulative_passes: 0.0,
            heights_m: self.initial.heights_m.clone(),
        }
    }

    /// One iteration from `state`, with at most `threads` trains computed at once.
    pub fn step(
        &self,
        state: &State,
        threads: usize,
    ) -> Result<(IterationResult, State), EngineError> {
        if state.heights_m.len() != self.initial.heights_m.len() {
            return Err(EngineError::BadState(format!(
                "profile of {} samples, expected {}",
                state.heights_m.len(),
                self.initial.heights_m.len()
            )));
        }
        let profile = Profile {
            heights_m: state.heights_m.clone(),
            ..self.initial.clone()
        };
        let trains = &self.scenario.trains;
        type Outcome = Result<(TrainIteration, Vec<f64>), EngineError>;
        let slots: Vec<Mutex<Option<Outcome>>> = trains.iter().map(|_| Mutex::new(None)).collect();
        let next = AtomicUsize::new(0);
        std::thread::scope(|scope| {
            for _ in 0..threads.clamp(1, trains.len().max(1)) {
                scope.spawn(|| {
                    loop {
                        let i = next.fetch_add(1, Ordering::SeqCst);
                        if i >= trains.len() {
                            break;
                        }
                        let out = self.train_wear(&profile, i);
                        if let Ok(mut slot) = slots[i].lock() {
                            *slot = Some(out);
                        }
                    }
                });
            }
        });
        let (w0, w1) = self.window;
        let n = w1 - w0;
        let mut dz = vec![0.0; n];
        let mut results = Vec::with_capacity(trains.len());
        for (i, slot) in slots.into_iter().enumerate() {
            let (res, wear) = slot.into_inner().ok().flatten().unwrap_or_else(|| {
                Err(EngineError::BadState(format!(
                    "train {} produced no result",
                    trains[i].label
                )))
            })?;
            for (d, w) in dz.iter_mut().zip(&wear) {
                *d += trains[i].share * w;
            }
            results.push(res);
        }
        let passes = self.scenario.spec.passes_per_iteration;
        let mean = dz.iter().sum::<f64>() / n.max(1) as f64;
        let taper = self.scenario.spec.window.taper_m;
        let mut heights = state.heights_m.clone();
        let (mut sum2, mut maxabs) = (0.0f64, 0.0f64);
        for (k, d) in dz.iter().enumerate() {
            let from_end = (k.min(n - 1 - k)) as f64 * PROFILE_DX_M;
            let w = if taper > 0.0 && from_end < taper {
                0.5 * (1.0 - (std::f64::consts::PI * from_end / taper).cos())
            } else {
                1.0
            };
            let applied = passes * w * (d - mean);
            heights[w0 + k] -= applied;
            sum2 += applied * applied;
            maxabs = maxabs.max(applied.abs());
        }
        let cumulative = state.cumulative_passes + passes;
        let rms = window_rms(&heights, self.window);
        let result = IterationResult {
            iteration: state.iteration + 1,
            cumulative_passes: cumulative,
            roughness_level_db: rms
                .iter()
                .map(|a| rms_to_db(*a, ROUGHNESS_REFERENCE_M))
                .collect(),
            growth_rate_per_pass: growth_rates(&self.initial_rms, &rms, cumulative),
            trains: results,
            wear: WearStats {
                mean_depth_m: passes * mean,
                rms_fluctuation_m: (sum2 / n.max(1) as f64).sqrt(),
                max_fluctuation_m: maxabs,
            },
        };
        let next = State {
            iteration: state.iteration + 1,
            cumulative_passes: cumulative,
            heights_m: heights,
        };
        Ok((result, next))
    }

    /// Forces and per-wheel-passage wear (window samples) of train `i` on `profile`.
    fn train_wear(
        &self,
        profile: &Profile,
        i: usize,
    ) -> Result<(TrainIteration, Vec<f64>), EngineError> {
        let st = &self.scenario.trains[i];
        let wear = &self.scenario.spec.wear;
        let felt = felt_roughness(
            profile,
            &st.train,
            wear.contact_width_m,
            wear.youngs_modulus_pa,
            wear.poisson,
        );
        let r =
            run(&self.moving, &st.train, &felt, &self.scenario.interaction).map_err(|source| {
                EngineError::Interaction {
                    train: st.label.clone(),
                    source,
                }
            })?;
        let (w0, w1) = self.window;
        let x0 = w0 as f64 * PROFILE_DX_M;
        let mut dz = vec![0.0; w1 - w0];
        let wheels = r.force_n.len();
        for w in 0..wheels {
            let d = wheel_wear(
                wear,
                &r.force_n[w],
                r.start_m + r.offsets_m[w],
                r.step_m,
                st.train.speed_m_s,
                st.train.wheel_radius_m,
                x0,
                PROFILE_DX_M,
                w1 - w0,
            );
            for (a, b) in dz.iter_mut().zip(d) {
                *a += b / wheels as f64;
            }
        }
        let mean = dz.iter().sum::<f64>() / dz.len().max(1) as f64;
        let levels = |w: usize| r.band_levels_db(w).to_vec();
        let res = TrainIteration {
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
        Ok((res, dz))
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
