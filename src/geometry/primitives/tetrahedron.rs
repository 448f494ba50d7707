//! The tetrahedron of lecture 1's vertex and face tables.
//!
//! | vertex | location | | face | vertices |
//! |---|---|---|---|---|
//! | 0 | (0, 0, 0) | | 0 | 0 1 3 |
//! | 1 | (1, 0, 0) | | 1 | 0 2 1 |
//! | 2 | (0, 1, 0) | | 2 | 0 3 2 |
//! | 3 | (0, 0, 1) | | 3 | 1 2 3 |
//!
//! Every face is counter-clockwise seen from outside, so the tables draw
//! as they are with back-face culling.

use crate::geometry::{Mesh, MeshVertex};
use crate::math::{Fx, Vec2, Vec3};

/// `-1 / sqrt(3)` in 16.16, rounded.
const NEG_INV_SQRT3: Fx = Fx::from_bits(-37_838);

/// The notes' vertex table (locations).
pub const POSITIONS: [Vec3; 4] = [Vec3::ZERO, Vec3::X, Vec3::Y, Vec3::Z];

/// The notes' face table.
pub const FACES: [[u8; 3]; 4] = [[0, 1, 3], [0, 2, 1], [0, 3, 2], [1, 2, 3]];

/// The vertex table with area-weighted vertex normals (vertex 0:
/// `-(1, 1, 1) / sqrt 3`; the others: their own axis, where the slanted face
/// and two axis faces balance), as
/// [`vertex_normals`](crate::geometry::normals::vertex_normals) computes
/// them.
pub static VERTICES: [MeshVertex; 4] = [
    MeshVertex::new(POSITIONS[0], Vec3::new(NEG_INV_SQRT3, NEG_INV_SQRT3, NEG_INV_SQRT3), Vec2::ZERO),
    MeshVertex::new(POSITIONS[1], Vec3::X, Vec2::ZERO),
    MeshVertex::new(POSITIONS[2], Vec3::Y, Vec2::ZERO),
    MeshVertex::new(POSITIONS[3], Vec3::Z, Vec2::ZERO),
];

/// The faces as a static table.
pub static FACE_TABLE: [[u8; 3]; 4] = FACES;

/// The tetrahedron as a [`Mesh`] over the static tables (in flash on a
/// device).
#[must_use]
pub fn mesh() -> Mesh<'static, u8> {
    Mesh::trusted(&VERTICES, &FACE_TABLE)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::geometry::normals::vertex_normals;
    use crate::math::DVec3;

    #[test]
    fn static_normals_match_the_computed_ones() {
        let mut v = VERTICES;
        v.iter_mut().for_each(|v| v.normal = Vec3::ZERO);
        vertex_normals(&mut v, &FACES, &mut [DVec3::ZERO; 4]).unwrap();
        for (a, b) in v.iter().zip(VERTICES.iter()) {
            assert!((a.normal - b.normal).length() <= Fx::from_bits(1), "{a:?} {b:?}");
        }
        // Every face normal points away from the centroid (outside).
        let m = mesh();
        let c = Vec3::from_f32(0.25, 0.25, 0.25);
        for k in 0..4 {
            let [a, _, _] = m.positions(k).unwrap();
            assert!(m.face_normal(k).unwrap().dot(a - c) > Fx::ZERO);
        }
    }
}
