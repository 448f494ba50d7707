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
//!
//! Everything writes into memory the caller owns and reports the sizes it
//! needs first; nothing allocates unless the `alloc` feature's conveniences
//! are used.
//!
//! # Example: an STL file to a smooth, indexed mesh, no heap
//!
//! ```
//! use fixel::geometry::load::{build_mesh, MeshMemory, Stl, STL_WELD};
//! use fixel::geometry::MeshVertex;
//! use fixel::math::{DVec3, Vec3};
//! let stl = b"solid square
//! facet normal 0 0 1
//!  outer loop
//!   vertex 0 0 0
//!   vertex 0.1E+01 0 0
//!   vertex 0 1 0
//!  endloop
//! endfacet
//! facet normal 0 0 1
//!  outer loop
//!   vertex 1 0 0
//!   vertex 1 1 0
//!   vertex 0 1 0
//!  endloop
//! Endfacet
//! endsolid square
//! ";
//! let facets = Stl::count(stl).unwrap(); // 2: room for 6 corners at most
//! assert_eq!(facets, 2);
//! let mut vertices = [MeshVertex::default(); 6];
//! let mut triangles = [[0u16; 3]; 2];
//! let (mut slots, mut scratch) = ([0u32; 12], [DVec3::ZERO; 6]);
//! let memory = MeshMemory {
//!     vertices: &mut vertices,
//!     triangles: &mut triangles,
//!     weld_slots: &mut slots,
//!     normal_scratch: &mut scratch,
//! };
//! let (mesh, _) = build_mesh(Stl::new(stl).unwrap(), STL_WELD, true, memory).unwrap();
//! // The diagonal's two corners are shared: 4 vertices, each with normal +z.
//! assert_eq!((mesh.vertices().len(), mesh.triangle_count()), (4, 2));
//! assert!(mesh.vertices().iter().all(|v| v.normal == Vec3::Z));
//! // mesh.vertices() and mesh.index_list() go straight to Pipeline::draw_indexed.
//! ```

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
