//! Normal wheel–rail contact law (MODEL.md §6).
//!
//! Compression δ = z_w − w_r(x_w) + r_f(x_w) (m, positive = pressed together); F = 0 for δ ≤ 0
//! (loss of contact). The paper's linear Hertzian spring F = k_H δ, or the non-linear Hertz law
//! F = C_H δ^{3/2} with C_H chosen so that dF/dδ = k_H at the static load P.

use serde::{Deserialize, Serialize};

/// Which contact law.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, Serialize, Deserialize, Default)]
#[serde(rename_all = "snake_case")]
pub enum ContactKind {
    /// F = k_H δ (the paper's linearised Hertzian spring).
    #[default]
    Linear,
    /// F = C_H δ^{3/2}, tangent stiffness k_H at the static load.
    Hertz,
}

/// The paper's contact stiffness k_H, N/m.
pub const PAPER_CONTACT_STIFFNESS_N_PER_M: f64 = 1.4e9;

/// A contact law ready to evaluate.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum ContactLaw {
    /// F = k δ.
    Linear {
        /// k_H, N/m.
        stiffness_n_per_m: f64,
    },
    /// F = C δ^{3/2}.
    Hertz {
        /// C_H, N/m^{3/2}.
        coefficient: f64,
    },
}

impl ContactLaw {
    /// The law of `kind` with tangent stiffness `k_h` at static load `p`:
    /// Hertz: δ₀ = 3P/(2k_H), C_H = P/δ₀^{3/2}.
    pub fn new(kind: ContactKind, k_h: f64, static_load_n: f64) -> Self {
        match kind {
            ContactKind::Linear => ContactLaw::Linear {
                stiffness_n_per_m: k_h,
            },
            ContactKind::Hertz => {
                let d0 = 1.5 * static_load_n / k_h;
                ContactLaw::Hertz {
                    coefficient: static_load_n / d0.powf(1.5),
                }
            }
        }
    }

    /// Force F(δ), N (0 for δ ≤ 0).
    pub fn force(&self, delta_m: f64) -> f64 {
        if delta_m <= 0.0 {
            return 0.0;
        }
        match *self {
            ContactLaw::Linear { stiffness_n_per_m } => stiffness_n_per_m * delta_m,
            ContactLaw::Hertz { coefficient } => coefficient * delta_m * delta_m.sqrt(),
        }
    }

    /// Tangent stiffness dF/dδ, N/m (0 for δ ≤ 0).
    pub fn stiffness(&self, delta_m: f64) -> f64 {
        if delta_m <= 0.0 {
            return 0.0;
        }
        match *self {
            ContactLaw::Linear { stiffness_n_per_m } => stiffness_n_per_m,
            ContactLaw::Hertz { coefficient } => 1.5 * coefficient * delta_m.sqrt(),
        }
    }

    /// Compression at force F ≥ 0, m (inverse of [`ContactLaw::force`]).
    pub fn compression(&self, force_n: f64) -> f64 {
        if force_n <= 0.0 {
            return 0.0;
        }
        match *self {
            ContactLaw::Linear { stiffness_n_per_m } => force_n / stiffness_n_per_m,
            ContactLaw::Hertz { coefficient } => (force_n / coefficient).powf(2.0 / 3.0),
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn hertz_has_the_linear_tangent_at_the_static_load() {
        let p = 100e3;
        let law = ContactLaw::new(ContactKind::Hertz, 1.4e9, p);
        let d0 = law.compression(p);
        assert!((law.force(d0) / p - 1.0).abs() < 1e-12);
        assert!((law.stiffness(d0) / 1.4e9 - 1.0).abs() < 1e-12);
        // Finite-difference tangent (central, h = 1e-9 m: truncation ~ (h/δ₀)² ≈ 1e-8).
        let h = 1e-9;
        let fd = (law.force(d0 + h) - law.force(d0 - h)) / (2.0 * h);
        assert!((fd / 1.4e9 - 1.0).abs() < 1e-5);
        assert_eq!(law.force(-1e-6), 0.0);
        assert_eq!(law.stiffness(0.0), 0.0);
    }
}
