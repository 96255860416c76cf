//! Timoshenko beam element: stiffness, consistent mass and displacement shape functions.
//!
//! The consistent two-node Timoshenko element of Friedman & Kosmatka (1993) / Przemieniecki,
//! with rotary inertia, in the local DOF order (w₁, θ₁, w₂, θ₂); w positive downward, θ = dw/dx
//! in the bending sense. docs/model.md §1 gives the matrices; Φ = 12EI/(κGAL²) is the shear
//! parameter and Φ → 0 recovers the Euler–Bernoulli element.

use nalgebra::{Matrix4, Vector4};

/// Cross-section properties of a beam, per unit length, SI units.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct BeamSection {
    /// Bending stiffness EI, N m².
    pub bending_stiffness_n_m2: f64,
    /// Shear stiffness κGA, N.
    pub shear_stiffness_n: f64,
    /// Mass per length ρA, kg/m.
    pub mass_per_length_kg_m: f64,
    /// Rotary inertia per length ρI, kg m.
    pub rotary_inertia_kg_m: f64,
}

impl BeamSection {
    /// Section of a steel-like solid beam from material and geometry:
    /// EI = E·I, κGA = κ·E/(2(1+ν))·A, ρA, ρI.
    pub fn from_material(
        youngs_modulus_pa: f64,
        poisson: f64,
        shear_coefficient: f64,
        density_kg_m3: f64,
        area_m2: f64,
        second_moment_m4: f64,
    ) -> Self {
        let g = youngs_modulus_pa / (2.0 * (1.0 + poisson));
        Self {
            bending_stiffness_n_m2: youngs_modulus_pa * second_moment_m4,
            shear_stiffness_n: shear_coefficient * g * area_m2,
            mass_per_length_kg_m: density_kg_m3 * area_m2,
            rotary_inertia_kg_m: density_kg_m3 * second_moment_m4,
        }
    }

    /// Shear parameter Φ = 12 EI / (κGA L²) of an element of length `length_m`.
    pub fn shear_parameter(&self, length_m: f64) -> f64 {
        12.0 * self.bending_stiffness_n_m2 / (self.shear_stiffness_n * length_m * length_m)
    }

    /// Element stiffness matrix K (docs/model.md §1), N/m, N, N m in the (w₁, θ₁, w₂, θ₂) order.
    pub fn stiffness(&self, length_m: f64) -> Matrix4<f64> {
        let l = length_m;
        let p = self.shear_parameter(l);
        let f = self.bending_stiffness_n_m2 / ((1.0 + p) * l * l * l);
        let l2 = l * l;
        Matrix4::new(
            12.0,
            6.0 * l,
            -12.0,
            6.0 * l,
            6.0 * l,
            (4.0 + p) * l2,
            -6.0 * l,
            (2.0 - p) * l2,
            -12.0,
            -6.0 * l,
            12.0,
            -6.0 * l,
            6.0 * l,
            (2.0 - p) * l2,
            -6.0 * l,
            (4.0 + p) * l2,
        ) * f
    }

    /// Translational part M_ρA of the consistent mass matrix (docs/model.md §1).
    pub fn translational_mass(&self, length_m: f64) -> Matrix4<f64> {
        let l = length_m;
        let p = self.shear_parameter(l);
        let p2 = p * p;
        let f = self.mass_per_length_kg_m * l / (210.0 * (1.0 + p) * (1.0 + p));
        let a = 70.0 * p2 + 147.0 * p + 78.0;
        let b = (35.0 * p2 + 77.0 * p + 44.0) * l / 4.0;
        let c = 35.0 * p2 + 63.0 * p + 27.0;
        let d = (35.0 * p2 + 63.0 * p + 26.0) * l / 4.0;
        let e = (7.0 * p2 + 14.0 * p + 8.0) * l * l / 4.0;
        let g = (7.0 * p2 + 14.0 * p + 6.0) * l * l / 4.0;
        Matrix4::new(a, b, c, -d, b, e, d, -g, c, d, a, -b, -d, -g, -b, e) * f
    }

    /// Rotary-inertia part M_ρI of the consistent mass matrix (docs/model.md §1).
    pub fn rotary_mass(&self, length_m: f64) -> Matrix4<f64> {
        let l = length_m;
        let p = self.shear_parameter(l);
        let f = self.rotary_inertia_kg_m / (30.0 * (1.0 + p) * (1.0 + p) * l);
        let a = 36.0;
        let b = (3.0 - 15.0 * p) * l;
        let e = (10.0 * p * p + 5.0 * p + 4.0) * l * l;
        let g = (5.0 * p * p - 5.0 * p - 1.0) * l * l;
        Matrix4::new(a, b, -a, b, b, e, -b, g, -a, -b, a, -b, b, g, -b, e) * f
    }

    /// Consistent mass matrix M = M_ρA + M_ρI, kg, kg m, kg m².
    pub fn mass(&self, length_m: f64) -> Matrix4<f64> {
        self.translational_mass(length_m) + self.rotary_mass(length_m)
    }

    /// Static deflection under a unit point load at local coordinate `s` ∈ [0, 1] of an element
    /// whose end nodes are held fixed (w = θ = 0), m/N.
    ///
    /// This is the local flexibility that the element's shape functions miss (docs/model.md §6 mesh
    /// artefact). It is exact for the Timoshenko beam: the clamped span split at the load point
    /// into two elements of lengths sL and (1−s)L is the exact static solution, so the
    /// deflection is the (w, w) entry of the inverse of the 2×2 stiffness of the joining node.
    pub fn local_static_flexibility(&self, length_m: f64, s: f64) -> f64 {
        let a = s * length_m;
        let b = (1.0 - s) * length_m;
        let tiny = 1e-9 * length_m;
        if a <= tiny || b <= tiny {
            return 0.0;
        }
        let ka = self.stiffness(a);
        let kb = self.stiffness(b);
        // Joining node: end 2 of element a and end 1 of element b.
        let k11 = ka[(2, 2)] + kb[(0, 0)];
        let k12 = ka[(2, 3)] + kb[(0, 1)];
        let k22 = ka[(3, 3)] + kb[(1, 1)];
        let det = k11 * k22 - k12 * k12;
        k22 / det
    }
}

/// Displacement shape functions N_w(s) of the Timoshenko element (docs/model.md §1), s = x/L ∈ [0, 1]:
/// w(s) = N_w(s) · (w₁, θ₁, w₂, θ₂).
pub fn displacement_shape(shear_parameter: f64, length_m: f64, s: f64) -> Vector4<f64> {
    let p = shear_parameter;
    let l = length_m;
    let s2 = s * s;
    let s3 = s2 * s;
    let f = 1.0 / (1.0 + p);
    Vector4::new(
        f * (1.0 - 3.0 * s2 + 2.0 * s3 + p * (1.0 - s)),
        f * l * (s - 2.0 * s2 + s3 + 0.5 * p * (s - s2)),
        f * (3.0 * s2 - 2.0 * s3 + p * s),
        f * l * (-s2 + s3 + 0.5 * p * (s2 - s)),
    )
}

#[cfg(test)]
mod tests {
    use super::*;

    fn rail() -> BeamSection {
        BeamSection::from_material(2.1e11, 0.3, 0.4, 7850.0, 7.687e-3, 3.055e-5)
    }

    /// Gauss–Legendre nodes and weights on [0, 1], 5 points (exact to degree 9).
    fn gauss5() -> [(f64, f64); 5] {
        let x = [
            0.0,
            -0.538_469_310_105_683,
            0.538_469_310_105_683,
            -0.906_179_845_938_664,
            0.906_179_845_938_664,
        ];
        let w = [
            0.568_888_888_888_889,
            0.478_628_670_499_366,
            0.478_628_670_499_366,
            0.236_926_885_056_189,
            0.236_926_885_056_189,
        ];
        let mut out = [(0.0, 0.0); 5];
        for i in 0..5 {
            out[i] = (0.5 * (x[i] + 1.0), 0.5 * w[i]);
        }
        out
    }

    #[test]
    fn translational_mass_is_the_shape_function_integral() {
        // ∫ρA N_wᵀ N_w dx over the element: the integrand is a degree-6 polynomial in s, so
        // 5-point Gauss is exact; only rounding remains (1e-12 relative).
        let sec = rail();
        for &l in &[0.15, 0.0375, 0.6] {
            let p = sec.shear_parameter(l);
            let mut m = Matrix4::zeros();
            for (s, w) in gauss5() {
                let n = displacement_shape(p, l, s);
                m += n * n.transpose() * (w * l * sec.mass_per_length_kg_m);
            }
            let diff = (m - sec.translational_mass(l)).abs().max();
            assert!(
                diff <= 1e-12 * sec.translational_mass(l).abs().max(),
                "L={l}: {diff}"
            );
        }
    }

    #[test]
    fn euler_bernoulli_limit() {
        // κGA → ∞ gives Φ → 0 and the classical Euler–Bernoulli matrices (Przemieniecki).
        let mut sec = rail();
        sec.shear_stiffness_n *= 1e9;
        let l = 0.15;
        let ei = sec.bending_stiffness_n_m2;
        let k_eb = Matrix4::new(
            12.0,
            6.0 * l,
            -12.0,
            6.0 * l,
            6.0 * l,
            4.0 * l * l,
            -6.0 * l,
            2.0 * l * l,
            -12.0,
            -6.0 * l,
            12.0,
            -6.0 * l,
            6.0 * l,
            2.0 * l * l,
            -6.0 * l,
            4.0 * l * l,
        ) * (ei / (l * l * l));
        let m = sec.mass_per_length_kg_m * l / 420.0;
        let m_eb = Matrix4::new(
            156.0,
            22.0 * l,
            54.0,
            -13.0 * l,
            22.0 * l,
            4.0 * l * l,
            13.0 * l,
            -3.0 * l * l,
            54.0,
            13.0 * l,
            156.0,
            -22.0 * l,
            -13.0 * l,
            -3.0 * l * l,
            -22.0 * l,
            4.0 * l * l,
        ) * m;
        assert!((sec.stiffness(l) - k_eb).abs().max() < 1e-6 * k_eb.abs().max());
        assert!((sec.translational_mass(l) - m_eb).abs().max() < 1e-6 * m_eb.abs().max());
    }

    #[test]
    fn free_free_element_has_two_rigid_body_modes() {
        let sec = rail();
        let k = sec.stiffness(0.15);
        let eig = k.symmetric_eigen();
        let max = eig.eigenvalues.abs().max();
        let zeros = eig
            .eigenvalues
            .iter()
            .filter(|v| v.abs() < 1e-9 * max)
            .count();
        assert_eq!(zeros, 2, "eigenvalues {:?}", eig.eigenvalues);
        // Rigid translation and rotation produce no force.
        let trans = Vector4::new(1.0, 0.0, 1.0, 0.0);
        let rot = Vector4::new(0.0, 1.0, 0.15, 1.0);
        assert!((k * trans).abs().max() < 1e-6);
        assert!((k * rot).abs().max() < 1e-6);
    }

    #[test]
    fn local_flexibility_matches_clamped_euler_beam_and_vanishes_at_nodes() {
        // Euler limit: clamped–clamped span, load at a: w = P a³ b³ / (3 EI L³).
        let mut sec = rail();
        sec.shear_stiffness_n *= 1e9;
        let l: f64 = 0.15;
        for &s in &[0.25, 0.5, 0.8] {
            let (a, b) = (s * l, (1.0 - s) * l);
            let exact = a.powi(3) * b.powi(3) / (3.0 * sec.bending_stiffness_n_m2 * l.powi(3));
            let got = sec.local_static_flexibility(l, s);
            assert!((got / exact - 1.0).abs() < 1e-6, "s={s}: {got} vs {exact}");
        }
        assert_eq!(sec.local_static_flexibility(l, 0.0), 0.0);
        assert_eq!(sec.local_static_flexibility(l, 1.0), 0.0);
        // Pure shear adds P a b / (κGA L) at the load (checked at mid-span where the
        // bending–shear coupling of the redundant moments vanishes by symmetry).
        let rail = rail();
        let s = 0.5;
        let (a, b) = (s * l, (1.0 - s) * l);
        let expect = a.powi(3) * b.powi(3) / (3.0 * rail.bending_stiffness_n_m2 * l.powi(3))
            + a * b / (rail.shear_stiffness_n * l);
        let got = rail.local_static_flexibility(l, s);
        assert!((got / expect - 1.0).abs() < 1e-9, "{got} vs {expect}");
    }
}
