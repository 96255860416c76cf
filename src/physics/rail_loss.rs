//! The rail's own material loss: which model, its causal time-domain form, and the loss
//! factor a harmonic response actually sees (docs/model.md §1.4).
//!
//! Measured rail loss is close to a constant loss factor η_r over the audio range, i.e. a
//! hysteretic stiffness K_r(1 + iη_r). That form is exact in a frequency-domain solve but not
//! causal, so the time-domain interaction cannot use it. Two causal models are offered:
//!
//! * **stiffness-proportional** viscous damping C_r = β K_r, β = η_r/(2π f_ref): the loss
//!   factor is η_r f/f_ref, 5 η_r at 5 kHz for f_ref = 1 kHz;
//! * **per-mode constant** loss: in the real-mode basis Φ of the track (ΦᵀMΦ = I,
//!   ΦᵀK_qqΦ = Ω²) the rail's damping is
//!
//!   ```text
//!   D̃_r = η_r Ω^(-1/2) (Φᵀ K_r Φ) Ω^(-1/2),   (D̃_r)_mn = η_r (Φᵀ K_r Φ)_mn / √(ω_m ω_n),
//!   ```
//!
//!   a symmetric, positive semi-definite, frequency-independent (hence causal) damping whose
//!   energy loss per cycle at each mode's own frequency is exactly the hysteretic one:
//!   ω_n (D̃_r)_nn = η_r (Φᵀ K_r Φ)_nn. Off a resonance a mode's share is weighted by ω/ω_n;
//!   [`super::loss_factor::harmonic_rail_loss_factor`] measures how far the track's response strays from η_r:
//!   within ±20 % where the response is resonant (from the rail-on-pad resonance up on the
//!   bare track, 1250–5000 Hz on every canonical track), 0.33–0.8 η_r below the pad
//!   resonance, where the response is quasi-static (docs/model.md §1.4 has the table).
//!
//! **Choice** (docs/model.md §1.4): the per-mode form is the constant loss factor of a modal
//! time-domain model at no extra state; a fitted set of relaxation terms would hold η_r off
//! resonance too but add one set of internal states per term to the dense eigenproblem (about
//! 3× its size for three terms) and as many real roots to the moving-load loop.

use faer::{Mat, MatRef};
use serde::{Deserialize, Serialize};

/// How the rail's material loss η_r (`rail.loss_factor`) enters the model.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Default, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum RailLossModel {
    /// A constant loss factor η_r: exact (K_r(1 + iη_r)) in frequency-domain solves, per-mode
    /// viscous damping D̃_r in the modal basis of the time domain (module docs). The default
    /// (**choice**: measured rail loss factors are nearly constant with frequency, and the
    /// paper's rail has one).
    #[default]
    Constant,
    /// Viscous C_r = β K_r with β = η_r/(2π f_ref) (`rail.loss_reference_hz`): a loss factor
    /// η_r f/f_ref that grows in proportion to frequency.
    StiffnessProportional,
}

impl RailLossModel {
    /// Name in JSON.
    pub fn name(self) -> &'static str {
        match self {
            RailLossModel::Constant => "constant",
            RailLossModel::StiffnessProportional => "stiffness_proportional",
        }
    }
}

/// The per-mode rail damping D̃_r = η Ω^(-1/2) K̃_r Ω^(-1/2) of the module docs, in the real-mode
/// coordinates, N s/m per unit modal mass (1/s).
///
/// `kr_modal` is K̃_r = Φᵀ K_r Φ (nm × nm, N/m per unit modal mass, 1/s²), `omega` the modes'
/// angular frequencies ω_n (rad/s, all > 0 for a supported track).
pub fn modal_rail_damping(kr_modal: MatRef<'_, f64>, omega: &[f64], loss_factor: f64) -> Mat<f64> {
    let s: Vec<f64> = omega
        .iter()
        .map(|w| 1.0 / w.max(f64::MIN_POSITIVE).sqrt())
        .collect();
    Mat::from_fn(kr_modal.nrows(), kr_modal.ncols(), |i, j| {
        loss_factor * kr_modal[(i, j)] * s[i] * s[j]
    })
}
