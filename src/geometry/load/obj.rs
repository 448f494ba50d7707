//! Wavefront OBJ (`v`, `vt`, `vn`, `f`) as a stream of [`Facet`]s.
//!
//! Statements, one per line (`#` starts a comment line):
//!
//! - `v x y z [w [..]]`: a position (3 to 7 numbers; extra ones, a weight
//!   or a vertex colour, are read and ignored);
//! - `vt u [v [w]]`: texture coordinates (1 to 3 numbers);
//! - `vn x y z`: a normal;
//! - `f c c c [c ..]`: a polygon, each corner `v`, `v/vt`, `v//vn` or
//!   `v/vt/vn`. Indices are 1-based, or negative to count back from the
//!   latest entry (`-1` is the last `v` so far); they must name an entry
//!   defined above. A polygon of `n` corners is fanned into `n - 2`
//!   triangles `(c0, c(k), c(k+1))`, streamed one at a time;
//! - `o`, `g`, `s`, `usemtl`, `mtllib`, `l`, `p`: read over (names, smoothing
//!   groups, materials, point and line elements do not make triangles).
//!
//! Faces refer to earlier entries, so the reader keeps the `v`, `vt` and
//! `vn` tables in caller memory ([`ObjTables`]); [`Obj::counts`] makes one
//! checking pass and reports the sizes they need.

use super::error::ParseError;
use super::facet::Facet;
use super::number::{parse_decimal, NumberError};
use super::text::{Lines, Words};
use crate::geometry::MeshVertex;
use crate::math::{Fx, Vec2, Vec3};

/// Caller memory for the entries of an OBJ file, filled as the file is read.
#[derive(Debug)]
pub struct ObjTables<'t> {
    /// Room for the `v` entries.
    pub positions: &'t mut [Vec3],
    /// Room for the `vt` entries.
    pub uvs: &'t mut [Vec2],
    /// Room for the `vn` entries.
    pub normals: &'t mut [Vec3],
}

/// The sizes an OBJ file needs: table entries and triangles after fanning.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Hash)]
pub struct ObjCounts {
    /// `v` entries.
    pub positions: usize,
    /// `vt` entries.
    pub uvs: usize,
    /// `vn` entries.
    pub normals: usize,
    /// Triangles the faces fan into.
    pub triangles: usize,
}

/// The corners of a face still to be fanned.
#[derive(Clone, Debug)]
struct Fan<'a> {
    line: u32,
    words: Words<'a>,
    first: MeshVertex,
    prev: MeshVertex,
}

/// Reads OBJ from a byte slice, one triangle per `next`.
///
/// Yields `Err` once at the first problem (naming the line and what was
/// expected) and then `None`. Memory use is the caller's tables plus a
/// constant; time is linear in the input length.
///
/// ```
/// use fixel::geometry::load::{Obj, ObjTables};
/// use fixel::math::{Vec2, Vec3};
/// let text = b"v 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\nf 1 2 3 -1\n";
/// let counts = Obj::counts(text).unwrap();
/// assert_eq!((counts.positions, counts.triangles), (4, 2));
/// let (mut p, mut t, mut n) = ([Vec3::ZERO; 4], [Vec2::ZERO; 0], [Vec3::ZERO; 0]);
/// let tables = ObjTables { positions: &mut p, uvs: &mut t, normals: &mut n };
/// assert_eq!(Obj::new(text, tables).filter(|f| f.is_ok()).count(), 2);
/// ```
#[derive(Debug)]
pub struct Obj<'a, 't> {
    lines: Lines<'a>,
    tables: Option<ObjTables<'t>>,
    seen: ObjCounts,
    fan: Option<Fan<'a>>,
    done: bool,
}

impl<'a, 't> Obj<'a, 't> {
    /// A reader that stores entries in `tables`; a table too small for the
    /// file is reported as an error at the entry that does not fit.
    #[must_use]
    pub fn new(text: &'a [u8], tables: ObjTables<'t>) -> Self {
        Self { lines: Lines::new(text), tables: Some(tables), seen: ObjCounts::default(), fan: None, done: false }
    }

    /// Checks the whole file and returns the table sizes and triangle count
    /// it needs (corners of the triangles are not resolved to values).
    pub fn counts(text: &'a [u8]) -> Result<ObjCounts, ParseError> {
        let mut r = Obj { lines: Lines::new(text), tables: None, seen: ObjCounts::default(), fan: None, done: false };
        let mut triangles = 0usize;
        for f in &mut r {
            f?;
            triangles += 1;
        }
        Ok(ObjCounts { triangles, ..r.seen })
    }

    fn fail<T>(&mut self, line: u32, expected: &'static str) -> Result<T, ParseError> {
        self.done = true;
        self.fan = None;
        Err(ParseError::line(line, expected))
    }

    /// Reads `min..=max` numbers from `words` into `out` (the rest stay
    /// zero) and checks nothing follows.
    fn numbers(
        &mut self,
        line: u32,
        words: Words<'a>,
        out: &mut [Fx; 7],
        min: usize,
        max: usize,
        expected: &'static str,
    ) -> Result<(), ParseError> {
        let mut n = 0;
        for w in words {
            if n == max {
                return self.fail(line, expected);
            }
            out[n] = match parse_decimal(w) {
                Ok(v) => v,
                Err(NumberError::OutOfRange) => return self.fail(line, "a number in [-32768, 32768)"),
                Err(_) => return self.fail(line, expected),
            };
            n += 1;
        }
        if n < min {
            return self.fail(line, expected);
        }
        Ok(())
    }

    /// Resolves a 1-based or negative index against `count` entries.
    fn index(text: &[u8], count: usize) -> Option<usize> {
        let (negative, digits) = match text.split_first() {
            Some((b'-', d)) => (true, d),
            _ => (false, text),
        };
        if digits.is_empty() || !digits.iter().all(u8::is_ascii_digit) {
            return None;
        }
        let mut v: u64 = 0;
        for &c in digits {
            v = v.saturating_mul(10).saturating_add((c - b'0') as u64);
        }
        let count = count as u64;
        let k = if negative { count.checked_sub(v)? } else { v.checked_sub(1)? };
        (v != 0 && k < count).then_some(k as usize)
    }

    /// Reads one face corner `v[/vt][/vn]` and looks up its values.
    fn corner(&mut self, line: u32, text: &[u8]) -> Result<MeshVertex, ParseError> {
        let mut parts = text.split(|&c| c == b'/');
        let (v, vt, vn) = (parts.next(), parts.next(), parts.next());
        if parts.next().is_some() {
            return self.fail(line, "a face corner v, v/vt, v//vn or v/vt/vn");
        }
        let Some(v) = v.and_then(|t| Self::index(t, self.seen.positions)) else {
            return self.fail(line, "a position index naming a 'v' above (1-based, or negative)");
        };
        let vt = match vt {
            None | Some(b"") => None,
            Some(t) => match Self::index(t, self.seen.uvs) {
                Some(k) => Some(k),
                None => return self.fail(line, "a texture index naming a 'vt' above"),
            },
        };
        let vn = match vn {
            None => None,
            Some(t) => match Self::index(t, self.seen.normals) {
                Some(k) => Some(k),
                None => return self.fail(line, "a normal index naming a 'vn' above"),
            },
        };
        let Some(t) = &self.tables else { return Ok(MeshVertex::default()) };
        let get3 = |s: &[Vec3], k: Option<usize>| k.and_then(|k| s.get(k).copied()).unwrap_or(Vec3::ZERO);
        Ok(MeshVertex {
            position: get3(t.positions, Some(v)),
            normal: get3(t.normals, vn),
            uv: vt.and_then(|k| t.uvs.get(k).copied()).unwrap_or(Vec2::ZERO),
        })
    }

    /// The next triangle of the face being fanned, if any.
    fn next_of_fan(&mut self) -> Option<Result<Facet, ParseError>> {
        let mut fan = self.fan.take()?;
        let w = fan.words.next()?;
        let c = match self.corner(fan.line, w) {
            Ok(c) => c,
            Err(e) => return Some(Err(e)),
        };
        let facet = Facet { corners: [fan.first, fan.prev, c], normal: Vec3::ZERO };
        fan.prev = c;
        self.fan = Some(fan);
        Some(Ok(facet))
    }

    /// Stores `value` at `k` in one of the caller's tables (nothing to do
    /// when only counting); `false` if the table is full.
    fn put<T>(table: Option<&mut [T]>, k: usize, value: T) -> bool {
        match table {
            None => true,
            Some(t) => t.get_mut(k).map(|slot| *slot = value).is_some(),
        }
    }

    fn statement(&mut self, line: u32, text: &'a [u8]) -> Result<(), ParseError> {
        let mut words = Words::new(text);
        let Some(keyword) = words.next() else { return Ok(()) };
        let mut v = [Fx::ZERO; 7];
        match keyword {
            b"v" => {
                self.numbers(line, words, &mut v, 3, 7, "3 numbers after 'v' (up to 7)")?;
                let p = Vec3::new(v[0], v[1], v[2]);
                if !Self::put(self.tables.as_mut().map(|t| &mut *t.positions), self.seen.positions, p) {
                    return self.fail(line, "room for this 'v' in the caller's position table");
                }
                self.seen.positions += 1;
            }
            b"vt" => {
                self.numbers(line, words, &mut v, 1, 3, "1 to 3 numbers after 'vt'")?;
                if !Self::put(self.tables.as_mut().map(|t| &mut *t.uvs), self.seen.uvs, Vec2::new(v[0], v[1])) {
                    return self.fail(line, "room for this 'vt' in the caller's texture table");
                }
                self.seen.uvs += 1;
            }
            b"vn" => {
                self.numbers(line, words, &mut v, 3, 3, "3 numbers after 'vn'")?;
                let n = Vec3::new(v[0], v[1], v[2]);
                if !Self::put(self.tables.as_mut().map(|t| &mut *t.normals), self.seen.normals, n) {
                    return self.fail(line, "room for this 'vn' in the caller's normal table");
                }
                self.seen.normals += 1;
            }
            b"f" => {
                let mut probe = words.clone();
                if probe.nth(2).is_none() {
                    return self.fail(line, "at least 3 corners after 'f'");
                }
                let (Some(a), Some(b)) = (words.next(), words.next()) else {
                    return self.fail(line, "at least 3 corners after 'f'");
                };
                let first = self.corner(line, a)?;
                let prev = self.corner(line, b)?;
                self.fan = Some(Fan { line, words, first, prev });
            }
            _ if keyword.first() == Some(&b'#') => {}
            b"o" | b"g" | b"s" | b"usemtl" | b"mtllib" | b"l" | b"p" => {}
            _ => return self.fail(line, "a statement: v, vt, vn, f, o, g, s, usemtl, mtllib, l, p or #"),
        }
        Ok(())
    }
}

impl Iterator for Obj<'_, '_> {
    type Item = Result<Facet, ParseError>;

    fn next(&mut self) -> Option<Result<Facet, ParseError>> {
        loop {
            if self.done {
                return None;
            }
            if let Some(r) = self.next_of_fan() {
                return Some(r);
            }
            let Some((n, line)) = self.lines.next() else {
                self.done = true;
                return None;
            };
            if let Err(e) = self.statement(n, line) {
                return Some(Err(e));
            }
        }
    }
}

impl core::iter::FusedIterator for Obj<'_, '_> {}

#[cfg(test)]
mod tests {
    use super::*;

    const QUAD: &[u8] = b"# a square with uv and normals
o square
v 0 0 0
v 1 0 0
v 1 1 0
v 0 1 0
vt 0 0
vt 1 0
vt 1 1
vt 0 1
vn 0 0 1
s off
f 1/1/1 2/2/1 3/3/1 4/4/-1
f -4//1 -3//1 -2//1
";

    #[test]
    fn fans_polygons_and_resolves_negative_indices() {
        let counts = Obj::counts(QUAD).unwrap();
        assert_eq!(counts, ObjCounts { positions: 4, uvs: 4, normals: 1, triangles: 3 });
        let (mut p, mut t, mut n) = ([Vec3::ZERO; 4], [Vec2::ZERO; 4], [Vec3::ZERO; 1]);
        let facets: heapless::Vec<Facet, 4> =
            Obj::new(QUAD, ObjTables { positions: &mut p, uvs: &mut t, normals: &mut n }).map(|f| f.unwrap()).collect();
        let one = Fx::ONE;
        assert_eq!(
            facets[1].positions(),
            [Vec3::ZERO, Vec3::new(one, one, Fx::ZERO), Vec3::new(Fx::ZERO, one, Fx::ZERO)]
        );
        assert_eq!(facets[1].corners[2].uv, Vec2::new(Fx::ZERO, one));
        assert_eq!(facets[2].corners[0].normal, Vec3::Z);
        assert_eq!(facets[2].corners[0].uv, Vec2::ZERO);
        assert_eq!(facets[2].corners[2].position, Vec3::new(one, one, Fx::ZERO));
    }

    #[test]
    fn errors_name_the_line() {
        let e = |t: &[u8]| Obj::counts(t).unwrap_err();
        assert_eq!(
            e(b"v 0 0 0\nf 1 2 3\n"),
            ParseError::line(2, "a position index naming a 'v' above (1-based, or negative)")
        );
        assert_eq!(e(b"v 0 0\n"), ParseError::line(1, "3 numbers after 'v' (up to 7)"));
        assert_eq!(e(b"v 0 0 0\nf 1 1\n"), ParseError::line(2, "at least 3 corners after 'f'"));
        assert_eq!(e(b"v 0 0 0\nf 1 1 -2\n").at, crate::geometry::load::Location::Line(2));
        assert_eq!(e(b"v 0 0 0\nf 1 1 0\n").at, crate::geometry::load::Location::Line(2));
        assert_eq!(e(b"v 0 0 0\nf 1/1 1 1\n"), ParseError::line(2, "a texture index naming a 'vt' above"));
        assert_eq!(
            e(b"v 0 0 0\n\nbogus\n"),
            ParseError::line(3, "a statement: v, vt, vn, f, o, g, s, usemtl, mtllib, l, p or #")
        );
        assert_eq!(e(b"v 0 0 0\nf 1/1/1/1 1 1\n"), ParseError::line(2, "a face corner v, v/vt, v//vn or v/vt/vn"));
        let (mut p, mut t, mut n) = ([Vec3::ZERO; 1], [Vec2::ZERO; 0], [Vec3::ZERO; 0]);
        let mut r = Obj::new(b"v 0 0 0\nv 1 1 1\n", ObjTables { positions: &mut p, uvs: &mut t, normals: &mut n });
        assert_eq!(r.next(), Some(Err(ParseError::line(2, "room for this 'v' in the caller's position table"))));
        assert_eq!(r.next(), None);
    }
}
