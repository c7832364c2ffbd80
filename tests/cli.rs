//! The command line end to end: commands, exit codes, outputs, bad input, atomic writes,
//! escaping and determinism.

use std::path::{Path, PathBuf};
use std::process::{Command, Output};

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

fn run(args: &[&str]) -> Output {
    bin().args(args).output().expect("gearcrack runs")
}

fn stderr(o: &Output) -> String {
    String::from_utf8_lossy(&o.stderr).into_owned()
}

use common::experiment_file;

const GOOD: &str = "title: t
base: base/paper.yaml
sweeps:
  - id: clp
    single_crack: {clp_percent: [0, 45]}
outputs:
  - {kind: time_signal, id: a, sweep: clp, case: 1, signal: residual}
";

#[test]
fn every_command_has_help_and_the_version_is_printed() {
    for args in [
        &["--help"][..],
        &["report", "--help"],
        &["run", "--help"],
        &["check", "--help"],
    ] {
        let o = run(args);
        assert!(o.status.success(), "{args:?}");
        assert!(
            String::from_utf8_lossy(&o.stdout).contains("Usage"),
            "{args:?}"
        );
    }
    let o = run(&["--version"]);
    assert!(o.status.success());
    assert!(String::from_utf8_lossy(&o.stdout).contains(env!("CARGO_PKG_VERSION")));
}

#[test]
fn usage_errors_exit_with_2() {
    assert_eq!(run(&["frobnicate"]).status.code(), Some(2));
    assert_eq!(run(&["run"]).status.code(), Some(2));
    assert_eq!(run(&["report", "--jobs", "many"]).status.code(), Some(2));
}

#[test]
fn check_validates_and_writes_nothing() {
    let dir = tempfile::tempdir().unwrap();
    let f = experiment_file(dir.path(), "good.yaml", GOOD);
    let before: Vec<_> = std::fs::read_dir(dir.path()).unwrap().collect();
    let o = bin()
        .arg("check")
        .arg(&f)
        .current_dir(dir.path())
        .output()
        .unwrap();
    assert!(o.status.success(), "{}", stderr(&o));
    assert!(String::from_utf8_lossy(&o.stdout).starts_with("ok: "));
    let after: Vec<_> = std::fs::read_dir(dir.path()).unwrap().collect();
    assert_eq!(before.len(), after.len());
    // the repository's experiments are all valid
    let files: Vec<PathBuf> = gearcrack::experiment::discover(&root().join("experiments")).unwrap();
    let o = bin().arg("check").args(&files).output().unwrap();
    assert!(o.status.success(), "{}", stderr(&o));
}

/// Runs `check` on a broken variant of GOOD; returns stderr after asserting exit code 2, a
/// single located message with a hint, and that nothing was written.
fn rejected(body: &str, field: &str, line: usize) -> String {
    let dir = tempfile::tempdir().unwrap();
    let f = experiment_file(dir.path(), "bad.yaml", body);
    let out = dir.path().join("out");
    for cmd in ["check", "run"] {
        let mut c = bin();
        c.arg(cmd).arg(&f);
        if cmd == "run" {
            c.arg("--out").arg(&out);
        }
        let o = c.output().unwrap();
        let e = stderr(&o);
        assert_eq!(o.status.code(), Some(2), "{cmd}: {e}");
        assert_eq!(e.matches("error:").count(), 1, "one message: {e}");
        assert!(
            !e.contains("panicked") && !e.contains("RUST_BACKTRACE"),
            "{e}"
        );
        assert!(
            e.contains(&format!("bad.yaml:{line}:")),
            "line {line} in: {e}"
        );
        assert!(e.contains(&format!("`{field}`")), "field {field} in: {e}");
        assert!(e.contains("hint:"), "a hint in: {e}");
        assert!(!out.exists(), "nothing written");
    }
    stderr(&bin().arg("check").arg(&f).output().unwrap())
}

/// Every rejection site is covered in process by tests/rejections.rs; here a few, end to end,
/// for the exit code, the single message and nothing written: a YAML error, a range error, an
/// output reference and a preflight check of the physical models.
#[test]
fn bad_input_gives_one_located_message_with_a_hint() {
    let e = rejected(
        &GOOD.replace("title: t", "title: t\ngear_pair:\n  modul_mm: 2"),
        "gear_pair",
        3,
    );
    assert!(e.contains("did you mean `module_mm`"), "{e}");
    let e = rejected(
        &GOOD.replace("[0, 45]", "[0, 145]"),
        "sweeps[0].single_crack.clp_percent[1]",
        5,
    );
    assert!(e.contains("[0, 100]"), "{e}");
    let e = rejected(&GOOD.replace("case: 1", "case: 7"), "outputs[0].case", 7);
    assert!(e.contains("cases are numbered 0…1"), "{e}");
    // the sampling must resolve the highest natural frequency (study preflight)
    let e = rejected(
        &GOOD.replace("title: t", "title: t\nsimulation:\n  sample_rate_hz: 40000"),
        "simulation.sample_rate_hz",
        3,
    );
    assert!(e.contains("Hz"), "{e}");
}

#[test]
fn other_gear_pairs_are_accepted_and_flagged() {
    let dir = tempfile::tempdir().unwrap();
    let pair = |z1: u32, z2: u32, extra: &str| {
        format!(
            "title: t\nbase: base/paper.yaml\ngear_pair:\n  {extra}\n  pinion: {{teeth: {z1}}}\n  gear: {{teeth: {z2}}}\nsweeps:\n  - id: clp\n    single_crack: {{clp_percent: [0, 25]}}\noutputs:\n  - {{kind: mesh_stiffness, id: k, sweep: clp, cases: [0, 1]}}\n  - {{kind: iso_6336_stiffness, id: iso}}\n"
        )
    };
    for (z1, z2, extra) in [
        (25, 35, "module_mm: 2.0"),
        (20, 40, "module_mm: 2.0"),
        (31, 43, "module_mm: 2.5\n  face_width_mm: 25.0"),
    ] {
        let f = experiment_file(dir.path(), "p.yaml", &pair(z1, z2, extra));
        let o = bin().arg("check").arg(&f).output().unwrap();
        assert!(o.status.success(), "{z1}/{z2}: {}", stderr(&o));
        assert!(!String::from_utf8_lossy(&o.stdout).contains("warning"));
    }
    // 19/30 at m = 3.2 mm: h_fi = 10, outside the Sainsot fit: a warning line, exit 0
    let f = experiment_file(dir.path(), "p.yaml", &pair(19, 30, "module_mm: 3.2"));
    let o = bin().arg("check").arg(&f).output().unwrap();
    assert!(o.status.success(), "{}", stderr(&o));
    let out = String::from_utf8_lossy(&o.stdout);
    assert!(
        out.lines().any(|l| l.starts_with("warning: ")
            && l.contains("foundation ratio h_fi = r_f/r_int = 10.000")
            && l.contains("1.4–7")),
        "{out}"
    );
    // and the run carries it into results.json
    let dest = dir.path().join("out");
    let o = bin()
        .arg("run")
        .arg(&f)
        .arg("--out")
        .arg(&dest)
        .output()
        .unwrap();
    assert!(o.status.success(), "{}", stderr(&o));
    let json = std::fs::read_to_string(dest.join("results.json")).unwrap();
    assert!(
        json.contains("h_fi = r_f/r_int = 10.000"),
        "flag in results.json"
    );
    let html = std::fs::read_to_string(dest.join("index.html")).unwrap();
    assert!(
        html.contains("h_fi = r_f&#x2f;r_int = 10.000"),
        "flag in the report"
    );
    assert!(
        html.contains("Model: root fillet"),
        "the report states the fillet"
    );
    // 12 teeth: refused with the circular fillet, modelled with the rack-cut one
    let f = experiment_file(
        dir.path(),
        "p.yaml",
        &pair(12, 30, "module_mm: 2.0")
            .replace(
                "title: t\n",
                "title: t\nmodel: {root_fillet: rack_generated}\n",
            )
            .replace("{teeth: 12}", "{teeth: 12, backup_ratio: 0.5}"),
    );
    let o = bin().arg("check").arg(&f).output().unwrap();
    assert!(o.status.success(), "{}", stderr(&o));
}

#[test]
fn malformed_yaml_is_an_input_error() {
    let dir = tempfile::tempdir().unwrap();
    let f = experiment_file(dir.path(), "bad.yaml", "title: [unclosed\noutputs: {\n");
    let o = bin().arg("check").arg(&f).output().unwrap();
    assert_eq!(o.status.code(), Some(2), "{}", stderr(&o));
    assert!(stderr(&o).contains("bad.yaml:"), "{}", stderr(&o));
    let o = bin()
        .arg("check")
        .arg(dir.path().join("missing.yaml"))
        .output()
        .unwrap();
    assert_eq!(o.status.code(), Some(2));
}

fn files(dir: &Path) -> Vec<PathBuf> {
    let mut out = Vec::new();
    for e in std::fs::read_dir(dir).unwrap() {
        let p = e.unwrap().path();
        if p.is_dir() {
            out.extend(files(&p));
        } else {
            out.push(p);
        }
    }
    out.sort();
    out
}

#[test]
fn run_writes_the_report_deterministically() {
    let dir = tempfile::tempdir().unwrap();
    let (a, b) = (dir.path().join("a"), dir.path().join("b"));
    for out in [&a, &b] {
        let o = bin()
            .arg("run")
            .arg(small())
            .arg("--out")
            .arg(out)
            .output()
            .unwrap();
        assert!(o.status.success(), "{}", stderr(&o));
    }
    // the layout
    for rel in [
        "index.html",
        "results.json",
        "figures/small/residual-45.svg",
        "figures/small/trend.svg",
        "figures/small/spectrum-45.svg",
        "data/small/trend.csv",
    ] {
        assert!(a.join(rel).is_file(), "{rel}");
    }
    // byte-identical results.json and figures across runs
    let fa: Vec<_> = files(&a)
        .into_iter()
        .filter(|p| !p.ends_with("index.html"))
        .collect();
    let fb: Vec<_> = files(&b)
        .into_iter()
        .filter(|p| !p.ends_with("index.html"))
        .collect();
    assert_eq!(fa.len(), fb.len());
    for (x, y) in fa.iter().zip(&fb) {
        assert_eq!(
            std::fs::read(x).unwrap(),
            std::fs::read(y).unwrap(),
            "{}",
            x.display()
        );
    }
    // results.json has the documented shape
    let json: serde_json::Value =
        serde_json::from_slice(&std::fs::read(a.join("results.json")).unwrap()).unwrap();
    let e = &json["experiments"][0];
    assert_eq!(e["id"], "small");
    let f = &e["figures"][0];
    for k in ["id", "paper_figure", "title", "x_label", "y_label"] {
        assert!(!f[k].is_null(), "figure.{k}");
    }
    assert_eq!(f["paper_figure"], "22f");
    assert_eq!(f["series"][0]["x"].as_array().unwrap().len(), 20_000);
    let t = &e["tables"]
        .as_array()
        .unwrap()
        .iter()
        .find(|t| t["id"] == "cases")
        .unwrap();
    assert_eq!(t["paper_table"], "2");
    assert!(t["columns"].is_array() && t["rows"].is_array());
    let c = &e["claims"][0];
    for k in ["id", "statement", "paper_value", "observed", "verdict"] {
        assert!(!c[k].is_null(), "claim.{k}");
    }
    // CSV: a header with units, then numbers
    let csv = std::fs::read_to_string(a.join("data/small/trend.csv")).unwrap();
    let header = csv.lines().next().unwrap();
    assert!(
        header.starts_with("CLP (%)") && header.contains("(%)"),
        "{header}"
    );
}

#[test]
fn the_page_escapes_text_from_yaml_and_names_paper_figures() {
    let dir = tempfile::tempdir().unwrap();
    let out = dir.path().join("r");
    let o = bin()
        .arg("run")
        .arg(small())
        .arg("--out")
        .arg(&out)
        .output()
        .unwrap();
    assert!(o.status.success(), "{}", stderr(&o));
    let html = std::fs::read_to_string(out.join("index.html")).unwrap();
    assert!(!html.contains("<script>alert"), "YAML text must be escaped");
    assert!(html.contains("&lt;script&gt;alert"));
    assert!(
        html.contains("&lt;b&gt;three&lt;&#x2f;b&gt;") || html.contains("&lt;b&gt;three&lt;/b&gt;")
    );
    assert!(html.contains("cf. paper Fig. 22f"));
    assert!(html.contains("cf. paper Table 2"));
    // one inline figure SVG each (its series sit in a nested <svg class="data">)
    assert_eq!(
        html.matches("<svg width=").count(),
        3,
        "one inline SVG per figure"
    );
    assert!(html.contains(&format!("gearcrack {}", env!("CARGO_PKG_VERSION"))));
    // the SVG files escape it too
    let svg = std::fs::read_to_string(out.join("figures/small/trend.svg")).unwrap();
    assert!(!svg.contains("<b>"));
}

#[test]
fn a_failed_run_leaves_the_previous_report_intact() {
    let dir = tempfile::tempdir().unwrap();
    let out = dir.path().join("report");
    let o = bin()
        .arg("run")
        .arg(small())
        .arg("--out")
        .arg(&out)
        .output()
        .unwrap();
    assert!(o.status.success(), "{}", stderr(&o));
    let before = std::fs::read(out.join("results.json")).unwrap();
    // an input error in the second file
    let bad = experiment_file(dir.path(), "bad.yaml", &GOOD.replace("case: 1", "case: 9"));
    let o = bin()
        .arg("run")
        .arg(small())
        .arg(&bad)
        .arg("--out")
        .arg(&out)
        .output()
        .unwrap();
    assert_eq!(o.status.code(), Some(2));
    assert_eq!(std::fs::read(out.join("results.json")).unwrap(), before);
    // a failure while writing (the output's parent is a file): exit code 1
    let blocker = dir.path().join("file");
    std::fs::write(&blocker, "x").unwrap();
    let o = bin()
        .arg("run")
        .arg(small())
        .arg("--out")
        .arg(blocker.join("report"))
        .output()
        .unwrap();
    assert_eq!(o.status.code(), Some(1), "{}", stderr(&o));
    assert!(stderr(&o).starts_with("error:"));
    // no temporary directories are left next to the report
    let names: Vec<String> = std::fs::read_dir(dir.path())
        .unwrap()
        .map(|e| e.unwrap().file_name().to_string_lossy().into_owned())
        .collect();
    assert!(
        names
            .iter()
            .all(|n| !n.contains(".tmp-") && !n.contains(".old-")),
        "{names:?}"
    );
}

#[test]
fn report_reads_a_directory_and_prints_timings() {
    let dir = tempfile::tempdir().unwrap();
    let exps = dir.path().join("exps");
    std::fs::create_dir_all(&exps).unwrap();
    experiment_file(&exps, "one.yaml", GOOD);
    let out = dir.path().join("out");
    let o = bin()
        .args(["report", "--jobs", "1", "--timings", "--experiments"])
        .arg(&exps)
        .arg("--out")
        .arg(&out)
        .output()
        .unwrap();
    assert!(o.status.success(), "{}", stderr(&o));
    assert!(stderr(&o).contains("stage timings"));
    // the summary counts the three verdicts of the scorecard apart
    let stdout = String::from_utf8_lossy(&o.stdout);
    assert!(
        stdout.contains("claims: 0 agree, 0 within noise, 0 differ"),
        "{stdout}"
    );
    assert!(out.join("figures/one/a.svg").is_file());
    // an empty directory is an input error
    let empty = dir.path().join("empty");
    std::fs::create_dir_all(&empty).unwrap();
    let o = bin()
        .args(["report", "--experiments"])
        .arg(&empty)
        .output()
        .unwrap();
    assert_eq!(o.status.code(), Some(2));
}

#[test]
fn the_example_in_the_docs_is_a_valid_experiment() {
    let doc = std::fs::read_to_string(root().join("docs/experiments.md")).unwrap();
    let blocks: Vec<&str> = doc.split("```yaml\n").skip(1).collect();
    assert!(!blocks.is_empty(), "a yaml example");
    // every example of the page
    for (i, block) in blocks.into_iter().enumerate() {
        let end = block.find("```").unwrap();
        let dir = tempfile::tempdir().unwrap();
        let f = experiment_file(dir.path(), &format!("example{i}.yaml"), &block[..end]);
        let o = bin().arg("check").arg(&f).output().unwrap();
        assert!(o.status.success(), "example {i}: {}", stderr(&o));
    }
}
