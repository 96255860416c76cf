//! When a rail reaches the ISO 3095 / TSI roughness limit: the wheel passages until the first
//! band reaches it, interpolated between stored iterations or extrapolated at the last growth
//! rates, and — where the traffic gives trains per day — the days until then, the grinding
//! interval a track engineer plans with.

use serde::Serialize;

use crate::physics::bands::{BAND_COUNT, ISO3095_LIMIT_DB, nominal_centres_m};

/// dB per neper of an amplitude ratio, 20/ln 10.
pub const DB_PER_NEPER: f64 = 8.685_889_638_065_037;

/// One stored iteration of a run, as the metrics need it.
#[derive(Clone, Debug, PartialEq)]
pub struct IterationLevels {
    /// Wheel passages after the iteration.
    pub cumulative_passes: f64,
    /// Roughness band levels, dB re 1 µm.
    pub roughness_db: Vec<f64>,
    /// Growth rates since the start, per wheel passage.
    pub growth_per_pass: Vec<f64>,
}

/// Passages until the first band reaches the ISO 3095 limit: linear interpolation of the level
/// (dB) between stored iterations (between 0 passages and the first iteration from the initial
/// levels); if no band has reached it, extrapolated from the last iteration at each band's
/// last growth rate (the level in dB grows as 8.686·γ per passage) and flagged. `None` if no
/// band grows.
pub fn passes_to_limit(initial_db: &[f64], iterations: &[IterationLevels]) -> (Option<f64>, bool) {
    match first_crossing(initial_db, iterations) {
        Some(c) => (Some(c.passes), c.extrapolated),
        None => (None, false),
    }
}

/// The first crossing of the limit by any band ([`passes_to_limit`]).
struct Crossing {
    passes: f64,
    band: usize,
    extrapolated: bool,
}

fn earliest(best: &mut Option<(f64, usize)>, n: f64, band: usize) {
    if best.is_none_or(|(f, _)| n < f) {
        *best = Some((n, band));
    }
}

fn first_crossing(initial_db: &[f64], iterations: &[IterationLevels]) -> Option<Crossing> {
    let limit = &ISO3095_LIMIT_DB;
    let found = |(passes, band): (f64, usize), extrapolated| Crossing {
        passes,
        band,
        extrapolated,
    };
    if let Some(b) = (0..BAND_COUNT.min(initial_db.len())).find(|b| initial_db[*b] >= limit[*b]) {
        return Some(found((0.0, b), false));
    }
    let mut prev_passes = 0.0;
    let mut prev = initial_db;
    for it in iterations {
        let mut first = None;
        for b in 0..BAND_COUNT.min(it.roughness_db.len()).min(prev.len()) {
            let (l0, l1, lim) = (prev[b], it.roughness_db[b], limit[b]);
            if l1 >= lim && l1 > l0 {
                let t = (lim - l0) / (l1 - l0);
                earliest(
                    &mut first,
                    prev_passes + t * (it.cumulative_passes - prev_passes),
                    b,
                );
            }
        }
        if let Some(f) = first {
            return Some(found(f, false));
        }
        prev_passes = it.cumulative_passes;
        prev = &it.roughness_db;
    }
    let last = iterations.last()?;
    let mut best = None;
    for (b, ((lim, level), gamma)) in limit
        .iter()
        .zip(&last.roughness_db)
        .zip(&last.growth_per_pass)
        .enumerate()
    {
        let g = gamma * DB_PER_NEPER;
        if g > 0.0 && g.is_finite() {
            earliest(&mut best, last.cumulative_passes + (lim - level) / g, b);
        }
    }
    best.map(|f| found(f, true))
}

/// The limit crossing of one run: passages, days and the band that gets there first.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct LimitCrossing {
    /// Wheel passages until a band first reaches the limit (`None`: no band grows).
    pub passes_to_limit: Option<f64>,
    /// Whether the passages are extrapolated at the last growth rates (no band has reached
    /// the limit in the stored iterations).
    pub extrapolated: bool,
    /// Wheel passages per day of the traffic, when known.
    pub wheel_passages_per_day: Option<f64>,
    /// Days until the limit: passages ÷ wheel passages per day.
    pub days_to_limit: Option<f64>,
    /// Nominal wavelength of the band that reaches the limit first, m.
    pub band_m: Option<f64>,
}

/// The limit crossing of a run from its initial levels and stored iterations
/// ([`passes_to_limit`]), in days where `wheel_passages_per_day` is known.
pub fn crossing(
    initial_db: &[f64],
    iterations: &[IterationLevels],
    wheel_passages_per_day: Option<f64>,
) -> LimitCrossing {
    let c = first_crossing(initial_db, iterations);
    let passes = c.as_ref().map(|c| c.passes);
    LimitCrossing {
        passes_to_limit: passes,
        extrapolated: c.as_ref().is_some_and(|c| c.extrapolated),
        wheel_passages_per_day,
        days_to_limit: days(passes, wheel_passages_per_day),
        band_m: c.map(|c| nominal_centres_m()[c.band]),
    }
}

/// Days for `passes` wheel passages at `per_day` a day (`None` unless both are known and the
/// rate is positive).
pub fn days(passes: Option<f64>, per_day: Option<f64>) -> Option<f64> {
    match (passes, per_day) {
        (Some(n), Some(d)) if d > 0.0 => Some(n / d),
        _ => None,
    }
}
