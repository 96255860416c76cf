//! The loss factor the rail's damping shows in a harmonic response of the track: the check
//! of the per-mode constant loss of [`super::rail_loss`] (docs/model.md §1.4).

use faer::Mat;
use faer::prelude::*;

use super::modal::{ModalError, ModalParams, RealModes};
use super::track::TrackModel;

/// The rail's loss factor as a harmonic response sees it, per frequency.
#[derive(Clone, Debug, PartialEq)]
pub struct RailLossFactor {
    /// Frequencies, Hz.
    pub frequency_hz: Vec<f64>,
    /// η_eff(f) = ω uᴴ C_r u / uᴴ K_r u of the response u to a unit vertical force, with C_r
    /// the rail's viscous damping of the model (dimensionless), the energies of every force
    /// DOF summed.
    pub loss_factor: Vec<f64>,
    /// Per frequency, per force DOF (in the order given): (ω Re(qᴴD̃_r q), Re(qᴴK̃_r q)) of
    /// that force's response, W·s per cycle/2π and J per (N)² of force — the terms summed in
    /// [`Self::loss_factor`], so that a subset of the forces is judged without a new solve
    /// ([`Self::loss_factor_of`]).
    pub energies: Vec<Vec<(f64, f64)>>,
}

impl RailLossFactor {
    /// η_eff per frequency of the forces at positions `forces` of the `force_dofs` the
    /// measurement was made with (their energies summed); `None` if a position is out of
    /// range or `forces` is empty.
    pub fn loss_factor_of(&self, forces: &[usize]) -> Option<Vec<f64>> {
        if forces.is_empty() {
            return None;
        }
        self.energies
            .iter()
            .map(|per_force| {
                let (mut d, mut k) = (0.0, 0.0);
                for &i in forces {
                    let (di, ki) = per_force.get(i)?;
                    d += di;
                    k += ki;
                }
                Some(d / k)
            })
            .collect()
    }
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
        .map(|b| (0..nm).map(|i| b.relative(|j| modes.phi[(j, i)])).collect())
        .collect();
    let rhs = Mat::<c64>::from_fn(nm, force_dofs.len(), |i, k| {
        c64::new(modes.phi[(force_dofs[k], i)], 0.0)
    });
    let mut loss = Vec::with_capacity(frequency_hz.len());
    let mut energies = Vec::with_capacity(frequency_hz.len());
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
        // Re(q_kᴴ A q_k) of a real symmetric A, per force k.
        let energy = |a: &Mat<f64>, k: usize| {
            let mut s = 0.0;
            for j in 0..nm {
                let mut aq = c64::new(0.0, 0.0);
                for i in 0..nm {
                    aq += q[(i, k)] * a[(i, j)];
                }
                s += (q[(j, k)].conj() * aq).re;
            }
            s
        };
        let per_force: Vec<(f64, f64)> = (0..q.ncols())
            .map(|k| (w * energy(&cr, k), energy(&kr, k)))
            .collect();
        let (d, k) = per_force
            .iter()
            .fold((0.0, 0.0), |(d, k), &(di, ki)| (d + di, k + ki));
        loss.push(d / k);
        energies.push(per_force);
    }
    Ok(RailLossFactor {
        frequency_hz: frequency_hz.to_vec(),
        loss_factor: loss,
        energies,
    })
}
