//! [`SceneMesh`]: a mesh shared by any number of scene nodes (lecture 1,
//! "multiple instances: the same object may appear at different places or
//! different sizes"), with its bounding sphere for culling.

use crate::geometry::{BoundingSphere, Mesh, MeshVertex};
use crate::Error;

/// A triangle index list of any of the index widths meshes come in.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum IndexList<'m> {
    /// 8-bit indices (e.g. the constant cube).
    U8(&'m [u8]),
    /// 16-bit indices.
    U16(&'m [u16]),
    /// 32-bit indices.
    U32(&'m [u32]),
}

/// The index types a [`SceneMesh`] can be made from.
pub trait SceneIndex: crate::primitive::Index {
    /// The list as an [`IndexList`].
    fn list(indices: &[Self]) -> IndexList<'_>;
}

impl SceneIndex for u8 {
    fn list(indices: &[Self]) -> IndexList<'_> {
        IndexList::U8(indices)
    }
}
impl SceneIndex for u16 {
    fn list(indices: &[Self]) -> IndexList<'_> {
        IndexList::U16(indices)
    }
}
impl SceneIndex for u32 {
    fn list(indices: &[Self]) -> IndexList<'_> {
        IndexList::U32(indices)
    }
}

/// Which entry of the mesh table a node draws.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, PartialOrd, Ord)]
pub struct MeshId(pub u16);

/// One entry of a scene's mesh table: the vertices, the triangle list and a
/// bounding sphere in model space.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct SceneMesh<'m> {
    /// The vertex table.
    pub vertices: &'m [MeshVertex],
    /// The triangle list (indices checked when the [`Mesh`] was built).
    pub indices: IndexList<'m>,
    /// A sphere containing every vertex.
    pub bounds: BoundingSphere,
}

impl<'m> SceneMesh<'m> {
    /// A table entry for `mesh`, with its bounding sphere
    /// ([`BoundingSphere::from_points`]). [`Error::InvalidDimensions`] for a
    /// mesh without vertices.
    pub fn new<I: SceneIndex>(mesh: Mesh<'m, I>) -> Result<Self, Error> {
        let bounds = mesh.bounding_sphere().ok_or(Error::InvalidDimensions)?;
        Ok(Self { vertices: mesh.vertices(), indices: I::list(mesh.index_list()), bounds })
    }
}
