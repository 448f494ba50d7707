//! Face normals from the winding (lecture 3: "the cross product of two edge
//! vectors") and vertex normals averaged over the faces around a vertex,
//! weighted by face area (the length of the cross product), as Gouraud
//! shading needs them.

use super::MeshVertex;
use crate::math::wide::saturate_i64;
use crate::math::{DVec3, Fx64, Vec3};
use crate::primitive::Index;
use crate::Error;

/// `(b - a) x (c - a)` exactly, in raw units of `2^-32` (the product of two
/// 16.16 differences); each component fits 67 bits.
#[must_use]
pub fn cross_exact(a: Vec3, b: Vec3, c: Vec3) -> [i128; 3] {
    let d = |p: Vec3, q: Vec3| {
        [
            q.x.to_bits() as i128 - p.x.to_bits() as i128,
            q.y.to_bits() as i128 - p.y.to_bits() as i128,
            q.z.to_bits() as i128 - p.z.to_bits() as i128,
        ]
    };
    let (u, v) = (d(a, b), d(a, c));
    [u[1] * v[2] - u[2] * v[1], u[2] * v[0] - u[0] * v[2], u[0] * v[1] - u[1] * v[0]]
}

/// The unit vector along an exact integer vector (any scale), or `None` for
/// zero. The vector is first scaled by a power of two so its largest
/// component has 60 bits, which keeps full precision for tiny and huge
/// inputs alike.
#[must_use]
pub fn unit_of(v: [i128; 3]) -> Option<Vec3> {
    let m = v.iter().map(|c| c.unsigned_abs()).max()?;
    if m == 0 {
        return None;
    }
    let bits = 128 - m.leading_zeros() as i32; // m < 2^bits
    let s = bits - 60;
    let scaled = v.map(|c| if s >= 0 { c >> s } else { c << -s });
    DVec3::new(
        Fx64::from_bits(saturate_i64(scaled[0])),
        Fx64::from_bits(saturate_i64(scaled[1])),
        Fx64::from_bits(saturate_i64(scaled[2])),
    )
    .try_normalize()
    .map(DVec3::to_vec3)
}

/// The unit normal of triangle `(a, b, c)`: counter-clockwise corners give
/// the normal pointing towards the viewer (right-hand rule). `None` for a
/// degenerate triangle.
#[must_use]
pub fn face_normal(a: Vec3, b: Vec3, c: Vec3) -> Option<Vec3> {
    unit_of(cross_exact(a, b, c))
}

/// The area vector `(b - a) x (c - a)` (twice the area, along the normal)
/// in 32.32, saturating for triangles with an area beyond `2^30`.
#[must_use]
pub fn area_vector(a: Vec3, b: Vec3, c: Vec3) -> DVec3 {
    // The exact cross product has 2 * 16 = 32 fractional bits: already 32.32.
    let [x, y, z] = cross_exact(a, b, c);
    DVec3::new(Fx64::from_bits(saturate_i64(x)), Fx64::from_bits(saturate_i64(y)), Fx64::from_bits(saturate_i64(z)))
}

/// Sets every vertex normal to the area-weighted average of the normals of
/// the triangles that use it: `n_v = normalize(sum (b - a) x (c - a))`.
///
/// `scratch` holds one accumulator per vertex (at least `vertices.len()`,
/// else [`Error::ScratchTooSmall`]); indices past the vertex table give
/// [`Error::IndexOutOfBounds`] before anything is written. A vertex used by
/// no triangle, or only by degenerate ones, gets a zero normal.
pub fn vertex_normals<I: Index>(
    vertices: &mut [MeshVertex],
    triangles: &[[I; 3]],
    scratch: &mut [DVec3],
) -> Result<(), Error> {
    let n = vertices.len();
    let Some(acc) = scratch.get_mut(..n) else {
        return Err(Error::ScratchTooSmall { needed: n, available: scratch.len() });
    };
    if let Some(&bad) = triangles.iter().flatten().find(|i| i.to_usize() >= n) {
        return Err(Error::IndexOutOfBounds { index: bad.to_usize(), len: n });
    }
    acc.fill(DVec3::ZERO);
    for t in triangles {
        let [i, j, k] = t.map(|i| i.to_usize());
        let w = area_vector(vertices[i].position, vertices[j].position, vertices[k].position);
        for v in [i, j, k] {
            acc[v] = acc[v] + w;
        }
    }
    for (v, a) in vertices.iter_mut().zip(acc.iter()) {
        let bits = [a.x.to_bits() as i128, a.y.to_bits() as i128, a.z.to_bits() as i128];
        v.normal = unit_of(bits).unwrap_or(Vec3::ZERO);
    }
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::math::Fx;

    fn v(x: f32, y: f32, z: f32) -> Vec3 {
        Vec3::from_f32(x, y, z)
    }

    #[test]
    fn face_normals_follow_the_winding() {
        assert_eq!(face_normal(v(0.0, 0.0, 0.0), v(1.0, 0.0, 0.0), v(0.0, 1.0, 0.0)), Some(Vec3::Z));
        assert_eq!(face_normal(v(0.0, 0.0, 0.0), v(0.0, 1.0, 0.0), v(1.0, 0.0, 0.0)), Some(-Vec3::Z));
        assert_eq!(face_normal(v(0.0, 0.0, 0.0), v(1.0, 1.0, 1.0), v(2.0, 2.0, 2.0)), None);
        // A triangle of three 16.16 steps still has an exact normal.
        let s = Fx::from_bits(1);
        let n = face_normal(Vec3::ZERO, Vec3::new(s, Fx::ZERO, Fx::ZERO), Vec3::new(Fx::ZERO, Fx::ZERO, s));
        assert_eq!(n, Some(-Vec3::Y));
    }

    #[test]
    fn vertex_normals_are_area_weighted() {
        // Vertex 0 is shared by a face with normal +z (area 1/2) and one with
        // normal +x three times as large: the average is (3, 0, 1) / sqrt(10).
        let p = [v(0.0, 0.0, 0.0), v(1.0, 0.0, 0.0), v(0.0, 1.0, 0.0), v(0.0, 3.0, 0.0), v(0.0, 0.0, 1.0)];
        let mut verts = p.map(|p| MeshVertex { position: p, ..MeshVertex::default() });
        let tris: [[u8; 3]; 2] = [[0, 1, 2], [0, 3, 4]];
        let mut scratch = [DVec3::ZERO; 5];
        vertex_normals(&mut verts, &tris, &mut scratch).unwrap();
        let n = verts[0].normal;
        assert!((n - v(0.948_683_3, 0.0, 0.316_227_8)).length() <= Fx::from_bits(1), "{n:?}");
        assert_eq!(verts[1].normal, Vec3::Z);
        assert_eq!(verts[3].normal, Vec3::X);
        assert_eq!(
            vertex_normals(&mut verts, &tris, &mut scratch[..3]),
            Err(Error::ScratchTooSmall { needed: 5, available: 3 })
        );
        assert_eq!(
            vertex_normals(&mut verts[..3], &tris, &mut scratch),
            Err(Error::IndexOutOfBounds { index: 3, len: 3 })
        );
    }
}
