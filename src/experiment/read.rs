//! Reading an experiment file: YAML parsing, merging over the base file, and locating errors
//! (file:line:column of a field path).

use super::locate::locate;
use super::raw::*;
use super::*;
use crate::units;
use std::collections::HashSet;
use std::path::{Path, PathBuf};

/// Where the text of a file and its name are, for locating fields.
#[derive(Debug, Clone, PartialEq)]
pub(super) struct Source {
    pub(super) path: PathBuf,
    pub(super) text: String,
}

/// The texts of an experiment file and of its base file, to turn a field path into a position.
#[derive(Debug, Clone, PartialEq)]
pub(super) struct Locator {
    pub(super) exp: Source,
    pub(super) base: Option<Source>,
}

impl Locator {
    /// An error at `field`, located in the experiment if it sets the field, else in the base file.
    pub(super) fn err(
        &self,
        field: &str,
        message: impl Into<String>,
        hint: Option<String>,
    ) -> InputError {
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

    pub(super) fn req<T>(&self, v: Option<T>, field: &str) -> Result<T, InputError> {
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
    pub(super) fn num(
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

    pub(super) fn check_num(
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
    pub(super) fn check_int(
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

    /// A frequency band in kHz, converted to Hz, below the Nyquist frequency.
    pub(super) fn check_band(
        &self,
        band: [f64; 2],
        field: &str,
        nyquist_khz: f64,
    ) -> Result<[f64; 2], InputError> {
        if !(band[0] >= 0.0 && band[1] > band[0] && band[1] <= nyquist_khz) {
            return Err(self.err(
                field,
                format!("[{}, {}] kHz is not a valid band", band[0], band[1]),
                Some(format!(
                    "give [low, high] with 0 ≤ low < high ≤ {nyquist_khz} kHz (the Nyquist frequency)"
                )),
            ));
        }
        Ok([units::khz(band[0]), units::khz(band[1])])
    }

    /// An id of letters, digits, '-' and '_'.
    pub(super) fn check_id(&self, id: &str, field: &str) -> Result<(), InputError> {
        if id.is_empty()
            || !id
                .chars()
                .all(|c| c.is_ascii_alphanumeric() || c == '-' || c == '_')
        {
            return Err(self.err(
                field,
                format!("`{id}` is not a valid id"),
                Some("use letters, digits, '-' and '_' only".into()),
            ));
        }
        Ok(())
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
pub(super) fn suggestion(given: &str, valid: &[&str]) -> Option<String> {
    valid
        .iter()
        .map(|v| (strsim::levenshtein(given, v), *v))
        .filter(|(d, v)| *d <= (v.len() / 3).max(2))
        .min()
        .map(|(_, v)| v.to_string())
}

pub(super) fn yaml_error(path: &Path, e: serde_yaml::Error) -> InputError {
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

/// "did you mean `x`? valid names: …" for a name not among `valid`.
pub fn hint_names(given: &str, valid: &[&str]) -> String {
    match suggestion(given, valid) {
        Some(s) => format!("did you mean `{s}`? valid names: {}", valid.join(", ")),
        None => format!("valid names: {}", valid.join(", ")),
    }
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
                let ctx = Locator {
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
    let ctx = Locator {
        exp: exp_src,
        base: base_src,
    };
    let own = raw.params();
    let merged = own.clone().merge(base_raw);
    let parameters = parameter_rows(&own, &merged, ctx.base.as_ref().map(|b| &b.path));
    convert(ctx, id, raw, merged, parameters)
}

/// Every leaf of the merged parameters, with its origin.
fn parameter_rows(own: &RawParams, merged: &RawParams, base: Option<&PathBuf>) -> Vec<InputValue> {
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
        .map(|(field, value)| InputValue {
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

/// The base file shipped with the program, `experiments/base/paper.yaml`.
const PAPER_BASE: &str = include_str!("../../experiments/base/paper.yaml");

/// The paper's parameters: `experiments/base/paper.yaml` (compiled in), converted to SI.
pub(super) fn paper() -> Result<Parameters, InputError> {
    let ctx = Locator {
        exp: Source {
            path: PathBuf::from("experiments/base/paper.yaml"),
            text: PAPER_BASE.to_string(),
        },
        base: None,
    };
    let raw: RawParams =
        serde_yaml::from_str(PAPER_BASE).map_err(|e| yaml_error(&ctx.exp.path, e))?;
    params::convert_params(&ctx, raw)
}

fn convert(
    ctx: Locator,
    id: String,
    raw: RawExperiment,
    p: RawParams,
    parameters: Vec<InputValue>,
) -> Result<Experiment, InputError> {
    let Parameters {
        pair,
        crack_path,
        operating,
        simulation,
        model,
        analysis,
    } = params::convert_params(&ctx, p)?;
    if raw.title.trim().is_empty() {
        return Err(ctx.err("title", "the title is empty", None));
    }
    let sweeps = sweeps::convert_sweeps(&ctx, &raw.sweeps, &pair, &crack_path)?;
    if raw.outputs.is_empty() {
        return Err(ctx.err(
            "outputs",
            "an experiment needs at least one output",
            Some("see docs/experiments.md for the output kinds".into()),
        ));
    }
    let outputs = items(&ctx, "outputs", raw.outputs)?;
    let claims = items(&ctx, "claims", raw.claims)?;
    Ok(Experiment {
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
        locator: ctx,
    })
}

/// The items of `outputs:` or `claims:`: each a mapping with a string `kind`.
fn items(
    ctx: &Locator,
    list: &str,
    values: Vec<serde_yaml::Value>,
) -> Result<Vec<Item>, InputError> {
    values
        .into_iter()
        .enumerate()
        .map(|(i, v)| {
            let field = format!("{list}[{i}]");
            let serde_yaml::Value::Mapping(mut body) = v else {
                return Err(ctx.err(
                    &field,
                    "expected a mapping with a `kind` field",
                    Some("e.g. `- {kind: time_signal, id: a, sweep: clp, case: 1, signal: residual}`".into()),
                ));
            };
            let kind = match body.remove("kind") {
                Some(serde_yaml::Value::String(k)) => k,
                Some(_) => {
                    return Err(ctx.err(
                        &format!("{field}.kind"),
                        "the kind must be a name",
                        Some("see docs/experiments.md for the kinds".into()),
                    ));
                }
                None => {
                    return Err(ctx.err(
                        &field,
                        "missing field `kind`",
                        Some("see docs/experiments.md for the kinds".into()),
                    ));
                }
            };
            Ok(Item { field, kind, body })
        })
        .collect()
}
