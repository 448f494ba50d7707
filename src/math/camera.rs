//! Viewing transforms (lecture 2): from a viewpoint and a view direction with
//! the vertical kept up, and OpenGL's `look_at`.
//!
//! Two conventions, stated on each function:
//! - **Notes (left-handed)**: the canonical view of lectures 1–2 looks along
//!   `+z` with `y` up and `x` right; [`Mat4::try_view_from_direction`] builds
//!   it and pairs with the `_lh` projections.
//! - **OpenGL (right-handed)**: eye space looks along `-z` with `y` up;
//!   [`Mat4::try_look_at_rh`] builds it and pairs with the `_rh` projections.
//!
//! The bases are built in [`Fx64`] so the rotation keeps 30 significant bits.

use super::fixed_point::round_shift_i128;
use super::mat4::Mat4;
use super::vec::Vec3;
use super::wide::{saturate_i64, DVec3, DVec4, Fx64, FX64_FRAC_BITS};

impl Mat4 {
    /// The viewing transform of lecture 2 for a viewpoint `c` and a view
    /// direction `d`, keeping the vertical up (left-handed: the result looks
    /// along `+z`, `y` up).
    ///
    /// `w = d/|d|`; the horizontal `p = (dz, 0, -dx)` gives `u = p/|p|`; the
    /// vertical `q` with `q_y = 1`, `p.q = 0` and `p x q = d` is
    /// `q = (-dx dy / v^2, 1, -dz dy / v^2)` with `v^2 = dx^2 + dz^2`, and
    /// `v = q/|q|`. The matrix has rows `(u, -C.u)`, `(v, -C.v)`,
    /// `(w, -C.w)`, `(0, 0, 0, 1)`.
    ///
    /// Returns `None` when `d` is zero or vertical (the horizontal is then
    /// undefined, as in the notes).
    #[must_use]
    pub fn try_view_from_direction(c: Vec3, d: Vec3) -> Option<Self> {
        let w = DVec3::from_vec3(d).try_normalize()?;
        let u = DVec3::new(w.z, Fx64::ZERO, -w.x).try_normalize()?;
        // q scaled by v^2: (-dx dy, dx^2 + dz^2, -dz dy).
        let m = |a: Fx64, b: Fx64| a.to_bits() as i128 * b.to_bits() as i128;
        let n = |v: i128| Fx64::from_bits(saturate_i64(round_shift_i128(v, FX64_FRAC_BITS)));
        let q = DVec3::new(n(-m(w.x, w.y)), n(m(w.x, w.x) + m(w.z, w.z)), n(-m(w.z, w.y)));
        let v = q.try_normalize()?;
        Some(Self::from_basis_rows(u, v, w, DVec3::from_vec3(c)))
    }

    /// OpenGL's `gluLookAt`: right-handed, the result looks along `-z` with
    /// `up` projected to `+y`.
    ///
    /// `f = (target - eye)/|..|`, `s = f x up / |..|`, `u = s x f`; rows
    /// `(s, -s.eye)`, `(u, -u.eye)`, `(-f, f.eye)`. Returns `None` when
    /// `eye = target` or `up` is parallel to the view direction.
    #[must_use]
    pub fn try_look_at_rh(eye: Vec3, target: Vec3, up: Vec3) -> Option<Self> {
        let e = DVec3::from_vec3(eye);
        let f = (DVec3::from_vec3(target) - e).try_normalize()?;
        let s = f.cross(DVec3::from_vec3(up)).try_normalize()?;
        let u = s.cross(f);
        Some(Self::from_basis_rows(s, u, -f, e))
    }

    /// The change of axes of lecture 2: rows `(u, -C.u)`, `(v, -C.v)`,
    /// `(w, -C.w)`, `(0, 0, 0, 1)` for an orthonormal basis `u, v, w` and a
    /// new origin `c`.
    #[must_use]
    pub fn from_basis_rows(u: DVec3, v: DVec3, w: DVec3, c: DVec3) -> Self {
        let t = |a: DVec3| -a.dot(c);
        Self::from_rows_wide([
            [u.x, u.y, u.z, t(u)],
            [v.x, v.y, v.z, t(v)],
            [w.x, w.y, w.z, t(w)],
            DVec4::new(Fx64::ZERO, Fx64::ZERO, Fx64::ZERO, Fx64::ONE).to_array(),
        ])
    }
}

impl DVec4 {
    /// The components as an array.
    #[must_use]
    pub const fn to_array(self) -> [Fx64; 4] {
        [self.x, self.y, self.z, self.w]
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::math::Fx;

    fn v3(x: f32, y: f32, z: f32) -> Vec3 {
        Vec3::from_f32(x, y, z)
    }
    fn close(a: Vec3, b: Vec3) -> bool {
        (a - b).length() <= Fx::from_bits(2)
    }

    #[test]
    fn view_from_direction_is_canonical() {
        let c = v3(1.0, 2.0, 3.0);
        let d = v3(-2.0, -1.0, 2.0);
        let m = Mat4::try_view_from_direction(c, d).unwrap();
        assert!(close(m.transform_point3(c), Vec3::ZERO));
        let ahead = m.transform_point3(c + d);
        assert!(close(ahead, v3(0.0, 0.0, 3.0)), "{ahead:?}");
        // The vertical stays up: world +y has positive y and no x component.
        let up = m.transform_vector(Vec3::Y);
        assert!(up.y > Fx::ZERO && up.x.abs() <= Fx::from_bits(1), "{up:?}");
        assert_eq!(Mat4::try_view_from_direction(Vec3::ZERO, Vec3::Z).unwrap(), Mat4::IDENTITY);
        assert_eq!(Mat4::try_view_from_direction(c, Vec3::Y), None);
    }

    #[test]
    fn look_at_matches_opengl() {
        let m = Mat4::try_look_at_rh(v3(0.0, 0.0, 5.0), Vec3::ZERO, Vec3::Y).unwrap();
        assert_eq!(m, Mat4::from_translation(v3(0.0, 0.0, -5.0)));
        let m = Mat4::try_look_at_rh(v3(3.0, 4.0, 5.0), v3(1.0, 1.0, 1.0), Vec3::Y).unwrap();
        let t = m.transform_point3(v3(1.0, 1.0, 1.0));
        let dist = v3(2.0, 3.0, 4.0).length();
        assert!(close(t, Vec3::new(Fx::ZERO, Fx::ZERO, -dist)), "{t:?}");
        assert_eq!(Mat4::try_look_at_rh(Vec3::ZERO, Vec3::ZERO, Vec3::Y), None);
        assert_eq!(Mat4::try_look_at_rh(Vec3::ZERO, Vec3::Y, Vec3::Y), None);
    }
}
