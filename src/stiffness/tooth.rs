//! One tooth of the potential-energy model: the profile integrals of docs/model.md §2.1 accumulated
//! once per crack state, and the compliances at any load position.

use super::StiffnessError;
use super::compliance::{Compliances, ElasticConstants, FoundationCoefficients};
use crate::crack::{CrackPath, EffectiveSection};
use crate::geometry::{ProfileSegment, ToothGeometry};
use crate::numerics::gauss_legendre;
use std::sync::Arc;

/// Shear correction factor of a rectangular section (docs/model.md §2.1).
pub(super) const SHEAR_FACTOR: f64 = 1.2;

/// Gauss–Legendre order per integration interval.
pub(super) const GL_ORDER: usize = 8;

/// Uniform integration intervals per profile segment (fillet — circular or trochoid —, radial
/// line, involute), before the kink nodes are added. Gives ≲ 1e-12 relative error (see the
/// convergence test).
pub(super) const INTERVALS: [usize; 3] = [16, 8, 64];

/// Tolerance (rad) within which a load parameter just outside the involute is clamped onto it.
pub(super) const ALPHA_TOLERANCE: f64 = 1e-9;

/// What does not change between crack states of one tooth.
#[derive(Debug)]
pub(super) struct ToothBase {
    pub(super) geometry: ToothGeometry,
    /// Root to tip; the involute is the last.
    pub(super) segments: Vec<ProfileSegment>,
    /// Clamp height y_root; moments are taken about it.
    pub(super) y_ref: f64,
    pub(super) face_width: f64,
    pub(super) elastic: ElasticConstants,
    pub(super) foundation: FoundationCoefficients,
    pub(super) gl_x: Vec<f64>,
    pub(super) gl_w: Vec<f64>,
    pub(super) name: &'static str,
}

impl ToothBase {
    pub(super) fn new(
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
    pub(super) fn involute(&self) -> &ProfileSegment {
        &self.segments[self.segments.len() - 1]
    }

    /// Gauss–Legendre sum of the four moment integrands over [a, b] of segment `seg`:
    /// ∫ (1, y', y'²)/t³ dy and ∫ 1/t dy, with dy = y'(u) du (docs/model.md §2.1). Also returns the
    /// smallest thickness met and its height.
    pub(super) fn moments(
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
pub(super) struct SectionTable {
    pub(super) section: EffectiveSection,
    /// Involute parameters of the nodes, increasing, first = −α2 (base circle), last = a_tip.
    pub(super) nodes: Vec<f64>,
    /// ∫ from the root clamp to the node of (1, y', y'²)/t³ dy and 1/t dy.
    pub(super) cumulative: Vec<[f64; 4]>,
}

impl SectionTable {
    /// Accumulates the moments along the profile (docs/model.md §2.1 numerics). On a non-positive or
    /// non-finite section returns (smallest thickness, its height).
    pub(super) fn build(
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
    pub(super) fn moments_to(&self, base: &ToothBase, a: f64, from_base: bool) -> [f64; 4] {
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
    pub(super) base: Arc<ToothBase>,
    pub(super) table: Arc<SectionTable>,
    pub(super) crack: Option<CrackPath>,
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

    pub(super) fn check_alpha1(&self, alpha1: f64) -> Result<f64, StiffnessError> {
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
    pub(super) fn compliances_in_range(&self, a: f64, from_base: bool) -> Compliances {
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
