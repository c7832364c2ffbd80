//! The compliance terms: elastic constants, Hertz and the Sainsot fillet foundation
//! (docs/model.md §2.1, §2.3, §2.4, §2.6), and the compliances of a tooth and of a pair.

use crate::geometry::ToothGeometry;
use crate::params::Elasticity;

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
