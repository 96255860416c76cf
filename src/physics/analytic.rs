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

use super::track::RailParams;

/// Complex double, the scalar of every receptance here.
pub type C64 = Complex<f64>;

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
    /// UIC60 rail, docs/model.md §1 (the default [`RailParams`]): `E = 2.1e11 Pa`, `ν = 0.3`
    /// so `G = E/(2(1+ν)) = 8.077e10 Pa`, `κ = 0.4`, `ρ = 7850 kg/m³`, `A = 7.687e-3 m²`
    /// (60.34 kg/m), `I = 3.055e-5 m⁴`, `η = 0.02`.
    #[must_use]
    pub fn uic60() -> Self {
        Self::of_rail(&RailParams::default())
    }

    /// The beam of a track's rail: its material, section and loss factor `η_r`; `G = E/(2(1+ν))`.
    #[must_use]
    pub fn of_rail(rail: &RailParams) -> Self {
        Self {
            youngs_modulus_pa: rail.youngs_modulus_pa,
            shear_modulus_pa: rail.youngs_modulus_pa / (2.0 * (1.0 + rail.poisson)),
            shear_coefficient: rail.shear_coefficient,
            density_kg_m3: rail.density_kg_m3,
            area_m2: rail.area_m2,
            second_moment_m4: rail.second_moment_m4,
            loss_factor: rail.loss_factor,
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
