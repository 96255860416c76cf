//! Paired comparisons over the seeds (docs/studies.md): every point of a study runs the same
//! roughness seeds (common random numbers), so two points are compared seed by seed — the
//! mean of the per-seed differences with its 95 % Student-t interval — rather than by their
//! spreads. The seed-to-seed variation both points share cancels in the differences, which
//! is most of it.

use serde::{Deserialize, Serialize};

use crate::engine::stat::Stat;
pub use crate::engine::stat::{CONFIDENCE, t_quantile};

/// The paired comparison of one metric at two points, `a − b`, over the seeds both ran.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub struct Paired {
    /// Seeds paired: seeds whose runs succeeded at both points with a finite value.
    pub pairs: usize,
    /// Mean of the per-seed differences, in the metric's unit.
    pub mean: f64,
    /// Sample standard deviation of the differences (n − 1; 0 for one pair), in the
    /// metric's unit.
    pub sd: f64,
    /// The 95 % interval `[low, high]` of the mean difference, in the metric's unit:
    /// mean ± t₀.₉₇₅,ₙ₋₁ · sd / √n over the n pairs (Student t, n − 1 degrees of freedom).
    /// `None` with fewer than two pairs.
    pub interval: Option<[f64; 2]>,
    /// Whether the difference is called: the interval excludes zero (never without an
    /// interval).
    pub called: bool,
}

impl Paired {
    /// The comparison of `a` with `b` seed by seed: `a[i]` and `b[i]` are the values of the
    /// same seed (`None`: the run failed or gave no value); only seeds with finite values at
    /// both points pair. `None` if no seed pairs.
    pub fn of(a: &[Option<f64>], b: &[Option<f64>]) -> Option<Self> {
        let differences: Vec<f64> = a
            .iter()
            .zip(b)
            .filter_map(|(x, y)| match (x, y) {
                (Some(x), Some(y)) if x.is_finite() && y.is_finite() => Some(x - y),
                _ => None,
            })
            .collect();
        Self::of_differences(&differences)
    }

    /// The comparison from the per-seed differences themselves (`None` if there are none or
    /// any is not finite).
    pub fn of_differences(differences: &[f64]) -> Option<Self> {
        let s = Stat::of(differences)?;
        Some(Self {
            pairs: s.n,
            mean: s.mean,
            sd: s.sd,
            interval: s.interval(),
            called: s.called(),
        })
    }
}
