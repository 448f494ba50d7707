//! Golden images of the geometry module, compared bit-exactly (bless with
//! `FIXEL_BLESS=1` after looking at them):
//!
//! - `geometry_teapot`: the Utah teapot from its 32 Bezier patches, Gouraud;
//! - `geometry_stl_goblet`: tests/data/goblet.stl loaded, welded, Gouraud;
//! - `geometry_coons_terrain`: a terrain grid as Coons patches (lecture 13);
//! - `geometry_bezier_construction`: a Bezier curve, its control polygon and
//!   de Casteljau's construction at mu = 0.6 (lecture 12's figure);
//! - `geometry_bezier_smooth`: the same drawing with anti-aliased (Wu) line
//!   strips through the same pipeline.

mod common;

use fixel::antialias::line::{self as aa_line, LineStyle};
use fixel::geometry::curves::{sample, Bezier};
use fixel::geometry::load::{build_mesh, MeshMemory, Stl, STL_WELD};
use fixel::geometry::primitives::{teapot, teapot_size};
use fixel::geometry::surfaces::{polygonise, polygonised_size, PointGrid};
use fixel::geometry::{Mesh, MeshVertex, MeshWriter};
use fixel::math::fixed_point::mul;
use fixel::math::{Angle, DVec3};
use fixel::prelude::*;

const W: u32 = 240;
const H: u32 = 180;

/// A directional Lambert light per vertex (Gouraud):
/// `I = 0.15 + 0.85 max(0, (M n) . L)`, colour `c(v) * I` in varyings 0..3.
struct Lambert<F> {
    mvp: Mat4,
    model: Mat4,
    light: Vec3,
    color: F,
}

impl<F> Lambert<F> {
    fn new(model: Mat4, view_distance: f32, fovy_degrees: i32, color: F) -> Self {
        let proj = Mat4::try_perspective_rh_gl(
            Angle::from_degrees(Fx::from_num(fovy_degrees)),
            fixel::math::aspect_ratio(W, H),
            fx(0.5),
            fx(100.0),
        )
        .unwrap();
        let view = Mat4::from_translation(Vec3::from_f32(0.0, 0.0, -view_distance));
        Self { mvp: proj * view * model, model, light: Vec3::from_f32(-1.0, 1.2, 1.0).normalize_or_zero(), color }
    }
}

impl<F: Fn(&MeshVertex) -> [Fx; 3]> VertexShader<3> for Lambert<F> {
    type Input = MeshVertex;

    fn shade(&self, v: &MeshVertex) -> ClipVertex<3> {
        let n = self.model.transform_vector(v.normal).normalize_or_zero();
        let i = fx(0.15) + mul(fx(0.85), n.dot(self.light).max(Fx::ZERO));
        let c = (self.color)(v);
        ClipVertex::new(self.mvp.mul_vec4(v.position.to_point()), c.map(|x| mul(x, i)))
    }
}

fn rot(x: f32, y: f32) -> Mat4 {
    Mat4::from_rotation_x(Angle::from_radians_f32(x)) * Mat4::from_rotation_y(Angle::from_radians_f32(y))
}

/// Draws a mesh with depth test, no culling, into a fresh frame; returns RGBA.
fn render<F: Fn(&MeshVertex) -> [Fx; 3]>(mesh: &Mesh<'_, u16>, shader: Lambert<F>) -> (Vec<u8>, DrawStats) {
    let mut color = vec![Rgb888::new(0x20, 0x20, 0x20); (W * H) as usize];
    let mut depth = vec![u32::MAX; (W * H) as usize];
    let mut fb =
        Framebuffer::new(ColorBuffer::new(&mut color, W, H).unwrap(), DepthBuffer::new(&mut depth, W, H).unwrap())
            .unwrap();
    let state = RasterState::new().with_cull(CullMode::None).with_depth(DepthState::LESS_EQUAL_WRITE);
    let p = Pipeline::new(shader, VertexColor::<Rgb888>::new()).with_state(state);
    let mut cache = VertexCache::<3, 64>::new();
    let stats =
        p.draw_indexed_cached(&mut fb, mesh.vertices(), mesh.index_list(), Topology::TriangleList, &mut cache).unwrap();
    (common::to_rgba(&color), stats)
}

fn constant(r: f32, g: f32, b: f32) -> impl Fn(&MeshVertex) -> [Fx; 3] {
    move |_| [fx(r), fx(g), fx(b)]
}

#[test]
fn teapot_from_bezier_patches() {
    let n = 8;
    let size = teapot_size(n);
    let (mut v, mut t) = (vec![MeshVertex::default(); size.vertices], vec![[0u16; 3]; size.triangles]);
    let mut out = MeshWriter::new(&mut v, &mut t);
    teapot(n, &mut out).unwrap();
    let mesh = out.finish();
    // z-up data: stand it up (z -> y), centre it, turn it to show the spout.
    let model = rot(0.35, -0.5)
        * Mat4::from_rotation_x(Angle::from_radians_f32(-core::f32::consts::FRAC_PI_2))
        * Mat4::from_translation(Vec3::from_f32(-0.2, 0.0, -1.5));
    let (rgba, stats) = render(&mesh, Lambert::new(model, 9.0, 40, constant(0.9, 0.6, 0.35)));
    assert_eq!(stats.primitives as usize, mesh.triangle_count());
    common::check_golden("geometry_teapot", W, H, &rgba);
}

#[test]
fn stl_model_from_tests_data() {
    let bytes = std::fs::read(concat!(env!("CARGO_MANIFEST_DIR"), "/tests/data/goblet.stl")).unwrap();
    let t = Stl::count(&bytes).unwrap();
    let (mut v, mut tris, mut slots, mut scratch) =
        (vec![MeshVertex::default(); 3 * t], vec![[0u16; 3]; t], vec![0u32; 6 * t], vec![DVec3::ZERO; 3 * t]);
    let memory =
        MeshMemory { vertices: &mut v, triangles: &mut tris, weld_slots: &mut slots, normal_scratch: &mut scratch };
    let (mesh, report) = build_mesh(Stl::new(&bytes).unwrap(), STL_WELD, true, memory).unwrap();
    assert_eq!((report.facets, report.size.vertices), (144, 74));
    let model = rot(0.45, 0.3) * Mat4::from_translation(Vec3::from_f32(0.0, -1.1, 0.0));
    let (rgba, _) = render(&mesh, Lambert::new(model, 5.5, 45, constant(0.55, 0.75, 0.95)));
    common::check_golden("geometry_stl_goblet", W, H, &rgba);
}

/// A 7 x 7 terrain map; rows 1..=4 and columns 1..=4 hold lecture 13's
/// known heights (x = 8..11, y = 3..6 there), the rest is made up.
const HEIGHTS: [[i32; 7]; 7] = [
    [6, 7, 8, 8, 7, 6, 5],
    [8, 11, 10, 9, 9, 8, 6],
    [9, 14, 12, 11, 10, 9, 7],
    [9, 15, 13, 14, 10, 8, 6],
    [8, 12, 10, 11, 9, 7, 5],
    [6, 9, 9, 8, 7, 6, 4],
    [5, 6, 7, 6, 5, 4, 3],
];

#[test]
fn coons_patch_terrain() {
    let points: Vec<Vec3> = (0..49)
        .map(|k| {
            let (i, j) = (k / 7, k % 7);
            Vec3::new(fx_int(i as i32 - 3), fx_int(j as i32 - 3), Fx::from_num(HEIGHTS[i][j]) * fx(0.22) - fx(2.5))
        })
        .collect();
    let grid = PointGrid::new(&points, 7, 7).unwrap();
    let (cells_mu, cells_nu) = grid.cells();
    let per = polygonised_size(8, 8);
    let cells = cells_mu * cells_nu;
    let (mut v, mut t) = (vec![MeshVertex::default(); per.vertices * cells], vec![[0u16; 3]; per.triangles * cells]);
    let mut out = MeshWriter::new(&mut v, &mut t);
    for i in 0..cells_mu {
        for j in 0..cells_nu {
            polygonise(&grid.cell(i, j).unwrap(), 8, 8, &mut out).unwrap();
        }
    }
    let mesh = out.finish();
    // Colour by height: green valleys, brown slopes, snowy tops.
    let by_height = |v: &MeshVertex| {
        let t = ((v.position.z + fx(1.8)) * fx(0.34)).clamp(Fx::ZERO, Fx::ONE);
        let (lo, mid, hi) = ([0.25, 0.55, 0.2], [0.55, 0.42, 0.28], [0.95, 0.95, 0.95]);
        let (a, b, s) = if t < fx(0.5) { (lo, mid, t * fx_int(2)) } else { (mid, hi, (t - fx(0.5)) * fx_int(2)) };
        core::array::from_fn(|k| fx(a[k]) + mul(fx(b[k] - a[k]), s))
    };
    // z up -> y up, then look down on it.
    let model = rot(0.65, 0.9) * Mat4::from_rotation_x(Angle::from_radians_f32(-core::f32::consts::FRAC_PI_2));
    let (rgba, _) = render(&mesh, Lambert::new(model, 9.0, 45, by_height));
    common::check_golden("geometry_coons_terrain", W, H, &rgba);
}

/// A vertex shader for 2D line drawings: position through `mvp`, one colour.
struct Flat {
    mvp: Mat4,
    color: [Fx; 3],
}

impl VertexShader<3> for Flat {
    type Input = Vec3;

    fn shade(&self, p: &Vec3) -> ClipVertex<3> {
        ClipVertex::new(self.mvp.mul_vec4(p.to_point()), self.color)
    }
}

/// The Bezier curve of the notes with its control polygon and the de
/// Casteljau construction at mu = 0.6, every line strip drawn in `style`
/// (aliased: the pipeline's Bresenham lines; otherwise anti-aliased lines
/// through the same pipeline). Returns the image and the curve's pixels.
fn bezier_drawing(style: LineStyle) -> (Vec<Rgb888>, u32) {
    let control = [[1.0, 1.0], [2.0, 4.0], [6.0, 4.5], [7.0, 1.5]].map(|[x, y]| Vec3::from_f32(x, y, 0.0));
    let curve = Bezier::new(&control).unwrap();
    let mut pixels = vec![Rgb888::new(0x20, 0x20, 0x20); (W * H) as usize];
    let mut fb = Framebuffer::color_only(ColorBuffer::new(&mut pixels, W, H).unwrap());
    let mvp = Mat4::try_orthographic_rh_gl(fx(0.0), fx(8.0), fx(0.0), fx(6.0), fx(-1.0), fx(1.0)).unwrap();
    let strip = |points: &[Vec3], rgb: [f32; 3], fb: &mut Framebuffer<'_, Rgb888, u16>| {
        let p = Pipeline::new(Flat { mvp, color: rgb.map(fx) }, VertexColor::<Rgb888>::new());
        match style {
            LineStyle::Aliased => p.draw_lines(fb, points, LineTopology::LineStrip).unwrap().fragments,
            _ => aa_line::draw_lines(&p, fb, points, LineTopology::LineStrip, style).unwrap().fragments,
        }
    };
    let mark = |p: Vec3| {
        let d = fx(0.08);
        [
            p - Vec3::new(d, Fx::ZERO, Fx::ZERO),
            p + Vec3::new(d, Fx::ZERO, Fx::ZERO),
            p,
            p - Vec3::new(Fx::ZERO, d, Fx::ZERO),
            p + Vec3::new(Fx::ZERO, d, Fx::ZERO),
        ]
    };
    // The control polygon and its points (grey).
    strip(&control, [0.55, 0.55, 0.55], &mut fb);
    for c in control {
        strip(&mark(c), [0.8, 0.8, 0.8], &mut fb);
    }
    // The construction at mu = 0.6: level 1 (blue), level 2 (green).
    let mu = fx(0.6);
    let mut levels: Vec<Vec<Vec3>> = Vec::new();
    curve.construction(mu, |_, pts| levels.push(pts.to_vec()));
    strip(&levels[1], [0.3, 0.55, 1.0], &mut fb);
    strip(&levels[2], [0.3, 0.9, 0.4], &mut fb);
    for p in levels[1].iter().chain(&levels[2]) {
        strip(&mark(*p), [0.8, 0.8, 0.8], &mut fb);
    }
    // The curve (yellow), sampled into a line strip, and P(0.6) (red).
    let mut pts = [Vec3::ZERO; 65];
    let n = sample(&curve, 64, &mut pts).unwrap();
    let curve_fragments = strip(&pts[..n], [1.0, 0.85, 0.2], &mut fb);
    assert_eq!(levels[3][0], curve.bernstein(mu));
    strip(&mark(levels[3][0]), [1.0, 0.25, 0.2], &mut fb);
    (pixels, curve_fragments)
}

#[test]
fn bezier_curve_with_de_casteljau_construction() {
    let (pixels, curve_fragments) = bezier_drawing(LineStyle::Aliased);
    assert!(curve_fragments > 150, "{curve_fragments}");
    common::check_golden("geometry_bezier_construction", W, H, &common::to_rgba(&pixels));
}

/// The same drawing with anti-aliased (Wu) line strips: the curve covers
/// more pixels, most of them partly.
#[test]
fn bezier_curve_drawn_anti_aliased() {
    let (aliased, aliased_fragments) = bezier_drawing(LineStyle::Aliased);
    let (pixels, curve_fragments) = bezier_drawing(LineStyle::Smooth);
    assert!(curve_fragments > aliased_fragments + aliased_fragments / 2, "{curve_fragments} vs {aliased_fragments}");
    assert_ne!(pixels, aliased);
    common::check_golden("geometry_bezier_smooth", W, H, &common::to_rgba(&pixels));
}
