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

const WIDTH: u32 = 960;
const HEIGHT: u32 = 540;
const FONT: &str = "sans-serif";
/// Title and subtitle font sizes (px) and the widths they may take.
const TITLE_PX: u32 = 20;
const SUBTITLE_PX: u32 = 15;
const LEGEND_PX: u32 = 14;
const TICK_PX: u32 = 15;
const DESC_PX: u32 = 17;
/// A generous estimate of the advance of one character of DejaVu Sans, in font sizes.
const CHAR_EM: f64 = 0.62;

/// The width (px) `text` takes at font size `px` (plotters writes font sizes divided by 1.24).
fn text_width(text: &str, px: u32) -> f64 {
    text.chars().count() as f64 * CHAR_EM * px as f64 / 1.24
}
/// How many x and y tick labels plotters may place.
const X_TICKS: usize = 10;
const Y_TICKS: usize = 8;
/// Horizontal resolution of zoomable data layers, in data units per screen pixel.
const ZOOM_SCALE: u32 = 1;

/// Tableau-10 colours: distinguishable, print-friendly.
const PALETTE: [RGBColor; 10] = [
    RGBColor(31, 119, 180),
    RGBColor(255, 127, 14),
    RGBColor(44, 160, 44),
    RGBColor(214, 39, 40),
    RGBColor(148, 103, 189),
    RGBColor(140, 86, 75),
    RGBColor(227, 119, 194),
    RGBColor(127, 127, 127),
    RGBColor(188, 189, 34),
    RGBColor(23, 190, 207),
];

/// Indicators keep one colour on every figure of the page (index into `PALETTE`): the paper's
/// Table 5 indicators and, separately, the standard condition indicators.
const INDICATOR_COLOURS: [(&str, usize); 19] = [
    ("RMS", 0),
    ("KU", 1),
    ("SF", 2),
    ("Talaf", 3),
    ("Peak", 4),
    ("CF", 5),
    ("IF", 6),
    ("Thikat", 8),
    ("CF_std", 9),
    ("FM0", 0),
    ("FM4", 1),
    ("M6A", 2),
    ("ER", 3),
    ("SLF", 4),
    ("SI", 9),
    ("NA4", 5),
    ("NA4*", 6),
    ("NB4", 8),
    ("M8A", 7),
];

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
    svg.push_str("<style>.data *{vector-effect:non-scaling-stroke}</style>\n");
    for (class, body) in [("axes", &axes), ("xt", &xt)] {
        svg.push_str(&format!("<g class=\"{class}\">\n{body}</g>\n"));
    }
    svg.push_str(&format!(
        "<svg class=\"data\" x=\"{px0}\" y=\"{py0}\" width=\"{pw}\" height=\"{ph}\" viewBox=\"0 0 {dw} {dh}\" preserveAspectRatio=\"none\">\n{data}</svg>\n"
    ));
    for (class, body) in [("notes", &notes), ("legend", &legend)] {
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
    let mut buf = String::new();
    {
        let root = SVGBackend::with_string(&mut buf, (w, h)).into_drawing_area();
        draw(&root)?;
        root.present().map_err(|e| e.to_string())?;
    }
    let body = buf.split_once(">\n").map(|(_, b)| b).unwrap_or("");
    Ok(body.strip_suffix("</svg>\n").unwrap_or(body).to_string())
}

/// A number for an SVG attribute: round-trips, no exponent noise beyond what `f64` prints.
fn num_attr(v: f64) -> String {
    format!("{v}")
}

/// How a series appears: its colour and how its legend swatch is drawn.
#[derive(Clone, Copy)]
struct Look {
    colour: RGBColor,
}

/// One legend entry.
struct Entry {
    name: String,
    style: SeriesStyle,
    colour: RGBColor,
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
}

impl Frame {
    fn new(fig: &Figure, place: Placement) -> Frame {
        let (x, y) = ranges(fig);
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
        let width = place.width;
        let log_y = wants_log_axis(fig);
        let y = if log_y {
            span(
                fig.series
                    .iter()
                    .flat_map(|s| s.y.iter().map(|v| v.log10())),
                0.05,
            )
        } else {
            y
        };
        let looks = looks(&fig.series);
        let (title, mut subtitle) = short_title(&fig.title, width);
        if let Some(zoom) = zoom_note(fig) {
            subtitle = if subtitle.is_empty() {
                zoom
            } else {
                short_title(&format!("x — {zoom} · {subtitle}"), width).1
            };
        }
        let mut entries = legend_entries(&fig.series, &looks);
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
        let legend = legend_rows(entries, width as f64 - 40.0);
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
        let (mut x, mut y) = (x, y);
        let body_h = if fig.kind == FigureKind::Drawing {
            // equal scales on both axes: the plot takes the data's aspect ratio, between a
            // fifth of its width and a fixed height; the ranges widen to keep the scales equal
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
            plot_h as u32 + 56 + 8
        } else {
            place.height - 60
        };
        let h = head + body_h;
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
        let mut out = String::new();
        for (s, look) in fig.series.iter().zip(&self.looks) {
            let body = layer(dw, dh, |root| self.draw_series_on(root, s, look.colour))?;
            let dash = match s.style {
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

/// Legend entries: a fit drawn with its markers joins their entry (the swatch shows both); a
/// min/max band is one entry ("RMS min/max").
fn legend_entries(series: &[Series], looks: &[Look]) -> Vec<Entry> {
    let mut out: Vec<Entry> = Vec::new();
    for (s, l) in series.iter().zip(looks) {
        if !in_legend(s) {
            continue;
        }
        if let Some(prev) = out.last_mut()
            && prev.colour == l.colour
        {
            if s.style == SeriesStyle::Companion {
                if prev.style == SeriesStyle::Markers {
                    prev.style = SeriesStyle::LineMarkers;
                }
                continue;
            }
            if s.style == SeriesStyle::Envelope && prev.style == SeriesStyle::Envelope {
                let common = common_words(&prev.name, &s.name);
                let rest = |n: &str| n[common.len()..].trim().to_string();
                prev.name = format!("{} {}/{}", common.trim(), rest(&prev.name), rest(&s.name));
                continue;
            }
        }
        out.push(Entry {
            name: s.name.clone(),
            style: s.style,
            colour: l.colour,
        });
    }
    out
}

/// The leading whole words two names share.
fn common_words<'a>(a: &'a str, b: &str) -> &'a str {
    let mut end = 0;
    for ((i, ca), cb) in a.char_indices().zip(b.chars()) {
        if ca != cb {
            break;
        }
        if ca == ' ' {
            end = i;
        }
    }
    &a[..end]
}

/// The width an entry takes in a legend row: swatch, gap, text, spacing.
fn entry_width(e: &Entry) -> f64 {
    30.0 + text_width(&e.name, LEGEND_PX) + 22.0
}

fn row_width(row: &[Entry]) -> f64 {
    row.iter().map(entry_width).sum()
}

/// Entries wrapped into rows no wider than `width`.
fn legend_rows(entries: Vec<Entry>, width: f64) -> Vec<Vec<Entry>> {
    let mut rows: Vec<Vec<Entry>> = Vec::new();
    let mut used = 0.0;
    for e in entries {
        let w = entry_width(&e);
        match rows.last_mut() {
            Some(row) if used + w <= width => {
                row.push(e);
                used += w;
            }
            _ => {
                rows.push(vec![e]);
                used = w;
            }
        }
    }
    rows
}

/// A legend swatch in the style the series is drawn: solid, dashed, markers or both.
fn swatch<DB: DrawingBackend>(
    root: &DrawingArea<DB, Shift>,
    e: &Entry,
    (x, y): (i32, i32),
) -> Result<(), plotters::drawing::DrawingAreaErrorKind<DB::ErrorType>> {
    let c = e.colour;
    match e.style {
        SeriesStyle::Dashed | SeriesStyle::Envelope => {
            for k in 0..3 {
                let a = x + k * 9;
                root.draw(&PathElement::new(
                    vec![(a, y), (a + 5, y)],
                    c.stroke_width(2),
                ))?;
            }
        }
        SeriesStyle::Markers => root.draw(&Circle::new((x + 12, y), 4, c.filled()))?,
        SeriesStyle::LineMarkers => {
            root.draw(&PathElement::new(
                vec![(x, y), (x + 24, y)],
                c.stroke_width(2),
            ))?;
            root.draw(&Circle::new((x + 12, y), 4, c.filled()))?;
        }
        _ => root.draw(&PathElement::new(
            vec![(x, y), (x + 24, y)],
            c.stroke_width(2),
        ))?,
    }
    Ok(())
}

/// Colours: a known indicator keeps its colour across the page (unless the figure shows it more
/// than once); construction lines are grey; envelopes and fits take their series' colour.
fn looks(series: &[Series]) -> Vec<Look> {
    let key = |s: &Series| -> Option<usize> {
        let word = s.name.split_whitespace().next()?;
        INDICATOR_COLOURS
            .iter()
            .find(|(n, _)| *n == word)
            .map(|(_, c)| *c)
    };
    let principal: Vec<&Series> = series.iter().filter(|s| owns_colour(s)).collect();
    let keyed: Vec<Option<usize>> = principal.iter().map(|s| key(s)).collect();
    let distinct = {
        let mut k: Vec<usize> = keyed.iter().flatten().copied().collect();
        let n = k.len();
        k.sort_unstable();
        k.dedup();
        k.len() == n && n == principal.len()
    };
    let mut out = Vec::with_capacity(series.len());
    let mut next = 0;
    let mut last = PALETTE[0];
    for s in series {
        let colour = if s.style == SeriesStyle::Thin {
            RGBColor(110, 110, 110)
        } else if !owns_colour(s) {
            last
        } else {
            let c = match (distinct, key(s)) {
                (true, Some(k)) => PALETTE[k],
                _ => PALETTE[next % PALETTE.len()],
            };
            next += 1;
            last = c;
            c
        };
        out.push(Look { colour });
    }
    out
}

/// Whether a series takes a colour of its own (fits and bands take their series' colour).
fn owns_colour(s: &Series) -> bool {
    !matches!(
        s.style,
        SeriesStyle::Thin | SeriesStyle::Envelope | SeriesStyle::Companion
    )
}

/// Whether a series has a legend entry: every named series but construction lines and the
/// min/max bands (fits are listed: the reader must see which line is fitted).
fn in_legend(s: &Series) -> bool {
    !s.name.is_empty() && !matches!(s.style, SeriesStyle::Thin)
}

/// A title for the figure's head: the part before " — " as the title, the rest as a smaller
/// subtitle, each cut at a word boundary to fit the canvas (the caption has the full text).
fn short_title(title: &str, width: u32) -> (String, String) {
    let (main, sub) = match title.split_once(" — ") {
        Some((a, b)) => (a.trim(), b.trim()),
        None => (title.trim(), ""),
    };
    let fit = |s: &str, px: u32| -> String {
        let max = ((width as f64 - 40.0) / text_width("x", px)) as usize;
        if s.chars().count() <= max {
            return s.to_string();
        }
        // prefer a clause boundary, else a word boundary, then an ellipsis
        let cut: String = s.chars().take(max.saturating_sub(1)).collect();
        let at = cut
            .rfind(" (")
            .filter(|&i| i > max / 2)
            .or_else(|| cut.rfind(", ").filter(|&i| i > max / 2))
            .or_else(|| cut.rfind(' '))
            .unwrap_or(cut.len());
        format!("{}…", cut[..at].trim_end_matches([',', ':', ' ']))
    };
    (fit(main, TITLE_PX), fit(sub, SUBTITLE_PX))
}

/// "Zoom on 9.5–13 kHz" when a signal or spectrum is drawn over part of its data.
fn zoom_note(fig: &Figure) -> Option<String> {
    let r = fig.x_range?;
    if !matches!(fig.kind, FigureKind::TimeSeries | FigureKind::Spectrum) {
        return None;
    }
    let [lo, hi] = span(fig.series.iter().flat_map(|s| s.x.iter().copied()), 0.0);
    let tol = 1e-9 * (hi - lo).abs();
    if r[0] <= lo + tol && r[1] >= hi - tol {
        return None;
    }
    let unit = fig
        .x_label
        .rsplit_once('(')
        .map(|(_, u)| u.trim_end_matches(')').to_string())
        .unwrap_or_default();
    let n = |v: f64| crate::format::sig(v, 4);
    Some(
        format!("Zoom on {}–{} {unit}", n(r[0]), n(r[1]))
            .trim_end()
            .to_string(),
    )
}

/// Lowest and highest finite value, widened by `pad` of the span on each side.
fn span(vals: impl Iterator<Item = f64>, pad: f64) -> [f64; 2] {
    let (mut lo, mut hi) = (f64::INFINITY, f64::NEG_INFINITY);
    for v in vals.filter(|v| v.is_finite()) {
        lo = lo.min(v);
        hi = hi.max(v);
    }
    if !lo.is_finite() {
        return [0.0, 1.0];
    }
    if hi - lo <= f64::EPSILON * hi.abs().max(1e-300) {
        let d = if hi == 0.0 { 1.0 } else { hi.abs() * 0.05 };
        return [lo - d, hi + d];
    }
    [lo - pad * (hi - lo), hi + pad * (hi - lo)]
}

/// Axis ranges: the figure's fixed ranges, else the data's (y padded by 5 %; x padded only for
/// drawings, so that trends and signals start and end at their data). Spectra start at zero.
fn ranges(fig: &Figure) -> ([f64; 2], [f64; 2]) {
    let x_pad = if fig.kind == FigureKind::Drawing {
        0.05
    } else {
        0.0
    };
    let x = fig
        .x_range
        .unwrap_or_else(|| span(fig.series.iter().flat_map(|s| s.x.iter().copied()), x_pad));
    let y = fig.y_range.unwrap_or_else(|| {
        let ys = fig.series.iter().flat_map(|s| {
            s.x.iter()
                .zip(&s.y)
                .filter(|(xv, _)| **xv >= x[0] && **xv <= x[1])
                .map(|(_, yv)| *yv)
        });
        let ann = fig.annotations.iter().map(|a| a.y);
        let mut r = span(ys.chain(ann), 0.05);
        if fig.kind == FigureKind::Spectrum && r[0] < 0.0 && r[1] > 0.0 {
            r[0] = 0.0;
        }
        if !fig.annotations.is_empty() {
            // head room for the point labels (rows of 16 px in a plot of about 420 px)
            let rows = fig.annotations.len().min(4) as f64;
            r[1] += (0.045 * rows + 0.02) * (r[1] - r[0]);
        }
        r
    });
    (x, y)
}

/// Min/max decimation of a uniformly ordered series to about `columns` pixel columns: the lowest
/// and highest point of every column, or only its first point where the column spans no more
/// than `tolerance` (a smooth curve needs one point per column).
pub fn decimate(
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
    if pts.len() <= 2 * columns {
        return pts;
    }
    let width = (range[1] - range[0]) / columns as f64;
    let mut out = Vec::with_capacity(2 * columns + 2);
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
        if pts[hi].1 - pts[lo].1 <= tolerance {
            out.push(pts[i]);
        } else {
            let (a, b) = if lo <= hi { (lo, hi) } else { (hi, lo) };
            out.push(pts[a]);
            out.push(pts[b]);
        }
        i = j;
    }
    // the last point, so that the curve reaches the end of its range
    if out.last() != pts.last() {
        out.extend(pts.last());
    }
    out
}

/// A piecewise-constant series as the corners of its steps (only where the value changes, so a
/// long series with few levels stays small).
fn step_points(s: &Series) -> Vec<(f64, f64)> {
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

type Chart<'a, 'b> = ChartContext<'a, SVGBackend<'b>, Cartesian2d<RangedCoordf64, RangedCoordf64>>;

/// Draws one series; signals and spectra with thin lines so that close lines (sidebands) stay
/// apart.
fn draw_series(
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

/// A chart whose positive values span more than 50:1 (normalised indicators growing a
/// thousandfold) is drawn on a logarithmic y axis, so that the small ones do not flatten.
fn wants_log_axis(fig: &Figure) -> bool {
    if fig.kind != FigureKind::Chart || fig.y_range.is_some() {
        return false;
    }
    let ys = || fig.series.iter().flat_map(|s| s.y.iter().copied());
    let all_positive = ys().all(|v| v.is_finite() && v > 0.0) && ys().next().is_some();
    let (lo, hi) = ys().fold((f64::INFINITY, 0.0f64), |(l, h), v| (l.min(v), h.max(v)));
    all_positive && hi / lo >= 50.0
}

/// The tick values plotters places on an axis.
fn ticks(range: [f64; 2], n: usize) -> Vec<f64> {
    let r: RangedCoordf64 = (range[0]..range[1]).into();
    r.key_points(n)
}

/// One number format for all ticks of an axis: fixed decimals enough for the tick step, or a
/// common exponent when the values are very large or small; values within a millionth of a step
/// of zero print as "0".
struct TickFormat {
    step: f64,
    decimals: usize,
    exponent: Option<i32>,
    /// Ticks are decimal logarithms: print 10^v.
    log: bool,
}

impl TickFormat {
    fn new(range: [f64; 2], n: usize) -> TickFormat {
        let t = ticks(range, n);
        let step = match t.as_slice() {
            [a, b, ..] => (b - a).abs(),
            _ => (range[1] - range[0]).abs(),
        };
        let step = if step > 0.0 && step.is_finite() {
            step
        } else {
            1.0
        };
        let mag = t
            .iter()
            .map(|v| v.abs())
            .filter(|v| *v > step * 1e-6)
            .fold(0.0, f64::max);
        let exponent =
            (mag >= 1e5 || (mag > 0.0 && mag < 1e-3)).then(|| mag.log10().floor() as i32);
        let scaled = step / 10f64.powi(exponent.unwrap_or(0));
        let decimals = (0..=8)
            .find(|&d| {
                let s = scaled * 10f64.powi(d);
                (s - s.round()).abs() < 1e-6 * s.max(1.0)
            })
            .unwrap_or(8) as usize;
        TickFormat {
            step,
            decimals,
            exponent,
            log: false,
        }
    }

    fn log(self, log: bool) -> TickFormat {
        TickFormat { log, ..self }
    }

    fn format(&self, v: f64) -> String {
        if self.log {
            let p = 10f64.powf(v);
            return if (-3.0..=5.0).contains(&v) {
                crate::format::sig(p, 2)
            } else {
                format!("{p:.0e}")
            };
        }
        if v.abs() < self.step * 1e-6 {
            return "0".into();
        }
        let d = self.decimals;
        let s = match self.exponent {
            Some(e) => format!("{:.d$}e{e}", v / 10f64.powi(e)),
            None => format!("{v:.d$}"),
        };
        s.replace('-', "−")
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
}
