//! Vertical track decay rate per one-third-octave band, by the summation formula of EN 15461.
//!
//! A unit harmonic force acts on the rail at mid-span (x₀, the bay nearest the middle of the
//! track); the transfer receptances A(xₙ) to every rail node xₙ come from one factorisation per
//! frequency of the exact FE dynamic stiffness ([`DirectSolver`]). Per band,
//!
//! ```text
//! DR = 10·log10(e) / Σₙ ( ⟨|A(xₙ)|²⟩ / ⟨|A(x₀)|²⟩ ) Δxₙ      dB/m
//! ```
//!
//! which is exact for a response decaying as |A(x)|² ∝ e^{−αx} (then Σ → 1/α and DR = 10·log10(e)·α,
//! the level drop per metre).
//!
//! * **Positions.** Every rail node from x₀ outward, on **both** sides, up to the distance D of
//!   the nearer clamped end (so both sides sum the same distances); Δxₙ are the trapezoid
//!   weights of the node spacing (half a spacing at x₀ and at D). The two one-sided sums are
//!   averaged, which cancels the half-bay asymmetry of a mid-span force on a rail of whole bays.
//!   The sum runs to the clamped end: the wave reflected there adds about as much as the tail
//!   beyond the end would have (both ∝ e^{−αD}), and the length-convergence test in
//!   `tests/physics/decay.rs` shows the default track (`docs/decay.md`) is long enough.
//! * **Band average.** ⟨·⟩ is the band energy, ∫|A|² df over the band, evaluated at
//!   [`DecayParams::frequencies_per_band`] frequencies: the midpoints of equal sub-intervals in
//!   log f, each weighted by its width df (∝ f). Numerator and denominator are averaged
//!   separately before the ratio is taken, as a measurement with one-third-octave band levels
//!   does. The bands are [`FrequencyBand`]s of `physics::bands`, the one home of the
//!   one-third-octave convention (base-10 edges f_c·10^{±1/20}, exact centres 10^{n/10} Hz).
//! * **Rail damping.** The FE model's viscous β K_r (loss factor growing with frequency, needed
//!   by the time domain) or a constant hysteretic loss factor ([`RailDamping`]); the result
//!   records which.

use faer::Mat;
use faer::c64;
use serde::{Deserialize, Serialize};

use super::bands::FrequencyBand;
use super::interrupt::Interrupt;
use super::receptance::{DirectSolver, RailDamping, ReceptanceError};
use super::track::TrackModel;

/// 10·log10(e): the level drop in dB of |A|² ∝ e^{−αx} over 1/α.
pub const TEN_LOG10_E: f64 = 4.342_944_819_032_518;

/// Controls of a decay-rate computation.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct DecayParams {
    /// Nominal centre of the lowest band, Hz (default 100; one of 100, 125, …, 5000).
    pub from_band_hz: f64,
    /// Nominal centre of the highest band, Hz (default 5000).
    pub to_band_hz: f64,
    /// Frequencies per band (1 to 64). Default 9 (**choice**, measured in `tests/physics/decay.rs`:
    /// 27 instead changes no band of the canonical tracks by more than the stated tolerance).
    pub frequencies_per_band: usize,
    /// How the rail's own damping is modelled (default the constant η = 0.02,
    /// [`RailDamping::default`]).
    pub rail_damping: RailDamping,
    /// Where the response is summed: every rail node (default) or the EN 15461 grid.
    pub positions: Positions,
}

impl Default for DecayParams {
    fn default() -> Self {
        Self {
            from_band_hz: 100.0,
            to_band_hz: 5000.0,
            frequencies_per_band: 9,
            rail_damping: RailDamping::default(),
            positions: Positions::Dense,
        }
    }
}

/// The response positions of the summation.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum Positions {
    /// Every rail node from the excitation out to the nearer clamped end, trapezoid weights
    /// ([`summation_decay_rate`]): the model's own, converged answer.
    #[default]
    Dense,
    /// The 29 positions of EN 15461 (Figure 2), [`EN15461_POSITIONS_BAYS`] sleeper bays from
    /// the excitation at mid-span, with the standard's weights ([`en15461_decay_rate`]): what a
    /// measurement to the standard would give on this track. Positions beyond the summed
    /// distance of the track (the 66-bay one on tracks shorter than 134 bays) are left out
    /// and the count used is reported.
    En15461,
}

impl Positions {
    /// The name in the JSON.
    pub fn name(self) -> &'static str {
        match self {
            Positions::Dense => "dense",
            Positions::En15461 => "en15461",
        }
    }
}

/// EN 15461 (6.7, Figure 2): the measurement positions in sleeper bays from the response
/// point at mid-span — every quarter bay to 2.5, every half bay to 4, every bay to 8, then
/// 10, 12, 16, 20, 24, 30, 36, 42, 48, 54 and 66 bays. (By reciprocity a force at mid-span
/// and responses at these positions give the same transfer functions as the standard's
/// hammer at the positions and accelerometer at mid-span.)
pub const EN15461_POSITIONS_BAYS: [f64; 29] = [
    0.0, 0.25, 0.5, 0.75, 1.0, 1.25, 1.5, 1.75, 2.0, 2.25, 2.5, 3.0, 3.5, 4.0, 5.0, 6.0, 7.0, 8.0,
    10.0, 12.0, 16.0, 20.0, 24.0, 30.0, 36.0, 42.0, 48.0, 54.0, 66.0,
];

/// EN 15461 summation with the standard's weights (Annex A.2): DR = 10·log10(e) / Σ rₙ Δxₙ,
/// each position standing for the rail from halfway to the one before to halfway to the one
/// after, the first from 0 and the last symmetrical about itself (Δx = its distance from the
/// one before). Non-finite with fewer than two positions.
pub fn en15461_decay_rate(distance_m: &[f64], ratio: &[f64]) -> f64 {
    let n = distance_m.len().min(ratio.len());
    if n < 2 {
        return f64::NAN;
    }
    let mut sum = 0.0;
    for i in 0..n {
        let lower = if i == 0 {
            0.0
        } else {
            0.5 * (distance_m[i] + distance_m[i - 1])
        };
        let upper = if i + 1 == n {
            distance_m[i] + 0.5 * (distance_m[i] - distance_m[i - 1])
        } else {
            0.5 * (distance_m[i] + distance_m[i + 1])
        };
        sum += ratio[i] * (upper - lower);
    }
    TEN_LOG10_E / sum
}

/// Why a decay rate could not be computed.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum DecayError {
    /// A control is out of range.
    #[error("{field} = {value} is out of range: {allowed}")]
    OutOfRange {
        /// Field name.
        field: &'static str,
        /// Value given.
        value: f64,
        /// Allowed range.
        allowed: &'static str,
    },
    /// The EN 15461 quarter-bay positions need rail nodes every quarter bay.
    #[error(
        "the EN 15461 positions need a multiple of 4 elements per bay (got {elements_per_bay})"
    )]
    PositionsOffGrid {
        /// The track's elements per bay.
        elements_per_bay: usize,
    },
    /// The track has too few free rail nodes on one side of the excitation.
    #[error("the track is too short for a decay rate ({nodes} rail nodes on each side)")]
    TooShort {
        /// Nodes found on each side.
        nodes: usize,
    },
    /// A frequency response failed.
    #[error(transparent)]
    Receptance(#[from] ReceptanceError),
    /// The caller's [`Interrupt`] was set before the last band was done.
    #[error("interrupted")]
    Interrupted,
}

/// Decay rates of one track, per band.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct DecayRate {
    /// Nominal band centres, Hz.
    pub band_centre_hz: Vec<f64>,
    /// Decay rate per band, dB/m.
    pub decay_rate_db_per_m: Vec<f64>,
    /// Rail damping model used.
    pub rail_damping: RailDamping,
    /// Frequencies per band.
    pub frequencies_per_band: usize,
    /// Excitation position x₀ (mid-span), m.
    pub excitation_x_m: f64,
    /// Distance summed on each side of x₀, m.
    pub summed_distance_m: f64,
    /// Rail length of the track, m.
    pub track_length_m: f64,
    /// Where the response was summed.
    #[serde(default)]
    pub positions: Positions,
    /// Positions summed on each side of x₀ (the excitation's included).
    #[serde(default)]
    pub positions_used: usize,
}

impl DecayRate {
    /// The band decay rates with nominal centres from `from_hz` to `to_hz` inclusive, dB/m.
    fn rates_between(&self, from_hz: f64, to_hz: f64) -> Vec<f64> {
        self.band_centre_hz
            .iter()
            .zip(&self.decay_rate_db_per_m)
            .filter(|(c, _)| **c >= from_hz * 0.99 && **c <= to_hz * 1.01)
            .map(|(_, d)| *d)
            .collect()
    }

    /// Arithmetic mean of the band decay rates with nominal centres from `from_hz` to `to_hz`
    /// inclusive, dB/m (`None` if no band is in the range).
    fn mean_db_per_m(&self, from_hz: f64, to_hz: f64) -> Option<f64> {
        let v = self.rates_between(from_hz, to_hz);
        (!v.is_empty()).then(|| v.iter().sum::<f64>() / v.len() as f64)
    }

    /// railwear's single-figure decay rate, the one every decision uses (the study metric
    /// `decay_rate_500_2000_db_per_m`, the optimiser's decay floors, the choice of the
    /// two-frequency pair, the report's claim 26): the **arithmetic** mean over the 500–2000 Hz
    /// bands, dB/m. Why arithmetic (docs/decay.md, "Two means"): it is a property of the track
    /// alone, as the band rates are (EN 15461 reports them per band, the TSI sets a minimum per
    /// band), and it is linear in every band's rate, so a gain in any band counts in proportion.
    /// The harmonic mean ([`Self::harmonic_mean_500_2000_db_per_m`]) is the band-averaged
    /// radiating length only under an equal vibration power in every band — a noise spectrum
    /// railwear does not compute — so it is reported beside this one, as the warning that one
    /// slowly decaying band limits the noise benefit, and decides nothing.
    pub fn mean_500_2000_db_per_m(&self) -> Option<f64> {
        self.mean_db_per_m(500.0, 2000.0)
    }

    /// Harmonic mean of the band decay rates with nominal centres from `from_hz` to `to_hz`
    /// inclusive, dB/m: 1 / mean(1/DR). `None` if no band is in the range or a rate there is
    /// not positive.
    fn harmonic_mean_db_per_m(&self, from_hz: f64, to_hz: f64) -> Option<f64> {
        let v = self.rates_between(from_hz, to_hz);
        if v.is_empty() || v.iter().any(|d| !(d.is_finite() && *d > 0.0)) {
            return None;
        }
        Some(v.len() as f64 / v.iter().map(|d| 1.0 / d).sum::<f64>())
    }

    /// The harmonic mean over the 500–2000 Hz bands, dB/m, reported beside the arithmetic
    /// [`Self::mean_500_2000_db_per_m`] and used for no decision: the rail's radiated power at a
    /// given excitation is proportional to its effective radiating length,
    /// ∫|A(x)|²/|A(x₀)|² dx = 2·10·log10(e)/DR over both sides (docs/decay.md), so *if every band
    /// carried the same vibration power* the power averaged over the bands would follow the mean
    /// of 1/DR. Never above the arithmetic mean; a single slowly decaying band pulls it down.
    pub fn harmonic_mean_500_2000_db_per_m(&self) -> Option<f64> {
        self.harmonic_mean_db_per_m(500.0, 2000.0)
    }
}

/// Cut-on of the Timoshenko beam's second branch (the rail's shear / rotation wave),
/// ω_c = √(κ G A / (ρ I)), Hz, with G = E / (2(1 + ν)). Above it the beam carries a second
/// propagating vertical wave; the real rail also deforms in its cross-section (foot flapping)
/// near there, which a beam model lacks, so decay rates above the lower of the two are outside
/// the model's validity. For the canonical UIC60 rail ≈ 5.1 kHz.
pub fn timoshenko_cut_on_hz(rail: &crate::physics::track::RailParams) -> f64 {
    let g = rail.youngs_modulus_pa / (2.0 * (1.0 + rail.poisson));
    (rail.shear_coefficient * g * rail.area_m2 / (rail.density_kg_m3 * rail.second_moment_m4))
        .sqrt()
        / (2.0 * std::f64::consts::PI)
}

/// The decay rate at the excitation from the decay rates of its two sides, dB/m: the mean of
/// the two sides' radiating lengths 10·log10(e)/Δ (the energy integral ∫|A|²/|A₀|² dx of each
/// side), turned back into a rate: Δ = 10·log10(e) / (½ (10·log10(e)/Δ_right +
/// 10·log10(e)/Δ_left)) — the harmonic mean of the two sides.
pub fn two_sided_decay_rate(right_db_per_m: f64, left_db_per_m: f64) -> f64 {
    let sum = TEN_LOG10_E / right_db_per_m + TEN_LOG10_E / left_db_per_m;
    TEN_LOG10_E / (0.5 * sum)
}

/// EN 15461 summation: DR = 10·log10(e) / Σₙ rₙ Δxₙ (dB/m) for mean-square transfer ratios
/// `ratio[n]` = ⟨|A(xₙ)|²⟩/⟨|A(x₀)|²⟩ at distances `distance_m[n]` from the excitation
/// (ascending, `distance_m[0]` = 0), with trapezoid weights Δxₙ. Non-finite if fewer than two
/// positions are given or the ratios are not finite.
pub fn summation_decay_rate(distance_m: &[f64], ratio: &[f64]) -> f64 {
    let n = distance_m.len().min(ratio.len());
    if n < 2 {
        return f64::NAN;
    }
    let mut sum = 0.0;
    for i in 0..n {
        let left = if i == 0 {
            0.0
        } else {
            distance_m[i] - distance_m[i - 1]
        };
        let right = if i + 1 == n {
            0.0
        } else {
            distance_m[i + 1] - distance_m[i]
        };
        sum += ratio[i] * 0.5 * (left + right);
    }
    TEN_LOG10_E / sum
}

/// The bands from `from_band_hz` to `to_band_hz` (nominal), checked.
pub fn bands_between(from_band_hz: f64, to_band_hz: f64) -> Result<Vec<FrequencyBand>, DecayError> {
    let allowed = "a nominal one-third-octave centre from 100 to 5000 Hz";
    let from = FrequencyBand::from_nominal(from_band_hz).ok_or(DecayError::OutOfRange {
        field: "from_band_hz",
        value: from_band_hz,
        allowed,
    })?;
    let to = FrequencyBand::from_nominal(to_band_hz).ok_or(DecayError::OutOfRange {
        field: "to_band_hz",
        value: to_band_hz,
        allowed,
    })?;
    if to.n < from.n {
        return Err(DecayError::OutOfRange {
            field: "to_band_hz",
            value: to_band_hz,
            allowed: "≥ from_band_hz",
        });
    }
    Ok((from.n..=to.n).filter_map(FrequencyBand::new).collect())
}

/// How many quadrature frequencies a band may be averaged over ([`FrequencyBand::quadrature`]).
pub const FREQUENCIES_PER_BAND_RANGE: std::ops::RangeInclusive<usize> = 1..=64;

impl DecayParams {
    /// Checks the controls and returns the bands.
    pub fn validate(&self) -> Result<Vec<FrequencyBand>, DecayError> {
        if !FREQUENCIES_PER_BAND_RANGE.contains(&self.frequencies_per_band) {
            return Err(DecayError::OutOfRange {
                field: "frequencies_per_band",
                value: self.frequencies_per_band as f64,
                allowed: "1 to 64",
            });
        }
        if let RailDamping::Hysteretic { loss_factor } = self.rail_damping
            && !super::receptance::is_loss_factor(loss_factor)
        {
            return Err(DecayError::OutOfRange {
                field: "rail_damping.loss_factor",
                value: loss_factor,
                allowed: "0 to 1",
            });
        }
        bands_between(self.from_band_hz, self.to_band_hz)
    }
}

/// The positions of the summation on a track: the excitation node (mid-span of the bay
/// nearest the middle) and, for each side, the rail nodes outward from it up to the common
/// distance D. Returns (excitation node, right-side nodes, left-side nodes), each side starting
/// with the excitation node.
pub fn summation_nodes(model: &TrackModel) -> (usize, Vec<usize>, Vec<usize>) {
    let p = &model.params;
    let epb = p.elements_per_bay;
    let last = model.rail_nodes() - 1;
    let x0 = (p.bays / 2) * epb + epb / 2;
    let reach = (last - x0).min(x0);
    let right = (x0..=x0 + reach).collect();
    let left = (x0 - reach..=x0).rev().collect();
    (x0, right, left)
}

/// Decay rate per band of `model` (excitation at mid-span, see the module docs).
pub fn decay_rate(model: &TrackModel, params: &DecayParams) -> Result<DecayRate, DecayError> {
    decay_rate_until(model, params, &Interrupt::new(), MAX_DECAY_THREADS)
}

/// Most threads a decay rate spreads its bands over.
pub const MAX_DECAY_THREADS: usize = 4;

/// [`decay_rate`] on at most `max_threads` threads (1 to [`MAX_DECAY_THREADS`], never more
/// than the machine's cores), stopping with [`DecayError::Interrupted`] at the first frequency
/// after `interrupt` is set (one frequency solve, a few ms, is the longest it runs on). The
/// result is bit-identical for every thread count.
pub fn decay_rate_until(
    model: &TrackModel,
    params: &DecayParams,
    interrupt: &Interrupt,
    max_threads: usize,
) -> Result<DecayRate, DecayError> {
    let bands = params.validate()?;
    let (x0, right, left) = summation_nodes(model);
    if right.len() < 3 {
        return Err(DecayError::TooShort { nodes: right.len() });
    }
    let solver = DirectSolver::with_rail_damping(model, params.rail_damping)?;
    let force = model.rail_w[x0].ok_or(ReceptanceError::NotOnRail {
        x_m: model.node_x_m(x0),
    })?;
    let distance: Vec<f64> = right
        .iter()
        .map(|&i| model.node_x_m(i) - model.node_x_m(x0))
        .collect();
    // The positions summed, as indices into each side's node list (0 = the excitation).
    let used: Vec<usize> = match params.positions {
        Positions::Dense => (0..right.len()).collect(),
        Positions::En15461 => {
            let epb = model.params.elements_per_bay as f64;
            EN15461_POSITIONS_BAYS
                .iter()
                .map(|k| k * epb)
                .filter(|k| (k - k.round()).abs() < 1e-9)
                .map(|k| k.round() as usize)
                .filter(|&k| k < right.len())
                .collect()
        }
    };
    if params.positions == Positions::En15461 && !model.params.elements_per_bay.is_multiple_of(4) {
        return Err(DecayError::PositionsOffGrid {
            elements_per_bay: model.params.elements_per_bay,
        });
    }
    let picked = |v: &[f64]| -> Vec<f64> { used.iter().map(|&i| v[i]).collect() };
    let used_distance = picked(&distance);
    let sum_side = |d: &[f64], r: &[f64]| match params.positions {
        Positions::Dense => summation_decay_rate(d, r),
        Positions::En15461 => en15461_decay_rate(d, r),
    };
    let mut rhs = Mat::<c64>::zeros(solver.ndof(), 1);
    rhs[(force, 0)] = c64::new(1.0, 0.0);
    let band_rate = |band: &FrequencyBand| -> Result<f64, DecayError> {
        // Band energy ⟨|A(x)|²⟩ at each node of each side.
        let mut energy_right = vec![0.0; right.len()];
        let mut energy_left = vec![0.0; left.len()];
        for (f, w) in band.quadrature(params.frequencies_per_band) {
            if interrupt.is_set() {
                return Err(DecayError::Interrupted);
            }
            let u = solver.solve(2.0 * std::f64::consts::PI * f, rhs.as_ref())?;
            for (side, energy) in [(&right, &mut energy_right), (&left, &mut energy_left)] {
                for (e, &node) in energy.iter_mut().zip(side.iter()) {
                    // A clamped node does not move.
                    if let Some(d) = model.rail_w[node] {
                        *e += w * u[(d, 0)].norm_sqr();
                    }
                }
            }
        }
        let r: Vec<f64> = energy_right.iter().map(|e| e / energy_right[0]).collect();
        let l: Vec<f64> = energy_left.iter().map(|e| e / energy_left[0]).collect();
        Ok(two_sided_decay_rate(
            sum_side(&used_distance, &picked(&r)),
            sum_side(&used_distance, &picked(&l)),
        ))
    };
    // The bands are independent: spread them over up to 4 threads (the crate's work queue).
    // Each band is computed by the same arithmetic whatever the thread count, so the result is
    // bit-identical.
    let threads = std::thread::available_parallelism()
        .map_or(1, |n| n.get())
        .clamp(1, max_threads.clamp(1, MAX_DECAY_THREADS))
        .min(bands.len());
    let done = super::parallel::map_indexed(bands.len(), threads, |i| band_rate(&bands[i]));
    let rates = done.into_iter().collect::<Result<Vec<f64>, DecayError>>()?;
    Ok(DecayRate {
        band_centre_hz: bands.iter().map(|b| b.nominal_hz).collect(),
        decay_rate_db_per_m: rates,
        rail_damping: params.rail_damping,
        frequencies_per_band: params.frequencies_per_band,
        excitation_x_m: model.node_x_m(x0),
        summed_distance_m: used_distance.last().copied().unwrap_or(0.0),
        track_length_m: model.params.rail_length_m(),
        positions: params.positions,
        positions_used: used.len(),
    })
}
