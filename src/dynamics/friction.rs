//! Static loads, load sharing and tooth friction (paper eqs. (5)–(14); docs/model.md §4.1–4.3).
//!
//! Frame of paper Fig. 21 used here (docs/model.md §4.3): origin at F (tangency of the line of action with
//! the pinion base circle), `y` along the line of action from F towards I, `x` perpendicular to it
//! with `x̂` = direction F → O1 (the pinion centre lies on the +x side). A contact at position s
//! is the point (0, s). Moments are positive in each gear's own sense of rotation (θ1, θ2).

use crate::geometry::MeshGeometry;
use crate::stiffness::PairContact;

/// Static normal load on the line of action, F_N = F_T / cos α0 with F_T = T_p / R_p
/// (paper eqs. (6)–(7)); equals T_p / R_b1 (docs/model.md §4.1).
pub fn static_normal_load(input_torque: f64, pitch_radius: f64, pressure_angle: f64) -> f64 {
    let transmitted = input_torque / pitch_radius;
    transmitted / pressure_angle.cos()
}

/// Load sharing ratio of each pair in contact, paper eq. (9): 1 in single contact,
/// LSR_i = K_e,i / (K_e,1 + K_e,2) in double contact (K_e = pair stiffness, eq. (3)).
/// Unused slots are 0.
pub fn load_sharing(contacts: &[PairContact]) -> [f64; 2] {
    match contacts {
        [_] => [1.0, 0.0],
        [a, b] => {
            let sum = a.k + b.k;
            [a.k / sum, b.k / sum]
        }
        _ => [0.0, 0.0],
    }
}

/// The points O1, O2, F, I of paper Fig. 21 in the line-of-action frame (module doc).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ContactFrame {
    /// Pinion centre O1 = (R_b1, 0).
    pub o1: [f64; 2],
    /// Gear centre O2 = (−R_b2, L_FI).
    pub o2: [f64; 2],
    /// Tangency point F with the pinion base circle, the origin.
    pub f: [f64; 2],
    /// Tangency point I with the gear base circle, (0, L_FI).
    pub i: [f64; 2],
}

impl ContactFrame {
    /// The frame of a mesh (docs/model.md §1.3: L_FI = a sin α0, O1F and O2I perpendicular to the LOA).
    pub fn new(mesh: &MeshGeometry) -> Self {
        Self {
            o1: [mesh.pinion.base_radius, 0.0],
            o2: [-mesh.gear.base_radius, mesh.l_fi],
            f: [0.0, 0.0],
            i: [0.0, mesh.l_fi],
        }
    }

    /// The contact point at distance s from F along the line of action.
    pub fn contact_point(&self, s: f64) -> [f64; 2] {
        [0.0, s]
    }
}

fn sub(a: [f64; 2], b: [f64; 2]) -> [f64; 2] {
    [a[0] - b[0], a[1] - b[1]]
}

fn dot(a: [f64; 2], b: [f64; 2]) -> f64 {
    a[0] * b[0] + a[1] * b[1]
}

fn norm(a: [f64; 2]) -> f64 {
    dot(a, a).sqrt()
}

/// Moment arm |OC| sin ∠(OC, OT) of a contact point C about the centre O, with T the tangency
/// point of the same gear: the angle from the dot product, paper eq. (10) with the bracket of
/// docs/model.md P20, φ = arccos[(OC·OT) / (‖OT‖ ‖OC‖)], then the arm of eqs. (11)–(14).
fn arm(centre: [f64; 2], tangency: [f64; 2], contact: [f64; 2]) -> f64 {
    let oc = sub(contact, centre);
    let ot = sub(tangency, centre);
    let cos_phi = (dot(oc, ot) / (norm(ot) * norm(oc))).clamp(-1.0, 1.0);
    norm(oc) * cos_phi.acos().sin()
}

/// Friction moment arms (pinion, gear) of a contact at position s on the line of action, computed
/// literally from the contact geometry, paper eqs. (10)–(14): pinion FG = |O1G| sin φ1 with
/// φ1 = ∠(O1G, O1F), gear IG = |O2G| sin φ4 with φ4 = ∠(O2G, O2I). They equal s and L_FI − s
/// (docs/model.md §4.3).
pub fn moment_arms(mesh: &MeshGeometry, s: f64) -> (f64, f64) {
    let frame = ContactFrame::new(mesh);
    let g = frame.contact_point(s);
    (arm(frame.o1, frame.f, g), arm(frame.o2, frame.i, g))
}

/// Sliding sign λ of a contact at s (docs/model.md §4.3): +1 in approach (s < s_P), −1 in recess
/// (s > s_P), 0 at the pitch point itself, where the nominal sliding velocity vanishes.
pub fn sliding_sign(mesh: &MeshGeometry, s: f64) -> f64 {
    if s < mesh.s_p {
        1.0
    } else if s > mesh.s_p {
        -1.0
    } else {
        0.0
    }
}

/// Friction forces and moments on both gears (docs/model.md §4.3). Forces along `x` (N), moments in each
/// gear's sense of rotation (N m).
#[derive(Debug, Clone, Copy, Default, PartialEq)]
pub struct FrictionLoads {
    /// x-force on the pinion F1.
    pub f1: f64,
    /// x-force on the gear F2 = −F1.
    pub f2: f64,
    /// Moment on the pinion M1 (θ1 sense).
    pub m1: f64,
    /// Moment on the gear M2 (θ2 sense).
    pub m2: f64,
}

/// What friction needs to know about the geometry of one contact: its sliding sign and its
/// moment arms (docs/model.md §4.3, paper eqs. (10)–(14)).
#[derive(Debug, Clone, Copy, Default, PartialEq)]
pub struct ContactArms {
    /// Sliding sign λ ([`sliding_sign`]).
    pub sign: f64,
    /// Pinion arm X_1 = FG ([`moment_arms`]).
    pub pinion: f64,
    /// Gear arm X_2 = IG ([`moment_arms`]).
    pub gear: f64,
}

impl ContactArms {
    /// Sign and literal moment arms of a contact at position s.
    pub fn new(mesh: &MeshGeometry, s: f64) -> Self {
        let (pinion, gear) = moment_arms(mesh, s);
        Self {
            sign: sliding_sign(mesh, s),
            pinion,
            gear,
        }
    }

    /// Signs and arms of up to two contacts at the positions `s` (unused slots default).
    pub fn of(mesh: &MeshGeometry, s: impl IntoIterator<Item = f64>) -> [Self; 2] {
        let mut arms = [Self::default(); 2];
        for (a, s) in arms.iter_mut().zip(s) {
            *a = Self::new(mesh, s);
        }
        arms
    }
}

/// Friction of the pairs in contact, docs/model.md §4.3 with paper eq. (8): per pair F_f,i = μ LSR_i N
/// (N = `normal_load`: the static F_N by default, docs/model.md P2), F1 = Σ λ_i F_f,i, F2 = −F1,
/// M1 = Σ λ_i F_f,i X_1,i, M2 = −Σ λ_i F_f,i X_2,i with the arms X of paper eqs. (10)–(14).
pub fn friction(
    mesh: &MeshGeometry,
    mu: f64,
    normal_load: f64,
    contacts: &[PairContact],
) -> FrictionLoads {
    let arms = ContactArms::of(mesh, contacts.iter().map(|c| c.s));
    friction_with_arms(mu, normal_load, contacts, &arms)
}

/// [`friction`] with the sign and arms of each contact already known (`arms[i]` belongs to
/// `contacts[i]`), docs/model.md §4.3 and paper eq. (8).
pub fn friction_with_arms(
    mu: f64,
    normal_load: f64,
    contacts: &[PairContact],
    arms: &[ContactArms],
) -> FrictionLoads {
    let lsr = load_sharing(contacts);
    let mut out = FrictionLoads::default();
    for (a, share) in arms.iter().zip(lsr).take(contacts.len()) {
        let force = a.sign * mu * share * normal_load;
        out.f1 += force;
        out.m1 += force * a.pinion;
        out.m2 -= force * a.gear;
    }
    out.f2 = -out.f1;
    out
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::geometry::tests::paper_pair;
    use crate::params::RootAngle;

    fn mesh() -> MeshGeometry {
        MeshGeometry::new(&paper_pair(), RootAngle::Geometric).unwrap()
    }

    fn contact(s: f64, k: f64) -> PairContact {
        PairContact { tooth: 0, s, k }
    }

    #[test]
    fn static_load_matches_model_4_1() {
        let p = paper_pair();
        let f_n = static_normal_load(50.0, 25e-3, p.pressure_angle);
        assert!((f_n - 2128.36).abs() < 0.01, "{f_n}");
        // F_N = T1 / R_b1
        let m = mesh();
        assert!((f_n - 50.0 / m.pinion.base_radius).abs() < 1e-9 * f_n);
    }

    #[test]
    fn moment_arms_are_the_distances_along_the_line_of_action() {
        let m = mesh();
        let n = 2001;
        for i in 0..n {
            let s = m.s_a + (m.s_b - m.s_a) * i as f64 / (n - 1) as f64;
            let (a1, a2) = moment_arms(&m, s);
            assert!((a1 - s).abs() <= 1e-12 * s, "pinion arm {a1} vs s = {s}");
            assert!(
                (a2 - (m.l_fi - s)).abs() <= 1e-12 * (m.l_fi - s),
                "gear arm {a2} vs L_FI − s = {}",
                m.l_fi - s
            );
        }
    }

    #[test]
    fn frame_has_the_standard_centre_distance() {
        let m = mesh();
        let fr = ContactFrame::new(&m);
        let d = norm(sub(fr.o2, fr.o1));
        assert!((d - m.centre_distance).abs() < 1e-15);
        // O1F and O2I are perpendicular to the line of action (the y axis).
        assert_eq!(sub(fr.f, fr.o1)[1], 0.0);
        assert_eq!(sub(fr.i, fr.o2)[1], 0.0);
    }

    #[test]
    fn load_sharing_sums_to_one() {
        assert_eq!(load_sharing(&[contact(5e-3, 2e8)]), [1.0, 0.0]);
        let l = load_sharing(&[contact(5e-3, 1.5e8), contact(11e-3, 2.5e8)]);
        assert!((l[0] - 0.375).abs() < 1e-15 && (l[1] - 0.625).abs() < 1e-15);
        assert_eq!(load_sharing(&[]), [0.0, 0.0]);
    }

    #[test]
    fn friction_reverses_at_the_pitch_point() {
        let m = mesh();
        let before = friction(&m, 0.06, 2128.36, &[contact(m.s_p - 1e-4, 2e8)]);
        let after = friction(&m, 0.06, 2128.36, &[contact(m.s_p + 1e-4, 2e8)]);
        let at = friction(&m, 0.06, 2128.36, &[contact(m.s_p, 2e8)]);
        assert!(before.f1 > 0.0 && after.f1 < 0.0);
        assert!((before.f1 - 0.06 * 2128.36).abs() < 1e-9);
        assert_eq!(before.f2, -before.f1);
        assert_eq!(at, FrictionLoads::default());
    }
}
