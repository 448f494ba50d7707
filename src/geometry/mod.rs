//! Geometry: meshes and where they come from.
//!
//! - Mesh data (lecture 1): [`MeshVertex`], [`Mesh`] (vertex table + face
//!   table, `&'static` tables in flash work), [`normals`], [`bounds`],
//!   written through [`MeshWriter`] into caller slices.
//! - [`load`]: ASCII and binary STL and Wavefront OBJ from byte slices, no
//!   heap, exact fixed-point numbers, welding.
//! - [`curves`] (lecture 12): quadratic and cubic spline patches, Bezier
//!   curves, continuity of joins, sampling into line strips.
//! - [`surfaces`] (lecture 13): bicubic Bezier and Coons patches and their
//!   polygonisation into triangle meshes.

pub mod bounds;

pub mod curves;
pub mod load;
mod mesh;
mod mesh_vertex;
mod mesh_writer;
pub mod normals;

pub mod surfaces;

pub use bounds::{Aabb, BoundingSphere};
#[cfg(feature = "alloc")]
pub use mesh::MeshBuf;
pub use mesh::{Mesh, VertexIndex};
pub use mesh_vertex::MeshVertex;
pub use mesh_writer::{MeshSize, MeshWriter};
