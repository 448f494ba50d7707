//! Curves (lecture 12) and surfaces (lecture 13) against the notes and
//! against f64 evaluations of the same formulas.

use fixel::geometry::curves::{sample, Bezier, Cubic, CubicSpline, Curve, Quadratic};
use fixel::geometry::surfaces::{polygonise, polygonised_size, BezierPatch, Patch, PointGrid};
use fixel::geometry::{MeshVertex, MeshWriter};
use fixel::math::{Fx, Vec3};
use proptest::prelude::*;

fn v(x: f32, y: f32, z: f32) -> Vec3 {
    Vec3::from_f32(x, y, z)
}

fn to_f64(p: Vec3) -> [f64; 3] {
    [p.x.to_num(), p.y.to_num(), p.z.to_num()]
}

/// The Bezier curve in f64 by the Bernstein blend.
fn bezier_f64(control: &[Vec3], mu: f64) -> [f64; 3] {
    let n = control.len() - 1;
    let mut out = [0.0; 3];
    let mut binom = 1.0;
    for (i, c) in control.iter().enumerate() {
        let w = binom * mu.powi(i as i32) * (1.0 - mu).powi((n - i) as i32);
        for (o, x) in out.iter_mut().zip(to_f64(*c)) {
            *o += w * x;
        }
        binom = binom * (n - i) as f64 / (i + 1) as f64;
    }
    out
}

/// The four-point curve drawn in the notes' de Casteljau figures.
const CONTROL: [[f32; 2]; 4] = [[1.0, 1.0], [2.0, 4.0], [6.0, 4.5], [7.0, 1.5]];

#[test]
fn de_casteljau_equals_bernstein_at_the_notes_parameters() {
    let c = CONTROL.map(|[x, y]| v(x, y, 0.0));
    let b = Bezier::new(&c).unwrap();
    for mu in [0.25, 0.6, 0.9] {
        let m = Fx::from_num(mu);
        assert_eq!(b.de_casteljau(m), b.bernstein(m), "mu = {mu}");
        let exact = bezier_f64(&c, m.to_num());
        let got = to_f64(b.de_casteljau(m));
        for k in 0..3 {
            assert!((got[k] - exact[k]).abs() <= 1.0 / 65536.0, "mu = {mu}: {got:?} vs {exact:?}");
        }
    }
    // The construction's last level is the point itself.
    let mut last = Vec3::ZERO;
    b.construction(Fx::from_num(0.6), |r, pts| {
        if r == 3 {
            last = pts[0];
        }
    });
    assert_eq!(last, b.de_casteljau(Fx::from_num(0.6)));
    // A four-point Bezier is the cubic patch with P'_0 = 3 (P1 - P0), P'_3 = 3 (P3 - P2).
    let three = Fx::from_num(3);
    let cubic = Cubic::hermite(c[0], (c[1] - c[0]) * three, c[3], (c[3] - c[2]) * three);
    for mu in [0.25, 0.6, 0.9] {
        let m = Fx::from_num(mu);
        assert!((cubic.point(m) - b.point(m)).length() <= Fx::from_bits(1));
    }
}

#[test]
fn sampled_polyline_runs_from_end_to_end() {
    let c = CONTROL.map(|[x, y]| v(x, y, 0.0));
    let b = Bezier::new(&c).unwrap();
    let mut pts = [Vec3::ZERO; 17];
    assert_eq!(sample(&b, 16, &mut pts), Ok(17));
    assert_eq!((pts[0], pts[16]), (c[0], c[3]));
    assert!(sample(&b, 17, &mut pts).is_err());
    let q = Quadratic::through(c[0], c[1], c[2]);
    assert_eq!(sample(&q, 2, &mut pts), Ok(3));
    assert_eq!(&pts[..3], &c[..3]);
    // More segments than any slice holds: the error, no overflow.
    let err = fixel::Error::ScratchTooSmall { needed: usize::MAX, available: 17 };
    assert_eq!(sample(&b, usize::MAX, &mut pts), Err(err));
    // Parameters of huge segment counts (64-bit targets) are still k / n.
    let big = 1usize << (usize::BITS - 2);
    assert_eq!(fixel::geometry::curves::step_param(big / 2, big), Fx::from_num(0.5));
    assert_eq!(fixel::geometry::curves::step_param(big / 4 * 3, big), Fx::from_num(0.75));
    assert_eq!(fixel::geometry::curves::step_param(big - 1, big), Fx::ONE);
}

#[test]
fn polygonised_bezier_patch_sizes() {
    let mut control = [[Vec3::ZERO; 4]; 4];
    for (i, row) in control.iter_mut().enumerate() {
        for (j, p) in row.iter_mut().enumerate() {
            *p = v(i as f32, j as f32, ((i * j) % 3) as f32 * 0.5);
        }
    }
    let patch = BezierPatch::new(control);
    let size = polygonised_size(6, 4);
    let mut verts = vec![MeshVertex::default(); size.vertices];
    let mut tris = vec![[0u16; 3]; size.triangles];
    let mut out = MeshWriter::new(&mut verts, &mut tris);
    assert_eq!(polygonise(&patch, 6, 4, &mut out), Ok(size));
    let mesh = out.finish();
    // Corners of the grid are the patch's corners; normals agree with the winding.
    assert_eq!(mesh.vertices()[0].position, control[0][0]);
    assert_eq!(mesh.vertices()[size.vertices - 1].position, control[3][3]);
    for k in 0..mesh.triangle_count() {
        let n = mesh.face_normal(k).unwrap();
        assert!(mesh.triangle(k).unwrap().iter().all(|c| c.normal.dot(n) > Fx::ZERO));
    }
    let coons_grid: Vec<Vec3> = (0..9).map(|k| v((k / 3) as f32, (k % 3) as f32, 0.0)).collect();
    let flat = PointGrid::new(&coons_grid, 3, 3).unwrap().cell(1, 1).unwrap();
    assert_eq!(flat.normal(Fx::from_num(0.5), Fx::from_num(0.5)), Some(Vec3::Z));
}

fn point() -> impl Strategy<Value = Vec3> {
    (-200i32..200, -200i32..200, -200i32..200)
        .prop_map(|(x, y, z)| Vec3::new(Fx::from_bits(x << 12), Fx::from_bits(y << 12), Fx::from_bits(z << 12)))
}

/// Proptest cases: `PROPTEST_CASES` if set (for a longer local run), else
/// the small default that keeps CI fast.
fn cases(default: u32) -> u32 {
    std::env::var("PROPTEST_CASES").ok().and_then(|s| s.parse().ok()).unwrap_or(default)
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(cases(64)))]

    #[test]
    fn bezier_forms_agree_with_each_other_and_f64(control in proptest::collection::vec(point(), 1..10), mu in 0u32..=65536) {
        let b = Bezier::new(&control).unwrap();
        let m = Fx::from_bits(mu as i32);
        let (c, s) = (b.de_casteljau(m), b.bernstein(m));
        prop_assert!((c - s).length() <= Fx::from_bits(2), "{c:?} {s:?}");
        let exact = bezier_f64(&control, m.to_num());
        let got = to_f64(c);
        for k in 0..3 {
            prop_assert!((got[k] - exact[k]).abs() <= 2.0 / 65536.0, "{got:?} vs {exact:?}");
        }
    }

    #[test]
    fn spline_interpolates_with_central_difference_slopes(points in proptest::collection::vec(point(), 2..8)) {
        let s = CubicSpline::new(&points).unwrap();
        for i in 0..s.patch_count() {
            let c = s.patch(i).unwrap();
            prop_assert_eq!(c.point(Fx::ZERO), points[i]);
            prop_assert_eq!(c.point(Fx::ONE), points[i + 1]);
            prop_assert_eq!(c.tangent(Fx::ZERO), s.gradient(i));
            prop_assert_eq!(c.tangent(Fx::ONE), s.gradient(i + 1));
            if i > 0 && i + 1 < points.len() {
                let half = (points[i + 1] - points[i - 1]) * Fx::from_num(0.5);
                prop_assert!((s.gradient(i) - half).length() <= Fx::from_bits(1));
            }
        }
    }

    #[test]
    fn extreme_control_points_do_not_panic(bits in proptest::collection::vec(any::<i32>(), 12), mu in any::<i32>(), nu in any::<i32>()) {
        let p: Vec<Vec3> = bits.chunks(3).map(|c| Vec3::new(Fx::from_bits(c[0]), Fx::from_bits(c[1]), Fx::from_bits(c[2]))).collect();
        let (m, n) = (Fx::from_bits(mu), Fx::from_bits(nu));
        let b = Bezier::new(&p).unwrap();
        let _ = (b.de_casteljau(m), b.bernstein(m), b.tangent(m));
        b.construction(m, |_, _| {});
        let s = CubicSpline::new(&p).unwrap();
        let _ = (s.point_at(m), s.patch(1).map(|c| c.point(m)));
        let _ = Quadratic::through(p[0], p[1], p[2]).point(m);
        let grid = PointGrid::new(&p, 2, 2).unwrap();
        let coons = grid.cell(0, 0).unwrap();
        let _ = (coons.point(m, n), coons.normal(m, n));
        let patch = BezierPatch::new([[p[0], p[1], p[2], p[3]]; 4]);
        let _ = (patch.point(m, n), patch.normal(m, n));
        let _ = fixel::geometry::curves::join_continuity(&b, &s.patch(0).unwrap(), Fx::from_bits(2));
    }
}

/// A vertex shader for curve points: position through `mvp`, white.
struct CurvePoint(fixel::math::Mat4);

impl fixel::vertex::VertexShader<3> for CurvePoint {
    type Input = Vec3;

    fn shade(&self, p: &Vec3) -> fixel::vertex::ClipVertex<3> {
        fixel::vertex::ClipVertex::new(self.0.mul_vec4(p.to_point()), [Fx::ONE; 3])
    }
}

#[test]
fn a_3d_spline_draws_as_a_connected_line_strip() {
    use fixel::prelude::*;
    // A helix-like spline through six points, seen in perspective.
    let pts: Vec<Vec3> = (0..6)
        .map(|k| v([1.0, 0.0, -1.0, 0.0, 1.0, 0.0][k], [0.0, 1.0, 0.0, -1.0, 0.0, 1.0][k], k as f32 * 0.4 - 1.0))
        .collect();
    let spline = CubicSpline::new(&pts).unwrap();
    let mut strip = vec![Vec3::ZERO; 5 * 8 + 1];
    for i in 0..spline.patch_count() {
        sample(&spline.patch(i).unwrap(), 8, &mut strip[8 * i..]).unwrap();
    }
    assert_eq!(strip[40], pts[5]);
    let proj = Mat4::try_perspective_rh_gl(
        fixel::math::Angle::from_degrees(Fx::from_num(50)),
        fixel::math::aspect_ratio(64, 64),
        fx(0.5),
        fx(50.0),
    )
    .unwrap();
    let mvp = proj * Mat4::from_translation(v(0.0, 0.0, -5.0));
    let mut pixels = vec![Rgb888::BLACK; 64 * 64];
    let mut fb = Framebuffer::color_only(ColorBuffer::new(&mut pixels, 64, 64).unwrap());
    let p = Pipeline::new(CurvePoint(mvp), VertexColor::<Rgb888>::new());
    let stats = p.draw_lines(&mut fb, &strip, LineTopology::LineStrip).unwrap();
    assert_eq!(stats.primitives, 40);
    // Joins are drawn once: every fragment lights a pixel of its own.
    let lit = pixels.iter().filter(|c| **c != Rgb888::BLACK).count() as u32;
    assert_eq!(lit, stats.fragments);
    assert!(lit > 60, "{lit}");
}
