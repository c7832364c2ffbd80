//! Output-directory safety end to end (the binary): gearcrack never deletes files it did not
//! write, refuses such output directories before any work, swaps reports in whole, leaves nothing
//! behind after a failure or a signal, and lets one run at a time write an output directory.

use std::path::{Path, PathBuf};
use std::process::{Child, Command, Output, Stdio};
use std::time::{Duration, Instant};

mod common;

fn bin() -> Command {
    Command::new(env!("CARGO_BIN_EXE_gearcrack"))
}

fn root() -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR"))
}

fn small() -> PathBuf {
    root().join("tests/data/small.yaml")
}

fn stderr(o: &Output) -> String {
    String::from_utf8_lossy(&o.stderr).into_owned()
}

fn run_to(files: &[&Path], out: &Path, cwd: Option<&Path>) -> Output {
    let mut c = bin();
    c.arg("run").args(files).arg("--out").arg(out);
    if let Some(d) = cwd {
        c.current_dir(d);
    }
    c.output().expect("gearcrack runs")
}

/// Sorted names in a directory.
fn names(dir: &Path) -> Vec<String> {
    let mut v: Vec<String> = std::fs::read_dir(dir)
        .unwrap()
        .map(|e| e.unwrap().file_name().to_string_lossy().into_owned())
        .collect();
    v.sort();
    v
}

/// Every file below `dir` with its contents, sorted by path.
fn snapshot(dir: &Path) -> Vec<(PathBuf, Vec<u8>)> {
    fn go(dir: &Path, base: &Path, out: &mut Vec<(PathBuf, Vec<u8>)>) {
        for e in std::fs::read_dir(dir).unwrap() {
            let p = e.unwrap().path();
            if p.is_dir() {
                go(&p, base, out);
            } else {
                let rel = p.strip_prefix(base).unwrap().to_path_buf();
                out.push((rel, std::fs::read(&p).unwrap()));
            }
        }
    }
    let mut v = Vec::new();
    go(dir, dir, &mut v);
    v.sort();
    v
}

/// A complete report: the marker lists exactly the files present, and the page is whole.
fn assert_whole_report(out: &Path) {
    let marker = std::fs::read_to_string(out.join(".gearcrack-report")).unwrap();
    let mut listed: Vec<PathBuf> = marker.lines().skip(1).map(PathBuf::from).collect();
    listed.push(PathBuf::from(".gearcrack-report"));
    listed.sort();
    let present: Vec<PathBuf> = snapshot(out).into_iter().map(|(p, _)| p).collect();
    assert_eq!(present, listed);
    let page = std::fs::read_to_string(out.join("index.html")).unwrap();
    assert!(page.trim_end().ends_with("</html>"));
}

fn assert_no_leftovers(dir: &Path) {
    let left: Vec<String> = names(dir)
        .into_iter()
        .filter(|n| n.contains(".tmp-") || n.contains(".old-") || n.ends_with(".lock"))
        .collect();
    assert!(left.is_empty(), "left behind: {left:?}");
}

use common::with_base;

/// A directory of user files that must survive.
fn user_files(dir: &Path) -> Vec<(PathBuf, Vec<u8>)> {
    std::fs::create_dir_all(dir.join("src")).unwrap();
    std::fs::write(dir.join("thesis.tex"), "my thesis").unwrap();
    std::fs::write(dir.join("src/main.rs"), "fn main() {}").unwrap();
    snapshot(dir)
}

#[test]
fn a_directory_of_user_files_is_refused_before_any_work() {
    let dir = tempfile::tempdir().unwrap();
    let user = dir.path().join("mine");
    let before = user_files(&user);
    let o = run_to(&[&small()], &user, None);
    assert_eq!(o.status.code(), Some(2), "{}", stderr(&o));
    let e = stderr(&o);
    assert!(e.contains("mine") && e.contains("--out"), "{e}");
    assert!(e.contains("did not write"), "{e}");
    assert_eq!(snapshot(&user), before);
    assert_no_leftovers(dir.path());
    // `report --out <the experiments folder>`
    let exps = dir.path().join("exps");
    std::fs::create_dir_all(&exps).unwrap();
    std::fs::copy(small(), exps.join("small.yaml")).unwrap();
    let o = bin()
        .args(["report", "--experiments"])
        .arg(&exps)
        .arg("--out")
        .arg(&exps)
        .output()
        .unwrap();
    assert_eq!(o.status.code(), Some(2), "{}", stderr(&o));
    assert_eq!(names(&exps), ["small.yaml"]);
}

#[test]
fn the_current_directory_a_parent_and_a_regular_file_are_refused() {
    let dir = tempfile::tempdir().unwrap();
    let before = user_files(dir.path());
    for out in [".", "..", "src/..", "./"] {
        let o = run_to(&[&small()], Path::new(out), Some(dir.path()));
        assert_eq!(o.status.code(), Some(2), "--out {out}: {}", stderr(&o));
        assert!(stderr(&o).contains("--out"), "{}", stderr(&o));
    }
    assert_eq!(snapshot(dir.path()), before);
    let o = run_to(&[&small()], Path::new("thesis.tex"), Some(dir.path()));
    assert_eq!(o.status.code(), Some(2), "{}", stderr(&o));
    assert!(stderr(&o).contains("not a directory"), "{}", stderr(&o));
    assert_eq!(snapshot(dir.path()), before);
    #[cfg(unix)]
    {
        let link = dir.path().join("link");
        std::os::unix::fs::symlink(dir.path().join("src"), &link).unwrap();
        let o = run_to(&[&small()], &link, None);
        assert_eq!(o.status.code(), Some(2), "{}", stderr(&o));
        assert!(stderr(&o).contains("symbolic link"), "{}", stderr(&o));
        std::fs::remove_file(&link).unwrap();
    }
    assert_eq!(snapshot(dir.path()), before);
    assert_no_leftovers(dir.path());
}

#[test]
fn a_previous_report_and_an_empty_directory_are_replaced_cleanly() {
    let dir = tempfile::tempdir().unwrap();
    let out = dir.path().join("report");
    std::fs::create_dir(&out).unwrap();
    let o = run_to(&[&small()], &out, None);
    assert!(o.status.success(), "{}", stderr(&o));
    assert_whole_report(&out);
    assert!(out.join("figures/small/trend.svg").is_file());
    // a different experiment: the old figures go, the new ones come
    let other = dir.path().join("other.yaml");
    with_base(dir.path());
    std::fs::write(
        &other,
        std::fs::read_to_string(small())
            .unwrap()
            .replace("../../experiments/", ""),
    )
    .unwrap();
    let o = run_to(&[&other], &out, None);
    assert!(o.status.success(), "{}", stderr(&o));
    assert_whole_report(&out);
    assert!(!out.join("figures/small").exists());
    assert!(out.join("figures/other/trend.svg").is_file());
    assert_eq!(names(dir.path()), ["base", "other.yaml", "report"]);
    // a file the user put into the report makes it a directory gearcrack may not replace
    std::fs::write(out.join("notes.txt"), "mine").unwrap();
    let o = run_to(&[&small()], &out, None);
    assert_eq!(o.status.code(), Some(2), "{}", stderr(&o));
    assert!(stderr(&o).contains("notes.txt"), "{}", stderr(&o));
    assert_eq!(
        std::fs::read_to_string(out.join("notes.txt")).unwrap(),
        "mine"
    );
}

#[test]
fn stale_temporary_directories_of_dead_runs_are_cleaned() {
    let dir = tempfile::tempdir().unwrap();
    let out = dir.path().join("report");
    // what a SIGKILLed run leaves: its temporary directory, marked as being written, and its lock
    // (PIDs above the largest possible pid_max, 2^22, belong to no process)
    let stale = dir.path().join(".report.tmp-4194400");
    std::fs::create_dir_all(stale.join("figures/x")).unwrap();
    std::fs::write(
        stale.join(".gearcrack-report"),
        "gearcrack report being written\n",
    )
    .unwrap();
    std::fs::write(stale.join("figures/x/a.svg"), "<svg/>").unwrap();
    std::fs::write(dir.path().join(".report.lock"), "4194400\n").unwrap();
    // a folder by that pattern that gearcrack did not write stays
    let foreign = dir.path().join(".report.tmp-4194401");
    std::fs::create_dir(&foreign).unwrap();
    std::fs::write(foreign.join("mine.txt"), "x").unwrap();
    let o = run_to(&[&small()], &out, None);
    assert!(o.status.success(), "{}", stderr(&o));
    assert_eq!(names(dir.path()), [".report.tmp-4194401", "report"]);
    assert_whole_report(&out);
}

/// An experiment of `cases` single-crack cases at 100 revolutions, one thread: seconds of work
/// (400 cases stay within the per-experiment sample budget).
fn slow_experiment(dir: &Path, cases: usize) -> PathBuf {
    let p = dir.join("slow.yaml");
    with_base(dir);
    let clp: Vec<String> = (0..cases)
        .map(|i| format!("{:.3}", 45.0 * i as f64 / cases as f64))
        .collect();
    std::fs::write(
        &p,
        format!(
            "title: slow\nbase: base/paper.yaml\n\
             simulation: {{revolutions: 100, kept_revolutions: 2}}\n\
             sweeps:\n  - id: clp\n    single_crack: {{clp_percent: [{}]}}\n\
             outputs:\n  - {{kind: time_signal, id: a, sweep: clp, case: 1, signal: residual}}\n",
            clp.join(", ")
        ),
    )
    .unwrap();
    p
}

fn spawn_slow(slow: &Path, out: &Path) -> Child {
    bin()
        .arg("run")
        .arg(slow)
        .args(["--jobs", "1", "--out"])
        .arg(out)
        .stdout(Stdio::null())
        .stderr(Stdio::piped())
        .spawn()
        .unwrap()
}

/// Waits until the child holds the lock of `out` (it has passed the output checks and computes).
fn wait_for_lock(child: &mut Child, out: &Path) {
    let lock = out.with_file_name(format!(
        ".{}.lock",
        out.file_name().unwrap().to_string_lossy()
    ));
    let pid = child.id().to_string();
    let start = Instant::now();
    loop {
        if std::fs::read_to_string(&lock).is_ok_and(|s| s.trim() == pid) {
            return;
        }
        if let Some(status) = child.try_wait().unwrap() {
            panic!("the run ended ({status}) before it took the lock");
        }
        assert!(start.elapsed() < Duration::from_secs(60), "no lock");
        std::thread::sleep(Duration::from_millis(10));
    }
}

#[cfg(unix)]
#[test]
fn sigint_and_sigterm_mid_run_keep_the_previous_report_and_leave_nothing() {
    use rustix::process::{Pid, Signal, kill_process};
    let dir = tempfile::tempdir().unwrap();
    let out = dir.path().join("report");
    let o = run_to(&[&small()], &out, None);
    assert!(o.status.success(), "{}", stderr(&o));
    let before = snapshot(&out);
    let slow = slow_experiment(dir.path(), 400);
    for (signal, code) in [(Signal::INT, 130), (Signal::TERM, 143)] {
        let mut child = spawn_slow(&slow, &out);
        wait_for_lock(&mut child, &out);
        std::thread::sleep(Duration::from_millis(300));
        let pid = Pid::from_raw(child.id() as i32).unwrap();
        kill_process(pid, signal).unwrap();
        let o = child.wait_with_output().unwrap();
        assert_eq!(o.status.code(), Some(code), "{}", stderr(&o));
        assert_eq!(snapshot(&out), before, "the previous report changed");
        assert_whole_report(&out);
        assert_no_leftovers(dir.path());
    }
}

#[test]
fn a_second_run_on_the_same_output_fails_at_once_and_the_first_completes() {
    let dir = tempfile::tempdir().unwrap();
    let out = dir.path().join("report");
    let slow = slow_experiment(dir.path(), 100);
    let mut first = spawn_slow(&slow, &out);
    wait_for_lock(&mut first, &out);
    let o = run_to(&[&small()], &out, None);
    assert_eq!(o.status.code(), Some(2), "{}", stderr(&o));
    let e = stderr(&o);
    assert!(
        e.contains("another gearcrack run") && e.contains("--out"),
        "{e}"
    );
    assert!(e.contains(&first.id().to_string()), "{e}");
    let o = first.wait_with_output().unwrap();
    assert!(o.status.success(), "{}", stderr(&o));
    assert_whole_report(&out);
    assert!(out.join("figures/slow/a.svg").is_file());
    assert!(!out.join("figures/small").exists());
    assert_no_leftovers(dir.path());
}

#[test]
fn jobs_are_capped_at_the_cpus_unless_forced() {
    let dir = tempfile::tempdir().unwrap();
    let out = dir.path().join("report");
    for args in [
        &["--jobs", "100000"][..],
        &["--jobs", "0"],
        &["--jobs", "100000", "--force-jobs"],
    ] {
        let o = bin()
            .arg("run")
            .arg(small())
            .args(args)
            .arg("--out")
            .arg(&out)
            .output()
            .unwrap();
        assert_eq!(o.status.code(), Some(2), "{args:?}: {}", stderr(&o));
        assert!(stderr(&o).contains("--jobs"), "{}", stderr(&o));
        assert!(!out.exists());
    }
    let cpus = std::thread::available_parallelism().unwrap().get();
    let o = bin()
        .arg("run")
        .arg(small())
        .args(["--jobs", &(cpus + 1).to_string()])
        .arg("--out")
        .arg(&out)
        .output()
        .unwrap();
    assert_eq!(o.status.code(), Some(2));
    assert!(stderr(&o).contains("--force-jobs"), "{}", stderr(&o));
    let o = bin()
        .arg("run")
        .arg(small())
        .args(["--jobs", &(cpus + 1).to_string(), "--force-jobs"])
        .arg("--out")
        .arg(&out)
        .output()
        .unwrap();
    assert!(o.status.success(), "{}", stderr(&o));
}

#[test]
fn check_shows_control_characters_of_a_title_escaped() {
    let dir = tempfile::tempdir().unwrap();
    let f = dir.path().join("esc.yaml");
    let text = std::fs::read_to_string(small())
        .unwrap()
        .replace(
            "title: \"Small test study: <b>three</b> cracks & a spectrum\"",
            "title: \"red \\e[31mtext\\e[0m, bell \\a, return \\r, C1 \\x9b\"",
        )
        .replace("../../experiments/", "");
    with_base(dir.path());
    std::fs::write(&f, text).unwrap();
    let o = bin().arg("check").arg(&f).output().unwrap();
    assert!(o.status.success(), "{}", stderr(&o));
    let stdout = String::from_utf8(o.stdout).unwrap();
    assert!(
        !stdout.chars().any(|c| c.is_control() && c != '\n'),
        "{stdout:?}"
    );
    assert!(stdout.contains("red \\u{1b}[31mtext"), "{stdout}");
}
