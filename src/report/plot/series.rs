//! Series: min/max decimation to the pixel columns of the plot, step corners, and the drawing
//! of each series style.

use super::*;

/// Min/max decimation of a uniformly ordered series to about `columns` pixel columns: the lowest
/// and highest point of every column, or only its first point where the line from it to the next
/// column's first point already spans the column's values within `tolerance` (a smooth or
/// monotone stretch needs one point per column; a peak keeps its extremes).
pub(super) fn decimate(
    x: &[f64],
    y: &[f64],
    range: [f64; 2],
    columns: usize,
    tolerance: f64,
) -> Vec<(f64, f64)> {
    let pts: Vec<(f64, f64)> = x
        .iter()
        .zip(y)
        .filter(|(x, y)| x.is_finite() && y.is_finite() && **x >= range[0] && **x <= range[1])
        .map(|(a, b)| (*a, *b))
        .collect();
    if pts.len() <= columns {
        return pts;
    }
    let width = (range[1] - range[0]) / columns as f64;
    // per column: its first, lowest and highest point
    let mut cols: Vec<[usize; 3]> = Vec::with_capacity(columns + 1);
    let mut i = 0;
    while i < pts.len() {
        let col = ((pts[i].0 - range[0]) / width).floor();
        let mut j = i;
        let (mut lo, mut hi) = (i, i);
        while j < pts.len() && ((pts[j].0 - range[0]) / width).floor() == col {
            if pts[j].1 < pts[lo].1 {
                lo = j;
            }
            if pts[j].1 > pts[hi].1 {
                hi = j;
            }
            j += 1;
        }
        cols.push([i, lo, hi]);
        i = j;
    }
    let last = pts.len() - 1;
    let mut out = Vec::with_capacity(2 * columns + 2);
    for (k, &[first, lo, hi]) in cols.iter().enumerate() {
        let a = pts[first].1;
        let b = cols.get(k + 1).map_or(pts[last].1, |c| pts[c[0]].1);
        if pts[lo].1 >= a.min(b) - tolerance && pts[hi].1 <= a.max(b) + tolerance {
            out.push(pts[first]);
        } else {
            let (p, q) = if lo <= hi { (lo, hi) } else { (hi, lo) };
            out.push(pts[p]);
            out.push(pts[q]);
        }
    }
    // the last point, so that the curve reaches the end of its range
    if out.last() != pts.last() {
        out.extend(pts.last());
    }
    out
}

/// A piecewise-constant series as the corners of its steps (only where the value changes, so a
/// long series with few levels stays small).
pub(super) fn step_points(s: &Series) -> Vec<(f64, f64)> {
    let n = s.x.len().min(s.y.len());
    let mut out = Vec::new();
    for i in 0..n {
        if i == 0 || s.y[i] != s.y[i - 1] {
            if i > 0 {
                out.push((s.x[i], s.y[i - 1]));
            }
            out.push((s.x[i], s.y[i]));
        }
    }
    if n > 1 {
        out.push((s.x[n - 1], s.y[n - 1]));
    }
    out
}

pub(super) type Chart<'a, 'b> =
    ChartContext<'a, SVGBackend<'b>, Cartesian2d<RangedCoordf64, RangedCoordf64>>;

/// Draws one series; signals and spectra with thin lines so that close lines (sidebands) stay
/// apart.
pub(super) fn draw_series(
    ch: &mut Chart<'_, '_>,
    style: SeriesStyle,
    kind: FigureKind,
    pts: Vec<(f64, f64)>,
    c: RGBColor,
) -> Result<(), String> {
    let e = |e: plotters::drawing::DrawingAreaErrorKind<_>| e.to_string();
    let thin = matches!(kind, FigureKind::TimeSeries | FigureKind::Spectrum);
    let width = if thin { 1 } else { 2 };
    match style {
        SeriesStyle::Line | SeriesStyle::Step | SeriesStyle::Companion => {
            ch.draw_series(LineSeries::new(pts, c.stroke_width(width)))
                .map_err(e)?;
        }
        SeriesStyle::Thin => {
            ch.draw_series(LineSeries::new(pts, c.stroke_width(1)))
                .map_err(e)?;
        }
        // dashed: the dash pattern is set on the series' group
        SeriesStyle::Envelope => {
            ch.draw_series(LineSeries::new(pts, c.stroke_width(1)))
                .map_err(e)?;
        }
        SeriesStyle::Dashed => {
            ch.draw_series(LineSeries::new(pts, c.stroke_width(width)))
                .map_err(e)?;
        }
        SeriesStyle::Markers => {
            ch.draw_series(pts.into_iter().map(|p| Circle::new(p, 4, c.filled())))
                .map_err(e)?;
        }
        SeriesStyle::LineMarkers => {
            ch.draw_series(LineSeries::new(pts.clone(), c.stroke_width(2)))
                .map_err(e)?;
            ch.draw_series(pts.into_iter().map(|p| Circle::new(p, 4, c.filled())))
                .map_err(e)?;
        }
    }
    Ok(())
}
