//! [`NormalMatrix`]: how normals transform when the model matrix scales
//! non-uniformly.
//!
//! A tangent `t` maps as `M t`; a normal must stay perpendicular to every
//! tangent, `(N n) . (M t) = n . t`, which holds for `N = (M^-1)^T` (the
//! inverse transpose of the upper 3x3; translation does not apply to
//! directions). For a rotation `N = M`; for `scale(2, 1, 1)` a normal along
//! `(1, 1, 0)` tilts towards y instead of towards x.

use crate::math::inv_sqrt::normalize_or_zero;
use crate::math::wide::FX64_FRAC_BITS;
use crate::math::{DVec4, Fx64, Mat4, PreparedMat4, Vec3};

/// The inverse transpose of a model matrix's upper 3x3, scaled by a power of
/// two so its largest entry lies in `[0.5, 1)`: normals are renormalised
/// after transforming, so the scale changes nothing but keeps 16.16
/// precision when the model matrix scales by a large or small factor.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub struct NormalMatrix(PreparedMat4);

impl NormalMatrix {
    /// The identity (for models that only rotate and translate, the normal
    /// matrix equals the rotation: use [`from_model`](Self::from_model)).
    pub const IDENTITY: Self = Self(PreparedMat4::IDENTITY);

    /// The normal matrix of `model`, or `None` when its upper 3x3 is
    /// singular (a scale of zero flattens the object: it has no normals).
    #[must_use]
    pub fn from_model(model: &Mat4) -> Option<Self> {
        let r = model.to_rows();
        let o = Fx64::ZERO;
        let upper = Mat4::from_rows_wide([
            [r[0][0], r[0][1], r[0][2], o],
            [r[1][0], r[1][1], r[1][2], o],
            [r[2][0], r[2][1], r[2][2], o],
            [o, o, o, Fx64::ONE],
        ]);
        let n = upper.try_inverse()?.transpose().to_rows();
        let max =
            (0..3).flat_map(|i| (0..3).map(move |j| (i, j))).map(|(i, j)| n[i][j].to_bits().unsigned_abs()).max()?;
        if max == 0 {
            return None;
        }
        // Shift so the largest entry has its top bit at 2^31 (value in [0.5, 1)).
        let top = 63 - max.leading_zeros() as i32;
        let shift = FX64_FRAC_BITS as i32 - 1 - top;
        let scale = |e: Fx64| {
            let b = e.to_bits();
            Fx64::from_bits(if shift >= 0 { b << shift } else { b >> (-shift) })
        };
        let row = |i: usize| DVec4::new(scale(n[i][0]), scale(n[i][1]), scale(n[i][2]), o);
        Some(Self(PreparedMat4::new(Mat4::from_rows_wide([
            row(0).to_array(),
            row(1).to_array(),
            row(2).to_array(),
            [o, o, o, Fx64::ONE],
        ]))))
    }

    /// `N n`, not normalised.
    #[must_use]
    pub fn transform(&self, n: Vec3) -> Vec3 {
        self.0.transform_vector(n)
    }

    /// `N n / |N n|` (by [`inv_sqrt`](crate::math::inv_sqrt)), zero for a
    /// zero normal.
    #[must_use]
    pub fn transform_normalized(&self, n: Vec3) -> Vec3 {
        normalize_or_zero(self.transform(n))
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::math::inv_sqrt::normalize;
    use crate::math::Fx;

    #[test]
    fn non_uniform_scale_tilts_normals_the_right_way() {
        // The plane x + y = 0 has normal (1, 1, 0)/sqrt 2. Scaled by 2 in x
        // it becomes x/2 + y = 0, normal (1, 2, 0)/sqrt 5 — not M n = (2, 1, 0).
        let m = Mat4::from_scale(Vec3::from_f32(2.0, 1.0, 1.0)) * Mat4::from_translation(Vec3::from_f32(3.0, 4.0, 5.0));
        let nm = NormalMatrix::from_model(&m).unwrap();
        let n = nm.transform_normalized(normalize(Vec3::from_f32(1.0, 1.0, 0.0)).unwrap());
        let e = normalize(Vec3::from_f32(1.0, 2.0, 0.0)).unwrap();
        assert!((n - e).to_array().iter().all(|c| c.to_bits().abs() <= 1), "{n:?} vs {e:?}");
        // Tangents stay perpendicular: t = (1, -1, 0) maps to (2, -1, 0).
        let t = m.transform_vector(Vec3::from_f32(1.0, -1.0, 0.0));
        assert!(n.dot(t).abs() <= Fx::from_bits(2));
    }

    #[test]
    fn rotations_keep_normals_and_scale_is_normalised_away() {
        let r = Mat4::from_rotation_y(crate::math::fx(0.7));
        let nm = NormalMatrix::from_model(&(r * Mat4::from_scale_pow2(8))).unwrap();
        let n = normalize(Vec3::from_f32(0.3, -0.5, 0.8)).unwrap();
        let a = nm.transform_normalized(n);
        let b = r.transform_vector(n);
        assert!((a - b).to_array().iter().all(|c| c.to_bits().abs() <= 2), "{a:?} vs {b:?}");
        assert_eq!(NormalMatrix::from_model(&Mat4::from_scale(Vec3::from_f32(1.0, 0.0, 1.0))), None);
        assert_eq!(NormalMatrix::IDENTITY.transform(Vec3::X), Vec3::X);
    }
}
