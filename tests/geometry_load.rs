//! Model loading: the test files in tests/data, and robustness against
//! truncated and corrupted input (every prefix, random byte flips).

use fixel::geometry::load::{
    build_mesh, Facet, MeshMemory, Obj, ObjTables, ParseError, Stl, StlAscii, StlBinary, WeldMode, STL_WELD,
};
use fixel::geometry::{MeshVertex, VertexIndex};
use fixel::math::{DVec3, Fx, Vec2, Vec3};
use proptest::prelude::*;

fn data(name: &str) -> Vec<u8> {
    std::fs::read(format!("{}/tests/data/{name}", env!("CARGO_MANIFEST_DIR"))).unwrap()
}

/// Heap-backed buffers for the heap-free builder.
struct Buffers<I> {
    vertices: Vec<MeshVertex>,
    triangles: Vec<[I; 3]>,
    slots: Vec<u32>,
    scratch: Vec<DVec3>,
}

impl<I: VertexIndex + Default> Buffers<I> {
    fn for_triangles(t: usize) -> Self {
        Self {
            vertices: vec![MeshVertex::default(); 3 * t],
            triangles: vec![[I::default(); 3]; t],
            slots: vec![0; 6 * t + 1],
            scratch: vec![DVec3::ZERO; 3 * t],
        }
    }

    fn memory(&mut self) -> MeshMemory<'_, I> {
        MeshMemory {
            vertices: &mut self.vertices,
            triangles: &mut self.triangles,
            weld_slots: &mut self.slots,
            normal_scratch: &mut self.scratch,
        }
    }
}

#[test]
fn teatest_listing_welds_its_shared_corner() {
    let bytes = data("teatest.stl");
    assert!(matches!(Stl::new(&bytes), Ok(Stl::Ascii(_))));
    assert_eq!(Stl::count(&bytes), Ok(2));
    let mut b = Buffers::<u16>::for_triangles(2);
    let (mesh, report) = build_mesh(Stl::new(&bytes).unwrap(), STL_WELD, true, b.memory()).unwrap();
    // Facet 1's third corner (16.6819, 48.3135, 2.2148) and facet 2's first
    // (16.6819, 48.3134, 2.2147) are one vertex printed twice; (16.75, 50.5, 0)
    // is shared exactly: 6 corners, 4 vertices.
    assert_eq!((report.facets, report.collapsed, mesh.vertices().len()), (2, 0, 4));
    assert_eq!(mesh.triangles(), &[[0, 1, 2], [2, 3, 0]]);
    // Exact welding keeps the near-duplicate apart.
    let mut b = Buffers::<u16>::for_triangles(2);
    let (mesh, _) = build_mesh(Stl::new(&bytes).unwrap(), WeldMode::Position { shift: 0 }, true, b.memory()).unwrap();
    assert_eq!(mesh.vertices().len(), 5);
}

#[test]
fn ascii_and_binary_goblets_agree() {
    let (ascii, binary) = (data("goblet.stl"), data("goblet_bin.stl"));
    assert!(matches!(Stl::new(&binary), Ok(Stl::Binary(_))));
    let a: Vec<Facet> = Stl::new(&ascii).unwrap().map(Result::unwrap).collect();
    let b: Vec<Facet> = Stl::new(&binary).unwrap().map(Result::unwrap).collect();
    assert_eq!(a.len(), 144);
    // Six significant digits in text against float32: within 2^-16 * 8.
    for (fa, fb) in a.iter().zip(&b) {
        for (p, q) in fa.positions().iter().zip(fb.positions()) {
            assert!((*p - q).length() <= Fx::from_bits(8), "{p:?} {q:?}");
        }
    }
    let mut buf = Buffers::<u16>::for_triangles(144);
    let (mesh, report) = build_mesh(Stl::new(&ascii).unwrap(), STL_WELD, true, buf.memory()).unwrap();
    // 12 slices x 6 inner profile rings + the two pole vertices.
    assert_eq!((report.facets, report.collapsed, mesh.vertices().len(), mesh.triangle_count()), (144, 0, 74, 144));
    // Welded normals are smooth: the bottom pole's normal points straight down.
    let pole = mesh.vertices().iter().find(|v| v.position == Vec3::ZERO).unwrap();
    assert_eq!(pole.normal, -Vec3::Y);
}

#[test]
fn obj_pyramid_fans_and_keeps_attributes() {
    let bytes = data("pyramid.obj");
    let c = Obj::counts(&bytes).unwrap();
    assert_eq!((c.positions, c.uvs, c.normals, c.triangles), (5, 5, 1, 6));
    let (mut p, mut t, mut n) = (vec![Vec3::ZERO; 5], vec![Vec2::ZERO; 5], vec![Vec3::ZERO; 1]);
    let reader = Obj::new(&bytes, ObjTables { positions: &mut p, uvs: &mut t, normals: &mut n });
    let mut b = Buffers::<u8>::for_triangles(6);
    let (mesh, _) = build_mesh(reader, WeldMode::Exact, false, b.memory()).unwrap();
    assert_eq!(mesh.triangle_count(), 6);
    // Every face winds outwards: its normal points away from the centre.
    let centre = Vec3::from_f32(0.0, 0.5, 0.0);
    for k in 0..6 {
        let [a, _, _] = mesh.positions(k).unwrap();
        assert!(mesh.face_normal(k).unwrap().dot(a - centre) > Fx::ZERO, "face {k}");
    }
    // Base corners carry vn 1, side corners none.
    assert_eq!(mesh.triangle(0).unwrap()[0].normal, -Vec3::Y);
    assert_eq!(mesh.triangle(2).unwrap()[2].uv, Vec2::from_f32(0.5, 0.5));
}

#[cfg(feature = "alloc")]
#[test]
fn alloc_conveniences() {
    let m = fixel::geometry::load::stl_to_mesh(&data("goblet_bin.stl")).unwrap();
    assert_eq!((m.vertices.len(), m.triangles.len()), (74, 144));
    let m = fixel::geometry::load::obj_to_mesh(&data("pyramid.obj")).unwrap();
    assert_eq!(m.triangles.len(), 6);
    assert!(m.as_mesh().is_ok());
    assert!(fixel::geometry::load::stl_to_mesh(b"solid x\nfacet").is_err());
}

/// Runs a reader to its end: the facets read and the error, if any. Also
/// checks the reader stays finished after an error.
fn drain(mut it: impl Iterator<Item = Result<Facet, ParseError>>) -> (usize, Option<ParseError>) {
    let mut n = 0;
    for f in &mut it {
        match f {
            Ok(_) => n += 1,
            Err(e) => {
                assert!(it.next().is_none(), "reader continued after {e}");
                assert!(!e.expected.is_empty());
                return (n, Some(e));
            }
        }
    }
    (n, None)
}

fn read_stl(bytes: &[u8]) -> (usize, Option<ParseError>) {
    match Stl::new(bytes) {
        Ok(r) => drain(r),
        Err(e) => (0, Some(e)),
    }
}

fn read_obj(bytes: &[u8]) -> (usize, Option<ParseError>) {
    let counted = Obj::counts(bytes);
    // Tables as counted, or (when counting failed) large enough for any
    // entry before the error: one per line.
    let lines = bytes.iter().filter(|&&b| b == b'\n').count() + 1;
    let c = counted.unwrap_or(fixel::geometry::load::ObjCounts {
        positions: lines,
        uvs: lines,
        normals: lines,
        triangles: 0,
    });
    let (mut p, mut t, mut n) = (vec![Vec3::ZERO; c.positions], vec![Vec2::ZERO; c.uvs], vec![Vec3::ZERO; c.normals]);
    let r = drain(Obj::new(bytes, ObjTables { positions: &mut p, uvs: &mut t, normals: &mut n }));
    // The counting pass and the reading pass agree.
    match counted {
        Ok(c) => assert_eq!((r.0, r.1), (c.triangles, None)),
        Err(e) => assert_eq!(r.1, Some(e)),
    }
    r
}

#[test]
fn every_prefix_of_a_valid_file_is_ok_or_a_descriptive_error() {
    let teatest = data("teatest.stl");
    let full = read_stl(&teatest);
    assert_eq!(full, (2, None));
    for k in 0..teatest.len() {
        let (_, err) = read_stl(&teatest[..k]);
        // Any cut before the final `endsolid` line is an error, never a
        // shorter mesh reported as complete.
        let keep = k >= teatest.len() - "endsolid TEATEST\n".len() + "endsolid".len();
        assert_eq!(err.is_none(), keep, "prefix {k}: {err:?}");
    }
    let binary = data("goblet_bin.stl");
    let small_binary = [&binary[..80], &4u32.to_le_bytes()[..], &binary[84..84 + 4 * 50]].concat();
    assert_eq!(read_stl(&small_binary), (4, None));
    for k in 0..small_binary.len() {
        let (n, err) = read_stl(&small_binary[..k]);
        assert!(err.is_some() && n == 0, "binary prefix {k}");
    }
    let obj = data("pyramid.obj");
    assert_eq!(read_obj(&obj), (6, None));
    for k in 0..obj.len() {
        read_obj(&obj[..k]);
    }
    // The big ASCII file, sampled.
    let goblet = data("goblet.stl");
    for k in (0..goblet.len()).step_by(97) {
        assert!(read_stl(&goblet[..k]).1.is_some());
    }
}

#[test]
fn errors_name_what_was_expected() {
    let teatest = data("teatest.stl");
    let text = std::str::from_utf8(&teatest)
        .unwrap()
        .replace("outer loop\n    vertex  0.166819E+02", "outer loop\n    vertex  0.166819E+0x");
    let e = read_stl(text.as_bytes()).1.unwrap();
    assert_eq!(e.to_string(), "line 11: expected three numbers after 'vertex'");
    let e = read_stl(&teatest[..teatest.len() / 2]).1.unwrap();
    assert_eq!(e.to_string(), "line 9: expected 'facet' or 'endsolid'"); // cut inside "facet"
    let binary = data("goblet_bin.stl");
    let e = read_stl(&binary[..1000]).1.unwrap();
    assert_eq!(e.to_string(), "byte 1000: expected 50 bytes per facet of the header's count (file truncated)");
    let _ = StlAscii::new(b"");
    let _ = StlBinary::new(b"");
}

/// Proptest cases: `PROPTEST_CASES` if set (for a longer local run), else
/// the small default that keeps CI fast.
fn cases(default: u32) -> u32 {
    std::env::var("PROPTEST_CASES").ok().and_then(|s| s.parse().ok()).unwrap_or(default)
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(cases(64)))]

    #[test]
    fn random_byte_flips_never_panic(seed in any::<u64>(), flips in 1usize..8) {
        let mut rng = seed | 1;
        let mut next = move || { rng ^= rng << 13; rng ^= rng >> 7; rng ^= rng << 17; rng };
        for (file, is_obj) in [("teatest.stl", false), ("goblet_bin.stl", false), ("pyramid.obj", true), ("goblet.stl", false)] {
            let mut bytes = data(file);
            for _ in 0..flips {
                let at = (next() % bytes.len() as u64) as usize;
                bytes[at] ^= 1 << (next() % 8);
            }
            if is_obj { read_obj(&bytes); } else { read_stl(&bytes); }
        }
    }

    #[test]
    fn arbitrary_bytes_never_panic(bytes in proptest::collection::vec(any::<u8>(), 0..400)) {
        read_stl(&bytes);
        read_obj(&bytes);
        let mut text = b"solid x\n".to_vec();
        text.extend_from_slice(&bytes);
        read_stl(&text);
    }
}
