//! [`ParseError`]: where a model file went wrong and what was expected there.

use core::fmt;

/// Where in the input a [`ParseError`] was found.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum Location {
    /// A 1-based line number (text formats: ASCII STL, OBJ).
    Line(u32),
    /// A 0-based byte offset (binary STL).
    Byte(u64),
}

impl fmt::Display for Location {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            Self::Line(n) => write!(f, "line {n}"),
            Self::Byte(n) => write!(f, "byte {n}"),
        }
    }
}

/// A model file could not be read: the [`Location`] and a short phrase
/// naming what the reader expected there (e.g. `"'vertex' and three
/// numbers"`, `"a number in [-32768, 32768)"`, `"50 bytes of facet 3"`).
///
/// Readers stop at the first error: a file that produced an error never
/// also yields a mesh.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub struct ParseError {
    /// Where the problem is.
    pub at: Location,
    /// What the reader expected there.
    pub expected: &'static str,
}

impl ParseError {
    /// An error at a 1-based line.
    #[must_use]
    pub const fn line(line: u32, expected: &'static str) -> Self {
        Self { at: Location::Line(line), expected }
    }

    /// An error at a 0-based byte offset.
    #[must_use]
    pub const fn byte(offset: u64, expected: &'static str) -> Self {
        Self { at: Location::Byte(offset), expected }
    }
}

impl fmt::Display for ParseError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(f, "{}: expected {}", self.at, self.expected)
    }
}

impl core::error::Error for ParseError {}

impl From<ParseError> for crate::Error {
    fn from(e: ParseError) -> Self {
        crate::Error::Parse(e)
    }
}
