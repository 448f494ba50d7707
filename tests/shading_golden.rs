//! Golden images of lecture 6 and 7's shading, blending, fog and display
//! stage, plus the numbers behind what they show. Bless with
//! `FIXEL_BLESS=1` after looking at the images.

mod common;

use common::{check_golden, to_rgba};
use fixel::color::{BlendMode, Rgb565, Rgb888, RgbFx, Rgba8888};
use fixel::display::{DisplayEncoder, Dithered};
use fixel::fog::{Fog, FogMode};
use fixel::lighting::{Attenuation, Light, Lights, Material, Specular};
use fixel::math::{aspect_ratio, fx, Angle, Fx, Mat4, Vec2, Vec3, Vec4};
use fixel::prelude::*;
use fixel::scenes::sphere;
use fixel::shaders::{phong, LitObject, Shading};

/// A UV sphere of radius 1 with analytic unit normals (CCW from outside).
fn uv_sphere(stacks: usize, slices: usize) -> (Vec<MeshVertex>, Vec<u16>) {
    let mut v = Vec::new();
    for i in 0..=stacks {
        for j in 0..=slices {
            let th = std::f64::consts::PI * i as f64 / stacks as f64;
            let ph = 2.0 * std::f64::consts::PI * j as f64 / slices as f64;
            let p = [th.sin() * ph.cos(), th.cos(), th.sin() * ph.sin()].map(|c| c as f32);
            let p = Vec3::from_f32(p[0], p[1], p[2]);
            v.push(MeshVertex::new(p, p, Vec2::ZERO));
        }
    }
    let w = slices + 1;
    let mut idx = Vec::new();
    for i in 0..stacks {
        for j in 0..slices {
            let (a, b, c, d) = (i * w + j, i * w + j + 1, (i + 1) * w + j, (i + 1) * w + j + 1);
            if i != 0 {
                idx.extend([a, b, c]);
            }
            if i != stacks - 1 {
                idx.extend([b, d, c]);
            }
        }
    }
    (v, idx.into_iter().map(|k| k as u16).collect())
}

/// A cube `[-1, 1]^3`: 4 vertices per face with the face normal.
fn cube() -> (Vec<MeshVertex>, Vec<u16>) {
    let mut v = Vec::new();
    let mut idx = Vec::new();
    let axes = [Vec3::X, -Vec3::X, Vec3::Y, -Vec3::Y, Vec3::Z, -Vec3::Z];
    for n in axes {
        // Two tangents with t x s = n, so (c, c+t, c+t+s, c+s) is CCW from outside.
        let t =
            if n.x != Fx::ZERO { Vec3::new(Fx::ZERO, n.x, Fx::ZERO) } else { Vec3::new(n.y + n.z, Fx::ZERO, Fx::ZERO) };
        let s = n.cross(t);
        let base = v.len() as u16;
        for (a, b) in [(-1, -1), (1, -1), (1, 1), (-1, 1)] {
            let p = n + t * Fx::from_num(a) + s * Fx::from_num(b);
            v.push(MeshVertex::new(p, n, Vec2::ZERO));
        }
        idx.extend([base, base + 1, base + 2, base, base + 2, base + 3]);
    }
    (v, idx)
}

/// A square `[-1, 1]^2` in the plane y = 0, facing +y, split into a grid.
fn plane(n: usize) -> (Vec<MeshVertex>, Vec<u16>) {
    let mut v = Vec::new();
    for i in 0..=n {
        for j in 0..=n {
            let (x, z) = (2.0 * j as f32 / n as f32 - 1.0, 2.0 * i as f32 / n as f32 - 1.0);
            v.push(MeshVertex::new(Vec3::from_f32(x, 0.0, z), Vec3::Y, Vec2::ZERO));
        }
    }
    let w = n + 1;
    let mut idx = Vec::new();
    for i in 0..n {
        for j in 0..n {
            let (a, b, c, d) = (i * w + j, i * w + j + 1, (i + 1) * w + j, (i + 1) * w + j + 1);
            idx.extend([a, c, b, b, c, d]); // CCW seen from +y
        }
    }
    (v, idx.into_iter().map(|k| k as u16).collect())
}

fn perspective(w: u32, h: u32, fovy_deg: f32) -> Mat4 {
    Mat4::try_perspective_rh_gl(Angle::from_degrees(fx(fovy_deg)), aspect_ratio(w, h), fx(0.1), fx(100.0)).unwrap()
}

fn look_at(eye: [f32; 3], target: [f32; 3]) -> Mat4 {
    let v = |a: [f32; 3]| Vec3::from_f32(a[0], a[1], a[2]);
    Mat4::try_look_at_rh(v(eye), v(target), Vec3::Y).unwrap()
}

/// A colour buffer and depth buffer pair.
struct Frame {
    w: u32,
    h: u32,
    color: Vec<Rgba8888>,
    depth: Vec<u32>,
}

impl Frame {
    fn new(w: u32, h: u32, clear: Rgba8888) -> Self {
        Self { w, h, color: vec![clear; (w * h) as usize], depth: vec![u32::MAX; (w * h) as usize] }
    }

    fn fb(&mut self) -> Framebuffer<'_, Rgba8888, u32> {
        Framebuffer::new(
            ColorBuffer::new(&mut self.color, self.w, self.h).unwrap(),
            DepthBuffer::new(&mut self.depth, self.w, self.h).unwrap(),
        )
        .unwrap()
    }

    fn pixel(&self, x: u32, y: u32) -> Rgba8888 {
        self.color[(y * self.w + x) as usize]
    }

    fn check(&self, name: &str) {
        check_golden(name, self.w, self.h, &to_rgba(&self.color));
    }
}

fn opaque_state() -> RasterState {
    RasterState::new().with_cull(CullMode::Back).with_depth(DepthState::LESS_WRITE)
}

fn white_light(dir: [f32; 3]) -> Light {
    Light::directional(Vec3::from_f32(dir[0], dir[1], dir[2]), RgbFx::WHITE)
}

fn background() -> Rgba8888 {
    Rgba8888::opaque(0x20, 0x20, 0x20)
}

#[test]
fn specular_exponent_grid_phong_and_blinn_phong() {
    let (w, h, cell) = (320u32, 80u32, 40i32);
    let mut frame = Frame::new(w, h, background());
    let view = look_at([0.0, 0.0, 2.6], [0.0, 0.0, 0.0]);
    let proj = perspective(1, 1, 50.0);
    for (row, specular) in [Specular::Phong, Specular::BlinnPhong].into_iter().enumerate() {
        let lights = Lights::<1>::from_slice(specular, &[white_light([-1.0, -1.0, -1.0])]).unwrap();
        for (col, q) in [1u32, 2, 4, 8, 16, 32, 64, 128].into_iter().enumerate() {
            let m = Material::plastic(RgbFx::from_f32(0.8, 0.25, 0.2), q).with_specular(RgbFx::splat(fx(0.7)));
            let o = LitObject::try_new(sphere::model_scaled(), view, proj, &lights, m).unwrap();
            let rect =
                PixelRect::new(col as i32 * cell, row as i32 * cell, (col as i32 + 1) * cell, (row as i32 + 1) * cell);
            let rect = rect.unwrap();
            phong::pipeline(o, opaque_state().with_scissor(Some(rect)))
                .with_viewport(rect)
                .draw_indexed(&mut frame.fb(), &sphere::VERTICES, sphere::index_list(), Topology::TriangleList)
                .unwrap();
        }
    }
    // The highlight shrinks as q grows: count near-white pixels per cell.
    let bright = |row: u32, col: u32| {
        let mut n = 0;
        for y in row * 40..row * 40 + 40 {
            for x in col * 40..col * 40 + 40 {
                n += (frame.pixel(x, y).g > 200) as u32;
            }
        }
        n
    };
    for row in 0..2 {
        let counts: Vec<u32> = (0..8).map(|c| bright(row, c)).collect();
        assert!(counts.windows(2).skip(1).all(|p| p[1] <= p[0]), "row {row}: {counts:?}");
        assert!(counts[2] > counts[7], "row {row}: {counts:?}");
    }
    // Blinn-Phong's highlight is wider than Phong's for the same q
    // (n.h >= v.r for the same angle: the half angle).
    assert!((0..8).map(|c| bright(1, c)).sum::<u32>() > (0..8).map(|c| bright(0, c)).sum::<u32>());
    frame.check("shading_specular_grid");
}

#[test]
fn flat_gouraud_phong() {
    let (w, h) = (240u32, 80u32);
    let mut frame = Frame::new(w, h, background());
    let (mesh, idx) = uv_sphere(8, 12);
    let view = look_at([0.0, 0.0, 3.0], [0.0, 0.0, 0.0]);
    let proj = perspective(1, 1, 45.0);
    // The highlight's direction, half-way between the light and the eye,
    // points at the middle of a face, away from every vertex.
    let lights = Lights::<1>::from_slice(Specular::Phong, &[white_light([-0.35, -0.45, -1.0])]).unwrap();
    let m = Material::plastic(RgbFx::from_f32(0.2, 0.45, 0.9), 48).with_specular(RgbFx::splat(fx(0.9)));
    let model = Mat4::from_rotation_y(fx(0.25));
    let o = LitObject::try_new(model, view, proj, &lights, m).unwrap();
    for (k, shading) in [Shading::Flat, Shading::Gouraud, Shading::Phong].into_iter().enumerate() {
        let rect = PixelRect::new(80 * k as i32, 0, 80 * (k as i32 + 1), 80).unwrap();
        o.draw(&mut frame.fb(), shading, (&mesh, &idx), opaque_state(), Some(rect)).unwrap();
    }
    let peak = |k: u32| {
        let mut best = 0u32;
        for y in 0..h {
            for x in 80 * k..80 * (k + 1) {
                let p = frame.pixel(x, y);
                best = best.max(p.r as u32 + p.g as u32 + p.b as u32);
            }
        }
        best
    };
    let (flat, gouraud, phong_peak) = (peak(0), peak(1), peak(2));
    // Phong shading finds the highlight between the vertices; Gouraud only
    // interpolates the dimmer vertex shades.
    assert!(phong_peak >= 700, "{phong_peak}");
    assert!(gouraud + 120 < phong_peak, "gouraud {gouraud} phong {phong_peak}");
    assert!(flat < phong_peak, "flat {flat}");
    frame.check("shading_levels");
}

#[test]
fn point_light_inverse_square_and_heuristic() {
    let (w, h) = (320u32, 120u32);
    let mut frame = Frame::new(w, h, background());
    let (mesh, idx) = plane(4);
    let view = look_at([0.0, 2.2, 2.2], [0.0, 0.0, 0.0]);
    let proj = perspective(160, 120, 60.0);
    let model = Mat4::from_scale(Vec3::from_f32(2.0, 1.0, 2.0));
    let m = Material::matte(RgbFx::from_f32(0.9, 0.85, 0.7)).with_ambient(RgbFx::BLACK);
    let light_at = Vec3::from_f32(0.0, 0.4, 0.0);
    // Both give E = 2 right under the light (d = 0.4): the inverse square
    // law with Phi = 2 * 4 pi 0.16, the heuristic one (s = 0.6) with
    // Phi = 2 * 4 pi (0.4 + 0.6).
    let four_pi = 4.0 * std::f32::consts::PI;
    let inv_sq = Light::point(light_at, RgbFx::splat(fx(2.0 * four_pi * 0.16)), Attenuation::InverseSquare);
    let heur = Light::point(light_at, RgbFx::splat(fx(2.0 * four_pi)), Attenuation::Heuristic { s: fx(0.6) });
    let mut irradiance = Vec::new();
    for (k, light) in [inv_sq, heur].into_iter().enumerate() {
        let lights = Lights::<1>::from_slice(Specular::Phong, &[light]).unwrap();
        let o = LitObject::try_new(model, view, proj, &lights, m).unwrap();
        let rect = PixelRect::new(160 * k as i32, 0, 160 * (k as i32 + 1), 120).unwrap();
        o.draw(&mut frame.fb(), Shading::Phong, (&mesh, &idx), opaque_state(), Some(rect)).unwrap();
        let e = |x: f32| light.incidence(Vec3::from_f32(x, 0.0, 0.0)).unwrap().irradiance.r.to_num::<f64>();
        irradiance.push([e(0.0), e(1.0), e(2.0)]);
    }
    // Under the light both are 2; at 1 and 2 units away the inverse-square
    // light has fallen much further.
    for e in &irradiance {
        assert!((e[0] - 2.0).abs() < 1e-3, "{irradiance:?}");
    }
    assert!(irradiance[0][1] < 0.5 * irradiance[1][1] && irradiance[0][2] < 0.3 * irradiance[1][2], "{irradiance:?}");
    frame.check("shading_attenuation");
}

#[test]
fn transparent_cube_over_an_opaque_scene() {
    let (w, h) = (160u32, 120u32);
    let view = look_at([0.0, 1.2, 4.0], [0.0, 0.0, 0.0]);
    let proj = perspective(w, h, 50.0);
    let lights = Lights::<2>::from_slice(
        Specular::BlinnPhong,
        &[white_light([-0.5, -1.0, -0.6]), Light::directional(Vec3::from_f32(1.0, -0.3, 0.2), RgbFx::splat(fx(0.3)))],
    )
    .unwrap();
    let (ball, ball_idx) = uv_sphere(16, 24);
    let (floor, floor_idx) = plane(1);
    let (cube_mesh, cube_idx) = cube();
    let draw_opaque = |frame: &mut Frame| {
        let floor_m = Material::matte(RgbFx::from_f32(0.55, 0.55, 0.6));
        let model =
            Mat4::from_translation(Vec3::from_f32(0.0, -1.0, 0.0)) * Mat4::from_scale(Vec3::from_f32(3.0, 1.0, 3.0));
        let o = LitObject::try_new(model, view, proj, &lights, floor_m).unwrap();
        o.draw(&mut frame.fb(), Shading::Phong, (&floor, &floor_idx), opaque_state(), None).unwrap();
        let ball_m = Material::plastic(RgbFx::from_f32(0.2, 0.8, 0.3), 40);
        let model =
            Mat4::from_translation(Vec3::from_f32(0.9, -0.3, -1.2)) * Mat4::from_scale(Vec3::from_f32(0.7, 0.7, 0.7));
        let o = LitObject::try_new(model, view, proj, &lights, ball_m).unwrap();
        o.draw(&mut frame.fb(), Shading::Phong, (&ball, &ball_idx), opaque_state(), None).unwrap();
    };
    let glass = Material::plastic(RgbFx::from_f32(0.9, 0.15, 0.1), 60).with_alpha(fx(0.5));
    let cube_model = Mat4::from_translation(Vec3::from_f32(-0.3, -0.2, 0.2))
        * Mat4::from_rotation_y(fx(0.6))
        * Mat4::from_rotation_x(fx(0.3))
        * Mat4::from_scale(Vec3::from_f32(0.6, 0.6, 0.6));
    let cube_o = LitObject::try_new(cube_model, view, proj, &lights, glass).unwrap();
    // Transparent after opaque: depth test on, depth writes off, over.
    let glass_state =
        RasterState::new().with_cull(CullMode::Back).with_depth(DepthState::LESS_READ_ONLY).with_blend(BlendMode::Over);

    let mut frame = Frame::new(w, h, background());
    draw_opaque(&mut frame);
    let opaque = frame.color.clone();
    let opaque_depth = frame.depth.clone();
    cube_o.draw(&mut frame.fb(), Shading::Phong, (&cube_mesh, &cube_idx), glass_state, None).unwrap();
    // The cube alone, unblended, to know its colours.
    let mut alone = Frame::new(w, h, Rgba8888::TRANSPARENT);
    alone.depth = opaque_depth.clone();
    cube_o
        .draw(
            &mut alone.fb(),
            Shading::Phong,
            (&cube_mesh, &cube_idx),
            glass_state.with_blend(BlendMode::Replace),
            None,
        )
        .unwrap();

    assert_eq!(frame.depth, opaque_depth, "transparent geometry must not write depth");
    let (mut blended, mut hidden) = (0, 0);
    for (i, ((&o, &c), &got)) in opaque.iter().zip(&alone.color).zip(&frame.color).enumerate() {
        if c.a == 0 {
            // Not covered by the cube, or behind the ball: unchanged.
            assert_eq!(got, o, "pixel {i}");
            hidden += 1;
        } else {
            // alpha 0.5 = 128: C = (Cs 128 + Cd 127) / 255, exactly.
            let mix = |s: u8, d: u8| ((s as u32 * 128 + d as u32 * 127 + 127) / 255) as u8;
            assert_eq!(got, Rgba8888::new(mix(c.r, o.r), mix(c.g, o.g), mix(c.b, o.b), 255), "pixel {i}");
            blended += 1;
        }
    }
    assert!(blended > 1000 && hidden > 1000, "{blended} {hidden}");
    frame.check("shading_transparency");
}

#[test]
fn fog_modes_on_a_row_of_spheres() {
    let (w, h) = (240u32, 180u32);
    let fog_color = RgbFx::from_f32(0.7, 0.75, 0.8);
    let clear = Rgba8888::opaque(179, 191, 204);
    let mut frame = Frame::new(w, h, clear);
    let view = look_at([0.0, 0.8, 7.0], [1.5, 0.0, -6.0]);
    let proj = perspective(240, 60, 28.0);
    let lights = Lights::<1>::from_slice(Specular::Phong, &[white_light([-0.4, -1.0, -0.5])]).unwrap();
    let modes = [
        FogMode::Linear { start: fx(2.0), end: fx(16.0) },
        FogMode::Exponential { density: fx(0.15) },
        FogMode::SquaredExponential { density: fx(0.12) },
    ];
    let colors = [[0.9, 0.2, 0.2], [0.2, 0.8, 0.3], [0.2, 0.4, 0.9], [0.9, 0.8, 0.2], [0.8, 0.3, 0.8]];
    for (row, mode) in modes.into_iter().enumerate() {
        let fog = Fog::new(mode, fog_color);
        let rect = PixelRect::new(0, 60 * row as i32, 240, 60 * (row as i32 + 1)).unwrap();
        for (k, c) in colors.iter().enumerate() {
            let m = Material::plastic(RgbFx::from_f32(c[0], c[1], c[2]), 20);
            let z = -3.0 * k as f32;
            let model = Mat4::from_translation(Vec3::from_f32(-2.4 + 1.8 * k as f32, 0.0, z)) * sphere::model_scaled();
            let o = LitObject::try_new(model, view, proj, &lights, m).unwrap().with_fog(fog);
            o.draw(
                &mut frame.fb(),
                Shading::Phong,
                (&sphere::VERTICES, sphere::index_list()),
                opaque_state(),
                Some(rect),
            )
            .unwrap();
        }
    }
    frame.check("shading_fog");
}

#[test]
fn gradient_to_rgb565_with_and_without_dithering() {
    let (w, h) = (256u32, 64u32);
    let mut px = vec![Rgb565::new(0, 0, 0); (w * h) as usize];
    // A dark gradient (where 5/6/5 bands are most visible), 0 to 0.5.
    let quad = |y0: f32, y1: f32| {
        let v = |x: f32, y: f32, t: f32| {
            ClipVertex::from_vec4(Vec4::from_f32(x, y, 0.0, 1.0), [fx(0.5 * t), fx(0.45 * t), fx(0.6 * t)])
        };
        [v(-1.0, y0, 0.0), v(1.0, y0, 1.0), v(1.0, y1, 1.0), v(-1.0, y0, 0.0), v(1.0, y1, 1.0), v(-1.0, y1, 0.0)]
    };
    {
        let mut fb = Framebuffer::color_only(ColorBuffer::new(&mut px, w, h).unwrap());
        let state = RasterState::new().with_interpolation(Interpolation::Linear);
        // Top half (y_ndc > 0): plain rounding; bottom half: dithered.
        Pipeline::new(PassThrough, VertexColor::<Rgb565>::new())
            .with_state(state)
            .draw(&mut fb, &quad(0.0, 1.0), Topology::TriangleList)
            .unwrap();
        let dithered = Dithered { shader: VertexColor::<Rgb888>::new(), encoder: DisplayEncoder::DITHERED };
        Pipeline::new(PassThrough, dithered)
            .with_state(state)
            .draw(&mut fb, &quad(-1.0, 0.0), Topology::TriangleList)
            .unwrap();
    }
    // Over 4x4 blocks, the dithered half tracks the exact gradient far
    // better than the banded one.
    let err = |y0: u32| {
        let mut total = 0.0;
        for bx in 0..w / 4 {
            let mut sum = 0.0;
            for y in y0..y0 + 4 {
                for x in bx * 4..bx * 4 + 4 {
                    sum += px[(y * w + x) as usize].r() as f64;
                }
            }
            let t = (bx * 4 + 2) as f64 / w as f64;
            total += (sum / 16.0 - 0.5 * t * 31.0).abs();
        }
        total / (w / 4) as f64
    };
    let (plain, dith) = (err(12), err(44));
    println!("gradient 4x4-block mean error in red levels: plain {plain:.3}, dithered {dith:.3}");
    assert!(dith < 0.5 * plain, "plain {plain} dithered {dith}");
    check_golden("shading_dither", w, h, &to_rgba(&px));
}
