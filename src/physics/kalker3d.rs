//! Non-steady three-dimensional tangential rolling contact (docs/model.md §7.6): Kalker's exact
//! (Boussinesq–Cerruti) theory for the model's contact patch, the ground truth the 2D strip
//! ([`super::transient`]) and the default tangential model are held to.
//!
//! **Patch.** A rectangle of length 2a along the rail (a from the Hertz line contact of the
//! instantaneous force, as in 2D) and width 2b (`WearParams::contact_width_m`), with pressure
//! p(x, y) = p̄(x)·g(y): p̄ the element-averaged Hertz line pressure of the 2D model
//! ([`super::transient::hertz_element_pressure_pa`]) and g the lateral distribution with mean 1
//! over the width — uniform (the 2D model's own patch) or elliptic, g = (4/π)√(1 − y²/b²)
//! (**default**: a real contact's pressure falls to zero at its lateral edges), averaged over
//! each lateral element. For the creep-force check a Hertz ellipse is available too.
//!
//! **Grid.** N (odd) × M elements of h × (2b/M), moving with the contact one element h per
//! step, as in 2D: the material in element (i, j) at step t was in (i + 1, j) at t − 1.
//!
//! **Elasticity.** Two quasi-identical half-spaces; the relative longitudinal surface
//! displacement under longitudinal traction q (Cerruti; Johnson, *Contact Mechanics*, §3.8,
//! doubled for two bodies):
//!
//! u(x, y) = (1/(πG)) ∫∫ q(ξ, η) [(1 − ν)/ρ + ν (x − ξ)²/ρ³] dξ dη,  G = E/(2(1 + ν)).
//!
//! With piecewise-constant traction the influence coefficient of an element on another's centre
//! is the integral over the source rectangle, in closed form from the primitive
//! P(ξ, η) = (1 − ν) ξ asinh(η/|ξ|) + η asinh(ξ/|η|) (∂²P/∂ξ∂η is the bracket above), summed
//! over the four corners. Integrated along y this kernel becomes the 2D one, so the 2D strip
//! is the limit of an infinitely wide patch (a test checks it).
//!
//! **What is left out (stated).** Lateral traction: the Cerruti coupling term ν(x − ξ)(y − η)/ρ³
//! gives a lateral displacement under longitudinal traction; with zero lateral creepage and
//! spin, Kalker's full theory would let it raise a small lateral traction, which changes the
//! longitudinal force by well under 1 % for ν = 0.3 (Kalker's C₂₃-type couplings vanish without
//! spin). Here the lateral traction is zero and only the longitudinal slip is solved.
//! Normal–tangential coupling vanishes for quasi-identical materials.
//!
//! **Slip and friction**, the active set and the frictional work are the 2D model's, element by
//! element: S = −ξ_c h + u(t) − u(t − 1) of the same material, stick S = 0 with |q| ≤ μp, slip
//! q = −μp·sign(S); each step starts from the last step's zones in the contact frame (where the
//! stick/slip boundary stands still), and the Cholesky factor of the stick block is kept while
//! the stick set does not change.

use std::f64::consts::PI;

use nalgebra::{DMatrix, DVector};

use super::contact::hertz_line_contact_semi_length_m;
use super::transient::{
    ActiveSet, Marching, Traction, Zone, active_set, close_step, hertz_element_pressure_pa,
    march_wheel_wear, slip_to_stick,
};
pub use super::wear::{DEFAULT_LATERAL_ELEMENTS, LATERAL_ELEMENTS_RANGE, WidthPressure};
use super::wear::{RailSamples, WearParams, WheelPassage};

/// The patch's outline and pressure, as [`Contact3d`] computes it each step.
#[derive(Clone, Copy, Debug, PartialEq)]
enum Shape {
    /// The model's patch: Hertz line pressure along x, `WidthPressure` across.
    Strip(WidthPressure),
    /// A Hertz ellipse of semi-axes a = `semi_length_m` (m) along the rail and b (half the
    /// contact width) across, p₀ = 3F/(2πab).
    Ellipse { semi_length_m: f64 },
}

/// The 3D non-steady contact between steps (see the module docs). Build once per wheel
/// passage.
pub struct Contact3d {
    /// Element length along the rail h, m, and across dy, m.
    h: f64,
    dy: f64,
    /// Elements along (N, odd) and across (M).
    nx: usize,
    ny: usize,
    /// Influence coefficients of element (i′, j′) on (i, j) at
    /// kernel[((i − i′ + N)·M + j)·M + j′], m/Pa (the rows are staggered, so the x distance
    /// depends on both rows).
    kernel: Vec<f64>,
    /// Shift of row j's elements along the rail, in elements (−½ to ½, mean 0).
    stagger: Vec<f64>,
    /// Shift of the whole grid along the rail, in elements (−½ to ½; see [`Self::with_offset`]).
    offset: f64,
    /// Per element (index i·M + j): traction, traction change, carried traction, slip,
    /// pressure, work of the last step.
    q: Vec<f64>,
    delta: Vec<f64>,
    carried: Vec<f64>,
    slip: Vec<f64>,
    pressure: Vec<f64>,
    work: Vec<f64>,
    zones: Vec<Zone>,
    trial: Vec<Zone>,
    /// Lateral pressure factor g_j (mean 1 over the width).
    lateral: Vec<f64>,
    /// Stick and known (slip, leaving) element lists of the pass.
    stick: Vec<usize>,
    known: Vec<usize>,
    /// The stick set the cached factor belongs to, and the factor.
    factored: Vec<usize>,
    factor: Option<nalgebra::Cholesky<f64, nalgebra::Dyn>>,
    /// Linear solves and factorisations so far (diagnostics).
    solves: usize,
    factorisations: usize,
    shape: Shape,
    friction: f64,
    creepage: f64,
    width_m: f64,
    youngs_pa: f64,
    poisson: f64,
    radius_m: f64,
}

/// Row shifts along the rail, in elements: a permutation of the equispaced set
/// (k + ½)/M − ½ (mean 0), neighbouring rows far apart (stride the integer nearest 0.618·M
/// that is coprime with M); all 0 when not `staggered`.
///
/// **Why stagger.** A grid moving one element per step pins the stick/slip boundary of each
/// row to an element edge; a load fluctuation of 0.1–1 %, as a passage has, moves the true
/// boundary by a fraction of an element, so an unstaggered grid answers with a frozen boundary
/// and the wear response does not converge at those amplitudes (docs/model.md §7.6). With the
/// rows shifted against each other the boundary crosses an element edge in some row for any
/// small change: the width-averaged wear follows the boundary in steps of h/M.
fn row_stagger(m: usize, staggered: bool) -> Vec<f64> {
    if !staggered || m < 2 {
        return vec![0.0; m];
    }
    let gcd = |mut a: usize, mut b: usize| {
        while b != 0 {
            (a, b) = (b, a % b);
        }
        a
    };
    let mut stride = ((0.618 * m as f64).round() as usize).max(1);
    while gcd(stride, m) != 1 {
        stride += 1;
    }
    (0..m)
        .map(|j| ((j * stride) % m) as f64 / m as f64 + 0.5 / m as f64 - 0.5)
        .collect()
}

/// The most active-set passes per step before the last solution is kept.
const MAX_PASSES: usize = 100;

/// ∫∫ over a rectangle of [(1 − ν)/ρ + ν x²/ρ³] from its corner primitive
/// P(ξ, η) = (1 − ν) ξ asinh(η/|ξ|) + η asinh(ξ/|η|) (each term 0 where its factor is 0).
fn primitive(xi: f64, eta: f64, nu: f64) -> f64 {
    let t1 = if xi == 0.0 {
        0.0
    } else {
        (1.0 - nu) * xi * (eta / xi.abs()).asinh()
    };
    let t2 = if eta == 0.0 {
        0.0
    } else {
        eta * (xi / eta.abs()).asinh()
    };
    t1 + t2
}

/// Relative longitudinal displacement at (x, y) per unit longitudinal traction on the
/// rectangle [−hx/2, hx/2] × [−hy/2, hy/2], m/Pa (two quasi-identical half-spaces of Young's
/// modulus `youngs_pa` and Poisson ratio `nu`).
pub fn cerruti_rectangle_m_per_pa(
    x: f64,
    y: f64,
    hx: f64,
    hy: f64,
    youngs_pa: f64,
    nu: f64,
) -> f64 {
    let g = youngs_pa / (2.0 * (1.0 + nu));
    let (x1, x2) = (x - 0.5 * hx, x + 0.5 * hx);
    let (y1, y2) = (y - 0.5 * hy, y + 0.5 * hy);
    let corners = primitive(x2, y2, nu) - primitive(x1, y2, nu) - primitive(x2, y1, nu)
        + primitive(x1, y1, nu);
    corners / (PI * g)
}

impl Contact3d {
    /// The model's patch (Hertz line along x, `width` across `lateral_elements` elements) with
    /// elements of length `element_m` (h, m) along the rail, wide enough for semi-length
    /// `max_semi_length_m` plus one spare element each side; contact parameters from `wear`,
    /// wheel radius `radius_m`. Starts unloaded.
    pub fn new(
        wear: &WearParams,
        radius_m: f64,
        element_m: f64,
        max_semi_length_m: f64,
        lateral_elements: usize,
        width: WidthPressure,
        staggered: bool,
    ) -> Self {
        Self::build(
            wear,
            radius_m,
            element_m,
            max_semi_length_m,
            lateral_elements,
            Shape::Strip(width),
            staggered,
        )
    }

    /// A Hertz ellipse of semi-axes `semi_length_m` (a, along the rail) and half the contact
    /// width of `wear` (b) instead of the model's patch: the shape Kalker's creepage
    /// coefficients are tabulated for (the creep-force check).
    pub fn ellipse(
        wear: &WearParams,
        element_m: f64,
        semi_length_m: f64,
        lateral_elements: usize,
        staggered: bool,
    ) -> Self {
        Self::build(
            wear,
            1.0,
            element_m,
            semi_length_m,
            lateral_elements,
            Shape::Ellipse { semi_length_m },
            staggered,
        )
    }

    fn build(
        wear: &WearParams,
        radius_m: f64,
        element_m: f64,
        max_semi_length_m: f64,
        lateral_elements: usize,
        shape: Shape,
        staggered: bool,
    ) -> Self {
        let half = (max_semi_length_m / element_m).ceil() as usize + 1;
        let nx = 2 * half + 1;
        let ny = lateral_elements.clamp(LATERAL_ELEMENTS_RANGE.0, LATERAL_ELEMENTS_RANGE.1);
        let dy = wear.contact_width_m / ny as f64;
        let stagger = row_stagger(ny, staggered);
        let mut kernel = vec![0.0; (2 * nx + 1) * ny * ny];
        for di in 0..=2 * nx {
            for j in 0..ny {
                for jp in 0..ny {
                    let x = (di as f64 - nx as f64 + stagger[j] - stagger[jp]) * element_m;
                    kernel[(di * ny + j) * ny + jp] = cerruti_rectangle_m_per_pa(
                        x,
                        j.abs_diff(jp) as f64 * dy,
                        element_m,
                        dy,
                        wear.youngs_modulus_pa,
                        wear.poisson,
                    );
                }
            }
        }
        let b = 0.5 * wear.contact_width_m;
        let lateral = (0..ny)
            .map(|j| {
                let (y1, y2) = (-b + j as f64 * dy, -b + (j + 1) as f64 * dy);
                match shape {
                    Shape::Strip(WidthPressure::Uniform) => 1.0,
                    // (1/dy)∫ (4/π)√(1 − y²/b²) dy = (2b/(π dy))[s√(1−s²) + asin s], s = y/b.
                    Shape::Strip(WidthPressure::Elliptic) => {
                        let f = |y: f64| {
                            let s = (y / b).clamp(-1.0, 1.0);
                            s * (1.0 - s * s).max(0.0).sqrt() + s.asin()
                        };
                        2.0 * b / (PI * dy) * (f(y2) - f(y1))
                    }
                    Shape::Ellipse { .. } => 1.0,
                }
            })
            .collect();
        let n = nx * ny;
        Self {
            h: element_m,
            dy,
            nx,
            ny,
            kernel,
            stagger,
            offset: 0.0,
            q: vec![0.0; n],
            delta: vec![0.0; n],
            carried: vec![0.0; n],
            slip: vec![0.0; n],
            pressure: vec![0.0; n],
            work: vec![0.0; n],
            zones: vec![Zone::Out; n],
            trial: vec![Zone::Out; n],
            lateral,
            stick: Vec::with_capacity(n),
            known: Vec::with_capacity(n),
            factored: Vec::new(),
            factor: None,
            solves: 0,
            factorisations: 0,
            shape,
            friction: wear.friction,
            creepage: wear.creepage,
            width_m: wear.contact_width_m,
            youngs_pa: wear.youngs_modulus_pa,
            poisson: wear.poisson,
            radius_m,
        }
    }

    /// The same patch with its whole grid shifted by `offset` elements (−½ to ½) against the
    /// contact centre, on top of the row stagger (the shifted-grid average of
    /// [`kalker3d_wheel_wear`]).
    pub fn with_offset(mut self, offset: f64) -> Self {
        self.offset = offset.clamp(-0.5, 0.5);
        self
    }

    /// Elements along the rail N and across M.
    pub fn grid(&self) -> (usize, usize) {
        (self.nx, self.ny)
    }

    /// Element (i, j)'s centre, m from the contact centre (x forward, y across).
    pub fn position_m(&self, i: usize, j: usize) -> (f64, f64) {
        (
            (i as f64 - (self.nx - 1) as f64 / 2.0 + self.stagger[j] + self.offset) * self.h,
            -0.5 * self.width_m + (j as f64 + 0.5) * self.dy,
        )
    }

    /// Traction of the last step, Pa, element (i, j) at i·M + j.
    pub fn traction_pa(&self) -> &[f64] {
        &self.q
    }

    /// Pressure of the last step, Pa, element (i, j) at i·M + j.
    pub fn pressure_pa(&self) -> &[f64] {
        &self.pressure
    }

    /// Zones of the last step, element (i, j) at i·M + j.
    pub fn zones(&self) -> &[Zone] {
        &self.zones
    }

    /// Tangential force of the last step, Σ q h dy, N.
    pub fn tangential_force_n(&self) -> f64 {
        self.q.iter().sum::<f64>() * self.h * self.dy
    }

    /// Normal force of the last step, Σ p h dy, N.
    pub fn normal_force_n(&self) -> f64 {
        self.pressure.iter().sum::<f64>() * self.h * self.dy
    }

    /// Linear solves and Cholesky factorisations so far.
    pub fn solve_counts(&self) -> (usize, usize) {
        (self.solves, self.factorisations)
    }

    fn influence(&self, e: usize, f: usize) -> f64 {
        let ny = self.ny;
        let (ie, je) = (e / ny, e % ny);
        let (i_f, jf) = (f / ny, f % ny);
        self.kernel[((ie + self.nx - i_f) * ny + je) * ny + jf]
    }

    fn set_pressure(&mut self, force_n: f64) {
        self.pressure.fill(0.0);
        if force_n.is_nan() || force_n <= 0.0 {
            return;
        }
        let h = self.h;
        match self.shape {
            Shape::Strip(_) => {
                let a = hertz_line_contact_semi_length_m(
                    force_n,
                    self.width_m,
                    self.radius_m,
                    self.youngs_pa,
                    self.poisson,
                );
                if a.is_nan() || a <= 0.0 {
                    return;
                }
                let p0 = 2.0 * force_n / self.width_m / (PI * a);
                for i in 0..self.nx {
                    for j in 0..self.ny {
                        let x = self.position_m(i, j).0;
                        self.pressure[i * self.ny + j] =
                            hertz_element_pressure_pa(x, h, a, p0) * self.lateral[j];
                    }
                }
            }
            Shape::Ellipse { semi_length_m: a } => {
                // p = p₀√(1 − x²/a² − y²/b²), p₀ = 3F/(2πab); each row a Hertz line of
                // local semi-length a√(1 − y²/b²) and peak p₀√(1 − y²/b²), averaged along x.
                let b = 0.5 * self.width_m;
                let p0 = 3.0 * force_n / (2.0 * PI * a * b);
                for j in 0..self.ny {
                    let y = self.position_m(0, j).1;
                    let r = (1.0 - (y / b).powi(2)).max(0.0).sqrt();
                    if r <= 0.0 {
                        continue;
                    }
                    for i in 0..self.nx {
                        let x = self.position_m(i, j).0;
                        self.pressure[i * self.ny + j] =
                            hertz_element_pressure_pa(x, h, a * r, p0 * r);
                    }
                }
            }
        }
    }

    /// Advances the contact by one element under wheel force `force_n` (N) and solves the
    /// tangential problem of the new position; returns the active-set passes used.
    pub fn step(&mut self, force_n: f64) -> usize {
        let (nx, ny) = (self.nx, self.ny);
        self.set_pressure(force_n);
        for i in 0..nx {
            for j in 0..ny {
                self.carried[i * ny + j] = if i + 1 < nx {
                    self.q[(i + 1) * ny + j]
                } else {
                    0.0
                };
            }
        }
        // Warm start in the contact frame: last step's zones where the element is still
        // loaded; elements that join the contact stick.
        for e in 0..nx * ny {
            self.trial[e] = if self.pressure[e] <= 0.0 {
                Zone::Out
            } else {
                match self.zones[e] {
                    Zone::Out => Zone::Stick,
                    z => z,
                }
            };
        }
        let tol = 1e-9 * (self.creepage * self.h).max(1e-15);
        let (passes, _) = active_set(self, tol, MAX_PASSES);
        close_step(
            &self.carried,
            &self.delta,
            &self.slip,
            &mut self.work,
            &mut self.q,
        );
        std::mem::swap(&mut self.zones, &mut self.trial);
        passes
    }

    /// Slip S = −ξ_c h + (A Δ)_e of the slip elements; 0 in stick and outside.
    fn compute_slip(&mut self) {
        let base = -self.creepage * self.h;
        for e in 0..self.nx * self.ny {
            self.slip[e] = match self.trial[e] {
                Zone::Out | Zone::Stick => 0.0,
                _ => {
                    let mut u = base;
                    for &f in self.stick.iter().chain(&self.known) {
                        u += self.influence(e, f) * self.delta[f];
                    }
                    u
                }
            };
        }
    }

    /// The trial traction change: slip elements on the bound, elements outside to zero, and
    /// the stick block solved, A_SS Δ_S = ξ_c h − A_SK Δ_K.
    fn solve_stick(&mut self) {
        Traction {
            carried: &self.carried,
            delta: &[],
            pressure: &self.pressure,
            friction: self.friction,
        }
        .partition(
            &self.trial,
            &mut self.delta,
            &mut self.stick,
            &mut self.known,
        );
        let m = self.stick.len();
        if m == 0 {
            return;
        }
        let base = self.creepage * self.h;
        let mut rhs = DVector::from_iterator(
            m,
            self.stick.iter().map(|&s| {
                let mut r = base;
                for &k in &self.known {
                    r -= self.influence(s, k) * self.delta[k];
                }
                r
            }),
        );
        if self.factor.is_none() || self.factored != self.stick {
            let a = DMatrix::from_fn(m, m, |r, c| self.influence(self.stick[r], self.stick[c]));
            self.factor = a.cholesky();
            self.factored.clone_from(&self.stick);
            self.factorisations += 1;
        }
        self.solves += 1;
        let Some(factor) = self.factor.as_ref() else {
            return; // not positive definite: cannot happen for the Cerruti kernel
        };
        factor.solve_mut(&mut rhs);
        for (k, &s) in self.stick.iter().enumerate() {
            self.delta[s] = rhs[k];
        }
    }
}

impl ActiveSet for Contact3d {
    fn solve_stick(&mut self) {
        Contact3d::solve_stick(self);
    }
    fn stick_to_slip(&mut self) -> bool {
        Traction {
            carried: &self.carried,
            delta: &self.delta,
            pressure: &self.pressure,
            friction: self.friction,
        }
        .stick_to_slip(&self.stick, &mut self.trial)
    }
    fn compute_slip(&mut self) {
        Contact3d::compute_slip(self);
    }
    fn slip_to_stick(&mut self, tol: f64) -> bool {
        slip_to_stick(&self.slip, tol, &mut self.trial)
    }
}

impl Marching for Contact3d {
    fn advance(&mut self, force_n: f64) {
        self.step(force_n);
    }
    fn elements(&self) -> usize {
        self.nx
    }
    fn element_length_m(&self) -> f64 {
        self.h
    }
    fn column_work_j_per_m2(&self, i: usize) -> f64 {
        self.work[i * self.ny..(i + 1) * self.ny]
            .iter()
            .sum::<f64>()
            / self.ny as f64
    }
}

/// Wear depth Δz (m) at `samples` from one wheel's `passage` with the 3D non-steady contact
/// (the same inputs and output as the other routes of `physics::passage::wheel_wear`): the
/// element along the rail divides the sample spacing as in 2D (`wear.non_steady_element_m`),
/// `wear.lateral_elements` across, `wear.width_pressure` across the width, the wear averaged
/// over `wear.non_steady_offsets` shifted grids. A sample's wear is
/// (K/ρ) times the width-averaged frictional work on its material.
pub fn kalker3d_wheel_wear(
    wear: &WearParams,
    passage: &WheelPassage<'_>,
    samples: RailSamples,
) -> Vec<f64> {
    let mut dz = vec![0.0; samples.count];
    let positive = |v: f64| v.is_finite() && v > 0.0;
    if passage.force_n.is_empty()
        || samples.count == 0
        || !positive(samples.dx_m)
        || !positive(passage.step_m)
    {
        return dz;
    }
    let sub = (samples.dx_m / wear.non_steady_element_m).round().max(1.0);
    let h = samples.dx_m / sub;
    let f_max = passage.force_n.iter().copied().fold(0.0_f64, f64::max);
    if f_max <= 0.0 {
        return dz;
    }
    let a_max = hertz_line_contact_semi_length_m(
        f_max,
        wear.contact_width_m,
        passage.radius_m,
        wear.youngs_modulus_pa,
        wear.poisson,
    );
    // Shifted grids as in 2D (`wear.non_steady_offsets`), each offset by (g + ½)/(G·M) − ½/M
    // elements so that with the row stagger the G·M rows' boundaries fall on a regular
    // 1/(G·M) grid.
    let grids = wear.non_steady_offsets.max(1);
    let rows = wear
        .lateral_elements
        .clamp(LATERAL_ELEMENTS_RANGE.0, LATERAL_ELEMENTS_RANGE.1);
    let weight = wear.coefficient / wear.rail_density_kg_m3 / grids as f64;
    for g in 0..grids {
        let offset = if grids == 1 {
            0.0
        } else {
            (g as f64 + 0.5) / (grids * rows) as f64 - 0.5 / rows as f64
        };
        let patch = Contact3d::new(
            wear,
            passage.radius_m,
            h,
            a_max,
            rows,
            wear.width_pressure,
            wear.staggered_rows,
        )
        .with_offset(offset);
        march_wheel_wear(patch, passage, samples, a_max, weight, &mut dz);
    }
    dz
}
