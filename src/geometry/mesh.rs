//! [`Mesh`]: the numerical and topological data of lecture 1 — a vertex
//! table and a face table of triangles indexing into it — borrowed from
//! anywhere, `&'static` tables in flash included.

use super::bounds::{Aabb, BoundingSphere};
use super::normals::face_normal;
use super::MeshVertex;
use crate::math::Vec3;
use crate::primitive::Index;
use crate::Error;

/// An index type a mesh can be written with: [`Index`] plus the checked
/// conversion back from `usize`.
pub trait VertexIndex: Index {
    /// `i` as this type, or `None` if it does not fit.
    fn from_usize(i: usize) -> Option<Self>;
}

impl VertexIndex for u8 {
    fn from_usize(i: usize) -> Option<Self> {
        u8::try_from(i).ok()
    }
}
impl VertexIndex for u16 {
    fn from_usize(i: usize) -> Option<Self> {
        u16::try_from(i).ok()
    }
}
impl VertexIndex for u32 {
    fn from_usize(i: usize) -> Option<Self> {
        u32::try_from(i).ok()
    }
}
impl VertexIndex for usize {
    fn from_usize(i: usize) -> Option<Self> {
        Some(i)
    }
}

/// An indexed triangle mesh: a vertex table (positions with per-vertex
/// normals and texture coordinates) and a face table of index triples,
/// counter-clockwise seen from outside.
///
/// Built with [`Mesh::new`], every index is known to be in range, so the
/// accessors never fail. The tables may be `static` (in flash):
///
/// ```
/// use fixel::geometry::{Mesh, MeshVertex};
/// use fixel::math::Vec3;
/// static VERTICES: [MeshVertex; 3] = [
///     MeshVertex::new(Vec3::ZERO, Vec3::Z, fixel::math::Vec2::ZERO),
///     MeshVertex::new(Vec3::X, Vec3::Z, fixel::math::Vec2::ZERO),
///     MeshVertex::new(Vec3::Y, Vec3::Z, fixel::math::Vec2::ZERO),
/// ];
/// static FACES: [[u8; 3]; 1] = [[0, 1, 2]];
/// let m: Mesh<'static, u8> = Mesh::new(&VERTICES, &FACES).unwrap();
/// assert_eq!(m.face_normal(0), Some(Vec3::Z));
/// assert!(Mesh::new(&VERTICES, &[[0u8, 1, 3]]).is_err());
/// ```
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Mesh<'a, I = u16> {
    vertices: &'a [MeshVertex],
    triangles: &'a [[I; 3]],
}

impl<'a, I: Index> Mesh<'a, I> {
    /// A mesh over the two tables; [`Error::IndexOutOfBounds`] if a face
    /// names a vertex past the end of the vertex table.
    pub fn new(vertices: &'a [MeshVertex], triangles: &'a [[I; 3]]) -> Result<Self, Error> {
        let len = vertices.len();
        if let Some(&bad) = triangles.iter().flatten().find(|i| i.to_usize() >= len) {
            return Err(Error::IndexOutOfBounds { index: bad.to_usize(), len });
        }
        Ok(Self { vertices, triangles })
    }

    /// A mesh whose indices the caller has already checked.
    pub(crate) const fn trusted(vertices: &'a [MeshVertex], triangles: &'a [[I; 3]]) -> Self {
        Self { vertices, triangles }
    }

    /// The vertex table.
    #[must_use]
    pub fn vertices(&self) -> &'a [MeshVertex] {
        self.vertices
    }

    /// The face table.
    #[must_use]
    pub fn triangles(&self) -> &'a [[I; 3]] {
        self.triangles
    }

    /// The face table as one flat index list, for
    /// [`Pipeline::draw_indexed`](crate::pipeline::Pipeline::draw_indexed)
    /// with [`Topology::TriangleList`](crate::primitive::Topology::TriangleList).
    #[must_use]
    pub fn index_list(&self) -> &'a [I] {
        self.triangles.as_flattened()
    }

    /// Number of triangles.
    #[must_use]
    pub fn triangle_count(&self) -> usize {
        self.triangles.len()
    }

    /// The three vertices of triangle `k`, or `None` past the end.
    #[must_use]
    pub fn triangle(&self, k: usize) -> Option<[MeshVertex; 3]> {
        let t = self.triangles.get(k)?;
        // In range: checked by `new`.
        Some(t.map(|i| self.vertices.get(i.to_usize()).copied().unwrap_or_default()))
    }

    /// The corner positions of triangle `k`.
    #[must_use]
    pub fn positions(&self, k: usize) -> Option<[Vec3; 3]> {
        self.triangle(k).map(|t| t.map(|v| v.position))
    }

    /// The unit normal of triangle `k` from its winding (lecture 3: the
    /// cross product of two edges), or `None` for a degenerate triangle.
    #[must_use]
    pub fn face_normal(&self, k: usize) -> Option<Vec3> {
        let [a, b, c] = self.positions(k)?;
        face_normal(a, b, c)
    }

    /// The axis-aligned box around all vertices (`None` for no vertices).
    #[must_use]
    pub fn bounds(&self) -> Option<Aabb> {
        Aabb::from_points(self.vertices.iter().map(|v| v.position))
    }

    /// A sphere containing all vertices (`None` for no vertices); see
    /// [`BoundingSphere::from_points`].
    #[must_use]
    pub fn bounding_sphere(&self) -> Option<BoundingSphere> {
        BoundingSphere::from_points(self.vertices.iter().map(|v| v.position))
    }
}

/// An owned mesh (with the `alloc` feature): what the loaders' conveniences
/// return.
#[cfg(feature = "alloc")]
#[derive(Clone, Debug, Default, PartialEq, Eq)]
pub struct MeshBuf {
    /// The vertex table.
    pub vertices: alloc::vec::Vec<MeshVertex>,
    /// The face table.
    pub triangles: alloc::vec::Vec<[u32; 3]>,
}

#[cfg(feature = "alloc")]
impl MeshBuf {
    /// A borrowed view (indices were checked when the mesh was built).
    pub fn as_mesh(&self) -> Result<Mesh<'_, u32>, Error> {
        Mesh::new(&self.vertices, &self.triangles)
    }
}
