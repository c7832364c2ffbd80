//! Smaller SVG for the same drawing: plotters writes every attribute on every element, most of
//! them SVG defaults (`opacity="1"`, `stroke-width="1"`, `stroke="none"`, black fill) and font
//! sizes with sixteen digits. This pass drops the defaults, moves the font family to the
//! figure's style sheet, rounds font sizes to 0.01 px, joins runs of grid lines into one path
//! and runs of equal markers into one group. The picture does not change.

/// Attributes whose value is the SVG default (or set once by the figure's style sheet).
const DEFAULTS: [&str; 5] = [
    " opacity=\"1\"",
    " stroke-width=\"1\"",
    " stroke=\"none\"",
    " fill=\"#000000\"",
    " font-family=\"sans-serif\"",
];

/// The compacted body of one layer (elements one per line, as plotters writes them); with
/// `segments`, two-point polylines (tick marks, swatches) join the runs of lines too (not in
/// the data layer, whose polylines the page's script reads).
pub(super) fn compact(body: &str, segments: bool) -> String {
    let mut out = String::with_capacity(body.len() / 2);
    let mut lines = Lines::default();
    let mut marks = Marks::default();
    let mut text = body.lines().peekable();
    while let Some(raw) = text.next() {
        let mut el = strip_defaults(raw);
        // a text element spans three lines: tag, content, end tag
        if el.starts_with("<text") && !el.ends_with("</text>") {
            let content = text.next().unwrap_or("");
            let end = text.next().unwrap_or("</text>");
            el = format!("{el}{}{end}", content.trim());
        }
        let line = lines.take(&el, segments);
        if !line {
            lines.flush(&mut out);
        }
        let mark = !line && marks.take(&el);
        if !mark {
            marks.flush(&mut out);
        }
        if !line && !mark {
            out.push_str(&el);
            out.push('\n');
        }
    }
    lines.flush(&mut out);
    marks.flush(&mut out);
    out
}

fn strip_defaults(el: &str) -> String {
    let mut s = el.to_string();
    for d in DEFAULTS {
        if s.contains(d) {
            s = s.replace(d, "");
        }
    }
    if let Some(i) = s.find("font-size=\"") {
        let start = i + "font-size=\"".len();
        if let Some(len) = s[start..].find('"')
            && let Ok(v) = s[start..start + len].parse::<f64>()
        {
            s.replace_range(start..start + len, &short(v));
        }
    }
    if let Some(i) = s.find(" \"/>")
        && s.starts_with("<polyline")
    {
        s.replace_range(i..i + 1, "");
    }
    s
}

/// A number with at most two decimals, without trailing zeros.
fn short(v: f64) -> String {
    let t = format!("{v:.2}");
    t.trim_end_matches('0').trim_end_matches('.').to_string()
}

/// The value of attribute `name` in an element.
fn attr<'a>(el: &'a str, name: &str) -> Option<&'a str> {
    let key = format!(" {name}=\"");
    let i = el.find(&key)? + key.len();
    Some(&el[i..i + el[i..].find('"')?])
}

/// A run of `<line>` elements with the same style, drawn as one path.
#[derive(Default)]
struct Lines {
    style: String,
    d: String,
}

impl Lines {
    /// The style (attributes other than the coordinates) and the end points of a straight
    /// segment: a `<line>`, or a `<polyline>` of two points when `polylines` is set.
    fn segment(el: &str, polylines: bool) -> Option<(&str, [&str; 4])> {
        if let Some(rest) = el.strip_prefix("<line") {
            let i = rest.find(" x1=\"")?;
            let c: Vec<&str> = ["x1", "y1", "x2", "y2"]
                .iter()
                .filter_map(|k| attr(el, k))
                .collect();
            return Some((&rest[..i], [c.first()?, c.get(1)?, c.get(2)?, c.get(3)?]));
        }
        let rest = el
            .strip_prefix("<polyline fill=\"none\"")
            .filter(|_| polylines)?;
        let i = rest.find(" points=\"")?;
        let pts: Vec<&str> = attr(el, "points")?.split([' ', ',']).collect();
        match pts[..] {
            [x1, y1, x2, y2] => Some((&rest[..i], [x1, y1, x2, y2])),
            _ => None,
        }
    }

    /// Adds the element to the run if it continues it; false ends the run.
    fn take(&mut self, el: &str, polylines: bool) -> bool {
        let Some((style, [x1, y1, x2, y2])) = Self::segment(el, polylines) else {
            return false;
        };
        if !self.d.is_empty() && self.style != style {
            return false;
        }
        self.style = style.to_string();
        self.d.push_str(&format!("M{x1} {y1}"));
        self.d.push_str(&if x1 == x2 {
            format!("V{y2}")
        } else if y1 == y2 {
            format!("H{x2}")
        } else {
            format!("L{x2} {y2}")
        });
        true
    }

    fn flush(&mut self, out: &mut String) {
        if !self.d.is_empty() {
            out.push_str(&format!(
                "<path fill=\"none\"{} d=\"{}\"/>\n",
                self.style, self.d
            ));
        }
        *self = Lines::default();
    }
}

/// A run of filled `<circle>` markers of one colour, written in one group carrying the fill.
#[derive(Default)]
struct Marks {
    fill: String,
    body: String,
}

impl Marks {
    fn take(&mut self, el: &str) -> bool {
        if !el.starts_with("<circle ") {
            return false;
        }
        let Some(fill) = attr(el, "fill") else {
            return false;
        };
        if !self.body.is_empty() && self.fill != fill {
            return false;
        }
        self.fill = fill.to_string();
        self.body
            .push_str(&el.replace(&format!(" fill=\"{fill}\""), ""));
        self.body.push('\n');
        true
    }

    fn flush(&mut self, out: &mut String) {
        if !self.body.is_empty() {
            out.push_str(&format!("<g fill=\"{}\">\n{}</g>\n", self.fill, self.body));
        }
        *self = Marks::default();
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn drops_defaults_and_joins_runs() {
        let body = "<line opacity=\"1\" stroke=\"#E2E2E2\" stroke-width=\"1\" x1=\"81\" y1=\"483\" x2=\"81\" y2=\"68\"/>\n\
                    <line opacity=\"1\" stroke=\"#E2E2E2\" stroke-width=\"1\" x1=\"81\" y1=\"400\" x2=\"900\" y2=\"400\"/>\n\
                    <text x=\"4\" y=\"5\" font-family=\"sans-serif\" font-size=\"12.096774193548388\" opacity=\"1\" fill=\"#000000\">\n\
                    A &amp; B\n\
                    </text>\n\
                    <circle cx=\"1\" cy=\"2\" r=\"4\" opacity=\"1\" fill=\"#FF7F0E\" stroke=\"none\" stroke-width=\"1\"/>\n\
                    <circle cx=\"3\" cy=\"4\" r=\"4\" opacity=\"1\" fill=\"#FF7F0E\" stroke=\"none\" stroke-width=\"1\"/>\n\
                    <polyline fill=\"none\" opacity=\"1\" stroke=\"#1F77B4\" stroke-width=\"1\" points=\"0,1 2,3 4,4 \"/>\n\
                    <polyline fill=\"none\" opacity=\"1\" stroke=\"#000000\" stroke-width=\"1\" points=\"0,1 2,1 \"/>\n";
        let c = compact(body, true);
        assert_eq!(
            c,
            "<path fill=\"none\" stroke=\"#E2E2E2\" d=\"M81 483V68M81 400H900\"/>\n\
             <text x=\"4\" y=\"5\" font-size=\"12.1\">A &amp; B</text>\n\
             <g fill=\"#FF7F0E\">\n<circle cx=\"1\" cy=\"2\" r=\"4\"/>\n<circle cx=\"3\" cy=\"4\" r=\"4\"/>\n</g>\n\
             <polyline fill=\"none\" stroke=\"#1F77B4\" points=\"0,1 2,3 4,4\"/>\n\
             <path fill=\"none\" stroke=\"#000000\" d=\"M0 1H2\"/>\n"
        );
    }
}
