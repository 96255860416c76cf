//! What a study measures: each run's outcome, the per-point track facts, the metrics of one
//! run, and the one metric table ([`METRICS`]) that every output reads — the aggregation, the
//! JSON, CSV and Markdown results, the study charts and the service's study results. Each
//! entry says which way is better and how its values over the seeds are summarised
//! ([`Kind`]): seeded (mean, compared paired), deterministic (no interval) or a band (the
//! mode); and whether a run's value may be extrapolated.

use std::sync::Arc;

use serde::Serialize;
use serde::ser::SerializeTuple;

use crate::engine::noise::{NoiseLevels, TrafficTransfer, passes_to_rise};

use crate::engine::limit::{IterationLevels, days, passes_to_limit};
use crate::physics::bands::{
    ISO3095_LIMIT_DB, band_index_of_wavelength, corrugation_peak, nominal_centres_m, peak,
};

/// What one finished (or failed) run produced.
#[derive(Clone, Debug, PartialEq)]
pub struct RunOutcome {
    /// Point index.
    pub point: usize,
    /// Seed.
    pub seed: u64,
    /// `None` when it succeeded; else the status and message (failed, cancelled, running …).
    pub problem: Option<String>,
    /// Initial roughness band levels, dB re 1 µm.
    pub initial_db: Vec<f64>,
    /// Every stored iteration, in order.
    pub iterations: Vec<IterationLevels>,
    /// Leading-wheel force band levels of each train in the last iteration, dB re 1 N.
    pub force_leading_db: Vec<Vec<f64>>,
}

/// Per-point track facts (the same for every seed).
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct TrackFacts {
    /// Pinned–pinned frequency of the point's track, Hz (`None`: no minimum in 500–1400 Hz).
    pub pinned_pinned_hz: Option<f64>,
    /// Its receptance level, dB re 1 m/N.
    pub pinned_pinned_level_db: Option<f64>,
    /// Its prominence (depth of the dip), dB.
    pub pinned_pinned_depth_db: Option<f64>,
    /// Pinned–pinned frequency of the same track without dampers, Hz (the band the metrics
    /// at "the pinned–pinned band" use).
    pub undamped_pinned_pinned_hz: Option<f64>,
    /// Train labels and speeds, m/s.
    pub trains: Vec<(String, f64)>,
    /// Natural frequency of one bay's absorber on its elastomer (rigid rail), Hz: the actual
    /// tuning (`None` without a single absorber mass).
    pub absorber_natural_frequency_hz: Option<f64>,
    /// Mean track decay rate over the 500–2000 Hz bands, dB/m: the arithmetic mean, railwear's
    /// one single-figure decay rate (`DecayRate::mean_500_2000_db_per_m` says why;
    /// `docs/decay.md`).
    pub decay_rate_500_2000_db_per_m: Option<f64>,
    /// Decay rate per one-third-octave band 100–5000 Hz, dB/m.
    pub decay_rate_db_per_m: Vec<f64>,
    /// Wheel passages per day of the point's traffic, when its entries give trains per day
    /// (then the results have a `days_to_limit` column).
    #[serde(skip_serializing_if = "Option::is_none")]
    pub wheel_passages_per_day: Option<f64>,
    /// The track-dependent part of the point's rolling noise under its traffic and contact
    /// with the default noise parameters (docs/noise.md), computed once per point through
    /// [`crate::engine::noise`]: each run's noise metrics are its cheap combination with the
    /// run's roughness (`None`: the decay rate or the contact response could not be computed;
    /// the noise metrics are then empty). Not serialised.
    #[serde(skip)]
    pub noise: Option<Arc<TrafficTransfer>>,
}

/// The metrics of one successful run.
#[derive(Clone, Debug, PartialEq)]
pub struct RunMetrics {
    /// Largest growth rate over the bands at the end, per wheel passage.
    pub peak_growth_per_pass: f64,
    /// Its band's nominal wavelength, m.
    pub peak_growth_band_m: f64,
    /// Largest growth rate over the corrugation bands
    /// ([`CORRUGATION_RANGE_M`](crate::physics::bands::CORRUGATION_RANGE_M)), per wheel passage.
    pub peak_corrugation_growth_per_pass: f64,
    /// Growth rate in the band of each train's undamped pinned–pinned wavelength, per passage.
    pub pp_band_growth_per_pass: Vec<Option<f64>>,
    /// Largest (final level − ISO 3095 limit) over the bands, dB.
    pub final_exceedance_db: f64,
    /// Passages until a band first reaches the limit.
    pub passes_to_limit: Option<f64>,
    /// Whether [`RunMetrics::passes_to_limit`] is extrapolated at the last growth rates.
    pub passes_to_limit_extrapolated: bool,
    /// Leading-wheel force level in each train's undamped pinned–pinned band, dB re 1 N.
    pub pp_band_force_db: Vec<Option<f64>>,
    /// The rolling noise (track component) of the initial roughness, the day the track is
    /// fitted (`None`: the point has no noise transfer).
    pub noise_at_fitting: Option<NoiseLevels>,
    /// The rolling noise of the roughness after the last stored iteration.
    pub noise_after: Option<NoiseLevels>,
    /// Wheel passages until the followed noise level (the day's level where the traffic gives
    /// trains per day) first rises 3 dB above its value at fitting, interpolated in dB between
    /// iterations, not extrapolated ([`passes_to_rise`]; `None`: not reached in the run).
    pub passes_to_noise_plus_3_db: Option<f64>,
}

/// The rise of the noise the study metrics follow, dB.
pub const NOISE_RISE_DB: f64 = 3.0;

/// The noise metrics of a run with initial levels `initial_db` and `iterations` on a track
/// whose noise transfer is `transfer`: at fitting, after the last iteration, and the passages
/// until the followed level rises by [`NOISE_RISE_DB`].
fn noise_metrics(
    transfer: &TrafficTransfer,
    initial_db: &[f64],
    iterations: &[IterationLevels],
) -> (Option<NoiseLevels>, Option<NoiseLevels>, Option<f64>) {
    let Ok(at_fitting) = transfer.levels(initial_db) else {
        return (None, None, None);
    };
    let mut levels = vec![(0.0, at_fitting.followed_dba())];
    let mut after = None;
    for it in iterations {
        let Ok(l) = transfer.levels(&it.roughness_db) else {
            return (Some(at_fitting), None, None);
        };
        levels.push((it.cumulative_passes, l.followed_dba()));
        after = Some(l);
    }
    let rise = passes_to_rise(&levels, NOISE_RISE_DB);
    (Some(at_fitting), after, rise)
}

impl RunOutcome {
    /// The metrics of this run on a track with `facts`; `None` if it did not succeed or
    /// stored nothing.
    pub fn metrics(&self, facts: &TrackFacts) -> Option<RunMetrics> {
        if self.problem.is_some() {
            return None;
        }
        let last = self.iterations.last()?;
        let g = &last.growth_per_pass;
        let (peak_band, peak) = peak(g);
        let corr = corrugation_peak(g);
        let pp_bands: Vec<Option<usize>> = facts
            .trains
            .iter()
            .map(|(_, v)| {
                facts
                    .undamped_pinned_pinned_hz
                    .and_then(|f| band_index_of_wavelength(v / f))
            })
            .collect();
        let final_exceedance_db = last
            .roughness_db
            .iter()
            .zip(&ISO3095_LIMIT_DB)
            .map(|(l, lim)| l - lim)
            .fold(f64::NEG_INFINITY, f64::max);
        let (passes, extrapolated) = passes_to_limit(&self.initial_db, &self.iterations);
        let (noise_at_fitting, noise_after, passes_to_noise_plus_3_db) =
            match facts.noise.as_deref() {
                Some(t) => noise_metrics(t, &self.initial_db, &self.iterations),
                None => (None, None, None),
            };
        Some(RunMetrics {
            peak_growth_per_pass: peak,
            peak_growth_band_m: nominal_centres_m()[peak_band],
            peak_corrugation_growth_per_pass: corr,
            pp_band_growth_per_pass: pp_bands
                .iter()
                .map(|b| b.and_then(|b| g.get(b).copied()))
                .collect(),
            final_exceedance_db,
            passes_to_limit: passes,
            passes_to_limit_extrapolated: extrapolated,
            pp_band_force_db: pp_bands
                .iter()
                .enumerate()
                .map(|(t, b)| {
                    b.and_then(|b| self.force_leading_db.get(t).and_then(|f| f.get(b).copied()))
                })
                .collect(),
            noise_at_fitting,
            noise_after,
            passes_to_noise_plus_3_db,
        })
    }
}

/// Which way a metric is better.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize)]
#[serde(rename_all = "snake_case")]
pub enum Better {
    /// Smaller is better (growth, exceedance, force).
    Lower,
    /// Larger is better (passages to the limit, decay rate).
    Higher,
}

/// How a metric's values over the seeds are summarised and compared (from the flags of its
/// [`Metric`]); serialised as the fourth element of a [`Column`].
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize)]
#[serde(rename_all = "snake_case")]
pub enum Kind {
    /// Varies with the seed: mean and spread over the seeds, compared with other points seed
    /// by seed ([`Paired`](super::paired::Paired)).
    Seeded,
    /// The same for every seed (a fact of the point's track, e.g. its decay rate): the value
    /// and its exact difference, no interval and no call.
    Deterministic,
    /// A band, by its nominal wavelength: the band most seeds have
    /// ([`Mode`](crate::engine::stat::Mode)), never averaged, ranked or compared.
    Band,
}

/// How a metric's value is read from the metrics of one run.
#[derive(Clone, Copy, Debug)]
pub enum Extract {
    /// One value per run (its track's facts at hand).
    Run(fn(&RunMetrics, &TrackFacts) -> Option<f64>),
    /// One value per train of the traffic (by train index); the columns are named
    /// `{name}.{train label}`, one per train, in traffic order.
    PerTrain(fn(&RunMetrics, usize) -> Option<f64>),
}

/// One metric of a study's results.
#[derive(Clone, Copy, Debug)]
pub struct Metric {
    /// Column name (the prefix of the per-train columns).
    pub name: &'static str,
    /// Unit of the value.
    pub unit: &'static str,
    /// Which way is better.
    pub better: Better,
    /// How its value is read.
    pub value: Extract,
    /// Whether the column exists only when some point's traffic gives trains per day.
    pub needs_days: bool,
    /// Whether the value is the same for every seed (it does not depend on the roughness):
    /// no paired interval, no significance mark.
    pub deterministic: bool,
    /// Whether the value is a band (its nominal wavelength, m): summarised by the band most
    /// seeds have, not averaged.
    pub band: bool,
    /// Whether a run's value may be extrapolated (passages and days to the limit, when no
    /// band has reached it in the stored iterations): every output counts and marks them.
    pub extrapolates: bool,
}

impl Metric {
    /// How its values are summarised and compared.
    pub const fn kind(&self) -> Kind {
        if self.band {
            Kind::Band
        } else if self.deterministic {
            Kind::Deterministic
        } else {
            Kind::Seeded
        }
    }
}

const fn run(
    name: &'static str,
    unit: &'static str,
    better: Better,
    value: fn(&RunMetrics, &TrackFacts) -> Option<f64>,
) -> Metric {
    Metric {
        name,
        unit,
        better,
        value: Extract::Run(value),
        needs_days: false,
        deterministic: false,
        band: false,
        extrapolates: false,
    }
}

const fn per_train(
    name: &'static str,
    unit: &'static str,
    better: Better,
    value: fn(&RunMetrics, usize) -> Option<f64>,
) -> Metric {
    Metric {
        name,
        unit,
        better,
        value: Extract::PerTrain(value),
        needs_days: false,
        deterministic: false,
        band: false,
        extrapolates: false,
    }
}

/// Unit of a growth rate.
const PER_PASS: &str = "1/wheel passage";

/// Unit of the noise levels.
const DBA: &str = "dB(A)";

fn passby(n: Option<&NoiseLevels>, t: usize) -> Option<f64> {
    n.and_then(|n| n.passby_dba.get(t).copied())
}

/// The metrics of a study, in column order: the one table every output of the results reads.
pub const METRICS: [Metric; 14] = [
    run("peak_growth_per_pass", PER_PASS, Better::Lower, |m, _| {
        Some(m.peak_growth_per_pass)
    }),
    Metric {
        band: true,
        ..run("peak_growth_band_m", "m", Better::Lower, |m, _| {
            Some(m.peak_growth_band_m)
        })
    },
    run(
        "peak_corrugation_growth_per_pass",
        PER_PASS,
        Better::Lower,
        |m, _| Some(m.peak_corrugation_growth_per_pass),
    ),
    per_train(
        "pp_band_growth_per_pass",
        PER_PASS,
        Better::Lower,
        |m, t| m.pp_band_growth_per_pass.get(t).copied().flatten(),
    ),
    run("final_exceedance_db", "dB", Better::Lower, |m, _| {
        Some(m.final_exceedance_db)
    }),
    Metric {
        extrapolates: true,
        ..run(
            "passes_to_limit",
            "wheel passages",
            Better::Higher,
            |m, _| m.passes_to_limit,
        )
    },
    Metric {
        needs_days: true,
        extrapolates: true,
        ..run("days_to_limit", "days", Better::Higher, |m, f| {
            days(m.passes_to_limit, f.wheel_passages_per_day)
        })
    },
    per_train("pp_band_force_db", "dB re 1 N", Better::Lower, |m, t| {
        m.pp_band_force_db.get(t).copied().flatten()
    }),
    Metric {
        deterministic: true,
        ..run(
            "decay_rate_500_2000_db_per_m",
            "dB/m",
            Better::Higher,
            |_, f| f.decay_rate_500_2000_db_per_m,
        )
    },
    per_train("noise_passby_at_fitting_dba", DBA, Better::Lower, |m, t| {
        passby(m.noise_at_fitting.as_ref(), t)
    }),
    per_train("noise_passby_after_dba", DBA, Better::Lower, |m, t| {
        passby(m.noise_after.as_ref(), t)
    }),
    Metric {
        needs_days: true,
        ..run("noise_day_at_fitting_dba", DBA, Better::Lower, |m, _| {
            m.noise_at_fitting.as_ref().and_then(|n| n.day_level_dba)
        })
    },
    Metric {
        needs_days: true,
        ..run("noise_day_after_dba", DBA, Better::Lower, |m, _| {
            m.noise_after.as_ref().and_then(|n| n.day_level_dba)
        })
    },
    Metric {
        needs_days: true,
        ..run("days_to_noise_plus_3_db", "days", Better::Higher, |m, f| {
            days(m.passes_to_noise_plus_3_db, f.wheel_passages_per_day)
        })
    },
];

/// One column of a study's results: a metric of [`METRICS`], for one train when the metric
/// is per train. Serialised as `[name, unit, better, kind]`.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct Column {
    /// Column name (`pp_band_force_db.freight`, …).
    pub name: String,
    /// Unit of the values.
    pub unit: &'static str,
    /// Which way is better.
    pub better: Better,
    /// Position of the metric in [`METRICS`].
    metric: usize,
    /// The train of a per-train metric.
    train: Option<usize>,
}

impl Column {
    /// The metric of this column.
    pub fn metric(&self) -> &'static Metric {
        &METRICS[self.metric]
    }

    /// How its values are summarised and compared.
    pub fn kind(&self) -> Kind {
        self.metric().kind()
    }

    /// Whether a run's value may be extrapolated ([`Metric::extrapolates`]).
    pub fn extrapolates(&self) -> bool {
        self.metric().extrapolates
    }

    /// This column's value for one run with metrics `m` on a track with `facts`.
    pub fn value(&self, m: &RunMetrics, facts: &TrackFacts) -> Option<f64> {
        match (self.metric().value, self.train) {
            (Extract::Run(f), _) => f(m, facts),
            (Extract::PerTrain(f), Some(t)) => f(m, t),
            (Extract::PerTrain(_), None) => None,
        }
    }
}

impl Serialize for Column {
    fn serialize<S: serde::Serializer>(&self, s: S) -> Result<S::Ok, S::Error> {
        let mut t = s.serialize_tuple(4)?;
        t.serialize_element(&self.name)?;
        t.serialize_element(self.unit)?;
        t.serialize_element(&self.better)?;
        t.serialize_element(&self.kind())?;
        t.end()
    }
}

/// The columns of a study's results in order: [`METRICS`] with the per-train metrics once per
/// train of `trains` (labels, speeds m/s), and `days_to_limit` only `with_days` (when some
/// point's traffic gives trains per day).
pub fn columns(trains: &[(String, f64)], with_days: bool) -> Vec<Column> {
    let mut out = Vec::new();
    for (i, m) in METRICS.iter().enumerate() {
        if m.needs_days && !with_days {
            continue;
        }
        let column = |name: String, train| Column {
            name,
            unit: m.unit,
            better: m.better,
            metric: i,
            train,
        };
        match m.value {
            Extract::Run(_) => out.push(column(m.name.to_string(), None)),
            Extract::PerTrain(_) => {
                for (t, (label, _)) in trains.iter().enumerate() {
                    out.push(column(format!("{}.{label}", m.name), Some(t)));
                }
            }
        }
    }
    out
}
