//! Analytic receptance of an infinite Timoshenko beam, free, on a continuous (Winkler)
//! foundation, or on discrete supports — the independent route used to test the FE track model
//! (docs/model.md §3 and Appendix; Thompson, *Railway Noise and Vibration*, ch. 3).
//!
//! # Conventions
//!
//! SI units. Time dependence `e^{iωt}`; vertical displacement and force both positive
//! **downward**, so a receptance (displacement / force, m/N) has a positive real part at low
//! frequency on a supported beam.
//!
//! # Free beam (optionally on a foundation of stiffness `s` per length)
//!
//! With `EI* = E(1+iη)I`, `κGA* = κG(1+iη)A`, `m = ρA` and rotary inertia `ρI`, waves
//! `e^{−ikx}` satisfy the dispersion relation, a quadratic in `k²`:
//!
//! ```text
//! κGA*·EI*·k⁴ − [κGA*·ρI·ω² + (mω² − s)·EI*]·k² − (mω² − s)(κGA* − ρIω²) = 0
//! ```
//!
//! Its two roots are written `k_p²` (the propagating, bending wave) and `−k_d²` (the decaying,
//! near-field wave). The point-to-point receptance between two points a distance `x` apart is
//!
//! ```text
//! G(x) = f_p e^{−i k_p |x|} + f_d e^{−k_d |x|}
//! f_p  = −i (EI* k_p² + κGA* − ρIω²) / [2 κGA* EI* k_p (k_p² + k_d²)]
//! f_d  =  −(κGA* − ρIω² − EI* k_d²) / [2 κGA* EI* k_d (k_p² + k_d²)]
//! ```
//!
//! (the residues of the wavenumber-domain receptance `(EI*k² + κGA* − ρIω²)/P(k)`, `P` the
//! dispersion polynomial above, at its poles in the lower half plane).
//!
//! **Root selection.** Each square root is taken so that the wave it describes radiates away
//! from the force or decays with distance: `Im k_p ≤ 0` and `Re k_d ≥ 0`. With any damping
//! (`η > 0` or a damped foundation) no root lies on the real `k` axis and this rule is
//! unambiguous; it is the radiation condition of the passive system. For an undamped beam the
//! tie (a root exactly on the axis) is broken towards an outgoing wave of positive phase
//! velocity (`Re k_p > 0`, `Im k_d > 0`), the limit of the damped rule as `η → 0`. Of the two
//! roots in `k²`, the one with the larger real part is called `k_p²`; the receptance does not
//! depend on that labelling (swapping the roots maps `f_p e^{−ik_p|x|}` onto `f_d e^{−k_d|x|}`).
//!
//! **Above the shear cut-on** `ω_c = √(κGA/ρI)` (≈ 5.1 kHz for UIC60) the second root `−k_d²`
//! also becomes (nearly) positive and the second wave propagates. The same formulas are kept:
//! `k_d` is then nearly imaginary, chosen with `Re k_d ≥ 0`, so that `e^{−k_d|x|}` is an
//! outgoing, slowly decaying wave; nothing in the formulas divides by `κGA − ρIω²`, so the
//! cut-on itself is finite for `η > 0`. (With `η = 0` exactly *at* the cut-on, or with an
//! undamped foundation exactly at `mω² = s`, one root is `k² = 0` and the formulas give 0/0:
//! the result is then non-finite.)
//!
//! # Discrete supports
//!
//! Supports at `x_n`, each of dynamic stiffness `D_n(ω)` ([`Support::dynamic_stiffness`]) act
//! on the rail with forces `−D_n u_n`. With a unit force at `x_F`, the support displacements
//! solve the dense complex system (LU with partial pivoting)
//!
//! ```text
//! u_m + Σ_n G(x_m − x_n) D_n u_n = G(x_m − x_F),        m = 1…N
//! ```
//!
//! and the receptance at `x` is `u(x) = G(x − x_F) − Σ_n G(x − x_n) D_n u_n`. The result is
//! reciprocal (`u(x_b)` for a force at `x_a` equals `u(x_a)` for a force at `x_b`) because
//! `D (I + G D)⁻¹ = (D⁻¹ + G)⁻¹` is symmetric. The beam is infinite and free beyond the
//! supports given.
//!
//! # Usage note: comparison with the FE model
//!
//! The FE track model damps the rail with stiffness-proportional damping `C_r = β K_r`,
//! `β = η_r/(2π·1000 Hz)` (docs/model.md §1). At angular frequency `ω` that is exactly a complex
//! stiffness `K_r(1 + iωβ)`, i.e. `E → E(1+iη)`, `κG → κG(1+iη)` with a frequency-dependent
//! loss factor `η = η_r·f/1000 Hz`. To compare like with like, pass
//! `beam.with_loss_factor(stiffness_proportional_loss_factor(η_r, 1000.0, ω))` at each
//! frequency, not the constant `η_r`.
//!
//! Also note that shear flexibility is not small for rail (`κ = 0.4`): statically, on a
//! Winkler foundation `s`, the Timoshenko point receptance is `α(1+e)/(2s√(2+e))` with
//! `α = (s/EI)^¼`, `e = √(sEI)/κGA`, i.e. 6.1 % above the Euler value `β/(2s)` for UIC60 on
//! the soft-pad track (`s = 6.67e7 N/m²`).
//!
//! Cost: one call with `N` supports is `N²/2` Green's-function evaluations and one `N × N`
//! complex LU; 49 supports × 1000 frequencies take ≈ 0.25 s in a release build.

use nalgebra::{DMatrix, DVector};
use num_complex::Complex;
use std::f64::consts::PI;

/// Complex double, the scalar of every receptance here.
type C64 = Complex<f64>;

/// Why an analytic receptance could not be computed.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum AnalyticError {
    /// A beam, support or frequency parameter is non-finite or outside its physical range.
    #[error("invalid parameter `{name}` = {value}: {requirement}")]
    InvalidParameter {
        /// Name of the offending field or argument.
        name: &'static str,
        /// Its value.
        value: f64,
        /// What it must satisfy.
        requirement: &'static str,
    },
    /// A position (support, force or response point) is not finite.
    #[error("{what} position #{index} is not finite: {value} m")]
    InvalidPosition {
        /// Which kind of position: "support", "force" or "response".
        what: &'static str,
        /// Index in the caller's slice (0 for the force position).
        index: usize,
        /// Its value, m.
        value: f64,
    },
    /// The support system `I + G·D` has an exactly zero pivot.
    #[error("the discrete-support system is singular at omega = {omega} rad/s")]
    SingularSystem {
        /// Angular frequency, rad/s.
        omega: f64,
    },
    /// An intermediate quantity or the result is not finite (e.g. an undamped support exactly
    /// at its sleeper resonance, or an undamped beam exactly at its shear cut-on).
    #[error("non-finite {quantity} at omega = {omega} rad/s")]
    NonFiniteResult {
        /// What became non-finite.
        quantity: &'static str,
        /// Angular frequency, rad/s.
        omega: f64,
    },
}

/// Rail as a Timoshenko beam (vertical bending), with hysteretic (structural) damping
/// `E → E(1+iη)`, `κG → κG(1+iη)`; the inertia terms `ρA`, `ρI` are undamped.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct TimoshenkoBeam {
    /// Young's modulus `E`, Pa.
    pub youngs_modulus_pa: f64,
    /// Shear modulus `G`, Pa.
    pub shear_modulus_pa: f64,
    /// Timoshenko shear coefficient `κ`, dimensionless.
    pub shear_coefficient: f64,
    /// Density `ρ`, kg/m³.
    pub density_kg_m3: f64,
    /// Cross-section area `A`, m².
    pub area_m2: f64,
    /// Second moment of area `I` (vertical bending), m⁴.
    pub second_moment_m4: f64,
    /// Loss factor `η` of both the bending and the shear stiffness, dimensionless, `≥ 0`.
    /// See the module's usage note for the frequency-dependent value that matches the FE
    /// model's stiffness-proportional damping.
    pub loss_factor: f64,
}

impl TimoshenkoBeam {
    /// UIC60 rail, docs/model.md §1: `E = 2.1e11 Pa`, `ν = 0.3` so `G = E/(2(1+ν)) = 8.077e10 Pa`,
    /// `κ = 0.4`, `ρ = 7850 kg/m³`, `A = 7.687e-3 m²` (60.34 kg/m), `I = 3.055e-5 m⁴`,
    /// `η = 0.02`.
    #[must_use]
    pub fn uic60() -> Self {
        let youngs_modulus_pa = 2.1e11;
        let poisson_ratio = 0.3;
        Self {
            youngs_modulus_pa,
            shear_modulus_pa: youngs_modulus_pa / (2.0 * (1.0 + poisson_ratio)),
            shear_coefficient: 0.4,
            density_kg_m3: 7850.0,
            area_m2: 7.687e-3,
            second_moment_m4: 3.055e-5,
            loss_factor: 0.02,
        }
    }

    /// The same beam with loss factor `η` (dimensionless) replaced.
    #[must_use]
    pub fn with_loss_factor(self, loss_factor: f64) -> Self {
        Self {
            loss_factor,
            ..self
        }
    }

    /// Mass per length `m = ρA`, kg/m.
    #[must_use]
    pub fn mass_per_length(&self) -> f64 {
        self.density_kg_m3 * self.area_m2
    }

    /// Rotary inertia per length `ρI`, kg m.
    #[must_use]
    pub fn rotary_inertia_per_length(&self) -> f64 {
        self.density_kg_m3 * self.second_moment_m4
    }

    /// Complex bending stiffness `EI* = E(1+iη)I`, N m².
    #[must_use]
    pub fn bending_stiffness(&self) -> Complex<f64> {
        Complex::new(1.0, self.loss_factor) * (self.youngs_modulus_pa * self.second_moment_m4)
    }

    /// Complex shear stiffness `κGA* = κG(1+iη)A`, N.
    #[must_use]
    pub fn shear_stiffness(&self) -> Complex<f64> {
        Complex::new(1.0, self.loss_factor)
            * (self.shear_coefficient * self.shear_modulus_pa * self.area_m2)
    }

    /// Shear cut-on angular frequency `ω_c = √(κGA/ρI)` of the undamped beam, rad/s
    /// (≈ 3.2e4 rad/s, 5.1 kHz, for UIC60). Above it the second wave propagates.
    #[must_use]
    pub fn shear_cut_on_omega(&self) -> f64 {
        (self.shear_coefficient * self.shear_modulus_pa * self.area_m2
            / self.rotary_inertia_per_length())
        .sqrt()
    }

    /// Checks that every field is finite, the stiffnesses, inertias and dimensions are
    /// positive and the loss factor is non-negative (a passive beam: the root selection
    /// relies on it).
    ///
    /// # Errors
    /// [`AnalyticError::InvalidParameter`] naming the first offending field.
    pub fn validate(&self) -> Result<(), AnalyticError> {
        let positive = [
            ("youngs_modulus_pa", self.youngs_modulus_pa),
            ("shear_modulus_pa", self.shear_modulus_pa),
            ("shear_coefficient", self.shear_coefficient),
            ("density_kg_m3", self.density_kg_m3),
            ("area_m2", self.area_m2),
            ("second_moment_m4", self.second_moment_m4),
        ];
        for (name, value) in positive {
            require(
                name,
                value,
                value.is_finite() && value > 0.0,
                "finite and > 0",
            )?;
        }
        let eta = self.loss_factor;
        require(
            "loss_factor",
            eta,
            eta.is_finite() && eta >= 0.0,
            "finite and >= 0",
        )
    }
}

/// Loss factor equivalent at angular frequency `ω` (rad/s) to stiffness-proportional damping
/// `C = βK` with `β = η_ref/(2π f_ref)`: `η(ω) = ωβ = η_ref·f/f_ref` (dimensionless), where
/// `f = ω/2π`. With `η_ref = 0.02` and `f_ref = 1000 Hz` this reproduces the FE model's rail
/// damping (docs/model.md §1).
#[must_use]
pub fn stiffness_proportional_loss_factor(
    reference_loss_factor: f64,
    reference_frequency_hz: f64,
    omega: f64,
) -> f64 {
    reference_loss_factor * omega / (2.0 * PI * reference_frequency_hz)
}

/// One discrete rail support: rail pad (spring + dashpot in parallel) — sleeper (point mass) —
/// ballast (spring + dashpot in parallel) — ground.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Support {
    /// Pad stiffness `k_p`, N/m.
    pub pad_stiffness_n_per_m: f64,
    /// Pad viscous damping `c_p`, N s/m.
    pub pad_damping_n_s_per_m: f64,
    /// Sleeper mass carried by this rail `m_s` (half-sleeper), kg.
    pub sleeper_mass_kg: f64,
    /// Ballast stiffness `k_b`, N/m.
    pub ballast_stiffness_n_per_m: f64,
    /// Ballast viscous damping `c_b`, N s/m.
    pub ballast_damping_n_s_per_m: f64,
}

impl Support {
    /// docs/model.md §1 soft-pad support: `k_p = 2e8 N/m`, `c_p = 5e3 N s/m`, `m_s = 147 kg`,
    /// `k_b = 5e7 N/m`, `c_b = 1e5 N s/m`.
    #[must_use]
    pub fn soft_pad() -> Self {
        Self {
            pad_stiffness_n_per_m: 2e8,
            pad_damping_n_s_per_m: 5e3,
            sleeper_mass_kg: 147.0,
            ballast_stiffness_n_per_m: 5e7,
            ballast_damping_n_s_per_m: 1e5,
        }
    }

    /// docs/model.md §1 stiff-pad support: as [`Support::soft_pad`] with `k_p = 8e8 N/m`.
    #[must_use]
    pub fn stiff_pad() -> Self {
        Self {
            pad_stiffness_n_per_m: 8e8,
            ..Self::soft_pad()
        }
    }

    /// Static stiffness of pad and ballast in series, `k_p k_b/(k_p + k_b)`, N/m.
    #[must_use]
    pub fn static_stiffness(&self) -> f64 {
        let (kp, kb) = (self.pad_stiffness_n_per_m, self.ballast_stiffness_n_per_m);
        kp * kb / (kp + kb)
    }

    /// Dynamic stiffness seen by the rail at angular frequency `ω` (rad/s), N/m:
    ///
    /// ```text
    /// D(ω) = k_p* (k_b* − m_s ω²) / (k_p* + k_b* − m_s ω²),   k* = k + iωc.
    /// ```
    ///
    /// Non-finite only for an undamped support exactly at its sleeper resonance.
    #[must_use]
    pub fn dynamic_stiffness(&self, omega: f64) -> Complex<f64> {
        let kp = Complex::new(
            self.pad_stiffness_n_per_m,
            omega * self.pad_damping_n_s_per_m,
        );
        let kb = Complex::new(
            self.ballast_stiffness_n_per_m,
            omega * self.ballast_damping_n_s_per_m,
        );
        let inertia = self.sleeper_mass_kg * omega * omega;
        kp * (kb - inertia) / (kp + kb - inertia)
    }

    /// Checks that every field is finite and non-negative.
    ///
    /// # Errors
    /// [`AnalyticError::InvalidParameter`] naming the first offending field.
    pub fn validate(&self) -> Result<(), AnalyticError> {
        let fields = [
            ("pad_stiffness_n_per_m", self.pad_stiffness_n_per_m),
            ("pad_damping_n_s_per_m", self.pad_damping_n_s_per_m),
            ("sleeper_mass_kg", self.sleeper_mass_kg),
            ("ballast_stiffness_n_per_m", self.ballast_stiffness_n_per_m),
            ("ballast_damping_n_s_per_m", self.ballast_damping_n_s_per_m),
        ];
        for (name, value) in fields {
            require(
                name,
                value,
                value.is_finite() && value >= 0.0,
                "finite and >= 0",
            )?;
        }
        Ok(())
    }
}

/// `count` identical supports at `x_j = first_position_m + j·spacing_m` (m), `j = 0…count−1`.
/// docs/model.md geometry: `uniform_supports(0.6, 0.6, 49, Support::soft_pad())` (sleepers at
/// 0.6…29.4 m, the middle one at 15.0 m).
#[must_use]
pub fn uniform_supports(
    first_position_m: f64,
    spacing_m: f64,
    count: usize,
    support: Support,
) -> Vec<(f64, Support)> {
    (0..count)
        .map(|j| (first_position_m + j as f64 * spacing_m, support))
        .collect()
}

/// Wavenumbers and amplitudes of the infinite-beam Green's function at one frequency,
/// `G(x) = f_p e^{−i k_p |x|} + f_d e^{−k_d |x|}` (see the module docs for the equations and
/// the root selection). Build once per frequency, evaluate at many distances.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct FreeBeamGreen {
    /// Propagating wavenumber `k_p`, rad/m, `Im k_p ≤ 0`.
    pub k_p: Complex<f64>,
    /// Decay wavenumber `k_d`, rad/m, `Re k_d ≥ 0` (nearly imaginary above the shear cut-on,
    /// where this wave propagates too).
    pub k_d: Complex<f64>,
    /// Amplitude of the propagating wave `f_p`, m/N.
    pub f_p: Complex<f64>,
    /// Amplitude of the near-field (decaying) wave `f_d`, m/N.
    pub f_d: Complex<f64>,
}

impl FreeBeamGreen {
    /// Green's function of `beam` at angular frequency `omega` (rad/s, `> 0`), on a continuous
    /// foundation of (possibly complex, i.e. damped) stiffness per length
    /// `foundation_stiffness_per_length` (N/m², `0.0` for a free beam).
    ///
    /// Never panics; invalid or degenerate input (non-finite values, `ω = 0` on a free beam,
    /// the undamped singular points listed in the module docs) yields non-finite fields.
    #[must_use]
    pub fn new(
        beam: &TimoshenkoBeam,
        omega: f64,
        foundation_stiffness_per_length: impl Into<Complex<f64>>,
    ) -> Self {
        let s: C64 = foundation_stiffness_per_length.into();
        let ei = beam.bending_stiffness();
        let kga = beam.shear_stiffness();
        let rho_i_w2 = beam.rotary_inertia_per_length() * omega * omega;
        let mu = beam.mass_per_length() * omega * omega - s;
        // Dispersion relation divided by κGA*: a k⁴ − b k² − c = 0.
        let shear_term = C64::new(1.0, 0.0) - rho_i_w2 / kga; // (κGA* − ρIω²)/κGA*
        let a = ei;
        let b = rho_i_w2 + mu * ei / kga;
        let c = mu * shear_term;
        // Roots z = (b ± √(b² + 4ac)) / 2a, the larger-magnitude one first (no cancellation),
        // the other from the product of the roots z₁z₂ = −c/a.
        let mut sq = (b * b + 4.0 * a * c).sqrt();
        if (b.conj() * sq).re < 0.0 {
            sq = -sq;
        }
        let z1 = (b + sq) / (2.0 * a);
        let z2 = -2.0 * c / (b + sq);
        // z1 − z2 = sq / a exactly; keep it to avoid cancellation near coincident roots.
        let (zp, zd, zp_minus_zd) = if z1.re >= z2.re {
            (z1, z2, sq / a)
        } else {
            (z2, z1, -sq / a)
        };
        let k_p = outgoing_root(zp);
        // k_d = i·k₂ with k₂ = √(z_d) outgoing, so that −k_d² = z_d and Re k_d = −Im k₂ ≥ 0.
        let k_d = C64::i() * outgoing_root(zd);
        // Common denominator 2 EI* (k_p² + k_d²), with k_d² = −z_d.
        let denominator = 2.0 * ei * zp_minus_zd;
        let f_p = -C64::i() * (ei * zp / kga + shear_term) / (denominator * k_p);
        let f_d = -(shear_term + ei * zd / kga) / (denominator * k_d);
        Self { k_p, k_d, f_p, f_d }
    }

    /// Receptance `G(x)` (m/N) between two points a distance `x` (m, either sign) apart.
    #[must_use]
    pub fn at(&self, x: f64) -> Complex<f64> {
        let r = x.abs();
        self.f_p * (-C64::i() * self.k_p * r).exp() + self.f_d * (-self.k_d * r).exp()
    }

    /// `true` when every wavenumber and amplitude is finite.
    #[must_use]
    pub fn is_finite(&self) -> bool {
        self.k_p.is_finite() && self.k_d.is_finite() && self.f_p.is_finite() && self.f_d.is_finite()
    }
}

/// The square root `k` of `z` whose wave `e^{−ik|x|}` decays or radiates outward:
/// `Im k ≤ 0`, and for real positive `z` (undamped propagation) `Re k > 0`.
fn outgoing_root(z: C64) -> C64 {
    let k = z.sqrt(); // principal branch, Re k ≥ 0
    if k.im > 0.0 { -k } else { k }
}

/// Point-to-point receptance `G(x)` (m/N) of an infinite Timoshenko beam at angular frequency
/// `omega` (rad/s), free or on a continuous foundation of stiffness per length
/// `foundation_stiffness_per_length` (N/m², real or complex; `0.0` if free), between points a
/// distance `x` (m) apart: `G(x) = f_p e^{−i k_p |x|} + f_d e^{−k_d |x|}` (module docs).
/// Builds a [`FreeBeamGreen`]; prefer that when evaluating many distances at one frequency.
/// Never panics; invalid input gives a non-finite result.
#[must_use]
pub fn free_beam_green(
    beam: &TimoshenkoBeam,
    omega: f64,
    foundation_stiffness_per_length: impl Into<Complex<f64>>,
    x: f64,
) -> Complex<f64> {
    FreeBeamGreen::new(beam, omega, foundation_stiffness_per_length).at(x)
}

/// Receptance (m/N) at `x_response` (m) for a unit harmonic force at `x_force` (m) on an
/// infinite free Timoshenko beam resting on the discrete `supports` (position m, support),
/// at angular frequency `omega` (rad/s, finite and `> 0`). Solves
/// `u_m + Σ_n G(x_m − x_n) D_n u_n = G(x_m − x_F)`, then
/// `u(x) = G(x − x_F) − Σ_n G(x − x_n) D_n u_n` (module docs).
///
/// # Errors
/// [`AnalyticError`] for invalid beam, support, frequency or positions, a singular system or
/// a non-finite intermediate result.
pub fn discrete_support_receptance(
    beam: &TimoshenkoBeam,
    supports: &[(f64, Support)],
    omega: f64,
    x_force: f64,
    x_response: f64,
) -> Result<Complex<f64>, AnalyticError> {
    let values = discrete_support_receptances(beam, supports, omega, x_force, &[x_response])?;
    values
        .first()
        .copied()
        .ok_or(AnalyticError::NonFiniteResult {
            quantity: "receptance",
            omega,
        })
}

/// As [`discrete_support_receptance`], for several response points `x_responses` (m) with one
/// solve; returns one receptance (m/N) per response point, in order (e.g. above a sleeper and
/// at mid-span).
///
/// Cost per call: `N²/2` Green's-function evaluations and one `N × N` complex LU.
///
/// # Errors
/// [`AnalyticError`] for invalid beam, support, frequency or positions, a singular system or
/// a non-finite intermediate result.
pub fn discrete_support_receptances(
    beam: &TimoshenkoBeam,
    supports: &[(f64, Support)],
    omega: f64,
    x_force: f64,
    x_responses: &[f64],
) -> Result<Vec<Complex<f64>>, AnalyticError> {
    require(
        "omega",
        omega,
        omega.is_finite() && omega > 0.0,
        "finite and > 0 rad/s",
    )?;
    beam.validate()?;
    check_position("force", 0, x_force)?;
    for (index, &x) in x_responses.iter().enumerate() {
        check_position("response", index, x)?;
    }
    for (index, (x, support)) in supports.iter().enumerate() {
        check_position("support", index, *x)?;
        support.validate()?;
    }

    let non_finite = |quantity| AnalyticError::NonFiniteResult { quantity, omega };
    let green = FreeBeamGreen::new(beam, omega, 0.0);
    if !green.is_finite() {
        return Err(non_finite("free-beam Green's function"));
    }
    let stiffness: Vec<C64> = supports
        .iter()
        .map(|(_, support)| support.dynamic_stiffness(omega))
        .collect();
    if stiffness.iter().any(|d| !d.is_finite()) {
        return Err(non_finite("support dynamic stiffness"));
    }

    let n = supports.len();
    // Support forces on the rail divided by −1: p_n = D_n u_n (zero when there are no supports).
    let forces: Vec<C64> = if n == 0 {
        Vec::new()
    } else {
        let mut system = DMatrix::<C64>::identity(n, n);
        for m in 0..n {
            let xm = supports[m].0;
            for j in m..n {
                let g = green.at(xm - supports[j].0);
                system[(m, j)] += g * stiffness[j];
                if j != m {
                    system[(j, m)] += g * stiffness[m];
                }
            }
        }
        let rhs =
            DVector::<C64>::from_iterator(n, supports.iter().map(|(x, _)| green.at(x - x_force)));
        let u = system
            .lu()
            .solve(&rhs)
            .ok_or(AnalyticError::SingularSystem { omega })?;
        if u.iter().any(|v| !v.is_finite()) {
            return Err(non_finite("support displacements"));
        }
        u.iter().zip(&stiffness).map(|(u, d)| u * d).collect()
    };

    let responses: Vec<C64> = x_responses
        .iter()
        .map(|&x| {
            let reaction: C64 = supports
                .iter()
                .zip(&forces)
                .map(|((xn, _), p)| green.at(x - xn) * p)
                .sum();
            green.at(x - x_force) - reaction
        })
        .collect();
    if responses.iter().any(|v| !v.is_finite()) {
        return Err(non_finite("receptance"));
    }
    Ok(responses)
}

/// `Ok` when `ok`, else an [`AnalyticError::InvalidParameter`].
fn require(
    name: &'static str,
    value: f64,
    ok: bool,
    requirement: &'static str,
) -> Result<(), AnalyticError> {
    if ok {
        Ok(())
    } else {
        Err(AnalyticError::InvalidParameter {
            name,
            value,
            requirement,
        })
    }
}

/// `Ok` for a finite position, else an [`AnalyticError::InvalidPosition`].
fn check_position(what: &'static str, index: usize, value: f64) -> Result<(), AnalyticError> {
    if value.is_finite() {
        Ok(())
    } else {
        Err(AnalyticError::InvalidPosition { what, index, value })
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Angular frequency of `f` Hz.
    fn omega(f: f64) -> f64 {
        2.0 * PI * f
    }

    /// Relative difference `|a − b| / |b|`.
    fn rel(a: C64, b: C64) -> f64 {
        (a - b).norm() / b.norm()
    }

    /// UIC60 with the FE model's stiffness-proportional rail damping at `w` (rad/s).
    fn fe_damped_rail(w: f64) -> TimoshenkoBeam {
        TimoshenkoBeam::uic60()
            .with_loss_factor(stiffness_proportional_loss_factor(0.02, 1000.0, w))
    }

    /// docs/model.md geometry: 49 identical supports at 0.6 m … 29.4 m.
    fn track(support: Support) -> Vec<(f64, Support)> {
        uniform_supports(0.6, 0.6, 49, support)
    }

    /// An Euler–Bernoulli surrogate of UIC60: EI and ρA unchanged, rotary inertia ρI reduced
    /// 1e8-fold (E×1e8, I×1e−8) and shear stiffness κGA raised 1e10-fold. The Timoshenko
    /// corrections are of order EI k²/κGA and (I/A) k², below 3e−9 up to 3 kHz.
    fn euler_surrogate(loss_factor: f64) -> TimoshenkoBeam {
        let rail = TimoshenkoBeam::uic60();
        TimoshenkoBeam {
            youngs_modulus_pa: rail.youngs_modulus_pa * 1e8,
            second_moment_m4: rail.second_moment_m4 * 1e-8,
            shear_modulus_pa: rail.shear_modulus_pa * 1e10,
            loss_factor,
            ..rail
        }
    }

    /// Winkler (Euler beam on a continuous foundation) static point receptance β/(2s),
    /// β = (s/4EI)^¼, m/N.
    fn winkler_static(s: f64) -> f64 {
        let ei = 2.1e11 * 3.055e-5;
        let beta = (s / (4.0 * ei)).powf(0.25);
        beta / (2.0 * s)
    }

    /// The pinned–pinned frequency by the docs/model.md §3 definition: on the 1 Hz grid of
    /// `levels` (frequency Hz, level dB), the local minimum with the greatest prominence
    /// (highest level in the 100 Hz below it minus its own level). Returns (f, level, prominence).
    fn most_prominent_minimum(levels: &[(f64, f64)]) -> (f64, f64, f64) {
        let mut best = (f64::NAN, f64::NAN, f64::NEG_INFINITY);
        for i in 1..levels.len() - 1 {
            let (f, level) = levels[i];
            if level < levels[i - 1].1 && level <= levels[i + 1].1 {
                let highest = levels[..i]
                    .iter()
                    .filter(|(g, _)| *g >= f - 100.0)
                    .map(|(_, l)| *l)
                    .fold(f64::NEG_INFINITY, f64::max);
                if highest - level > best.2 {
                    best = (f, level, highest - level);
                }
            }
        }
        best
    }

    /// Above-sleeper (x = 15.0 m) receptance levels, dB re 1 m/N, on a 1 Hz grid 500–1400 Hz,
    /// with the FE-equivalent rail damping η = 0.02·f/1000 Hz.
    fn above_sleeper_levels(support: Support) -> Vec<(f64, f64)> {
        let supports = track(support);
        (500..=1400)
            .map(|f| {
                let f = f64::from(f);
                let w = omega(f);
                let h = discrete_support_receptance(&fe_damped_rail(w), &supports, w, 15.0, 15.0)
                    .expect("valid canonical track");
                (f, 20.0 * h.norm().log10())
            })
            .collect()
    }

    #[test]
    fn uic60_parameters() {
        let rail = TimoshenkoBeam::uic60();
        assert!((rail.shear_modulus_pa - 8.0769e10).abs() < 1e6);
        assert!((rail.mass_per_length() - 60.34).abs() < 0.01);
        assert!((rail.shear_cut_on_omega() / (2.0 * PI) - 5121.7).abs() < 1.0);
        assert_eq!(rail.validate(), Ok(()));
        assert_eq!(Support::soft_pad().validate(), Ok(()));
        assert_eq!(Support::stiff_pad().pad_stiffness_n_per_m, 8e8);
    }

    /// D(ω) equals pad in series with (ballast − sleeper inertia), 1/D = 1/k_p* + 1/(k_b* − mω²),
    /// an algebraically independent form (round-off only: 1e-12), and the series static
    /// stiffness at ω → 0.
    #[test]
    fn support_dynamic_stiffness() {
        let s = Support::soft_pad();
        for f in [1.0, 60.0, 250.0, 1000.0] {
            let w = omega(f);
            let kp = C64::new(2e8, w * 5e3);
            let lower = C64::new(5e7, w * 1e5) - 147.0 * w * w;
            let series = 1.0 / (1.0 / kp + 1.0 / lower);
            assert!(rel(s.dynamic_stiffness(w), series) < 1e-12, "f = {f}");
        }
        let d0 = s.dynamic_stiffness(1e-9);
        assert!(rel(d0, C64::from(4e7)) < 1e-9, "{d0}");
        assert_eq!(s.static_stiffness(), 4e7);
    }

    /// Euler–Bernoulli limit of the free beam: G(0) = −(1+i)/(4EIk³) and
    /// G(x) = −(i e^{−ik|x|} + e^{−k|x|})/(4EIk³), k = (mω²/EI*)^¼ (principal root, Im k ≤ 0).
    /// Tolerance 1e-6: the surrogate's Timoshenko corrections are < 3e-9.
    #[test]
    fn euler_bernoulli_limit() {
        for eta in [0.0, 0.02] {
            let beam = euler_surrogate(eta);
            let ei = beam.bending_stiffness();
            let m = beam.mass_per_length();
            for f in [10.0, 100.0, 1000.0, 3000.0] {
                let w = omega(f);
                let k = (m * w * w / ei).powf(0.25);
                let scale = -1.0 / (4.0 * ei * k * k * k);
                let green = FreeBeamGreen::new(&beam, w, 0.0);
                let g0 = green.at(0.0);
                let expected = scale * C64::new(1.0, 1.0);
                assert!(
                    rel(g0, expected) < 1e-6,
                    "eta {eta} f {f}: {g0} vs {expected}"
                );
                assert_eq!(g0, free_beam_green(&beam, w, 0.0, 0.0));
                for x in [0.3, -2.0] {
                    let r: f64 = x;
                    let r = r.abs();
                    let expected = scale * (C64::i() * (-C64::i() * k * r).exp() + (-k * r).exp());
                    let diff =
                        (green.at(x) - expected).norm() / expected.norm().max(1e-3 * g0.norm());
                    assert!(diff < 1e-6, "eta {eta} f {f} x {x}: {diff}");
                }
            }
        }
    }

    /// Static Timoshenko beam on a Winkler foundation, closed form: the wavenumber integral
    /// G(0) = (1/π)∫₀^∞ (1 + εk²)/(s(1 + εk² + k⁴/α⁴)) dk with ε = EI/κGA, α = (s/EI)^¼ gives
    /// G(0) = α(1+e)/(2s√(2+e)), e = εα² (using ∫₀^∞ dt/(t⁴+2ct²+1) = ∫₀^∞ t²dt/(…) =
    /// π/(2√(2+2c))). With e = 0 this is the Winkler value β/(2s). Tolerance 1e-6 for the
    /// closed form (ω = 1e-3 rad/s: mω²/s ≈ 1e-12), 1e-6 for the Euler surrogate against β/(2s).
    ///
    /// Measured: the UIC60 rail (κ = 0.4) is 6.14 % above β/(2s) (e = 0.083) — shear
    /// flexibility, not an error; the brief's "within 1 %" holds only in the Euler limit.
    #[test]
    fn winkler_static_limit() {
        let s = Support::soft_pad().static_stiffness() / 0.6;
        let w = 1e-3;
        let rail = TimoshenkoBeam::uic60().with_loss_factor(0.0);
        let ei = rail.bending_stiffness().re;
        let alpha = (s / ei).powf(0.25);
        let e = ei / rail.shear_stiffness().re * alpha * alpha;
        let closed_form = alpha * (1.0 + e) / (2.0 * s * (2.0 + e).sqrt());
        let g = free_beam_green(&rail, w, s, 0.0);
        assert!(
            rel(g, C64::from(closed_form)) < 1e-6,
            "{g} vs {closed_form}"
        );
        let ratio = g.re / winkler_static(s);
        assert!(
            (ratio - 1.0614).abs() < 5e-4,
            "Timoshenko / Winkler = {ratio}"
        );

        let euler = free_beam_green(&euler_surrogate(0.0), w, s, 0.0);
        assert!(rel(euler, C64::from(winkler_static(s))) < 1e-6, "{euler}");
    }

    /// G(x) against a direct numerical inverse Fourier transform of the wavenumber-domain
    /// receptance H(k) = (EI*k² + κGA* − ρIω²)/P(k) (P the dispersion polynomial; it follows
    /// from the beam equations alone, not from the residue formulas):
    /// G(x) = (1/π)∫₀^∞ H(k) cos(kx) dk. The 1/(κGA k²) tail is subtracted analytically
    /// (∫ of 1/(κGA(k²+1)) is e^{−|x|}/(2κGA)), the remainder (O(k⁻⁴)) integrated by Simpson's
    /// rule, h = 1e-3 rad/m to 100 rad/m and 0.02 rad/m to 5000 rad/m. Quadrature and
    /// truncation errors are below 1e-6 of |G(0)|; tolerance 1e-5. Covers root selection with a
    /// damped foundation and above the shear cut-on (8 kHz), where both waves propagate.
    #[test]
    fn green_matches_wavenumber_integral() {
        let rail = TimoshenkoBeam::uic60();
        let cases = [
            (rail.with_loss_factor(0.1), 300.0, C64::from(0.0)),
            (rail.with_loss_factor(0.1), 8000.0, C64::from(0.0)),
            (rail, 200.0, C64::new(6.67e7, 2e7)),
            (rail, 50.0, C64::new(6.67e7, 2e6)),
        ];
        let xs = [0.0, 0.3, 1.0];
        for (beam, f, s) in cases {
            let w = omega(f);
            let ei = beam.bending_stiffness();
            let kga = beam.shear_stiffness();
            let rho_i_w2 = beam.rotary_inertia_per_length() * w * w;
            let mu = beam.mass_per_length() * w * w - s;
            let remainder = |k: f64| {
                let k2 = k * k;
                let p =
                    kga * ei * k2 * k2 - (kga * rho_i_w2 + mu * ei) * k2 - mu * (kga - rho_i_w2);
                (ei * k2 + kga - rho_i_w2) / p - 1.0 / (kga * (k2 + 1.0))
            };
            let mut integrals = [C64::new(0.0, 0.0); 3];
            for (start, end, intervals) in [(0.0, 100.0, 100_000_usize), (100.0, 5000.0, 245_000)] {
                let h = (end - start) / intervals as f64;
                for i in 0..=intervals {
                    let k = start + h * i as f64;
                    let weight = if i == 0 || i == intervals {
                        1.0
                    } else if i % 2 == 1 {
                        4.0
                    } else {
                        2.0
                    };
                    let r = remainder(k) * (weight * h / 3.0);
                    for (sum, x) in integrals.iter_mut().zip(xs) {
                        *sum += r * (k * x).cos();
                    }
                }
            }
            let green = FreeBeamGreen::new(&beam, w, s);
            let g0 = green.at(0.0);
            for (integral, x) in integrals.iter().zip(xs) {
                let numeric = integral / PI + (-x).exp() / (2.0 * kga);
                let diff = (green.at(x) - numeric).norm() / g0.norm();
                assert!(
                    diff < 1e-5,
                    "f {f} s {s} x {x}: {} vs {numeric} ({diff})",
                    green.at(x)
                );
            }
        }
    }

    /// Root selection: decaying/outgoing waves (Im k_p ≤ 0, Re k_d ≥ 0), finite through and
    /// above the shear cut-on, and the undamped tie-break equals the η → 0 limit
    /// (η = 1e-9: the difference is O(η), tolerance 1e-6).
    #[test]
    fn root_selection_and_cut_on() {
        let rail = TimoshenkoBeam::uic60();
        let cut_on = rail.shear_cut_on_omega();
        for factor in [0.5, 0.99, 1.0, 1.01, 1.5, 3.0] {
            let w = cut_on * factor;
            let green = FreeBeamGreen::new(&rail, w, 0.0);
            assert!(green.is_finite(), "{factor}: {green:?}");
            assert!(
                green.k_p.im <= 0.0 && green.k_d.re >= 0.0,
                "{factor}: {green:?}"
            );
            let undamped = FreeBeamGreen::new(&rail.with_loss_factor(0.0), w, 0.0);
            let limit = FreeBeamGreen::new(&rail.with_loss_factor(1e-9), w, 0.0);
            if factor != 1.0 {
                for x in [0.0, 0.5, 3.0] {
                    let diff = (undamped.at(x) - limit.at(x)).norm() / limit.at(0.0).norm();
                    assert!(diff < 1e-6, "{factor} x {x}: {diff}");
                }
            }
        }
        // Above the cut-on the second wave propagates: k_d nearly imaginary.
        let above = FreeBeamGreen::new(&rail, 1.5 * cut_on, 0.0);
        assert!(above.k_d.im > 10.0 * above.k_d.re, "{above:?}");
        let below = FreeBeamGreen::new(&rail, 0.5 * cut_on, 0.0);
        assert!(below.k_d.re > 10.0 * below.k_d.im.abs(), "{below:?}");
    }

    /// Reciprocity u(x_b; F at x_a) = u(x_a; F at x_b) on irregular, non-identical supports.
    /// Exact in theory (D(I+GD)⁻¹ is symmetric); tolerance 1e-9 covers round-off.
    #[test]
    fn reciprocity() {
        let supports: Vec<(f64, Support)> = (1..=49)
            .map(|j| {
                let jitter = 0.05 * f64::from(j % 7) - 0.15;
                let support = if j % 3 == 0 {
                    Support::stiff_pad()
                } else {
                    Support::soft_pad()
                };
                (0.6 * f64::from(j) + jitter, support)
            })
            .collect();
        let points = [14.73, 15.3, 31.0];
        for f in [100.0, 1100.0, 3000.0, 6000.0] {
            let w = omega(f);
            let beam = fe_damped_rail(w);
            for (i, &xa) in points.iter().enumerate() {
                for &xb in &points[i + 1..] {
                    let ab = discrete_support_receptance(&beam, &supports, w, xa, xb).unwrap();
                    let ba = discrete_support_receptance(&beam, &supports, w, xb, xa).unwrap();
                    assert!(rel(ab, ba) < 1e-9, "f {f} {xa}->{xb}: {ab} vs {ba}");
                }
            }
        }
    }

    /// The multi-point version returns the same numbers as single calls (same solve).
    #[test]
    fn several_response_points() {
        let supports = track(Support::soft_pad());
        let w = omega(700.0);
        let beam = fe_damped_rail(w);
        let xs = [15.0, 15.3, 2.0];
        let many = discrete_support_receptances(&beam, &supports, w, 15.0, &xs).unwrap();
        assert_eq!(many.len(), 3);
        for (h, x) in many.iter().zip(xs) {
            let single = discrete_support_receptance(&beam, &supports, w, 15.0, x).unwrap();
            assert!(rel(*h, single) < 1e-14);
        }
        // No supports: the free beam.
        let free = discrete_support_receptance(&beam, &[], w, 1.0, 1.5).unwrap();
        assert_eq!(free, free_beam_green(&beam, w, 0.0, 0.5));
    }

    /// 5 Hz, above the middle sleeper (15.0 m), 49 supports: close to the static Winkler estimate
    /// β/(2s), s = k_series/0.6 (0.952 mm per 100 kN soft, 0.843 mm stiff), within 8 % as the FE
    /// check of docs/model.md §1 (discreteness and shear both raise it; the FE gives ≈ 1.00 / 0.89 mm).
    /// Measured: 9.977e-9 m/N (+4.8 %) soft, 8.854e-9 m/N (+5.0 %) stiff.
    #[test]
    fn low_frequency_discrete_matches_winkler() {
        let w = omega(5.0);
        for support in [Support::soft_pad(), Support::stiff_pad()] {
            let h = discrete_support_receptance(&fe_damped_rail(w), &track(support), w, 15.0, 15.0)
                .unwrap();
            let winkler = winkler_static(support.static_stiffness() / 0.6);
            let ratio = h.norm() / winkler;
            assert!((ratio - 1.0).abs() < 0.08, "ratio {ratio}");
            assert!(h.re > 0.0 && h.arg().abs() < 0.1, "{h}");
        }
    }

    /// Pinned–pinned antiresonance by the docs/model.md §3 definition, with η = 0.02·f/1000 Hz.
    /// Asserted: 1000–1200 Hz for both pads; within 2.5 % of the FE values of docs/model.md §3
    /// (1105 Hz soft, 1160 Hz stiff; the tolerance §3 sets for this comparison, the 4-element FE
    /// mesh being ≈ 1 % stiff); higher and deeper with stiff pads (§3 trend).
    /// Measured: soft 1091 Hz (−198.6 dB, prominence 14.0 dB), stiff 1149 Hz (−208.2 dB, 20.2 dB).
    #[test]
    fn pinned_pinned_antiresonance() {
        let (f_soft, _, prominence_soft) =
            most_prominent_minimum(&above_sleeper_levels(Support::soft_pad()));
        let (f_stiff, _, prominence_stiff) =
            most_prominent_minimum(&above_sleeper_levels(Support::stiff_pad()));
        for (f, fe) in [(f_soft, 1105.0), (f_stiff, 1160.0)] {
            assert!((1000.0..=1200.0).contains(&f), "pinned-pinned at {f} Hz");
            assert!((f / fe - 1.0).abs() < 0.025, "{f} Hz vs FE {fe} Hz");
        }
        assert!(f_stiff > f_soft && prominence_stiff > prominence_soft);
    }

    /// Invalid input gives a typed error, never a panic.
    #[test]
    fn invalid_input_is_an_error() {
        let rail = TimoshenkoBeam::uic60();
        let supports = track(Support::soft_pad());
        let w = omega(100.0);
        for bad in [0.0, -1.0, f64::NAN, f64::INFINITY] {
            let result = discrete_support_receptance(&rail, &supports, bad, 15.0, 15.0);
            assert!(matches!(
                result,
                Err(AnalyticError::InvalidParameter { name: "omega", .. })
            ));
        }
        let result = discrete_support_receptance(&rail, &supports, w, f64::NAN, 15.0);
        assert!(matches!(
            result,
            Err(AnalyticError::InvalidPosition { what: "force", .. })
        ));
        let result = discrete_support_receptances(&rail, &supports, w, 15.0, &[1.0, f64::INFINITY]);
        assert!(matches!(
            result,
            Err(AnalyticError::InvalidPosition {
                what: "response",
                index: 1,
                ..
            })
        ));
        let mut bad_supports = supports.clone();
        bad_supports[7].0 = f64::NAN;
        let result = discrete_support_receptance(&rail, &bad_supports, w, 15.0, 15.0);
        assert!(matches!(
            result,
            Err(AnalyticError::InvalidPosition {
                what: "support",
                index: 7,
                ..
            })
        ));
        bad_supports[7].0 = 4.8;
        bad_supports[3].1.sleeper_mass_kg = -1.0;
        let result = discrete_support_receptance(&rail, &bad_supports, w, 15.0, 15.0);
        assert!(matches!(
            result,
            Err(AnalyticError::InvalidParameter {
                name: "sleeper_mass_kg",
                ..
            })
        ));
        let bad_beam = TimoshenkoBeam {
            youngs_modulus_pa: -2.1e11,
            ..rail
        };
        let result = discrete_support_receptance(&bad_beam, &supports, w, 15.0, 15.0);
        assert!(matches!(
            result,
            Err(AnalyticError::InvalidParameter {
                name: "youngs_modulus_pa",
                ..
            })
        ));
        let result =
            discrete_support_receptance(&rail.with_loss_factor(-0.1), &supports, w, 15.0, 15.0);
        assert!(result.is_err());

        // Undamped support exactly at its sleeper resonance: D(ω) = ∞.
        let resonant = Support {
            pad_stiffness_n_per_m: 1e8,
            pad_damping_n_s_per_m: 0.0,
            sleeper_mass_kg: 100.0,
            ballast_stiffness_n_per_m: 0.0,
            ballast_damping_n_s_per_m: 0.0,
        };
        let result = discrete_support_receptance(&rail, &[(0.0, resonant)], 1000.0, 0.0, 0.0);
        assert!(
            matches!(result, Err(AnalyticError::NonFiniteResult { .. })),
            "{result:?}"
        );

        // The infallible Green's function returns non-finite values instead of panicking.
        assert!(!free_beam_green(&rail, f64::NAN, 0.0, 0.0).is_finite());
        assert!(!free_beam_green(&rail, 0.0, 0.0, 0.0).is_finite());
        assert!(!FreeBeamGreen::new(&rail, w, 0.0).at(f64::NAN).is_finite());
        let message = AnalyticError::SingularSystem { omega: 1.0 }.to_string();
        assert!(message.contains("singular"));
    }
}
