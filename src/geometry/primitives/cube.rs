//! A cube from -1 to 1 on every axis, as constant tables: 24 vertices (four
//! per face, with the face's normal and texture coordinates) and 12
//! triangles, counter-clockwise seen from outside.

use crate::geometry::{Mesh, MeshVertex};
use crate::math::{Fx, Vec2, Vec3};

/// Each face: outward normal `n` and in-plane axes `u`, `v` with
/// `u x v = n`, as integer vectors.
const FACES: [[[i32; 3]; 3]; 6] = [
    [[1, 0, 0], [0, 0, -1], [0, 1, 0]],
    [[-1, 0, 0], [0, 0, 1], [0, 1, 0]],
    [[0, 1, 0], [1, 0, 0], [0, 0, -1]],
    [[0, -1, 0], [1, 0, 0], [0, 0, 1]],
    [[0, 0, 1], [1, 0, 0], [0, 1, 0]],
    [[0, 0, -1], [-1, 0, 0], [0, 1, 0]],
];

const fn vec(v: [i32; 3]) -> Vec3 {
    Vec3::new(Fx::from_bits(v[0] << 16), Fx::from_bits(v[1] << 16), Fx::from_bits(v[2] << 16))
}

const fn build_vertices() -> [MeshVertex; 24] {
    let mut out = [MeshVertex::new(Vec3::ZERO, Vec3::ZERO, Vec2::ZERO); 24];
    // Corners (-u-v), (+u-v), (+u+v), (-u+v): counter-clockwise about n.
    let signs = [[-1, -1], [1, -1], [1, 1], [-1, 1]];
    let mut f = 0;
    while f < 6 {
        let [n, u, v] = FACES[f];
        let mut k = 0;
        while k < 4 {
            let [su, sv] = signs[k];
            let p = [n[0] + su * u[0] + sv * v[0], n[1] + su * u[1] + sv * v[1], n[2] + su * u[2] + sv * v[2]];
            let uv = Vec2::new(Fx::from_bits(((su + 1) / 2) << 16), Fx::from_bits(((sv + 1) / 2) << 16));
            out[4 * f + k] = MeshVertex::new(vec(p), vec(n), uv);
            k += 1;
        }
        f += 1;
    }
    out
}

const fn build_triangles() -> [[u8; 3]; 12] {
    let mut out = [[0u8; 3]; 12];
    let mut f = 0;
    while f < 6 {
        let b = 4 * f as u8;
        out[2 * f] = [b, b + 1, b + 2];
        out[2 * f + 1] = [b, b + 2, b + 3];
        f += 1;
    }
    out
}

/// The 24 vertices.
pub static VERTICES: [MeshVertex; 24] = build_vertices();

/// The 12 triangles.
pub static TRIANGLES: [[u8; 3]; 12] = build_triangles();

/// The cube as a [`Mesh`] over the static tables.
#[must_use]
pub fn mesh() -> Mesh<'static, u8> {
    Mesh::trusted(&VERTICES, &TRIANGLES)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn faces_wind_outwards_and_carry_their_normals() {
        let m = mesh();
        for k in 0..12 {
            let t = m.triangle(k).unwrap();
            assert_eq!(m.face_normal(k), Some(t[0].normal), "triangle {k}");
            assert!(t.iter().all(|v| v.normal == t[0].normal));
        }
        let b = m.bounds().unwrap();
        assert_eq!((b.min, b.max), (-vec([1, 1, 1]), vec([1, 1, 1])));
    }
}
