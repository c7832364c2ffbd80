//! The scorecard's views: headline counts, the paper's printed numbers beside ours (one row
//! each, or a matrix for the panels of one figure, coloured by deviation) and the paper's
//! conclusions with our evidence.

use super::*;

/// Paper, ours and the difference for the numbers printed under the panels of a figure.
#[derive(Serialize, Clone)]
pub(super) struct MatrixView {
    pub(super) caption: String,
    pub(super) columns: Vec<String>,
    pub(super) rows: Vec<MatrixRow>,
    pub(super) rule: String,
}

#[derive(Serialize, Clone)]
pub(super) struct MatrixRow {
    pub(super) label: String,
    pub(super) anchor: String,
    pub(super) cells: Vec<MatrixCell>,
}

#[derive(Serialize, Clone)]
pub(super) struct MatrixCell {
    pub(super) paper: String,
    pub(super) ours: String,
    pub(super) delta: String,
    pub(super) class: &'static str,
}

/// One printed number of the paper beside ours.
#[derive(Serialize)]
pub(super) struct NumberView {
    pub(super) statement: String,
    pub(super) figure_href: Option<String>,
    pub(super) paper: String,
    pub(super) ours: String,
    pub(super) delta: String,
    pub(super) class: &'static str,
    pub(super) verdict: &'static str,
    pub(super) reason: String,
}

#[derive(Serialize)]
pub(super) struct ClaimView {
    pub(super) statement: String,
    pub(super) paper_figure: Option<String>,
    pub(super) figure_href: Option<String>,
    pub(super) paper_value: String,
    pub(super) observed: String,
    /// The start of a long piece of evidence (the whole of it folds out).
    pub(super) observed_short: Option<String>,
    pub(super) verdict: &'static str,
}

pub(super) fn score(claims: &[Claim]) -> String {
    let count = |v: Verdict| claims.iter().filter(|c| c.verdict == v).count();
    let noise = count(Verdict::WithinNoise);
    if claims.is_empty() {
        "no claims checked".into()
    } else {
        format!(
            "{} of {} claims agree, {}{} differ",
            count(Verdict::Agrees),
            claims.len(),
            if noise > 0 {
                format!("{noise} within noise, ")
            } else {
                String::new()
            },
            count(Verdict::Differs)
        )
    }
}

/// "17 of 30 reproduce, 4 within noise": how many of the claims agree (and how many fail only
/// inside the noise band).
pub(super) fn score_of<'a>(claims: impl Iterator<Item = &'a Claim>, agree_word: &str) -> String {
    let (mut n, mut agree, mut noise) = (0, 0, 0);
    for c in claims {
        n += 1;
        agree += usize::from(c.verdict == Verdict::Agrees);
        noise += usize::from(c.verdict == Verdict::WithinNoise);
    }
    match (n, noise) {
        (0, _) => String::new(),
        (_, 0) => format!("{agree} of {n} {agree_word}"),
        _ => format!("{agree} of {n} {agree_word}, {noise} within noise"),
    }
}

/// The colour class of a deviation, by its tolerance: within half, within, within twice, beyond.
pub(super) fn deviation_class(n: &ClaimNumber) -> &'static str {
    let r = n.deviation_percent.abs() / n.tolerance_percent.max(f64::MIN_POSITIVE);
    if r <= 0.5 {
        "dev0"
    } else if r <= 1.0 {
        "dev1"
    } else if r <= 2.0 {
        "dev2"
    } else {
        "dev3"
    }
}

/// A number with its unit ("1.75 µm", "2.87").
pub(super) fn with_unit(v: f64, unit: &str) -> String {
    if unit.is_empty() {
        format::sig(v, 3)
    } else {
        format!("{} {unit}", format::sig(v, 3))
    }
}

/// The short label of a claim: its statement without the figure reference and the quantity.
pub(super) fn claim_label(c: &Claim) -> String {
    let s = c.statement.split(" — ").next().unwrap_or(&c.statement);
    match s.find(" (Fig") {
        Some(i) => s[..i].to_string(),
        None => s.to_string(),
    }
}

pub(super) fn number_view(c: &Claim, figure_href: Option<String>) -> NumberView {
    let n = c.number.as_ref().expect("a number claim");
    let within = if c.verdict == Verdict::Agrees {
        "within"
    } else {
        "beyond"
    };
    NumberView {
        statement: c.statement.clone(),
        figure_href,
        paper: with_unit(n.paper, &n.unit),
        ours: with_unit(n.ours, &n.unit),
        delta: format::percent(n.deviation_percent),
        class: deviation_class(n),
        verdict: verdict_word(c.verdict),
        reason: format!(
            "{} from the paper, {within} ±{} %",
            format::percent(n.deviation_percent),
            format::sig(n.tolerance_percent, 3)
        ),
    }
}

pub(super) fn verdict_word(v: Verdict) -> &'static str {
    match v {
        Verdict::Agrees => "agrees",
        Verdict::Differs => "differs",
        Verdict::WithinNoise => "within noise",
    }
}

pub(super) fn empty_cell() -> MatrixCell {
    MatrixCell {
        paper: String::new(),
        ours: String::new(),
        delta: String::new(),
        class: "",
    }
}

/// The printed numbers of each panel figure (at least two panels): one row per panel, one
/// column per quantity, keyed by the paper figure number ("22").
pub(super) fn number_matrices(
    e: &ExperimentResult,
    figures: &[FigureView],
) -> Vec<(String, MatrixView)> {
    let mut out: Vec<(String, MatrixView)> = Vec::new();
    for c in &e.claims {
        let (Some(n), Some(paper)) = (&c.number, c.paper_figure.as_deref()) else {
            continue;
        };
        let Some(panel) = crate::report::panel_of(Some(paper)) else {
            continue;
        };
        let k = match out.iter().position(|(p, _)| p == panel) {
            Some(k) => k,
            None => {
                out.push((
                    panel.to_string(),
                    MatrixView {
                        caption: format!(
                            "Paper Fig. {panel}: the values printed under its panels beside ours"
                        ),
                        columns: Vec::new(),
                        rows: Vec::new(),
                        rule: String::new(),
                    },
                ));
                out.len() - 1
            }
        };
        let m = &mut out[k].1;
        if !m.columns.contains(&n.quantity) {
            m.columns.push(n.quantity.clone());
        }
        let col = m.columns.iter().position(|q| *q == n.quantity).unwrap_or(0);
        let label = format!("{paper}: {}", claim_label(c));
        let anchor = e
            .figures
            .iter()
            .zip(figures)
            .find(|(f, _)| f.paper_figure.as_deref() == Some(paper))
            .map(|(_, v)| v.anchor.clone())
            .unwrap_or_default();
        let row = match m.rows.iter().position(|r| r.label == label) {
            Some(r) => r,
            None => {
                m.rows.push(MatrixRow {
                    label,
                    anchor,
                    cells: Vec::new(),
                });
                m.rows.len() - 1
            }
        };
        let cells = &mut m.rows[row].cells;
        while cells.len() <= col {
            cells.push(empty_cell());
        }
        cells[col] = MatrixCell {
            paper: with_unit(n.paper, &n.unit),
            ours: with_unit(n.ours, &n.unit),
            delta: format::percent(n.deviation_percent),
            class: deviation_class(n),
        };
        m.rule = format!(
            "Colour: the deviation within half the tolerance of ±{} % (dark green), within it (light green), within twice it (orange), beyond (red).",
            format::sig(n.tolerance_percent, 3)
        );
    }
    out.retain(|(_, m)| m.rows.len() >= 2);
    for (_, m) in &mut out {
        let width = m.columns.len();
        for r in &mut m.rows {
            r.cells.resize_with(width, empty_cell);
        }
    }
    out
}

/// The paper's conclusions, one row each (the printed numbers have their own table).
pub(super) fn claim_views(
    e: &ExperimentResult,
    figure_href: &dyn Fn(&Option<String>) -> Option<String>,
) -> Vec<ClaimView> {
    e.claims
        .iter()
        .filter(|c| c.number.is_none())
        .map(|c| {
            let tag = c.paper_figure.as_ref().map(|p| format!("(Fig. {p})"));
            ClaimView {
                // the statement names its figure already in most claims
                paper_figure: tag
                    .filter(|t| !c.statement.contains(t.as_str()))
                    .and(c.paper_figure.clone()),
                statement: c.statement.clone(),
                figure_href: figure_href(&c.paper_figure),
                paper_value: c.paper_value.clone(),
                observed: c.observed.clone(),
                observed_short: (c.observed.chars().count() > 200).then(|| {
                    let cut: String = c.observed.chars().take(140).collect();
                    format!("{}…", &cut[..cut.rfind(' ').unwrap_or(cut.len())])
                }),
                verdict: verdict_word(c.verdict),
            }
        })
        .collect()
}
