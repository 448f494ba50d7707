//! [`Transform`]: a node's local placement as translation, rotation and
//! scale, composed as lectures 1–2 compose them.

use crate::math::{Angle, Fx, Mat4, Vec3};

/// A local transform `T * R * S` (lectures 1–2): scale about the local
/// origin first, then rotate about it, then translate — so an instance keeps
/// its shape and orientation wherever it is placed and however large.
///
/// `rotation` is usually a rotation matrix ([`Mat4::from_rotation_y`], a
/// product of axis rotations); any affine matrix works there, applied
/// between the scale and the translation — e.g. an animated
/// [`Motion`](crate::anim::Motion) such as a rotation about a line that
/// misses the local origin, or a scaling about a point.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub struct Transform {
    /// Where the local origin goes in the parent's space.
    pub translation: Vec3,
    /// The orientation (or any affine matrix, see above).
    pub rotation: Mat4,
    /// Scale factors along the local axes.
    pub scale: Vec3,
}

impl Default for Transform {
    fn default() -> Self {
        Self::IDENTITY
    }
}

impl Transform {
    /// No translation, rotation or scaling.
    pub const IDENTITY: Self =
        Self { translation: Vec3::ZERO, rotation: Mat4::IDENTITY, scale: Vec3::new(Fx::ONE, Fx::ONE, Fx::ONE) };

    /// A translation.
    #[must_use]
    pub const fn from_translation(t: Vec3) -> Self {
        Self { translation: t, ..Self::IDENTITY }
    }

    /// With the given translation.
    #[must_use]
    pub const fn with_translation(mut self, t: Vec3) -> Self {
        self.translation = t;
        self
    }

    /// With the given rotation matrix.
    #[must_use]
    pub const fn with_rotation(mut self, r: Mat4) -> Self {
        self.rotation = r;
        self
    }

    /// With a rotation about the y axis.
    #[must_use]
    pub fn with_rotation_y(self, angle: impl Into<Angle>) -> Self {
        self.with_rotation(Mat4::from_rotation_y(angle))
    }

    /// With the given scale factors.
    #[must_use]
    pub const fn with_scale(mut self, s: Vec3) -> Self {
        self.scale = s;
        self
    }

    /// With a uniform scale.
    #[must_use]
    pub const fn with_uniform_scale(self, s: Fx) -> Self {
        self.with_scale(Vec3::new(s, s, s))
    }

    /// The matrix `T * R * S`.
    #[must_use]
    pub fn matrix(&self) -> Mat4 {
        Mat4::from_translation(self.translation) * self.rotation * Mat4::from_scale(self.scale)
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::math::fx;

    #[test]
    fn scale_then_rotate_then_translate() {
        let t = Transform::from_translation(Vec3::from_f32(5.0, 0.0, 0.0))
            .with_rotation(Mat4::from_rotation_z(fx(core::f32::consts::FRAC_PI_2)))
            .with_uniform_scale(fx(2.0));
        // x -> 2x (scale) -> 2y (rotate) -> (5, 2, 0) (translate).
        let p = t.matrix().transform_point3(Vec3::X);
        assert!((p - Vec3::from_f32(5.0, 2.0, 0.0)).length() <= fx(0.0001), "{p:?}");
        assert_eq!(Transform::default().matrix(), Mat4::IDENTITY);
    }
}
