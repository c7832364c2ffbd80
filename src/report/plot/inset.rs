//! The highlighted band of a spectrum (the band whose peaks a claim counts): shaded in the plot
//! and drawn again below it, zoomed in, as stems with the counted peaks marked.

use super::*;

/// Height (px) of the zoomed band below the plot.
pub(super) const INSET_H: u32 = 230;
/// The shade of the highlighted band.
const SHADE: RGBColor = RGBColor(250, 236, 204);

impl Frame {
    /// The shade of the highlighted band in the data layer (it zooms with the data).
    pub(super) fn band_shade(&self) -> String {
        let Some([a, b]) = self.inset else {
            return String::new();
        };
        let (dw, dh) = self.data_size();
        let px = |v: f64| (v - self.x[0]) / (self.x[1] - self.x[0]) * dw as f64;
        let (l, r) = (px(a).max(0.0), px(b).min(dw as f64));
        format!(
            "<rect x=\"{}\" y=\"0\" width=\"{}\" height=\"{dh}\" fill=\"#{:02X}{:02X}{:02X}\"/>\n",
            l.round(),
            (r - l).round().max(1.0),
            SHADE.0,
            SHADE.1,
            SHADE.2
        )
    }

    /// The band zoomed in below the plot: the first series as stems, the counted peaks (point
    /// labels inside the band) as dots with their numbers.
    pub(super) fn draw_inset(
        &self,
        root: &DrawingArea<SVGBackend, Shift>,
        fig: &Figure,
    ) -> Result<(), String> {
        let Some(band) = self.inset else {
            return Ok(());
        };
        let e = |e: plotters::drawing::DrawingAreaErrorKind<_>| e.to_string();
        let (_, area) = root.split_vertically(self.h - self.inset_h);
        let inside = |x: f64| x >= band[0] && x <= band[1];
        let pts: Vec<(f64, f64)> = fig
            .series
            .first()
            .map(|s| {
                s.x.iter()
                    .zip(&s.y)
                    .filter(|(x, y)| inside(**x) && y.is_finite())
                    .map(|(x, y)| (*x, *y))
                    .collect()
            })
            .unwrap_or_default();
        let top = pts
            .iter()
            .map(|p| p.1)
            .fold(0.0, f64::max)
            .max(f64::MIN_POSITIVE)
            * 1.25;
        let n = |v: f64| crate::format::sig(v, 3);
        let unit = self
            .x_label
            .rsplit_once('(')
            .map_or("", |(_, u)| u.trim_end_matches(')'));
        let caption = format!(
            "Zoom on {}–{} {unit} (shaded above): the band whose peaks are counted",
            n(band[0]),
            n(band[1])
        );
        let mut ch = ChartBuilder::on(&area)
            .margin_left(14)
            .margin_right(20)
            .margin_top(6)
            .margin_bottom(4)
            .caption(caption, (FONT, SUBTITLE_PX))
            .x_label_area_size(30)
            .y_label_area_size(self.y_label_area)
            .build_cartesian_2d(band[0]..band[1], 0.0..top)
            .map_err(|e| e.to_string())?;
        ch.plotting_area().fill(&SHADE).map_err(e)?;
        let x_fmt = TickFormat::new(band, 6);
        let y_fmt = TickFormat::new([0.0, top], 4);
        let (xf, yf) = (|v: &f64| x_fmt.format(*v), |v: &f64| y_fmt.format(*v));
        ch.configure_mesh()
            .x_labels(6)
            .y_labels(4)
            .max_light_lines(0)
            .bold_line_style(RGBColor(226, 226, 226))
            .label_style((FONT, TICK_PX))
            .x_label_formatter(&xf)
            .y_label_formatter(&yf)
            .draw()
            .map_err(|e| e.to_string())?;
        let colour = self.looks.first().map_or(PALETTE[0], |l| l.colour);
        ch.draw_series(
            pts.iter()
                .map(|&(x, y)| PathElement::new(vec![(x, 0.0), (x, y)], colour.stroke_width(2))),
        )
        .map_err(|e| e.to_string())?;
        for a in fig.annotations.iter().filter(|a| inside(a.x)) {
            let (x, y) = ch.backend_coord(&(a.x, a.y));
            root.draw(&Circle::new((x, y), 3, BLACK.filled()))
                .map_err(e)?;
            let style = (FONT, 13)
                .into_font()
                .color(&BLACK)
                .pos(Pos::new(HPos::Center, VPos::Bottom));
            root.draw_text(&a.text, &style, (x, y - 5))
                .map_err(|e| e.to_string())?;
        }
        Ok(())
    }
}
