//! Parameter grids end to end: the cases a grid expands to, with their own operating
//! parameters, and the physics responding to them (the mesh frequency follows the shaft speed).

mod common;

use gearcrack::experiment;
use gearcrack::results::Figure;
use gearcrack::study;
use std::path::Path;

/// Loads `body` (as `grid.yaml`, beside the paper's base file) through the study.
fn load(dir: &Path, body: &str) -> experiment::Experiment {
    common::load(dir, "grid.yaml", body).unwrap()
}

const GRID: &str = "title: grid
base: base/paper.yaml
simulation: {snr_db: .inf}
sweeps:
  - id: g
    grid:
      - {parameter: operating.shaft_frequency_hz, values: [20, 40]}
      - {parameter: crack.clp_percent, values: [0, 15, 30]}
outputs:
  - {kind: spectrum, id: slow-mesh, sweep: g, case: 0, signal: original, band_khz: [0.4, 0.6]}
  - {kind: spectrum, id: fast-near-slow-mesh, sweep: g, case: 3, signal: original, band_khz: [0.4, 0.6]}
  - {kind: spectrum, id: fast-mesh, sweep: g, case: 3, signal: original, band_khz: [0.8, 1.2]}
  - {kind: indicator_map, id: map, sweep: g, signal: original, indicator: rms, x: crack.clp_percent, y: operating.shaft_frequency_hz, table: long}
";

#[test]
fn a_two_by_three_grid_gives_six_cases_with_their_own_parameters() {
    let dir = tempfile::tempdir().unwrap();
    let exp = load(dir.path(), GRID);
    let sw = &exp.sweeps[0];
    assert_eq!(sw.cases.len(), 6);
    let pl = exp.crack_path.path_length;
    for (k, case) in sw.cases.iter().enumerate() {
        // the last axis varies fastest
        let (f, clp) = ([20.0, 40.0][k / 3], [0.0, 15.0, 30.0][k % 3]);
        assert_eq!(case.coords, vec![f, clp], "case {k}");
        assert_eq!(exp.operating_of(0, k).shaft_frequency, f, "case {k}");
        assert!((case.cracks.lengths[0] - clp / 100.0 * pl).abs() < 1e-15);
        assert!(case.cracks.lengths[1..].iter().all(|&q| q == 0.0));
        // each case's reference is the healthy case at its own speed
        assert_eq!(case.reference, 3 * (k / 3), "case {k}");
        // what the grid does not vary is the experiment's
        assert_eq!(exp.simulation_of(0, k), &exp.simulation);
        assert_eq!(
            exp.operating_of(0, k).input_torque,
            exp.operating.input_torque
        );
    }
    assert_eq!(sw.axes[0].values, vec![20.0, 40.0]);
    assert_eq!(sw.axes[1].label, "CLP (%)");
}

#[test]
fn the_load_torque_follows_a_zipped_input_torque() {
    let dir = tempfile::tempdir().unwrap();
    let exp = load(
        dir.path(),
        "title: zip
base: base/paper.yaml
operating: {load_torque_nm: 60}
sweeps:
  - id: z
    zip:
      - {parameter: operating.input_torque_nm, values: [50, 25, 25]}
      - {parameter: simulation.seed, values: [1, 1, 1]}
      - {parameter: crack.clp_percent, values: [0, 0, 30]}
outputs:
  - {kind: crack_cases, id: t, sweep: z}
",
    );
    let sw = &exp.sweeps[0];
    assert_eq!(sw.cases.len(), 3);
    for (k, t1) in [50.0, 25.0, 25.0].into_iter().enumerate() {
        let op = exp.operating_of(0, k);
        assert_eq!(op.input_torque, t1);
        assert!(
            (op.load_torque - t1 * 30.0 / 25.0).abs() < 1e-12,
            "case {k}"
        );
    }
    assert_eq!(exp.simulation_of(0, 2).seed, 1);
    // case 2 (T1 25 N m, CLP 30 %) is referenced to the healthy case at 25 N m
    assert_eq!(
        sw.cases.iter().map(|c| c.reference).collect::<Vec<_>>(),
        vec![0, 1, 1]
    );
}

/// The largest amplitude of a spectrum figure and its frequency (Hz).
fn peak(f: &Figure) -> (f64, f64) {
    let s = &f.series[0];
    s.x.iter().zip(&s.y).fold(
        (0.0, f64::NAN),
        |(a, fr), (&x, &y)| {
            if y > a { (y, 1e3 * x) } else { (a, fr) }
        },
    )
}

#[test]
fn the_mesh_frequency_peak_follows_the_shaft_speed() {
    let dir = tempfile::tempdir().unwrap();
    let exp = load(dir.path(), GRID);
    let (r, _) = study::run(&exp, &|| {}).unwrap();
    let fig = |id: &str| r.figures.iter().find(|f| f.id == id).unwrap();
    let zp = f64::from(exp.pair.pinion.teeth);
    // the mesh frequency Z_p·f_s: 500 Hz at 20 Hz, 1000 Hz at 40 Hz (Δf = f_s/2 here)
    let (a_slow, f_slow) = peak(fig("slow-mesh"));
    let (a_fast, f_fast) = peak(fig("fast-mesh"));
    assert!(
        (f_slow - zp * 20.0).abs() < 1e-6,
        "slow peak at {f_slow} Hz"
    );
    assert!(
        (f_fast - zp * 40.0).abs() < 1e-6,
        "fast peak at {f_fast} Hz"
    );
    // at 40 Hz nothing of the 20 Hz mesh remains near 500 Hz
    let (a_near, _) = peak(fig("fast-near-slow-mesh"));
    assert!(a_near < 0.1 * a_fast, "{a_near} vs {a_fast}");
    assert!(a_slow > 0.0);
    // the map's rows are the speeds, its columns the CLPs
    let map = fig("map");
    assert_eq!(map.series.len(), 2);
    assert_eq!(map.series[0].x, vec![0.0, 15.0, 30.0]);
    assert!(
        map.series
            .iter()
            .all(|s| s.y.iter().all(|v| v.is_finite() && *v > 0.0))
    );
    // its long table: one row per case (case, x, y, value), the value the map's cell
    let t = r.tables.iter().find(|t| t.id == "map-values").unwrap();
    assert_eq!(t.rows.len(), 6);
    assert_eq!(t.columns.len(), 4);
    let cell = |r: usize, c: usize| match &t.rows[r][c] {
        gearcrack::results::Cell::Number(v) => *v,
        other => panic!("{other:?}"),
    };
    for k in 0..6 {
        assert_eq!(cell(k, 1), [0.0, 15.0, 30.0][k % 3]);
        assert_eq!(cell(k, 2), [20.0, 40.0][k / 3]);
        assert_eq!(cell(k, 3), map.series[k / 3].y[k % 3]);
    }
}

/// The grid of [`GRID`] with trends, a K_T table and claims relative to the healthy case: at
/// 40 Hz the healthy reference is case 3, not case 0.
const REFERENCES: &str = "title: grid references
base: base/paper.yaml
simulation: {snr_db: .inf}
sweeps:
  - id: g
    grid:
      - {parameter: operating.shaft_frequency_hz, values: [20, 40]}
      - {parameter: crack.clp_percent, values: [0, 15, 30]}
outputs:
  - {kind: spectral_peak_trend, id: peaks, sweeps: [g], signal: original, quantity: normalised, x: crack.clp_percent, series: operating.shaft_frequency_hz, fit_degree: 1}
  - {kind: indicator_trend, id: rms, sweep: g, signal: original, quantity: percent_change, indicators: [rms], series: operating.shaft_frequency_hz}
  - {kind: stiffness_summary, id: kt, sweeps: [g]}
claims:
  - {kind: versus_healthy, id: above, statement: s, sweep: g, signal: original, metrics: [rms], cases: [3], relation: greater}
  - {kind: versus_healthy, id: below, statement: s, sweep: g, signal: original, metrics: [rms], cases: [3], relation: less}
";

fn number(c: &gearcrack::results::Cell) -> f64 {
    match c {
        gearcrack::results::Cell::Number(v) => *v,
        other => panic!("{other:?}"),
    }
}

#[test]
fn every_series_is_relative_to_the_healthy_case_at_its_own_operating_point() {
    let dir = tempfile::tempdir().unwrap();
    let exp = load(dir.path(), REFERENCES);
    let (r, _) = study::run(&exp, &|| {}).unwrap();
    let table = |id: &str| r.tables.iter().find(|t| t.id == id).unwrap();
    let reference = |k: usize| 3 * (k / 3);

    // spectral_peak_trend: one line per speed along the CLP, each divided by its own healthy peak
    let peaks = r.figures.iter().find(|f| f.id == "peaks").unwrap();
    let lines: Vec<_> = peaks
        .series
        .iter()
        .filter(|s| !s.name.contains("fit"))
        .collect();
    assert_eq!(lines.len(), 2);
    assert_eq!(lines[1].name, "Shaft frequency 40 Hz");
    assert_eq!(peaks.x_label, "CLP (%)");
    let t = table("peaks-values");
    // Sweep, Case, x (the CLP), the series axis (the speed), amplitude, frequency, normalised
    assert_eq!(t.columns[3], "Shaft frequency (Hz)");
    let amp: Vec<f64> = t.rows.iter().map(|row| number(&row[4])).collect();
    for (k, row) in t.rows.iter().enumerate() {
        assert_eq!(number(&row[2]), [0.0, 15.0, 30.0][k % 3]);
        assert_eq!(number(&row[3]), [20.0, 40.0][k / 3]);
        let want = amp[k] / amp[reference(k)];
        assert!((number(&row[6]) - want).abs() < 1e-12, "case {k}");
        assert_eq!(lines[k / 3].y[k % 3], number(&row[6]), "case {k}");
    }
    assert_eq!(lines[1].y[0], 1.0);
    // case 0 is not the 40 Hz cases' healthy case: its peak differs
    assert!((amp[0] / amp[3] - 1.0).abs() > 1e-3, "{amp:?}");
    let fits = table("peaks-fit");
    assert_eq!(fits.rows.len(), 2);

    // indicator_trend: percentage change of the RMS against the same references
    let t = table("rms-values");
    let rms: Vec<f64> = t.rows.iter().map(|row| number(&row[3])).collect();
    for (k, row) in t.rows.iter().enumerate() {
        let want = 100.0 * (rms[k] - rms[reference(k)]) / rms[reference(k)];
        assert!((number(&row[4]) - want).abs() < 1e-9, "case {k}");
    }
    assert!((rms[0] / rms[3] - 1.0).abs() > 1e-3, "{rms:?}");

    // versus_healthy: the healthy case 3 is neither above nor below itself
    for id in ["above", "below"] {
        let c = r.claims.iter().find(|c| c.id == id).unwrap();
        assert_eq!(
            c.verdict,
            gearcrack::results::Verdict::Differs,
            "{}",
            c.observed
        );
    }

    // stiffness_summary: no drop at a healthy case, a drop at the cracked ones
    let t = table("kt");
    for (k, row) in t.rows.iter().enumerate() {
        let drop = number(&row[7]);
        if k % 3 == 0 {
            assert_eq!(drop, 0.0, "case {k}");
            assert_eq!(number(&row[6]), 0.0, "case {k}");
        } else {
            assert!(drop > 0.0, "case {k}");
        }
    }
}
