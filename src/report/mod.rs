//! The report: SVG figures, CSV data, `results.json` and one self-contained `index.html`,
//! written atomically into the output directory. Nothing physical is computed here.

pub mod csv;
pub mod html;
pub mod plot;

pub use html::RunMeta;

use crate::paths;
use crate::results::StudyResults;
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
pub fn render_figures(results: &StudyResults) -> Result<Vec<Vec<String>>, ReportError> {
    use rayon::prelude::*;
    results
        .experiments
        .iter()
        .map(|e| {
            e.figures
                .par_iter()
                .map(|f| plot::render(f).map_err(ReportError::Render))
                .collect()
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

/// Writes the whole report into the locked output directory, replacing it only when everything
/// succeeded.
pub fn write_into(
    results: &StudyResults,
    meta: &RunMeta,
    out: &paths::OutputGuard,
) -> Result<(), ReportError> {
    let svgs = render_figures(results)?;
    let page = html::render(results, &svgs, meta).map_err(ReportError::Render)?;
    let json = results_json(results)?;
    out.write(|dir| -> Result<(), ReportError> {
        for (e, figs) in results.experiments.iter().zip(&svgs) {
            for (f, svg) in e.figures.iter().zip(figs) {
                let svg_path = dir.join(paths::figure_svg(&e.id, &f.id));
                let csv_path = dir.join(paths::figure_csv(&e.id, &f.id));
                for p in [&svg_path, &csv_path] {
                    if let Some(parent) = p.parent() {
                        std::fs::create_dir_all(parent)?;
                    }
                }
                std::fs::write(svg_path, svg)?;
                std::fs::write(csv_path, csv::figure_csv(f))?;
            }
        }
        std::fs::write(paths::results_json(dir), &json)?;
        std::fs::write(paths::index_html(dir), &page)?;
        Ok(())
    })
}
