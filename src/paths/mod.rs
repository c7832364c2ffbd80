//! The one place that decides where outputs go, which output directories gearcrack may replace,
//! and how a report directory is replaced atomically (see [`output`]).

mod output;

pub use output::{MARKER, OutputError, OutputGuard, clean_up_on_signals, prepare_output};

use std::io;
use std::path::{Path, PathBuf};

/// `index.html` in the output directory.
pub fn index_html(root: &Path) -> PathBuf {
    root.join("index.html")
}

/// `results.json` in the output directory.
pub fn results_json(root: &Path) -> PathBuf {
    root.join("results.json")
}

/// `figures/<experiment>/<figure>.svg`, relative to the output directory.
pub fn figure_svg(experiment: &str, figure: &str) -> PathBuf {
    Path::new("figures")
        .join(experiment)
        .join(format!("{figure}.svg"))
}

/// `data/<experiment>/<figure>.csv`, relative to the output directory.
pub fn figure_csv(experiment: &str, figure: &str) -> PathBuf {
    Path::new("data")
        .join(experiment)
        .join(format!("{figure}.csv"))
}

/// The manifest of a shard directory (`gearcrack run --shard I/N`).
pub fn shard_manifest(root: &Path) -> PathBuf {
    root.join("gearcrack-shard.json")
}

/// `parts/<experiment>.json`, relative to a shard directory: one experiment's part.
pub fn shard_part(experiment: &str) -> PathBuf {
    Path::new("parts").join(format!("{experiment}.json"))
}

/// A relative path as a URL path for links in the page (always `/`).
pub fn href(rel: &Path) -> String {
    rel.components()
        .map(|c| c.as_os_str().to_string_lossy().into_owned())
        .collect::<Vec<_>>()
        .join("/")
}

/// Builds a directory with `fill` in a temporary sibling of `out`, then swaps it in (see
/// [`prepare_output`] and [`OutputGuard::write`]); refused output directories are an error.
pub fn write_atomically<E: From<io::Error>>(
    out: &Path,
    fill: impl FnOnce(&Path) -> Result<(), E>,
) -> Result<(), E> {
    let guard = prepare_output(out).map_err(|e| io::Error::other(e.to_string()))?;
    guard.write(fill)
}

/// Writes one file atomically: into `.NAME.tmp-PID` beside it, then renamed over it, so that a
/// reader sees the old or the new content, never a part (cache entries, shard parts).
pub fn write_file_atomically(path: &Path, bytes: &[u8]) -> io::Result<()> {
    let name = path
        .file_name()
        .ok_or_else(|| io::Error::other(format!("`{}` names no file", path.display())))?;
    let mut tmp_name = std::ffi::OsString::from(".");
    tmp_name.push(name);
    tmp_name.push(format!(".tmp-{}", std::process::id()));
    let tmp = path.with_file_name(tmp_name);
    std::fs::write(&tmp, bytes)
        .and_then(|()| std::fs::rename(&tmp, path))
        .inspect_err(|_| {
            let _ = std::fs::remove_file(&tmp);
        })
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_failed_fill_leaves_the_previous_directory() {
        let dir = tempfile::tempdir().unwrap();
        let out = dir.path().join("report");
        write_atomically::<io::Error>(&out, |d| std::fs::write(d.join("a.txt"), "first")).unwrap();
        let r = write_atomically::<io::Error>(&out, |d| {
            std::fs::write(d.join("a.txt"), "second")?;
            Err(io::Error::other("boom"))
        });
        assert!(r.is_err());
        assert_eq!(std::fs::read_to_string(out.join("a.txt")).unwrap(), "first");
        let leftovers: Vec<_> = std::fs::read_dir(dir.path()).unwrap().collect();
        assert_eq!(leftovers.len(), 1, "temporary directory left behind");
        write_atomically::<io::Error>(&out, |d| std::fs::write(d.join("b.txt"), "third")).unwrap();
        assert!(!out.join("a.txt").exists());
        assert!(out.join("b.txt").exists());
    }
}
