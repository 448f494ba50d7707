//! Convex objects (lecture 3): the convexity test, containment by the sign
//! test and by the vector form `n . (P - A)`, and inner normals.

use super::plane::Plane;
use crate::geometry::Mesh;
use crate::math::Vec3;
use crate::primitive::Index;
use core::cmp::Ordering;

/// `n . (p - a)` exactly, in units of `2^-32` (the sign is what counts).
#[must_use]
pub fn facing(n: Vec3, a: Vec3, p: Vec3) -> i128 {
    let d = |q: crate::math::Fx, r: crate::math::Fx| q.to_bits() as i128 - r.to_bits() as i128;
    n.x.to_bits() as i128 * d(p.x, a.x) + n.y.to_bits() as i128 * d(p.y, a.y) + n.z.to_bits() as i128 * d(p.z, a.z)
}

/// Whether `n` is an inner normal of a face of a convex object (lecture 3):
/// `a` is a vertex of the face, `other` any vertex of the object off the
/// face; `n . (other - a) > 0` means `n` points into the object.
///
/// ```
/// use fixel::geometry::containment::is_inner_normal;
/// use fixel::math::Vec3;
/// // Lecture 3's problem: face 3x + 5y + 7z + 1 = 0, v = (-1, -1, 1), w = (1, 1, 1).
/// let v3 = Vec3::from_f32;
/// assert!(is_inner_normal(v3(3.0, 5.0, 7.0), v3(-1.0, -1.0, 1.0), v3(1.0, 1.0, 1.0)));
/// ```
#[must_use]
pub fn is_inner_normal(n: Vec3, a: Vec3, other: Vec3) -> bool {
    facing(n, a, other) > 0
}

/// The vector test for containment (lecture 3): `p` is inside a convex
/// object if `n . (p - A) > 0` for every face, with `n` the face's inner
/// normal and `A` a point of the face. Points on a face are not inside.
#[must_use]
pub fn contains_by_normals(faces: impl IntoIterator<Item = (Vec3, Vec3)>, p: Vec3) -> bool {
    faces.into_iter().all(|(n, a)| facing(n, a, p) > 0)
}

/// The side of `plane` the object is on: the sign of `F` at the first
/// vertex not on the plane ("choose an object point not on the face").
fn object_side<I: Index>(mesh: &Mesh<'_, I>, plane: &Plane) -> Ordering {
    mesh.vertices().iter().map(|v| plane.side(v.position)).find(|s| *s != Ordering::Equal).unwrap_or(Ordering::Equal)
}

/// Lecture 3's convexity test: for each face, every vertex of the object
/// lies on one side of the face's plane (or on it). A flat mesh (all
/// vertices on one face's plane) is not a convex solid; degenerate faces
/// are skipped. Time `O(faces x vertices)`, exact.
#[must_use]
pub fn is_convex<I: Index>(mesh: &Mesh<'_, I>) -> bool {
    (0..mesh.triangle_count()).all(|k| {
        let Some([a, b, c]) = mesh.positions(k) else { return false };
        let plane = Plane::through(a, b, c);
        if plane.is_degenerate() {
            return true;
        }
        let side = object_side(mesh, &plane);
        side != Ordering::Equal
            && mesh
                .vertices()
                .iter()
                .all(|v| matches!(plane.side(v.position), Ordering::Equal) || plane.side(v.position) == side)
    })
}

/// Lecture 3's containment test for a convex object: `p` is inside if for
/// every face `sign(F(p))` equals the sign of `F` at an object point off
/// the face. Points on a face are not inside (their sign is zero).
#[must_use]
pub fn contains_convex<I: Index>(mesh: &Mesh<'_, I>, p: Vec3) -> bool {
    (0..mesh.triangle_count()).all(|k| {
        let Some([a, b, c]) = mesh.positions(k) else { return false };
        let plane = Plane::through(a, b, c);
        plane.is_degenerate() || plane.side(p) == object_side(mesh, &plane)
    })
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::geometry::primitives::{cube, tetrahedron};
    use crate::math::Fx;

    fn v(x: f32, y: f32, z: f32) -> Vec3 {
        Vec3::from_f32(x, y, z)
    }

    #[test]
    fn the_notes_problem() {
        // Face 3x + 5y + 7z + 1 = 0 through v = (-1, -1, 1): 3*-1 + 5*-1 + 7 + 1 = 0.
        let plane = Plane::from_coefficients(Fx::from_num(3), Fx::from_num(5), Fx::from_num(7), Fx::ONE);
        let (n, vtx, w, p) = (v(3.0, 5.0, 7.0), v(-1.0, -1.0, 1.0), v(1.0, 1.0, 1.0), v(1.0, 0.0, -1.0));
        assert_eq!(plane.side(vtx), Ordering::Equal);
        // 1. n . (w - v) = 3*2 + 5*2 + 7*0 = 16 > 0: n is an inner normal.
        assert_eq!(facing(n, vtx, w), 16 << 32);
        assert!(is_inner_normal(n, vtx, w));
        // 2. p - v = (2, 1, -2), n . (p - v) = -3: p is outside.
        assert_eq!(facing(n, vtx, p), -3 << 32);
        assert!(!contains_by_normals([(n, vtx)], p));
        // The sign test says the same: F(p) and F(w) differ in sign.
        assert_ne!(plane.side(p), plane.side(w));
    }

    #[test]
    fn convexity_and_containment_of_the_tables() {
        let t = tetrahedron::mesh();
        assert!(is_convex(&t));
        assert!(contains_convex(&t, v(0.1, 0.1, 0.1)));
        assert!(!contains_convex(&t, v(0.5, 0.5, 0.5)));
        assert!(!contains_convex(&t, v(0.0, 0.2, 0.2))); // on face 2
        let c = cube::mesh();
        assert!(is_convex(&c));
        assert!(contains_convex(&c, v(0.99, -0.99, 0.5)));
        assert!(!contains_convex(&c, v(1.01, 0.0, 0.0)));
        // Inner normals are the negated face normals of the cube.
        let faces = (0..12).map(|k| (-c.face_normal(k).unwrap(), c.positions(k).unwrap()[0]));
        assert!(contains_by_normals(faces, v(0.5, 0.5, 0.5)));
        // A dent makes the shape concave: push one cube vertex inwards.
        let mut dented = cube::VERTICES;
        for vert in dented.iter_mut().filter(|x| x.position == v(1.0, 1.0, 1.0)) {
            vert.position = v(0.5, 0.5, 0.5);
        }
        assert!(!is_convex(&Mesh::new(&dented, &cube::TRIANGLES).unwrap()));
    }
}
