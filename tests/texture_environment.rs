//! Environment-mapped spheres (lecture 8, "environment maps"): a mirror
//! ball indexed by the reflected view direction, from a sphere map (left)
//! and a cube map (right), in front of the cube map itself. The
//! environment is procedural: sky, a sun and a checkered ground plane.

mod common;
mod texture_scenes;

use fixel::math::fixed_point::{checked_div, mul};
use fixel::math::{Mat4, Vec3};
use fixel::prelude::*;
use fixel::shaders::{EnvironmentShader, EyeSpaceMesh};
use fixel::texture::cube::CubeFace;
use fixel::texture::environment::{bake_cube_face, bake_sphere_map, CubeMap, EnvironmentMap, SphereMap};
use fixel::texture::{AddressMode, MipChain, Sampler, Texture};
use texture_scenes::{perspective, uv_sphere, Frame};

const W: u32 = 320;
const H: u32 = 160;

/// The environment as a function of a unit direction (eye space).
fn sky(d: Vec3) -> Rgba8888 {
    let sun = Vec3::from_f32(-0.45, 0.55, 0.7).normalize_or_zero();
    if d.dot(sun) > fx(0.985) {
        return Rgba8888::opaque(255, 250, 210);
    }
    if d.y >= Fx::ZERO {
        // Horizon (210, 225, 250) to zenith (30, 80, 190).
        let t = d.y.to_bits().min(1 << 16);
        let ch = |a: i32, b: i32| (a + (((b - a) * t) >> 16)) as u8;
        return Rgba8888::opaque(ch(210, 30), ch(225, 80), ch(250, 190));
    }
    // The ground plane y = -1: hit at (x, z) / -y, checkered every unit.
    let k = checked_div(Fx::ONE, -d.y).unwrap_or(Fx::MAX);
    let (x, z) = (mul(d.x, k).to_bits() >> 16, mul(d.z, k).to_bits() >> 16);
    if (x ^ z) & 1 == 0 {
        Rgba8888::opaque(150, 110, 70)
    } else {
        Rgba8888::opaque(230, 210, 170)
    }
}

#[test]
fn environment_mapped_spheres() {
    let mut sphere_texels = vec![Rgba8888::TRANSPARENT; 128 * 128];
    bake_sphere_map(&sky, &mut sphere_texels, 128).unwrap();
    let sphere_map = SphereMap {
        texture: MipChain::single(Texture::from_colors(&sphere_texels, 128, 128).unwrap()),
        sampler: Sampler::BILINEAR.with_address(AddressMode::ClampToEdge, AddressMode::ClampToEdge),
    };
    let mut face_texels = vec![vec![Rgba8888::TRANSPARENT; 64 * 64]; 6];
    for (face, out) in CubeFace::ALL.iter().zip(face_texels.iter_mut()) {
        bake_cube_face(&sky, *face, out, 64).unwrap();
    }
    let faces: [Texture<'_, _>; 6] = std::array::from_fn(|k| Texture::from_colors(&face_texels[k], 64, 64).unwrap());
    let cube_map = CubeMap { faces, sampler: Sampler::BILINEAR };

    // Background: the cube map along each pixel's view ray (fovy 60).
    let mut frame = Frame::new(W, H, Rgba8888::BLACK);
    let tan = 0.577_350_3f32;
    for y in 0..H {
        for x in 0..W {
            let dx = (2.0 * (x as f32 + 0.5) / W as f32 - 1.0) * tan * W as f32 / H as f32;
            let dy = (1.0 - 2.0 * (y as f32 + 0.5) / H as f32) * tan;
            let d = Vec3::from_f32(dx, dy, -1.0).normalize_or_zero();
            frame.color[(y * W + x) as usize] = cube_map.lookup(d);
        }
    }

    let (vertices, indices) = uv_sphere(32, 48, Fx::ONE);
    let projection = perspective(60.0, W, H, 0.1, 50.0);
    let state = RasterState::new().with_cull(CullMode::Back);
    let eye =
        |x: f32| EyeSpaceMesh::new(&projection, Mat4::from_translation(Vec3::from_f32(x, 0.0, -3.6)), Mat4::IDENTITY);
    let left = Pipeline::new(eye(-1.15), EnvironmentShader::new(sphere_map)).with_state(state);
    let right = Pipeline::new(eye(1.15), EnvironmentShader::new(cube_map)).with_state(state);
    let mut fb = frame.fb();
    let a = left.draw_indexed(&mut fb, &vertices, &indices, Topology::TriangleList).unwrap();
    let b = right.draw_indexed(&mut fb, &vertices, &indices, Topology::TriangleList).unwrap();
    assert_eq!(a.fragments, b.fragments, "mirror-image placement covers the same pixels");
    assert!(a.fragments > 5000);
    common::check_golden("texture_environment", W, H, &frame.rgba());
}
