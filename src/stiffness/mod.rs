//! Mesh stiffness: potential-energy single-tooth compliances, cracked teeth, pair and mesh
//! stiffness (paper §3, eqs. (3)–(4); docs/model.md §2, §3).
//!
//! The tabulated pair stiffness and the mesh-stiffness assembly below are the interface the
//! dynamics consumes.
//!
//! # Model (docs/model.md §2)
//! Each tooth is a non-uniform cantilever along its centre line, clamped at the root circle
//! (`Profile::root_y`), loaded at the contact point of the involute. The bending, shear and axial
//! compliances are the general integrals of docs/model.md §2.1 over the actual flank (circular fillet,
//! radial line, involute; docs/model.md §1.2), with the section thickness t(y) = h(y) + e(y) of the crack
//! model (docs/model.md §3.2, [`crate::crack`]). The fillet-foundation compliance is Sainsot, Velex &
//! Duverger (2004) (docs/model.md §2.4) and ignores the crack (docs/model.md P12). Hertz is constant (docs/model.md §2.3).
//!
//! # Numerics
//! For a given crack state t(y) does not depend on the contact point, so the bending integrand
//! [cos α1 (y_c − y) − h_c sin α1]² / t³ is expanded in the moments ∫ y'^j / t³ dy (j = 0, 1, 2,
//! y' = y − y_root) and, with ∫ 1/t dy, accumulated once per crack state along the profile
//! (Gauss–Legendre of order 8 on small parameter intervals of each profile segment, with extra
//! nodes at the kinks of e(y)). A contact point then costs one prefix value plus one Gauss–Legendre
//! sum on the partial interval.

use crate::crack::{self, CrackError, CrackPath, EffectiveSection};
use crate::geometry::{GeometryError, MeshGeometry, ProfileSegment, ToothGeometry};
use crate::numerics::gauss_legendre;
use crate::params::{
    AngleRatio, CrackModel, CrackOrientation, CrackPathParams, CrackState, Elasticity,
    ModelOptions, PairParams, RootAngle, UncutSections,
};
use std::collections::HashMap;
use std::sync::Arc;

/// k_pair(s) of one tooth pair, tabulated on a uniform grid over the contact segment [s_A, s_B]
/// and linearly interpolated (docs/model.md §2.5).
#[derive(Debug, Clone, PartialEq)]
pub struct PairStiffnessTable {
    /// First grid position s_A (m).
    pub s_start: f64,
    /// Last grid position s_B (m).
    pub s_end: f64,
    /// k_pair at the grid points (N/m), at least two.
    pub values: Vec<f64>,
}

impl PairStiffnessTable {
    /// Tabulates `k(s)` at `points` equally spaced positions over [s_start, s_end].
    pub fn tabulate(s_start: f64, s_end: f64, points: usize, k: impl Fn(f64) -> f64) -> Self {
        let n = points.max(2);
        let values = (0..n)
            .map(|i| k(s_start + (s_end - s_start) * i as f64 / (n - 1) as f64))
            .collect();
        Self {
            s_start,
            s_end,
            values,
        }
    }

    /// Linear interpolation at s, clamped to the table's range.
    pub fn at(&self, s: f64) -> f64 {
        let n = self.values.len();
        let t = ((s - self.s_start) / (self.s_end - self.s_start) * (n - 1) as f64)
            .clamp(0.0, (n - 1) as f64);
        let i = (t.floor() as usize).min(n - 2);
        let f = t - i as f64;
        self.values[i] * (1.0 - f) + self.values[i + 1] * f
    }

    /// Smallest tabulated value.
    pub fn min(&self) -> f64 {
        self.values.iter().copied().fold(f64::INFINITY, f64::min)
    }
}

/// One pair in contact at some pinion angle.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct PairContact {
    /// Pinion tooth index n (tooth number − 1).
    pub tooth: usize,
    /// Contact position s on the line of action (m from F).
    pub s: f64,
    /// Pair stiffness k_pair(s) of that tooth (N/m).
    pub k: f64,
}

/// The mesh stiffness of a pinion whose teeth each carry their own pair-stiffness curve
/// (paper eq. (4), docs/model.md §2.5).
#[derive(Debug, Clone)]
pub struct MeshStiffness {
    pub mesh: MeshGeometry,
    /// k_pair curve of each pinion tooth; teeth in the same crack state share one table.
    pub pairs: Vec<Arc<PairStiffnessTable>>,
}

impl MeshStiffness {
    /// The pairs in contact at pinion angle φ (rad), with their stiffnesses (at most two).
    pub fn contacts(&self, phi: f64) -> ([PairContact; 2], usize) {
        let c = self.mesh.contacts(phi);
        let mut out = [PairContact {
            tooth: 0,
            s: 0.0,
            k: 0.0,
        }; 2];
        for (slot, &(tooth, s)) in out.iter_mut().zip(c.as_slice()) {
            *slot = PairContact {
                tooth,
                s,
                k: self.pairs[tooth].at(s),
            };
        }
        (out, c.len())
    }

    /// Total mesh stiffness K_T(φ) = Σ k_pair(s_n) over the pairs in contact (paper eq. (4)).
    pub fn total(&self, phi: f64) -> f64 {
        let (c, n) = self.contacts(phi);
        c[..n].iter().map(|p| p.k).sum()
    }
}

// ------------------------------------------------------------------------------------------------
// Potential-energy model
// ------------------------------------------------------------------------------------------------

/// Grid points of a pair-stiffness table when the experiment does not say (docs/model.md §2.5: 801).
pub const DEFAULT_GRID_POINTS: usize = 801;

/// Largest accepted number of grid points of one table.
pub const MAX_GRID_POINTS: usize = 10_000_000;

/// Shear correction factor of a rectangular section (docs/model.md §2.1).
const SHEAR_FACTOR: f64 = 1.2;

/// Gauss–Legendre order per integration interval.
const GL_ORDER: usize = 8;

/// Uniform integration intervals per profile segment (fillet — circular or trochoid —, radial
/// line, involute), before the kink nodes are added. Gives ≲ 1e-12 relative error (see the
/// convergence test).
const INTERVALS: [usize; 3] = [16, 8, 64];

/// Tolerance (rad) within which a load parameter just outside the involute is clamped onto it.
const ALPHA_TOLERANCE: f64 = 1e-9;

/// Sainsot, Velex & Duverger (2004) fit coefficients (A, B, C, D, E, F) of L*, M*, P*, Q*
/// (docs/model.md §2.4).
const SAINSOT: [[f64; 6]; 4] = [
    [-5.574e-5, -1.9986e-3, -2.3015e-4, 4.7702e-3, 0.0271, 6.8045],
    [60.111e-5, 28.100e-3, -83.431e-4, -9.9256e-3, 0.1624, 0.9086],
    [-50.952e-5, 185.50e-3, 0.0538e-4, 53.300e-3, 0.2895, 0.9236],
    [
        -6.2042e-5, 9.0889e-3, -4.0964e-4, 7.8297e-3, -0.1472, 0.6904,
    ],
];

/// Range of the foundation ratio h_fi = r_f / r_int over which Sainsot et al. fitted their
/// coefficients (docs/model.md §2.4).
pub const SAINSOT_H_FI_RANGE: std::ops::RangeInclusive<f64> = 1.4..=7.0;

/// Range of the root half angle θ_f (rad) of the Sainsot fit (docs/model.md §2.4).
pub const SAINSOT_THETA_F_RANGE: std::ops::RangeInclusive<f64> = 0.01..=0.12;

/// Why a stiffness cannot be computed. Messages are user-facing.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum StiffnessError {
    /// The gear pair's geometry is invalid.
    #[error(transparent)]
    Geometry(#[from] GeometryError),
    /// The crack cannot be modelled (names the crack length, CLP and bound).
    #[error(transparent)]
    Crack(#[from] CrackError),
    /// A material or size parameter is unusable.
    #[error("stiffness model: {0}")]
    Parameters(String),
    /// A query outside the model's domain (load position, contact position, grid size, state).
    #[error("{0}")]
    OutOfRange(String),
}

/// Which gear of the pair.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum Gear {
    /// The driving pinion (gear 1), the one that may be cracked.
    Pinion,
    /// The driven gear (gear 2).
    Gear,
}

/// The four compliances of one tooth for one load position (m/N), docs/model.md §2.1, §2.4.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Compliances {
    /// 1/k_b.
    pub bending: f64,
    /// 1/k_s.
    pub shear: f64,
    /// 1/k_a.
    pub axial: f64,
    /// 1/k_f (fillet foundation).
    pub foundation: f64,
}

impl Compliances {
    /// 1/k_b + 1/k_s + 1/k_a + 1/k_f.
    pub fn total(&self) -> f64 {
        self.bending + self.shear + self.axial + self.foundation
    }

    /// Single-tooth stiffness 1/(1/k_b + 1/k_s + 1/k_a + 1/k_f), no Hertz (docs/model.md §2.8).
    pub fn stiffness(&self) -> f64 {
        1.0 / self.total()
    }
}

/// Compliances of a tooth pair at one contact position (m/N), paper eq. (3).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct PairCompliances {
    /// 1/k_h.
    pub hertz: f64,
    /// The pinion tooth (its own crack state).
    pub pinion: Compliances,
    /// The gear tooth (healthy).
    pub gear: Compliances,
}

impl PairCompliances {
    /// 1/k_pair = 1/k_h + Σ tooth compliances (paper eq. (3), docs/model.md §2.5).
    pub fn total(&self) -> f64 {
        self.hertz + self.pinion.total() + self.gear.total()
    }

    /// k_pair (N/m), paper eq. (3).
    pub fn stiffness(&self) -> f64 {
        1.0 / self.total()
    }
}

/// Elastic moduli used by the compliance terms (docs/model.md §2.1, §2.6).
///
/// Plane stress (default): all moduli from E. Plane strain changes exactly three terms: bending
/// (1/k_b), axial (1/k_a) and fillet foundation (1/k_f) use E' = E/(1 − ν²). The shear term keeps
/// G = E/(2(1 + ν)), because the in-plane shear modulus is the same in plane stress and plane
/// strain; Hertz k_h = πEL/(4(1 − ν²)) is already a plane-strain formula and is unchanged.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ElasticConstants {
    /// Modulus of the bending and axial terms (Pa).
    pub beam_modulus: f64,
    /// Shear modulus G of the shear term (Pa).
    pub shear_modulus: f64,
    /// Modulus of the fillet-foundation term (Pa).
    pub foundation_modulus: f64,
}

impl ElasticConstants {
    /// Moduli for an idealisation (docs/model.md §2.6).
    pub fn new(e: f64, nu: f64, elasticity: Elasticity) -> Self {
        let e_prime = match elasticity {
            Elasticity::PlaneStress => e,
            Elasticity::PlaneStrain => e / (1.0 - nu * nu),
        };
        Self {
            beam_modulus: e_prime,
            shear_modulus: e / (2.0 * (1.0 + nu)),
            foundation_modulus: e_prime,
        }
    }
}

/// Hertzian contact stiffness k_h = π E L / (4 (1 − ν²)) (docs/model.md §2.3).
pub fn hertz_stiffness(e: f64, nu: f64, face_width: f64) -> f64 {
    std::f64::consts::PI * e * face_width / (4.0 * (1.0 - nu * nu))
}

/// The Sainsot fillet-foundation coefficients of one gear (docs/model.md §2.4).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct FoundationCoefficients {
    pub l: f64,
    pub m: f64,
    pub p: f64,
    pub q: f64,
    /// h_fi = r_f / r_int.
    pub h_fi: f64,
    /// Root half angle θ_f (rad), from `ToothGeometry::root_half_angle`.
    pub theta_f: f64,
    /// S_f = 2 r_f θ_f (m).
    pub root_arc: f64,
    /// Root radius r_f (m).
    pub root_radius: f64,
    /// True inside the fit's validity ranges 1.4 ≤ h_fi ≤ 7, 0.01 ≤ θ_f ≤ 0.12 rad.
    pub in_fit_range: bool,
}

impl FoundationCoefficients {
    /// X*(h_fi, θ_f) = A/θ_f² + B h_fi² + C h_fi/θ_f + D/θ_f + E h_fi + F (docs/model.md §2.4).
    pub fn new(tooth: &ToothGeometry) -> Self {
        let h_fi = tooth.root_radius / tooth.bore_radius;
        let th = tooth.root_half_angle;
        let x = |c: &[f64; 6]| {
            c[0] / (th * th)
                + c[1] * h_fi * h_fi
                + c[2] * h_fi / th
                + c[3] / th
                + c[4] * h_fi
                + c[5]
        };
        Self {
            l: x(&SAINSOT[0]),
            m: x(&SAINSOT[1]),
            p: x(&SAINSOT[2]),
            q: x(&SAINSOT[3]),
            h_fi,
            theta_f: th,
            root_arc: 2.0 * tooth.root_radius * th,
            root_radius: tooth.root_radius,
            in_fit_range: SAINSOT_H_FI_RANGE.contains(&h_fi) && SAINSOT_THETA_F_RANGE.contains(&th),
        }
    }

    /// 1/k_f = (cos²α1/(E L)) {L* (u_f/S_f)² + M* (u_f/S_f) + P* (1 + Q* tan²α1)} with u_f the
    /// distance from the root circle to where the force line crosses the centre line,
    /// u_f = y_c − h_c tan α1 − r_f (docs/model.md §2.4).
    pub fn compliance(&self, alpha1: f64, contact: [f64; 2], modulus: f64, face_width: f64) -> f64 {
        let (s, c) = alpha1.sin_cos();
        let tan = s / c;
        let u_f = contact[1] - contact[0] * tan - self.root_radius;
        let x = u_f / self.root_arc;
        c * c / (modulus * face_width)
            * (self.l * x * x + self.m * x + self.p * (1.0 + self.q * tan * tan))
    }
}

/// What does not change between crack states of one tooth.
#[derive(Debug)]
struct ToothBase {
    geometry: ToothGeometry,
    /// Root to tip; the involute is the last.
    segments: Vec<ProfileSegment>,
    /// Clamp height y_root; moments are taken about it.
    y_ref: f64,
    face_width: f64,
    elastic: ElasticConstants,
    foundation: FoundationCoefficients,
    gl_x: Vec<f64>,
    gl_w: Vec<f64>,
    name: &'static str,
}

impl ToothBase {
    fn new(
        geometry: ToothGeometry,
        face_width: f64,
        elastic: ElasticConstants,
        name: &'static str,
    ) -> Result<Self, StiffnessError> {
        let profile = geometry.profile()?;
        let y_ref = profile.root_y();
        let (gl_x, gl_w) = gauss_legendre(GL_ORDER);
        let foundation = FoundationCoefficients::new(&geometry);
        for (what, v) in [
            ("L*", foundation.l),
            ("M*", foundation.m),
            ("P*", foundation.p),
            ("Q*", foundation.q),
            ("root clamp height", y_ref),
        ] {
            if !v.is_finite() {
                return Err(StiffnessError::Parameters(format!(
                    "{name}: the {what} is not finite ({v}); check the gear data"
                )));
            }
        }
        Ok(Self {
            geometry,
            segments: profile.segments,
            y_ref,
            face_width,
            elastic,
            foundation,
            gl_x,
            gl_w,
            name,
        })
    }

    /// The involute segment (the last of the profile).
    fn involute(&self) -> &ProfileSegment {
        &self.segments[self.segments.len() - 1]
    }

    /// Gauss–Legendre sum of the four moment integrands over [a, b] of segment `seg`:
    /// ∫ (1, y', y'²)/t³ dy and ∫ 1/t dy, with dy = y'(u) du (docs/model.md §2.1). Also returns the
    /// smallest thickness met and its height.
    fn moments(
        &self,
        section: &EffectiveSection,
        seg: &ProfileSegment,
        a: f64,
        b: f64,
    ) -> ([f64; 4], (f64, f64)) {
        let half = 0.5 * (b - a);
        let mid = 0.5 * (a + b);
        let mut acc = [0.0; 4];
        let mut t_min = (f64::INFINITY, 0.0);
        for (&x, &w) in self.gl_x.iter().zip(&self.gl_w) {
            let u = mid + half * x;
            let [h, y] = seg.point(u);
            let dy = seg.derivative(u)[1] * w * half;
            let t = section.thickness(h, y);
            if t.is_nan() || t <= t_min.0 {
                t_min = (t, y);
            }
            let inv_t = 1.0 / t;
            let inv_t3 = inv_t * inv_t * inv_t;
            let yl = y - self.y_ref;
            acc[0] += inv_t3 * dy;
            acc[1] += yl * inv_t3 * dy;
            acc[2] += yl * yl * inv_t3 * dy;
            acc[3] += inv_t * dy;
        }
        (acc, t_min)
    }
}

/// Cumulative moment integrals of one tooth in one crack state, at the nodes of the involute
/// segment (everything below the involute is folded into the first node).
#[derive(Debug)]
struct SectionTable {
    section: EffectiveSection,
    /// Involute parameters of the nodes, increasing, first = −α2 (base circle), last = a_tip.
    nodes: Vec<f64>,
    /// ∫ from the root clamp to the node of (1, y', y'²)/t³ dy and 1/t dy.
    cumulative: Vec<[f64; 4]>,
}

impl SectionTable {
    /// Accumulates the moments along the profile (docs/model.md §2.1 numerics). On a non-positive or
    /// non-finite section returns (smallest thickness, its height).
    fn build(
        base: &ToothBase,
        section: EffectiveSection,
        intervals: [usize; 3],
    ) -> Result<Self, (f64, f64)> {
        let mut acc = [0.0; 4];
        let mut t_min = (f64::INFINITY, 0.0);
        let mut nodes = Vec::new();
        let mut cumulative = Vec::new();
        let last = base.segments.len() - 1;
        for (k, seg) in base.segments.iter().enumerate() {
            let (u0, u1) = seg.range();
            let n = match seg {
                ProfileSegment::Fillet { .. } | ProfileSegment::Trochoid { .. } => intervals[0],
                ProfileSegment::Radial { .. } => intervals[1],
                ProfileSegment::Involute { .. } => intervals[2],
            }
            .max(1);
            let mut brk: Vec<f64> = (0..=n)
                .map(|i| u0 + (u1 - u0) * i as f64 / n as f64)
                .collect();
            brk.extend(section.kinks(seg));
            brk.sort_by(f64::total_cmp);
            if u1 < u0 {
                brk.reverse();
            }
            let tol = 1e-13 * (u1 - u0).abs();
            brk.dedup_by(|a, b| (*a - *b).abs() <= tol);
            // keep the exact end point after de-duplication
            if let Some(last) = brk.last_mut() {
                *last = u1;
            }
            for w in brk.windows(2) {
                if k == last {
                    nodes.push(w[0]);
                    cumulative.push(acc);
                }
                let (m, t) = base.moments(&section, seg, w[0], w[1]);
                for (a, v) in acc.iter_mut().zip(m) {
                    *a += v;
                }
                if t.0.is_nan() || t.0 <= t_min.0 {
                    t_min = t;
                }
            }
        }
        nodes.push(base.segments[last].range().1);
        cumulative.push(acc);
        if t_min.0.is_nan() || t_min.0 <= 0.0 || !acc.iter().all(|v| v.is_finite()) {
            return Err(t_min);
        }
        Ok(Self {
            section,
            nodes,
            cumulative,
        })
    }

    /// Moments from the root clamp (or from the start of the involute when `from_base`) to
    /// involute parameter a, which must lie in [a_start, a_tip].
    fn moments_to(&self, base: &ToothBase, a: f64, from_base: bool) -> [f64; 4] {
        let n = self.nodes.len();
        let i = self
            .nodes
            .partition_point(|&u| u <= a)
            .saturating_sub(1)
            .min(n - 2);
        let mut m = self.cumulative[i];
        let (p, _) = base.moments(&self.section, base.involute(), self.nodes[i], a);
        for (v, d) in m.iter_mut().zip(p) {
            *v += d;
        }
        if from_base {
            for (v, d) in m.iter_mut().zip(self.cumulative[0]) {
                *v -= d;
            }
        }
        m
    }
}

/// One tooth in one crack state, ready to give compliances at any load position.
#[derive(Debug, Clone)]
pub struct ToothStiffness {
    base: Arc<ToothBase>,
    table: Arc<SectionTable>,
    crack: Option<CrackPath>,
}

impl ToothStiffness {
    /// The crack of this tooth (`None` when healthy).
    pub fn crack_path(&self) -> Option<&CrackPath> {
        self.crack.as_ref()
    }

    /// The effective-section model of this tooth (docs/model.md §3.2).
    pub fn section(&self) -> EffectiveSection {
        self.table.section
    }

    /// The tooth geometry.
    pub fn geometry(&self) -> &ToothGeometry {
        &self.base.geometry
    }

    fn check_alpha1(&self, alpha1: f64) -> Result<f64, StiffnessError> {
        let g = &self.base.geometry;
        let (lo, hi) = (g.involute_start_param, g.tip_param);
        if !(alpha1.is_finite() && alpha1 >= lo - ALPHA_TOLERANCE && alpha1 <= hi + ALPHA_TOLERANCE)
        {
            return Err(StiffnessError::OutOfRange(format!(
                "{}: load parameter α1 = {alpha1} rad is outside the involute [a_start, a_tip] = [{lo:.6}, {hi:.6}] rad",
                self.base.name
            )));
        }
        Ok(alpha1.clamp(lo, hi))
    }

    /// Bending, shear, axial and foundation compliances for the load at involute parameter α1
    /// (= the angle between the force and the normal to the centre line, docs/model.md §1.1), docs/model.md §2.1, §2.4.
    pub fn compliances(&self, alpha1: f64) -> Result<Compliances, StiffnessError> {
        let a = self.check_alpha1(alpha1)?;
        Ok(self.compliances_in_range(a, false))
    }

    /// Single-tooth stiffness at α1 (no Hertz), docs/model.md §2.8.
    pub fn stiffness(&self, alpha1: f64) -> Result<f64, StiffnessError> {
        Ok(self.compliances(alpha1)?.stiffness())
    }

    /// Spec §2.1: 1/k_b = ∫ [cos α1 (y_c − y) − h_c sin α1]²/(E I) dy, 1/k_s = ∫ 1.2 cos²α1/(G A) dy,
    /// 1/k_a = ∫ sin²α1/(E A) dy from the clamp (or the base circle) to the contact; plus docs/model.md §2.4.
    fn compliances_in_range(&self, a: f64, from_base: bool) -> Compliances {
        let b = &*self.base;
        let [h_c, y_c] = b.involute().point(a);
        let [j0, j1, j2, ja] = self.table.moments_to(b, a, from_base);
        let (s, c) = a.sin_cos();
        let d = c * (y_c - b.y_ref) - h_c * s;
        let jb = d * d * j0 - 2.0 * d * c * j1 + c * c * j2;
        let l = b.face_width;
        let el = &b.elastic;
        Compliances {
            bending: 12.0 * jb / (el.beam_modulus * l),
            shear: SHEAR_FACTOR * c * c * ja / (el.shear_modulus * l),
            axial: s * s * ja / (el.beam_modulus * l),
            foundation: b
                .foundation
                .compliance(a, [h_c, y_c], el.foundation_modulus, l),
        }
    }
}

/// A tooth pair: the pinion tooth in its crack state and a healthy gear tooth (paper eq. (3)).
#[derive(Debug, Clone)]
pub struct PairStiffness {
    mesh: Arc<MeshGeometry>,
    pinion: ToothStiffness,
    gear: ToothStiffness,
    hertz: f64,
}

impl PairStiffness {
    /// The pinion tooth.
    pub fn pinion(&self) -> &ToothStiffness {
        &self.pinion
    }

    /// The gear tooth.
    pub fn gear(&self) -> &ToothStiffness {
        &self.gear
    }

    fn check_s(&self, s: f64) -> Result<f64, StiffnessError> {
        let (lo, hi) = (self.mesh.s_a, self.mesh.s_b);
        let tol = 1e-9 * (hi - lo);
        if !(s.is_finite() && s >= lo - tol && s <= hi + tol) {
            return Err(StiffnessError::OutOfRange(format!(
                "contact position s = {} mm is outside the contact segment [s_A, s_B] = [{:.4}, {:.4}] mm",
                s * 1e3,
                lo * 1e3,
                hi * 1e3
            )));
        }
        Ok(s.clamp(lo, hi))
    }

    fn compliances_in_range(&self, s: f64) -> PairCompliances {
        let clamp = |t: &ToothStiffness, a: f64| {
            let g = &t.base.geometry;
            a.clamp(g.involute_start_param, g.tip_param)
        };
        let ap = clamp(&self.pinion, self.mesh.pinion_alpha1(s));
        let ag = clamp(&self.gear, self.mesh.gear_alpha1(s));
        PairCompliances {
            hertz: 1.0 / self.hertz,
            pinion: self.pinion.compliances_in_range(ap, false),
            gear: self.gear.compliances_in_range(ag, false),
        }
    }

    /// All compliances of the pair at contact position s (m from F), docs/model.md §1.4, §2.5.
    pub fn compliances(&self, s: f64) -> Result<PairCompliances, StiffnessError> {
        Ok(self.compliances_in_range(self.check_s(s)?))
    }

    /// k_pair(s) = 1/(1/k_h + Σ_{p,g} (1/k_b + 1/k_s + 1/k_a + 1/k_f)) (paper eq. (3), docs/model.md §2.5).
    pub fn at(&self, s: f64) -> Result<f64, StiffnessError> {
        Ok(self.compliances(s)?.stiffness())
    }

    /// k_pair tabulated at `points` equally spaced positions over [s_A, s_B] (docs/model.md §2.5).
    pub fn table(&self, points: usize) -> Result<PairStiffnessTable, StiffnessError> {
        check_points(points)?;
        Ok(self.table_with(points, &self.hertz_and_gear(points)))
    }

    /// 1/k_h + gear-tooth compliance at the grid points of a `points` table; it does not depend on
    /// the pinion's crack state, so a cache computes it once per grid.
    fn hertz_and_gear(&self, points: usize) -> Vec<f64> {
        let (sa, sb) = (self.mesh.s_a, self.mesh.s_b);
        let g = &self.gear.base.geometry;
        (0..points)
            .map(|i| {
                let s = sa + (sb - sa) * i as f64 / (points - 1) as f64;
                let a = self
                    .mesh
                    .gear_alpha1(s)
                    .clamp(g.involute_start_param, g.tip_param);
                1.0 / self.hertz + self.gear.compliances_in_range(a, false).total()
            })
            .collect()
    }

    /// The table from the Hertz + gear compliances at its grid points (paper eq. (3)).
    fn table_with(&self, points: usize, hertz_and_gear: &[f64]) -> PairStiffnessTable {
        let (sa, sb) = (self.mesh.s_a, self.mesh.s_b);
        let g = &self.pinion.base.geometry;
        PairStiffnessTable::tabulate(sa, sb, points, |s| {
            // `tabulate` evaluates exactly at s_A + (s_B − s_A) i/(n − 1): recover i.
            let i = (((s - sa) / (sb - sa)) * (points - 1) as f64).round() as usize;
            let a = self
                .mesh
                .pinion_alpha1(s)
                .clamp(g.involute_start_param, g.tip_param);
            let pinion = self.pinion.compliances_in_range(a, false).total();
            1.0 / (hertz_and_gear[i.min(points - 1)] + pinion)
        })
    }
}

fn check_points(points: usize) -> Result<(), StiffnessError> {
    if !(2..=MAX_GRID_POINTS).contains(&points) {
        return Err(StiffnessError::OutOfRange(format!(
            "a stiffness table needs between 2 and {MAX_GRID_POINTS} grid points (got {points})"
        )));
    }
    Ok(())
}

/// Everything a cached table depends on.
#[derive(Debug, Clone, PartialEq)]
struct ModelKey {
    pair: PairParams,
    crack: CrackPathParams,
    crack_model: CrackModel,
    orientation: CrackOrientation,
    uncut: UncutSections,
    elasticity: Elasticity,
    root_angle: RootAngle,
}

/// Pair-stiffness tables already built, keyed by crack length and grid size, to be shared by all
/// cases of an experiment. A cache follows one model: used with a model of different parameters
/// it empties itself first.
#[derive(Debug, Clone, Default)]
pub struct PairTableCache {
    owner: Option<ModelKey>,
    tables: HashMap<(i64, usize), Arc<PairStiffnessTable>>,
    /// 1/k_h + healthy gear compliance per grid size.
    hertz_and_gear: HashMap<usize, Arc<Vec<f64>>>,
}

impl PairTableCache {
    /// An empty cache.
    pub fn new() -> Self {
        Self::default()
    }

    /// Number of tables held.
    pub fn len(&self) -> usize {
        self.tables.len()
    }

    /// True when no table is held.
    pub fn is_empty(&self) -> bool {
        self.tables.is_empty()
    }

    /// Drops every table.
    pub fn clear(&mut self) {
        self.tables.clear();
        self.hertz_and_gear.clear();
        self.owner = None;
    }
}

/// Where one gear leaves the fit range of the Sainsot fillet-foundation coefficients
/// (docs/model.md §2.4); outside it the coefficients are extrapolated.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct FoundationRange {
    /// h_fi = r_f / r_int.
    pub h_fi: f64,
    /// θ_f (rad).
    pub theta_f: f64,
    /// h_fi within [`SAINSOT_H_FI_RANGE`].
    pub h_fi_in_range: bool,
    /// θ_f within [`SAINSOT_THETA_F_RANGE`].
    pub theta_f_in_range: bool,
}

impl FoundationRange {
    fn of(tooth: &ToothGeometry) -> Self {
        let f = FoundationCoefficients::new(tooth);
        Self {
            h_fi: f.h_fi,
            theta_f: f.theta_f,
            h_fi_in_range: SAINSOT_H_FI_RANGE.contains(&f.h_fi),
            theta_f_in_range: SAINSOT_THETA_F_RANGE.contains(&f.theta_f),
        }
    }
}

/// The validity of a pair's models as data, for callers to turn into flags: the Sainsot fit
/// range of both gears (docs/model.md §2.4) and the contact ratio against [1, 2), the range of one
/// or two pairs in contact (docs/model.md §1.3). A mesh outside [1, 2) is refused by
/// [`MeshGeometry::new`], so for a built mesh that flag is always clear.
#[derive(Debug, Clone, PartialEq)]
pub struct PairValidity {
    pub pinion: FoundationRange,
    pub gear: FoundationRange,
    /// Contact ratio ε = (s_B − s_A)/p_b.
    pub contact_ratio: f64,
    /// True when the pinion's or the gear's rack-cut fillet undercuts its involute.
    pub undercut: [bool; 2],
}

impl PairValidity {
    /// The validity of `mesh` (no stiffness needs to be computed).
    pub fn of(mesh: &MeshGeometry) -> Self {
        Self {
            pinion: FoundationRange::of(&mesh.pinion),
            gear: FoundationRange::of(&mesh.gear),
            contact_ratio: mesh.contact_ratio(),
            undercut: [mesh.pinion.undercut, mesh.gear.undercut],
        }
    }

    /// True when the contact ratio lies in [1, 2).
    pub fn contact_ratio_in_range(&self) -> bool {
        (1.0..2.0).contains(&self.contact_ratio)
    }

    /// One sentence per raised flag, with the values and the valid range; empty when clean.
    pub fn warnings(&self) -> Vec<String> {
        let mut out = self.foundation_warnings();
        out.extend(self.contact_warnings());
        out
    }

    /// The flags of the Sainsot fit range (relevant where stiffness is computed).
    pub fn foundation_warnings(&self) -> Vec<String> {
        let mut out = Vec::new();
        for (name, f) in [("pinion", &self.pinion), ("gear", &self.gear)] {
            if !f.h_fi_in_range {
                out.push(format!(
                    "{name}: foundation ratio h_fi = r_f/r_int = {:.3} lies outside the fit range {}–{} of the Sainsot coefficients (docs/model.md §2.4); \
                     the fillet-foundation stiffness is extrapolated",
                    f.h_fi,
                    SAINSOT_H_FI_RANGE.start(),
                    SAINSOT_H_FI_RANGE.end()
                ));
            }
            if !f.theta_f_in_range {
                out.push(format!(
                    "{name}: root half angle θ_f = {:.4} rad lies outside the fit range {}–{} rad of the Sainsot coefficients (docs/model.md §2.4); \
                     the fillet-foundation stiffness is extrapolated",
                    f.theta_f,
                    SAINSOT_THETA_F_RANGE.start(),
                    SAINSOT_THETA_F_RANGE.end()
                ));
            }
        }
        out
    }

    /// The flag of the contact ratio.
    pub fn contact_warnings(&self) -> Vec<String> {
        let mut out = Vec::new();
        if !self.contact_ratio_in_range() {
            out.push(format!(
                "contact ratio {:.4} lies outside [1, 2), the range of one or two pairs in contact (docs/model.md §1.3)",
                self.contact_ratio
            ));
        }
        out
    }
}

/// Validity flags of a crack for the beam model (docs/model.md P12).
#[derive(Debug, Clone, PartialEq)]
pub struct CrackValidity {
    /// Requested crack length (m).
    pub crack_length: f64,
    /// CLP (%).
    pub clp: f64,
    /// The length exceeded the geometric path and was clipped (docs/model.md §3.1).
    pub clipped: bool,
    /// The tip lies inside the root circle (rim); from CLP ≈ 26.4 % (docs/model.md P12).
    pub tip_below_root_circle: bool,
    /// The tip lies below the height of the beam clamp y_root (CLP ≳ 33 %).
    pub tip_below_clamp: bool,
    /// The crack has passed the centre line (segment 2, CLP > ≈ 50 %), docs/model.md P12.
    pub on_second_segment: bool,
    /// The error the stiffness functions return for this crack, if they refuse it.
    pub refused: Option<String>,
}

impl CrackValidity {
    /// True when none of the flags is raised (the beam model is in its comfort zone).
    pub fn is_clean(&self) -> bool {
        !(self.clipped
            || self.tip_below_root_circle
            || self.on_second_segment
            || self.refused.is_some())
    }
}

/// Crack lengths (m) at which the flags of [`CrackValidity`] switch, for the model's pinion.
#[derive(Debug, Clone, PartialEq)]
pub struct CrackThresholds {
    /// Total crack path length PL that CLP refers to (m).
    pub path_length: f64,
    /// Geometric path 2 q_v (m); longer cracks are clipped.
    pub geometric_length: f64,
    /// The tip first reaches the root circle (docs/model.md P12).
    pub root_circle: Option<f64>,
    /// The tip reaches the clamp height y_root.
    pub clamp: Option<f64>,
    /// The tip reaches the centre line, q_v (m).
    pub second_segment: f64,
    /// Largest crack model A accepts, q_v + h_tip/cos θ (m), if shorter than the path.
    pub model_a_limit: Option<f64>,
}

/// The single-tooth stiffness ratio curve (paper Fig. 11, docs/model.md §2.8).
#[derive(Debug, Clone, PartialEq)]
pub struct StiffnessRatioCurve {
    /// AR definition used.
    pub angle_ratio: AngleRatio,
    /// Crack length of the pinion tooth (m).
    pub crack_length: f64,
    /// AR_i, equally spaced from 0 (start of the involute) to 1 (tip).
    pub ar: Vec<f64>,
    /// Load parameter α1 of each position (rad).
    pub alpha1: Vec<f64>,
    /// Single-tooth stiffness K_i (N/m), no Hertz.
    pub stiffness: Vec<f64>,
    /// SR_i = K_i / K_0 of this crack state (each curve starts at 1).
    pub sr_own: Vec<f64>,
    /// SR_i = K_i / K_0,healthy (the healthy tooth's K at the start of the involute).
    pub sr_healthy: Vec<f64>,
    /// K_0,healthy (N/m).
    pub healthy_reference: f64,
}

/// The potential-energy stiffness model of one gear pair, built once per experiment.
#[derive(Debug, Clone)]
pub struct StiffnessModel {
    key: ModelKey,
    mesh: Arc<MeshGeometry>,
    pinion: Arc<ToothBase>,
    gear: Arc<ToothBase>,
    healthy_pinion: Arc<SectionTable>,
    healthy_gear: Arc<SectionTable>,
    hertz: f64,
    options: ModelOptions,
}

impl StiffnessModel {
    /// Validates the parameters and prepares both healthy teeth.
    pub fn new(
        pair: &PairParams,
        crack: &CrackPathParams,
        opts: &ModelOptions,
    ) -> Result<Self, StiffnessError> {
        let e = pair.youngs_modulus;
        let nu = pair.poisson_ratio;
        let l = pair.face_width;
        if !(e.is_finite() && e > 0.0) {
            return Err(StiffnessError::Parameters(format!(
                "Young's modulus must be finite and positive (got {e} Pa)"
            )));
        }
        if !(nu.is_finite() && nu > -1.0 && nu < 0.5) {
            return Err(StiffnessError::Parameters(format!(
                "Poisson's ratio must be in (−1, 0.5) (got {nu})"
            )));
        }
        if !(l.is_finite() && l > 0.0) {
            return Err(StiffnessError::Parameters(format!(
                "the face width must be finite and positive (got {l} m)"
            )));
        }
        for (what, v) in [
            ("module", pair.module),
            ("pressure angle", pair.pressure_angle),
            ("addendum coefficient", pair.addendum_coefficient),
            ("clearance coefficient", pair.clearance_coefficient),
            ("pinion fillet radius", pair.pinion.fillet_radius),
            ("gear fillet radius", pair.gear.fillet_radius),
            ("pinion backup ratio", pair.pinion.backup_ratio),
            ("gear backup ratio", pair.gear.backup_ratio),
            ("pinion bore radius", pair.pinion.bore_radius.unwrap_or(0.0)),
            ("gear bore radius", pair.gear.bore_radius.unwrap_or(0.0)),
        ] {
            if !v.is_finite() {
                return Err(StiffnessError::Parameters(format!(
                    "the {what} must be finite (got {v})"
                )));
            }
        }
        if !(pair.pressure_angle > 0.0 && pair.pressure_angle < std::f64::consts::FRAC_PI_2) {
            return Err(StiffnessError::Parameters(format!(
                "the pressure angle must be in (0°, 90°) (got {:.4}°)",
                pair.pressure_angle.to_degrees()
            )));
        }
        crack::check_path_params(crack)?;
        let mesh = MeshGeometry::new(pair, opts.root_angle)?;
        let elastic = ElasticConstants::new(e, nu, opts.elasticity);
        let pinion = Arc::new(ToothBase::new(mesh.pinion.clone(), l, elastic, "pinion")?);
        let gear = Arc::new(ToothBase::new(mesh.gear.clone(), l, elastic, "gear")?);
        let healthy = |b: &ToothBase| {
            SectionTable::build(b, EffectiveSection::Healthy, INTERVALS).map_err(|(t, y)| {
                StiffnessError::Parameters(format!(
                    "{}: the healthy tooth has a section of thickness {t} m at y = {y} m",
                    b.name
                ))
            })
        };
        let healthy_pinion = Arc::new(healthy(&pinion)?);
        let healthy_gear = Arc::new(healthy(&gear)?);
        Ok(Self {
            key: ModelKey {
                pair: pair.clone(),
                crack: crack.clone(),
                crack_model: opts.crack_model,
                orientation: opts.crack_orientation,
                uncut: opts.uncut_sections,
                elasticity: opts.elasticity,
                root_angle: opts.root_angle,
            },
            mesh: Arc::new(mesh),
            pinion,
            gear,
            healthy_pinion,
            healthy_gear,
            hertz: hertz_stiffness(e, nu, l),
            options: opts.clone(),
        })
    }

    /// The pair's line of action and teeth.
    pub fn mesh(&self) -> &MeshGeometry {
        &self.mesh
    }

    /// The options the model was built with.
    pub fn options(&self) -> &ModelOptions {
        &self.options
    }

    /// Hertzian contact stiffness k_h (N/m), docs/model.md §2.3.
    pub fn hertz(&self) -> f64 {
        self.hertz
    }

    /// Moduli of the compliance terms (docs/model.md §2.6).
    pub fn elastic(&self) -> ElasticConstants {
        self.pinion.elastic
    }

    /// The validity of the pair's models as data (docs/model.md §1.3, §2.4).
    pub fn validity(&self) -> PairValidity {
        PairValidity::of(&self.mesh)
    }

    /// Sainsot coefficients of one gear (docs/model.md §2.4).
    pub fn foundation(&self, which: Gear) -> FoundationCoefficients {
        self.base(which).foundation
    }

    fn base(&self, which: Gear) -> &Arc<ToothBase> {
        match which {
            Gear::Pinion => &self.pinion,
            Gear::Gear => &self.gear,
        }
    }

    /// The crack of length `crack_length` (m) on a tooth of `which` (docs/model.md §3.1).
    pub fn crack_path_of(
        &self,
        which: Gear,
        crack_length: f64,
    ) -> Result<CrackPath, StiffnessError> {
        Ok(CrackPath::new(
            &self.base(which).geometry,
            &self.key.crack,
            self.key.orientation,
            crack_length,
        )?)
    }

    /// The pinion crack of length `crack_length` (m), for drawing (paper Fig. 7), docs/model.md §3.1.
    pub fn crack_path(&self, crack_length: f64) -> Result<CrackPath, StiffnessError> {
        self.crack_path_of(Gear::Pinion, crack_length)
    }

    /// One tooth of `which` with a crack of length `crack_length` (m; 0 = healthy), docs/model.md §3.
    pub fn tooth(&self, which: Gear, crack_length: f64) -> Result<ToothStiffness, StiffnessError> {
        let base = self.base(which).clone();
        let path = self.crack_path_of(which, crack_length)?;
        let healthy = match which {
            Gear::Pinion => &self.healthy_pinion,
            Gear::Gear => &self.healthy_gear,
        };
        if path.is_healthy() {
            return Ok(ToothStiffness {
                base,
                table: healthy.clone(),
                crack: None,
            });
        }
        if !base.geometry.crack_start_on_profile {
            return Err(StiffnessError::OutOfRange(format!(
                "{}: no point of the root fillet lies at the polar angle α2 = {:.4}° where the crack path of docs/model.md §3.1 starts                  ({} teeth, the fillet stays closer to the centre line); this tooth can only be modelled healthy",
                base.name,
                base.geometry.alpha2.to_degrees(),
                base.geometry.teeth
            )));
        }
        let section =
            EffectiveSection::new(&path, &base.geometry, self.key.crack_model, self.key.uncut)?;
        let table = SectionTable::build(&base, section, INTERVALS).map_err(|(t, y)| {
            CrackError::NonPositiveThickness {
                length: path.length,
                clp: path.clp,
                thickness: t,
                y,
            }
        })?;
        Ok(ToothStiffness {
            base,
            table: Arc::new(table),
            crack: Some(path),
        })
    }

    /// Compliances (m/N) of a tooth of `which` with crack `crack_length` loaded at α1 (docs/model.md §2.1–2.4).
    pub fn tooth_compliances(
        &self,
        which: Gear,
        crack_length: f64,
        alpha1: f64,
    ) -> Result<Compliances, StiffnessError> {
        self.tooth(which, crack_length)?.compliances(alpha1)
    }

    /// Single-tooth pinion stiffness (no Hertz) at α1 (docs/model.md §2.8).
    pub fn single_tooth_stiffness(
        &self,
        crack_length: f64,
        alpha1: f64,
    ) -> Result<f64, StiffnessError> {
        self.tooth(Gear::Pinion, crack_length)?.stiffness(alpha1)
    }

    /// The pair of a pinion tooth with crack `crack_length` and a healthy gear tooth (paper eq. (3)).
    pub fn pair(&self, crack_length: f64) -> Result<PairStiffness, StiffnessError> {
        Ok(PairStiffness {
            mesh: self.mesh.clone(),
            pinion: self.tooth(Gear::Pinion, crack_length)?,
            gear: self.tooth(Gear::Gear, 0.0)?,
            hertz: self.hertz,
        })
    }

    /// k_pair at contact position s (m from F), paper eq. (3).
    pub fn pair_stiffness(&self, crack_length: f64, s: f64) -> Result<f64, StiffnessError> {
        self.pair(crack_length)?.at(s)
    }

    /// k_pair of one crack state on `points` grid points over [s_A, s_B] (docs/model.md §2.5).
    pub fn pair_table(
        &self,
        crack_length: f64,
        points: usize,
    ) -> Result<PairStiffnessTable, StiffnessError> {
        check_points(points)?;
        self.pair(crack_length)?.table(points)
    }

    /// As [`Self::pair_table`], through the cache: each distinct crack state is built once.
    pub fn pair_table_cached(
        &self,
        crack_length: f64,
        points: usize,
        cache: &mut PairTableCache,
    ) -> Result<Arc<PairStiffnessTable>, StiffnessError> {
        check_points(points)?;
        if cache.owner.as_ref() != Some(&self.key) {
            cache.clear();
            cache.owner = Some(self.key.clone());
        }
        let path = self.crack_path(crack_length)?;
        // Key: the modelled (clipped) length, to the picometre.
        let key = ((path.effective_length * 1e12).round() as i64, points);
        if let Some(t) = cache.tables.get(&key) {
            return Ok(t.clone());
        }
        let pair = self.pair(crack_length)?;
        let hg = cache
            .hertz_and_gear
            .entry(points)
            .or_insert_with(|| Arc::new(pair.hertz_and_gear(points)))
            .clone();
        let table = Arc::new(pair.table_with(points, &hg));
        cache.tables.insert(key, table.clone());
        Ok(table)
    }

    /// The mesh stiffness of a whole crack state: every pinion tooth its own pair table, identical
    /// states sharing one table (paper eq. (4), docs/model.md §2.5, §3.4).
    pub fn mesh_stiffness(
        &self,
        state: &CrackState,
        points: usize,
        cache: &mut PairTableCache,
    ) -> Result<MeshStiffness, StiffnessError> {
        let z = self.mesh.pinion.teeth as usize;
        if state.lengths.len() != z {
            return Err(StiffnessError::OutOfRange(format!(
                "the crack state lists {} teeth but the pinion has {z}",
                state.lengths.len()
            )));
        }
        let pairs = state
            .lengths
            .iter()
            .enumerate()
            .map(|(n, &q)| {
                self.pair_table_cached(q, points, cache)
                    .map_err(|e| match e {
                        StiffnessError::Crack(CrackError::Length { .. }) => {
                            StiffnessError::OutOfRange(format!("pinion tooth #{}: {e}", n + 1))
                        }
                        e => e,
                    })
            })
            .collect::<Result<Vec<_>, _>>()?;
        Ok(MeshStiffness {
            mesh: (*self.mesh).clone(),
            pairs,
        })
    }

    /// Thresholds of the validity flags for the pinion (docs/model.md P12).
    pub fn crack_thresholds(&self) -> Result<CrackThresholds, StiffnessError> {
        let tooth = &self.pinion.geometry;
        let params = &self.key.crack;
        let full = CrackPath::full(tooth, params, self.key.orientation)?;
        let q_v = full.first_segment_length;
        let (sin_t, cos_t) = params.angle.sin_cos();
        let clamp = match self.key.orientation {
            CrackOrientation::Downward if sin_t > 0.0 => {
                let q = (full.start[1] - self.pinion.y_ref) / sin_t;
                (q <= q_v).then_some(q)
            }
            _ => None,
        };
        let h_tip = tooth.involute_point(tooth.tip_param)[0];
        let limit = q_v + h_tip / cos_t;
        Ok(CrackThresholds {
            path_length: params.path_length,
            geometric_length: full.geometric_length,
            root_circle: crack::root_circle_crossing_length(tooth, params, self.key.orientation)?,
            clamp,
            second_segment: q_v,
            model_a_limit: (limit < full.geometric_length).then_some(limit),
        })
    }

    /// Validity flags of a pinion crack (docs/model.md P12). Errors only for a length that is not a finite
    /// number ≥ 0; a crack the model refuses is reported in `refused`.
    pub fn crack_validity(&self, crack_length: f64) -> Result<CrackValidity, StiffnessError> {
        let path = self.crack_path(crack_length)?;
        let refused = match self.tooth(Gear::Pinion, crack_length) {
            Ok(_) => None,
            Err(e) => Some(e.to_string()),
        };
        Ok(CrackValidity {
            crack_length: path.length,
            clp: path.clp,
            clipped: path.is_clipped(),
            tip_below_root_circle: !path.is_healthy()
                && path.tip_radius() < self.pinion.geometry.root_radius,
            tip_below_clamp: !path.is_healthy() && path.tip[1] < self.pinion.y_ref,
            on_second_segment: path.on_second_segment(),
            refused,
        })
    }

    /// The pinion's single-tooth stiffness at `positions` equally spaced angle ratios from the
    /// start of the involute (AR = 0) to the tip (AR = 1), paper Fig. 11, docs/model.md §2.8:
    /// roll AR = (ε − ε_0)/(ε_tip − ε_0) with ε = α1 + α2, or polar AR = (θ − θ_0)/(θ_tip − θ_0),
    /// θ = ε − atan ε; ε_0 = 0 when the involute starts on the base circle.
    pub fn stiffness_ratio_curve(
        &self,
        crack_length: f64,
        positions: usize,
        ar: AngleRatio,
    ) -> Result<StiffnessRatioCurve, StiffnessError> {
        if !(2..=MAX_GRID_POINTS).contains(&positions) {
            return Err(StiffnessError::OutOfRange(format!(
                "a stiffness-ratio curve needs between 2 and {MAX_GRID_POINTS} positions (got {positions})"
            )));
        }
        let g = &self.pinion.geometry;
        let eps_start = g.involute_start_param + g.alpha2;
        let eps_tip = g.tip_param + g.alpha2;
        let ars: Vec<f64> = (0..positions)
            .map(|i| i as f64 / (positions - 1) as f64)
            .collect();
        let alpha1: Vec<f64> = ars
            .iter()
            .map(|&r| angle_ratio_to_roll(r, eps_start, eps_tip, ar) - g.alpha2)
            .collect();
        let tooth = self.tooth(Gear::Pinion, crack_length)?;
        let healthy = self.tooth(Gear::Pinion, 0.0)?;
        let stiffness = alpha1
            .iter()
            .map(|&a| tooth.stiffness(a))
            .collect::<Result<Vec<_>, _>>()?;
        let healthy_reference = healthy.stiffness(alpha1[0])?;
        let k0 = stiffness[0];
        Ok(StiffnessRatioCurve {
            angle_ratio: ar,
            crack_length,
            sr_own: stiffness.iter().map(|k| k / k0).collect(),
            sr_healthy: stiffness.iter().map(|k| k / healthy_reference).collect(),
            ar: ars,
            alpha1,
            stiffness,
            healthy_reference,
        })
    }
}

/// Roll angle ε of the involute point at angle ratio `r` (docs/model.md §2.8), the ratio running
/// from the start of the involute ε_start (0 at the base circle) to the tip.
fn angle_ratio_to_roll(r: f64, eps_start: f64, eps_tip: f64, ar: AngleRatio) -> f64 {
    match ar {
        AngleRatio::Roll => eps_start + r * (eps_tip - eps_start),
        AngleRatio::Polar => {
            // θ(ε) = ε − atan ε is increasing (θ' = ε²/(1+ε²)); solve
            // θ(ε) = θ(ε_start) + r (θ(ε_tip) − θ(ε_start)).
            let theta = |e: f64| e - e.atan();
            let target = theta(eps_start) + r * (theta(eps_tip) - theta(eps_start));
            let (mut lo, mut hi) = (eps_start, eps_tip);
            for _ in 0..200 {
                let m = 0.5 * (lo + hi);
                if m == lo || m == hi {
                    break;
                }
                if m - m.atan() < target {
                    lo = m;
                } else {
                    hi = m;
                }
            }
            0.5 * (lo + hi)
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::geometry::tests::paper_pair;
    use crate::params::RootFillet;

    const PL: f64 = 3.8e-3;

    fn options() -> ModelOptions {
        crate::experiment::paper().model
    }

    fn crack_params() -> CrackPathParams {
        let c = crate::experiment::paper().crack_path;
        assert_eq!(c.path_length, PL);
        c
    }

    fn model_with(opts: &ModelOptions) -> StiffnessModel {
        StiffnessModel::new(&paper_pair(), &crack_params(), opts).unwrap()
    }

    fn model() -> StiffnessModel {
        model_with(&options())
    }

    fn q(clp: f64) -> f64 {
        clp / 100.0 * PL
    }

    fn rel(a: f64, b: f64) -> f64 {
        (a - b).abs() / b.abs()
    }

    #[track_caller]
    fn assert_rel(what: &str, got: f64, want: f64, tol: f64) {
        assert!(
            rel(got, want) <= tol,
            "{what}: got {got:.6e}, want {want:.6e} (rel {:.2e} > {tol:.1e})",
            rel(got, want)
        );
    }

    /// Composite Gauss–Legendre of `f` over [a, b], independent of the model's grid.
    fn integrate(f: impl Fn(f64) -> f64, a: f64, b: f64) -> f64 {
        let (x, w) = gauss_legendre(12);
        let n = 200;
        let dh = (b - a) / n as f64;
        (0..n)
            .map(|i| {
                let lo = a + dh * i as f64;
                x.iter()
                    .zip(&w)
                    .map(|(xi, wi)| wi * f(lo + 0.5 * dh * (xi + 1.0)))
                    .sum::<f64>()
                    * 0.5
                    * dh
            })
            .sum()
    }

    /// Spec §2.2 closed forms (beam from the base circle), with the crack-side half-thickness
    /// ratio `e(S)` (e = S for a healthy tooth; the Wu et al. model-A forms of docs/model.md §3.2 otherwise).
    fn closed_forms(
        t: &ToothGeometry,
        a1: f64,
        e: impl Fn(f64) -> f64,
        breaks: &[f64],
    ) -> [f64; 3] {
        let (e_mod, nu, l) = (2e11, 0.3, 20e-3);
        let a2 = t.alpha2;
        let (s1, c1) = a1.sin_cos();
        let sf = |al: f64| al.sin() + (a2 - al) * al.cos();
        // t/R_b = S + e(S): 1/k_b uses 12/(t/R_b)³, the healthy case 12/(2S)³ = 3/(2S³).
        let kb = |al: f64| {
            let st = sf(al) + e(sf(al));
            12.0 * (1.0 + c1 * ((a2 - al) * al.sin() - al.cos())).powi(2) * (a2 - al) * al.cos()
                / (e_mod * l * st.powi(3))
        };
        let ks = |al: f64| {
            let st = sf(al) + e(sf(al));
            2.4 * (1.0 + nu) * (a2 - al) * al.cos() * c1 * c1 / (e_mod * l * st)
        };
        let ka = |al: f64| {
            let st = sf(al) + e(sf(al));
            (a2 - al) * al.cos() * s1 * s1 / (e_mod * l * st)
        };
        let mut pts = vec![-a1];
        pts.extend(breaks.iter().copied().filter(|&b| b > -a1 && b < a2));
        pts.push(a2);
        let sum = |f: &dyn Fn(f64) -> f64| pts.windows(2).map(|w| integrate(f, w[0], w[1])).sum();
        [sum(&kb), sum(&ks), sum(&ka)]
    }

    #[test]
    fn involute_only_integrals_match_the_closed_forms_of_spec_2_2() {
        let m = model();
        let tooth = m.tooth(Gear::Pinion, 0.0).unwrap();
        for a1 in [0.078, 0.284, 0.489] {
            let got = tooth.compliances_in_range(a1, true);
            let want = closed_forms(&m.mesh().pinion, a1, |s| s, &[]);
            for (what, g, w) in [
                ("bending", got.bending, want[0]),
                ("shear", got.shear, want[1]),
                ("axial", got.axial, want[2]),
            ] {
                assert_rel(&format!("{what} at α1 = {a1}"), g, w, 1e-6);
            }
        }
    }

    #[test]
    fn cracked_involute_integrals_match_the_model_a_closed_forms_of_spec_3_2() {
        // Wu et al. 2008 Case 1 / Case 2 with h_q as the crack parameter; both cases occur:
        // CLP 25 % (h_q = 0.885 mm) is inside the flank up to α_g, CLP 40 % is below h_tip.
        let m = model();
        let g = &m.mesh().pinion;
        for clp in [25.0, 40.0] {
            let tooth = m.tooth(Gear::Pinion, q(clp)).unwrap();
            let hq = tooth.crack_path().unwrap().tip[0] / g.base_radius;
            // α_g: S(α_g) = h_q/R_b on the upper involute (S decreasing in −α there)
            let sf = |al: f64| al.sin() + (g.alpha2 - al) * al.cos();
            let breaks: Vec<f64> = (0..20000)
                .map(|i| -0.6 + 0.7 * i as f64 / 20000.0)
                .collect::<Vec<_>>()
                .windows(2)
                .filter(|w| (sf(w[0]) - hq) * (sf(w[1]) - hq) < 0.0)
                .map(|w| {
                    let (mut lo, mut hi) = (w[0], w[1]);
                    for _ in 0..100 {
                        let mid = 0.5 * (lo + hi);
                        if (sf(lo) - hq) * (sf(mid) - hq) <= 0.0 {
                            hi = mid
                        } else {
                            lo = mid
                        }
                    }
                    lo
                })
                .collect();
            for a1 in [0.078, 0.284, 0.489] {
                let got = tooth.compliances_in_range(a1, true);
                let want = closed_forms(g, a1, |s| s.min(hq), &breaks);
                for (what, gv, w) in [
                    ("bending", got.bending, want[0]),
                    ("shear", got.shear, want[1]),
                    ("axial", got.axial, want[2]),
                ] {
                    assert_rel(&format!("CLP {clp}: {what} at α1 = {a1}"), gv, w, 1e-6);
                }
            }
        }
    }

    #[test]
    fn grid_is_converged() {
        for opts in [
            options(),
            ModelOptions {
                crack_model: CrackModel::Oblique,
                ..options()
            },
        ] {
            let m = model_with(&opts);
            for clp in [0.0, 17.37, 45.0, 60.0] {
                let tooth = m.tooth(Gear::Pinion, q(clp)).unwrap();
                let fine =
                    SectionTable::build(&tooth.base, tooth.section(), [64, 32, 512]).unwrap();
                let fine = ToothStiffness {
                    table: Arc::new(fine),
                    ..tooth.clone()
                };
                for i in 0..=20 {
                    let a = -m.mesh().pinion.alpha2
                        + (m.mesh().pinion.tip_param + m.mesh().pinion.alpha2) * i as f64 / 20.0;
                    let (c, f) = (tooth.compliances(a).unwrap(), fine.compliances(a).unwrap());
                    for (g, w) in [
                        (c.bending, f.bending),
                        (c.shear, f.shear),
                        (c.axial, f.axial),
                    ] {
                        if w > 0.0 {
                            assert_rel(
                                &format!("{:?} CLP {clp} a {a}", opts.crack_model),
                                g,
                                w,
                                1e-10,
                            );
                        }
                    }
                }
            }
        }
    }

    #[test]
    fn hertz_stiffness_is_spec_2_3() {
        assert_rel("k_h", model().hertz(), 3.4523e9, 2e-5);
    }

    #[test]
    fn sainsot_coefficients_match_spec_2_4() {
        let m = model();
        let p = m.foundation(Gear::Pinion);
        let g = m.foundation(Gear::Gear);
        for (what, got, want) in [
            ("pinion L*", p.l, 6.9038),
            ("pinion M*", p.m, 1.3336),
            ("pinion P*", p.p, 3.8835),
            ("pinion Q*", p.q, 0.39882),
            ("gear L*", g.l, 6.8979),
            ("gear M*", g.m, 1.1408),
            ("gear P*", g.p, 3.0064),
            ("gear Q*", g.q, 0.48907),
        ] {
            assert_rel(what, got, want, 5e-5);
        }
        assert!(p.in_fit_range && g.in_fit_range);
        assert_rel("pinion h_fi", p.h_fi, 2.9412, 2e-5);
        assert_rel("gear h_fi", g.h_fi, 2.1739, 2e-5);
    }

    #[test]
    fn force_line_crosses_the_centre_line_at_rb_over_cos_alpha1() {
        // u_f = y_c − h_c tan α1 − r_f = R_b / cos α1 − r_f (docs/model.md §2.4)
        let g = model().mesh().pinion.clone();
        for a in [0.0, 0.078, 0.3, 0.489] {
            let [h, y] = g.involute_point(a);
            assert_rel("u_f", y - h * a.tan(), g.base_radius / a.cos(), 1e-13);
        }
    }

    #[test]
    fn healthy_pair_matches_spec_2_7() {
        let m = model();
        let pair = m.pair(0.0).unwrap();
        let mesh = m.mesh();
        let rows = [
            (mesh.s_a, 1.633e8, [3.19e10, 3.59e9, 1.81e12, 8.65e8]),
            (8.489e-3, 2.375e8, [5.88e9, 1.94e9, 7.14e10, 7.13e8]),
            (mesh.s_b, 1.615e8, [7.41e8, 1.01e9, 1.12e10, 4.30e8]),
        ];
        for (s, k, parts) in rows {
            let c = pair.compliances(s).unwrap();
            assert_rel(&format!("k_pair at {s}"), c.stiffness(), k, 5e-4);
            let p = c.pinion;
            for (what, got, want) in [
                ("k_b", 1.0 / p.bending, parts[0]),
                ("k_s", 1.0 / p.shear, parts[1]),
                ("k_a", 1.0 / p.axial, parts[2]),
                ("k_f", 1.0 / p.foundation, parts[3]),
            ] {
                assert_rel(&format!("pinion {what} at s = {s}"), got, want, 6e-3);
            }
        }
    }

    /// Continuous TVMS statistics of one cracked pinion tooth among healthy ones:
    /// (minimum, maximum, mean of the healthy mesh, largest relative drop), docs/model.md §2.7, §3.2, N2.
    fn tvms_stats(m: &StiffnessModel, crack_length: f64) -> (f64, f64, f64, f64) {
        let mesh = m.mesh();
        let (sa, sb, pb) = (mesh.s_a, mesh.s_b, mesh.base_pitch);
        let c = m.pair(crack_length).unwrap();
        let h = m.pair(0.0).unwrap();
        let n = 4000;
        let grid = |lo: f64, hi: f64| (0..=n).map(move |i| lo + (hi - lo) * i as f64 / n as f64);
        // single-contact zone [s_B − p_b, s_A + p_b], closed
        let kmin = grid(sb - pb, sa + pb)
            .map(|s| c.at(s).unwrap())
            .fold(f64::INFINITY, f64::min);
        let kmax = grid(sa, sb - pb)
            .map(|s| c.at(s).unwrap() + h.at(s + pb).unwrap())
            .fold(0.0, f64::max);
        let ds = (sb - sa) / n as f64;
        let mean = grid(sa, sb)
            .enumerate()
            .map(|(i, s)| h.at(s).unwrap() * if i == 0 || i == n { 0.5 } else { 1.0 })
            .sum::<f64>()
            * ds
            / pb;
        let drop = grid(sa, sb)
            .map(|s| {
                let other = if s + pb < sb {
                    h.at(s + pb).unwrap()
                } else if s - pb >= sa {
                    h.at(s - pb).unwrap()
                } else {
                    0.0
                };
                let kh = h.at(s).unwrap();
                (kh - c.at(s).unwrap()) / (kh + other)
            })
            .fold(0.0, f64::max);
        (kmin, kmax, mean, drop)
    }

    #[test]
    fn healthy_tvms_matches_spec_2_7() {
        let m = model();
        let (kmin, kmax, mean, drop) = tvms_stats(&m, 0.0);
        assert_rel("TVMS min", kmin, 2.330e8, 2e-3);
        assert_rel("TVMS max", kmax, 4.131e8, 2e-3);
        assert_rel("TVMS mean", mean, 3.443e8, 2e-3);
        assert_eq!(drop, 0.0);
        // The assembled mesh stiffness sampled at 10 000 points per revolution agrees (N2).
        let mut cache = PairTableCache::new();
        let ms = m
            .mesh_stiffness(&CrackState::healthy(25), DEFAULT_GRID_POINTS, &mut cache)
            .unwrap();
        let n = 10_000;
        let k: Vec<f64> = (0..n)
            .map(|i| ms.total(2.0 * std::f64::consts::PI * (i as f64 + 0.37) / n as f64))
            .collect();
        let smin = k.iter().copied().fold(f64::INFINITY, f64::min);
        let smax = k.iter().copied().fold(0.0, f64::max);
        let smean = k.iter().sum::<f64>() / n as f64;
        assert!(
            smin >= kmin * (1.0 - 1e-6) && smin <= kmin * 1.002,
            "{smin} vs {kmin}"
        );
        assert!(
            smax <= kmax * (1.0 + 1e-6) && smax >= kmax * 0.998,
            "{smax} vs {kmax}"
        );
        assert_rel("sampled mean", smean, mean, 2e-3);
    }

    #[test]
    fn model_a_matches_the_clp_table_of_spec_3_2() {
        let m = model();
        let rows = [
            (0.0, 2.375e8, 2.330e8, 0.0),
            (5.0, 2.340e8, 2.288e8, 1.8),
            (10.0, 2.303e8, 2.242e8, 3.8),
            (15.0, 2.261e8, 2.188e8, 6.2),
            (20.0, 2.213e8, 2.125e8, 8.8),
            (25.0, 2.156e8, 2.053e8, 12.0),
            (30.0, 2.089e8, 1.968e8, 15.6),
            (35.0, 2.010e8, 1.870e8, 19.8),
            (40.0, 1.917e8, 1.755e8, 24.7),
            (45.0, 1.805e8, 1.621e8, 30.5),
        ];
        for (clp, kp, kmin_want, drop_want) in rows {
            let k = m.pair_stiffness(q(clp), m.mesh().s_p).unwrap();
            assert_rel(&format!("k_pair(s_P) at CLP {clp}"), k, kp, 1e-3);
            let (kmin, _, _, drop) = tvms_stats(&m, q(clp));
            assert_rel(&format!("TVMS min at CLP {clp}"), kmin, kmin_want, 1e-3);
            assert!(
                (drop * 100.0 - drop_want).abs() < 0.06,
                "max drop at CLP {clp}: {:.3} % vs {drop_want} %",
                drop * 100.0
            );
        }
    }

    #[test]
    fn model_variants_match_the_spec_notes() {
        // Model B, docs/model.md §3.2: max TVMS drop 12.5 % at 25 %, 26.7 % at 45 %; N4: 29.4 % upward.
        let b = model_with(&ModelOptions {
            crack_model: CrackModel::Oblique,
            ..options()
        });
        for (clp, want) in [(25.0, 12.5), (45.0, 26.7)] {
            let d = tvms_stats(&b, q(clp)).3 * 100.0;
            assert!(
                (d - want).abs() < 0.06,
                "model B CLP {clp}: {d:.3} % vs {want} %"
            );
        }
        let bu = model_with(&ModelOptions {
            crack_model: CrackModel::Oblique,
            crack_orientation: CrackOrientation::Upward,
            ..options()
        });
        let d = tvms_stats(&bu, q(45.0)).3 * 100.0;
        assert!((d - 29.4).abs() < 0.06, "model B upward CLP 45: {d:.3} %");
        // N3: uncut sections healthy, CLP 5 %: 1.2 % (instead of 1.8 %); identical above ≈ 33 %.
        let v = model_with(&ModelOptions {
            uncut_sections: UncutSections::Healthy,
            ..options()
        });
        let d = tvms_stats(&v, q(5.0)).3 * 100.0;
        assert!((d - 1.2).abs() < 0.06, "uncut-healthy CLP 5: {d:.3} %");
        let a = model();
        for s in [a.mesh().s_a, a.mesh().s_p, a.mesh().s_b] {
            assert_rel(
                "uncut variant at 40 %",
                v.pair_stiffness(q(40.0), s).unwrap(),
                a.pair_stiffness(q(40.0), s).unwrap(),
                1e-12,
            );
        }
        // N4: orientation has no effect on model A.
        let au = model_with(&ModelOptions {
            crack_orientation: CrackOrientation::Upward,
            ..options()
        });
        for s in [a.mesh().s_a, a.mesh().s_p, a.mesh().s_b] {
            assert_rel(
                "upward model A",
                au.pair_stiffness(q(30.0), s).unwrap(),
                a.pair_stiffness(q(30.0), s).unwrap(),
                1e-12,
            );
        }
    }

    #[test]
    fn rack_cutter_root_angle_raises_the_mean_by_5_7_percent() {
        // docs/model.md N12 / §2.4 pitfall (ii)
        let rc = model_with(&ModelOptions {
            root_angle: RootAngle::RackCutter,
            ..options()
        });
        let theta = rc.foundation(Gear::Pinion).theta_f;
        assert!(theta > 0.103 && theta < 0.111, "{theta}");
        let ratio = tvms_stats(&rc, 0.0).2 / tvms_stats(&model(), 0.0).2;
        assert!((ratio - 1.057).abs() < 0.001, "{ratio}");
    }

    #[test]
    fn stiffness_never_rises_as_the_crack_grows() {
        let m = model();
        let mut prev: Option<PairStiffnessTable> = None;
        for i in 0..=65 {
            let t = m.pair_table(q(i as f64), 201).unwrap();
            if let Some(p) = &prev {
                for (j, (a, b)) in p.values.iter().zip(&t.values).enumerate() {
                    assert!(b <= a, "CLP {i} %, grid point {j}: {b} > {a}");
                }
            }
            prev = Some(t);
        }
    }

    #[test]
    fn stiffness_ratio_matches_spec_2_8() {
        let m = model();
        let h = m.stiffness_ratio_curve(0.0, 9, AngleRatio::Roll).unwrap();
        let k = [
            7.12e8, 7.15e8, 6.90e8, 6.41e8, 5.71e8, 4.85e8, 3.91e8, 2.97e8, 2.10e8,
        ];
        let sr = [
            1.000, 1.005, 0.970, 0.900, 0.802, 0.682, 0.549, 0.417, 0.295,
        ];
        let sr45 = [
            0.805, 0.815, 0.771, 0.682, 0.562, 0.426, 0.297, 0.191, 0.114,
        ];
        for i in 0..9 {
            assert_rel(&format!("K_{i}"), h.stiffness[i], k[i], 3e-3);
            assert!((h.sr_own[i] - sr[i]).abs() < 6e-4, "SR_{i} {}", h.sr_own[i]);
        }
        assert_eq!(h.sr_own, h.sr_healthy);
        assert!((h.alpha1[8] - m.mesh().pinion.tip_param).abs() < 1e-15);
        assert!((h.alpha1[0] + m.mesh().pinion.alpha2).abs() < 1e-15);
        let c = m
            .stiffness_ratio_curve(q(45.0), 9, AngleRatio::Roll)
            .unwrap();
        for (i, (got, want)) in c.sr_healthy.iter().zip(sr45).enumerate() {
            assert!((got - want).abs() < 6e-4, "SR45_{i} {got}");
        }
        assert_eq!(c.sr_own[0], 1.0);
        assert_eq!(c.healthy_reference, h.stiffness[0]);
        // The 6th-degree fit (done by the caller) reproduces the prototype curve's values (N8).
        let fit = crate::numerics::polyfit(&h.ar, &h.sr_own, 6).unwrap();
        let proto = [-0.7196, 2.0581, -1.8900, 1.1907, -1.5609, 0.2174, 0.9998];
        for i in 0..=100 {
            let x = i as f64 / 100.0;
            let d = crate::numerics::polyval(&fit, x) - crate::numerics::polyval(&proto, x);
            assert!(d.abs() < 2e-3, "fit at AR {x}: {d}");
        }
        // Polar AR: same end points, positions shifted towards the tip.
        let p = m.stiffness_ratio_curve(0.0, 9, AngleRatio::Polar).unwrap();
        assert!((p.alpha1[0] - h.alpha1[0]).abs() < 1e-15);
        assert!((p.alpha1[8] - h.alpha1[8]).abs() < 1e-12);
        for i in 1..8 {
            assert!(p.alpha1[i] > h.alpha1[i] && p.alpha1[i] > p.alpha1[i - 1]);
        }
    }

    #[test]
    fn plane_strain_changes_bending_axial_and_foundation_only() {
        let a = model();
        let b = model_with(&ModelOptions {
            elasticity: Elasticity::PlaneStrain,
            ..options()
        });
        let f = 1.0 - 0.3f64 * 0.3;
        for a1 in [0.1, 0.3] {
            let x = a.tooth_compliances(Gear::Pinion, q(20.0), a1).unwrap();
            let y = b.tooth_compliances(Gear::Pinion, q(20.0), a1).unwrap();
            assert_rel("bending", y.bending, x.bending * f, 1e-14);
            assert_rel("axial", y.axial, x.axial * f, 1e-14);
            assert_rel("foundation", y.foundation, x.foundation * f, 1e-14);
            assert_eq!(y.shear, x.shear);
        }
        assert_eq!(a.hertz(), b.hertz());
    }

    #[test]
    fn mesh_stiffness_shares_tables_and_uses_each_tooth_state() {
        let m = model();
        let mut cache = PairTableCache::new();
        // Table 7, case 3: teeth #1, #2, #3 at 9, 6, 3 %; plus a 30 % tooth.
        let mut state = CrackState::healthy(25);
        state.lengths[0] = q(9.0);
        state.lengths[1] = q(6.0);
        state.lengths[2] = q(3.0);
        state.lengths[10] = q(30.0);
        let ms = m.mesh_stiffness(&state, 401, &mut cache).unwrap();
        assert_eq!(cache.len(), 5);
        assert!(Arc::ptr_eq(&ms.pairs[3], &ms.pairs[24]));
        assert!(!Arc::ptr_eq(&ms.pairs[0], &ms.pairs[1]));
        let direct = m.pair_table(q(9.0), 401).unwrap();
        assert_eq!(*ms.pairs[0], direct);
        // a second state reuses the tables already built
        let mut s2 = CrackState::healthy(25);
        s2.lengths[5] = q(30.0);
        let ms2 = m.mesh_stiffness(&s2, 401, &mut cache).unwrap();
        assert_eq!(cache.len(), 5);
        assert!(Arc::ptr_eq(&ms2.pairs[5], &ms.pairs[10]));
        // the cracked tooth lowers K_T only while it is in contact
        let pitch = 2.0 * std::f64::consts::PI / 25.0;
        let healthy = m
            .mesh_stiffness(&CrackState::healthy(25), 401, &mut cache)
            .unwrap();
        let phi = 10.0 * pitch + 0.5 * pitch;
        assert!(ms.total(phi) < healthy.total(phi));
        let phi = 15.5 * pitch;
        assert_eq!(ms.total(phi), healthy.total(phi));
        // another model empties the cache first
        let b = model_with(&ModelOptions {
            crack_model: CrackModel::Oblique,
            ..options()
        });
        b.mesh_stiffness(&s2, 401, &mut cache).unwrap();
        assert_eq!(cache.len(), 2);
    }

    #[test]
    fn tables_agree_with_the_pointwise_pair_stiffness() {
        let m = model();
        let mut cache = PairTableCache::new();
        for (clp, n) in [(0.0, 2), (17.37, 801), (45.0, 97)] {
            let pair = m.pair(q(clp)).unwrap();
            let direct = pair.table(n).unwrap();
            let cached = m.pair_table_cached(q(clp), n, &mut cache).unwrap();
            let mesh = m.mesh();
            for (i, (&a, &b)) in direct.values.iter().zip(&cached.values).enumerate() {
                let s = mesh.s_a + (mesh.s_b - mesh.s_a) * i as f64 / (n - 1) as f64;
                assert_rel("table vs pointwise", a, pair.at(s).unwrap(), 1e-14);
                assert_eq!(a, b);
            }
            assert_eq!((direct.s_start, direct.s_end), (mesh.s_a, mesh.s_b));
        }
    }

    #[test]
    fn crack_validity_flags_follow_p12() {
        let m = model();
        let th = m.crack_thresholds().unwrap();
        let clp = |l: f64| l / PL * 100.0;
        assert!((clp(th.root_circle.unwrap()) - 26.4).abs() < 0.05);
        assert!((clp(th.second_segment) - 49.8).abs() < 0.1);
        assert!((clp(th.model_a_limit.unwrap()) - 70.0).abs() < 1.0);
        assert!((th.geometric_length - 3.7844e-3).abs() < 5e-8);
        let v = |c: f64| m.crack_validity(q(c)).unwrap();
        assert!(v(0.0).is_clean() && v(25.0).is_clean());
        assert!(v(27.0).tip_below_root_circle && !v(27.0).tip_below_clamp);
        assert!(v(45.0).tip_below_clamp);
        assert!(!v(49.0).on_second_segment && v(51.0).on_second_segment);
        assert!(v(65.0).refused.is_none());
        let r = v(75.0).refused.expect("model A refuses 75 %");
        assert!(r.contains("CLP 75.00 %") && r.contains("2.8500 mm"), "{r}");
        assert!(v(110.0).clipped);
        assert!(m.crack_validity(f64::NAN).is_err());
    }

    #[test]
    fn bad_inputs_are_errors_not_panics() {
        let m = model();
        let e = m.pair_table(q(75.0), 801).unwrap_err();
        assert!(matches!(
            e,
            StiffnessError::Crack(CrackError::ModelANonPositiveThickness { .. })
        ));
        assert!(e.to_string().contains("model A"), "{e}");
        let mut state = CrackState::healthy(25);
        state.lengths[4] = q(80.0);
        let mut cache = PairTableCache::new();
        assert!(m.mesh_stiffness(&state, 801, &mut cache).is_err());
        state.lengths[4] = f64::NAN;
        let e = m.mesh_stiffness(&state, 801, &mut cache).unwrap_err();
        assert!(e.to_string().contains("tooth #5"), "{e}");
        assert!(
            m.mesh_stiffness(&CrackState::healthy(24), 801, &mut cache)
                .is_err()
        );
        for p in [0, 1, MAX_GRID_POINTS + 1] {
            assert!(m.pair_table(0.0, p).is_err());
        }
        assert!(m.pair_stiffness(0.0, f64::NAN).is_err());
        assert!(m.pair_stiffness(0.0, 1e-3).is_err());
        assert!(m.pair_stiffness(-1e-3, 8e-3).is_err());
        assert!(m.single_tooth_stiffness(0.0, 0.6).is_err());
        assert!(m.single_tooth_stiffness(0.0, f64::INFINITY).is_err());
        assert!(m.stiffness_ratio_curve(0.0, 1, AngleRatio::Roll).is_err());
        let bad = |f: &dyn Fn(&mut PairParams)| {
            let mut p = paper_pair();
            f(&mut p);
            StiffnessModel::new(&p, &crack_params(), &options()).is_err()
        };
        assert!(bad(&|p| p.youngs_modulus = f64::NAN));
        assert!(bad(&|p| p.youngs_modulus = -1.0));
        assert!(bad(&|p| p.poisson_ratio = 0.5));
        assert!(bad(&|p| p.face_width = f64::INFINITY));
        assert!(bad(&|p| p.module = f64::NAN));
        assert!(bad(&|p| p.pressure_angle = f64::NAN));
        assert!(bad(&|p| p.pinion.fillet_radius = 3e-3));
        let mut c = crack_params();
        c.angle = f64::NAN;
        assert!(StiffnessModel::new(&paper_pair(), &c, &options()).is_err());
        // model B near the end of the geometric path: thin but positive, finite
        let b = model_with(&ModelOptions {
            crack_model: CrackModel::Oblique,
            ..options()
        });
        let k = b.pair_stiffness(q(90.0), b.mesh().s_p).unwrap();
        assert!(k.is_finite() && k > 0.0);
    }

    fn model_of(p: &PairParams) -> StiffnessModel {
        StiffnessModel::new(p, &crack_params(), &options()).unwrap()
    }

    fn pair_of(z1: u32, z2: u32) -> PairParams {
        let mut p = paper_pair();
        p.pinion.teeth = z1;
        p.gear.teeth = z2;
        p
    }

    #[test]
    fn mean_stiffness_is_smooth_in_z_across_the_former_limit() {
        // Up to Z = 34 the circular fillet ends on a radial flank below the base circle; from
        // Z = 35 it meets the involute (m = 2 mm, ρ_f = 0.4 mm). K_T mean must not jump there:
        // its steps in Z vary smoothly (second differences small against the steps), for the
        // gear's and for the pinion's tooth count.
        for pinion_varies in [false, true] {
            let means: Vec<f64> = (31..=38)
                .map(|z| {
                    let p = if pinion_varies {
                        pair_of(z, 45)
                    } else {
                        pair_of(25, z)
                    };
                    tvms_stats(&model_of(&p), 0.0).2
                })
                .collect();
            let steps: Vec<f64> = means.windows(2).map(|w| w[1] - w[0]).collect();
            for w in steps.windows(2) {
                assert!(w[0] > 0.0 && w[1] > 0.0, "{means:?}");
                assert!(
                    (w[1] - w[0]).abs() < 0.15 * w[0].abs(),
                    "pinion varies {pinion_varies}: steps {steps:?}"
                );
            }
        }
        let p34 = model_of(&pair_of(25, 34));
        let p35 = model_of(&pair_of(25, 35));
        assert_eq!(p34.mesh().gear.profile().unwrap().segments.len(), 3);
        assert_eq!(p35.mesh().gear.profile().unwrap().segments.len(), 2);
    }

    #[test]
    fn other_profiles_are_integrated_to_the_same_accuracy() {
        // the trochoid fillet, the fillet straight onto the involute (Z = 35, 80), undercut (Z 14)
        let mut cases: Vec<(PairParams, f64)> = Vec::new();
        for fillet in [RootFillet::Circular, RootFillet::RackGenerated] {
            let mut p = pair_of(35, 80);
            p.root_fillet = fillet;
            cases.push((p, 0.0));
        }
        let mut p = pair_of(25, 30);
        p.root_fillet = RootFillet::RackGenerated;
        cases.push((p.clone(), q(30.0)));
        p.pinion.teeth = 14;
        p.pinion.backup_ratio = 1.0;
        cases.push((p, q(20.0)));
        for (p, crack) in cases {
            let m = model_of(&p);
            for which in [Gear::Pinion, Gear::Gear] {
                let tooth = m
                    .tooth(which, if which == Gear::Pinion { crack } else { 0.0 })
                    .unwrap();
                let fine =
                    SectionTable::build(&tooth.base, tooth.section(), [64, 32, 512]).unwrap();
                let fine = ToothStiffness {
                    table: Arc::new(fine),
                    ..tooth.clone()
                };
                let g = tooth.geometry();
                for i in 0..=20 {
                    let a = g.involute_start_param
                        + (g.tip_param - g.involute_start_param) * i as f64 / 20.0;
                    let (c, f) = (tooth.compliances(a).unwrap(), fine.compliances(a).unwrap());
                    for (got, want) in [
                        (c.bending, f.bending),
                        (c.shear, f.shear),
                        (c.axial, f.axial),
                    ] {
                        if want > 0.0 {
                            assert_rel(
                                &format!("{:?} Z {} a {a}", p.root_fillet, g.teeth),
                                got,
                                want,
                                1e-9,
                            );
                        }
                    }
                }
            }
        }
    }

    #[test]
    fn validity_flags_name_the_foundation_ratio_out_of_the_fit() {
        assert!(model().validity().warnings().is_empty());
        let mut p = pair_of(19, 30);
        p.module = 3.2e-3;
        let v = model_of(&p).validity();
        assert!(!v.pinion.h_fi_in_range && v.gear.h_fi_in_range);
        assert_rel("h_fi", v.pinion.h_fi, 10.0, 1e-12);
        let w = v.warnings();
        assert_eq!(w.len(), 1, "{w:?}");
        assert!(
            w[0].starts_with("pinion: foundation ratio h_fi = r_f/r_int = 10.000")
                && w[0].contains("1.4–7"),
            "{w:?}"
        );
        assert!(v.contact_ratio_in_range());
    }

    #[test]
    fn cracks_follow_the_profile_or_are_refused() {
        // Z = 35: the fillet meets the involute; the crack starts on the fillet at polar angle α2
        let m = model_of(&pair_of(35, 40));
        let g = &m.mesh().pinion;
        let path = m.crack_path(q(20.0)).unwrap();
        let start_r = path.start[0].hypot(path.start[1]);
        assert!(start_r > g.root_radius && start_r < g.involute_start_radius());
        let healthy = m.pair_stiffness(0.0, m.mesh().s_p).unwrap();
        let cracked = m.pair_stiffness(q(20.0), m.mesh().s_p).unwrap();
        assert!(cracked < healthy);
        // Z = 200: the fillet never reaches α2, so the paper's crack path has no start on it
        let mut p = pair_of(200, 200);
        p.pinion.backup_ratio = 1.0;
        p.gear.backup_ratio = 1.0;
        let m = model_of(&p);
        assert!(m.pair_stiffness(0.0, m.mesh().s_p).is_ok());
        let e = m
            .pair_stiffness(q(10.0), m.mesh().s_p)
            .unwrap_err()
            .to_string();
        assert!(e.contains("can only be modelled healthy"), "{e}");
    }

    #[test]
    fn a_shifted_pair_is_modelled_on_its_working_line_of_action() {
        let mut p = paper_pair();
        p.pinion.profile_shift = 0.4;
        p.gear.profile_shift = -0.2;
        let m = model_of(&p);
        let mesh = m.mesh();
        assert!(mesh.working_pressure_angle > p.pressure_angle);
        // k_pair is finite and positive over the whole contact segment; the healthy TVMS
        // alternates between one and two pairs like the standard pair's
        let (kmin, kmax, mean, _) = tvms_stats(&m, 0.0);
        assert!(kmin > 0.0 && kmin < mean && mean < kmax);
        // a thicker pinion root (x1 > 0) stiffens the pinion tooth at the same load radius
        let standard = model();
        let radius = 25.5e-3;
        let alpha = |t: &ToothGeometry| ((radius / t.base_radius).powi(2) - 1.0).sqrt() - t.alpha2;
        let k_shift = m.single_tooth_stiffness(0.0, alpha(&mesh.pinion)).unwrap();
        let k_std = standard
            .single_tooth_stiffness(0.0, alpha(&standard.mesh().pinion))
            .unwrap();
        assert!(k_shift > 1.05 * k_std, "{k_shift} vs {k_std}");
    }
}
