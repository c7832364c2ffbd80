//! Contact analysis of the gear pair: the paper's flowchart (paper §2, Fig. 3) as code, the number
//! of contact points against the pinion angle (Fig. 4), the contact ratio "from the code" and from
//! the textbook formula, and the 27-case study of Fig. 5 (docs/model.md §1.3–1.6, N10).
//!
//! Global frame (paper Fig. 3): pinion centre O1 at the origin, gear centre O2 = (a, 0) at the
//! standard centre distance a = r_p1 + r_p2, the pinion driving counter-clockwise. The line of action
//! (LOA) is tangent to the pinion base circle at F = r_b1 n̂ and to the gear base circle at
//! I = F + L_FI t̂, with the unit normal n̂ = (cos α0, −sin α0) and the direction of travel
//! t̂ = (sin α0, cos α0); positions on it are s = (X − F)·t̂, the distance from F (docs/model.md §1.3).
//!
//! Pinion tooth n (n = 0…Z1−1, in order of engagement) has its centre line at the polar angle
//! θ_n(φ) = θ_0 + φ − n·2π/Z1, its loaded flank (the tooth frame's +h side, docs/model.md §1.1) facing the
//! direction of rotation; θ_0 is chosen so that tooth n engages at φ_n = n·2π/Z1 (docs/model.md §1.4).
//! The contact search never uses the closed form s = s_A + R_b1 (φ − φ_n): it rotates the involute
//! into the global frame and solves "signed distance to the LOA = 0" on the involute parameter with
//! Brent's method. The closed form ([`MeshGeometry::contacts`]) is the test oracle.
//!
//! All lengths in m, angles in rad. No I/O.

use crate::geometry::{GeometryError, MeshGeometry};
use crate::params::{PairParams, RootAngle};
use rayon::prelude::*;
use std::f64::consts::PI;

/// The paper's bound on the relative error of the contact ratio "from the code" (paper §2: "a
/// percentage error less than 0.2 %").
pub const PAPER_RELATIVE_ERROR_BOUND: f64 = 0.002;

/// Safety factor on the minimum step count used by the Fig. 5 study (docs/model.md N10).
pub const STUDY_STEP_MARGIN: f64 = 1.25;

/// Absolute tolerance of the root search on the involute parameter (rad).
const PARAM_TOLERANCE: f64 = 1e-12;

/// Why a contact analysis cannot be run.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum ContactError {
    /// The gear pair itself is invalid (too few teeth, interference, contact ratio outside [1, 2)).
    #[error("gear pair {pinion_teeth}/{gear_teeth}: {}", pair_reason(*.pinion_teeth, *.gear_teeth, .reason))]
    Pair {
        pinion_teeth: u32,
        gear_teeth: u32,
        reason: GeometryError,
    },
    /// Zero angle steps per revolution (an infinite angular step).
    #[error(
        "the angular step must be positive: the number of steps per revolution must be at least 1 (got 0)"
    )]
    ZeroSteps,
    /// A requested angular step that is not a positive angle of at most one revolution.
    #[error("the angular step must be a positive angle of at most 360° (got {step_deg}°)")]
    NonPositiveStep { step_deg: f64 },
    /// The step is too coarse for the paper's 0.2 % bound on the counting error (docs/model.md N10).
    #[error(
        "gear pair {pinion_teeth}/{gear_teeth}: {steps} steps per revolution (step {step_deg:.5}°) allow a counting error of the \
         mean number of contact points of up to Z_p/N = {absolute_bound:.3e}, i.e. {relative_bound_percent:.4} % of the contact \
         ratio {contact_ratio:.4}, above the paper's 0.2 % bound; use at least {min_steps} steps per revolution \
         (a step of at most {max_step_deg:.5}°)"
    )]
    StepTooCoarse {
        pinion_teeth: u32,
        gear_teeth: u32,
        steps: usize,
        step_deg: f64,
        absolute_bound: f64,
        relative_bound_percent: f64,
        contact_ratio: f64,
        min_steps: usize,
        max_step_deg: f64,
    },
    /// The Fig. 5 study has nothing to run or a meaningless setting.
    #[error("Fig. 5 study: {0}")]
    Study(String),
}

/// The geometry message without a repeated "pair Zp/Zg: " prefix.
fn pair_reason(pinion_teeth: u32, gear_teeth: u32, reason: &GeometryError) -> String {
    let msg = reason.to_string();
    let prefix = format!("pair {pinion_teeth}/{gear_teeth}: ");
    match msg.strip_prefix(&prefix) {
        Some(rest) => rest.to_string(),
        None => msg,
    }
}

/// The validated mesh of `pair`; errors name the pair "Zp/Zg" (docs/model.md §1.3 validity conditions).
pub fn mesh_for(pair: &PairParams) -> Result<MeshGeometry, ContactError> {
    // The contact analysis does not use the root angle; any choice gives the same line of action.
    MeshGeometry::new(pair, RootAngle::Geometric).map_err(|reason| ContactError::Pair {
        pinion_teeth: pair.pinion.teeth,
        gear_teeth: pair.gear.teeth,
        reason,
    })
}

/// Contact-ratio formula, "Eq." of paper Fig. 5 (docs/model.md §1.3, paper ref. \[18\]), at the
/// working centre distance a_w and pressure angle α_w of a shifted pair (a, α0 without shift):
/// ε = [sqrt(r_a1² − r_b1²) + sqrt(r_a2² − r_b2²) − a_w sin α_w] / (π m cos α0).
/// An undercut flank shortens the contact to its involute (docs/model.md §1.3): then the tip
/// terms give way to sqrt(r_s² − r_b²) of the involute start r_s wherever that is the nearer end.
pub fn contact_ratio_formula(mesh: &MeshGeometry) -> f64 {
    let (p, g) = (&mesh.pinion, &mesh.gear);
    let a = mesh.centre_distance;
    let alpha_w = mesh.working_pressure_angle;
    let p_b = PI * p.module * p.pressure_angle.cos();
    let on_loa = |r: f64, rb: f64| (r.powi(2) - rb.powi(2)).sqrt();
    if p.undercut || g.undercut {
        let l = a * alpha_w.sin();
        let s_a = (l - on_loa(g.tip_radius, g.base_radius))
            .max(on_loa(p.involute_start_radius(), p.base_radius));
        let s_b = on_loa(p.tip_radius, p.base_radius)
            .min(l - on_loa(g.involute_start_radius(), g.base_radius));
        return (s_b - s_a) / p_b;
    }
    (on_loa(p.tip_radius, p.base_radius) + on_loa(g.tip_radius, g.base_radius) - a * alpha_w.sin())
        / p_b
}

/// Worst-case relative counting error of the mean number of contact points with `steps` steps per
/// revolution: (Z_p / N) / ε (docs/model.md N10).
pub fn relative_error_bound(pinion_teeth: u32, contact_ratio: f64, steps: usize) -> f64 {
    pinion_teeth as f64 / steps as f64 / contact_ratio
}

/// Smallest step count per revolution whose worst-case counting error (Z_p / N) / ε stays within
/// the paper's 0.2 % bound (docs/model.md N10).
pub fn minimum_steps(pinion_teeth: u32, contact_ratio: f64) -> usize {
    (pinion_teeth as f64 / (PAPER_RELATIVE_ERROR_BOUND * contact_ratio)).ceil() as usize
}

/// Step count of the Fig. 5 study: [`minimum_steps`] times [`STUDY_STEP_MARGIN`], rounded up to a
/// multiple of Z_p so that every tooth sees the same grid (docs/model.md N10).
pub fn study_steps(pinion_teeth: u32, contact_ratio: f64) -> usize {
    steps_with_margin(pinion_teeth, contact_ratio, STUDY_STEP_MARGIN)
}

/// [`minimum_steps`] times `margin`, rounded up to a multiple of Z_p.
fn steps_with_margin(pinion_teeth: u32, contact_ratio: f64, margin: f64) -> usize {
    let z = pinion_teeth.max(1) as usize;
    let wanted = (minimum_steps(pinion_teeth, contact_ratio) as f64 * margin).ceil();
    (wanted as usize).div_ceil(z) * z
}

/// Steps per revolution for a requested angular step (rad): N = ceil(2π / step), so the step used,
/// 2π/N, is never coarser than the one requested (a quotient within 1e-9 of an integer counts as
/// that integer, so that 2π/1000 gives 1000). Fails unless 0 < step ≤ 2π.
#[cfg(test)]
pub fn steps_for_angle(step: f64) -> Result<usize, ContactError> {
    if !(step > 0.0 && step <= 2.0 * PI) {
        return Err(ContactError::NonPositiveStep {
            step_deg: step.to_degrees(),
        });
    }
    Ok((2.0 * PI / step - 1e-9).ceil().max(1.0) as usize)
}

/// Checks `steps` against the positivity and the 0.2 % bound (docs/model.md N10).
fn check_steps(mesh: &MeshGeometry, steps: usize) -> Result<(), ContactError> {
    if steps == 0 {
        return Err(ContactError::ZeroSteps);
    }
    let zp = mesh.pinion.teeth;
    let eps = contact_ratio_formula(mesh);
    let min_steps = minimum_steps(zp, eps);
    if steps < min_steps {
        return Err(ContactError::StepTooCoarse {
            pinion_teeth: zp,
            gear_teeth: mesh.gear.teeth,
            steps,
            step_deg: 360.0 / steps as f64,
            absolute_bound: zp as f64 / steps as f64,
            relative_bound_percent: 100.0 * relative_error_bound(zp, eps, steps),
            contact_ratio: eps,
            min_steps,
            max_step_deg: 360.0 / min_steps as f64,
        });
    }
    Ok(())
}

/// Pinion angle of step i of N: φ_i = (i + ½)·2π/N. The half-step offset keeps grid points off the
/// engagement angles n·2π/Z_p whenever N is a multiple of Z_p.
pub fn step_angle(i: usize, steps: usize) -> f64 {
    (i as f64 + 0.5) * 2.0 * PI / steps as f64
}

/// A crossing of a pinion tooth's involute flank with the (extended) line of action.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Intersection {
    /// Pinion tooth index n (engages at φ_n = n·2π/Z_p).
    pub tooth: usize,
    /// Involute parameter a of the crossing (docs/model.md §1.1); for a contact it is the pinion's α1.
    pub param: f64,
    /// Position on the LOA, distance from F (m); negative behind F.
    pub s: f64,
    /// The crossing point in the global frame (m).
    pub point: [f64; 2],
}

/// A confirmed contact point: an intersection inside the contact segment, s_A ≤ s < s_B.
pub type ContactPoint = Intersection;

/// The gear pair placed in the global frame of paper Fig. 3, ready for the contact search.
#[derive(Debug, Clone, PartialEq)]
pub struct MeshLayout {
    mesh: MeshGeometry,
    /// Unit normal of the LOA, pointing from O1 to F.
    normal: [f64; 2],
    /// Unit direction of the LOA, from F to I.
    direction: [f64; 2],
    /// (cos, sin) of each tooth's centre-line angle at φ = 0: θ_0 − n·2π/Z_p.
    tooth_rotation: Vec<(f64, f64)>,
    /// F·t̂ (zero up to rounding), so that s = X·t̂ − F·t̂.
    f_dot_t: f64,
    /// The whole involute flank, from its start (base circle or fillet joint) to the tip: parameters
    /// [a_start, a_tip] and end points.
    flank: FlankPart,
    /// The active profile, from the radius of the start of contact A to the tip (docs/model.md §1.3).
    active: FlankPart,
}

/// A piece of the involute flank: its parameter range, and the end points of every tooth's piece
/// in the pinion body frame (the global frame at φ = 0).
#[derive(Debug, Clone, PartialEq)]
struct FlankPart {
    range: (f64, f64),
    /// End points in the tooth frame.
    ends: [[f64; 2]; 2],
    body_ends: Vec<[[f64; 2]; 2]>,
}

impl FlankPart {
    fn new(
        tooth: &crate::geometry::ToothGeometry,
        tooth_rotation: &[(f64, f64)],
        a0: f64,
        a1: f64,
    ) -> Self {
        let ends = [tooth.involute_point(a0), tooth.involute_point(a1)];
        Self {
            range: (a0, a1),
            ends,
            body_ends: tooth_rotation
                .iter()
                .map(|&rot| ends.map(|p| MeshLayout::to_global(rot, p)))
                .collect(),
        }
    }
}

impl MeshLayout {
    /// Places a validated mesh in the global frame (paper Fig. 3, docs/model.md §1.3–1.4). The mesh is
    /// re-validated, since its fields are public.
    pub fn new(mesh: &MeshGeometry) -> Result<Self, ContactError> {
        let mesh =
            MeshGeometry::from_teeth(mesh.pinion.clone(), mesh.gear.clone()).map_err(|reason| {
                ContactError::Pair {
                    pinion_teeth: mesh.pinion.teeth,
                    gear_teeth: mesh.gear.teeth,
                    reason,
                }
            })?;
        let p = &mesh.pinion;
        let alpha_w = mesh.working_pressure_angle;
        let normal = [alpha_w.cos(), -alpha_w.sin()];
        let direction = [alpha_w.sin(), alpha_w.cos()];
        // The origin of φ (docs/model.md §1.4): tooth 0 engages, its involute touching the LOA at A, at
        // φ = 0. The involute point of parameter a lies on the LOA, with its normal along t̂, when
        // the centre line is at θ = a − α_w, and it is then at s = R_b1 (a + α2) (docs/model.md
        // §1.1); at A, a = s_A/R_b1 − α2. This fixes the numbering only; the search below does
        // not use it.
        let theta0 = mesh.s_a / p.base_radius - p.alpha2 - alpha_w;
        let z = p.teeth as usize;
        let tooth_rotation: Vec<(f64, f64)> = (0..z)
            .map(|n| {
                let (s, c) = (theta0 - n as f64 * 2.0 * PI / z as f64).sin_cos();
                (c, s)
            })
            .collect();
        // The involute flank, from where it starts (the base circle, or its joint with the root
        // fillet) to the tip: the same profile as the stiffness model's (docs/model.md §1.2).
        let flank = FlankPart::new(p, &tooth_rotation, p.involute_start_param, p.tip_param);
        // Every point of the LOA line at distance s from F has radius sqrt(r_b1² + s²) from O1, so
        // a crossing with s ≥ s_A lies on the flank at r ≥ r_A = sqrt(r_b1² + s_A²): the active
        // profile, involute parameter a_A = sqrt(r_A²/r_b1² − 1) − α2 (docs/model.md §1.1, §1.3).
        let r_a_start = p.base_radius.hypot(mesh.s_a);
        let a_active = (((r_a_start / p.base_radius).powi(2) - 1.0).max(0.0).sqrt() - p.alpha2)
            .max(p.involute_start_param);
        let active = FlankPart::new(p, &tooth_rotation, a_active, p.tip_param);
        let f_dot_t = p.base_radius * (normal[0] * direction[0] + normal[1] * direction[1]);
        Ok(Self {
            mesh,
            normal,
            direction,
            tooth_rotation,
            f_dot_t,
            flank,
            active,
        })
    }

    /// The mesh this layout places.
    pub fn mesh(&self) -> &MeshGeometry {
        &self.mesh
    }

    /// Gear centre O2 = (a, 0) (m); the pinion centre O1 is the origin.
    #[cfg(test)]
    pub fn gear_centre(&self) -> [f64; 2] {
        [self.mesh.centre_distance, 0.0]
    }

    /// Unit direction t̂ of the LOA (from F towards I, the direction the contact travels).
    #[cfg(test)]
    pub fn loa_direction(&self) -> [f64; 2] {
        self.direction
    }

    /// The point of the LOA at distance s from F: F + s t̂ (docs/model.md §1.3). F is s = 0, I is s = L_FI.
    pub fn loa_point(&self, s: f64) -> [f64; 2] {
        let rb = self.mesh.pinion.base_radius;
        [
            rb * self.normal[0] + s * self.direction[0],
            rb * self.normal[1] + s * self.direction[1],
        ]
    }

    /// Signed distance of a global point from the LOA, positive beyond it (away from O1).
    #[cfg(test)]
    pub fn signed_distance(&self, x: [f64; 2]) -> f64 {
        x[0] * self.normal[0] + x[1] * self.normal[1] - self.mesh.pinion.base_radius
    }

    /// Position s of the foot of a global point on the LOA (distance from F).
    #[cfg(test)]
    pub fn loa_position(&self, x: [f64; 2]) -> f64 {
        let f = self.loa_point(0.0);
        (x[0] - f[0]) * self.direction[0] + (x[1] - f[1]) * self.direction[1]
    }

    /// Polar angle of tooth n's centre line at pinion angle φ (CCW from O1O2): θ_0 + φ − n·2π/Z_p.
    #[cfg(test)]
    pub fn tooth_angle(&self, tooth: usize, phi: f64) -> f64 {
        let (c, s) = self.tooth_rotation[tooth];
        s.atan2(c) + phi
    }

    /// (cos θ, sin θ) of tooth n's centre line for a pinion rotation given as (cos φ, sin φ).
    fn rotation(&self, tooth: usize, rot_phi: (f64, f64)) -> (f64, f64) {
        let (c, s) = self.tooth_rotation[tooth];
        (c * rot_phi.0 - s * rot_phi.1, s * rot_phi.0 + c * rot_phi.1)
    }

    /// Tooth-frame point (h, y) to the global frame for a centre line at (cos θ, sin θ):
    /// X = h (−sin θ, cos θ) + y (cos θ, sin θ), so that the loaded +h flank faces the
    /// counter-clockwise direction of rotation.
    fn to_global(rot: (f64, f64), p: [f64; 2]) -> [f64; 2] {
        let (c, s) = rot;
        [-p[0] * s + p[1] * c, p[0] * c + p[1] * s]
    }

    /// Global vector to tooth-frame components (v·(−sin θ, cos θ), v·(cos θ, sin θ)). The map of
    /// [`MeshLayout::to_global`] is a reflection (the (h, y) frame is left-handed in the global
    /// one), hence its own inverse.
    fn to_tooth(rot: (f64, f64), v: [f64; 2]) -> [f64; 2] {
        Self::to_global(rot, v)
    }

    /// Point of tooth n's loaded involute flank at parameter a, in the global frame, at pinion
    /// angle φ (docs/model.md §1.1 rotated to the frame of paper Fig. 3).
    pub fn flank_point(&self, tooth: usize, phi: f64, a: f64) -> [f64; 2] {
        let (s, c) = phi.sin_cos();
        let rot = self.rotation(tooth, (c, s));
        Self::to_global(rot, self.mesh.pinion.involute_point(a))
    }

    /// The LOA normal in the pinion body frame for the rotation (cos φ, sin φ): R(φ)ᵀn̂.
    fn body_normal(&self, rot_phi: (f64, f64)) -> [f64; 2] {
        let (c, s) = rot_phi;
        let n = self.normal;
        [c * n[0] + s * n[1], -s * n[0] + c * n[1]]
    }

    /// Signed distances to the LOA of the two ends of tooth n's flank part, given the body-frame
    /// normal: the global end point is X = R(φ)Q, Q its body-frame position, so
    /// X·n̂ − r_b1 = Q·(R(φ)ᵀn̂) − r_b1 (paper Fig. 3, first test).
    fn end_distances(&self, part: &FlankPart, tooth: usize, body_normal: [f64; 2]) -> (f64, f64) {
        let rb = self.mesh.pinion.base_radius;
        let [q0, q1] = part.body_ends[tooth];
        (
            q0[0] * body_normal[0] + q0[1] * body_normal[1] - rb,
            q1[0] * body_normal[0] + q1[1] * body_normal[1] - rb,
        )
    }

    /// Brent's search on the involute parameter (paper Fig. 3) for the crossing of a part of
    /// tooth n's flank with the line of the LOA at the rotation (cos φ, sin φ), given the signed
    /// distances d0, d1 of its ends, which must bracket zero. Returns the involute parameter and
    /// the position s of the last iterate, and the verdict of `stop` if it ended the search
    /// early: `stop(s, r)` sees the position s of the best iterate and a rigorous radius r with
    /// |s_crossing − s| ≤ r.
    fn search(
        &self,
        part: &FlankPart,
        tooth: usize,
        rot_phi: (f64, f64),
        (d0, d1): (f64, f64),
        mut stop: impl FnMut(f64, f64) -> Option<bool>,
    ) -> (f64, f64, Option<bool>) {
        // Along the flank the LOA is brought into the tooth frame once: for X = R(θ)P,
        // X·n̂ − r_b1 = P·(R(θ)ᵀn̂) − r_b1 and s = (X − F)·t̂ = P·(R(θ)ᵀt̂) − F·t̂.
        let rot = self.rotation(tooth, rot_phi);
        let (n, t) = (
            Self::to_tooth(rot, self.normal),
            Self::to_tooth(rot, self.direction),
        );
        let tooth_geom = &self.mesh.pinion;
        let (rb, alpha2) = (tooth_geom.base_radius, tooth_geom.alpha2);
        let dist = |p: [f64; 2]| p[0] * n[0] + p[1] * n[1] - rb;
        let pos = |p: [f64; 2]| p[0] * t[0] + p[1] * t[1] - self.f_dot_t;
        let (a0, a1) = part.range;
        let mut verdict = None;
        let (a, s) = brent(
            |a| {
                let p = tooth_geom.involute_point(a);
                (dist(p), pos(p))
            },
            (a0, d0, pos(part.ends[0])),
            (a1, d1, pos(part.ends[1])),
            PARAM_TOLERANCE,
            |b, c, s_b| {
                // |dX/da| = R_b (a + α2) on the involute (docs/model.md §1.1), so s moves by at most
                // R_b max(a + α2) |c − b| over the bracket [b, c] that holds the crossing.
                let radius = rb * (b.max(c) + alpha2) * (c - b).abs() + 1e-12;
                verdict = stop(s_b, radius);
                verdict.is_some()
            },
        );
        (a, s, verdict)
    }

    /// The crossings of the given flank part of every tooth with the line of the LOA at pinion
    /// angle φ, located to the full tolerance, in tooth order (paper Fig. 3, first test).
    fn crossings(&self, part: &FlankPart, phi: f64) -> Vec<Intersection> {
        let (s, c) = phi.sin_cos();
        let rot_phi = (c, s);
        let nb = self.body_normal(rot_phi);
        (0..self.tooth_rotation.len())
            .filter_map(|tooth| {
                let d = self.end_distances(part, tooth, nb);
                if !brackets(d) {
                    return None;
                }
                let (param, s, _) = self.search(part, tooth, rot_phi, d, |_, _| None);
                let rot = self.rotation(tooth, rot_phi);
                Some(Intersection {
                    tooth,
                    param,
                    s,
                    point: Self::to_global(rot, self.mesh.pinion.involute_point(param)),
                })
            })
            .collect()
    }

    /// Every crossing of a whole involute flank (its start to the tip) with the extended line of
    /// the LOA at pinion angle φ, in tooth order (paper Fig. 3, first test, literally). Crossings
    /// behind F have s < 0.
    pub fn intersections(&self, phi: f64) -> Vec<Intersection> {
        self.crossings(&self.flank, phi)
    }

    /// s_A ≤ s < s_B, the half-open convention of [`MeshGeometry::contacts`] (docs/model.md §1.5, P9).
    fn in_segment(&self, s: f64) -> bool {
        (self.mesh.s_a..self.mesh.s_b).contains(&s)
    }

    /// True when an intersection is a contact point: s_A ≤ s < s_B, the half-open convention of
    /// [`MeshGeometry::contacts`] (paper Fig. 3, second test; docs/model.md §1.5, P9).
    pub fn is_contact(&self, x: &Intersection) -> bool {
        self.in_segment(x.s)
    }

    /// The contact points at pinion angle φ, in tooth order (paper Fig. 3). The search runs on
    /// the active profile only (r ≥ r_A, see [`MeshLayout::new`]): a crossing below r_A has
    /// |s| < s_A and would fail the second test anyway, so the result is that of
    /// [`MeshLayout::intersections`] filtered by [`MeshLayout::is_contact`], at a fraction of
    /// the cost.
    pub fn contact_points(&self, phi: f64) -> Vec<ContactPoint> {
        let mut points = self.crossings(&self.active, phi);
        points.retain(|x| self.is_contact(x));
        points
    }

    /// Number of contact points at the rotation (cos φ, sin φ), without allocating (paper Fig. 3):
    /// the search of [`MeshLayout::contact_points`], each stopped as soon as the bracket decides
    /// the second test (the whole interval of possible s inside or outside [s_A, s_B));
    /// undecided searches run to the full tolerance and are judged exactly as there.
    fn count_rotated(&self, rot_phi: (f64, f64)) -> usize {
        let (s_a, s_b) = (self.mesh.s_a, self.mesh.s_b);
        let decide = |s: f64, r: f64| {
            if s - r >= s_a && s + r < s_b {
                Some(true)
            } else if s + r < s_a || s - r >= s_b {
                Some(false)
            } else {
                None
            }
        };
        let nb = self.body_normal(rot_phi);
        let mut count = 0;
        for tooth in 0..self.tooth_rotation.len() {
            let d = self.end_distances(&self.active, tooth, nb);
            if brackets(d) {
                let (_, s, verdict) = self.search(&self.active, tooth, rot_phi, d, decide);
                if verdict.unwrap_or_else(|| self.in_segment(s)) {
                    count += 1;
                }
            }
        }
        count
    }

    /// Number of contact points at pinion angle φ (paper Fig. 3, Fig. 4).
    #[cfg(test)]
    pub fn contact_count(&self, phi: f64) -> usize {
        let (s, c) = phi.sin_cos();
        self.count_rotated((c, s))
    }

    /// Contact counts at the N step angles φ_i = (i + ½)·2π/N of one revolution (paper Fig. 4).
    pub fn counts(&self, steps: usize) -> Vec<u8> {
        (0..steps)
            .map(|i| {
                let (s, c) = step_angle(i, steps).sin_cos();
                self.count_rotated((c, s)) as u8
            })
            .collect()
    }
}

/// True when the signed distances at the two ends of a flank part bracket zero.
fn brackets((d0, d1): (f64, f64)) -> bool {
    d0 <= 0.0 && d1 >= 0.0 || d0 >= 0.0 && d1 <= 0.0
}

/// Brent's root finder (Brent 1973, as Numerical Recipes `zbrent`) on a bracket
/// [(x0, f0, g0), (x1, f1, g1)] with f0·f1 ≤ 0, where `f(x) = (f, g)` returns the function and an
/// auxiliary value carried along with each iterate. `tol` is the absolute tolerance on x. Before
/// each new evaluation `stop(b, c, g(b))` may end the search, b being the best iterate and c the
/// other end of the bracket. Returns the last best iterate and its auxiliary value.
fn brent(
    mut f: impl FnMut(f64) -> (f64, f64),
    lo: (f64, f64, f64),
    hi: (f64, f64, f64),
    tol: f64,
    mut stop: impl FnMut(f64, f64, f64) -> bool,
) -> (f64, f64) {
    let (mut a, mut fa, mut ga) = lo;
    let (mut b, mut fb, mut gb) = hi;
    if fa == 0.0 {
        return (a, ga);
    }
    if fb == 0.0 {
        return (b, gb);
    }
    let (mut c, mut fc, mut gc) = (b, fb, gb);
    let mut d = b - a;
    let mut e = d;
    for _ in 0..200 {
        if (fb > 0.0) == (fc > 0.0) {
            (c, fc, gc) = (a, fa, ga);
            d = b - a;
            e = d;
        }
        if fc.abs() < fb.abs() {
            (a, fa, ga) = (b, fb, gb);
            (b, fb, gb) = (c, fc, gc);
            (c, fc, gc) = (a, fa, ga);
        }
        let tol1 = 2.0 * f64::EPSILON * b.abs() + 0.5 * tol;
        let xm = 0.5 * (c - b);
        if xm.abs() <= tol1 || fb == 0.0 || stop(b, c, gb) {
            return (b, gb);
        }
        if e.abs() >= tol1 && fa.abs() > fb.abs() {
            // Inverse quadratic interpolation, or secant when only two points are distinct.
            let s = fb / fa;
            let (mut p, mut q);
            if a == c {
                p = 2.0 * xm * s;
                q = 1.0 - s;
            } else {
                let qq = fa / fc;
                let r = fb / fc;
                p = s * (2.0 * xm * qq * (qq - r) - (b - a) * (r - 1.0));
                q = (qq - 1.0) * (r - 1.0) * (s - 1.0);
            }
            if p > 0.0 {
                q = -q;
            }
            p = p.abs();
            let min1 = 3.0 * xm * q - (tol1 * q).abs();
            let min2 = (e * q).abs();
            if 2.0 * p < min1.min(min2) {
                e = d;
                d = p / q;
            } else {
                d = xm;
                e = d;
            }
        } else {
            d = xm;
            e = d;
        }
        (a, fa, ga) = (b, fb, gb);
        b += if d.abs() > tol1 { d } else { tol1.copysign(xm) };
        (fb, gb) = f(b);
    }
    (b, gb)
}

/// Contact ratio of one pair: "from the code" (mean number of contact points over one revolution)
/// and from the formula (paper Fig. 5, docs/model.md §1.5–1.6).
#[derive(Debug, Clone, PartialEq)]
pub struct ContactRatioCase {
    pub pinion_teeth: u32,
    pub gear_teeth: u32,
    /// u = Z_g / Z_p.
    pub gear_ratio: f64,
    /// Angle steps per revolution N.
    pub steps: usize,
    /// Mean number of contact points over the N steps ("Code").
    pub code: f64,
    /// Contact-ratio formula ("Eq.", docs/model.md §1.3).
    pub formula: f64,
    /// |code − formula| / formula.
    pub relative_error: f64,
    /// Worst-case relative counting error (Z_p / N) / ε of this step count (docs/model.md N10).
    pub error_bound: f64,
}

/// Paper Fig. 4 for one pair: the number of contact points at each step angle, with the contact
/// ratios.
#[derive(Debug, Clone, PartialEq)]
pub struct ContactAnalysis {
    pub ratio: ContactRatioCase,
    /// Pinion angles φ_i = (i + ½)·2π/N (rad).
    pub angles: Vec<f64>,
    /// Number of contact points at each angle.
    pub counts: Vec<u8>,
}

/// A maximal run of consecutive steps with the same number of contact points.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct CountRun {
    /// Number of contact points.
    pub count: u8,
    /// Index of the first step of the run.
    pub first_step: usize,
    /// Number of steps in the run.
    pub steps: usize,
}

impl ContactAnalysis {
    /// Angular step 2π/N (rad).
    pub fn step(&self) -> f64 {
        2.0 * PI / self.counts.len() as f64
    }

    /// The runs of constant contact count, in angle order (not merged across 360°).
    pub fn runs(&self) -> Vec<CountRun> {
        let mut runs: Vec<CountRun> = Vec::new();
        for (i, &c) in self.counts.iter().enumerate() {
            match runs.last_mut() {
                Some(r) if r.count == c => r.steps += 1,
                _ => runs.push(CountRun {
                    count: c,
                    first_step: i,
                    steps: 1,
                }),
            }
        }
        runs
    }
}

/// The contact counts of a validated mesh at `steps` steps, after the step check (docs/model.md N10).
fn counts_for(mesh: &MeshGeometry, steps: usize) -> Result<Vec<u8>, ContactError> {
    check_steps(mesh, steps)?;
    Ok(MeshLayout::new(mesh)?.counts(steps))
}

/// Contact ratio from the code (mean of the counts) beside the formula (paper Fig. 5, docs/model.md §1.5).
fn ratio_case(mesh: &MeshGeometry, steps: usize, counts: &[u8]) -> ContactRatioCase {
    let zp = mesh.pinion.teeth;
    let zg = mesh.gear.teeth;
    let total: u64 = counts.iter().map(|&c| c as u64).sum();
    let code = total as f64 / steps as f64;
    let formula = contact_ratio_formula(mesh);
    ContactRatioCase {
        pinion_teeth: zp,
        gear_teeth: zg,
        gear_ratio: zg as f64 / zp as f64,
        steps,
        code,
        formula,
        relative_error: (code - formula).abs() / formula,
        error_bound: relative_error_bound(zp, formula, steps),
    }
}

/// Contact points against the pinion angle over one revolution and the contact ratios (paper
/// Fig. 3, Fig. 4). `steps` per revolution must honour the 0.2 % bound (docs/model.md N10).
pub fn analyse_contacts(pair: &PairParams, steps: usize) -> Result<ContactAnalysis, ContactError> {
    let mesh = mesh_for(pair)?;
    let counts = counts_for(&mesh, steps)?;
    Ok(ContactAnalysis {
        ratio: ratio_case(&mesh, steps, &counts),
        angles: (0..steps).map(|i| step_angle(i, steps)).collect(),
        counts,
    })
}

/// The contact ratio of one pair from the code and from the formula, without keeping the curve
/// (paper Fig. 5, one case). `steps` must honour the 0.2 % bound (docs/model.md N10).
#[cfg(test)]
pub fn contact_ratio_case(
    pair: &PairParams,
    steps: usize,
) -> Result<ContactRatioCase, ContactError> {
    let mesh = mesh_for(pair)?;
    Ok(ratio_case(&mesh, steps, &counts_for(&mesh, steps)?))
}

/// The case list of the Fig. 5 study (docs/model.md §1.6): every pinion tooth number with every integer
/// gear ratio u (Z_g = u Z_p), same module, pressure angle and tooth proportions.
#[derive(Debug, Clone, PartialEq)]
pub struct Fig5Cases {
    pub pinion_teeth: Vec<u32>,
    pub gear_ratios: Vec<u32>,
    /// Factor ≥ 1 on the minimum step count of each case (docs/model.md N10).
    pub step_margin: f64,
}

impl Fig5Cases {
    /// The paper's 27 cases \[U\]: Z_p ∈ {20, 40, 60}, u = 1…9 (docs/model.md §1.6).
    pub fn paper() -> Self {
        Self {
            pinion_teeth: vec![20, 40, 60],
            gear_ratios: (1..=9).collect(),
            step_margin: STUDY_STEP_MARGIN,
        }
    }
}

/// Results of the Fig. 5 study, in the order Z_p major, u minor.
#[derive(Debug, Clone, PartialEq)]
pub struct Fig5Study {
    pub cases: Vec<ContactRatioCase>,
}

impl Fig5Study {
    /// Largest |code − formula| / formula over the cases (paper: < 0.2 %).
    pub fn max_relative_error(&self) -> f64 {
        self.cases
            .iter()
            .map(|c| c.relative_error)
            .fold(0.0, f64::max)
    }
}

/// The Fig. 5 study (paper Fig. 5, docs/model.md §1.6): the cases of `cases` built from `base` (its module,
/// pressure angle, tooth proportions; only the tooth numbers change), run in parallel, each with
/// the minimum step count times the margin, rounded up to a multiple of Z_p.
pub fn fig5_study(base: &PairParams, cases: &Fig5Cases) -> Result<Fig5Study, ContactError> {
    if cases.pinion_teeth.is_empty() || cases.gear_ratios.is_empty() {
        return Err(ContactError::Study(
            "it needs at least one pinion tooth number and one gear ratio".into(),
        ));
    }
    if let Some(&u) = cases.gear_ratios.iter().find(|&&u| u == 0) {
        return Err(ContactError::Study(format!(
            "gear ratio {u}: the gear ratios must be positive integers"
        )));
    }
    if !(cases.step_margin >= 1.0 && cases.step_margin.is_finite()) {
        return Err(ContactError::Study(format!(
            "the step margin must be a finite factor ≥ 1 (got {})",
            cases.step_margin
        )));
    }
    let mut list: Vec<(u32, u32)> = Vec::new();
    for &zp in &cases.pinion_teeth {
        for &u in &cases.gear_ratios {
            let zg = u.checked_mul(zp).ok_or_else(|| {
                ContactError::Study(format!(
                    "Z_p = {zp} with gear ratio {u}: too many gear teeth"
                ))
            })?;
            list.push((zp, zg));
        }
    }
    let results: Result<Vec<ContactRatioCase>, ContactError> = list
        .par_iter()
        .map(|&(zp, zg)| {
            let mut pair = base.clone();
            pair.pinion.teeth = zp;
            pair.gear.teeth = zg;
            let mesh = mesh_for(&pair)?;
            let steps = steps_with_margin(zp, contact_ratio_formula(&mesh), cases.step_margin);
            Ok(ratio_case(&mesh, steps, &counts_for(&mesh, steps)?))
        })
        .collect();
    Ok(Fig5Study { cases: results? })
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::geometry::tests::paper_pair;

    fn pair(zp: u32, zg: u32) -> PairParams {
        let mut p = paper_pair();
        p.pinion.teeth = zp;
        p.gear.teeth = zg;
        p
    }

    fn layout(p: &PairParams) -> MeshLayout {
        MeshLayout::new(&mesh_for(p).unwrap()).unwrap()
    }

    #[test]
    fn brent_finds_roots_to_tolerance() {
        let never = |_: f64, _: f64, _: f64| false;
        let f = |x: f64| (x.cos() - x, 2.0 * x);
        let (r, g) = brent(f, (0.0, 1.0, 0.0), (1.0, f(1.0).0, 2.0), 1e-14, never);
        assert!((r - 0.739_085_133_215_160_6).abs() < 1e-13, "{r}");
        assert_eq!(g, 2.0 * r);
        let h = |x: f64| ((x - 0.3).powi(3), 0.0);
        let (r, _) = brent(
            h,
            (-1.0, h(-1.0).0, 0.0),
            (2.0, h(2.0).0, 0.0),
            1e-12,
            never,
        );
        assert!((r - 0.3).abs() < 1e-6, "{r}");
        assert_eq!(
            brent(h, (0.3, 0.0, 0.0), (2.0, h(2.0).0, 0.0), 1e-12, never).0,
            0.3
        );
        // The stop hook ends the search with the bracket still holding the root.
        let mut calls = 0;
        let (b, _) = brent(
            f,
            (0.0, 1.0, 0.0),
            (1.0, f(1.0).0, 2.0),
            1e-14,
            |b, c, _| {
                calls += 1;
                assert!((b.min(c)..=b.max(c)).contains(&0.739_085_133_215_160_6));
                (c - b).abs() < 1e-3
            },
        );
        assert!(calls >= 2 && (b - 0.739_085_133_215_160_6).abs() < 1e-3);
    }

    #[test]
    fn frame_is_tangent_to_both_base_circles() {
        let l = layout(&paper_pair());
        let m = l.mesh();
        let f = l.loa_point(0.0);
        let i = l.loa_point(m.l_fi);
        let o2 = l.gear_centre();
        assert!((f[0].hypot(f[1]) - m.pinion.base_radius).abs() < 1e-15);
        assert!(((i[0] - o2[0]).hypot(i[1] - o2[1]) - m.gear.base_radius).abs() < 1e-15);
        let t = l.loa_direction();
        assert!((f[0] * t[0] + f[1] * t[1]).abs() < 1e-15);
        assert!(((i[0] - o2[0]) * t[0] + (i[1] - o2[1]) * t[1]).abs() < 1e-15);
        // The pitch point lies on the centre line O1O2 at r_p1.
        let p = l.loa_point(m.s_p);
        assert!((p[0] - m.pinion.pitch_radius).abs() < 1e-15 && p[1].abs() < 1e-15);
    }

    #[test]
    fn contact_point_lies_on_the_loa_and_on_the_rotated_flank() {
        let l = layout(&paper_pair());
        let m = l.mesh();
        for k in 0..200 {
            let phi = 0.0123 + k as f64 * 0.0311;
            for c in l.contact_points(phi) {
                assert!(l.signed_distance(c.point).abs() < 1e-13);
                assert!((l.loa_position(c.point) - c.s).abs() < 1e-15);
                let q = l.loa_point(c.s);
                assert!((q[0] - c.point[0]).hypot(q[1] - c.point[1]) < 1e-12);
                let x = l.flank_point(c.tooth, phi, c.param);
                assert!((x[0] - c.point[0]).hypot(x[1] - c.point[1]) < 1e-15);
                let r = c.point[0].hypot(c.point[1]);
                assert!((r - m.pinion.involute_radius(c.param)).abs() < 1e-15);
                // The contact is on the pinion tooth (r ≤ r_a1) and on the gear tooth (r ≤ r_a2).
                let o2 = l.gear_centre();
                assert!(r <= m.pinion.tip_radius + 1e-15);
                assert!(
                    (c.point[0] - o2[0]).hypot(c.point[1] - o2[1]) <= m.gear.tip_radius + 1e-12
                );
                // A proper involute contact: the flank is tangent to the LOA's normal, i.e. its
                // tangent (finite difference along the flank) is perpendicular to t̂.
                let h = 1e-6;
                let (p, q) = (
                    l.flank_point(c.tooth, phi, c.param + h),
                    l.flank_point(c.tooth, phi, c.param - h),
                );
                let tangent = [p[0] - q[0], p[1] - q[1]];
                let t = l.loa_direction();
                let cos = (tangent[0] * t[0] + tangent[1] * t[1]) / tangent[0].hypot(tangent[1]);
                assert!(cos.abs() < 1e-8, "{cos}");
                // The loaded flank faces the direction of rotation (CCW): it lies ahead of the
                // centre line, and the centre line rotates towards it.
                let theta = l.tooth_angle(c.tooth, phi);
                let ahead = -theta.sin() * c.point[0] + theta.cos() * c.point[1];
                assert!(ahead > 0.0);
            }
        }
    }

    #[test]
    fn numeric_intersections_agree_with_the_closed_form() {
        for (zp, zg) in [(25, 30), (20, 180), (60, 60), (40, 120)] {
            let l = layout(&pair(zp, zg));
            let m = l.mesh();
            for k in 0..1500 {
                let phi = -1.0 + k as f64 * 0.008_765_432_1;
                let numeric = l.contact_points(phi);
                let closed = m.contacts(phi);
                let mut numeric_sorted = numeric.clone();
                numeric_sorted.sort_by(|a, b| a.s.partial_cmp(&b.s).unwrap().reverse());
                assert_eq!(
                    numeric.len(),
                    closed.len(),
                    "{zp}/{zg} at φ = {phi}: {numeric:?} vs {closed:?}"
                );
                for (x, &(tooth, s)) in numeric_sorted.iter().zip(closed.as_slice()) {
                    assert_eq!(x.tooth, tooth, "{zp}/{zg} at φ = {phi}");
                    assert!(
                        (x.s - s).abs() < 1e-9,
                        "{zp}/{zg} φ = {phi}: {} vs {s}",
                        x.s
                    );
                    assert!((x.param - m.pinion_alpha1(s)).abs() * m.pinion.base_radius < 1e-9);
                }
                assert_eq!(l.contact_count(phi), closed.len());
            }
        }
    }

    #[test]
    fn active_profile_search_equals_the_whole_flank_flowchart() {
        for (zp, zg) in [(25, 30), (20, 180), (60, 540)] {
            let l = layout(&pair(zp, zg));
            for k in 0..2000 {
                let phi = 0.000_7 + k as f64 * 0.003_141_7;
                let literal: Vec<_> = l
                    .intersections(phi)
                    .into_iter()
                    .filter(|x| l.is_contact(x))
                    .collect();
                let fast = l.contact_points(phi);
                assert_eq!(l.contact_count(phi), fast.len(), "{zp}/{zg} at φ = {phi}");
                assert_eq!(literal.len(), fast.len(), "{zp}/{zg} at φ = {phi}");
                for (a, b) in literal.iter().zip(&fast) {
                    assert_eq!(a.tooth, b.tooth);
                    assert!((a.s - b.s).abs() < 1e-12 && (a.param - b.param).abs() < 1e-10);
                }
            }
        }
    }

    #[test]
    fn non_contact_crossings_are_outside_the_contact_segment() {
        let l = layout(&pair(60, 60));
        let m = l.mesh();
        let (mut behind_f, mut before_a) = (0, 0);
        for k in 0..300 {
            for x in l.intersections(k as f64 * 0.0213) {
                assert!(l.signed_distance(x.point).abs() < 1e-13);
                if !l.is_contact(&x) {
                    assert!(x.s < m.s_a, "a crossing beyond B: {x:?}");
                    if x.s < 0.0 {
                        behind_f += 1;
                    } else {
                        before_a += 1;
                    }
                }
            }
        }
        // Both kinds occur, so the second test of the flowchart is exercised.
        assert!(behind_f > 0 && before_a > 0);
    }

    #[test]
    fn fig4_alternates_two_and_one_contact_points() {
        let p = paper_pair();
        let mesh = mesh_for(&p).unwrap();
        let eps = contact_ratio_formula(&mesh);
        let steps = minimum_steps(25, eps);
        let fig4 = analyse_contacts(&p, steps).unwrap();
        assert_eq!(fig4.counts.len(), steps);
        assert_eq!(fig4.angles.len(), steps);
        let step_deg = fig4.step().to_degrees();
        let runs = fig4.runs();
        assert_eq!(runs.len(), 50, "{runs:?}");
        for (k, r) in runs.iter().enumerate() {
            let (count, want) = if k % 2 == 0 {
                (2, (eps - 1.0) * 14.4)
            } else {
                (1, (2.0 - eps) * 14.4)
            };
            assert_eq!(r.count, count);
            let got = r.steps as f64 * step_deg;
            assert!((got - want).abs() <= step_deg, "run {k}: {got}° vs {want}°");
        }
        assert!(((eps - 1.0) * 14.4 - 9.109).abs() < 5e-4);
        assert!(((2.0 - eps) * 14.4 - 5.291).abs() < 5e-4);
        // Mean = ε within the discretisation bound Z_p/N (docs/model.md N10); paper Table 1: 1.63.
        let c = &fig4.ratio;
        assert!(
            (c.code - 1.6326).abs() < 25.0 / steps as f64 + 1e-4,
            "{c:?}"
        );
        assert!((c.code - eps).abs() <= 25.0 / steps as f64);
        assert!(c.relative_error < PAPER_RELATIVE_ERROR_BOUND);
        assert_eq!((c.code * 100.0).round() / 100.0, 1.63);
        assert_eq!((c.pinion_teeth, c.gear_teeth, c.gear_ratio), (25, 30, 1.2));
    }

    #[test]
    fn formula_matches_the_spec_table() {
        let table: [(u32, [f64; 9]); 3] = [
            (
                20,
                [
                    1.5568, 1.6352, 1.6708, 1.6913, 1.7047, 1.7141, 1.7211, 1.7265, 1.7308,
                ],
            ),
            (
                40,
                [
                    1.7135, 1.7696, 1.7925, 1.8049, 1.8127, 1.8181, 1.8220, 1.8250, 1.8273,
                ],
            ),
            (
                60,
                [
                    1.7847, 1.8280, 1.8448, 1.8537, 1.8592, 1.8629, 1.8657, 1.8677, 1.8693,
                ],
            ),
        ];
        for (zp, row) in table {
            for (k, want) in row.into_iter().enumerate() {
                let u = k as u32 + 1;
                let mesh = mesh_for(&pair(zp, u * zp)).unwrap();
                let eps = contact_ratio_formula(&mesh);
                assert!(
                    (eps - want).abs() < 1e-4,
                    "{zp}/{}: {eps} vs {want}",
                    u * zp
                );
                assert!((eps - mesh.contact_ratio()).abs() < 1e-12);
            }
        }
        let mesh = mesh_for(&paper_pair()).unwrap();
        assert!((contact_ratio_formula(&mesh) - 1.63258).abs() < 1e-5);
    }

    #[test]
    fn every_fig5_case_is_within_the_paper_bound() {
        let cases = Fig5Cases {
            step_margin: 1.0,
            ..Fig5Cases::paper()
        };
        let study = fig5_study(&paper_pair(), &cases).unwrap();
        assert_eq!(study.cases.len(), 27);
        for (k, c) in study.cases.iter().enumerate() {
            let (zp, u) = ([20, 40, 60][k / 9], k as u32 % 9 + 1);
            assert_eq!((c.pinion_teeth, c.gear_teeth), (zp, u * zp));
            assert!(c.steps.is_multiple_of(zp as usize));
            assert!(c.steps >= minimum_steps(zp, c.formula));
            assert!(c.relative_error < PAPER_RELATIVE_ERROR_BOUND, "{c:?}");
            assert!(c.relative_error <= c.error_bound, "{c:?}");
            assert!(c.code > 1.5 && c.code < 1.95);
        }
        assert!(study.max_relative_error() < PAPER_RELATIVE_ERROR_BOUND);
    }

    #[test]
    fn study_step_counts_honour_the_bound_with_margin() {
        assert_eq!(minimum_steps(60, 1.7847), 16_810);
        let n = study_steps(60, 1.7847);
        assert!(n >= 20_000 && n.is_multiple_of(60), "{n}");
        assert!(relative_error_bound(60, 1.7847, n) < PAPER_RELATIVE_ERROR_BOUND / 1.2);
    }

    #[test]
    fn contact_ratio_does_not_depend_on_the_module() {
        let mut results = Vec::new();
        for m in [1e-3, 2e-3, 5e-3] {
            let mut p = pair(20, 60);
            p.module = m;
            p.pinion.fillet_radius = 0.2 * m;
            p.gear.fillet_radius = 0.2 * m;
            let mesh = mesh_for(&p).unwrap();
            let steps = study_steps(20, contact_ratio_formula(&mesh));
            results.push(contact_ratio_case(&p, steps).unwrap());
        }
        for r in &results[1..] {
            assert!((r.formula - results[0].formula).abs() < 1e-12);
            assert_eq!(r.steps, results[0].steps);
            assert_eq!(r.code, results[0].code);
        }
        assert!(results[0].relative_error < PAPER_RELATIVE_ERROR_BOUND);
    }

    #[test]
    fn invalid_step_counts_are_rejected() {
        let p = paper_pair();
        let err = analyse_contacts(&p, 0).unwrap_err();
        assert_eq!(err, ContactError::ZeroSteps);
        assert!(err.to_string().contains("must be positive"), "{err}");
        let min = minimum_steps(25, 1.632_58);
        assert_eq!(min, 7657);
        let err = contact_ratio_case(&p, min - 1).unwrap_err();
        let msg = err.to_string();
        assert!(
            msg.contains("25/30") && msg.contains("0.2 %") && msg.contains("at least 7657 steps"),
            "{msg}"
        );
        match err {
            ContactError::StepTooCoarse {
                min_steps,
                relative_bound_percent,
                ..
            } => {
                assert_eq!(min_steps, 7657);
                assert!(relative_bound_percent > 0.2);
            }
            e => panic!("unexpected {e}"),
        }
        assert!(contact_ratio_case(&p, min).is_ok());
        for bad in [0.0, -0.1, f64::NAN, f64::INFINITY, 7.0] {
            let err = steps_for_angle(bad).unwrap_err();
            assert!(matches!(err, ContactError::NonPositiveStep { .. }), "{err}");
            assert!(err.to_string().contains("positive"));
        }
        assert_eq!(steps_for_angle(2.0 * PI / 1000.0).unwrap(), 1000);
        assert_eq!(steps_for_angle(0.01f64.to_radians()).unwrap(), 36_000);
        assert_eq!(steps_for_angle(0.011f64.to_radians()).unwrap(), 32_728);
    }

    #[test]
    fn invalid_pairs_are_rejected_naming_the_pair() {
        // Too few teeth (from ToothGeometry::new).
        let err = analyse_contacts(&pair(12, 30), 10_000).unwrap_err();
        let msg = err.to_string();
        assert!(
            msg.starts_with("gear pair 12/30: ") && msg.contains("too few"),
            "{msg}"
        );
        // Contact ratio ≥ 2 (from MeshGeometry::new), named once.
        let mut p = pair(40, 80);
        p.pressure_angle = 14.5f64.to_radians();
        let msg = fig5_study(
            &p,
            &Fig5Cases {
                pinion_teeth: vec![40],
                gear_ratios: vec![2],
                step_margin: 1.0,
            },
        )
        .unwrap_err()
        .to_string();
        assert!(
            msg.starts_with("gear pair 40/80: contact ratio 2.16"),
            "{msg}"
        );
        assert_eq!(msg.matches("40/80").count(), 1, "{msg}");
        // Interference: a gear tip reaching below the pinion base circle (s_A ≤ 0).
        let mut mesh = mesh_for(&paper_pair()).unwrap();
        mesh.gear.tip_radius = 36e-3;
        let msg = MeshLayout::new(&mesh).unwrap_err().to_string();
        assert!(
            msg.starts_with("gear pair 25/30: ") && msg.contains("interference"),
            "{msg}"
        );
    }

    #[test]
    fn invalid_studies_are_rejected() {
        let base = paper_pair();
        let empty = Fig5Cases {
            pinion_teeth: vec![],
            ..Fig5Cases::paper()
        };
        assert!(matches!(
            fig5_study(&base, &empty),
            Err(ContactError::Study(_))
        ));
        let zero = Fig5Cases {
            gear_ratios: vec![1, 0],
            ..Fig5Cases::paper()
        };
        assert!(
            fig5_study(&base, &zero)
                .unwrap_err()
                .to_string()
                .contains("positive integers")
        );
        let margin = Fig5Cases {
            step_margin: 0.5,
            ..Fig5Cases::paper()
        };
        assert!(
            fig5_study(&base, &margin)
                .unwrap_err()
                .to_string()
                .contains("≥ 1")
        );
        let huge = Fig5Cases {
            gear_ratios: vec![u32::MAX],
            ..Fig5Cases::paper()
        };
        let msg = fig5_study(&base, &huge).unwrap_err().to_string();
        assert!(msg.contains("too many gear teeth"), "{msg}");
    }

    /// Pairs beyond the paper's: profile shift, the fillet straight onto the involute, root
    /// circles above the base circle, the rack-cut fillet with an undercut pinion.
    fn other_pairs() -> Vec<PairParams> {
        use crate::params::RootFillet;
        let mut out = Vec::new();
        for (zp, zg, x1, x2, fillet) in [
            (25, 30, 0.4, -0.2, RootFillet::Circular),
            (20, 60, 0.3, 0.1, RootFillet::Circular),
            (31, 43, -0.2, 0.2, RootFillet::Circular),
            (18, 40, 0.5, 0.5, RootFillet::Circular),
            (45, 200, 0.0, 0.0, RootFillet::Circular),
            (14, 45, 0.0, 0.0, RootFillet::RackGenerated),
            (25, 30, 0.4, -0.2, RootFillet::RackGenerated),
        ] {
            let mut p = pair(zp, zg);
            p.pinion.profile_shift = x1;
            p.gear.profile_shift = x2;
            p.root_fillet = fillet;
            p.pinion.backup_ratio = 1.0;
            p.gear.backup_ratio = 1.0;
            out.push(p);
        }
        out
    }

    /// Closed form of the contact ratio computed here from scratch: α_w by bisection on
    /// inv α_w = inv α0 + 2 tan α0 (x1 + x2)/(z1 + z2), a_w = a cos α0 / cos α_w, the tip radii
    /// with the tip shortening k = (x1 + x2) − (a_w − a)/m, and the contact segment clipped to the
    /// involute starts.
    fn closed_form_ratio(p: &PairParams, mesh: &MeshGeometry) -> f64 {
        let (z1, z2) = (p.pinion.teeth as f64, p.gear.teeth as f64);
        let (x1, x2, m, a0) = (
            p.pinion.profile_shift,
            p.gear.profile_shift,
            p.module,
            p.pressure_angle,
        );
        let inv = |a: f64| a.tan() - a;
        let target = inv(a0) + 2.0 * a0.tan() * (x1 + x2) / (z1 + z2);
        let (mut lo, mut hi) = (1e-6, 1.5);
        for _ in 0..200 {
            let mid = 0.5 * (lo + hi);
            if inv(mid) < target {
                lo = mid
            } else {
                hi = mid
            }
        }
        let aw = 0.5 * (lo + hi);
        let a = m * (z1 + z2) / 2.0;
        let a_w = a * a0.cos() / aw.cos();
        let k = ((x1 + x2) - (a_w - a) / m).max(0.0);
        let (rb1, rb2) = (m * z1 / 2.0 * a0.cos(), m * z2 / 2.0 * a0.cos());
        let ra1 = m * z1 / 2.0 + (1.0 + x1 - k) * m;
        let ra2 = m * z2 / 2.0 + (1.0 + x2 - k) * m;
        let l = a_w * aw.sin();
        let s_a = (l - (ra2 * ra2 - rb2 * rb2).sqrt())
            .max((mesh.pinion.involute_start_radius().powi(2) - rb1 * rb1).sqrt());
        let s_b = (ra1 * ra1 - rb1 * rb1)
            .sqrt()
            .min(l - (mesh.gear.involute_start_radius().powi(2) - rb2 * rb2).sqrt());
        (s_b - s_a) / (PI * m * a0.cos())
    }

    #[test]
    fn other_pairs_count_contacts_to_the_closed_form_within_0_2_percent() {
        for p in other_pairs() {
            let mesh = mesh_for(&p).unwrap();
            let what = format!(
                "{}/{} x {}/{} {:?}",
                p.pinion.teeth,
                p.gear.teeth,
                p.pinion.profile_shift,
                p.gear.profile_shift,
                p.root_fillet
            );
            let closed = closed_form_ratio(&p, &mesh);
            assert!(
                (mesh.contact_ratio() - closed).abs() < 1e-9 * closed,
                "{what}: {} vs {closed}",
                mesh.contact_ratio()
            );
            assert!(
                (contact_ratio_formula(&mesh) - closed).abs() < 1e-9 * closed,
                "{what}"
            );
            let steps = minimum_steps(p.pinion.teeth, closed);
            let c = contact_ratio_case(&p, steps).unwrap();
            let rel = (c.code - closed).abs() / closed;
            assert!(
                rel < PAPER_RELATIVE_ERROR_BOUND,
                "{what}: code {} vs {closed}",
                c.code
            );
        }
    }

    #[test]
    fn other_pairs_find_the_closed_form_contacts_on_their_own_flanks() {
        for p in other_pairs() {
            let l = layout(&p);
            let m = l.mesh();
            for k in 0..600 {
                let phi = 0.0123 + k as f64 * 0.0104;
                let numeric = l.contact_points(phi);
                let closed = m.contacts(phi);
                assert_eq!(numeric.len(), closed.len(), "φ = {phi}");
                let mut sorted = numeric.clone();
                sorted.sort_by(|a, b| a.s.partial_cmp(&b.s).unwrap().reverse());
                for (x, &(tooth, s)) in sorted.iter().zip(closed.as_slice()) {
                    assert_eq!(x.tooth, tooth);
                    assert!((x.s - s).abs() < 1e-9, "{} vs {s}", x.s);
                    // on the modelled involute, never below its start
                    assert!(x.param >= m.pinion.involute_start_param - 1e-12);
                }
            }
        }
    }
}
