//! Procedural primitives: sizes, winding against normals, outward normals,
//! and the UV sphere against the benchmark sphere.

use fixel::geometry::containment::{is_convex, polyhedron_contains};
use fixel::geometry::primitives::*;
use fixel::geometry::{Mesh, MeshSize, MeshVertex, MeshWriter};
use fixel::math::{Fx, Vec3};
use fixel::Error;

/// Runs a generator into buffers of `size` and returns the vertices and triangles written.
fn generate(
    size: MeshSize,
    f: impl FnOnce(&mut MeshWriter<'_, u16>) -> Result<MeshSize, Error>,
) -> (Vec<MeshVertex>, Vec<[u16; 3]>) {
    let mut v = vec![MeshVertex::default(); size.vertices];
    let mut t = vec![[0u16; 3]; size.triangles];
    let mut out = MeshWriter::new(&mut v, &mut t);
    let written = f(&mut out).unwrap();
    assert_eq!(written, out.size());
    assert!(written.vertices <= size.vertices && written.triangles <= size.triangles);
    v.truncate(written.vertices);
    t.truncate(written.triangles);
    (v, t)
}

/// Every triangle's winding agrees with its vertex normals, and (for shapes
/// around the origin) points away from `inside(p)`, a point inside the
/// surface near `p`.
fn check_orientation(mesh: &Mesh<'_, u16>, inside: impl Fn(Vec3) -> Vec3) {
    for k in 0..mesh.triangle_count() {
        let n = mesh.face_normal(k).expect("no degenerate triangles");
        let t = mesh.triangle(k).unwrap();
        assert!(t.iter().all(|c| c.normal.dot(n) > Fx::ZERO), "triangle {k}: {t:?}");
        let centre = (t[0].position + t[1].position + t[2].position) * Fx::from_num(1.0 / 3.0);
        assert!(n.dot(centre - inside(centre)) > Fx::ZERO, "triangle {k} faces inwards");
    }
}

#[test]
fn sphere_matches_the_benchmark_sphere() {
    let (v, t) = generate(uv_sphere_size(32, 32), |o| uv_sphere(Fx::ONE, 32, 32, o));
    assert_eq!((v.len(), t.len()), (1089, 1984));
    // Same grid and topology as scenes::sphere (stored there at radius 256).
    assert_eq!(t.as_slice(), fixel::scenes::sphere::INDICES.as_slice());
    for (a, b) in v.iter().zip(fixel::scenes::sphere::VERTICES.iter()) {
        let scaled = b.position * Fx::from_num(1.0 / 256.0);
        assert!((a.position - scaled).length() <= Fx::from_bits(2), "{a:?} {b:?}");
        assert!((a.normal - b.normal).length() <= Fx::from_bits(2));
    }
    let m = Mesh::new(&v, &t).unwrap();
    check_orientation(&m, |_| Vec3::ZERO);
    assert!(polyhedron_contains(&m, Vec3::from_f32(0.3, -0.2, 0.4)));
    assert!(!polyhedron_contains(&m, Vec3::from_f32(0.3, 1.2, 0.4)));
}

#[test]
fn cylinder_cone_torus_plane_wind_outwards() {
    let (r, h) = (Fx::from_num(0.75), Fx::from_num(2));
    let axis = |p: Vec3| Vec3::new(Fx::ZERO, p.y * Fx::from_num(0.5), Fx::ZERO);
    let (v, t) = generate(solid_size(16), |o| cylinder(r, h, 16, o));
    assert_eq!((v.len(), t.len()), (3 * 34, 32 + 16 + 16));
    let m = Mesh::new(&v, &t).unwrap();
    check_orientation(&m, axis);
    assert!(is_convex(&m));
    let b = m.bounds().unwrap();
    assert_eq!((b.min.y, b.max.y), (Fx::from_num(-1), Fx::from_num(1)));
    let (v, t) = generate(solid_size(12), |o| cone(r, h, 12, o));
    assert_eq!(t.len(), 12 + 12);
    let m = Mesh::new(&v, &t).unwrap();
    check_orientation(&m, |_| Vec3::ZERO);
    assert!(is_convex(&m));
    let (v, t) = generate(torus_size(24, 12), |o| torus(Fx::from_num(2), Fx::from_num(0.5), 24, 12, o));
    assert_eq!(t.len(), 24 * 12 * 2);
    let m = Mesh::new(&v, &t).unwrap();
    // The inside of the tube is its centre line, the circle of radius 2.
    check_orientation(&m, |p| {
        let ring = Vec3::new(p.x, Fx::ZERO, p.z).normalize_or_zero();
        ring * Fx::from_num(2)
    });
    assert!(!is_convex(&m));
    assert!(polyhedron_contains(&m, Vec3::from_f32(2.0, 0.1, 0.0)));
    assert!(!polyhedron_contains(&m, Vec3::ZERO));
    let (v, t) = generate(plane_grid_size(4, 3), |o| plane_grid(Fx::from_num(4), Fx::from_num(3), 4, 3, o));
    let m = Mesh::new(&v, &t).unwrap();
    check_orientation(&m, |p| p - Vec3::Y);
}

#[test]
fn teapot_from_patches() {
    let n = 6;
    let size = teapot_size(n);
    assert_eq!(size, MeshSize { vertices: 32 * 49, triangles: 32 * 72 });
    let (v, t) = generate(size, |o| teapot(n, o));
    // The lid knob and the bottom have a collapsed edge: 4 + 4 patches lose
    // one triangle per column there.
    assert_eq!(t.len(), size.triangles - 8 * n);
    let m = Mesh::new(&v, &t).unwrap();
    // The body (patches 4-11) faces away from the z axis.
    let body = &t[4 * 72..12 * 72];
    let body_mesh = Mesh::new(&v, body).unwrap();
    check_orientation(&body_mesh, |p| Vec3::new(Fx::ZERO, Fx::ZERO, p.z));
    let b = m.bounds().unwrap();
    assert_eq!((b.min.z, b.max.z), (Fx::ZERO, Fx::from_num(3.15)));
    assert!(b.min.x < Fx::from_num(-2.9) && b.max.x > Fx::from_num(3.4), "{b:?}");
    // Every vertex normal is unit length (no zero normals, even at the knob).
    for vert in &v {
        assert!((vert.normal.length() - Fx::ONE).abs() <= Fx::from_bits(4), "{vert:?}");
    }
}

#[test]
fn tables_from_flash() {
    let t = tetrahedron::mesh();
    assert_eq!(t.triangles(), &tetrahedron::FACES);
    assert_eq!(t.vertices().iter().map(|v| v.position).collect::<Vec<_>>(), tetrahedron::POSITIONS);
    let c = cube::mesh();
    assert_eq!((c.vertices().len(), c.triangle_count()), (24, 12));
    let s = c.bounding_sphere().unwrap();
    assert!(c.vertices().iter().all(|v| s.contains(v.position)));
}

#[test]
fn patches_take_any_parameters_without_panicking() {
    use fixel::geometry::surfaces::Patch;
    let extremes = [Fx::MIN, Fx::from_num(-1), Fx::ZERO, Fx::ONE, Fx::from_num(7.5), Fx::MAX];
    let lathe = Lathe { rho: (Fx::MIN, Fx::MAX), y: (Fx::MAX, Fx::MIN) };
    let torus = Torus { major: Fx::MAX, minor: Fx::MAX };
    let sphere = UvSphere { radius: Fx::MAX };
    let plane = PlaneGrid { width: Fx::MAX, depth: Fx::MIN };
    let tea = teapot::patch(20).unwrap();
    for &u in &extremes {
        for &w in &extremes {
            let _ = (lathe.point(u, w), lathe.normal(u, w), torus.point(u, w), torus.partials(u, w));
            let _ = (sphere.point(u, w), sphere.normal(u, w), plane.point(u, w), tea.point(u, w), tea.normal(u, w));
        }
    }
}
