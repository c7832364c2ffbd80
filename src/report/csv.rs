//! One CSV per figure: a header row with units in the column names, then the data.

use crate::results::Figure;
use std::fmt::Write;

/// One text cell. Text that a spreadsheet would read as a formula (starting with `=`, `+`, `-`,
/// `@`, a tab or a carriage return, and not a number) gets a leading `'`; cells with a comma,
/// quote or line break are quoted (RFC 4180).
fn field(s: &str) -> String {
    let formula = s.starts_with(['=', '+', '-', '@', '\t', '\r'])
        && !s.trim().parse::<f64>().is_ok_and(f64::is_finite);
    let s = if formula {
        format!("'{s}")
    } else {
        s.to_string()
    };
    if s.contains([',', '"', '\n', '\r']) {
        format!("\"{}\"", s.replace('"', "\"\""))
    } else {
        s
    }
}

/// Wide layout (x, then one column per series) when all series share their x values; otherwise
/// long layout (series, x, y).
pub fn figure_csv(fig: &Figure) -> String {
    let mut out = String::new();
    let shared = fig
        .series
        .first()
        .map(|first| fig.series.iter().all(|s| s.x == first.x))
        .unwrap_or(false);
    if shared {
        let _ = write!(out, "{}", field(&fig.x_label));
        for s in &fig.series {
            let _ = write!(out, ",{}", field(&format!("{}: {}", s.name, fig.y_label)));
        }
        out.push('\n');
        for (i, x) in fig.series[0].x.iter().enumerate() {
            let _ = write!(out, "{x}");
            for s in &fig.series {
                let _ = write!(out, ",{}", s.y[i]);
            }
            out.push('\n');
        }
    } else {
        let _ = writeln!(
            out,
            "series,{},{}",
            field(&fig.x_label),
            field(&fig.y_label)
        );
        for s in &fig.series {
            let name = field(&s.name);
            for (x, y) in s.x.iter().zip(&s.y) {
                let _ = writeln!(out, "{name},{x},{y}");
            }
        }
    }
    out
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn text_cannot_become_a_spreadsheet_formula() {
        assert_eq!(field("=HYPERLINK(\"x\")"), "\"'=HYPERLINK(\"\"x\"\")\"");
        assert_eq!(field("+cmd|' /C calc'!A0"), "'+cmd|' /C calc'!A0");
        assert_eq!(field("-1+1"), "'-1+1");
        assert_eq!(field("@SUM(A1)"), "'@SUM(A1)");
        assert_eq!(field("\t=1"), "'\t=1");
        assert_eq!(field("a\rb"), "\"a\rb\"");
        // numbers and plain text stay as they are
        assert_eq!(field("-1.5e-3"), "-1.5e-3");
        assert_eq!(field("+2"), "+2");
        assert_eq!(field("CLP (%)"), "CLP (%)");
        assert_eq!(field("a, b"), "\"a, b\"");
    }

    /// RFC 4180 reading of one cell.
    fn unquote(cell: &str) -> String {
        match cell.strip_prefix('"').and_then(|c| c.strip_suffix('"')) {
            Some(inner) => inner.replace("\"\"", "\""),
            None => cell.to_string(),
        }
    }

    proptest::proptest! {
        #[test]
        fn cells_round_trip_and_never_start_a_formula(s in "\\PC*|[=+@\\-\t\r,\"\n0-9a-z. ]{0,12}") {
            let cell = field(&s);
            let read = unquote(&cell);
            let dangerous = read.starts_with(['=', '+', '-', '@', '\t', '\r']);
            proptest::prop_assert!(!dangerous || read.trim().parse::<f64>().is_ok_and(f64::is_finite));
            let original = if read.starts_with('\'') && !s.starts_with('\'') { &read[1..] } else { &read[..] };
            proptest::prop_assert_eq!(original, s.as_str());
            // a quoted cell holds the whole text; an unquoted one has no separator in it
            proptest::prop_assert!(cell.starts_with('"') || !cell.contains([',', '"', '\n', '\r']));
        }
    }
}
