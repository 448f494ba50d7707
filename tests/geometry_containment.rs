//! Containment (lecture 3): the sign test, the vector form and ray parity
//! agree with each other; clipping keeps what is inside; nothing panics on
//! extreme coordinates.

use fixel::geometry::containment::*;
use fixel::geometry::primitives::{cube, uv_sphere, uv_sphere_size};
use fixel::geometry::{Mesh, MeshVertex, MeshWriter};
use fixel::math::{Fx, Fx64, Vec2, Vec3};
use proptest::prelude::*;

#[test]
fn the_notes_problem_break() {
    // A face of a convex object lies in 3x + 5y + 7z + 1 = 0, with vertex
    // v = (-1, -1, 1); another vertex is w = (1, 1, 1); test p = (1, 0, -1).
    let v3 = Vec3::from_f32;
    let (n, v, w, p) = (v3(3.0, 5.0, 7.0), v3(-1.0, -1.0, 1.0), v3(1.0, 1.0, 1.0), v3(1.0, 0.0, -1.0));
    let face = Plane::from_coefficients(Fx::from_num(3), Fx::from_num(5), Fx::from_num(7), Fx::ONE);
    assert_eq!(face.value(v), 0);
    assert_eq!(face.unit_normal(), n.try_normalize());
    assert!(is_inner_normal(n, v, w)); // n . (w - v) = 16 > 0
    assert_eq!(facing(n, v, p), -3i128 << 32); // n . (p - v) = -3
    assert!(!contains_by_normals([(n, v)], p)); // so p is outside
                                                // The signed distance of p: (3 + 0 - 7 + 1) / sqrt(83).
    let d = face.distance(p).to_num::<f64>();
    assert!((d - (-3.0 / 83f64.sqrt())).abs() < 2e-5, "{d}");
}

fn coordinate() -> impl Strategy<Value = Fx> {
    // Odd multiples of 2^-12 in (-2, 2): never exactly on the cube's faces.
    (-4096i32..4096).prop_map(|k| Fx::from_bits((2 * k + 1) << 3))
}

fn sphere() -> (Vec<MeshVertex>, Vec<[u16; 3]>) {
    let s = uv_sphere_size(12, 8);
    let (mut v, mut t) = (vec![MeshVertex::default(); s.vertices], vec![[0u16; 3]; s.triangles]);
    let mut out = MeshWriter::new(&mut v, &mut t);
    let w = uv_sphere(Fx::from_num(1.5), 12, 8, &mut out).unwrap();
    v.truncate(w.vertices);
    t.truncate(w.triangles);
    (v, t)
}

/// Proptest cases: `PROPTEST_CASES` if set (for a longer local run), else
/// the small default that keeps CI fast.
fn cases(default: u32) -> u32 {
    std::env::var("PROPTEST_CASES").ok().and_then(|s| s.parse().ok()).unwrap_or(default)
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(cases(128)))]

    #[test]
    fn the_three_tests_agree(x in coordinate(), y in coordinate(), z in coordinate()) {
        let p = Vec3::new(x, y, z);
        let c = cube::mesh();
        let by_sign = contains_convex(&c, p);
        let by_normals = contains_by_normals((0..12).map(|k| (-c.face_normal(k).unwrap(), c.positions(k).unwrap()[0])), p);
        prop_assert_eq!(by_sign, by_normals);
        prop_assert_eq!(by_sign, polyhedron_contains(&c, p));
        let (v, t) = sphere();
        let s = Mesh::new(&v, &t).unwrap();
        prop_assert_eq!(contains_convex(&s, p), polyhedron_contains(&s, p));
    }

    #[test]
    fn clipping_keeps_the_inside(a in (coordinate(), coordinate(), coordinate()), b in (coordinate(), coordinate(), coordinate())) {
        let (p, q) = (Vec3::new(a.0 * Fx::from_num(2), a.1, a.2), Vec3::new(b.0, b.1 * Fx::from_num(2), b.2));
        let c = cube::mesh();
        let mut planes = [Plane::through(Vec3::ZERO, Vec3::ZERO, Vec3::ZERO); 12];
        let vol = ConvexVolume::from_mesh(&c, &mut planes).unwrap();
        let slack = Fx::from_bits(2);
        let near = |r: Vec3| r.x.abs() <= Fx::ONE + slack && r.y.abs() <= Fx::ONE + slack && r.z.abs() <= Fx::ONE + slack;
        let convex = vol.clip_segment(p, q);
        if let Some((s, e)) = convex {
            prop_assert!(near(s) && near(e), "{:?}", (s, e));
        }
        // The concave clipper gives the same single piece for a convex volume.
        let (mut hits, mut out) = ([Fx64::ZERO; 16], [(Vec3::ZERO, Vec3::ZERO); 4]);
        let n = clip_segment_concave(&c, p, q, &mut hits, &mut out).unwrap();
        prop_assert!(n <= 1);
        if let (Some((s, e)), 1) = (convex, n) {
            prop_assert!((s - out[0].0).length() <= Fx::from_bits(4) && (e - out[0].1).length() <= Fx::from_bits(4));
        }
        // A real piece (longer than rounding) is found by both; no piece by neither.
        match convex {
            None => prop_assert_eq!(n, 0),
            Some((s, e)) if (e - s).length() > Fx::from_bits(8) => prop_assert_eq!(n, 1),
            Some(_) => {}
        }
    }

    #[test]
    fn extreme_coordinates_do_not_panic(bits in proptest::collection::vec(any::<i32>(), 9)) {
        let f = |k: usize| Fx::from_bits(bits[k]);
        let (a, b, c) = (Vec3::new(f(0), f(1), f(2)), Vec3::new(f(3), f(4), f(5)), Vec3::new(f(6), f(7), f(8)));
        let plane = Plane::through(a, b, c);
        let _ = (plane.distance(a), plane.side(b), plane.unit_normal(), facing(a, b, c));
        let m = cube::mesh();
        let _ = (contains_convex(&m, a), polyhedron_contains(&m, b), polygon_contains(&[Vec2::new(f(0), f(1)), Vec2::new(f(2), f(3)), Vec2::new(f(4), f(5))], Vec2::new(f(6), f(7))));
        let mut planes = [plane; 12];
        let vol = ConvexVolume::from_mesh(&m, &mut planes).unwrap();
        let _ = vol.clip_segment(a, c);
        let (mut hits, mut out) = ([Fx64::ZERO; 16], [(Vec3::ZERO, Vec3::ZERO); 4]);
        let _ = clip_segment_concave(&m, a, c, &mut hits, &mut out);
    }
}
