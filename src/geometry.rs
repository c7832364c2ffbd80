//! Involute tooth geometry, line of action and contact kinematics (paper §2, docs/model.md §0.2, §1).
//!
//! Tooth frame: origin at the gear centre, `y` along the tooth centre line towards the tip, `h` the
//! distance from the centre line. The loaded flank is the `+h` side. All lengths in m, angles in rad.
//!
//! Beyond the paper's standard pair (docs/model.md §0.2, §1.2): profile shift x per gear (tooth
//! thickness, root and tip radii, working pressure angle and centre distance for zero backlash, the
//! tip shortening that keeps the standard clearance), and two root fillets: the paper's circular
//! arc (to a radial flank when it ends below the base circle, otherwise straight to the involute)
//! and the trochoid a rack with a rounded tip cuts (with undercut where it occurs).

use crate::params::{PairParams, RootAngle, RootFillet};
use std::f64::consts::{FRAC_PI_2, PI};

/// Why a gear or a gear pair cannot be modelled.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum GeometryError {
    /// A condition on the inputs is violated; the message states it with numbers.
    #[error("{0}")]
    Invalid(String),
}

/// inv α = tan α − α, the involute function.
pub fn involute_function(alpha: f64) -> f64 {
    alpha.tan() - alpha
}

/// The angle α ∈ (0, π/2) with inv α = `value` > 0 (Newton's method from α = (3 v)^(1/3), which
/// lies above the root, so the iteration decreases monotonically onto it).
pub fn inverse_involute(value: f64) -> Option<f64> {
    if !(value.is_finite() && value > 0.0) {
        return None;
    }
    let mut a = (3.0 * value).cbrt().min(1.55);
    for _ in 0..100 {
        let t = a.tan();
        let step = (t - a - value) / (t * t);
        a -= step;
        if step.abs() <= 1e-16 * a {
            break;
        }
    }
    (a > 0.0 && a < FRAC_PI_2).then_some(a)
}

/// Working pressure angle of a pair without backlash (docs/model.md §0.2):
/// inv α_w = inv α0 + 2 tan α0 (x1 + x2)/(z1 + z2). Exactly α0 when x1 + x2 = 0.
pub fn working_pressure_angle(
    alpha0: f64,
    teeth: (u32, u32),
    shifts: (f64, f64),
) -> Result<f64, GeometryError> {
    let sum = shifts.0 + shifts.1;
    if sum == 0.0 {
        return Ok(alpha0);
    }
    let z = (teeth.0 + teeth.1) as f64;
    let target = involute_function(alpha0) + 2.0 * alpha0.tan() * sum / z;
    inverse_involute(target).ok_or_else(|| {
        GeometryError::Invalid(format!(
            "pair {}/{}: the profile shifts x1 + x2 = {sum} give inv α_w = {target:.6} ≤ 0: no working pressure angle; use a larger shift sum",
            teeth.0, teeth.1
        ))
    })
}

/// Working centre distance a_w = a cos α0 / cos α_w of a pair without backlash (docs/model.md
/// §0.2), a = r_p1 + r_p2; exactly a when α_w = α0.
fn working_centre_distance(standard: f64, alpha0: f64, alpha_w: f64) -> f64 {
    if alpha_w == alpha0 {
        standard
    } else {
        standard * alpha0.cos() / alpha_w.cos()
    }
}

/// Tip shortening coefficient k = (x1 + x2) − (a_w − a)/m ≥ 0 that keeps the standard clearance
/// c* m of a shifted pair at its working centre distance (docs/model.md §0.2), for either sign of
/// x1 + x2 (a_w − a < (x1 + x2) m in both cases); 0 without shift.
pub fn tip_shortening_coefficient(pair: &PairParams) -> Result<f64, GeometryError> {
    let (x1, x2) = (pair.pinion.profile_shift, pair.gear.profile_shift);
    if x1 + x2 == 0.0 {
        return Ok(0.0);
    }
    let alpha0 = pair.pressure_angle;
    let alpha_w = working_pressure_angle(alpha0, (pair.pinion.teeth, pair.gear.teeth), (x1, x2))?;
    let a = pair.module * (pair.pinion.teeth + pair.gear.teeth) as f64 / 2.0;
    let a_w = working_centre_distance(a, alpha0, alpha_w);
    Ok((x1 + x2 - (a_w - a) / pair.module).max(0.0))
}

/// Largest number of teeth whose circular root fillet of radius ρ_f still ends on a radial flank
/// below the base circle (the paper's tooth, docs/model.md §0.2, §1.2): r_t < r_b with
/// r_t² = (r_f + ρ_f)² − ρ_f², r_f = m (Z/2 − h_a* − c* + x), r_b = m Z cos α0 / 2. Above it the
/// fillet meets the involute directly. `None` when even the largest count checked (10 000) has a
/// radial flank.
pub fn max_teeth_with_radial_flank(
    module: f64,
    pressure_angle: f64,
    dedendum_coefficient: f64,
    profile_shift: f64,
    fillet_radius: f64,
) -> Option<u32> {
    let radial = |z: u32| {
        let rf = module * (z as f64 / 2.0 - dedendum_coefficient + profile_shift);
        let rb = module * z as f64 * pressure_angle.cos() / 2.0;
        (rf + fillet_radius).powi(2) - fillet_radius.powi(2) < rb * rb
    };
    // from the smallest tooth count with a positive root radius
    let first = (2.0 * (dedendum_coefficient - profile_shift))
        .floor()
        .max(0.0) as u32
        + 1;
    (first..=10_000)
        .take_while(|&z| radial(z))
        .last()
        .filter(|&z| z < 10_000)
}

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
    /// angle, the top of the fillet (see `crack_start_on_profile`).
    pub fillet_top_radius: f64,
    /// False when no point of the fillet lies at the polar angle α2, so the crack start of
    /// docs/model.md §3.1 is not on the tooth (cracked teeth of this gear are refused).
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
    // `!(x > 0.0)` deliberately rejects NaN as well.
    #[allow(clippy::neg_cmp_op_on_partial_ord)]
    pub fn new(
        pair: &PairParams,
        gear: &crate::params::GearParams,
        root_angle: RootAngle,
        which: &str,
    ) -> Result<Self, GeometryError> {
        let m = pair.module;
        let z = gear.teeth as f64;
        let alpha0 = pair.pressure_angle;
        let ha = pair.addendum_coefficient;
        let c = pair.clearance_coefficient;
        let x = gear.profile_shift;
        let invalid = |msg: String| Err(GeometryError::Invalid(format!("{which}: {msg}")));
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
        let kind = pair.root_fillet;
        let rho = match kind {
            RootFillet::Circular => gear.fillet_radius,
            RootFillet::RackGenerated => pair.rack_tip_radius_coefficient * m,
        };
        if kind == RootFillet::Circular && !(rho > 0.0) {
            return invalid(format!(
                "the root fillet radius must be positive (got {} m)",
                gear.fillet_radius
            ));
        }
        if kind == RootFillet::RackGenerated && !(rho >= 0.0 && rho.is_finite()) {
            return invalid(format!(
                "the rack tip radius coefficient must be a finite number ≥ 0 (got {})",
                pair.rack_tip_radius_coefficient
            ));
        }
        let k = tip_shortening_coefficient(pair)?;
        let pitch_radius = m * z / 2.0;
        let base_radius = pitch_radius * alpha0.cos();
        let tip_radius = pitch_radius + (ha + x - k) * m;
        let root_radius = pitch_radius - (ha + c - x) * m;
        let whole_depth = (2.0 * ha + c - k) * m;
        if !(root_radius > 0.0) {
            return invalid(format!(
                "the root radius r_f = {:.4} mm is not positive; use more teeth",
                root_radius * 1e3
            ));
        }
        // Minimum number of teeth without undercut for a standard rack shifted by x m:
        // Z ≥ 2 (h_a* − x)/sin²α0. The circular-fillet model cannot represent undercut.
        let sin2 = alpha0.sin().powi(2);
        let z_min = 2.0 * (ha - x) / sin2;
        if kind == RootFillet::Circular && z < z_min.ceil() - 1e-9 {
            return invalid(format!(
                "{} teeth with profile shift x = {x} is too few for a non-undercut tooth: need Z ≥ 2 (h_a* − x)/sin²α0 = {:.2}, i.e. at least {} \
                 (or a profile shift x ≥ h_a* − Z sin²α0 / 2 = {:.3}, or model.root_fillet: rack_generated, which models the undercut)",
                gear.teeth,
                z_min,
                z_min.ceil() as u32,
                ha - z * sin2 / 2.0
            ));
        }
        let alpha2 = PI / (2.0 * z) + involute_function(alpha0) + 2.0 * x * alpha0.tan() / z;
        let base = FlankBase {
            teeth: gear.teeth,
            base_radius,
            pitch_radius,
            root_radius,
            alpha2,
            rho,
        };
        let built = match kind {
            RootFillet::Circular => base.circular()?,
            RootFillet::RackGenerated => base.rack_generated(m, alpha0, ha + c - x)?,
        };
        if built.foot_angle > PI / z {
            return invalid(format!(
                "the root fillet (radius {:.4} mm) reaches the root circle at {:.4}° from the tooth centre line, beyond half the angular pitch 180°/Z = {:.4}°: \
                 the fillets of neighbouring teeth overlap; use a smaller fillet radius",
                rho * 1e3,
                built.foot_angle.to_degrees(),
                180.0 / z
            ));
        }
        let tip_param = ((tip_radius / base_radius).powi(2) - 1.0).sqrt() - alpha2;
        if !(built.involute_start < tip_param) {
            return invalid(format!(
                "the involute would start at r = {:.4} mm, at or above the tip circle r_a = {:.4} mm: no involute flank is left",
                base_radius * (1.0 + (built.involute_start + alpha2).powi(2)).sqrt() * 1e3,
                tip_radius * 1e3
            ));
        }
        let tip_pressure = (base_radius / tip_radius).acos();
        let tip_thickness = 2.0 * tip_radius * (alpha2 - involute_function(tip_pressure));
        if !(tip_thickness > 0.2 * m) {
            return invalid(format!(
                "the tooth is pointed: tip thickness s_a = {:.4} mm ≤ 0.2 m = {:.4} mm (profile shift x = {x}); use a smaller profile shift",
                tip_thickness * 1e3,
                0.2 * m * 1e3
            ));
        }
        let root_half_angle = match root_angle {
            RootAngle::Geometric => built.foot_angle,
            RootAngle::RackCutter => {
                let h_star = ha + c;
                let rc_star = rho / m;
                (FRAC_PI_2 + 2.0 * alpha0.tan() * (h_star - rc_star) + 2.0 * rc_star / alpha0.cos())
                    / z
            }
        };
        let bore_radius = gear
            .bore_radius
            .unwrap_or(root_radius - gear.backup_ratio * whole_depth);
        if !(bore_radius > 0.0) {
            return invalid(format!(
                "the bore radius r_int = r_f − m_B h_t = {:.4} mm is not positive; lower the backup ratio",
                bore_radius * 1e3
            ));
        }
        if bore_radius >= root_radius {
            return invalid(format!(
                "the bore radius {:.4} mm must be smaller than the root radius {:.4} mm",
                bore_radius * 1e3,
                root_radius * 1e3
            ));
        }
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
            root_fillet: kind,
            fillet_radius: rho,
            fillet_top_radius: built.crack_start_radius,
            crack_start_on_profile: built.crack_start_on_profile,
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

    /// Half-thickness at the crack start h_t0 = r_t sin α2 (docs/model.md §0.2).
    pub fn fillet_top_half_thickness(&self) -> f64 {
        self.fillet_top_radius * self.alpha2.sin()
    }

    /// The loaded flank from the root circle to the tip (docs/model.md §1.2): the fillet (one or
    /// two segments: circular arc and radial line, circular arc alone, or trochoid), then the
    /// involute, always the last segment. Every tooth that [`ToothGeometry::new`] accepts has one.
    pub fn profile(&self) -> Result<Profile, GeometryError> {
        Ok(self.profile.clone())
    }
}

/// What the fillet builders need of one gear.
struct FlankBase {
    teeth: u32,
    base_radius: f64,
    pitch_radius: f64,
    root_radius: f64,
    alpha2: f64,
    rho: f64,
}

/// The fillet part of a flank and where the involute starts.
struct BuiltFillet {
    fillet: Vec<ProfileSegment>,
    involute_start: f64,
    foot_angle: f64,
    crack_start_radius: f64,
    crack_start_on_profile: bool,
    undercut: bool,
}

impl FlankBase {
    /// Polar angle of a tooth-frame point from the centre line.
    fn polar(p: [f64; 2]) -> f64 {
        p[0].atan2(p[1])
    }

    /// Radius of the point of `seg` at the polar angle α2 (the crack start), if the segment
    /// reaches it: bisection on the polar angle between the segment's ends.
    fn crack_start(&self, seg: &ProfileSegment) -> Option<f64> {
        let (u0, u1) = seg.range();
        let g = |u: f64| Self::polar(seg.point(u)) - self.alpha2;
        if g(u0) * g(u1) > 0.0 {
            return None;
        }
        let p = seg.point(crate::numerics::bisect(g, u0, u1));
        Some(p[0].hypot(p[1]))
    }

    /// The circular fillet of radius ρ_f tangent to the root circle (docs/model.md §1.2): tangent
    /// to the radial line at the polar angle α2 when it ends below the base circle (the paper's
    /// tooth), otherwise tangent to the involute itself. Its centre is then P(a_t) + ρ_f n(a_t),
    /// n = (cos a, sin a) the involute's outward normal, at distance sqrt((R_b e + ρ_f)² + R_b²)
    /// from the gear centre; setting that to r_f + ρ_f gives e_t = (sqrt((r_f+ρ_f)² − R_b²) − ρ_f)/R_b,
    /// a_t = e_t − α2.
    fn circular(&self) -> Result<BuiltFillet, GeometryError> {
        let (rho, rb, a2) = (self.rho, self.base_radius, self.alpha2);
        let rc = self.root_radius + rho;
        let delta_phi = (rho / rc).asin();
        let radial_top = rc * delta_phi.cos();
        if radial_top < rb {
            let phi_c = a2 + delta_phi;
            return Ok(BuiltFillet {
                fillet: vec![
                    ProfileSegment::Fillet {
                        centre: [rc * phi_c.sin(), rc * phi_c.cos()],
                        radius: rho,
                        psi_start: -FRAC_PI_2 - phi_c,
                        psi_end: -PI - a2,
                    },
                    ProfileSegment::Radial {
                        angle: a2,
                        r_start: radial_top,
                        r_end: rb,
                    },
                ],
                involute_start: -a2,
                foot_angle: phi_c,
                crack_start_radius: radial_top,
                crack_start_on_profile: true,
                undercut: false,
            });
        }
        let e_t = ((rc * rc - rb * rb).sqrt() - rho) / rb;
        let a_t = e_t - a2;
        let p = [
            rb * (e_t * a_t.cos() - a_t.sin()),
            rb * (a_t.cos() + e_t * a_t.sin()),
        ];
        let centre = [p[0] + rho * a_t.cos(), p[1] + rho * a_t.sin()];
        let phi_c = Self::polar(centre);
        let fillet = ProfileSegment::Fillet {
            centre,
            radius: rho,
            psi_start: -FRAC_PI_2 - phi_c,
            psi_end: a_t - PI,
        };
        let start = self.crack_start(&fillet);
        Ok(BuiltFillet {
            crack_start_radius: start.unwrap_or(p[0].hypot(p[1])),
            crack_start_on_profile: start.is_some(),
            fillet: vec![fillet],
            involute_start: a_t,
            foot_angle: phi_c,
            undercut: false,
        })
    }

    /// The fillet the tip circle of a rack cuts (docs/model.md §1.2): the rack of pressure angle
    /// α0 and tip radius ρ = ρ_fP, its tip line `dedendum` = (h_a* + c* − x) m inside the rolling
    /// line, rolls on the pitch circle. See [`ProfileSegment::Trochoid`]. Without undercut the
    /// trochoid meets the involute tangentially where the rack flank meets its tip radius;
    /// with undercut (the rack flank's lowest straight point deeper than r_p sin²α0) the trochoid
    /// cuts the involute and the profile follows the trochoid up to the crossing.
    fn rack_generated(
        &self,
        m: f64,
        alpha0: f64,
        dedendum: f64,
    ) -> Result<BuiltFillet, GeometryError> {
        let (rho, rp, rb, a2) = (self.rho, self.pitch_radius, self.base_radius, self.alpha2);
        let tan = alpha0.tan();
        // The tooth's half thickness on the pitch circle, r_p (α2 − inv α0).
        let half_thickness = rp * (a2 - involute_function(alpha0));
        let v_c = dedendum * m - rho;
        let u_c = half_thickness + v_c * tan + rho / alpha0.cos();
        if v_c <= 0.0 {
            return Err(GeometryError::Invalid(format!(
                "the profile shift puts the centre of the rack tip radius outside the pitch circle \
                 ((h_a* + c* − x) m = {:.4} mm ≤ ρ_fP = {:.4} mm): not modelled; use a smaller profile shift",
                dedendum * m * 1e3,
                rho * 1e3
            )));
        }
        if u_c > PI * m / 2.0 + 1e-12 * m {
            return Err(GeometryError::Invalid(format!(
                "the rack tip radius {:.4} mm does not fit on the rack tooth tip (need a smaller rack_tip_radius_coefficient)",
                rho * 1e3
            )));
        }
        let beta_end = PI - alpha0;
        let seg = |b_end: f64| ProfileSegment::Trochoid {
            pitch_radius: rp,
            centre_u: u_c,
            centre_v: v_c,
            radius: rho,
            beta_start: FRAC_PI_2,
            beta_end: b_end,
        };
        let full = seg(beta_end);
        let radius = |b: f64| {
            let p = full.point(b);
            p[0].hypot(p[1])
        };
        let involute_param = |r: f64| ((r / rb).powi(2) - 1.0).max(0.0).sqrt() - a2;
        let v_lim = v_c + rho * alpha0.sin();
        let undercut = v_lim > rp * alpha0.sin().powi(2) * (1.0 + 1e-12);
        let (b_end, involute_start) = if !undercut {
            (beta_end, involute_param(radius(beta_end)))
        } else {
            // g(β) = polar angle of the trochoid − that of the involute at the same radius; the
            // trochoid is the boundary where it lies inside (g < 0), up to the last crossing.
            let g = |b: f64| {
                let p = full.point(b);
                let r = p[0].hypot(p[1]);
                if r < rb {
                    return -1.0;
                }
                Self::polar(p) - (a2 - involute_function((rb / r).acos()))
            };
            const SAMPLES: usize = 400;
            let at = |i: usize| FRAC_PI_2 + (beta_end - FRAC_PI_2) * i as f64 / SAMPLES as f64;
            let Some(i) = (0..SAMPLES)
                .rev()
                .find(|&i| g(at(i)) <= 0.0 && g(at(i + 1)) > 0.0)
            else {
                return Err(GeometryError::Invalid(format!(
                    "{} teeth: the rack-cut trochoid does not meet the involute (undercut too deep); use a positive profile shift",
                    self.teeth
                )));
            };
            let b = crate::numerics::bisect(g, at(i), at(i + 1));
            (b, involute_param(radius(b)))
        };
        let fillet = seg(b_end);
        let start = self.crack_start(&fillet);
        let top = fillet.point(b_end);
        Ok(BuiltFillet {
            crack_start_radius: start.unwrap_or(top[0].hypot(top[1])),
            crack_start_on_profile: start.is_some(),
            fillet: vec![fillet],
            involute_start,
            foot_angle: u_c / rp,
            undercut,
        })
    }
}

/// One smooth piece of the loaded flank, with its own parameter u ∈ [start, end] running from the
/// root towards the tip.
#[derive(Debug, Clone, PartialEq)]
pub enum ProfileSegment {
    /// Circle arc: P(ψ) = centre + radius (cos ψ, sin ψ), ψ from `psi_start` to `psi_end` (decreasing).
    Fillet {
        centre: [f64; 2],
        radius: f64,
        psi_start: f64,
        psi_end: f64,
    },
    /// Radial line at polar angle `angle` from the centre line: P(r) = r (sin angle, cos angle).
    Radial {
        angle: f64,
        r_start: f64,
        r_end: f64,
    },
    /// Involute of docs/model.md §1.1 with parameter a.
    Involute {
        base_radius: f64,
        alpha2: f64,
        a_start: f64,
        a_end: f64,
    },
    /// Fillet cut by the rounded tip of a rack rolling on the pitch circle (docs/model.md §1.2):
    /// in rack coordinates (u along the rolling line, v towards the gear centre) the tip circle
    /// has centre (u_c, v_c) and radius ρ. At the contact the circle's normal (cos β, sin β)
    /// passes through the rolling point, so the rack has rolled by φ(β) = (u_c − v_c cot β)/r_p
    /// and P(β) = (r_p − B) (sin φ, cos φ) + A (cos φ, −sin φ) with A = v_c cot β + ρ cos β,
    /// B = v_c + ρ sin β; β from π/2 (root circle) to π − α0 (the rack flank).
    Trochoid {
        pitch_radius: f64,
        centre_u: f64,
        centre_v: f64,
        radius: f64,
        beta_start: f64,
        beta_end: f64,
    },
}

impl ProfileSegment {
    /// Parameter range (start, end), in the root-to-tip direction.
    pub fn range(&self) -> (f64, f64) {
        match *self {
            Self::Fillet {
                psi_start, psi_end, ..
            } => (psi_start, psi_end),
            Self::Radial { r_start, r_end, .. } => (r_start, r_end),
            Self::Involute { a_start, a_end, .. } => (a_start, a_end),
            Self::Trochoid {
                beta_start,
                beta_end,
                ..
            } => (beta_start, beta_end),
        }
    }

    /// Point (h, y) at parameter u.
    pub fn point(&self, u: f64) -> [f64; 2] {
        match *self {
            Self::Fillet { centre, radius, .. } => {
                [centre[0] + radius * u.cos(), centre[1] + radius * u.sin()]
            }
            Self::Radial { angle, .. } => [u * angle.sin(), u * angle.cos()],
            Self::Involute {
                base_radius,
                alpha2,
                ..
            } => {
                let e = u + alpha2;
                [
                    base_radius * (e * u.cos() - u.sin()),
                    base_radius * (u.cos() + e * u.sin()),
                ]
            }
            Self::Trochoid {
                pitch_radius: rp,
                centre_u: uc,
                centre_v: vc,
                radius: rho,
                ..
            } => {
                let (sb, cb) = u.sin_cos();
                let cot = cb / sb;
                let (sp, cp) = ((uc - vc * cot) / rp).sin_cos();
                let a = vc * cot + rho * cb;
                let b = vc + rho * sb;
                [(rp - b) * sp + a * cp, (rp - b) * cp - a * sp]
            }
        }
    }

    /// Derivative (dh/du, dy/du) at parameter u.
    pub fn derivative(&self, u: f64) -> [f64; 2] {
        match *self {
            Self::Fillet { radius, .. } => [-radius * u.sin(), radius * u.cos()],
            Self::Radial { angle, .. } => [angle.sin(), angle.cos()],
            Self::Involute {
                base_radius,
                alpha2,
                ..
            } => {
                let e = u + alpha2;
                // d/da [ (a+α2) cos a − sin a ] = −(a+α2) sin a ; d/da [ cos a + (a+α2) sin a ] = (a+α2) cos a
                [-base_radius * e * u.sin(), base_radius * e * u.cos()]
            }
            Self::Trochoid {
                pitch_radius: rp,
                centre_u: uc,
                centre_v: vc,
                radius: rho,
                ..
            } => {
                // P = (r_p − B) e_r + A e_t with e_r = (sin φ, cos φ), e_t = (cos φ, −sin φ),
                // de_r/dφ = e_t, de_t/dφ = −e_r: P' = (−B' − A φ') e_r + ((r_p − B) φ' + A') e_t.
                let (sb, cb) = u.sin_cos();
                let cot = cb / sb;
                let (sp, cp) = ((uc - vc * cot) / rp).sin_cos();
                let a = vc * cot + rho * cb;
                let b = vc + rho * sb;
                let dphi = vc / (rp * sb * sb);
                let da = -vc / (sb * sb) - rho * sb;
                let db = rho * cb;
                let kr = -db - a * dphi;
                let kt = (rp - b) * dphi + da;
                [kr * sp + kt * cp, kr * cp - kt * sp]
            }
        }
    }
}

/// The loaded flank of one tooth from the root circle to the tip (docs/model.md §1.2).
#[derive(Debug, Clone, PartialEq)]
pub struct Profile {
    /// Root to tip: the fillet segment(s), then the involute (always last).
    pub segments: Vec<ProfileSegment>,
}

impl Profile {
    /// The flank as an explicit polyline from the root circle to the tip, `per_segment` points on
    /// each segment (the shared end points are not repeated).
    pub fn polyline(&self, per_segment: usize) -> Vec<[f64; 2]> {
        let n = per_segment.max(2);
        let mut pts = Vec::with_capacity(self.segments.len() * n);
        for (k, seg) in self.segments.iter().enumerate() {
            let (u0, u1) = seg.range();
            let first = if k == 0 { 0 } else { 1 };
            for i in first..n {
                let u = u0 + (u1 - u0) * i as f64 / (n - 1) as f64;
                pts.push(seg.point(u));
            }
        }
        pts
    }

    /// Height y of the root clamp (where the fillet meets the root circle).
    pub fn root_y(&self) -> f64 {
        let seg = &self.segments[0];
        seg.point(seg.range().0)[1]
    }

    /// The involute segment (the last one).
    pub fn involute(&self) -> &ProfileSegment {
        &self.segments[self.segments.len() - 1]
    }
}

/// The gear pair in mesh: both teeth and the line of action (docs/model.md §1.3).
#[derive(Debug, Clone, PartialEq)]
pub struct MeshGeometry {
    pub pinion: ToothGeometry,
    pub gear: ToothGeometry,
    /// Working pressure angle α_w (= α0 without profile shift), docs/model.md §0.2.
    pub working_pressure_angle: f64,
    /// Working centre distance a_w = a cos α0 / cos α_w (the standard a = r_p1 + r_p2 without shift).
    pub centre_distance: f64,
    /// L_FI = a_w sin α_w, from F (pinion base tangency) to I (gear base tangency).
    pub l_fi: f64,
    /// Start of contact s_A (distance from F): at the gear tip, or where the pinion's involute
    /// starts if that is higher (undercut pinion).
    pub s_a: f64,
    /// End of contact s_B: at the pinion tip, or where the gear's involute starts if lower.
    pub s_b: f64,
    /// Pitch point s_P = r_b1 tan α_w.
    pub s_p: f64,
    /// Base pitch p_b = 2π r_b1 / Z1.
    pub base_pitch: f64,
}

impl MeshGeometry {
    /// Line of action and contact segment of a pair (docs/model.md §1.3), with its validity
    /// conditions: no interference (s_A > 0, no tip running into the other gear's fillet) and a
    /// contact ratio in [1, 2).
    pub fn new(pair: &PairParams, root_angle: RootAngle) -> Result<Self, GeometryError> {
        let pinion = ToothGeometry::new(pair, &pair.pinion, root_angle, "pinion")?;
        let gear = ToothGeometry::new(pair, &pair.gear, root_angle, "gear")?;
        Self::from_teeth(pinion, gear)
    }

    /// As [`MeshGeometry::new`], from already derived teeth.
    // `!(s_a > 0.0)` deliberately rejects NaN as well.
    #[allow(clippy::neg_cmp_op_on_partial_ord)]
    pub fn from_teeth(pinion: ToothGeometry, gear: ToothGeometry) -> Result<Self, GeometryError> {
        let alpha0 = pinion.pressure_angle;
        let pair = format!("pair {}/{}", pinion.teeth, gear.teeth);
        let alpha_w = working_pressure_angle(
            alpha0,
            (pinion.teeth, gear.teeth),
            (pinion.profile_shift, gear.profile_shift),
        )?;
        let centre_distance =
            working_centre_distance(pinion.pitch_radius + gear.pitch_radius, alpha0, alpha_w);
        let l_fi = centre_distance * alpha_w.sin();
        let on_loa =
            |t: &ToothGeometry, r: f64| (r.powi(2) - t.base_radius.powi(2)).max(0.0).sqrt();
        let s_a_tip = l_fi - on_loa(&gear, gear.tip_radius);
        let s_b_tip = on_loa(&pinion, pinion.tip_radius);
        // Where each involute starts, on the line of action (0 and L_FI with a radial flank).
        let s_start_p = on_loa(&pinion, pinion.involute_start_radius());
        let s_start_g = l_fi - on_loa(&gear, gear.involute_start_radius());
        let s_p = pinion.base_radius * alpha_w.tan();
        let base_pitch = 2.0 * PI * pinion.base_radius / pinion.teeth as f64;
        // A tip reaching below the other gear's involute start: on an undercut flank it passes
        // through the undercut and the contact starts with the involute; otherwise it runs into
        // the base circle (interference) or into the root fillet.
        let fillet_interference = |who: &str, mate: &str, t: &ToothGeometry, r_mate: f64| {
            GeometryError::Invalid(format!(
                "{pair}: the {mate} tip reaches r = {:.4} mm on the {who}, below the start of its involute (r = {:.4} mm): \
                 the tip would run into the {who}'s root fillet (fillet interference); use a smaller fillet radius or a profile shift",
                r_mate * 1e3,
                t.involute_start_radius() * 1e3
            ))
        };
        let r_on = |t: &ToothGeometry, s: f64| t.base_radius.hypot(s);
        let s_a = if s_a_tip >= s_start_p {
            s_a_tip
        } else if pinion.undercut {
            s_start_p
        } else if s_start_p > 0.0 {
            return Err(fillet_interference(
                "pinion",
                "gear",
                &pinion,
                r_on(&pinion, s_a_tip),
            ));
        } else {
            s_a_tip
        };
        if !(s_a > 0.0) {
            return Err(GeometryError::Invalid(format!(
                "{pair}: the gear tip reaches below the pinion base circle (s_A = {:.4} mm ≤ 0): interference",
                s_a * 1e3
            )));
        }
        let s_b = if s_b_tip <= s_start_g {
            s_b_tip
        } else if gear.undercut {
            s_start_g
        } else if s_start_g < l_fi {
            return Err(fillet_interference(
                "gear",
                "pinion",
                &gear,
                r_on(&gear, l_fi - s_b_tip),
            ));
        } else {
            s_b_tip
        };
        if !(s_b < l_fi) {
            return Err(GeometryError::Invalid(format!(
                "{pair}: the pinion tip reaches below the gear base circle (s_B = {:.4} mm ≥ L_FI = {:.4} mm): interference",
                s_b * 1e3,
                l_fi * 1e3
            )));
        }
        let ratio = (s_b - s_a) / base_pitch;
        if ratio >= 2.0 {
            return Err(GeometryError::Invalid(format!(
                "{pair}: contact ratio {ratio:.4} ≥ 2; the paper's model has one or two pairs in contact"
            )));
        }
        if !(ratio >= 1.0) {
            return Err(GeometryError::Invalid(format!(
                "{pair}: contact ratio {ratio:.4} < 1; the teeth lose contact"
            )));
        }
        Ok(Self {
            pinion,
            gear,
            working_pressure_angle: alpha_w,
            centre_distance,
            l_fi,
            s_a,
            s_b,
            s_p,
            base_pitch,
        })
    }

    /// Contact ratio ε = (s_B − s_A)/p_b (docs/model.md §1.3).
    pub fn contact_ratio(&self) -> f64 {
        (self.s_b - self.s_a) / self.base_pitch
    }

    /// Length of the contact segment s_B − s_A.
    pub fn contact_length(&self) -> f64 {
        self.s_b - self.s_a
    }

    /// Pinion profile parameter α1 of the contact at s (docs/model.md §1.4): α1_p = s/R_b1 − α2_1.
    pub fn pinion_alpha1(&self, s: f64) -> f64 {
        s / self.pinion.base_radius - self.pinion.alpha2
    }

    /// Gear profile parameter α1 of the contact at s (docs/model.md §1.4): α1_g = (L_FI − s)/R_b2 − α2_2.
    pub fn gear_alpha1(&self, s: f64) -> f64 {
        (self.l_fi - s) / self.gear.base_radius - self.gear.alpha2
    }

    /// Roll distance since engagement of a tooth whose engagement angle is 0, at pinion angle φ
    /// already reduced to [0, 2π): d = R_b1 φ (docs/model.md §1.4).
    pub fn roll_distance(&self, phi: f64) -> f64 {
        self.pinion.base_radius * phi
    }

    /// The pinion teeth in contact at pinion angle φ (rad, any value), closed form of docs/model.md §1.4:
    /// tooth n is in contact iff 0 ≤ R_b1((φ − φ_n) mod 2π) < s_B − s_A, φ_n = n·2π/Z1.
    /// Returns (tooth index n, contact position s) for each pair in contact, in engagement order.
    pub fn contacts(&self, phi: f64) -> Contacts {
        let z = self.pinion.teeth as usize;
        let pitch_angle = 2.0 * PI / z as f64;
        let phi = phi.rem_euclid(2.0 * PI);
        // The newest tooth to have engaged is k = floor(φ / pitch); older ones are k−1, k−2, …
        let k = ((phi / pitch_angle).floor() as usize).min(z - 1);
        let mut out = Contacts::default();
        let length = self.contact_length();
        for back in (0..3usize).rev() {
            let n = (k + z - back % z) % z;
            let d = self.roll_distance((phi - n as f64 * pitch_angle).rem_euclid(2.0 * PI));
            if (0.0..length).contains(&d) {
                out.push(n, self.s_a + d);
            }
        }
        out
    }
}

/// At most two pairs in contact (contact ratio < 2): (pinion tooth index, position s on the LOA).
#[derive(Debug, Clone, Copy, Default, PartialEq)]
pub struct Contacts {
    len: usize,
    items: [(usize, f64); 2],
}

impl Contacts {
    fn push(&mut self, tooth: usize, s: f64) {
        if self.len < 2 {
            self.items[self.len] = (tooth, s);
            self.len += 1;
        }
    }

    /// The pairs in contact, oldest engagement first.
    pub fn as_slice(&self) -> &[(usize, f64)] {
        &self.items[..self.len]
    }

    /// Number of pairs in contact.
    pub fn len(&self) -> usize {
        self.len
    }

    /// True when no pair is in contact.
    pub fn is_empty(&self) -> bool {
        self.len == 0
    }
}

/// Which piece of a tooth outline a run of points belongs to (docs/model.md §1.2).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum OutlinePart {
    /// Root circle arc under the tooth, between the two fillet feet.
    RootArc,
    /// Circular root fillet.
    Fillet,
    /// Radial (non-involute) flank between the fillet and the base circle.
    Radial,
    /// Involute flank from the base circle to the tip.
    Involute,
    /// Tip circle arc.
    TipArc,
}

/// One piece of a [`ToothOutline`]: the points `first..=last` of the outline. Consecutive pieces
/// share their end point.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct OutlineRun {
    pub part: OutlinePart,
    pub first: usize,
    pub last: usize,
}

/// A closed outline of one tooth in its tooth frame (h, y) in m (docs/model.md §1.1–1.2, paper Figs. 6–7).
#[derive(Debug, Clone, PartialEq)]
pub struct ToothOutline {
    /// Clockwise polygon: from the left fillet foot on the root circle up the left (mirrored)
    /// flank, over the tip arc, down the loaded (+h) flank to the right fillet foot, and back
    /// along the root circle under the tooth. The first point is repeated at the end.
    pub points: Vec<[f64; 2]>,
    /// The pieces, in outline order.
    pub runs: Vec<OutlineRun>,
}

impl ToothOutline {
    /// The points of one run.
    pub fn run_points(&self, run: &OutlineRun) -> &[[f64; 2]] {
        &self.points[run.first..=run.last]
    }
}

impl ToothGeometry {
    /// Drawing-ready closed outline of one tooth (docs/model.md §1.2, paper Figs. 6–7): both flanks of
    /// [`ToothGeometry::profile`] (the left one mirrored, h → −h), the tip arc and the root circle
    /// arc between the fillet feet, with `points_per_part` points (at least 2) on each piece.
    /// Fails as [`ToothGeometry::profile`] does.
    pub fn outline(&self, points_per_part: usize) -> Result<ToothOutline, GeometryError> {
        let profile = self.profile()?;
        let n = points_per_part.max(2);
        let param = |u0: f64, u1: f64, i: usize| u0 + (u1 - u0) * i as f64 / (n - 1) as f64;
        // The loaded flank from root to tip, one run per segment.
        let flank: Vec<(OutlinePart, Vec<[f64; 2]>)> = profile
            .segments
            .iter()
            .map(|seg| {
                let part = match seg {
                    ProfileSegment::Fillet { .. } | ProfileSegment::Trochoid { .. } => {
                        OutlinePart::Fillet
                    }
                    ProfileSegment::Radial { .. } => OutlinePart::Radial,
                    ProfileSegment::Involute { .. } => OutlinePart::Involute,
                };
                let (u0, u1) = seg.range();
                (part, (0..n).map(|i| seg.point(param(u0, u1, i))).collect())
            })
            .collect();
        let arc = |radius: f64, from: f64, to: f64| -> Vec<[f64; 2]> {
            (0..n)
                .map(|i| {
                    let b = param(from, to, i);
                    [radius * b.sin(), radius * b.cos()]
                })
                .collect()
        };
        let tip = flank[flank.len() - 1].1[n - 1];
        let tip_angle = tip[0].atan2(tip[1]);
        let foot_angle = self.fillet_centre_angle;
        let mut pieces: Vec<(OutlinePart, Vec<[f64; 2]>)> = Vec::with_capacity(8);
        // Left flank, root to tip (mirror image of the loaded flank).
        for (part, pts) in &flank {
            pieces.push((*part, pts.iter().map(|p| [-p[0], p[1]]).collect()));
        }
        pieces.push((
            OutlinePart::TipArc,
            arc(self.tip_radius, -tip_angle, tip_angle),
        ));
        // Loaded flank, tip to root.
        for (part, pts) in flank.iter().rev() {
            pieces.push((*part, pts.iter().rev().copied().collect()));
        }
        pieces.push((
            OutlinePart::RootArc,
            arc(self.root_radius, foot_angle, -foot_angle),
        ));
        let mut points: Vec<[f64; 2]> = Vec::with_capacity(pieces.len() * (n - 1) + 1);
        let mut runs = Vec::with_capacity(pieces.len());
        for (part, pts) in pieces {
            let first = points.len().saturating_sub(1);
            let skip = usize::from(!points.is_empty());
            points.extend(pts.into_iter().skip(skip));
            runs.push(OutlineRun {
                part,
                first,
                last: points.len() - 1,
            });
        }
        // Close exactly: the root arc ends where the left fillet starts.
        let last = points.len() - 1;
        points[last] = points[0];
        Ok(ToothOutline { points, runs })
    }
}

#[cfg(test)]
pub(crate) mod tests {
    use super::*;
    use crate::params::RootFillet;

    /// The paper's pair (Tables 1 and 4), in SI, from `experiments/base/paper.yaml`.
    pub(crate) fn paper_pair() -> PairParams {
        crate::experiment::paper().pair
    }

    fn close(a: f64, b: f64, tol: f64) -> bool {
        (a - b).abs() <= tol
    }

    #[test]
    fn derived_geometry_matches_spec_0_2() {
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
    fn line_of_action_matches_spec_1_3() {
        let mesh = MeshGeometry::new(&paper_pair(), RootAngle::Geometric).unwrap();
        assert!(close(mesh.l_fi, 18.8111e-3, 1e-7));
        assert!(close(mesh.s_a, 3.6691e-3, 1e-7));
        assert!(close(mesh.s_b, 13.3083e-3, 1e-7));
        assert!(close(mesh.s_p, 8.5505e-3, 1e-7));
        assert!(close(mesh.base_pitch, 5.9043e-3, 1e-7));
        assert!(close(mesh.contact_ratio(), 1.63258, 1e-5));
    }

    #[test]
    fn alpha1_ranges_match_spec_1_4() {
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

    fn tooth_with(
        teeth: u32,
        shift: f64,
        fillet: RootFillet,
    ) -> Result<ToothGeometry, GeometryError> {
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
                if orient(a, b, c) * orient(a, b, d) < 0.0
                    && orient(c, d, a) * orient(c, d, b) < 0.0
                {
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
                        let cusp =
                            matches!(w[1], ProfileSegment::Involute { .. }) && b0 == -t.alpha2;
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
            msg.contains("too few")
                && msg.contains("at least 18")
                && msg.contains("rack_generated"),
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
}
