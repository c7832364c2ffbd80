//! Validation of a merged experiment and its conversion to SI. Every rejection names the file,
//! the line and column, the field, and gives a hint with the valid values.

use super::locate::locate;
use super::raw::*;
use super::*;
use crate::geometry::MeshGeometry;
use crate::params::{CrackPathParams, GearParams, ModelOptions};
use crate::units;
use std::collections::HashSet;

/// The standard condition indicators of spec §5.3, by YAML name.
pub const CONDITION_INDICATORS: [&str; 10] = [
    "fm0", "fm4", "m6a", "m8a", "na4", "na4_star", "nb4", "er", "slf", "si",
];

fn indicator_names() -> Vec<&'static str> {
    Indicator::ALL.iter().map(|i| i.name()).collect()
}

const METRIC_EXTRA: [&str; 6] = [
    "spectral_peak",
    "min_mesh_force",
    "kt_min",
    "kt_mean",
    "kt_max",
    "kt_max_drop",
];

const SCALAR_METRICS: [&str; 3] = [
    "contact_ratio",
    "contact_ratio_formula",
    "contact_ratio_study_max_error_percent",
];

/// Where the text of a file and its name are, for locating fields.
struct Source {
    path: PathBuf,
    text: String,
}

struct Ctx {
    exp: Source,
    base: Option<Source>,
}

impl Ctx {
    /// An error at `field`, located in the experiment if it sets the field, else in the base file.
    fn err(&self, field: &str, message: impl Into<String>, hint: Option<String>) -> InputError {
        let mut file = self.exp.path.clone();
        let mut pos = locate(&self.exp.text, field);
        if pos.is_none()
            && let Some(base) = &self.base
            && let Some(p) = locate(&base.text, field)
        {
            pos = Some(p);
            file = base.path.clone();
        }
        if pos.is_none() {
            // Point at the closest enclosing field that is present.
            let mut parent = field.to_string();
            while let Some(cut) = parent.rfind(['.', '[']) {
                parent.truncate(cut);
                if let Some(p) = locate(&self.exp.text, &parent) {
                    pos = Some(p);
                    break;
                }
            }
        }
        InputError::from(InputProblem {
            file,
            line: pos.map(|p| p.0),
            column: pos.map(|p| p.1),
            field: Some(field.to_string()),
            message: message.into(),
            hint,
        })
    }

    fn req<T>(&self, v: Option<T>, field: &str) -> Result<T, InputError> {
        v.ok_or_else(|| {
            self.err(
                field,
                "missing: set it in the experiment or in its base file",
                Some(match &self.base {
                    Some(b) => format!("the base file is {}", b.path.display()),
                    None => "add `base: base/paper.yaml` to start from the paper's values".into(),
                }),
            )
        })
    }

    /// A required number in [lo, hi] (open at lo when `lo_open`).
    fn num(
        &self,
        v: Option<f64>,
        field: &str,
        lo: f64,
        hi: f64,
        lo_open: bool,
    ) -> Result<f64, InputError> {
        let x = self.req(v, field)?;
        self.check_num(x, field, lo, hi, lo_open)?;
        Ok(x)
    }

    fn check_num(
        &self,
        x: f64,
        field: &str,
        lo: f64,
        hi: f64,
        lo_open: bool,
    ) -> Result<(), InputError> {
        let ok = if lo_open { x > lo } else { x >= lo } && x <= hi && !x.is_nan();
        if ok {
            Ok(())
        } else {
            let range = format!("{}{lo}, {hi}]", if lo_open { "(" } else { "[" });
            Err(self.err(
                field,
                format!("{x} is out of range"),
                Some(format!("valid range: {range}")),
            ))
        }
    }

    /// A whole number in [lo, hi]; `note` adds context to the hint.
    fn check_int(
        &self,
        v: u32,
        field: &str,
        lo: u32,
        hi: u32,
        note: &str,
    ) -> Result<(), InputError> {
        if (lo..=hi).contains(&v) {
            Ok(())
        } else {
            Err(self.err(
                field,
                format!("{v} is out of range"),
                Some(format!("valid range: [{lo}, {hi}]{note}")),
            ))
        }
    }
}

/// Splits a serde_yaml error into (field path, message without the position).
fn split_serde_message(e: &serde_yaml::Error) -> (Option<String>, String) {
    let mut msg = e.to_string();
    if let Some(i) = msg.find(" at line ") {
        msg.truncate(i);
    }
    if let Some(i) = msg.find(": ") {
        let head = &msg[..i];
        if !head.is_empty()
            && head
                .chars()
                .all(|c| c.is_ascii_alphanumeric() || "_.[]".contains(c))
        {
            return (Some(head.to_string()), msg[i + 2..].to_string());
        }
    }
    (None, msg)
}

/// The closest name of `valid` to `given`, when reasonably close.
fn suggestion(given: &str, valid: &[&str]) -> Option<String> {
    valid
        .iter()
        .map(|v| (strsim::levenshtein(given, v), *v))
        .filter(|(d, v)| *d <= (v.len() / 3).max(2))
        .min()
        .map(|(_, v)| v.to_string())
}

fn yaml_error(path: &Path, e: serde_yaml::Error) -> InputError {
    let (field, message) = split_serde_message(&e);
    let loc = e.location();
    let mut hint = None;
    // "unknown field `x`, expected one of `a`, `b`" / "unknown variant `x`, expected …"
    if let Some(rest) = message
        .strip_prefix("unknown field `")
        .or_else(|| message.strip_prefix("unknown variant `"))
    {
        let given = rest.split('`').next().unwrap_or("");
        let valid: Vec<&str> = rest
            .split('`')
            .skip(1)
            .enumerate()
            .filter(|(i, _)| i % 2 == 1)
            .map(|(_, s)| s)
            .collect();
        hint = Some(match suggestion(given, &valid) {
            Some(s) => format!("did you mean `{s}`? valid names: {}", valid.join(", ")),
            None => format!("valid names: {}", valid.join(", ")),
        });
    } else if message.contains("invalid type") {
        hint = Some("check the value's type (a number, a string, a list [..])".into());
    } else if field.is_none() && loc.is_some() && !message.contains("missing field") {
        hint = Some("the file is not valid YAML here".into());
    }
    // the hint lists the valid names; the message need not repeat them
    let message = match (message.find("`, expected "), &hint) {
        (Some(i), Some(_)) if message.starts_with("unknown ") => message[..=i].to_string(),
        _ => message,
    };
    InputError::from(InputProblem {
        file: path.to_path_buf(),
        line: loc.as_ref().map(|l| l.line()),
        column: loc.as_ref().map(|l| l.column()),
        field,
        message,
        hint,
    })
}

fn read(path: &Path) -> Result<String, InputError> {
    std::fs::read_to_string(path).map_err(|e| {
        InputError::from(InputProblem {
            file: path.to_path_buf(),
            line: None,
            column: None,
            field: None,
            message: format!("cannot read the file: {e}"),
            hint: None,
        })
    })
}

pub(super) fn load(path: &Path) -> Result<Experiment, InputError> {
    let text = read(path)?;
    let raw: RawExperiment = serde_yaml::from_str(&text).map_err(|e| yaml_error(path, e))?;
    let id = path
        .file_stem()
        .and_then(|s| s.to_str())
        .unwrap_or("")
        .to_string();
    let exp_src = Source {
        path: path.to_path_buf(),
        text,
    };
    if id.is_empty()
        || !id
            .chars()
            .all(|c| c.is_ascii_alphanumeric() || c == '-' || c == '_')
    {
        return Err(InputError::from(InputProblem {
            file: path.to_path_buf(),
            line: None,
            column: None,
            field: None,
            message: format!("the file name `{id}` cannot be an experiment id"),
            hint: Some("use letters, digits, '-' and '_' only, e.g. single-crack.yaml".into()),
        }));
    }
    let (base_raw, base_src) = match &raw.base {
        Some(b) => {
            let bpath = path.parent().unwrap_or(Path::new(".")).join(b);
            if !bpath.is_file() {
                let ctx = Ctx {
                    exp: exp_src,
                    base: None,
                };
                return Err(ctx.err(
                    "base",
                    format!("base file {} does not exist", bpath.display()),
                    Some(
                        "the path is relative to the experiment file, e.g. base/paper.yaml".into(),
                    ),
                ));
            }
            let btext = read(&bpath)?;
            let braw: RawParams =
                serde_yaml::from_str(&btext).map_err(|e| yaml_error(&bpath, e))?;
            (
                braw,
                Some(Source {
                    path: bpath,
                    text: btext,
                }),
            )
        }
        None => (RawParams::default(), None),
    };
    let ctx = Ctx {
        exp: exp_src,
        base: base_src,
    };
    let own = raw.params();
    let merged = own.clone().merge(base_raw);
    let parameters = parameter_rows(&own, &merged, ctx.base.as_ref().map(|b| &b.path));
    convert(&ctx, id, raw, merged, parameters)
}

/// Every leaf of the merged parameters, with its origin.
fn parameter_rows(
    own: &RawParams,
    merged: &RawParams,
    base: Option<&PathBuf>,
) -> Vec<ParameterRow> {
    fn walk(prefix: &str, v: &serde_yaml::Value, out: &mut Vec<(String, String)>) {
        match v {
            serde_yaml::Value::Mapping(m) => {
                for (k, v) in m {
                    let key = k.as_str().unwrap_or("?");
                    let p = if prefix.is_empty() {
                        key.to_string()
                    } else {
                        format!("{prefix}.{key}")
                    };
                    walk(&p, v, out);
                }
            }
            other => {
                let s = serde_yaml::to_string(other).unwrap_or_default();
                out.push((prefix.to_string(), s.trim().replace('\n', " ")));
            }
        }
    }
    let mut leaves = Vec::new();
    walk(
        "",
        &serde_yaml::to_value(merged).unwrap_or(serde_yaml::Value::Null),
        &mut leaves,
    );
    let mut own_leaves = Vec::new();
    walk(
        "",
        &serde_yaml::to_value(own).unwrap_or(serde_yaml::Value::Null),
        &mut own_leaves,
    );
    let own_set: HashSet<String> = own_leaves.into_iter().map(|(k, _)| k).collect();
    let base_name = base
        .and_then(|b| b.file_name())
        .map(|n| n.to_string_lossy().to_string())
        .unwrap_or_else(|| "base".into());
    leaves
        .into_iter()
        .map(|(field, value)| ParameterRow {
            origin: if own_set.contains(&field) {
                "experiment".into()
            } else {
                base_name.clone()
            },
            field,
            value,
        })
        .collect()
}

/// The parameter sections of a merged experiment, converted and checked (spec §1.3 for the pair).
fn convert_params(
    ctx: &Ctx,
    id: &str,
    p: RawParams,
) -> Result<(Parameters, MeshGeometry), InputError> {
    let pair = convert_pair(ctx, p.gear_pair.unwrap_or_default())?;
    let model = convert_model(ctx, p.model.unwrap_or_default())?;
    // The pair must be a valid standard pair (spec §1.3): one message naming the violated condition.
    let mesh = MeshGeometry::new(&pair, model.root_angle).map_err(|e| {
        let field = if e.to_string().starts_with("pinion") {
            "gear_pair.pinion"
        } else if e.to_string().starts_with("gear:") {
            "gear_pair.gear"
        } else {
            "gear_pair"
        };
        ctx.err(
            field,
            format!("experiment `{id}`: {e}"),
            Some("the paper's pair is 25/30 teeth, module 2 mm, 20°".into()),
        )
    })?;
    let crack_path = convert_crack_path(ctx, p.crack_path.unwrap_or_default())?;
    let operating = convert_operating(ctx, p.operating.unwrap_or_default(), &pair)?;
    let simulation = convert_simulation(ctx, p.simulation.unwrap_or_default(), &operating)?;
    let analysis = convert_analysis(ctx, p.analysis.unwrap_or_default(), &simulation)?;
    Ok((
        Parameters {
            pair,
            crack_path,
            operating,
            simulation,
            model,
            analysis,
        },
        mesh,
    ))
}

/// The base file shipped with the program, `experiments/base/paper.yaml`.
const PAPER_BASE: &str = include_str!("../../experiments/base/paper.yaml");

/// The paper's parameters: `experiments/base/paper.yaml` (compiled in), converted to SI.
pub(super) fn paper() -> Result<Parameters, InputError> {
    let ctx = Ctx {
        exp: Source {
            path: PathBuf::from("experiments/base/paper.yaml"),
            text: PAPER_BASE.to_string(),
        },
        base: None,
    };
    let raw: RawParams =
        serde_yaml::from_str(PAPER_BASE).map_err(|e| yaml_error(&ctx.exp.path, e))?;
    convert_params(&ctx, "paper", raw).map(|(p, _)| p)
}

fn convert(
    ctx: &Ctx,
    id: String,
    raw: RawExperiment,
    p: RawParams,
    parameters: Vec<ParameterRow>,
) -> Result<Experiment, InputError> {
    let (params, mesh) = convert_params(ctx, &id, p)?;
    let Parameters {
        pair,
        crack_path,
        operating,
        simulation,
        model,
        analysis,
    } = params;
    if raw.title.trim().is_empty() {
        return Err(ctx.err("title", "the title is empty", None));
    }
    let sweeps = convert_sweeps(ctx, &raw.sweeps, &pair, &crack_path)?;
    let outputs = convert_outputs(
        ctx,
        &raw.outputs,
        &sweeps,
        units::to_khz(simulation.sample_rate / 2.0),
    )?;
    let claims = convert_claims(
        ctx,
        &raw.claims,
        &sweeps,
        units::to_khz(simulation.sample_rate / 2.0),
    )?;
    let exp = Experiment {
        id,
        title: raw.title.trim().to_string(),
        description: raw.description.trim().to_string(),
        source: ctx.exp.path.clone(),
        pair,
        crack_path,
        operating,
        simulation,
        model,
        analysis,
        sweeps,
        outputs,
        claims,
        parameters,
    };
    super::physics_checks::check(ctx_adapter(ctx), &exp, &mesh)?;
    Ok(exp)
}

/// Lets the physics checks build located errors without seeing the private context.
fn ctx_adapter(ctx: &Ctx) -> impl Fn(&str, String, Option<String>) -> InputError + '_ {
    move |field, msg, hint| ctx.err(field, msg, hint)
}

fn convert_gear(ctx: &Ctx, g: RawGear, path: &str) -> Result<GearParams, InputError> {
    let f = |name: &str| format!("{path}.{name}");
    let teeth = ctx.req(g.teeth, &f("teeth"))?;
    ctx.check_int(
        teeth,
        &f("teeth"),
        5,
        1000,
        " (a standard 20° tooth needs at least 18)",
    )?;
    let bore = match g.bore_radius_mm {
        Some(v) => {
            ctx.check_num(v, &f("bore_radius_mm"), 0.0, 1e4, true)?;
            Some(units::mm(v))
        }
        None => None,
    };
    Ok(GearParams {
        teeth,
        fillet_radius: units::mm(ctx.num(
            g.fillet_radius_mm,
            &f("fillet_radius_mm"),
            0.0,
            100.0,
            true,
        )?),
        backup_ratio: ctx.num(g.backup_ratio, &f("backup_ratio"), 0.0, 100.0, true)?,
        bore_radius: bore,
        mass: ctx.num(g.mass_kg, &f("mass_kg"), 0.0, 1e6, true)?,
        inertia: ctx.num(g.inertia_kg_m2, &f("inertia_kg_m2"), 0.0, 1e6, true)?,
        profile_shift: 0.0,
    })
}

fn convert_pair(ctx: &Ctx, p: RawPair) -> Result<PairParams, InputError> {
    let f = |name: &str| format!("gear_pair.{name}");
    let module = units::mm(ctx.num(p.module_mm, &f("module_mm"), 0.0, 100.0, true)?);
    let pressure_angle = units::deg(ctx.num(
        p.pressure_angle_deg,
        &f("pressure_angle_deg"),
        10.0,
        35.0,
        false,
    )?);
    Ok(PairParams {
        module,
        pressure_angle,
        addendum_coefficient: ctx.num(
            p.addendum_coefficient,
            &f("addendum_coefficient"),
            0.0,
            2.0,
            true,
        )?,
        clearance_coefficient: ctx.num(
            p.clearance_coefficient,
            &f("clearance_coefficient"),
            0.0,
            1.0,
            true,
        )?,
        face_width: units::mm(ctx.num(p.face_width_mm, &f("face_width_mm"), 0.0, 1e4, true)?),
        youngs_modulus: ctx.num(
            p.youngs_modulus_pa,
            &f("youngs_modulus_pa"),
            0.0,
            1e13,
            true,
        )?,
        poisson_ratio: ctx.num(p.poisson_ratio, &f("poisson_ratio"), 0.0, 0.4999, false)?,
        pinion: convert_gear(ctx, p.pinion.unwrap_or_default(), "gear_pair.pinion")?,
        gear: convert_gear(ctx, p.gear.unwrap_or_default(), "gear_pair.gear")?,
        root_fillet: crate::params::RootFillet::Circular,
        rack_tip_radius_coefficient: crate::params::ISO53_RACK_TIP_RADIUS_COEFFICIENT,
    })
}

fn convert_crack_path(ctx: &Ctx, c: RawCrackPath) -> Result<CrackPathParams, InputError> {
    Ok(CrackPathParams {
        path_length: units::mm(ctx.num(
            c.path_length_mm,
            "crack_path.path_length_mm",
            0.0,
            100.0,
            true,
        )?),
        angle: units::deg(ctx.num(c.angle_deg, "crack_path.angle_deg", 0.0, 89.0, true)?),
    })
}

fn convert_operating(
    ctx: &Ctx,
    o: RawOperating,
    pair: &PairParams,
) -> Result<OperatingParams, InputError> {
    let f = |name: &str| format!("operating.{name}");
    let input_torque = ctx.num(o.input_torque_nm, &f("input_torque_nm"), 0.0, 1e6, true)?;
    let ratio = pair.gear.teeth as f64 / pair.pinion.teeth as f64;
    let balanced = input_torque * ratio;
    let load_torque = match o.load_torque_nm {
        Some(t) => {
            ctx.check_num(t, &f("load_torque_nm"), 0.0, 1e7, true)?;
            if (t - balanced).abs() > 0.01 * balanced {
                return Err(ctx.err(
                    &f("load_torque_nm"),
                    format!(
                        "{t} N m does not balance the input torque: the paper's fixed-speed model needs T2 = T1·Zg/Zp = {balanced:.4} N m (within 1 %)"
                    ),
                    Some(format!("set load_torque_nm to {balanced:.4}, or leave it out to use that value")),
                ));
            }
            t
        }
        None => balanced,
    };
    Ok(OperatingParams {
        input_torque,
        load_torque,
        shaft_frequency: ctx.num(
            o.shaft_frequency_hz,
            &f("shaft_frequency_hz"),
            0.0,
            1e4,
            true,
        )?,
        friction_coefficient: ctx.num(
            o.friction_coefficient,
            &f("friction_coefficient"),
            0.0,
            1.0,
            false,
        )?,
        bearing_stiffness: ctx.num(
            o.bearing_stiffness_n_per_m,
            &f("bearing_stiffness_n_per_m"),
            0.0,
            1e14,
            true,
        )?,
        bearing_damping: ctx.num(
            o.bearing_damping_n_s_per_m,
            &f("bearing_damping_n_s_per_m"),
            0.0,
            1e9,
            false,
        )?,
        mesh_damping: ctx.num(
            o.mesh_damping_n_s_per_m,
            &f("mesh_damping_n_s_per_m"),
            0.0,
            1e9,
            false,
        )?,
    })
}

/// Longest kept record (samples) and longest simulation (steps) a run accepts.
const MAX_KEPT_SAMPLES: f64 = 2e6;
const MAX_STEPS: f64 = 2e7;

fn convert_simulation(
    ctx: &Ctx,
    s: RawSimulation,
    op: &OperatingParams,
) -> Result<SimulationParams, InputError> {
    let f = |name: &str| format!("simulation.{name}");
    let sample_rate = ctx.num(s.sample_rate_hz, &f("sample_rate_hz"), 0.0, 1e8, true)?;
    let revolutions = ctx.req(s.revolutions, &f("revolutions"))?;
    ctx.check_int(revolutions, &f("revolutions"), 2, 100, "")?;
    let kept = ctx.req(s.kept_revolutions, &f("kept_revolutions"))?;
    if kept == 0 || kept >= revolutions {
        return Err(ctx.err(
            &f("kept_revolutions"),
            format!(
                "{kept} kept revolutions must be at least 1 and fewer than the {revolutions} simulated revolutions (the first ones carry the start-up transient)"
            ),
            Some(format!("valid range: [1, {}]", revolutions.saturating_sub(1).max(1))),
        ));
    }
    let per_rev = sample_rate / op.shaft_frequency;
    if (per_rev - per_rev.round()).abs() > 1e-6 * per_rev.max(1.0) {
        return Err(ctx.err(
            &f("sample_rate_hz"),
            format!(
                "{sample_rate} Hz gives {per_rev:.6} samples per pinion revolution at {} Hz; it must be a whole number so that the record is exactly periodic (spec §4.7, §5.2)",
                op.shaft_frequency
            ),
            Some(format!(
                "use a multiple of the shaft frequency, e.g. {} Hz",
                (per_rev.round().max(1.0)) * op.shaft_frequency
            )),
        ));
    }
    if per_rev * kept as f64 > MAX_KEPT_SAMPLES || per_rev * revolutions as f64 > MAX_STEPS {
        return Err(ctx.err(
            &f("sample_rate_hz"),
            format!(
                "{} samples per revolution × {revolutions} revolutions is too long a simulation",
                per_rev.round()
            ),
            Some(format!(
                "keep sample_rate_hz × revolutions / shaft frequency ≤ {MAX_STEPS:e} steps and the kept record ≤ {MAX_KEPT_SAMPLES:e} samples"
            )),
        ));
    }
    let snr_db = ctx.req(s.snr_db, &f("snr_db"))?;
    if snr_db.is_nan() || snr_db < -20.0 {
        return Err(ctx.err(
            &f("snr_db"),
            format!("{snr_db} dB is out of range"),
            Some("valid range: [-20, .inf]; .inf means no noise".into()),
        ));
    }
    let grid = ctx.req(s.stiffness_grid_points, &f("stiffness_grid_points"))?;
    ctx.check_int(grid, &f("stiffness_grid_points"), 11, 100_001, "")?;
    let phase = ctx.req(s.phase_offset_steps, &f("phase_offset_steps"))?;
    if !(0.0..1.0).contains(&phase) {
        return Err(ctx.err(
            &f("phase_offset_steps"),
            format!("{phase} is out of range"),
            Some("valid range: [0, 1), a fraction of one time step".into()),
        ));
    }
    Ok(SimulationParams {
        sample_rate,
        revolutions,
        kept_revolutions: kept,
        snr_db,
        seed: ctx.req(s.seed, &f("seed"))?,
        phase_offset: phase,
        stiffness_grid_points: grid as usize,
    })
}

fn convert_model(ctx: &Ctx, m: RawModel) -> Result<ModelOptions, InputError> {
    let f = |name: &str| format!("model.{name}");
    Ok(ModelOptions {
        crack_model: ctx.req(m.crack_model, &f("crack_model"))?,
        crack_orientation: ctx.req(m.crack_orientation, &f("crack_orientation"))?,
        uncut_sections: ctx.req(m.uncut_sections, &f("uncut_sections"))?,
        elasticity: ctx.req(m.elasticity, &f("elasticity"))?,
        root_angle: ctx.req(m.root_angle, &f("root_angle"))?,
        friction_load: ctx.req(m.friction_load, &f("friction_load"))?,
        angle_ratio: ctx.req(m.angle_ratio, &f("angle_ratio"))?,
        initial_conditions: ctx.req(m.initial_conditions, &f("initial_conditions"))?,
    })
}

fn check_band(
    ctx: &Ctx,
    band: [f64; 2],
    field: &str,
    nyquist_khz: f64,
) -> Result<[f64; 2], InputError> {
    if !(band[0] >= 0.0 && band[1] > band[0] && band[1] <= nyquist_khz) {
        return Err(ctx.err(
            field,
            format!("[{}, {}] kHz is not a valid band", band[0], band[1]),
            Some(format!(
                "give [low, high] with 0 ≤ low < high ≤ {nyquist_khz} kHz (the Nyquist frequency)"
            )),
        ));
    }
    Ok([units::khz(band[0]), units::khz(band[1])])
}

fn convert_analysis(
    ctx: &Ctx,
    a: RawAnalysis,
    sim: &SimulationParams,
) -> Result<AnalysisParams, InputError> {
    let nyq = units::to_khz(sim.sample_rate / 2.0);
    let band = ctx.req(a.spectrum_band_khz, "analysis.spectrum_band_khz")?;
    Ok(AnalysisParams {
        spectrum_band: check_band(ctx, band, "analysis.spectrum_band_khz", nyq)?,
        peak_prominence_ratio: ctx.num(
            a.peak_prominence_ratio,
            "analysis.peak_prominence_ratio",
            0.0,
            1.0,
            true,
        )?,
        condition_max_frequency: units::khz(ctx.num(
            a.condition_max_frequency_khz,
            "analysis.condition_max_frequency_khz",
            0.0,
            nyq,
            true,
        )?),
    })
}

fn fmt_num(v: f64) -> String {
    let s = format!("{v:.4}");
    let s = s.trim_end_matches('0').trim_end_matches('.');
    s.to_string()
}

fn check_id(ctx: &Ctx, id: &str, field: &str) -> Result<(), InputError> {
    if id.is_empty()
        || !id
            .chars()
            .all(|c| c.is_ascii_alphanumeric() || c == '-' || c == '_')
    {
        return Err(ctx.err(
            field,
            format!("`{id}` is not a valid id"),
            Some("use letters, digits, '-' and '_' only".into()),
        ));
    }
    Ok(())
}

fn convert_sweeps(
    ctx: &Ctx,
    raw: &[RawSweep],
    pair: &PairParams,
    crack: &CrackPathParams,
) -> Result<Vec<Sweep>, InputError> {
    let z = pair.pinion.teeth;
    let pl = crack.path_length;
    let mut out: Vec<Sweep> = Vec::new();
    for (i, s) in raw.iter().enumerate() {
        let base = format!("sweeps[{i}]");
        check_id(ctx, &s.id, &format!("{base}.id"))?;
        if out.iter().any(|o| o.id == s.id) {
            return Err(ctx.err(
                &format!("{base}.id"),
                format!("duplicate sweep id `{}`", s.id),
                None,
            ));
        }
        let given = [
            s.single_crack.is_some(),
            s.scenario.is_some(),
            s.cases.is_some(),
        ]
        .iter()
        .filter(|&&b| b)
        .count();
        if given != 1 {
            return Err(ctx.err(
                &base,
                "a sweep needs exactly one of `single_crack`, `scenario` or `cases`",
                Some(
                    "e.g. `scenario: {number: 2}` or `single_crack: {clp_percent: [0, 25, 45]}`"
                        .into(),
                ),
            ));
        }
        let clp = |v: f64, field: &str| -> Result<f64, InputError> {
            ctx.check_num(v, field, 0.0, 100.0, false)?;
            Ok(units::percent(v) * pl)
        };
        let (label, x_label, cases) = if let Some(sc) = &s.single_crack {
            let f = format!("{base}.single_crack");
            if sc.tooth < 1 || sc.tooth > z {
                return Err(ctx.err(
                    &format!("{f}.tooth"),
                    format!("tooth #{} does not exist", sc.tooth),
                    Some(format!("pinion teeth are numbered 1…{z}")),
                ));
            }
            if sc.clp_percent.first() != Some(&0.0) {
                return Err(ctx.err(
                    &format!("{f}.clp_percent"),
                    "the first CLP must be 0: case 0 is the healthy reference",
                    Some("e.g. [0, 5, 10, …, 45]".into()),
                ));
            }
            let mut cases = Vec::new();
            for (k, &v) in sc.clp_percent.iter().enumerate() {
                let q = clp(v, &format!("{f}.clp_percent[{k}]"))?;
                let mut state = CrackState::healthy(z);
                state.lengths[(sc.tooth - 1) as usize] = q;
                cases.push(Case {
                    label: if v == 0.0 {
                        "healthy".into()
                    } else {
                        format!("CLP {} %", fmt_num(v))
                    },
                    x: v,
                    cracks: state,
                });
            }
            (
                format!("Single crack on tooth #{}", sc.tooth),
                "CLP (%)".to_string(),
                cases,
            )
        } else if let Some(sc) = &s.scenario {
            let f = format!("{base}.scenario");
            match sc.number {
                1 | 2 => {
                    if sc.step_percent.is_some() || sc.cases.is_some() {
                        return Err(ctx.err(
                            &f,
                            "scenarios 1 and 2 take `clp_percent` and `max_cracked_teeth`",
                            Some("`step_percent` and `cases` belong to scenarios 3 and 4".into()),
                        ));
                    }
                    let v = sc.clp_percent.unwrap_or(30.0);
                    let q = clp(v, &format!("{f}.clp_percent"))?;
                    let n = sc.max_cracked_teeth.unwrap_or(7);
                    let spacing = if sc.number == 1 { 2 } else { 1 };
                    let last_tooth = 1 + spacing * n.saturating_sub(1);
                    if n < 1 || last_tooth > z {
                        return Err(ctx.err(
                            &format!("{f}.max_cracked_teeth"),
                            format!(
                                "{n} cracked teeth do not fit on {z} teeth in scenario {}",
                                sc.number
                            ),
                            Some(format!(
                                "valid range: [1, {}]",
                                if spacing == 2 { z.div_ceil(2) } else { z }
                            )),
                        ));
                    }
                    let cases = (0..=n)
                        .map(|k| {
                            let mut state = CrackState::healthy(z);
                            for j in 0..k {
                                state.lengths[(spacing * j) as usize] = q;
                            }
                            Case {
                                label: match k {
                                    0 => "healthy".into(),
                                    1 => "1 cracked tooth".into(),
                                    _ => format!("{k} cracked teeth"),
                                },
                                x: k as f64,
                                cracks: state,
                            }
                        })
                        .collect();
                    let kind = if sc.number == 1 {
                        "non-consecutive"
                    } else {
                        "consecutive"
                    };
                    (
                        format!(
                            "Scenario {}: CLP {} % on 1…{n} {kind} teeth",
                            sc.number,
                            fmt_num(v)
                        ),
                        "Number of cracked teeth".to_string(),
                        cases,
                    )
                }
                3 | 4 => {
                    if sc.clp_percent.is_some() || sc.max_cracked_teeth.is_some() {
                        return Err(ctx.err(
                            &f,
                            "scenarios 3 and 4 take `step_percent` and `cases`",
                            Some(
                                "`clp_percent` and `max_cracked_teeth` belong to scenarios 1 and 2"
                                    .into(),
                            ),
                        ));
                    }
                    let step = sc.step_percent.unwrap_or(3.0);
                    ctx.check_num(step, &format!("{f}.step_percent"), 0.0, 100.0, true)?;
                    let n = sc.cases.unwrap_or(10);
                    let spacing = if sc.number == 3 { 2 } else { 1 };
                    let last_tooth = 1 + spacing * n.saturating_sub(1);
                    if n < 1 || last_tooth > z || step * n as f64 > 100.0 {
                        return Err(ctx.err(&format!("{f}.cases"), format!("{n} cases do not fit scenario {} on {z} teeth with a {step} % step", sc.number), Some("the last case needs tooth #(1 + spacing·(cases−1)) ≤ Z and cases × step ≤ 100 %".into())));
                    }
                    let cases = (0..=n)
                        .map(|c| {
                            let mut state = CrackState::healthy(z);
                            // Tables 6–7: the k-th cracked tooth (k = 1…c) has CLP = step·(c − k + 1).
                            for k in 1..=c {
                                let tooth = 1 + spacing * (k - 1);
                                state.lengths[(tooth - 1) as usize] =
                                    units::percent(step * (c - k + 1) as f64) * pl;
                            }
                            Case {
                                label: if c == 0 {
                                    "Case (0) healthy".into()
                                } else {
                                    format!("Case ({c})")
                                },
                                x: c as f64,
                                cracks: state,
                            }
                        })
                        .collect();
                    let (kind, table) = if sc.number == 3 {
                        ("non-consecutive", "6")
                    } else {
                        ("consecutive", "7")
                    };
                    (
                        format!(
                            "Scenario {}: cracks of different lengths on {kind} teeth (Table {table})",
                            sc.number
                        ),
                        "Case".to_string(),
                        cases,
                    )
                }
                n => {
                    return Err(ctx.err(
                        &format!("{f}.number"),
                        format!("there is no scenario {n}"),
                        Some("the paper's scenarios are 1, 2, 3 and 4 (spec §3.4)".into()),
                    ));
                }
            }
        } else {
            let list = s.cases.as_deref().unwrap_or(&[]);
            let f = format!("{base}.cases");
            if list.is_empty() {
                return Err(ctx.err(
                    &f,
                    "the case list is empty",
                    Some("case 0 must be the healthy reference: `- {label: healthy}`".into()),
                ));
            }
            let mut cases = Vec::new();
            for (k, c) in list.iter().enumerate() {
                let cf = format!("{f}[{k}]");
                let mut state = CrackState::healthy(z);
                let mut seen = HashSet::new();
                for (j, cr) in c.cracks.iter().enumerate() {
                    let crf = format!("{cf}.cracks[{j}]");
                    if cr.tooth < 1 || cr.tooth > z {
                        return Err(ctx.err(
                            &format!("{crf}.tooth"),
                            format!("tooth #{} does not exist", cr.tooth),
                            Some(format!("pinion teeth are numbered 1…{z}")),
                        ));
                    }
                    if !seen.insert(cr.tooth) {
                        return Err(ctx.err(
                            &format!("{crf}.tooth"),
                            format!("tooth #{} is listed twice in this case", cr.tooth),
                            Some("give each cracked tooth once".into()),
                        ));
                    }
                    let q = match (cr.clp_percent, cr.crack_length_mm) {
                        (Some(v), None) => clp(v, &format!("{crf}.clp_percent"))?,
                        (None, Some(mm)) => {
                            ctx.check_num(
                                mm,
                                &format!("{crf}.crack_length_mm"),
                                0.0,
                                units::to_mm(pl),
                                false,
                            )?;
                            units::mm(mm)
                        }
                        _ => {
                            return Err(ctx.err(
                                &crf,
                                "give exactly one of `clp_percent` or `crack_length_mm`",
                                Some("e.g. `{tooth: 1, clp_percent: 25}`".into()),
                            ));
                        }
                    };
                    state.lengths[(cr.tooth - 1) as usize] = q;
                }
                if k == 0 && !state.is_healthy() {
                    return Err(ctx.err(&cf, "case 0 must be healthy: it is the reference of every residual and % change", Some("put `- {label: healthy}` first".into())));
                }
                if let Some(x) = c.x
                    && !x.is_finite()
                {
                    return Err(ctx.err(&format!("{cf}.x"), "x must be a finite number", None));
                }
                cases.push(Case {
                    label: c.label.clone().unwrap_or_else(|| {
                        if k == 0 {
                            "healthy".into()
                        } else {
                            format!("case {k}")
                        }
                    }),
                    x: c.x.unwrap_or(k as f64),
                    cracks: state,
                });
            }
            (s.id.clone(), "Case".to_string(), cases)
        };
        out.push(Sweep {
            id: s.id.clone(),
            label: s.label.clone().unwrap_or(label),
            x_label: s.x_label.clone().unwrap_or(x_label),
            cases,
        });
    }
    Ok(out)
}

/// Resolves sweep references and case indices for outputs and claims.
struct Refs<'a> {
    ctx: &'a Ctx,
    sweeps: &'a [Sweep],
}

impl Refs<'_> {
    fn sweep(&self, id: &str, field: &str) -> Result<usize, InputError> {
        self.sweeps.iter().position(|s| s.id == id).ok_or_else(|| {
            let names: Vec<&str> = self.sweeps.iter().map(|s| s.id.as_str()).collect();
            self.ctx.err(
                field,
                format!("no sweep has the id `{id}`"),
                Some(if names.is_empty() {
                    "define it under `sweeps:`".into()
                } else {
                    format!("defined sweeps: {}", names.join(", "))
                }),
            )
        })
    }

    fn sweeps(&self, ids: &[String], field: &str) -> Result<Vec<usize>, InputError> {
        if ids.is_empty() {
            return Err(self.ctx.err(field, "the list of sweeps is empty", None));
        }
        ids.iter()
            .enumerate()
            .map(|(i, id)| self.sweep(id, &format!("{field}[{i}]")))
            .collect()
    }

    fn case(&self, sweep: usize, case: usize, field: &str) -> Result<usize, InputError> {
        let n = self.sweeps[sweep].cases.len();
        if case >= n {
            return Err(self.ctx.err(
                field,
                format!("sweep `{}` has no case {case}", self.sweeps[sweep].id),
                Some(format!("cases are numbered 0…{}", n - 1)),
            ));
        }
        Ok(case)
    }

    fn range(
        &self,
        sweep: usize,
        from: Option<usize>,
        to: Option<usize>,
        field: &str,
    ) -> Result<(usize, usize), InputError> {
        let last = self.sweeps[sweep].cases.len() - 1;
        let a = self.case(sweep, from.unwrap_or(0), &format!("{field}.from_case"))?;
        let b = self.case(sweep, to.unwrap_or(last), &format!("{field}.to_case"))?;
        if b <= a {
            return Err(self.ctx.err(
                &format!("{field}.to_case"),
                format!("the case range {a}…{b} needs at least two cases"),
                Some(format!("cases are numbered 0…{last}")),
            ));
        }
        Ok((a, b))
    }

    fn indicator(&self, name: &str, field: &str) -> Result<Indicator, InputError> {
        Indicator::from_name(name).ok_or_else(|| {
            let valid = indicator_names();
            self.ctx.err(
                field,
                format!("unknown indicator `{name}`"),
                Some(hint_names(name, &valid)),
            )
        })
    }

    fn indicators(
        &self,
        names: &Option<Vec<String>>,
        field: &str,
    ) -> Result<Vec<Indicator>, InputError> {
        match names {
            None => Ok(Indicator::PAPER.to_vec()),
            Some(list) if list.is_empty() => Err(self.ctx.err(field, "the list is empty", None)),
            Some(list) => list
                .iter()
                .enumerate()
                .map(|(i, n)| self.indicator(n, &format!("{field}[{i}]")))
                .collect(),
        }
    }

    fn metric(&self, name: &str, field: &str) -> Result<Metric, InputError> {
        Ok(match name {
            "spectral_peak" => Metric::SpectralPeak,
            "min_mesh_force" => Metric::MinMeshForce,
            "kt_min" => Metric::KtMin,
            "kt_mean" => Metric::KtMean,
            "kt_max" => Metric::KtMax,
            "kt_max_drop" => Metric::KtMaxDrop,
            _ => {
                if let Some(i) = Indicator::from_name(name) {
                    Metric::Indicator(i)
                } else {
                    let mut valid = indicator_names();
                    valid.extend(METRIC_EXTRA);
                    return Err(self.ctx.err(
                        field,
                        format!("unknown metric `{name}`"),
                        Some(hint_names(name, &valid)),
                    ));
                }
            }
        })
    }

    fn metrics(&self, names: &[String], field: &str) -> Result<Vec<Metric>, InputError> {
        if names.is_empty() {
            return Err(self.ctx.err(field, "the list of metrics is empty", None));
        }
        names
            .iter()
            .enumerate()
            .map(|(i, n)| self.metric(n, &format!("{field}[{i}]")))
            .collect()
    }

    fn cases(&self, sweep: usize, cases: &[usize], field: &str) -> Result<Vec<usize>, InputError> {
        if cases.is_empty() {
            return Err(self.ctx.err(field, "the list of cases is empty", None));
        }
        cases
            .iter()
            .enumerate()
            .map(|(i, &c)| self.case(sweep, c, &format!("{field}[{i}]")))
            .collect()
    }
}

fn hint_names(given: &str, valid: &[&str]) -> String {
    match suggestion(given, valid) {
        Some(s) => format!("did you mean `{s}`? valid names: {}", valid.join(", ")),
        None => format!("valid names: {}", valid.join(", ")),
    }
}

fn crack_fractions(ctx: &Ctx, v: &[f64], field: &str) -> Result<Vec<f64>, InputError> {
    if v.is_empty() {
        return Err(ctx.err(field, "the list is empty", None));
    }
    v.iter()
        .enumerate()
        .map(|(i, &p)| {
            ctx.check_num(p, &format!("{field}[{i}]"), 0.0, 100.0, false)?;
            Ok(units::percent(p))
        })
        .collect()
}

fn convert_outputs(
    ctx: &Ctx,
    raw: &[RawOutput],
    sweeps: &[Sweep],
    nyq: f64,
) -> Result<Vec<Output>, InputError> {
    let r = Refs { ctx, sweeps };
    if raw.is_empty() {
        return Err(ctx.err(
            "outputs",
            "an experiment needs at least one output",
            Some("see docs/experiments.md for the output kinds".into()),
        ));
    }
    let mut out: Vec<Output> = Vec::new();
    for (i, o) in raw.iter().enumerate() {
        let f = |name: &str| format!("outputs[{i}].{name}");
        let (id, paper_figure, paper_table, title, kind) = match o {
            RawOutput::ToothDrawing {
                id,
                paper_figure,
                title,
                clp_percent,
            } => {
                let fr = crack_fractions(
                    ctx,
                    clp_percent.as_deref().unwrap_or(&[0.0, 30.0, 50.0, 80.0]),
                    &f("clp_percent"),
                )?;
                (
                    id,
                    paper_figure,
                    &None,
                    title,
                    OutputKind::ToothDrawing {
                        crack_fractions: fr,
                    },
                )
            }
            RawOutput::ContactPoints {
                id,
                paper_figure,
                paper_table,
                title,
                angle_steps,
            } => {
                let steps = angle_steps.unwrap_or(36_000);
                ctx.check_int(
                    steps,
                    &f("angle_steps"),
                    100,
                    10_000_000,
                    " steps per revolution",
                )?;
                (
                    id,
                    paper_figure,
                    paper_table,
                    title,
                    OutputKind::ContactPoints { angle_steps: steps },
                )
            }
            RawOutput::ContactRatioStudy {
                id,
                paper_figure,
                paper_table,
                title,
                pinion_teeth,
                gear_ratios,
                step_margin,
            } => {
                if pinion_teeth.is_empty() || gear_ratios.is_empty() {
                    return Err(ctx.err(
                        &f("pinion_teeth"),
                        "pinion_teeth and gear_ratios must not be empty",
                        None,
                    ));
                }
                for (k, &zp) in pinion_teeth.iter().enumerate() {
                    ctx.check_int(zp, &format!("{}[{k}]", f("pinion_teeth")), 5, 1000, "")?;
                }
                for (k, &u) in gear_ratios.iter().enumerate() {
                    ctx.check_int(u, &format!("{}[{k}]", f("gear_ratios")), 1, 50, "")?;
                }
                if let Some(m) = step_margin {
                    ctx.check_num(*m, &f("step_margin"), 1.0, 100.0, false)?;
                }
                (
                    id,
                    paper_figure,
                    paper_table,
                    title,
                    OutputKind::ContactRatioStudy {
                        pinion_teeth: pinion_teeth.clone(),
                        gear_ratios: gear_ratios.clone(),
                        step_margin: *step_margin,
                    },
                )
            }
            RawOutput::StiffnessRatio {
                id,
                paper_figure,
                paper_table,
                title,
                clp_percent,
                positions,
                fit_degree,
                normalise,
            } => {
                let fr = crack_fractions(ctx, clp_percent, &f("clp_percent"))?;
                let n = positions.unwrap_or(9);
                ctx.check_int(n, &f("positions"), 2, 1000, "")?;
                let d = fit_degree.unwrap_or(6);
                if d >= n || d > 12 {
                    return Err(ctx.err(
                        &f("fit_degree"),
                        format!(
                            "a degree-{d} fit needs more than {d} positions and at most degree 12"
                        ),
                        Some(format!("valid range: [0, {}]", (n - 1).min(12))),
                    ));
                }
                (
                    id,
                    paper_figure,
                    paper_table,
                    title,
                    OutputKind::StiffnessRatio {
                        crack_fractions: fr,
                        positions: n,
                        fit_degree: d,
                        normalise: normalise.unwrap_or(RatioNormalisation::Healthy),
                    },
                )
            }
            RawOutput::MeshStiffness {
                id,
                paper_figure,
                title,
                sweep,
                cases,
                x_axis,
                range,
            } => {
                let s = r.sweep(sweep, &f("sweep"))?;
                let cs = r.cases(s, cases, &f("cases"))?;
                let axis = x_axis.unwrap_or(StiffnessAxis::AngleDeg);
                let range = match range {
                    Some([a, b]) if *a >= 0.0 && b > a && b.is_finite() => Some(match axis {
                        StiffnessAxis::AngleDeg => [units::deg(*a), units::deg(*b)],
                        StiffnessAxis::TimeMs => [units::ms(*a), units::ms(*b)],
                    }),
                    Some(_) => {
                        return Err(ctx.err(
                            &f("range"),
                            "the range must be [low, high] with 0 ≤ low < high",
                            Some("in degrees for x_axis angle_deg, in ms for time_ms".into()),
                        ));
                    }
                    None => None,
                };
                (
                    id,
                    paper_figure,
                    &None,
                    title,
                    OutputKind::MeshStiffness {
                        sweep: s,
                        cases: cs,
                        x_axis: axis,
                        range,
                    },
                )
            }
            RawOutput::StiffnessSummary {
                id,
                paper_table,
                title,
                sweeps: ids,
            } => (
                id,
                &None,
                paper_table,
                title,
                OutputKind::StiffnessSummary {
                    sweeps: r.sweeps(ids, &f("sweeps"))?,
                },
            ),
            RawOutput::CrackCases {
                id,
                paper_table,
                title,
                sweep,
            } => (
                id,
                &None,
                paper_table,
                title,
                OutputKind::CrackCases {
                    sweep: r.sweep(sweep, &f("sweep"))?,
                },
            ),
            RawOutput::NaturalFrequencies {
                id,
                paper_table,
                title,
            } => (
                id,
                &None,
                paper_table,
                title,
                OutputKind::NaturalFrequencies,
            ),
            RawOutput::DynamicsSummary {
                id,
                paper_table,
                title,
                sweeps: ids,
            } => (
                id,
                &None,
                paper_table,
                title,
                OutputKind::DynamicsSummary {
                    sweeps: r.sweeps(ids, &f("sweeps"))?,
                },
            ),
            RawOutput::TimeSignal {
                id,
                paper_figure,
                title,
                sweep,
                case,
                signal,
            } => {
                let s = r.sweep(sweep, &f("sweep"))?;
                (
                    id,
                    paper_figure,
                    &None,
                    title,
                    OutputKind::TimeSignal {
                        sweep: s,
                        case: r.case(s, *case, &f("case"))?,
                        signal: *signal,
                    },
                )
            }
            RawOutput::IndicatorTrend {
                id,
                paper_figure,
                paper_table,
                title,
                sweep,
                signal,
                quantity,
                indicators,
            } => {
                let s = r.sweep(sweep, &f("sweep"))?;
                (
                    id,
                    paper_figure,
                    paper_table,
                    title,
                    OutputKind::IndicatorTrend {
                        sweep: s,
                        signal: *signal,
                        quantity: *quantity,
                        indicators: r.indicators(indicators, &f("indicators"))?,
                    },
                )
            }
            RawOutput::Spectrum {
                id,
                paper_figure,
                title,
                sweep,
                case,
                signal,
                band_khz,
                label_peaks,
                count_peaks_khz,
            } => {
                let s = r.sweep(sweep, &f("sweep"))?;
                let band = check_band(ctx, band_khz.unwrap_or([0.0, 20.0]), &f("band_khz"), nyq)?;
                let count = match count_peaks_khz {
                    Some(b) => Some(check_band(ctx, *b, &f("count_peaks_khz"), nyq)?),
                    None => None,
                };
                let lp = label_peaks.unwrap_or(0);
                ctx.check_int(lp, &f("label_peaks"), 0, 50, "")?;
                (
                    id,
                    paper_figure,
                    &None,
                    title,
                    OutputKind::Spectrum {
                        sweep: s,
                        case: r.case(s, *case, &f("case"))?,
                        signal: *signal,
                        band,
                        label_peaks: lp,
                        count_band: count,
                    },
                )
            }
            RawOutput::SpectralPeakTrend {
                id,
                paper_figure,
                paper_table,
                title,
                sweeps: ids,
                signal,
                quantity,
                fit_degree,
            } => {
                let ss = r.sweeps(ids, &f("sweeps"))?;
                if let Some(d) = fit_degree {
                    let min_cases =
                        ss.iter().map(|&s| sweeps[s].cases.len()).min().unwrap_or(0) as u32;
                    if *d >= min_cases {
                        return Err(ctx.err(
                            &f("fit_degree"),
                            format!("a degree-{d} fit needs more than {d} cases"),
                            Some(format!("valid range: [1, {}]", min_cases.saturating_sub(1))),
                        ));
                    }
                }
                (
                    id,
                    paper_figure,
                    paper_table,
                    title,
                    OutputKind::SpectralPeakTrend {
                        sweeps: ss,
                        signal: *signal,
                        quantity: *quantity,
                        fit_degree: *fit_degree,
                    },
                )
            }
            RawOutput::ConditionTrend {
                id,
                paper_table,
                title,
                sweeps: ids,
                indicators,
                quantity,
            } => {
                let ss = r.sweeps(ids, &f("sweeps"))?;
                let names: Vec<String> = match indicators {
                    None => CONDITION_INDICATORS.iter().map(|s| s.to_string()).collect(),
                    Some(list) => {
                        for (k, n) in list.iter().enumerate() {
                            if !CONDITION_INDICATORS.contains(&n.as_str()) {
                                return Err(ctx.err(
                                    &format!("{}[{k}]", f("indicators")),
                                    format!("unknown condition indicator `{n}`"),
                                    Some(hint_names(n, &CONDITION_INDICATORS)),
                                ));
                            }
                        }
                        list.clone()
                    }
                };
                (
                    id,
                    &None,
                    paper_table,
                    title,
                    OutputKind::ConditionTrend {
                        sweeps: ss,
                        indicators: names,
                        quantity: *quantity,
                    },
                )
            }
            RawOutput::NoiseSensitivity {
                id,
                paper_figure,
                title,
                sweep,
                signal,
                quantity,
                seeds,
                indicators,
            } => {
                let s = r.sweep(sweep, &f("sweep"))?;
                ctx.check_int(*seeds, &f("seeds"), 2, 1000, "")?;
                (
                    id,
                    paper_figure,
                    &None,
                    title,
                    OutputKind::NoiseSensitivity {
                        sweep: s,
                        signal: *signal,
                        quantity: *quantity,
                        seeds: *seeds,
                        indicators: r.indicators(indicators, &f("indicators"))?,
                    },
                )
            }
        };
        check_id(ctx, id, &f("id"))?;
        if out.iter().any(|x| &x.id == id) {
            return Err(ctx.err(
                &f("id"),
                format!("duplicate output id `{id}`"),
                Some("every output needs its own id: it names the figure files".into()),
            ));
        }
        out.push(Output {
            id: id.clone(),
            paper_figure: paper_figure.clone(),
            paper_table: paper_table.clone(),
            title: title.clone(),
            kind,
        });
    }
    Ok(out)
}

fn tolerance(ctx: &Ctx, v: Option<f64>, field: &str) -> Result<f64, InputError> {
    let t = v.unwrap_or(0.0);
    ctx.check_num(t, field, 0.0, 1e6, false)?;
    Ok(units::percent(t))
}

fn convert_claims(
    ctx: &Ctx,
    raw: &[RawClaim],
    sweeps: &[Sweep],
    nyq: f64,
) -> Result<Vec<ClaimSpec>, InputError> {
    let r = Refs { ctx, sweeps };
    let mut out: Vec<ClaimSpec> = Vec::new();
    let sig = |s: &Option<SignalKind>| s.unwrap_or(SignalKind::Residual);
    for (i, c) in raw.iter().enumerate() {
        let f = |name: &str| format!("claims[{i}].{name}");
        let mut push = |id: &String,
                        statement: &String,
                        paper_figure: &Option<String>,
                        paper_value: String,
                        check: Check|
         -> Result<(), InputError> {
            check_id(ctx, id, &f("id"))?;
            if out.iter().any(|x| &x.id == id) {
                return Err(ctx.err(&f("id"), format!("duplicate claim id `{id}`"), None));
            }
            out.push(ClaimSpec {
                id: id.clone(),
                statement: statement.trim().to_string(),
                paper_figure: paper_figure.clone(),
                paper_value,
                check,
            });
            Ok(())
        };
        let pv =
            |v: &Option<String>, default: &str| v.clone().unwrap_or_else(|| default.to_string());
        match c {
            RawClaim::Monotonic {
                id,
                statement,
                paper_figure,
                paper_value,
                sweep,
                signal,
                metrics,
                direction,
                from_case,
                to_case,
                tolerance_percent,
            } => {
                let s = r.sweep(sweep, &f("sweep"))?;
                let (a, b) = r.range(s, *from_case, *to_case, &format!("claims[{i}]"))?;
                let word = if *direction == Direction::Increasing {
                    "rise"
                } else {
                    "fall"
                };
                push(
                    id,
                    statement,
                    paper_figure,
                    pv(paper_value, &format!("{} {word}", metrics.join(", "))),
                    Check::Monotonic {
                        sweep: s,
                        signal: sig(signal),
                        metrics: r.metrics(metrics, &f("metrics"))?,
                        direction: *direction,
                        from_case: a,
                        to_case: b,
                        tolerance: tolerance(ctx, *tolerance_percent, &f("tolerance_percent"))?,
                    },
                )?;
            }
            RawClaim::Values {
                id,
                statement,
                paper_figure,
                sweep,
                case,
                signal,
                quantity,
                expected,
                tolerance_percent,
            } => {
                let s = r.sweep(sweep, &f("sweep"))?;
                let cs = r.case(s, *case, &f("case"))?;
                let q = quantity.unwrap_or(Quantity::Value);
                let tol = tolerance(ctx, Some(*tolerance_percent), &f("tolerance_percent"))?;
                if expected.is_empty() {
                    return Err(ctx.err(
                        &f("expected"),
                        "no expected values",
                        Some("e.g. `expected: {ku: 34.14, rms_m: 2.82e-7}`".into()),
                    ));
                }
                let mut items: Vec<(String, Metric, f64)> = Vec::new();
                for (name, &v) in expected {
                    let field = format!("{}.{name}", f("expected"));
                    // dimensional values carry their unit in the name (`peak_m`), ratios do not
                    let candidates = [
                        name.as_str(),
                        name.strip_suffix("_n_per_m").unwrap_or(""),
                        name.strip_suffix("_percent").unwrap_or(""),
                        name.strip_suffix("_m").unwrap_or(""),
                        name.strip_suffix("_n").unwrap_or(""),
                    ];
                    let metric = candidates
                        .iter()
                        .filter(|c| !c.is_empty())
                        .find_map(|c| r.metric(c, &field).ok());
                    let Some(metric) = metric else {
                        return Err(r.metric(name, &field).unwrap_err());
                    };
                    let suffix = metric.unit_suffix().filter(|_| q == Quantity::Value);
                    let want = format!("{}{}", metric.name(), suffix.unwrap_or(""));
                    if *name != want {
                        return Err(ctx.err(&field, format!("`{name}` is not the name of this value"), Some(match suffix {
                            Some(u) => format!("a dimensional value carries its SI unit: write `{want}` (unit {u})"),
                            None => format!("write `{want}`: a {} has no unit", if q == Quantity::Value { "ratio" } else { "relative quantity" }),
                        })));
                    }
                    if !v.is_finite() {
                        return Err(ctx.err(
                            &field,
                            "the expected value must be a finite number",
                            None,
                        ));
                    }
                    items.push((name.clone(), metric, v));
                }
                let order = |m: &Metric| match m {
                    Metric::Indicator(i) => Indicator::ALL.iter().position(|x| x == i).unwrap_or(0),
                    _ => 100,
                };
                items.sort_by_key(|(_, m, _)| order(m));
                for (name, metric, v) in items {
                    let label = match metric {
                        Metric::Indicator(i) => i.label().to_string(),
                        other => other.name(),
                    };
                    push(
                        &format!("{id}-{}", metric.name()),
                        &format!("{statement} — {label}"),
                        paper_figure,
                        format!("{name} = {v}"),
                        Check::Value {
                            sweep: s,
                            case: cs,
                            signal: sig(signal),
                            metric,
                            quantity: q,
                            expected: v,
                            tolerance: tol,
                        },
                    )?;
                }
            }
            RawClaim::Scalar {
                id,
                statement,
                paper_figure,
                metric,
                expected,
                tolerance_percent,
                at_most,
            } => {
                let m = match metric.as_str() {
                    "contact_ratio" => ScalarMetric::ContactRatio,
                    "contact_ratio_formula" => ScalarMetric::ContactRatioFormula,
                    "contact_ratio_study_max_error_percent" => {
                        ScalarMetric::ContactRatioStudyMaxErrorPercent
                    }
                    other => {
                        return Err(ctx.err(
                            &f("metric"),
                            format!("unknown scalar metric `{other}`"),
                            Some(hint_names(other, &SCALAR_METRICS)),
                        ));
                    }
                };
                if expected.is_some() == at_most.is_some() {
                    return Err(ctx.err(
                        &f("expected"),
                        "give either `expected` (with `tolerance_percent`) or `at_most`",
                        None,
                    ));
                }
                let value = match (expected, at_most) {
                    (Some(e), _) => format!("{e}"),
                    (_, Some(b)) => format!("≤ {b}"),
                    _ => String::new(),
                };
                let tol = match tolerance_percent {
                    Some(_) => Some(tolerance(ctx, *tolerance_percent, &f("tolerance_percent"))?),
                    None => None,
                };
                push(
                    id,
                    statement,
                    paper_figure,
                    value,
                    Check::Scalar {
                        metric: m,
                        expected: *expected,
                        tolerance: tol,
                        at_most: *at_most,
                    },
                )?;
            }
            RawClaim::Ranking {
                id,
                statement,
                paper_figure,
                paper_value,
                sweep,
                signal,
                quantity,
                candidates,
                expected,
                rank,
                aggregate,
                from_case,
                to_case,
            } => {
                let s = r.sweep(sweep, &f("sweep"))?;
                let last = sweeps[s].cases.len() - 1;
                let a = r.case(s, from_case.unwrap_or(1), &f("from_case"))?;
                let b = r.case(s, to_case.unwrap_or(last), &f("to_case"))?;
                if b < a {
                    return Err(ctx.err(&f("to_case"), "to_case is before from_case", None));
                }
                let cands = r.metrics(candidates, &f("candidates"))?;
                let exp = r.metric(expected, &f("expected"))?;
                if !cands.contains(&exp) {
                    return Err(ctx.err(
                        &f("expected"),
                        format!("`{expected}` is not among the candidates"),
                        Some("list it in `candidates`".into()),
                    ));
                }
                let word = if *rank == Rank::Largest {
                    "most"
                } else {
                    "least"
                };
                push(
                    id,
                    statement,
                    paper_figure,
                    pv(paper_value, &format!("{expected} is the {word} sensitive")),
                    Check::Ranking {
                        sweep: s,
                        signal: sig(signal),
                        quantity: quantity.unwrap_or(Quantity::PercentChange),
                        candidates: cands,
                        expected: exp,
                        rank: *rank,
                        aggregate: aggregate.unwrap_or(Aggregate::EachCase),
                        from_case: a,
                        to_case: b,
                    },
                )?;
            }
            RawClaim::Constant {
                id,
                statement,
                paper_figure,
                paper_value,
                sweep,
                signal,
                metric,
                from_case,
                to_case,
                tolerance_percent,
            } => {
                let s = r.sweep(sweep, &f("sweep"))?;
                let (a, b) = r.range(s, *from_case, *to_case, &format!("claims[{i}]"))?;
                push(
                    id,
                    statement,
                    paper_figure,
                    pv(paper_value, &format!("{metric} constant")),
                    Check::Constant {
                        sweep: s,
                        signal: sig(signal),
                        metric: r.metric(metric, &f("metric"))?,
                        from_case: a,
                        to_case: b,
                        tolerance: tolerance(
                            ctx,
                            Some(*tolerance_percent),
                            &f("tolerance_percent"),
                        )?,
                    },
                )?;
            }
            RawClaim::Fit {
                id,
                statement,
                paper_figure,
                paper_value,
                sweep,
                signal,
                metric,
                quantity,
                degree,
                min_r2,
                from_case,
            } => {
                let s = r.sweep(sweep, &f("sweep"))?;
                let a = r.case(s, from_case.unwrap_or(0), &f("from_case"))?;
                let n = sweeps[s].cases.len() - a;
                if *degree as usize + 1 >= n {
                    return Err(ctx.err(
                        &f("degree"),
                        format!("a degree-{degree} fit over {n} cases proves nothing"),
                        Some(format!("use a degree below {}", n.saturating_sub(1))),
                    ));
                }
                ctx.check_num(*min_r2, &f("min_r2"), 0.0, 1.0, false)?;
                push(
                    id,
                    statement,
                    paper_figure,
                    pv(paper_value, &format!("degree-{degree} trend")),
                    Check::Fit {
                        sweep: s,
                        signal: sig(signal),
                        metric: r.metric(metric, &f("metric"))?,
                        quantity: quantity.unwrap_or(Quantity::PercentChange),
                        degree: *degree,
                        min_r2: *min_r2,
                        from_case: a,
                    },
                )?;
            }
            RawClaim::Slope {
                id,
                statement,
                paper_figure,
                paper_value,
                steeper,
                than,
                signal,
                metric,
                quantity,
            } => {
                let a = r.sweep(steeper, &f("steeper"))?;
                let b = r.sweep(than, &f("than"))?;
                push(
                    id,
                    statement,
                    paper_figure,
                    pv(paper_value, &format!("{steeper} steeper than {than}")),
                    Check::Slope {
                        steeper: a,
                        than: b,
                        signal: sig(signal),
                        metric: r.metric(metric, &f("metric"))?,
                        quantity: quantity.unwrap_or(Quantity::PercentChange),
                    },
                )?;
            }
            RawClaim::Compare {
                id,
                statement,
                paper_figure,
                paper_value,
                left,
                right,
                relation,
                signal,
                metric,
                cases,
            } => {
                let a = r.sweep(left, &f("left"))?;
                let b = r.sweep(right, &f("right"))?;
                let cs = r.cases(a, cases, &f("cases"))?;
                r.cases(b, cases, &f("cases"))?;
                push(
                    id,
                    statement,
                    paper_figure,
                    pv(
                        paper_value,
                        &format!(
                            "{left} {} {right}",
                            if *relation == Relation::Greater {
                                ">"
                            } else {
                                "<"
                            }
                        ),
                    ),
                    Check::Compare {
                        left: a,
                        right: b,
                        relation: *relation,
                        signal: sig(signal),
                        metric: r.metric(metric, &f("metric"))?,
                        cases: cs,
                    },
                )?;
            }
            RawClaim::VersusHealthy {
                id,
                statement,
                paper_figure,
                paper_value,
                sweep,
                signal,
                metrics,
                cases,
                relation,
            } => {
                let s = r.sweep(sweep, &f("sweep"))?;
                let cs = r.cases(s, cases, &f("cases"))?;
                push(
                    id,
                    statement,
                    paper_figure,
                    pv(
                        paper_value,
                        &format!(
                            "{} {} healthy",
                            metrics.join(", "),
                            if *relation == Relation::Greater {
                                "above"
                            } else {
                                "below"
                            }
                        ),
                    ),
                    Check::VersusHealthy {
                        sweep: s,
                        signal: sig(signal),
                        metrics: r.metrics(metrics, &f("metrics"))?,
                        cases: cs,
                        relation: *relation,
                    },
                )?;
            }
            RawClaim::RiseThenFall {
                id,
                statement,
                paper_figure,
                paper_value,
                sweep,
                signal,
                metrics,
                from_case,
            } => {
                let s = r.sweep(sweep, &f("sweep"))?;
                let a = r.case(s, from_case.unwrap_or(0), &f("from_case"))?;
                if sweeps[s].cases.len() - a < 3 {
                    return Err(ctx.err(
                        &f("from_case"),
                        "rise-then-fall needs at least three cases",
                        None,
                    ));
                }
                push(
                    id,
                    statement,
                    paper_figure,
                    pv(
                        paper_value,
                        &format!("{} rise, then fall", metrics.join(", ")),
                    ),
                    Check::RiseThenFall {
                        sweep: s,
                        signal: sig(signal),
                        metrics: r.metrics(metrics, &f("metrics"))?,
                        from_case: a,
                    },
                )?;
            }
            RawClaim::PeakCount {
                id,
                statement,
                paper_figure,
                paper_value,
                sweep,
                signal,
                band_khz,
                cases,
            } => {
                let s = r.sweep(sweep, &f("sweep"))?;
                let band = check_band(ctx, *band_khz, &f("band_khz"), nyq)?;
                push(
                    id,
                    statement,
                    paper_figure,
                    pv(paper_value, "peaks = cracked teeth"),
                    Check::PeakCount {
                        sweep: s,
                        signal: sig(signal),
                        band,
                        cases: r.cases(s, cases, &f("cases"))?,
                    },
                )?;
            }
        }
    }
    Ok(out)
}
