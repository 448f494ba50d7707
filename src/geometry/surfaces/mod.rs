//! Surfaces (lecture 13): parametric patches and their polygonisation.
//!
//! - [`Patch`]: `P(mu, nu)` with partial derivatives and normals;
//! - [`BezierPatch`]: the bicubic Bezier patch (the teapot's);
//! - [`CoonsPatch`]: the surface between four boundary curves, and
//!   [`PointGrid`], which builds one per cell of a terrain grid;
//! - [`fn@polygonise`]: any patch to a triangle mesh at a chosen resolution,
//!   with vertex normals for Gouraud or Phong shading.

mod bezier_patch;
mod coons;
mod patch;
mod point_grid;
mod polygonise;

pub use bezier_patch::BezierPatch;
pub use coons::CoonsPatch;
pub use patch::Patch;
pub use point_grid::{CubicCoons, PointGrid};
pub use polygonise::{polygonise, polygonised_size};
