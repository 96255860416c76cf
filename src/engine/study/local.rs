//! The local runner of a study (`railwear study`): its distinct runs on this machine's
//! threads through the engine's own route, and the track facts of its points.

use std::sync::Arc;

use super::expand::{Expanded, Point, Run};
use super::metrics::{RunOutcome, TrackFacts};
use crate::engine::context::{ContextCache, TrackContext};
use crate::engine::decay::{DecayOptions, DecayReport, DecayReportError, track_decay_until};
use crate::engine::error::EngineError;
use crate::engine::evolution::Engine;
use crate::engine::limit::IterationLevels;
use crate::engine::noise::{
    ContactSpec, NoiseReportError, TrafficTransfer, noise_track_with_decay, scenario_traffic,
    traffic_transfer,
};
use crate::engine::spec::Scenario;
use crate::physics::damper::{DamperDesign, DamperParams};
use crate::physics::interrupt::Interrupt;
use crate::physics::noise::NoiseParams;
use crate::physics::parallel::map_indexed;
use crate::physics::track::TrackParams;

/// The track facts of a point from its track context and the context of the same track
/// without dampers: the pinned–pinned antiresonance above the sleeper nearest the middle of
/// the rail (docs/model.md §3), its depth, and the trains of the scenario.
pub fn track_facts(
    scenario: &Scenario,
    ctx: &TrackContext,
    undamped: &TrackContext,
    decay: Option<&DecayReport>,
) -> TrackFacts {
    let p = &scenario.track;
    let x = (p.bays / 2) as f64 * p.sleeper_spacing_m;
    let pp = ctx.pinned_pinned(x).ok().flatten();
    let upp = undamped.pinned_pinned(x).ok().flatten();
    TrackFacts {
        pinned_pinned_hz: pp.as_ref().map(|p| p.frequency_hz),
        pinned_pinned_level_db: pp.as_ref().map(|p| p.level_db),
        pinned_pinned_depth_db: pp.as_ref().map(|p| p.prominence_db),
        undamped_pinned_pinned_hz: upp.as_ref().map(|p| p.frequency_hz),
        trains: scenario
            .trains
            .iter()
            .map(|t| (t.label.clone(), t.train.speed_m_s))
            .collect(),
        absorber_natural_frequency_hz: p.damper.natural_frequency_hz(p.sleeper_spacing_m),
        decay_rate_500_2000_db_per_m: decay.map(|d| d.mean_500_2000_db_per_m),
        decay_rate_db_per_m: decay
            .map(|d| d.decay_rate_db_per_m.clone())
            .unwrap_or_default(),
        wheel_passages_per_day: scenario.wheel_passages_per_day,
        noise: None,
    }
}

/// The facts of a point whose track model could not be built: its trains and traffic, no
/// track figure.
fn unbuilt_track_facts(scenario: &Scenario) -> TrackFacts {
    TrackFacts {
        pinned_pinned_hz: None,
        pinned_pinned_level_db: None,
        pinned_pinned_depth_db: None,
        undamped_pinned_pinned_hz: None,
        trains: scenario
            .trains
            .iter()
            .map(|t| (t.label.clone(), t.train.speed_m_s))
            .collect(),
        absorber_natural_frequency_hz: None,
        decay_rate_500_2000_db_per_m: None,
        decay_rate_db_per_m: Vec::new(),
        wheel_passages_per_day: scenario.wheel_passages_per_day,
        noise: None,
    }
}

/// The track of `scenario` without dampers (same pads, rail and supports).
pub fn undamped_track(scenario: &Scenario) -> TrackParams {
    let mut t = scenario.track;
    t.damper = DamperParams {
        design: DamperDesign::None,
        ..DamperParams::default()
    };
    t
}

/// Runs every distinct run of `study` on this machine: jobs in parallel on at most `threads`
/// threads (each job computes its trains one after the other, so the work per thread is one
/// whole job), track contexts shared through `contexts`; `on_iteration` is called after every
/// iteration of any job. Returns one outcome per run, in run order. Identical runs (equal
/// keys) are computed once.
pub fn run_local(
    study: &Expanded,
    threads: usize,
    contexts: &ContextCache,
    on_iteration: &(dyn Fn() + Sync),
) -> Vec<RunOutcome> {
    // Distinct runs (by key), taken in the computation order ([`Expanded::computation_order`]);
    // the outcomes are returned in run order.
    let mut distinct: Vec<usize> = Vec::new();
    for i in study.computation_order(threads) {
        if !distinct
            .iter()
            .any(|&d| study.runs[d].key == study.runs[i].key)
        {
            distinct.push(i);
        }
    }
    let computed = map_indexed(distinct.len(), threads, |k| {
        let run = &study.runs[distinct[k]];
        run_one(run, contexts, on_iteration)
    });
    study
        .runs
        .iter()
        .map(|r| {
            let k = distinct
                .iter()
                .position(|&d| study.runs[d].key == r.key)
                .unwrap_or(0);
            let mut o = computed[k].clone();
            o.point = r.point;
            o.seed = r.seed;
            o
        })
        .collect()
}

fn run_one(run: &Run, contexts: &ContextCache, on_iteration: &(dyn Fn() + Sync)) -> RunOutcome {
    let failed = |e: String| RunOutcome {
        point: run.point,
        seed: run.seed,
        problem: Some(format!("failed: {e}")),
        initial_db: vec![],
        iterations: vec![],
        force_leading_db: vec![],
    };
    let s = &run.scenario;
    let engine = match contexts
        .get_or_build(&s.track, &s.spec.modal)
        .and_then(|(ctx, _)| Engine::with_context(s.clone(), ctx))
    {
        Ok(e) => e,
        Err(e) => return failed(format!("engine: {e}")),
    };
    let mut iterations = Vec::with_capacity(s.spec.iterations as usize);
    let mut force_leading_db = Vec::new();
    let cancel = std::sync::atomic::AtomicBool::new(false);
    let ran = engine.run(
        engine.initial_state(),
        s.spec.iterations,
        1,
        &cancel,
        |r, _| {
            iterations.push(IterationLevels {
                cumulative_passes: r.cumulative_passes,
                roughness_db: r.roughness_level_db.clone(),
                growth_per_pass: r.growth_rate_per_pass.clone(),
            });
            force_leading_db = r
                .trains
                .iter()
                .map(|t| t.force_level_db.leading.clone())
                .collect();
            on_iteration();
        },
    );
    if let Err(e) = ran {
        return failed(format!("engine, iteration {}: {e}", iterations.len() + 1));
    }
    RunOutcome {
        point: run.point,
        seed: run.seed,
        problem: None,
        initial_db: engine.initial_levels_db(),
        iterations,
        force_leading_db,
    }
}

/// The track facts of every point of `study`, from contexts shared through `contexts`;
/// `None` if `interrupt` was set before the last point was done (checked between points and
/// inside each point's decay rate). The points are spread over at most `max_threads` threads
/// (each point's facts are its own, so the result is the same for every thread count); a
/// one-point study spreads its decay rate's bands over them instead.
pub fn facts_of(
    study: &Expanded,
    contexts: &ContextCache,
    interrupt: &Interrupt,
    max_threads: usize,
) -> Result<Option<Vec<TrackFacts>>, EngineError> {
    let cores = std::thread::available_parallelism().map_or(1, |n| n.get());
    let threads = max_threads.clamp(1, cores).min(study.points.len().max(1));
    let decay_threads = if threads == 1 { max_threads } else { 1 };
    let facts: Result<Vec<TrackFacts>, _> = map_indexed(study.points.len(), threads, |i| {
        point_facts(&study.points[i], contexts, interrupt, decay_threads)
    })
    .into_iter()
    .collect();
    match facts {
        Ok(f) => Ok(Some(f)),
        Err(None) => Ok(None),
        Err(Some(e)) => Err(e),
    }
}

/// The facts of one point (see [`facts_of`]): `Err(None)` when `interrupt` was set.
fn point_facts(
    p: &Point,
    contexts: &ContextCache,
    interrupt: &Interrupt,
    decay_threads: usize,
) -> Result<TrackFacts, Option<EngineError>> {
    if interrupt.is_set() {
        return Err(None);
    }
    let s = p
        .spec
        .validate()
        .map_err(|e| Some(EngineError::BadState(e.to_string())))?;
    // A track the model cannot be built for (it passed the spec's ranges, yet e.g. a mass of
    // 1e-300 kg leaves the mass matrix not positive definite) has no facts: its runs fail with
    // the same error, and the study reports the point as failed rather than failing as a whole.
    let built = contexts
        .get_or_build(&s.track, &s.spec.modal)
        .and_then(|(ctx, _)| {
            let (undamped, _) = contexts.get_or_build(&undamped_track(&s), &s.spec.modal)?;
            Ok((ctx, undamped))
        });
    let Ok((ctx, undamped)) = built else {
        return Ok(unbuilt_track_facts(&s));
    };
    // The decay rate of the point's track (its own 60 m decay model, its bands on
    // `decay_threads`); a track it cannot be computed for leaves the metric empty rather than
    // failing the study.
    let decay =
        match track_decay_until(&s.track, &DecayOptions::default(), interrupt, decay_threads) {
            Ok(d) => Some(d),
            Err(DecayReportError::Interrupted) => return Err(None),
            Err(_) => None,
        };
    let noise = match decay
        .as_ref()
        .map(|d| point_noise(&s, d, interrupt, decay_threads))
    {
        Some(Err(NoiseReportError::Interrupted)) => return Err(None),
        Some(Ok(t)) => Some(Arc::new(t)),
        Some(Err(_)) | None => None,
    };
    Ok(TrackFacts {
        noise,
        ..track_facts(&s, &ctx, &undamped, decay.as_ref())
    })
}

/// The track-dependent part of a point's rolling noise ([`TrafficTransfer`]): the contact
/// response of its decay track (whose decay rate `decay` is at hand), its traffic and
/// contact, the default noise parameters — the route of `railwear noise`
/// ([`crate::engine::noise`]).
fn point_noise(
    s: &Scenario,
    decay: &DecayReport,
    interrupt: &Interrupt,
    threads: usize,
) -> Result<TrafficTransfer, NoiseReportError> {
    let track = noise_track_with_decay(
        &s.track,
        &DecayOptions::default(),
        decay,
        interrupt,
        threads,
    )?;
    traffic_transfer(
        &track,
        &scenario_traffic(s),
        &ContactSpec::of_scenario(s),
        &NoiseParams::default(),
    )
}
