//! Reading an experiment file: YAML parsing, merging over the base file, and locating errors
//! (file:line:column of a field path).

use super::error::{InputError, InputProblem};
use super::locator::{Locator, MAX_ID_LEN, Source, suggestion};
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
    yaml_error_in(path, "", e)
}

/// A serde_yaml error of the file `path` whose text is `text` ("" if unknown), as one located
/// sentence with a hint.
pub(super) fn yaml_error_in(path: &Path, text: &str, e: serde_yaml::Error) -> InputError {
    let (field, message) = split_serde_message(&e);
    let message = short_quotes(&message);
    let mut loc = e.location().map(|l| (l.line(), l.column()));
    let special = if message.contains("more than one document") {
        loc = second_document(text).map(|l| (l, 1));
        Some((
            "the file holds more than one YAML document (a `---` line separates them)".to_string(),
            "keep one experiment per file: remove the `---` line and what follows it".to_string(),
        ))
    } else if let Some(key) = message
        .strip_prefix("duplicate field `")
        .and_then(|r| r.split('`').next())
    {
        if let Some(p) = second_key(text, key) {
            loc = Some(p);
        }
        Some((
            format!("`{key}` is given twice"),
            "give each field once: remove one of them".to_string(),
        ))
    } else if message.contains("tab character")
        || (message.contains("cannot start any token")
            && loc.and_then(|(l, c)| text.lines().nth(l - 1)?.chars().nth(c - 1)) == Some('\t'))
    {
        Some((
            "a tab indents this line".to_string(),
            "indent with spaces: YAML does not allow tabs for indentation".to_string(),
        ))
    } else {
        None
    };
    if let Some((message, hint)) = special {
        return InputError::from(InputProblem {
            file: path.to_path_buf(),
            line: loc.map(|l| l.0),
            column: loc.map(|l| l.1),
            field,
            message,
            hint: Some(hint),
        });
    }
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
        line: loc.map(|l| l.0),
        column: loc.map(|l| l.1),
        field,
        message,
        hint,
    })
}

/// A problem of [`super::input`] in the file `path`.
fn input_problem(path: &Path, p: super::input::Problem) -> InputError {
    InputError::from(InputProblem {
        file: path.to_path_buf(),
        line: p.line,
        column: p.column,
        field: None,
        message: p.message,
        hint: p.hint,
    })
}

/// The text of an experiment or base file, read within the limits of [`super::input`].
fn read(path: &Path) -> Result<String, InputError> {
    super::input::read_text(path).map_err(|p| input_problem(path, p))
}

/// The text of a file's bytes (UTF-8, a byte-order mark dropped, at most the size limit).
pub(super) fn decode(path: &Path, bytes: &[u8]) -> Result<String, InputError> {
    super::input::decode(bytes).map_err(|p| input_problem(path, p))
}

/// The text within the nesting and alias-expansion limits of [`super::input`].
fn check_text(path: &Path, text: &str) -> Result<(), InputError> {
    super::input::check_text(text).map_err(|p| input_problem(path, p))
}

/// The 1-based line and column of the second key `key:` of the text (a duplicate field).
fn second_key(text: &str, key: &str) -> Option<(usize, usize)> {
    text.lines()
        .enumerate()
        .filter_map(|(i, l)| {
            let t = l.trim_start_matches([' ', '-']);
            let rest = t.strip_prefix(key)?.trim_start();
            rest.starts_with(':')
                .then_some((i + 1, l.len() - t.len() + 1))
        })
        .nth(1)
}

/// The 1-based line of the second document of the text (`---` after some content).
fn second_document(text: &str) -> Option<usize> {
    let mut content = false;
    for (i, l) in text.lines().enumerate() {
        if (l.starts_with("---") || l.starts_with("...")) && content {
            return Some(i + 1);
        }
        if !l.trim().is_empty() && !l.trim_start().starts_with('#') && !l.starts_with("---") {
            content = true;
        }
    }
    None
}

/// A serde_yaml message with the text of a quoted value cut to a short token, and Rust type names
/// replaced: a file that is not YAML is never quoted at length.
fn short_quotes(message: &str) -> String {
    if message.starts_with("invalid type: string \"") && message.contains("expected struct ") {
        // a file (or section) that reads as one plain text: not quoted at all
        return "found a text where a mapping of fields is expected".into();
    }
    let mut m = message.to_string();
    if let Some(start) = m.find("string \"")
        && let Some(len) = m[start + 8..].find("\", expected")
    {
        let value = &m[start + 8..start + 8 + len];
        let short: String = if value.chars().count() > 24 || value.contains('\n') {
            let head: String = value
                .lines()
                .next()
                .unwrap_or("")
                .chars()
                .take(16)
                .collect();
            format!("{head}…")
        } else {
            value.to_string()
        };
        m.replace_range(start + 8..start + 8 + len, &short);
    }
    for (rust, plain) in [
        (
            "expected struct RawExperiment",
            "expected a mapping of experiment fields",
        ),
        (
            "expected struct RawParams",
            "expected a mapping of parameter sections",
        ),
    ] {
        m = m.replace(rust, plain);
    }
    if let Some(i) = m.find("expected struct ") {
        m.truncate(i);
        m.push_str("expected a mapping of fields");
    }
    m
}

/// Reads, merges, validates and converts one experiment file.
pub fn load(path: &Path) -> Result<Experiment, InputError> {
    load_text_owned(path, read(path)?)
}

/// An experiment from its text, as if read from `path` (the id and the base file's folder).
fn load_text_owned(path: &Path, text: String) -> Result<Experiment, InputError> {
    check_text(path, &text)?;
    let raw: RawExperiment =
        serde_yaml::from_str(&text).map_err(|e| yaml_error_in(path, &text, e))?;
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
        || id.len() > MAX_ID_LEN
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
            hint: Some(format!(
                "use at most {MAX_ID_LEN} letters, digits, '-' and '_', e.g. single-crack.yaml"
            )),
        }));
    }
    let (base_raw, base_src, exp_src) = match &raw.base {
        Some(b) => {
            let ctx = Locator {
                exp: exp_src,
                base: None,
            };
            let bpath = base_path(&ctx, path, b)?;
            let exp_src = ctx.exp;
            let btext = read(&bpath)?;
            check_text(&bpath, &btext)?;
            let braw: RawParams =
                serde_yaml::from_str(&btext).map_err(|e| yaml_error_in(&bpath, &btext, e))?;
            (
                braw,
                Some(Source {
                    path: bpath,
                    text: btext,
                }),
                exp_src,
            )
        }
        None => (RawParams::default(), None, exp_src),
    };
    let ctx = Locator {
        exp: exp_src,
        base: base_src,
    };
    let own = raw.params();
    let merged = own.clone().merge(base_raw);
    let mut parameters = parameter_rows(&own, &merged, ctx.base.as_ref().map(|b| &b.path));
    parameters.extend(sweep_rows(&raw.sweeps));
    convert(ctx, id, raw, merged, parameters)
}

/// The base file of `exp` named by `base:`: a relative path (from the experiment file's folder,
/// `..` allowed) to an existing `*.yaml`/`*.yml` regular file other than the experiment itself.
fn base_path(ctx: &Locator, exp: &Path, base: &str) -> Result<PathBuf, InputError> {
    let given = Path::new(base);
    let hint = || Some("the path is relative to the experiment file, e.g. base/paper.yaml".into());
    if given.is_absolute() || base.starts_with('~') {
        return Err(ctx.err(
            "base",
            "the base file must be given by a relative path",
            hint(),
        ));
    }
    if !matches!(
        given.extension().and_then(|e| e.to_str()),
        Some("yaml") | Some("yml")
    ) {
        return Err(ctx.err(
            "base",
            "the base file must be a YAML file (*.yaml or *.yml)",
            hint(),
        ));
    }
    let bpath = exp.parent().unwrap_or(Path::new(".")).join(given);
    match std::fs::metadata(&bpath) {
        Err(_) => Err(ctx.err(
            "base",
            format!("base file {} does not exist", bpath.display()),
            hint(),
        )),
        Ok(m) if m.is_dir() => Err(ctx.err(
            "base",
            format!("{} is a directory, not a base file", bpath.display()),
            hint(),
        )),
        Ok(m) if !m.is_file() => Err(ctx.err(
            "base",
            format!("{} is not a regular file", bpath.display()),
            hint(),
        )),
        Ok(_) => {
            let same = match (std::fs::canonicalize(exp), std::fs::canonicalize(&bpath)) {
                (Ok(a), Ok(b)) => a == b,
                _ => false,
            };
            if same {
                return Err(ctx.err(
                    "base",
                    "`base` names this experiment file itself",
                    Some("a base file holds only parameter sections, e.g. base/paper.yaml".into()),
                ));
            }
            Ok(bpath)
        }
    }
}

/// Merges, validates and converts an experiment from its text, as if read from `path` (which
/// gives the id and the folder of its base file); the same limits as [`load`] apply.
pub fn load_text(path: &Path, text: &str) -> Result<Experiment, InputError> {
    load_text_owned(path, text.to_string())
}

/// [`load_text`] from the bytes of a file (UTF-8, a byte-order mark dropped).
pub fn load_bytes(path: &Path, bytes: &[u8]) -> Result<Experiment, InputError> {
    load_text_owned(path, decode(path, bytes)?)
}

/// Every leaf of the merged parameters, with its origin.
/// The parameters a sweep sets for itself (`sweeps[i].gear_pair.…`, `sweeps[i].model.…`).
fn sweep_rows(sweeps: &[RawSweep]) -> Vec<InputValue> {
    let mut out = Vec::new();
    for (i, s) in sweeps.iter().enumerate() {
        let own = RawParams {
            gear_pair: s.gear_pair.clone(),
            model: s.model.clone(),
            ..RawParams::default()
        };
        out.extend(
            parameter_rows(&own, &own, None)
                .into_iter()
                .map(|p| InputValue {
                    field: format!("sweeps[{i}].{}", p.field),
                    ..p
                }),
        );
    }
    out
}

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
    let raw_params = p.clone();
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
    let sweeps = sweeps::convert_sweeps(&ctx, &raw.sweeps, &pair, &crack_path, &raw_params)?;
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
