//! Non-steady two-dimensional tangential rolling contact (docs/model.md §7.5–7.7): the paper's
//! "simple two dimensional non-steady Hertzian model", Kalker's transient rolling contact
//! reduced to a line contact of constant width.
//!
//! **Frame and discretisation.** A strip of N (odd) elements of length h, centred on the
//! contact and moving with it, x_i = (i − (N−1)/2)·h measured forward. Each time step the
//! contact advances by h along the rail (Δt = h/V), so the rail material moves back by one
//! element: the material in element i at step t was in element i + 1 at step t − 1.
//!
//! **Normal problem** (as the quasi-steady model): Hertz line contact from the instantaneous
//! wheel force, p(x) = p₀√(1 − x²/a²) averaged over each element (roughness curvature
//! neglected).
//!
//! **Elasticity.** Two quasi-identical elastic half-spaces in plane strain; relative
//! tangential surface displacement under traction q (on the rail, forward positive):
//!
//! u(x) = (2/(π E*)) ∫ q(ξ) ln(L / |x − ξ|) dξ,   E* = E / (2(1 − ν²)),
//!
//! (Johnson, *Contact Mechanics*, eq. 2.19b for one body, 2(1 − ν²)/(πE); doubled for two).
//! With piecewise-constant traction the influence coefficient of element j on the centre of i
//! is A(i − j) = (2/(πE*))·h·[ln(L/h) − κ(i − j)], κ(k) = F(k + ½) − F(k − ½),
//! F(t) = t ln|t| − t. The factor is checked by the steady state: with it Carter's stick
//! half-length c = a(1 − ξ_c R/(μa)) follows (see the tests).
//!
//! **The reference length L.** The 2D kernel defines u only up to a constant
//! (2/(πE*))·ln(L)·Q′ (Q′ = ∫q dξ): a steady state never sees it (only differences of u
//! between neighbouring elements at the same total force enter), a non-steady one does
//! whenever Q′ changes. **Choice** (default, [`strip_reference_length_m`]): L is chosen so that
//! the 2D kernel equals the 3D (Cerruti) displacement of a uniform line load spread over the
//! contact width 2b, averaged over that width, close to the load (|x| ≪ b):
//! u₃D ≈ (2(1−ν²)/(πE))·q′·[ln(4b/(e|x|)) + ν/(1−ν)], so L = (4b/e)·exp(ν/(1−ν)) — 9.0 mm for
//! 2b = 8 mm and ν = 0.3. The sensitivity to L is measured (docs/model.md §7.5–7.7).
//!
//! **Slip and friction.** Slip distance of element i in step t (rail surface relative to the
//! wheel, forward positive): S_i = −ξ_c h + u_i(t) − u_{i+1}(t − 1), where u_{i+1}(t − 1) is the
//! displacement the previous traction gave at the element the material came from. Stick:
//! S_i = 0 with |q_i| ≤ μp_i; slip: q_i = −μp_i·sign(S_i). Each step is solved with an active
//! set (Kalker's 2D algorithm): the stick elements' linear system with the slip tractions on
//! the bound, elements whose traction exceeds the bound move to slip, slip elements whose slip
//! runs with their traction move back to stick, until nothing moves. The frictional work per
//! unit area on the material in element i during the step is ½|q_i(t) + q_{i+1}(t−1)|·|S_i|,
//! and the wear of that piece of rail (K/ρ) times its sum over the passage.

use std::f64::consts::{E, PI};

use nalgebra::{DMatrix, DVector};

use super::contact::hertz_line_contact_semi_length_m;
use super::wear::{RailSamples, WearParams, WheelPassage};

/// The reference lengths the model is used with, m: below about a quarter of the contact
/// length the discrete kernel is no longer positive definite (5 mm keeps it so up to
/// 2a = 20 mm); above 1 m the constant swamps every other term.
pub const REFERENCE_LENGTH_RANGE_M: (f64, f64) = (0.005, 1.0);

/// The number of shifted strip grids a wear march may average (`WearParams::non_steady_offsets`).
pub const OFFSETS_RANGE: (usize, usize) = (1, 128);

/// The default reference length of the 2D kernel, m: L = (2w/e)·exp(ν/(1−ν)) for contact
/// width w = 2b and Poisson ratio ν (the width-averaged 3D displacement of a strip load; see
/// the module docs). 9.035 mm for w = 8 mm, ν = 0.3.
pub fn strip_reference_length_m(contact_width_m: f64, poisson: f64) -> f64 {
    2.0 * contact_width_m / E * (poisson / (1.0 - poisson)).exp()
}

/// Status of one strip element in a step.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Zone {
    /// Outside the contact (p = 0, q = 0).
    Out,
    /// Sticking (S = 0, |q| ≤ μp).
    Stick,
    /// Slipping forward-positive traction on the bound (q = +μp, S < 0).
    SlipPositive,
    /// Slipping with q = −μp (S > 0).
    SlipNegative,
}

/// How one step was solved.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub struct StepStats {
    /// Active-set passes (linear solves) this step.
    pub passes: usize,
    /// True if the active set still changed after the pass limit (the last solution is kept).
    pub unconverged: bool,
}

/// The state of the strip between steps: tractions, slips and zones of the last step, the
/// influence coefficients and cached inverses. Build once per wheel passage; a step allocates
/// nothing once every stick-zone hull length has been met, except a small matrix when the
/// stick zone has gaps.
///
/// Each step is solved for the traction change of the material, Δ_i = q_i(t) − q_{i+1}(t − 1)
/// (the element beyond the leading edge carries none): since the kernel is Toeplitz and the
/// trailing element is always outside the contact, u_{i+1}(t − 1) = (A q̃)_i with
/// q̃_i = q_{i+1}(t − 1), so S_i = −ξ_c h + (A Δ)_i. Stick: (A Δ)_i = ξ_c h; slip and outside:
/// Δ_i known (±μp_i − q̃_i, or −q̃_i).
pub struct NonSteadyContact {
    /// Element length h, m.
    h: f64,
    /// Number of elements N (odd).
    n: usize,
    /// Influence coefficients A(k), k = 0 ..= N (A(−k) = A(k)), m per Pa of traction.
    kernel: Vec<f64>,
    /// Traction of the last step, Pa.
    q: Vec<f64>,
    /// The traction change Δ being solved, Pa.
    delta: Vec<f64>,
    /// The previous traction carried with the material, q̃_i = q_{i+1}(t − 1), Pa.
    carried: Vec<f64>,
    /// Slip distance of the last step, m.
    slip: Vec<f64>,
    /// Pressure of the current step (element average), Pa.
    pressure: Vec<f64>,
    /// Frictional work per unit area of the last step, J/m².
    work: Vec<f64>,
    /// Zones of the last step.
    zones: Vec<Zone>,
    /// Zones being solved.
    trial: Vec<Zone>,
    /// Scratch: stick indices, known (slip and leaving) indices, the stick right-hand side.
    stick: Vec<usize>,
    known: Vec<usize>,
    rhs: Vec<f64>,
    /// Inverses of the Toeplitz block of a contiguous run of elements, by its length.
    inverses: Vec<Option<DMatrix<f64>>>,
    /// Scratch of the hull solve: right-hand side, solution, gap offsets.
    hull_rhs: Vec<f64>,
    hull_y: Vec<f64>,
    gaps: Vec<usize>,
    /// Scratch of the sums over elements: the Δ of `known`; the elements whose Δ the slip
    /// sums over (stick, then known) and their Δ; the slipping elements; the columns
    /// (index, coefficient) of a hull product.
    known_delta: Vec<f64>,
    sources: Vec<usize>,
    source_delta: Vec<f64>,
    slipping: Vec<usize>,
    columns: Vec<(usize, f64)>,
    /// Friction μ, creepage ξ_c, width 2b (m), E (Pa), ν, radius R (m).
    friction: f64,
    creepage: f64,
    width_m: f64,
    youngs_pa: f64,
    poisson: f64,
    radius_m: f64,
    /// Shift of the grid against the contact centre, in elements (−½ to ½).
    offset: f64,
}

/// The most active-set passes per step before giving up (never reached in the tests).
const MAX_PASSES: usize = 200;

impl NonSteadyContact {
    /// A strip of elements of length `element_m` (h, m) wide enough for a contact of
    /// semi-length `max_semi_length_m` (one spare element each side, so the trailing element
    /// is never in contact), for the contact parameters of `wear` (friction, creepage, width,
    /// E, ν), wheel radius `radius_m` and kernel reference length `reference_length_m` (L, m).
    /// Starts unloaded (q = 0).
    pub fn new(
        wear: &WearParams,
        radius_m: f64,
        element_m: f64,
        max_semi_length_m: f64,
        reference_length_m: f64,
    ) -> Self {
        let half = (max_semi_length_m / element_m).ceil() as usize + 1;
        let n = 2 * half + 1;
        let e_star = wear.youngs_modulus_pa / (2.0 * (1.0 - wear.poisson * wear.poisson));
        let g = 2.0 / (PI * e_star);
        let big_f = |t: f64| if t == 0.0 { 0.0 } else { t * t.abs().ln() - t };
        let log_l = (reference_length_m / element_m).ln();
        let kernel = (0..=n)
            .map(|k| {
                let k = k as f64;
                g * element_m * (log_l - (big_f(k + 0.5) - big_f(k - 0.5)))
            })
            .collect();
        Self {
            h: element_m,
            n,
            kernel,
            q: vec![0.0; n],
            delta: vec![0.0; n],
            carried: vec![0.0; n],
            slip: vec![0.0; n],
            pressure: vec![0.0; n],
            work: vec![0.0; n],
            zones: vec![Zone::Out; n],
            trial: vec![Zone::Out; n],
            stick: Vec::with_capacity(n),
            known: Vec::with_capacity(n),
            rhs: Vec::with_capacity(n),
            inverses: (0..=n).map(|_| None).collect(),
            hull_rhs: Vec::with_capacity(n),
            hull_y: Vec::with_capacity(n),
            gaps: Vec::with_capacity(n),
            known_delta: Vec::with_capacity(n),
            sources: Vec::with_capacity(n),
            source_delta: Vec::with_capacity(n),
            slipping: Vec::with_capacity(n),
            columns: Vec::with_capacity(n),
            friction: wear.friction,
            creepage: wear.creepage,
            width_m: wear.contact_width_m,
            youngs_pa: wear.youngs_modulus_pa,
            poisson: wear.poisson,
            radius_m,
            offset: 0.0,
        }
    }

    /// The same strip with its grid shifted by `offset` elements (−½ to ½) against the
    /// contact centre: element i's centre at (i − (N−1)/2 + offset)·h.
    pub fn with_offset(mut self, offset: f64) -> Self {
        self.offset = offset.clamp(-0.5, 0.5);
        self
    }

    /// Number of elements N.
    pub fn len(&self) -> usize {
        self.n
    }

    /// Always false (a strip has at least 3 elements).
    pub fn is_empty(&self) -> bool {
        false
    }

    /// Element length h, m.
    pub fn element_m(&self) -> f64 {
        self.h
    }

    /// Position of element `i`'s centre relative to the contact centre, m (forward positive).
    pub fn position_m(&self, i: usize) -> f64 {
        (i as f64 - (self.n - 1) as f64 / 2.0 + self.offset) * self.h
    }

    /// Traction of the last step, Pa (on the rail, forward positive).
    pub fn traction_pa(&self) -> &[f64] {
        &self.q
    }

    /// Pressure of the last step, Pa.
    pub fn pressure_pa(&self) -> &[f64] {
        &self.pressure
    }

    /// Slip distance of each element in the last step, m.
    pub fn slip_m(&self) -> &[f64] {
        &self.slip
    }

    /// Zones of the last step.
    pub fn zones(&self) -> &[Zone] {
        &self.zones
    }

    /// Frictional work per unit area on the material in element `i` during the last step,
    /// ½|q_i(t) + q_{i+1}(t − 1)|·|S_i|, J/m².
    pub fn work_j_per_m2(&self, i: usize) -> f64 {
        self.work[i]
    }

    /// Tangential force per unit width of the last step, Q′ = h Σ q_i, N/m.
    pub fn traction_per_width_n_m(&self) -> f64 {
        self.h * self.q.iter().sum::<f64>()
    }

    /// The element-averaged Hertz pressure under `force_n`, into `self.pressure`:
    /// (1/h)∫ p dx over the element's part of [−a, a], with
    /// ∫ p₀√(1 − x²/a²) dx = (p₀a/2)(s√(1 − s²) + asin s), s = x/a — continuous in a, so an
    /// element joins and leaves the contact without a jump, and h Σ p̄ = N exactly. Elements
    /// more than 2h inside the edges take the point value (the average differs by
    /// h² p″/24, < 1e-4 p₀ there).
    fn set_pressure(&mut self, force_n: f64) {
        let a = if force_n > 0.0 {
            hertz_line_contact_semi_length_m(
                force_n,
                self.width_m,
                self.radius_m,
                self.youngs_pa,
                self.poisson,
            )
        } else {
            0.0
        };
        let h = self.h;
        if a.is_nan() || a <= 0.0 {
            self.pressure.fill(0.0);
            return;
        }
        let p0 = 2.0 * force_n / self.width_m / (PI * a);
        for i in 0..self.n {
            self.pressure[i] = hertz_element_pressure_pa(self.position_m(i), h, a, p0);
        }
    }

    /// Advances the contact by one element under wheel force `force_n` (N) and solves the
    /// tangential problem of the new position.
    pub fn step(&mut self, force_n: f64) -> StepStats {
        let n = self.n;
        self.set_pressure(force_n);
        for i in 0..n {
            self.carried[i] = if i + 1 < n { self.q[i + 1] } else { 0.0 };
        }
        // Start from the previous zones, carried back one element with the material; new
        // material at the leading edge sticks.
        for i in 0..n {
            self.trial[i] = if self.pressure[i] <= 0.0 {
                Zone::Out
            } else if i + 1 < n {
                match self.zones[i + 1] {
                    Zone::Out => Zone::Stick,
                    z => z,
                }
            } else {
                Zone::Stick
            };
        }
        let tol = 1e-9 * (self.creepage * self.h).max(1e-15);
        let (passes, unconverged) = active_set(self, tol, MAX_PASSES);
        let stats = StepStats {
            passes,
            unconverged,
        };
        // Work on the material element over the step, with the traction at its two ends
        // (trapezoidal): ½|q_i(t) + q_{i+1}(t − 1)|·|S_i|. The product with one end's traction
        // alone would lose frictional power to the one-sided difference of the scheme
        // (8 % at h = 0.25 mm); the trapezoidal sum balances creep power in the steady state
        // to rounding, since the Toeplitz kernel commutes with the shift.
        close_step(
            &self.carried,
            &self.delta,
            &self.slip,
            &mut self.work,
            &mut self.q,
        );
        std::mem::swap(&mut self.zones, &mut self.trial);
        stats
    }

    /// Slip distance S_i = −ξ_c h + (A Δ)_i of the slip elements; 0 in stick and outside.
    fn compute_slip(&mut self) {
        self.sources.clear();
        self.sources.extend(self.stick.iter().chain(&self.known));
        self.source_delta.clear();
        self.source_delta
            .extend(self.sources.iter().map(|&j| self.delta[j]));
        self.slipping.clear();
        for i in 0..self.n {
            match self.trial[i] {
                Zone::Out | Zone::Stick => self.slip[i] = 0.0,
                _ => self.slipping.push(i),
            }
        }
        let base = -self.creepage * self.h;
        for rows in self.slipping.chunks(4) {
            let u = kernel_sums(
                &self.kernel,
                rows,
                &self.sources,
                &self.source_delta,
                0.0,
                false,
            );
            for (&i, u) in rows.iter().zip(u) {
                self.slip[i] = base + u;
            }
        }
    }

    /// Sets the trial traction change: on slip elements to the bound (±μp − q̃), outside the
    /// contact to −q̃, and on the stick elements the solution of
    /// A_HH Δ_H = ξ_c h − A_HK Δ_K (K the slip and leaving elements).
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
        let count = self.stick.len();
        if count == 0 {
            return;
        }
        self.rhs.clear();
        self.known_delta.clear();
        self.known_delta
            .extend(self.known.iter().map(|&j| self.delta[j]));
        let base = self.creepage * self.h;
        for rows in self.stick.chunks(4) {
            let r = kernel_sums(
                &self.kernel,
                rows,
                &self.known,
                &self.known_delta,
                base,
                true,
            );
            self.rhs.extend_from_slice(&r[..rows.len()]);
        }
        // Solve on the stick set's hull [first, last], a contiguous Toeplitz block whose
        // inverse B depends only on its length and is cached. Elements of the hull that do not
        // stick (gaps G: slip pockets) are closed by bordering: y = B (b̃ + E_G λ) with
        // b̃ = rhs on H and 0 on G, λ chosen so that y_G = 0, i.e. B_GG λ = −(B b̃)_G; then
        // (A_hull y)_H = rhs and y_H = Δ_H. Cost m² + m|G| + |G|³ instead of a fresh
        // factorisation (m³/3) whenever a gap opens.
        let first = self.stick[0];
        let m = self.stick[count - 1] + 1 - first;
        if self.inverses[m].is_none() {
            let kernel = &self.kernel;
            let a = DMatrix::from_fn(m, m, |r, c| kernel[r.abs_diff(c)]);
            self.inverses[m] = a.lu().try_inverse();
        }
        let Some(b) = self.inverses[m].as_ref() else {
            return; // singular hull block (an indefinite kernel: L far too small)
        };
        self.hull_rhs.clear();
        self.hull_rhs.resize(m, 0.0);
        for (k, &i) in self.stick.iter().enumerate() {
            self.hull_rhs[i - first] = self.rhs[k];
        }
        let bs = b.as_slice(); // column-major m × m, symmetric
        self.hull_y.clear();
        self.hull_y.resize(m, 0.0);
        self.columns.clear();
        self.columns.extend(
            self.hull_rhs
                .iter()
                .enumerate()
                .filter(|&(_, &v)| v != 0.0)
                .map(|(c, &v)| (c, v)),
        );
        add_columns(bs, m, &self.columns, &mut self.hull_y);
        self.gaps.clear();
        self.gaps.extend(
            (first..first + m)
                .filter(|&i| self.trial[i] != Zone::Stick)
                .map(|i| i - first),
        );
        let g = self.gaps.len();
        if g > 0 {
            let gaps = &self.gaps;
            let small = DMatrix::from_fn(g, g, |r, c| bs[gaps[c] * m + gaps[r]]);
            let mut lambda = DVector::from_iterator(g, gaps.iter().map(|&k| -self.hull_y[k]));
            if !small.lu().solve_mut(&mut lambda) {
                return;
            }
            self.columns.clear();
            self.columns
                .extend(self.gaps.iter().enumerate().map(|(r, &k)| (k, lambda[r])));
            add_columns(bs, m, &self.columns, &mut self.hull_y);
        }
        for &i in &self.stick {
            self.delta[i] = self.hull_y[i - first];
        }
    }
}

/// One active-set pass's view of the traction: the carried traction q̃, the change Δ being
/// solved, the pressure p (Pa) and the friction μ, element by element (2D strip or 3D patch).
pub(crate) struct Traction<'a> {
    pub carried: &'a [f64],
    pub delta: &'a [f64],
    pub pressure: &'a [f64],
    pub friction: f64,
}

impl Traction<'_> {
    /// The known traction changes of a pass into `delta` — slip elements to their bound
    /// (±μp − q̃), elements outside the contact to zero (−q̃), stick elements 0 for now — with
    /// the stick elements listed in `stick` and those with a known non-zero change in `known`.
    /// (`self.delta` is not read.)
    pub fn partition(
        &self,
        trial: &[Zone],
        delta: &mut [f64],
        stick: &mut Vec<usize>,
        known: &mut Vec<usize>,
    ) {
        stick.clear();
        known.clear();
        for (i, z) in trial.iter().enumerate() {
            let bound = self.friction * self.pressure[i];
            let d = match z {
                Zone::Out => -self.carried[i],
                Zone::SlipPositive => bound - self.carried[i],
                Zone::SlipNegative => -bound - self.carried[i],
                Zone::Stick => {
                    stick.push(i);
                    0.0
                }
            };
            delta[i] = d;
            if d != 0.0 {
                known.push(i);
            }
        }
    }

    /// Moves the `stick` elements whose traction q̃ + Δ exceeds the bound ±μp to slip on that
    /// bound (all at once); true if any moved.
    pub fn stick_to_slip(&self, stick: &[usize], trial: &mut [Zone]) -> bool {
        let mut moved = false;
        for &i in stick {
            let q = self.carried[i] + self.delta[i];
            let bound = self.friction * self.pressure[i];
            if q > bound {
                trial[i] = Zone::SlipPositive;
                moved = true;
            } else if q < -bound {
                trial[i] = Zone::SlipNegative;
                moved = true;
            }
        }
        moved
    }
}

/// One step's active-set solve as [`active_set`] drives it (2D strip and 3D patch).
pub(crate) trait ActiveSet {
    /// Solves the stick block for the trial zones.
    fn solve_stick(&mut self);
    /// Moves stick elements above their traction bound to slip; true if any moved.
    fn stick_to_slip(&mut self) -> bool;
    /// Computes the slip of the slip elements.
    fn compute_slip(&mut self);
    /// Moves slip elements whose slip runs with their traction back to stick; true if any.
    fn slip_to_stick(&mut self, tol: f64) -> bool;
}

/// Kalker's active-set iteration: solve the stick block; move every stick element above its
/// bound to slip and solve again; else move every slip element whose slip (beyond `tol`, m)
/// runs with its traction back to stick and solve again; stop when nothing moves or after
/// `max_passes`. Returns the passes and whether the zones still moved at the limit.
pub(crate) fn active_set(s: &mut impl ActiveSet, tol: f64, max_passes: usize) -> (usize, bool) {
    let mut passes = 0;
    loop {
        passes += 1;
        s.solve_stick();
        if passes >= max_passes {
            return (passes, true);
        }
        if s.stick_to_slip() {
            continue;
        }
        s.compute_slip();
        if !s.slip_to_stick(tol) {
            return (passes, false);
        }
    }
}

/// Moves the slip elements whose slip S runs with their traction (beyond `tol`, m) back to
/// stick; true if any moved.
pub(crate) fn slip_to_stick(slip: &[f64], tol: f64, trial: &mut [Zone]) -> bool {
    let mut moved = false;
    for (z, &s) in trial.iter_mut().zip(slip) {
        let wrong = match *z {
            Zone::SlipPositive => s > tol,
            Zone::SlipNegative => s < -tol,
            _ => false,
        };
        if wrong {
            *z = Zone::Stick;
            moved = true;
        }
    }
    moved
}

/// The end of a step: q = q̃ + Δ, and the work on the material over the step with the traction
/// at its two ends (trapezoidal), ½|q + q̃|·|S| (J/m²).
pub(crate) fn close_step(
    carried: &[f64],
    delta: &[f64],
    slip: &[f64],
    work: &mut [f64],
    q: &mut [f64],
) {
    for i in 0..q.len() {
        let qi = carried[i] + delta[i];
        work[i] = (0.5 * (qi + carried[i]) * slip[i]).abs();
        q[i] = qi;
    }
}

/// The Hertz line pressure p₀√(1 − x²/a²) averaged over the element of length `h` (m)
/// centred at `x` (m from the contact centre): (1/h)∫ p dx over the element's part of
/// [−a, a], with ∫ p₀√(1 − x²/a²) dx = (p₀a/2)(s√(1 − s²) + asin s), s = x/a — continuous in
/// a, so an element joins and leaves the contact without a jump, and h Σ p̄ = N exactly.
/// Elements more than 2h inside the edges take the point value (the average differs by
/// h² p″/24, < 1e-4 p₀ there). Pa.
pub fn hertz_element_pressure_pa(x: f64, h: f64, a: f64, p0: f64) -> f64 {
    let primitive = |x: f64| {
        let s = (x / a).clamp(-1.0, 1.0);
        0.5 * p0 * a * (s * (1.0 - s * s).max(0.0).sqrt() + s.asin())
    };
    if x.abs() + 0.5 * h >= a {
        if x.abs() - 0.5 * h >= a {
            0.0
        } else {
            ((primitive(x + 0.5 * h) - primitive(x - 0.5 * h)) / h).max(0.0)
        }
    } else if x.abs() + 2.0 * h >= a {
        (primitive(x + 0.5 * h) - primitive(x - 0.5 * h)) / h
    } else {
        p0 * (1.0 - (x / a) * (x / a)).sqrt()
    }
}

/// For up to four elements `rows` (i), the sums start ± Σ_t A(|i − j_t|) d_t over the elements
/// j_t of `cols` with values d_t, in the order of `cols`: start − Σ when `subtract` (the stick
/// right-hand side, ξ_c h − A_HK Δ_K), else start + Σ (the slip sum (A Δ)_i, start 0). Each
/// row is its own chain of additions in that order, the same bits as one row at a time; four
/// chains at once hide the latency of the additions.
fn kernel_sums(
    kernel: &[f64],
    rows: &[usize],
    cols: &[usize],
    values: &[f64],
    start: f64,
    subtract: bool,
) -> [f64; 4] {
    let mut r = [start; 4];
    if let &[i0, i1, i2, i3] = rows {
        for (&j, &d) in cols.iter().zip(values) {
            let t = [
                kernel[i0.abs_diff(j)] * d,
                kernel[i1.abs_diff(j)] * d,
                kernel[i2.abs_diff(j)] * d,
                kernel[i3.abs_diff(j)] * d,
            ];
            if subtract {
                for (rk, tk) in r.iter_mut().zip(t) {
                    *rk -= tk;
                }
            } else {
                for (rk, tk) in r.iter_mut().zip(t) {
                    *rk += tk;
                }
            }
        }
    } else {
        for (k, &i) in rows.iter().enumerate() {
            for (&j, &d) in cols.iter().zip(values) {
                let t = kernel[i.abs_diff(j)] * d;
                if subtract {
                    r[k] -= t;
                } else {
                    r[k] += t;
                }
            }
        }
    }
    r
}

/// y += Σ v_c B[:, c] over `columns` (c, v_c) of the column-major m × m `b`, in the order
/// given. Four columns a pass over y: each y_r still takes its terms one at a time in column
/// order (the same bits as one column at a time), with a quarter of the loads and stores of y.
fn add_columns(b: &[f64], m: usize, columns: &[(usize, f64)], y: &mut [f64]) {
    #[cfg(target_arch = "x86_64")]
    if std::arch::is_x86_feature_detected!("avx2") {
        // SAFETY: the CPU was detected to have AVX2.
        unsafe { add_columns_avx2(b, m, columns, y) };
        return;
    }
    add_columns_body(b, m, columns, y);
}

/// [`add_columns_body`] compiled for AVX2 (no FMA, so the same bits).
#[cfg(target_arch = "x86_64")]
#[target_feature(enable = "avx2")]
fn add_columns_avx2(b: &[f64], m: usize, columns: &[(usize, f64)], y: &mut [f64]) {
    add_columns_body(b, m, columns, y);
}

// Indexing five slices of length m by one index is what lets the loop vectorise.
#[allow(clippy::needless_range_loop)]
#[inline(always)]
fn add_columns_body(b: &[f64], m: usize, columns: &[(usize, f64)], y: &mut [f64]) {
    let y = &mut y[..m];
    let mut quads = columns.chunks_exact(4);
    for q in &mut quads {
        let [(c0, v0), (c1, v1), (c2, v2), (c3, v3)] = [q[0], q[1], q[2], q[3]];
        let (k0, k1, k2, k3) = (
            &b[c0 * m..][..m],
            &b[c1 * m..][..m],
            &b[c2 * m..][..m],
            &b[c3 * m..][..m],
        );
        for r in 0..m {
            let mut t = y[r];
            t += k0[r] * v0;
            t += k1[r] * v1;
            t += k2[r] * v2;
            t += k3[r] * v3;
            y[r] = t;
        }
    }
    for &(c, v) in quads.remainder() {
        for (yr, &bv) in y.iter_mut().zip(&b[c * m..][..m]) {
            *yr += bv * v;
        }
    }
}

/// Wear depth Δz (m, positive = material removed) on rail samples x = x0 + i·dx, i < count,
/// from one wheel moving from `start_m` with the contact force `force_n[n]` at
/// start_m + n·step_m (linear in between), at `speed_m_s`, with the non-steady tangential
/// contact ([`NonSteadyContact`]): the same inputs and output as
/// [`super::wear::quasi_steady_wheel_wear`], the quasi-steady route.
///
/// The strip element is h = dx / round(dx / `wear.non_steady_element_m`), so every rail
/// sample is the centre of one strip element as it passes. The contact starts unloaded
/// 4 semi-lengths before the first sample enters it (in 2D the steady state is reached once the
/// contact has rolled over its own length: the tests check Carter's solution from then on) and
/// runs until the last sample has left it. Forces beyond the ends of `force_n` are held at the
/// end values. A sample's wear is (K/ρ)·Σ |q S| over the steps it spends in the contact.
pub fn non_steady_wheel_wear(
    wear: &WearParams,
    passage: &WheelPassage<'_>,
    samples: RailSamples,
) -> Vec<f64> {
    // The slip distances per step do not depend on the speed V (Δt = h/V).
    let WheelPassage {
        force_n,
        step_m,
        radius_m,
        ..
    } = *passage;
    let RailSamples { dx_m, count, .. } = samples;
    let mut dz = vec![0.0; count];
    let positive = |v: f64| v.is_finite() && v > 0.0;
    if force_n.is_empty() || count == 0 || !positive(dx_m) || !positive(step_m) {
        return dz;
    }
    let sub = (dx_m / wear.non_steady_element_m).round().max(1.0) as usize;
    let h = dx_m / sub as f64;
    let f_max = force_n.iter().copied().fold(0.0_f64, f64::max);
    if f_max <= 0.0 {
        return dz;
    }
    let a_max = hertz_line_contact_semi_length_m(
        f_max,
        wear.contact_width_m,
        radius_m,
        wear.youngs_modulus_pa,
        wear.poisson,
    );
    let reference = wear
        .reference_length_m
        .unwrap_or_else(|| strip_reference_length_m(wear.contact_width_m, wear.poisson));
    let grids = wear.non_steady_offsets.max(1);
    for g in 0..grids {
        // Offsets centred on zero: (g + ½)/G − ½ elements.
        let offset = if grids == 1 {
            0.0
        } else {
            (g as f64 + 0.5) / grids as f64 - 0.5
        };
        let strip = NonSteadyContact::new(wear, radius_m, h, a_max, reference).with_offset(offset);
        let weight = wear.coefficient / wear.rail_density_kg_m3 / grids as f64;
        march_wheel_wear(strip, passage, samples, a_max, weight, &mut dz);
    }
    dz
}

/// A discretised non-steady tangential contact moving one element per step, as
/// [`march_wheel_wear`] drives it: the 2D strip ([`NonSteadyContact`]) or the 3D patch
/// (`physics::kalker3d`).
pub trait Marching {
    /// Advances the contact by one element under wheel force `force_n` (N).
    fn advance(&mut self, force_n: f64);
    /// Number of elements along the rolling direction (odd; the centre one at the contact
    /// centre).
    fn elements(&self) -> usize;
    /// Element length along the rolling direction, m.
    fn element_length_m(&self) -> f64;
    /// Frictional work per unit area on the material of element column `i` during the last
    /// step, averaged over the contact width, J/m².
    fn column_work_j_per_m2(&self, i: usize) -> f64;
}

impl ActiveSet for NonSteadyContact {
    fn solve_stick(&mut self) {
        NonSteadyContact::solve_stick(self);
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
        NonSteadyContact::compute_slip(self);
    }
    fn slip_to_stick(&mut self, tol: f64) -> bool {
        slip_to_stick(&self.slip, tol, &mut self.trial)
    }
}

impl Marching for NonSteadyContact {
    fn advance(&mut self, force_n: f64) {
        self.step(force_n);
    }
    fn elements(&self) -> usize {
        self.n
    }
    fn element_length_m(&self) -> f64 {
        self.h
    }
    fn column_work_j_per_m2(&self, i: usize) -> f64 {
        self.work[i]
    }
}

/// Semi-lengths (of the largest contact, `a_max`) the contact rolls before the first sample
/// enters it, so that the start transient has died out (**choice**, measured: started
/// unloaded, the 3D patch's wear is still 1.2 % below its steady value 4 semi-lengths in and
/// decays by e every ≈ 0.95 semi-length; the 2D strip's is 8e-4 at 4 and decays faster; at 16
/// both are below 1e-7, far under the 0.2 % load fluctuation of the convergence checks).
pub const SETTLE_SEMI_LENGTHS: f64 = 16.0;

/// One march of a wheel over the rail samples (see [`non_steady_wheel_wear`]): the contact
/// starts unloaded [`SETTLE_SEMI_LENGTHS`] semi-lengths (`a_max`, m) before the first sample
/// enters it and runs
/// until the last has left it; each sample at the centre of an element column gets `weight`
/// (m³/J: K/ρ, divided by the number of grids averaged) times the work on it, added to `dz`.
/// The element length must divide the sample spacing into a whole number.
pub fn march_wheel_wear<S: Marching>(
    mut strip: S,
    passage: &WheelPassage<'_>,
    samples: RailSamples,
    a_max: f64,
    weight: f64,
    dz: &mut [f64],
) {
    let WheelPassage {
        force_n,
        start_m,
        step_m,
        ..
    } = *passage;
    let RailSamples { x0_m, dx_m, count } = samples;
    let h = strip.element_length_m();
    let sub = (dx_m / h).round().max(1.0) as usize;
    let n = strip.elements();
    let half = (n - 1) / 2;
    // Fine rail index k of element i at step t: k = t − lead + i − half; sample j = k / sub.
    let lead = half + (SETTLE_SEMI_LENGTHS * a_max / h).ceil() as usize;
    let last_fine = (count - 1) * sub;
    let steps = last_fine + lead + half + 1;
    let last = (force_n.len() - 1) as f64;
    for t in 0..steps {
        let centre = x0_m + (t as f64 - lead as f64) * h;
        let pos = ((centre - start_m) / step_m).clamp(0.0, last);
        let k0 = pos.floor() as usize;
        let k1 = (k0 + 1).min(force_n.len() - 1);
        let frac = pos - k0 as f64;
        let f = force_n[k0] + (force_n[k1] - force_n[k0]) * frac;
        strip.advance(f);
        for i in 0..n {
            let k = t as i64 - lead as i64 + i as i64 - half as i64;
            if k < 0 || k as usize > last_fine || !(k as usize).is_multiple_of(sub) {
                continue;
            }
            let w = strip.column_work_j_per_m2(i);
            if w != 0.0 {
                dz[k as usize / sub] += weight * w;
            }
        }
    }
}
