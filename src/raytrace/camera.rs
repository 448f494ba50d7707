//! [`Camera`]: primary rays from the same view-projection matrix the
//! rasterizer draws with, so a scene lines up pixel for pixel either way.

use super::Ray;
use crate::math::wide::{div_shift_round, saturate_i64};
use crate::math::{DVec3, DVec4, Fx, Fx64, Mat4};
use crate::target::PixelRect;
use crate::Error;

/// Casts the primary ray through a window position (lecture 11,
/// "Ray tracing: primary rays"; `d = (p_0 - p_v) / |p_0 - p_v|`).
///
/// The window position is mapped to NDC exactly as the rasterizer's
/// viewport does (`x_ndc = 2 (x - x0) / width - 1`, `y_ndc = 1 - 2 (y - y0)
/// / height`, window y down), and the inverse of `projection * view` takes
/// `(x_ndc, y_ndc, -1, 1)` and `(x_ndc, y_ndc, 1, 1)` to the points on the
/// near and far planes. The ray starts on the near plane (what the
/// rasterizer clips away in front of it is not seen either) and points
/// towards the far one. Works for perspective and orthographic
/// projections, with the OpenGL depth range `[-1, 1]`. The division by `w`
/// and the normalisation are done in 32.32, so the direction is accurate
/// to one 16.16 step even with a far plane thousands of units away.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Camera {
    inverse: Mat4,
    viewport: PixelRect,
}

/// `(x/w, y/w, z/w)` in 32.32 (both operands 32.32: the quotient is shifted
/// up by 32 bits), or `None` when `w = 0`.
fn cartesian(p: DVec4) -> Option<DVec3> {
    let w = p.w.to_bits() as i128;
    let q = |c: Fx64| div_shift_round(c.to_bits() as i128, w, 32).map(|v| Fx64::from_bits(saturate_i64(v)));
    Some(DVec3::new(q(p.x)?, q(p.y)?, q(p.z)?))
}

impl Camera {
    /// A camera for `view_projection = projection * view` rendering into
    /// `viewport` (the rectangle NDC maps to, as for the rasterizer's
    /// [`Pipeline::viewport`](crate::pipeline::Pipeline::viewport)).
    /// [`Error::SingularMatrix`] when the matrix has no inverse.
    pub fn new(view_projection: &Mat4, viewport: PixelRect) -> Result<Self, Error> {
        let inverse = view_projection.try_inverse().ok_or(Error::SingularMatrix)?;
        if viewport.is_empty() {
            return Err(Error::InvalidRect);
        }
        Ok(Self { inverse, viewport })
    }

    /// The viewport.
    #[must_use]
    pub fn viewport(&self) -> PixelRect {
        self.viewport
    }

    /// The ray through window position `(x, y)` (pixels, frame
    /// coordinates, 16.16), or `None` if the matrix maps it to infinity.
    #[must_use]
    pub fn ray_through(&self, x: Fx, y: Fx) -> Option<Ray> {
        let (w, h) = (self.viewport.width() as i64, self.viewport.height() as i64);
        let dx = x.to_bits() as i64 - ((self.viewport.x0() as i64) << 16);
        let dy = y.to_bits() as i64 - ((self.viewport.y0() as i64) << 16);
        // 2 dx / width - 1 in 32.32 (dx has 16 fractional bits).
        let xn = Fx64::from_bits((dx << 17) / w - (1 << 32));
        let yn = Fx64::from_bits((1 << 32) - (dy << 17) / h);
        let at = |z: Fx64| cartesian(self.inverse.mul_dvec4(DVec4::new(xn, yn, z, Fx64::ONE)));
        let near = at(-Fx64::ONE)?;
        let far = at(Fx64::ONE)?;
        let dir = (far - near).try_normalize()?.to_vec3();
        Some(Ray::from_unit(near.to_vec3(), dir))
    }

    /// The ray through the centre `(x + 0.5, y + 0.5)` of pixel `(x, y)`,
    /// where the rasterizer samples coverage.
    #[must_use]
    pub fn primary(&self, x: i32, y: i32) -> Option<Ray> {
        let c = |v: i32| Fx::from_bits(v.saturating_mul(1 << 16).saturating_add(1 << 15));
        self.ray_through(c(x), c(y))
    }
}
