//! The page's one table of indicator definitions, in the appendix: the paper's Table 5
//! indicators, then every condition-indicator definition the experiments print. A results table
//! whose columns are exactly `Quantity | Definition` is such a definitions table: its rows join
//! this one (each distinct row once) and its place in the section becomes a link here.

use crate::results::{Cell, ExperimentResult, StudyResults, Table};
use crate::signal::indicators::Indicator;
use serde::Serialize;

/// The anchor of the definitions table.
pub(super) const ANCHOR: &str = "definitions";

/// One definition: the quantity, what it is, and where it comes from.
#[derive(Serialize, Clone, PartialEq)]
pub(super) struct DefinitionRow {
    pub(super) quantity: String,
    pub(super) definition: String,
    pub(super) family: String,
}

/// A table of definitions (its rows are moved to the appendix).
pub(super) fn is_definitions(t: &Table) -> bool {
    t.columns == ["Quantity", "Definition"]
}

/// The definition of one of the paper's Table 5 indicators (docs/model.md §5.1), x the signal,
/// x̄ its mean, N its samples.
fn table5(i: Indicator) -> &'static str {
    match i {
        Indicator::Peak => "½ (max x − min x), in the signal's unit",
        Indicator::Rms => {
            "√[(1/N) Σ (x − x̄)²], about the mean (a standard deviation), in the signal's unit"
        }
        Indicator::Cf => {
            "Peak / RMS: the crest factor in the convention the paper's Fig. 22 numbers satisfy (docs/model.md §5.1)"
        }
        Indicator::CfStd => {
            "max |x| / RMS: the crest factor as Table 5 prints it (the paper does not plot it)"
        }
        Indicator::Ku => {
            "(1/N) Σ (x − x̄)⁴ / [(1/N) Σ (x − x̄)²]², not the excess kurtosis (a Gaussian gives 3)"
        }
        Indicator::Sf => "RMS / [(1/N) Σ |x|]",
        Indicator::If => "Peak / [(1/N) Σ |x|] = CF · SF",
        Indicator::Talaf => {
            "ln[KU + RMS/RMS_h], natural logarithm, RMS_h the RMS of the healthy signal of the same kind (docs/model.md §5.1)"
        }
        Indicator::Thikat => {
            "ln[KU^CF + (RMS/RMS_h)^Peak], natural logarithm, Peak in metres (docs/model.md §5.1)"
        }
    }
}

/// Every definition of the page: Table 5's, then each distinct row of the experiments'
/// definitions tables (a quantity defined differently by two experiments is named with the
/// section that uses each).
pub(super) fn definitions(results: &StudyResults) -> Vec<DefinitionRow> {
    let mut rows: Vec<DefinitionRow> = Indicator::ALL
        .into_iter()
        .map(|i| DefinitionRow {
            quantity: i.label().into(),
            definition: table5(i).into(),
            family: "paper Table 5".into(),
        })
        .collect();
    for (n, e) in results.experiments.iter().enumerate() {
        for t in e.tables.iter().filter(|t| is_definitions(t)) {
            for r in &t.rows {
                let [quantity, definition] = [0, 1].map(|k| match r.get(k) {
                    Some(Cell::Text(s)) => s.clone(),
                    Some(Cell::Number(v)) => crate::format::num(*v),
                    None => String::new(),
                });
                if rows
                    .iter()
                    .any(|d| d.quantity == quantity && d.definition == definition)
                {
                    continue;
                }
                let clash = rows.iter().any(|d| d.quantity == quantity);
                rows.push(DefinitionRow {
                    quantity: if clash {
                        format!("{quantity} (Section {})", n + 1)
                    } else {
                        quantity
                    },
                    definition,
                    family: family(n + 1, t),
                });
            }
        }
    }
    rows
}

/// "condition indicators (Section 7)": the table's title without its source note.
fn family(section: usize, t: &Table) -> String {
    let what = t
        .title
        .strip_prefix("Definitions of the ")
        .unwrap_or(&t.title);
    let what = what.split(" (").next().unwrap_or(what);
    format!("{what} (Section {section})")
}

/// Whether a section shows any defined quantity: a definitions table, or a figure title, a
/// series name or a table column that starts with an indicator's name ("KU of the residual
/// signal", "KU — Shaft frequency 10 Hz", "RMS (µm)").
pub(super) fn uses_definitions(e: &ExperimentResult, defs: &[DefinitionRow]) -> bool {
    let defined = |name: &str| {
        let first = name.split([' ', '(']).next().unwrap_or(name);
        defs.iter().any(|d| d.quantity == first)
    };
    e.tables.iter().any(is_definitions)
        || e.figures
            .iter()
            .any(|f| defined(&f.title) || f.series.iter().any(|s| defined(&s.name)))
        || e.tables
            .iter()
            .any(|t| t.columns.iter().any(|c| defined(c)))
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::report::RunMeta;

    fn experiment(id: &str, tables: Vec<Table>) -> ExperimentResult {
        ExperimentResult {
            id: id.into(),
            title: format!("experiment {id}"),
            description: String::new(),
            source: format!("experiments/{id}.yaml"),
            parameters: Vec::new(),
            assumptions: Vec::new(),
            flags: Vec::new(),
            figures: Vec::new(),
            tables,
            claims: Vec::new(),
        }
    }

    fn defs(id: &str, fm0: &str) -> Table {
        Table {
            id: id.into(),
            paper_table: None,
            title: "Definitions of the condition indicators (docs/model.md §5.3)".into(),
            columns: vec!["Quantity".into(), "Definition".into()],
            rows: vec![
                vec![Cell::Text("FM0".into()), Cell::Text(fm0.into())],
                vec![
                    Cell::Text("SI".into()),
                    Cell::Text("[A(24) + A(26)] / 2".into()),
                ],
            ],
            notes: Vec::new(),
        }
    }

    #[test]
    fn the_page_has_one_definitions_table_and_the_sections_link_to_it() {
        let results = StudyResults {
            stiffness_methods: None,
            experiments: vec![
                experiment("a", vec![defs("ci-definitions", "peak to peak over mesh")]),
                experiment("b", vec![defs("ci-definitions", "peak to peak over mesh")]),
                experiment("c", vec![defs("ci-definitions", "other teeth")]),
                experiment("d", Vec::new()),
            ],
        };
        let meta = RunMeta {
            version: "0".into(),
            commit: None,
            run_seconds: 0.0,
        };
        let svgs = vec![Vec::new(); 4];
        let html = crate::report::html::render(&results, &svgs, &meta).unwrap();
        assert_eq!(
            html.matches("<table class=\"params definitions\"").count(),
            1
        );
        assert_eq!(
            html.matches("<th>Definition</th>").count(),
            1,
            "a second copy"
        );
        // Table 5 first, each distinct definition once, a clash named by its section
        for (cell, n) in [
            ("KU", 1),
            ("FM0", 1),
            ("FM0 (Section 3)", 1),
            ("SI", 1),
            ("peak to peak over mesh", 1),
        ] {
            let td = format!("<td class=\"t\">{cell}</td>");
            assert_eq!(html.matches(&td).count(), n, "{cell}");
        }
        assert!(html.find(">Thikat<").unwrap() < html.find(">FM0<").unwrap());
        // three sections link to it, the fourth shows no indicator
        assert_eq!(html.matches("The indicators are defined in").count(), 3);
        assert_eq!(
            html.matches("see <a href=\"#definitions\">").count()
                + html
                    .matches("The same as <a href=\"#definitions\">")
                    .count(),
            3
        );
    }
}
