//! Tests of the potential-energy model (docs/model.md §2, §3), and the test-only queries they use.

use super::compliance::*;
use super::model::*;
use super::pair::*;
use super::tooth::*;
use super::validity::*;
use super::*;
use crate::crack::{self, CrackPath};
use crate::geometry::ToothGeometry;
use crate::geometry::tests::paper_pair;
use crate::numerics::gauss_legendre;
use crate::params::RootFillet;
use crate::params::*;
use std::sync::Arc;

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
fn closed_forms(t: &ToothGeometry, a1: f64, e: impl Fn(f64) -> f64, breaks: &[f64]) -> [f64; 3] {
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
fn involute_only_integrals_match_the_closed_forms_of_model_2_2() {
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
fn cracked_involute_integrals_match_the_model_a_closed_forms_of_model_3_2() {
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
            let fine = SectionTable::build(&tooth.base, tooth.section(), [64, 32, 512]).unwrap();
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
fn hertz_stiffness_is_model_2_3() {
    assert_rel("k_h", model().hertz(), 3.4523e9, 2e-5);
}

#[test]
fn sainsot_coefficients_match_model_2_4() {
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
fn healthy_pair_matches_model_2_7() {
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
fn healthy_tvms_matches_model_2_7() {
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
fn model_a_matches_the_clp_table_of_model_3_2() {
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
fn model_variants_match_the_model_notes() {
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
fn stiffness_ratio_matches_model_2_8() {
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
            let fine = SectionTable::build(&tooth.base, tooth.section(), [64, 32, 512]).unwrap();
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
fn cracks_start_on_the_fillet_for_any_tooth_count() {
    // Z = 35: the fillet meets the involute; the crack starts on the fillet at polar angle α2
    let m = model_of(&pair_of(35, 40));
    let g = &m.mesh().pinion;
    let path = m.crack_path(q(20.0)).unwrap();
    let start_r = path.start[0].hypot(path.start[1]);
    assert!(start_r > g.root_radius && start_r < g.involute_start_radius());
    let healthy = m.pair_stiffness(0.0, m.mesh().s_p).unwrap();
    let cracked = m.pair_stiffness(q(20.0), m.mesh().s_p).unwrap();
    assert!(cracked < healthy);
    // Z = 200: the fillet never reaches α2; the crack starts at the fillet's foot on the root
    // circle, the end nearest to α2 (docs/model.md §1.2)
    let mut p = pair_of(200, 200);
    p.pinion.backup_ratio = 1.0;
    p.gear.backup_ratio = 1.0;
    let m = model_of(&p);
    let g = &m.mesh().pinion;
    assert!(!g.crack_start_on_profile);
    let path = m.crack_path(q(10.0)).unwrap();
    let start_r = path.start[0].hypot(path.start[1]);
    assert!((start_r - g.root_radius).abs() < 1e-9 * g.root_radius);
    assert!((path.start[0].atan2(path.start[1]) - g.fillet_centre_angle).abs() < 1e-9);
    let healthy = m.pair_stiffness(0.0, m.mesh().s_p).unwrap();
    let cracked = m.pair_stiffness(q(10.0), m.mesh().s_p).unwrap();
    assert!(cracked < healthy);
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

// ---- test-only queries ----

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

impl StiffnessModel {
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

    /// k_pair at contact position s (m from F), paper eq. (3).
    pub fn pair_stiffness(&self, crack_length: f64, s: f64) -> Result<f64, StiffnessError> {
        self.pair(crack_length)?.at(s)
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
}
