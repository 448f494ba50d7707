//! [`Motion`]: objects animated by composed transforms (lecture 2,
//! "rotation about a general line" and "make an object shrink and stay in
//! place"), as functions of the time `t` in `[0, 1]` of a sequence.

use crate::geometry::curves::step_param;
use crate::math::wide::widen;
use crate::math::{Angle, Fx, Mat4, Vec3};

/// The time of frame `k` of a sequence of `frames` frames: `k / (frames -
/// 1)`, exactly 0 for the first and 1 for the last frame (0 for a sequence
/// of one frame).
#[must_use]
pub fn frame_time(k: usize, frames: usize) -> Fx {
    if frames <= 1 {
        return Fx::ZERO;
    }
    step_param(k, frames - 1)
}

/// One animated transform at time `t` (clamped to `[0, 1]`).
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum Motion {
    /// Rotation by `angle * t` about the line through `point` along
    /// `direction`: `A^-1 B^-1 C^-1 R_z C B A` of lecture 2
    /// ([`Mat4::try_from_rotation_about_line`]).
    RotateAboutLine {
        /// A point on the line.
        point: Vec3,
        /// The line's direction (not zero).
        direction: Vec3,
        /// The angle turned by `t = 1`.
        angle: Angle,
    },
    /// Uniform scaling about `centre` from `from` at `t = 0` to `to` at
    /// `t = 1`, linearly: move to the origin, scale, move back
    /// ([`Mat4::from_scale_about`]), so the object shrinks in place.
    ScaleAbout {
        /// The point that stays in place.
        centre: Vec3,
        /// The scale at `t = 0`.
        from: Fx,
        /// The scale at `t = 1`.
        to: Fx,
    },
    /// Translation by `from + t (to - from)`.
    Translate {
        /// The offset at `t = 0`.
        from: Vec3,
        /// The offset at `t = 1`.
        to: Vec3,
    },
}

impl Motion {
    /// The transform at time `t`; `None` for a rotation about a zero
    /// direction.
    #[must_use]
    pub fn at(&self, t: Fx) -> Option<Mat4> {
        let t = t.clamp(Fx::ZERO, Fx::ONE);
        match *self {
            Motion::RotateAboutLine { point, direction, angle } => {
                let a = Angle::from_radians_wide(angle.radians().saturating_mul(widen(t)));
                Mat4::try_from_rotation_about_line(point, direction, a)
            }
            Motion::ScaleAbout { centre, from, to } => {
                let s = from.saturating_add(crate::math::fixed_point::mul(to.saturating_sub(from), t));
                Some(Mat4::from_scale_about(centre, Vec3::new(s, s, s)))
            }
            Motion::Translate { from, to } => Some(Mat4::from_translation(from.lerp(to, t))),
        }
    }

    /// The composition of `motions` at time `t`, the first applied first:
    /// `M_n(t) ... M_2(t) M_1(t)`. `None` if any motion has none.
    #[must_use]
    pub fn compose(motions: &[Motion], t: Fx) -> Option<Mat4> {
        motions.iter().try_fold(Mat4::IDENTITY, |acc, m| Some(m.at(t)? * acc))
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::math::fx;

    fn close(a: Vec3, b: Vec3) -> bool {
        (a - b).length() <= fx(0.001)
    }

    #[test]
    fn motions_at_their_ends_and_composed() {
        assert_eq!((frame_time(0, 5), frame_time(4, 5), frame_time(2, 5)), (Fx::ZERO, Fx::ONE, fx(0.5)));
        assert_eq!(frame_time(3, 1), Fx::ZERO);
        let spin = Motion::RotateAboutLine {
            point: Vec3::from_f32(1.0, 0.0, 0.0),
            direction: Vec3::Z,
            angle: Angle::from_radians(fx(core::f32::consts::PI)),
        };
        let p = Vec3::from_f32(2.0, 0.0, 5.0);
        assert!(close(spin.at(Fx::ZERO).unwrap().transform_point3(p), p));
        // Half a turn about the line x = 1 (along z) takes x = 2 to x = 0.
        assert!(close(spin.at(Fx::ONE).unwrap().transform_point3(p), Vec3::from_f32(0.0, 0.0, 5.0)));
        let shrink = Motion::ScaleAbout { centre: Vec3::from_f32(3.0, 3.0, 3.0), from: Fx::ONE, to: fx(0.5) };
        let m = shrink.at(fx(0.5)).unwrap();
        assert_eq!(m.transform_point3(Vec3::from_f32(3.0, 3.0, 3.0)), Vec3::from_f32(3.0, 3.0, 3.0));
        assert_eq!(m.transform_point3(Vec3::from_f32(7.0, 3.0, 3.0)), Vec3::from_f32(6.0, 3.0, 3.0));
        let slide = Motion::Translate { from: Vec3::ZERO, to: Vec3::from_f32(0.0, 4.0, 0.0) };
        // Shrink first, then slide: the centre moves with the slide only.
        let both = Motion::compose(&[shrink, slide], Fx::ONE).unwrap();
        assert_eq!(both.transform_point3(Vec3::from_f32(3.0, 3.0, 3.0)), Vec3::from_f32(3.0, 7.0, 3.0));
        assert_eq!(Motion::compose(&[], fx(0.3)), Some(Mat4::IDENTITY));
        let bad =
            Motion::RotateAboutLine { point: Vec3::ZERO, direction: Vec3::ZERO, angle: Angle::from_radians(Fx::ONE) };
        assert_eq!(Motion::compose(&[slide, bad], fx(0.3)), None);
    }
}
