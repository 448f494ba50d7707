//! The ray test for concave objects (lecture 3): cast a ray from the test
//! point, count the crossings with the boundary; an odd count means
//! inside.
//!
//! The ray is `T + mu d` with `d = (1, 0, 0)` and `mu > 0`, the notes'
//! "simple to compute direction". All tests are exact integer sign tests.
//! Where the ray passes exactly through a vertex or an edge, a half-open
//! rule counts each crossing once: in 2D an edge covers `y` in
//! `[min y, max y)`; in 3D the faces are projected orthographically onto
//! the yz plane (containment is invariant under orthographic projection)
//! and each projected triangle owns its edges by a top-left rule, so two
//! faces sharing an edge never both count a ray through it.

use super::plane::Plane;
use crate::geometry::Mesh;
use crate::math::{Fx, Vec2, Vec3};
use crate::primitive::Index;
use core::cmp::Ordering;

/// `(b - a) x (p - a)` of 2D points, exact (units of `2^-32`).
fn orient(a: (Fx, Fx), b: (Fx, Fx), p: (Fx, Fx)) -> i128 {
    let d = |q: Fx, r: Fx| q.to_bits() as i128 - r.to_bits() as i128;
    d(b.0, a.0) * d(p.1, a.1) - d(b.1, a.1) * d(p.0, a.0)
}

/// Whether `p` is inside the polygon `points` (closed implicitly, any
/// winding, self-intersections counted by parity) by the ray crossing test.
/// Points exactly on the boundary are inside for some edges and outside for
/// others, consistently so that polygons sharing an edge never both claim
/// it.
#[must_use]
pub fn polygon_contains(points: &[Vec2], p: Vec2) -> bool {
    let n = points.len();
    let mut inside = false;
    for i in 0..n {
        let (a, b) = (points[i], points[(i + 1) % n]);
        let (a2, b2, p2) = ((a.x, a.y), (b.x, b.y), (p.x, p.y));
        // Upward edge with p strictly left, or downward edge with p strictly
        // right: the edge crosses the ray to the right of p.
        if a.y <= p.y && p.y < b.y && orient(a2, b2, p2) > 0 || b.y <= p.y && p.y < a.y && orient(a2, b2, p2) < 0 {
            inside = !inside;
        }
    }
    inside
}

/// Whether a 2D edge direction owns points on it (the top-left rule in the
/// yz plane): exactly one of `d` and `-d` does, for any `d != 0`.
fn owns(from: (Fx, Fx), to: (Fx, Fx)) -> bool {
    let (du, dv) = (to.0.to_bits() as i64 - from.0.to_bits() as i64, to.1.to_bits() as i64 - from.1.to_bits() as i64);
    dv > 0 || (dv == 0 && du > 0)
}

/// Whether the ray from `t` along +x crosses triangle `(a, b, c)`.
pub(crate) fn ray_crosses(a: Vec3, b: Vec3, c: Vec3, t: Vec3) -> bool {
    let plane = Plane::through(a, b, c);
    let nx = plane.normal_exact()[0];
    // Edge-on faces (n_x = 0) are never crossed; the intersection is at
    // mu = -F(t) / n_x, which is > 0 when F(t) and n_x differ in sign.
    let f = plane.value(t);
    if nx == 0 || f == 0 || (f > 0) == (nx > 0) {
        return false;
    }
    let yz = |p: Vec3| (p.y, p.z);
    let (mut pa, mut pb, pc, pt) = (yz(a), yz(b), yz(c), yz(t));
    // Orient the projection counter-clockwise.
    if orient(pa, pb, pc) < 0 {
        core::mem::swap(&mut pa, &mut pb);
    }
    [(pa, pb), (pb, pc), (pc, pa)].iter().all(|&(u, v)| match orient(u, v, pt).cmp(&0) {
        Ordering::Greater => true,
        Ordering::Equal => owns(u, v),
        Ordering::Less => false,
    })
}

/// Whether `p` is inside a closed triangle mesh (concave or not) by the 3D
/// ray test: the number of faces the ray from `p` along +x crosses is odd.
/// Meaningful for closed (watertight) meshes; points on the surface may go
/// either way.
#[must_use]
pub fn polyhedron_contains<I: Index>(mesh: &Mesh<'_, I>, p: Vec3) -> bool {
    (0..mesh.triangle_count()).filter(|&k| mesh.positions(k).is_some_and(|[a, b, c]| ray_crosses(a, b, c, p))).count()
        % 2
        == 1
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::geometry::primitives::cube;

    fn p2(x: f32, y: f32) -> Vec2 {
        Vec2::from_f32(x, y)
    }

    #[test]
    fn concave_polygon() {
        // A "U" shape: the notch between x = 1 and x = 2 above y = 1 is outside.
        let u = [
            p2(0.0, 0.0),
            p2(3.0, 0.0),
            p2(3.0, 3.0),
            p2(2.0, 3.0),
            p2(2.0, 1.0),
            p2(1.0, 1.0),
            p2(1.0, 3.0),
            p2(0.0, 3.0),
        ];
        assert!(polygon_contains(&u, p2(0.5, 2.0)));
        assert!(polygon_contains(&u, p2(2.5, 2.0)));
        assert!(!polygon_contains(&u, p2(1.5, 2.0)));
        assert!(polygon_contains(&u, p2(1.5, 0.5)));
        assert!(!polygon_contains(&u, p2(4.0, 0.5)));
        // The ray through the vertices at y = 1 and y = 3 counts each once.
        assert!(polygon_contains(&u, p2(0.5, 1.0)));
        assert!(!polygon_contains(&u, p2(-1.0, 1.0)));
    }

    #[test]
    fn cube_by_parity_even_through_edges() {
        let c = cube::mesh();
        assert!(polyhedron_contains(&c, Vec3::from_f32(0.2, 0.3, 0.4)));
        // The ray from the centre along +x runs through the diagonal shared
        // by the two triangles of the +x face: one crossing, not two.
        assert!(polyhedron_contains(&c, Vec3::ZERO));
        assert!(!polyhedron_contains(&c, Vec3::from_f32(-2.0, 0.0, 0.0)));
        assert!(!polyhedron_contains(&c, Vec3::from_f32(0.0, 1.5, 0.0)));
        // Rays grazing an edge of the cube (y = 1) cross nothing or the face.
        assert!(!polyhedron_contains(&c, Vec3::from_f32(-3.0, 1.0, 0.0)));
    }
}
