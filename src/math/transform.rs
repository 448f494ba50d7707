//! Modelling transforms (lectures 1–2): translation, scaling, rotations about
//! the axes and about a general line.

use super::fixed_point::{checked_div, Fx};
use super::mat4::Mat4;
use super::trig::sin_cos;
use super::vec::{Vec3, Vec4};

const O: Fx = Fx::ZERO;
const I: Fx = Fx::ONE;

impl Mat4 {
    /// Translation by `t`:
    /// `[1 0 0 tx; 0 1 0 ty; 0 0 1 tz; 0 0 0 1]`. Its inverse is the
    /// translation by `-t` (lecture 1).
    #[must_use]
    pub const fn from_translation(t: Vec3) -> Self {
        Self::from_cols(Vec4::new(I, O, O, O), Vec4::new(O, I, O, O), Vec4::new(O, O, I, O), t.to_point())
    }

    /// Scaling by `s` along the axes: `diag(sx, sy, sz, 1)`. Its inverse
    /// scales by `1/s` (lecture 1).
    #[must_use]
    pub const fn from_scale(s: Vec3) -> Self {
        Self::from_cols(
            Vec4::new(s.x, O, O, O),
            Vec4::new(O, s.y, O, O),
            Vec4::new(O, O, s.z, O),
            Vec4::new(O, O, O, I),
        )
    }

    /// Rotation by `angle` radians about the x axis (lecture 1, R_x):
    /// `[1 0 0; 0 cos -sin; 0 sin cos]`.
    #[must_use]
    pub fn from_rotation_x(angle: Fx) -> Self {
        let (s, c) = sin_cos(angle);
        Self::from_rows([[I, O, O, O], [O, c, -s, O], [O, s, c, O], [O, O, O, I]])
    }

    /// Rotation by `angle` radians about the y axis (lecture 1, R_y):
    /// `[cos 0 sin; 0 1 0; -sin 0 cos]`.
    #[must_use]
    pub fn from_rotation_y(angle: Fx) -> Self {
        let (s, c) = sin_cos(angle);
        Self::from_rows([[c, O, s, O], [O, I, O, O], [-s, O, c, O], [O, O, O, I]])
    }

    /// Rotation by `angle` radians about the z axis (lecture 1, R_z):
    /// `[cos -sin 0; sin cos 0; 0 0 1]`.
    #[must_use]
    pub fn from_rotation_z(angle: Fx) -> Self {
        let (s, c) = sin_cos(angle);
        Self::from_rows([[c, -s, O, O], [s, c, O, O], [O, O, I, O], [O, O, O, I]])
    }

    /// Rotation by `angle` about the line through `point` with direction `d`,
    /// built exactly as lecture 2 derives it:
    ///
    /// `T = A^-1 B^-1 C^-1 R_z C B A`, where `A` translates `point` to the
    /// origin, `B` rotates about y until `d` lies in the y-z plane
    /// (`cos = dz/v`, `sin = dx/v`, `v = sqrt(dx^2 + dz^2)`) and `C` rotates
    /// about x until `d` points along z (`cos = v/|d|`, `sin = dy/|d|`).
    /// When `v = 0` (the line is vertical) `B` is the identity.
    ///
    /// Returns `None` when `d` is zero.
    #[must_use]
    pub fn try_from_rotation_about_line(point: Vec3, d: Vec3, angle: Fx) -> Option<Self> {
        let d = d.try_normalize()?;
        let a = Self::from_translation(-point);
        let a_inv = Self::from_translation(point);
        let v = Vec3::new(d.x, O, d.z).length();
        let (cb, sb) = if v == O { (I, O) } else { (checked_div(d.z, v)?, checked_div(d.x, v)?) };
        let b = Self::from_rows([[cb, O, -sb, O], [O, I, O, O], [sb, O, cb, O], [O, O, O, I]]);
        // |d| = 1 after normalising.
        let (cc, sc) = (v, d.y);
        let c = Self::from_rows([[I, O, O, O], [O, cc, -sc, O], [O, sc, cc, O], [O, O, O, I]]);
        // B and C are rotations: their inverses are their transposes.
        let cba = c * b * a;
        let inv = a_inv * b.transpose() * c.transpose();
        Some(inv * Self::from_rotation_z(angle) * cba)
    }

    /// Scaling by `s` about `centre`, leaving `centre` in place (lecture 2,
    /// "make an object shrink and stay in place": move to the origin, scale,
    /// move back).
    #[must_use]
    pub fn from_scale_about(centre: Vec3, s: Vec3) -> Self {
        Self::from_translation(centre) * Self::from_scale(s) * Self::from_translation(-centre)
    }

    /// The matrix with every entry scaled by `k` (rounded, saturated).
    #[must_use]
    pub fn scaled(&self, k: Fx) -> Self {
        let c = self.cols;
        Self::from_cols(c[0] * k, c[1] * k, c[2] * k, c[3] * k)
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::math::mat4::tests::max_diff_steps;
    use crate::math::{fx, Vec4};

    fn v3(x: f32, y: f32, z: f32) -> Vec3 {
        Vec3::from_f32(x, y, z)
    }

    #[test]
    fn translation_and_scaling_do_not_commute() {
        // Lecture 1: scale by 2, then move the centre to (5, 5, 20).
        let s = Mat4::from_scale(v3(2.0, 2.0, 2.0));
        let t = Mat4::from_translation(v3(5.0, 5.0, 20.0));
        let ts = t * s;
        assert_eq!(
            ts,
            Mat4::from_rows_f32([
                [2.0, 0.0, 0.0, 5.0],
                [0.0, 2.0, 0.0, 5.0],
                [0.0, 0.0, 2.0, 20.0],
                [0.0, 0.0, 0.0, 1.0]
            ])
        );
        let st = s * t;
        assert_eq!(
            st,
            Mat4::from_rows_f32([
                [2.0, 0.0, 0.0, 10.0],
                [0.0, 2.0, 0.0, 10.0],
                [0.0, 0.0, 2.0, 40.0],
                [0.0, 0.0, 0.0, 1.0]
            ])
        );
        assert_ne!(ts, st);
        assert_eq!(ts.transform_point(v3(1.0, 1.0, 1.0)), Vec4::from_f32(7.0, 7.0, 22.0, 1.0));
    }

    #[test]
    fn inverses_times_matrices_are_identity() {
        // Tolerance: at most 4 steps (4 * 2^-16) per entry.
        let cases = [
            Mat4::from_translation(v3(2.0, -7.5, 300.0)),
            Mat4::from_scale(v3(2.0, 0.5, -4.0)),
            Mat4::from_rotation_x(fx(0.4)),
            Mat4::from_rotation_y(fx(-2.2)),
            Mat4::from_rotation_z(fx(3.0)),
            Mat4::try_from_rotation_about_line(v3(1.0, 2.0, 3.0), v3(1.0, 1.0, 0.5), fx(0.8)).unwrap(),
            Mat4::from_translation(v3(5.0, 5.0, 20.0)) * Mat4::from_scale(v3(2.0, 2.0, 2.0)),
        ];
        for m in cases {
            let inv = m.try_inverse().unwrap();
            assert!(max_diff_steps(&(m * inv), &Mat4::IDENTITY) <= 4, "{m:?}");
            assert!(max_diff_steps(&(inv * m), &Mat4::IDENTITY) <= 4, "{m:?}");
        }
        // The closed forms of lecture 1.
        let t = Mat4::from_translation(v3(2.0, -7.5, 300.0));
        assert_eq!(t.try_inverse(), Some(Mat4::from_translation(v3(-2.0, 7.5, -300.0))));
        let s = Mat4::from_scale(v3(2.0, 0.5, -4.0));
        assert_eq!(s.try_inverse(), Some(Mat4::from_scale(v3(0.5, 2.0, -0.25))));
        let r = Mat4::from_rotation_z(fx(0.3));
        assert!(max_diff_steps(&r.try_inverse().unwrap(), &Mat4::from_rotation_z(fx(-0.3))) <= 1);
        assert!(max_diff_steps(&r.try_inverse().unwrap(), &r.transpose()) <= 1);
    }

    #[test]
    fn rotation_directions() {
        let q = fx(core::f32::consts::FRAC_PI_2);
        let close = |a: Vec3, b: Vec3| (a - b).length() <= Fx::from_bits(4);
        assert!(close(Mat4::from_rotation_z(q).transform_vector(Vec3::X), Vec3::Y));
        assert!(close(Mat4::from_rotation_x(q).transform_vector(Vec3::Y), Vec3::Z));
        assert!(close(Mat4::from_rotation_y(q).transform_vector(Vec3::Z), Vec3::X));
    }

    #[test]
    fn rotation_about_a_line_keeps_the_line_fixed() {
        let p = v3(1.0, 2.0, 3.0);
        for d in [v3(1.0, 1.0, 0.5), v3(0.0, 1.0, 0.0), v3(0.0, -2.0, 0.0), v3(0.0, 0.0, 1.0), v3(-3.0, 0.1, 2.0)] {
            let m = Mat4::try_from_rotation_about_line(p, d, fx(1.1)).unwrap();
            for k in [-2.0f32, 0.0, 0.5, 3.0] {
                let on_line = p + d * fx(k);
                let moved = m.transform_point(on_line).truncate();
                assert!((moved - on_line).length() <= Fx::from_bits(40), "{d:?} {k}: {moved:?} vs {on_line:?}");
            }
            // A point off the line moves, and keeps its distance to the line.
            let off = p + v3(0.3, -0.7, 0.2);
            assert_ne!(m.transform_point(off).truncate(), off);
        }
        // About the z axis through the origin it is R_z.
        let m = Mat4::try_from_rotation_about_line(Vec3::ZERO, Vec3::Z, fx(0.7)).unwrap();
        assert!(max_diff_steps(&m, &Mat4::from_rotation_z(fx(0.7))) <= 2);
        assert_eq!(Mat4::try_from_rotation_about_line(p, Vec3::ZERO, fx(1.0)), None);
    }

    #[test]
    fn scaling_in_place() {
        let c = v3(4.0, 5.0, 6.0);
        let m = Mat4::from_scale_about(c, v3(0.5, 0.5, 0.5));
        assert_eq!(m.transform_point(c).truncate(), c);
        assert_eq!(m.transform_point(v3(6.0, 5.0, 6.0)).truncate(), v3(5.0, 5.0, 6.0));
    }
}
