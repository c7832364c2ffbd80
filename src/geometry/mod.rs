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

use crate::params::PairParams;
use std::f64::consts::FRAC_PI_2;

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
/// c* m of a shifted pair at its working centre distance (docs/model.md §0.2); 0 for x1 + x2 ≤ 0.
pub fn tip_shortening_coefficient(pair: &PairParams) -> Result<f64, GeometryError> {
    let (x1, x2) = (pair.pinion.profile_shift, pair.gear.profile_shift);
    if x1 + x2 <= 0.0 {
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

mod fillet;
mod mesh;
mod outline;
mod profile;
mod tooth;

pub use mesh::{Contacts, MeshGeometry};
pub use outline::{OutlinePart, OutlineRun, ToothOutline};
pub use profile::{Profile, ProfileSegment};
pub use tooth::ToothGeometry;

#[cfg(test)]
pub(crate) mod tests;
