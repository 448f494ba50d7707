//! Billboards (lecture 15, "Billboards"): textured rectangles that face the
//! viewer, or turn about one axis towards it, drawn as two triangles.
//!
//! The notes' method: "modify the ModelView matrix (remove rotation) —
//! maintain scale!". [`spherical`] replaces the upper 3 x 3 of a
//! model-view matrix by the diagonal of its column lengths, so a quad in
//! the billboard's `xy` plane keeps its position, distance and size but
//! lies parallel to the view plane; [`axial`] keeps one model axis (a tree
//! trunk, a flame) and turns the quad about it.
//!
//! The clip-space corners of the unit quad `[-1, 1]^2` under a billboard
//! matrix `B` are `P B (±1, ±1, 0, 1)`. [`quad_corners`] forms them as the
//! clip-space centre plus or minus two clip-space half axes (one
//! matrix-vector product and adds), which is what lets a particle system
//! draw thousands of sprites ([`sprite_corners`] skips the matrix
//! altogether for a view-aligned sprite of eye-space centre `c`).
//!
//! Memory: none beyond the four [`ClipVertex`]es of the quad being drawn.

use crate::color::Merge;
use crate::fragment::FragmentShader;
use crate::math::wide::{isqrt_u128, saturate_i64, widen};
use crate::math::{DVec3, DVec4, Fx, Fx64, Mat4, Vec2, Vec3};
use crate::pipeline::{DrawStats, Pipeline};
use crate::primitive::Topology;
use crate::raster::RasterState;
use crate::target::{DepthFormat, Framebuffer};
use crate::vertex::{ClipVertex, PassThrough};
use crate::Error;

/// Varyings of a billboard vertex: `u, v` (0..1 across the quad, `v = 0`
/// at the top) then red, green, blue, alpha (0..1): the layout
/// [`TextureShader`](crate::shaders::TextureShader) reads with
/// `with_lit(LitColor::Rgba(2))`.
pub const QUAD_VARYINGS: usize = 6;

/// The length of a column's `xyz` as [`Fx64`] (exact root of the 64-bit
/// square sum, floored).
fn column_length(c: DVec4) -> Fx64 {
    let v = DVec3::new(c.x, c.y, c.z);
    Fx64::from_bits(saturate_i64(isqrt_u128(v.dot_wide(v).max(0) as u128) as i128))
}

fn scaled(v: DVec3, s: Fx64) -> DVec4 {
    let m = |c: Fx64| Fx64::from_bits(saturate_i64((c.to_bits() as i128 * s.to_bits() as i128) >> 32));
    DVec4::new(m(v.x), m(v.y), m(v.z), Fx64::ZERO)
}

/// The model-view matrix `mv` with its rotation removed and its scale kept:
/// columns `(s_x, 0, 0, 0)`, `(0, s_y, 0, 0)`, `(0, 0, s_z, 0)` and `mv`'s
/// translation, where `s_k` is the length of column `k` of `mv` (lecture
/// 15). A quad in the model's `xy` plane drawn with it faces the camera
/// (its normal is the eye-space `+z`, towards the viewer), at the position,
/// distance and size `mv` gives it.
#[must_use]
pub fn spherical(mv: &Mat4) -> Mat4 {
    let [c0, c1, c2, t] = mv.cols;
    let (o, sx, sy, sz) = (Fx64::ZERO, column_length(c0), column_length(c1), column_length(c2));
    Mat4::from_cols(DVec4::new(sx, o, o, o), DVec4::new(o, sy, o, o), DVec4::new(o, o, sz, o), t)
}

/// An axis-aligned (cylindrical) billboard: the model's unit `axis` keeps
/// its eye-space direction and length under `mv`, and the quad turns about
/// it to face the view plane as closely as it can. The model `x` axis of
/// the quad becomes `up x n`, `y` becomes the eye-space axis, and `z` the
/// view direction `n` made perpendicular to it; across the axis the scale
/// is `sqrt(|det mv| / s_axis)` (the other two axes' geometric mean: the
/// exact scale when it is uniform).
///
/// `None` when `axis` is zero or points along the line of sight (the
/// billboard would be seen edge on in every orientation).
#[must_use]
pub fn axial(mv: &Mat4, axis: Vec3) -> Option<Mat4> {
    let up = mv.mul_vec4(axis.to_direction());
    let up3 = DVec3::new(up.x, up.y, up.z);
    let s_axis = column_length(up);
    let u = up3.try_normalize()?;
    // n = z - (z . u) u, normalised.
    let zu = u.z;
    let n = DVec3::new(
        -Fx64::from_bits(saturate_i64((zu.to_bits() as i128 * u.x.to_bits() as i128) >> 32)),
        -Fx64::from_bits(saturate_i64((zu.to_bits() as i128 * u.y.to_bits() as i128) >> 32)),
        Fx64::ONE - Fx64::from_bits(saturate_i64((zu.to_bits() as i128 * zu.to_bits() as i128) >> 32)),
    );
    // Within 2^-12 of the line of sight the plane is too ill-defined to use.
    if n.z.to_bits() < 1 << 8 {
        return None;
    }
    let n = n.try_normalize()?;
    let right = u.cross(n);
    let det = mv.determinant().to_bits().unsigned_abs() as u128; // 32.32
    let s = if s_axis.to_bits() > 0 { (det << 32) / s_axis.to_bits() as u128 } else { 0 };
    let s_cross = Fx64::from_bits(saturate_i64(isqrt_u128(s << 32) as i128));
    Some(Mat4::from_cols(
        scaled(right, s_cross),
        DVec4::new(up.x, up.y, up.z, Fx64::ZERO),
        scaled(n, s_cross),
        mv.cols[3],
    ))
}

/// The clip-space corners `P B (x, y, 0, 1)` of the unit quad, in the order
/// `(-1, -1)`, `(1, -1)`, `(-1, 1)`, `(1, 1)` (a triangle strip,
/// counter-clockwise seen from `+z`): the centre `P B (0, 0, 0, 1)` plus
/// and minus the clip-space half axes `P B (1, 0, 0, 0)` and
/// `P B (0, 1, 0, 0)`.
#[must_use]
pub fn quad_corners(projection: &Mat4, billboard: &Mat4) -> [DVec4; 4] {
    let [c0, c1, _, t] = billboard.cols;
    let centre = projection.mul_dvec4(t);
    let (ax, ay) = (projection.mul_dvec4(c0), projection.mul_dvec4(c1));
    [centre - ax - ay, centre + ax - ay, centre - ax + ay, centre + ax + ay]
}

/// The corners of a view-aligned sprite of eye-space centre `centre` and
/// eye-space half extents `half` (the quad of [`spherical`] for a model
/// matrix that only translates and scales), without forming `B`: the same
/// order as [`quad_corners`].
#[must_use]
pub fn sprite_corners(projection: &Mat4, centre: Vec3, half: Vec2) -> [DVec4; 4] {
    let c = projection.transform_point(centre);
    let axis = |k: usize, h: Fx| {
        let col = projection.cols[k];
        let m = |v: Fx64| Fx64::from_bits(saturate_i64((v.to_bits() as i128 * widen(h).to_bits() as i128) >> 32));
        DVec4::new(m(col.x), m(col.y), m(col.z), m(col.w))
    };
    let (ax, ay) = (axis(0, half.x), axis(1, half.y));
    [c - ax - ay, c + ax - ay, c - ax + ay, c + ax + ay]
}

/// The four strip vertices of a quad with corners `corners` (as from
/// [`quad_corners`]) and colour `rgba` (0..1): varyings as
/// [`QUAD_VARYINGS`] says, `(u, v)` = `(0, 1)`, `(1, 1)`, `(0, 0)`, `(1, 0)`
/// so the texture's first row is at the top of the quad.
#[must_use]
pub fn quad_vertices(corners: [DVec4; 4], rgba: [Fx; 4]) -> [ClipVertex<QUAD_VARYINGS>; 4] {
    let uv = [(0, 1), (1, 1), (0, 0), (1, 0)];
    let [r, g, b, a] = rgba;
    core::array::from_fn(|k| {
        let (u, v) = (Fx::from_num(uv[k].0), Fx::from_num(uv[k].1));
        ClipVertex::new(corners[k], [u, v, r, g, b, a])
    })
}

/// Draws one quad (two triangles, no culling, `state`'s depth test and
/// blend mode) with `shader`, e.g. a
/// [`TextureShader`](crate::shaders::TextureShader) modulated by the
/// vertex colour.
pub fn draw_quad<C, D, FS>(
    fb: &mut Framebuffer<'_, C, D>,
    state: &RasterState,
    shader: &FS,
    vertices: &[ClipVertex<QUAD_VARYINGS>; 4],
) -> Result<DrawStats, Error>
where
    C: Copy + Merge<FS::Color>,
    D: DepthFormat,
    FS: FragmentShader<QUAD_VARYINGS>,
{
    let state = state.with_cull(crate::setup::CullMode::None);
    Pipeline::new(PassThrough, shader).with_state(state).draw(fb, vertices, Topology::TriangleStrip)
}
