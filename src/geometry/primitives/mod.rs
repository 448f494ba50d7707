//! Procedural primitives: the notes' [`tetrahedron`], a [`cube`] (both
//! constant tables, usable from flash), and generated meshes — UV sphere,
//! cylinder, cone, torus, plane grid and the Utah [`teapot`](mod@teapot) from its Bezier
//! patches.
//!
//! Generated shapes are parametric [`Patch`](crate::geometry::surfaces::Patch)es
//! polygonised by [`polygonise`](crate::geometry::surfaces::polygonise), the
//! same path as any curved surface: each `*_size` function reports the
//! room the generator needs (an upper bound: triangles that collapse at a
//! pole or apex are left out), and each generator writes through a
//! [`MeshWriter`](crate::geometry::MeshWriter) into caller slices and
//! returns what it wrote.
//!
//! ```
//! use fixel::geometry::primitives::{uv_sphere, uv_sphere_size};
//! use fixel::geometry::{MeshVertex, MeshWriter};
//! use fixel::math::Fx;
//! const SIZE: fixel::geometry::MeshSize = uv_sphere_size(32, 32);
//! let mut v = [MeshVertex::default(); SIZE.vertices];
//! let mut t = [[0u16; 3]; SIZE.triangles];
//! let mut out = MeshWriter::new(&mut v, &mut t);
//! let written = uv_sphere(Fx::ONE, 32, 32, &mut out).unwrap();
//! assert_eq!((written.vertices, written.triangles), (1089, 1984));
//! ```

mod angle;
pub mod cube;
mod lathe;
mod plane_grid;
mod solids;
pub mod teapot;
pub mod teapot_data;
pub mod tetrahedron;
mod torus;
mod uv_sphere;

pub use angle::{sin_cos_of, PI_WIDE, TAU_WIDE};
pub use lathe::Lathe;
pub use plane_grid::{plane_grid, plane_grid_size, PlaneGrid};
pub use solids::{cone, cylinder, solid_size};
pub use teapot::{teapot, teapot_size};
pub use torus::{torus, torus_size, Torus};
pub use uv_sphere::{uv_sphere, uv_sphere_size, UvSphere};
