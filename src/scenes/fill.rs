//! The benchmark's fill scene: a full-screen quad as two Gouraud triangles.
//!
//! `v0 (-1, -1)` red, `v1 (1, -1)` green, `v2 (1, 1)` blue, `v3 (-1, 1)`
//! white, at `z = 0`, `w = 1`; triangles `(v0, v1, v2)` and `(v0, v2, v3)`,
//! no culling. Every pixel centre is covered exactly once (the shared
//! diagonal by the top-left rule), so a frame has exactly `W x H` fragments.

use crate::math::{fx_int, Fx, Vec4};
use crate::vertex::ClipVertex;

/// The quad's corners with their colours in varyings 0..3.
pub static VERTICES: [ClipVertex<3>; 4] =
    [corner(-1, -1, [1, 0, 0]), corner(1, -1, [0, 1, 0]), corner(1, 1, [0, 0, 1]), corner(-1, 1, [1, 1, 1])];

/// The two triangles `(v0, v1, v2)` and `(v0, v2, v3)`.
pub static INDICES: [u16; 6] = [0, 1, 2, 0, 2, 3];

const fn corner(x: i32, y: i32, rgb: [i32; 3]) -> ClipVertex<3> {
    let (x, y) = (fx_int(x), fx_int(y));
    ClipVertex::from_vec4(Vec4::new(x, y, Fx::ZERO, Fx::ONE), [fx_int(rgb[0]), fx_int(rgb[1]), fx_int(rgb[2])])
}
