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
