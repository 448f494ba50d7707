//! The small polyhedra of the notes' examples, as constant tables.

use super::lambert::ColoredVertex;
use crate::math::{Fx, Vec3};

const fn f(v: i32) -> Fx {
    Fx::from_bits(v << 16)
}

const fn v3(x: i32, y: i32, z: i32) -> Vec3 {
    Vec3::new(f(x), f(y), f(z))
}

/// The tetrahedron of lecture 1: vertex table `(0,0,0) (1,0,0) (0,1,0)
/// (0,0,1)`.
pub const TETRAHEDRON_VERTICES: [Vec3; 4] = [v3(0, 0, 0), v3(1, 0, 0), v3(0, 1, 0), v3(0, 0, 1)];

/// The tetrahedron's face table, as printed in lecture 1.
pub const TETRAHEDRON_FACES: [[u16; 3]; 4] = [[0, 1, 3], [0, 2, 1], [0, 3, 2], [1, 2, 3]];

/// The unit cube's corners, `(+-1, +-1, +-1)`; corner `k` has x from bit 0,
/// y from bit 1, z from bit 2.
pub const CUBE_CORNERS: [Vec3; 8] = {
    let mut c = [Vec3::ZERO; 8];
    let mut k = 0;
    while k < 8 {
        c[k] = v3(if k & 1 != 0 { 1 } else { -1 }, if k & 2 != 0 { 1 } else { -1 }, if k & 4 != 0 { 1 } else { -1 });
        k += 1;
    }
    c
};

/// The cube's twelve edges as corner pairs (for wireframes).
pub const CUBE_EDGES: [[u16; 2]; 12] =
    [[0, 1], [2, 3], [4, 5], [6, 7], [0, 2], [1, 3], [4, 6], [5, 7], [0, 4], [1, 5], [2, 6], [3, 7]];

/// The cube's faces as corner quads, counter-clockwise seen from outside, and
/// each face's normal axis.
const CUBE_QUADS: [([u8; 4], [i32; 3]); 6] = [
    ([1, 3, 7, 5], [1, 0, 0]),
    ([0, 4, 6, 2], [-1, 0, 0]),
    ([2, 6, 7, 3], [0, 1, 0]),
    ([0, 1, 5, 4], [0, -1, 0]),
    ([4, 5, 7, 6], [0, 0, 1]),
    ([0, 2, 3, 1], [0, 0, -1]),
];

/// Face colours of the solid cube.
const FACE_COLORS: [[i32; 3]; 6] = [
    [0xE0, 0x40, 0x30],
    [0x30, 0xA0, 0xE0],
    [0x50, 0xD0, 0x50],
    [0xE0, 0xC0, 0x30],
    [0xC0, 0x50, 0xD0],
    [0xF0, 0xF0, 0xF0],
];

/// The solid cube: 24 vertices (4 per face, each with its face's normal and
/// colour) so faces shade independently.
pub const CUBE_VERTICES: [ColoredVertex; 24] = {
    let mut out = [ColoredVertex { position: Vec3::ZERO, normal: Vec3::ZERO, color: [Fx::ZERO; 3] }; 24];
    let mut face = 0;
    while face < 6 {
        let (quad, n) = CUBE_QUADS[face];
        let c = FACE_COLORS[face];
        let mut k = 0;
        while k < 4 {
            out[face * 4 + k] = ColoredVertex {
                position: CUBE_CORNERS[quad[k] as usize],
                normal: v3(n[0], n[1], n[2]),
                color: [
                    Fx::from_bits(c[0] * 65536 / 255),
                    Fx::from_bits(c[1] * 65536 / 255),
                    Fx::from_bits(c[2] * 65536 / 255),
                ],
            };
            k += 1;
        }
        face += 1;
    }
    out
};

/// The solid cube's triangles (two per face) into [`CUBE_VERTICES`].
pub const CUBE_INDICES: [u16; 36] = {
    let mut out = [0u16; 36];
    let mut face = 0;
    while face < 6 {
        let b = (face * 4) as u16;
        let t = [b, b + 1, b + 2, b, b + 2, b + 3];
        let mut k = 0;
        while k < 6 {
            out[face * 6 + k] = t[k];
            k += 1;
        }
        face += 1;
    }
    out
};

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn cube_faces_wind_outwards() {
        // For each triangle, (b - a) x (c - a) points along the face normal.
        for t in CUBE_INDICES.chunks(3) {
            let [a, b, c] = [t[0], t[1], t[2]].map(|k| CUBE_VERTICES[k as usize]);
            let n = (b.position - a.position).cross(c.position - a.position);
            assert!(n.dot(a.normal) > Fx::ZERO);
        }
        assert_eq!(CUBE_CORNERS[7], v3(1, 1, 1));
    }
}
