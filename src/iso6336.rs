//! ISO 6336-1:2006 method B tooth stiffness of a spur pair: the single stiffness c′ and the mesh
//! stiffness c_γα, a standard's estimate to set beside the potential-energy model (paper eq. (3),
//! docs/model.md §2.5). Pure functions; stiffnesses per face width in SI (N/m², i.e. N/m per m of face width),
//! 1 N/(mm·µm) = 10⁹ N/m² (see `units::n_per_mm_um`).
//!
//! q′ = C1 + C2/z_n1 + C3/z_n2 + C4 x1 + C5 x1/z_n1 + C6 x2 + C7 x2/z_n2 + C8 x1² + C9 x2² (mm·µm/N),
//! c′_th = 1/q′, c′ = c′_th C_M C_R C_B cos β, c_γα = c′ (0.75 ε_α + 0.25). Spur gears: z_n = z,
//! β = 0. The load correction (F_t K_A / b)/100 N/mm)^0.25 for light loads is not applied (it is 1
//! from 100 N/mm up; the paper's pair carries exactly 100 N/mm).

use std::f64::consts::E;

/// C1 … C9 of ISO 6336-1 method B (mm·µm/N).
pub const Q_COEFFICIENTS: [f64; 9] = [
    0.04723, 0.15551, 0.25791, -0.00635, -0.11654, -0.00193, -0.24188, 0.00529, 0.00182,
];

/// Theoretical correction factor C_M of ISO 6336-1 (measured vs. theoretical stiffness of solid
/// disc gears).
pub const CORRECTION_FACTOR: f64 = 0.8;

/// One gear of the pair as ISO 6336-1 method B sees it.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct IsoGear {
    /// Number of teeth z (= virtual number z_n of a spur gear).
    pub teeth: u32,
    /// Profile shift coefficient x.
    pub profile_shift: f64,
    /// Dedendum of the basic rack h_fP / m_n (1.25 for the ISO 53 rack: h_a* + c*).
    pub rack_dedendum_coefficient: f64,
}

/// The gear blank, for the gear blank factor C_R.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum GearBlank {
    /// A solid disc (web as wide as the face, b_s = b): C_R = 1. gearcrack's gears are solid
    /// discs with a bore.
    Solid,
    /// A rim of thickness s_R (m) on a central web of width b_s = `web_ratio` · b.
    Webbed { web_ratio: f64, rim_thickness: f64 },
}

/// The pair as ISO 6336-1 method B sees it.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct IsoPair {
    /// Normal module m_n (m).
    pub module: f64,
    /// Normal pressure angle α_n (rad).
    pub pressure_angle: f64,
    pub pinion: IsoGear,
    pub gear: IsoGear,
    pub blank: GearBlank,
    /// Transverse contact ratio ε_α.
    pub contact_ratio: f64,
}

/// Method B results. Stiffnesses per face width in N/m².
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct IsoStiffness {
    /// q′, minimum flexibility of a pair of teeth (mm·µm/N, the unit of the fit).
    pub q_prime: f64,
    /// c′_th = 1/q′, theoretical single stiffness (N/m²).
    pub theoretical_single: f64,
    /// Basic rack factor C_B (mean of both gears).
    pub basic_rack_factor: f64,
    /// Gear blank factor C_R.
    pub blank_factor: f64,
    /// Single stiffness c′ = c′_th C_M C_R C_B (N/m²).
    pub single: f64,
    /// ε_α used.
    pub contact_ratio: f64,
    /// Mesh stiffness c_γα = c′ (0.75 ε_α + 0.25) (N/m²).
    pub mesh: f64,
}

/// q′ of ISO 6336-1 method B (mm·µm/N) for z_n1, z_n2, x1, x2: each coefficient with its own
/// gear's data (C7 with x2, C9 with x2²).
pub fn q_prime(pinion: &IsoGear, gear: &IsoGear) -> f64 {
    let c = &Q_COEFFICIENTS;
    let (z1, z2) = (pinion.teeth as f64, gear.teeth as f64);
    let (x1, x2) = (pinion.profile_shift, gear.profile_shift);
    c[0] + c[1] / z1
        + c[2] / z2
        + c[3] * x1
        + c[4] * x1 / z1
        + c[5] * x2
        + c[6] * x2 / z2
        + c[7] * x1 * x1
        + c[8] * x2 * x2
}

/// Basic rack factor of one gear, C_B = [1 + 0.5 (1.2 − h_fP/m_n)] [1 − 0.02 (20° − α_n)]
/// (ISO 6336-1; α_n in degrees in the second bracket).
pub fn basic_rack_factor(rack_dedendum_coefficient: f64, pressure_angle: f64) -> f64 {
    (1.0 + 0.5 * (1.2 - rack_dedendum_coefficient))
        * (1.0 - 0.02 * (20.0 - pressure_angle.to_degrees()))
}

/// Gear blank factor C_R = 1 + ln(b_s/b) / (5 e^(s_R/(5 m_n))) with b_s/b clamped to [0.2, 1.2]
/// and s_R/m_n to ≥ 1 (ISO 6336-1); 1 for a solid disc.
pub fn blank_factor(blank: &GearBlank, module: f64) -> f64 {
    match *blank {
        GearBlank::Solid => 1.0,
        GearBlank::Webbed {
            web_ratio,
            rim_thickness,
        } => {
            let bs = web_ratio.clamp(0.2, 1.2);
            let sr = (rim_thickness / module).max(1.0);
            1.0 + bs.ln() / (5.0 * E.powf(sr / 5.0))
        }
    }
}

/// ISO 6336-1 method B single and mesh stiffness of a spur pair (see the module doc).
pub fn method_b(pair: &IsoPair) -> IsoStiffness {
    let q = q_prime(&pair.pinion, &pair.gear);
    let c_th = crate::units::n_per_mm_um(1.0 / q);
    let c_b = 0.5
        * (basic_rack_factor(pair.pinion.rack_dedendum_coefficient, pair.pressure_angle)
            + basic_rack_factor(pair.gear.rack_dedendum_coefficient, pair.pressure_angle));
    let c_r = blank_factor(&pair.blank, pair.module);
    let single = c_th * CORRECTION_FACTOR * c_r * c_b;
    IsoStiffness {
        q_prime: q,
        theoretical_single: c_th,
        basic_rack_factor: c_b,
        blank_factor: c_r,
        single,
        contact_ratio: pair.contact_ratio,
        mesh: single * (0.75 * pair.contact_ratio + 0.25),
    }
}

/// gearcrack's counterparts of the ISO quantities, where one exists.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Counterparts {
    /// Healthy single-pair stiffness k_pair(s_P) at the pitch point per face width (N/m²), ↔ c′.
    pub pitch_point_pair_stiffness: f64,
    /// Contact ratio of the mesh, ↔ ε_α.
    pub contact_ratio: f64,
    /// Mean healthy mesh stiffness K_T per face width (N/m²), ↔ c_γα.
    pub mean_mesh_stiffness: f64,
}

/// One row of the cross-check table.
#[derive(Debug, Clone, PartialEq)]
pub struct IsoRow {
    /// Exactly `c'_th`, `C_B`, `C_R`, `c'`, `epsilon_alpha` or `c_gamma_alpha`.
    pub quantity: &'static str,
    /// True for a stiffness (per face width, N/m²), false for a dimensionless factor.
    pub is_stiffness: bool,
    /// The ISO 6336-1 method B value.
    pub iso: f64,
    /// gearcrack's value, if it has one.
    pub gearcrack: Option<f64>,
}

impl IsoRow {
    /// (gearcrack − ISO)/ISO in %, when gearcrack has a counterpart.
    pub fn difference_percent(&self) -> Option<f64> {
        self.gearcrack.map(|g| (g - self.iso) / self.iso * 100.0)
    }
}

/// The six rows of the cross-check, in order: c′_th, C_B, C_R, c′, ε_α, c_γα.
pub fn rows(iso: &IsoStiffness, ours: &Counterparts) -> Vec<IsoRow> {
    let row = |quantity, is_stiffness, iso, gearcrack| IsoRow {
        quantity,
        is_stiffness,
        iso,
        gearcrack,
    };
    vec![
        row("c'_th", true, iso.theoretical_single, None),
        row("C_B", false, iso.basic_rack_factor, None),
        row("C_R", false, iso.blank_factor, None),
        row(
            "c'",
            true,
            iso.single,
            Some(ours.pitch_point_pair_stiffness),
        ),
        row(
            "epsilon_alpha",
            false,
            iso.contact_ratio,
            Some(ours.contact_ratio),
        ),
        row(
            "c_gamma_alpha",
            true,
            iso.mesh,
            Some(ours.mean_mesh_stiffness),
        ),
    ]
}

/// ISO 6336-1 method B for a modelled pair and gearcrack's counterparts (healthy):
/// k_pair(s_P)/L, the contact ratio, and the mean of K_T over a mesh period per face width,
/// (1/p_b) ∫ k_pair ds / L over [s_A, s_B] (paper eqs. (3)–(4)). gearcrack's gears are solid discs
/// with a bore (C_R = 1); the basic rack dedendum is h_a* + c*.
pub fn cross_check(
    model: &crate::stiffness::StiffnessModel,
    pair: &crate::params::PairParams,
) -> Result<(IsoStiffness, Vec<IsoRow>), crate::stiffness::StiffnessError> {
    let mesh = model.mesh();
    let dedendum = pair.addendum_coefficient + pair.clearance_coefficient;
    let gear = |g: &crate::params::GearParams| IsoGear {
        teeth: g.teeth,
        profile_shift: g.profile_shift,
        rack_dedendum_coefficient: dedendum,
    };
    let iso = method_b(&IsoPair {
        module: pair.module,
        pressure_angle: pair.pressure_angle,
        pinion: gear(&pair.pinion),
        gear: gear(&pair.gear),
        blank: GearBlank::Solid,
        contact_ratio: mesh.contact_ratio(),
    });
    let healthy = model.pair(0.0)?;
    // Composite Simpson rule on 800 intervals of the contact segment.
    let n = 800;
    let (sa, sb) = (mesh.s_a, mesh.s_b);
    let h = (sb - sa) / n as f64;
    let mut integral = 0.0;
    for i in 0..=n {
        let w = if i == 0 || i == n {
            1.0
        } else if i % 2 == 1 {
            4.0
        } else {
            2.0
        };
        integral += w * healthy.at(sa + h * i as f64)?;
    }
    integral *= h / 3.0;
    let width = pair.face_width;
    let ours = Counterparts {
        pitch_point_pair_stiffness: healthy.at(mesh.s_p)? / width,
        contact_ratio: mesh.contact_ratio(),
        mean_mesh_stiffness: integral / mesh.base_pitch / width,
    };
    Ok((iso, rows(&iso, &ours)))
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::units::to_n_per_mm_um;

    fn gear(teeth: u32, x: f64) -> IsoGear {
        IsoGear {
            teeth,
            profile_shift: x,
            rack_dedendum_coefficient: 1.25,
        }
    }

    fn pair(z1: u32, z2: u32, x1: f64, x2: f64, eps: f64) -> IsoPair {
        IsoPair {
            module: 2e-3,
            pressure_angle: 20f64.to_radians(),
            pinion: gear(z1, x1),
            gear: gear(z2, x2),
            blank: GearBlank::Solid,
            contact_ratio: eps,
        }
    }

    fn close(a: f64, b: f64, rel: f64) -> bool {
        (a - b).abs() <= rel * b.abs()
    }

    #[test]
    fn the_papers_pair_has_c_th_16_12() {
        // By hand: q′ = 0.04723 + 0.15551/25 + 0.25791/30 = 0.0620474 mm·µm/N,
        // c′_th = 16.1167; C_B = (1 + 0.5 (1.2 − 1.25)) (1 − 0) = 0.975; C_R = 1 (solid);
        // c′ = 16.1167 · 0.8 · 0.975 = 12.5710; c_γα = 12.5710 (0.75 · 1.63258 + 0.25) = 18.5352.
        let r = method_b(&pair(25, 30, 0.0, 0.0, 1.63258));
        assert!(close(r.q_prime, 0.062_047_4, 1e-6), "{}", r.q_prime);
        let c_th = to_n_per_mm_um(r.theoretical_single);
        assert!(close(c_th, 16.1167, 1e-5), "{c_th}");
        assert_eq!((c_th * 100.0).round() / 100.0, 16.12);
        assert!(close(r.basic_rack_factor, 0.975, 1e-12));
        assert_eq!(r.blank_factor, 1.0);
        assert!(close(to_n_per_mm_um(r.single), 12.5710, 1e-5));
        assert!(close(to_n_per_mm_um(r.mesh), 18.5352, 1e-5));
    }

    #[test]
    fn shifted_pair_uses_each_gears_shift_in_each_term() {
        // z 25/30, x1 = 0.4, x2 = −0.2, by hand:
        // q′ = 0.04723 + 0.0062204 + 0.0085970 − 0.00635·0.4 − 0.11654·0.4/25 − 0.00193·(−0.2)
        //      − 0.24188·(−0.2)/30 + 0.00529·0.16 + 0.00182·0.04 = 0.0605605 → c′_th = 16.5124.
        let r = method_b(&pair(25, 30, 0.4, -0.2, 1.5));
        let c_th = to_n_per_mm_um(r.theoretical_single);
        assert!(close(c_th, 16.5124, 1e-5), "{c_th}");
        // Known slips of public implementations give other numbers, which this test rejects:
        // x1 in the C7 term → 17.9459; x1² in the C9 term → 16.4531.
        for slip in [17.9459, 16.4531] {
            assert!(!close(c_th, slip, 1e-3), "{c_th} equals the slip {slip}");
        }
        // Swapping the gears is not symmetric (C2 ≠ C3, …).
        let swapped = method_b(&pair(30, 25, -0.2, 0.4, 1.5));
        assert!(!close(
            swapped.theoretical_single,
            r.theoretical_single,
            1e-3
        ));
    }

    #[test]
    fn blank_factor_divides_by_the_module_once() {
        // b_s/b = 0.5, s_R = 6 mm, m_n = 2 mm: C_R = 1 + ln 0.5 / (5 e^(3/5)) = 0.923919.
        // Dividing by the module twice (s_R/m_n/(5 m_n) = 0.3) would give 0.897301.
        let blank = GearBlank::Webbed {
            web_ratio: 0.5,
            rim_thickness: 6e-3,
        };
        let c_r = blank_factor(&blank, 2e-3);
        assert!(close(c_r, 0.923_919, 1e-6), "{c_r}");
        assert!(!close(c_r, 0.897_301, 1e-3));
        // the clamps: b_s/b ≥ 0.2, s_R/m_n ≥ 1; a full-width web gives 1
        let thin = blank_factor(
            &GearBlank::Webbed {
                web_ratio: 0.05,
                rim_thickness: 0.1e-3,
            },
            2e-3,
        );
        assert!(close(thin, 1.0 + 0.2f64.ln() / (5.0 * E.powf(0.2)), 1e-12));
        let full = GearBlank::Webbed {
            web_ratio: 1.0,
            rim_thickness: 6e-3,
        };
        assert_eq!(blank_factor(&full, 2e-3), 1.0);
    }

    #[test]
    fn basic_rack_factor_by_hand() {
        // h_fP = 1.4 m, α_n = 25°: (1 + 0.5 (1.2 − 1.4)) (1 − 0.02 (20 − 25)) = 0.9 · 1.1 = 0.99.
        assert!(close(
            basic_rack_factor(1.4, 25f64.to_radians()),
            0.99,
            1e-12
        ));
        assert!(close(
            basic_rack_factor(1.2, 20f64.to_radians()),
            1.0,
            1e-12
        ));
    }

    #[test]
    fn mesh_stiffness_is_c_gamma_alpha_alone() {
        // c_γα = c′ (0.75 ε_α + 0.25); adding c_γβ = 0.85 c_γα (the helical "c_γ" slip) is wrong
        // for the transverse mesh stiffness of a spur pair.
        let r = method_b(&pair(20, 60, 0.0, 0.0, 1.7));
        assert!(close(r.mesh, r.single * (0.75 * 1.7 + 0.25), 1e-15));
        assert!(!close(r.mesh, 1.85 * r.single * (0.75 * 1.7 + 0.25), 1e-3));
        // By hand: q′ = 0.04723 + 0.15551/20 + 0.25791/60 = 0.059304, c′_th = 16.8623,
        // c′ = 13.1526, c_γα = 13.1526 · 1.525 = 20.0577.
        assert!(close(to_n_per_mm_um(r.theoretical_single), 16.8623, 1e-5));
        assert!(close(to_n_per_mm_um(r.mesh), 20.0577, 1e-5));
    }

    #[test]
    fn the_papers_pair_against_gearcrack() {
        let p = crate::experiment::paper();
        let model =
            crate::stiffness::StiffnessModel::new(&p.pair, &p.crack_path, &p.model).unwrap();
        let (iso, rows) = cross_check(&model, &p.pair).unwrap();
        assert!(close(to_n_per_mm_um(iso.theoretical_single), 16.1167, 1e-5));
        // gearcrack: k_pair(s_P) = 2.375e8 N/m, K_T mean 3.443e8 N/m (docs/model.md §2.7), L = 20 mm
        let single = rows[3].gearcrack.unwrap();
        assert!(
            close(to_n_per_mm_um(single), 2.375e8 / 0.02 * 1e-9, 1e-3),
            "{single}"
        );
        let mean = rows[5].gearcrack.unwrap();
        assert!(
            close(to_n_per_mm_um(mean), 3.443e8 / 0.02 * 1e-9, 2e-3),
            "{mean}"
        );
        assert!(close(rows[4].gearcrack.unwrap(), 1.63258, 1e-5));
    }

    #[test]
    fn rows_are_the_six_quantities_with_differences() {
        let r = method_b(&pair(25, 30, 0.0, 0.0, 1.63258));
        let ours = Counterparts {
            pitch_point_pair_stiffness: 1.1875e10,
            contact_ratio: 1.63258,
            mean_mesh_stiffness: 1.7215e10,
        };
        let rows = rows(&r, &ours);
        let names: Vec<_> = rows.iter().map(|r| r.quantity).collect();
        assert_eq!(
            names,
            [
                "c'_th",
                "C_B",
                "C_R",
                "c'",
                "epsilon_alpha",
                "c_gamma_alpha"
            ]
        );
        assert_eq!(rows[0].difference_percent(), None);
        let d = rows[3].difference_percent().unwrap();
        assert!(close(d, (11.875 / 12.5710 - 1.0) * 100.0, 1e-4), "{d}");
        assert!(rows[4].difference_percent().unwrap().abs() < 1e-12);
    }
}
