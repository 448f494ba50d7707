//! The velocity buffer of continuous motion blur (lecture 15: "current and
//! previous model-view projection matrix form velocity buffer").
//!
//! Drawn as an ordinary pass: [`VelocityVertex`] transforms each vertex by
//! both matrices and passes the previous clip position on as varyings
//! (interpolated perspective-correctly); [`VelocityFragment`] divides it
//! per pixel, maps it to the window and writes the screen-space motion
//! `current - previous` into a [`Surface`](crate::target::Surface) of
//! [`Velocity`]. Draw it after the colour pass on the same depth buffer
//! with `DepthState::new(DepthFunc::LessEqual, false)`: the same geometry
//! through the same pipeline gives the same depths, so exactly the visible
//! surfaces write their motion. Clear the buffer to [`Velocity::ZERO`]
//! first (static background).

use crate::color::{BlendMode, Merge};
use crate::fragment::{Fragment, FragmentShader};
use crate::geometry::MeshVertex;
use crate::math::fixed_point::saturate_i32;
use crate::math::wide::narrow;
use crate::math::{Fx, Mat4, PreparedMat4};
use crate::target::PixelRect;
use crate::vertex::{ClipVertex, VertexShader};

/// Screen-space motion of a pixel over one frame, in 1/16 pixel (12.4
/// fixed point, `±2047` pixels): `x` right, `y` down.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Hash)]
pub struct Velocity {
    /// Motion along x, in 1/16 pixel.
    pub x: i16,
    /// Motion along y (down), in 1/16 pixel.
    pub y: i16,
}

impl Velocity {
    /// No motion.
    pub const ZERO: Self = Self { x: 0, y: 0 };
    /// Fractional bits of the components (4: 1/16 pixel).
    pub const FRAC_BITS: u32 = 4;

    /// The squared length in (1/16 pixel)^2 (at most 2^31, for
    /// `(i16::MIN, i16::MIN)`).
    #[must_use]
    pub const fn length_squared(self) -> u32 {
        let (x, y) = (self.x.unsigned_abs() as u32, self.y.unsigned_abs() as u32);
        x * x + y * y
    }
}

/// A velocity buffer element: fragments replace what is stored (a motion
/// has nothing to blend with).
impl Merge<Velocity> for Velocity {
    #[inline(always)]
    fn merge(dst: &mut Self, src: Velocity, _: BlendMode) {
        *dst = src;
    }
}

/// Transforms mesh vertices by this frame's and the previous frame's
/// model-view-projection matrices; varyings 0..3 are the previous clip
/// `x, y, w`.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct VelocityVertex {
    /// This frame's `P V M`, prepared for every vertex.
    pub mvp: PreparedMat4,
    /// The previous frame's `P V M`, prepared.
    pub previous_mvp: PreparedMat4,
}

impl VelocityVertex {
    /// The shader for this frame's `mvp` and the previous frame's.
    #[must_use]
    pub fn new(mvp: Mat4, previous_mvp: Mat4) -> Self {
        Self { mvp: PreparedMat4::new(mvp), previous_mvp: PreparedMat4::new(previous_mvp) }
    }
}

impl VertexShader<3> for VelocityVertex {
    type Input = MeshVertex;

    #[inline]
    fn shade(&self, v: &MeshVertex) -> ClipVertex<3> {
        let prev = self.previous_mvp.transform_point(v.position);
        ClipVertex::new(self.mvp.transform_point(v.position), [narrow(prev.x), narrow(prev.y), narrow(prev.w)])
    }
}

/// Writes each fragment's motion: its pixel centre minus where the same
/// surface point was in the previous frame, `x_w = x0 + (x/w + 1) W / 2`,
/// `y_w = y0 + (1 - y/w) H / 2` in `viewport` (the frame's rectangle, as
/// the pipeline maps NDC). Points behind the previous camera (`w <= 0`)
/// get no motion; motions saturate at `±2047` pixels.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct VelocityFragment {
    /// The viewport NDC maps to.
    pub viewport: PixelRect,
}

impl FragmentShader<3> for VelocityFragment {
    type Color = Velocity;

    fn shade(&self, f: &Fragment<'_, 3>) -> Option<Velocity> {
        let [x, y, w] = f.varyings.map(|v| v.to_bits() as i64);
        if w <= 0 {
            return Some(Velocity::ZERO);
        }
        let r = &self.viewport;
        // Previous window position in 1/16 pixel, one rounded division:
        // 16 (x0 + W/2) + 8 W x / w.
        let wx = 16 * r.x0() as i64 + 8 * r.width() as i64;
        let wy = 16 * r.y0() as i64 + 8 * r.height() as i64;
        let div = |n: i64| (2 * n + w).div_euclid(2 * w);
        let px = wx + div(8 * r.width() as i64 * x);
        let py = wy - div(8 * r.height() as i64 * y);
        let cx = 16 * f.x as i64 + 8;
        let cy = 16 * f.y as i64 + 8;
        let sat = |v: i64| saturate_i32(v).clamp(-32767, 32767) as i16;
        Some(Velocity { x: sat(cx - px), y: sat(cy - py) })
    }
}

/// The motion of a fragment as pixels (`Fx`), for inspection and tests.
#[must_use]
pub fn to_pixels(v: Velocity) -> (Fx, Fx) {
    (Fx::from_bits((v.x as i32) << 12), Fx::from_bits((v.y as i32) << 12))
}
