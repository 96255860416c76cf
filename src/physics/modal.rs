//! First-order (state-space) modal basis of the track, reduced before the complex eigenproblem.
//!
//! docs/model.md §3: with Maxwell elements a truncated *real*-mode basis locks each damper to the
//! rail, so the retained basis is first-order: eigenvalues λ_j with |λ_j| ≤ 2π f_cut of the
//! state matrix, complex pairs and real (overdamped) roots alike, with right and left
//! eigenvectors.
//!
//! Reduction (to keep the dense complex eigenproblem small): the mass-carrying DOFs q are
//! expanded in the undamped real modes Φ of (K_qq, M) below a generous `reduction_cutoff_hz`,
//! where K_qq = K + Σ_b k_b B_b B_bᵀ is the stiffness with every Maxwell dashpot locked; the
//! Maxwell internal displacements y_b stay exact first-order states. With mass-normalised Φ
//! (ΦᵀMΦ = I, ΦᵀK_qqΦ = Ω²) and the states scaled to a common unit (√J),
//! η̃ = Ωη, ỹ_b = √k_b y_b, v = η̇:
//!
//! ```text
//! η̃' = Ω v
//! ỹ_b' = (k_b/c_b) (√k_b B_bᵀ Φ Ω⁻¹ η̃ − ỹ_b)
//! v'  = −Ω η̃ + Σ_b √k_b Φᵀ B_b ỹ_b − ΦᵀCΦ v + Φᵀ F
//! ```
//!
//! (ΦᵀCΦ: every viscous damping of the model; with the constant rail loss the rail's part is
//! the per-mode D̃_r of [`super::rail_loss`], [`RealModes::damping`].)
//!
//! (B_b = e_damper − e_rail of branch b.) The eigenvectors X of this matrix and the rows of X⁻¹
//! give, for each retained root, an output shape φ_j = Φ Ω⁻¹ X_η̃j and an input shape
//! ψ_j = Φ (X⁻¹)_{j,v}ᵀ, so that
//!
//! H(ω) = Σ_j φ_j ψ_jᵀ / (iω − λ_j) + R,
//!
//! where R, the static residual correction, is the flexibility of everything discarded (modes
//! above either cutoff and the reduction error): the exact static flexibility K⁻¹ of the full FE
//! model (Maxwell relaxed) minus the retained roots' static part Σ_j φ_j ψ_jᵀ/(−λ_j). It is
//! kept for the rail DOFs only, where loads act and responses are read.

use faer::linalg::solvers::Solve;
use faer::prelude::*;
use faer::{Mat, Side};
use serde::{Deserialize, Serialize};

use super::rail_loss::{RailLossModel, modal_rail_damping};
use super::track::TrackModel;

/// Controls of the modal basis.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct ModalParams {
    /// Retained roots: |λ_j| ≤ 2π·cutoff_hz. Default 5000 Hz (**choice**: above the 3 kHz the
    /// paper used, so the dip and the band up to 2.5 kHz are modal, with the residual
    /// correction covering the rest).
    pub cutoff_hz: f64,
    /// Real modes of the mass-carrying DOFs kept for the reduction, Hz. Default 7 kHz
    /// (**choice**, measured: 10 kHz changes the 50–2500 Hz receptances by < 0.3 dB but costs
    /// 1.6× the time; 6 kHz lets the lumped-mass error reach 1.2 dB).
    pub reduction_cutoff_hz: f64,
    /// Apply the static residual correction (default true).
    pub residual_correction: bool,
}

impl Default for ModalParams {
    fn default() -> Self {
        Self {
            cutoff_hz: 5000.0,
            reduction_cutoff_hz: 7_000.0,
            residual_correction: true,
        }
    }
}

/// Why the modal basis could not be formed.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum ModalError {
    /// A cutoff is not positive and finite, or the reduction cutoff is below the cutoff.
    #[error(
        "modal cutoffs must be finite, > 0 and reduction_cutoff_hz ≥ cutoff_hz (got {cutoff_hz} Hz, {reduction_cutoff_hz} Hz)"
    )]
    BadCutoff {
        /// Cutoff, Hz.
        cutoff_hz: f64,
        /// Reduction cutoff, Hz.
        reduction_cutoff_hz: f64,
    },
    /// The mass matrix is not positive definite.
    #[error("the mass matrix is not positive definite")]
    MassNotPositive,
    /// The static stiffness is not positive definite (an unsupported body).
    #[error("the static stiffness is not positive definite")]
    StiffnessNotPositive,
    /// No root below the cutoff.
    #[error("no modes below the cutoff of {cutoff_hz} Hz")]
    NoModesBelowCutoff {
        /// Cutoff, Hz.
        cutoff_hz: f64,
    },
    /// An eigenvalue solver failed to converge.
    #[error("eigenvalue solver did not converge")]
    EigenFailed,
}

/// The retained first-order modal model of a track.
#[derive(Clone, Debug)]
pub struct ModalBasis {
    /// Controls used.
    pub params: ModalParams,
    /// Retained eigenvalues λ_j, rad/s (both members of each complex pair), sorted by |λ|.
    pub eigenvalues: Vec<c64>,
    /// DOFs (of the FE model) at which shapes and residual are kept: rail w and θ, node order.
    pub dofs: Vec<usize>,
    /// Output shapes φ_j at `dofs` (row = entry of `dofs`, column = root).
    pub output_shapes: Mat<c64>,
    /// Input shapes ψ_j at `dofs` (= output shape × `input_scale[j]`).
    pub input_shapes: Mat<c64>,
    /// 1/n_j: ψ_j = φ_j / n_j (reciprocity of the symmetric pencil).
    pub input_scale: Vec<c64>,
    /// Static residual flexibility R at `dofs`, m/N (zero if the correction is off).
    pub residual: Mat<f64>,
    /// Number of real modes in the reduction basis.
    pub real_modes: usize,
    /// Size of the reduced first-order system.
    pub states: usize,
    /// Position in `dofs` of each FE DOF (`usize::MAX` if not kept).
    index_of_dof: Vec<usize>,
}

/// The undamped real modes of the mass-carrying DOFs that reduce the first-order system:
/// (K_qq, M) with every Maxwell dashpot locked, mass-normalised (ΦᵀMΦ = I, ΦᵀK_qqΦ = Ω²),
/// those up to a reduction cutoff.
#[derive(Clone, Debug)]
pub struct RealModes {
    /// Mode shapes Φ (FE DOF × mode), mass-normalised.
    pub phi: Mat<f64>,
    /// Angular frequencies ω_n, rad/s, ascending.
    pub omega: Vec<f64>,
}

impl RealModes {
    /// The modes of `model` up to `reduction_cutoff_hz`.
    pub fn new(model: &TrackModel, reduction_cutoff_hz: f64) -> Result<Self, ModalError> {
        let n = model.ndof();
        let two_pi = 2.0 * std::f64::consts::PI;
        let m = model.mass.to_dense();
        let mut kqq = model.stiffness.to_dense();
        for b in &model.branches {
            let k = b.stiffness_n_per_m;
            for &(i, ai) in &b.coords {
                for &(j, aj) in &b.coords {
                    kqq[(i, j)] += k * ai * aj;
                }
            }
        }
        let llt = m
            .llt(Side::Lower)
            .map_err(|_| ModalError::MassNotPositive)?;
        let l = llt.L();
        // A = L⁻¹ K L⁻ᵀ
        let mut tmp = kqq.clone();
        faer::linalg::triangular_solve::solve_lower_triangular_in_place(l, tmp.as_mut(), Par::Seq);
        let mut a = tmp.transpose().to_owned();
        faer::linalg::triangular_solve::solve_lower_triangular_in_place(l, a.as_mut(), Par::Seq);
        let evd = a
            .self_adjoint_eigen(Side::Lower)
            .map_err(|_| ModalError::EigenFailed)?;
        let w2 = evd.S().column_vector();
        let omega_red = two_pi * reduction_cutoff_hz;
        let keep: Vec<usize> = (0..n).filter(|&i| w2[i] <= omega_red * omega_red).collect();
        let nm = keep.len();
        if nm == 0 {
            return Err(ModalError::NoModesBelowCutoff {
                cutoff_hz: reduction_cutoff_hz,
            });
        }
        // Φ = L⁻ᵀ V (mass-normalised).
        let mut phi = Mat::<f64>::zeros(n, nm);
        for (c, &i) in keep.iter().enumerate() {
            for r in 0..n {
                phi[(r, c)] = evd.U()[(r, i)];
            }
        }
        faer::linalg::triangular_solve::solve_upper_triangular_in_place(
            l.transpose(),
            phi.as_mut(),
            Par::Seq,
        );
        let omega: Vec<f64> = keep.iter().map(|&i| w2[i].max(0.0).sqrt()).collect();
        Ok(Self { phi, omega })
    }

    /// ΦᵀAΦ of a symmetric FE matrix A.
    pub fn project(&self, a: &Mat<f64>) -> Mat<f64> {
        let aphi = a * &self.phi;
        self.phi.transpose() * &aphi
    }

    /// The rail's own viscous damping in these coordinates, as `model`'s
    /// [`RailLossModel`](super::rail_loss::RailLossModel) has it: β K̃_r (stiffness-proportional)
    /// or the per-mode D̃_r of [`super::rail_loss`] (constant), given K̃_r = ΦᵀK_rΦ.
    pub fn rail_damping(&self, model: &TrackModel, kr_modal: &Mat<f64>) -> Mat<f64> {
        let rail = &model.params.rail;
        match rail.loss_model {
            RailLossModel::StiffnessProportional => {
                let beta = rail.damping_beta_s();
                Mat::from_fn(kr_modal.nrows(), kr_modal.ncols(), |i, j| {
                    beta * kr_modal[(i, j)]
                })
            }
            RailLossModel::Constant => {
                modal_rail_damping(kr_modal.as_ref(), &self.omega, rail.loss_factor)
            }
        }
    }

    /// Every viscous damping of `model` in these coordinates, ΦᵀCΦ (rail, pads, ballast,
    /// second-order dashpots), with the rail's per-mode damping added when its loss model is
    /// constant (the FE damping matrix then holds no rail term).
    pub fn damping(&self, model: &TrackModel) -> Mat<f64> {
        let c = model.damping.to_dense();
        let mut cr = self.project(&c);
        if model.params.rail.loss_model == RailLossModel::Constant {
            let kr = self.project(&model.rail_stiffness.to_dense());
            cr += modal_rail_damping(kr.as_ref(), &self.omega, model.params.rail.loss_factor);
        }
        cr
    }
}

impl ModalBasis {
    /// Heap memory held, bytes (its matrices and vectors; what a cache of bases weighs).
    pub fn heap_bytes(&self) -> usize {
        let c = std::mem::size_of::<c64>();
        let f = std::mem::size_of::<f64>();
        let u = std::mem::size_of::<usize>();
        (self.eigenvalues.len() + self.input_scale.len()) * c
            + (self.output_shapes.nrows() * self.output_shapes.ncols()
                + self.input_shapes.nrows() * self.input_shapes.ncols())
                * c
            + self.residual.nrows() * self.residual.ncols() * f
            + (self.dofs.len() + self.index_of_dof.len()) * u
    }

    /// Builds the basis for `model`.
    pub fn new(model: &TrackModel, params: &ModalParams) -> Result<Self, ModalError> {
        if !(params.cutoff_hz.is_finite()
            && params.cutoff_hz > 0.0
            && params.reduction_cutoff_hz.is_finite()
            && params.reduction_cutoff_hz >= params.cutoff_hz)
        {
            return Err(ModalError::BadCutoff {
                cutoff_hz: params.cutoff_hz,
                reduction_cutoff_hz: params.reduction_cutoff_hz,
            });
        }
        let n = model.ndof();
        let two_pi = 2.0 * std::f64::consts::PI;
        let modes = RealModes::new(model, params.reduction_cutoff_hz)?;
        let cr = modes.damping(model);
        let RealModes { phi, omega } = modes;
        let nm = omega.len();

        // --- Reduced first-order system, states [η̃ (nm), ỹ (nb), v (nm)].
        let nb = model.branches.len();
        let ns = 2 * nm + nb;
        let mut s = Mat::<f64>::zeros(ns, ns);
        let (o_y, o_v) = (nm, nm + nb);
        for i in 0..nm {
            s[(i, o_v + i)] = omega[i];
            s[(o_v + i, i)] = -omega[i];
            for j in 0..nm {
                s[(o_v + i, o_v + j)] = -cr[(i, j)];
            }
        }
        for (bi, b) in model.branches.iter().enumerate() {
            let k = b.stiffness_n_per_m;
            let rate = k / b.damping_n_s_per_m;
            let sk = k.sqrt();
            s[(o_y + bi, o_y + bi)] = -rate;
            for i in 0..nm {
                let bphi = b.relative(|j| phi[(j, i)]);
                s[(o_y + bi, i)] = rate * sk * bphi / omega[i];
                s[(o_v + i, o_y + bi)] = sk * bphi;
            }
        }
        let eig = faer::linalg::solvers::Eigen::new_from_real(s.as_ref())
            .map_err(|_| ModalError::EigenFailed)?;
        let lam: Vec<c64> = eig.S().column_vector().iter().copied().collect();
        let omega_cut = two_pi * params.cutoff_hz;
        let mut retained: Vec<usize> = (0..ns).filter(|&j| lam[j].norm() <= omega_cut).collect();
        retained.sort_by(|&i, &j| {
            lam[i]
                .norm()
                .total_cmp(&lam[j].norm())
                .then(lam[i].im.total_cmp(&lam[j].im))
        });
        if retained.is_empty() {
            return Err(ModalError::NoModesBelowCutoff {
                cutoff_hz: params.cutoff_hz,
            });
        }
        let x = eig.U();

        // --- Left eigenvectors from the symmetry of the pencil. In the scaled states the
        // system is B̃ s' = Ã s + f with symmetric B̃ = [[Ω⁻¹CΩ⁻¹, 0, Ω⁻¹], [0, diag(c/k), 0],
        // [Ω⁻¹, 0, 0]] and symmetric Ã, so the left eigenvector of root j is B̃x_j / n_j with
        // n_j = x_jᵀ B̃ x_j (transpose, not conjugate). The input row of root j on the v block
        // is then (Ω⁻¹ x_j,η̃)ᵀ / n_j: the input shape is the output shape divided by n_j
        // (reciprocity), and no inverse of X is needed.
        let nr = retained.len();
        let mut xo = Mat::<c64>::zeros(nm, nr); // a_j = Ω⁻¹ x_j,η̃
        for (col, &j) in retained.iter().enumerate() {
            for i in 0..nm {
                xo[(i, col)] = x[(i, j)] / omega[i];
            }
        }
        let c_scaled = Mat::<c64>::from_fn(nm, nm, |i, j| c64::new(cr[(i, j)], 0.0));
        let ca = &c_scaled * &xo;
        let mut xi = Mat::<c64>::zeros(nm, nr);
        let mut input_scale = Vec::with_capacity(nr);
        for (col, &j) in retained.iter().enumerate() {
            let mut nj = c64::new(0.0, 0.0);
            for i in 0..nm {
                nj += xo[(i, col)] * ca[(i, col)] + 2.0 * xo[(i, col)] * x[(o_v + i, j)];
            }
            for (bi, b) in model.branches.iter().enumerate() {
                let xb = x[(o_y + bi, j)];
                nj += xb * xb * (b.damping_n_s_per_m / b.stiffness_n_per_m);
            }
            input_scale.push(1.0 / nj);
            for i in 0..nm {
                xi[(i, col)] = xo[(i, col)] / nj;
            }
        }

        // --- Shapes at the rail DOFs.
        let mut dofs = Vec::new();
        for node in 0..model.rail_nodes() {
            dofs.extend(model.rail_w[node]);
            dofs.extend(model.rail_theta[node]);
        }
        let nd = dofs.len();
        let mut phi_rail = Mat::<c64>::zeros(nd, nm);
        for (r, &d) in dofs.iter().enumerate() {
            for i in 0..nm {
                phi_rail[(r, i)] = c64::new(phi[(d, i)], 0.0);
            }
        }
        let output_shapes = &phi_rail * &xo;
        let input_shapes = &phi_rail * &xi;
        let eigenvalues: Vec<c64> = retained.iter().map(|&j| lam[j]).collect();

        // --- Static residual at the rail DOFs.
        let residual = if params.residual_correction {
            static_residual(model, &dofs, &output_shapes, &input_shapes, &eigenvalues)?
        } else {
            Mat::<f64>::zeros(nd, nd)
        };
        let mut index_of_dof = vec![usize::MAX; n];
        for (r, &d) in dofs.iter().enumerate() {
            index_of_dof[d] = r;
        }
        Ok(Self {
            params: *params,
            eigenvalues,
            dofs,
            output_shapes,
            input_shapes,
            input_scale,
            residual,
            real_modes: nm,
            states: ns,
            index_of_dof,
        })
    }

    /// Number of retained roots (both members of each complex pair).
    pub fn modes(&self) -> usize {
        self.eigenvalues.len()
    }

    /// Position of FE DOF `dof` among the kept DOFs, if it is a rail DOF.
    pub fn index_of(&self, dof: usize) -> Option<usize> {
        self.index_of_dof
            .get(dof)
            .copied()
            .filter(|&i| i != usize::MAX)
    }

    /// Modal receptance between kept positions `a` (response) and `b` (force) at ω, m/N:
    /// Σ_j φ_j[a] ψ_j[b]/(iω − λ_j) + R[a, b].
    pub fn receptance_at(&self, omega: f64, a: usize, b: usize) -> c64 {
        let iw = c64::new(0.0, omega);
        let mut h = c64::new(self.residual[(a, b)], 0.0);
        for (j, l) in self.eigenvalues.iter().enumerate() {
            h += self.output_shapes[(a, j)] * self.input_shapes[(b, j)] / (iw - *l);
        }
        h
    }
}

/// The static residual flexibility at the rail DOFs `dofs`: the exact static flexibility K⁻¹
/// less the static part of the retained roots, Σ_j (−1/λ_j) ψ_j ψ̃_jᵀ (m/N).
fn static_residual(
    model: &TrackModel,
    dofs: &[usize],
    output_shapes: &Mat<c64>,
    input_shapes: &Mat<c64>,
    eigenvalues: &[c64],
) -> Result<Mat<f64>, ModalError> {
    let (n, nd) = (model.ndof(), dofs.len());
    let mut residual = Mat::<f64>::zeros(nd, nd);
    let ks = model.stiffness.to_dense();
    let kllt = ks
        .llt(Side::Lower)
        .map_err(|_| ModalError::StiffnessNotPositive)?;
    let mut e = Mat::<f64>::zeros(n, nd);
    for (r, &d) in dofs.iter().enumerate() {
        e[(d, r)] = 1.0;
    }
    let flex = kllt.solve(&e);
    let mut scaled = output_shapes.clone();
    for (col, l) in eigenvalues.iter().enumerate() {
        let f = -1.0 / *l;
        for r in 0..nd {
            scaled[(r, col)] *= f;
        }
    }
    let retained_static = &scaled * input_shapes.transpose();
    for (r, &d) in dofs.iter().enumerate() {
        for cidx in 0..nd {
            residual[(r, cidx)] = flex[(d, cidx)] - retained_static[(r, cidx)].re;
        }
    }
    Ok(residual)
}
