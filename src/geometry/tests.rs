use super::*;
use crate::params::{RootAngle, RootFillet};
use std::f64::consts::PI;

/// The paper's pair (Tables 1 and 4), in SI, from `experiments/base/paper.yaml`.
pub(crate) fn paper_pair() -> PairParams {
    crate::experiment::paper().pair
}

fn close(a: f64, b: f64, tol: f64) -> bool {
    (a - b).abs() <= tol
}

#[test]
fn derived_geometry_matches_model_0_2() {
    let mesh = MeshGeometry::new(&paper_pair(), RootAngle::Geometric).unwrap();
    let p = &mesh.pinion;
    let g = &mesh.gear;
    assert!(close(p.base_radius, 23.4923e-3, 1e-7));
    assert!(close(g.base_radius, 28.1908e-3, 1e-7));
    assert!(close(p.root_radius, 22.5e-3, 1e-12));
    assert!(close(p.alpha2, 0.0777362, 1e-7));
    assert!(close(g.alpha2, 0.0672643, 1e-7));
    assert!(close(p.bore_radius, 7.65e-3, 1e-12));
    assert!(close(g.bore_radius, 12.65e-3, 1e-12));
    assert!(close(p.fillet_top_radius, 22.8965e-3, 1e-7));
    assert!(close(g.fillet_top_radius, 27.8971e-3, 1e-7));
    assert!(close(p.fillet_top_half_thickness(), 1.7781e-3, 1e-7));
    assert!(close(g.fillet_top_half_thickness(), 1.8751e-3, 1e-7));
    assert!(close(p.root_half_angle, 0.095204, 1e-6));
    assert!(close(g.root_half_angle, 0.081602, 1e-6));
}

#[test]
fn line_of_action_matches_model_1_3() {
    let mesh = MeshGeometry::new(&paper_pair(), RootAngle::Geometric).unwrap();
    assert!(close(mesh.l_fi, 18.8111e-3, 1e-7));
    assert!(close(mesh.s_a, 3.6691e-3, 1e-7));
    assert!(close(mesh.s_b, 13.3083e-3, 1e-7));
    assert!(close(mesh.s_p, 8.5505e-3, 1e-7));
    assert!(close(mesh.base_pitch, 5.9043e-3, 1e-7));
    assert!(close(mesh.contact_ratio(), 1.63258, 1e-5));
}

#[test]
fn alpha1_ranges_match_model_1_4() {
    let mesh = MeshGeometry::new(&paper_pair(), RootAngle::Geometric).unwrap();
    assert!(close(mesh.pinion_alpha1(mesh.s_a), 0.07845, 1e-5));
    assert!(close(mesh.pinion_alpha1(mesh.s_b), 0.48876, 1e-5));
    assert!(close(mesh.gear_alpha1(mesh.s_a), 0.46987, 1e-5));
    assert!(close(mesh.gear_alpha1(mesh.s_b), 0.12794, 1e-5));
}

#[test]
fn profile_segments_are_continuous_and_tangent() {
    let mesh = MeshGeometry::new(&paper_pair(), RootAngle::Geometric).unwrap();
    for tooth in [&mesh.pinion, &mesh.gear] {
        let prof = tooth.profile().unwrap();
        let segs = &prof.segments;
        // root point on the root circle
        let p0 = segs[0].point(segs[0].range().0);
        assert!(close(p0[0].hypot(p0[1]), tooth.root_radius, 1e-12));
        for w in segs.windows(2) {
            let a = w[0].point(w[0].range().1);
            let b = w[1].point(w[1].range().0);
            assert!(close(a[0], b[0], 1e-12) && close(a[1], b[1], 1e-12));
            // tangent directions agree (G1 continuity)
            let da = w[0].derivative(w[0].range().1);
            // the involute's derivative vanishes at the base circle: take the limit direction
            let (b0, b1) = w[1].range();
            let db = w[1].derivative(b0 + (b1 - b0) * 1e-9);
            let sign = if w[0].range().1 < w[0].range().0 {
                -1.0
            } else {
                1.0
            };
            let cross = sign * da[0] * db[1] - sign * da[1] * db[0];
            let na = da[0].hypot(da[1]);
            let nb = db[0].hypot(db[1]);
            assert!(cross.abs() / (na * nb) < 1e-9, "kink between segments");
        }
        let tip = segs[2].point(segs[2].range().1);
        assert!(close(tip[0].hypot(tip[1]), tooth.tip_radius, 1e-12));
        // y increases monotonically from root to tip along the polyline
        let poly = prof.polyline(200);
        assert!(poly.windows(2).all(|w| w[1][1] > w[0][1]));
    }
}

#[test]
fn contacts_alternate_one_and_two_pairs() {
    let mesh = MeshGeometry::new(&paper_pair(), RootAngle::Geometric).unwrap();
    let n = 36_000;
    let mut total = 0usize;
    for i in 0..n {
        let c = mesh.contacts(2.0 * PI * i as f64 / n as f64);
        assert!(c.len() == 1 || c.len() == 2);
        for &(_, s) in c.as_slice() {
            assert!(s >= mesh.s_a && s < mesh.s_b);
        }
        total += c.len();
    }
    let mean = total as f64 / n as f64;
    assert!((mean - mesh.contact_ratio()).abs() < 25.0 / n as f64 + 1e-12);
}

#[test]
fn invalid_pairs_are_rejected_with_reasons() {
    let mut p = paper_pair();
    p.pinion.teeth = 12;
    let err = MeshGeometry::new(&p, RootAngle::Geometric).unwrap_err();
    assert!(err.to_string().contains("too few"), "{err}");
    let mut p = paper_pair();
    p.module = 0.0;
    assert!(MeshGeometry::new(&p, RootAngle::Geometric).is_err());
}

fn outline_of(teeth: u32, n: usize) -> (ToothGeometry, ToothOutline) {
    let mut p = paper_pair();
    p.pinion.teeth = teeth;
    let tooth = ToothGeometry::new(&p, &p.pinion, RootAngle::Geometric, "pinion").unwrap();
    let outline = tooth.outline(n).unwrap();
    (tooth, outline)
}

#[test]
fn tooth_outline_is_closed_and_ordered() {
    let (tooth, o) = outline_of(25, 40);
    use OutlinePart::*;
    let parts: Vec<_> = o.runs.iter().map(|r| r.part).collect();
    assert_eq!(
        parts,
        [
            Fillet, Radial, Involute, TipArc, Involute, Radial, Fillet, RootArc
        ]
    );
    assert_eq!(o.points.first(), o.points.last());
    assert_eq!(o.runs[0].first, 0);
    assert_eq!(o.runs.last().unwrap().last, o.points.len() - 1);
    for w in o.runs.windows(2) {
        assert_eq!(w[0].last, w[1].first);
    }
    for r in &o.runs {
        assert_eq!(o.run_points(r).len(), 40);
    }
    let radius = |p: &[f64; 2]| p[0].hypot(p[1]);
    for p in &o.points {
        let r = radius(p);
        assert!(r >= tooth.root_radius - 1e-12 && r <= tooth.tip_radius + 1e-12);
    }
    for r in &o.runs {
        let want = match r.part {
            RootArc => Some(tooth.root_radius),
            TipArc => Some(tooth.tip_radius),
            _ => None,
        };
        if let Some(want) = want {
            assert!(
                o.run_points(r)
                    .iter()
                    .all(|p| (radius(p) - want).abs() < 1e-12)
            );
        }
    }
    // The fillet feet are on the root circle at ±θ_f (geometric), the involutes start on
    // the base circle.
    let foot = o.points[0];
    assert!((foot[0].atan2(foot[1]) + tooth.fillet_centre_angle).abs() < 1e-12);
    assert!((radius(&o.run_points(&o.runs[2])[0]) - tooth.base_radius).abs() < 1e-12);
}

#[test]
fn tooth_outline_is_symmetric_and_standard_at_the_pitch_circle() {
    let (tooth, o) = outline_of(25, 1000);
    for k in 0..3 {
        let left = o.run_points(&o.runs[k]);
        let right = o.run_points(&o.runs[6 - k]);
        for (l, r) in left.iter().zip(right.iter().rev()) {
            assert!((l[0] + r[0]).abs() < 1e-15 && (l[1] - r[1]).abs() < 1e-15);
        }
    }
    // Loaded involute (tip to root): the points are on the involute, and the tooth's half
    // angle at the pitch circle is π/(2Z) (tooth thickness π m / 2 on the pitch circle).
    let inv = o.run_points(&o.runs[4]);
    let rp = tooth.pitch_radius;
    let k = inv
        .windows(2)
        .position(|w| w[0][0].hypot(w[0][1]) >= rp && w[1][0].hypot(w[1][1]) < rp)
        .unwrap();
    let (p, q) = (inv[k], inv[k + 1]);
    let (rp0, rq) = (p[0].hypot(p[1]), q[0].hypot(q[1]));
    let f = (rp0 - rp) / (rp0 - rq);
    let beta = |x: [f64; 2]| x[0].atan2(x[1]);
    let half = beta(p) + f * (beta(q) - beta(p));
    let want = PI / (2.0 * tooth.teeth as f64);
    // Linear interpolation over one polyline step is good to ~1e-8 rad here.
    assert!((half - want).abs() < 1e-7, "{half} vs {want}");
}

#[test]
fn tooth_outline_encloses_the_tooth_area() {
    for teeth in [18, 25, 30] {
        let (t, o) = outline_of(teeth, 400);
        // Shoelace area; the outline runs clockwise in (h, y), so the signed area is negative.
        let signed: f64 = o
            .points
            .windows(2)
            .map(|w| w[0][0] * w[1][1] - w[1][0] * w[0][1])
            .sum::<f64>()
            / 2.0;
        assert!(signed < 0.0);
        // Independent: area = ∫ 2 β(r) r dr from r_f to r_a, β the flank's polar half angle.
        let rc = t.root_radius + t.fillet_radius;
        let beta = |r: f64| {
            if r < t.fillet_top_radius {
                let c = (r * r + rc * rc - t.fillet_radius.powi(2)) / (2.0 * r * rc);
                t.fillet_centre_angle - c.min(1.0).acos()
            } else if r < t.base_radius {
                t.alpha2
            } else {
                t.alpha2 - involute_function((t.base_radius / r).acos())
            }
        };
        let (x, w) = crate::numerics::gauss_legendre(40);
        let mut area = 0.0;
        let edges = [
            t.root_radius,
            t.fillet_top_radius,
            t.base_radius,
            t.tip_radius,
        ];
        for e in edges.windows(2) {
            // 50 panels per piece; the fillet integrand has a square-root end point.
            for j in 0..50 {
                let (a, b) = (
                    e[0] + (e[1] - e[0]) * j as f64 / 50.0,
                    e[0] + (e[1] - e[0]) * (j + 1) as f64 / 50.0,
                );
                for (xi, wi) in x.iter().zip(&w) {
                    let r = 0.5 * (a + b) + 0.5 * (b - a) * xi;
                    area += 0.5 * (b - a) * wi * 2.0 * beta(r) * r;
                }
            }
        }
        assert!(
            ((-signed) - area).abs() / area < 1e-5,
            "{teeth}: {} vs {area}",
            -signed
        );
        // Simple polygon: no two non-adjacent edges cross.
        assert!(simple_polygon(&t.outline(60).unwrap().points), "{teeth}");
    }
}

/// A pair whose pinion is the tooth under test (Z, x, fillet kind); the gear has 50 teeth.
pub(crate) fn pair_with(teeth: u32, shift: f64, fillet: RootFillet) -> PairParams {
    let mut p = paper_pair();
    p.pinion.teeth = teeth;
    p.pinion.profile_shift = shift;
    p.gear.teeth = 50;
    p.root_fillet = fillet;
    // a rim of half the whole depth keeps the bore inside the smallest gears
    p.pinion.backup_ratio = 0.5;
    p
}

fn tooth_with(teeth: u32, shift: f64, fillet: RootFillet) -> Result<ToothGeometry, GeometryError> {
    let p = pair_with(teeth, shift, fillet);
    ToothGeometry::new(&p, &p.pinion, RootAngle::Geometric, "pinion")
}

/// True when no two non-adjacent edges of the closed polyline `pts` (first = last) cross.
fn simple_polygon(pts: &[[f64; 2]]) -> bool {
    let m = pts.len() - 1;
    let orient = |a: [f64; 2], b: [f64; 2], c: [f64; 2]| {
        (b[0] - a[0]) * (c[1] - a[1]) - (b[1] - a[1]) * (c[0] - a[0])
    };
    for i in 0..m {
        for j in (i + 2)..m {
            if i == 0 && j == m - 1 {
                continue;
            }
            let (a, b, c, d) = (pts[i], pts[i + 1], pts[j], pts[j + 1]);
            if orient(a, b, c) * orient(a, b, d) < 0.0 && orient(c, d, a) * orient(c, d, b) < 0.0 {
                return false;
            }
        }
    }
    true
}

/// Unit direction of a finite-difference chord.
fn chord(a: [f64; 2], b: [f64; 2]) -> [f64; 2] {
    let d = [b[0] - a[0], b[1] - a[1]];
    let n = d[0].hypot(d[1]);
    [d[0] / n, d[1] / n]
}

#[test]
fn every_profile_is_continuous_and_tangent_at_its_joints() {
    let mut corners = 0;
    for fillet in [RootFillet::Circular, RootFillet::RackGenerated] {
        for z in [12, 17, 25, 41, 42, 80, 200] {
            for x in [-0.5, 0.0, 0.5] {
                let what = format!("{fillet:?} Z = {z}, x = {x}");
                let t = match tooth_with(z, x, fillet) {
                    Ok(t) => t,
                    Err(e) => {
                        // Only the circular fillet refuses, and only undercut teeth.
                        let msg = e.to_string();
                        let z_min = 2.0 * (1.0 - x) / 20f64.to_radians().sin().powi(2);
                        assert!(
                            fillet == RootFillet::Circular && (z as f64) < z_min,
                            "{what}: {msg}"
                        );
                        assert!(
                            msg.contains("too few")
                                && msg.contains(&format!("at least {}", z_min.ceil())),
                            "{what}: {msg}"
                        );
                        continue;
                    }
                };
                let prof = t.profile().unwrap();
                let segs = &prof.segments;
                let r = |p: [f64; 2]| p[0].hypot(p[1]);
                let p0 = segs[0].point(segs[0].range().0);
                assert!((r(p0) - t.root_radius).abs() < 1e-12, "{what}: root");
                let last = segs.last().unwrap();
                assert!(matches!(last, ProfileSegment::Involute { .. }));
                assert!(
                    (r(last.point(last.range().1)) - t.tip_radius).abs() < 1e-12,
                    "{what}: tip"
                );
                // the foot lies on the root circle at the foot angle, within half a pitch
                assert!(
                    (p0[0].atan2(p0[1]) - t.fillet_centre_angle).abs() < 1e-9,
                    "{what}: foot"
                );
                assert!(t.fillet_centre_angle <= PI / z as f64);
                for seg in segs {
                    // the analytic derivative agrees with central differences
                    let (u0, u1) = seg.range();
                    for k in 1..10 {
                        let u = u0 + (u1 - u0) * k as f64 / 10.0;
                        let h = 1e-6 * (u1 - u0).abs();
                        let (a, b) = (seg.point(u - h), seg.point(u + h));
                        let d = seg.derivative(u);
                        for i in 0..2 {
                            let fd = (b[i] - a[i]) / (2.0 * h);
                            assert!(
                                (fd - d[i]).abs() <= 1e-6 * d[0].hypot(d[1]),
                                "{what}: derivative of {seg:?} at {u}"
                            );
                        }
                    }
                }
                for w in segs.windows(2) {
                    let (a0, a1) = w[0].range();
                    let (b0, b1) = w[1].range();
                    let (pa, pb) = (w[0].point(a1), w[1].point(b0));
                    assert!(
                        (pa[0] - pb[0]).hypot(pa[1] - pb[1]) < 1e-12 * t.tip_radius,
                        "{what}: gap at a joint"
                    );
                    // one-sided finite differences at the joint (the involute's own
                    // derivative vanishes on the base circle, a chord does not)
                    let ha = 1e-7 * (a1 - a0);
                    // (on the base circle the involute has a cusp: the chord grows with
                    // the square of the step, so a longer step keeps it above rounding)
                    let cusp = matches!(w[1], ProfileSegment::Involute { .. }) && b0 == -t.alpha2;
                    let hb = if cusp { 1e-5 } else { 1e-7 } * (b1 - b0);
                    let ta = chord(w[0].point(a1 - ha), pa);
                    let tb = chord(pb, w[1].point(b0 + hb));
                    let cross = ta[0] * tb[1] - ta[1] * tb[0];
                    let dot = ta[0] * tb[0] + ta[1] * tb[1];
                    if t.undercut && matches!(w[0], ProfileSegment::Trochoid { .. }) {
                        // undercut: the trochoid cuts the involute at a real corner
                        assert!(dot > 0.0 && cross.abs() > 1e-4, "{what}: undercut joint");
                        corners += 1;
                    } else {
                        assert!(
                            dot > 0.0 && cross.abs() < 1e-5,
                            "{what}: kink {cross} at a joint {:?} / {:?}",
                            w[0],
                            w[1]
                        );
                    }
                }
                // the drawing outline is a simple polygon (no two edges cross)
                let pts = t.outline(30).unwrap().points;
                assert!(simple_polygon(&pts), "{what}: outline crosses itself");
                // every point of the flank stays on the loaded side, within the wedge of
                // half a pitch, between the root and tip circles
                for q in prof.polyline(50) {
                    let (rq, ang) = (r(q), q[0].atan2(q[1]));
                    assert!(
                        rq >= t.root_radius - 1e-12 && rq <= t.tip_radius + 1e-12,
                        "{what}"
                    );
                    assert!(ang > 0.0 && ang <= PI / z as f64 + 1e-12, "{what}: {ang}");
                }
            }
        }
    }
    // The rack undercuts Z < 2 (h_a* + c* − ρ*(1 − sin α0) − x)/sin²α0 = 17.1 (1 − x):
    // Z = 12, 17 at x = 0 and Z = 12, 17, 25 at x = −0.5.
    assert_eq!(corners, 5);
}

#[test]
fn the_fillet_joins_the_involute_where_the_radial_flank_disappears() {
    // m = 2 mm, ρ_f = 0.4 mm: r_t < r_b up to Z = 34 (the paper's radial flank), above it the
    // fillet meets the involute directly; the root circle passes the base circle at Z = 42.
    let t34 = tooth_with(34, 0.0, RootFillet::Circular).unwrap();
    let t35 = tooth_with(35, 0.0, RootFillet::Circular).unwrap();
    assert_eq!(t34.profile().unwrap().segments.len(), 3);
    assert_eq!(t35.profile().unwrap().segments.len(), 2);
    assert_eq!(t34.involute_start_param, -t34.alpha2);
    assert!(t35.involute_start_radius() > t35.base_radius);
    let t42 = tooth_with(42, 0.0, RootFillet::Circular).unwrap();
    assert!(t42.root_radius > t42.base_radius && t42.involute_start_radius() > t42.root_radius);
    // The crack starts on the fillet at the polar angle α2 while the fillet reaches it.
    for t in [&t34, &t35, &t42] {
        assert!(t.crack_start_on_profile, "{}", t.teeth);
    }
    assert!(
        !tooth_with(200, 0.0, RootFillet::Circular)
            .unwrap()
            .crack_start_on_profile
    );
    // At the switch the involute start moves continuously off the base circle: with the
    // fillet radius as the variable, r_t = r_b exactly at ρ* where (r_f + ρ)² − ρ² = r_b².
    let mut p = pair_with(35, 0.0, RootFillet::Circular);
    let (rf, rb) = (t35.root_radius, t35.base_radius);
    let rho_star = (rb * rb - rf * rf) / (2.0 * rf);
    for (rho, radial) in [(rho_star * 0.999, true), (rho_star * 1.001, false)] {
        p.pinion.fillet_radius = rho;
        let t = ToothGeometry::new(&p, &p.pinion, RootAngle::Geometric, "pinion").unwrap();
        assert_eq!(t.profile().unwrap().segments.len() == 3, radial);
        assert!((t.involute_start_radius() - rb).abs() < 1e-3 * rho_star);
    }
}

#[test]
fn the_radial_flank_limit_is_z_34_36_37_at_m_2_2_5_3_2() {
    // ρ_f = 0.4 mm, 20° full depth (docs/model.md §0.2).
    let a0 = 20f64.to_radians();
    for (m, want) in [(2e-3, 34), (2.5e-3, 36), (3.2e-3, 37)] {
        let z = max_teeth_with_radial_flank(m, a0, 1.25, 0.0, 0.4e-3).unwrap();
        assert_eq!(z, want, "m = {m}");
        let mut p = pair_with(z, 0.0, RootFillet::Circular);
        p.module = m;
        let t = |p: &PairParams| {
            ToothGeometry::new(p, &p.pinion, RootAngle::Geometric, "pinion").unwrap()
        };
        assert_eq!(t(&p).profile().unwrap().segments.len(), 3);
        p.pinion.teeth = z + 1;
        assert_eq!(t(&p).profile().unwrap().segments.len(), 2);
    }
}

#[test]
fn profile_shift_follows_the_textbook_example() {
    // KHK's worked example: m 3, z 12/24, x 0.6/0.36, α0 20°: inv α_w = 0.034316,
    // α_w = 26.0886°, a_w = 56.4999 mm, d_a = 44.840/79.400 mm, d_f = 32.100/66.660 mm.
    let mut p = paper_pair();
    p.module = 3e-3;
    p.pinion.teeth = 12;
    p.gear.teeth = 24;
    p.pinion.profile_shift = 0.6;
    p.gear.profile_shift = 0.36;
    p.pinion.fillet_radius = 0.9e-3;
    p.gear.fillet_radius = 0.9e-3;
    p.pinion.backup_ratio = 0.5;
    p.gear.backup_ratio = 0.5;
    let alpha_w = working_pressure_angle(p.pressure_angle, (12, 24), (0.6, 0.36)).unwrap();
    assert!((involute_function(alpha_w) - 0.034316).abs() < 1e-6);
    assert!(
        (alpha_w.to_degrees() - 26.0886).abs() < 1e-4,
        "{}",
        alpha_w.to_degrees()
    );
    let pin = ToothGeometry::new(&p, &p.pinion, RootAngle::Geometric, "pinion").unwrap();
    let gear = ToothGeometry::new(&p, &p.gear, RootAngle::Geometric, "gear").unwrap();
    assert!((2e3 * pin.tip_radius - 44.840).abs() < 1e-3);
    assert!((2e3 * gear.tip_radius - 79.400).abs() < 1e-3);
    assert!((2e3 * pin.root_radius - 32.100).abs() < 1e-9);
    assert!((2e3 * gear.root_radius - 66.660).abs() < 1e-9);
    // the standard clearance c* m at the working centre distance
    let a_w = 56.4999e-3;
    assert!((a_w - pin.tip_radius - gear.root_radius - 0.25 * 3e-3).abs() < 2e-7);
    // tooth thickness on the pitch circle: m (π/2 + 2 x tan α0)
    let s = 2.0 * pin.pitch_radius * (pin.alpha2 - involute_function(p.pressure_angle));
    assert!((s - 3e-3 * (PI / 2.0 + 1.2 * 20f64.to_radians().tan())).abs() < 1e-15);
    // the mesh: s_P = r_b1 tan α_w, L_FI = a_w sin α_w
    let mesh = MeshGeometry::from_teeth(pin, gear).unwrap();
    assert!((mesh.centre_distance - a_w).abs() < 1e-7);
    assert!((mesh.working_pressure_angle - alpha_w).abs() < 1e-15);
    // zero shift sum: exactly the standard pair
    assert_eq!(
        working_pressure_angle(0.3, (20, 30), (0.2, -0.2)).unwrap(),
        0.3
    );
    assert_eq!(tip_shortening_coefficient(&paper_pair()).unwrap(), 0.0);
}

/// A negative shift sum brings the centres closer by less than (x1 + x2) m: the tips are
/// shortened too, so that the clearance stays c* m (found by tests/properties.rs, which
/// compares the contact ratio with an independent closed form).
#[test]
fn a_negative_shift_sum_keeps_the_standard_clearance() {
    let mut p = paper_pair();
    p.gear.profile_shift = -0.144;
    let k = tip_shortening_coefficient(&p).unwrap();
    assert!((k - 0.00302).abs() < 1e-5, "{k}");
    let pin = ToothGeometry::new(&p, &p.pinion, RootAngle::Geometric, "pinion").unwrap();
    let gear = ToothGeometry::new(&p, &p.gear, RootAngle::Geometric, "gear").unwrap();
    let mesh = MeshGeometry::from_teeth(pin.clone(), gear.clone()).unwrap();
    let c = p.clearance_coefficient * p.module;
    for (tip, root) in [
        (gear.tip_radius, pin.root_radius),
        (pin.tip_radius, gear.root_radius),
    ] {
        assert!(
            (mesh.centre_distance - tip - root - c).abs() < 1e-12,
            "clearance"
        );
    }
}

#[test]
fn inverse_involute_inverts() {
    for a in [0.01f64, 0.2, 0.349, 0.6, 1.2] {
        let back = inverse_involute(involute_function(a)).unwrap();
        assert!((back - a).abs() < 1e-13, "{a}: {back}");
    }
    assert_eq!(inverse_involute(0.0), None);
    assert_eq!(inverse_involute(f64::NAN), None);
}

#[test]
fn pointed_and_undercut_teeth_are_refused_with_their_values() {
    let msg = tooth_with(14, 0.0, RootFillet::Circular)
        .unwrap_err()
        .to_string();
    assert!(
        msg.contains("too few") && msg.contains("at least 18") && msg.contains("rack_generated"),
        "{msg}"
    );
    // x = 0.3 lifts the limit: 2 (1 − 0.3)/sin²20° = 11.97
    assert!(tooth_with(14, 0.3, RootFillet::Circular).is_ok());
    let msg = tooth_with(12, 0.8, RootFillet::Circular)
        .unwrap_err()
        .to_string();
    assert!(
        msg.contains("pointed") && msg.contains("0.2 m = 0.4000 mm"),
        "{msg}"
    );
    let mut p = paper_pair();
    p.pinion.fillet_radius = 1.5e-3;
    let msg = ToothGeometry::new(&p, &p.pinion, RootAngle::Geometric, "pinion")
        .unwrap_err()
        .to_string();
    assert!(msg.contains("neighbouring teeth overlap"), "{msg}");
}

#[test]
fn the_rack_cut_fillet_is_the_paper_tooth_above_the_fillet() {
    // Same involute, same root circle; the trochoid foot lies where the rack tip's centre
    // passes over the root circle, at u_c / r_p.
    let c = tooth_with(25, 0.0, RootFillet::Circular).unwrap();
    let r = tooth_with(25, 0.0, RootFillet::RackGenerated).unwrap();
    assert_eq!(
        (c.alpha2, c.root_radius, c.tip_radius),
        (r.alpha2, r.root_radius, r.tip_radius)
    );
    assert!(!r.undercut && r.crack_start_on_profile);
    // ISO 53 rack (ρ = 0.38 m): the flank's straight part ends at 1.25 m − 0.38 m (1 − sin 20°)
    // below the datum; the trochoid meets the involute there, at the radius where the rack
    // flank point at that depth touches: sqrt(r_b² + (r_p sin α0 − v_lim / sin α0)²).
    let (m, a0) = (2e-3, 20f64.to_radians());
    let v_lim = 1.25 * m - 0.38 * m * (1.0 - a0.sin());
    let s = r.pitch_radius * a0.sin() - v_lim / a0.sin();
    let want = r.base_radius.hypot(s);
    assert!(
        (r.involute_start_radius() - want).abs() < 1e-12,
        "{} vs {want}",
        r.involute_start_radius()
    );
    let u_c = m * PI / 4.0 + (1.25 - 0.38) * m * a0.tan() + 0.38 * m / a0.cos();
    assert!((r.fillet_centre_angle - u_c / r.pitch_radius).abs() < 1e-15);
}
