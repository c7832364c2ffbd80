//! Axes: ranges, titles that fit, a logarithmic y axis where values span decades, and tick
//! labels with one format per axis that snap to zero.

use super::*;

/// A title for the figure's head: the part before " — " as the title, the rest as a smaller
/// subtitle, each cut at a word boundary to fit the canvas (the caption has the full text).
pub(super) fn short_title(title: &str, width: u32) -> (String, String) {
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
pub(super) fn zoom_note(fig: &Figure) -> Option<String> {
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
pub(super) fn span(vals: impl Iterator<Item = f64>, pad: f64) -> [f64; 2] {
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
pub(super) fn ranges(fig: &Figure) -> ([f64; 2], [f64; 2]) {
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

/// A chart whose positive values span more than 50:1 (normalised indicators growing a
/// thousandfold) is drawn on a logarithmic y axis, so that the small ones do not flatten.
pub(super) fn wants_log_axis(fig: &Figure) -> bool {
    if fig.kind != FigureKind::Chart || fig.y_range.is_some() {
        return false;
    }
    let ys = || fig.series.iter().flat_map(|s| s.y.iter().copied());
    let all_positive = ys().all(|v| v.is_finite() && v > 0.0) && ys().next().is_some();
    let (lo, hi) = ys().fold((f64::INFINITY, 0.0f64), |(l, h), v| (l.min(v), h.max(v)));
    all_positive && hi / lo >= 50.0
}

/// The tick values plotters places on an axis.
pub(super) fn ticks(range: [f64; 2], n: usize) -> Vec<f64> {
    let r: RangedCoordf64 = (range[0]..range[1]).into();
    r.key_points(n)
}

/// One number format for all ticks of an axis: fixed decimals enough for the tick step, or a
/// common exponent when the values are very large or small; values within a millionth of a step
/// of zero print as "0".
pub(super) struct TickFormat {
    step: f64,
    decimals: usize,
    exponent: Option<i32>,
    /// Ticks are decimal logarithms: print 10^v.
    log: bool,
}

impl TickFormat {
    pub(super) fn new(range: [f64; 2], n: usize) -> TickFormat {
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

    pub(super) fn log(self, log: bool) -> TickFormat {
        TickFormat { log, ..self }
    }

    pub(super) fn format(&self, v: f64) -> String {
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
