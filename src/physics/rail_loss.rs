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
//!   [`harmonic_rail_loss_factor`] measures how far the track's response strays from η_r:
//!   within ±20 % where the response is resonant (from the rail-on-pad resonance up on the
//!   bare track, 1250–5000 Hz on every canonical track), 0.33–0.8 η_r below the pad
//!   resonance, where the response is quasi-static (docs/model.md §1.4 has the table).
//!
//! **Choice** (docs/model.md §1.4): the per-mode form is the constant loss factor of a modal
//! time-domain model at no extra state; a fitted set of relaxation terms would hold η_r off
//! resonance too but add one set of internal states per term to the dense eigenproblem (about
//! 3× its size for three terms) and as many real roots to the moving-load loop.

use faer::Mat;
use faer::prelude::*;
use serde::{Deserialize, Serialize};

use super::modal::{ModalError, ModalParams, RealModes};
use super::track::TrackModel;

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

/// The rail's loss factor as a harmonic response sees it, per frequency.
#[derive(Clone, Debug, PartialEq)]
pub struct RailLossFactor {
    /// Frequencies, Hz.
    pub frequency_hz: Vec<f64>,
    /// η_eff(f) = ω uᴴ C_r u / uᴴ K_r u of the response u to a unit vertical force, with C_r
    /// the rail's viscous damping of the model (dimensionless).
    pub loss_factor: Vec<f64>,
}

/// Effective rail loss factor of `model`'s causal rail damping under harmonic unit forces at
/// the rail's vertical DOFs `force_dofs`, one at a time (their energies summed: an
/// incoherent, spatially averaged excitation):
///
/// η_eff(ω) = ω Σ_k Re(q_kᴴ D̃_r q_k) / Σ_k Re(q_kᴴ K̃_r q_k),
/// (Ω² − ω² + iω D̃ − Σ_b k_b/(1 + iωτ_b) g_b g_bᵀ) q_k = Φᵀ e_k,
///
/// in the real-mode basis of [`ModalParams::reduction_cutoff_hz`] (D̃ every viscous damping of
/// the model in modal coordinates, the Maxwell branches b exact, g_b = Φᵀ(e_damper − e_rail)).
/// It is the energy the rail's damping dissipates per cycle over 2π times the rail's peak
/// strain energy: for a hysteretic rail η_r at every frequency, for the stiffness-proportional
/// one η_r f/f_ref, for the per-mode form a strain-energy-weighted mean of η_r ω/ω_n over the
/// responding modes.
pub fn harmonic_rail_loss_factor(
    model: &TrackModel,
    params: &ModalParams,
    force_dofs: &[usize],
    frequency_hz: &[f64],
) -> Result<RailLossFactor, ModalError> {
    let modes = RealModes::new(model, params.reduction_cutoff_hz)?;
    let nm = modes.omega.len();
    let kr = modes.project(&model.rail_stiffness.to_dense());
    let cr = modes.rail_damping(model, &kr);
    let c_all = modes.damping(model);
    let g: Vec<Vec<f64>> = model
        .branches
        .iter()
        .map(|b| {
            (0..nm)
                .map(|i| {
                    modes.phi[(b.damper_dof, i)] - b.rail_dof.map_or(0.0, |r| modes.phi[(r, i)])
                })
                .collect()
        })
        .collect();
    let rhs = Mat::<c64>::from_fn(nm, force_dofs.len(), |i, k| {
        c64::new(modes.phi[(force_dofs[k], i)], 0.0)
    });
    let mut loss = Vec::with_capacity(frequency_hz.len());
    for &f in frequency_hz {
        let w = 2.0 * std::f64::consts::PI * f;
        let mut z = Mat::<c64>::from_fn(nm, nm, |i, j| c64::new(0.0, w * c_all[(i, j)]));
        for i in 0..nm {
            z[(i, i)].re += modes.omega[i] * modes.omega[i] - w * w;
        }
        for (b, gb) in model.branches.iter().zip(&g) {
            let tau = b.damping_n_s_per_m / b.stiffness_n_per_m;
            let kb = -b.stiffness_n_per_m / c64::new(1.0, w * tau);
            for i in 0..nm {
                for j in 0..nm {
                    z[(i, j)] += kb * gb[i] * gb[j];
                }
            }
        }
        let q = z.partial_piv_lu().solve(&rhs);
        // Σ_k Re(q_kᴴ A q_k) of a real symmetric A.
        let energy = |a: &Mat<f64>| {
            let mut s = 0.0;
            for k in 0..q.ncols() {
                for j in 0..nm {
                    let mut aq = c64::new(0.0, 0.0);
                    for i in 0..nm {
                        aq += q[(i, k)] * a[(i, j)];
                    }
                    s += (q[(j, k)].conj() * aq).re;
                }
            }
            s
        };
        loss.push(w * energy(&cr) / energy(&kr));
    }
    Ok(RailLossFactor {
        frequency_hz: frequency_hz.to_vec(),
        loss_factor: loss,
    })
}
