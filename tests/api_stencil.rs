//! The stencil buffer through the whole pipeline: every operation on the
//! boundary values 0, 1, 254, 255 for each of the three ways a fragment
//! can go; the stencil span loop gives exactly the pixels of the ordinary
//! one; colour write masks; and a planar mirror (golden
//! `api_stencil_mirror`).

mod api_support;
mod common;

use api_support::{sphere_mesh, teapot_mesh, OwnedMesh};
use fixel::color::{BlendMode, ColorMask, RgbFx};
use fixel::geometry::primitives::cube;
use fixel::lighting::{Light, Lights, Material, Specular};
use fixel::prelude::*;
use fixel::shaders::{LitObject, Shading};
use fixel::target::{StencilBuffer, StencilFace, StencilFunc, StencilOp, StencilTest};

/// A full-screen quad at NDC depth 0 (window depth 1/2).
fn quad() -> [ClipVertex<0>; 4] {
    [(-1.0, -1.0), (1.0, -1.0), (-1.0, 1.0), (1.0, 1.0)]
        .map(|(x, y)| ClipVertex::from_vec4(Vec4::from_f32(x, y, 0.0, 1.0), []))
}

/// Stencil values `[0, 1, 254, 255]` after one full-screen quad through
/// `face`, with the depth buffer holding `stored_depth`.
fn after(face: StencilFace, stored_depth: u16) -> ([u8; 4], [Rgb888; 4]) {
    let mut color = [Rgb888::BLACK; 4];
    let mut depth = [stored_depth; 4];
    let mut stencil = [0u8, 1, 254, 255];
    let mut fb =
        Framebuffer::new(ColorBuffer::new(&mut color, 4, 1).unwrap(), DepthBuffer::new(&mut depth, 4, 1).unwrap())
            .unwrap()
            .with_stencil(StencilBuffer::new(&mut stencil, 4, 1).unwrap())
            .unwrap();
    let state = RasterState::new().with_stencil(Some(StencilTest::both(face)));
    let p = Pipeline::new(PassThrough, SolidColor(Rgb888::WHITE)).with_state(state);
    p.draw(&mut fb, &quad(), Topology::TriangleStrip).unwrap();
    (stencil, color)
}

#[test]
fn every_op_on_boundary_values_for_each_way() {
    use StencilOp::*;
    // With reference 7: the expected values for stored 0, 1, 254, 255.
    let table = [
        (Keep, [0, 1, 254, 255]),
        (Zero, [0, 0, 0, 0]),
        (Replace, [7, 7, 7, 7]),
        (IncrementClamp, [1, 2, 255, 255]),
        (DecrementClamp, [0, 0, 253, 254]),
        (IncrementWrap, [1, 2, 255, 0]),
        (DecrementWrap, [255, 0, 253, 254]),
        (Invert, [255, 254, 1, 0]),
    ];
    let (near, far) = (0u16, u16::MAX);
    for (op, expect) in table {
        // Stencil fails: the fail op, nothing drawn.
        let face = StencilFace::new(StencilFunc::Never, 7).with_ops(op, Keep, Keep);
        assert_eq!(after(face, far), (expect, [Rgb888::BLACK; 4]), "fail {op:?}");
        // Stencil passes, depth fails (the buffer holds the near plane).
        let face = StencilFace::new(StencilFunc::Always, 7).with_ops(Keep, op, Keep);
        assert_eq!(after(face, near), (expect, [Rgb888::BLACK; 4]), "depth fail {op:?}");
        // Both pass: the pass op, and the quad is drawn.
        let face = StencilFace::new(StencilFunc::Always, 7).with_ops(Keep, Keep, op);
        assert_eq!(after(face, far), (expect, [Rgb888::WHITE; 4]), "pass {op:?}");
    }
    // Wrapping inside a write mask: only the low nibble counts.
    let face = StencilFace::new(StencilFunc::Always, 0).with_ops(Keep, Keep, IncrementWrap).with_write_mask(0x0f);
    assert_eq!(after(face, far).0, [0x01, 0x02, 0xff, 0xf0]);
    // The test compares masked values: (7 & 0xfe) <= (s & 0xfe) for 254, 255.
    let face = StencilFace::new(StencilFunc::LessEqual, 7).with_read_mask(0xfe).with_ops(Zero, Keep, Replace);
    assert_eq!(after(face, far), ([0, 0, 7, 7], [Rgb888::BLACK, Rgb888::BLACK, Rgb888::WHITE, Rgb888::WHITE]));
}

fn lights(down: bool) -> Lights<2> {
    let y = if down { -1.0 } else { 1.0 };
    Lights::from_slice(
        Specular::BlinnPhong,
        &[
            Light::directional(Vec3::from_f32(-0.6, 2.0 * y, -1.0), RgbFx::from_f32(0.9, 0.9, 0.85)),
            Light::directional(Vec3::from_f32(1.0, 0.5 * y, 0.3), RgbFx::from_f32(0.25, 0.25, 0.35)),
        ],
    )
    .unwrap()
}

fn camera(w: u32, h: u32) -> (Mat4, Mat4) {
    let view = Mat4::try_look_at_rh(Vec3::from_f32(0.0, 2.6, 6.5), Vec3::from_f32(0.0, 0.3, 0.0), Vec3::Y).unwrap();
    let proj =
        Mat4::try_perspective_rh_gl(Angle::from_degrees(fx(40.0)), aspect_ratio(w, h), fx(0.5), fx(40.0)).unwrap();
    (view, proj)
}

#[test]
fn the_stencil_loop_draws_the_pixels_of_the_ordinary_loop() {
    let (w, h) = (96u32, 72u32);
    let sphere = sphere_mesh(16, 12);
    let (view, proj) = camera(w, h);
    let lights = lights(true);
    let model = Mat4::from_translation(Vec3::from_f32(0.0, 0.5, 0.0)) * Mat4::from_rotation_y(fx(0.4));
    let object =
        LitObject::try_new(model, view, proj, &lights, Material::plastic(RgbFx::from_f32(0.2, 0.5, 0.9), 24)).unwrap();
    let keep_all = StencilTest::both(StencilFace::new(StencilFunc::Always, 0));
    for shading in [Shading::Flat, Shading::Gouraud, Shading::Phong] {
        let render = |stencil: Option<StencilTest>| {
            let mut color = vec![Rgb888::BLACK; (w * h) as usize];
            let mut depth = vec![u32::MAX; (w * h) as usize];
            let mut st = vec![3u8; (w * h) as usize];
            let mut fb = Framebuffer::new(
                ColorBuffer::new(&mut color, w, h).unwrap(),
                DepthBuffer::new(&mut depth, w, h).unwrap(),
            )
            .unwrap()
            .with_stencil(StencilBuffer::new(&mut st, w, h).unwrap())
            .unwrap();
            let state = RasterState::new().with_cull(CullMode::Back).with_stencil(stencil);
            let stats = object.draw(&mut fb, shading, (&sphere.vertices, sphere.indices()), state, None).unwrap();
            (color, depth, st, stats.fragments)
        };
        let (plain, with_stencil) = (render(None), render(Some(keep_all)));
        assert!(plain.3 > 300, "{}", plain.3);
        assert!(plain == with_stencil, "{shading:?}");
    }
    // Screen-linear varyings too, and a mask with every channel on a
    // colour type without alpha.
    let tri = [(-0.9, -0.8, [1.0, 0.0, 0.0]), (0.8, -0.3, [0.0, 1.0, 0.0]), (-0.2, 0.9, [0.0, 0.0, 1.0])]
        .map(|(x, y, c)| ClipVertex::from_vec4(Vec4::from_f32(x, y, 0.3, 1.0), c.map(fx)));
    let render = |state: RasterState| {
        let mut color = vec![Rgb565::BLACK; 32 * 32];
        let mut st = vec![0u8; 32 * 32];
        let mut fb = Framebuffer::color_only(ColorBuffer::new(&mut color, 32, 32).unwrap())
            .with_stencil(StencilBuffer::new(&mut st, 32, 32).unwrap())
            .unwrap();
        Pipeline::new(PassThrough, VertexColor::<Rgb565>::new())
            .with_state(state)
            .draw(&mut fb, &tri, Topology::TriangleList)
            .unwrap();
        color
    };
    let linear = RasterState::new().with_interpolation(Interpolation::Linear);
    assert_eq!(render(linear), render(linear.with_stencil(Some(keep_all))));
    assert_eq!(render(linear), render(linear.with_color_mask(ColorMask::new(true, true, true, false))));
}

#[test]
fn colour_masks_keep_the_disabled_channels() {
    let mut color = [Rgba8888::new(10, 20, 30, 40); 4];
    let mut fb = Framebuffer::color_only(ColorBuffer::new(&mut color, 2, 2).unwrap());
    let state = RasterState::new().with_color_mask(ColorMask::new(false, true, false, true));
    let p = Pipeline::new(PassThrough, SolidColor(Rgba8888::new(200, 210, 220, 230))).with_state(state);
    assert_eq!(p.draw(&mut fb, &quad(), Topology::TriangleStrip).unwrap().fragments, 4);
    assert_eq!(color, [Rgba8888::new(10, 210, 30, 230); 4]);
    // Lines go through the same stage.
    let mut color = [Rgb888::new(1, 2, 3); 4];
    let mut fb = Framebuffer::color_only(ColorBuffer::new(&mut color, 4, 1).unwrap());
    let line = [(-1.0, 0.0), (1.0, 0.0)].map(|(x, y)| ClipVertex::<0>::from_vec4(Vec4::from_f32(x, y, 0.0, 1.0), []));
    let p = Pipeline::new(PassThrough, SolidColor(Rgb888::new(100, 100, 100)))
        .with_state(RasterState::new().with_color_mask(ColorMask::new(true, false, false, false)));
    p.draw_lines(&mut fb, &line, LineTopology::Lines).unwrap();
    assert_eq!(color, [Rgb888::new(100, 2, 3); 4]);
}

const W: u32 = 240;
const H: u32 = 180;

/// World position `(x, z)` as varyings, for the checkered floor.
struct Floor {
    mvp: Mat4,
}

impl VertexShader<2> for Floor {
    type Input = Vec3;
    fn shade(&self, p: &Vec3) -> ClipVertex<2> {
        ClipVertex::new(self.mvp.transform_point(*p), [p.x, p.z])
    }
}

/// Half-unit checks.
struct Checker;

impl FragmentShader<2> for Checker {
    type Color = Rgb888;
    fn shade(&self, f: &Fragment<'_, 2>) -> Option<Rgb888> {
        let cell = |v: Fx| (v * 2).floor().to_num::<i32>();
        let odd = (cell(f.varyings[0]) + cell(f.varyings[1])) & 1 == 1;
        Some(if odd { Rgb888::new(150, 140, 120) } else { Rgb888::new(70, 66, 60) })
    }
}

/// The mirror's glass: a faint blue over what it reflects.
struct Glass;

impl FragmentShader<2> for Glass {
    type Color = Rgba8888;
    fn shade(&self, _: &Fragment<'_, 2>) -> Option<Rgba8888> {
        Some(Rgba8888::new(170, 200, 240, 56))
    }
}

struct Object<'m> {
    mesh: &'m OwnedMesh,
    model: Mat4,
    material: Material,
}

/// The scene above the mirror: a teapot (z up in its data, stood up), a
/// sphere and a cube, and a cube away from the mirror.
fn objects<'m>(teapot: &'m OwnedMesh, sphere: &'m OwnedMesh, cube: &'m OwnedMesh) -> [Object<'m>; 4] {
    let up = Mat4::from_rotation_x(fx(-core::f32::consts::FRAC_PI_2));
    let at = |x: f32, y: f32, z: f32| Mat4::from_translation(Vec3::from_f32(x, y, z));
    let s = |k: f32| Mat4::from_scale(Vec3::from_f32(k, k, k));
    [
        Object {
            mesh: teapot,
            model: at(0.1, 0.35, -0.2) * Mat4::from_rotation_y(fx(0.5)) * s(0.32) * up,
            material: Material::plastic(RgbFx::from_f32(0.85, 0.2, 0.15), 32),
        },
        Object {
            mesh: sphere,
            model: at(-1.45, 0.75, 0.7) * s(0.45),
            material: Material::plastic(RgbFx::from_f32(0.2, 0.4, 0.95), 48),
        },
        Object {
            mesh: cube,
            model: at(1.35, 0.55, 0.9) * Mat4::from_rotation_y(fx(0.6)) * Mat4::from_rotation_x(fx(0.3)) * s(0.3),
            material: Material::matte(RgbFx::from_f32(0.3, 0.8, 0.3)),
        },
        Object {
            mesh: cube,
            model: at(2.9, 0.5, -2.2) * s(0.5),
            material: Material::matte(RgbFx::from_f32(0.9, 0.8, 0.3)),
        },
    ]
}

/// The classic stencil mirror (OpenGL Programming Guide): mark the
/// mirror's pixels in the stencil, draw the floor elsewhere, draw the
/// reflected scene (mirrored in y, so its winding flips: front faces are
/// clockwise) only where the stencil is 1, blend the glass over it, then
/// draw the scene itself. Returns the colour and stencil buffers.
fn mirror(reflect: bool) -> (Vec<Rgb888>, Vec<u8>) {
    let teapot = teapot_mesh(5);
    let sphere = sphere_mesh(20, 14);
    let cube = OwnedMesh {
        vertices: cube::VERTICES.to_vec(),
        triangles: cube::TRIANGLES.iter().map(|t| t.map(u16::from)).collect(),
    };
    let mut color = vec![Rgb888::new(18, 22, 34); (W * H) as usize];
    let mut depth = vec![u32::MAX; (W * H) as usize];
    let mut stencil = vec![0u8; (W * H) as usize];
    let mut fb =
        Framebuffer::new(ColorBuffer::new(&mut color, W, H).unwrap(), DepthBuffer::new(&mut depth, W, H).unwrap())
            .unwrap()
            .with_stencil(StencilBuffer::new(&mut stencil, W, H).unwrap())
            .unwrap();
    let (view, proj) = camera(W, H);
    let square = |r: f32| [(-r, -r), (r, -r), (-r, r), (r, r)].map(|(x, z)| Vec3::from_f32(x, 0.0, z));
    let mirror_quad = square(2.0);
    let floor_quad = square(7.0);
    let floor = |state: RasterState| Pipeline::new(Floor { mvp: proj * view }, Checker).with_state(state);
    let equal_1 = Some(StencilTest::both(StencilFace::new(StencilFunc::Equal, 1)));
    let cull = RasterState::new().with_cull(CullMode::Back);

    // 1. The mirror's shape into the stencil only: no colour, no depth.
    let mark = StencilFace::new(StencilFunc::Always, 1).with_ops(StencilOp::Keep, StencilOp::Keep, StencilOp::Replace);
    let mask_state = RasterState::new()
        .with_stencil(Some(StencilTest::both(mark)))
        .with_color_mask(ColorMask::NONE)
        .with_depth(DepthState::new(DepthFunc::Always, false));
    let marked = floor(mask_state).draw(&mut fb, &mirror_quad, Topology::TriangleStrip).unwrap();
    assert!(marked.fragments > 5000);
    // 2. The floor around it, where the stencil is not 1.
    let not_mirror = Some(StencilTest::both(StencilFace::new(StencilFunc::NotEqual, 1)));
    floor(RasterState::new().with_stencil(not_mirror)).draw(&mut fb, &floor_quad, Topology::TriangleStrip).unwrap();
    // 3. The reflection: y mirrored (lights too), clockwise front faces,
    //    only inside the mirror.
    let flip = Mat4::from_scale(Vec3::from_f32(1.0, -1.0, 1.0));
    let (up_lights, down_lights) = (lights(false), lights(true));
    if reflect {
        let state = cull.with_front_face(FrontFace::Cw).with_stencil(equal_1);
        for o in objects(&teapot, &sphere, &cube) {
            let lit = LitObject::try_new(flip * o.model, view, proj, &up_lights, o.material).unwrap();
            lit.draw(&mut fb, Shading::Gouraud, (&o.mesh.vertices, o.mesh.indices()), state, None).unwrap();
        }
    }
    // 4. The glass, blended over the reflection (depth written, so the
    //    reflection stays behind it).
    let glass = RasterState::new().with_stencil(equal_1).with_blend(BlendMode::Over);
    Pipeline::new(Floor { mvp: proj * view }, Glass)
        .with_state(glass)
        .draw(&mut fb, &mirror_quad, Topology::TriangleStrip)
        .unwrap();
    // 5. The scene itself.
    for o in objects(&teapot, &sphere, &cube) {
        let lit = LitObject::try_new(o.model, view, proj, &down_lights, o.material).unwrap();
        lit.draw(&mut fb, Shading::Gouraud, (&o.mesh.vertices, o.mesh.indices()), cull, None).unwrap();
    }
    (color, stencil)
}

#[test]
fn a_planar_mirror_through_the_stencil() {
    let (with, stencil) = mirror(true);
    let (without, _) = mirror(false);
    // Only 0 and 1 in the stencil; the reflection changed pixels inside the
    // mirror and no pixel outside it.
    assert!(stencil.iter().all(|&s| s <= 1));
    let inside = stencil.iter().filter(|&&s| s == 1).count();
    let changed = with.iter().zip(&without).filter(|(a, b)| a != b).count();
    assert!(inside > 5000 && changed > 2000, "{inside} {changed}");
    for (k, s) in stencil.iter().enumerate() {
        if *s == 0 {
            assert_eq!(with[k], without[k], "pixel {k} outside the mirror changed");
        }
    }
    common::check_golden("api_stencil_mirror", W, H, &common::to_rgba(&with));
}
