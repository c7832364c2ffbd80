//! Reading an experiment file: YAML parsing, merging over the base file, and locating errors
//! (file:line:column of a field path).

use super::error::{InputError, InputProblem};
use super::locator::{Locator, Source, suggestion};
use super::raw::*;
use super::types::{Experiment, InputValue, Item, Parameters};
use super::{params, sweeps};
use std::collections::HashSet;
use std::path::{Path, PathBuf};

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

/// Reads, merges, validates and converts one experiment file.
pub fn load(path: &Path) -> Result<Experiment, InputError> {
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
fn paper_checked() -> Result<Parameters, InputError> {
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

/// The paper's parameters (Tables 1 and 4) and the default settings, exactly as
/// `experiments/base/paper.yaml` defines them (the file is compiled in). Tests and benchmarks use
/// this instead of restating the values.
pub fn paper() -> Parameters {
    paper_checked().expect("experiments/base/paper.yaml is a valid base file")
}

/// The experiment files of a directory (`*.yaml`, `*.yml`, not recursive), sorted by name.
pub fn discover(dir: &Path) -> Result<Vec<PathBuf>, InputError> {
    let entries = std::fs::read_dir(dir).map_err(|e| {
        InputError::from(InputProblem {
            file: dir.to_path_buf(),
            line: None,
            column: None,
            field: None,
            message: format!("cannot read the experiments directory: {e}"),
            hint: Some("pass --experiments DIR with a directory of experiment files".into()),
        })
    })?;
    let mut files: Vec<PathBuf> = entries
        .filter_map(|e| e.ok().map(|e| e.path()))
        .filter(|p| {
            p.is_file()
                && matches!(
                    p.extension().and_then(|e| e.to_str()),
                    Some("yaml") | Some("yml")
                )
        })
        .collect();
    files.sort();
    if files.is_empty() {
        return Err(InputError::from(InputProblem {
            file: dir.to_path_buf(),
            line: None,
            column: None,
            field: None,
            message: "no experiment files (*.yaml) in this directory".into(),
            hint: Some("copy one of the repository's experiments/*.yaml here".into()),
        }));
    }
    Ok(files)
}

/// Loads several experiment files; ids must be unique.
pub fn load_all(paths: &[PathBuf]) -> Result<Vec<Experiment>, InputError> {
    let mut out: Vec<Experiment> = Vec::with_capacity(paths.len());
    for p in paths {
        let e = load(p)?;
        if let Some(prev) = out.iter().find(|x| x.id == e.id) {
            return Err(InputError::from(InputProblem {
                file: p.clone(),
                line: None,
                column: None,
                field: None,
                message: format!(
                    "experiment id `{}` is also the id of {}",
                    e.id,
                    prev.source.display()
                ),
                hint: Some("rename one of the files: the id is the file name".into()),
            }));
        }
        out.push(e);
    }
    Ok(out)
}
