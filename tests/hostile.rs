//! Hostile and careless input through the binary (issue 14): every case ends within a deadline
//! with the expected exit code and a message naming the file, field or option, never a panic or
//! an abort, and never quoting a file that is not YAML.

use std::path::Path;
use std::process::{Command, Stdio};
use std::time::{Duration, Instant};

mod common;

/// Runs gearcrack with a deadline; returns (exit code, stdout, stderr).
fn gearcrack(args: &[&std::ffi::OsStr], cwd: &Path) -> (Option<i32>, String, String) {
    let mut child = Command::new(env!("CARGO_BIN_EXE_gearcrack"))
        .args(args)
        .current_dir(cwd)
        .stdin(Stdio::null())
        .stdout(Stdio::piped())
        .stderr(Stdio::piped())
        .spawn()
        .unwrap();
    let start = Instant::now();
    loop {
        if child.try_wait().unwrap().is_some() {
            break;
        }
        if start.elapsed() > Duration::from_secs(60) {
            child.kill().unwrap();
            let o = child.wait_with_output().unwrap();
            panic!(
                "gearcrack {args:?} ran over 60 s: {}",
                String::from_utf8_lossy(&o.stderr)
            );
        }
        std::thread::sleep(Duration::from_millis(20));
    }
    let o = child.wait_with_output().unwrap();
    (
        o.status.code(),
        String::from_utf8_lossy(&o.stdout).into_owned(),
        String::from_utf8_lossy(&o.stderr).into_owned(),
    )
}

/// A directory with `base/paper.yaml` and the experiment `exp.yaml` (raw bytes).
fn setup(body: &[u8]) -> tempfile::TempDir {
    let dir = tempfile::tempdir().unwrap();
    common::with_base(dir.path());
    std::fs::write(dir.path().join("exp.yaml"), body).unwrap();
    dir
}

const HEAD: &str = "title: t\nbase: base/paper.yaml\n";
const SWEEP: &str = "sweeps:\n  - id: clp\n    single_crack: {clp_percent: [0, 45]}\n";
const OUT: &str =
    "outputs:\n  - {kind: time_signal, id: a, sweep: clp, case: 1, signal: residual}\n";

fn good() -> String {
    format!("{HEAD}{SWEEP}{OUT}")
}

/// `check exp.yaml` → (exit code, stderr).
fn check(body: &str) -> (Option<i32>, String) {
    let dir = setup(body.as_bytes());
    let (code, _, err) = gearcrack(&["check".as_ref(), "exp.yaml".as_ref()], dir.path());
    (code, err)
}

fn assert_refused(name: &str, body: &str, fragments: &[&str]) {
    let (code, err) = check(body);
    assert_eq!(code, Some(2), "{name}: {err}");
    assert!(err.starts_with("error: "), "{name}: {err}");
    for f in fragments {
        assert!(err.contains(f), "{name}: `{f}` not in: {err}");
    }
    assert!(!err.contains("panicked"), "{name}: {err}");
}

#[test]
fn malformed_files_get_one_clear_sentence() {
    let g = good();
    let cases: Vec<(&str, String, Vec<&str>)> = vec![
        ("empty", String::new(), vec!["exp.yaml", "empty"]),
        ("comments only", "# nothing\n\n".into(), vec!["empty"]),
        (
            "two documents",
            format!("{g}---\n{g}"),
            vec!["exp.yaml:8", "document", "hint"],
        ),
        (
            "tab indentation",
            format!("{HEAD}sweeps:\n\t- id: clp\n"),
            vec!["exp.yaml:4", "tab", "spaces"],
        ),
        (
            "duplicate title",
            format!("title: a\n{g}"),
            vec!["exp.yaml:2", "title", "hint"],
        ),
        (
            "flow nesting 10^5 deep",
            format!(
                "{g}description: {}x{}\n",
                "[".repeat(100_000),
                "]".repeat(100_000)
            ),
            vec!["exp.yaml:8", "nests deeper", "hint"],
        ),
        (
            "alias amplification",
            format!(
                "{g}x-a: &a \"{}\"\nx-b: [{}]\n",
                "x".repeat(100_000),
                vec!["*a"; 100].join(", ")
            ),
            vec!["exp.yaml", "aliases", "hint"],
        ),
    ];
    for (name, body, fragments) in cases {
        assert_refused(name, &body, &fragments);
    }
}

#[test]
fn files_that_are_not_experiment_files_are_refused_without_quoting_them() {
    let dir = setup(good().as_bytes());
    let p = dir.path();
    std::fs::write(
        p.join("bom.yaml"),
        [b"\xEF\xBB\xBF".as_slice(), good().as_bytes()].concat(),
    )
    .unwrap();
    let (code, _, err) = gearcrack(&["check".as_ref(), "bom.yaml".as_ref()], p);
    assert_eq!(code, Some(0), "a byte-order mark is accepted: {err}");
    std::fs::write(p.join("latin1.yaml"), b"title: caf\xE9\n").unwrap();
    std::fs::write(p.join("big.yaml"), vec![b'#'; 2 << 20]).unwrap();
    std::fs::create_dir(p.join("dir.yaml")).unwrap();
    #[cfg(unix)]
    assert!(
        Command::new("mkfifo")
            .arg(p.join("fifo.yaml"))
            .status()
            .unwrap()
            .success()
    );
    for (file, fragments) in [
        ("missing.yaml", &["missing.yaml", "does not exist"][..]),
        ("dir.yaml", &["dir.yaml", "directory", "hint"]),
        ("latin1.yaml", &["latin1.yaml:1:11", "UTF-8", "hint"]),
        ("big.yaml", &["big.yaml", "bytes", "hint"]),
        ("/dev/zero", &["/dev/zero", "regular file"]),
        #[cfg(unix)]
        ("fifo.yaml", &["fifo.yaml", "regular file"]),
    ] {
        let (code, _, err) = gearcrack(&["check".as_ref(), file.as_ref()], p);
        assert_eq!(code, Some(2), "{file}: {err}");
        for f in fragments {
            assert!(err.contains(f), "{file}: `{f}` not in: {err}");
        }
    }
    // base files: relative, YAML, regular, never quoted
    std::fs::write(p.join("secret.txt"), "root:x:0:0:root:/root:/bin/bash\n").unwrap();
    std::fs::write(p.join("secret.yaml"), "root:x:0:0:root:/root:/bin/bash\n").unwrap();
    for (base, fragments) in [
        ("/etc/passwd", &["base", "relative"][..]),
        ("../../../../../../etc/passwd", &["base", ".yaml"]),
        ("secret.txt", &["base", ".yaml"]),
        ("secret.yaml", &["secret.yaml", "mapping"]),
        ("dir.yaml", &["base", "directory"]),
        ("exp.yaml", &["base", "itself"]),
        ("missing.yaml", &["base", "does not exist"]),
    ] {
        let body = good().replace("base/paper.yaml", base);
        std::fs::write(p.join("exp.yaml"), body).unwrap();
        let (code, _, err) = gearcrack(&["check".as_ref(), "exp.yaml".as_ref()], p);
        assert_eq!(code, Some(2), "base {base}: {err}");
        assert!(!err.contains("root:x"), "base {base} quoted: {err}");
        for f in fragments {
            assert!(err.contains(f), "base {base}: `{f}` not in: {err}");
        }
    }
}

#[test]
fn counts_and_numbers_from_the_file_never_overflow() {
    let scen = |s: &str| {
        format!("{HEAD}sweeps:\n  - id: s\n    scenario: {s}\n{OUT}")
            .replace("sweep: clp", "sweep: s")
    };
    let cases: Vec<(&str, String, Vec<&str>)> = vec![
        (
            "scenario 1 max_cracked_teeth 2^31+1",
            scen("{number: 1, max_cracked_teeth: 2147483649}"),
            vec!["exp.yaml:5", "max_cracked_teeth"],
        ),
        (
            "scenario 2 max_cracked_teeth u32::MAX",
            scen("{number: 2, max_cracked_teeth: 4294967295}"),
            vec!["max_cracked_teeth"],
        ),
        (
            "scenario 3 cases 2^31+1",
            scen("{number: 3, cases: 2147483649}"),
            vec!["exp.yaml:5", "cases"],
        ),
        (
            "scenario 4 cases u32::MAX",
            scen("{number: 4, cases: 4294967295}"),
            vec!["cases"],
        ),
        (
            "denormal module",
            format!("{HEAD}gear_pair: {{module_mm: 4.9e-324}}\n{SWEEP}{OUT}"),
            vec!["exp.yaml:3", "module_mm"],
        ),
        (
            "tiny Young's modulus",
            format!("{HEAD}gear_pair: {{youngs_modulus_pa: 1e-308}}\n{SWEEP}{OUT}"),
            vec!["exp.yaml:3", "youngs_modulus_pa"],
        ),
        (
            "fit degree 6000",
            format!(
                "{HEAD}{SWEEP}{OUT}  - {{kind: spectral_peak_trend, id: p, sweeps: [clp], signal: residual, quantity: value, fit_degree: 6000}}\n"
            ),
            vec!["exp.yaml:8", "fit_degree"],
        ),
        (
            "a NaN inside an output",
            format!(
                "{HEAD}{SWEEP}outputs:\n  - kind: contact_points\n    id: c\n    angle_steps: .nan\n"
            ),
            vec!["exp.yaml:9", "angle_steps"],
        ),
        (
            "an output id too long for a file name",
            format!(
                "{HEAD}{SWEEP}{}",
                OUT.replace("id: a", &format!("id: {}", "a".repeat(300)))
            ),
            vec!["exp.yaml:7", "id"],
        ),
        (
            "huge contact-ratio lists",
            format!(
                "{HEAD}outputs:\n  - {{kind: contact_ratio_study, id: c, pinion_teeth: [{}], gear_ratios: [1, 2]}}\n",
                vec!["20"; 5000].join(", ")
            ),
            vec!["exp.yaml:4", "pinion_teeth"],
        ),
        (
            "a contact-ratio study of the largest pinions at the largest margin",
            format!(
                "{HEAD}outputs:\n  - {{kind: contact_ratio_study, id: c, pinion_teeth: [1000, 1000], gear_ratios: [1, 50], step_margin: 100}}\n"
            ),
            vec!["exp.yaml:4", "pinion_teeth", "2e7"],
        ),
        (
            "a figure of 20 000 series",
            format!(
                "{HEAD}{SWEEP}outputs:\n  - {{kind: mesh_stiffness, id: k, sweep: clp, cases: [{}]}}\n",
                vec!["1"; 20_000].join(", ")
            ),
            vec!["exp.yaml:7", "outputs[0].cases", "100"],
        ),
        (
            // the signals of every case drawn (a condition trend): the held signals are bounded
            // (the other cases are streamed, docs/experiments.md "Limits")
            "600 drawn cases at 100 revolutions, the highest sample rate",
            format!(
                "{HEAD}simulation: {{sample_rate_hz: 1000000, revolutions: 100, kept_revolutions: 20}}\nsweeps:\n  - id: clp\n    cases:\n      - {{label: h}}\n{}outputs:\n  - {{kind: condition_trend, id: c, sweeps: [clp], quantity: value}}\n",
                (1..600)
                    .map(|i| format!(
                        "      - {{cracks: [{{tooth: {}, clp_percent: {}}}]}}\n",
                        1 + i % 25,
                        1 + i / 25
                    ))
                    .collect::<String>()
            ),
            vec!["exp.yaml", "outputs", "samples"],
        ),
        (
            "20000 healthy cases",
            format!(
                "{HEAD}sweeps:\n  - id: clp\n    single_crack: {{clp_percent: [{}]}}\n{OUT}",
                vec!["0"; 20_000].join(", ")
            ),
            vec!["exp.yaml:5", "clp_percent"],
        ),
    ];
    for (name, body, fragments) in cases {
        assert_refused(name, &body, &fragments);
    }
}

#[test]
fn check_and_run_agree() {
    let cases: Vec<(&str, String)> = vec![
        (
            "x of ±1e308 in a trend",
            format!(
                "{HEAD}sweeps:\n  - id: c\n    cases:\n      - {{label: h, x: -1e308, cracks: []}}\n      - {{label: a, x: 1e308, cracks: [{{tooth: 1, clp_percent: 30}}]}}\n\
                 outputs:\n  - {{kind: indicator_trend, id: t, sweep: c, signal: residual, quantity: value}}\n\
                 claims:\n  - {{kind: fit, id: f, statement: s, sweep: c, metric: ku, quantity: value, degree: 1, min_r2: 0.5}}\n"
            ),
        ),
        (
            "natural frequencies without sweeps",
            format!("{HEAD}outputs:\n  - {{kind: natural_frequencies, id: nf}}\n"),
        ),
        (
            "no noise",
            format!("{HEAD}simulation: {{snr_db: .inf}}\n{SWEEP}{OUT}"),
        ),
    ];
    for (name, body) in cases {
        let dir = setup(body.as_bytes());
        let (check_code, _, check_err) =
            gearcrack(&["check".as_ref(), "exp.yaml".as_ref()], dir.path());
        let (run_code, _, run_err) = gearcrack(
            &[
                "run".as_ref(),
                "exp.yaml".as_ref(),
                "--out".as_ref(),
                "out".as_ref(),
            ],
            dir.path(),
        );
        assert!(
            check_code == Some(0) || check_code == Some(2),
            "{name}: {check_err}"
        );
        assert_eq!(
            check_code, run_code,
            "{name}: check said {check_err:?}, run said {run_err:?}"
        );
    }
    // `snr_db: .inf` means no noise, as documented
    let dir = setup(format!("{HEAD}simulation: {{snr_db: .inf}}\n{SWEEP}{OUT}").as_bytes());
    let (code, _, err) = gearcrack(
        &[
            "run".as_ref(),
            "exp.yaml".as_ref(),
            "--out".as_ref(),
            "out".as_ref(),
        ],
        dir.path(),
    );
    assert_eq!(code, Some(0), "{err}");
}
