//! One gear's tooth: derived radii and angles, and the checks that it can be modelled (docs/model.md §0.2, §1.2).

use super::fillet::{BuiltFillet, FlankBase};
use super::profile::{Profile, ProfileSegment};
use super::{GeometryError, involute_function, tip_shortening_coefficient};
use crate::params::{GearParams, PairParams, RootAngle, RootFillet};
use std::f64::consts::{FRAC_PI_2, PI};

/// One gear's tooth: the derived radii and angles of docs/model.md §0.2, and its flank profile.
#[derive(Debug, Clone, PartialEq)]
pub struct ToothGeometry {
    pub teeth: u32,
    pub module: f64,
    /// Generating (standard) pressure angle α0.
    pub pressure_angle: f64,
    /// Profile shift coefficient x.
    pub profile_shift: f64,
    /// Tip shortening k m (m) of the pair, already subtracted from the tip radius.
    pub tip_shortening: f64,
    /// r_p = m Z / 2.
    pub pitch_radius: f64,
    /// r_b = r_p cos α0.
    pub base_radius: f64,
    /// r_a = r_p + (h_a* + x − k) m.
    pub tip_radius: f64,
    /// r_f = r_p − (h_a* + c* − x) m.
    pub root_radius: f64,
    /// Whole depth h_t = r_a − r_f = (2 h_a* + c* − k) m.
    pub whole_depth: f64,
    /// Half tooth angle at the base circle α2 = π/(2Z) + 2 x tan α0 / Z + inv α0.
    pub alpha2: f64,
    /// Which root fillet the profile has.
    pub root_fillet: RootFillet,
    /// Root fillet radius ρ_f of the circular fillet, or the rack tip radius ρ_fP of the
    /// rack-generated one.
    pub fillet_radius: f64,
    /// Radius r_t of the crack start S = r_t (sin α2, cos α2) (docs/model.md §3.1): where the
    /// fillet meets the polar angle α2 of the involute's base point; with a radial flank, the top
    /// of the fillet (its tangency with the radial line). When the fillet never reaches that
    /// angle (large Z), the end of the fillet nearest to it, its foot on the root circle.
    pub fillet_top_radius: f64,
    /// Polar angle β of the crack start from the centre line: α2, or the foot's when the fillet
    /// does not reach α2 (docs/model.md §3.1).
    pub crack_start_angle: f64,
    /// False when no point of the fillet lies at the polar angle α2, so the crack start of
    /// docs/model.md §3.1 is extended to the nearest fillet end (`crack_start_angle` < α2).
    pub crack_start_on_profile: bool,
    /// Polar angle of the fillet foot on the root circle (the circular fillet's centre angle
    /// φ_c = α2 + asin(ρ_f/(r_f+ρ_f)) with a radial flank); the geometric θ_f.
    pub fillet_centre_angle: f64,
    /// Root half angle θ_f used by the fillet-foundation term (geometric or rack-cutter, docs/model.md §2.4).
    pub root_half_angle: f64,
    /// Bore radius r_int.
    pub bore_radius: f64,
    /// Involute parameter of the tip a_tip = sqrt(r_a²/r_b² − 1) − α2 (docs/model.md §1.1).
    pub tip_param: f64,
    /// Involute parameter where the involute starts: −α2 (base circle) with a radial flank,
    /// otherwise at its joint with the fillet.
    pub involute_start_param: f64,
    /// True when the rack-generated fillet cuts into the involute (undercut); the joint is then
    /// a corner.
    pub undercut: bool,
    /// Tooth thickness on the tip circle s_a (m).
    pub tip_thickness: f64,
    profile: Profile,
}

impl ToothGeometry {
    /// Derived geometry of one gear (docs/model.md §0.2, §1.2); `which` names the gear in error messages.
    pub fn new(
        pair: &PairParams,
        gear: &GearParams,
        root_angle: RootAngle,
        which: &str,
    ) -> Result<Self, GeometryError> {
        let named = |e: GeometryError| match e {
            GeometryError::Invalid(msg) => GeometryError::Invalid(format!("{which}: {msg}")),
        };
        let m = pair.module;
        let z = gear.teeth as f64;
        let alpha0 = pair.pressure_angle;
        let (ha, c, x) = (
            pair.addendum_coefficient,
            pair.clearance_coefficient,
            gear.profile_shift,
        );
        let rho = fillet_radius(pair, gear).map_err(named)?;
        let k = tip_shortening_coefficient(pair)?;
        let pitch_radius = m * z / 2.0;
        let base_radius = pitch_radius * alpha0.cos();
        let tip_radius = pitch_radius + (ha + x - k) * m;
        let root_radius = pitch_radius - (ha + c - x) * m;
        let whole_depth = (2.0 * ha + c - k) * m;
        check_root(pair, gear, root_radius).map_err(named)?;
        let alpha2 = PI / (2.0 * z) + involute_function(alpha0) + 2.0 * x * alpha0.tan() / z;
        let base = FlankBase {
            teeth: gear.teeth,
            base_radius,
            pitch_radius,
            root_radius,
            alpha2,
            rho,
        };
        let built = match pair.root_fillet {
            RootFillet::Circular => base.circular()?,
            RootFillet::RackGenerated => base.rack_generated(m, alpha0, ha + c - x)?,
        };
        let tip_param = ((tip_radius / base_radius).powi(2) - 1.0).sqrt() - alpha2;
        let tip_thickness =
            check_flank(pair, gear, &base, &built, tip_radius, tip_param).map_err(named)?;
        let root_half_angle = match root_angle {
            RootAngle::Geometric => built.foot_angle,
            RootAngle::RackCutter => rack_cutter_root_angle(pair, rho, z),
        };
        let bore_radius = bore_radius(gear, root_radius, whole_depth).map_err(named)?;
        let mut segments = built.fillet;
        segments.push(ProfileSegment::Involute {
            base_radius,
            alpha2,
            a_start: built.involute_start,
            a_end: tip_param,
        });
        Ok(Self {
            teeth: gear.teeth,
            module: m,
            pressure_angle: alpha0,
            profile_shift: x,
            tip_shortening: k * m,
            pitch_radius,
            base_radius,
            tip_radius,
            root_radius,
            whole_depth,
            alpha2,
            root_fillet: pair.root_fillet,
            fillet_radius: rho,
            fillet_top_radius: built.crack_start.radius,
            crack_start_angle: built.crack_start.angle,
            crack_start_on_profile: built.crack_start.on_profile,
            fillet_centre_angle: built.foot_angle,
            root_half_angle,
            bore_radius,
            tip_param,
            involute_start_param: built.involute_start,
            undercut: built.undercut,
            tip_thickness,
            profile: Profile { segments },
        })
    }

    /// Involute point (h, y) of the loaded flank at parameter a (docs/model.md §1.1).
    pub fn involute_point(&self, a: f64) -> [f64; 2] {
        let rb = self.base_radius;
        let e = a + self.alpha2;
        [rb * (e * a.cos() - a.sin()), rb * (a.cos() + e * a.sin())]
    }

    /// Radius of the involute point at parameter a: r = R_b sqrt(1 + (a+α2)²) (docs/model.md §1.1).
    pub fn involute_radius(&self, a: f64) -> f64 {
        self.base_radius * (1.0 + (a + self.alpha2).powi(2)).sqrt()
    }

    /// Radius where the involute starts (the base circle when the flank has a radial part).
    pub fn involute_start_radius(&self) -> f64 {
        if self.involute_start_param == -self.alpha2 {
            self.base_radius
        } else {
            self.involute_radius(self.involute_start_param)
        }
    }

    /// Half-thickness at the crack start h_t0 = r_t sin α2 (docs/model.md §0.2), with the polar
    /// angle of S in place of α2 when the fillet does not reach α2 (docs/model.md §3.1).
    pub fn fillet_top_half_thickness(&self) -> f64 {
        self.fillet_top_radius * self.crack_start_angle.sin()
    }

    /// The crack start S = r_t (sin β, cos β) in the tooth frame, β = α2 or the nearest fillet
    /// end's polar angle (docs/model.md §3.1).
    pub fn crack_start(&self) -> [f64; 2] {
        let (s, c) = self.crack_start_angle.sin_cos();
        [self.fillet_top_radius * s, self.fillet_top_radius * c]
    }

    /// The loaded flank from the root circle to the tip (docs/model.md §1.2): the fillet (one or
    /// two segments: circular arc and radial line, circular arc alone, or trochoid), then the
    /// involute, always the last segment. Every tooth that [`ToothGeometry::new`] accepts has one.
    pub fn profile(&self) -> Result<Profile, GeometryError> {
        Ok(self.profile.clone())
    }
}

fn invalid<T>(msg: String) -> Result<T, GeometryError> {
    Err(GeometryError::Invalid(msg))
}

/// The fillet radius ρ of the gear's profile: the circular fillet's ρ_f, or the rack tip radius
/// ρ_fP = coefficient × m of the rack-generated fillet (docs/model.md §1.2), after the checks on
/// the module, face width and profile shift that every tooth needs.
// `!(x > 0.0)` deliberately rejects NaN as well.
#[allow(clippy::neg_cmp_op_on_partial_ord)]
fn fillet_radius(pair: &PairParams, gear: &GearParams) -> Result<f64, GeometryError> {
    let m = pair.module;
    let x = gear.profile_shift;
    if !(m > 0.0) {
        return invalid(format!("the module must be positive (got {m} m)"));
    }
    if !(pair.face_width > 0.0) {
        return invalid(format!(
            "the face width must be positive (got {} m)",
            pair.face_width
        ));
    }
    if !x.is_finite() {
        return invalid(format!("the profile shift must be finite (got {x})"));
    }
    match pair.root_fillet {
        RootFillet::Circular => {
            let rho = gear.fillet_radius;
            if !(rho > 0.0) {
                return invalid(format!(
                    "the root fillet radius must be positive (got {rho} m)"
                ));
            }
            Ok(rho)
        }
        RootFillet::RackGenerated => {
            let rho = pair.rack_tip_radius_coefficient * m;
            if !(rho >= 0.0 && rho.is_finite()) {
                return invalid(format!(
                    "the rack tip radius coefficient must be a finite number ≥ 0 (got {})",
                    pair.rack_tip_radius_coefficient
                ));
            }
            Ok(rho)
        }
    }
}

/// A positive root radius, and no undercut for the circular fillet, which cannot represent it:
/// a standard rack shifted by x m needs Z ≥ 2 (h_a* − x)/sin²α0 (docs/model.md §0.2).
#[allow(clippy::neg_cmp_op_on_partial_ord)]
fn check_root(pair: &PairParams, gear: &GearParams, root_radius: f64) -> Result<(), GeometryError> {
    let z = gear.teeth as f64;
    let (ha, x) = (pair.addendum_coefficient, gear.profile_shift);
    if !(root_radius > 0.0) {
        return invalid(format!(
            "the root radius r_f = {:.4} mm is not positive; use more teeth",
            root_radius * 1e3
        ));
    }
    let sin2 = pair.pressure_angle.sin().powi(2);
    let z_min = 2.0 * (ha - x) / sin2;
    if pair.root_fillet == RootFillet::Circular && z < z_min.ceil() - 1e-9 {
        return invalid(format!(
            "{} teeth with profile shift x = {x} is too few for a non-undercut tooth: need Z ≥ 2 (h_a* − x)/sin²α0 = {:.2}, i.e. at least {} \
             (or a profile shift x ≥ h_a* − Z sin²α0 / 2 = {:.3}, or model.root_fillet: rack_generated, which models the undercut)",
            gear.teeth,
            z_min,
            z_min.ceil() as u32,
            ha - z * sin2 / 2.0
        ));
    }
    Ok(())
}

/// The built flank fits the tooth: the fillets of neighbouring teeth don't overlap, an involute
/// flank remains below the tip, and the tip is not pointed (s_a > 0.2 m). Returns the tip
/// thickness s_a = 2 r_a (α2 − inv α_a) (docs/model.md §0.2).
#[allow(clippy::neg_cmp_op_on_partial_ord)]
fn check_flank(
    pair: &PairParams,
    gear: &GearParams,
    base: &FlankBase,
    built: &BuiltFillet,
    tip_radius: f64,
    tip_param: f64,
) -> Result<f64, GeometryError> {
    let z = gear.teeth as f64;
    let m = pair.module;
    let (base_radius, alpha2) = (base.base_radius, base.alpha2);
    if built.foot_angle > PI / z {
        return invalid(format!(
            "the root fillet (radius {:.4} mm) reaches the root circle at {:.4}° from the tooth centre line, beyond half the angular pitch 180°/Z = {:.4}°: \
             the fillets of neighbouring teeth overlap; use a smaller fillet radius",
            base.rho * 1e3,
            built.foot_angle.to_degrees(),
            180.0 / z
        ));
    }
    if !(built.involute_start < tip_param) {
        let start: f64 = base_radius * (1.0 + (built.involute_start + alpha2).powi(2)).sqrt();
        return invalid(format!(
            "the involute would start at r = {:.4} mm, at or above the tip circle r_a = {:.4} mm: no involute flank is left",
            start * 1e3,
            tip_radius * 1e3
        ));
    }
    let tip_pressure = (base_radius / tip_radius).acos();
    let tip_thickness = 2.0 * tip_radius * (alpha2 - involute_function(tip_pressure));
    if !(tip_thickness > 0.2 * m) {
        return invalid(format!(
            "the tooth is pointed: tip thickness s_a = {:.4} mm ≤ 0.2 m = {:.4} mm (profile shift x = {}); use a smaller profile shift",
            tip_thickness * 1e3,
            0.2 * m * 1e3,
            gear.profile_shift
        ));
    }
    Ok(tip_thickness)
}

/// θ_f from the rack cutter (docs/model.md §2.4):
/// [π/2 + 2 tan α0 (h* − ρ*) + 2 ρ*/cos α0] / Z with h* = h_a* + c*, ρ* = ρ/m.
fn rack_cutter_root_angle(pair: &PairParams, rho: f64, z: f64) -> f64 {
    let alpha0 = pair.pressure_angle;
    let h_star = pair.addendum_coefficient + pair.clearance_coefficient;
    let rc_star = rho / pair.module;
    (FRAC_PI_2 + 2.0 * alpha0.tan() * (h_star - rc_star) + 2.0 * rc_star / alpha0.cos()) / z
}

/// The bore radius r_int: given, or r_f − m_B h_t from the backup ratio (docs/model.md §0.2);
/// positive and below the root circle.
#[allow(clippy::neg_cmp_op_on_partial_ord)]
fn bore_radius(
    gear: &GearParams,
    root_radius: f64,
    whole_depth: f64,
) -> Result<f64, GeometryError> {
    let bore = gear
        .bore_radius
        .unwrap_or(root_radius - gear.backup_ratio * whole_depth);
    if !(bore > 0.0) {
        return invalid(format!(
            "the bore radius r_int = r_f − m_B h_t = {:.4} mm is not positive; lower the backup ratio",
            bore * 1e3
        ));
    }
    if bore >= root_radius {
        return invalid(format!(
            "the bore radius {:.4} mm must be smaller than the root radius {:.4} mm",
            bore * 1e3,
            root_radius * 1e3
        ));
    }
    Ok(bore)
}
