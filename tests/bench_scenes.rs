//! The standard benchmark scenes give exactly the fragment counts of the
//! bench-scene notes.

use fixel::prelude::*;
use fixel::scenes::sphere;

fn sphere_fragments(w: u32, h: u32) -> (DrawStats, Vec<Rgba8888>) {
    let mut color = vec![Rgba8888::opaque(0x20, 0x20, 0x20); (w * h) as usize];
    let mut depth = vec![u32::MAX; (w * h) as usize];
    let mut fb = Framebuffer::new(ColorBuffer::new(&mut color, w, h).unwrap(), DepthBuffer::new(&mut depth, w, h).unwrap()).unwrap();
    let state = RasterState::new().with_cull(CullMode::Back).with_depth(DepthState::LESS_EQUAL_WRITE);
    let p = Pipeline::new(sphere::LitSphere::new(w, h), VertexColor::<Rgba8888>::new()).with_state(state);
    let mut cache = VertexCache::<6, 64>::new();
    let stats = p.draw_indexed_cached(&mut fb, &sphere::VERTICES, sphere::index_list(), Topology::TriangleList, &mut cache).unwrap();
    (stats, color)
}

#[test]
fn gouraud_mesh_fragment_counts() {
    let (s, _) = sphere_fragments(320, 240);
    assert_eq!(s.primitives, 1984);
    eprintln!("{s:?}");
    assert_eq!(s.fragments, 25_709);
    let (s, _) = sphere_fragments(640, 480);
    assert_eq!(s.fragments, 102_913);
}
