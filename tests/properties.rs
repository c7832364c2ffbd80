//! Property tests (proptest) of the invariants of issue 14:
//! (a) any experiment around the paper's pair that `check` accepts, `run` computes, and what
//!     `check` refuses `run` refuses (the in-process paths of the commands, `app::check` and
//!     `app::run`, on files in a temporary experiments folder);
//! (b) a pair whose contact ratio from the closed form lies in [1, 2) passes the contact search,
//!     and the searched contact ratio matches the closed form within the counting bound
//!     (docs/model.md §1.3, N10); the closed form is computed here, independently of `geometry`;
//! (c) escaping round-trips: CSV cells read back with the `csv` crate, SVG text with quick-xml,
//!     HTML text unescaped, and the terminal text of `gearcrack check`, give the original text,
//!     and no formula, element or control character gets through.

use gearcrack::app::{self, RunOptions};
use gearcrack::results::{ExperimentResult, Figure, FigureKind, Series, SeriesStyle, StudyResults};
use proptest::prelude::*;
use proptest::test_runner::RngSeed;

/// Every property runs on the same generated cases each time, so that a CI run is reproducible
/// (a new seed explores new cases: change it on purpose, never per run).
const FIXED_SEED: RngSeed = RngSeed::Fixed(0x6765_6172_6372_6163);
use std::path::Path;
use std::process::Command;

mod common;

/// A temporary experiments folder with the paper's base file.
fn experiments_dir() -> tempfile::TempDir {
    let dir = tempfile::tempdir().unwrap();
    common::with_base(dir.path());
    dir
}

// ---------------------------------------------------------------------------------------------
// (a) check accepts ⇔ run succeeds

/// An experiment around the paper's pair: teeth, module, shifts, pressure angle, torque, speed, one
/// crack (tooth, CLP); small sample counts so that one case runs in well under a second.
#[derive(Debug, Clone)]
struct Valid {
    pinion: u32,
    gear: u32,
    module_mm: f64,
    pressure_angle_deg: f64,
    shifts: (f64, f64),
    torque_nm: f64,
    shaft_hz: u32,
    tooth: u32,
    clp: f64,
    oblique: bool,
}

fn valid() -> impl Strategy<Value = Valid> {
    (
        (18u32..=40, 18u32..=60),
        (1.5f64..3.5, 17.0f64..25.0),
        (-0.2f64..0.5, -0.2f64..0.5),
        (10.0f64..200.0, 30u32..=80),
        (1u32..=18, 0.0f64..60.0, any::<bool>()),
    )
        .prop_map(
            |((pinion, gear), (m, a), shifts, (t, f), (tooth, clp, oblique))| Valid {
                pinion,
                gear,
                module_mm: (m * 100.0).round() / 100.0,
                pressure_angle_deg: (a * 10.0).round() / 10.0,
                shifts: (
                    (shifts.0 * 100.0).round() / 100.0,
                    (shifts.1 * 100.0).round() / 100.0,
                ),
                torque_nm: t.round(),
                shaft_hz: f,
                tooth,
                clp: clp.round(),
                oblique,
            },
        )
}

impl Valid {
    fn yaml(&self) -> String {
        let load = self.torque_nm * f64::from(self.gear) / f64::from(self.pinion);
        // the paper's 10 000 samples per revolution (the sample rate must resolve the mesh's
        // highest natural frequency), two revolutions: 2·10⁴ RK4 steps per case
        let rate = 10_000 * self.shaft_hz;
        format!(
            "title: a generated pair {p}/{g}
base: base/paper.yaml
gear_pair:
  module_mm: {m}
  pressure_angle_deg: {a}
  pinion: {{teeth: {p}, profile_shift_coefficient: {x1}}}
  gear: {{teeth: {g}, profile_shift_coefficient: {x2}}}
operating: {{input_torque_nm: {t}, load_torque_nm: {load}, shaft_frequency_hz: {f}}}
simulation: {{sample_rate_hz: {rate}, revolutions: 2, kept_revolutions: 1, stiffness_grid_points: 101}}
model: {{crack_model: {cm}}}
sweeps:
  - id: crack
    single_crack: {{tooth: {tooth}, clp_percent: [0, {clp}]}}
outputs:
  - {{kind: tooth_drawing, id: drawing, clp_percent: [0, {clp}]}}
  - {{kind: mesh_stiffness, id: kt, sweep: crack, cases: [0, 1]}}
  - {{kind: time_signal, id: signal, sweep: crack, case: 1, signal: residual}}
  - {{kind: indicator_trend, id: trend, sweep: crack, signal: residual, quantity: percent_change}}
claims:
  - {{kind: monotonic, id: rms-rises, statement: RMS rises, sweep: crack, metrics: [rms], direction: increasing}}
",
            p = self.pinion,
            g = self.gear,
            m = self.module_mm,
            a = self.pressure_angle_deg,
            x1 = self.shifts.0,
            x2 = self.shifts.1,
            t = self.torque_nm,
            f = self.shaft_hz,
            cm = if self.oblique { "oblique" } else { "parallel" },
            tooth = self.tooth,
            clp = self.clp,
        )
    }
}

/// The number of experiments `check` accepted, over all cases of the property (the property must
/// not hold vacuously).
static ACCEPTED: std::sync::atomic::AtomicUsize = std::sync::atomic::AtomicUsize::new(0);

proptest! {
    #![proptest_config(ProptestConfig { cases: 48, failure_persistence: None, rng_seed: FIXED_SEED, ..ProptestConfig::default() })]

    #[test]
    fn check_accepts_what_run_computes(v in valid()) {
        let dir = experiments_dir();
        let file = dir.path().join("generated.yaml");
        std::fs::write(&file, v.yaml()).unwrap();
        let files = [file];
        let checked = app::check(&files);
        let opts = RunOptions { out: dir.path().join("out"), jobs: Some(1), force_jobs: false, timings: false, shard: None, cache: None, stiffness_method: None };
        let ran = app::run(&files, &opts);
        match (&checked, &ran) {
            (Ok(_), Ok(s)) => {
                prop_assert_eq!(s.experiments, 1);
                prop_assert!(dir.path().join("out/index.html").is_file());
                ACCEPTED.fetch_add(1, std::sync::atomic::Ordering::Relaxed);
            }
            (Err(c), Err(r)) => {
                // the same refusal, an input error (exit 2) naming the file
                prop_assert_eq!(c.exit_code(), 2);
                prop_assert_eq!(c.to_string(), r.to_string());
                prop_assert!(c.to_string().contains("generated.yaml"));
            }
            (Ok(_), Err(r)) => prop_assert!(false, "check accepts, run fails: {r}\n{}", v.yaml()),
            (Err(c), Ok(_)) => prop_assert!(false, "check refuses, run succeeds: {c}\n{}", v.yaml()),
        }
    }
}

#[test]
fn most_generated_experiments_are_valid() {
    // runs the property itself once more with its own count, so that the count does not depend
    // on test order: at least half of the generated experiments around the paper's pair are valid
    let mut runner = proptest::test_runner::TestRunner::new(ProptestConfig {
        cases: 8,
        failure_persistence: None,
        rng_seed: FIXED_SEED,
        ..ProptestConfig::default()
    });
    let accepted = std::cell::Cell::new(0);
    runner
        .run(&valid(), |v| {
            let dir = experiments_dir();
            let file = dir.path().join("generated.yaml");
            std::fs::write(&file, v.yaml()).unwrap();
            match app::check(&[file]) {
                Ok(_) => accepted.set(accepted.get() + 1),
                Err(e) => eprintln!("refused: {e}"),
            }
            Ok(())
        })
        .unwrap();
    assert!(accepted.get() >= 4, "{} of 8 accepted", accepted.get());
}

// ---------------------------------------------------------------------------------------------
// (b) the contact search agrees with the closed form

fn inv(a: f64) -> f64 {
    a.tan() - a
}

/// The angle whose involute function is `v` (bisection on (0, π/2)).
fn inv_inverse(v: f64) -> f64 {
    let (mut lo, mut hi) = (1e-9, std::f64::consts::FRAC_PI_2 - 1e-9);
    for _ in 0..200 {
        let mid = 0.5 * (lo + hi);
        if inv(mid) < v {
            lo = mid;
        } else {
            hi = mid;
        }
    }
    0.5 * (lo + hi)
}

/// The textbook contact ratio of a shifted spur pair without backlash, with the tip shortening
/// that keeps the clearance (docs/model.md §0.2, §1.3):
/// ε = [√(r_a1² − r_b1²) + √(r_a2² − r_b2²) − a_w sin α_w] / (π m cos α0).
fn closed_form(z1: u32, z2: u32, m: f64, alpha: f64, ha: f64, x1: f64, x2: f64) -> f64 {
    let (z1f, z2f) = (f64::from(z1), f64::from(z2));
    let alpha_w = if x1 + x2 == 0.0 {
        alpha
    } else {
        inv_inverse(inv(alpha) + 2.0 * alpha.tan() * (x1 + x2) / (z1f + z2f))
    };
    let a = m * (z1f + z2f) / 2.0;
    let a_w = a * alpha.cos() / alpha_w.cos();
    let k = (x1 + x2 - (a_w - a) / m).max(0.0);
    let tip = |z: f64, x: f64| m * z / 2.0 + (ha + x - k) * m;
    let base = |z: f64| m * z / 2.0 * alpha.cos();
    let along = |z: f64, x: f64| (tip(z, x).powi(2) - base(z).powi(2)).sqrt();
    (along(z1f, x1) + along(z2f, x2) - a_w * alpha_w.sin())
        / (std::f64::consts::PI * m * alpha.cos())
}

proptest! {
    #![proptest_config(ProptestConfig { cases: 96, failure_persistence: None, rng_seed: FIXED_SEED, ..ProptestConfig::default() })]

    #[test]
    fn contact_ratio_in_range_passes_the_search_and_matches_the_closed_form(
        z1 in 14u32..=80,
        z2 in 14u32..=150,
        m in 1.0f64..5.0,
        alpha_deg in 14.0f64..30.0,
        ha in 0.8f64..1.3,
        x1 in -0.3f64..0.6,
        x2 in -0.3f64..0.6,
    ) {
        let mut pair = gearcrack::experiment::paper().pair;
        pair.module = m * 1e-3;
        pair.pressure_angle = alpha_deg.to_radians();
        pair.addendum_coefficient = ha;
        pair.pinion.teeth = z1;
        pair.gear.teeth = z2;
        pair.pinion.profile_shift = x1;
        pair.gear.profile_shift = x2;
        // the fillet and the rack tip scale with the module
        pair.pinion.fillet_radius = 0.2 * pair.module;
        pair.gear.fillet_radius = 0.2 * pair.module;
        pair.root_fillet = gearcrack::params::RootFillet::RackGenerated;
        let eps = closed_form(z1, z2, pair.module, pair.pressure_angle, ha, x1, x2);
        match gearcrack::contact::mesh_for(&pair) {
            Ok(mesh) => {
                // the code refuses a contact ratio outside [1, 2): what it accepts lies inside,
                // and its closed form is this one (without undercut, which shortens the contact)
                let undercut = mesh.pinion.undercut || mesh.gear.undercut;
                if !undercut {
                    prop_assert!((1.0..2.0).contains(&eps), "accepted with ε = {eps}");
                    let code_formula = gearcrack::contact::contact_ratio_formula(&mesh);
                    prop_assert!((code_formula - eps).abs() < 1e-9 * eps, "{code_formula} vs {eps}");
                }
                let formula = gearcrack::contact::contact_ratio_formula(&mesh);
                let steps = gearcrack::contact::study_steps(z1, mesh.contact_ratio());
                let case = gearcrack::contact::contact_ratio_case(&pair, steps);
                prop_assert!(case.is_ok(), "contact search refused: {:?}", case.err());
                let case = case.unwrap();
                prop_assert!(
                    case.relative_error <= case.error_bound + 1e-9,
                    "searched {} vs closed form {formula}: error {} above the bound {}",
                    case.code, case.relative_error, case.error_bound
                );
            }
            Err(e) => {
                // a pair in range may be refused for another reason, never for its contact ratio
                let msg = e.to_string();
                // (an undercut flank, Z < 2 (h_a* − x) / sin² α0, shortens the contact)
                let undercut = |z: u32, x: f64| f64::from(z) < 2.0 * (ha - x) / pair.pressure_angle.sin().powi(2);
                if (1.0..2.0).contains(&eps) && !undercut(z1, x1) && !undercut(z2, x2) && !msg.contains("interference") {
                    prop_assert!(!msg.contains("contact ratio"), "ε = {eps} in [1, 2) refused: {msg}");
                }
            }
        }
    }
}

// ---------------------------------------------------------------------------------------------
// (c) escaping round-trips

/// Text with the characters that matter to each format, and any printable text.
fn hostile_text() -> impl Strategy<Value = String> {
    prop_oneof![
        "\\PC{0,24}",
        "[=+@\\-\t\r\n,;\"'<>&/\\\\ a-z0-9.]{0,16}",
        "[=+\\-@][a-zA-Z0-9(),\"!|' ]{0,12}",
        "[<>&\"'a-z\u{1b}\u{7}\u{0}\u{85}\u{9b}\\[\\]0-9;m ]{0,16}",
    ]
}

fn chart(title: &str, x_label: &str, names: &[String]) -> Figure {
    Figure {
        id: "f".into(),
        paper_figure: None,
        kind: FigureKind::Chart,
        title: title.into(),
        x_label: x_label.into(),
        y_label: "y (µm)".into(),
        x_range: None,
        y_range: None,
        highlight: None,
        series: names
            .iter()
            .map(|n| Series {
                name: n.clone(),
                style: SeriesStyle::LineMarkers,
                x: vec![0.0, 1.0, 2.0],
                y: vec![1.0, 3.0, 2.0],
            })
            .collect(),
        annotations: Vec::new(),
        notes: Vec::new(),
    }
}

/// What a spreadsheet would take for a formula: a cell starting with `=`, `+`, `-`, `@`, a tab or
/// a carriage return that is not a number.
fn is_formula(cell: &str) -> bool {
    cell.starts_with(['=', '+', '-', '@', '\t', '\r'])
        && !cell.trim().parse::<f64>().is_ok_and(f64::is_finite)
}

/// A cell as the CSV writer guards it: the text itself, or `'` and the text if it would be a formula.
fn unguard<'a>(cell: &'a str, original: &str) -> &'a str {
    if is_formula(original) {
        cell.strip_prefix('\'').unwrap_or(cell)
    } else {
        cell
    }
}

/// The text between the markers, every time it occurs.
fn between<'a>(s: &'a str, open: &str, close: &str) -> Vec<&'a str> {
    s.match_indices(open)
        .filter_map(|(i, _)| {
            let rest = &s[i + open.len()..];
            rest.find(close).map(|j| &rest[..j])
        })
        .collect()
}

proptest! {
    #![proptest_config(ProptestConfig { cases: 256, failure_persistence: None, rng_seed: FIXED_SEED, ..ProptestConfig::default() })]

    #[test]
    fn csv_cells_read_back_as_the_text_and_never_as_a_formula(
        x_label in hostile_text(),
        a in hostile_text(),
        b in hostile_text(),
    ) {
        let names = vec![a.clone(), b.clone()];
        // wide layout (shared x): header cells are "name: y label"
        let fig = chart("t", &x_label, &names);
        let text = gearcrack::report::csv::figure_csv(&fig);
        let mut rd = csv::ReaderBuilder::new().has_headers(false).from_reader(text.as_bytes());
        let rows: Vec<csv::StringRecord> = rd.records().collect::<Result<_, _>>().unwrap();
        prop_assert_eq!(rows.len(), 4);
        let header = &rows[0];
        prop_assert_eq!(header.len(), 3);
        prop_assert_eq!(unguard(&header[0], &x_label), x_label.as_str());
        for (cell, name) in header.iter().skip(1).zip(&names) {
            let original = format!("{name}: y (µm)");
            prop_assert_eq!(unguard(cell, &original), original.as_str());
        }
        for row in &rows {
            for cell in row.iter() {
                prop_assert!(!is_formula(cell), "formula cell {cell:?}");
            }
        }
        // long layout (series of their own x): the series name is a cell of every row
        let mut fig = chart("t", &x_label, &names);
        fig.series[1].x = vec![0.5, 1.5, 2.5];
        let text = gearcrack::report::csv::figure_csv(&fig);
        let mut rd = csv::ReaderBuilder::new().has_headers(false).from_reader(text.as_bytes());
        let rows: Vec<csv::StringRecord> = rd.records().collect::<Result<_, _>>().unwrap();
        prop_assert_eq!(rows.len(), 7);
        for (i, row) in rows.iter().enumerate().skip(1) {
            prop_assert_eq!(row.len(), 3);
            let name = &names[(i - 1) / 3];
            prop_assert_eq!(unguard(&row[0], name), name.as_str());
            prop_assert!(!is_formula(&row[0]));
        }
    }

    #[test]
    fn svg_text_reads_back_as_the_text_and_adds_no_element(
        // " — " starts a figure's subtitle
        title in hostile_text().prop_map(|t| t.replace('—', "-")),
        name in hostile_text(),
    ) {
        // XML 1.0 has no representation of most control characters: the text must read back
        // with them left out or as they are, and never open an element
        let fig = chart(&format!("\u{e000}{title}\u{e001}"), "x", &[format!("\u{e000}{name}\u{e001}")]);
        let svg = gearcrack::report::plot::render(&fig).unwrap();
        let mut reader = quick_xml::Reader::from_str(&svg);
        let mut texts = String::new();
        let mut elements = std::collections::BTreeSet::new();
        loop {
            match reader.read_event() {
                Ok(quick_xml::events::Event::Eof) => break,
                Ok(quick_xml::events::Event::Start(e) | quick_xml::events::Event::Empty(e)) => {
                    elements.insert(e.name().as_ref().to_string());
                }
                Ok(quick_xml::events::Event::Text(t)) => texts.push_str(&t.xml10_content()),
                Ok(quick_xml::events::Event::GeneralRef(r)) => {
                    let name = r.xml10_content();
                    let c = match name.as_ref() {
                        "lt" => "<".to_string(),
                        "gt" => ">".into(),
                        "amp" => "&".into(),
                        "quot" => "\"".into(),
                        "apos" => "'".into(),
                        _ => match r.resolve_char_ref() {
                            Ok(Some(c)) => c.to_string(),
                            _ => return Err(TestCaseError::fail(format!("unknown reference &{name};"))),
                        },
                    };
                    texts.push_str(&c);
                }
                Ok(_) => {}
                Err(e) => return Err(TestCaseError::fail(format!("the SVG does not parse: {e}"))),
            }
        }
        let allowed = ["svg", "g", "rect", "line", "polyline", "path", "text", "circle", "defs", "clipPath", "title", "desc", "polygon", "tspan", "style"];
        for e in &elements {
            prop_assert!(allowed.contains(&e.as_str()), "element <{e}> in the SVG");
        }
        // a figure lays its text out (trimmed, white space and control characters not drawn;
        // titles of at most 24 characters are never shortened): what is drawn is the text
        let drawn = |t: &str| -> String { t.chars().filter(|c| !c.is_whitespace() && !c.is_control()).collect() };
        let found: Vec<String> = between(&texts, "\u{e000}", "\u{e001}").into_iter().map(drawn).collect();
        // (a legend entry of a blank name is left out, and so is the only entry when each of its
        // words is in the title already: the title says it)
        let marked = |t: &str| format!("\u{e000}{t}\u{e001}").to_lowercase();
        let said_by_title = marked(&name)
            .split_whitespace()
            .all(|w| marked(&title).contains(w));
        for (original, may_be_left_out) in [(&title, false), (&name, said_by_title)] {
            prop_assert!(
                drawn(original).is_empty() || may_be_left_out || found.contains(&drawn(original)),
                "{original:?} not in the SVG text {found:?}: {svg}"
            );
        }
    }

    #[test]
    fn html_text_unescapes_to_the_text_and_adds_no_markup(title in hostile_text(), description in hostile_text().prop_map(|d| d.replace('\n', " "))) {
        let results = StudyResults {
            stiffness_methods: None,
            experiments: vec![ExperimentResult {
                id: "e".into(),
                title: format!("\u{e000}{title}\u{e001}"),
                description: format!("\u{e000}{description}\u{e001}"),
                source: "experiments/e.yaml".into(),
                parameters: Vec::new(),
                assumptions: Vec::new(),
                flags: Vec::new(),
                figures: Vec::new(),
                tables: Vec::new(),
                claims: Vec::new(),
            }],
        };
        let meta = gearcrack::report::RunMeta { version: "0".into(), commit: None, run_seconds: 0.0 };
        let html = gearcrack::report::html::render(&results, &[Vec::new()], &meta).unwrap();
        // the page prints a description as paragraphs with their white space collapsed
        let printed = format!("\u{e000}{description}\u{e001}").split_whitespace().collect::<Vec<_>>().join(" ");
        let printed = between(&printed, "\u{e000}", "\u{e001}")[0].to_string();
        // the title appears in the navigation and as the heading, the description once
        let found = between(&html, "\u{e000}", "\u{e001}");
        prop_assert!(found.len() >= 2);
        let (mut titles, mut descriptions) = (0, 0);
        for escaped in &found {
            prop_assert!(!escaped.contains(['<', '>', '"']), "raw markup in {escaped:?}");
            let text = quick_xml::escape::unescape(escaped).unwrap();
            titles += usize::from(text == title.as_str());
            descriptions += usize::from(text == printed.as_str());
            prop_assert!(text == title.as_str() || text == printed.as_str(), "{text:?} is neither {title:?} nor {printed:?}");
        }
        prop_assert!(titles >= 1 && descriptions >= 1);
    }
}

/// The inverse of the terminal escaping of `gearcrack` (`\u{1b}` → ESC, `\\` → `\`).
fn unescape_terminal(s: &str) -> String {
    let mut out = String::new();
    let mut rest = s;
    while let Some(i) = rest.find('\\') {
        out.push_str(&rest[..i]);
        let tail = &rest[i + 1..];
        if let Some(t) = tail.strip_prefix('\\') {
            out.push('\\');
            rest = t;
        } else if let Some(t) = tail.strip_prefix("u{") {
            let end = t.find('}').expect("a closed escape");
            let c = u32::from_str_radix(&t[..end], 16)
                .ok()
                .and_then(char::from_u32)
                .expect("a code point");
            out.push(c);
            rest = &t[end + 1..];
        } else {
            out.push('\\');
            rest = tail;
        }
    }
    out.push_str(rest);
    out
}

proptest! {
    // each case runs the binary once
    #![proptest_config(ProptestConfig { cases: 16, failure_persistence: None, rng_seed: FIXED_SEED, ..ProptestConfig::default() })]

    #[test]
    fn check_prints_the_title_without_control_characters(title in hostile_text().prop_filter("a title", |t| !t.trim().is_empty())) {
        let dir = experiments_dir();
        let file = dir.path().join("t.yaml");
        let quoted = serde_yaml::to_string(&title).unwrap();
        std::fs::write(
            &file,
            format!("title: {}base: base/paper.yaml\noutputs:\n  - {{kind: tooth_drawing, id: d}}\n", quoted),
        ).unwrap();
        let o = Command::new(env!("CARGO_BIN_EXE_gearcrack")).arg("check").arg(&file).output().unwrap();
        let stdout = String::from_utf8(o.stdout).unwrap();
        prop_assert!(o.status.success(), "{stdout} {}", String::from_utf8_lossy(&o.stderr));
        prop_assert!(!stdout.chars().any(|c| c.is_control() && c != '\n'), "control character in {stdout:?}");
        let printed = stdout
            .strip_prefix(&format!("ok: {} — ", printable_path(&file)))
            .and_then(|l| l.strip_suffix(" (0 sweeps, 1 outputs, 0 claims)\n"));
        prop_assert!(printed.is_some(), "{stdout}");
        // the title as YAML gives it back (a line break in it may be folded)
        let loaded = app::check(std::slice::from_ref(&file)).unwrap().remove(0).0.title;
        prop_assert_eq!(unescape_terminal(printed.unwrap()), loaded);
    }
}

fn printable_path(p: &Path) -> String {
    p.display().to_string().replace('\\', "\\\\")
}
