//! The one error type of bad input: it names the field that was wrong, says what was found and
//! what is allowed, so a page's status line or the command line can show it as it is.
//!
//! Both parts are made safe to show when the error is built: every control character (a
//! newline, ESC, NUL) is written as an escape, so the error is one printable line, and any
//! piece of the input quoted back (the field's name, a text between backticks) is cut to
//! [`MAX_QUOTED`] characters, so a huge input cannot make a huge message.

use std::fmt;

/// The most characters of the input quoted back in an error; longer quotes end in "…".
pub const MAX_QUOTED: usize = 80;
/// The most characters of an error's problem (a number such as 1e300 written out in full
/// is 301 characters); a longer one ends in "…".
pub const MAX_PROBLEM: usize = 400;

/// Bad input to a public entry point of the model.
#[derive(Clone, Debug, PartialEq)]
pub struct InputError {
    /// The offending field, in the scenario file's dotted notation (e.g. `body.segments[1]`).
    pub field: String,
    /// What was wrong and what is allowed.
    pub problem: String,
}

impl InputError {
    /// An error about `field`, saying `problem`; both made printable and short (see the
    /// module's documentation). A field with no name (a key `""`) is written `""`.
    pub fn new(field: impl Into<String>, problem: impl Into<String>) -> Self {
        let field = field.into();
        Self {
            field: if field.is_empty() {
                "\"\"".to_owned()
            } else {
                quoted(&field)
            },
            problem: cut(with_short_quotes(&problem.into()), MAX_PROBLEM),
        }
    }
}

/// `text` with its control characters escaped, cut to [`MAX_QUOTED`] characters.
fn quoted(text: &str) -> String {
    cut(text.chars().flat_map(printable).collect(), MAX_QUOTED)
}

/// `text` cut to `max` characters, ending in "…" when it was longer.
fn cut(text: String, max: usize) -> String {
    match text.char_indices().nth(max) {
        Some((end, _)) => format!("{}…", &text[..end]),
        None => text,
    }
}

/// A control character as its escape (`\n`, `\u{1b}`), any other character as it is.
fn printable(c: char) -> Vec<char> {
    if c.is_control() {
        c.escape_debug().collect()
    } else {
        vec![c]
    }
}

/// `problem` with its control characters escaped and each text between backticks (how serde
/// quotes the input) cut to [`MAX_QUOTED`] characters.
fn with_short_quotes(problem: &str) -> String {
    problem
        .split('`')
        .enumerate()
        .map(|(i, piece)| {
            if i % 2 == 1 {
                quoted(piece)
            } else {
                piece.chars().flat_map(printable).collect()
            }
        })
        .collect::<Vec<_>>()
        .join("`")
}

impl fmt::Display for InputError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(f, "{}: {}", self.field, self.problem)
    }
}

impl std::error::Error for InputError {}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn control_characters_are_escaped_and_long_quotes_cut() {
        let long = "k".repeat(100_000);
        let err = InputError::new(
            format!("params.a\nb\u{1b}[31m{long}"),
            format!("unknown field `x\0{long}`, expected `w_d`"),
        );
        let line = err.to_string();
        assert!(!line.chars().any(char::is_control), "{line}");
        assert!(line.starts_with("params.a\\nb\\u{1b}[31mkkk"), "{line}");
        assert_eq!(err.field.chars().count(), MAX_QUOTED + 1);
        assert!(err.field.ends_with('…'));
        assert!(err.problem.starts_with("unknown field `x\\0kkk"));
        assert!(
            err.problem.ends_with("…`, expected `w_d`"),
            "{}",
            err.problem
        );
        assert!(line.chars().count() < 4 * MAX_QUOTED, "{}", line.len());
        let number = InputError::new("body.hip", format!("got [{}, {}]", 1e300, 1e300));
        assert_eq!(number.problem.chars().count(), MAX_PROBLEM + 1);
    }

    #[test]
    fn short_printable_text_is_kept_as_it_is() {
        let err = InputError::new("body.segments[1]", "must be `positive`, got -3");
        assert_eq!(
            err.to_string(),
            "body.segments[1]: must be `positive`, got -3"
        );
        assert_eq!(InputError::new("", "unknown field ``").field, "\"\"");
    }
}
