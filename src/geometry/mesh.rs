//! The pair in mesh: line of action, contact segment and the pairs in contact (docs/model.md §1.3).

use super::tooth::ToothGeometry;
use super::{GeometryError, working_centre_distance, working_pressure_angle};
use crate::params::{PairParams, RootAngle};
use std::f64::consts::PI;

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
