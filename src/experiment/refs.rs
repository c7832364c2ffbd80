//! Checks for the fields of one output or claim item, used by the kinds in `study`: every error
//! is located at `<item>.<field>` (e.g. `outputs[3].angle_steps`) in the experiment file.

use super::error::InputError;
use super::locator::suggestion;
use super::types::{Experiment, Item};
use crate::units;
use serde::de::DeserializeOwned;

/// The highest degree of a polynomial fit (docs/experiments.md, "Limits").
pub const MAX_FIT_DEGREE: u32 = 12;
/// The longest list of values in an output or claim field (docs/experiments.md, "Limits"); it
/// bounds the series of a figure too (one per case, sweep, indicator or CLP of such a list).
pub const MAX_ITEM_LIST: usize = 100;

/// The checks of one item (`outputs[i]` or `claims[i]`) of an experiment.
pub struct ItemCheck<'a> {
    pub exp: &'a Experiment,
    /// `outputs[i]` or `claims[i]`.
    pub field: &'a str,
}

impl<'a> ItemCheck<'a> {
    pub fn new(exp: &'a Experiment, item: &'a Item) -> Self {
        Self {
            exp,
            field: &item.field,
        }
    }

    /// The full field path of `name` inside the item (`name` may be empty for the item itself).
    pub fn path(&self, name: &str) -> String {
        if name.is_empty() {
            self.field.to_string()
        } else if name.starts_with('[') {
            format!("{}{name}", self.field)
        } else {
            format!("{}.{name}", self.field)
        }
    }

    /// An error at the field `name` of the item.
    pub fn err(&self, name: &str, message: impl Into<String>, hint: Option<String>) -> InputError {
        self.exp.error(&self.path(name), message, hint)
    }

    /// The item's fields (without `skip`) as the kind's serde struct; a type error names the
    /// field path inside the item.
    pub fn parse<T: DeserializeOwned>(&self, item: &Item, skip: &[&str]) -> Result<T, InputError> {
        let mut body = item.body.clone();
        for k in skip {
            body.remove(*k);
        }
        let value = serde_yaml::Value::Mapping(body);
        serde_path_to_error::deserialize::<_, T>(value).map_err(|e| {
            let path = e.path().to_string();
            let path = if path == "." { String::new() } else { path };
            let message = e.inner().to_string();
            let mut hint = None;
            let mut at = path.clone();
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
                if message.starts_with("unknown field") && path.rsplit('.').next() != Some(given) {
                    at = if path.is_empty() {
                        given.to_string()
                    } else {
                        format!("{path}.{given}")
                    };
                }
                hint = Some(match suggestion(given, &valid) {
                    Some(s) => format!("did you mean `{s}`? valid names: {}", valid.join(", ")),
                    None if valid.is_empty() => "this kind takes no further fields".into(),
                    None => format!("valid names: {}", valid.join(", ")),
                });
            } else if message.contains("invalid type") {
                hint = Some("check the value's type (a number, a string, a list [..])".into());
            } else if message.starts_with("missing field") {
                hint = Some("see docs/experiments.md for the fields of this kind".into());
            }
            let message = match (message.find("`, expected "), &hint) {
                (Some(i), Some(_)) if message.starts_with("unknown ") => message[..=i].to_string(),
                _ => message,
            };
            self.err(&at, message, hint)
        })
    }

    /// The index of the sweep `id`.
    pub fn sweep(&self, id: &str, name: &str) -> Result<usize, InputError> {
        let sweeps = &self.exp.sweeps;
        sweeps.iter().position(|s| s.id == id).ok_or_else(|| {
            let names: Vec<&str> = sweeps.iter().map(|s| s.id.as_str()).collect();
            self.err(
                name,
                format!("no sweep has the id `{id}`"),
                Some(if names.is_empty() {
                    "define it under `sweeps:`".into()
                } else {
                    format!("defined sweeps: {}", names.join(", "))
                }),
            )
        })
    }

    /// The sweep whose gear pair and model an output that reads one pair uses (its optional
    /// `sweep` field); None: the experiment's.
    pub fn pair_sweep(&self, id: Option<&str>) -> Result<Option<usize>, InputError> {
        id.map(|id| self.sweep(id, "sweep")).transpose()
    }

    /// The indices of a non-empty list of sweeps.
    pub fn sweeps(&self, ids: &[String], name: &str) -> Result<Vec<usize>, InputError> {
        if ids.is_empty() {
            return Err(self.err(name, "the list of sweeps is empty", None));
        }
        self.list_len(ids.len(), name)?;
        ids.iter()
            .enumerate()
            .map(|(i, id)| self.sweep(id, &format!("{name}[{i}]")))
            .collect()
    }

    /// The index of the grid axis `parameter` of a sweep (`x:`, `series:` of a trend, the axes
    /// of a map).
    pub fn axis(&self, sweep: usize, parameter: &str, name: &str) -> Result<usize, InputError> {
        let s = &self.exp.sweeps[sweep];
        let names: Vec<&str> = s.axes.iter().map(|a| a.parameter.as_str()).collect();
        s.axis(parameter).ok_or_else(|| {
            self.err(
                name,
                if names.is_empty() {
                    format!(
                        "sweep `{}` is not a parameter grid: it has no axis `{parameter}`",
                        s.id
                    )
                } else {
                    format!("sweep `{}` has no axis `{parameter}`", s.id)
                },
                Some(if names.is_empty() {
                    "axes come from a sweep's `grid:` or `zip:` (docs/experiments.md)".into()
                } else {
                    super::locator::hint_names(parameter, &names)
                }),
            )
        })
    }

    /// The sweep runs at the experiment's operating point only: a kind that analyses its cases
    /// with the experiment's operating or simulation parameters refuses a grid that varies them.
    pub fn one_operating_point(&self, sweep: usize, name: &str) -> Result<(), InputError> {
        let s = &self.exp.sweeps[sweep];
        let varied: Vec<&str> = s
            .axes
            .iter()
            .map(|a| a.parameter.as_str())
            .filter(|p| !p.starts_with("crack."))
            .collect();
        if varied.is_empty() {
            return Ok(());
        }
        Err(self.err(
            name,
            format!(
                "this output analyses every case at the experiment's operating point, and sweep `{}` varies {}",
                s.id,
                varied.join(", ")
            ),
            Some("give it a sweep that varies only `crack.*`, or use indicator_trend / indicator_map".into()),
        ))
    }

    /// A case of a sweep.
    pub fn case(&self, sweep: usize, case: usize, name: &str) -> Result<usize, InputError> {
        let s = &self.exp.sweeps[sweep];
        if case >= s.cases.len() {
            return Err(self.err(
                name,
                format!("sweep `{}` has no case {case}", s.id),
                Some(format!("cases are numbered 0…{}", s.cases.len() - 1)),
            ));
        }
        Ok(case)
    }

    /// A non-empty list of cases of a sweep.
    pub fn cases(
        &self,
        sweep: usize,
        cases: &[usize],
        name: &str,
    ) -> Result<Vec<usize>, InputError> {
        if cases.is_empty() {
            return Err(self.err(name, "the list of cases is empty", None));
        }
        self.list_len(cases.len(), name)?;
        cases
            .iter()
            .enumerate()
            .map(|(i, &c)| self.case(sweep, c, &format!("{name}[{i}]")))
            .collect()
    }

    /// `from_case` … `to_case` (default: every case) with at least two cases.
    pub fn range(
        &self,
        sweep: usize,
        from: Option<usize>,
        to: Option<usize>,
    ) -> Result<(usize, usize), InputError> {
        let last = self.exp.sweeps[sweep].cases.len() - 1;
        let a = self.case(sweep, from.unwrap_or(0), "from_case")?;
        let b = self.case(sweep, to.unwrap_or(last), "to_case")?;
        if b <= a {
            return Err(self.err(
                "to_case",
                format!("the case range {a}…{b} needs at least two cases"),
                Some(format!("cases are numbered 0…{last}")),
            ));
        }
        Ok((a, b))
    }

    /// A number in [lo, hi] (open at lo when `lo_open`).
    pub fn num(
        &self,
        x: f64,
        name: &str,
        lo: f64,
        hi: f64,
        lo_open: bool,
    ) -> Result<f64, InputError> {
        self.exp
            .locator
            .check_num(x, &self.path(name), lo, hi, lo_open)?;
        Ok(x)
    }

    /// A whole number in [lo, hi]; `note` adds context to the hint.
    pub fn int(&self, v: u32, name: &str, lo: u32, hi: u32, note: &str) -> Result<u32, InputError> {
        self.exp
            .locator
            .check_int(v, &self.path(name), lo, hi, note)?;
        Ok(v)
    }

    /// A band in kHz below the Nyquist frequency, in Hz.
    pub fn band(&self, band: [f64; 2], name: &str) -> Result<[f64; 2], InputError> {
        let nyq = units::to_khz(self.exp.simulation.sample_rate / 2.0);
        self.exp.locator.check_band(band, &self.path(name), nyq)
    }

    /// A tolerance in % (default 0), as a fraction.
    pub fn tolerance(&self, v: Option<f64>, name: &str) -> Result<f64, InputError> {
        let t = v.unwrap_or(0.0);
        self.num(t, name, 0.0, 1e6, false)?;
        Ok(units::percent(t))
    }

    /// The degree of a polynomial fit, in [1, [`MAX_FIT_DEGREE`]].
    pub fn degree(&self, d: u32, name: &str) -> Result<u32, InputError> {
        self.int(
            d,
            name,
            1,
            MAX_FIT_DEGREE,
            "; a higher degree only fits the noise",
        )
    }

    /// A list of at most [`MAX_ITEM_LIST`] values.
    pub fn list_len(&self, n: usize, name: &str) -> Result<(), InputError> {
        if n > MAX_ITEM_LIST {
            return Err(self.err(
                name,
                format!("{n} values are more than the {MAX_ITEM_LIST} this list may hold"),
                Some("give fewer values, or split the output in several".into()),
            ));
        }
        Ok(())
    }

    /// A non-empty list of CLP values in %, as fractions of the path length.
    pub fn crack_fractions(&self, v: &[f64], name: &str) -> Result<Vec<f64>, InputError> {
        if v.is_empty() {
            return Err(self.err(name, "the list is empty", None));
        }
        self.list_len(v.len(), name)?;
        v.iter()
            .enumerate()
            .map(|(i, &p)| {
                Ok(units::percent(self.num(
                    p,
                    &format!("{name}[{i}]"),
                    0.0,
                    100.0,
                    false,
                )?))
            })
            .collect()
    }

    /// An id of letters, digits, '-' and '_'.
    pub fn id(&self, id: &str, name: &str) -> Result<(), InputError> {
        self.exp.locator.check_id(id, &self.path(name))
    }
}
