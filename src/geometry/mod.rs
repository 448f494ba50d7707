//! Geometry: mesh vertex data.

mod mesh_vertex;

pub use mesh_vertex::MeshVertex;
