//! Mean and spread of a per-seed quantity — one home for the studies' result cells and the
//! paper report's ensemble verdicts — and the mode of a categorical one (the band most seeds
//! peak in).

use serde::Serialize;
use statrs::distribution::{ContinuousCDF, StudentsT};

/// Growth rates are shown ×10⁶, i.e. in 10⁻⁶ per wheel passage, in every table and report
/// (the charts draw them in the same unit: [`crate::chart::GROWTH_UNIT`]).
pub const GROWTH_DISPLAY_SCALE: f64 = 1e6;

/// Confidence level of every interval railwear reports (paired comparisons, the wear
/// coefficient's fit).
pub const CONFIDENCE: f64 = 0.95;

/// The quantile of the two-sided interval, (1 + [`CONFIDENCE`]) / 2.
const QUANTILE: f64 = 0.975;

/// The Student-t quantile t₀.₉₇₅ with `dof` degrees of freedom (statrs): the half-width of a
/// 95 % interval in standard errors. `None` for no degrees of freedom.
pub fn t_quantile(dof: usize) -> Option<f64> {
    if dof == 0 {
        return None;
    }
    StudentsT::new(0.0, 1.0, dof as f64)
        .ok()
        .map(|t| t.inverse_cdf(QUANTILE))
        .filter(|q| q.is_finite())
}

/// Mean, sample standard deviation (n − 1) and range of some values (each in the unit of the
/// quantity).
///
/// Two constructors, for two kinds of caller:
/// - [`Stat::of`] (studies): `None` for no values or any non-finite value — a result cell
///   without a value.
/// - [`Stat::of_any`] (the paper report): always a `Stat`; for no values `n = 0`, the mean is
///   NaN, the sd 0, `min = +∞` and `max = −∞`; non-finite values propagate into the result.
#[derive(Clone, Copy, Debug, PartialEq, Serialize)]
pub struct Stat {
    /// Number of values.
    pub n: usize,
    /// Mean.
    pub mean: f64,
    /// Sample standard deviation (n − 1; 0 for one value or none).
    pub sd: f64,
    /// Smallest value.
    pub min: f64,
    /// Largest value.
    pub max: f64,
}

impl Stat {
    /// The statistics of `values` (`None` if empty or any is not finite).
    pub fn of(values: &[f64]) -> Option<Self> {
        if values.is_empty() || values.iter().any(|v| !v.is_finite()) {
            return None;
        }
        Some(Self::of_any(values))
    }

    /// The statistics of any `values`, never failing (see [`Stat`] for the empty case).
    pub fn of_any(values: &[f64]) -> Self {
        let n = values.len();
        let mean = values.iter().sum::<f64>() / n.max(1) as f64;
        let sd = if n > 1 {
            (values.iter().map(|v| (v - mean).powi(2)).sum::<f64>() / (n - 1) as f64).sqrt()
        } else {
            0.0
        };
        Self {
            n,
            mean: if n == 0 { f64::NAN } else { mean },
            sd,
            min: values.iter().copied().fold(f64::INFINITY, f64::min),
            max: values.iter().copied().fold(f64::NEG_INFINITY, f64::max),
        }
    }

    /// The 95 % Student-t interval of the mean, `[mean − h, mean + h]` with
    /// h = t₀.₉₇₅,ₙ₋₁ · sd / √n, in the unit of the values; `None` for fewer than two values
    /// or a bound that is not finite.
    pub fn interval(&self) -> Option<[f64; 2]> {
        let t = t_quantile(self.n.saturating_sub(1))?;
        let half = t * self.sd / (self.n as f64).sqrt();
        let i = [self.mean - half, self.mean + half];
        i.iter().all(|v| v.is_finite()).then_some(i)
    }

    /// **The one verdict rule** of railwear, for studies (on the per-seed differences of two
    /// points, [`crate::engine::study::Paired`]) and the paper report's claims alike: a mean —
    /// of a quantity paired by seed — is *called* (resolved, its sign a finding) when its 95 %
    /// interval ([`Stat::interval`]) excludes zero, and is *within scatter* otherwise (never
    /// with fewer than two seeds).
    pub fn called(&self) -> bool {
        self.interval().is_some_and(|[lo, hi]| lo > 0.0 || hi < 0.0)
    }

    /// "mean ± sd (min…max)" with `decimals` decimals, every number multiplied by `scale`;
    /// the mean alone for one value or none.
    pub fn show(&self, scale: f64, decimals: usize) -> String {
        let p = decimals;
        if self.n <= 1 {
            return format!("{:.p$}", self.mean * scale);
        }
        format!(
            "{:.p$} ± {:.p$} ({:.p$}…{:.p$})",
            self.mean * scale,
            self.sd * scale,
            self.min * scale,
            self.max * scale
        )
    }
}

/// The most frequent value of a categorical per-seed quantity (a band, by its nominal
/// wavelength): the value most seeds have, not an average of them.
#[derive(Clone, Copy, Debug, PartialEq, Serialize)]
pub struct Mode {
    /// The value most seeds have, in the unit of the quantity (a band: its nominal wavelength,
    /// m). Ties go to the largest value (for bands: the longest wavelength, the lowest band).
    pub value: f64,
    /// How many seeds have it.
    pub seeds: usize,
    /// How many seeds have a value.
    pub of: usize,
}

impl Mode {
    /// The mode of `values` (`None` if empty or any is not finite). Values are compared
    /// exactly: they are categories (a band's tabulated wavelength), not measurements.
    pub fn of(values: &[f64]) -> Option<Self> {
        if values.is_empty() || values.iter().any(|v| !v.is_finite()) {
            return None;
        }
        let mut best: Option<(f64, usize)> = None;
        for v in values {
            let count = values.iter().filter(|w| *w == v).count();
            let wins = match best {
                None => true,
                Some((b, c)) => count > c || (count == c && *v > b),
            };
            if wins {
                best = Some((*v, count));
            }
        }
        best.map(|(value, seeds)| Self {
            value,
            seeds,
            of: values.len(),
        })
    }
}
