//! Track receptance by two routes, and the pinned–pinned antiresonance (docs/model.md §3).
//!
//! * Direct: solve (K + iωC − ω²M + Σ_b k_b·iωτ_b/(1+iωτ_b) B_b B_bᵀ) u = F at each
//!   frequency, exact for the FE model. The Maxwell elements enter through their exact complex
//!   stiffness. The matrix is banded; it is factorised with faer's sparse LU, whose symbolic
//!   analysis (fill-reducing ordering) is done once and reused for every frequency.
//! * Modal: from the truncated first-order modal basis with its static residual
//!   ([`super::modal::ModalBasis`]).

use std::collections::BTreeMap;

use faer::linalg::solvers::Solve;
use faer::prelude::*;
use faer::sparse::linalg::solvers::{Lu, SymbolicLu};
use faer::sparse::{SparseColMatRef, SymbolicSparseColMat};
use num_complex::Complex64;

use super::modal::ModalBasis;
use super::rail_loss::RailLossModel;
use super::track::TrackModel;

/// Why a receptance could not be computed.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum ReceptanceError {
    /// The dynamic stiffness is singular at this frequency.
    #[error("dynamic stiffness is singular at {frequency_hz} Hz")]
    Singular {
        /// Frequency, Hz.
        frequency_hz: f64,
    },
    /// The sparse structure could not be analysed.
    #[error("sparse factorisation failed: {0}")]
    Sparse(String),
    /// A response or force position is not on the free rail.
    #[error("position {x_m} m is not on a free rail node")]
    NotOnRail {
        /// Position, m.
        x_m: f64,
    },
}

/// How the rail's own damping enters a frequency-domain solve.
#[derive(Clone, Copy, Debug, PartialEq, serde::Serialize, serde::Deserialize)]
#[serde(rename_all = "snake_case", tag = "kind", deny_unknown_fields)]
pub enum RailDamping {
    /// Viscous C_r = β K_r, β = η_r/(2π f_ref), i.e. a loss factor η_r·f/f_ref growing with
    /// frequency (the rail's `stiffness_proportional` loss model, docs/model.md §1.4).
    StiffnessProportional,
    /// A constant (hysteretic) loss factor η: the rail's stiffness is K_r(1 + iη), the damping
    /// model that measured track decay rates assume. Frequency domain only (it is not causal;
    /// the time domain holds it per mode, [`super::rail_loss`]).
    Hysteretic {
        /// Loss factor η, dimensionless (≥ 0).
        loss_factor: f64,
    },
}

/// The loss factors a damping model here accepts (the rail's η_r, a hysteretic solve's η),
/// dimensionless: 0 (undamped) to 1 (no structural material damps more).
pub const LOSS_FACTOR_RANGE: (f64, f64) = (0.0, 1.0);

/// Whether `eta` is a finite loss factor in [`LOSS_FACTOR_RANGE`].
pub fn is_loss_factor(eta: f64) -> bool {
    eta.is_finite() && (LOSS_FACTOR_RANGE.0..=LOSS_FACTOR_RANGE.1).contains(&eta)
}

/// The default of a frequency-domain solve that is not given the track's own: the constant
/// loss factor of the canonical rail, η = 0.02 (docs/model.md §1.4).
impl Default for RailDamping {
    fn default() -> Self {
        RailDamping::Hysteretic {
            loss_factor: super::track::RailParams::default().loss_factor,
        }
    }
}

impl RailDamping {
    /// The frequency-domain form of `model`'s own rail loss: hysteretic with its η_r for the
    /// constant model (exact where the modal basis holds the per-mode approximation), viscous
    /// β K_r for the stiffness-proportional one.
    pub fn of_model(model: &TrackModel) -> Self {
        let rail = &model.params.rail;
        match rail.loss_model {
            RailLossModel::Constant => RailDamping::Hysteretic {
                loss_factor: rail.loss_factor,
            },
            RailLossModel::StiffnessProportional => RailDamping::StiffnessProportional,
        }
    }

    /// Name in JSON and on the command line.
    pub fn name(self) -> &'static str {
        match self {
            RailDamping::StiffnessProportional => "stiffness_proportional",
            RailDamping::Hysteretic { .. } => "hysteretic",
        }
    }
}

/// Direct (exact FE) frequency-response solver.
pub struct DirectSolver {
    n: usize,
    symbolic: SymbolicSparseColMat<usize>,
    lu: SymbolicLu<usize>,
    k: Vec<f64>,
    m: Vec<f64>,
    c: Vec<f64>,
    /// Hysteretic imaginary stiffness η K_r per slot (empty: stiffness-proportional rail).
    h: Vec<f64>,
    /// (slot, sign, branch index)
    branch_slots: Vec<(usize, f64, usize)>,
    branch_params: Vec<(f64, f64)>,
}

impl DirectSolver {
    /// Prepares the solver for `model` (pattern and symbolic LU), with the model's own rail
    /// loss ([`RailDamping::of_model`]).
    pub fn new(model: &TrackModel) -> Result<Self, ReceptanceError> {
        Self::with_rail_damping(model, RailDamping::of_model(model))
    }

    /// As [`DirectSolver::new`], with the rail's damping modelled by `rail`: for
    /// [`RailDamping::Hysteretic`] the dynamic stiffness is
    /// K + iη K_r + iω(C − β K_r) − ω²M (+ Maxwell terms).
    pub fn with_rail_damping(
        model: &TrackModel,
        rail: RailDamping,
    ) -> Result<Self, ReceptanceError> {
        let n = model.ndof();
        let mut pattern: BTreeMap<(usize, usize), usize> = BTreeMap::new();
        let mut branch_entries = Vec::new();
        for (bi, b) in model.branches.iter().enumerate() {
            for &(i, ai) in &b.coords {
                for &(j, aj) in &b.coords {
                    branch_entries.push((i, j, ai * aj, bi));
                }
            }
        }
        // Column-major key (col, row) so that the BTreeMap order is CSC order.
        for &(i, j, _) in model
            .stiffness
            .entries
            .iter()
            .chain(&model.mass.entries)
            .chain(&model.damping.entries)
        {
            pattern.insert((j, i), 0);
        }
        for &(i, j, _, _) in &branch_entries {
            pattern.insert((j, i), 0);
        }
        let mut col_ptr = vec![0usize; n + 1];
        let mut row_idx = Vec::with_capacity(pattern.len());
        for (slot, ((j, i), v)) in pattern.iter_mut().enumerate() {
            *v = slot;
            col_ptr[*j + 1] += 1;
            row_idx.push(*i);
        }
        for j in 0..n {
            col_ptr[j + 1] += col_ptr[j];
        }
        let symbolic = SymbolicSparseColMat::new_checked(n, n, col_ptr, None, row_idx);
        let nnz = pattern.len();
        let mut k = vec![0.0; nnz];
        let mut m = vec![0.0; nnz];
        let mut c = vec![0.0; nnz];
        for (dst, src) in [
            (&mut k, &model.stiffness),
            (&mut m, &model.mass),
            (&mut c, &model.damping),
        ] {
            for &(i, j, v) in &src.entries {
                dst[pattern[&(j, i)]] += v;
            }
        }
        // The FE damping matrix holds β_m K_r (β_m = 0 for a constant-loss model); the solve
        // wants β K_r (stiffness-proportional) or iη K_r (hysteretic) instead.
        let mut h = Vec::new();
        let in_matrix = model.params.rail.matrix_beta_s();
        let (beta, eta) = match rail {
            RailDamping::StiffnessProportional => (model.params.rail.damping_beta_s(), None),
            RailDamping::Hysteretic { loss_factor } => (0.0, Some(loss_factor)),
        };
        if beta != in_matrix || eta.is_some() {
            h = vec![0.0; if eta.is_some() { nnz } else { 0 }];
            for &(i, j, v) in &model.rail_stiffness.entries {
                let slot = pattern[&(j, i)];
                c[slot] += (beta - in_matrix) * v;
                if let Some(eta) = eta {
                    h[slot] += eta * v;
                }
            }
        }
        let branch_slots = branch_entries
            .iter()
            .map(|&(i, j, sign, bi)| (pattern[&(j, i)], sign, bi))
            .collect();
        let branch_params = model
            .branches
            .iter()
            .map(|b| {
                (
                    b.stiffness_n_per_m,
                    b.damping_n_s_per_m / b.stiffness_n_per_m,
                )
            })
            .collect();
        let lu = SymbolicLu::try_new(symbolic.as_ref())
            .map_err(|e| ReceptanceError::Sparse(format!("{e:?}")))?;
        Ok(Self {
            n,
            symbolic,
            lu,
            k,
            m,
            c,
            h,
            branch_slots,
            branch_params,
        })
    }

    /// Number of DOFs.
    pub fn ndof(&self) -> usize {
        self.n
    }

    /// Solves D(ω) U = RHS for the columns of `rhs` (n × k).
    pub fn solve(&self, omega: f64, rhs: MatRef<'_, c64>) -> Result<Mat<c64>, ReceptanceError> {
        let w2 = omega * omega;
        let mut vals: Vec<c64> = (0..self.k.len())
            .map(|s| c64::new(self.k[s] - w2 * self.m[s], omega * self.c[s]))
            .collect();
        for (v, h) in vals.iter_mut().zip(&self.h) {
            v.im += h;
        }
        let kb: Vec<Complex64> = self
            .branch_params
            .iter()
            .map(|&(k, tau)| {
                let iwt = c64::new(0.0, omega * tau);
                k * iwt / (1.0 + iwt)
            })
            .collect();
        for &(slot, sign, bi) in &self.branch_slots {
            vals[slot] += kb[bi] * sign;
        }
        let mat = SparseColMatRef::new(self.symbolic.as_ref(), &vals);
        let lu = Lu::try_new_with_symbolic(self.lu.clone(), mat).map_err(|_| {
            ReceptanceError::Singular {
                frequency_hz: omega / (2.0 * std::f64::consts::PI),
            }
        })?;
        let mut out = rhs.to_owned();
        lu.solve_in_place(out.as_mut());
        Ok(out)
    }

    /// Point and cross receptances among unit forces at `dofs`: H[a][b] = u_{dofs[a]} for a
    /// unit force at dofs[b], m/N.
    pub fn receptance_matrix(
        &self,
        omega: f64,
        dofs: &[usize],
    ) -> Result<Mat<c64>, ReceptanceError> {
        let mut rhs = Mat::<c64>::zeros(self.n, dofs.len());
        for (c, &d) in dofs.iter().enumerate() {
            rhs[(d, c)] = c64::new(1.0, 0.0);
        }
        let u = self.solve(omega, rhs.as_ref())?;
        let mut h = Mat::<c64>::zeros(dofs.len(), dofs.len());
        for (a, &da) in dofs.iter().enumerate() {
            for b in 0..dofs.len() {
                h[(a, b)] = u[(da, b)];
            }
        }
        Ok(h)
    }
}

/// Which route computes a receptance.
#[derive(Clone, Copy, Debug, PartialEq, Eq, serde::Serialize, serde::Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum Method {
    /// Exact FE frequency response.
    Direct,
    /// Truncated modal basis with residual correction.
    Modal,
}

impl Method {
    /// Name on the command line and in JSON.
    pub fn name(self) -> &'static str {
        match self {
            Method::Direct => "direct",
            Method::Modal => "modal",
        }
    }
}

/// Point receptances at a set of rail nodes over a set of frequencies.
#[derive(Clone, Debug)]
pub struct PointReceptances {
    /// Frequencies, Hz.
    pub frequency_hz: Vec<f64>,
    /// One curve per requested node: H(f) (m/N, complex).
    pub curves: Vec<Vec<c64>>,
}

/// Point receptances (force and response at the same rail node w DOF) at `nodes`.
pub fn point_receptances(
    model: &TrackModel,
    route: Route<'_>,
    nodes: &[usize],
    frequency_hz: &[f64],
) -> Result<PointReceptances, ReceptanceError> {
    let dofs: Vec<usize> = nodes
        .iter()
        .map(|&i| {
            model.rail_w[i].ok_or(ReceptanceError::NotOnRail {
                x_m: model.node_x_m(i),
            })
        })
        .collect::<Result<_, _>>()?;
    let mut curves = vec![Vec::with_capacity(frequency_hz.len()); nodes.len()];
    match route {
        Route::Direct(solver) => {
            for &f in frequency_hz {
                let h = solver.receptance_matrix(2.0 * std::f64::consts::PI * f, &dofs)?;
                for (a, curve) in curves.iter_mut().enumerate() {
                    curve.push(h[(a, a)]);
                }
            }
        }
        Route::Modal(basis) => {
            let idx: Vec<usize> = dofs
                .iter()
                .zip(nodes)
                .map(|(&d, &i)| {
                    basis.index_of(d).ok_or(ReceptanceError::NotOnRail {
                        x_m: model.node_x_m(i),
                    })
                })
                .collect::<Result<_, _>>()?;
            for &f in frequency_hz {
                let w = 2.0 * std::f64::consts::PI * f;
                for (a, curve) in curves.iter_mut().enumerate() {
                    curve.push(basis.receptance_at(w, idx[a], idx[a]));
                }
            }
        }
    }
    Ok(PointReceptances {
        frequency_hz: frequency_hz.to_vec(),
        curves,
    })
}

/// A prepared route for receptance computations.
#[derive(Clone, Copy)]
pub enum Route<'a> {
    /// Direct solve.
    Direct(&'a DirectSolver),
    /// Modal basis.
    Modal(&'a ModalBasis),
}

/// `count` frequencies log-spaced from `from_hz` to `to_hz` inclusive.
pub fn log_frequencies(from_hz: f64, to_hz: f64, count: usize) -> Vec<f64> {
    if count == 1 {
        return vec![from_hz];
    }
    let (a, b) = (from_hz.ln(), to_hz.ln());
    (0..count)
        .map(|i| (a + (b - a) * i as f64 / (count - 1) as f64).exp())
        .collect()
}

/// The pinned–pinned antiresonance (docs/model.md §3 definition).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct PinnedPinned {
    /// Frequency of the most prominent minimum, Hz.
    pub frequency_hz: f64,
    /// Its level 20·log10|H|, dB re 1 m/N.
    pub level_db: f64,
    /// Its prominence (highest level in the 100 Hz below minus its level), dB.
    pub prominence_db: f64,
}

/// Search grid of the pinned–pinned definition: 1 Hz steps from 500 to 1400 Hz.
pub fn pinned_pinned_grid() -> Vec<f64> {
    (500..=1400).map(f64::from).collect()
}

/// The most prominent local minimum of the levels `level_db` (dB) sampled at increasing
/// `frequency_hz`, among the minima from `lo_hz` to `hi_hz`: its index and its prominence,
/// dB, the highest level in the 100 Hz below it minus its own level (docs/model.md §3). A
/// local minimum is lower than the sample before it and not higher than the one after it;
/// the first of equally prominent minima wins. `None` without a minimum in the range.
pub fn most_prominent_minimum(
    frequency_hz: &[f64],
    level_db: &[f64],
    lo_hz: f64,
    hi_hz: f64,
) -> Option<(usize, f64)> {
    let (f, db) = (frequency_hz, level_db);
    let mut best: Option<(usize, f64)> = None;
    for i in 1..db.len().saturating_sub(1) {
        if f[i] < lo_hz || f[i] > hi_hz || !(db[i] < db[i - 1] && db[i] <= db[i + 1]) {
            continue;
        }
        let peak = (0..i)
            .filter(|&j| f[j] >= f[i] - 100.0)
            .map(|j| db[j])
            .fold(f64::NEG_INFINITY, f64::max);
        let prominence = peak - db[i];
        if best.is_none_or(|b| prominence > b.1) {
            best = Some((i, prominence));
        }
    }
    best
}

/// Finds the pinned–pinned antiresonance from an above-sleeper receptance sampled on
/// [`pinned_pinned_grid`] (or any uniform 1 Hz grid): the local minimum of 20·log10|H| with the
/// greatest prominence ([`most_prominent_minimum`] over the whole grid).
pub fn find_pinned_pinned(frequency_hz: &[f64], h: &[c64]) -> Option<PinnedPinned> {
    let level: Vec<f64> = h.iter().map(|v| 20.0 * v.norm().log10()).collect();
    most_prominent_minimum(frequency_hz, &level, f64::NEG_INFINITY, f64::INFINITY).map(
        |(i, prominence)| PinnedPinned {
            frequency_hz: frequency_hz[i],
            level_db: level[i],
            prominence_db: prominence,
        },
    )
}
