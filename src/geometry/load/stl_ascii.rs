//! ASCII STL (lecture 4's `solid TEATEST` listing) as a stream of
//! [`Facet`]s.
//!
//! Grammar, token by token (keywords ASCII case-insensitive, so the
//! listing's `Endfacet` is accepted; words separated by any whitespace,
//! line breaks included):
//!
//! ```text
//! solid [name to end of line]
//!   ( facet normal n n n  outer loop  vertex v v v  vertex v v v  vertex v v v  endloop  endfacet )*
//! endsolid [name to end of line]
//! ```
//!
//! Several `solid ... endsolid` blocks may follow each other; after the last
//! only whitespace may follow. Numbers are read by
//! [`parse_decimal`] (exponent notation such as
//! `0.167500E+02` included) and rounded exactly to [`Fx`](crate::math::Fx).

use super::error::ParseError;
use super::facet::Facet;
use super::number::{parse_decimal, NumberError};
use super::text::{is_keyword, Tokens};
use crate::geometry::MeshVertex;
use crate::math::Vec3;

/// Where the reader is in the grammar.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
enum State {
    /// Before a `solid` (at the start, or after an `endsolid`).
    BeforeSolid,
    /// Inside a solid, before `facet` or `endsolid`.
    InSolid,
    /// Finished (end of input or an error was returned).
    Done,
}

/// Reads ASCII STL from a byte slice, one [`Facet`] per `next`.
///
/// Yields `Err` once, at the first problem (naming the line and what was
/// expected), and then `None`: a truncated file never looks complete. Memory
/// use is constant; time is linear in the input length.
///
/// ```
/// use fixel::geometry::load::StlAscii;
/// let text = b"solid t\nfacet normal 0 0 1\nouter loop\nvertex 0 0 0\nvertex 1 0 0\nvertex 0 1 0\nendloop\nEndfacet\nendsolid t\n";
/// let facets: Result<Vec<_>, _> = StlAscii::new(text).collect();
/// assert_eq!(facets.unwrap().len(), 1);
/// assert!(StlAscii::new(&text[..40]).any(|f| f.is_err()));
/// ```
#[derive(Clone, Debug)]
pub struct StlAscii<'a> {
    tokens: Tokens<'a>,
    state: State,
    solids: u32,
}

impl<'a> StlAscii<'a> {
    /// A reader over the whole text of a file.
    #[must_use]
    pub fn new(text: &'a [u8]) -> Self {
        Self { tokens: Tokens::new(text), state: State::BeforeSolid, solids: 0 }
    }

    fn fail<T>(&mut self, expected: &'static str) -> Result<T, ParseError> {
        self.state = State::Done;
        Err(ParseError::line(self.tokens.line(), expected))
    }

    fn keyword(&mut self, keyword: &'static str, expected: &'static str) -> Result<(), ParseError> {
        match self.tokens.next() {
            Some((_, w)) if is_keyword(w, keyword) => Ok(()),
            _ => self.fail(expected),
        }
    }

    fn vector(&mut self, expected: &'static str) -> Result<Vec3, ParseError> {
        let mut c = [crate::math::Fx::ZERO; 3];
        for v in &mut c {
            let Some((_, w)) = self.tokens.next() else { return self.fail(expected) };
            *v = match parse_decimal(w) {
                Ok(x) => x,
                Err(NumberError::OutOfRange) => return self.fail("a coordinate in [-32768, 32768)"),
                Err(_) => return self.fail(expected),
            };
        }
        Ok(Vec3::new(c[0], c[1], c[2]))
    }

    fn facet(&mut self) -> Result<Facet, ParseError> {
        self.keyword("normal", "'normal' after 'facet'")?;
        let normal = self.vector("three numbers after 'facet normal'")?;
        self.keyword("outer", "'outer loop'")?;
        self.keyword("loop", "'loop' after 'outer'")?;
        let mut corners = [MeshVertex::default(); 3];
        for c in &mut corners {
            self.keyword("vertex", "'vertex' (a facet has exactly three)")?;
            c.position = self.vector("three numbers after 'vertex'")?;
        }
        self.keyword("endloop", "'endloop' after three vertices")?;
        self.keyword("endfacet", "'endfacet'")?;
        Ok(Facet { corners, normal })
    }
}

impl Iterator for StlAscii<'_> {
    type Item = Result<Facet, ParseError>;

    fn next(&mut self) -> Option<Result<Facet, ParseError>> {
        loop {
            match self.state {
                State::Done => return None,
                State::BeforeSolid => match self.tokens.next() {
                    None if self.solids > 0 => {
                        self.state = State::Done;
                        return None;
                    }
                    None => return Some(self.fail("'solid' at the start of an ASCII STL file")),
                    Some((_, w)) if is_keyword(w, "solid") => {
                        self.tokens.skip_rest_of_line();
                        self.solids = self.solids.saturating_add(1);
                        self.state = State::InSolid;
                    }
                    Some(_) if self.solids > 0 => return Some(self.fail("'solid' or the end of the file")),
                    Some(_) => return Some(self.fail("'solid' at the start of an ASCII STL file")),
                },
                State::InSolid => match self.tokens.next() {
                    Some((_, w)) if is_keyword(w, "facet") => return Some(self.facet()),
                    Some((_, w)) if is_keyword(w, "endsolid") => {
                        self.tokens.skip_rest_of_line();
                        self.state = State::BeforeSolid;
                    }
                    _ => return Some(self.fail("'facet' or 'endsolid'")),
                },
            }
        }
    }
}

impl core::iter::FusedIterator for StlAscii<'_> {}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::geometry::load::Location;
    use crate::math::Fx;

    /// Lecture 4's listing, exactly (with an `endsolid` in place of `....`).
    const TEATEST: &[u8] = include_bytes!("../../../tests/data/teatest.stl");

    #[test]
    fn reads_the_teatest_listing() {
        let facets: heapless::Vec<Facet, 4> = StlAscii::new(TEATEST).map(|f| f.unwrap()).collect();
        assert_eq!(facets.len(), 2);
        assert_eq!(facets[0].corners[0].position, Vec3::new(Fx::from_num(16.75), Fx::from_num(50.5), Fx::ZERO));
        assert_eq!(facets[1].corners[2].position, facets[0].corners[0].position);
        assert_eq!(facets[1].normal.x, parse_decimal(b"0.986495").unwrap());
    }

    #[test]
    fn errors_name_the_line_and_the_expectation() {
        let cut = &TEATEST[..TEATEST.len() - "Endfacet\nendsolid TEATEST\n".len()];
        let last = StlAscii::new(cut).last().unwrap();
        assert_eq!(last, Err(ParseError { at: Location::Line(15), expected: "'endfacet'" }));
        let bad = b"solid x\nfacet normal 0 0 1\nouter loop\nvertex 0 0 zero\n";
        assert_eq!(StlAscii::new(bad).next(), Some(Err(ParseError::line(4, "three numbers after 'vertex'"))));
        let huge = b"solid x\nfacet normal 0 0 1\nouter loop\nvertex 0 0 1e9\n";
        assert_eq!(StlAscii::new(huge).next().unwrap().unwrap_err().expected, "a coordinate in [-32768, 32768)");
        assert_eq!(
            StlAscii::new(b"").next(),
            Some(Err(ParseError::line(1, "'solid' at the start of an ASCII STL file")))
        );
        let trailing = b"solid a\nendsolid a\ngarbage";
        assert_eq!(StlAscii::new(trailing).next(), Some(Err(ParseError::line(3, "'solid' or the end of the file"))));
        let empty_solid = b"solid a\nendsolid a\n";
        assert_eq!(StlAscii::new(empty_solid).next(), None);
    }
}
