//! SVG figures with plotters: one drawing function per figure kind, sharing the axis setup.
//! Nothing physical is computed here; long series are only decimated for drawing (min and max
//! of every pixel column, so that no peak is lost).
//!
//! A figure is composed of layers, each drawn by plotters into its own SVG and spliced into one
//! document as groups the page's script and the browser test can find: `axes` (grid, y ticks,
//! axis names), `xt` (x tick labels, replaced while zoomed), `data` (a nested SVG holding the
//! series, stretched horizontally to zoom), `notes` (point labels) and `legend` (above the plot,
//! never over the data). The outer `<svg>` carries the axis ranges and the plot box as
//! `data-*` attributes for the hover read-out.

use crate::results::{Figure, FigureKind, Series, SeriesStyle};
use plotters::coord::Shift;
use plotters::coord::ranged1d::Ranged;
use plotters::coord::types::RangedCoordf64;
use plotters::prelude::*;
use plotters::style::text_anchor::{HPos, Pos, VPos};

mod axes;
mod compact;
mod inset;
mod legend;
mod series;
pub(super) mod text;

use axes::*;
use inset::INSET_H;
use legend::*;
use series::*;
use text::*;

const WIDTH: u32 = 960;
const HEIGHT: u32 = 540;
/// How many x and y tick labels plotters may place.
const X_TICKS: usize = 10;
const Y_TICKS: usize = 8;
/// Horizontal resolution of zoomable data layers, in data units per screen pixel.
const ZOOM_SCALE: u32 = 1;

/// How the page places a figure: its canvas and, for a family of figures drawn to one scale,
/// the y range they share.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Placement {
    pub width: u32,
    pub height: u32,
    pub y_range: Option<[f64; 2]>,
}

impl Default for Placement {
    fn default() -> Self {
        Placement {
            width: WIDTH,
            height: HEIGHT,
            y_range: None,
        }
    }
}

/// A panel of a grid of two columns (the panels of one paper figure).
pub const PANEL: Placement = Placement {
    width: 640,
    height: 400,
    y_range: None,
};

/// Renders one figure to an SVG document.
pub fn render(fig: &Figure) -> Result<String, String> {
    render_placed(fig, Placement::default())
}

/// The lowest and highest y a signal or spectrum draws within its x range (unpadded), for a
/// y range shared by a family of figures.
pub fn y_extent(fig: &Figure) -> Option<[f64; 2]> {
    let (x, _) = ranges(fig);
    let (mut lo, mut hi) = (f64::INFINITY, f64::NEG_INFINITY);
    for s in &fig.series {
        for (xv, yv) in s.x.iter().zip(&s.y) {
            if *xv >= x[0] && *xv <= x[1] && yv.is_finite() {
                lo = lo.min(*yv);
                hi = hi.max(*yv);
            }
        }
    }
    (lo < hi).then_some([lo, hi])
}

/// Renders one figure on a given canvas, with an optional shared y range.
pub fn render_placed(fig: &Figure, place: Placement) -> Result<String, String> {
    if fig.kind == FigureKind::HeatMap {
        return super::heatmap::render(fig, place.width, place.height);
    }
    let frame = Frame::new(fig, place);
    let e = |e: String| format!("figure `{}`: {e}", fig.id);
    let axes = layer(frame.w, frame.h, |root| frame.draw_axes(root, fig)).map_err(e)?;
    let xt = layer(frame.w, frame.h, |root| frame.draw_x_ticks(root)).map_err(e)?;
    let (dw, dh) = frame.data_size();
    let data = frame.data_layer(fig).map_err(e)?;
    let notes = layer(frame.w, frame.h, |root| frame.draw_annotations(root, fig)).map_err(e)?;
    let legend = layer(frame.w, frame.h, |root| frame.draw_legend(root)).map_err(e)?;
    let inset = layer(frame.w, frame.h, |root| frame.draw_inset(root, fig)).map_err(e)?;
    let [px0, py0, px1, py1] = frame.plot;
    let (pw, ph) = (px1 - px0, py1 - py0);
    let zoom = if frame.zoomable {
        " data-zoom=\"x\""
    } else {
        ""
    };
    let mut svg = String::with_capacity(axes.len() + data.len() + 2048);
    svg.push_str(&format!(
        "<svg width=\"{w}\" height=\"{h}\" viewBox=\"0 0 {w} {h}\" xmlns=\"http://www.w3.org/2000/svg\" \
         class=\"fig\" data-x=\"{} {}\" data-y=\"{} {}\" data-plot=\"{px0} {py0} {pw} {ph}\"{zoom}>\n",
        num_attr(frame.x[0]),
        num_attr(frame.x[1]),
        num_attr(frame.y_axis[0]),
        num_attr(frame.y_axis[1]),
        w = frame.w,
        h = frame.h,
    ));
    svg.push_str(
        "<style>.fig text{font-family:sans-serif}.data *{vector-effect:non-scaling-stroke}</style>\n",
    );
    for (class, body) in [("axes", &axes), ("xt", &xt)] {
        svg.push_str(&format!("<g class=\"{class}\">\n{body}</g>\n"));
    }
    svg.push_str(&format!(
        "<svg class=\"data\" x=\"{px0}\" y=\"{py0}\" width=\"{pw}\" height=\"{ph}\" viewBox=\"0 0 {dw} {dh}\" preserveAspectRatio=\"none\">\n{data}</svg>\n"
    ));
    for (class, body) in [("notes", &notes), ("legend", &legend), ("inset", &inset)] {
        if !body.trim().is_empty() {
            svg.push_str(&format!("<g class=\"{class}\">\n{body}</g>\n"));
        }
    }
    svg.push_str("</svg>\n");
    Ok(svg)
}

/// Draws into a fresh SVG of the given size and returns its elements without the `<svg>` tags.
fn layer(
    w: u32,
    h: u32,
    draw: impl FnOnce(&DrawingArea<SVGBackend, Shift>) -> Result<(), String>,
) -> Result<String, String> {
    layer_of(w, h, true, draw)
}

/// [`layer`], keeping two-point polylines as they are when `segments` is false (data layers).
fn layer_of(
    w: u32,
    h: u32,
    segments: bool,
    draw: impl FnOnce(&DrawingArea<SVGBackend, Shift>) -> Result<(), String>,
) -> Result<String, String> {
    let mut buf = String::new();
    {
        let root = SVGBackend::with_string(&mut buf, (w, h)).into_drawing_area();
        draw(&root)?;
        root.present().map_err(|e| e.to_string())?;
    }
    let body = buf.split_once(">\n").map(|(_, b)| b).unwrap_or("");
    Ok(compact::compact(
        body.strip_suffix("</svg>\n").unwrap_or(body),
        segments,
    ))
}

/// A number for an SVG attribute: round-trips, no exponent noise beyond what `f64` prints.
fn num_attr(v: f64) -> String {
    format!("{v}")
}

/// The y range drawn (in axis units: decimal logarithms on a log axis): the figure's own, or
/// the range shared by its family padded by 5 % (from zero for a spectrum, with head room for
/// point labels).
fn y_range(fig: &Figure, place: Placement, log_y: bool) -> [f64; 2] {
    let (_, y) = ranges(fig);
    let y = match place.y_range {
        Some([lo, hi]) if fig.y_range.is_none() => {
            let mut r = [lo - 0.05 * (hi - lo), hi + 0.05 * (hi - lo)];
            if fig.kind == FigureKind::Spectrum && lo >= 0.0 {
                r[0] = 0.0;
            }
            if !fig.annotations.is_empty() {
                let rows = fig.annotations.len().min(4) as f64;
                r[1] += (0.045 * rows + 0.02) * (r[1] - r[0]);
            }
            r
        }
        _ => y,
    };
    if log_y {
        span(
            fig.series
                .iter()
                .flat_map(|s| s.y.iter().map(|v| v.log10())),
            0.05,
        )
    } else {
        y
    }
}

/// The legend's rows: every series drawn, a coinciding one named as dashed on the other; the
/// only entry is left out when each of its words is in the title already (the title says it).
fn legend_of(
    fig: &Figure,
    looks: &[Look],
    coincide: &[Option<usize>],
    width: u32,
) -> Vec<Vec<Entry>> {
    let named: Vec<Series> = fig
        .series
        .iter()
        .zip(coincide)
        .map(|(s, c)| match c {
            Some(i) => Series {
                name: format!("{} (dashed: on {})", s.name, fig.series[*i].name),
                ..s.clone()
            },
            None => s.clone(),
        })
        .collect();
    let mut entries = legend_entries(&named, looks);
    let title_lc = fig.title.to_lowercase();
    if let [only] = entries.as_slice()
        && only
            .name
            .to_lowercase()
            .split_whitespace()
            .all(|w| title_lc.contains(w))
    {
        entries.clear();
    }
    legend_rows(entries, width as f64 - 40.0)
}

/// Equal scales on both axes of a drawing: the plot takes the data's aspect ratio, between a
/// fifth of its width and a fixed height; the ranges widen to keep the scales equal. Returns
/// the ranges and the height of the chart body.
fn equal_scales(
    mut x: [f64; 2],
    mut y: [f64; 2],
    w: u32,
    y_label_area: u32,
) -> ([f64; 2], [f64; 2], u32) {
    let plot_w = (w - y_label_area - 14 - 20) as f64;
    let plot_h = (plot_w * (y[1] - y[0]) / (x[1] - x[0])).clamp(0.2 * plot_w, 620.0);
    let widen = |r: &mut [f64; 2], span: f64| {
        if span > r[1] - r[0] {
            let c = 0.5 * (r[0] + r[1]);
            *r = [c - 0.5 * span, c + 0.5 * span];
        }
    };
    widen(&mut x, (y[1] - y[0]) * plot_w / plot_h);
    widen(&mut y, (x[1] - x[0]) * plot_h / plot_w);
    (x, y, plot_h as u32 + 56 + 8)
}

/// The layout of one figure: canvas, title, legend rows, plot box and axis ranges.
struct Frame {
    w: u32,
    h: u32,
    kind: FigureKind,
    title: String,
    subtitle: String,
    x_label: String,
    y_label: String,
    /// Data ranges drawn (x; y in data units).
    x: [f64; 2],
    y_axis: [f64; 2],
    /// The y axis is logarithmic: `y_axis` holds decimal logarithms.
    log_y: bool,
    /// Pixel box of the plot area: left, top, right, bottom.
    plot: [i32; 4],
    head: u32,
    y_label_area: u32,
    looks: Vec<Look>,
    legend: Vec<Vec<Entry>>,
    zoomable: bool,
    /// The highlighted x band of a signal or spectrum, drawn zoomed in below the plot, and the
    /// height (px) that zoom takes (0 without one).
    inset: Option<[f64; 2]>,
    inset_h: u32,
    /// Per series: the earlier series it coincides with (drawn dashed over it), if any.
    coincide: Vec<Option<usize>>,
}

impl Frame {
    fn new(fig: &Figure, place: Placement) -> Frame {
        let log_y = wants_log_axis(fig);
        let y = y_range(fig, place, log_y);
        let width = place.width;
        let looks = looks(&fig.series);
        let (title, mut subtitle) = short_title(&fig.title, width);
        if let Some(zoom) = zoom_note(fig) {
            subtitle = if subtitle.is_empty() {
                zoom
            } else {
                short_title(&format!("x — {zoom} · {subtitle}"), width).1
            };
        }
        let coincide = coinciding(fig, y, log_y);
        let legend = legend_of(fig, &looks, &coincide, width);
        let head = 12
            + (TITLE_PX as f64 * 1.3) as u32
            + if subtitle.is_empty() {
                0
            } else {
                (SUBTITLE_PX as f64 * 1.35) as u32
            }
            + legend.len() as u32 * 24
            + 6;
        let y_fmt = TickFormat::new(y, Y_TICKS).log(log_y);
        let widest = ticks(y, Y_TICKS)
            .iter()
            .map(|v| text_width(&y_fmt.format(*v), TICK_PX))
            .fold(0.0, f64::max);
        let y_label_area = widest as u32 + 14 + DESC_PX + 14;
        let w = width;
        let (x, _) = ranges(fig);
        let (x, y, body_h) = if fig.kind == FigureKind::Drawing {
            equal_scales(x, y, w, y_label_area)
        } else {
            (x, y, place.height - 60)
        };
        let inset = fig
            .highlight
            .filter(|b| fig.kind == FigureKind::Spectrum && b[1] > b[0]);
        let inset_h = if inset.is_some() { INSET_H } else { 0 };
        let h = head + body_h + inset_h;
        let mut frame = Frame {
            w,
            h,
            kind: fig.kind,
            title,
            subtitle,
            x_label: fig.x_label.clone(),
            y_label: if log_y {
                format!("{} (log scale)", fig.y_label)
            } else {
                fig.y_label.clone()
            },
            x,
            y_axis: y,
            log_y,
            plot: [0; 4],
            head,
            y_label_area,
            looks,
            legend,
            zoomable: matches!(fig.kind, FigureKind::TimeSeries | FigureKind::Spectrum),
            inset,
            inset_h,
            coincide,
        };
        frame.plot = frame.plot_box();
        frame
    }

    /// The chart body below the title and legend.
    fn body<'a, 'b>(
        &self,
        root: &DrawingArea<SVGBackend<'b>, Shift>,
    ) -> Result<Chart<'a, 'b>, String> {
        let (_, body) = root.split_vertically(self.head);
        let (body, _) = body.split_vertically(self.h - self.head - self.inset_h);
        ChartBuilder::on(&body)
            .margin_left(14)
            .margin_right(20)
            .margin_bottom(8)
            .x_label_area_size(56)
            .y_label_area_size(self.y_label_area)
            .build_cartesian_2d(self.x[0]..self.x[1], self.y_axis[0]..self.y_axis[1])
            .map_err(|e| e.to_string())
    }

    fn plot_box(&self) -> [i32; 4] {
        let mut buf = String::new();
        let root = SVGBackend::with_string(&mut buf, (self.w, self.h)).into_drawing_area();
        match self.body(&root) {
            Ok(ch) => {
                let (xr, yr) = ch.plotting_area().get_pixel_range();
                [xr.start, yr.start, xr.end, yr.end]
            }
            Err(_) => [0, 0, self.w as i32, self.h as i32],
        }
    }

    /// A data value in axis units.
    fn y_of(&self, v: f64) -> f64 {
        if self.log_y { v.log10() } else { v }
    }

    fn data_size(&self) -> (u32, u32) {
        let [px0, py0, px1, py1] = self.plot;
        let scale = if self.zoomable { ZOOM_SCALE } else { 1 };
        (((px1 - px0) as u32) * scale, (py1 - py0) as u32)
    }

    fn draw_axes(
        &self,
        root: &DrawingArea<SVGBackend, Shift>,
        _fig: &Figure,
    ) -> Result<(), String> {
        root.fill(&WHITE).map_err(|e| e.to_string())?;
        let centre = Pos::new(HPos::Center, VPos::Top);
        let title = (FONT, TITLE_PX).into_font().color(&BLACK).pos(centre);
        root.draw_text(&self.title, &title, (self.w as i32 / 2, 10))
            .map_err(|e| e.to_string())?;
        if !self.subtitle.is_empty() {
            let sub = (FONT, SUBTITLE_PX)
                .into_font()
                .color(&RGBColor(80, 80, 80))
                .pos(centre);
            let y = 10 + (TITLE_PX as f64 * 1.3) as i32;
            root.draw_text(&self.subtitle, &sub, (self.w as i32 / 2, y))
                .map_err(|e| e.to_string())?;
        }
        let mut ch = self.body(root)?;
        let y_fmt = TickFormat::new(self.y_axis, Y_TICKS).log(self.log_y);
        let y_tick = |v: &f64| y_fmt.format(*v);
        ch.configure_mesh()
            .x_desc(&self.x_label)
            .y_desc(&self.y_label)
            .axis_desc_style((FONT, DESC_PX))
            .x_label_style((FONT, TICK_PX).into_font().color(&TRANSPARENT))
            .y_label_style((FONT, TICK_PX))
            .x_labels(X_TICKS)
            .y_labels(Y_TICKS)
            .max_light_lines(0)
            .bold_line_style(RGBColor(226, 226, 226))
            .y_label_formatter(&y_tick)
            .draw()
            .map_err(|e| e.to_string())
    }

    fn draw_x_ticks(&self, root: &DrawingArea<SVGBackend, Shift>) -> Result<(), String> {
        let mut ch = self.body(root)?;
        let x_fmt = TickFormat::new(self.x, X_TICKS);
        let x_tick = |v: &f64| x_fmt.format(*v);
        ch.configure_mesh()
            .disable_mesh()
            .axis_style(TRANSPARENT)
            .x_label_style((FONT, TICK_PX))
            .y_label_style((FONT, TICK_PX).into_font().color(&TRANSPARENT))
            .x_labels(X_TICKS)
            .y_labels(Y_TICKS)
            .max_light_lines(0)
            .x_label_formatter(&x_tick)
            .draw()
            .map_err(|e| e.to_string())
    }

    /// The series, each drawn into its own group; dashed lines are one polyline each with a
    /// dash pattern on their group (not hundreds of dash segments).
    fn data_layer(&self, fig: &Figure) -> Result<String, String> {
        let (dw, dh) = self.data_size();
        let mut out = self.band_shade();
        for ((s, look), on) in fig.series.iter().zip(&self.looks).zip(&self.coincide) {
            let body = layer_of(dw, dh, false, |root| {
                self.draw_series_on(root, s, look.colour)
            })?;
            let dash = match s.style {
                _ if on.is_some() => " stroke-dasharray=\"6 6\"",
                SeriesStyle::Dashed => " stroke-dasharray=\"8 5\"",
                SeriesStyle::Envelope => " stroke-dasharray=\"5 4\"",
                _ => "",
            };
            out.push_str(&format!("<g class=\"series\"{dash}>\n{body}</g>\n"));
        }
        Ok(out)
    }

    fn draw_series_on(
        &self,
        root: &DrawingArea<SVGBackend, Shift>,
        s: &Series,
        colour: RGBColor,
    ) -> Result<(), String> {
        let (dw, dh) = self.data_size();
        let mut ch = ChartBuilder::on(root)
            .build_cartesian_2d(self.x[0]..self.x[1], self.y_axis[0]..self.y_axis[1])
            .map_err(|e| e.to_string())?;
        // half a pixel of the data layer: finer detail cannot be drawn
        let tolerance = 0.5 * (self.y_axis[1] - self.y_axis[0]) / dh.max(1) as f64;
        let pts: Vec<(f64, f64)> = match s.style {
            SeriesStyle::Step => step_points(s),
            _ if self.zoomable => decimate(&s.x, &s.y, self.x, dw as usize, tolerance),
            _ => {
                s.x.iter()
                    .zip(&s.y)
                    .map(|(a, b)| (*a, self.y_of(*b)))
                    .filter(|(a, b)| a.is_finite() && b.is_finite())
                    .collect()
            }
        };
        draw_series(&mut ch, s.style, self.kind, pts, colour)
    }

    /// Point labels: a dot on the point and its text in the head room above the data, on the
    /// first row where it overlaps no other label, joined to its point by a thin leader line.
    fn draw_annotations(
        &self,
        root: &DrawingArea<SVGBackend, Shift>,
        fig: &Figure,
    ) -> Result<(), String> {
        if fig.annotations.is_empty() {
            return Ok(());
        }
        let ch = self.body(root)?;
        let [px0, py0, px1, _] = self.plot;
        let font_h = 16;
        let mut placed: Vec<(i32, i32, i32)> = Vec::new(); // (row, left, right)
        let mut order: Vec<&crate::results::Annotation> = fig.annotations.iter().collect();
        order.sort_by(|a, b| a.x.total_cmp(&b.x));
        let e = |e: plotters::drawing::DrawingAreaErrorKind<_>| e.to_string();
        for a in order {
            let (x, y) = ch.backend_coord(&(a.x, self.y_of(a.y)));
            let tw = text_width(&a.text, 13) as i32 + 6;
            let left = (x - tw / 2).clamp(px0 + 2, (px1 - tw - 2).max(px0 + 2));
            let row = (0..)
                .find(|r| {
                    !placed
                        .iter()
                        .any(|(pr, l, rt)| pr == r && left < rt + 4 && left + tw + 4 > *l)
                })
                .unwrap_or(0);
            placed.push((row, left, left + tw));
            let top = py0 + 3 + row * font_h;
            root.draw(&Circle::new((x, y), 3, BLACK.filled()))
                .map_err(e)?;
            if y - 4 > top + font_h {
                root.draw(&PathElement::new(
                    vec![(x, top + font_h), (x, y - 4)],
                    RGBColor(150, 150, 150).stroke_width(1),
                ))
                .map_err(e)?;
            }
            let style = (FONT, 13)
                .into_font()
                .color(&BLACK)
                .pos(Pos::new(HPos::Left, VPos::Top));
            root.draw_text(&a.text, &style, (left + 3, top + 1))
                .map_err(|e| e.to_string())?;
        }
        Ok(())
    }

    /// The legend: rows of entries centred above the plot, swatches drawn as the series are.
    fn draw_legend(&self, root: &DrawingArea<SVGBackend, Shift>) -> Result<(), String> {
        if self.legend.is_empty() {
            return Ok(());
        }
        let top = self.head as i32 - 6 - self.legend.len() as i32 * 24;
        let e = |e: plotters::drawing::DrawingAreaErrorKind<_>| e.to_string();
        let widest = self.legend.iter().map(|r| row_width(r)).fold(0.0, f64::max) as i32;
        let left = (self.w as i32 - widest) / 2;
        root.draw(&Rectangle::new(
            [
                (left - 8, top - 2),
                (left + widest + 4, top + self.legend.len() as i32 * 24),
            ],
            RGBColor(190, 190, 190).stroke_width(1),
        ))
        .map_err(e)?;
        for (r, row) in self.legend.iter().enumerate() {
            let y = top + 10 + r as i32 * 24;
            let mut x = left + (widest - row_width(row) as i32) / 2;
            for entry in row {
                swatch(root, entry, (x, y)).map_err(e)?;
                let style = (FONT, LEGEND_PX)
                    .into_font()
                    .color(&BLACK)
                    .pos(Pos::new(HPos::Left, VPos::Center));
                root.draw_text(&entry.name, &style, (x + 30, y))
                    .map_err(|e| e.to_string())?;
                x += entry_width(entry) as i32;
            }
        }
        Ok(())
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn decimation_keeps_every_column_extreme() {
        let n = 20_000;
        let x: Vec<f64> = (0..n).map(|i| i as f64).collect();
        let mut y: Vec<f64> = x.iter().map(|t| (t * 0.01).sin()).collect();
        y[12_345] = 7.0; // an isolated spike
        y[3] = -9.0;
        let d = decimate(&x, &y, [0.0, n as f64], 500, 0.0);
        assert!(d.len() <= 1003);
        assert!(d.iter().any(|p| p.1 == 7.0));
        assert!(d.iter().any(|p| p.1 == -9.0));
        assert!(d.windows(2).all(|w| w[1].0 >= w[0].0), "order kept");
    }

    fn chart(title: &str, series: Vec<Series>) -> Figure {
        Figure {
            id: "f".into(),
            paper_figure: None,
            kind: FigureKind::Chart,
            title: title.into(),
            x_label: "CLP (%)".into(),
            y_label: "KU".into(),
            x_range: None,
            y_range: None,
            series,
            annotations: vec![],
            notes: vec![],
            highlight: None,
        }
    }

    fn line(name: &str, style: SeriesStyle, y: Vec<f64>) -> Series {
        Series {
            name: name.into(),
            style,
            x: (0..y.len()).map(|i| 5.0 * i as f64).collect(),
            y,
        }
    }

    #[test]
    fn renders_an_svg_with_title_axes_and_legend() {
        let fig = chart(
            "A <title> & more",
            vec![line(
                "residual",
                SeriesStyle::LineMarkers,
                vec![1.0, 2.0, 4.0],
            )],
        );
        let svg = render(&fig).unwrap();
        assert!(svg.starts_with("<svg"));
        assert!(svg.contains("A &lt;title&gt; &amp; more"));
        assert!(svg.contains("CLP (%)") && svg.contains("residual"));
        for group in ["class=\"axes\"", "class=\"data\"", "class=\"legend\""] {
            assert!(svg.contains(group), "{group}");
        }
    }

    #[test]
    fn ticks_snap_to_zero_and_share_one_format() {
        // a symmetric range whose tick arithmetic leaves float noise at zero
        let f = TickFormat::new([-0.35, 0.37], 8);
        let labels: Vec<String> = ticks([-0.35, 0.37], 8)
            .iter()
            .map(|v| f.format(*v))
            .collect();
        assert!(labels.contains(&"0".to_string()), "{labels:?}");
        assert!(labels.iter().all(|l| !l.contains('e')), "{labels:?}");
        let decimals: Vec<usize> = labels
            .iter()
            .filter(|l| *l != "0")
            .map(|l| l.split('.').nth(1).map_or(0, str::len))
            .collect();
        assert!(decimals.windows(2).all(|w| w[0] == w[1]), "{labels:?}");
        // tiny values: one exponent for the whole axis
        let f = TickFormat::new([0.0, 0.00042], 8);
        let labels: Vec<String> = ticks([0.0, 0.00042], 8)
            .iter()
            .map(|v| f.format(*v))
            .collect();
        let exps: Vec<&str> = labels
            .iter()
            .filter_map(|l| l.split_once('e'))
            .map(|p| p.1)
            .collect();
        assert!(
            !exps.is_empty() && exps.windows(2).all(|w| w[0] == w[1]),
            "{labels:?}"
        );
        assert_eq!(labels[0], "0");
    }

    #[test]
    fn long_titles_are_cut_to_fit_and_split_at_the_dash() {
        let long = "Time-domain indicators of the residual signal, percentage change (%) — \
                    Scenario 3: cracks of different lengths on non-consecutive teeth (Table 6), \
                    CLP 5…30 %, cases 1 to 11 with their crack lengths";
        let (t, s) = short_title(long, WIDTH);
        assert_eq!(
            t,
            "Time-domain indicators of the residual signal, percentage change (%)"
        );
        assert!(text_width(&s, SUBTITLE_PX) <= WIDTH as f64 - 40.0);
        assert!(s.ends_with('…'), "{s}");
    }

    #[test]
    fn indicators_keep_their_colour_and_fits_join_the_legend() {
        let a = looks(&[
            line("KU", SeriesStyle::LineMarkers, vec![1.0, 2.0]),
            line("RMS", SeriesStyle::LineMarkers, vec![1.0, 2.0]),
        ]);
        let b = looks(&[line("RMS", SeriesStyle::LineMarkers, vec![1.0, 2.0])]);
        assert_eq!(a[1].colour, b[0].colour);
        assert_ne!(a[0].colour, a[1].colour);
        let fit = line("degree-1 fit", SeriesStyle::Envelope, vec![1.0, 2.0]);
        assert!(in_legend(&fit));
    }

    #[test]
    fn an_indicator_of_two_sweeps_keeps_its_colour_in_both_styles() {
        let l = looks(&[
            line("RMS, model A", SeriesStyle::LineMarkers, vec![1.0, 2.0]),
            line("KU, model A", SeriesStyle::LineMarkers, vec![1.0, 2.0]),
            line("RMS, model B", SeriesStyle::Dashed, vec![1.0, 2.0]),
            line("KU, model B", SeriesStyle::Dashed, vec![1.0, 2.0]),
        ]);
        let alone = looks(&[
            line("KU", SeriesStyle::LineMarkers, vec![1.0, 2.0]),
            line("RMS", SeriesStyle::LineMarkers, vec![1.0, 2.0]),
        ]);
        assert_eq!(l[0].colour, l[2].colour);
        assert_eq!(l[1].colour, l[3].colour);
        assert_eq!(l[0].colour, alone[1].colour);
        assert_ne!(l[0].colour, l[1].colour);
        // the same indicator twice in one style: no indicator colours (lines would merge)
        let same = looks(&[
            line("RMS, model A", SeriesStyle::LineMarkers, vec![1.0, 2.0]),
            line("RMS, model B", SeriesStyle::LineMarkers, vec![1.0, 2.0]),
        ]);
        assert_ne!(same[0].colour, same[1].colour);
    }
}
