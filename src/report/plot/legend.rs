//! Legends and colours: one colour per indicator across the page, legend entries and rows,
//! swatches drawn in the style of their series.

use super::*;

/// Tableau-10 colours: distinguishable, print-friendly.
pub(super) const PALETTE: [RGBColor; 10] = [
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
pub(super) const INDICATOR_COLOURS: [(&str, usize); 19] = [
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

/// How a series appears: its colour and how its legend swatch is drawn.
#[derive(Clone, Copy)]
pub(super) struct Look {
    pub(super) colour: RGBColor,
}

/// One legend entry.
pub(super) struct Entry {
    pub(super) name: String,
    pub(super) style: SeriesStyle,
    pub(super) colour: RGBColor,
}

/// Legend entries: a fit drawn with its markers joins their entry (the swatch shows both); a
/// min/max band is one entry ("RMS min/max").
pub(super) fn legend_entries(series: &[Series], looks: &[Look]) -> Vec<Entry> {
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
pub(super) fn common_words<'a>(a: &'a str, b: &str) -> &'a str {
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
pub(super) fn entry_width(e: &Entry) -> f64 {
    30.0 + text_width(&e.name, LEGEND_PX) + 22.0
}

pub(super) fn row_width(row: &[Entry]) -> f64 {
    row.iter().map(entry_width).sum()
}

/// Entries wrapped into rows no wider than `width`.
pub(super) fn legend_rows(entries: Vec<Entry>, width: f64) -> Vec<Vec<Entry>> {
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
pub(super) fn swatch<DB: DrawingBackend>(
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
pub(super) fn looks(series: &[Series]) -> Vec<Look> {
    // "RMS" or "RMS, <sweep label>" (a sweep drawn over another, in its own style)
    let key = |s: &Series| -> Option<usize> {
        let word = s.name.split_whitespace().next()?.trim_end_matches(',');
        INDICATOR_COLOURS
            .iter()
            .find(|(n, _)| *n == word)
            .map(|(_, c)| *c)
    };
    let principal: Vec<&Series> = series.iter().filter(|s| owns_colour(s)).collect();
    // every principal series an indicator, each (indicator, style) once: an indicator drawn
    // for two sweeps keeps its colour, the sweeps told apart by their style
    let keyed: Vec<Option<(usize, u8)>> = principal
        .iter()
        .map(|s| key(s).map(|k| (k, s.style as u8)))
        .collect();
    let distinct = {
        let mut k: Vec<(usize, u8)> = keyed.iter().flatten().copied().collect();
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
pub(super) fn owns_colour(s: &Series) -> bool {
    !matches!(
        s.style,
        SeriesStyle::Thin | SeriesStyle::Envelope | SeriesStyle::Companion
    )
}

/// Whether a series has a legend entry: every named series but construction lines and the
/// min/max bands (fits are listed: the reader must see which line is fitted).
pub(super) fn in_legend(s: &Series) -> bool {
    !s.name.is_empty() && !matches!(s.style, SeriesStyle::Thin)
}

/// Per series of a chart: the earlier series whose line it covers (same x, every y within
/// 1 % of the axis span, a few pixels), so that the later one is drawn dashed and its legend says so.
pub(super) fn coinciding(fig: &Figure, y_axis: [f64; 2], log: bool) -> Vec<Option<usize>> {
    let s = &fig.series;
    let tol = 0.01 * (y_axis[1] - y_axis[0]).abs();
    let at = |v: f64| if log { v.log10() } else { v };
    (0..s.len())
        .map(|j| {
            if fig.kind != FigureKind::Chart || !owns_colour(&s[j]) || s[j].y.len() < 2 {
                return None;
            }
            (0..j).find(|&i| {
                owns_colour(&s[i])
                    && s[i].x == s[j].x
                    && s[i].y.len() == s[j].y.len()
                    && s[i]
                        .y
                        .iter()
                        .zip(&s[j].y)
                        .all(|(a, b)| (at(*a) - at(*b)).abs() <= tol)
            })
        })
        .collect()
}
