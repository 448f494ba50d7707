//! Billboards (lecture 15): the model-view matrix with its rotation removed
//! keeps the scale and faces the camera; axis-aligned billboards keep
//! their axis.

use fixel::effects::billboard::{axial, quad_corners, spherical, sprite_corners};
use fixel::math::{aspect_ratio, fx, Angle, DVec4, Fx64, Mat4, Vec2, Vec3};

fn close(a: Fx64, b: f64, tol: f64) -> bool {
    (a.to_num::<f64>() - b).abs() <= tol
}

fn model_view() -> Mat4 {
    let view = Mat4::try_look_at_rh(Vec3::from_f32(3.0, 2.0, 5.0), Vec3::ZERO, Vec3::Y).unwrap();
    let model = Mat4::from_translation(Vec3::from_f32(0.5, 1.0, -0.5))
        * Mat4::from_rotation_y(Angle::from_degrees(fx(40.0)))
        * Mat4::from_rotation_x(Angle::from_degrees(fx(25.0)))
        * Mat4::from_scale(Vec3::from_f32(2.0, 2.0, 2.0));
    view * model
}

#[test]
fn spherical_billboard_keeps_scale_and_faces_the_camera() {
    let mv = model_view();
    let b = spherical(&mv);
    // Upper 3 x 3 is diag(2, 2, 2): the rotation is gone, the scale stays.
    for (r, row) in b.to_rows().iter().enumerate().take(3) {
        for (c, v) in row.iter().enumerate().take(3) {
            assert!(close(*v, if r == c { 2.0 } else { 0.0 }, 1e-6), "({r}, {c}) = {v}");
        }
    }
    // Same position and distance as the unmodified model-view.
    assert_eq!(b.cols[3], mv.cols[3]);
    // The quad's normal (model +z) points at the viewer (eye +z), and its
    // edges are parallel to the view plane.
    let n = b.mul_vec4(Vec3::Z.to_direction());
    assert!(close(n.x, 0.0, 1e-9) && close(n.y, 0.0, 1e-9) && close(n.z, 2.0, 1e-6), "{n:?}");
    let x = b.mul_vec4(Vec3::X.to_direction());
    assert!(close(x.z, 0.0, 1e-9), "{x:?}");
}

#[test]
fn corners_are_a_screen_aligned_square() {
    let proj =
        Mat4::try_perspective_rh_gl(Angle::from_degrees(fx(60.0)), aspect_ratio(1, 1), fx(0.1), fx(100.0)).unwrap();
    let b = spherical(&model_view());
    let c = quad_corners(&proj, &b);
    let ndc = |v: DVec4| (v.x.to_num::<f64>() / v.w.to_num::<f64>(), v.y.to_num::<f64>() / v.w.to_num::<f64>());
    let [p0, p1, p2, p3] = c.map(ndc);
    // Bottom edge horizontal, left edge vertical, sides equal (square pixels).
    assert!((p0.1 - p1.1).abs() < 1e-6 && (p0.0 - p2.0).abs() < 1e-6);
    assert!(((p1.0 - p0.0) - (p2.1 - p0.1)).abs() < 1e-6);
    assert!((p3.0 - p1.0).abs() < 1e-6 && (p3.1 - p2.1).abs() < 1e-6);
    // The shortcut for sprites gives the same corners as the matrix route
    // for a translated, scaled quad.
    let centre = Vec3::from_f32(0.5, -0.25, -4.0);
    let m = Mat4::from_translation(centre) * Mat4::from_scale(Vec3::from_f32(0.5, 0.25, 1.0));
    let via_matrix = quad_corners(&proj, &spherical(&m));
    let direct = sprite_corners(&proj, centre, Vec2::from_f32(0.5, 0.25));
    for (a, b) in via_matrix.iter().zip(direct) {
        for (x, y) in a.to_array().iter().zip(b.to_array()) {
            assert!((x.to_bits() - y.to_bits()).abs() <= 1 << 12, "{a:?} vs {b:?}");
        }
    }
}

#[test]
fn axial_billboard_keeps_its_axis_and_turns_towards_the_view() {
    let mv = model_view();
    let b = axial(&mv, Vec3::Y).unwrap();
    // The axis column is mv's image of y, exactly.
    assert_eq!(b.cols[1], mv.mul_vec4(Vec3::Y.to_direction()));
    assert_eq!(b.cols[3], mv.cols[3]);
    // The quad normal is perpendicular to the axis, in the plane of the
    // axis and the eye z, pointing to the viewer; scale 2 across.
    let (u, n, r) = (b.cols[1], b.cols[2], b.cols[0]);
    let dot = |a: DVec4, b: DVec4| {
        a.x.to_num::<f64>() * b.x.to_num::<f64>()
            + a.y.to_num::<f64>() * b.y.to_num::<f64>()
            + a.z.to_num::<f64>() * b.z.to_num::<f64>()
    };
    assert!(dot(u, n).abs() < 1e-5 && dot(u, r).abs() < 1e-5 && dot(n, r).abs() < 1e-5);
    // n in the plane of the axis and the eye z: the quad's width (r = u x n)
    // is parallel to the view plane.
    assert!(r.z.to_num::<f64>().abs() < 1e-5, "{r:?}");
    assert!(n.z > Fx64::ZERO);
    assert!((dot(r, r).sqrt() - 2.0).abs() < 1e-4 && (dot(n, n).sqrt() - 2.0).abs() < 1e-4);
    // Looking straight along the axis there is no such billboard.
    let down = Mat4::try_look_at_rh(Vec3::from_f32(0.0, 5.0, 0.0), Vec3::ZERO, Vec3::Z).unwrap();
    assert_eq!(axial(&down, Vec3::Y), None);
    assert_eq!(axial(&mv, Vec3::ZERO), None);
}
