//! Heat maps (`FigureKind::HeatMap`) with plotters: one coloured cell per (x, y) of a
//! parameter grid, its value printed in the cell when it fits, and a colour bar. Each series
//! of the figure is one row of cells (its name the row's y value, its x the column values, its
//! y the cell values; NaN: no value). Nothing is computed here but the colour scale.

use crate::format;
use crate::results::Figure;
use plotters::prelude::*;
use plotters::style::FontTransform;
use plotters::style::colors::colormaps::ViridisRGB;
use plotters::style::text_anchor::{HPos, Pos, VPos};

const FONT: &str = "sans-serif";
const TITLE_PX: u32 = 20;
const TICK_PX: u32 = 15;
const DESC_PX: u32 = 17;
const CELL_PX: u32 = 13;
/// A generous estimate of the advance of one character, in font sizes (as in `plot.rs`).
const CHAR_EM: f64 = 0.62;
/// Grey of a cell without a value.
const EMPTY: RGBColor = RGBColor(220, 220, 220);

fn text_width(text: &str, px: u32) -> f64 {
    text.chars().count() as f64 * CHAR_EM * px as f64 / 1.24
}

/// A number for a tick or a cell: four significant digits at most.
fn label(v: f64) -> String {
    if v.is_finite() {
        format::sig(v, 4)
    } else {
        "–".into()
    }
}

/// Renders a heat map figure to an SVG document of `width` × `height` pixels.
pub fn render(fig: &Figure, width: u32, height: u32) -> Result<String, String> {
    let e = |e: String| format!("figure `{}`: {e}", fig.id);
    let body = draw(fig, width, height).map_err(e)?;
    Ok(format!(
        "<svg width=\"{width}\" height=\"{height}\" viewBox=\"0 0 {width} {height}\" xmlns=\"http://www.w3.org/2000/svg\" class=\"fig heatmap\">\n{body}</svg>\n"
    ))
}

fn draw(fig: &Figure, w: u32, h: u32) -> Result<String, String> {
    let rows = &fig.series;
    let xs: &[f64] = rows.first().map(|s| &s.x[..]).unwrap_or(&[]);
    let (nx, ny) = (xs.len().max(1), rows.len().max(1));
    let values = rows
        .iter()
        .flat_map(|s| s.y.iter().copied())
        .filter(|v| v.is_finite());
    let (lo, hi) = values.fold((f64::INFINITY, f64::NEG_INFINITY), |(a, b), v| {
        (a.min(v), b.max(v))
    });
    let (lo, hi) = if lo.is_finite() { (lo, hi) } else { (0.0, 1.0) };
    let colour = |v: f64| {
        if !v.is_finite() {
            EMPTY
        } else if hi > lo {
            ViridisRGB::get_color_normalized(v, lo, hi)
        } else {
            ViridisRGB::get_color(0.5)
        }
    };
    let y_ticks: Vec<String> = rows.iter().map(|s| s.name.clone()).collect();
    let widest_y = y_ticks
        .iter()
        .map(|t| text_width(t, TICK_PX))
        .fold(0.0, f64::max);
    let bar_labels = [label(lo), label(hi)];
    let widest_bar = bar_labels
        .iter()
        .map(|t| text_width(t, TICK_PX))
        .fold(0.0, f64::max);
    let title_px = {
        let fit = (w as f64 - 40.0) / text_width(&fig.title, 1);
        (fit.floor() as u32).clamp(10, TITLE_PX)
    };
    let x0 = (14 + DESC_PX + 14) as i32 + widest_y as i32 + 10;
    let x1 = w as i32 - 40 - 24 - widest_bar as i32;
    let y0 = 20 + (title_px as f64 * 1.3) as i32 + 10;
    let y1 = h as i32 - (TICK_PX as i32 + 14 + DESC_PX as i32 + 20);
    let (cw, ch) = ((x1 - x0) as f64 / nx as f64, (y1 - y0) as f64 / ny as f64);
    let mut buf = String::new();
    {
        let root = SVGBackend::with_string(&mut buf, (w, h)).into_drawing_area();
        let err = |e: DrawingAreaErrorKind<_>| e.to_string();
        root.fill(&WHITE).map_err(err)?;
        let centre = Pos::new(HPos::Center, VPos::Center);
        let text = |s: &str, px: u32, at: (i32, i32), pos: Pos, c: &RGBColor| {
            root.draw(&Text::new(
                s.to_string(),
                at,
                (FONT, px).into_font().color(c).pos(pos),
            ))
        };
        text(
            &fig.title,
            title_px,
            (w as i32 / 2, 20),
            Pos::new(HPos::Center, VPos::Top),
            &BLACK,
        )
        .map_err(err)?;
        // the cells, row 0 at the bottom
        let cell_text = cw >= 8.0 * CELL_PX as f64 * CHAR_EM && ch >= 1.6 * CELL_PX as f64;
        for (j, row) in rows.iter().enumerate() {
            let top = y1 as f64 - (j + 1) as f64 * ch;
            for (i, &v) in row.y.iter().enumerate() {
                let left = x0 as f64 + i as f64 * cw;
                let c = colour(v);
                root.draw(&Rectangle::new(
                    [
                        (left.round() as i32, top.round() as i32),
                        ((left + cw).round() as i32, (top + ch).round() as i32),
                    ],
                    c.filled(),
                ))
                .map_err(err)?;
                if cell_text {
                    let RGBColor(r, g, b) = c;
                    let light = 0.299 * r as f64 + 0.587 * g as f64 + 0.114 * b as f64 > 140.0;
                    let ink = if light { BLACK } else { WHITE };
                    let at = ((left + 0.5 * cw) as i32, (top + 0.5 * ch) as i32);
                    text(&label(v), CELL_PX, at, centre, &ink).map_err(err)?;
                }
            }
        }
        root.draw(&Rectangle::new([(x0, y0), (x1, y1)], BLACK.stroke_width(1)))
            .map_err(err)?;
        // column and row ticks at the cell centres; as many as fit
        let x_step = {
            let widest = xs
                .iter()
                .map(|&v| text_width(&label(v), TICK_PX))
                .fold(0.0, f64::max);
            ((widest + 12.0) / cw).ceil().max(1.0) as usize
        };
        for (i, &v) in xs.iter().enumerate().step_by(x_step) {
            let at = ((x0 as f64 + (i as f64 + 0.5) * cw) as i32, y1 + 6);
            text(
                &label(v),
                TICK_PX,
                at,
                Pos::new(HPos::Center, VPos::Top),
                &BLACK,
            )
            .map_err(err)?;
        }
        let y_step = ((TICK_PX as f64 * 1.4) / ch).ceil().max(1.0) as usize;
        for (j, t) in y_ticks.iter().enumerate().step_by(y_step) {
            let at = (x0 - 8, (y1 as f64 - (j as f64 + 0.5) * ch) as i32);
            text(t, TICK_PX, at, Pos::new(HPos::Right, VPos::Center), &BLACK).map_err(err)?;
        }
        text(
            &fig.x_label,
            DESC_PX,
            ((x0 + x1) / 2, h as i32 - 14),
            Pos::new(HPos::Center, VPos::Bottom),
            &BLACK,
        )
        .map_err(err)?;
        root.draw(&Text::new(
            fig.y_label.clone(),
            (14, (y0 + y1) / 2),
            (FONT, DESC_PX)
                .into_font()
                .transform(FontTransform::Rotate270)
                .color(&BLACK)
                .pos(Pos::new(HPos::Center, VPos::Top)),
        ))
        .map_err(err)?;
        // the colour bar: low at the bottom, high at the top
        let (bx0, bx1) = (x1 + 16, x1 + 16 + 16);
        let steps = 24;
        for k in 0..steps {
            let t0 = y1 as f64 - (k + 1) as f64 * (y1 - y0) as f64 / steps as f64;
            let t1 = y1 as f64 - k as f64 * (y1 - y0) as f64 / steps as f64;
            let v = lo + (hi - lo) * (k as f64 + 0.5) / steps as f64;
            root.draw(&Rectangle::new(
                [(bx0, t0.floor() as i32), (bx1, t1.ceil() as i32)],
                colour(v).filled(),
            ))
            .map_err(err)?;
        }
        root.draw(&Rectangle::new(
            [(bx0, y0), (bx1, y1)],
            BLACK.stroke_width(1),
        ))
        .map_err(err)?;
        let left = Pos::new(HPos::Left, VPos::Center);
        text(&bar_labels[1], TICK_PX, (bx1 + 6, y0 + 6), left, &BLACK).map_err(err)?;
        text(&bar_labels[0], TICK_PX, (bx1 + 6, y1 - 6), left, &BLACK).map_err(err)?;
        root.present().map_err(|e| e.to_string())?;
    }
    let body = buf.split_once(">\n").map(|(_, b)| b).unwrap_or("");
    Ok(body.strip_suffix("</svg>\n").unwrap_or(body).to_string())
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::results::{FigureKind, Series, SeriesStyle};

    #[test]
    fn a_map_draws_one_cell_per_value_and_its_colour_bar() {
        let row = |name: &str, y: Vec<f64>| Series {
            name: name.into(),
            style: SeriesStyle::Markers,
            x: vec![10.0, 20.0, 30.0],
            y,
        };
        let fig = Figure {
            id: "map".into(),
            paper_figure: None,
            kind: FigureKind::HeatMap,
            title: "KU over a grid".into(),
            x_label: "Shaft frequency (Hz)".into(),
            y_label: "CLP (%)".into(),
            x_range: None,
            y_range: None,
            highlight: None,
            series: vec![
                row("0", vec![3.0, 3.1, 3.2]),
                row("45", vec![4.0, f64::NAN, 6.5]),
            ],
            annotations: Vec::new(),
            notes: Vec::new(),
        };
        let svg = render(&fig, 960, 540).unwrap();
        assert!(svg.starts_with("<svg") && svg.contains("class=\"fig heatmap\""));
        for t in ["6.5", "3.1", "Shaft frequency (Hz)", "CLP (%)", "45", "20"] {
            assert!(svg.lines().any(|l| l.trim() == t), "{t} missing");
        }
        // the empty cell is grey, the extremes are the ends of the colour scale
        assert!(svg.contains("fill=\"#DCDCDC\""));
    }
}
