//! Containment and clipping against arbitrary objects (lecture 3).
//!
//! - [`Plane`]: the plane equation of a face, exact side tests and signed
//!   point-to-plane distance;
//! - convex objects: [`is_convex`], [`contains_convex`] (the sign test),
//!   [`contains_by_normals`] (the vector form `n . (P - A) > 0`),
//!   [`is_inner_normal`];
//! - concave objects: [`polygon_contains`] and [`polyhedron_contains`] by
//!   ray-crossing parity;
//! - clipping a segment: [`ConvexVolume::clip_segment`] (one segment) and
//!   [`clip_segment_concave`] (alternating inside/outside pieces).
//!
//! Every test is an exact integer sign test on 16.16 input: no rounding
//! decides a side.

mod convex;
mod plane;
mod ray_parity;
mod segment_clip;

pub use convex::{contains_by_normals, contains_convex, facing, is_convex, is_inner_normal};
pub use plane::Plane;
pub use ray_parity::{polygon_contains, polyhedron_contains};
pub use segment_clip::{clip_segment_concave, ConvexVolume};
