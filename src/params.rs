//! Typed physical parameters, in SI units, as the physics modules consume them.
//!
//! The `experiment` module is the only producer: it parses YAML, validates it and converts every
//! value to SI exactly once. Nothing here knows about YAML, millimetres or degrees.

use serde::{Deserialize, Serialize};

/// One gear of the pair (paper Tables 1 and 4). Lengths in m, angles in rad.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct GearParams {
    /// Number of teeth Z.
    pub teeth: u32,
    /// Root fillet radius ρ_f (m), circular fillet (docs/model.md §1.2).
    pub fillet_radius: f64,
    /// Backup ratio m_B = rim thickness / whole depth (docs/model.md §0.2); sets the bore radius.
    pub backup_ratio: f64,
    /// Explicit bore radius r_int (m); `None` = from the backup ratio (docs/model.md §0.2) (a decision).
    pub bore_radius: Option<f64>,
    /// Mass m_i (kg).
    pub mass: f64,
    /// Polar mass moment of inertia I_i (kg m²).
    pub inertia: f64,
    /// Profile shift coefficient x (dimensionless; the rack's datum line is x·m out of the pitch
    /// circle), docs/model.md §0.2. 0 = the paper's standard tooth.
    pub profile_shift: f64,
}

/// The gear pair: what both gears share, plus each gear (docs/model.md §0.1).
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct PairParams {
    /// Module m (m).
    pub module: f64,
    /// Pressure angle α0 (rad).
    pub pressure_angle: f64,
    /// Addendum coefficient h_a*.
    pub addendum_coefficient: f64,
    /// Clearance coefficient c* (dedendum = (h_a* + c*) m).
    pub clearance_coefficient: f64,
    /// Face width L (m).
    pub face_width: f64,
    /// Young's modulus E (Pa).
    pub youngs_modulus: f64,
    /// Poisson's ratio ν.
    pub poisson_ratio: f64,
    /// The driving pinion (gear 1), the only cracked gear.
    pub pinion: GearParams,
    /// The driven gear (gear 2), always healthy.
    pub gear: GearParams,
    /// Shape of both teeth's root fillets (docs/model.md §1.2) (a decision).
    pub root_fillet: RootFillet,
    /// Tip radius of the generating rack ρ_fP / m, used by [`RootFillet::RackGenerated`]
    /// (ISO 53 basic rack: 0.38).
    pub rack_tip_radius_coefficient: f64,
}

/// Default rack tip radius coefficient ρ_fP / m of the ISO 53 basic rack profile A.
pub const ISO53_RACK_TIP_RADIUS_COEFFICIENT: f64 = 0.38;

/// Shape of the root fillet between the root circle and the involute (docs/model.md §1.2) (a decision).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize, schemars::JsonSchema)]
#[serde(rename_all = "snake_case")]
pub enum RootFillet {
    /// Circular arc of radius ρ_f tangent to the root circle and to the flank (the paper's
    /// assumption): to a radial line down to the base circle when the fillet ends below it,
    /// otherwise directly to the involute.
    Circular,
    /// The trochoid the tip of a rack of tip radius ρ_fP = `rack_tip_radius_coefficient` · m
    /// cuts while generating the tooth, including undercut where it occurs.
    RackGenerated,
}

/// Operating data and the lumped supports (paper Table 4).
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct OperatingParams {
    /// Input torque T1 on the pinion (N m).
    pub input_torque: f64,
    /// Load torque T2 on the gear (N m).
    pub load_torque: f64,
    /// Input (pinion) shaft frequency f_s (Hz); the pinion speed is fixed at it (docs/model.md §4.5).
    pub shaft_frequency: f64,
    /// Tooth friction coefficient μ.
    pub friction_coefficient: f64,
    /// Bearing radial stiffness K_B (N/m), both gears, both directions.
    pub bearing_stiffness: f64,
    /// Bearing radial damping C_B (N s/m), both gears, both directions.
    pub bearing_damping: f64,
    /// Mesh damping C_T (N s/m).
    pub mesh_damping: f64,
}

/// The paper's crack path (docs/model.md §3.1, Table 1).
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct CrackPathParams {
    /// Total crack path length PL (m) that CLP refers to: CL = CLP · PL (paper eq. (1), docs/model.md P21).
    pub path_length: f64,
    /// Slope of each crack segment to the normal of the tooth centre line (rad).
    pub angle: f64,
}

/// The crack state of every pinion tooth: crack length CL (m) per tooth, index n = tooth number − 1.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct CrackState {
    /// Crack length of each pinion tooth (m); 0 = healthy. Length = number of pinion teeth.
    pub lengths: Vec<f64>,
}

impl CrackState {
    /// All teeth healthy.
    pub fn healthy(teeth: u32) -> Self {
        Self {
            lengths: vec![0.0; teeth as usize],
        }
    }

    /// True when no tooth is cracked.
    pub fn is_healthy(&self) -> bool {
        self.lengths.iter().all(|&q| q == 0.0)
    }

    /// Number of cracked teeth.
    pub fn cracked_teeth(&self) -> usize {
        self.lengths.iter().filter(|&&q| q > 0.0).count()
    }
}

/// Which limiting line bounds the effective section of a cracked tooth (docs/model.md §3.2) (a decision).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize, schemars::JsonSchema)]
#[serde(rename_all = "snake_case")]
pub enum CrackModel {
    /// Model A: line through the crack tip parallel to the centre line (Tian, Wu, Chen & Shao).
    Parallel,
    /// Model B: oblique line from the crack tip to the tooth tip (Ma et al. 2014).
    Oblique,
}

/// Direction of the first crack segment from the top of the fillet (docs/model.md §3.1, N4) (a decision).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize, schemars::JsonSchema)]
#[serde(rename_all = "snake_case")]
pub enum CrackOrientation {
    /// Segment 1 runs towards the centre line and down towards the root (docs/model.md §3.1).
    Downward,
    /// Segment 1 runs towards the centre line and up towards the tip.
    Upward,
}

/// How model A treats sections below the crack's lowest point (docs/model.md N3) (a decision).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize, schemars::JsonSchema)]
#[serde(rename_all = "snake_case")]
pub enum UncutSections {
    /// e(y) = min(h(y), h_q) on every section up to the contact point (docs/model.md §3.2 as written).
    Reduced,
    /// Sections below the crack's lowest point keep their full thickness.
    Healthy,
}

/// Elastic idealisation of the tooth slice (docs/model.md §2.6) (a decision).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize, schemars::JsonSchema)]
#[serde(rename_all = "snake_case")]
pub enum Elasticity {
    /// E as given (the PEM literature).
    PlaneStress,
    /// E' = E / (1 − ν²).
    PlaneStrain,
}

/// How the root half angle θ_f of the fillet-foundation term is obtained (docs/model.md §2.4, N12) (a decision).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize, schemars::JsonSchema)]
#[serde(rename_all = "snake_case")]
pub enum RootAngle {
    /// θ_f = α2 + asin(ρ_f/(r_f+ρ_f)), from the circular-fillet geometry (docs/model.md §0.2).
    Geometric,
    /// θ_f = (1/Z)[π/2 + 2 tan α0 (h* − r_c*) + 2 r_c*/cos α0] (Chen & Shao), h* = h_a* + c*.
    RackCutter,
}

/// Which normal load the friction force uses (docs/model.md §4.3, P2) (a decision).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize, schemars::JsonSchema)]
#[serde(rename_all = "snake_case")]
pub enum FrictionLoad {
    /// F_f = μ · LSR · F_N with the static F_N (paper eq. (8)).
    Static,
    /// F_f = μ · LSR · F_m with the dynamic mesh force.
    Dynamic,
}

/// The angle of the stiffness-ratio curve (paper Fig. 11, docs/model.md §2.8) (a decision).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize, schemars::JsonSchema)]
#[serde(rename_all = "snake_case")]
pub enum AngleRatio {
    /// θ = roll angle ε = α1 + α2, θ_max = ε_tip.
    Roll,
    /// θ = polar angle inv(α_r) = ε − atan ε.
    Polar,
}

/// Where the single-tooth stiffness of the mesh-stiffness chain comes from (docs/model.md §3.5)
/// (a decision).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, Serialize, Deserialize, schemars::JsonSchema)]
#[serde(rename_all = "snake_case")]
pub enum StiffnessMethod {
    /// Bending, shear, axial and fillet-foundation energies (docs/model.md §2).
    PotentialEnergy,
    /// The 2-D finite-element K_i (centre-line deflection) at the nine angle-ratio positions,
    /// fitted by a sixth-degree polynomial as the paper did (paper §3, Table 3), Hertz constant.
    FiniteElement,
}

/// How the finite-element model represents the crack (docs/model.md §3.5) (a decision).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, Serialize, Deserialize, schemars::JsonSchema)]
#[serde(rename_all = "snake_case")]
pub enum FeCrack {
    /// A traction-free slit: duplicated nodes along the path.
    Slit,
    /// A notch of the paper's 0.01 mm thickness along the same path.
    Notch,
}

/// Initial conditions of the integration (docs/model.md §4.7) (a decision).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize, schemars::JsonSchema)]
#[serde(rename_all = "snake_case")]
pub enum InitialConditions {
    /// x = y = θ = 0, ẋ = ẏ = 0, nominal speeds.
    Zero,
    /// Static equilibrium deflections, nominal speeds.
    Static,
}

/// Every modelling decision the paper leaves open (docs/model.md §7), as one typed object.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct ModelOptions {
    pub crack_model: CrackModel,
    pub crack_orientation: CrackOrientation,
    pub uncut_sections: UncutSections,
    pub elasticity: Elasticity,
    pub root_angle: RootAngle,
    pub friction_load: FrictionLoad,
    pub angle_ratio: AngleRatio,
    pub initial_conditions: InitialConditions,
    pub stiffness_method: StiffnessMethod,
    pub fe_crack: FeCrack,
}

/// Time integration and signal settings (docs/model.md §4.7, §4.8).
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct SimulationParams {
    /// Sample rate = RK4 step rate (Hz).
    pub sample_rate: f64,
    /// Simulated pinion revolutions.
    pub revolutions: u32,
    /// Kept (analysed) revolutions, the last ones.
    pub kept_revolutions: u32,
    /// Signal-to-noise ratio of the added white noise (dB), relative to the AC power.
    pub snr_db: f64,
    /// Seed of the ChaCha generator all noise comes from.
    pub seed: u64,
    /// Sub-sample phase offset of the excitation, as a fraction of one step (docs/model.md §4.7, P9).
    pub phase_offset: f64,
    /// Grid points of each tabulated pair-stiffness curve along the line of action (docs/model.md §2.5).
    pub stiffness_grid_points: usize,
}
