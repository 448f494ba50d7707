//! A unit cube with one normal per face, and a Lambert-lit vertex shader.

use fixel::math::{fixed_point::mul, Angle};
use fixel::prelude::*;

/// 4 vertices per face (each face has its own normal), 24 in all.
pub fn vertices() -> [MeshVertex; 24] {
    // (normal, two in-face axes u, v with u x v = normal)
    let faces = [
        ([1, 0, 0], [0, 0, -1], [0, 1, 0]),
        ([-1, 0, 0], [0, 0, 1], [0, 1, 0]),
        ([0, 1, 0], [1, 0, 0], [0, 0, -1]),
        ([0, -1, 0], [1, 0, 0], [0, 0, 1]),
        ([0, 0, 1], [1, 0, 0], [0, 1, 0]),
        ([0, 0, -1], [-1, 0, 0], [0, 1, 0]),
    ];
    let v3 = |a: [i32; 3]| Vec3::new(fx_int(a[0]), fx_int(a[1]), fx_int(a[2]));
    let mut out = [MeshVertex { position: Vec3::ZERO, normal: Vec3::ZERO, uv: Vec2::ZERO }; 24];
    for (f, (n, u, v)) in faces.iter().enumerate() {
        for (k, (su, sv)) in [(-1, -1), (1, -1), (1, 1), (-1, 1)].iter().enumerate() {
            let p = [0, 1, 2].map(|i| n[i] + su * u[i] + sv * v[i]);
            out[4 * f + k] = MeshVertex {
                position: v3(p),
                normal: v3(*n),
                uv: Vec2::new(fx_int((su + 1) / 2), fx_int((sv + 1) / 2)),
            };
        }
    }
    out
}

/// Two counter-clockwise triangles per face.
pub fn indices() -> [u16; 36] {
    let mut out = [0u16; 36];
    for f in 0..6u16 {
        let b = 4 * f;
        out[6 * f as usize..6 * f as usize + 6].copy_from_slice(&[b, b + 1, b + 2, b, b + 2, b + 3]);
    }
    out
}

/// Lambert lighting per vertex: colour `albedo (0.2 + 0.8 max(0, n . L))`.
#[derive(Clone, Copy, Debug)]
pub struct LitMesh {
    /// Clip transform.
    pub mvp: Mat4,
    /// Model transform (rotation: also transforms normals).
    pub model: Mat4,
    /// Unit direction towards the light, world space.
    pub light: Vec3,
    /// Surface colour, channels in [0, 1].
    pub albedo: Vec3,
}

impl LitMesh {
    /// The cube turned by `t` radians about y (and `t/2` about x), seen from
    /// 4 units away with a 60 degree lens on a `w x h` target.
    pub fn spinning(t: f32, w: u32, h: u32) -> Self {
        let model =
            Mat4::from_rotation_x(Angle::from_radians_f32(t * 0.5)) * Mat4::from_rotation_y(Angle::from_radians_f32(t));
        let view = Mat4::from_translation(Vec3::from_f32(0.0, 0.0, -4.0));
        let proj = crate::common::lens(w, h);
        Self {
            mvp: proj * view * model,
            model,
            light: Vec3::from_f32(-1.0, 1.0, 1.0).normalize_or_zero(),
            albedo: Vec3::from_f32(0.9, 0.45, 0.2),
        }
    }
}

impl VertexShader<3> for LitMesh {
    type Input = MeshVertex;

    fn shade(&self, v: &MeshVertex) -> ClipVertex<3> {
        let d = self.model.transform_vector(v.normal).dot(self.light).max(Fx::ZERO);
        let i = fx(0.2) + mul(fx(0.8), d);
        ClipVertex::new(
            self.mvp.mul_vec4(v.position.to_point()),
            [mul(self.albedo.x, i), mul(self.albedo.y, i), mul(self.albedo.z, i)],
        )
    }
}
