//! Clipping (lecture 3) in homogeneous clip space, before the perspective
//! divide.
//!
//! Every point is tested against planes `H . p >= 0` ([`ClipPlane`],
//! [`ClipVolume`]); a
//! triangle that crosses planes is cut by Sutherland–Hodgman into a convex
//! polygon in a bounded [`heapless`] buffer ([`ClipPolygon`]), segments by
//! the four cases of the notes ([`clip_segment`]). New vertices interpolate
//! position and varyings linearly in the homogeneous parameter, always from
//! the inside vertex towards the outside one, so an edge shared by two
//! triangles is cut at exactly the same point for both.
//!
//! The planes ([`ClipVolume`]): `w >= W_MIN` (nothing with `w <= 0` ever
//! reaches the divide), near and far, x and y against a guard band of
//! [`GUARD_BAND`] times the viewport, and up to [`MAX_USER_PLANES`] user
//! planes. Clipping x and y at the guard band rather than at the viewport
//! edge saves work and changes no pixel: the rasterizer clips to the
//! viewport and scissor exactly.

mod band_rows;
mod plane;
mod polygon;
mod segment;

pub(crate) use band_rows::{BandRows, BandSide};
pub use plane::{ClipPlane, ClipVolume, Outcode, GUARD_BAND, MAX_USER_PLANES, W_MIN};
pub use polygon::{ClipPolygon, MAX_POLYGON_VERTICES};
pub use segment::clip_segment;
