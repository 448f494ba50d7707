//! The benchmark UV sphere and its Gouraud-lit vertex shader.
//!
//! Vertex grid `i = 0..=32`, `j = 0..=32`, `theta = pi i / 32` (0 at +Y),
//! `phi = 2 pi j / 32`, `p = (sin theta cos phi, cos theta, sin theta sin phi)`,
//! `n = p`, `uv = (j/32, i/32)`. Quad `(i, j)` has corners `a = (i, j)`,
//! `b = (i, j+1)`, `c = (i+1, j)`, `d = (i+1, j+1)` and emits `(a, b, c)`
//! unless `i = 0` and `(b, d, c)` unless `i = 31`: 1984 triangles over 1089
//! vertices, counter-clockwise seen from outside.

use crate::geometry::MeshVertex;
use crate::math::trig::sin_cos_of_wide;
use crate::math::{fx, Angle, DVec4, Fx, Fx64, Mat4, PreparedMat4, Vec2, Vec3, Vec4};
use crate::vertex::{ClipVertex, VertexShader};

/// Stacks (rings of quads from pole to pole).
pub const STACKS: usize = 32;
/// Slices (quads around the axis).
pub const SLICES: usize = 32;
/// Vertices in the grid.
pub const VERTEX_COUNT: usize = (STACKS + 1) * (SLICES + 1);
/// Triangles (the pole rows emit one per quad).
pub const TRIANGLE_COUNT: usize = 2 * STACKS * SLICES - 2 * SLICES;

const fn frac(n: usize, d: usize, scale: i64) -> Fx {
    // n/d * scale in 16.16, rounded.
    Fx::from_bits(((((n as i64) * scale) << 17) / d as i64 + 1) as i32 >> 1)
}

/// Positions are stored scaled by `2^POSITION_SHIFT` (radius 256), which
/// keeps 24 significant bits in 16.16; [`model`] scales back by `2^-8`
/// exactly. (A unit sphere in 16.16 has 17 bits, a visible fraction of a
/// sub-pixel step at 640 x 480.)
pub const POSITION_SHIFT: u32 = 8;

/// pi in 32.32.
const PI_WIDE: i64 = 13_493_037_705;

/// Vertex `(i, j)` of the grid.
#[must_use]
pub const fn vertex(i: usize, j: usize) -> MeshVertex {
    // theta = pi i / 32, phi = 2 pi j / 32, in 32.32.
    let theta = Fx64::from_bits((((i as i64 * PI_WIDE) << 1) / STACKS as i64 + 1) >> 1);
    let phi = Fx64::from_bits((((j as i64 * 2 * PI_WIDE) << 1) / SLICES as i64 + 1) >> 1);
    let (st, ct) = sin_cos_of_wide(theta);
    let (sp, cp) = sin_cos_of_wide(phi);
    // Products in 64.64, scaled by 2^POSITION_SHIFT, rounded to 16.16.
    const fn scaled(a: i128, b: i128) -> Fx {
        let s = 64 - 16 - POSITION_SHIFT;
        Fx::from_bits(((a * b + (1 << (s - 1))) >> s) as i32)
    }
    let one = 1i128 << 32;
    let (st, ct, sp, cp) = (st.to_bits() as i128, ct.to_bits() as i128, sp.to_bits() as i128, cp.to_bits() as i128);
    let position = Vec3::new(scaled(st, cp), scaled(ct, one), scaled(st, sp));
    const fn unit(v: i128) -> Fx {
        Fx::from_bits(((v + (1 << 15)) >> 16) as i32)
    }
    let normal = Vec3::new(unit((st * cp) >> 32), unit(ct), unit((st * sp) >> 32));
    MeshVertex { position, normal, uv: Vec2::new(frac(j, SLICES, 1), frac(i, STACKS, 1)) }
}

const fn build_vertices() -> [MeshVertex; VERTEX_COUNT] {
    let mut out = [MeshVertex { position: Vec3::ZERO, normal: Vec3::ZERO, uv: Vec2::ZERO }; VERTEX_COUNT];
    let mut i = 0;
    while i <= STACKS {
        let mut j = 0;
        while j <= SLICES {
            out[i * (SLICES + 1) + j] = vertex(i, j);
            j += 1;
        }
        i += 1;
    }
    out
}

const fn build_indices() -> [[u16; 3]; TRIANGLE_COUNT] {
    let mut out = [[0u16; 3]; TRIANGLE_COUNT];
    let mut n = 0;
    let mut i = 0;
    let w = SLICES + 1;
    while i < STACKS {
        let mut j = 0;
        while j < SLICES {
            let a = (i * w + j) as u16;
            let b = (i * w + j + 1) as u16;
            let c = ((i + 1) * w + j) as u16;
            let d = ((i + 1) * w + j + 1) as u16;
            if i != 0 {
                out[n] = [a, b, c];
                n += 1;
            }
            if i != STACKS - 1 {
                out[n] = [b, d, c];
                n += 1;
            }
            j += 1;
        }
        i += 1;
    }
    out
}

/// The sphere's vertices, computed at compile time (in flash on a device).
pub static VERTICES: [MeshVertex; VERTEX_COUNT] = build_vertices();

/// The sphere's triangles as index triples, computed at compile time.
pub static INDICES: [[u16; 3]; TRIANGLE_COUNT] = build_indices();

/// The sphere's index list, flattened for [`Pipeline::draw_indexed`](crate::pipeline::Pipeline::draw_indexed).
#[must_use]
pub fn index_list() -> &'static [u16] {
    INDICES.as_flattened()
}

/// The benchmark's model matrix `M = Rx(0.4) Ry(0.7)` (Ry applied first).
#[must_use]
pub fn model() -> Mat4 {
    // Parsed at compile time: a runtime `lit` would link the decimal parser.
    const RX: Angle = Angle::from_radians_wide(Fx64::lit("0.4"));
    const RY: Angle = Angle::from_radians_wide(Fx64::lit("0.7"));
    Mat4::from_rotation_x(RX) * Mat4::from_rotation_y(RY)
}

/// [`model`] with the `2^-POSITION_SHIFT` scale that undoes the stored
/// position scale.
#[must_use]
pub fn model_scaled() -> Mat4 {
    with_position_scale(model())
}

/// `model` with the `2^-POSITION_SHIFT` scale that undoes the stored
/// position scale, applied first.
fn with_position_scale(model: Mat4) -> Mat4 {
    model * Mat4::from_scale_pow2(POSITION_SHIFT)
}

/// `projection * view` for a `width x height` target: view is
/// `translate(0, 0, -2.5)`, projection `gluPerspective(60 deg, W/H, 0.1, 100)`.
#[must_use]
pub fn view_projection(width: u32, height: u32) -> Mat4 {
    let aspect = crate::math::aspect_ratio(width, height);
    let proj = Mat4::try_perspective_rh_gl(Angle::from_degrees(Fx::from_bits(60 << 16)), aspect, fx(0.1), fx(100.0))
        .unwrap_or(Mat4::IDENTITY);
    let view = Mat4::from_translation(Vec3::new(Fx::ZERO, Fx::ZERO, fx(-2.5)));
    proj * view
}

/// `projection * view * model` for a `width x height` target (see
/// [`view_projection`]), with the stored positions' scale.
#[must_use]
pub fn model_view_projection(width: u32, height: u32) -> Mat4 {
    view_projection(width, height) * model_scaled()
}

/// The benchmark's vertex shader: `I = 0.15 + 0.85 max(0, (M n) . L)` with
/// `L = normalize(-1, 1, 1)` in world space, colour `(1, 0.75, 0.3) I` in
/// varyings 0..3, `uv` in varyings 3..5, intensity `I` in varying 5.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct LitSphere {
    /// Clip transform, prepared once for every vertex.
    pub mvp: PreparedMat4,
    /// The unit light direction (towards the light) in model space, `M^T L`
    /// for the world-space `L`: `M` is a rotation, so `(M n) . L =
    /// n . (M^T L)`, and the light is turned once per draw instead of every
    /// normal once per vertex (lecture 1's inverse of a rotation is its
    /// transpose).
    pub light_in_model: Vec3,
}

impl LitSphere {
    /// The benchmark's shader for a `width x height` target.
    #[must_use]
    pub fn new(width: u32, height: u32) -> Self {
        Self::with_model(model(), view_projection(width, height))
    }

    /// The shader for the sphere turned by `model`, a rotation (its
    /// transpose is its inverse, which the lighting relies on), seen
    /// through `view_projection`.
    ///
    /// Out of line: its matrix products run once per draw, and inlined
    /// into a firmware's draw closure they changed how the compiler split
    /// the triangle loop around it (measured: Cortex-M4 sphere +1.3 %).
    #[must_use]
    #[inline(never)]
    pub fn with_model(model: Mat4, view_projection: Mat4) -> Self {
        let light = Vec3::from_f32(-1.0, 1.0, 1.0).normalize_or_zero();
        let light_in_model = model.transpose().transform_vector(light);
        let mvp = view_projection * with_position_scale(model);
        Self { mvp: PreparedMat4::new(mvp), light_in_model }
    }

    /// The Lambert intensity `0.15 + 0.85 max(0, (M n) . L)`, as
    /// `n . (M^T L)`.
    #[must_use]
    pub fn intensity(&self, normal: Vec3) -> Fx {
        let d = normal.dot(self.light_in_model).max(Fx::ZERO);
        fx(0.15) + crate::math::fixed_point::mul(fx(0.85), d)
    }

    /// The clip position of the stored (scaled) model position `p`.
    #[inline]
    #[must_use]
    pub fn clip_position(&self, p: Vec3) -> DVec4 {
        self.mvp.mul_vec4(Vec4::new(p.x, p.y, p.z, Fx::ONE))
    }

    /// The Gouraud colour `(1, 0.75, 0.3) I` of intensity `i`.
    #[inline]
    #[must_use]
    pub fn color(i: Fx) -> [Fx; 3] {
        let m = crate::math::fixed_point::mul;
        [i, m(fx(0.75), i), m(fx(0.3), i)]
    }
}

impl VertexShader<6> for LitSphere {
    type Input = MeshVertex;

    fn shade(&self, v: &MeshVertex) -> ClipVertex<6> {
        let i = self.intensity(v.normal);
        let [r, g, b] = Self::color(i);
        ClipVertex::new(self.clip_position(v.position), [r, g, b, v.uv.x, v.uv.y, i])
    }
}

/// The textured scenes' vertex shader: [`LitSphere`]'s texture coordinates
/// and intensity only, `u, v` in varyings 0..2 and `I` in varying 2 (the
/// same values as `LitSphere`'s varyings 3..6, without the Gouraud colour a
/// texture shader does not read: every varying is interpolated, so unused
/// ones cost per pixel).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct TexturedSphere(pub LitSphere);

impl TexturedSphere {
    /// The benchmark's shader for a `width x height` target.
    #[must_use]
    pub fn new(width: u32, height: u32) -> Self {
        Self(LitSphere::new(width, height))
    }
}

impl VertexShader<3> for TexturedSphere {
    type Input = MeshVertex;

    fn shade(&self, v: &MeshVertex) -> ClipVertex<3> {
        let i = self.0.intensity(v.normal);
        ClipVertex::new(self.0.clip_position(v.position), [v.uv.x, v.uv.y, i])
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn grid_and_topology() {
        assert_eq!((VERTEX_COUNT, TRIANGLE_COUNT), (1089, 1984));
        assert_eq!(VERTICES[0].position, Vec3::Y * Fx::from_num(256));
        assert_eq!(VERTICES[0].normal, Vec3::Y);
        assert_eq!(VERTICES[VERTEX_COUNT - 1].position.y, -Fx::from_num(256));
        let v = vertex(16, 8); // theta = pi/2, phi = pi/2
        assert!((v.normal - Vec3::Z).length() <= Fx::from_bits(1));
        assert!((v.position - Vec3::Z * Fx::from_num(256)).length() <= Fx::from_bits(1));
        assert_eq!(v.uv, Vec2::new(fx(0.25), fx(0.5)));
        assert!(INDICES.iter().flatten().all(|&k| (k as usize) < VERTEX_COUNT));
    }
}
