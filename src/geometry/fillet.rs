//! The root fillet of a flank: the paper's circular arc or the trochoid a rack cuts (docs/model.md §1.2).

use super::profile::ProfileSegment;
use super::{GeometryError, involute_function};
use std::f64::consts::{FRAC_PI_2, PI};

/// What the fillet builders need of one gear.
pub(super) struct FlankBase {
    pub(super) teeth: u32,
    pub(super) base_radius: f64,
    pub(super) pitch_radius: f64,
    pub(super) root_radius: f64,
    pub(super) alpha2: f64,
    pub(super) rho: f64,
}

/// Where the crack path of docs/model.md §3.1 starts on the fillet.
#[derive(Debug, Clone, Copy)]
pub(super) struct CrackStart {
    /// Radius r_t of S (m).
    pub(super) radius: f64,
    /// Polar angle of S from the tooth centre line: α2, or the nearest fillet end's.
    pub(super) angle: f64,
    /// True when S lies at the polar angle α2 (the paper's definition).
    pub(super) on_profile: bool,
}

/// The fillet part of a flank and where the involute starts.
pub(super) struct BuiltFillet {
    pub(super) fillet: Vec<ProfileSegment>,
    pub(super) involute_start: f64,
    pub(super) foot_angle: f64,
    pub(super) crack_start: CrackStart,
    pub(super) undercut: bool,
}

impl FlankBase {
    /// Polar angle of a tooth-frame point from the centre line.
    fn polar(p: [f64; 2]) -> f64 {
        p[0].atan2(p[1])
    }

    /// The crack start S on the fillet `seg` (docs/model.md §3.1): the point at the polar angle α2,
    /// found by bisection on the polar angle between the segment's ends; when the whole fillet
    /// lies on one side of α2 (large Z: it stays closer to the centre line), the end of the fillet
    /// nearest to that angle, which is where the α2 point leaves the fillet as Z grows, so S moves
    /// continuously with Z.
    fn crack_start(&self, seg: &ProfileSegment) -> CrackStart {
        let (u0, u1) = seg.range();
        let g = |u: f64| Self::polar(seg.point(u)) - self.alpha2;
        let (g0, g1) = (g(u0), g(u1));
        let (u, on_profile) = if g0 * g1 <= 0.0 {
            (crate::numerics::bisect(g, u0, u1), true)
        } else if g0.abs() <= g1.abs() {
            (u0, false)
        } else {
            (u1, false)
        };
        let p = seg.point(u);
        CrackStart {
            radius: p[0].hypot(p[1]),
            angle: if on_profile {
                self.alpha2
            } else {
                Self::polar(p)
            },
            on_profile,
        }
    }

    /// The circular fillet of radius ρ_f tangent to the root circle (docs/model.md §1.2): tangent
    /// to the radial line at the polar angle α2 when it ends below the base circle (the paper's
    /// tooth), otherwise tangent to the involute itself. Its centre is then P(a_t) + ρ_f n(a_t),
    /// n = (cos a, sin a) the involute's outward normal, at distance sqrt((R_b e + ρ_f)² + R_b²)
    /// from the gear centre; setting that to r_f + ρ_f gives e_t = (sqrt((r_f+ρ_f)² − R_b²) − ρ_f)/R_b,
    /// a_t = e_t − α2.
    pub(super) fn circular(&self) -> Result<BuiltFillet, GeometryError> {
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
                crack_start: CrackStart {
                    radius: radial_top,
                    angle: a2,
                    on_profile: true,
                },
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
        Ok(BuiltFillet {
            crack_start: self.crack_start(&fillet),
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
    pub(super) fn rack_generated(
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
        Ok(BuiltFillet {
            crack_start: self.crack_start(&fillet),
            fillet: vec![fillet],
            involute_start,
            foot_angle: u_c / rp,
            undercut,
        })
    }
}
