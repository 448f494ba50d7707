//! [`Facet`]: one triangle as a model reader streams it.

use crate::geometry::MeshVertex;
use crate::math::Vec3;

/// One triangle read from a model file: three corners with whatever
/// attributes the format stores, and the facet normal the file gives.
///
/// STL corners carry only positions (their `normal` and `uv` are zero) and
/// `normal` is the file's facet normal, as written (it may be zero or not
/// unit length; meshes built from STL recompute normals from the geometry).
/// OBJ corners carry `vn` and `vt` where the face names them (zero where
/// not) and `normal` is zero.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Hash)]
pub struct Facet {
    /// The corners, in the file's order (counter-clockwise seen from
    /// outside, by the convention of both formats).
    pub corners: [MeshVertex; 3],
    /// The facet normal stored in the file, or zero.
    pub normal: Vec3,
}

impl Facet {
    /// The three corner positions.
    #[must_use]
    pub fn positions(&self) -> [Vec3; 3] {
        self.corners.map(|c| c.position)
    }
}
