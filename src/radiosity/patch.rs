//! [`Patch`]: a piece of surface with constant radiosity (lecture 14,
//! "divide the scene into patches").

use crate::color::RgbFx;
use crate::math::fixed_point::saturate_i32;
use crate::math::inv_sqrt::normalize;
use crate::math::{Fx, Vec3};
use crate::raytrace::exact::cross_wide;
use crate::raytrace::normalize_wide;

/// A planar quadrilateral patch `c0 c1 c2 c3`, counter-clockwise seen from
/// the side its normal points to, with its area, reflectance `R_i` and
/// emission `E_i` per RGB channel ("the radiosity values are wavelength
/// dependent").
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub struct Patch {
    /// The corners, counter-clockwise around the normal.
    pub corners: [Vec3; 4],
    /// The unit normal (the emitting and receiving side).
    pub normal: Vec3,
    /// `|A_i|`, in squared scene units.
    pub area: Fx,
    /// `R_i` per channel, in `[0, 1)` for a convergent solution.
    pub reflectance: RgbFx,
    /// `E_i` per channel: energy emitted per unit area.
    pub emission: RgbFx,
}

impl Patch {
    /// A patch from its corners (counter-clockwise around the front side);
    /// the area is that of the two triangles `c0 c1 c2` and `c0 c2 c3`,
    /// formed exactly in 32.32 and rounded once, so it saturates above
    /// 32767 square units.
    #[must_use]
    pub fn new(corners: [Vec3; 4], reflectance: RgbFx, emission: RgbFx) -> Self {
        let [a, b, c, d] = corners;
        let t1 = cross_wide(b - a, c - a);
        let t2 = cross_wide(c - a, d - a);
        let sum = [t1[0].saturating_add(t2[0]), t1[1].saturating_add(t2[1]), t1[2].saturating_add(t2[2])];
        let normal = normalize_wide(&sum).unwrap_or(Vec3::Y);
        // |sum| / 2 in 32.32, via the unit normal: n . sum.
        let dot = normal.x.to_bits() as i128 * sum[0] as i128
            + normal.y.to_bits() as i128 * sum[1] as i128
            + normal.z.to_bits() as i128 * sum[2] as i128; // 48 fractional bits
        let area = Fx::from_bits(saturate_i32((dot >> 33) as i64));
        Self { corners, normal: normalize(normal).unwrap_or(normal), area, reflectance, emission }
    }

    /// The centre (mean of the corners), where the hemicube is placed.
    #[must_use]
    pub fn centre(&self) -> Vec3 {
        let s = |f: fn(&Vec3) -> Fx| {
            let t: i64 = self.corners.iter().map(|c| f(c).to_bits() as i64).sum();
            Fx::from_bits(saturate_i32((t + 2) >> 2))
        };
        Vec3::new(s(|v| v.x), s(|v| v.y), s(|v| v.z))
    }
}
