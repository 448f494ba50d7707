//! Geometry: meshes and where they come from.
//!
//! - Mesh data (lecture 1): [`MeshVertex`], [`Mesh`] (vertex table + face
//!   table, `&'static` tables in flash work), [`normals`], [`bounds`],
//!   written through [`MeshWriter`] into caller slices.
//! - [`primitives`]: the notes' tetrahedron, cube, UV sphere, cylinder,
//!   cone, torus, plane grid and the Utah teapot from its Bezier patches.
//! - [`load`]: ASCII and binary STL and Wavefront OBJ from byte slices, no
//!   heap, exact fixed-point numbers, welding.
//! - [`containment`] (lecture 3): plane equations, convexity, point
//!   containment (sign test, ray parity) and segment clipping against
//!   convex and concave volumes.
//! - [`curves`] (lecture 12): quadratic and cubic spline patches, Bezier
//!   curves, continuity of joins, sampling into line strips.
//! - [`surfaces`] (lecture 13): bicubic Bezier and Coons patches and their
//!   polygonisation into triangle meshes.

pub mod bounds;
pub mod containment;

pub mod curves;
pub mod load;
mod mesh;
mod mesh_vertex;
mod mesh_writer;
pub mod normals;
pub mod primitives;

pub mod surfaces;

pub use bounds::{Aabb, BoundingSphere};
#[cfg(feature = "alloc")]
pub use mesh::MeshBuf;
pub use mesh::{Mesh, VertexIndex};
pub use mesh_vertex::MeshVertex;
pub use mesh_writer::{MeshSize, MeshWriter};
