//! Modelling transforms (lectures 1–2): translation, scaling, rotations about
//! the axes and about a general line.

use super::angle::Angle;
use super::mat4::Mat4;
use super::vec::Vec3;
use super::wide::{div_shift_round, isqrt_u128, saturate_i64, widen, DVec3, DVec4, Fx64, FX64_FRAC_BITS};

const O: Fx64 = Fx64::ZERO;
const I: Fx64 = Fx64::ONE;

impl Mat4 {
    /// Translation by `t`:
    /// `[1 0 0 tx; 0 1 0 ty; 0 0 1 tz; 0 0 0 1]`. Its inverse is the
    /// translation by `-t` (lecture 1).
    #[must_use]
    pub const fn from_translation(t: Vec3) -> Self {
        Self::from_translation_wide(DVec3::from_vec3(t))
    }

    /// Translation by a wide vector.
    #[must_use]
    pub const fn from_translation_wide(t: DVec3) -> Self {
        Self::from_cols(
            DVec4::new(I, O, O, O),
            DVec4::new(O, I, O, O),
            DVec4::new(O, O, I, O),
            DVec4::new(t.x, t.y, t.z, I),
        )
    }

    /// Scaling by `s` along the axes: `diag(sx, sy, sz, 1)`. Its inverse
    /// scales by `1/s` (lecture 1).
    #[must_use]
    pub const fn from_scale(s: Vec3) -> Self {
        Self::from_cols(
            DVec4::new(widen(s.x), O, O, O),
            DVec4::new(O, widen(s.y), O, O),
            DVec4::new(O, O, widen(s.z), O),
            DVec4::new(O, O, O, I),
        )
    }

    /// Uniform scaling by `2^-k` (exact), e.g. to undo the scale of a mesh
    /// stored at higher precision.
    #[must_use]
    pub const fn from_scale_pow2(k: u32) -> Self {
        let s = Fx64::from_bits(1i64 << (FX64_FRAC_BITS - if k > 32 { 32 } else { k }));
        Self::from_cols(DVec4::new(s, O, O, O), DVec4::new(O, s, O, O), DVec4::new(O, O, s, O), DVec4::new(O, O, O, I))
    }

    /// Rotation by `angle` about the x axis (lecture 1, R_x):
    /// `[1 0 0; 0 cos -sin; 0 sin cos]`.
    #[must_use]
    pub fn from_rotation_x(angle: impl Into<Angle>) -> Self {
        let (s, c) = angle.into().sin_cos();
        Self::from_rows_wide([[I, O, O, O], [O, c, -s, O], [O, s, c, O], [O, O, O, I]])
    }

    /// Rotation by `angle` about the y axis (lecture 1, R_y):
    /// `[cos 0 sin; 0 1 0; -sin 0 cos]`.
    #[must_use]
    pub fn from_rotation_y(angle: impl Into<Angle>) -> Self {
        let (s, c) = angle.into().sin_cos();
        Self::from_rows_wide([[c, O, s, O], [O, I, O, O], [-s, O, c, O], [O, O, O, I]])
    }

    /// Rotation by `angle` about the z axis (lecture 1, R_z):
    /// `[cos -sin 0; sin cos 0; 0 0 1]`.
    #[must_use]
    pub fn from_rotation_z(angle: impl Into<Angle>) -> Self {
        let (s, c) = angle.into().sin_cos();
        Self::from_rows_wide([[c, -s, O, O], [s, c, O, O], [O, O, I, O], [O, O, O, I]])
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
    pub fn try_from_rotation_about_line(point: Vec3, d: Vec3, angle: impl Into<Angle>) -> Option<Self> {
        let d = DVec3::from_vec3(d).try_normalize()?;
        let p = DVec3::from_vec3(point);
        let a = Self::from_translation_wide(-p);
        let a_inv = Self::from_translation_wide(p);
        let (dx, dz) = (d.x.to_bits() as i128, d.z.to_bits() as i128);
        let v_raw = isqrt_u128((dx * dx + dz * dz) as u128) as i128; // 32 fractional bits
        let ratio = |n: i128| -> Option<Fx64> {
            Some(Fx64::from_bits(saturate_i64(div_shift_round(n, v_raw, FX64_FRAC_BITS)?)))
        };
        let (cb, sb) = if v_raw == 0 { (I, O) } else { (ratio(dz)?, ratio(dx)?) };
        let b = Self::from_rows_wide([[cb, O, -sb, O], [O, I, O, O], [sb, O, cb, O], [O, O, O, I]]);
        // |d| = 1 after normalising.
        let (cc, sc) = (Fx64::from_bits(v_raw as i64), d.y);
        let c = Self::from_rows_wide([[I, O, O, O], [O, cc, -sc, O], [O, sc, cc, O], [O, O, O, I]]);
        // B and C are rotations: their inverses are their transposes.
        Some(a_inv * b.transpose() * c.transpose() * Self::from_rotation_z(angle) * c * b * a)
    }

    /// Scaling by `s` about `centre`, leaving `centre` in place (lecture 2,
    /// "make an object shrink and stay in place": move to the origin, scale,
    /// move back).
    #[must_use]
    pub fn from_scale_about(centre: Vec3, s: Vec3) -> Self {
        Self::from_translation(centre) * Self::from_scale(s) * Self::from_translation(-centre)
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::math::mat4::tests::max_diff;
    use crate::math::{fx, Fx, Vec4};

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
        assert_eq!(ts.transform_point(v3(1.0, 1.0, 1.0)).to_vec4(), Vec4::from_f32(7.0, 7.0, 22.0, 1.0));
    }

    #[test]
    fn inverses_times_matrices_are_identity() {
        // Tolerance: at most 16 units of 2^-32 (about 4e-9) per entry.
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
            assert!(max_diff(&(m * inv), &Mat4::IDENTITY) <= 16, "{m:?}: {}", max_diff(&(m * inv), &Mat4::IDENTITY));
            assert!(max_diff(&(inv * m), &Mat4::IDENTITY) <= 16, "{m:?}");
        }
        // The closed forms of lecture 1.
        let t = Mat4::from_translation(v3(2.0, -7.5, 300.0));
        assert_eq!(t.try_inverse(), Some(Mat4::from_translation(v3(-2.0, 7.5, -300.0))));
        let s = Mat4::from_scale(v3(2.0, 0.5, -4.0));
        assert_eq!(s.try_inverse(), Some(Mat4::from_scale(v3(0.5, 2.0, -0.25))));
        let r = Mat4::from_rotation_z(fx(0.3));
        assert!(max_diff(&r.try_inverse().unwrap(), &Mat4::from_rotation_z(fx(-0.3))) <= 16);
        assert!(max_diff(&r.try_inverse().unwrap(), &r.transpose()) <= 16);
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
                let moved = m.transform_point3(on_line);
                assert!((moved - on_line).length() <= Fx::from_bits(2), "{d:?} {k}: {moved:?} vs {on_line:?}");
            }
            let off = p + v3(0.3, -0.7, 0.2);
            assert_ne!(m.transform_point3(off), off);
        }
        let m = Mat4::try_from_rotation_about_line(Vec3::ZERO, Vec3::Z, fx(0.7)).unwrap();
        assert!(max_diff(&m, &Mat4::from_rotation_z(fx(0.7))) <= 16);
        assert_eq!(Mat4::try_from_rotation_about_line(p, Vec3::ZERO, fx(1.0)), None);
    }

    #[test]
    fn scaling_in_place() {
        let c = v3(4.0, 5.0, 6.0);
        let m = Mat4::from_scale_about(c, v3(0.5, 0.5, 0.5));
        assert_eq!(m.transform_point3(c), c);
        assert_eq!(m.transform_point3(v3(6.0, 5.0, 6.0)), v3(5.0, 5.0, 6.0));
        assert_eq!(Mat4::from_scale_pow2(8).transform_point3(v3(256.0, -512.0, 1.0)), v3(1.0, -2.0, 1.0 / 256.0));
    }
}
