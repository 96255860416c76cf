//! Rail damper designs and the elastomer that joins a damper mass to the rail.
//!
//! The elastomer is a spring k_d in parallel with two Maxwell elements (spring k_i in series
//! with dashpot c_i), the paper's Eq. (1)–(2):
//!
//! k*(ω) = k_d + Σ_i k_i · iωτ_i / (1 + iωτ_i),   τ_i = c_i / k_i.
//!
//! The three designs of the paper's Fig. 2 (lumped mass, discrete beam, continuous beam), and the
//! two-frequency design (the kind the paper's test site used, "two beams and two tuning
//! frequencies", with railwear's own masses and tunings, which the paper does not give: two
//! absorber masses per bay, each on its own elastomer, see [`TwoFrequencyParams`]), are
//! described here as *layouts*: the bodies (point masses or beams) and where each is attached to
//! the rail, with the fraction of the per-bay elastomer each attachment carries. The track
//! assembly (`track.rs`) turns a layout into matrices.

use num_complex::Complex64;
use serde::{Deserialize, Serialize};

use super::element::BeamSection;
use super::temperature::TemperatureShift;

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
/// Default (docs/model.md §2, a least-squares fit to the paper's description): k_d = 4.37e8 N/m;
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

    /// The elastomer at `temperature_c`, °C, its constants being those at the shift's
    /// reference temperature (time–temperature superposition, `temperature.rs`): every
    /// relaxation time τ_i = c_i/k_i multiplied by the shift factor a_T (c_i → a_T c_i, k_i
    /// unchanged) and k_d multiplied by [`TemperatureShift::static_stiffness_ratio`] (T/T_ref
    /// in kelvin with entropic elasticity). At the reference temperature it is `self`, bit for
    /// bit. Unchecked: [`TemperatureShift::check`] first.
    pub fn at_temperature(&self, shift: &TemperatureShift, temperature_c: f64) -> Self {
        if temperature_c == shift.reference_temperature_c {
            return *self;
        }
        let a_t = shift.shift_factor(temperature_c);
        let mut out = *self;
        out.static_stiffness_n_per_m *= shift.static_stiffness_ratio(temperature_c);
        for m in &mut out.maxwell {
            m.damping_n_s_per_m *= a_t;
        }
        out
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

/// Which damper design is fitted (the paper's Fig. 2 a–c, railwear's two-frequency design of
/// the test site's kind, or none).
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
    /// Two absorber masses per bay, each on its own elastomer tuned to its own frequency
    /// ([`TwoFrequencyParams`]; the paper's test-site design).
    TwoFrequency,
}

impl DamperDesign {
    /// All designs: the paper's Fig. 2 order, then the two-frequency design.
    pub const ALL: [DamperDesign; 5] = [
        DamperDesign::None,
        DamperDesign::LumpedMass,
        DamperDesign::DiscreteBeam,
        DamperDesign::ContinuousBeam,
        DamperDesign::TwoFrequency,
    ];

    /// The snake_case name used on the command line and in JSON.
    pub fn name(self) -> &'static str {
        match self {
            DamperDesign::None => "none",
            DamperDesign::LumpedMass => "lumped_mass",
            DamperDesign::DiscreteBeam => "discrete_beam",
            DamperDesign::ContinuousBeam => "continuous_beam",
            DamperDesign::TwoFrequency => "two_frequency",
        }
    }
}

/// How the Maxwell elements enter the equations of motion.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case", tag = "kind", deny_unknown_fields)]
pub enum MaxwellFormulation {
    /// Massless internal node carried as a first-order state (exact Maxwell element). A
    /// struct variant with no fields, not a unit one: serde ignores unknown fields beside the
    /// tag of a unit variant even under `deny_unknown_fields`.
    FirstOrder {},
    /// A small mass at each internal node (the paper's second-order FE formulation, 0.2 kg per
    /// bay, scaled with the attachment's share of the elastomer).
    InternalMass {
        /// Internal-node mass per bay, kg.
        mass_per_bay_kg: f64,
    },
}

/// The exact first-order formulation.
impl Default for MaxwellFormulation {
    fn default() -> Self {
        MaxwellFormulation::FirstOrder {}
    }
}

/// Lowest damper tuning frequency accepted, Hz (for `tuning_hz` and the two-frequency tunings).
pub const MIN_TUNING_HZ: f64 = 100.0;

/// Highest damper tuning frequency accepted, Hz.
pub const MAX_TUNING_HZ: f64 = 5000.0;

/// Smallest two-frequency absorber mass accepted, kg.
pub const MIN_ABSORBER_MASS_KG: f64 = 0.1;

/// Largest two-frequency absorber mass accepted, kg.
pub const MAX_ABSORBER_MASS_KG: f64 = 100.0;

/// A two-frequency damper of the kind of the paper's test site ("two beams and two tuning
/// frequencies"; its masses and tunings are railwear's own, the paper gives none), modelled as
/// the product is built: two absorber masses per bay (the two tuned blocks), both
/// clipped over the same length of rail ([`DamperParams::clip_length_m`], 0.3 m by default, so
/// each mass and its elastomer are shared by the rail nodes the clip covers), each through its
/// own copy of the per-bay elastomer ([`DamperParams::elastomer`]) scaled by s_i. **Its masses
/// and tunings are this model's choice, not the paper's**: the paper names the product but
/// gives none of its parameters, so the report keeps it out of the paper's claims ("beyond the
/// paper").
///
/// **Tuning rule.** s_i is chosen so that mass i on its elastomer, on a rigid rail, resonates at
/// f_i: s_i · Re k*(2π f_i) = m_i (2π f_i)², with k* the elastomer's complex stiffness (paper
/// Eq. 1–2), the same rule as [`DamperParams::tuning_hz`] for the single-frequency designs.
/// Because Re k* grows with frequency (1.14 k_d at 100 Hz, 2.02 k_d at 3 kHz) this is exact
/// where a plain (f/f_0)² scaling would land a few per cent off; for the canonical 18 kg it
/// gives s = 1.04 at 1050 Hz (the canonical elastomer itself tunes 18 kg to 1027 Hz,
/// docs/model.md §2).
///
/// **Defaults (choice).** 2 × 9 kg, so that the total mass per bay equals the lumped-mass
/// design's 18 kg and the two designs compare at equal added mass; tunings 600 Hz and 1200 Hz,
/// an octave apart, chosen on a grid (lower 400–700 Hz × upper 900–1400 Hz) of the mean decay
/// rate over the 500–2000 Hz bands: with the 0.3 m clip and the hysteretic rail loss it is
/// the grid's best on stiff pads (14.0 dB/m against 13.1 for the canonical lumped mass) and
/// within 0.04 dB/m of the best on soft pads, where the undamped rail decays slowest (6.33
/// against 6.37 at 600/1400 Hz, and 5.5 for the lumped mass; `docs/decay.md`). The lower mass
/// covers the 500–800 Hz bands just above the rail-on-pad resonance, which a single 1 kHz
/// absorber barely reaches; the upper one the pinned–pinned region. Both masses at mid-span
/// (0.3 m from the sleeper), where the test site's clip-on dampers sit in pairs.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct TwoFrequencyParams {
    /// The two absorber masses per bay, kg (each 0.1 to 100 kg).
    pub masses_kg: [f64; 2],
    /// Tuning frequency of each mass, Hz (each 100 to 5000 Hz).
    pub tunings_hz: [f64; 2],
    /// Position of both masses from the bay's first sleeper, m (on a rail node).
    pub position_m: f64,
}

impl Default for TwoFrequencyParams {
    fn default() -> Self {
        Self {
            masses_kg: [9.0, 9.0],
            tunings_hz: [600.0, 1200.0],
            position_m: 0.3,
        }
    }
}

impl TwoFrequencyParams {
    /// Elastomer scale s_i of each mass on `elastomer` (the tuning rule in the type's docs):
    /// s_i = m_i (2π f_i)² / Re k*(2π f_i), dimensionless.
    pub fn elastomer_scales(&self, elastomer: &Elastomer) -> [f64; 2] {
        std::array::from_fn(|i| {
            let w = 2.0 * std::f64::consts::PI * self.tunings_hz[i];
            self.masses_kg[i] * w * w / elastomer.complex_stiffness(w).re
        })
    }
}

/// Every damper parameter; `Default` is the paper's canonical set (docs/model.md §2) with no damper.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct DamperParams {
    /// The design fitted.
    pub design: DamperDesign,
    /// The per-bay elastomer (before tuning).
    pub elastomer: Elastomer,
    /// Optional tuning frequency f_t, Hz: all elastomer constants are scaled by the one factor
    /// s that makes the absorber mass on the scaled elastomer resonate at f_t on a rigid rail
    /// ([`DamperParams::tuned_elastomer`]), at fixed mass. `None` keeps the canonical constants
    /// (18 kg on them resonates at ≈ 1027 Hz). Not for the two-frequency design,
    /// which has its own tunings ([`TwoFrequencyParams::tunings_hz`]).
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
    /// The two-frequency design's masses, tunings and position.
    pub two_frequency: TwoFrequencyParams,
    /// Maxwell formulation.
    pub formulation: MaxwellFormulation,
    /// Length of rail a lumped or two-frequency absorber is clipped over, m, centred on its
    /// position: its mass and elastomer are shared among the rail nodes the clip covers, each
    /// node's share its tributary length inside the clip over the clip length, every share
    /// tuned alike (the same mass-to-stiffness ratio, so the rigid-rail tuning is unchanged).
    /// 0 puts the absorber on one rail node. How the clipped mass moves is `clip_model`: one
    /// rigid block heaving and pitching (default) or the shares each on their own. From 0 to
    /// the sleeper spacing, inside the bay (docs/model.md §2.2).
    pub clip_length_m: f64,
    /// How a clipped absorber (`clip_length_m` > 0) moves on its clip: one rigid block per
    /// absorber mass, heave and pitch (default) or the independent shares ([`ClipModel`],
    /// docs/model.md §2.2, where the two are compared).
    pub clip_model: ClipModel,
    /// Temperature of the elastomer, °C (default the reference temperature, 20 °C, where
    /// `elastomer` and every tuning hold as given): the tuned elastomer is shifted to it
    /// ([`DamperParams::tuned_elastomer`], [`Elastomer::at_temperature`]).
    pub elastomer_temperature_c: f64,
    /// The elastomer's temperature dependence (WLF about 20 °C for a butyl-type compound
    /// and entropic static stiffness by default, [`TemperatureShift`]).
    pub elastomer_shift: TemperatureShift,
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
            two_frequency: TwoFrequencyParams::default(),
            formulation: MaxwellFormulation::FirstOrder {},
            clip_length_m: DEFAULT_CLIP_LENGTH_M,
            clip_model: ClipModel::default(),
            elastomer_temperature_c: crate::physics::temperature::DEFAULT_REFERENCE_TEMPERATURE_C,
            elastomer_shift: TemperatureShift::default(),
        }
    }
}

/// How a lumped or two-frequency absorber clipped over a length of rail
/// ([`DamperParams::clip_length_m`] > 0) is modelled (docs/model.md §2.2, where the two are
/// compared).
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, Serialize, Deserialize, Default)]
#[serde(rename_all = "snake_case")]
pub enum ClipModel {
    /// What a clip-on absorber is (the default since 2026-12-25): each absorber mass one rigid
    /// block as long as the clip, heaving and pitching (inertia m ℓ²/12) on its elastomer
    /// spread uniformly along the clip ([`DamperBody::Block`]): two DOFs per mass and two
    /// elastomer joints, heave (the Maxwell elastomer) and pitch (a Kelvin–Voigt element with
    /// the elastomer's complex stiffness at the block's tuning,
    /// `physics::track::pitch_kelvin_voigt`), whatever the mesh.
    #[default]
    RigidBlock,
    /// The absorber's mass and elastomer shared among the rail nodes the clip covers, each
    /// node's share moving on its own (railwear's clip from 2026-12-18 to 2026-12-25, the
    /// default then): one mass and one elastomer per covered node, so its cost grows with the
    /// mesh.
    Shares,
}

impl ClipModel {
    /// The snake_case name used in JSON.
    pub fn name(self) -> &'static str {
        match self {
            ClipModel::RigidBlock => "rigid_block",
            ClipModel::Shares => "shares",
        }
    }
}

/// Default [`DamperParams::clip_length_m`], m: 0.3 m, about the length of rail a clip-on
/// tuned absorber product grips (its clamp and elastomer blocks span roughly half a sleeper
/// bay). A choice: the paper gives no attachment length. With it the 0.6 m bay's mid-span
/// absorber covers the nodes from 0.15 m to 0.45 m; on the point absorber (0) the 1250 Hz
/// decay rate collapses because the single node sits on a node of the wave (docs/model.md
/// §2.2). A lumped or two-frequency absorber on a bay shorter than twice its distance from the
/// nearer sleeper plus the clip needs a shorter `clip_length_m` (a 422 names it).
pub const DEFAULT_CLIP_LENGTH_M: f64 = 0.3;

/// The tuning the canonical elastomer was fitted for, Hz (the fit's aim; 18 kg on the
/// fitted constants actually resonates at 1027 Hz, [`DamperParams::natural_frequency_hz`]).
/// The reference of the old (f/1050 Hz)² rule, kept for its test.
pub const CANONICAL_TUNING_HZ: f64 = 1050.0;

impl DamperParams {
    /// The canonical parameters with `design` fitted.
    pub fn with_design(design: DamperDesign) -> Self {
        Self {
            design,
            ..Self::default()
        }
    }

    /// The absorber mass one bay's elastomer carries, kg, on bays of `bay_length_m`: the
    /// lumped mass, the discrete beam's mass, or one bay's length of the continuous beam (the
    /// two-frequency design tunes each of its masses separately; `None` for it and for no
    /// damper).
    pub fn absorber_mass_per_bay_kg(&self, bay_length_m: f64) -> Option<f64> {
        match self.design {
            DamperDesign::LumpedMass => Some(self.lumped_mass_kg),
            DamperDesign::DiscreteBeam => {
                Some(self.discrete_beam.mass_per_length_kg_m * self.discrete_beam_length_m)
            }
            DamperDesign::ContinuousBeam => {
                Some(self.continuous_beam.mass_per_length_kg_m * bay_length_m)
            }
            DamperDesign::None | DamperDesign::TwoFrequency => None,
        }
    }

    /// The per-bay elastomer after tuning, on bays of `bay_length_m`, at the elastomer's
    /// temperature. With `tuning_hz` = f_t every elastomer constant (k_d, k_i, c_i) is scaled
    /// by s, which keeps the relaxation times and so scales k*(ω) by s, with s chosen so that
    /// the absorber mass m of one bay on the scaled elastomer, on a rigid rail, resonates at
    /// f_t:
    ///
    /// s · Re k*(2π f_t) = m (2π f_t)²
    ///
    /// (paper Eq. 1–2 for k*). The elastomer stiffens with frequency (Re k* is 1.14 k_d at
    /// 100 Hz and 2.02 k_d at 3 kHz), so the requested tuning is the absorber's natural
    /// frequency exactly, where a plain (f_t/1050 Hz)² scaling lands a few per cent off.
    /// Without `tuning_hz` the canonical constants are kept (18 kg on them resonates at
    /// [`DamperParams::natural_frequency_hz`] ≈ 1027 Hz). The tuning holds at the shift's
    /// reference temperature (a designer tunes at 20 °C); the tuned elastomer is then moved to
    /// `elastomer_temperature_c` ([`Elastomer::at_temperature`]; unchanged at the reference).
    pub fn tuned_elastomer(&self, bay_length_m: f64) -> Elastomer {
        self.reference_tuned_elastomer(bay_length_m)
            .at_temperature(&self.elastomer_shift, self.elastomer_temperature_c)
    }

    /// The per-bay elastomer after tuning at the reference temperature (the
    /// [`DamperParams::tuned_elastomer`] before its temperature shift).
    pub fn reference_tuned_elastomer(&self, bay_length_m: f64) -> Elastomer {
        match (self.tuning_hz, self.absorber_mass_per_bay_kg(bay_length_m)) {
            (Some(f), Some(m)) => {
                let w = 2.0 * std::f64::consts::PI * f;
                self.elastomer
                    .scaled(m * w * w / self.elastomer.complex_stiffness(w).re)
            }
            _ => self.elastomer,
        }
    }

    /// The natural frequency of one bay's absorber mass on its tuned elastomer (at the
    /// elastomer's temperature) on a rigid rail, Hz: the root of Re k*(2πf) = m (2πf)², found
    /// by bisection on 10 Hz–20 kHz ([`rigid_rail_resonance_hz`]; the actual tuning a study
    /// shows beside the requested one). `None` without a single absorber mass or when the
    /// range holds no root.
    pub fn natural_frequency_hz(&self, bay_length_m: f64) -> Option<f64> {
        let m = self.absorber_mass_per_bay_kg(bay_length_m)?;
        rigid_rail_resonance_hz(&self.tuned_elastomer(bay_length_m), m)
    }
}

/// The range [`rigid_rail_resonance_hz`] searches, Hz (low, high).
pub const RESONANCE_SEARCH_HZ: (f64, f64) = (10.0, 20_000.0);

/// The natural frequency of a mass `mass_kg` on `elastomer` on a rigid rail, Hz: the root of
/// Re k*(2πf) = m (2πf)², found by bisection on [`RESONANCE_SEARCH_HZ`] (10 Hz–20 kHz).
/// `None` when the range holds no root.
pub fn rigid_rail_resonance_hz(elastomer: &Elastomer, mass_kg: f64) -> Option<f64> {
    let g = |f: f64| {
        let w = 2.0 * std::f64::consts::PI * f;
        elastomer.complex_stiffness(w).re - mass_kg * w * w
    };
    let (mut lo, mut hi) = RESONANCE_SEARCH_HZ;
    if !(g(lo) > 0.0 && g(hi) < 0.0) {
        return None;
    }
    // Re k* grows slower than ω², so g has one sign change; 60 halvings reach rounding.
    for _ in 0..60 {
        let mid = 0.5 * (lo + hi);
        if g(mid) > 0.0 {
            lo = mid;
        } else {
            hi = mid;
        }
    }
    Some(0.5 * (lo + hi))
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
    /// A rigid clip-on block ([`ClipModel::RigidBlock`]): heave w and pitch θ about its centre,
    /// mass `mass_kg` and pitch inertia m ℓ²/12 (a uniform block as long as its clip), on the
    /// absorber's elastomer spread uniformly over the clip [c − ℓ/2, c + ℓ/2] and scaled by
    /// `elastomer_scale`. The elastomer acts on the block's motion relative to the rail's
    /// mean displacement over the clip (heave, stiffness scale 1) and the rail's mean slope
    /// over it (pitch, scale ℓ²/12 m²), the rigid-body part of the relative displacement
    /// field (the track assembles both, [`crate::physics::track::TrackModel::new`]).
    Block {
        /// Rail node nearest the centre (for DOF ordering).
        node: usize,
        /// Centre of the clip, m from the rail's first node.
        centre_m: f64,
        /// Clip (and block) length ℓ, m.
        length_m: f64,
        /// Mass, kg.
        mass_kg: f64,
        /// Scale of the per-bay elastomer the block sits on (1 for the lumped mass, s_i of
        /// [`TwoFrequencyParams::elastomer_scales`] for a two-frequency mass).
        elastomer_scale: f64,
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
    /// Scale of the per-bay elastomer this joint carries, every constant multiplied by it (1 for
    /// a lumped mass, ½ for each end of a discrete beam, 1/(elements per bay) for the continuous
    /// beam, s_i of [`TwoFrequencyParams::elastomer_scales`] for a two-frequency mass).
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
    /// A clip reaches outside its bay.
    #[error(
        "{what}: a clip of {clip_m} m centred {position_m} m from the sleeper leaves the bay of {bay_m} m"
    )]
    ClipOutsideBay {
        /// Which absorber.
        what: &'static str,
        /// The absorber's position, m from the bay's first sleeper.
        position_m: f64,
        /// Clip length, m.
        clip_m: f64,
        /// Bay length, m.
        bay_m: f64,
    },
}

/// The rail nodes (offsets within a bay, 0 … elements_per_bay) a clip of `clip_m` centred at
/// `position_m` covers, with each node's share: its tributary length (±½ element around the
/// node) inside the clip over the clip length; the shares sum to 1. A zero clip is the node
/// at the position, share 1.
fn clip_shares(
    what: &'static str,
    position_m: f64,
    clip_m: f64,
    element_m: f64,
    elements_per_bay: usize,
) -> Result<Vec<(usize, f64)>, LayoutError> {
    if clip_m <= 0.0 {
        return Ok(vec![(
            node_offset(what, position_m, element_m, elements_per_bay)?,
            1.0,
        )]);
    }
    let bay_m = element_m * elements_per_bay as f64;
    let (a, b) = (position_m - 0.5 * clip_m, position_m + 0.5 * clip_m);
    if a < -1e-9 || b > bay_m + 1e-9 {
        return Err(LayoutError::ClipOutsideBay {
            what,
            position_m,
            clip_m,
            bay_m,
        });
    }
    Ok((0..=elements_per_bay)
        .filter_map(|k| {
            let x = k as f64 * element_m;
            let overlap = (x + 0.5 * element_m).min(b) - (x - 0.5 * element_m).max(a);
            (overlap > 1e-12 * clip_m).then_some((k, overlap / clip_m))
        })
        .collect())
}

/// The node offset (0 … elements_per_bay) nearest a clip of `clip_m` centred at `position_m`,
/// after checking that the clip stays inside its bay.
fn clip_node(
    what: &'static str,
    position_m: f64,
    clip_m: f64,
    element_m: f64,
    elements_per_bay: usize,
) -> Result<usize, LayoutError> {
    let bay_m = element_m * elements_per_bay as f64;
    if position_m - 0.5 * clip_m < -1e-9 || position_m + 0.5 * clip_m > bay_m + 1e-9 {
        return Err(LayoutError::ClipOutsideBay {
            what,
            position_m,
            clip_m,
            bay_m,
        });
    }
    Ok(((position_m / element_m).round().max(0.0) as usize).min(elements_per_bay))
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
    /// Whether the absorber masses are rigid clip blocks: a clip longer than 0 under
    /// [`ClipModel::RigidBlock`].
    fn rigid_clip(&self) -> bool {
        self.clip_length_m > 0.0 && self.clip_model == ClipModel::RigidBlock
    }

    /// The rigid block of one absorber mass in the bay starting at rail node `first_node`,
    /// centred `position_m` from its sleeper (nearest node `first_node + at`).
    fn block(
        &self,
        first_node: usize,
        at: usize,
        element_m: f64,
        position_m: f64,
        mass_kg: f64,
        elastomer_scale: f64,
    ) -> DamperBody {
        DamperBody::Block {
            node: first_node + at,
            centre_m: first_node as f64 * element_m + position_m,
            length_m: self.clip_length_m,
            mass_kg,
            elastomer_scale,
        }
    }

    /// Lays out absorber masses `masses` (mass in kg, elastomer scale) clipped at `position_m`
    /// from each bay's start (`what` names them in errors): one rigid block per mass and bay
    /// under [`ClipModel::RigidBlock`] with a clip, otherwise the masses shared among the clip's
    /// nodes, each share on its own (a point mass when the clip is shorter than an element).
    fn clipped_masses(
        &self,
        layout: &mut DamperLayout,
        bays: usize,
        elements_per_bay: usize,
        element_m: f64,
        (what, position_m): (&'static str, f64),
        masses: &[(f64, f64)],
    ) -> Result<(), LayoutError> {
        if self.rigid_clip() {
            let at = clip_node(
                what,
                position_m,
                self.clip_length_m,
                element_m,
                elements_per_bay,
            )?;
            for bay in 0..bays {
                for &(mass_kg, scale) in masses {
                    layout.bodies.push(self.block(
                        bay * elements_per_bay,
                        at,
                        element_m,
                        position_m,
                        mass_kg,
                        scale,
                    ));
                }
            }
            return Ok(());
        }
        let shares = clip_shares(
            what,
            position_m,
            self.clip_length_m,
            element_m,
            elements_per_bay,
        )?;
        for bay in 0..bays {
            for &(off, share) in &shares {
                let node = bay * elements_per_bay + off;
                for &(mass_kg, scale) in masses {
                    layout.attachments.push(Attachment {
                        rail_node: node,
                        body: layout.bodies.len(),
                        body_node: node,
                        fraction: scale * share,
                    });
                    layout.bodies.push(DamperBody::Mass {
                        node,
                        mass_kg: mass_kg * share,
                    });
                }
            }
        }
        Ok(())
    }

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
            DamperDesign::LumpedMass => self.clipped_masses(
                &mut layout,
                bays,
                elements_per_bay,
                element_m,
                ("lumped mass", self.lumped_position_m),
                &[(self.lumped_mass_kg, 1.0)],
            )?,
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
            DamperDesign::TwoFrequency => {
                let tf = &self.two_frequency;
                let scales = tf.elastomer_scales(&self.elastomer);
                let masses: Vec<(f64, f64)> = tf.masses_kg.iter().copied().zip(scales).collect();
                self.clipped_masses(
                    &mut layout,
                    bays,
                    elements_per_bay,
                    element_m,
                    ("two-frequency masses", tf.position_m),
                    &masses,
                )?;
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
