//! The demonstration scenes of the core pipeline, each rendered into a
//! caller's framebuffer: used by the showcase example, the golden-image
//! tests and the firmware alike.

use super::lambert::{ColoredVertex, LambertShader};
use super::shapes::{CUBE_CORNERS, CUBE_EDGES, CUBE_INDICES, CUBE_VERTICES, TETRAHEDRON_FACES, TETRAHEDRON_VERTICES};
use crate::canvas::WorldCanvas;
use crate::color::{Merge, Rgb888};
use crate::math::{aspect_ratio, fx, fx_int, Angle, Fx, Mat4, Vec2, Vec3, Window};
use crate::pipeline::{DrawStats, Pipeline};
use crate::primitive::{LineTopology, Topology};
use crate::raster::RasterState;
use crate::setup::CullMode;
use crate::shaders::{SolidColor, VertexColor};
use crate::target::{ColorBuffer, DepthFormat, DepthState, Framebuffer, PixelRect};
use crate::vertex::{ClipVertex, PassThrough};
use crate::Error;

/// The clear colour of the scenes, `(0x20, 0x20, 0x20)` as in the benchmarks.
pub const BACKGROUND: Rgb888 = Rgb888::new(0x20, 0x20, 0x20);

fn perspective(rect: &PixelRect, fovy_deg: i32) -> Result<Mat4, Error> {
    Mat4::try_perspective_rh_gl(
        Angle::from_degrees(fx_int(fovy_deg)),
        aspect_ratio(rect.width(), rect.height()),
        fx(0.1),
        fx(100.0),
    )
}

fn look_at(eye: [f32; 3], target: [f32; 3]) -> Result<Mat4, Error> {
    Mat4::try_look_at_rh(
        Vec3::from_f32(eye[0], eye[1], eye[2]),
        Vec3::from_f32(target[0], target[1], target[2]),
        Vec3::Y,
    )
    .ok_or(Error::InvalidProjection)
}

/// One Gouraud-shaded triangle with red, green and blue corners.
pub fn gouraud_triangle<C, D>(fb: &mut Framebuffer<'_, C, D>) -> Result<DrawStats, Error>
where
    C: Copy + Merge<Rgb888>,
    D: DepthFormat,
{
    let v = |x: f32, y: f32, c: [f32; 3]| ClipVertex::from_vec4(crate::math::Vec4::from_f32(x, y, 0.0, 1.0), c.map(fx));
    let tri = [v(-0.8, -0.75, [1.0, 0.0, 0.0]), v(0.85, -0.55, [0.0, 1.0, 0.0]), v(-0.1, 0.85, [0.0, 0.0, 1.0])];
    Pipeline::new(PassThrough, VertexColor::<Rgb888>::new()).draw(fb, &tri, Topology::TriangleList)
}

/// Lecture 1's world-window example, two panels side by side. Left: the
/// world `0..100 x 0..64` with the window `SetWindow(30, 10, 70, 50)` drawn as
/// a frame, the whole lines `DrawLine(40, 3, 90, 30)` and
/// `DrawLine(50, 60, 60, 40)` faint and their visible parts bright. Right:
/// what the window shows — the lines clipped to it and normalised onto the
/// panel.
pub fn set_window<C: Copy>(
    buf: &mut ColorBuffer<'_, C>,
    background: C,
    frame: C,
    line: C,
    faint: C,
) -> Result<(), Error> {
    buf.clear(background);
    let r = buf.rect();
    let half = r.width() as i32 / 2;
    let p = |x: i32, y: i32| Vec2::new(fx_int(x), fx_int(y));
    let lines = [(p(40, 3), p(90, 30)), (p(50, 60), p(60, 40))];
    let window = Window::new(fx_int(30), fx_int(10), fx_int(70), fx_int(50));
    let corners = [p(30, 10), p(70, 10), p(70, 50), p(30, 50)];
    let left = PixelRect::new(r.x0() + 4, r.y0() + 4, r.x0() + half - 4, r.y1() - 4)?;
    let right = PixelRect::new(r.x0() + half + 4, r.y0() + 4, r.x1() - 4, r.y1() - 4)?;
    {
        let mut world =
            WorldCanvas::with_viewport(buf, Window::new(fx_int(0), fx_int(0), fx_int(100), fx_int(64)), left)?;
        for (a, b) in lines {
            world.draw_line(a, b, faint);
        }
        for k in 0..4 {
            world.draw_line(corners[k], corners[(k + 1) % 4], frame);
        }
        for (a, b) in lines {
            if let Some((a, b)) = crate::canvas::clip_line(&window, a, b) {
                world.draw_line(a, b, line);
            }
        }
    }
    let mut view = WorldCanvas::with_viewport(buf, window, right)?;
    for k in 0..4 {
        view.draw_line(corners[k], corners[(k + 1) % 4], frame);
    }
    for (a, b) in lines {
        view.draw_line(a, b, line);
    }
    Ok(())
}

fn lit_pipeline(mvp: Mat4, model: Mat4, state: RasterState) -> Pipeline<LambertShader, VertexColor<Rgb888>> {
    Pipeline::new(LambertShader::new(mvp, model), VertexColor::<Rgb888>::new()).with_state(state)
}

/// Lecture 1's tetrahedron (its vertex and face tables), lit, with its
/// edges drawn over it.
pub fn tetrahedron<C, D>(fb: &mut Framebuffer<'_, C, D>) -> Result<DrawStats, Error>
where
    C: Copy + Merge<Rgb888>,
    D: DepthFormat,
{
    let rect = fb.color.rect();
    let model = Mat4::from_translation(Vec3::from_f32(-0.3, -0.3, -0.3));
    let view = look_at([-0.7, -0.7, 2.3], [-0.05, -0.05, -0.05])?;
    let mvp = perspective(&rect, 32)? * view * model;
    let colors = [[0.95, 0.55, 0.25], [0.35, 0.75, 0.95], [0.55, 0.9, 0.4], [0.95, 0.85, 0.35]];
    // Flat faces: each face gets its own three vertices and its normal.
    let mut verts = [ColoredVertex::default(); 12];
    for (f, face) in TETRAHEDRON_FACES.iter().enumerate() {
        let [a, b, c] = face.map(|k| TETRAHEDRON_VERTICES[k as usize]);
        let n = (b - a).cross(c - a).normalize_or_zero();
        for (k, p) in [a, b, c].into_iter().enumerate() {
            verts[f * 3 + k] = ColoredVertex { position: p, normal: n, color: colors[f].map(fx) };
        }
    }
    let state = RasterState::new().with_cull(CullMode::Back);
    let mut stats = lit_pipeline(mvp, model, state).draw(fb, &verts, Topology::TriangleList)?;
    let edges: [u16; 12] = [0, 1, 0, 2, 0, 3, 1, 2, 1, 3, 2, 3];
    let corners = TETRAHEDRON_VERTICES.map(|p| ClipVertex::<0>::new(mvp.transform_point(p), []));
    let wire = Pipeline::new(PassThrough, SolidColor(Rgb888::new(0xF8, 0xF8, 0xF8)))
        .with_state(RasterState::new().with_depth(DepthState::new(crate::target::DepthFunc::LessEqual, false)));
    stats.accumulate(&wire.draw_lines_indexed(fb, &corners, &edges, LineTopology::Lines)?);
    Ok(stats)
}

/// The three views of a cube from lecture 1 — face-on, vertex-on and a
/// general view — in columns, drawn in rows as an orthographic wireframe, a
/// perspective wireframe and a lit perspective solid; each in its own
/// viewport (with a matching scissor) of the framebuffer.
pub fn cube_views<C, D>(fb: &mut Framebuffer<'_, C, D>) -> Result<DrawStats, Error>
where
    C: Copy + Merge<Rgb888>,
    D: DepthFormat,
{
    let r = fb.color.rect();
    let (tw, th) = (r.width() / 3, r.height() / 3);
    let views = [
        Mat4::IDENTITY,
        // Vertex-on: rotate so the diagonal (1, 1, 1) points at the viewer.
        Mat4::from_rotation_x(Angle::from_radians_wide(crate::math::Fx64::lit("0.6154797087")))
            * Mat4::from_rotation_y(Angle::from_degrees(fx_int(-45))),
        Mat4::from_rotation_x(fx(0.35)) * Mat4::from_rotation_y(fx(0.6)),
    ];
    let mut stats = DrawStats::default();
    for (col, model) in views.iter().enumerate() {
        for row in 0..3u32 {
            let tile =
                PixelRect::from_origin_size(r.x0() + (col as u32 * tw) as i32, r.y0() + (row * th) as i32, tw, th)?;
            let scale = Mat4::from_scale(Vec3::from_f32(0.55, 0.55, 0.55));
            let proj = if row == 0 {
                let a = crate::math::Fx64::from(aspect_ratio(tw, th));
                let h = fx(1.0);
                let w = Fx::from_bits(((a.to_bits() as i128 * h.to_bits() as i128) >> 32) as i32);
                Mat4::try_orthographic_rh_gl(-w, w, -h, h, fx(0.1), fx(100.0))?
            } else {
                perspective(&tile, 40)?
            };
            let view = Mat4::from_translation(Vec3::from_f32(0.0, 0.0, -3.0));
            let m = *model * scale;
            let mvp = proj * view * m;
            let state = RasterState::new().with_scissor(Some(tile)).with_cull(CullMode::Back);
            if row < 2 {
                let corners = CUBE_CORNERS.map(|p| ClipVertex::<0>::new(mvp.transform_point(p), []));
                let wire = Pipeline::new(PassThrough, SolidColor(Rgb888::new(0xF0, 0xF0, 0xF0)))
                    .with_state(state.with_depth(DepthState::DISABLED))
                    .with_viewport(tile);
                stats.accumulate(&wire.draw_lines_indexed(
                    fb,
                    &corners,
                    CUBE_EDGES.as_flattened(),
                    LineTopology::Lines,
                )?);
            } else {
                let solid = lit_pipeline(mvp, m, state).with_viewport(tile);
                stats.accumulate(&solid.draw_indexed(fb, &CUBE_VERTICES, &CUBE_INDICES, Topology::TriangleList)?);
            }
        }
    }
    Ok(stats)
}

/// The benchmark sphere (see [`sphere`](super::sphere)): Gouraud-lit, back
/// faces culled, `LEQUAL` depth.
pub fn sphere<C, D>(fb: &mut Framebuffer<'_, C, D>) -> Result<DrawStats, Error>
where
    C: Copy + Merge<Rgb888>,
    D: DepthFormat,
{
    let r = fb.color.rect();
    let state = RasterState::new().with_cull(CullMode::Back).with_depth(DepthState::LESS_EQUAL_WRITE);
    let p = Pipeline::new(super::sphere::LitSphere::new(r.width(), r.height()), VertexColor::<Rgb888>::new())
        .with_state(state);
    let mut cache = crate::pipeline::VertexCache::<6, 64>::new();
    p.draw_indexed_cached(fb, &super::sphere::VERTICES, super::sphere::index_list(), Topology::TriangleList, &mut cache)
}

/// Three triangles that overlap cyclically and a fourth that pierces them:
/// no back-to-front order exists (the painter's algorithm fails), the
/// z-buffer resolves every pixel.
pub fn interpenetrating<C, D>(fb: &mut Framebuffer<'_, C, D>) -> Result<DrawStats, Error>
where
    C: Copy + Merge<Rgb888>,
    D: DepthFormat,
{
    let r = fb.color.rect();
    let mvp = perspective(&r, 50)? * Mat4::from_translation(Vec3::from_f32(0.0, 0.0, -3.2));
    let c = |r: f32, g: f32, b: f32| [fx(r), fx(g), fx(b)];
    let n = Vec3::Z;
    let v = |x: f32, y: f32, z: f32, color| ColoredVertex { position: Vec3::from_f32(x, y, z), normal: n, color };
    let (red, green, blue, gold) = (c(0.9, 0.25, 0.2), c(0.3, 0.85, 0.35), c(0.25, 0.45, 0.95), c(0.95, 0.8, 0.3));
    // Three sticks, each lying over the next at one end and under it at the
    // other (tilted in depth), and a triangle piercing all three.
    let stick = |a: (f32, f32), b: (f32, f32), color| {
        let (a, b) = (Vec3::from_f32(a.0, a.1, 0.35), Vec3::from_f32(b.0, b.1, -0.35));
        let d = Vec3::new(b.x - a.x, b.y - a.y, Fx::ZERO).normalize_or_zero() * fx(0.13);
        let n = Vec3::new(-d.y, d.x, Fx::ZERO);
        let p = |q: Vec3| ColoredVertex { position: q, normal: Vec3::Z, color };
        [p(a + n), p(a - n), p(b - n), p(a + n), p(b - n), p(b + n)]
    };
    let s1 = stick((-1.1, -0.45), (1.1, -0.45), red);
    let s2 = stick((0.75, -0.95), (-0.35, 1.05), green);
    let s3 = stick((0.35, 1.05), (-0.75, -0.95), blue);
    let pierce = [v(-0.9, -0.25, -0.6, gold), v(0.9, 0.05, -0.6, gold), v(0.05, 0.7, 0.7, gold)];
    let mut tris = [v(0.0, 0.0, 0.0, gold); 21];
    tris[..6].copy_from_slice(&s1);
    tris[6..12].copy_from_slice(&s2);
    tris[12..18].copy_from_slice(&s3);
    tris[18..].copy_from_slice(&pierce);
    let model = Mat4::IDENTITY;
    lit_pipeline(mvp, model, RasterState::new()).draw(fb, &tris, Topology::TriangleList)
}

/// The camera inside a box: every wall crosses the near plane or lies
/// partly behind the viewer, so each is clipped in homogeneous space before
/// the divide.
pub fn inside_box<C, D>(fb: &mut Framebuffer<'_, C, D>) -> Result<DrawStats, Error>
where
    C: Copy + Merge<Rgb888>,
    D: DepthFormat,
{
    let r = fb.color.rect();
    let view = look_at([0.3, -0.2, 0.4], [-1.0, 0.6, -1.0])?;
    let model = Mat4::from_scale(Vec3::from_f32(2.0, 1.5, 2.0));
    let mvp = perspective(&r, 75)? * view * model;
    // The cube's faces seen from inside: reverse the winding, flip normals.
    let mut verts = CUBE_VERTICES;
    for v in &mut verts {
        v.normal = -v.normal;
    }
    let mut idx = CUBE_INDICES;
    for t in idx.chunks_mut(3) {
        t.swap(1, 2);
    }
    let state = RasterState::new().with_cull(CullMode::Back);
    lit_pipeline(mvp, model, state).draw_indexed(fb, &verts, &idx, Topology::TriangleList)
}
