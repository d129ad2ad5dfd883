//! Errors and warnings of a problem file, located by file, line and column.
//!
//! Every [`ProblemError`] names the file, the 1-based line and column of the offending text
//! (columns count characters, not bytes), the field as a path such as
//! `bodies[1].displacements` (array indices are 0-based, in file order) and a message saying
//! what was expected and what was found. Its `Display` is one line (two when there is a
//! hint):
//!
//! ```text
//! examples/flap-tab.toml:12:5: bodies[1].displacements: expected 3 positions (precision_positions = 3), found 2
//! ```

use std::fmt;
use std::ops::Range;

/// What kind of mistake an error reports; the CLI maps every kind to exit status 2.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum ErrorKind {
    /// The file could not be read.
    Io,
    /// The text is not valid TOML.
    Syntax,
    /// A required field is absent.
    MissingField,
    /// A field the format does not know (usually a typo; the message suggests the nearest
    /// known name).
    UnknownField,
    /// A value of the wrong TOML type (a string where a number is expected, …).
    WrongType,
    /// A value of the right type but not one of the accepted ones (an unknown role, joint
    /// kind or atlas name, a negative id, a zero count, a probability above 1, …).
    InvalidValue,
    /// A list of the wrong length: positions per body ≠ `precision_positions`, a point that
    /// is not `[x, y]`, a joint that does not join exactly two bodies.
    WrongLength,
    /// NaN or an infinite number.
    NonFinite,
    /// An allowed-space polygon with fewer than three vertices, a repeated vertex or
    /// crossing edges.
    BadPolygon,
    /// An id that names no body (in a joint or a constraint).
    UnknownBody,
    /// No body with role `ground`, or more than one.
    Ground,
    /// Two bodies or joints share an id.
    DuplicateId,
    /// Settings that cannot hold together (`d_min > d_max`, `deg_min > deg_max`, a
    /// forbidden pair that is also a prescribed joint, a joint type outside the atlas, …).
    Contradiction,
    /// A number outside its admitted range (`precision_positions` outside 2..=5, …).
    OutOfRange,
    /// A link count that no chain with the requested DOF has (3(N − 1) − F odd or negative).
    LinkCount,
    /// A request too large to be served (more than [`super::MAX_LINKS`] links).
    TooLarge,
    /// A valid problem that a later stage cannot solve yet (a prismatic joint for the
    /// sizing: [`super::check_sizable`]).
    Unsupported,
}

/// Line and column (both 1-based; the column counts characters).
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, PartialOrd, Ord)]
pub struct Location {
    /// Line, from 1.
    pub line: usize,
    /// Column, from 1, in characters.
    pub column: usize,
}

/// A mistake in a problem file; see the [`problem`](super) module for the format.
///
/// The details are boxed (the error travels through every `Result` of the reader) and
/// reached through `Deref`: `e.kind`, `e.field`, `e.message`, ….
#[derive(Clone, Debug, PartialEq)]
pub struct ProblemError(Box<ErrorDetails>);

/// The contents of a [`ProblemError`].
#[derive(Clone, Debug, PartialEq)]
pub struct ErrorDetails {
    /// The file name as given to [`super::parse`] or [`super::load`].
    pub file: String,
    /// Where the offending text starts; `None` only for I/O errors.
    pub location: Option<Location>,
    /// Byte range of the offending text in the source (empty for I/O errors).
    pub span: Range<usize>,
    /// The field, as a path (`bodies[1].displacements`); empty for syntax and I/O errors.
    pub field: String,
    /// The kind of mistake.
    pub kind: ErrorKind,
    /// What was expected and what was found.
    pub message: String,
    /// A suggestion ("did you mean …") or a hint, if there is one.
    pub help: Option<String>,
}

impl From<ErrorDetails> for ProblemError {
    fn from(d: ErrorDetails) -> Self {
        ProblemError(Box::new(d))
    }
}

impl std::ops::Deref for ProblemError {
    type Target = ErrorDetails;
    fn deref(&self) -> &ErrorDetails {
        &self.0
    }
}

impl std::ops::DerefMut for ProblemError {
    fn deref_mut(&mut self) -> &mut ErrorDetails {
        &mut self.0
    }
}

impl ProblemError {
    /// The line, or 0 for I/O errors.
    pub fn line(&self) -> usize {
        self.location.map_or(0, |l| l.line)
    }

    /// The column, or 0 for I/O errors.
    pub fn column(&self) -> usize {
        self.location.map_or(0, |l| l.column)
    }
}

impl fmt::Display for ProblemError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(f, "{}", self.file)?;
        if let Some(l) = self.location {
            write!(f, ":{}:{}", l.line, l.column)?;
        }
        write!(f, ": ")?;
        if !self.field.is_empty() {
            write!(f, "{}: ", self.field)?;
        }
        write!(f, "{}", self.message)?;
        if let Some(h) = &self.help {
            write!(f, "\n  help: {h}")?;
        }
        Ok(())
    }
}

impl std::error::Error for ProblemError {}

/// Something suspicious that does not stop the problem from being solved, e.g. a prescribed
/// node outside the allowed space.
#[derive(Clone, Debug, PartialEq)]
pub struct Warning {
    /// The file name.
    pub file: String,
    /// Where the text the warning is about starts.
    pub location: Location,
    /// The field, as a path.
    pub field: String,
    /// What is suspicious.
    pub message: String,
}

impl fmt::Display for Warning {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(
            f,
            "{}:{}:{}: warning: {}: {}",
            self.file, self.location.line, self.location.column, self.field, self.message
        )
    }
}

/// The source text, to turn byte offsets into lines and columns.
#[derive(Clone, Debug)]
pub(crate) struct Source<'a> {
    pub text: &'a str,
    pub file: &'a str,
    line_starts: Vec<usize>,
}

impl<'a> Source<'a> {
    pub fn new(text: &'a str, file: &'a str) -> Self {
        let mut line_starts = vec![0];
        line_starts.extend(text.match_indices('\n').map(|(i, _)| i + 1));
        Source {
            text,
            file,
            line_starts,
        }
    }

    /// Line and column of a byte offset (clamped to the text, moved back to a char boundary).
    pub fn location(&self, offset: usize) -> Location {
        let mut offset = offset.min(self.text.len());
        while !self.text.is_char_boundary(offset) {
            offset -= 1;
        }
        let line = match self.line_starts.binary_search(&offset) {
            Ok(i) => i,
            Err(i) => i - 1,
        };
        let start = self.line_starts[line];
        let column = self.text[start..offset].chars().count() + 1;
        Location {
            line: line + 1,
            column,
        }
    }

    /// An error at `span`.
    pub fn error(
        &self,
        span: Range<usize>,
        field: impl Into<String>,
        kind: ErrorKind,
        message: impl Into<String>,
    ) -> ProblemError {
        ErrorDetails {
            file: self.file.to_string(),
            location: Some(self.location(span.start)),
            span,
            field: field.into(),
            kind,
            message: message.into(),
            help: None,
        }
        .into()
    }

    /// A warning at `span`.
    pub fn warning(
        &self,
        span: Range<usize>,
        field: impl Into<String>,
        message: impl Into<String>,
    ) -> Warning {
        Warning {
            file: self.file.to_string(),
            location: self.location(span.start),
            field: field.into(),
            message: message.into(),
        }
    }
}

/// Adds a hint to an error.
pub(crate) trait WithHelp {
    fn with_help(self, help: impl Into<String>) -> Self;
}

impl WithHelp for ProblemError {
    fn with_help(mut self, help: impl Into<String>) -> Self {
        self.help = Some(help.into());
        self
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn offsets_become_lines_and_columns() {
        let s = Source::new("ab\ncdé\nf", "x.toml");
        assert_eq!(s.location(0), Location { line: 1, column: 1 });
        assert_eq!(s.location(2), Location { line: 1, column: 3 });
        assert_eq!(s.location(3), Location { line: 2, column: 1 });
        // 'é' is two bytes: the offset after it is column 4.
        assert_eq!(s.location(7), Location { line: 2, column: 4 });
        assert_eq!(s.location(8), Location { line: 3, column: 1 });
        assert_eq!(s.location(100), Location { line: 3, column: 2 });
    }
}
