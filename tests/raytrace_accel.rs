//! Acceleration structures (lecture 11) find exactly the hits that testing
//! every item finds, with far fewer intersection tests: bounding boxes
//! (early reject), the uniform grid with 3D-DDA and mailboxing, and the
//! octree, on a torus of 4096 triangles standing on a plane.

mod raytrace_scenes;

use fixel::math::{fx, Fx, Vec3};
use fixel::raytrace::*;

fn rays(n: usize) -> Vec<Ray> {
    let mut rng = Rng::new(42);
    (0..n)
        .filter_map(|_| {
            let o = Vec3::new(rng.signed_unit() * fx(4.0), fx(2.0) + rng.unit() * fx(2.0), fx(5.0) + rng.signed_unit());
            let target =
                Vec3::new(rng.signed_unit() * fx(2.0), rng.signed_unit() * fx(0.8), rng.signed_unit() * fx(2.0));
            Ray::new(o, target - o)
        })
        .collect()
}

/// Per ray: the nearest hit (distance, item), whether it is occluded within 3, and the counters.
type Answers = (Vec<Option<(Fx, u32)>>, Vec<bool>, RayStats);

fn all_hits<I: Intersector>(index: &mut I, rays: &[Ray]) -> Answers {
    let mut stats = RayStats::default();
    let hits = rays
        .iter()
        .map(|r| {
            stats.rays += 1;
            index.nearest(r, fx(100.0), &mut stats).map(|h| (h.t, h.item))
        })
        .collect();
    let shadows = rays.iter().map(|r| index.occluded(r, fx(3.0), &mut RayStats::default())).collect();
    (hits, shadows, stats)
}

#[test]
fn grid_and_octree_agree_with_brute_force() {
    let (p, n, t) = raytrace_scenes::torus([0.0, 0.6, 0.0], 1.6, 0.55, 64, 32);
    assert_eq!(t.len(), 4096);
    let mesh = Mesh::new(&p, Some(&n), &t, 0).unwrap();
    let floor = [Primitive::new(Shape::Plane(Plane::new(Vec3::ZERO, Vec3::Y).unwrap()), 1)];
    let scene = Pair(&mesh, &floor[..]);
    let rays = rays(400);

    let (reference, ref_shadow, brute) = all_hits(&mut BruteForce::new(&scene), &rays);
    let (boxed, boxed_shadow, bbox) = all_hits(&mut BruteForce::with_bounding_boxes(&scene), &rays);

    let dims = UniformGrid::dims_for(&scene, 2);
    let (ns, nr) = UniformGrid::required(&scene, dims);
    let (mut starts, mut refs, mut marks) = (vec![0; ns], vec![0; nr], vec![0; scene.len()]);
    let mut grid =
        UniformGrid::build(&scene, dims, GridMemory { starts: &mut starts, refs: &mut refs, marks: &mut marks })
            .unwrap();
    let (gridded, grid_shadow, gs) = all_hits(&mut grid, &rays);

    let mut nodes = vec![OctreeNode::default(); 32 * 1024];
    let mut orefs = vec![0; 64 * 1024];
    let mut omarks = vec![0; scene.len()];
    let mut tree = Octree::build(
        &scene,
        OctreeLimits::default(),
        OctreeMemory { nodes: &mut nodes, refs: &mut orefs, marks: &mut omarks },
    )
    .unwrap();
    assert!(tree.node_count() > 9);
    let (treed, tree_shadow, ts) = all_hits(&mut tree, &rays);

    let hits = reference.iter().filter(|h| h.is_some()).count();
    let mesh_hits = reference.iter().filter(|h| h.is_some_and(|(_, i)| (i as usize) < mesh.len())).count();
    assert!(hits > 300 && mesh_hits > 100, "{hits} {mesh_hits}");
    // The same nearest hit (distance; the item too unless two items tie).
    for (k, r) in reference.iter().enumerate() {
        for (name, other) in [("boxes", &boxed), ("grid", &gridded), ("octree", &treed)] {
            assert_eq!(r.map(|h| h.0), other[k].map(|h| h.0), "{name}, ray {k}");
        }
    }
    assert_eq!(ref_shadow, boxed_shadow);
    assert_eq!(ref_shadow, grid_shadow);
    assert_eq!(ref_shadow, tree_shadow);
    assert!(ref_shadow.iter().any(|&s| s) && ref_shadow.iter().any(|&s| !s));

    eprintln!("grid {dims:?}, octree {} nodes", tree.node_count());
    for (name, s) in [("every item", brute), ("bounding boxes", bbox), ("uniform grid", gs), ("octree", ts)] {
        eprintln!(
            "{name:>15}: {:8.1} primitive tests/ray, {:8.1} box tests/ray",
            s.tests_per_ray(),
            s.box_tests as f32 / s.rays as f32
        );
    }
    assert_eq!(brute.primitive_tests, 400 * 4097);
    assert!(bbox.primitive_tests * 10 < brute.primitive_tests);
    assert!(gs.primitive_tests * 50 < brute.primitive_tests);
    assert!(ts.primitive_tests * 50 < brute.primitive_tests);
}

#[test]
fn memory_is_checked() {
    let (p, n, t) = raytrace_scenes::torus([0.0, 0.0, 0.0], 1.0, 0.3, 8, 4);
    let mesh = Mesh::new(&p, Some(&n), &t, 0).unwrap();
    let (ns, nr) = UniformGrid::required(&mesh, [4, 4, 4]);
    let (mut starts, mut refs, mut marks) = (vec![0; ns], vec![0; nr - 1], vec![0; mesh.len()]);
    let e =
        UniformGrid::build(&mesh, [4, 4, 4], GridMemory { starts: &mut starts, refs: &mut refs, marks: &mut marks });
    assert_eq!(e.err(), Some(fixel::Error::ScratchTooSmall { needed: nr, available: nr - 1 }));
    // An octree with too little node memory stays shallow but correct.
    let mut nodes = vec![OctreeNode::default(); 1];
    let (mut r, mut m) = (vec![0; 64], vec![0; 64]);
    let mut tree =
        Octree::build(&mesh, OctreeLimits::default(), OctreeMemory { nodes: &mut nodes, refs: &mut r, marks: &mut m })
            .unwrap();
    assert_eq!(tree.node_count(), 1);
    let ray = Ray::new(Vec3::from_f32(1.0, 2.0, 0.0), -Vec3::Y).unwrap();
    let a = tree.nearest(&ray, fx(10.0), &mut RayStats::default()).map(|h| h.t);
    let b = BruteForce::new(&mesh).nearest(&ray, fx(10.0), &mut RayStats::default()).map(|h| h.t);
    assert_eq!(a, b);
    assert!(a.is_some());
    // Bad mesh indices are an error.
    assert!(Mesh::new(&p, None, &[[0, 1, 999]], 0).is_err());
}
