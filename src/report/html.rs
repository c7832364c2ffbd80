//! The HTML page: view structs that hold only formatted strings, rendered by minijinja from
//! `templates/index.html` (compiled in). The template formats nothing and escapes all text.
//!
//! Arrangement is decided here, never numbers: a table whose id extends a figure's id is
//! printed under that figure ("values behind Figure 3.7"); a table identical to one printed
//! earlier becomes a link to it; parameters and assumptions shared by every experiment go to
//! one appendix and each section lists only what it changes; the definitions of the indicators
//! (paper Table 5 and the condition indicators) are one table of that appendix, which the
//! sections using them link to.

use crate::format;
use crate::paths;
use crate::results::{
    Cell, Claim, ClaimNumber, ExperimentResult, FlagLevel, StudyResults, Table, Verdict,
};
use minijinja::{Environment, Value};
use serde::Serialize;
use std::collections::BTreeMap;

mod definitions;
mod params;
mod scorecard;

use definitions::{DefinitionRow, definitions, is_definitions, uses_definitions};
use params::*;
use scorecard::*;

const TEMPLATE: &str = include_str!("../../templates/index.html");

/// The paper, as the page cites it.
const CITATION: &str = "A. S. Mohamed, S. Sassi, M. R. Paurobally, “Model-Based Analysis of Spur Gears’ Dynamic Behavior in the Presence of Multiple Cracks”, Shock and Vibration 2018, Article 1913289, CC BY 4.0";
const DOI: &str = "10.1155/2018/1913289";

/// What the footer states about the run.
#[derive(Debug, Clone)]
pub struct RunMeta {
    pub version: String,
    pub commit: Option<String>,
    pub run_seconds: f64,
}

#[derive(Serialize)]
struct PageView {
    title: String,
    citation: String,
    doi: String,
    doi_href: String,
    intro: Vec<String>,
    score: String,
    nav: Vec<NavSection>,
    paper_map: Vec<MapRow>,
    experiments: Vec<ExperimentView>,
    shared_parameters: Vec<RowView>,
    shared_assumptions: Vec<RowView>,
    /// The one table of indicator definitions (appendix).
    definitions: Vec<DefinitionRow>,
    definitions_anchor: &'static str,
    /// With a stiffness-method override: the two methods and, per claim, both verdicts.
    methods: Option<[String; 2]>,
    method_rows: Vec<[String; 4]>,
    footer: String,
}

#[derive(Serialize)]
struct NavSection {
    anchor: String,
    label: String,
    items: Vec<NavItem>,
}

#[derive(Serialize)]
struct NavItem {
    anchor: String,
    label: String,
}

/// One paper figure or table and where the report shows it.
#[derive(Serialize)]
struct MapRow {
    paper: String,
    links: Vec<NavItem>,
}

#[derive(Serialize)]
struct ExperimentView {
    number: usize,
    anchor: String,
    title: String,
    description: Vec<String>,
    source: String,
    score: String,
    flags: Vec<FlagView>,
    figures: Vec<FigureView>,
    tables: Vec<TableView>,
    claims: Vec<ClaimView>,
    /// The printed numbers of panel figures, as a matrix coloured by deviation.
    number_matrices: Vec<MatrixView>,
    /// The other printed numbers, one row each.
    numbers: Vec<NumberView>,
    numbers_score: String,
    conclusions_score: String,
    assumptions: Vec<RowView>,
    parameters: Vec<RowView>,
    /// The section shows indicators defined in the appendix's definitions table.
    uses_definitions: bool,
}

#[derive(Serialize)]
struct FlagView {
    level: &'static str,
    message: String,
}

#[derive(Serialize)]
struct FigureView {
    anchor: String,
    label: String,
    title: String,
    paper: Option<String>,
    svg: Value,
    svg_href: String,
    csv_href: String,
    notes: Vec<String>,
    x_label: String,
    y_label: String,
    tables: Vec<TableView>,
    /// Opens or closes a grid of panels (the panels of one paper figure).
    grid_open: bool,
    grid_close: bool,
    in_grid: bool,
    /// After the last panel: the paper's printed numbers beside ours.
    matrix: Option<MatrixView>,
}

#[derive(Serialize)]
struct CellView {
    text: String,
    class: &'static str,
}

#[derive(Serialize)]
struct TableView {
    anchor: String,
    label: String,
    title: String,
    paper: Option<String>,
    columns: Vec<String>,
    rows: Vec<Vec<CellView>>,
    notes: Vec<String>,
    /// Set when the same table is printed earlier: its label and anchor.
    same_as: Option<NavItem>,
}

fn paper_ref(kind: &str, v: &Option<String>) -> Option<String> {
    v.as_ref().map(|n| format!("{kind} {n}"))
}

/// The part of a title a listing shows: before the details in parentheses or after a dash.
fn short(title: &str) -> String {
    let t = title.split(" — ").next().unwrap_or(title);
    let t = match t.find(" (") {
        Some(i) if i > 12 => &t[..i],
        _ => t,
    };
    t.trim_end_matches([':', ',', ' ']).to_string()
}

fn figure_anchor(e: &ExperimentResult, id: &str) -> String {
    format!("fig-{}--{id}", e.id)
}

fn table_anchor(e: &ExperimentResult, id: &str) -> String {
    format!("tab-{}--{id}", e.id)
}

/// The figure a table belongs to: the figure whose id the table's id equals or extends
/// (`fig23-trend-values` → `fig23-trend`), the longest such id.
fn owner_figure(e: &ExperimentResult, table_id: &str) -> Option<usize> {
    e.figures
        .iter()
        .enumerate()
        .filter(|(_, f)| {
            table_id == f.id
                || table_id
                    .strip_prefix(f.id.as_str())
                    .is_some_and(|rest| rest.starts_with('-'))
        })
        .max_by_key(|(_, f)| f.id.len())
        .map(|(k, _)| k)
}

/// Identity of a table's content, for printing a repeated table only once.
fn table_key(t: &Table) -> String {
    format!("{:?}|{:?}", t.columns, t.rows)
}

fn cells(t: &Table) -> Vec<Vec<CellView>> {
    t.rows
        .iter()
        .map(|r| {
            r.iter()
                .map(|c| match c {
                    Cell::Number(v) => CellView {
                        text: format::num(*v),
                        class: "",
                    },
                    Cell::Text(s) => CellView {
                        text: s.clone(),
                        class: "t",
                    },
                })
                .collect()
        })
        .collect()
}

/// Tables already printed on the page, by content: their label and anchor.
type Printed = BTreeMap<String, NavItem>;

fn table_view(
    e: &ExperimentResult,
    t: &Table,
    label: String,
    owner: Option<&str>,
    printed: &mut Printed,
) -> TableView {
    let anchor = table_anchor(e, &t.id);
    let key = table_key(t);
    let same_as = printed.get(&key).map(|n| NavItem {
        anchor: n.anchor.clone(),
        label: n.label.clone(),
    });
    if same_as.is_none() {
        printed.insert(
            key,
            NavItem {
                anchor: anchor.clone(),
                label: label.clone(),
            },
        );
    }
    let title = match (owner, t.title.strip_prefix("Values behind the figure")) {
        (Some(fig), Some(rest)) => {
            let rest = rest.trim_start_matches([':', ' ']);
            if rest.is_empty() {
                format!("Values behind {fig}")
            } else {
                format!("Values behind {fig}: {rest}")
            }
        }
        _ => t.title.clone(),
    };
    TableView {
        anchor,
        label,
        title,
        paper: paper_ref("Table", &t.paper_table),
        columns: t.columns.clone(),
        rows: if same_as.is_some() {
            Vec::new()
        } else {
            cells(t)
        },
        notes: if same_as.is_some() {
            Vec::new()
        } else {
            t.notes.clone()
        },
        same_as,
    }
}

/// The figures of an experiment, numbered "Figure n.k", with their grid of panels marked.
fn figure_views(n: usize, e: &ExperimentResult, svgs: &[String], grid: &[bool]) -> Vec<FigureView> {
    e.figures
        .iter()
        .zip(svgs)
        .enumerate()
        .map(|(k, (f, svg))| FigureView {
            anchor: figure_anchor(e, &f.id),
            label: format!("Figure {n}.{}", k + 1),
            title: f.title.clone(),
            paper: paper_ref("Fig.", &f.paper_figure),
            svg: Value::from_safe_string(svg.clone()),
            svg_href: paths::href(&paths::figure_svg(&e.id, &f.id)),
            csv_href: paths::href(&paths::figure_csv(&e.id, &f.id)),
            notes: f.notes.clone(),
            x_label: f.x_label.clone(),
            y_label: f.y_label.clone(),
            tables: Vec::new(),
            grid_open: grid[k] && (k == 0 || !grid[k - 1]),
            grid_close: grid[k] && (k + 1 == grid.len() || !grid[k + 1]),
            in_grid: grid[k],
            matrix: None,
        })
        .collect()
}

fn experiment_view(
    n: usize,
    e: &ExperimentResult,
    svgs: &[String],
    shared: (&[RowView], &[RowView]),
    defs: &[DefinitionRow],
    printed: &mut Printed,
) -> ExperimentView {
    let grid = super::in_panel_grid(&e.figures);
    let mut figures = figure_views(n, e, svgs, &grid);
    // the paper's printed numbers under the last panel of their figure
    let matrices = number_matrices(e, &figures);
    for (panel, m) in &matrices {
        if let Some(last) = e
            .figures
            .iter()
            .rposition(|f| super::panel_of(f.paper_figure.as_deref()) == Some(panel.as_str()))
        {
            figures[last].matrix = Some(m.clone());
        }
    }
    let in_matrix = |c: &Claim| {
        c.number.is_some()
            && matrices
                .iter()
                .any(|(p, _)| super::panel_of(c.paper_figure.as_deref()) == Some(p.as_str()))
    };
    let mut tables = Vec::new();
    for (k, t) in e.tables.iter().enumerate() {
        let label = format!("Table {n}.{}", k + 1);
        let owner = owner_figure(e, &t.id);
        let view = if is_definitions(t) {
            definitions_link(e, t, label)
        } else {
            let fig_label = owner.map(|fi| figures[fi].label.clone());
            table_view(e, t, label, fig_label.as_deref(), printed)
        };
        match owner {
            Some(fi) => figures[fi].tables.push(view),
            None => tables.push(view),
        }
    }
    let figure_href = |paper: &Option<String>| -> Option<String> {
        let p = paper.as_ref()?;
        e.figures
            .iter()
            .find(|f| f.paper_figure.as_ref() == Some(p))
            .map(|f| format!("#{}", figure_anchor(e, &f.id)))
    };
    let (shared_params, shared_assumptions) = shared;
    ExperimentView {
        number: n,
        anchor: e.id.clone(),
        title: e.title.clone(),
        description: e
            .description
            .split("\n\n")
            .map(|p| p.split_whitespace().collect::<Vec<_>>().join(" "))
            .filter(|p| !p.is_empty())
            .collect(),
        source: e.source.clone(),
        score: score(&e.claims),
        flags: e
            .flags
            .iter()
            .map(|f| FlagView {
                level: match f.level {
                    FlagLevel::Info => "info",
                    FlagLevel::Warning => "warning",
                },
                message: f.message.clone(),
            })
            .collect(),
        figures,
        tables,
        numbers_score: score_of(
            e.claims.iter().filter(|c| c.number.is_some()),
            "within tolerance",
        ),
        conclusions_score: score_of(e.claims.iter().filter(|c| c.number.is_none()), "reproduce"),
        numbers: e
            .claims
            .iter()
            .filter(|c| c.number.is_some() && !in_matrix(c))
            .map(|c| number_view(c, figure_href(&c.paper_figure)))
            .collect(),
        number_matrices: matrices.into_iter().map(|(_, m)| m).collect(),
        claims: claim_views(e, &figure_href),
        assumptions: rows_of_assumptions(e)
            .into_iter()
            .filter(|r| !shared_assumptions.contains(r))
            .collect(),
        parameters: rows_of_parameters(e)
            .into_iter()
            .filter(|r| !shared_params.contains(r))
            .collect(),
        uses_definitions: uses_definitions(e, defs),
    }
}

/// In place of a definitions table: a link to the page's one definitions table.
fn definitions_link(e: &ExperimentResult, t: &Table, label: String) -> TableView {
    TableView {
        anchor: table_anchor(e, &t.id),
        label,
        title: t.title.clone(),
        paper: None,
        columns: Vec::new(),
        rows: Vec::new(),
        notes: Vec::new(),
        same_as: Some(NavItem {
            anchor: definitions::ANCHOR.into(),
            label: "the definitions table of the appendix".into(),
        }),
    }
}

/// Orders paper references numerically: "3" < "11" < "22a" < "22b".
fn paper_order(p: &str) -> (u32, String) {
    let digits: String = p.chars().take_while(|c| c.is_ascii_digit()).collect();
    (
        digits.parse().unwrap_or(u32::MAX),
        p[digits.len()..].to_string(),
    )
}

fn nav_and_map(views: &[ExperimentView]) -> (Vec<NavSection>, Vec<MapRow>) {
    // (figures before tables, paper order) → (paper reference, report figures and tables)
    type Key = (u8, (u32, String));
    let mut map: BTreeMap<Key, (String, Vec<NavItem>)> = BTreeMap::new();
    let mut nav = Vec::new();
    for e in views {
        let mut items = Vec::new();
        for f in &e.figures {
            let number = f.label.trim_start_matches("Figure ");
            let paper = f
                .paper
                .as_ref()
                .map(|p| format!(" ({})", p.trim_start_matches("Fig. ")))
                .unwrap_or_default();
            items.push(NavItem {
                anchor: f.anchor.clone(),
                label: format!("{number} {}{paper}", short(&f.title)),
            });
            if let Some(p) = &f.paper {
                let n = p.trim_start_matches("Fig. ").to_string();
                map.entry((0, paper_order(&n)))
                    .or_insert_with(|| (p.clone(), Vec::new()))
                    .1
                    .push(NavItem {
                        anchor: f.anchor.clone(),
                        label: f.label.clone(),
                    });
            }
        }
        for t in e
            .tables
            .iter()
            .chain(e.figures.iter().flat_map(|f| f.tables.iter()))
        {
            if let Some(p) = &t.paper {
                let n = p.trim_start_matches("Table ").to_string();
                let anchor = t
                    .same_as
                    .as_ref()
                    .map_or(t.anchor.clone(), |s| s.anchor.clone());
                let label = t
                    .same_as
                    .as_ref()
                    .map_or(t.label.clone(), |s| s.label.clone());
                let links = &mut map
                    .entry((1, paper_order(&n)))
                    .or_insert_with(|| (p.clone(), Vec::new()))
                    .1;
                if !links.iter().any(|l| l.anchor == anchor) {
                    links.push(NavItem { anchor, label });
                }
            }
        }
        for t in &e.tables {
            if t.same_as.is_none() {
                let number = t.label.trim_start_matches("Table ");
                items.push(NavItem {
                    anchor: t.anchor.clone(),
                    label: format!("T{number} {}", short(&t.title)),
                });
            }
        }
        nav.push(NavSection {
            anchor: e.anchor.clone(),
            label: format!("{}. {}", e.number, short(&e.title)),
            items,
        });
    }
    let map = map
        .into_values()
        .map(|(paper, links)| MapRow { paper, links })
        .collect();
    (nav, map)
}

/// Renders the page; `svgs[i][k]` is the SVG of figure k of experiment i.
pub fn render(
    results: &StudyResults,
    svgs: &[Vec<String>],
    meta: &RunMeta,
) -> Result<String, String> {
    let all_claims: Vec<_> = results
        .experiments
        .iter()
        .flat_map(|e| e.claims.iter().cloned())
        .collect();
    let params: Vec<Vec<RowView>> = results.experiments.iter().map(rows_of_parameters).collect();
    let assumptions: Vec<Vec<RowView>> = results
        .experiments
        .iter()
        .map(rows_of_assumptions)
        .collect();
    // with one experiment there is nothing to share: its section lists everything
    let (shared_parameters, shared_assumptions) = if results.experiments.len() > 1 {
        (common(&params), common(&assumptions))
    } else {
        (Vec::new(), Vec::new())
    };
    let defs = definitions(results);
    let mut printed = Printed::new();
    let experiments: Vec<ExperimentView> = results
        .experiments
        .iter()
        .zip(svgs)
        .enumerate()
        .map(|(i, (e, s))| {
            experiment_view(
                i + 1,
                e,
                s,
                (&shared_parameters, &shared_assumptions),
                &defs,
                &mut printed,
            )
        })
        .collect();
    let (nav, paper_map) = nav_and_map(&experiments);
    let page = PageView {
        title: "gearcrack: spur gears with multiple tooth cracks, reproduced".into(),
        citation: CITATION.into(),
        doi: DOI.into(),
        doi_href: format!("https://doi.org/{DOI}"),
        intro: vec![
            "Every number on this page is computed from the experiment files in experiments/: involute geometry and contact analysis → potential-energy mesh stiffness of cracked teeth (replacing the paper's SolidWorks study) → six-DOF dynamics with tooth friction, RK4 at the sample rate → noise, residual, indicators and spectra.".into(),
            format!("Figures state the paper figure they correspond to. The scorecards compare our values with what the paper prints or claims; a claim that does not reproduce is shown as differing, with our numbers. A trend claim is “within noise” when every step against its trend is smaller than twice the standard deviation of that same step over {} draws of the noise (the experiment's seed and the next ones; the simulated signals unchanged): one rule for every claim, never tuned per claim. Modelling choices the paper leaves open are listed in the appendix and, where a section changes them, in that section.", crate::study::NOISE_BAND_SEEDS),
            "Time signals and spectra: hover for the values under the pointer, drag across a plot to zoom in, double-click to zoom out.".into(),
        ],
        score: format!(
            "the paper's conclusions (trends, rankings, peak counts): {}; the numbers it prints (Fig. 22, Table 1, the percentages of its text): {}.",
            score_of(all_claims.iter().filter(|c| c.number.is_none()), "reproduce"),
            score_of(all_claims.iter().filter(|c| c.number.is_some()), "within their tolerance")
        ),
        nav,
        paper_map,
        experiments,
        shared_parameters,
        shared_assumptions,
        definitions: defs,
        definitions_anchor: definitions::ANCHOR,
        methods: results.stiffness_methods.as_ref().map(|m| m.methods.clone()),
        method_rows: results
            .stiffness_methods
            .iter()
            .flat_map(|m| &m.claims)
            .map(|c| {
                [
                    format!("{} ({})", c.statement, c.experiment),
                    verdict_word(c.verdicts[0]).into(),
                    verdict_word(c.verdicts[1]).into(),
                    if c.changed { "changes" } else { "same" }.into(),
                ]
            })
            .collect(),
        footer: format!(
            "gearcrack {}{} — run time {} s. Noise comes from seeded ChaCha generators; the seeds are in the parameter tables.",
            meta.version,
            meta.commit
                .as_ref()
                .map(|c| format!(", commit {c}"))
                .unwrap_or_default(),
            format::sig(meta.run_seconds, 3)
        ),
    };
    let mut env = Environment::new();
    env.add_template("index.html", TEMPLATE)
        .map_err(|e| e.to_string())?;
    let tmpl = env.get_template("index.html").map_err(|e| e.to_string())?;
    tmpl.render(minijinja::context! { page => Value::from(minijinja::value::Serde(&page)) })
        .map_err(|e| e.to_string())
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn yaml_fields_read_as_words_with_units() {
        assert_eq!(
            field_name("gear_pair.pinion.fillet_radius_mm"),
            "Pinion: fillet radius (mm)"
        );
        assert_eq!(field_name("gear_pair.module_mm"), "Module (mm)");
        assert_eq!(
            field_name("operating.bearing_stiffness_n_per_m"),
            "Operating: bearing stiffness (N/m)"
        );
        assert_eq!(field_value("656000000.0"), "6.56e8");
        assert_eq!(field_value("- 0.0 - 20.0"), "0–20");
        assert_eq!(field_value("plane_stress"), "plane stress");
    }

    #[test]
    fn paper_references_sort_by_number_then_letter() {
        let mut v = vec!["22b", "3", "22a", "11", "5"];
        v.sort_by_key(|p| paper_order(p));
        assert_eq!(v, ["3", "5", "11", "22a", "22b"]);
    }

    #[test]
    fn listings_show_the_short_part_of_a_title() {
        assert_eq!(
            short("Residual signal — Single crack on tooth #1, CLP 45 %"),
            "Residual signal"
        );
        assert_eq!(
            short("Contact analysis: contact points and the tooth profile (paper §2, Figs. 3–7)"),
            "Contact analysis: contact points and the tooth profile"
        );
    }
}
