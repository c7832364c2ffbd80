//! Every rejection site of the experiment loader and the study preflight, in process: a YAML
//! snippet, the field path the error must name, the line (marked `# <-` in the snippet) and a
//! fragment of the message. The CLI tests keep a few end-to-end cases for the exit codes.

mod common;

use common::load;
use gearcrack::study;

/// An experiment with two sweeps (`clp`: CLP 0, 45 on tooth #1; `s2`: scenario 2 with three
/// cracked teeth) and a crack-case table, plus the given sections.
fn doc(params: &str, sweeps: &str, outputs: &str, claims: &str) -> String {
    format!(
        "title: t\nbase: base/paper.yaml\n{params}sweeps:\n  - id: clp\n    single_crack: {{clp_percent: [0, 45]}}\n  - id: s2\n    scenario: {{number: 2, max_cracked_teeth: 3}}\n{sweeps}outputs:\n  - {{kind: crack_cases, id: t, sweep: clp}}\n{outputs}claims:{}\n{claims}",
        if claims.is_empty() { " []" } else { "" }
    )
}

fn params(p: &str) -> String {
    doc(p, "", "", "")
}
fn sweep(s: &str) -> String {
    doc("", s, "", "")
}
fn output(o: &str) -> String {
    doc("", "", o, "")
}
fn claim(c: &str) -> String {
    doc("", "", "", c)
}

/// A 2 × 2 grid `g` over the shaft frequency and the CLP.
const GRID: &str = "  - id: g\n    grid:\n      - {parameter: operating.shaft_frequency_hz, values: [20, 40]}\n      - {parameter: crack.clp_percent, values: [0, 45]}\n";

/// (what, YAML, field, fragment of the message or the hint). A mapping's position is that of
/// its first entry, so the marker sits on that line.
fn cases() -> Vec<(&'static str, String, &'static str, &'static str)> {
    let r = " # <-";
    vec![
        // reading
        (
            "unknown section field",
            params(&format!("gear_pair:\n  modul_mm: 2{r}\n")),
            "gear_pair",
            "unknown field `modul_mm`",
        ),
        (
            "type error",
            params(&format!("simulation:\n  revolutions: three{r}\n")),
            "simulation.revolutions",
            "invalid type",
        ),
        (
            "empty title",
            doc("", "", "", "").replace("title: t", &format!("title: ' '{r}")),
            "title",
            "the title is empty",
        ),
        (
            "missing base",
            doc("", "", "", "").replace("base/paper.yaml", &format!("base/none.yaml{r}")),
            "base",
            "does not exist",
        ),
        (
            "no outputs",
            format!("title: t\nbase: base/paper.yaml\noutputs: []{r}\n"),
            "outputs",
            "at least one output",
        ),
        (
            "item not a mapping",
            output(&format!("  - time_signal{r}\n")),
            "outputs[1]",
            "expected a mapping",
        ),
        (
            "kind not a name",
            output(&format!("  - {{kind: [a], id: b}}{r}\n")),
            "outputs[1].kind",
            "must be a name",
        ),
        (
            "kind missing",
            output(&format!("  - {{id: b}}{r}\n")),
            "outputs[1]",
            "missing field `kind`",
        ),
        // parameter sections
        (
            "module",
            params(&format!("gear_pair:\n  module_mm: -2{r}\n")),
            "gear_pair.module_mm",
            "out of range",
        ),
        (
            "pressure angle",
            params(&format!("gear_pair:\n  pressure_angle_deg: 40{r}\n")),
            "gear_pair.pressure_angle_deg",
            "out of range",
        ),
        (
            "addendum",
            params(&format!("gear_pair:\n  addendum_coefficient: 0{r}\n")),
            "gear_pair.addendum_coefficient",
            "out of range",
        ),
        (
            "clearance",
            params(&format!("gear_pair:\n  clearance_coefficient: 2{r}\n")),
            "gear_pair.clearance_coefficient",
            "out of range",
        ),
        (
            "face width",
            params(&format!("gear_pair:\n  face_width_mm: 0{r}\n")),
            "gear_pair.face_width_mm",
            "out of range",
        ),
        (
            "Young's modulus",
            params(&format!("gear_pair:\n  youngs_modulus_pa: -1{r}\n")),
            "gear_pair.youngs_modulus_pa",
            "out of range",
        ),
        (
            "Poisson ratio",
            params(&format!("gear_pair:\n  poisson_ratio: 0.5{r}\n")),
            "gear_pair.poisson_ratio",
            "out of range",
        ),
        (
            "teeth",
            params(&format!("gear_pair:\n  pinion:\n    teeth: 3{r}\n")),
            "gear_pair.pinion.teeth",
            "out of range",
        ),
        (
            "fillet radius",
            params(&format!(
                "gear_pair:\n  gear:\n    fillet_radius_mm: 0{r}\n"
            )),
            "gear_pair.gear.fillet_radius_mm",
            "out of range",
        ),
        (
            "backup ratio",
            params(&format!("gear_pair:\n  pinion:\n    backup_ratio: 0{r}\n")),
            "gear_pair.pinion.backup_ratio",
            "out of range",
        ),
        (
            "bore radius",
            params(&format!(
                "gear_pair:\n  pinion:\n    bore_radius_mm: 0{r}\n"
            )),
            "gear_pair.pinion.bore_radius_mm",
            "out of range",
        ),
        (
            "mass",
            params(&format!("gear_pair:\n  gear:\n    mass_kg: 0{r}\n")),
            "gear_pair.gear.mass_kg",
            "out of range",
        ),
        (
            "inertia",
            params(&format!("gear_pair:\n  gear:\n    inertia_kg_m2: 0{r}\n")),
            "gear_pair.gear.inertia_kg_m2",
            "out of range",
        ),
        (
            "path length",
            params(&format!("crack_path:\n  path_length_mm: 0{r}\n")),
            "crack_path.path_length_mm",
            "out of range",
        ),
        (
            "crack angle",
            params(&format!("crack_path:\n  angle_deg: 90{r}\n")),
            "crack_path.angle_deg",
            "out of range",
        ),
        (
            "input torque",
            params(&format!("operating:\n  input_torque_nm: 0{r}\n")),
            "operating.input_torque_nm",
            "out of range",
        ),
        (
            "load torque range",
            params(&format!("operating:\n  load_torque_nm: -1{r}\n")),
            "operating.load_torque_nm",
            "out of range",
        ),
        (
            "load torque balance",
            params(&format!("operating:\n  load_torque_nm: 70{r}\n")),
            "operating.load_torque_nm",
            "does not balance",
        ),
        (
            "shaft frequency",
            params(&format!("operating:\n  shaft_frequency_hz: 0{r}\n")),
            "operating.shaft_frequency_hz",
            "out of range",
        ),
        (
            "friction",
            params(&format!("operating:\n  friction_coefficient: 2{r}\n")),
            "operating.friction_coefficient",
            "out of range",
        ),
        (
            "bearing stiffness",
            params(&format!("operating:\n  bearing_stiffness_n_per_m: 0{r}\n")),
            "operating.bearing_stiffness_n_per_m",
            "out of range",
        ),
        (
            "bearing damping",
            params(&format!("operating:\n  bearing_damping_n_s_per_m: -1{r}\n")),
            "operating.bearing_damping_n_s_per_m",
            "out of range",
        ),
        (
            "mesh damping",
            params(&format!("operating:\n  mesh_damping_n_s_per_m: -1{r}\n")),
            "operating.mesh_damping_n_s_per_m",
            "out of range",
        ),
        (
            "sample rate",
            params(&format!("simulation:\n  sample_rate_hz: 0{r}\n")),
            "simulation.sample_rate_hz",
            "out of range",
        ),
        (
            "revolutions",
            params(&format!("simulation:\n  revolutions: 1{r}\n")),
            "simulation.revolutions",
            "out of range",
        ),
        (
            "kept revolutions",
            params(&format!("simulation:\n  kept_revolutions: 3{r}\n")),
            "simulation.kept_revolutions",
            "fewer than the 3 simulated",
        ),
        (
            "whole samples per revolution",
            params(&format!("simulation:\n  sample_rate_hz: 400010{r}\n")),
            "simulation.sample_rate_hz",
            "whole number",
        ),
        (
            "too long",
            params(&format!("simulation:\n  sample_rate_hz: 80000000{r}\n")),
            "simulation.sample_rate_hz",
            "too long",
        ),
        (
            "SNR",
            params(&format!("simulation:\n  snr_db: -30{r}\n")),
            "simulation.snr_db",
            "out of range",
        ),
        (
            "grid points",
            params(&format!("simulation:\n  stiffness_grid_points: 3{r}\n")),
            "simulation.stiffness_grid_points",
            "out of range",
        ),
        (
            "phase offset",
            params(&format!("simulation:\n  phase_offset_steps: 1{r}\n")),
            "simulation.phase_offset_steps",
            "out of range",
        ),
        (
            "model choice",
            params(&format!("model:\n  crack_model: diagonal{r}\n")),
            "model.crack_model",
            "unknown variant",
        ),
        (
            "spectrum band",
            params(&format!("analysis:\n  spectrum_band_khz: [5, 1]{r}\n")),
            "analysis.spectrum_band_khz",
            "not a valid band",
        ),
        (
            "prominence",
            params(&format!("analysis:\n  peak_prominence_ratio: 0{r}\n")),
            "analysis.peak_prominence_ratio",
            "out of range",
        ),
        (
            "condition frequency",
            params(&format!(
                "analysis:\n  condition_max_frequency_khz: 500{r}\n"
            )),
            "analysis.condition_max_frequency_khz",
            "out of range",
        ),
        // sweeps
        (
            "sweep id",
            sweep(&format!(
                "  - id: 'a b'{r}\n    single_crack: {{clp_percent: [0]}}\n"
            )),
            "sweeps[2].id",
            "not a valid id",
        ),
        (
            "duplicate sweep",
            sweep(&format!(
                "  - id: clp{r}\n    single_crack: {{clp_percent: [0]}}\n"
            )),
            "sweeps[2].id",
            "duplicate sweep id",
        ),
        (
            "sweep generator",
            sweep(&format!("  - id: x{r}\n")),
            "sweeps[2]",
            "exactly one of",
        ),
        // a sweep's own gear pair and model
        (
            "sweep pair: unknown field",
            sweep(&format!(
                "  - id: p\n    single_crack: {{clp_percent: [0]}}\n    gear_pair:\n      pinion: {{teth: 20}}{r}\n"
            )),
            "sweeps[2].gear_pair.pinion",
            "unknown field `teth`",
        ),
        (
            "sweep model: unknown variant",
            sweep(&format!(
                "  - id: p\n    single_crack: {{clp_percent: [0]}}\n    model: {{crack_model: slanted}}{r}\n"
            )),
            "sweeps[2].model.crack_model",
            "unknown variant `slanted`",
        ),
        (
            "sweep pair: teeth out of range",
            sweep(&format!(
                "  - id: p\n    single_crack: {{clp_percent: [0]}}\n    gear_pair:\n      pinion: {{teeth: 2}}{r}\n"
            )),
            "sweeps[2].gear_pair.pinion.teeth",
            "2 is out of range",
        ),
        (
            "sweep pair: a tooth the sweep's pinion lacks",
            sweep(&format!(
                "  - id: p\n    single_crack: {{tooth: 22, clp_percent: [0, 10]}}{r}\n    gear_pair: {{pinion: {{teeth: 20}}}}\n"
            )),
            "sweeps[2].single_crack.tooth",
            "pinion teeth are numbered 1…20",
        ),
        (
            "sweep pair: a pointed tip",
            sweep(&format!(
                "  - id: p\n    single_crack: {{clp_percent: [0]}}\n    gear_pair:\n      pinion:\n        teeth: 12\n        profile_shift_coefficient: 0.8{r}\n"
            )),
            "sweeps[2].gear_pair.pinion.profile_shift_coefficient",
            "sweep `p`: pinion",
        ),
        (
            "sweep model: a crack outside model A's validity",
            sweep(&format!(
                "  - id: p{r}\n    single_crack: {{clp_percent: [0, 100]}}\n    model: {{crack_model: oblique}}\n"
            )),
            "sweeps[2]",
            "Oblique crack model",
        ),
        (
            "sweep output: unknown sweep of a one-pair output",
            output(&format!(
                "  - {{kind: iso_6336_stiffness, id: iso, sweep: nope}}{r}\n"
            )),
            "outputs[1].sweep",
            "no sweep has the id `nope`",
        ),
        // parameter grids
        (
            "grid: unknown parameter",
            sweep(&format!(
                "  - id: g\n    grid:\n      - {{parameter: operating.shaft_speed_hz, values: [10]}}{r}\n"
            )),
            "sweeps[2].grid[0].parameter",
            "did you mean `operating.shaft_frequency_hz`",
        ),
        (
            "grid: empty list",
            sweep(&format!(
                "  - id: g\n    grid:\n      - {{parameter: crack.clp_percent, values: []}}{r}\n"
            )),
            "sweeps[2].grid[0].values",
            "the list of values is empty",
        ),
        (
            "grid: no axes",
            sweep(&format!("  - id: g\n    grid: []{r}\n")),
            "sweeps[2].grid",
            "has no axes",
        ),
        (
            "grid: a parameter twice",
            sweep(&format!(
                "  - id: g\n    grid:\n      - {{parameter: crack.clp_percent, values: [0]}}\n      - {{parameter: crack.clp_percent, values: [0, 5]}}{r}\n"
            )),
            "sweeps[2].grid[1].parameter",
            "already an axis",
        ),
        (
            "zip: mixed lengths",
            sweep(&format!(
                "  - id: g\n    zip:\n      - {{parameter: operating.input_torque_nm, values: [25, 50]}}\n      - {{parameter: crack.clp_percent, values: [0, 0, 0]}}{r}\n"
            )),
            "sweeps[2].zip[1].values",
            "must have the same length",
        ),
        (
            "grid: product above the sweep limit",
            sweep(&format!(
                "  - id: g\n    grid:\n      - {{parameter: operating.input_torque_nm, values: [{}]}}{r}\n      - {{parameter: operating.friction_coefficient, values: [{}]}}\n      - {{parameter: crack.clp_percent, values: [0, 5]}}\n",
                (1..=100)
                    .map(|v| v.to_string())
                    .collect::<Vec<_>>()
                    .join(", "),
                (0..100)
                    .map(|v| format!("0.00{v}"))
                    .collect::<Vec<_>>()
                    .join(", "),
            )),
            "sweeps[2].grid",
            "100 × 100 × 2 = 20000 cases are more than the 10000",
        ),
        (
            "grid: generator and grid together",
            sweep(&format!(
                "  - id: g{r}\n    single_crack: {{clp_percent: [0]}}\n    grid:\n      - {{parameter: crack.clp_percent, values: [0]}}\n"
            )),
            "sweeps[2]",
            "exactly one of",
        ),
        (
            "grid: a case's parameter out of range",
            sweep(&format!(
                "  - id: g\n    grid:\n      - {{parameter: operating.friction_coefficient, values: [0.1, 2]}}{r}\n"
            )),
            "sweeps[2].grid[0].values[1]",
            "2 is out of range",
        ),
        (
            "grid: a speed the sample rate does not divide",
            sweep(&format!(
                "  - id: g\n    grid:\n      - {{parameter: operating.shaft_frequency_hz, values: [40, 7]}}{r}\n"
            )),
            "sweeps[2].grid[0].values[1]",
            "must be a whole number",
        ),
        (
            "grid: a tooth that does not exist",
            sweep(&format!(
                "  - id: g\n    grid:\n      - {{parameter: crack.tooth, values: [1, 26]}}{r}\n"
            )),
            "sweeps[2].grid[0].values[1]",
            "tooth #26 does not exist",
        ),
        (
            "grid: a CLP out of range",
            sweep(&format!(
                "  - id: g\n    grid:\n      - {{parameter: crack.clp_percent, values: [0, 120]}}{r}\n"
            )),
            "sweeps[2].grid[0].values[1]",
            "out of range",
        ),
        (
            "grid: the first axis (the cases' x) too large",
            sweep(&format!(
                "  - id: g\n    grid:\n      - {{parameter: operating.bearing_stiffness_n_per_m, values: [6.56e8]}}{r}\n"
            )),
            "sweeps[2].grid[0].values[0]",
            "put an axis with smaller values first",
        ),
        (
            "grid: a seed that is not whole",
            sweep(&format!(
                "  - id: g\n    grid:\n      - {{parameter: simulation.seed, values: [1, 2.5]}}{r}\n"
            )),
            "sweeps[2].grid[0].values[1]",
            "is not a seed",
        ),
        (
            "grid: case 0 cracked",
            sweep(&format!(
                "  - id: g\n    grid:\n      - {{parameter: crack.clp_percent, values: [15, 30]}}{r}\n"
            )),
            "sweeps[2].grid",
            "case 0 must be healthy",
        ),
        (
            "zip: no healthy case at an operating point",
            sweep(&format!(
                "  - id: g\n    zip:\n      - {{parameter: operating.shaft_frequency_hz, values: [40, 20]}}{r}\n      - {{parameter: crack.clp_percent, values: [0, 30]}}\n"
            )),
            "sweeps[2].zip",
            "no healthy case at the same operating point",
        ),
        (
            "grid: RK4 does not resolve a case's bearing stiffness",
            doc(
                "",
                &format!(
                    "  - id: g{r}\n    grid:\n      - {{parameter: crack.clp_percent, values: [0]}}\n      - {{parameter: operating.bearing_stiffness_n_per_m, values: [6.56e8, 1e14]}}\n"
                ),
                "  - {kind: indicator_trend, id: i, sweep: g, signal: residual, quantity: value}\n",
                "",
            ),
            "sweeps[2]",
            "case 1",
        ),
        (
            "trend sweeps: unknown sweep",
            output(&format!(
                "  - {{kind: indicator_trend, id: i, sweeps: [clp, nope], signal: residual, quantity: value}}{r}\n"
            )),
            "outputs[1].sweeps[1]",
            "no sweep has the id `nope`",
        ),
        (
            "trend sweeps: both sweep and sweeps",
            output(&format!(
                "  - {{kind: indicator_trend, id: i, sweep: clp, sweeps: [clp], signal: residual, quantity: value}}{r}\n"
            )),
            "outputs[1].sweeps",
            "not both",
        ),
        (
            "trend sweeps: neither sweep nor sweeps",
            output(&format!(
                "  - {{kind: indicator_trend, id: i, signal: residual, quantity: value}}{r}\n"
            )),
            "outputs[1]",
            "missing field `sweep` (or `sweeps`)",
        ),
        (
            "trend sweeps: different x axes",
            output(&format!(
                "  - {{kind: indicator_trend, id: i, sweeps: [clp, s2], signal: residual, quantity: value}}{r}\n"
            )),
            "outputs[1].sweeps[1]",
            "cannot share one plot",
        ),
        (
            "trend x: not an axis",
            doc(
                "",
                GRID,
                &format!(
                    "  - {{kind: indicator_trend, id: i, sweep: g, signal: residual, quantity: value, x: crack.tooth}}{r}\n"
                ),
                "",
            ),
            "outputs[1].x",
            "has no axis `crack.tooth`",
        ),
        (
            "trend x: a sweep that is not a grid",
            output(&format!(
                "  - {{kind: indicator_trend, id: i, sweep: clp, signal: residual, quantity: value, x: crack.clp_percent}}{r}\n"
            )),
            "outputs[1].x",
            "is not a parameter grid",
        ),
        (
            "trend series: the x axis again",
            doc(
                "",
                GRID,
                &format!(
                    "  - {{kind: indicator_trend, id: i, sweep: g, signal: residual, quantity: value, x: crack.clp_percent, series: crack.clp_percent}}{r}\n"
                ),
                "",
            ),
            "outputs[1].series",
            "already the x axis",
        ),
        (
            "trend x: other axes would mix into one line",
            doc(
                "",
                GRID,
                &format!(
                    "  - {{kind: indicator_trend, id: i, sweep: g, signal: residual, quantity: value, x: crack.clp_percent}}{r}\n"
                ),
                "",
            ),
            "outputs[1].x",
            "give `series: operating.shaft_frequency_hz`",
        ),
        (
            "spectral peak trend x: not an axis of every sweep",
            doc(
                "",
                GRID,
                &format!(
                    "  - {{kind: spectral_peak_trend, id: p, sweeps: [g, clp], signal: residual, quantity: value, x: crack.clp_percent, series: operating.shaft_frequency_hz}}{r}\n"
                ),
                "",
            ),
            "outputs[1].series",
            "is not a parameter grid",
        ),
        (
            "spectral peak trend x: other axes would mix into one line",
            doc(
                "",
                GRID,
                &format!(
                    "  - {{kind: spectral_peak_trend, id: p, sweeps: [g], signal: residual, quantity: value, x: crack.clp_percent}}{r}\n"
                ),
                "",
            ),
            "outputs[1].x",
            "give `series: operating.shaft_frequency_hz`",
        ),
        (
            "spectral peak trend: a fit of more degrees than a line's points",
            doc(
                "",
                GRID,
                &format!(
                    "  - {{kind: spectral_peak_trend, id: p, sweeps: [g], signal: residual, quantity: value, series: operating.shaft_frequency_hz, fit_degree: 2}}{r}\n"
                ),
                "",
            ),
            "outputs[1].fit_degree",
            "needs more than 2 cases per line",
        ),
        (
            "noise sensitivity over a grid of operating points",
            doc(
                "",
                GRID,
                &format!(
                    "  - {{kind: noise_sensitivity, id: n, sweep: g, signal: residual, quantity: value, seeds: 3}}{r}\n"
                ),
                "",
            ),
            "outputs[1].sweep",
            "varies operating.shaft_frequency_hz",
        ),
        (
            "condition trend over a grid of operating points",
            doc(
                "",
                GRID,
                &format!(
                    "  - {{kind: condition_trend, id: n, sweeps: [clp, g], quantity: value}}{r}\n"
                ),
                "",
            ),
            "outputs[1].sweeps[1]",
            "varies operating.shaft_frequency_hz",
        ),
        (
            "map: the same axis twice",
            doc(
                "",
                GRID,
                &format!(
                    "  - {{kind: indicator_map, id: m, sweep: g, signal: residual, indicator: ku, x: crack.clp_percent, y: crack.clp_percent}}{r}\n"
                ),
                "",
            ),
            "outputs[1].y",
            "already the x axis",
        ),
        (
            "map: unknown indicator",
            doc(
                "",
                GRID,
                &format!(
                    "  - {{kind: indicator_map, id: m, sweep: g, signal: residual, indicator: kurt, x: crack.clp_percent, y: operating.shaft_frequency_hz}}{r}\n"
                ),
                "",
            ),
            "outputs[1].indicator",
            "unknown indicator `kurt`",
        ),
        (
            "map: a third axis mixes into the cells",
            doc(
                "",
                "  - id: g\n    grid:\n      - {parameter: operating.shaft_frequency_hz, values: [20, 40]}\n      - {parameter: simulation.seed, values: [1, 2]}\n      - {parameter: crack.clp_percent, values: [0, 45]}\n",
                &format!(
                    "  - {{kind: indicator_map, id: m, sweep: g, signal: residual, indicator: ku, x: crack.clp_percent, y: operating.shaft_frequency_hz}}{r}\n"
                ),
                "",
            ),
            "outputs[1].y",
            "fall in the same cell",
        ),
        (
            "single crack tooth",
            sweep(&format!(
                "  - id: x\n    single_crack: {{tooth: 26, clp_percent: [0]}}{r}\n"
            )),
            "sweeps[2].single_crack.tooth",
            "does not exist",
        ),
        (
            "first CLP",
            sweep(&format!(
                "  - id: x\n    single_crack: {{clp_percent: [5]}}{r}\n"
            )),
            "sweeps[2].single_crack.clp_percent",
            "must be 0",
        ),
        (
            "CLP range",
            sweep(&format!(
                "  - id: x\n    single_crack: {{clp_percent: [0, 145]}}{r}\n"
            )),
            "sweeps[2].single_crack.clp_percent[1]",
            "[0, 100]",
        ),
        (
            "scenario 1-2 fields",
            sweep(&format!(
                "  - id: x\n    scenario: {{number: 1, cases: 3}}{r}\n"
            )),
            "sweeps[2].scenario",
            "take `clp_percent`",
        ),
        (
            "scenario teeth",
            sweep(&format!(
                "  - id: x\n    scenario: {{number: 1, max_cracked_teeth: 14}}{r}\n"
            )),
            "sweeps[2].scenario.max_cracked_teeth",
            "do not fit",
        ),
        (
            "scenario teeth overflow",
            sweep(&format!(
                "  - id: x\n    scenario: {{number: 1, max_cracked_teeth: 4294967295}}{r}\n"
            )),
            "sweeps[2].scenario.max_cracked_teeth",
            "do not fit",
        ),
        (
            "scenario 3-4 fields",
            sweep(&format!(
                "  - id: x\n    scenario: {{number: 3, clp_percent: 3}}{r}\n"
            )),
            "sweeps[2].scenario",
            "take `step_percent`",
        ),
        (
            "scenario step",
            sweep(&format!(
                "  - id: x\n    scenario: {{number: 3, step_percent: 0}}{r}\n"
            )),
            "sweeps[2].scenario.step_percent",
            "out of range",
        ),
        (
            "scenario cases",
            sweep(&format!(
                "  - id: x\n    scenario: {{number: 4, cases: 40}}{r}\n"
            )),
            "sweeps[2].scenario.cases",
            "do not fit",
        ),
        (
            "scenario number",
            sweep(&format!("  - id: x\n    scenario: {{number: 5}}{r}\n")),
            "sweeps[2].scenario.number",
            "no scenario 5",
        ),
        (
            "empty case list",
            sweep(&format!("  - id: x\n    cases: []{r}\n")),
            "sweeps[2].cases",
            "empty",
        ),
        (
            "case tooth",
            sweep(&format!(
                "  - id: x\n    cases:\n      - {{label: h}}\n      - {{cracks: [{{tooth: 0, clp_percent: 5}}]}}{r}\n"
            )),
            "sweeps[2].cases[1].cracks[0].tooth",
            "does not exist",
        ),
        (
            "tooth twice",
            sweep(&format!(
                "  - id: x\n    cases:\n      - {{label: h}}\n      - {{cracks: [{{tooth: 2, clp_percent: 5}}, {{tooth: 2, clp_percent: 6}}]}}{r}\n"
            )),
            "sweeps[2].cases[1].cracks[1].tooth",
            "twice",
        ),
        (
            "CLP or length",
            sweep(&format!(
                "  - id: x\n    cases:\n      - {{label: h}}\n      - {{cracks: [{{tooth: 2}}]}}{r}\n"
            )),
            "sweeps[2].cases[1].cracks[0]",
            "exactly one of",
        ),
        (
            "case CLP",
            sweep(&format!(
                "  - id: x\n    cases:\n      - {{label: h}}\n      - {{cracks: [{{tooth: 2, clp_percent: 101}}]}}{r}\n"
            )),
            "sweeps[2].cases[1].cracks[0].clp_percent",
            "out of range",
        ),
        (
            "crack length",
            sweep(&format!(
                "  - id: x\n    cases:\n      - {{label: h}}\n      - {{cracks: [{{tooth: 2, crack_length_mm: 4}}]}}{r}\n"
            )),
            "sweeps[2].cases[1].cracks[0].crack_length_mm",
            "out of range",
        ),
        (
            "case 0 healthy",
            sweep(&format!(
                "  - id: x\n    cases:\n      - {{cracks: [{{tooth: 2, clp_percent: 5}}]}}{r}\n"
            )),
            "sweeps[2].cases[0]",
            "must be healthy",
        ),
        (
            "case x",
            sweep(&format!(
                "  - id: x\n    cases:\n      - {{label: h, x: .nan}}{r}\n"
            )),
            "sweeps[2].cases[0].x",
            "finite",
        ),
        // preflight of the physical models
        (
            "pinion too small",
            params(&format!("gear_pair:\n  pinion:\n    teeth: 12{r}\n")),
            "gear_pair.pinion.teeth",
            "too few",
        ),
        (
            "profile shift out of range",
            params(&format!(
                "gear_pair:\n  pinion:\n    profile_shift_coefficient: 1.6{r}\n"
            )),
            "gear_pair.pinion.profile_shift_coefficient",
            "[-1, 1.5]",
        ),
        (
            "pointed tip",
            params(&format!(
                "gear_pair:\n  pinion:\n    teeth: 12\n    profile_shift_coefficient: 0.8{r}\n"
            )),
            "gear_pair.pinion.profile_shift_coefficient",
            "pointed",
        ),
        (
            "rack tip radius out of range",
            params(&format!(
                "gear_pair:\n  rack_tip_radius_coefficient: 1.2{r}\n"
            )),
            "gear_pair.rack_tip_radius_coefficient",
            "[0, 1]",
        ),
        (
            "unknown stiffness method",
            params(&format!("model:\n  stiffness_method: finite_elements{r}\n")),
            "model.stiffness_method",
            "potential_energy, finite_element",
        ),
        (
            "unknown FE crack",
            params(&format!("model:\n  fe_crack: gap{r}\n")),
            "model.fe_crack",
            "slit, notch",
        ),
        (
            "unknown root fillet",
            params(&format!("model:\n  root_fillet: elliptic{r}\n")),
            "model.root_fillet",
            "circular, rack_generated",
        ),
        (
            "contact ratio ≥ 2",
            params(&format!(
                "gear_pair:\n  addendum_coefficient: 1.25{r}\n  pinion: {{teeth: 40}}\n  gear: {{teeth: 80}}\n"
            )),
            "gear_pair",
            "≥ 2",
        ),
        (
            "crack model validity",
            sweep(&format!(
                "  - id: x{r}\n    single_crack: {{clp_percent: [0, 80]}}\n"
            )),
            "sweeps[2]",
            "CLP 80",
        ),
        (
            "crack of a ratio curve",
            output(&format!(
                "  - {{kind: stiffness_ratio, id: r, clp_percent: [0, 90]}}{r}\n"
            )),
            "outputs[1].clp_percent[1]",
            "CLP 90",
        ),
        (
            "contact steps",
            output(&format!(
                "  - {{kind: contact_points, id: c, angle_steps: 1000}}{r}\n"
            )),
            "outputs[1].angle_steps",
            "counting error",
        ),
        (
            "sampling",
            doc(
                "simulation:\n  sample_rate_hz: 40000 # <-\n",
                "",
                "  - {kind: time_signal, id: s, sweep: clp, case: 1, signal: residual}\n",
                "",
            ),
            "simulation.sample_rate_hz",
            "Hz",
        ),
        // outputs
        (
            "output kind",
            output(&format!("  - {{kind: time_signl, id: b}}{r}\n")),
            "outputs[1].kind",
            "unknown output kind",
        ),
        (
            "output id",
            output(&format!(
                "  - {{kind: crack_cases, id: 'a b', sweep: clp}}{r}\n"
            )),
            "outputs[1].id",
            "not a valid id",
        ),
        (
            "duplicate output",
            output(&format!(
                "  - {{kind: crack_cases, id: t, sweep: clp}}{r}\n"
            )),
            "outputs[1].id",
            "duplicate output id",
        ),
        (
            "output field",
            output(&format!(
                "  - {{kind: crack_cases, id: u, sweep: clp, foo: 1}}{r}\n"
            )),
            "outputs[1].foo",
            "unknown field `foo`",
        ),
        (
            "output label",
            output(&format!(
                "  - {{kind: crack_cases, id: u, sweep: clp, paper_figure: '3'}}{r}\n"
            )),
            "outputs[1].paper_figure",
            "unknown field",
        ),
        (
            "output missing field",
            output(&format!("  - {{kind: crack_cases, id: u}}{r}\n")),
            "outputs[1]",
            "missing field `sweep`",
        ),
        (
            "sweep reference",
            output(&format!(
                "  - {{kind: crack_cases, id: u, sweep: cpl}}{r}\n"
            )),
            "outputs[1].sweep",
            "defined sweeps: clp, s2",
        ),
        (
            "drawing CLP",
            output(&format!(
                "  - {{kind: tooth_drawing, id: d, clp_percent: [0, 101]}}{r}\n"
            )),
            "outputs[1].clp_percent[1]",
            "out of range",
        ),
        (
            "drawing list",
            output(&format!(
                "  - {{kind: tooth_drawing, id: d, clp_percent: []}}{r}\n"
            )),
            "outputs[1].clp_percent",
            "empty",
        ),
        (
            "angle steps",
            output(&format!(
                "  - {{kind: contact_points, id: c, angle_steps: 10}}{r}\n"
            )),
            "outputs[1].angle_steps",
            "out of range",
        ),
        (
            "study lists",
            output(&format!(
                "  - {{kind: contact_ratio_study, id: c, pinion_teeth: [], gear_ratios: [1]}}{r}\n"
            )),
            "outputs[1].pinion_teeth",
            "must not be empty",
        ),
        // a figure has one series per value of these lists: each list holds at most 100
        (
            "figure series: cases",
            output(&format!(
                "  - {{kind: mesh_stiffness, id: k, sweep: clp, cases: [{}]}}{r}\n",
                vec!["1"; 101].join(", ")
            )),
            "outputs[1].cases",
            "more than the 100",
        ),
        (
            "figure series: indicators",
            output(&format!(
                "  - {{kind: indicator_trend, id: i, sweep: clp, signal: residual, quantity: value, indicators: [{}]}}{r}\n",
                vec!["rms"; 101].join(", ")
            )),
            "outputs[1].indicators",
            "more than the 100",
        ),
        (
            "figure series: sweeps",
            output(&format!(
                "  - {{kind: spectral_peak_trend, id: p, sweeps: [{}], signal: residual, quantity: value}}{r}\n",
                vec!["clp"; 101].join(", ")
            )),
            "outputs[1].sweeps",
            "more than the 100",
        ),
        (
            "figure series: condition indicators",
            output(&format!(
                "  - {{kind: condition_trend, id: c, sweeps: [clp], quantity: value, indicators: [{}]}}{r}\n",
                vec!["fm0"; 101].join(", ")
            )),
            "outputs[1].indicators",
            "more than the 100",
        ),
        (
            "claim metrics",
            claim(&format!(
                "  - {{kind: monotonic, id: c, statement: s, sweep: clp, metrics: [{}], direction: increasing}}{r}\n",
                vec!["ku"; 101].join(", ")
            )),
            "claims[0].metrics",
            "more than the 100",
        ),
        (
            "study steps",
            output(&format!(
                "  - {{kind: contact_ratio_study, id: c, pinion_teeth: [1000], gear_ratios: [1], step_margin: 100}}{r}\n"
            )),
            "outputs[1].pinion_teeth",
            "more than the 2e7",
        ),
        (
            "study teeth",
            output(&format!(
                "  - {{kind: contact_ratio_study, id: c, pinion_teeth: [2], gear_ratios: [1]}}{r}\n"
            )),
            "outputs[1].pinion_teeth[0]",
            "out of range",
        ),
        (
            "study ratios",
            output(&format!(
                "  - {{kind: contact_ratio_study, id: c, pinion_teeth: [20], gear_ratios: [60]}}{r}\n"
            )),
            "outputs[1].gear_ratios[0]",
            "out of range",
        ),
        (
            "study margin",
            output(&format!(
                "  - {{kind: contact_ratio_study, id: c, pinion_teeth: [20], gear_ratios: [1], step_margin: 0.5}}{r}\n"
            )),
            "outputs[1].step_margin",
            "out of range",
        ),
        (
            "ratio positions",
            output(&format!(
                "  - {{kind: stiffness_ratio, id: r, clp_percent: [0], positions: 1}}{r}\n"
            )),
            "outputs[1].positions",
            "out of range",
        ),
        (
            "fe positions",
            output(&format!(
                "  - {{kind: fe_tooth_stiffness, id: f, clp_percent: [0], positions: 40}}{r}\n"
            )),
            "outputs[1].positions",
            "out of range",
        ),
        (
            "fe mesh positions",
            output(&format!("  - {{kind: fe_mesh, id: f, positions: 1}}{r}\n")),
            "outputs[1].positions",
            "out of range",
        ),
        (
            "ratio fit degree",
            output(&format!(
                "  - {{kind: stiffness_ratio, id: r, clp_percent: [0], positions: 5, fit_degree: 5}}{r}\n"
            )),
            "outputs[1].fit_degree",
            "needs more than 5 positions",
        ),
        (
            "stiffness cases",
            output(&format!(
                "  - {{kind: mesh_stiffness, id: k, sweep: clp, cases: [2]}}{r}\n"
            )),
            "outputs[1].cases[0]",
            "no case 2",
        ),
        (
            "stiffness case list",
            output(&format!(
                "  - {{kind: mesh_stiffness, id: k, sweep: clp, cases: []}}{r}\n"
            )),
            "outputs[1].cases",
            "empty",
        ),
        (
            "stiffness range",
            output(&format!(
                "  - {{kind: mesh_stiffness, id: k, sweep: clp, cases: [0], range: [5, 1]}}{r}\n"
            )),
            "outputs[1].range",
            "the range must be",
        ),
        (
            "sweep list",
            output(&format!(
                "  - {{kind: stiffness_summary, id: k, sweeps: []}}{r}\n"
            )),
            "outputs[1].sweeps",
            "empty",
        ),
        (
            "sweep in a list",
            output(&format!(
                "  - {{kind: dynamics_summary, id: k, sweeps: [clp, x]}}{r}\n"
            )),
            "outputs[1].sweeps[1]",
            "no sweep has the id `x`",
        ),
        (
            "natural frequencies",
            format!(
                "title: t\nbase: base/paper.yaml\noutputs:\n  - {{kind: natural_frequencies, id: n}}{r}\n"
            ),
            "outputs[0]",
            "healthy case of a sweep",
        ),
        (
            "time signal case",
            output(&format!(
                "  - {{kind: time_signal, id: s, sweep: clp, case: 7, signal: residual}}{r}\n"
            )),
            "outputs[1].case",
            "cases are numbered 0…1",
        ),
        (
            "signal name",
            output(&format!(
                "  - {{kind: time_signal, id: s, sweep: clp, case: 1, signal: residul}}{r}\n"
            )),
            "outputs[1].signal",
            "unknown variant",
        ),
        (
            "spectrum band",
            output(&format!(
                "  - {{kind: spectrum, id: s, sweep: clp, case: 1, signal: residual, band_khz: [0, 300]}}{r}\n"
            )),
            "outputs[1].band_khz",
            "not a valid band",
        ),
        (
            "count band",
            output(&format!(
                "  - {{kind: spectrum, id: s, sweep: clp, case: 1, signal: residual, count_peaks_khz: [3, 2]}}{r}\n"
            )),
            "outputs[1].count_peaks_khz",
            "not a valid band",
        ),
        (
            "label peaks",
            output(&format!(
                "  - {{kind: spectrum, id: s, sweep: clp, case: 1, signal: residual, label_peaks: 51}}{r}\n"
            )),
            "outputs[1].label_peaks",
            "out of range",
        ),
        (
            "peak trend fit",
            output(&format!(
                "  - {{kind: spectral_peak_trend, id: p, sweeps: [clp], signal: residual, quantity: value, fit_degree: 2}}{r}\n"
            )),
            "outputs[1].fit_degree",
            "needs more than 2 cases",
        ),
        (
            "indicator name",
            output(&format!(
                "  - {{kind: indicator_trend, id: i, sweep: clp, signal: residual, quantity: value, indicators: [kurt]}}{r}\n"
            )),
            "outputs[1].indicators[0]",
            "unknown indicator `kurt`",
        ),
        (
            "indicator list",
            output(&format!(
                "  - {{kind: indicator_trend, id: i, sweep: clp, signal: residual, quantity: value, indicators: []}}{r}\n"
            )),
            "outputs[1].indicators",
            "empty",
        ),
        (
            "quantity name",
            output(&format!(
                "  - {{kind: indicator_trend, id: i, sweep: clp, signal: residual, quantity: percent}}{r}\n"
            )),
            "outputs[1].quantity",
            "unknown variant",
        ),
        (
            "condition indicator",
            output(&format!(
                "  - {{kind: condition_trend, id: c, sweeps: [clp], quantity: value, indicators: [fm5]}}{r}\n"
            )),
            "outputs[1].indicators[0]",
            "unknown variant `fm5`",
        ),
        (
            "condition list",
            output(&format!(
                "  - {{kind: condition_trend, id: c, sweeps: [clp], quantity: value, indicators: []}}{r}\n"
            )),
            "outputs[1].indicators",
            "empty",
        ),
        (
            "noise seeds",
            output(&format!(
                "  - {{kind: noise_sensitivity, id: n, sweep: clp, signal: residual, quantity: value, seeds: 1}}{r}\n"
            )),
            "outputs[1].seeds",
            "out of range",
        ),
        // claims
        (
            "claim kind",
            claim(&format!(
                "  - {{kind: monotonous, id: c, statement: s}}{r}\n"
            )),
            "claims[0].kind",
            "unknown claim kind",
        ),
        (
            "claim id",
            claim(&format!(
                "  - {{kind: constant, id: 'c d', statement: s, sweep: clp, metric: rms, tolerance_percent: 1}}{r}\n"
            )),
            "claims[0].id",
            "not a valid id",
        ),
        (
            "duplicate claim",
            claim(&format!(
                "  - {{kind: constant, id: c, statement: s, sweep: clp, metric: rms, tolerance_percent: 1}}\n  - {{kind: constant, id: c, statement: s, sweep: clp, metric: rms, tolerance_percent: 1}}{r}\n"
            )),
            "claims[1].id",
            "duplicate claim id",
        ),
        (
            "claim statement",
            claim(&format!(
                "  - {{kind: constant, id: c, sweep: clp, metric: rms, tolerance_percent: 1}}{r}\n"
            )),
            "claims[0]",
            "missing field `statement`",
        ),
        (
            "claim paper value",
            claim(&format!(
                "  - {{kind: values, id: c, statement: s, paper_value: x, sweep: clp, case: 1, expected: {{ku: 3}}, tolerance_percent: 1}}{r}\n"
            )),
            "claims[0].paper_value",
            "unknown field",
        ),
        (
            "monotonic range",
            claim(&format!(
                "  - {{kind: monotonic, id: c, statement: s, sweep: clp, metrics: [ku], direction: increasing, from_case: 1, to_case: 1}}{r}\n"
            )),
            "claims[0].to_case",
            "at least two cases",
        ),
        (
            "monotonic from",
            claim(&format!(
                "  - {{kind: monotonic, id: c, statement: s, sweep: clp, metrics: [ku], direction: increasing, from_case: 5}}{r}\n"
            )),
            "claims[0].from_case",
            "no case 5",
        ),
        (
            "metric list",
            claim(&format!(
                "  - {{kind: monotonic, id: c, statement: s, sweep: clp, metrics: [], direction: increasing}}{r}\n"
            )),
            "claims[0].metrics",
            "empty",
        ),
        (
            "metric name",
            claim(&format!(
                "  - {{kind: monotonic, id: c, statement: s, sweep: clp, metrics: [ku, kurt], direction: increasing}}{r}\n"
            )),
            "claims[0].metrics[1]",
            "unknown metric `kurt`",
        ),
        (
            "tolerance",
            claim(&format!(
                "  - {{kind: monotonic, id: c, statement: s, sweep: clp, metrics: [ku], direction: increasing, tolerance_percent: -1}}{r}\n"
            )),
            "claims[0].tolerance_percent",
            "out of range",
        ),
        (
            "values empty",
            claim(&format!(
                "  - {{kind: values, id: c, statement: s, sweep: clp, case: 1, expected: {{}}, tolerance_percent: 1}}{r}\n"
            )),
            "claims[0].expected",
            "no expected values",
        ),
        (
            "values unit",
            claim(&format!(
                "  - {{kind: values, id: c, statement: s, sweep: clp, case: 1, expected: {{rms: 3}}, tolerance_percent: 1}}{r}\n"
            )),
            "claims[0].expected.rms",
            "write `rms_m`",
        ),
        (
            "values ratio",
            claim(&format!(
                "  - {{kind: values, id: c, statement: s, sweep: clp, case: 1, expected: {{ku_m: 3}}, tolerance_percent: 1}}{r}\n"
            )),
            "claims[0].expected.ku_m",
            "write `ku`",
        ),
        (
            "values metric",
            claim(&format!(
                "  - {{kind: values, id: c, statement: s, sweep: clp, case: 1, expected: {{kurt: 3}}, tolerance_percent: 1}}{r}\n"
            )),
            "claims[0].expected.kurt",
            "unknown metric",
        ),
        (
            "values finite",
            claim(&format!(
                "  - {{kind: values, id: c, statement: s, sweep: clp, case: 1, expected: {{ku: .nan}}, tolerance_percent: 1}}{r}\n"
            )),
            "claims[0].expected.ku",
            "finite",
        ),
        (
            "values tolerance",
            claim(&format!(
                "  - {{kind: values, id: c, statement: s, sweep: clp, case: 1, expected: {{ku: 3}}, tolerance_percent: -1}}{r}\n"
            )),
            "claims[0].tolerance_percent",
            "out of range",
        ),
        (
            "scalar bound",
            claim(&format!(
                "  - {{kind: scalar, id: c, statement: s, metric: contact_ratio}}{r}\n"
            )),
            "claims[0].expected",
            "either `expected`",
        ),
        (
            "scalar metric",
            claim(&format!(
                "  - {{kind: scalar, id: c, statement: s, metric: contact, at_most: 2}}{r}\n"
            )),
            "claims[0].metric",
            "unknown variant `contact`",
        ),
        (
            "scalar tolerance",
            claim(&format!(
                "  - {{kind: scalar, id: c, statement: s, metric: contact_ratio, expected: 1.6, tolerance_percent: -3}}{r}\n"
            )),
            "claims[0].tolerance_percent",
            "out of range",
        ),
        (
            "ranking order",
            claim(&format!(
                "  - {{kind: ranking, id: c, statement: s, sweep: s2, candidates: [ku, rms], expected: ku, rank: largest, from_case: 3, to_case: 2}}{r}\n"
            )),
            "claims[0].to_case",
            "before from_case",
        ),
        (
            "ranking expected",
            claim(&format!(
                "  - {{kind: ranking, id: c, statement: s, sweep: clp, candidates: [ku, rms], expected: sf, rank: largest}}{r}\n"
            )),
            "claims[0].expected",
            "not among the candidates",
        ),
        (
            "constant range",
            claim(&format!(
                "  - {{kind: constant, id: c, statement: s, sweep: clp, metric: rms, to_case: 0, tolerance_percent: 1}}{r}\n"
            )),
            "claims[0].to_case",
            "at least two cases",
        ),
        (
            "fit degree",
            claim(&format!(
                "  - {{kind: fit, id: c, statement: s, sweep: s2, metric: ku, degree: 3, min_r2: 0.9}}{r}\n"
            )),
            "claims[0].degree",
            "proves nothing",
        ),
        (
            "fit R²",
            claim(&format!(
                "  - {{kind: fit, id: c, statement: s, sweep: s2, metric: ku, degree: 1, min_r2: 2}}{r}\n"
            )),
            "claims[0].min_r2",
            "out of range",
        ),
        (
            "slope sweep",
            claim(&format!(
                "  - {{kind: slope, id: c, statement: s, steeper: clp, than: x, metric: ku}}{r}\n"
            )),
            "claims[0].than",
            "no sweep has the id `x`",
        ),
        (
            "compare cases",
            claim(&format!(
                "  - {{kind: compare, id: c, statement: s, left: s2, right: clp, relation: greater, metric: ku, cases: [3]}}{r}\n"
            )),
            "claims[0].cases[0]",
            "sweep `clp` has no case 3",
        ),
        (
            "versus healthy cases",
            claim(&format!(
                "  - {{kind: versus_healthy, id: c, statement: s, sweep: clp, metrics: [ku], cases: [], relation: greater}}{r}\n"
            )),
            "claims[0].cases",
            "empty",
        ),
        (
            "rise then fall",
            claim(&format!(
                "  - {{kind: rise_then_fall, id: c, statement: s, sweep: s2, metrics: [ku], from_case: 2}}{r}\n"
            )),
            "claims[0].from_case",
            "three cases",
        ),
        (
            "peak count band",
            claim(&format!(
                "  - {{kind: peak_count, id: c, statement: s, sweep: clp, band_khz: [1, 1], cases: [1]}}{r}\n"
            )),
            "claims[0].band_khz",
            "not a valid band",
        ),
    ]
}

#[test]
fn every_rejection_names_field_line_and_reason() {
    let dir = tempfile::tempdir().unwrap();
    let mut failures = Vec::new();
    for (i, (what, yaml, field, fragment)) in cases().into_iter().enumerate() {
        let line = yaml
            .lines()
            .position(|l| l.ends_with("# <-"))
            .map(|k| k + 1);
        let name = format!("case{i}.yaml");
        let got = match load(dir.path(), &name, &yaml) {
            Ok(_) => {
                failures.push(format!("{what}: accepted"));
                continue;
            }
            Err(e) => e,
        };
        let ok = got.field.as_deref() == Some(field)
            && got.line == line
            && (got.message.contains(fragment)
                || got.hint.as_deref().unwrap_or("").contains(fragment))
            && got.file.ends_with(&name);
        if !ok {
            failures.push(format!(
                "{what}: expected `{field}` at line {line:?} with “{fragment}”, got {got}"
            ));
        }
    }
    assert!(failures.is_empty(), "{}", failures.join("\n"));
}

#[test]
fn a_missing_value_is_located_in_the_base_file_or_named() {
    let dir = tempfile::tempdir().unwrap();
    let e = load(
        dir.path(),
        "no-base.yaml",
        "title: t\noutputs:\n  - {kind: contact_points, id: c}\n",
    )
    .unwrap_err();
    assert_eq!(e.field.as_deref(), Some("gear_pair.module_mm"));
    assert!(e.message.contains("missing"), "{e}");
    assert!(
        e.hint
            .as_deref()
            .unwrap_or("")
            .contains("base: base/paper.yaml")
    );
    // an invalid file name is not an id
    let e = load(dir.path(), "a b.yaml", &doc("", "", "", "")).unwrap_err();
    assert!(e.message.contains("cannot be an experiment id"), "{e}");
    assert_eq!(e.line, None);
}

#[test]
fn hints_suggest_the_closest_name() {
    let dir = tempfile::tempdir().unwrap();
    for (body, want) in [
        (
            output("  - {kind: time_signl, id: b}\n"),
            "did you mean `time_signal`",
        ),
        (
            claim("  - {kind: scalar, id: c, statement: s, metric: contact_rati, at_most: 2}\n"),
            "did you mean `contact_ratio`",
        ),
        (
            output(
                "  - {kind: indicator_trend, id: i, sweep: clp, signal: residual, quantity: value, indicators: [rsm]}\n",
            ),
            "did you mean `rms`",
        ),
        (
            claim(
                "  - {kind: constant, id: c, statement: s, sweep: clp, metric: kt_mena, tolerance_percent: 1}\n",
            ),
            "did you mean `kt_mean`",
        ),
    ] {
        let e = load(dir.path(), "hint.yaml", &body).unwrap_err();
        assert!(e.hint.as_deref().unwrap_or("").contains(want), "{e}");
    }
}

#[test]
fn experiment_ids_are_unique() {
    let dir = tempfile::tempdir().unwrap();
    let (a, b) = (dir.path().join("a"), dir.path().join("b"));
    std::fs::create_dir_all(&a).unwrap();
    std::fs::create_dir_all(&b).unwrap();
    load(&a, "same.yaml", &doc("", "", "", "")).unwrap();
    load(&b, "same.yaml", &doc("", "", "", "")).unwrap();
    let e = study::load_all(&[a.join("same.yaml"), b.join("same.yaml")]).unwrap_err();
    assert!(e.message.contains("is also the id of"), "{e}");
}
