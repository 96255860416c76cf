//! Time-domain vertical interaction of two wheels with the track (docs/model.md §6).
//!
//! Each wheel is an unsprung mass under its static load P: m_w z̈_w = P − F_w. The contact
//! force is F_w = law(δ_w), δ_w = z_w − w_r(x_w) + r_f(x_w). The track is the retained
//! first-order modal model of [`super::modal`]: ζ_j' = λ_j ζ_j + ψ_j(x)ᵀ F, rail displacement
//! w_r(x) = Σ_j φ_j(x) ζ_j + Σ_b [R(x, x_b) + δ_{wb} g(x)] F_b, where R is the static residual of
//! the discarded roots and g(x) the local static flexibility under a point load inside an
//! element (the element shape functions miss it: the mesh artefact of docs/model.md §6).
//!
//! **Integrator** (choice): exponential integration of each modal equation, exact for the
//! linear part, with the modal force linear over a step (first-order hold); the wheel equations
//! integrated exactly for a force linear over the step; the contact forces at the end of the
//! step solved implicitly (Newton on the two forces, with an active set for loss of contact).
//! (A third-order quadratic hold was tried: no more accurate at 0.5 mm, and unstable for long
//! steps at low speed, like Adams–Moulton 3; the first-order hold is the exponential analogue
//! of the trapezoidal rule and stays stable.)
//!
//! Force spectra are estimated on a fixed output grid (every `output_spacing_m` = 0.5 mm of
//! travel, the profile's sampling), independent of the integration step, so that halving the
//! step tests the integrator and not the estimator's sampling rate.
//! Work per step is linear in the number of retained roots; conjugate pairs are carried once.
//! Accuracy is shown by halving the step (tests).

use num_complex::Complex64 as c64;
use serde::{Deserialize, Serialize};

use super::bands::BAND_COUNT;
use super::contact::{ContactKind, ContactLaw, PAPER_CONTACT_STIFFNESS_N_PER_M};
use super::modal::ModalBasis;
use super::modal_step::{
    Coeffs, LANES, ShapeBlock, Simd, States, StepInput, StepSums, advance, blocks, shape_at,
};
use super::profile::Profile;
use super::spectrum::{FORCE_REFERENCE_N, band_levels_db};
use super::track::TrackModel;
use super::vehicle::Train;

/// Controls of one interaction run. `Default` is docs/model.md §6: trailing wheel from 4.8 m to
/// 18.0 m (plus a 20 mm overrun so that wear at the window's end sees whole contact passages),
/// results over the middle 10 bays [12, 18) m.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct InteractionParams {
    /// Start position of the trailing wheel, m.
    pub start_m: f64,
    /// End position of the trailing wheel (before the overrun), m.
    pub end_m: f64,
    /// Extra distance run past `end_m`, m.
    pub overrun_m: f64,
    /// Distance travelled per time step, m (step h = step_m / V). Default 0.5 mm (**choice**,
    /// justified by the step-halving test: < 0.1 dB in every band). Must divide
    /// `output_spacing_m` by a whole number.
    pub step_m: f64,
    /// Spacing of the force samples used for spectra, m (default 0.5 mm).
    pub output_spacing_m: f64,
    /// Largest time step, s (default 1e-4 s). The scheme is implicit only in the contact force
    /// at the end of the step; with two wheels and the stiff contact it was measured unstable
    /// at 5e-4 s and stable at 2.5e-4 s, so long steps (low speeds) are refined to this
    /// limit, keeping a whole number of steps per output sample. At the paper's speeds the
    /// 0.5 mm step is 1.2e-5 to 1.7e-5 s and the limit never acts.
    pub max_dt_s: f64,
    /// Start of the result window, m.
    pub window_start_m: f64,
    /// End of the result window, m.
    pub window_end_m: f64,
    /// Contact stiffness k_H (tangent at the static load), N/m.
    pub contact_stiffness_n_per_m: f64,
    /// Contact law.
    pub contact: ContactKind,
    /// Number of wheels: 2 (a vehicle, the default) or 1 (for checks).
    pub wheels: usize,
    /// Add the local static flexibility inside an element (removes the mesh artefact).
    pub local_correction: bool,
}

impl Default for InteractionParams {
    fn default() -> Self {
        Self {
            start_m: 4.8,
            end_m: 18.0,
            overrun_m: 0.02,
            step_m: 0.5e-3,
            output_spacing_m: 0.5e-3,
            max_dt_s: 1e-4,
            window_start_m: 12.0,
            window_end_m: 18.0,
            contact_stiffness_n_per_m: PAPER_CONTACT_STIFFNESS_N_PER_M,
            contact: ContactKind::Linear,
            wheels: 2,
            local_correction: true,
        }
    }
}

/// Why an interaction cannot run.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum InteractionError {
    /// A parameter is out of range.
    #[error("{field} = {value} is out of range: {allowed}")]
    OutOfRange {
        /// Field.
        field: &'static str,
        /// Value.
        value: f64,
        /// Allowed range.
        allowed: String,
    },
    /// The contact Newton iteration did not converge.
    #[error("contact force iteration did not converge at x = {x_m} m")]
    NoConvergence {
        /// Trailing wheel position, m.
        x_m: f64,
    },
}

/// The retained modal model laid out for the moving-load loop: one entry per conjugate pair
/// (weight 2, real part taken) or real root (weight 1).
#[derive(Clone, Debug)]
pub struct MovingLoadModel {
    lambda: Vec<c64>,
    weight: Vec<f64>,
    scale: Vec<c64>,
    /// The mode shapes, `blocks` blocks of states per rail node (block b of node i at
    /// `i·blocks + b`); zero at clamped DOFs and in the padding of the last block.
    shapes: Vec<ShapeBlock>,
    /// Blocks of [`LANES`] states.
    blocks: usize,
    /// residual[(2·node_a + k_a)·nr + 2·node_b + k_b], nr = 2·nodes.
    residual: Vec<f64>,
    nodes: usize,
    element_length_m: f64,
    shear_parameter: f64,
    section: super::element::BeamSection,
    rail_length_m: f64,
}

impl MovingLoadModel {
    /// Heap memory held, bytes (its mode shapes, roots and residual).
    pub fn heap_bytes(&self) -> usize {
        (self.lambda.len() + self.scale.len()) * std::mem::size_of::<c64>()
            + (self.weight.len() + self.residual.len()) * std::mem::size_of::<f64>()
            + self.shapes.len() * std::mem::size_of::<super::modal_step::ShapeBlock>()
    }

    /// Lays out `basis` of `model`.
    pub fn new(model: &TrackModel, basis: &ModalBasis) -> Self {
        let mut keep = Vec::new();
        for (j, l) in basis.eigenvalues.iter().enumerate() {
            if l.im.abs() <= 1e-12 * l.norm() {
                keep.push((j, 1.0));
            } else if l.im > 0.0 {
                keep.push((j, 2.0));
            }
        }
        let nh = keep.len();
        let nodes = model.rail_nodes();
        let nb = blocks(nh);
        let mut shapes = vec![ShapeBlock::default(); nodes * nb];
        let nr = 2 * nodes;
        let mut residual = vec![0.0; nr * nr];
        let row_of = |dof: usize| -> Option<usize> { basis.index_of(dof) };
        let mut rows: Vec<Option<usize>> = Vec::with_capacity(nr);
        for node in 0..nodes {
            rows.push(model.rail_w[node].and_then(row_of));
            rows.push(model.rail_theta[node].and_then(row_of));
        }
        for (r, row) in rows.iter().enumerate() {
            if let Some(a) = row {
                let (node, k) = (r / 2, r % 2);
                for (h, &(j, _)) in keep.iter().enumerate() {
                    let v: c64 = basis.output_shapes[(*a, j)];
                    let block = &mut shapes[node * nb + h / LANES];
                    block.re[k][h % LANES] = v.re;
                    block.im[k][h % LANES] = v.im;
                }
                for (c, col) in rows.iter().enumerate() {
                    if let Some(b) = col {
                        residual[r * nr + c] = basis.residual[(*a, *b)];
                    }
                }
            }
        }
        Self {
            lambda: keep.iter().map(|&(j, _)| basis.eigenvalues[j]).collect(),
            weight: keep.iter().map(|&(_, w)| w).collect(),
            scale: keep.iter().map(|&(j, _)| basis.input_scale[j]).collect(),
            shapes,
            blocks: nb,
            residual,
            nodes,
            element_length_m: model.element_length_m,
            shear_parameter: model.rail_section.shear_parameter(model.element_length_m),
            section: model.rail_section,
            rail_length_m: model.params.rail_length_m(),
        }
    }

    /// Number of modal states carried (pairs once).
    pub fn states(&self) -> usize {
        self.lambda.len()
    }

    fn stencil(&self, x_m: f64, local: bool) -> Stencil {
        let n_el = self.nodes - 1;
        let t = (x_m / self.element_length_m).clamp(0.0, n_el as f64);
        let e = (t.floor() as usize).min(n_el - 1);
        let s = t - e as f64;
        let nv = super::element::displacement_shape(self.shear_parameter, self.element_length_m, s);
        let local_flex = if local {
            self.section
                .local_static_flexibility(self.element_length_m, s)
        } else {
            0.0
        };
        Stencil {
            rows: [2 * e, 2 * e + 1, 2 * e + 2, 2 * e + 3],
            n: [nv[0], nv[1], nv[2], nv[3]],
            local_flex,
        }
    }

    fn residual_between(&self, a: &Stencil, b: &Stencil) -> f64 {
        let nr = 2 * self.nodes;
        let mut r = 0.0;
        for (ra, na) in a.rows.iter().zip(&a.n) {
            for (rb, nb) in b.rows.iter().zip(&b.n) {
                r += na * nb * self.residual[ra * nr + rb];
            }
        }
        r
    }
}

#[derive(Clone, Copy, Debug)]
struct Stencil {
    rows: [usize; 4],
    n: [f64; 4],
    local_flex: f64,
}

/// Force histories of one run.
#[derive(Clone, Debug, PartialEq)]
pub struct InteractionResult {
    /// Distance per step, m.
    pub step_m: f64,
    /// Time step, s.
    pub dt_s: f64,
    /// Trailing wheel position at step 0, m.
    pub start_m: f64,
    /// Wheel offsets ahead of the trailing wheel, m (0 for the trailing wheel itself).
    pub offsets_m: Vec<f64>,
    /// Contact force of each wheel at every step (index 0 = trailing), N.
    pub force_n: Vec<Vec<f64>>,
    /// Whether any wheel lost contact.
    pub contact_lost: bool,
    /// Result window, m.
    pub window_m: (f64, f64),
    /// Static wheel load, N.
    pub static_load_n: f64,
    /// Steps per output sample (output spacing / step).
    pub decimation: usize,
}

impl InteractionResult {
    /// Number of time steps taken.
    pub fn steps(&self) -> usize {
        self.force_n
            .first()
            .map_or(0, |f| f.len().saturating_sub(1))
    }

    /// Position of wheel `w` at step `n`, m.
    pub fn position_m(&self, w: usize, n: usize) -> f64 {
        self.start_m + self.offsets_m[w] + n as f64 * self.step_m
    }

    /// Forces of wheel `w` while it is inside the result window, on the output grid
    /// (every `decimation`-th step, starting at the window's start).
    pub fn window_forces(&self, w: usize) -> Vec<f64> {
        let off = self.start_m + self.offsets_m[w];
        let first = ((self.window_m.0 - off) / self.step_m - 1e-9)
            .ceil()
            .max(0.0) as usize;
        let last = ((self.window_m.1 - off) / self.step_m - 1e-9)
            .ceil()
            .max(0.0) as usize;
        let f = &self.force_n[w];
        f[first.min(f.len())..last.min(f.len())]
            .iter()
            .step_by(self.decimation)
            .copied()
            .collect()
    }

    /// One-third-octave band levels of the dynamic force of wheel `w` over the window versus
    /// wavelength (position axis x = V t), dB re 1 N.
    pub fn band_levels_db(&self, w: usize) -> [f64; BAND_COUNT] {
        band_levels_db(
            &self.window_forces(w),
            self.step_m * self.decimation as f64,
            FORCE_REFERENCE_N,
        )
    }

    /// Largest force of any wheel over the whole run, N.
    pub fn max_force_n(&self) -> f64 {
        self.force_n
            .iter()
            .flatten()
            .copied()
            .fold(f64::NEG_INFINITY, f64::max)
    }

    /// Smallest force of any wheel over the whole run, N.
    pub fn min_force_n(&self) -> f64 {
        self.force_n
            .iter()
            .flatten()
            .copied()
            .fold(f64::INFINITY, f64::min)
    }
}

fn out_of_range(field: &'static str, value: f64, allowed: String) -> InteractionError {
    InteractionError::OutOfRange {
        field,
        value,
        allowed,
    }
}

impl InteractionParams {
    /// Checks the run against the rail of length `rail_length_m` and the train.
    pub fn validate(&self, rail_length_m: f64, train: &Train) -> Result<(), InteractionError> {
        let ahead = if self.wheels == 2 {
            train.wheel_spacing_m
        } else {
            0.0
        };
        if !(self.wheels == 1 || self.wheels == 2) {
            return Err(out_of_range("wheels", self.wheels as f64, "1 or 2".into()));
        }
        if !(self.step_m.is_finite() && self.step_m >= 1e-5 && self.step_m <= 0.01) {
            return Err(out_of_range("step_m", self.step_m, "1e-5 to 0.01 m".into()));
        }
        let ratio = self.output_spacing_m / self.step_m;
        if !(ratio.is_finite() && ratio >= 0.999_999 && (ratio - ratio.round()).abs() < 1e-6) {
            return Err(out_of_range(
                "output_spacing_m",
                self.output_spacing_m,
                format!("a whole multiple of step_m = {} m", self.step_m),
            ));
        }
        if !(self.start_m.is_finite() && self.start_m > 0.0) {
            return Err(out_of_range("start_m", self.start_m, "> 0 m".into()));
        }
        let last = self.end_m + self.overrun_m + ahead;
        if !(self.end_m.is_finite() && self.end_m > self.start_m && last < rail_length_m) {
            return Err(out_of_range(
                "end_m",
                self.end_m,
                format!(
                    "> start_m and end_m + overrun_m + wheel spacing < rail length {rail_length_m} m"
                ),
            ));
        }
        if !(self.overrun_m.is_finite() && self.overrun_m >= 0.0) {
            return Err(out_of_range("overrun_m", self.overrun_m, "≥ 0 m".into()));
        }
        if !(self.window_start_m >= self.start_m
            && self.window_end_m > self.window_start_m
            && self.window_end_m <= self.end_m + self.overrun_m)
        {
            return Err(out_of_range(
                "window_start_m",
                self.window_start_m,
                "start_m ≤ window_start_m < window_end_m ≤ end_m + overrun_m".into(),
            ));
        }
        if !(self.max_dt_s.is_finite() && self.max_dt_s >= 1e-7 && self.max_dt_s <= 1e-3) {
            return Err(out_of_range(
                "max_dt_s",
                self.max_dt_s,
                "1e-7 to 1e-3 s".into(),
            ));
        }
        if !(self.contact_stiffness_n_per_m.is_finite() && self.contact_stiffness_n_per_m > 0.0) {
            return Err(out_of_range(
                "contact_stiffness_n_per_m",
                self.contact_stiffness_n_per_m,
                "> 0 N/m".into(),
            ));
        }
        Ok(())
    }
}

/// First-order-hold coefficients of ζ' = λζ + u over a step h with u linear:
/// ζ(h) = e^{λh} ζ(0) + γ₀ u(0) + γ₁ u(h), γ₀ + γ₁ = (e^{λh} − 1)/λ,
/// γ₁ = (e^{λh} − 1)/λ − e^{λh}/λ + (e^{λh} − 1)/(λ² h) (series for |λh| < 1e-3).
pub fn foh(lambda: c64, h: f64) -> (c64, c64, c64) {
    let z = lambda * h;
    let e = z.exp();
    if z.norm() < 1e-3 {
        // Series: γ₁ = h(1/2 + z/6 + z²/24), γ₀ = h(1/2 + z/3 + z²/8).
        let g1 = h * (0.5 + z / 6.0 + z * z / 24.0);
        let g0 = h * (0.5 + z / 3.0 + z * z / 8.0);
        return (e, g0, g1);
    }
    let p1 = (e - 1.0) / lambda;
    let g1 = p1 - e / lambda + (e - 1.0) / (lambda * lambda * h);
    (e, p1 - g1, g1)
}

/// Upsampling of the contact-filtered roughness for the moving wheel (**choice**: 4, so the
/// wheel reads a band-limited profile every 0.125 mm; step halving then converges, see the
/// docs of [`super::contact::contact_filter_upsampled`]).
pub const ROUGHNESS_UPSAMPLING: usize = 4;

/// The roughness the wheel of `train` feels: the contact filter of docs/model.md §5 with the static
/// Hertz semi-length a₀ (line contact of width `contact_width_m`, rail and wheel of Young's
/// modulus `youngs_modulus_pa` and Poisson ratio `poisson`), upsampled ×[`ROUGHNESS_UPSAMPLING`].
pub fn felt_roughness(
    profile: &Profile,
    train: &Train,
    contact_width_m: f64,
    youngs_modulus_pa: f64,
    poisson: f64,
) -> Profile {
    let a0 = super::contact::hertz_line_contact_semi_length_m(
        train.static_load_n,
        contact_width_m,
        train.wheel_radius_m,
        youngs_modulus_pa,
        poisson,
    );
    super::contact::contact_filter_upsampled(profile, a0, ROUGHNESS_UPSAMPLING)
}

/// The state of one passage between steps.
struct Pass<'a> {
    track: &'a MovingLoadModel,
    roughness: &'a Profile,
    params: InteractionParams,
    law: ContactLaw,
    offsets: Vec<f64>,
    nw: usize,
    /// Time step h, s; unsprung mass, kg; static load P, N; h²/(6m), m/N.
    h: f64,
    m: f64,
    p: f64,
    c_f: f64,
    coeffs: Coeffs,
    states: States,
    /// The vector width of the pass over the states.
    simd: Simd,
    st: [Stencil; 2],
    /// Wheel displacement (m), velocity (m/s) and contact force (N).
    z: [f64; 2],
    v: [f64; 2],
    f: [f64; 2],
    force_n: Vec<Vec<f64>>,
    contact_lost: bool,
}

impl<'a> Pass<'a> {
    fn new(
        track: &'a MovingLoadModel,
        train: &Train,
        roughness: &'a Profile,
        params: InteractionParams,
        steps: usize,
    ) -> Self {
        let nw = params.wheels;
        let offsets: Vec<f64> = if nw == 2 {
            vec![0.0, train.wheel_spacing_m]
        } else {
            vec![0.0]
        };
        let h = params.step_m / train.speed_m_s;
        let m = train.unsprung_mass_kg;
        let p = train.static_load_n;
        Self {
            track,
            roughness,
            params,
            law: ContactLaw::new(params.contact, params.contact_stiffness_n_per_m, p),
            offsets,
            nw,
            h,
            m,
            p,
            // Wheel, exact for F linear over the step: z(h) = z + h v + (h²/m)(P/2 − F₀/3 − F₁/6),
            // v(h) = v + (h/m)(P − (F₀ + F₁)/2).
            c_f: h * h / (6.0 * m),
            coeffs: Coeffs::new(&track.lambda, &track.scale, &track.weight, |l| foh(l, h)),
            states: States::new(track.states()),
            simd: Simd::detect(),
            st: [Stencil {
                rows: [0; 4],
                n: [0.0; 4],
                local_flex: 0.0,
            }; 2],
            z: [0.0; 2],
            v: [0.0; 2],
            f: [p, if nw == 2 { p } else { 0.0 }],
            force_n: (0..nw).map(|_| Vec::with_capacity(steps + 1)).collect(),
            contact_lost: false,
        }
    }

    /// Static equilibrium at step 0: ζ_j = −g_j/λ_j with F = P.
    fn equilibrium(&mut self) {
        let (track, nw, p) = (self.track, self.nw, self.p);
        let nh = track.states();
        for w in 0..nw {
            self.st[w] = track.stencil(
                self.params.start_m + self.offsets[w],
                self.params.local_correction,
            );
        }
        let st = self.st;
        let phi = |w: usize, j: usize| {
            shape_at(&track.shapes, track.blocks, st[w].rows[0] / 2, &st[w].n, j)
        };
        let mut zeta = vec![c64::new(0.0, 0.0); nh];
        for (j, zj) in zeta.iter_mut().enumerate() {
            let mut g = c64::new(0.0, 0.0);
            for w in 0..nw {
                g += phi(w, j) * p;
            }
            g *= track.scale[j];
            *zj = -g / track.lambda[j];
            self.states.set_initial(j, *zj, g);
        }
        let d0 = self.law.compression(p);
        for a in 0..nw {
            let mut wr = 0.0;
            for (j, &zj) in zeta.iter().enumerate() {
                wr += track.weight[j] * (phi(a, j) * zj).re;
            }
            for b in 0..nw {
                wr += track.residual_between(&self.st[a], &self.st[b]) * p;
            }
            wr += self.st[a].local_flex * p;
            let x = self.params.start_m + self.offsets[a];
            self.z[a] = wr + d0 - self.roughness.height_at(x);
        }
        for w in 0..nw {
            self.force_n[w].push(self.f[w]);
        }
    }

    /// Step `n` (≥ 1): predictor, coupling, contact solve, wheel update. The modal update of
    /// this step is done at the start of the next (fused into its pass over the states).
    fn step(&mut self, n: usize) -> Result<(), InteractionError> {
        let (nw, h, m, p, c_f) = (self.nw, self.h, self.m, self.p, self.c_f);
        let xs = self.params.start_m + n as f64 * self.params.step_m;
        for w in 0..nw {
            self.st[w] = self
                .track
                .stencil(xs + self.offsets[w], self.params.local_correction);
        }
        let last = nw - 1;
        let inp = StepInput {
            nodes: [self.st[0].rows[0] / 2, self.st[last].rows[0] / 2],
            n: [self.st[0].n, self.st[last].n],
            f: self.f,
        };
        let track = self.track;
        // Predictor and coupling G_ab.
        let StepSums {
            wpred, g: mut gm, ..
        } = advance(
            &track.shapes,
            &self.coeffs,
            &mut self.states,
            &inp,
            nw == 2,
            n > 1,
            self.simd,
        );
        gm[1][0] = gm[0][1];
        let mut rhs = [0.0f64; 2];
        let (z, v, f) = (&mut self.z, &mut self.v, &mut self.f);
        for a in 0..nw {
            for (b, gab) in gm[a].iter_mut().enumerate().take(nw) {
                *gab += track.residual_between(&self.st[a], &self.st[b]);
            }
            gm[a][a] += self.st[a].local_flex + c_f;
            let zpred = z[a] + h * v[a] + h * h / m * (0.5 * p - f[a] / 3.0);
            rhs[a] = zpred - wpred[a] + self.roughness.height_at(xs + self.offsets[a]);
        }
        // δ_a = rhs_a − Σ_b G_ab F_b; solve F_a = law(δ_a).
        let fnew = solve_contact(&self.law, &gm, &rhs, f, nw, p)
            .ok_or(InteractionError::NoConvergence { x_m: xs })?;
        for a in 0..nw {
            if fnew[a] <= 0.0 {
                self.contact_lost = true;
            }
            let zpred = z[a] + h * v[a] + h * h / m * (0.5 * p - f[a] / 3.0);
            z[a] = zpred - c_f * fnew[a];
            v[a] += h / m * (p - 0.5 * (f[a] + fnew[a]));
            f[a] = fnew[a];
            self.force_n[a].push(fnew[a]);
        }
        Ok(())
    }
}

/// Runs one passage of `train` over the rail profile `roughness` (the contact-filtered
/// roughness r_f, m, positive = bump).
pub fn run(
    track: &MovingLoadModel,
    train: &Train,
    roughness: &Profile,
    params: &InteractionParams,
) -> Result<InteractionResult, InteractionError> {
    train.validate().map_err(|e| {
        out_of_range(
            "train",
            e.value,
            format!("{} must be finite and > 0", e.field),
        )
    })?;
    params.validate(track.rail_length_m, train)?;
    // The step actually used: step_m, refined so that h ≤ max_dt_s, dividing the output
    // spacing into a whole number of steps.
    let requested = params.step_m.min(train.speed_m_s * params.max_dt_s);
    let decimation = (params.output_spacing_m / requested - 1e-6).ceil().max(1.0) as usize;
    let step_m = params.output_spacing_m / decimation as f64;
    let params = InteractionParams { step_m, ..*params };
    let steps =
        ((params.end_m + params.overrun_m - params.start_m) / params.step_m).ceil() as usize;
    let mut pass = Pass::new(track, train, roughness, params, steps);
    pass.equilibrium();
    for n in 1..=steps {
        pass.step(n)?;
    }
    Ok(InteractionResult {
        step_m: params.step_m,
        dt_s: pass.h,
        start_m: params.start_m,
        offsets_m: pass.offsets,
        force_n: pass.force_n,
        contact_lost: pass.contact_lost,
        window_m: (params.window_start_m, params.window_end_m),
        static_load_n: pass.p,
        decimation,
    })
}

/// Solves F_a = law(rhs_a − Σ_b G_ab F_b), F ≥ 0, for one or two wheels by Newton's method
/// from `start`, with wheels out of contact held at zero force.
pub fn solve_contact(
    law: &ContactLaw,
    g: &[[f64; 2]; 2],
    rhs: &[f64; 2],
    start: &[f64; 2],
    nw: usize,
    scale: f64,
) -> Option<[f64; 2]> {
    let mut fv = *start;
    for _ in 0..50 {
        let mut res = [0.0f64; 2];
        let mut jac = [[0.0f64; 2]; 2];
        for a in 0..nw {
            let mut delta = rhs[a];
            for b in 0..nw {
                delta -= g[a][b] * fv[b];
            }
            let k = law.stiffness(delta);
            res[a] = fv[a] - law.force(delta);
            for b in 0..nw {
                jac[a][b] = k * g[a][b] + if a == b { 1.0 } else { 0.0 };
            }
        }
        let step = if nw == 1 {
            [res[0] / jac[0][0], 0.0]
        } else {
            let det = jac[0][0] * jac[1][1] - jac[0][1] * jac[1][0];
            [
                (jac[1][1] * res[0] - jac[0][1] * res[1]) / det,
                (jac[0][0] * res[1] - jac[1][0] * res[0]) / det,
            ]
        };
        let mut change = 0.0f64;
        for a in 0..nw {
            let new = (fv[a] - step[a]).max(0.0);
            change = change.max((new - fv[a]).abs());
            fv[a] = new;
        }
        if change <= 1e-10 * scale {
            return Some(fv);
        }
    }
    None
}
