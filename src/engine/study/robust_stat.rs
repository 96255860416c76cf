//! Weighted statistics over a design's conditions (docs/studies.md, "Robust designs"): the
//! robust value of one seed (the chosen [`Statistic`] of that seed's values over the
//! conditions) and the spread of the conditions.

use serde::Serialize;

use super::metrics::Better;
use super::robust::Statistic;

/// The weighted p-quantile of `values` (value, weight ≥ 0): the smallest value whose
/// cumulative weight, over the total, reaches p (the inverse of the weighted empirical
/// distribution, without interpolation: every answer is a value some condition gave). Values
/// of equal size are ordered by their input order, so the answer is deterministic. `None` for
/// no values, a non-finite value, or no positive weight.
pub fn weighted_quantile(values: &[(f64, f64)], p: f64) -> Option<f64> {
    if values.iter().any(|(v, w)| !v.is_finite() || !w.is_finite()) {
        return None;
    }
    let total: f64 = values.iter().map(|(_, w)| w).sum();
    if total <= 0.0 {
        return None;
    }
    let mut sorted: Vec<(f64, f64)> = values.iter().filter(|(_, w)| *w > 0.0).copied().collect();
    sorted.sort_by(|a, b| a.0.total_cmp(&b.0));
    let mut cumulative = 0.0;
    for (v, w) in &sorted {
        cumulative += w;
        if cumulative / total >= p {
            return Some(*v);
        }
    }
    // Rounding may leave the last cumulative share a hair under p = 1.
    sorted.last().map(|(v, _)| *v)
}

/// The weighted mean of `values` (value, weight ≥ 0); `None` as for [`weighted_quantile`].
pub fn weighted_mean(values: &[(f64, f64)]) -> Option<f64> {
    if values.iter().any(|(v, w)| !v.is_finite() || !w.is_finite()) {
        return None;
    }
    let total: f64 = values.iter().map(|(_, w)| w).sum();
    if total <= 0.0 {
        return None;
    }
    Some(values.iter().map(|(v, w)| v * w).sum::<f64>() / total)
}

impl Statistic {
    /// The statistic of `values` (value, weight) for a metric that is better `better`:
    /// `None` as for [`weighted_quantile`]. The worst ignores the weights but for conditions
    /// of weight 0, which are not part of the site.
    pub fn of(&self, values: &[(f64, f64)], better: Better) -> Option<f64> {
        match *self {
            Statistic::Expected => weighted_mean(values),
            Statistic::Quantile(p) => weighted_quantile(values, p),
            Statistic::Worst => match better {
                Better::Lower => weighted_quantile(values, 1.0),
                Better::Higher => weighted_quantile(values, 0.0),
            },
        }
    }
}

/// The spread of a design's conditions: over each condition's mean over the seeds, in the
/// metric's unit.
#[derive(Clone, Copy, Debug, PartialEq, Serialize)]
pub struct Spread {
    /// The smallest condition mean.
    pub min: f64,
    /// The largest condition mean.
    pub max: f64,
    /// The weighted lower quantile of the condition means (`spread[0]` of the input).
    pub low: f64,
    /// The weighted upper quantile (`spread[1]`).
    pub high: f64,
}

impl Spread {
    /// The spread of `values` (condition mean, weight) at quantiles `q`; `None` if any mean is
    /// missing or none has a positive weight.
    pub fn of(values: &[(f64, f64)], q: [f64; 2]) -> Option<Self> {
        let low = weighted_quantile(values, q[0])?;
        let high = weighted_quantile(values, q[1])?;
        let present = values.iter().filter(|(_, w)| *w > 0.0).map(|(v, _)| *v);
        Some(Self {
            min: present.clone().fold(f64::INFINITY, f64::min),
            max: present.fold(f64::NEG_INFINITY, f64::max),
            low,
            high,
        })
    }
}
