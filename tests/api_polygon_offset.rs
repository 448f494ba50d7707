//! Polygon offset: the depth bias `m * factor + r * units` moves depth by
//! exactly the documented amount (for triangles, lines and points, `u32`
//! and `u16` buffers), and a wireframe over a solid model stops fighting
//! with it (golden `api_polygon_offset`: left without, right with).

mod api_support;
mod common;

use api_support::torus_mesh;
use fixel::color::RgbFx;
use fixel::lighting::{Light, Lights, Material, Specular};
use fixel::prelude::*;
use fixel::raster::{draw_line, draw_point, draw_triangle};
use fixel::shaders::{LitObject, Shading};
use fixel::target::PolygonOffset;

const Z0: u32 = 1 << 30;

/// A triangle whose depth rises by 1000 per pixel in x and 300 per pixel
/// in y (raw units of 2^-32), drawn into a `u32` depth buffer.
fn plane_depths(offset: PolygonOffset) -> Vec<u32> {
    let px = |x: i32, y: i32, z: u32| WindowVertex::<0>::new(x * 256, y * 256, Depth(z), []);
    let tri = [px(2, 2, Z0), px(2, 26, Z0 + 24 * 300), px(34, 2, Z0 + 32 * 1000)];
    let mut color = vec![0u8; 40 * 30];
    let mut depth = vec![u32::MAX; 40 * 30];
    let mut fb =
        Framebuffer::new(ColorBuffer::new(&mut color, 40, 30).unwrap(), DepthBuffer::new(&mut depth, 40, 30).unwrap())
            .unwrap();
    let state = RasterState::new().with_polygon_offset(offset);
    assert!(draw_triangle(&mut fb, tri, &SolidColor(1u8), &state) > 300);
    depth
}

#[test]
fn offset_moves_depth_by_the_documented_amount() {
    let base = plane_depths(PolygonOffset::NONE);
    // m = max(1000, 300) per pixel; r = 2^16.
    for (factor, units, expect) in
        [(1.0, 0.0, 1000i64), (2.0, 3.0, 2000 + 3 * 65536), (-1.5, -1.0, -1500 - 65536), (0.0, 0.25, 16384)]
    {
        let moved = plane_depths(PolygonOffset::new(fx(factor), fx(units)));
        let mut covered = 0;
        for (a, b) in base.iter().zip(&moved) {
            assert_eq!(*a == u32::MAX, *b == u32::MAX, "coverage changed");
            if *a != u32::MAX {
                assert_eq!(*b as i64 - *a as i64, expect, "factor {factor} units {units}");
                covered += 1;
            }
        }
        assert!(covered > 300);
    }

    // A line over 8 pixel steps rising by 4000: m = 500.
    let line = |offset: PolygonOffset| {
        let mut color = vec![0u8; 16];
        let mut depth = vec![u32::MAX; 16];
        let mut fb = Framebuffer::new(
            ColorBuffer::new(&mut color, 16, 1).unwrap(),
            DepthBuffer::new(&mut depth, 16, 1).unwrap(),
        )
        .unwrap();
        let (a, b) = (
            WindowVertex::<0>::new(128, 128, Depth(Z0), []),
            WindowVertex::new(8 * 256 + 128, 128, Depth(Z0 + 4000), []),
        );
        draw_line(&mut fb, &a, &b, &SolidColor(1u8), &RasterState::new().with_polygon_offset(offset));
        depth
    };
    let (plain, moved) = (line(PolygonOffset::NONE), line(PolygonOffset::new(fx(1.0), fx(1.0))));
    assert_eq!(
        plain[..9].iter().map(|z| z - Z0).collect::<Vec<_>>(),
        [0, 500, 1000, 1500, 2000, 2500, 3000, 3500, 4000]
    );
    assert!(plain.iter().zip(&moved).take(9).all(|(a, b)| b - a == 500 + 65536));

    // A point: units only, here one step of a u16 buffer exactly.
    let point = |offset: PolygonOffset| {
        let mut color = vec![0u8; 9];
        let mut depth = vec![u16::MAX; 9];
        let mut fb =
            Framebuffer::new(ColorBuffer::new(&mut color, 3, 3).unwrap(), DepthBuffer::new(&mut depth, 3, 3).unwrap())
                .unwrap();
        let v = WindowVertex::<0>::new(384, 384, Depth(Z0 + 12345), []);
        assert_eq!(draw_point(&mut fb, &v, 3, &SolidColor(1u8), &RasterState::new().with_polygon_offset(offset)), 9);
        depth
    };
    assert_eq!(point(PolygonOffset::NONE), [(Z0 >> 16) as u16; 9]);
    assert_eq!(point(PolygonOffset::new(fx(100.0), fx(1.0))), [(Z0 >> 16) as u16 + 1; 9]);
}

const W: u32 = 240;
const H: u32 = 120;
const WIRE: Rgb888 = Rgb888::new(255, 250, 210);

struct Transform {
    mvp: Mat4,
}

impl VertexShader<0> for Transform {
    type Input = fixel::geometry::MeshVertex;
    fn shade(&self, v: &fixel::geometry::MeshVertex) -> ClipVertex<0> {
        ClipVertex::new(self.mvp.transform_point(v.position), [])
    }
}

/// Two copies of a lit torus with their wireframes drawn on top with
/// `LEQUAL`: the left without polygon offset, the right with the solid
/// pushed back by `factor 1, units 1`. Returns the frame and the wire
/// pixels visible in each half.
fn wireframes() -> (Vec<Rgb888>, [usize; 2]) {
    let torus = torus_mesh(0.42, 20, 10);
    let edges = torus.edges();
    let mut color = vec![Rgb888::new(20, 24, 32); (W * H) as usize];
    let mut depth = vec![u16::MAX; (W * H) as usize];
    let mut fb =
        Framebuffer::new(ColorBuffer::new(&mut color, W, H).unwrap(), DepthBuffer::new(&mut depth, W, H).unwrap())
            .unwrap();
    let lights = Lights::<1>::from_slice(
        Specular::BlinnPhong,
        &[Light::directional(Vec3::from_f32(-0.5, -1.0, -0.8), RgbFx::WHITE)],
    )
    .unwrap();
    let proj =
        Mat4::try_perspective_rh_gl(Angle::from_degrees(fx(40.0)), aspect_ratio(W / 2, H), fx(1.0), fx(20.0)).unwrap();
    let view = Mat4::try_look_at_rh(Vec3::from_f32(0.0, 2.6, 3.4), Vec3::ZERO, Vec3::Y).unwrap();
    let model = Mat4::from_rotation_x(fx(0.35)) * Mat4::from_rotation_y(fx(0.3));
    let depth_test = DepthState::LESS_EQUAL_WRITE;
    for (half, offset) in [PolygonOffset::NONE, PolygonOffset::new(fx(1.0), fx(1.0))].into_iter().enumerate() {
        let viewport = PixelRect::new(half as i32 * 120, 0, half as i32 * 120 + 120, H as i32).unwrap();
        let solid = RasterState::new().with_cull(CullMode::Back).with_depth(depth_test).with_polygon_offset(offset);
        let lit =
            LitObject::try_new(model, view, proj, &lights, Material::plastic(RgbFx::from_f32(0.25, 0.45, 0.85), 20))
                .unwrap();
        lit.draw(&mut fb, Shading::Gouraud, (&torus.vertices, torus.indices()), solid, Some(viewport)).unwrap();
        let wire = Pipeline::new(Transform { mvp: proj * view * model }, SolidColor(WIRE))
            .with_state(RasterState::new().with_depth(depth_test).with_scissor(Some(viewport)))
            .with_viewport(viewport);
        wire.draw_lines_indexed(&mut fb, &torus.vertices, &edges, LineTopology::Lines).unwrap();
    }
    let mut seen = [0usize; 2];
    for (k, c) in color.iter().enumerate() {
        if *c == WIRE {
            seen[(k as u32 % W / 120) as usize] += 1;
        }
    }
    (color, seen)
}

#[test]
fn a_wireframe_over_a_solid_model_with_polygon_offset() {
    let (frame, [fighting, clean]) = wireframes();
    // Without the offset the surface wins a good part of the wire's own
    // pixels; with it every front-facing edge shows whole.
    assert!(clean > fighting + fighting / 4, "{fighting} vs {clean}");
    common::check_golden("api_polygon_offset", W, H, &common::to_rgba(&frame));
}

#[test]
fn bands_draw_offsets_and_masks_as_the_full_frame_does() {
    use fixel::band::{BandMode, BandRenderer, DisplayList, DrawSink, ListedTriangle};
    use fixel::color::ColorMask;
    let (w, h) = (48u32, 36u32);
    // A tilted quad, then the same quad again with a negative offset and
    // only the green channel written: it wins every pixel by the offset.
    let quad = [(-0.9, -0.8, 0.2), (0.8, -0.9, -0.3), (-0.7, 0.9, 0.4), (0.9, 0.7, -0.1)]
        .map(|(x, y, z)| ClipVertex::from_vec4(Vec4::from_f32(x, y, z, 1.0), []));
    let first = Pipeline::new(PassThrough, SolidColor(Rgb565::new(20, 10, 5)))
        .with_state(RasterState::new().with_depth(DepthState::LESS_WRITE));
    let decal = Pipeline::new(PassThrough, SolidColor(Rgb565::new(31, 63, 31))).with_state(
        RasterState::new()
            .with_depth(DepthState::LESS_WRITE)
            .with_polygon_offset(PolygonOffset::new(fx(-1.0), fx(-1.0)))
            .with_color_mask(ColorMask::new(false, true, false, true)),
    );
    type Flat = Pipeline<PassThrough, SolidColor<Rgb565>>;
    let scene = |sink: &mut dyn FnMut(&Flat) -> Result<(), Error>| {
        sink(&first)?;
        sink(&decal)
    };
    let mut full = vec![Rgb565::BLACK; (w * h) as usize];
    let mut depth = vec![u16::MAX; (w * h) as usize];
    {
        let mut fb =
            Framebuffer::new(ColorBuffer::new(&mut full, w, h).unwrap(), DepthBuffer::new(&mut depth, w, h).unwrap())
                .unwrap();
        scene(&mut |p| p.draw(&mut fb, &quad, Topology::TriangleStrip).map(|_| ())).unwrap();
    }
    let covered = full.iter().filter(|&&c| c == Rgb565::new(20, 63, 5)).count();
    assert!(covered > 600, "{covered}");
    assert!(full.iter().all(|&c| c == Rgb565::BLACK || c == Rgb565::new(20, 63, 5)));
    let frame = PixelRect::new(0, 0, w as i32, h as i32).unwrap();
    let mut storage = vec![ListedTriangle::<0>::EMPTY; 8];
    let mut list = DisplayList::<SolidColor<Rgb565>, 0>::new(&mut storage, frame);
    let (mut color, mut band_depth) = (vec![Rgb565::BLACK; (w * 5) as usize], vec![0u16; (w * 5) as usize]);
    let mut banded = Vec::new();
    BandRenderer::new(5, BandMode::Listed)
        .render(
            &mut list,
            &mut color,
            &mut band_depth,
            Rgb565::BLACK,
            |f| scene(&mut |p| f.draw(p, &quad, Topology::TriangleStrip).map(|_| ())),
            |band| {
                banded.extend_from_slice(band.color.as_slice());
                Ok::<(), Error>(())
            },
        )
        .unwrap();
    assert!(banded == full);
}
