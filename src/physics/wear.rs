//! Frictional-work wear of one wheel passage (docs/model.md §7, the paper's Eq. 3).
//!
//! 2D Hertz line contact of constant width 2b under the instantaneous force F: load per width
//! N = F/(2b), E* = E/(2(1−ν²)), semi-length a = √(4NR/(πE*)), pressure
//! p(ξ) = p₀√(1−ξ²/a²), p₀ = 2N/(πa). Carter's stick/slip with longitudinal creepage ξ_c and
//! friction μ: stick half-length c = a(1 − ξ_c R/(μa)) (full slip when ≤ 0), stick zone at the
//! leading edge, slip zone ξ ∈ [−a, a − 2c] at the trailing edge (ξ measured forward from the
//! contact centre), traction q = μp, slip velocity s = V(μ/R)√((ξ − (a−c))² − c²) (full slip:
//! s = V(ξ_c − μξ/R), the same formula's continuation, which keeps frictional power equal to
//! creep power). A rail point inside the slip zone loses (K/ρ)|q s| dt of height.

use super::contact::hertz_line_contact_semi_length_m;
use serde::{Deserialize, Serialize};

/// Which tangential contact model turns the normal force into frictional work.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, Serialize, Deserialize, Default)]
#[serde(rename_all = "snake_case")]
pub enum TangentialModel {
    /// Carter's steady solution at the instantaneous force (docs/model.md §7); the default
    /// until 2026-12-24, kept for comparison and for the paper's own setup.
    QuasiSteady,
    /// The paper's non-steady 2D model: the traction found progressively from the previous
    /// position (docs/model.md §7.5, `physics::transient`).
    NonSteady,
    /// Kalker's exact 3D theory of the non-steady contact on the model's patch
    /// (docs/model.md §7.6, `physics::kalker3d`): the ground truth, slow.
    Kalker3d,
    /// Carter's wear plus the 3D march's linear response to load fluctuations, by FFT
    /// (docs/model.md §7.7, `physics::wear_filter`): the 3D answer at the cost of a pass.
    /// The default.
    #[default]
    #[serde(rename = "linear_3d")]
    Linear3d,
}

/// How the pressure is spread across the width of the 3D patch.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Hash, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum WidthPressure {
    /// Uniform across the width (the 2D model's own patch).
    Uniform,
    /// Elliptic across the width, (4/π)√(1 − y²/b²) times the line pressure (default).
    #[default]
    Elliptic,
}

/// The lateral elements of the 3D patch allowed, and the default (**choice**: 8 elements of
/// 1 mm across 2b = 8 mm; the refinement test shows 16 changes the wear response by < 1 %).
pub const LATERAL_ELEMENTS_RANGE: (usize, usize) = (2, 64);

/// Default lateral elements of the 3D patch.
pub const DEFAULT_LATERAL_ELEMENTS: usize = 8;

/// Wear and contact-mechanics parameters. `Default`: docs/model.md §7 (**choices** 2b = 8 mm,
/// ξ_c = 0.001, μ = 0.3; K = 2.5e-9 kg/(N m), ρ = 7850 kg/m³).
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct WearParams {
    /// Wear coefficient K, kg/(N m).
    pub coefficient: f64,
    /// Longitudinal creepage ξ_c (dimensionless).
    pub creepage: f64,
    /// Friction coefficient μ.
    pub friction: f64,
    /// Contact width 2b, m.
    pub contact_width_m: f64,
    /// Rail density ρ, kg/m³ (mass loss → height loss).
    pub rail_density_kg_m3: f64,
    /// Young's modulus of wheel and rail, Pa.
    pub youngs_modulus_pa: f64,
    /// Poisson ratio of wheel and rail.
    pub poisson: f64,
    /// Quadrature sub-step: distance travelled with the force held at its interpolated
    /// mid-sub-step value, m (default 0.125 mm). Within a sub-step the wear of every rail
    /// sample is integrated exactly over the slip zone (see [`wheel_wear`]), so the sub-step
    /// only has to follow the force; halving it changes the Δz band levels by < 0.1 dB (tests).
    pub quadrature_step_m: f64,
    /// Tangential contact model (default [`TangentialModel::Linear3d`]; quasi-steady Carter
    /// before 2026-12-24).
    pub tangential: TangentialModel,
    /// Element along the rail of the non-steady models (2D strip and 3D patch), m (default
    /// 0.25 mm, **choice** with 8 shifted grids from the refinement of a freight passage: the
    /// growth per corrugation band at 0.125 mm differs by < 1 % of the peak band's, while one
    /// grid of 0.125 mm is 8 % off; docs/model.md §7.6). The element used divides the 0.5 mm
    /// profile spacing into a whole number (the nearest).
    pub non_steady_element_m: f64,
    /// Reference length L of the 2D elastic kernel of the non-steady model, m; `None` (the
    /// default) is the width-averaged 3D strip value
    /// `physics::transient::strip_reference_length_m` (9.0 mm for 2b = 8 mm).
    pub reference_length_m: Option<f64>,
    /// Number of strip grids of the non-steady model, each shifted by a fraction of an element
    /// against the contact centre, whose wear is averaged (default 8, with the 0.25 mm element:
    /// see [`Self::non_steady_element_m`]; the 3D march of a job takes them too). See
    /// `physics::transient::non_steady_wheel_wear`.
    pub non_steady_offsets: usize,
    /// Lateral elements of the 3D patch ([`TangentialModel::Kalker3d`]), default 8.
    pub lateral_elements: usize,
    /// Pressure across the width of the 3D patch (default elliptic).
    pub width_pressure: WidthPressure,
    /// Rows of the 3D patch staggered along the rail (default true; see
    /// `physics::kalker3d`).
    pub staggered_rows: bool,
}

impl Default for WearParams {
    fn default() -> Self {
        Self {
            coefficient: 2.5e-9,
            creepage: 0.001,
            friction: 0.3,
            contact_width_m: 0.008,
            rail_density_kg_m3: 7850.0,
            youngs_modulus_pa: 2.1e11,
            poisson: 0.3,
            quadrature_step_m: 0.125e-3,
            tangential: TangentialModel::Linear3d,
            non_steady_element_m: 0.25e-3,
            reference_length_m: None,
            non_steady_offsets: 8,
            lateral_elements: DEFAULT_LATERAL_ELEMENTS,
            width_pressure: WidthPressure::Elliptic,
            staggered_rows: true,
        }
    }
}

/// The contact patch and its Carter stick/slip split under one force.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct CarterContact {
    /// Semi-length a, m.
    pub semi_length_m: f64,
    /// Peak pressure p₀, Pa.
    pub peak_pressure_pa: f64,
    /// Stick half-length c, m (0 in full slip).
    pub stick_half_length_m: f64,
    /// Tangential force per width Q′ = μN(1 − (c/a)²), N/m.
    pub traction_per_width_n_m: f64,
}

impl WearParams {
    /// The contact under wheel force `force_n` on a wheel of radius `radius_m`.
    pub fn contact(&self, force_n: f64, radius_m: f64) -> CarterContact {
        if force_n <= 0.0 {
            return CarterContact {
                semi_length_m: 0.0,
                peak_pressure_pa: 0.0,
                stick_half_length_m: 0.0,
                traction_per_width_n_m: 0.0,
            };
        }
        let n = force_n / self.contact_width_m;
        let a = hertz_line_contact_semi_length_m(
            force_n,
            self.contact_width_m,
            radius_m,
            self.youngs_modulus_pa,
            self.poisson,
        );
        let p0 = 2.0 * n / (std::f64::consts::PI * a);
        let c = (a * (1.0 - self.creepage * radius_m / (self.friction * a))).max(0.0);
        CarterContact {
            semi_length_m: a,
            peak_pressure_pa: p0,
            stick_half_length_m: c,
            traction_per_width_n_m: self.friction * n * (1.0 - (c / a).powi(2)),
        }
    }

    /// Frictional power density |q s| at ξ (m from the contact centre, positive forward), W/m²,
    /// for speed `speed_m_s`; zero outside the slip zone. (Point form of the integrand that
    /// [`SlipZone::cumulative`] integrates in closed form; kept as its independent check.)
    pub fn frictional_power_density(
        &self,
        contact: &CarterContact,
        xi_m: f64,
        speed_m_s: f64,
        radius_m: f64,
    ) -> f64 {
        let a = contact.semi_length_m;
        let c = contact.stick_half_length_m;
        if a <= 0.0 || xi_m <= -a || xi_m >= a - 2.0 * c {
            return 0.0;
        }
        let p = contact.peak_pressure_pa * (1.0 - (xi_m / a).powi(2)).max(0.0).sqrt();
        let q = self.friction * p;
        let s = if c > 0.0 {
            let d = xi_m - (a - c);
            speed_m_s * self.friction / radius_m * (d * d - c * c).max(0.0).sqrt()
        } else {
            speed_m_s * (self.creepage - self.friction * xi_m / radius_m)
        };
        (q * s).abs()
    }
}

/// The frictional power density over the slip zone in the form |q s| = (α + βu)√(r² − u²),
/// u = ξ − m, u ∈ [−r, r] (W/m²):
/// * partial slip: m = −c, r = a − c, α = C(a + c), β = −C, C = μ²p₀V/(Ra), since
///   √(1−ξ²/a²)·√((ξ−(a−c))² − c²) = (a − ξ)√((a + ξ)(a − 2c − ξ))/a;
/// * full slip: m = 0, r = a, α = μp₀Vξ_c/a, β = −μ²p₀V/(Ra).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct SlipZone {
    /// Centre m of the slip zone, m from the contact centre.
    pub centre_m: f64,
    /// Half-width r, m.
    pub half_width_m: f64,
    /// α, W/m³ (constant term).
    pub alpha: f64,
    /// β, W/m⁴ (slope).
    pub beta: f64,
}

impl SlipZone {
    /// ∫_{−r}^{u} (α + βs)√(r² − s²) ds (W/m), u clamped to [−r, r]:
    /// α(u√(r²−u²) + r²(asin(u/r) + π/2))/2 − β(r²−u²)^{3/2}/3.
    pub fn cumulative(&self, u: f64) -> f64 {
        let r = self.half_width_m;
        let u = u.clamp(-r, r);
        let root = (r * r - u * u).max(0.0).sqrt();
        let asin = (u / r).clamp(-1.0, 1.0).asin();
        let base = self.alpha * 0.5 * (u * root + r * r * (asin + std::f64::consts::FRAC_PI_2));
        base - self.beta * root * root * root / 3.0
    }
}

impl WearParams {
    /// The slip zone of `contact` at speed `speed_m_s` (None without contact).
    pub fn slip_zone(
        &self,
        contact: &CarterContact,
        speed_m_s: f64,
        radius_m: f64,
    ) -> Option<SlipZone> {
        let a = contact.semi_length_m;
        if a <= 0.0 {
            return None;
        }
        let c = contact.stick_half_length_m;
        if a - c <= 0.0 {
            return None; // full stick (zero creepage): no slip, no wear
        }
        let p0 = contact.peak_pressure_pa;
        let mu = self.friction;
        if c > 0.0 {
            let cc = mu * mu * p0 * speed_m_s / (radius_m * a);
            Some(SlipZone {
                centre_m: -c,
                half_width_m: a - c,
                alpha: cc * (a + c),
                beta: -cc,
            })
        } else {
            Some(SlipZone {
                centre_m: 0.0,
                half_width_m: a,
                alpha: mu * p0 * speed_m_s * self.creepage / a,
                beta: -mu * mu * p0 * speed_m_s / (radius_m * a),
            })
        }
    }
}

/// One wheel's passage as the wear routes take it: the contact force `force_n[n]`, N, at
/// start_m + n·step_m (m; linear in between), the wheel at `speed_m_s` (m/s) with radius
/// `radius_m` (m).
#[derive(Clone, Copy, Debug)]
pub struct WheelPassage<'a> {
    /// Contact force per step, N.
    pub force_n: &'a [f64],
    /// Position of the first force, m.
    pub start_m: f64,
    /// Distance between forces, m.
    pub step_m: f64,
    /// Train speed, m/s.
    pub speed_m_s: f64,
    /// Wheel radius, m.
    pub radius_m: f64,
}

/// The rail samples a wear route returns its depth at: x = x0_m + i·dx_m, i < count.
#[derive(Clone, Copy, Debug)]
pub struct RailSamples {
    /// First sample, m.
    pub x0_m: f64,
    /// Sample spacing, m.
    pub dx_m: f64,
    /// Number of samples.
    pub count: usize,
}

/// Wear depth Δz (m, positive = material removed) on rail samples x = x0 + i·dx, i < count,
/// caused by one wheel moving from `start_m` with the contact force `force_n[n]` at
/// start_m + n·step_m (linear in between), at `speed_m_s`, with Carter's quasi-steady solution
/// at the instantaneous force (the route of [`TangentialModel::QuasiSteady`]).
///
/// Quadrature: the passage is cut into sub-steps of `quadrature_step_m`, the force held at its
/// mid-sub-step value. During a sub-step the contact advances by δ and a rail sample at x sees
/// ξ run from x − x_w to x − x_w − δ; its wear (K/ρ)∫|q s| dt = (K/(ρV))∫|q s| dξ over that
/// range is integrated exactly with [`SlipZone::cumulative`]. (Point evaluation of the
/// integrand, with its √ edges at both ends of the slip zone, left quadrature noise of several
/// dB in the short-wavelength bands of Δz even at 8 µm sub-steps.)
pub fn quasi_steady_wheel_wear(
    params: &WearParams,
    passage: &WheelPassage<'_>,
    samples: RailSamples,
) -> Vec<f64> {
    let WheelPassage {
        force_n,
        start_m,
        step_m,
        speed_m_s,
        radius_m,
    } = *passage;
    let RailSamples { x0_m, dx_m, count } = samples;
    let mut dz = vec![0.0; count];
    if force_n.len() < 2 || count == 0 {
        return dz;
    }
    let sub = (step_m / params.quadrature_step_m).ceil().max(1.0) as usize;
    let ds = step_m / sub as f64;
    let scale = params.coefficient / (params.rail_density_kg_m3 * speed_m_s);
    let x_last = x0_m + (count - 1) as f64 * dx_m;
    // Only the steps whose contact can touch the samples (a < 2 cm for any load allowed).
    let reach = 0.02;
    let n0 = (((x0_m - reach - start_m) / step_m).floor().max(0.0) as usize).min(force_n.len() - 1);
    let n1 =
        (((x_last + reach - start_m) / step_m).ceil().max(0.0) as usize).min(force_n.len() - 1);
    for n in n0..n1 {
        for k in 0..sub {
            let frac = (k as f64 + 0.5) / sub as f64;
            let f = force_n[n] + (force_n[n + 1] - force_n[n]) * frac;
            let contact = params.contact(f, radius_m);
            let Some(zone) = params.slip_zone(&contact, speed_m_s, radius_m) else {
                continue;
            };
            let xa = start_m + n as f64 * step_m + k as f64 * ds; // contact centre, start
            let xb = xa + ds; // end of the sub-step
            // Samples whose ξ range [x − xb, x − xa] meets the zone [m − r, m + r].
            let lo = xa + zone.centre_m - zone.half_width_m;
            let hi = xb + zone.centre_m + zone.half_width_m;
            let i0 = ((lo - x0_m) / dx_m).ceil().max(0.0) as usize;
            let i1 = (((hi - x0_m) / dx_m).floor() + 1.0).max(0.0) as usize;
            for (i, d) in dz.iter_mut().enumerate().take(i1.min(count)).skip(i0) {
                let x = x0_m + i as f64 * dx_m;
                let u_hi = x - xa - zone.centre_m;
                let u_lo = x - xb - zone.centre_m;
                *d += scale * (zone.cumulative(u_hi) - zone.cumulative(u_lo));
            }
        }
    }
    dz
}
