//! Output-directory safety.
//!
//! - gearcrack replaces only an output directory that is absent, empty, or a previous gearcrack
//!   report (it holds the marker file [`MARKER`], which lists every file gearcrack wrote there);
//!   anything else is refused before any work ([`OutputError::Refused`]).
//! - One run at a time per output directory: [`prepare_output`] takes an exclusive lock on
//!   `.NAME.lock` beside it; a second run fails at once ([`OutputError::Busy`]).
//! - The new report is written into `.NAME.tmp-PID` beside the output directory and swapped in by
//!   one atomic step (Linux: `renameat2(RENAME_EXCHANGE)`), so that at every instant either the old
//!   or the new complete report is in place; then the old report's listed files are removed. A
//!   file gearcrack did not write is never deleted.
//! - No leftovers: the temporary directory is removed after a failure and, through
//!   [`clean_up_on_signals`], on SIGINT, SIGTERM and SIGHUP; temporary directories of dead
//!   processes (after a SIGKILL) are removed by the next run on the same output directory.

use std::ffi::OsString;
use std::fs::{self, File, OpenOptions};
use std::io::{self, Write};
use std::path::{Component, Path, PathBuf};
use std::sync::{Mutex, MutexGuard};

/// The marker file of a gearcrack report: a header line, then every file of the report.
pub const MARKER: &str = ".gearcrack-report";
const HEADER: &str =
    "gearcrack report; gearcrack may replace this directory and the files listed here";
const STAGING: &str = "gearcrack report being written";
/// At most this many entries are inspected in an output directory before it is refused.
const MAX_ENTRIES: usize = 200_000;

/// Why an output directory cannot be used.
#[derive(Debug, thiserror::Error)]
pub enum OutputError {
    /// Not a directory gearcrack may replace (refused before any work).
    #[error(
        "refusing to write the report to `{}`: {reason}\n  hint: choose another output directory with --out (an absent or empty directory, or a previous gearcrack report)",
        path.display()
    )]
    Refused { path: PathBuf, reason: String },
    /// Another run holds the lock of this output directory.
    #[error(
        "another gearcrack run{holder} is writing the report to `{}` (lock file `{}`)\n  hint: wait for it to finish, or choose another output directory with --out",
        path.display(),
        lock.display()
    )]
    Busy {
        path: PathBuf,
        lock: PathBuf,
        holder: String,
    },
    /// The file system refused an operation.
    #[error("cannot prepare the output directory `{}`: {source}", path.display())]
    Io { path: PathBuf, source: io::Error },
}

/// What must be removed if the process is interrupted: temporary directories and lock files.
struct Registry {
    temps: Vec<PathBuf>,
    locks: Vec<PathBuf>,
}

static ACTIVE: Mutex<Registry> = Mutex::new(Registry {
    temps: Vec::new(),
    locks: Vec::new(),
});

fn registry() -> MutexGuard<'static, Registry> {
    ACTIVE.lock().unwrap_or_else(|e| e.into_inner())
}

/// Removes the temporary directories and lock files of this process on SIGINT, SIGTERM or SIGHUP,
/// then exits with 128 + the signal number (130, 143, 129). A signal that arrives while a report
/// is being written and swapped in waits until that step is done, so that a complete report
/// (the old or the new one) is always in place.
pub fn clean_up_on_signals() -> io::Result<()> {
    use signal_hook::consts::{SIGHUP, SIGINT, SIGTERM};
    let mut signals = signal_hook::iterator::Signals::new([SIGINT, SIGTERM, SIGHUP])?;
    std::thread::Builder::new()
        .name("gearcrack-signals".into())
        .spawn(move || {
            if let Some(sig) = signals.forever().next() {
                let reg = registry();
                for t in &reg.temps {
                    let _ = fs::remove_dir_all(t);
                }
                for l in &reg.locks {
                    let _ = fs::remove_file(l);
                }
                std::process::exit(128 + sig);
            }
        })?;
    Ok(())
}

/// The output directory as parent + name, with the names of its siblings.
#[derive(Debug, Clone)]
struct Target {
    path: PathBuf,
    parent: PathBuf,
    name: OsString,
}

impl Target {
    fn new(out: &Path) -> Result<Target, OutputError> {
        let refused = |reason: &str| OutputError::Refused {
            path: out.to_path_buf(),
            reason: reason.to_string(),
        };
        match out.components().next_back() {
            Some(Component::Normal(_)) => {}
            None => return Err(refused("the path is empty")),
            Some(_) => {
                return Err(refused(
                    "it names the current directory, a parent directory or the root, which holds other files",
                ));
            }
        }
        let name = out
            .file_name()
            .ok_or_else(|| refused("the path has no final name"))?
            .to_os_string();
        let parent = out
            .parent()
            .filter(|p| !p.as_os_str().is_empty())
            .unwrap_or(Path::new("."))
            .to_path_buf();
        Ok(Target {
            path: parent.join(&name),
            parent,
            name,
        })
    }

    fn sibling_name(&self, tag: &str, id: &str) -> OsString {
        let mut s = OsString::from(".");
        s.push(&self.name);
        s.push(format!(".{tag}{id}"));
        s
    }

    fn sibling(&self, tag: &str, id: &str) -> PathBuf {
        self.parent.join(self.sibling_name(tag, id))
    }

    fn lock_path(&self) -> PathBuf {
        self.sibling("lock", "")
    }

    fn io(&self, source: io::Error) -> OutputError {
        OutputError::Io {
            path: self.path.clone(),
            source,
        }
    }
}

/// The locked output directory of one run; [`OutputGuard::write`] writes the report into it.
/// Dropping it releases the lock and removes the lock file.
#[derive(Debug)]
pub struct OutputGuard {
    target: Target,
    lock_path: PathBuf,
    _lock: File,
}

impl Drop for OutputGuard {
    fn drop(&mut self) {
        let mut reg = registry();
        // remove the file while still holding the lock; a waiting run sees another inode and retries
        let _ = fs::remove_file(&self.lock_path);
        reg.locks.retain(|l| l != &self.lock_path);
    }
}

/// Checks, before any work, that `out` may receive the report; locks it against concurrent runs
/// and removes temporary directories that dead gearcrack processes left beside it.
pub fn prepare_output(out: &Path) -> Result<OutputGuard, OutputError> {
    let target = Target::new(out)?;
    fs::create_dir_all(&target.parent).map_err(|e| target.io(e))?;
    let lock_path = target.lock_path();
    let lock = acquire_lock(&target, &lock_path)?;
    registry().locks.push(lock_path.clone());
    let guard = OutputGuard {
        target,
        lock_path,
        _lock: lock,
    };
    inspect(&guard.target.path).map_err(|e| match e {
        Inspect::Refused(reason) => OutputError::Refused {
            path: out.to_path_buf(),
            reason,
        },
        Inspect::Io(e) => guard.target.io(e),
    })?;
    clean_stale(&guard.target);
    Ok(guard)
}

fn acquire_lock(target: &Target, lock_path: &Path) -> Result<File, OutputError> {
    loop {
        let mut options = OpenOptions::new();
        options.read(true).write(true).create(true).truncate(false);
        #[cfg(unix)]
        {
            use std::os::unix::fs::OpenOptionsExt;
            options.custom_flags(rustix::fs::OFlags::NOFOLLOW.bits() as i32);
        }
        let mut file = options.open(lock_path).map_err(|e| OutputError::Io {
            path: lock_path.to_path_buf(),
            source: e,
        })?;
        match file.try_lock() {
            Ok(()) => {}
            Err(fs::TryLockError::WouldBlock) => {
                let holder = fs::read_to_string(lock_path)
                    .ok()
                    .and_then(|s| s.trim().parse::<u32>().ok())
                    .map(|pid| format!(" (process {pid})"))
                    .unwrap_or_default();
                return Err(OutputError::Busy {
                    path: target.path.clone(),
                    lock: lock_path.to_path_buf(),
                    holder,
                });
            }
            Err(fs::TryLockError::Error(e)) => return Err(target.io(e)),
        }
        // The previous holder may have removed the file between our open and our lock.
        if same_file(&file, lock_path) {
            file.set_len(0).map_err(|e| target.io(e))?;
            writeln!(file, "{}", std::process::id()).map_err(|e| target.io(e))?;
            return Ok(file);
        }
    }
}

#[cfg(unix)]
fn same_file(file: &File, path: &Path) -> bool {
    use std::os::unix::fs::MetadataExt;
    match (file.metadata(), fs::symlink_metadata(path)) {
        (Ok(a), Ok(b)) => a.dev() == b.dev() && a.ino() == b.ino(),
        _ => false,
    }
}

#[cfg(not(unix))]
fn same_file(_file: &File, path: &Path) -> bool {
    path.exists()
}

enum Inspect {
    Refused(String),
    Io(io::Error),
}

impl From<io::Error> for Inspect {
    fn from(e: io::Error) -> Self {
        Inspect::Io(e)
    }
}

/// The files gearcrack wrote in an existing output directory (relative, `/`-separated), or why
/// the directory may not be replaced. `None`: the directory does not exist.
fn inspect(path: &Path) -> Result<Option<Vec<String>>, Inspect> {
    let meta = match fs::symlink_metadata(path) {
        Ok(m) => m,
        Err(e) if e.kind() == io::ErrorKind::NotFound => return Ok(None),
        Err(e) => return Err(e.into()),
    };
    if meta.file_type().is_symlink() {
        return Err(Inspect::Refused(
            "it is a symbolic link; gearcrack replaces only a directory it wrote itself".into(),
        ));
    }
    if !meta.is_dir() {
        return Err(Inspect::Refused(
            "it is an existing file, not a directory".into(),
        ));
    }
    let listed = read_manifest(path)?;
    let mut found = Vec::new();
    let mut count = 0;
    walk(path, "", &mut count, &mut |rel, is_file| {
        if !is_file {
            return Err(Inspect::Refused(format!(
                "`{rel}` in it is neither a file nor a directory gearcrack wrote"
            )));
        }
        if rel != MARKER {
            found.push(rel.to_string());
        }
        Ok(())
    })?;
    if count > MAX_ENTRIES {
        return Err(Inspect::Refused(format!(
            "it holds more than {MAX_ENTRIES} entries"
        )));
    }
    match listed {
        Some(listed) => {
            if let Some(foreign) = found.iter().find(|f| listed.binary_search(f).is_err()) {
                return Err(Inspect::Refused(format!(
                    "it holds files gearcrack did not write (e.g. `{foreign}`)"
                )));
            }
            Ok(Some(found))
        }
        None if count == 0 => Ok(Some(Vec::new())),
        None => match found.iter().find(|f| !is_legacy_report_file(f)) {
            Some(foreign) => Err(Inspect::Refused(format!(
                "it holds files gearcrack did not write (e.g. `{foreign}`)"
            ))),
            None if found.iter().any(|f| f == "index.html") => Ok(Some(found)),
            None => Err(Inspect::Refused(
                "it is not empty and holds no gearcrack report".into(),
            )),
        },
    }
}

/// A file of a report written before the marker existed.
fn is_legacy_report_file(rel: &str) -> bool {
    rel == "index.html"
        || rel == "results.json"
        || (rel.starts_with("figures/") && rel.ends_with(".svg"))
        || (rel.starts_with("data/") && rel.ends_with(".csv"))
}

/// The sorted list of files of the marker, if the directory has one (a complete report).
fn read_manifest(dir: &Path) -> Result<Option<Vec<String>>, Inspect> {
    let marker = dir.join(MARKER);
    match fs::symlink_metadata(&marker) {
        Ok(m) if m.is_file() && m.len() < 64 << 20 => {}
        Ok(_) => {
            return Err(Inspect::Refused(format!(
                "its `{MARKER}` is not a marker file gearcrack wrote"
            )));
        }
        Err(e) if e.kind() == io::ErrorKind::NotFound => return Ok(None),
        Err(e) => return Err(e.into()),
    }
    let text = fs::read_to_string(&marker)?;
    let mut lines = text.lines();
    if lines.next() != Some(HEADER) {
        return Err(Inspect::Refused(format!(
            "its `{MARKER}` is not a marker file of a complete gearcrack report"
        )));
    }
    let mut listed: Vec<String> = lines.map(str::to_string).collect();
    listed.sort();
    Ok(Some(listed))
}

/// Visits every entry below `dir` (depth first, never following symbolic links): `visit(rel,
/// true)` for a regular file, `visit(rel, false)` for anything that is neither a file nor a
/// directory. Stops after [`MAX_ENTRIES`] entries.
fn walk(
    dir: &Path,
    prefix: &str,
    count: &mut usize,
    visit: &mut dyn FnMut(&str, bool) -> Result<(), Inspect>,
) -> Result<(), Inspect> {
    let mut entries: Vec<_> = fs::read_dir(dir)?.collect::<Result<_, _>>()?;
    entries.sort_by_key(|e| e.file_name());
    for entry in entries {
        *count += 1;
        if *count > MAX_ENTRIES {
            return Ok(());
        }
        let name = entry.file_name().to_string_lossy().into_owned();
        let rel = if prefix.is_empty() {
            name
        } else {
            format!("{prefix}/{name}")
        };
        let kind = entry.file_type()?;
        if kind.is_dir() {
            walk(&entry.path(), &rel, count, visit)?;
        } else {
            visit(&rel, kind.is_file())?;
        }
    }
    Ok(())
}

impl OutputGuard {
    /// The output directory.
    pub fn path(&self) -> &Path {
        &self.target.path
    }

    /// Builds the report with `fill` in `.NAME.tmp-PID`, then swaps it in atomically and removes
    /// the previous report. If `fill` or any step fails, the previous report stays as it was and
    /// the temporary directory is removed.
    pub fn write<E: From<io::Error>>(
        &self,
        fill: impl FnOnce(&Path) -> Result<(), E>,
    ) -> Result<(), E> {
        // Held until the swap is done: a signal waits for it (see `clean_up_on_signals`).
        let mut reg = registry();
        let tmp = self.target.sibling("tmp-", &std::process::id().to_string());
        if fs::symlink_metadata(&tmp).is_ok() {
            // only this process uses its PID's name
            fs::remove_dir_all(&tmp)?;
        }
        fs::create_dir(&tmp)?;
        reg.temps.push(tmp.clone());
        let result = fs::write(tmp.join(MARKER), format!("{STAGING}\n"))
            .map_err(E::from)
            .and_then(|()| fill(&tmp))
            .and_then(|()| Ok(self.swap_in(&tmp)?))
            .inspect_err(|_| {
                let _ = fs::remove_dir_all(&tmp);
            });
        reg.temps.retain(|t| t != &tmp);
        result
    }

    fn swap_in(&self, tmp: &Path) -> io::Result<()> {
        let mut files = Vec::new();
        let mut count = 0;
        walk(tmp, "", &mut count, &mut |rel, is_file| {
            if is_file && rel != MARKER {
                files.push(rel.to_string());
            }
            Ok(())
        })
        .map_err(inspect_io)?;
        let mut marker = String::from(HEADER);
        for f in &files {
            marker.push('\n');
            marker.push_str(f);
        }
        marker.push('\n');
        fs::write(tmp.join(MARKER), marker)?;
        // the output directory may have changed since `prepare_output` (not by gearcrack: locked)
        let previous = inspect(&self.target.path).map_err(inspect_io)?;
        let old = exchange(tmp, &self.target, previous.is_some())?;
        if let (Some(old), Some(files)) = (old, previous) {
            remove_report(&old, &files);
        }
        Ok(())
    }
}

fn inspect_io(e: Inspect) -> io::Error {
    match e {
        Inspect::Io(e) => e,
        Inspect::Refused(reason) => io::Error::other(reason),
    }
}

/// Puts `tmp` in the place of the output directory in one atomic step; returns where the previous
/// directory now is, if there was one.
#[cfg(target_os = "linux")]
fn exchange(tmp: &Path, target: &Target, exists: bool) -> io::Result<Option<PathBuf>> {
    use rustix::fs::{CWD, RenameFlags, renameat_with};
    use rustix::io::Errno;
    let unsupported = |e: Errno| e == Errno::INVAL || e == Errno::NOSYS || e == Errno::OPNOTSUPP;
    if exists {
        match renameat_with(CWD, tmp, CWD, &target.path, RenameFlags::EXCHANGE) {
            Ok(()) => Ok(Some(tmp.to_path_buf())),
            Err(e) if unsupported(e) => two_renames(tmp, target),
            Err(e) => Err(e.into()),
        }
    } else {
        match renameat_with(CWD, tmp, CWD, &target.path, RenameFlags::NOREPLACE) {
            Ok(()) => Ok(None),
            Err(e) if unsupported(e) => fs::rename(tmp, &target.path).map(|()| None),
            Err(e) => Err(e.into()),
        }
    }
}

#[cfg(not(target_os = "linux"))]
fn exchange(tmp: &Path, target: &Target, exists: bool) -> io::Result<Option<PathBuf>> {
    if exists {
        two_renames(tmp, target)
    } else {
        fs::rename(tmp, &target.path).map(|()| None)
    }
}

/// The fallback where the file system cannot exchange two names: not atomic (for an instant no
/// report is in place; a crash then leaves the old report as `.NAME.old-PID`).
fn two_renames(tmp: &Path, target: &Target) -> io::Result<Option<PathBuf>> {
    let old = target.sibling("old-", &std::process::id().to_string());
    fs::rename(&target.path, &old)?;
    if let Err(e) = fs::rename(tmp, &target.path) {
        let _ = fs::rename(&old, &target.path);
        return Err(e);
    }
    Ok(Some(old))
}

/// Removes the listed files of a previous report, then its directories that became empty, then
/// the directory itself; anything else in it stays (and the directory with it, with a warning).
/// Best effort: the new report is already in place.
fn remove_report(dir: &Path, files: &[String]) {
    let mut dirs: Vec<PathBuf> = Vec::new();
    for f in files.iter().map(String::as_str).chain([MARKER]) {
        let p = dir.join(f);
        let _ = fs::remove_file(&p);
        let mut d = p.parent();
        while let Some(parent) = d.filter(|d| *d != dir) {
            dirs.push(parent.to_path_buf());
            d = parent.parent();
        }
    }
    dirs.sort_by_key(|d| std::cmp::Reverse(d.components().count()));
    dirs.dedup();
    for d in dirs {
        let _ = fs::remove_dir(d);
    }
    if fs::remove_dir(dir).is_err() && dir.exists() {
        eprintln!(
            "warning: kept `{}`: files appeared in the previous report that gearcrack did not write",
            dir.display()
        );
    }
}

/// Removes `.NAME.tmp-PID` and `.NAME.old-PID` directories of processes that no longer run,
/// when they hold only what gearcrack wrote there.
fn clean_stale(target: &Target) {
    let Ok(entries) = fs::read_dir(&target.parent) else {
        return;
    };
    let prefixes = [
        target.sibling_name("tmp-", ""),
        target.sibling_name("old-", ""),
    ];
    for entry in entries.flatten() {
        let name = entry.file_name();
        let Some(pid) = prefixes.iter().find_map(|p| {
            let rest = name.to_str()?.strip_prefix(p.to_str()?)?;
            rest.parse::<u32>().ok()
        }) else {
            continue;
        };
        if pid == std::process::id() || process_alive(pid) {
            continue;
        }
        let path = entry.path();
        if !entry.file_type().is_ok_and(|t| t.is_dir()) {
            continue;
        }
        let staging =
            fs::read_to_string(path.join(MARKER)).is_ok_and(|m| m.lines().next() == Some(STAGING));
        if staging {
            // written entirely by the dead process
            let _ = fs::remove_dir_all(&path);
        } else if let Ok(Some(files)) = inspect(&path) {
            remove_report(&path, &files);
        }
    }
}

#[cfg(unix)]
fn process_alive(pid: u32) -> bool {
    let Some(pid) = i32::try_from(pid)
        .ok()
        .and_then(rustix::process::Pid::from_raw)
    else {
        return true;
    };
    !matches!(
        rustix::process::test_kill_process(pid),
        Err(rustix::io::Errno::SRCH)
    )
}

#[cfg(not(unix))]
fn process_alive(_pid: u32) -> bool {
    true
}

#[cfg(test)]
mod tests {
    use super::*;

    fn names(dir: &Path) -> Vec<String> {
        let mut v: Vec<String> = fs::read_dir(dir)
            .unwrap()
            .map(|e| e.unwrap().file_name().to_string_lossy().into_owned())
            .collect();
        v.sort();
        v
    }

    fn write_report(out: &Path, files: &[(&str, &str)]) {
        let guard = prepare_output(out).unwrap();
        guard
            .write::<io::Error>(|d| {
                for (f, body) in files {
                    let p = d.join(f);
                    fs::create_dir_all(p.parent().unwrap())?;
                    fs::write(p, body)?;
                }
                Ok(())
            })
            .unwrap();
    }

    #[test]
    fn a_report_replaces_a_report_and_lists_its_files() {
        let dir = tempfile::tempdir().unwrap();
        let out = dir.path().join("r");
        write_report(&out, &[("index.html", "1"), ("figures/a/b.svg", "1")]);
        let marker = fs::read_to_string(out.join(MARKER)).unwrap();
        assert_eq!(marker, format!("{HEADER}\nfigures/a/b.svg\nindex.html\n"));
        write_report(&out, &[("index.html", "2"), ("data/x.csv", "2")]);
        assert_eq!(names(&out), [MARKER, "data", "index.html"]);
        assert_eq!(fs::read_to_string(out.join("index.html")).unwrap(), "2");
        assert_eq!(names(dir.path()), ["r"], "lock or temporary files left");
    }

    #[test]
    fn foreign_files_symlinks_files_and_dot_are_refused() {
        let dir = tempfile::tempdir().unwrap();
        let user = dir.path().join("user");
        fs::create_dir(&user).unwrap();
        fs::write(user.join("thesis.tex"), "x").unwrap();
        let e = prepare_output(&user).unwrap_err();
        assert!(matches!(e, OutputError::Refused { .. }), "{e}");
        assert!(e.to_string().contains("thesis.tex") && e.to_string().contains("--out"));
        // a report with a file added by the user
        let out = dir.path().join("r");
        write_report(&out, &[("index.html", "1")]);
        fs::write(out.join("notes.txt"), "mine").unwrap();
        assert!(
            prepare_output(&out)
                .unwrap_err()
                .to_string()
                .contains("notes.txt")
        );
        let file = dir.path().join("file");
        fs::write(&file, "x").unwrap();
        assert!(
            prepare_output(&file)
                .unwrap_err()
                .to_string()
                .contains("not a directory")
        );
        #[cfg(unix)]
        {
            let link = dir.path().join("link");
            std::os::unix::fs::symlink(&out, &link).unwrap();
            assert!(
                prepare_output(&link)
                    .unwrap_err()
                    .to_string()
                    .contains("symbolic link")
            );
        }
        for p in [".", "..", "/", "a/.."] {
            let e = prepare_output(Path::new(p)).unwrap_err();
            assert!(matches!(e, OutputError::Refused { .. }), "{p}: {e}");
        }
        assert_eq!(fs::read_to_string(user.join("thesis.tex")).unwrap(), "x");
    }

    #[test]
    fn an_empty_directory_and_a_legacy_report_are_accepted() {
        let dir = tempfile::tempdir().unwrap();
        let out = dir.path().join("r");
        fs::create_dir(&out).unwrap();
        write_report(&out, &[("index.html", "1")]);
        let legacy = dir.path().join("old");
        fs::create_dir_all(legacy.join("figures/e")).unwrap();
        fs::write(legacy.join("index.html"), "old").unwrap();
        fs::write(legacy.join("figures/e/f.svg"), "old").unwrap();
        write_report(&legacy, &[("index.html", "new")]);
        assert_eq!(names(&legacy), [MARKER, "index.html"]);
    }

    #[test]
    fn a_second_run_on_a_locked_directory_fails_at_once() {
        let dir = tempfile::tempdir().unwrap();
        let out = dir.path().join("r");
        let first = prepare_output(&out).unwrap();
        let e = prepare_output(&out).unwrap_err();
        assert!(matches!(e, OutputError::Busy { .. }), "{e}");
        assert!(e.to_string().contains(&std::process::id().to_string()));
        drop(first);
        assert!(prepare_output(&out).is_ok());
    }

    #[test]
    fn stale_temporary_directories_of_dead_processes_are_removed() {
        let dir = tempfile::tempdir().unwrap();
        let out = dir.path().join("r");
        // PIDs above the largest possible pid_max (2^22)
        let stale = dir.path().join(".r.tmp-4194400");
        fs::create_dir_all(stale.join("figures")).unwrap();
        fs::write(stale.join(MARKER), format!("{STAGING}\n")).unwrap();
        fs::write(stale.join("figures/a.svg"), "x").unwrap();
        let foreign = dir.path().join(".r.tmp-4194401");
        fs::create_dir(&foreign).unwrap();
        fs::write(foreign.join("mine.txt"), "x").unwrap();
        write_report(&out, &[("index.html", "1")]);
        assert_eq!(names(dir.path()), [".r.tmp-4194401", "r"]);
    }
}
