//! The one error type of bad input: it names the field that was wrong, says what was found and
//! what is allowed, so a page's status line or the command line can show it as it is.

use std::fmt;

/// Bad input to a public entry point of the model.
#[derive(Clone, Debug, PartialEq)]
pub struct InputError {
    /// The offending field, in the scenario file's dotted notation (e.g. `body.segments[1]`).
    pub field: String,
    /// What was wrong and what is allowed.
    pub problem: String,
}

impl InputError {
    /// An error about `field`, saying `problem`.
    pub fn new(field: impl Into<String>, problem: impl Into<String>) -> Self {
        Self {
            field: field.into(),
            problem: problem.into(),
        }
    }
}

impl fmt::Display for InputError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(f, "{}: {}", self.field, self.problem)
    }
}

impl std::error::Error for InputError {}
