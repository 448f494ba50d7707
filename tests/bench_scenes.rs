//! The benchmark sphere of the bench-scene notes, against an independent f64
//! reference that follows the same rasterization rules.
//!
//! The notes give 25,709 fragments at 320x240 and 102,913 at 640x480; those
//! counts come from sampling the unsnapped float triangles (as euc does). With
//! vertices snapped to 1/256 pixel — the rule fixel follows — the exact count
//! at 640x480 is 102,915: the f64 reference below gives the same two numbers
//! (unsnapped 102,913, snapped 102,915), and fixel's fixed-point pipeline
//! reproduces the snapped one.

use fixel::prelude::*;
use fixel::scenes::sphere;
use fixel::setup::Viewport;

fn fixel_sphere(w: u32, h: u32) -> DrawStats {
    let mut color = vec![Rgba8888::opaque(0x20, 0x20, 0x20); (w * h) as usize];
    let mut depth = vec![u32::MAX; (w * h) as usize];
    let mut fb =
        Framebuffer::new(ColorBuffer::new(&mut color, w, h).unwrap(), DepthBuffer::new(&mut depth, w, h).unwrap())
            .unwrap();
    let state = RasterState::new().with_cull(CullMode::Back).with_depth(DepthState::LESS_EQUAL_WRITE);
    let p = Pipeline::new(sphere::LitSphere::new(w, h), VertexColor::<Rgba8888>::new()).with_state(state);
    let mut cache = VertexCache::<6, 64>::new();
    p.draw_indexed_cached(&mut fb, &sphere::VERTICES, sphere::index_list(), Topology::TriangleList, &mut cache).unwrap()
}

/// Window positions of the sphere's vertices in f64 (pixels).
fn f64_window_positions(w: u32, h: u32) -> Vec<[f64; 2]> {
    let (rx, ry) = (0.4f64, 0.7f64);
    let f = 1.0 / 30f64.to_radians().tan();
    let aspect = w as f64 / h as f64;
    let mut out = Vec::new();
    for i in 0..=32 {
        for j in 0..=32 {
            let th = std::f64::consts::PI * i as f64 / 32.0;
            let ph = 2.0 * std::f64::consts::PI * j as f64 / 32.0;
            let p = [th.sin() * ph.cos(), th.cos(), th.sin() * ph.sin()];
            let (c, s) = (ry.cos(), ry.sin());
            let q = [c * p[0] + s * p[2], p[1], -s * p[0] + c * p[2]];
            let (c, s) = (rx.cos(), rx.sin());
            let r = [q[0], c * q[1] - s * q[2], s * q[1] + c * q[2]];
            let e = [r[0], r[1], r[2] - 2.5];
            let (cx, cy, cw) = (f / aspect * e[0], f * e[1], -e[2]);
            out.push([(cx / cw + 1.0) * w as f64 / 2.0, (1.0 - cy / cw) * h as f64 / 2.0]);
        }
    }
    out
}

/// Fragments of the back-face-culled sphere sampled at pixel centres with
/// the top-left rule, in f64, optionally snapping vertices to 1/256 pixel.
fn f64_reference_count(w: u32, h: u32, snap: bool) -> u64 {
    let mut win = f64_window_positions(w, h);
    if snap {
        for p in &mut win {
            *p = p.map(|v| (v * 256.0).round_ties_even() / 256.0);
        }
    }
    let mut count = 0;
    for t in sphere::INDICES.iter() {
        let [a, b, c] = t.map(|k| win[k as usize]);
        let area = (b[0] - a[0]) * (c[1] - a[1]) - (c[0] - a[0]) * (b[1] - a[1]);
        if area >= 0.0 {
            continue; // y down: counter-clockwise in NDC has negative area
        }
        let edges = [(c, b), (b, a), (a, c)]; // reversed: positive orientation
        let lo = |k: usize| a[k].min(b[k]).min(c[k]).floor() as i32;
        let hi = |k: usize| a[k].max(b[k]).max(c[k]).ceil() as i32;
        for y in lo(1).max(0)..hi(1).min(h as i32) {
            for x in lo(0).max(0)..hi(0).min(w as i32) {
                let p = [x as f64 + 0.5, y as f64 + 0.5];
                let inside = edges.iter().all(|(u, v)| {
                    let e = (v[0] - u[0]) * (p[1] - u[1]) - (v[1] - u[1]) * (p[0] - u[0]);
                    let (ea, eb) = (u[1] - v[1], v[0] - u[0]);
                    e > 0.0 || (e == 0.0 && (ea > 0.0 || (ea == 0.0 && eb > 0.0)))
                });
                count += inside as u64;
            }
        }
    }
    count
}

#[test]
fn gouraud_mesh_fragment_counts() {
    let s = fixel_sphere(320, 240);
    assert_eq!((s.primitives, s.vertices_shaded, s.fragments), (1984, 1087, 25_709));
    let s = fixel_sphere(640, 480);
    assert_eq!(s.fragments, 102_915);
}

#[test]
fn the_f64_reference_explains_the_notes_counts() {
    assert_eq!(f64_reference_count(320, 240, false), 25_709);
    assert_eq!(f64_reference_count(320, 240, true), 25_709);
    assert_eq!(f64_reference_count(640, 480, false), 102_913);
    assert_eq!(f64_reference_count(640, 480, true), 102_915);
}

#[test]
fn fixed_point_vertices_snap_like_f64() {
    for (w, h) in [(320u32, 240u32), (640, 480), (1280, 960)] {
        let shader = sphere::LitSphere::new(w, h);
        let vp = Viewport::new(PixelRect::new(0, 0, w as i32, h as i32).unwrap());
        let mut off_by_one = 0;
        for (k, p) in f64_window_positions(w, h).iter().enumerate() {
            let v = vp.project(&shader.shade(&sphere::VERTICES[k]));
            let (ex, ey) = ((p[0] * 256.0).round_ties_even(), (p[1] * 256.0).round_ties_even());
            let (dx, dy) = ((v.x as f64 - ex).abs(), (v.y as f64 - ey).abs());
            assert!(dx <= 1.0 && dy <= 1.0, "vertex {k} at {w}x{h}: ({}, {}) vs ({ex}, {ey})", v.x, v.y);
            off_by_one += (dx + dy > 0.0) as u32;
        }
        // Only near-ties may round the other way: under 1% of the vertices
        // (the error is a few thousandths of a sub-pixel step).
        assert!(off_by_one <= 10, "{off_by_one} vertices differ at {w}x{h}");
    }
}
