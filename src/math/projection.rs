//! Projections (lectures 1–2): the canonical forms of the notes and the
//! usual OpenGL frustum forms.
//!
//! The canonical matrices are the notes' own: `M_o` drops `z`, `M_p` maps
//! `(x, y, z, 1)` to `(x, y, z, z/f)`. Both are singular (a projection cannot
//! be inverted) and keep no usable depth, so they serve for projecting points
//! and wireframes. For rendering with a depth buffer use the frustum forms:
//! they map the view volume to the clip cube `-w <= x, y, z <= w` of OpenGL
//! (the `_gl` suffix: NDC z in [-1, 1]) or to `0 <= z <= w` (the `_zo`
//! suffix); `rh` means eye space looks along `-z` (OpenGL), `lh` along `+z`
//! (the notes). NDC x is right and y up in all of them.

use super::angle::Angle;
use super::fixed_point::{Fx, FX_FRAC_BITS};
use super::mat4::Mat4;
use super::wide::{div_shift_round, Fx64, FX64_FRAC_BITS};
use crate::Error;

const O: Fx64 = Fx64::ZERO;
const I: Fx64 = Fx64::ONE;

/// `n / d` for raw numbers with the same scale, rounded, as [`Fx64`].
fn ratio(n: i128, d: i128) -> Result<Fx64, Error> {
    let q = div_shift_round(n, d, FX64_FRAC_BITS).ok_or(Error::InvalidProjection)?;
    if q > i64::MAX as i128 || q < i64::MIN as i128 {
        return Err(Error::InvalidProjection);
    }
    Ok(Fx64::from_bits(q as i64))
}

fn raw(v: Fx) -> i128 {
    v.to_bits() as i128
}

/// The aspect ratio `width / height` in 32.32, rounded (a 16.16 aspect is
/// off by up to 4e-6, a sub-pixel step at 640 pixels).
#[must_use]
pub const fn aspect_ratio(width: u32, height: u32) -> Fx64 {
    if height == 0 {
        return Fx64::ONE;
    }
    Fx64::from_bits((((width as i64) << 33) / height as i64 + 1) >> 1)
}

/// Depth rows `(a, b)` of a perspective projection: `z_clip = a z + b w`.
fn depth_terms(near: Fx, far: Fx, zero_to_one: bool) -> Result<(Fx64, Fx64), Error> {
    let (n, f) = (raw(near), raw(far));
    if n <= 0 || f <= n {
        return Err(Error::InvalidProjection);
    }
    // The products f*n carry 32 fractional bits; scale the differences to match.
    if zero_to_one {
        Ok((ratio(f, n - f)?, ratio(f * n, (n - f) << FX_FRAC_BITS)?))
    } else {
        Ok((ratio(f + n, n - f)?, ratio(2 * f * n, (n - f) << FX_FRAC_BITS)?))
    }
}

impl Mat4 {
    /// The notes' canonical orthographic projection `M_o` onto `z = 0`:
    /// `(x, y, z, 1) -> (x, y, 0, 1)`.
    pub const CANONICAL_ORTHOGRAPHIC: Self =
        Self::from_rows_wide([[I, O, O, O], [O, I, O, O], [O, O, O, O], [O, O, O, I]]);

    /// The notes' canonical perspective projection `M_p` onto the plane
    /// `z = f`, viewpoint at the origin looking along `+z`.
    ///
    /// The notes write `M_p (x, y, z, 1) = (x, y, z, z/f)`. Homogeneous
    /// coordinates are equivalent up to scale, so this returns `f M_p`, which
    /// gives `(f x, f y, f z, z)` — the same point `(f x/z, f y/z, f)` after
    /// the divide — without rounding `1/f`.
    #[must_use]
    pub const fn canonical_perspective(f: Fx) -> Self {
        let f = super::wide::widen(f);
        Self::from_rows_wide([[f, O, O, O], [O, f, O, O], [O, O, f, O], [O, O, I, O]])
    }

    /// OpenGL's `glOrtho(l, r, b, t, n, f)`: right-handed, maps
    /// `l..r, b..t, -n..-f` to NDC `[-1, 1]^3`.
    pub fn try_orthographic_rh_gl(l: Fx, r: Fx, b: Fx, t: Fx, n: Fx, f: Fx) -> Result<Self, Error> {
        let one = 1i128 << FX_FRAC_BITS;
        let (w, h, d) = (raw(r) - raw(l), raw(t) - raw(b), raw(f) - raw(n));
        Ok(Self::from_rows_wide([
            [ratio(2 * one, w)?, O, O, ratio(-(raw(r) + raw(l)), w)?],
            [O, ratio(2 * one, h)?, O, ratio(-(raw(t) + raw(b)), h)?],
            [O, O, ratio(-2 * one, d)?, ratio(-(raw(f) + raw(n)), d)?],
            [O, O, O, I],
        ]))
    }

    /// OpenGL's `glFrustum(l, r, b, t, n, f)`: right-handed perspective with
    /// the near window `l..r, b..t` at distance `n`; NDC z in [-1, 1].
    pub fn try_frustum_rh_gl(l: Fx, r: Fx, b: Fx, t: Fx, n: Fx, f: Fx) -> Result<Self, Error> {
        let (w, h) = (raw(r) - raw(l), raw(t) - raw(b));
        let (a, bz) = depth_terms(n, f, false)?;
        Ok(Self::from_rows_wide([
            [ratio(2 * raw(n), w)?, O, ratio(raw(r) + raw(l), w)?, O],
            [O, ratio(2 * raw(n), h)?, ratio(raw(t) + raw(b), h)?, O],
            [O, O, a, bz],
            [O, O, -I, O],
        ]))
    }

    /// `gluPerspective(fovy, aspect, near, far)`: right-handed, vertical
    /// field of view `fovy`, NDC z in [-1, 1].
    ///
    /// `g = cot(fovy/2)`; rows `(g/aspect, 0, 0, 0)`, `(0, g, 0, 0)`,
    /// `(0, 0, (f+n)/(n-f), 2fn/(n-f))`, `(0, 0, -1, 0)`.
    pub fn try_perspective_rh_gl(
        fovy: impl Into<Angle>,
        aspect: impl Into<Fx64>,
        near: Fx,
        far: Fx,
    ) -> Result<Self, Error> {
        let (a, b) = depth_terms(near, far, false)?;
        Self::perspective(fovy.into(), aspect.into(), a, b, -I)
    }

    /// Like [`try_perspective_rh_gl`](Self::try_perspective_rh_gl) but with
    /// NDC z in [0, 1] (Direct3D / Vulkan style clip space `0 <= z <= w`).
    pub fn try_perspective_rh_zo(
        fovy: impl Into<Angle>,
        aspect: impl Into<Fx64>,
        near: Fx,
        far: Fx,
    ) -> Result<Self, Error> {
        let (a, b) = depth_terms(near, far, true)?;
        Self::perspective(fovy.into(), aspect.into(), a, b, -I)
    }

    /// Left-handed perspective for the notes' canonical view (looking along
    /// `+z`, e.g. after [`try_view_from_direction`](Self::try_view_from_direction)):
    /// `z = near` maps to NDC -1, `z = far` to +1, `w = z`.
    pub fn try_perspective_lh_gl(
        fovy: impl Into<Angle>,
        aspect: impl Into<Fx64>,
        near: Fx,
        far: Fx,
    ) -> Result<Self, Error> {
        let (a, b) = depth_terms(near, far, false)?;
        Self::perspective(fovy.into(), aspect.into(), -a, b, I)
    }

    fn perspective(fovy: Angle, aspect: Fx64, a: Fx64, b: Fx64, w_sign: Fx64) -> Result<Self, Error> {
        if fovy.radians() <= Fx64::ZERO || fovy.radians() >= super::wide::widen(super::trig::PI) || aspect <= Fx64::ZERO
        {
            return Err(Error::InvalidProjection);
        }
        let (s, c) = fovy.half().sin_cos();
        let (s, c) = (s.to_bits() as i128, c.to_bits() as i128);
        let g = ratio(c, s)?;
        let gx = ratio(c << FX64_FRAC_BITS, s * aspect.to_bits() as i128)?;
        Ok(Self::from_rows_wide([[gx, O, O, O], [O, g, O, O], [O, O, a, b], [O, O, w_sign, O]]))
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::math::{fx, Vec3, Vec4};

    fn v3(x: f32, y: f32, z: f32) -> Vec3 {
        Vec3::from_f32(x, y, z)
    }

    #[test]
    fn lecture_1_problem_break() {
        // The view plane is z = 5; V = (10, 10, 10).
        let v = v3(10.0, 10.0, 10.0);
        let p = Mat4::canonical_perspective(fx(5.0)).project_point(v).unwrap();
        assert_eq!((p.x, p.y, p.z), (fx(5.0), fx(5.0), fx(5.0)));
        let o = Mat4::CANONICAL_ORTHOGRAPHIC.transform_point(v).to_vec4();
        assert_eq!(o, Vec4::from_f32(10.0, 10.0, 0.0, 1.0));
        // Both projection matrices are singular.
        assert_eq!(Mat4::CANONICAL_ORTHOGRAPHIC.try_inverse(), None);
        assert_eq!(Mat4::canonical_perspective(fx(5.0)).try_inverse(), None);
    }

    #[test]
    fn gl_perspective_maps_near_and_far() {
        let m =
            Mat4::try_perspective_rh_gl(fx(core::f32::consts::FRAC_PI_3), fx(4.0 / 3.0), fx(0.1), fx(100.0)).unwrap();
        let near = m.transform_point(v3(0.0, 0.0, -0.1)).to_vec4();
        let far = m.transform_point(v3(0.0, 0.0, -100.0)).to_vec4();
        assert!((near.z.to_num::<f64>() / near.w.to_num::<f64>() + 1.0).abs() < 1e-3);
        assert!((far.z.to_num::<f64>() / far.w.to_num::<f64>() - 1.0).abs() < 1e-4);
        // g = cot(30 deg) = sqrt(3).
        // fovy was rounded to 16.16 radians; compare with cot of that angle.
        let half = fx(core::f32::consts::FRAC_PI_3).to_num::<f64>() / 2.0;
        assert!((m.get(1, 1).to_num::<f64>() - 1.0 / half.tan()).abs() < 1e-8);
        let aspect = fx(4.0 / 3.0).to_num::<f64>();
        assert!((m.get(0, 0).to_num::<f64>() - 1.0 / (aspect * half.tan())).abs() < 1e-8);
        let zo = Mat4::try_perspective_rh_zo(fx(1.0), fx(1.0), fx(1.0), fx(10.0)).unwrap();
        let n = zo.transform_point(v3(0.0, 0.0, -1.0)).to_vec4();
        assert_eq!(n.z, Fx::ZERO);
        let lh = Mat4::try_perspective_lh_gl(fx(1.0), fx(1.0), fx(1.0), fx(10.0)).unwrap();
        let n = lh.transform_point(v3(0.0, 0.0, 1.0)).to_vec4();
        assert_eq!((n.z, n.w), (-Fx::ONE, Fx::ONE));
        let f = lh.transform_point(v3(0.0, 0.0, 10.0)).to_vec4();
        assert!((f.z - fx(10.0)).abs() <= Fx::from_bits(8) && f.w == fx(10.0), "{f:?}");
    }

    #[test]
    fn frustum_and_ortho() {
        let f = Mat4::try_frustum_rh_gl(fx(-1.0), fx(1.0), fx(-1.0), fx(1.0), fx(1.0), fx(3.0)).unwrap();
        let c = f.transform_point(v3(1.0, 1.0, -1.0)).to_vec4();
        assert_eq!(c, Vec4::from_f32(1.0, 1.0, -1.0, 1.0));
        let o = Mat4::try_orthographic_rh_gl(fx(0.0), fx(4.0), fx(0.0), fx(2.0), fx(1.0), fx(3.0)).unwrap();
        assert_eq!(o.transform_point(v3(4.0, 2.0, -3.0)).to_vec4(), Vec4::from_f32(1.0, 1.0, 1.0, 1.0));
        assert_eq!(o.transform_point(v3(0.0, 0.0, -1.0)).to_vec4(), Vec4::from_f32(-1.0, -1.0, -1.0, 1.0));
    }

    #[test]
    fn invalid_parameters_are_errors() {
        let e = Err(Error::InvalidProjection);
        assert_eq!(Mat4::try_perspective_rh_gl(fx(1.0), fx(1.0), fx(0.0), fx(1.0)), e);
        assert_eq!(Mat4::try_perspective_rh_gl(fx(1.0), fx(1.0), fx(2.0), fx(1.0)), e);
        assert_eq!(Mat4::try_perspective_rh_gl(fx(0.0), fx(1.0), fx(1.0), fx(2.0)), e);
        assert_eq!(Mat4::try_perspective_rh_gl(fx(1.0), fx(-1.0), fx(1.0), fx(2.0)), e);
        assert_eq!(Mat4::try_orthographic_rh_gl(fx(1.0), fx(1.0), fx(0.0), fx(1.0), fx(0.0), fx(1.0)), e);
    }
}
