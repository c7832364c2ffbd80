//! The report: SVG figures, CSV data, `results.json` and one self-contained `index.html`,
//! written atomically into the output directory. Nothing physical is computed here.

pub mod csv;
pub mod heatmap;
pub mod html;
pub mod plot;

pub use html::RunMeta;

use crate::paths;
use crate::results::{ExperimentResult, Figure, FigureKind, StudyResults};
use std::path::Path;

/// Why the report could not be written.
#[derive(Debug, thiserror::Error)]
pub enum ReportError {
    #[error("cannot write the report: {0}")]
    Io(#[from] std::io::Error),
    #[error("cannot render the report: {0}")]
    Render(String),
}

/// Renders every figure of every experiment (in parallel; the order of the output is fixed).
/// Signals and spectra of one family share their y range; panels of one paper figure are drawn
/// for a grid of two columns.
pub fn render_figures(results: &StudyResults) -> Result<Vec<Vec<String>>, ReportError> {
    use rayon::prelude::*;
    results
        .experiments
        .iter()
        .map(|e| {
            let places = placements(&e.figures);
            e.figures
                .par_iter()
                .zip(places)
                .map(|(f, p)| plot::render_placed(f, p).map_err(ReportError::Render))
                .collect()
        })
        .collect()
}

/// The paper figure a panel belongs to: "22" for "22a"; None for a figure that is not a panel.
pub(crate) fn panel_of(paper: Option<&str>) -> Option<&str> {
    let p = paper?;
    let number = p.strip_suffix(|c: char| c.is_ascii_lowercase())?;
    (!number.is_empty() && number.chars().all(|c| c.is_ascii_digit())).then_some(number)
}

/// Per figure: whether it sits in a grid of panels (a run of at least two consecutive figures
/// that are panels of the same paper figure).
pub(crate) fn in_panel_grid(figs: &[Figure]) -> Vec<bool> {
    let panel = |k: usize| panel_of(figs[k].paper_figure.as_deref());
    (0..figs.len())
        .map(|k| {
            panel(k).is_some()
                && ((k > 0 && panel(k - 1) == panel(k))
                    || (k + 1 < figs.len() && panel(k + 1) == panel(k)))
        })
        .collect()
}

/// Signals and spectra drawn to one scale: same kind, y axis, x range and series.
fn family_key(f: &Figure) -> Option<String> {
    if !matches!(f.kind, FigureKind::TimeSeries | FigureKind::Spectrum) || f.y_range.is_some() {
        return None;
    }
    let names: Vec<&str> = f.series.iter().map(|s| s.name.as_str()).collect();
    Some(format!(
        "{:?}|{}|{:?}|{names:?}",
        f.kind, f.y_label, f.x_range
    ))
}

fn placements(figs: &[Figure]) -> Vec<plot::Placement> {
    let grid = in_panel_grid(figs);
    let keys: Vec<Option<String>> = figs.iter().map(family_key).collect();
    let extents: Vec<Option<[f64; 2]>> = figs.iter().map(plot::y_extent).collect();
    figs.iter()
        .enumerate()
        .map(|(k, _)| {
            let mut p = if grid[k] {
                plot::PANEL
            } else {
                plot::Placement::default()
            };
            if let Some(key) = &keys[k] {
                let members: Vec<usize> = (0..figs.len())
                    .filter(|&j| keys[j].as_ref() == Some(key))
                    .collect();
                if members.len() > 1 {
                    p.y_range = members
                        .iter()
                        .filter_map(|&j| extents[j])
                        .reduce(|a, b| [a[0].min(b[0]), a[1].max(b[1])]);
                }
            }
            p
        })
        .collect()
}

/// `results.json`: every number behind every figure, table and claim.
pub fn results_json(results: &StudyResults) -> Result<String, ReportError> {
    serde_json::to_string(results).map_err(|e| ReportError::Render(e.to_string()))
}

/// Writes the whole report into `out`, replacing it only when everything succeeded and only if
/// gearcrack may replace it (see [`paths::prepare_output`]).
pub fn write(results: &StudyResults, meta: &RunMeta, out: &Path) -> Result<(), ReportError> {
    let guard = paths::prepare_output(out).map_err(|e| ReportError::Render(e.to_string()))?;
    write_into(results, meta, &guard)
}

/// The files of one experiment's figures, in figure order.
#[derive(Debug, Clone, PartialEq)]
pub struct FigureFiles {
    pub svgs: Vec<String>,
    pub csvs: Vec<String>,
}

/// Renders the SVG and CSV files of one experiment's figures (in parallel). Called for each
/// experiment as soon as it is computed, so that the rendering of one overlaps the
/// computation of the others.
pub fn render_experiment(e: &ExperimentResult) -> Result<FigureFiles, ReportError> {
    use rayon::prelude::*;
    let places = placements(&e.figures);
    let (svgs, csvs) = rayon::join(
        || {
            e.figures
                .par_iter()
                .zip(places)
                .map(|(f, p)| plot::render_placed(f, p).map_err(ReportError::Render))
                .collect::<Result<Vec<_>, _>>()
        },
        || e.figures.par_iter().map(csv::figure_csv).collect(),
    );
    Ok(FigureFiles { svgs: svgs?, csvs })
}

/// Writes the whole report into the locked output directory, replacing it only when everything
/// succeeded.
pub fn write_into(
    results: &StudyResults,
    meta: &RunMeta,
    out: &paths::OutputGuard,
) -> Result<(), ReportError> {
    use rayon::prelude::*;
    let files = results
        .experiments
        .par_iter()
        .map(render_experiment)
        .collect::<Result<Vec<_>, _>>()?;
    write_rendered(results, &files, meta, out)
}

/// [`write_into`] with the figure files of each experiment already rendered
/// ([`render_experiment`], `files[i]` of experiment i).
pub fn write_rendered(
    results: &StudyResults,
    files: &[FigureFiles],
    meta: &RunMeta,
    out: &paths::OutputGuard,
) -> Result<(), ReportError> {
    if files.len() != results.experiments.len() {
        return Err(ReportError::Render(format!(
            "{} rendered experiments for {} results",
            files.len(),
            results.experiments.len()
        )));
    }
    let svgs: Vec<Vec<String>> = files.iter().map(|f| f.svgs.clone()).collect();
    // the page and results.json are independent: built side by side
    let (page, json) = rayon::join(
        || html::render(results, &svgs, meta).map_err(ReportError::Render),
        || results_json(results),
    );
    let (page, json) = (page?, json?);
    out.write(|dir| -> Result<(), ReportError> {
        for (e, f) in results.experiments.iter().zip(files) {
            for ((fig, svg), csv) in e.figures.iter().zip(&f.svgs).zip(&f.csvs) {
                let svg_path = dir.join(paths::figure_svg(&e.id, &fig.id));
                let csv_path = dir.join(paths::figure_csv(&e.id, &fig.id));
                for p in [&svg_path, &csv_path] {
                    if let Some(parent) = p.parent() {
                        std::fs::create_dir_all(parent)?;
                    }
                }
                std::fs::write(svg_path, svg)?;
                std::fs::write(csv_path, csv)?;
            }
        }
        std::fs::write(paths::results_json(dir), &json)?;
        std::fs::write(paths::index_html(dir), &page)?;
        Ok(())
    })
}
