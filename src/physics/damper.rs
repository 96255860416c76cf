//! Rail damper designs and the elastomer that joins a damper mass to the rail.
//!
//! The elastomer is a spring k_d in parallel with two Maxwell elements (spring k_i in series
//! with dashpot c_i), the paper's Eq. (1)–(2):
//!
//! k*(ω) = k_d + Σ_i k_i · iωτ_i / (1 + iωτ_i),   τ_i = c_i / k_i.
//!
//! The three designs of the paper's Fig. 2 (lumped mass, discrete beam, continuous beam) are
//! described here as *layouts*: the bodies (point masses or beams) and where each is attached to
//! the rail, with the fraction of the per-bay elastomer each attachment carries. The track
//! assembly (`track.rs`) turns a layout into matrices.

use num_complex::Complex64;
use serde::{Deserialize, Serialize};

use super::element::BeamSection;

/// One Maxwell element: spring `stiffness_n_per_m` in series with dashpot `damping_n_s_per_m`.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct MaxwellParams {
    /// Spring stiffness k_i, N/m.
    pub stiffness_n_per_m: f64,
    /// Dashpot coefficient c_i, N s/m.
    pub damping_n_s_per_m: f64,
}

impl MaxwellParams {
    /// Relaxation time τ = c/k, s.
    pub fn relaxation_time_s(&self) -> f64 {
        self.damping_n_s_per_m / self.stiffness_n_per_m
    }

    /// Complex stiffness of the element, k · iωτ / (1 + iωτ), N/m.
    pub fn complex_stiffness(&self, omega: f64) -> Complex64 {
        let iwt = Complex64::new(0.0, omega * self.relaxation_time_s());
        self.stiffness_n_per_m * iwt / (1.0 + iwt)
    }
}

/// The elastomer of one bay's damper: a spring k_d in parallel with two Maxwell elements.
///
/// Default (MODEL.md §2, a least-squares fit to the paper's description): k_d = 4.37e8 N/m;
/// k₁ = 2.67e8 N/m, c₁ = 2.26e5 N s/m (relaxation 188 Hz); k₂ = 2.60e8 N/m, c₂ = 2.08e4 N s/m
/// (1990 Hz). Im k*/k_d is then 0.28–0.36 over 100–3000 Hz (the paper's nominal 0.34).
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct Elastomer {
    /// Parallel static spring k_d, N/m (per bay).
    pub static_stiffness_n_per_m: f64,
    /// The two Maxwell elements (per bay).
    pub maxwell: [MaxwellParams; 2],
}

impl Default for Elastomer {
    fn default() -> Self {
        Self {
            static_stiffness_n_per_m: 4.37e8,
            maxwell: [
                MaxwellParams {
                    stiffness_n_per_m: 2.67e8,
                    damping_n_s_per_m: 2.26e5,
                },
                MaxwellParams {
                    stiffness_n_per_m: 2.60e8,
                    damping_n_s_per_m: 2.08e4,
                },
            ],
        }
    }
}

impl Elastomer {
    /// Complex stiffness k*(ω) = k_d + Σ k_i iωτ_i/(1+iωτ_i), N/m (paper Eq. 1–2).
    pub fn complex_stiffness(&self, omega: f64) -> Complex64 {
        self.maxwell.iter().fold(
            Complex64::new(self.static_stiffness_n_per_m, 0.0),
            |acc, m| acc + m.complex_stiffness(omega),
        )
    }

    /// The paper's equivalent loss factor Im k*/k_d (dimensionless).
    pub fn loss_factor(&self, omega: f64) -> f64 {
        self.complex_stiffness(omega).im / self.static_stiffness_n_per_m
    }

    /// Every constant multiplied by `factor` (the relaxation times stay the same).
    pub fn scaled(&self, factor: f64) -> Self {
        let mut out = *self;
        out.static_stiffness_n_per_m *= factor;
        for m in &mut out.maxwell {
            m.stiffness_n_per_m *= factor;
            m.damping_n_s_per_m *= factor;
        }
        out
    }
}

/// A damper beam (discrete or continuous), Timoshenko, SI units.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct DamperBeam {
    /// Mass per length ρA, kg/m.
    pub mass_per_length_kg_m: f64,
    /// Bending stiffness EI, N m².
    pub bending_stiffness_n_m2: f64,
    /// Shear stiffness κGA, N.
    pub shear_stiffness_n: f64,
    /// Radius of gyration of the section, m (rotary inertia ρI = ρA r²).
    pub radius_of_gyration_m: f64,
}

impl DamperBeam {
    /// The beam's section for the element matrices.
    pub fn section(&self) -> BeamSection {
        BeamSection {
            bending_stiffness_n_m2: self.bending_stiffness_n_m2,
            shear_stiffness_n: self.shear_stiffness_n,
            mass_per_length_kg_m: self.mass_per_length_kg_m,
            rotary_inertia_kg_m: self.mass_per_length_kg_m * self.radius_of_gyration_m.powi(2),
        }
    }
}

/// Which damper design is fitted (the paper's Fig. 2 a–c, or none).
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, Serialize, Deserialize, Default)]
#[serde(rename_all = "snake_case")]
pub enum DamperDesign {
    /// No dampers.
    #[default]
    None,
    /// One point mass per bay at mid-span.
    LumpedMass,
    /// One short beam per bay, attached at two rail nodes.
    DiscreteBeam,
    /// One beam along the whole rail attached at every rail node.
    ContinuousBeam,
}

impl DamperDesign {
    /// All designs, in the paper's order.
    pub const ALL: [DamperDesign; 4] = [
        DamperDesign::None,
        DamperDesign::LumpedMass,
        DamperDesign::DiscreteBeam,
        DamperDesign::ContinuousBeam,
    ];

    /// The snake_case name used on the command line and in JSON.
    pub fn name(self) -> &'static str {
        match self {
            DamperDesign::None => "none",
            DamperDesign::LumpedMass => "lumped_mass",
            DamperDesign::DiscreteBeam => "discrete_beam",
            DamperDesign::ContinuousBeam => "continuous_beam",
        }
    }

    /// Parses a snake_case name.
    pub fn from_name(name: &str) -> Option<Self> {
        Self::ALL.into_iter().find(|d| d.name() == name)
    }
}

/// How the Maxwell elements enter the equations of motion.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize, Default)]
#[serde(rename_all = "snake_case", tag = "kind", deny_unknown_fields)]
pub enum MaxwellFormulation {
    /// Massless internal node carried as a first-order state (exact Maxwell element).
    #[default]
    FirstOrder,
    /// A small mass at each internal node (the paper's second-order FE formulation, 0.2 kg per
    /// bay, scaled with the attachment's share of the elastomer).
    InternalMass {
        /// Internal-node mass per bay, kg.
        mass_per_bay_kg: f64,
    },
}

/// Every damper parameter; `Default` is the paper's canonical set (MODEL.md §2) with no damper.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct DamperParams {
    /// The design fitted.
    pub design: DamperDesign,
    /// The per-bay elastomer (before tuning).
    pub elastomer: Elastomer,
    /// Optional tuning frequency f_t, Hz: all elastomer constants are scaled by (f_t/1050 Hz)²
    /// at fixed mass. `None` keeps the canonical constants.
    pub tuning_hz: Option<f64>,
    /// Lumped damper mass per bay, kg.
    pub lumped_mass_kg: f64,
    /// Position of the lumped mass from the bay's first sleeper, m.
    pub lumped_position_m: f64,
    /// The discrete beam of each bay.
    pub discrete_beam: DamperBeam,
    /// Length of the discrete beam, m (attached at both ends).
    pub discrete_beam_length_m: f64,
    /// Position of the discrete beam's first attachment from the bay's first sleeper, m.
    pub discrete_beam_start_m: f64,
    /// The continuous beam along the whole rail.
    pub continuous_beam: DamperBeam,
    /// Maxwell formulation.
    pub formulation: MaxwellFormulation,
}

impl Default for DamperParams {
    fn default() -> Self {
        Self {
            design: DamperDesign::None,
            elastomer: Elastomer::default(),
            tuning_hz: None,
            lumped_mass_kg: 18.0,
            lumped_position_m: 0.3,
            discrete_beam: DamperBeam {
                mass_per_length_kg_m: 60.0,
                bending_stiffness_n_m2: 1.4e5,
                shear_stiffness_n: 5.1e8,
                radius_of_gyration_m: 0.009,
            },
            discrete_beam_length_m: 0.30,
            discrete_beam_start_m: 0.15,
            continuous_beam: DamperBeam {
                mass_per_length_kg_m: 30.0,
                bending_stiffness_n_m2: 2.7e4,
                shear_stiffness_n: 2.6e8,
                radius_of_gyration_m: 0.009,
            },
            formulation: MaxwellFormulation::FirstOrder,
        }
    }
}

/// Reference tuning of the canonical elastomer, Hz.
pub const CANONICAL_TUNING_HZ: f64 = 1050.0;

impl DamperParams {
    /// The canonical parameters with `design` fitted.
    pub fn with_design(design: DamperDesign) -> Self {
        Self {
            design,
            ..Self::default()
        }
    }

    /// The per-bay elastomer after tuning.
    pub fn tuned_elastomer(&self) -> Elastomer {
        match self.tuning_hz {
            Some(f) => self.elastomer.scaled((f / CANONICAL_TUNING_HZ).powi(2)),
            None => self.elastomer,
        }
    }
}

/// A body of a damper layout.
#[derive(Clone, Debug, PartialEq)]
pub enum DamperBody {
    /// A point mass, kg, with one vertical DOF, located at rail node `node`.
    Mass {
        /// Rail node it sits at (for DOF ordering).
        node: usize,
        /// Mass, kg.
        mass_kg: f64,
    },
    /// A Timoshenko beam whose nodes lie above consecutive rail nodes `first_node..=last_node`
    /// (one element per rail element).
    Beam {
        /// First rail node under the beam.
        first_node: usize,
        /// Last rail node under the beam.
        last_node: usize,
        /// Beam section.
        section: BeamSection,
    },
}

/// An elastomer joint between a rail node and a damper body node.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Attachment {
    /// Rail node index.
    pub rail_node: usize,
    /// Index of the body in the layout.
    pub body: usize,
    /// Rail node index of the body node it joins (equal to `rail_node`).
    pub body_node: usize,
    /// Share of the per-bay elastomer this joint carries (1 for a lumped mass, ½ for each end
    /// of a discrete beam, 1/(elements per bay) for the continuous beam).
    pub fraction: f64,
}

/// The bodies and joints of a damper design on a given mesh.
#[derive(Clone, Debug, PartialEq, Default)]
pub struct DamperLayout {
    /// Damper bodies.
    pub bodies: Vec<DamperBody>,
    /// Elastomer joints.
    pub attachments: Vec<Attachment>,
}

/// Why a damper layout cannot be built on the mesh.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum LayoutError {
    /// A design position does not fall on a rail node.
    #[error(
        "{what} at {position_m} m from the sleeper is not on a rail node (element length {element_m} m)"
    )]
    OffNode {
        /// Which position.
        what: &'static str,
        /// The position, m from the bay's first sleeper.
        position_m: f64,
        /// Element length, m.
        element_m: f64,
    },
}

fn node_offset(
    what: &'static str,
    position_m: f64,
    element_m: f64,
    elements_per_bay: usize,
) -> Result<usize, LayoutError> {
    let k = (position_m / element_m).round();
    if !(k >= 0.0 && k <= elements_per_bay as f64) || (k * element_m - position_m).abs() > 1e-6 {
        return Err(LayoutError::OffNode {
            what,
            position_m,
            element_m,
        });
    }
    Ok(k as usize)
}

impl DamperParams {
    /// The layout of this design on a rail of `bays` bays with `elements_per_bay` elements each
    /// (rail nodes 0 … bays·elements_per_bay, a sleeper every `elements_per_bay` nodes).
    pub fn layout(
        &self,
        bays: usize,
        elements_per_bay: usize,
        element_m: f64,
    ) -> Result<DamperLayout, LayoutError> {
        let mut layout = DamperLayout::default();
        match self.design {
            DamperDesign::None => {}
            DamperDesign::LumpedMass => {
                let off = node_offset(
                    "lumped mass",
                    self.lumped_position_m,
                    element_m,
                    elements_per_bay,
                )?;
                for bay in 0..bays {
                    let node = bay * elements_per_bay + off;
                    layout.bodies.push(DamperBody::Mass {
                        node,
                        mass_kg: self.lumped_mass_kg,
                    });
                    layout.attachments.push(Attachment {
                        rail_node: node,
                        body: bay,
                        body_node: node,
                        fraction: 1.0,
                    });
                }
            }
            DamperDesign::DiscreteBeam => {
                let start = node_offset(
                    "discrete beam start",
                    self.discrete_beam_start_m,
                    element_m,
                    elements_per_bay,
                )?;
                let end = node_offset(
                    "discrete beam end",
                    self.discrete_beam_start_m + self.discrete_beam_length_m,
                    element_m,
                    elements_per_bay,
                )?;
                let section = self.discrete_beam.section();
                for bay in 0..bays {
                    let first = bay * elements_per_bay + start;
                    let last = bay * elements_per_bay + end;
                    layout.bodies.push(DamperBody::Beam {
                        first_node: first,
                        last_node: last,
                        section,
                    });
                    for node in [first, last] {
                        layout.attachments.push(Attachment {
                            rail_node: node,
                            body: bay,
                            body_node: node,
                            fraction: 0.5,
                        });
                    }
                }
            }
            DamperDesign::ContinuousBeam => {
                let last = bays * elements_per_bay;
                layout.bodies.push(DamperBody::Beam {
                    first_node: 0,
                    last_node: last,
                    section: self.continuous_beam.section(),
                });
                for node in 0..=last {
                    layout.attachments.push(Attachment {
                        rail_node: node,
                        body: 0,
                        body_node: node,
                        fraction: 1.0 / elements_per_bay as f64,
                    });
                }
            }
        }
        Ok(layout)
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use std::f64::consts::PI;

    #[test]
    fn canonical_elastomer_matches_model_md() {
        // MODEL.md §2: Im k*/k_d = 0.28, 0.36, 0.35, 0.31 at 100, 300, 1000, 3000 Hz and
        // Re k*/k_d from 1.14 to 2.02 (quoted to 2 digits: tolerance 0.01).
        let e = Elastomer::default();
        for (f, eta) in [(100.0, 0.28), (300.0, 0.36), (1000.0, 0.35), (3000.0, 0.31)] {
            let got = e.loss_factor(2.0 * PI * f);
            assert!((got - eta).abs() < 0.01, "{f} Hz: {got}");
        }
        let re100 = e.complex_stiffness(2.0 * PI * 100.0).re / e.static_stiffness_n_per_m;
        let re3k = e.complex_stiffness(2.0 * PI * 3000.0).re / e.static_stiffness_n_per_m;
        assert!((re100 - 1.14).abs() < 0.01, "{re100}");
        assert!((re3k - 2.02).abs() < 0.01, "{re3k}");
    }

    #[test]
    fn maxwell_limits() {
        // ω → 0: k·iωτ (a dashpot, no static force); ω → ∞: the spring alone.
        let m = MaxwellParams {
            stiffness_n_per_m: 2.0e8,
            damping_n_s_per_m: 1.0e5,
        };
        let low = m.complex_stiffness(1e-6);
        assert!((low.im / (2.0e8 * 1e-6 * 5e-4) - 1.0).abs() < 1e-6 && low.re.abs() < 1e-9);
        assert!((m.complex_stiffness(1e9).re / 2.0e8 - 1.0).abs() < 1e-6);
    }

    #[test]
    fn layouts_sit_on_nodes_and_share_the_elastomer() {
        let p = DamperParams::with_design(DamperDesign::DiscreteBeam);
        let l = p.layout(50, 4, 0.15).expect("layout");
        assert_eq!(l.bodies.len(), 50);
        let total: f64 = l.attachments.iter().map(|a| a.fraction).sum();
        assert!((total - 50.0).abs() < 1e-12);
        assert_eq!(l.attachments[0].rail_node, 1);
        assert_eq!(l.attachments[1].rail_node, 3);
        let c = DamperParams::with_design(DamperDesign::ContinuousBeam).layout(50, 4, 0.15);
        let c = c.expect("layout");
        assert_eq!(c.attachments.len(), 201);
        let lm = DamperParams::with_design(DamperDesign::LumpedMass);
        assert!(lm.layout(50, 3, 0.2).is_err());
        assert_eq!(
            lm.layout(50, 8, 0.075).expect("layout").attachments[1].rail_node,
            12
        );
    }
}
