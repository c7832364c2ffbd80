//! Heat maps (`FigureKind::HeatMap`) with plotters: one coloured cell per (x, y) of a
//! parameter grid, its value printed in the cell when it fits, and a colour bar. Each series
//! of the figure is one row of cells (its name the row's y value, its x the column values, its
//! y the cell values; NaN: no value). Nothing is computed here but the colour scale.

use super::plot::text::{CHAR_EM, DESC_PX, FONT, TICK_PX, TITLE_PX, text_width};
use crate::format;
use crate::results::Figure;
use plotters::coord::Shift;
use plotters::prelude::*;
use plotters::style::FontTransform;
use plotters::style::colors::colormaps::ViridisRGB;
use plotters::style::text_anchor::{HPos, Pos, VPos};

const CELL_PX: u32 = 13;
/// Grey of a cell without a value.
const EMPTY: RGBColor = RGBColor(220, 220, 220);

type Root<'a, 'b> = DrawingArea<SVGBackend<'b>, Shift>;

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

/// The layout of one map: colour scale, title size, plot box and cell size.
struct Map<'f> {
    fig: &'f Figure,
    h: u32,
    lo: f64,
    hi: f64,
    title_px: u32,
    /// Plot box: left, right, top, bottom (px).
    x0: i32,
    x1: i32,
    y0: i32,
    y1: i32,
    /// Cell width and height (px).
    cw: f64,
    ch: f64,
    bar_labels: [String; 2],
}

fn text(
    root: &Root,
    s: &str,
    px: u32,
    at: (i32, i32),
    pos: Pos,
    c: &RGBColor,
) -> Result<(), String> {
    root.draw(&Text::new(
        s.to_string(),
        at,
        (FONT, px).into_font().color(c).pos(pos),
    ))
    .map_err(|e| e.to_string())
}

fn rect(root: &Root, corners: [(i32, i32); 2], style: ShapeStyle) -> Result<(), String> {
    root.draw(&Rectangle::new(corners, style))
        .map_err(|e| e.to_string())
}

impl<'f> Map<'f> {
    fn new(fig: &'f Figure, w: u32, h: u32) -> Map<'f> {
        let rows = &fig.series;
        let nx = rows.first().map_or(0, |s| s.x.len()).max(1);
        let ny = rows.len().max(1);
        let values = rows
            .iter()
            .flat_map(|s| s.y.iter().copied())
            .filter(|v| v.is_finite());
        let (lo, hi) = values.fold((f64::INFINITY, f64::NEG_INFINITY), |(a, b), v| {
            (a.min(v), b.max(v))
        });
        let (lo, hi) = if lo.is_finite() { (lo, hi) } else { (0.0, 1.0) };
        let widest_y = rows
            .iter()
            .map(|s| text_width(&s.name, TICK_PX))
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
        Map {
            fig,
            h,
            lo,
            hi,
            title_px,
            x0,
            x1,
            y0,
            y1,
            cw,
            ch,
            bar_labels,
        }
    }

    fn colour(&self, v: f64) -> RGBColor {
        if !v.is_finite() {
            EMPTY
        } else if self.hi > self.lo {
            ViridisRGB::get_color_normalized(v, self.lo, self.hi)
        } else {
            ViridisRGB::get_color(0.5)
        }
    }

    /// The cells, row 0 at the bottom, each value printed in its cell when it fits.
    fn draw_cells(&self, root: &Root) -> Result<(), String> {
        let (cw, ch) = (self.cw, self.ch);
        let centre = Pos::new(HPos::Center, VPos::Center);
        let cell_text = cw >= 8.0 * CELL_PX as f64 * CHAR_EM && ch >= 1.6 * CELL_PX as f64;
        for (j, row) in self.fig.series.iter().enumerate() {
            let top = self.y1 as f64 - (j + 1) as f64 * ch;
            for (i, &v) in row.y.iter().enumerate() {
                let left = self.x0 as f64 + i as f64 * cw;
                let c = self.colour(v);
                let corners = [
                    (left.round() as i32, top.round() as i32),
                    ((left + cw).round() as i32, (top + ch).round() as i32),
                ];
                rect(root, corners, c.filled())?;
                if cell_text {
                    let RGBColor(r, g, b) = c;
                    let light = 0.299 * r as f64 + 0.587 * g as f64 + 0.114 * b as f64 > 140.0;
                    let ink = if light { BLACK } else { WHITE };
                    let at = ((left + 0.5 * cw) as i32, (top + 0.5 * ch) as i32);
                    text(root, &label(v), CELL_PX, at, centre, &ink)?;
                }
            }
        }
        let frame = [(self.x0, self.y0), (self.x1, self.y1)];
        rect(root, frame, BLACK.stroke_width(1))
    }

    /// Column and row ticks at the cell centres (as many as fit) and the axis names.
    fn draw_ticks(&self, root: &Root) -> Result<(), String> {
        let (x0, x1, y0, y1) = (self.x0, self.x1, self.y0, self.y1);
        let xs: &[f64] = self.fig.series.first().map(|s| &s.x[..]).unwrap_or(&[]);
        let x_step = {
            let widest = xs
                .iter()
                .map(|&v| text_width(&label(v), TICK_PX))
                .fold(0.0, f64::max);
            ((widest + 12.0) / self.cw).ceil().max(1.0) as usize
        };
        let below = Pos::new(HPos::Center, VPos::Top);
        for (i, &v) in xs.iter().enumerate().step_by(x_step) {
            let at = ((x0 as f64 + (i as f64 + 0.5) * self.cw) as i32, y1 + 6);
            text(root, &label(v), TICK_PX, at, below, &BLACK)?;
        }
        let y_step = ((TICK_PX as f64 * 1.4) / self.ch).ceil().max(1.0) as usize;
        let right = Pos::new(HPos::Right, VPos::Center);
        for (j, s) in self.fig.series.iter().enumerate().step_by(y_step) {
            let at = (x0 - 8, (y1 as f64 - (j as f64 + 0.5) * self.ch) as i32);
            text(root, &s.name, TICK_PX, at, right, &BLACK)?;
        }
        let at = ((x0 + x1) / 2, self.h as i32 - 14);
        let pos = Pos::new(HPos::Center, VPos::Bottom);
        text(root, &self.fig.x_label, DESC_PX, at, pos, &BLACK)?;
        root.draw(&Text::new(
            self.fig.y_label.clone(),
            (14, (y0 + y1) / 2),
            (FONT, DESC_PX)
                .into_font()
                .transform(FontTransform::Rotate270)
                .color(&BLACK)
                .pos(Pos::new(HPos::Center, VPos::Top)),
        ))
        .map_err(|e| e.to_string())
    }

    /// The colour bar right of the map: low at the bottom, high at the top.
    fn draw_bar(&self, root: &Root) -> Result<(), String> {
        let (y0, y1) = (self.y0, self.y1);
        let (bx0, bx1) = (self.x1 + 16, self.x1 + 16 + 16);
        let steps = 24;
        for k in 0..steps {
            let t0 = y1 as f64 - (k + 1) as f64 * (y1 - y0) as f64 / steps as f64;
            let t1 = y1 as f64 - k as f64 * (y1 - y0) as f64 / steps as f64;
            let v = self.lo + (self.hi - self.lo) * (k as f64 + 0.5) / steps as f64;
            let corners = [(bx0, t0.floor() as i32), (bx1, t1.ceil() as i32)];
            rect(root, corners, self.colour(v).filled())?;
        }
        rect(root, [(bx0, y0), (bx1, y1)], BLACK.stroke_width(1))?;
        let left = Pos::new(HPos::Left, VPos::Center);
        text(
            root,
            &self.bar_labels[1],
            TICK_PX,
            (bx1 + 6, y0 + 6),
            left,
            &BLACK,
        )?;
        text(
            root,
            &self.bar_labels[0],
            TICK_PX,
            (bx1 + 6, y1 - 6),
            left,
            &BLACK,
        )
    }
}

fn draw(fig: &Figure, w: u32, h: u32) -> Result<String, String> {
    let map = Map::new(fig, w, h);
    let mut buf = String::new();
    {
        let root = SVGBackend::with_string(&mut buf, (w, h)).into_drawing_area();
        root.fill(&WHITE).map_err(|e| e.to_string())?;
        let top = Pos::new(HPos::Center, VPos::Top);
        text(
            &root,
            &fig.title,
            map.title_px,
            (w as i32 / 2, 20),
            top,
            &BLACK,
        )?;
        map.draw_cells(&root)?;
        map.draw_ticks(&root)?;
        map.draw_bar(&root)?;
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
