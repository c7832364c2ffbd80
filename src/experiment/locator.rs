//! Turns a field path into file:line:column: the texts of an experiment file and of its base
//! file, and the range checks that report through them.

use super::error::{InputError, InputProblem};
use super::locate::locate;
use crate::units;
use std::path::PathBuf;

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
        if ok && x.is_subnormal() {
            Err(self.err(
                field,
                format!("{x:e} is too small to compute with (a subnormal number)"),
                Some("give 0 or a value of normal size; check the unit in the field's name".into()),
            ))
        } else if ok {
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
        if id.len() > MAX_ID_LEN {
            return Err(self.err(
                field,
                format!(
                    "the id `{}…` has {} characters, more than the {MAX_ID_LEN} of a file name gearcrack writes",
                    &id[..16],
                    id.len()
                ),
                Some("ids name the report's files; use a short one".into()),
            ));
        }
        Ok(())
    }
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

/// "did you mean `x`? valid names: …" for a name not among `valid`.
pub fn hint_names(given: &str, valid: &[&str]) -> String {
    match suggestion(given, valid) {
        Some(s) => format!("did you mean `{s}`? valid names: {}", valid.join(", ")),
        None => format!("valid names: {}", valid.join(", ")),
    }
}

/// The longest id of an experiment, sweep, output or claim (ids name files of the report).
pub const MAX_ID_LEN: usize = 64;
