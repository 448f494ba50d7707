//! Clipping through the whole pipeline: triangles inside the view volume are
//! untouched, triangles crossing the guard band or the near plane (or lying
//! partly behind the camera) cover exactly the pixels an f64 ray caster
//! finds, away from edges.

mod common;

use fixel::prelude::*;
use fixel::raster;
use fixel::setup::Viewport;
use proptest::prelude::*;

const W: u32 = 48;
const H: u32 = 36;

fn render_pipeline(tri: &[ClipVertex<0>; 3], state: RasterState) -> Vec<u8> {
    let mut px = vec![0u8; (W * H) as usize];
    let mut fb = Framebuffer::color_only(ColorBuffer::new(&mut px, W, H).unwrap());
    Pipeline::new(PassThrough, SolidColor(1u8)).with_state(state).draw(&mut fb, tri, Topology::TriangleList).unwrap();
    px
}

fn clip_vertex(x: f64, y: f64, z: f64, w: f64) -> ClipVertex<0> {
    ClipVertex::new(DVec4::new(Fx64::from_num(x), Fx64::from_num(y), Fx64::from_num(z), Fx64::from_num(w)), [])
}

proptest! {
    #![proptest_config(common::cases(64))]

    /// A triangle inside the view volume gives exactly the pixels of its
    /// projected vertices drawn by the rasterizer directly.
    #[test]
    fn triangles_inside_are_not_changed(
        p in proptest::array::uniform3((-0.95f64..0.95, -0.95f64..0.95, -0.95f64..0.95, 0.3f64..4.0)),
    ) {
        let tri = p.map(|(x, y, z, w)| clip_vertex(x * w, y * w, z * w, w));
        let a = render_pipeline(&tri, RasterState::new());
        let vp = Viewport::new(PixelRect::new(0, 0, W as i32, H as i32).unwrap());
        let mut px = vec![0u8; (W * H) as usize];
        let mut fb = Framebuffer::color_only(ColorBuffer::new(&mut px, W, H).unwrap());
        raster::draw_triangle(&mut fb, tri.map(|v| vp.project(&v)), &SolidColor(1u8), &RasterState::new());
        prop_assert_eq!(a, px);
    }

    /// Triangles in eye space with vertices anywhere — beyond the guard band,
    /// behind the camera, across the near plane — match an f64 ray caster on
    /// every pixel whose answer does not change within 0.01 pixel.
    #[test]
    fn clipped_triangles_match_a_ray_caster(
        p in proptest::array::uniform3((-6.0f64..6.0, -6.0f64..6.0, -8.0f64..3.0)),
    ) {
        // gluPerspective(90 deg, W/H, 0.5, 50).
        let (near, far) = (0.5f64, 50.0f64);
        let aspect = W as f64 / H as f64;
        let proj = |e: (f64, f64, f64)| {
            let z = (far + near) / (near - far) * e.2 + 2.0 * far * near / (near - far);
            clip_vertex(e.0 / aspect, e.1, z, -e.2)
        };
        let tri = p.map(proj);
        let got = render_pipeline(&tri, RasterState::new());
        // Ray through window point (sx, sy) from the eye: the signed margins
        // of the five conditions u >= 0, v >= 0, 1 - u - v >= 0, t >= near,
        // far - t >= 0 (covered when all are >= 0).
        let margins = |sx: f64, sy: f64| -> Option<[f64; 5]> {
            let nx = sx / W as f64 * 2.0 - 1.0;
            let ny = 1.0 - sy / H as f64 * 2.0;
            let d = (nx * aspect, ny, -1.0);
            let (a, b, c) = (p[0], p[1], p[2]);
            let sub = |u: (f64, f64, f64), v: (f64, f64, f64)| (u.0 - v.0, u.1 - v.1, u.2 - v.2);
            let cross = |u: (f64, f64, f64), v: (f64, f64, f64)| (u.1 * v.2 - u.2 * v.1, u.2 * v.0 - u.0 * v.2, u.0 * v.1 - u.1 * v.0);
            let dot = |u: (f64, f64, f64), v: (f64, f64, f64)| u.0 * v.0 + u.1 * v.1 + u.2 * v.2;
            let (e1, e2) = (sub(b, a), sub(c, a));
            let pv = cross(d, e2);
            let det = dot(e1, pv);
            if det.abs() < 1e-12 {
                return None;
            }
            let tv = sub((0.0, 0.0, 0.0), a);
            let u = dot(tv, pv) / det;
            let qv = cross(tv, e1);
            let v = dot(d, qv) / det;
            // Eye depth is t (d has z = -1).
            let t = dot(e2, qv) / det;
            Some([u, v, 1.0 - u - v, t - near, far - t])
        };
        let mut mismatches = Vec::new();
        for y in 0..H {
            for x in 0..W {
                let (cx, cy) = (x as f64 + 0.5, y as f64 + 0.5);
                let Some(m) = margins(cx, cy) else { continue };
                let expect = m.iter().all(|&v| v >= 0.0);
                // Distance in pixels from the centre to each condition's
                // boundary, from the local gradient; within 0.01 pixel the
                // answer depends on rounding (fixel snaps to 1/256).
                let (Some(mx), Some(my)) = (margins(cx + 0.01, cy), margins(cx, cy + 0.01)) else { continue };
                let ambiguous = (0..5).any(|k| {
                    let g = (((mx[k] - m[k]) / 0.01).powi(2) + ((my[k] - m[k]) / 0.01).powi(2)).sqrt();
                    m[k].abs() < 0.01 * g
                });
                if !ambiguous && (got[(y * W + x) as usize] == 1) != expect {
                    mismatches.push((x, y, expect));
                }
            }
        }
        prop_assert!(mismatches.is_empty(), "{:?} for {:?}", mismatches, p);
    }
}

#[test]
fn user_clip_planes_cut_and_far_planes_do_not_change_inside_pixels() {
    let tri = [clip_vertex(-0.9, -0.9, 0.0, 1.0), clip_vertex(0.9, -0.8, 0.0, 1.0), clip_vertex(0.0, 0.9, 0.0, 1.0)];
    let plain = render_pipeline(&tri, RasterState::new());
    // A user plane that the triangle lies entirely inside changes nothing.
    let mut px = vec![0u8; (W * H) as usize];
    let mut fb = Framebuffer::color_only(ColorBuffer::new(&mut px, W, H).unwrap());
    let mut p = Pipeline::new(PassThrough, SolidColor(1u8));
    p.add_clip_plane(fixel::clip::ClipPlane::new(Vec4::from_f32(0.0, 0.0, 0.0, 1.0))).unwrap();
    p.draw(&mut fb, &tri, Topology::TriangleList).unwrap();
    assert_eq!(plain, px);
    // The plane x >= 0 removes exactly the left half (pixel centres x < W/2).
    let mut px = vec![0u8; (W * H) as usize];
    let mut fb = Framebuffer::color_only(ColorBuffer::new(&mut px, W, H).unwrap());
    let mut p = Pipeline::new(PassThrough, SolidColor(1u8));
    p.add_clip_plane(fixel::clip::ClipPlane::new(Vec4::from_f32(1.0, 0.0, 0.0, 0.0))).unwrap();
    let s = p.draw(&mut fb, &tri, Topology::TriangleList).unwrap();
    assert_eq!(s.clipped, 1);
    for y in 0..H as usize {
        for x in 0..W as usize {
            let k = y * W as usize + x;
            assert_eq!(px[k], if x >= W as usize / 2 { plain[k] } else { 0 }, "({x}, {y})");
        }
    }
}

#[test]
fn nothing_is_drawn_outside_the_viewport() {
    // A triangle much larger than the view volume (inside the guard band):
    // with a 10 x 10 viewport in the middle, only the viewport is touched.
    let tri = [clip_vertex(-1.9, -1.9, 0.0, 1.0), clip_vertex(1.9, -1.9, 0.0, 1.0), clip_vertex(0.0, 1.9, 0.0, 1.0)];
    let mut px = vec![0u8; (W * H) as usize];
    let mut fb = Framebuffer::color_only(ColorBuffer::new(&mut px, W, H).unwrap());
    let vp = PixelRect::new(19, 13, 29, 23).unwrap();
    Pipeline::new(PassThrough, SolidColor(1u8)).with_viewport(vp).draw(&mut fb, &tri, Topology::TriangleList).unwrap();
    for y in 0..H as i32 {
        for x in 0..W as i32 {
            let v = px[(y * W as i32 + x) as usize];
            assert_eq!(v == 1, vp.contains(x, y) && v == 1, "({x}, {y}) drawn outside");
            if !vp.contains(x, y) {
                assert_eq!(v, 0, "({x}, {y})");
            }
        }
    }
    assert!(px.iter().filter(|&&v| v == 1).count() > 50);
}
