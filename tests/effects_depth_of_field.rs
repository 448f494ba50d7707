//! Depth of field (lecture 15): the thin-lens circle of confusion from the
//! depth buffer, zero at the focus distance, and a golden image of a row of
//! spheres focused on the middle one.

mod common;
mod effects_scenes;

use common::{check_golden, to_rgba};
use effects_scenes::{checker, lights, lit_mesh, Frame, H, W};
use fixel::color::Rgb888;
use fixel::effects::depth_of_field::{CircleOfConfusion, DepthOfField};
use fixel::geometry::primitives::{uv_sphere, uv_sphere_size};
use fixel::geometry::{MeshVertex, MeshWriter};
use fixel::math::{aspect_ratio, fx, Angle, Mat4, Vec3};
use fixel::prelude::*;
use fixel::setup::Viewport;
use fixel::shaders::Shading;
use fixel::target::Depth;

#[test]
fn coc_by_hand_and_zero_in_focus() {
    // n = 1, f = 11, focus 2, K = 4 px: d_f = 11 (2 - 1) / (2 (11 - 1)) =
    // 0.55, B = 4 * 2 * 10 / 11 = 7.2727 px. A point at z = 4 has
    // 1/z = 1 - d (1 - 1/11), d = 0.825, and c = B (0.825 - 0.55) = 2 px
    // = K |1 - 2/4|.
    let coc = CircleOfConfusion::new(fx(1.0), fx(11.0), fx(2.0), fx(4.0)).unwrap();
    assert!((coc.focus_depth().0 as f64 / 4294967296.0 - 0.55).abs() < 1e-9);
    assert_eq!(coc.diameter(coc.focus_depth()), fx(0.0));
    let d = Depth((0.825 * 4294967296.0) as u32);
    assert!((coc.diameter(d).to_num::<f64>() - 2.0).abs() < 1e-4, "{}", coc.diameter(d));
    // At infinity-ish (the far plane): K |1 - 2/11| = 3.2727.
    assert!((coc.diameter(Depth::FAR).to_num::<f64>() - 4.0 * 9.0 / 11.0).abs() < 1e-4);
    // A point at the focus distance through the real projection and
    // viewport lands on the focal plane's depth: its CoC is zero (to the
    // rounding of the window depth, far below a pixel).
    let (near, far, focus) = (0.5, 30.0, 7.0);
    let proj =
        Mat4::try_perspective_rh_gl(Angle::from_degrees(fx(50.0)), aspect_ratio(W, H), fx(near), fx(far)).unwrap();
    let coc = CircleOfConfusion::new(fx(near), fx(far), fx(focus), fx(12.0)).unwrap();
    let vp = Viewport::new(fixel::target::PixelRect::new(0, 0, W as i32, H as i32).unwrap());
    let w = vp.project(&ClipVertex::<0>::new(proj.transform_point(Vec3::from_f32(0.3, -0.2, -focus)), []));
    assert!(coc.diameter(w.depth) < fx(0.001), "{}", coc.diameter(w.depth));
    assert!(w.depth.0.abs_diff(coc.focus_depth().0) < 1 << 12);
    // Errors: focus outside the planes.
    assert_eq!(CircleOfConfusion::new(fx(1.0), fx(11.0), fx(0.5), fx(4.0)), Err(Error::InvalidProjection));
    // The physical lens: 50 mm f/2 on a 24 mm sensor, 120 px high, focused
    // at 7 m (units of 1 m): K = 25 * 50 / 6950 mm = 0.18 mm = 0.9 px.
    let lens = CircleOfConfusion::from_lens(50.0, 2.0, 24.0, 120, 7.0, 0.5, 30.0, 1000.0).unwrap();
    let k = 25.0 * 50.0 / 6950.0 / 24.0 * 120.0;
    assert!((lens.diameter(Depth::FAR).to_num::<f64>() - k * (1.0 - 7.0 / 30.0)).abs() < 1e-3);
}

fn sphere() -> (Vec<MeshVertex>, Vec<u16>) {
    let size = uv_sphere_size(16, 12);
    let (mut v, mut t) = (vec![MeshVertex::default(); size.vertices], vec![[0u16; 3]; size.triangles]);
    let mut out = MeshWriter::new(&mut v, &mut t);
    uv_sphere(fx(1.0), 16, 12, &mut out).unwrap();
    let mesh = out.finish();
    (mesh.vertices().to_vec(), mesh.index_list().to_vec())
}

#[test]
fn row_of_spheres_golden() {
    let proj =
        Mat4::try_perspective_rh_gl(Angle::from_degrees(fx(50.0)), aspect_ratio(W, H), fx(0.5), fx(30.0)).unwrap();
    let view = Mat4::from_translation(Vec3::from_f32(0.0, -0.2, 0.0));
    let (lights, s) = (lights(), sphere());
    let mut frame = Frame::new(W, H);
    {
        let mut fb = frame.fb();
        fb.clear(Rgb888::new(20, 24, 32));
        checker(&mut fb, &(proj * view), -14.0, -6.0, 9.0, 12, 9, false);
        let colors = [[0.9, 0.3, 0.2], [0.9, 0.75, 0.2], [0.3, 0.85, 0.35], [0.25, 0.5, 0.95], [0.75, 0.35, 0.9]];
        for (k, c) in colors.iter().enumerate() {
            let z = -3.0 - 2.0 * k as f32;
            // Evenly spaced on screen, about the same size on screen.
            let (x, r) = ((-0.44 + 0.22 * k as f32) * -z, -0.085 * z);
            let model = Mat4::from_translation(Vec3::from_f32(x, 0.0, z)) * Mat4::from_scale(Vec3::from_f32(r, r, r));
            lit_mesh(&mut fb, (&s.0, &s.1), model, view, proj, &lights, *c, Shading::Gouraud);
        }
    }
    // Focused on the middle sphere (eye distance 7).
    let dof = DepthOfField::new(CircleOfConfusion::new(fx(0.5), fx(30.0), fx(7.0), fx(12.0)).unwrap());
    let mut tiles = vec![0u16; DepthOfField::tile_len(W, H)];
    let mut out = vec![Rgb888::BLACK; (W * H) as usize];
    dof.apply(
        &ColorBuffer::new(&mut frame.color, W, H).unwrap(),
        &DepthBuffer::new(&mut frame.depth, W, H).unwrap(),
        &mut tiles,
        &mut ColorBuffer::new(&mut out, W, H).unwrap(),
    )
    .unwrap();
    // The middle sphere's centre is in focus: unchanged.
    let centre = (H as usize / 2 + 4) * W as usize + W as usize / 2;
    assert_eq!(out[centre], frame.color[centre]);
    check_golden("effects_depth_of_field", W, H, &to_rgba(&out));
}

/// A 32 x 8 frame: columns `< 16` at depth `left` in red, the rest at
/// `right` in blue; blurred with focus 2 (planes 1 and 11, K = 8 px).
fn two_planes(left: f64, right: f64) -> Vec<Rgb888> {
    let coc = CircleOfConfusion::new(fx(1.0), fx(11.0), fx(2.0), fx(8.0)).unwrap();
    let depth_of = |z: f64| Depth(((1.0 - 1.0 / z) / (1.0 - 1.0 / 11.0) * 4294967296.0) as u32);
    let (w, h) = (32u32, 8u32);
    let mut color: Vec<Rgb888> =
        (0..w * h).map(|i| if i % w < 16 { Rgb888::new(255, 0, 0) } else { Rgb888::new(0, 0, 255) }).collect();
    let mut depth: Vec<u32> = (0..w * h).map(|i| depth_of(if i % w < 16 { left } else { right }).0).collect();
    let mut out = vec![Rgb888::BLACK; (w * h) as usize];
    let mut tiles = vec![0u16; DepthOfField::tile_len(w, h)];
    DepthOfField::new(coc)
        .apply(
            &ColorBuffer::new(&mut color, w, h).unwrap(),
            &DepthBuffer::new(&mut depth, w, h).unwrap(),
            &mut tiles,
            &mut ColorBuffer::new(&mut out, w, h).unwrap(),
        )
        .unwrap();
    out[3 * w as usize..4 * w as usize].to_vec()
}

#[test]
fn sharp_foreground_does_not_bleed_onto_blurred_background() {
    // In-focus red in front of a far blue background (z = 10, CoC 6.4 px).
    let row = two_planes(2.0, 10.0);
    assert!(row[..16].iter().all(|c| *c == Rgb888::new(255, 0, 0)), "{row:?}");
    assert!(row[16..].iter().all(|c| c.r() == 0), "red leaked: {row:?}");
    // A blurred red foreground (z = 1.2) in front of the in-focus blue
    // background spreads over it, as a defocused near object does.
    let row = two_planes(1.2, 2.0);
    assert!(row[16].r() > 40 && row[16].b() < 215, "{row:?}");
    assert_eq!(row[31], Rgb888::new(0, 0, 255));
}
