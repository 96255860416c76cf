//! Track assembly: the finite element model of docs/model.md §1 with the dampers of §2.
//!
//! A UIC60 rail of Timoshenko elements, clamped (w = θ = 0) at both ends, on half-sleepers
//! (point masses) joined to the rail by pads and to the ground by ballast, each a spring and a
//! dashpot in parallel. DOFs are numbered along the track (rail node, its sleeper, the damper
//! parts above it), so every matrix is banded with a half-bandwidth of a few DOFs.

use std::collections::BTreeMap;

use serde::{Deserialize, Serialize};

use super::damper::{
    DamperBody, DamperDesign, DamperLayout, DamperParams, Elastomer, LayoutError,
    MAX_ABSORBER_MASS_KG, MAX_TUNING_HZ, MIN_ABSORBER_MASS_KG, MIN_TUNING_HZ, MaxwellFormulation,
    RESONANCE_SEARCH_HZ, rigid_rail_resonance_hz,
};
use super::element::{BeamSection, displacement_shape};
use super::rail_loss::RailLossModel;
use super::temperature::{ShiftError, ShiftField};

/// The rail's material and section (UIC60, docs/model.md §1).
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct RailParams {
    /// Young's modulus E, Pa.
    pub youngs_modulus_pa: f64,
    /// Poisson ratio ν (G = E/(2(1+ν))).
    pub poisson: f64,
    /// Timoshenko shear coefficient κ.
    pub shear_coefficient: f64,
    /// Density ρ, kg/m³.
    pub density_kg_m3: f64,
    /// Cross-section area A, m².
    pub area_m2: f64,
    /// Second moment of area for vertical bending I, m⁴.
    pub second_moment_m4: f64,
    /// Rail loss factor η_r (dimensionless), applied as `loss_model` says.
    pub loss_factor: f64,
    /// Reference frequency f_ref of the stiffness-proportional rail damping, Hz (the loss
    /// factor is η_r at f_ref there; unused by the constant model).
    pub loss_reference_hz: f64,
    /// How η_r enters the model ([`RailLossModel`], docs/model.md §1.4): `constant` (default;
    /// exact in frequency-domain solves, per-mode damping in the time domain) or
    /// `stiffness_proportional` (C_r = β K_r, β = η_r/(2π f_ref)).
    pub loss_model: RailLossModel,
}

impl Default for RailParams {
    fn default() -> Self {
        Self {
            youngs_modulus_pa: 2.1e11,
            poisson: 0.3,
            shear_coefficient: 0.4,
            density_kg_m3: 7850.0,
            area_m2: 7.687e-3,
            second_moment_m4: 3.055e-5,
            loss_factor: 0.02,
            loss_reference_hz: 1000.0,
            loss_model: RailLossModel::default(),
        }
    }
}

impl RailParams {
    /// The rail's beam section.
    pub fn section(&self) -> BeamSection {
        BeamSection::from_material(
            self.youngs_modulus_pa,
            self.poisson,
            self.shear_coefficient,
            self.density_kg_m3,
            self.area_m2,
            self.second_moment_m4,
        )
    }

    /// Stiffness-proportional damping coefficient β = η_r/(2π f_ref), s.
    pub fn damping_beta_s(&self) -> f64 {
        self.loss_factor / (2.0 * std::f64::consts::PI * self.loss_reference_hz)
    }

    /// The β of the FE damping matrix's rail term β K_r, s: [`Self::damping_beta_s`] for the
    /// stiffness-proportional model, 0 for the constant one (whose rail loss is added where
    /// each solve can represent it: hysteretic in the frequency domain, per mode in the
    /// modal basis).
    pub fn matrix_beta_s(&self) -> f64 {
        match self.loss_model {
            RailLossModel::StiffnessProportional => self.damping_beta_s(),
            RailLossModel::Constant => 0.0,
        }
    }
}

/// A spring and a dashpot in parallel.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct SpringDamper {
    /// Stiffness, N/m.
    pub stiffness_n_per_m: f64,
    /// Viscous damping, N s/m.
    pub damping_n_s_per_m: f64,
}

/// The paper's two rail pads.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, Serialize, Deserialize, Default)]
#[serde(rename_all = "snake_case")]
pub enum Pads {
    /// k_p = 2e8 N/m.
    #[default]
    Soft,
    /// k_p = 8e8 N/m.
    Stiff,
}

impl Pads {
    /// Both pads.
    pub const ALL: [Pads; 2] = [Pads::Soft, Pads::Stiff];

    /// The pad as spring and dashpot (c_p = 5e3 N s/m for both).
    pub fn spring(self) -> SpringDamper {
        let k = match self {
            Pads::Soft => 2e8,
            Pads::Stiff => 8e8,
        };
        SpringDamper {
            stiffness_n_per_m: k,
            damping_n_s_per_m: 5e3,
        }
    }

    /// Name used on the command line and in JSON.
    pub fn name(self) -> &'static str {
        match self {
            Pads::Soft => "soft",
            Pads::Stiff => "stiff",
        }
    }
}

/// Every parameter of the track model. `Default` is the paper's track with soft pads and no
/// dampers (docs/model.md §1); [`TrackParams::canonical`] picks pads and damper design.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct TrackParams {
    /// Rail material and section.
    pub rail: RailParams,
    /// Sleeper spacing, m.
    pub sleeper_spacing_m: f64,
    /// Number of bays (rail length = bays × spacing).
    pub bays: usize,
    /// Rail elements per bay.
    pub elements_per_bay: usize,
    /// Half-sleeper mass, kg.
    pub sleeper_mass_kg: f64,
    /// Rail pad.
    pub pad: SpringDamper,
    /// Ballast under each half-sleeper.
    pub ballast: SpringDamper,
    /// Dampers.
    pub damper: DamperParams,
    /// Clamp both rail ends (w = θ = 0). `false` leaves them free (used to check the mass).
    pub clamped_ends: bool,
}

impl Default for TrackParams {
    fn default() -> Self {
        Self {
            rail: RailParams::default(),
            sleeper_spacing_m: 0.6,
            bays: 50,
            elements_per_bay: 4,
            sleeper_mass_kg: 147.0,
            pad: Pads::Soft.spring(),
            ballast: SpringDamper {
                stiffness_n_per_m: 5e7,
                damping_n_s_per_m: 1e5,
            },
            damper: DamperParams::default(),
            clamped_ends: true,
        }
    }
}

impl TrackParams {
    /// The canonical track with the given pads and damper design.
    pub fn canonical(pads: Pads, design: DamperDesign) -> Self {
        Self {
            pad: pads.spring(),
            damper: DamperParams::with_design(design),
            ..Self::default()
        }
    }

    /// Rail length, m.
    pub fn rail_length_m(&self) -> f64 {
        self.bays as f64 * self.sleeper_spacing_m
    }

    /// Rail element length, m.
    pub fn element_length_m(&self) -> f64 {
        self.sleeper_spacing_m / self.elements_per_bay as f64
    }
}

/// What a DOF of the assembled model is.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum DofKind {
    /// Rail vertical displacement at a rail node.
    RailW(usize),
    /// Rail rotation at a rail node.
    RailTheta(usize),
    /// Half-sleeper under a rail node.
    Sleeper(usize),
    /// Vertical displacement of a damper body node above a rail node.
    DamperW(usize),
    /// Rotation of a damper beam node above a rail node.
    DamperTheta(usize),
    /// Internal node of a Maxwell element (second-order formulation) at a rail node.
    MaxwellInternal(usize),
}

/// A symmetric sparse matrix stored as triplets of both triangles (duplicates add up).
#[derive(Clone, Debug, Default, PartialEq)]
pub struct SymTriplets {
    /// Dimension.
    pub n: usize,
    /// (row, column, value) entries; (i, j) and (j, i) are both present for i ≠ j.
    pub entries: Vec<(usize, usize, f64)>,
}

impl SymTriplets {
    /// Heap memory held by the entries, bytes.
    pub fn heap_bytes(&self) -> usize {
        self.entries.len() * std::mem::size_of::<(usize, usize, f64)>()
    }

    fn new(n: usize) -> Self {
        Self {
            n,
            entries: Vec::new(),
        }
    }

    fn add(&mut self, i: usize, j: usize, v: f64) {
        if v != 0.0 {
            self.entries.push((i, j, v));
        }
    }

    /// Adds v·a aᵀ for the relative coordinate g = Σ a_j q_j of `coords` (a spring of
    /// stiffness v on g).
    fn add_combination(&mut self, coords: &[(usize, f64)], v: f64) {
        for &(i, ai) in coords {
            for &(j, aj) in coords {
                self.add(i, j, v * ai * aj);
            }
        }
    }

    /// Adds a two-point spring-like term v·(e_a − e_b)(e_a − e_b)ᵀ; `None` is the ground.
    fn add_link(&mut self, a: Option<usize>, b: Option<usize>, v: f64) {
        if let Some(a) = a {
            self.add(a, a, v);
        }
        if let Some(b) = b {
            self.add(b, b, v);
        }
        if let (Some(a), Some(b)) = (a, b) {
            self.add(a, b, -v);
            self.add(b, a, -v);
        }
    }

    fn add_element(&mut self, dofs: &[Option<usize>; 4], m: &nalgebra::Matrix4<f64>) {
        for (r, dr) in dofs.iter().enumerate() {
            let Some(i) = *dr else { continue };
            for (c, dc) in dofs.iter().enumerate() {
                let Some(j) = *dc else { continue };
                self.add(i, j, m[(r, c)]);
            }
        }
    }

    /// y = A x.
    pub fn mul_vec(&self, x: &[f64]) -> Vec<f64> {
        let mut y = vec![0.0; self.n];
        for &(i, j, v) in &self.entries {
            y[i] += v * x[j];
        }
        y
    }

    /// Dense copy (faer).
    pub fn to_dense(&self) -> faer::Mat<f64> {
        let mut m = faer::Mat::<f64>::zeros(self.n, self.n);
        for &(i, j, v) in &self.entries {
            m[(i, j)] += v;
        }
        m
    }

    /// Largest |i − j| over the entries (half-bandwidth).
    pub fn half_bandwidth(&self) -> usize {
        self.entries
            .iter()
            .map(|&(i, j, _)| i.abs_diff(j))
            .max()
            .unwrap_or(0)
    }
}

/// A Maxwell element in first-order form: a spring `stiffness` in series with a dashpot
/// `damping` on the relative coordinate g = Σ a_j q_j of `coords` (the damper side minus the
/// rail side: for a point joint g = q_damper − q_rail, coefficients +1 and −1, the rail term
/// left out at a clamped node; for a rigid clip block the block's heave or pitch minus the
/// rail's mean displacement or slope over the clip, [`DamperBody::Block`]).
#[derive(Clone, Debug, PartialEq)]
pub struct MaxwellBranch {
    /// (DOF, coefficient a_j) of the relative coordinate, the damper side first.
    pub coords: Vec<(usize, f64)>,
    /// Spring k_i, N/m.
    pub stiffness_n_per_m: f64,
    /// Dashpot c_i, N s/m.
    pub damping_n_s_per_m: f64,
}

impl MaxwellBranch {
    /// The relative coordinate of the displacement field `q`: Σ a_j q(j).
    pub fn relative(&self, q: impl Fn(usize) -> f64) -> f64 {
        self.coords.iter().fold(0.0, |s, &(j, a)| s + a * q(j))
    }
}

/// Why a track model cannot be built.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum TrackError {
    /// A parameter is outside its physical range.
    #[error("{field} = {value} is out of range: {allowed}")]
    OutOfRange {
        /// Parameter path.
        field: &'static str,
        /// Value given.
        value: f64,
        /// Allowed range.
        allowed: &'static str,
    },
    /// The damper layout does not fit the mesh.
    #[error(transparent)]
    Layout(#[from] LayoutError),
}

/// The assembled finite element track: M q̈ + C q̇ + K q + Σ (Maxwell forces) = F.
#[derive(Clone, Debug)]
pub struct TrackModel {
    /// The parameters it was built from.
    pub params: TrackParams,
    /// Mass matrix, kg.
    pub mass: SymTriplets,
    /// Viscous damping matrix (rail βK_r for the stiffness-proportional rail loss, pads,
    /// ballast; second-order Maxwell dashpots), N s/m.
    pub damping: SymTriplets,
    /// Stiffness matrix (rail, pads, ballast, damper beams, k_d; second-order Maxwell springs),
    /// N/m. Maxwell elements in first-order form are not in it (they carry no static force).
    pub stiffness: SymTriplets,
    /// The rail elements' own stiffness K_r (already part of `stiffness`), N/m; its viscous
    /// damping β K_r is part of `damping` when the rail loss is stiffness-proportional. Kept
    /// so that a frequency-domain solve can use a hysteretic iη K_r
    /// ([`super::receptance::RailDamping`]) and the modal basis the per-mode form.
    pub rail_stiffness: SymTriplets,
    /// First-order Maxwell elements.
    pub branches: Vec<MaxwellBranch>,
    /// What each DOF is.
    pub kinds: Vec<DofKind>,
    /// Rail vertical DOF of each rail node (`None` where clamped).
    pub rail_w: Vec<Option<usize>>,
    /// Rail rotation DOF of each rail node (`None` where clamped).
    pub rail_theta: Vec<Option<usize>>,
    /// Sleeper DOF under each rail node, if any.
    pub sleeper: Vec<Option<usize>>,
    /// The rail's section.
    pub rail_section: BeamSection,
    /// Rail element length, m.
    pub element_length_m: f64,
    /// Total mass of every body (rail, sleepers, dampers, internal masses), kg.
    pub total_mass_kg: f64,
}

fn check_positive(field: &'static str, value: f64) -> Result<(), TrackError> {
    if value.is_finite() && value > 0.0 {
        Ok(())
    } else {
        Err(TrackError::OutOfRange {
            field,
            value,
            allowed: "finite and > 0",
        })
    }
}

fn check_non_negative(field: &'static str, value: f64) -> Result<(), TrackError> {
    if value.is_finite() && value >= 0.0 {
        Ok(())
    } else {
        Err(TrackError::OutOfRange {
            field,
            value,
            allowed: "finite and ≥ 0",
        })
    }
}

/// Checks the elastomer's temperature and its shift's parameters, errors named by the
/// track-model field.
fn check_elastomer_shift(d: &DamperParams) -> Result<(), TrackError> {
    d.elastomer_shift
        .check(d.elastomer_temperature_c)
        .map_err(|e| match e {
            ShiftError::OutOfRange {
                field,
                value,
                allowed,
            } => TrackError::OutOfRange {
                field: match field {
                    ShiftField::Temperature => "damper.elastomer_temperature_c",
                    ShiftField::ReferenceTemperature => {
                        "damper.elastomer_shift.reference_temperature_c"
                    }
                    ShiftField::C1 => "damper.elastomer_shift.law.c1",
                    ShiftField::C2 => "damper.elastomer_shift.law.c2_k",
                    ShiftField::ActivationEnergy => {
                        "damper.elastomer_shift.law.activation_energy_j_per_mol"
                    }
                },
                value,
                allowed,
            },
        })
}

impl TrackParams {
    /// Checks every physical parameter (positive stiffness and mass, sensible mesh).
    pub fn validate(&self) -> Result<(), TrackError> {
        let r = &self.rail;
        check_positive("rail.youngs_modulus_pa", r.youngs_modulus_pa)?;
        if !(r.poisson > -1.0 && r.poisson < 0.5) {
            return Err(TrackError::OutOfRange {
                field: "rail.poisson",
                value: r.poisson,
                allowed: "-1 < ν < 0.5",
            });
        }
        check_positive("rail.shear_coefficient", r.shear_coefficient)?;
        check_positive("rail.density_kg_m3", r.density_kg_m3)?;
        check_positive("rail.area_m2", r.area_m2)?;
        check_positive("rail.second_moment_m4", r.second_moment_m4)?;
        check_non_negative("rail.loss_factor", r.loss_factor)?;
        check_positive("rail.loss_reference_hz", r.loss_reference_hz)?;
        check_positive("sleeper_spacing_m", self.sleeper_spacing_m)?;
        if !(2..=400).contains(&self.bays) {
            return Err(TrackError::OutOfRange {
                field: "bays",
                value: self.bays as f64,
                allowed: "2 to 400",
            });
        }
        if !(1..=32).contains(&self.elements_per_bay) {
            return Err(TrackError::OutOfRange {
                field: "elements_per_bay",
                value: self.elements_per_bay as f64,
                allowed: "1 to 32",
            });
        }
        check_positive("sleeper_mass_kg", self.sleeper_mass_kg)?;
        check_positive("pad.stiffness_n_per_m", self.pad.stiffness_n_per_m)?;
        check_non_negative("pad.damping_n_s_per_m", self.pad.damping_n_s_per_m)?;
        check_positive("ballast.stiffness_n_per_m", self.ballast.stiffness_n_per_m)?;
        check_non_negative("ballast.damping_n_s_per_m", self.ballast.damping_n_s_per_m)?;
        self.validate_damper()
    }

    /// Checks the damper's parameters (elastomer, tunings, masses, clip, beams).
    fn validate_damper(&self) -> Result<(), TrackError> {
        let d = &self.damper;
        let e = &d.elastomer;
        check_positive(
            "damper.elastomer.static_stiffness_n_per_m",
            e.static_stiffness_n_per_m,
        )?;
        for (m, [stiffness, damping]) in e.maxwell.iter().zip([
            [
                "damper.elastomer.maxwell[0].stiffness_n_per_m",
                "damper.elastomer.maxwell[0].damping_n_s_per_m",
            ],
            [
                "damper.elastomer.maxwell[1].stiffness_n_per_m",
                "damper.elastomer.maxwell[1].damping_n_s_per_m",
            ],
        ]) {
            check_positive(stiffness, m.stiffness_n_per_m)?;
            check_positive(damping, m.damping_n_s_per_m)?;
        }
        check_elastomer_shift(d)?;
        if let Some(f) = d.tuning_hz {
            if !(MIN_TUNING_HZ..=MAX_TUNING_HZ).contains(&f) {
                return Err(TrackError::OutOfRange {
                    field: "damper.tuning_hz",
                    value: f,
                    allowed: "100 to 5000 Hz",
                });
            }
            if d.design == DamperDesign::TwoFrequency {
                return Err(TrackError::OutOfRange {
                    field: "damper.tuning_hz",
                    value: f,
                    allowed: "null for two_frequency (its two tunings are given apart)",
                });
            }
        }
        let tf = &d.two_frequency;
        for (&f, field) in tf.tunings_hz.iter().zip([
            "damper.two_frequency.tunings_hz[0]",
            "damper.two_frequency.tunings_hz[1]",
        ]) {
            if !(MIN_TUNING_HZ..=MAX_TUNING_HZ).contains(&f) {
                return Err(TrackError::OutOfRange {
                    field,
                    value: f,
                    allowed: "100 to 5000 Hz",
                });
            }
        }
        for (&m, field) in tf.masses_kg.iter().zip([
            "damper.two_frequency.masses_kg[0]",
            "damper.two_frequency.masses_kg[1]",
        ]) {
            if !(MIN_ABSORBER_MASS_KG..=MAX_ABSORBER_MASS_KG).contains(&m) {
                return Err(TrackError::OutOfRange {
                    field,
                    value: m,
                    allowed: "0.1 to 100 kg",
                });
            }
        }
        check_non_negative("damper.two_frequency.position_m", tf.position_m)?;
        check_positive("damper.lumped_mass_kg", d.lumped_mass_kg)?;
        check_non_negative("damper.lumped_position_m", d.lumped_position_m)?;
        if !(d.clip_length_m.is_finite()
            && d.clip_length_m >= 0.0
            && d.clip_length_m <= self.sleeper_spacing_m)
        {
            return Err(TrackError::OutOfRange {
                field: "damper.clip_length_m",
                value: d.clip_length_m,
                allowed: "0 to the sleeper spacing, m",
            });
        }
        // The clip of a clipped design stays inside its bay around the absorber's position.
        let clipped_at = match d.design {
            DamperDesign::LumpedMass => Some(d.lumped_position_m),
            DamperDesign::TwoFrequency => Some(d.two_frequency.position_m),
            _ => None,
        };
        if let Some(x) = clipped_at
            && (x - 0.5 * d.clip_length_m < -1e-9
                || x + 0.5 * d.clip_length_m > self.sleeper_spacing_m + 1e-9)
        {
            return Err(TrackError::OutOfRange {
                field: "damper.clip_length_m",
                value: d.clip_length_m,
                allowed: "a clip inside the bay around the absorber (at most twice its distance to the nearer sleeper), m",
            });
        }
        check_positive("damper.discrete_beam_length_m", d.discrete_beam_length_m)?;
        check_non_negative("damper.discrete_beam_start_m", d.discrete_beam_start_m)?;
        for (b, [mass, bending, shear, gyration]) in [
            (
                &d.discrete_beam,
                [
                    "damper.discrete_beam.mass_per_length_kg_m",
                    "damper.discrete_beam.bending_stiffness_n_m2",
                    "damper.discrete_beam.shear_stiffness_n",
                    "damper.discrete_beam.radius_of_gyration_m",
                ],
            ),
            (
                &d.continuous_beam,
                [
                    "damper.continuous_beam.mass_per_length_kg_m",
                    "damper.continuous_beam.bending_stiffness_n_m2",
                    "damper.continuous_beam.shear_stiffness_n",
                    "damper.continuous_beam.radius_of_gyration_m",
                ],
            ),
        ] {
            check_positive(mass, b.mass_per_length_kg_m)?;
            check_positive(bending, b.bending_stiffness_n_m2)?;
            check_positive(shear, b.shear_stiffness_n)?;
            check_non_negative(gyration, b.radius_of_gyration_m)?;
        }
        if let MaxwellFormulation::InternalMass { mass_per_bay_kg } = d.formulation {
            check_positive("damper.formulation.mass_per_bay_kg", mass_per_bay_kg)?;
        }
        Ok(())
    }
}

struct DofAllocator {
    kinds: Vec<DofKind>,
}

impl DofAllocator {
    fn next(&mut self, kind: DofKind) -> usize {
        self.kinds.push(kind);
        self.kinds.len() - 1
    }
}

/// The DOF numbering of a track, node by node along it.
struct Numbering {
    kinds: Vec<DofKind>,
    rail_w: Vec<Option<usize>>,
    rail_theta: Vec<Option<usize>>,
    sleeper: Vec<Option<usize>>,
    /// (body, rail node) → (w dof, θ dof if a beam).
    body_dofs: BTreeMap<(usize, usize), (usize, Option<usize>)>,
    /// (attachment, branch) → internal DOF (second-order formulation).
    internal: BTreeMap<(usize, usize), usize>,
    /// (block body, branch) → internal DOF of the block's heave joint (second-order
    /// formulation; the pitch joint has none, [`pitch_kelvin_voigt`]).
    block_internal: BTreeMap<(usize, usize), usize>,
}

impl Numbering {
    /// Numbers the DOFs of the (validated) track `params` with damper `layout` and
    /// `branches` Maxwell elements per attachment.
    fn of(params: &TrackParams, layout: &DamperLayout, branches: usize) -> Self {
        let epb = params.elements_per_bay;
        let n_el = params.bays * epb;
        let formulation = params.damper.formulation;
        let mut alloc = DofAllocator { kinds: Vec::new() };
        let mut rail_w = vec![None; n_el + 1];
        let mut rail_theta = vec![None; n_el + 1];
        let mut sleeper = vec![None; n_el + 1];
        // (body, rail node) → (w dof, θ dof if a beam)
        let mut body_dofs: BTreeMap<(usize, usize), (usize, Option<usize>)> = BTreeMap::new();
        // (attachment, branch) → internal DOF (second-order formulation)
        let mut internal: BTreeMap<(usize, usize), usize> = BTreeMap::new();
        let mut block_internal: BTreeMap<(usize, usize), usize> = BTreeMap::new();
        for node in 0..=n_el {
            let clamped = params.clamped_ends && (node == 0 || node == n_el);
            if !clamped {
                rail_w[node] = Some(alloc.next(DofKind::RailW(node)));
                rail_theta[node] = Some(alloc.next(DofKind::RailTheta(node)));
            }
            if node % epb == 0 && node != 0 && node != n_el {
                sleeper[node] = Some(alloc.next(DofKind::Sleeper(node)));
            }
            for (b, body) in layout.bodies.iter().enumerate() {
                match *body {
                    DamperBody::Mass { node: at, .. } if at == node => {
                        body_dofs.insert((b, node), (alloc.next(DofKind::DamperW(node)), None));
                    }
                    DamperBody::Block { node: at, .. } if at == node => {
                        let w = alloc.next(DofKind::DamperW(node));
                        let t = alloc.next(DofKind::DamperTheta(node));
                        body_dofs.insert((b, node), (w, Some(t)));
                        // Internal nodes for the heave joint's Maxwell elements only: the
                        // pitch joint is a Kelvin–Voigt element ([`pitch_kelvin_voigt`]).
                        if matches!(formulation, MaxwellFormulation::InternalMass { .. }) {
                            for branch in 0..branches {
                                block_internal.insert(
                                    (b, branch),
                                    alloc.next(DofKind::MaxwellInternal(node)),
                                );
                            }
                        }
                    }
                    DamperBody::Beam {
                        first_node,
                        last_node,
                        ..
                    } if (first_node..=last_node).contains(&node) => {
                        let w = alloc.next(DofKind::DamperW(node));
                        let t = alloc.next(DofKind::DamperTheta(node));
                        body_dofs.insert((b, node), (w, Some(t)));
                    }
                    _ => {}
                }
            }
            if matches!(formulation, MaxwellFormulation::InternalMass { .. }) {
                for (a, att) in layout.attachments.iter().enumerate() {
                    if att.rail_node == node {
                        for branch in 0..branches {
                            internal
                                .insert((a, branch), alloc.next(DofKind::MaxwellInternal(node)));
                        }
                    }
                }
            }
        }
        Self {
            kinds: alloc.kinds,
            rail_w,
            rail_theta,
            sleeper,
            body_dofs,
            internal,
            block_internal,
        }
    }
}

impl TrackParams {
    /// Number of second-order DOFs of the track model of these parameters, counted without
    /// assembling it (equal to [`TrackModel::ndof`] of [`TrackModel::new`]); fails as
    /// [`TrackModel::new`] does.
    pub fn dof_count(&self) -> Result<usize, TrackError> {
        self.validate()?;
        let layout =
            self.damper
                .layout(self.bays, self.elements_per_bay, self.element_length_m())?;
        let branches = self
            .damper
            .tuned_elastomer(self.sleeper_spacing_m)
            .maxwell
            .len();
        Ok(Numbering::of(self, &layout, branches).kinds.len())
    }
}

/// The two elastomer joints of a rigid clip block: (relative coordinate, stiffness scale) of
/// heave and of pitch, each coordinate listing the block DOF first (coefficient +1) and then
/// the rail DOFs.
type ClipJoints = [(Vec<(usize, f64)>, f64); 2];

/// The relative coordinates of a rigid block on an elastomer spread uniformly over the clip
/// [c − ℓ/2, c + ℓ/2] (`centre_m` c, `length_m` ℓ): the rigid-body part of the relative
/// displacement field g(x) = w_b + (x − c) θ_b − w_r(x), projected on 1 and on (x − c),
///
/// g_h = w_b − (1/ℓ) ∫ w_r dx,  g_p = θ_b − (12/ℓ³) ∫ (x − c) w_r dx,
///
/// with w_r the rail's displacement interpolation (the Timoshenko element's cubic shape
/// functions on w and θ, [`displacement_shape`]), integrated by three-point Gauss–Legendre on
/// each element's part of the clip (exact: the integrands are quartic at most). A uniform
/// elastomer of stiffness k per clip gives k g_h² / 2 + (k ℓ²/12) g_p² / 2 for its rigid-body
/// strain energy, so the stiffness scales are 1 and ℓ²/12 m². The part of g the projection
/// leaves out (the rail's curvature under the clip) is neglected: the block is rigid, but the
/// elastomer's own deformation is taken as what a rigid rail segment would give it.
#[allow(clippy::too_many_arguments)]
fn clip_projection(
    centre_m: f64,
    length_m: f64,
    element_m: f64,
    shear_parameter: f64,
    rail_w: &[Option<usize>],
    rail_theta: &[Option<usize>],
    heave_dof: usize,
    pitch_dof: usize,
) -> ClipJoints {
    const GAUSS: [(f64, f64); 3] = [
        (-0.774_596_669_241_483_4, 5.0 / 9.0),
        (0.0, 8.0 / 9.0),
        (0.774_596_669_241_483_4, 5.0 / 9.0),
    ];
    let (a, b) = (centre_m - 0.5 * length_m, centre_m + 0.5 * length_m);
    let n_el = rail_w.len() - 1;
    let mut heave: BTreeMap<usize, f64> = BTreeMap::new();
    let mut pitch: BTreeMap<usize, f64> = BTreeMap::new();
    let first = ((a / element_m).floor().max(0.0) as usize).min(n_el - 1);
    for e in first..n_el {
        let x0 = e as f64 * element_m;
        let (lo, hi) = (a.max(x0), b.min(x0 + element_m));
        if x0 >= b {
            break;
        }
        if hi <= lo {
            continue;
        }
        let dofs = [rail_w[e], rail_theta[e], rail_w[e + 1], rail_theta[e + 1]];
        for (xi, wt) in GAUSS {
            let x = 0.5 * (lo + hi) + 0.5 * (hi - lo) * xi;
            let dx = 0.5 * (hi - lo) * wt;
            let n = displacement_shape(shear_parameter, element_m, (x - x0) / element_m);
            for (k, dof) in dofs.iter().enumerate() {
                if let Some(d) = *dof {
                    *heave.entry(d).or_default() -= n[k] * dx / length_m;
                    *pitch.entry(d).or_default() -=
                        12.0 * (x - centre_m) * n[k] * dx / length_m.powi(3);
                }
            }
        }
    }
    let joint = |body: usize, rail: BTreeMap<usize, f64>| {
        std::iter::once((body, 1.0)).chain(rail).collect::<Vec<_>>()
    };
    [
        (joint(heave_dof, heave), 1.0),
        (joint(pitch_dof, pitch), length_m * length_m / 12.0),
    ]
}

/// The pitch joint's elastomer of a rigid clip block of mass `mass_kg` (kg) on the per-bay
/// `elastomer` scaled by `scale`, per unit joint scale: a spring k′ = Re k*(ω_p) (N/m) and a
/// dashpot c′ = Im k*(ω_p)/ω_p (N s/m) of the unscaled elastomer, the complex stiffness of
/// paper Eq. 1–2 held at ω_p, the block's rigid-rail resonance
/// ([`super::damper::rigid_rail_resonance_hz`]; clamped to its 10 Hz–20 kHz search range when
/// the range holds no root).
///
/// **Choice** (2026-12-25, docs/model.md §2.2). The block's pitch on a rigid rail resonates
/// where its heave does (stiffness and inertia both carry ℓ²/12), so the pitch joint matters
/// near the tuning, where this element has the elastomer's stiffness and loss exactly. Away
/// from it the frequency dependence of the loss is lost, and with it the two first-order
/// states per block that the Maxwell elements would add to the modal basis: the pass of a
/// clipped lumped absorber costs 1.06 × the point absorber's (1.21 × with Maxwell pitch), the
/// two-frequency one 1.17 × (docs/model.md §2.2).
pub(crate) fn pitch_kelvin_voigt(elastomer: &Elastomer, scale: f64, mass_kg: f64) -> (f64, f64) {
    let (lo_hz, hi_hz) = RESONANCE_SEARCH_HZ;
    let scaled = elastomer.scaled(scale);
    let f = rigid_rail_resonance_hz(&scaled, mass_kg).unwrap_or_else(|| {
        let w = 2.0 * std::f64::consts::PI * lo_hz;
        if scaled.complex_stiffness(w).re <= mass_kg * w * w {
            lo_hz
        } else {
            hi_hz
        }
    });
    let w = 2.0 * std::f64::consts::PI * f;
    let k = elastomer.complex_stiffness(w);
    (k.re, k.im / w)
}

/// A rigid clip block to assemble ([`DamperBody::Block`]).
struct BlockJoints {
    heave_dof: usize,
    pitch_dof: usize,
    mass_kg: f64,
    length_m: f64,
    joints: ClipJoints,
    /// Scale of the per-bay elastomer.
    scale: f64,
}

/// The matrices a rigid clip block adds to.
struct JointAssembly<'a> {
    mass: &'a mut SymTriplets,
    damping: &'a mut SymTriplets,
    stiffness: &'a mut SymTriplets,
    branches: &'a mut Vec<MaxwellBranch>,
    total_mass_kg: &'a mut f64,
}

impl JointAssembly<'_> {
    /// Adds the elastomer of one point attachment `(d, r, f)` between body DOF `d` and rail
    /// DOF `r` (`None` for a clamped end), scaled by the attachment's fraction `f`: the static
    /// spring, and each Maxwell element as a first-order branch on d − r or, under the
    /// second-order formulation, through its internal node `internal(i)` of mass f·m_i.
    fn add_attachment(
        &mut self,
        (d, r, f): (usize, Option<usize>, f64),
        elastomer: &Elastomer,
        formulation: MaxwellFormulation,
        internal: impl Fn(usize) -> usize,
    ) {
        self.stiffness
            .add_link(r, Some(d), f * elastomer.static_stiffness_n_per_m);
        for (i, m) in elastomer.maxwell.iter().enumerate() {
            let k = f * m.stiffness_n_per_m;
            let c = f * m.damping_n_s_per_m;
            match formulation {
                MaxwellFormulation::FirstOrder {} => self.branches.push(MaxwellBranch {
                    coords: std::iter::once((d, 1.0))
                        .chain(r.map(|r| (r, -1.0)))
                        .collect(),
                    stiffness_n_per_m: k,
                    damping_n_s_per_m: c,
                }),
                MaxwellFormulation::InternalMass { mass_per_bay_kg } => {
                    let z = internal(i);
                    self.mass.add(z, z, f * mass_per_bay_kg);
                    *self.total_mass_kg += f * mass_per_bay_kg;
                    self.stiffness.add_link(r, Some(z), k);
                    self.damping.add_link(Some(z), Some(d), c);
                }
            }
        }
    }

    /// Adds the block's mass and pitch inertia m ℓ²/12 and its elastomer on both joints, each
    /// scaled by the joint's scale (1, ℓ²/12) times the block's elastomer scale: on the heave
    /// joint the static spring and each Maxwell element on the joint's relative coordinate
    /// (under the second-order formulation each Maxwell element with an internal node of its
    /// own, `internal(branch)` → DOF, its mass scaled the same way: spring between the rail
    /// side and the node, dashpot between the node and the block); on the pitch joint the
    /// Kelvin–Voigt element of [`pitch_kelvin_voigt`], in both formulations.
    fn add(
        &mut self,
        block: &BlockJoints,
        elastomer: &Elastomer,
        formulation: MaxwellFormulation,
        internal: impl Fn(usize) -> usize,
    ) {
        let inertia = block.mass_kg * block.length_m * block.length_m / 12.0;
        self.mass
            .add(block.heave_dof, block.heave_dof, block.mass_kg);
        self.mass.add(block.pitch_dof, block.pitch_dof, inertia);
        *self.total_mass_kg += block.mass_kg;
        let [(heave, heave_scale), (pitch, pitch_scale)] = &block.joints;
        let f = block.scale * heave_scale;
        self.stiffness
            .add_combination(heave, f * elastomer.static_stiffness_n_per_m);
        for (i, m) in elastomer.maxwell.iter().enumerate() {
            let k = f * m.stiffness_n_per_m;
            let c = f * m.damping_n_s_per_m;
            match formulation {
                MaxwellFormulation::FirstOrder {} => self.branches.push(MaxwellBranch {
                    coords: heave.clone(),
                    stiffness_n_per_m: k,
                    damping_n_s_per_m: c,
                }),
                MaxwellFormulation::InternalMass { mass_per_bay_kg } => {
                    let z = internal(i);
                    self.mass.add(z, z, f * mass_per_bay_kg);
                    *self.total_mass_kg += block.scale * mass_per_bay_kg;
                    // Spring on z minus the rail side (the coordinate with the body replaced
                    // by z), dashpot on the body minus z.
                    let mut spring = heave.clone();
                    spring[0].0 = z;
                    self.stiffness.add_combination(&spring, k);
                    self.damping
                        .add_combination(&[(heave[0].0, 1.0), (z, -1.0)], c);
                }
            }
        }
        let f = block.scale * pitch_scale;
        let (k, c) = pitch_kelvin_voigt(elastomer, block.scale, block.mass_kg);
        self.stiffness.add_combination(pitch, f * k);
        self.damping.add_combination(pitch, f * c);
    }
}

impl TrackModel {
    /// Assembles the model. Fails on out-of-range parameters or a damper layout off the mesh.
    pub fn new(params: &TrackParams) -> Result<Self, TrackError> {
        params.validate()?;
        let epb = params.elements_per_bay;
        let n_el = params.bays * epb;
        let le = params.element_length_m();
        let layout = params.damper.layout(params.bays, epb, le)?;
        let elastomer = params.damper.tuned_elastomer(params.sleeper_spacing_m);
        let formulation = params.damper.formulation;

        let Numbering {
            kinds,
            rail_w,
            rail_theta,
            sleeper,
            body_dofs,
            internal,
            block_internal,
        } = Numbering::of(params, &layout, elastomer.maxwell.len());
        let n = kinds.len();
        let mut mass = SymTriplets::new(n);
        let mut damping = SymTriplets::new(n);
        let mut stiffness = SymTriplets::new(n);
        let mut total_mass = 0.0;

        // --- Rail.
        let rail = params.rail.section();
        let ke = rail.stiffness(le);
        let me = rail.mass(le);
        let beta = params.rail.matrix_beta_s();
        let mut rail_stiffness = SymTriplets::new(n);
        for e in 0..n_el {
            let dofs = [rail_w[e], rail_theta[e], rail_w[e + 1], rail_theta[e + 1]];
            stiffness.add_element(&dofs, &ke);
            rail_stiffness.add_element(&dofs, &ke);
            mass.add_element(&dofs, &me);
            if beta != 0.0 {
                damping.add_element(&dofs, &(ke * beta));
            }
        }
        total_mass += rail.mass_per_length_kg_m * params.rail_length_m();

        // --- Sleepers, pads, ballast.
        for node in 0..=n_el {
            if let Some(s) = sleeper[node] {
                mass.add(s, s, params.sleeper_mass_kg);
                total_mass += params.sleeper_mass_kg;
                stiffness.add_link(rail_w[node], Some(s), params.pad.stiffness_n_per_m);
                damping.add_link(rail_w[node], Some(s), params.pad.damping_n_s_per_m);
                stiffness.add_link(Some(s), None, params.ballast.stiffness_n_per_m);
                damping.add_link(Some(s), None, params.ballast.damping_n_s_per_m);
            }
        }

        // --- Damper bodies.
        for (b, body) in layout.bodies.iter().enumerate() {
            match *body {
                DamperBody::Mass { node, mass_kg } => {
                    let (w, _) = body_dofs[&(b, node)];
                    mass.add(w, w, mass_kg);
                    total_mass += mass_kg;
                }
                DamperBody::Beam {
                    first_node,
                    last_node,
                    section,
                } => {
                    let kb = section.stiffness(le);
                    let mb = section.mass(le);
                    for node in first_node..last_node {
                        let (w1, t1) = body_dofs[&(b, node)];
                        let (w2, t2) = body_dofs[&(b, node + 1)];
                        let dofs = [Some(w1), t1, Some(w2), t2];
                        stiffness.add_element(&dofs, &kb);
                        mass.add_element(&dofs, &mb);
                    }
                    total_mass +=
                        section.mass_per_length_kg_m * le * (last_node - first_node) as f64;
                }
                DamperBody::Block { .. } => {}
            }
        }

        // --- Elastomer joints.
        let mut branches = Vec::new();
        let mut blocks = JointAssembly {
            mass: &mut mass,
            damping: &mut damping,
            stiffness: &mut stiffness,
            branches: &mut branches,
            total_mass_kg: &mut total_mass,
        };
        let shear = rail.shear_parameter(le);
        for (b, body) in layout.bodies.iter().enumerate() {
            if let DamperBody::Block {
                node,
                centre_m,
                length_m,
                mass_kg,
                elastomer_scale,
            } = *body
            {
                let (w, t) = body_dofs[&(b, node)];
                let t = t.expect("a block has a pitch DOF");
                let joints =
                    clip_projection(centre_m, length_m, le, shear, &rail_w, &rail_theta, w, t);
                let block_z = |branch: usize| block_internal[&(b, branch)];
                blocks.add(
                    &BlockJoints {
                        heave_dof: w,
                        pitch_dof: t,
                        mass_kg,
                        length_m,
                        joints,
                        scale: elastomer_scale,
                    },
                    &elastomer,
                    formulation,
                    block_z,
                );
            }
        }
        for (a, att) in layout.attachments.iter().enumerate() {
            let (d, _) = body_dofs[&(att.body, att.body_node)];
            let internal_z = |i: usize| internal[&(a, i)];
            blocks.add_attachment(
                (d, rail_w[att.rail_node], att.fraction),
                &elastomer,
                formulation,
                internal_z,
            );
        }

        Ok(Self {
            params: *params,
            mass,
            damping,
            stiffness,
            rail_stiffness,
            branches,
            kinds,
            rail_w,
            rail_theta,
            sleeper,
            rail_section: rail,
            element_length_m: le,
            total_mass_kg: total_mass,
        })
    }

    /// Number of second-order DOFs.
    pub fn ndof(&self) -> usize {
        self.kinds.len()
    }

    /// Number of rail nodes.
    pub fn rail_nodes(&self) -> usize {
        self.rail_w.len()
    }

    /// Position of rail node `i`, m.
    pub fn node_x_m(&self, i: usize) -> f64 {
        i as f64 * self.element_length_m
    }

    /// Nearest rail node to position `x_m`.
    pub fn nearest_node(&self, x_m: f64) -> usize {
        let i = (x_m / self.element_length_m).round();
        (i.max(0.0) as usize).min(self.rail_nodes() - 1)
    }

    /// The rail element holding `x_m` and the local coordinate s ∈ [0, 1] (clamped to the rail).
    pub fn element_at(&self, x_m: f64) -> (usize, f64) {
        let n_el = self.rail_nodes() - 1;
        let t = (x_m / self.element_length_m).clamp(0.0, n_el as f64);
        let e = (t.floor() as usize).min(n_el - 1);
        (e, t - e as f64)
    }

    /// DOFs of rail element `e` in (w₁, θ₁, w₂, θ₂) order.
    pub fn element_dofs(&self, e: usize) -> [Option<usize>; 4] {
        [
            self.rail_w[e],
            self.rail_theta[e],
            self.rail_w[e + 1],
            self.rail_theta[e + 1],
        ]
    }

    /// Rail displacement interpolation at `x_m`: the element DOFs and the shape-function values,
    /// so that w(x) = Σ N_i u[dof_i].
    pub fn rail_interpolation(&self, x_m: f64) -> ([Option<usize>; 4], [f64; 4]) {
        let (e, s) = self.element_at(x_m);
        let p = self.rail_section.shear_parameter(self.element_length_m);
        let nv = displacement_shape(p, self.element_length_m, s);
        (self.element_dofs(e), [nv[0], nv[1], nv[2], nv[3]])
    }

    /// Local static flexibility under a point load at `x_m` inside its element, m/N
    /// (see [`BeamSection::local_static_flexibility`]).
    pub fn local_flexibility(&self, x_m: f64) -> f64 {
        let (_, s) = self.element_at(x_m);
        self.rail_section
            .local_static_flexibility(self.element_length_m, s)
    }
}
