//! The validity of the models as data (docs/model.md §1.3, §2.4, P12), for callers to turn into
//! flags.

use super::compliance::{FoundationCoefficients, SAINSOT_H_FI_RANGE, SAINSOT_THETA_F_RANGE};
use crate::geometry::{MeshGeometry, ToothGeometry};

/// Where one gear leaves the fit range of the Sainsot fillet-foundation coefficients
/// (docs/model.md §2.4); outside it the coefficients are extrapolated.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct FoundationRange {
    /// h_fi = r_f / r_int.
    pub h_fi: f64,
    /// θ_f (rad).
    pub theta_f: f64,
    /// h_fi within [`SAINSOT_H_FI_RANGE`].
    pub h_fi_in_range: bool,
    /// θ_f within [`SAINSOT_THETA_F_RANGE`].
    pub theta_f_in_range: bool,
}

impl FoundationRange {
    pub(super) fn of(tooth: &ToothGeometry) -> Self {
        let f = FoundationCoefficients::new(tooth);
        Self {
            h_fi: f.h_fi,
            theta_f: f.theta_f,
            h_fi_in_range: SAINSOT_H_FI_RANGE.contains(&f.h_fi),
            theta_f_in_range: SAINSOT_THETA_F_RANGE.contains(&f.theta_f),
        }
    }
}

/// The validity of a pair's models as data, for callers to turn into flags: the Sainsot fit
/// range of both gears (docs/model.md §2.4) and the contact ratio against [1, 2), the range of one
/// or two pairs in contact (docs/model.md §1.3). A mesh outside [1, 2) is refused by
/// [`MeshGeometry::new`], so for a built mesh that flag is always clear.
#[derive(Debug, Clone, PartialEq)]
pub struct PairValidity {
    pub pinion: FoundationRange,
    pub gear: FoundationRange,
    /// Contact ratio ε = (s_B − s_A)/p_b.
    pub contact_ratio: f64,
    /// True when the pinion's or the gear's rack-cut fillet undercuts its involute.
    pub undercut: [bool; 2],
}

impl PairValidity {
    /// The validity of `mesh` (no stiffness needs to be computed).
    pub fn of(mesh: &MeshGeometry) -> Self {
        Self {
            pinion: FoundationRange::of(&mesh.pinion),
            gear: FoundationRange::of(&mesh.gear),
            contact_ratio: mesh.contact_ratio(),
            undercut: [mesh.pinion.undercut, mesh.gear.undercut],
        }
    }

    /// True when the contact ratio lies in [1, 2).
    pub fn contact_ratio_in_range(&self) -> bool {
        (1.0..2.0).contains(&self.contact_ratio)
    }

    /// One sentence per raised flag, with the values and the valid range; empty when clean.
    pub fn warnings(&self) -> Vec<String> {
        let mut out = self.foundation_warnings();
        out.extend(self.contact_warnings());
        out
    }

    /// The flags of the Sainsot fit range (relevant where stiffness is computed).
    pub fn foundation_warnings(&self) -> Vec<String> {
        let mut out = Vec::new();
        for (name, f) in [("pinion", &self.pinion), ("gear", &self.gear)] {
            if !f.h_fi_in_range {
                out.push(format!(
                    "{name}: foundation ratio h_fi = r_f/r_int = {:.3} lies outside the fit range {}–{} of the Sainsot coefficients (docs/model.md §2.4); \
                     the fillet-foundation stiffness is extrapolated",
                    f.h_fi,
                    SAINSOT_H_FI_RANGE.start(),
                    SAINSOT_H_FI_RANGE.end()
                ));
            }
            if !f.theta_f_in_range {
                out.push(format!(
                    "{name}: root half angle θ_f = {:.4} rad lies outside the fit range {}–{} rad of the Sainsot coefficients (docs/model.md §2.4); \
                     the fillet-foundation stiffness is extrapolated",
                    f.theta_f,
                    SAINSOT_THETA_F_RANGE.start(),
                    SAINSOT_THETA_F_RANGE.end()
                ));
            }
        }
        out
    }

    /// The flag of the contact ratio.
    pub fn contact_warnings(&self) -> Vec<String> {
        let mut out = Vec::new();
        if !self.contact_ratio_in_range() {
            out.push(format!(
                "contact ratio {:.4} lies outside [1, 2), the range of one or two pairs in contact (docs/model.md §1.3)",
                self.contact_ratio
            ));
        }
        out
    }
}

/// Validity flags of a crack for the beam model (docs/model.md P12).
#[derive(Debug, Clone, PartialEq)]
pub struct CrackValidity {
    /// Requested crack length (m).
    pub crack_length: f64,
    /// CLP (%).
    pub clp: f64,
    /// The length exceeded the geometric path and was clipped (docs/model.md §3.1).
    pub clipped: bool,
    /// The tip lies inside the root circle (rim); from CLP ≈ 26.4 % (docs/model.md P12).
    pub tip_below_root_circle: bool,
    /// The tip lies below the height of the beam clamp y_root (CLP ≳ 33 %).
    pub tip_below_clamp: bool,
    /// The crack has passed the centre line (segment 2, CLP > ≈ 50 %), docs/model.md P12.
    pub on_second_segment: bool,
    /// The error the stiffness functions return for this crack, if they refuse it.
    pub refused: Option<String>,
}
