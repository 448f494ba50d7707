//! Model loading from byte slices, with no heap: ASCII STL (lecture 4's
//! TEATEST listing), binary STL and Wavefront OBJ.
//!
//! Each format is a streaming reader, an iterator of
//! `Result<`[`Facet`]`, `[`ParseError`]`>` in constant memory
//! ([`StlAscii`], [`StlBinary`], [`Obj`] with caller tables); [`build_mesh`]
//! turns any of them into an indexed [`Mesh`](super::Mesh) in caller memory,
//! welding shared corners ([`Welder`]) and averaging vertex normals for
//! Gouraud shading. With the `alloc` feature, `stl_to_mesh` and
//! `obj_to_mesh` do all of it and return a `MeshBuf`.
//!
//! # Robustness
//! Every reader returns `Ok` or an error naming the line (text) or byte
//! offset (binary) and what was expected there, for any input: truncated,
//! corrupted or hostile. No input panics, allocates, or loops without
//! consuming bytes, and a reader that returned an error yields nothing
//! more, so a damaged file is never mistaken for a shorter complete one.
//! The crate's tests feed every prefix of valid files and random byte
//! flips to all three readers; `fuzz/` has a `cargo fuzz` target for each.
//!
//! # Numbers
//! Coordinates become [`Fx`](crate::math::Fx) by exact integer conversion
//! ([`number`]): decimal text, exponent notation included, and IEEE
//! single-precision bits both round to the nearest step, ties to even.
//! Values outside [-32768, 32768) are errors, not silently clamped.

mod build;
mod error;
mod facet;
pub mod number;
mod obj;
mod stl_ascii;
mod stl_binary;
mod text;
mod weld;

pub use build::{build_mesh, BuildReport, MeshMemory};
pub use error::{Location, ParseError};
pub use facet::Facet;
pub use obj::{Obj, ObjCounts, ObjTables};
pub use stl_ascii::StlAscii;
pub use stl_binary::{StlBinary, FACET_LEN, HEADER_LEN};
pub use weld::{WeldMode, Welder};

/// An STL file of either kind, as one facet stream.
#[derive(Clone, Debug)]
pub enum Stl<'a> {
    /// A text file.
    Ascii(StlAscii<'a>),
    /// A binary file.
    Binary(StlBinary<'a>),
}

impl<'a> Stl<'a> {
    /// Chooses the reader: binary when the length is exactly what the
    /// binary header's facet count says (binary headers may themselves begin
    /// with `solid`), else ASCII when the text begins with `solid`, else
    /// binary (whose length error then describes the problem).
    pub fn new(bytes: &'a [u8]) -> Result<Self, ParseError> {
        if let Ok(b) = StlBinary::new(bytes) {
            return Ok(Self::Binary(b));
        }
        let start = bytes.iter().position(|&c| !text::is_space(c)).unwrap_or(bytes.len());
        if bytes.get(start..start + 5).is_some_and(|w| w.eq_ignore_ascii_case(b"solid")) {
            return Ok(Self::Ascii(StlAscii::new(bytes)));
        }
        StlBinary::new(bytes).map(Self::Binary)
    }

    /// Checks the whole file and counts its facets (the triangle capacity a
    /// mesh needs; vertices are at most three times as many).
    pub fn count(bytes: &'a [u8]) -> Result<usize, ParseError> {
        let mut n = 0usize;
        for f in Self::new(bytes)? {
            f?;
            n += 1;
        }
        Ok(n)
    }
}

impl Iterator for Stl<'_> {
    type Item = Result<Facet, ParseError>;

    fn next(&mut self) -> Option<Self::Item> {
        match self {
            Self::Ascii(r) => r.next(),
            Self::Binary(r) => r.next(),
        }
    }
}

impl core::iter::FusedIterator for Stl<'_> {}

/// The weld tolerance `stl_to_mesh` uses: positions within `2^-12` (about
/// 2.4e-4) on every axis merge, which joins the corners that STL writers
/// print with six significant digits (lecture 4's listing has
/// `(16.6819, 48.3135, 2.2148)` and `(16.6819, 48.3134, 2.2147)` for one
/// corner).
pub const STL_WELD: WeldMode = WeldMode::Position { shift: 4 };

/// Loads an STL file (either kind) into an owned, welded mesh with smooth
/// vertex normals (`alloc` feature).
#[cfg(feature = "alloc")]
pub fn stl_to_mesh(bytes: &[u8]) -> Result<super::MeshBuf, crate::Error> {
    let t = Stl::count(bytes)?;
    into_owned(Stl::new(bytes)?, t, STL_WELD, true)
}

/// Loads an OBJ file into an owned mesh (`alloc` feature). Corners naming
/// the same values share a vertex; if the file has no `vn`, normals are
/// averaged from the geometry.
#[cfg(feature = "alloc")]
pub fn obj_to_mesh(bytes: &[u8]) -> Result<super::MeshBuf, crate::Error> {
    use crate::math::{Vec2, Vec3};
    use alloc::vec;
    let c = Obj::counts(bytes)?;
    let (mut p, mut t, mut n) = (vec![Vec3::ZERO; c.positions], vec![Vec2::ZERO; c.uvs], vec![Vec3::ZERO; c.normals]);
    let reader = Obj::new(bytes, ObjTables { positions: &mut p, uvs: &mut t, normals: &mut n });
    into_owned(reader, c.triangles, WeldMode::Exact, c.normals == 0)
}

#[cfg(feature = "alloc")]
fn into_owned(
    facets: impl Iterator<Item = Result<Facet, ParseError>>,
    triangles: usize,
    mode: WeldMode,
    smooth: bool,
) -> Result<super::MeshBuf, crate::Error> {
    use crate::math::DVec3;
    use alloc::vec;
    let corners = triangles.saturating_mul(3);
    let mut vertices = vec![super::MeshVertex::default(); corners];
    let mut tris = vec![[0u32; 3]; triangles];
    let mut slots = vec![0u32; corners.saturating_mul(2).max(1)];
    let mut scratch = vec![DVec3::ZERO; corners];
    let memory = MeshMemory {
        vertices: &mut vertices,
        triangles: &mut tris,
        weld_slots: &mut slots,
        normal_scratch: &mut scratch,
    };
    let (_, report) = build_mesh(facets, mode, smooth, memory)?;
    vertices.truncate(report.size.vertices);
    tris.truncate(report.size.triangles);
    Ok(super::MeshBuf { vertices, triangles: tris })
}
