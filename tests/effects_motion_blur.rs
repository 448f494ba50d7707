//! Motion blur (lecture 15): a cube moving across a checkered wall, blurred
//! by the discrete method (sub-frames in an accumulation buffer) and by the
//! continuous one (a velocity buffer from the current and previous
//! model-view-projection matrices, sampled along the motion).

mod common;
mod effects_scenes;

use common::{check_golden, to_rgba};
use effects_scenes::{checker, cube, lens, lights, lit_mesh, Frame, H, W};
use fixel::color::Rgb888;
use fixel::effects::motion_blur::*;
use fixel::math::{fx, Angle, Mat4, Vec3};
use fixel::prelude::*;
use fixel::shaders::Shading;
use fixel::target::{DepthFunc, DepthState, Surface};

fn view() -> Mat4 {
    Mat4::try_look_at_rh(Vec3::from_f32(0.0, 0.5, 6.0), Vec3::from_f32(0.0, 0.0, 0.0), Vec3::Y).unwrap()
}

/// The cube at time `t` (0..1 is one exposure): moving right 1.6 units and
/// turning 40 degrees.
fn model(t: f32) -> Mat4 {
    Mat4::from_translation(Vec3::from_f32(-0.8 + 1.6 * t, 0.0, 0.0))
        * Mat4::from_rotation_y(Angle::from_degrees(fx(20.0 + 40.0 * t)))
        * Mat4::from_rotation_x(Angle::from_degrees(fx(25.0)))
        * Mat4::from_scale(Vec3::from_f32(0.6, 0.6, 0.6))
}

fn render(frame: &mut Frame, t: f32) {
    let (proj, view, lights, mesh) = (lens(W, H), view(), lights(), cube());
    let mut fb = frame.fb();
    fb.clear(Rgb888::new(20, 24, 32));
    checker(&mut fb, &(proj * view), -2.0, -2.0, 4.0, 8, 5, false);
    lit_mesh(&mut fb, (&mesh.0, &mesh.1), model(t), view, proj, &lights, [0.9, 0.35, 0.2], Shading::Gouraud);
}

#[test]
fn trail_alphas_grow_to_opaque() {
    assert_eq!((0..4).map(|k| trail_alpha(k, 4)).collect::<Vec<_>>(), [0.25, 0.5, 0.75, 1.0].map(fx));
    assert_eq!(trail_alpha(0, 0), fx(1.0));
}

#[test]
fn accumulation_is_the_weighted_average() {
    let mut sums = [[0u16; 3]; 2];
    let mut acc = Accumulator::new(&mut sums, 2, 1).unwrap();
    let mut a = [Rgb888::new(255, 0, 10), Rgb888::new(0, 0, 0)];
    let mut b = [Rgb888::new(0, 255, 10), Rgb888::new(100, 100, 100)];
    acc.add(&ColorBuffer::new(&mut a, 2, 1).unwrap(), 192).unwrap();
    acc.add(&ColorBuffer::new(&mut b, 2, 1).unwrap(), 64).unwrap();
    assert_eq!(acc.add(&ColorBuffer::new(&mut b, 2, 1).unwrap(), 1), Err(Error::OutOfRange));
    let mut out = [Rgb888::BLACK; 2];
    acc.resolve(&mut ColorBuffer::new(&mut out, 2, 1).unwrap()).unwrap();
    // 3/4 of a and 1/4 of b: 191.25 -> 191, 63.75 -> 64, 10, and 25.
    assert_eq!(out, [Rgb888::new(191, 64, 10), Rgb888::new(25, 25, 25)]);
}

#[test]
fn velocity_is_the_screen_motion_since_the_previous_frame() {
    // The surface point at the origin moved 1 unit right over the frame.
    let (proj, view) = (lens(W, H), view());
    let mvp = proj * view;
    let prev = proj * view * Mat4::from_translation(Vec3::from_f32(-1.0, 0.0, 0.0));
    let v = fixel::geometry::MeshVertex::new(Vec3::ZERO, Vec3::Z, fixel::math::Vec2::ZERO);
    let cv = VelocityVertex::new(mvp, prev).shade(&v);
    let f = Fragment::new(80, 60, fixel::target::Depth(0), true, cv.varyings);
    let rect = fixel::target::PixelRect::new(0, 0, W as i32, H as i32).unwrap();
    let vel = VelocityFragment { viewport: rect }.shade(&f).unwrap();
    // Expected: the pixel centre minus the previous image of the point.
    let p = prev.transform_point(Vec3::ZERO);
    let (x, y, w) = (p.x.to_num::<f64>(), p.y.to_num::<f64>(), p.w.to_num::<f64>());
    let (px, py) = ((x / w + 1.0) * W as f64 / 2.0, (1.0 - y / w) * H as f64 / 2.0);
    let (ex, ey) = ((80.5 - px) * 16.0, (60.5 - py) * 16.0);
    assert!((vel.x as f64 - ex).abs() <= 1.0 && (vel.y as f64 - ey).abs() <= 1.0, "{vel:?} vs ({ex}, {ey})");
    assert!(ex > 16.0 * 15.0, "about 17 px per unit at this distance: {ex}");
}

#[test]
fn motion_blur_goldens() {
    // Discrete: 8 sub-frames across the exposure, weight 32 each.
    let mut sums = vec![[0u16; 3]; (W * H) as usize];
    let mut acc = Accumulator::new(&mut sums, W, H).unwrap();
    let mut frame = Frame::new(W, H);
    for k in 0..8 {
        render(&mut frame, (k as f32 + 0.5) / 8.0);
        acc.add(&ColorBuffer::new(&mut frame.color, W, H).unwrap(), 32).unwrap();
    }
    let mut discrete = vec![Rgb888::BLACK; (W * H) as usize];
    acc.resolve(&mut ColorBuffer::new(&mut discrete, W, H).unwrap()).unwrap();
    check_golden("effects_motion_blur_discrete", W, H, &to_rgba(&discrete));

    // Continuous: the frame at mid-exposure, velocities over one exposure.
    render(&mut frame, 0.5);
    let (proj, view, mesh) = (lens(W, H), view(), cube());
    let mut vel = vec![Velocity::ZERO; (W * H) as usize];
    {
        let vb = Surface::new(&mut vel, W, H).unwrap();
        let mut fb = Framebuffer::new(vb, DepthBuffer::new(&mut frame.depth, W, H).unwrap()).unwrap();
        let rect = fb.color.rect();
        let pipeline = Pipeline::new(
            VelocityVertex::new(proj * view * model(0.5), proj * view * model(-0.5)),
            VelocityFragment { viewport: rect },
        )
        .with_state(
            RasterState::new().with_cull(CullMode::Back).with_depth(DepthState::new(DepthFunc::LessEqual, false)),
        );
        let stats = pipeline.draw_indexed(&mut fb, &mesh.0, &mesh.1, Topology::TriangleList).unwrap();
        assert!(stats.fragments > 500, "{stats:?}");
    }
    let mut tiles = vec![Velocity::ZERO; tile_max_len(W, H)];
    let mut out = vec![Rgb888::BLACK; (W * H) as usize];
    blur_along_velocity(
        &ColorBuffer::new(&mut frame.color, W, H).unwrap(),
        &DepthBuffer::new(&mut frame.depth, W, H).unwrap(),
        &Surface::new(&mut vel, W, H).unwrap(),
        &mut tiles,
        &mut ColorBuffer::new(&mut out, W, H).unwrap(),
        &VelocityBlur::default(),
    )
    .unwrap();
    check_golden("effects_motion_blur_velocity", W, H, &to_rgba(&out));
    // The static wall far from the cube is untouched.
    assert_eq!(out[5 * W as usize + 5], frame.color[5 * W as usize + 5]);
}
