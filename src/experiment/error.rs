//! The input error: file, line, column, field, message and hint.

use std::fmt;
use std::path::PathBuf;

/// A problem with an experiment file: where it is, what is wrong, and how to fix it.
#[derive(Debug, Clone, PartialEq)]
pub struct InputError(Box<InputProblem>);

/// The parts of an [`InputError`].
#[derive(Debug, Clone, PartialEq)]
pub struct InputProblem {
    pub file: PathBuf,
    pub line: Option<usize>,
    pub column: Option<usize>,
    /// Field path, e.g. `gear_pair.pinion.teeth`.
    pub field: Option<String>,
    pub message: String,
    pub hint: Option<String>,
}

impl From<InputProblem> for InputError {
    fn from(p: InputProblem) -> Self {
        InputError(Box::new(p))
    }
}

impl std::ops::Deref for InputError {
    type Target = InputProblem;
    fn deref(&self) -> &InputProblem {
        &self.0
    }
}

impl fmt::Display for InputError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(f, "{}", self.file.display())?;
        if let Some(line) = self.line {
            write!(f, ":{line}")?;
            if let Some(col) = self.column {
                write!(f, ":{col}")?;
            }
        }
        write!(f, ": ")?;
        if let Some(field) = &self.field {
            write!(f, "field `{field}`: ")?;
        }
        write!(f, "{}", self.message)?;
        if let Some(hint) = &self.hint {
            write!(f, "\n  hint: {hint}")?;
        }
        Ok(())
    }
}

impl std::error::Error for InputError {}
