//! [`PreparedMat4`]: a [`Mat4`] set up once for transforming many vectors
//! (a vertex shader's per-draw matrices).

use super::mat4::Mat4;
use super::vec::{Vec3, Vec4};
use super::wide::{narrow, DVec4, Fx64};
#[cfg(target_pointer_width = "64")]
use super::wide_mul::mat_vec_shr16_i128;
#[cfg(not(target_pointer_width = "64"))]
use super::wide_mul::{entries_narrow, mat_vec_shr16_narrow_smlal, split_rows, SplitRows};
use super::Fx;

/// A matrix with the range of its entries checked once, for transforming
/// many vectors: every product equals [`Mat4::mul_vec4`] and
/// [`Mat4::transform_vector`] bit for bit.
///
/// On 32-bit targets a [`Mat4`] product checks all sixteen entries on every
/// call, because the fast 32x32-bit multiply-accumulate form is exact only
/// for entries below 2^30 in magnitude (any ordinary transform) and for
/// coordinates up to 16384; a `PreparedMat4` checks the entries when it is
/// made and only the vector per call, and it keeps each entry split into
/// the two signed words the multiply-accumulates take (measured on the
/// Cortex-M4: about 170 and 13 instructions fewer per vertex of the lit
/// benchmark sphere, which applies two matrices). Other matrices and
/// coordinates take the exact general path, as with `Mat4`. On 64-bit hosts
/// the two are the same code.
///
/// ```
/// use fixel::math::{Mat4, PreparedMat4, Vec4, fx};
///
/// let m = Mat4::from_translation(fixel::math::Vec3::new(fx(1.0), fx(2.0), fx(3.0)));
/// let p = PreparedMat4::new(m);
/// let v = Vec4::new(fx(0.5), fx(0.25), fx(-1.0), fx(1.0));
/// assert_eq!(p.mul_vec4(v), m.mul_vec4(v));
/// ```
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub struct PreparedMat4 {
    m: Mat4,
    /// The entries split for the 32-bit products (derived from `m`; 64-bit
    /// targets have neither this nor `narrow`: their products are `i128`).
    #[cfg(not(target_pointer_width = "64"))]
    split: SplitRows,
    /// Every entry's integer part is in [-2^30, 2^30).
    #[cfg(not(target_pointer_width = "64"))]
    narrow: bool,
}

impl PreparedMat4 {
    /// The identity, prepared.
    pub const IDENTITY: Self = Self {
        m: Mat4::IDENTITY,
        #[cfg(not(target_pointer_width = "64"))]
        split: split_rows(&Mat4::IDENTITY),
        #[cfg(not(target_pointer_width = "64"))]
        narrow: true,
    };

    /// Prepares `m`.
    #[must_use]
    pub fn new(m: Mat4) -> Self {
        Self {
            m,
            #[cfg(not(target_pointer_width = "64"))]
            split: split_rows(&m),
            #[cfg(not(target_pointer_width = "64"))]
            narrow: entries_narrow(&m),
        }
    }

    /// The matrix.
    #[must_use]
    pub const fn matrix(&self) -> &Mat4 {
        &self.m
    }

    /// The first `R` rows of `M b` for raw 16.16 `b` (see
    /// `wide_mul::mat_vec_shr16`): `i128` rows on 64-bit targets, the split
    /// rows with only `b` checked elsewhere.
    #[inline(always)]
    fn rows<const R: usize>(&self, b: [i32; 4]) -> [i64; R] {
        #[cfg(target_pointer_width = "64")]
        return mat_vec_shr16_i128(&self.m, b);
        #[cfg(not(target_pointer_width = "64"))]
        return mat_vec_shr16_narrow_smlal(&self.m, &self.split, self.narrow, b);
    }

    /// `M * v`, equal to [`Mat4::mul_vec4`].
    #[inline]
    #[must_use]
    pub fn mul_vec4(&self, v: Vec4) -> DVec4 {
        let [x, y, z, w] = self.rows(v.to_array().map(Fx::to_bits)).map(Fx64::from_bits);
        DVec4::new(x, y, z, w)
    }

    /// The point `(x, y, z, 1)` transformed, equal to
    /// [`Mat4::transform_point`].
    #[inline]
    #[must_use]
    pub fn transform_point(&self, p: Vec3) -> DVec4 {
        self.mul_vec4(p.to_point())
    }

    /// The point transformed with `x, y, z` narrowed to a [`Vec3`] (for
    /// affine matrices), equal to [`Mat4::transform_point3`].
    #[inline]
    #[must_use]
    pub fn transform_point3(&self, p: Vec3) -> Vec3 {
        self.transform_point(p).truncate()
    }

    /// The direction `(x, y, z, 0)` transformed and narrowed, equal to
    /// [`Mat4::transform_vector`].
    #[inline]
    #[must_use]
    pub fn transform_vector(&self, v: Vec3) -> Vec3 {
        let b = v.to_direction().to_array().map(Fx::to_bits);
        let [x, y, z] = self.rows(b).map(|c| narrow(Fx64::from_bits(c)));
        Vec3::new(x, y, z)
    }
}

impl From<Mat4> for PreparedMat4 {
    fn from(m: Mat4) -> Self {
        Self::new(m)
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::math::fx;

    /// Prepared products equal the matrix's own on ordinary and on
    /// out-of-range matrices and vectors (the 32-bit kernels are checked
    /// against `i128` in `wide_mul`'s tests).
    #[test]
    fn prepared_products_equal_the_matrix() {
        let mut s = 0x1234_5678_9abc_def1u64;
        let mut rnd = move || {
            s ^= s << 13;
            s ^= s >> 7;
            s ^= s << 17;
            s
        };
        for n in 0..2000 {
            let scale = [20, 34, 40, 62, 63][n % 5];
            let rows = [[0i64; 4]; 4].map(|r| r.map(|_| (rnd() as i64) >> (63 - scale)));
            let m = Mat4::from_rows_wide(rows.map(|r| r.map(Fx64::from_bits)));
            let p = PreparedMat4::new(m);
            let mut c = |_: usize| Fx::from_bits((rnd() as i32) >> [1, 6, 12][n % 3]);
            let v = Vec4::new(c(0), c(1), c(2), c(3));
            assert_eq!(p.mul_vec4(v), m.mul_vec4(v), "{m:?} {v:?}");
            let d = Vec3::new(c(0), c(1), c(2));
            assert_eq!(p.transform_vector(d), m.transform_vector(d), "{m:?} {d:?}");
            assert_eq!(p.transform_point(d), m.transform_point(d), "{m:?} {d:?}");
            assert_eq!(p.transform_point3(d), m.transform_point3(d), "{m:?} {d:?}");
            assert_eq!(p.matrix(), &m);
        }
        assert_eq!(PreparedMat4::IDENTITY, PreparedMat4::new(Mat4::IDENTITY));
        let r = Mat4::from_rotation_y(crate::math::Angle::from_degrees(fx(30.0)));
        let v = Vec4::new(fx(1.0), fx(0.0), fx(0.0), fx(1.0));
        assert_eq!(PreparedMat4::from(r).mul_vec4(v), r.mul_vec4(v));
    }
}
