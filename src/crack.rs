//! Crack path geometry and the effective section of a cracked tooth (paper §3, docs/model.md §3.1–3.2).
//!
//! Tooth frame of `geometry`: `y` along the centre line towards the tip, `h` the distance from the
//! centre line, the loaded flank (where the crack starts) on the `+h` side. Lengths in m.
//!
//! The crack path (docs/model.md §3.1): from the top of the root fillet S = (h_t0, y_0) on the loaded flank,
//! straight at the crack angle θ to the normal of the centre line (segment 1), towards the centre
//! line; at the centre line it turns and runs, mirrored, towards the top of the fillet on the other
//! flank (segment 2). The crack length CL = CLP · PL (paper eq. (1), docs/model.md P21) is clipped to the
//! geometric path 2 q_v, q_v = h_t0 / cos θ.

use crate::geometry::{ProfileSegment, ToothGeometry};
use crate::numerics::bisect;
use crate::params::{CrackModel, CrackOrientation, CrackPathParams, UncutSections};

/// Why a crack cannot be modelled. Messages are meant for the user: they name the crack length
/// (mm), its CLP and the violated bound.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum CrackError {
    /// The crack-path parameters themselves are unusable.
    #[error("crack path parameters: {0}")]
    Parameters(String),
    /// The crack length is not a finite non-negative number.
    #[error("crack length {length:?} m is invalid: it must be a finite number ≥ 0")]
    Length {
        /// The offending value (m).
        length: f64,
    },
    /// Model A (parallel limiting line) would give a section of non-positive thickness.
    #[error(
        "crack length {:.4} mm (CLP {:.2} %): with the parallel limiting line (model A) the crack tip lies \
         {:.4} mm beyond the centre line, so the effective thickness t = h + h_q of the tooth tip section \
         (h_tip = {:.4} mm) is not positive; model A needs h_q > −h_tip, i.e. a crack length below {:.4} mm \
         (CLP {:.2} %); use the oblique limiting line (model B) or a finite-element model",
        .length * 1e3, .clp, -.h_q * 1e3, .h_tip * 1e3, .bound_length * 1e3, .bound_clp
    )]
    ModelANonPositiveThickness {
        /// Requested crack length CL (m).
        length: f64,
        /// CLP = CL/PL · 100 (%).
        clp: f64,
        /// Crack-tip distance from the centre line h_q (m, negative beyond it).
        h_q: f64,
        /// Half-thickness of the tooth at the tip circle (m).
        h_tip: f64,
        /// Largest crack length model A accepts (m).
        bound_length: f64,
        /// The same bound as a CLP (%).
        bound_clp: f64,
    },
    /// Some other section of the tooth would have a non-positive (or vanishing) effective thickness.
    #[error(
        "crack length {:.4} mm (CLP {:.2} %): the effective section thickness falls to {:.6} mm at \
         y = {:.4} mm; the beam model needs a positive thickness on every section",
        .length * 1e3, .clp, .thickness * 1e3, .y * 1e3
    )]
    NonPositiveThickness {
        /// Requested crack length CL (m).
        length: f64,
        /// CLP (%).
        clp: f64,
        /// The smallest thickness found (m).
        thickness: f64,
        /// Height of that section (m).
        y: f64,
    },
}

/// Checks the crack-path parameters: PL finite and positive, 0 ≤ θ < 90°.
pub fn check_path_params(params: &CrackPathParams) -> Result<(), CrackError> {
    if !(params.path_length.is_finite() && params.path_length > 0.0) {
        return Err(CrackError::Parameters(format!(
            "the crack path length PL must be finite and positive (got {} m)",
            params.path_length
        )));
    }
    if !(params.angle.is_finite()
        && params.angle >= 0.0
        && params.angle < std::f64::consts::FRAC_PI_2)
    {
        return Err(CrackError::Parameters(format!(
            "the crack angle to the normal of the centre line must be in [0°, 90°) (got {:.4}°); \
             choose the direction with the crack orientation option",
            params.angle.to_degrees()
        )));
    }
    Ok(())
}

/// The crack of one tooth as drawn (paper Fig. 6–7): start at the top of the fillet, the vertex on
/// the centre line when the crack has reached segment 2, and the tip (docs/model.md §3.1).
#[derive(Debug, Clone, PartialEq)]
pub struct CrackPath {
    /// Requested crack length CL (m).
    pub length: f64,
    /// CLP = CL / PL · 100 (%), paper eq. (1).
    pub clp: f64,
    /// Crack length actually modelled: CL clipped to the geometric path (m).
    pub effective_length: f64,
    /// Geometric path length 2 q_v = 2 h_t0 / cos θ (m); 3.7844 mm for the paper's pinion.
    pub geometric_length: f64,
    /// Length of segment 1, q_v = h_t0 / cos θ (m).
    pub first_segment_length: f64,
    /// Crack angle θ to the normal of the centre line (rad).
    pub angle: f64,
    /// Direction of segment 1.
    pub orientation: CrackOrientation,
    /// Start S = (h_t0, y_0) at the top of the root fillet, loaded flank (m).
    pub start: [f64; 2],
    /// The point on the centre line where the path turns, when the crack is on segment 2.
    pub vertex: Option<[f64; 2]>,
    /// Crack tip (h_q, y_q) (m).
    pub tip: [f64; 2],
}

impl CrackPath {
    /// The crack of length `length` (m) on `tooth` (docs/model.md §3.1): tip on segment 1
    /// (h_q = h_t0 − q cos θ, y_q = y_0 ∓ q sin θ) or on segment 2 (mirrored), q clipped to 2 q_v.
    pub fn new(
        tooth: &ToothGeometry,
        params: &CrackPathParams,
        orientation: CrackOrientation,
        length: f64,
    ) -> Result<Self, CrackError> {
        check_path_params(params)?;
        if !(length.is_finite() && length >= 0.0) {
            return Err(CrackError::Length { length });
        }
        let length = length.max(0.0); // −0 → +0
        let theta = params.angle;
        let (sin_t, cos_t) = theta.sin_cos();
        let start = tooth.crack_start();
        let q_v = start[0] / cos_t;
        let geometric_length = 2.0 * q_v;
        let q = length.min(geometric_length);
        // Vertical direction of segment 1: −1 down towards the root, +1 up towards the tip.
        let v = match orientation {
            CrackOrientation::Downward => -1.0,
            CrackOrientation::Upward => 1.0,
        };
        let (vertex, tip) = if q <= q_v {
            (None, [start[0] - q * cos_t, start[1] + v * q * sin_t])
        } else {
            let vx = [0.0, start[1] + v * q_v * sin_t];
            let r = q - q_v;
            (Some(vx), [-r * cos_t, vx[1] - v * r * sin_t])
        };
        Ok(Self {
            length,
            clp: length / params.path_length * 100.0,
            effective_length: q,
            geometric_length,
            first_segment_length: q_v,
            angle: theta,
            orientation,
            start,
            vertex,
            tip,
        })
    }

    /// The whole geometric path (CLP = 2 q_v / PL), e.g. the dashed line of paper Fig. 6.
    pub fn full(
        tooth: &ToothGeometry,
        params: &CrackPathParams,
        orientation: CrackOrientation,
    ) -> Result<Self, CrackError> {
        check_path_params(params)?;
        let q_v = tooth.fillet_top_half_thickness() / params.angle.cos();
        Self::new(tooth, params, orientation, 2.0 * q_v)
    }

    /// Polyline of the crack for drawing: start, (vertex), tip.
    pub fn points(&self) -> Vec<[f64; 2]> {
        let mut p = vec![self.start];
        p.extend(self.vertex);
        p.push(self.tip);
        p
    }

    /// True for a crack of zero length.
    pub fn is_healthy(&self) -> bool {
        self.effective_length == 0.0
    }

    /// True when the requested length exceeded the geometric path and was clipped.
    pub fn is_clipped(&self) -> bool {
        self.length > self.geometric_length
    }

    /// True when the tip has passed the centre line (segment 2; CLP > ≈ 50 % for the paper).
    pub fn on_second_segment(&self) -> bool {
        self.vertex.is_some()
    }

    /// Distance of the tip from the gear centre (m).
    pub fn tip_radius(&self) -> f64 {
        self.tip[0].hypot(self.tip[1])
    }

    /// Height of the crack's lowest point (m).
    pub fn lowest_y(&self) -> f64 {
        self.points()
            .iter()
            .map(|p| p[1])
            .fold(f64::INFINITY, f64::min)
    }
}

/// The effective crack-side half-thickness e(y) of a tooth section (docs/model.md §3.2); the section
/// thickness is t(y) = h(y) + e(y), h(y) the half-thickness of the (intact) compression side.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum EffectiveSection {
    /// e = h.
    Healthy,
    /// Model A, parallel limiting line (Tian 2004, Wu et al. 2008, Chen & Shao 2011):
    /// e = min(h, h_q); with `healthy_below = Some(y_low)` sections below the crack's lowest point
    /// keep e = h (docs/model.md N3, `UncutSections::Healthy`).
    Parallel {
        h_q: f64,
        healthy_below: Option<f64>,
    },
    /// Model B, oblique limiting line from the crack tip to the tooth tip (Ma et al. 2014):
    /// e = min(h, ℓ(y)), ℓ = h_q for y ≤ y_q, linear from (h_q, y_q) to (h_tip, y_tip) above.
    Oblique {
        h_q: f64,
        y_q: f64,
        h_tip: f64,
        y_tip: f64,
    },
}

impl EffectiveSection {
    /// The effective section for a crack (docs/model.md §3.2). A crack of zero length is `Healthy` (also for
    /// model B, whose limiting line would otherwise cut the tooth already at q → 0⁺).
    ///
    /// Refuses model A when the crack tip is beyond the centre line by h_tip or more, where the tip
    /// section thickness t = h_tip + h_q would be non-positive. `UncutSections` is a model-A option
    /// and is ignored by model B.
    pub fn new(
        path: &CrackPath,
        tooth: &ToothGeometry,
        model: CrackModel,
        uncut: UncutSections,
    ) -> Result<Self, CrackError> {
        if path.is_healthy() {
            return Ok(Self::Healthy);
        }
        let [h_q, y_q] = path.tip;
        let [h_tip, y_tip] = tooth.involute_point(tooth.tip_param);
        match model {
            CrackModel::Parallel => {
                if h_q <= -h_tip {
                    let bound_length = path.first_segment_length + h_tip / path.angle.cos();
                    return Err(CrackError::ModelANonPositiveThickness {
                        length: path.length,
                        clp: path.clp,
                        h_q,
                        h_tip,
                        bound_length,
                        bound_clp: path.clp * bound_length / path.length,
                    });
                }
                let healthy_below = match uncut {
                    UncutSections::Reduced => None,
                    UncutSections::Healthy => Some(path.lowest_y()),
                };
                Ok(Self::Parallel { h_q, healthy_below })
            }
            CrackModel::Oblique => Ok(Self::Oblique {
                h_q,
                y_q,
                h_tip,
                y_tip,
            }),
        }
    }

    /// The limiting line at height y, where the section is reduced at all (`None` = uncut).
    fn limit(&self, y: f64) -> Option<f64> {
        match *self {
            Self::Healthy => None,
            Self::Parallel { h_q, healthy_below } => match healthy_below {
                Some(y_low) if y < y_low => None,
                _ => Some(h_q),
            },
            Self::Oblique {
                h_q,
                y_q,
                h_tip,
                y_tip,
            } => {
                if y <= y_q || y_tip <= y_q {
                    Some(h_q)
                } else {
                    Some(h_q + (h_tip - h_q) * (y - y_q) / (y_tip - y_q))
                }
            }
        }
    }

    /// Effective crack-side half-thickness e(y) of the section through flank point (h, y)
    /// (docs/model.md §3.2).
    pub fn crack_side(&self, h: f64, y: f64) -> f64 {
        match self.limit(y) {
            None => h,
            Some(l) => h.min(l),
        }
    }

    /// Section thickness t(y) = h(y) + e(y) (docs/model.md §3.2).
    pub fn thickness(&self, h: f64, y: f64) -> f64 {
        h + self.crack_side(h, y)
    }

    /// Parameters on `seg` where e(y) is not smooth: where the limiting line meets the flank
    /// (h = limit) and where the limit itself changes form (y = y_q for model B, y = y_low for the
    /// uncut-sections variant). Quadrature grids put nodes there. Sorted, inside the open range.
    pub fn kinks(&self, seg: &ProfileSegment) -> Vec<f64> {
        let mut out = Vec::new();
        if let Self::Healthy = self {
            return out;
        }
        let (u0, u1) = seg.range();
        let inside = |u: f64| (u - u0) * (u - u1) < 0.0;
        // Heights at which the limit changes form.
        let levels: Vec<f64> = match *self {
            Self::Healthy => vec![],
            Self::Parallel { healthy_below, .. } => healthy_below.into_iter().collect(),
            Self::Oblique { y_q, .. } => vec![y_q],
        };
        let y_at = |u: f64| seg.point(u)[1];
        for level in levels {
            let f = |u: f64| y_at(u) - level;
            if f(u0) * f(u1) < 0.0 {
                let r = bisect(f, u0, u1);
                if inside(r) {
                    out.push(r);
                }
            }
        }
        // Where the flank crosses the limiting line.
        let g = |u: f64| {
            let p = seg.point(u);
            match self.limit(p[1]) {
                Some(l) => p[0] - l,
                None => f64::NAN,
            }
        };
        const SAMPLES: usize = 128;
        let mut prev_u = u0;
        let mut prev_g = g(u0);
        for i in 1..=SAMPLES {
            let u = u0 + (u1 - u0) * i as f64 / SAMPLES as f64;
            let gu = g(u);
            if prev_g.is_finite() && gu.is_finite() {
                if gu == 0.0 {
                    if inside(u) {
                        out.push(u);
                    }
                } else if prev_g * gu < 0.0 {
                    let r = bisect(g, prev_u, u);
                    if inside(r) {
                        out.push(r);
                    }
                }
            }
            prev_u = u;
            prev_g = gu;
        }
        out.sort_by(f64::total_cmp);
        if u1 < u0 {
            out.reverse();
        }
        out.dedup_by(|a, b| (*a - *b).abs() <= 1e-14 * (u1 - u0).abs());
        out
    }
}

/// Crack length at which the tip of a downward crack reaches the root circle r_f (docs/model.md P12:
/// ≈ 1.00 mm, CLP ≈ 26.4 % for the paper's pinion), or `None` when it never does.
pub fn root_circle_crossing_length(
    tooth: &ToothGeometry,
    params: &CrackPathParams,
    orientation: CrackOrientation,
) -> Result<Option<f64>, CrackError> {
    let full = CrackPath::full(tooth, params, orientation)?;
    let rf = tooth.root_radius;
    let f = |q: f64| -> f64 {
        CrackPath::new(tooth, params, orientation, q)
            .map(|p| p.tip_radius() - rf)
            .unwrap_or(f64::NAN)
    };
    // Scan the path (the tip radius is not monotonic over both segments) for the first crossing.
    const SAMPLES: usize = 256;
    let mut prev = (0.0, f(0.0));
    for i in 1..=SAMPLES {
        let q = full.effective_length * i as f64 / SAMPLES as f64;
        let fq = f(q);
        if prev.1 > 0.0 && fq <= 0.0 {
            return Ok(Some(bisect(f, prev.0, q)));
        }
        prev = (q, fq);
    }
    Ok(None)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::geometry::MeshGeometry;
    use crate::geometry::tests::paper_pair;
    use crate::params::RootAngle;

    fn pinion() -> ToothGeometry {
        MeshGeometry::new(&paper_pair(), RootAngle::Geometric)
            .unwrap()
            .pinion
    }

    fn params() -> CrackPathParams {
        crate::experiment::paper().crack_path
    }

    fn path(clp: f64, o: CrackOrientation) -> CrackPath {
        CrackPath::new(&pinion(), &params(), o, clp / 100.0 * 3.8e-3).unwrap()
    }

    #[test]
    fn crack_tips_match_model_3_1() {
        let p = path(25.0, CrackOrientation::Downward);
        assert!((p.tip[0] - 0.885e-3).abs() < 0.0005e-3, "{:?}", p.tip);
        assert!((p.tip[1] - 22.502e-3).abs() < 0.0005e-3, "{:?}", p.tip);
        assert!((p.clp - 25.0).abs() < 1e-12);
        let p = path(45.0, CrackOrientation::Downward);
        assert!((p.tip[0] - 0.171e-3).abs() < 0.0005e-3, "{:?}", p.tip);
        // 22.24251 mm exactly; docs/model.md quotes 22.242 (rounded down in its last digit)
        assert!((p.tip[1] - 22.242e-3).abs() < 0.001e-3, "{:?}", p.tip);
        assert!(!p.on_second_segment() && p.vertex.is_none());
        // start point and geometric path length 2 q_v = 3.7844 mm
        assert!((p.start[0] - 1.7781e-3).abs() < 1e-7 && (p.start[1] - 22.8274e-3).abs() < 1e-7);
        assert!(
            (p.geometric_length - 3.7844e-3).abs() < 0.00005e-3,
            "{}",
            p.geometric_length
        );
    }

    #[test]
    fn second_segment_mirrors_the_first_and_clips_at_the_other_fillet() {
        let p = path(80.0, CrackOrientation::Downward);
        let v = p.vertex.expect("80 % is on segment 2");
        assert_eq!(v[0], 0.0);
        assert!((v[1] - (22.8274e-3 - 1.8922e-3 * 20f64.to_radians().sin())).abs() < 1e-7);
        let r = 0.8 * 3.8e-3 - p.first_segment_length;
        assert!((p.tip[0] + r * 20f64.to_radians().cos()).abs() < 1e-15);
        assert!(p.tip[1] > v[1]);
        assert_eq!(p.points().len(), 3);
        // 100 % of PL = 3.8 mm > 3.7844 mm: clipped, ends at the mirror of the start point.
        let p = path(100.0, CrackOrientation::Downward);
        assert!(p.is_clipped());
        assert!((p.tip[0] + p.start[0]).abs() < 1e-15 && (p.tip[1] - p.start[1]).abs() < 1e-15);
        // upward orientation: same h_q, the vertex above the start
        let d = path(45.0, CrackOrientation::Downward);
        let u = path(45.0, CrackOrientation::Upward);
        assert_eq!(d.tip[0], u.tip[0]);
        assert!(u.tip[1] > u.start[1] && d.tip[1] < d.start[1]);
        assert_eq!(u.lowest_y(), u.start[1]);
        assert_eq!(d.lowest_y(), d.tip[1]);
    }

    #[test]
    fn root_circle_is_reached_at_clp_26_4() {
        let q = root_circle_crossing_length(&pinion(), &params(), CrackOrientation::Downward)
            .unwrap()
            .unwrap();
        assert!((q / 3.8e-3 * 100.0 - 26.4).abs() < 0.05, "{}", q);
        assert!(path(26.0, CrackOrientation::Downward).tip_radius() > 22.5e-3);
        assert!(path(27.0, CrackOrientation::Downward).tip_radius() < 22.5e-3);
        let up =
            root_circle_crossing_length(&pinion(), &params(), CrackOrientation::Upward).unwrap();
        assert!(up.is_none());
    }

    #[test]
    fn bad_inputs_are_errors() {
        let t = pinion();
        for l in [f64::NAN, -1e-3, f64::INFINITY] {
            let e = CrackPath::new(&t, &params(), CrackOrientation::Downward, l).unwrap_err();
            assert!(matches!(e, CrackError::Length { .. }), "{e}");
        }
        let mut p = params();
        p.angle = 95f64.to_radians();
        assert!(CrackPath::new(&t, &p, CrackOrientation::Downward, 1e-3).is_err());
        let mut p = params();
        p.path_length = 0.0;
        assert!(CrackPath::new(&t, &p, CrackOrientation::Downward, 1e-3).is_err());
    }

    #[test]
    fn model_a_refuses_non_positive_thickness() {
        let t = pinion();
        let ok = path(65.0, CrackOrientation::Downward);
        assert!(
            EffectiveSection::new(&ok, &t, CrackModel::Parallel, UncutSections::Reduced).is_ok()
        );
        let bad = path(75.0, CrackOrientation::Downward);
        let e = EffectiveSection::new(&bad, &t, CrackModel::Parallel, UncutSections::Reduced)
            .unwrap_err();
        let msg = e.to_string();
        assert!(
            msg.contains("2.8500 mm") && msg.contains("CLP 75.00 %"),
            "{msg}"
        );
        let CrackError::ModelANonPositiveThickness { bound_clp, .. } = e else {
            panic!("{e:?}")
        };
        // |h_q| = h_tip ≈ 0.72 mm ⇒ CLP ≈ 70 % (docs/model.md §3.3)
        assert!((bound_clp - 70.0).abs() < 1.0, "{bound_clp}");
        assert!(msg.contains(&format!("{bound_clp:.2} %")), "{msg}");
        // model B accepts the same crack
        assert!(
            EffectiveSection::new(&bad, &t, CrackModel::Oblique, UncutSections::Reduced).is_ok()
        );
    }

    #[test]
    fn effective_sections_follow_their_definitions() {
        let t = pinion();
        let p = path(25.0, CrackOrientation::Downward);
        let a =
            EffectiveSection::new(&p, &t, CrackModel::Parallel, UncutSections::Reduced).unwrap();
        let hq = p.tip[0];
        assert_eq!(a.crack_side(1.5e-3, 20e-3), hq);
        assert_eq!(a.crack_side(0.5e-3, 26e-3), 0.5e-3);
        assert_eq!(a.thickness(1.5e-3, 25e-3), 1.5e-3 + hq);
        let v =
            EffectiveSection::new(&p, &t, CrackModel::Parallel, UncutSections::Healthy).unwrap();
        assert_eq!(v.crack_side(1.5e-3, p.tip[1] - 1e-6), 1.5e-3);
        assert_eq!(v.crack_side(1.5e-3, p.tip[1] + 1e-6), hq);
        let b = EffectiveSection::new(&p, &t, CrackModel::Oblique, UncutSections::Reduced).unwrap();
        let [h_tip, y_tip] = t.involute_point(t.tip_param);
        assert_eq!(b.crack_side(2e-3, p.tip[1]), hq);
        let ym = 0.5 * (p.tip[1] + y_tip);
        assert!((b.crack_side(2e-3, ym) - 0.5 * (hq + h_tip)).abs() < 1e-15);
        let healthy = path(0.0, CrackOrientation::Downward);
        assert_eq!(
            EffectiveSection::new(&healthy, &t, CrackModel::Oblique, UncutSections::Reduced)
                .unwrap(),
            EffectiveSection::Healthy
        );
    }

    #[test]
    fn kinks_are_where_the_flank_meets_the_limiting_line() {
        let t = pinion();
        let prof = t.profile().unwrap();
        let p = path(10.0, CrackOrientation::Downward);
        let a =
            EffectiveSection::new(&p, &t, CrackModel::Parallel, UncutSections::Reduced).unwrap();
        let inv = &prof.segments[2];
        let k = a.kinks(inv);
        assert_eq!(k.len(), 1, "{k:?}");
        assert!((inv.point(k[0])[0] - p.tip[0]).abs() < 1e-15);
        assert!(a.kinks(&prof.segments[0]).is_empty());
        let b = EffectiveSection::new(&p, &t, CrackModel::Oblique, UncutSections::Reduced).unwrap();
        // y_q is in the fillet; the line reaches the flank again only at the tip (an end point)
        let kf = b.kinks(&prof.segments[0]);
        assert_eq!(kf.len(), 1, "{kf:?}");
        assert!((prof.segments[0].point(kf[0])[1] - p.tip[1]).abs() < 1e-15);
    }
}
