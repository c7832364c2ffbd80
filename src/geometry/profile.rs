//! The loaded flank as a chain of smooth segments (docs/model.md §1.1–1.2).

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
