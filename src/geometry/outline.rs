//! A closed, drawing-ready outline of one tooth (docs/model.md §1.2, paper Figs. 6–7).

use super::GeometryError;
use super::profile::ProfileSegment;
use super::tooth::ToothGeometry;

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
