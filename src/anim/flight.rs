//! [`FlightPath`]: a camera flying along a curve (lecture 2, "flying
//! sequences"), its view built each frame by the notes' `u, v, w`
//! construction so the vertical stays up.

use crate::geometry::curves::{CubicSpline, Curve};
use crate::math::{Fx, Mat4, Vec3};

/// A [`CubicSpline`] as a [`Curve`] over `mu` in `[0, 1]`: the spline's
/// global parameter is `t = mu * patches`, so the path passes its `k`-th
/// point at `mu = k / patches` (up to the rounding of `mu` to 16.16:
/// lecture 12's spline, parametrised for a whole flight).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct SplineCurve<'a>(pub CubicSpline<'a>);

impl SplineCurve<'_> {
    /// The patch and local parameter of `mu` (clamped to `[0, 1]`).
    fn locate(&self, mu: Fx) -> (usize, Fx) {
        let n = self.0.patch_count();
        let t = (mu.clamp(Fx::ZERO, Fx::ONE).to_bits() as i64) * n as i64; // 16.16
        let whole = (t >> 16) as usize;
        if whole >= n {
            (n - 1, Fx::ONE)
        } else {
            (whole, Fx::from_bits((t & 0xffff) as i32))
        }
    }
}

impl Curve for SplineCurve<'_> {
    fn point(&self, mu: Fx) -> Vec3 {
        let (i, local) = self.locate(mu);
        self.0.patch(i).map_or(Vec3::ZERO, |c| c.point(local))
    }

    /// `dP/dmu = patches * dP/dt` (saturating).
    fn tangent(&self, mu: Fx) -> Vec3 {
        let (i, local) = self.locate(mu);
        let n = Fx::saturating_from_num(self.0.patch_count());
        self.0.patch(i).map_or(Vec3::ZERO, |c| c.tangent(local)) * n
    }
}

/// Where a flying camera looks.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum Aim {
    /// Along the path: the view direction is the curve's tangent.
    Ahead,
    /// At a fixed point (an object the flight circles).
    At(Vec3),
}

/// A camera whose viewpoint `C(mu) = P(mu)` follows a curve, for `mu` in
/// `[0, 1]` over the flight, with view direction `d(mu)` along the
/// tangent or towards a target.
///
/// The view matrix is the notes' flying-sequence construction,
/// [`Mat4::try_view_from_direction`]: `w = d/|d|`, the horizontal
/// `u` from `p = (d_z, 0, -d_x)`, the vertical `v` with `v_y > 0` — the
/// camera banks with the path but never rolls, and the vertical stays up.
/// It is left-handed (the view looks along `+z`), so pair it with a `_lh`
/// projection such as [`Mat4::try_perspective_lh_gl`]; in that convention
/// outward faces of counter-clockwise meshes appear clockwise on screen
/// (cull with [`FrontFace::Cw`](crate::setup::FrontFace::Cw)), and world
/// `+x` shows on the right. [`view_rh`](Self::view_rh) gives the same camera
/// for OpenGL's right-handed projections.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct FlightPath<C> {
    /// The viewpoint's path.
    pub path: C,
    /// Where the camera looks.
    pub aim: Aim,
}

impl<C: Curve> FlightPath<C> {
    /// A camera on `path` looking ahead along it.
    #[must_use]
    pub const fn new(path: C) -> Self {
        Self { path, aim: Aim::Ahead }
    }

    /// The same camera looking at `target`.
    #[must_use]
    pub const fn looking_at(mut self, target: Vec3) -> Self {
        self.aim = Aim::At(target);
        self
    }

    /// The viewpoint at `mu`.
    #[must_use]
    pub fn eye(&self, mu: Fx) -> Vec3 {
        self.path.point(mu)
    }

    /// The view direction at `mu` (not normalised).
    #[must_use]
    pub fn direction(&self, mu: Fx) -> Vec3 {
        match self.aim {
            Aim::Ahead => self.path.tangent(mu),
            Aim::At(t) => t - self.path.point(mu),
        }
    }

    /// The notes' view matrix at `mu` (left-handed, see the type docs), or
    /// `None` where the direction is zero or vertical (the horizontal `u`
    /// is undefined there, as in the notes).
    #[must_use]
    pub fn view(&self, mu: Fx) -> Option<Mat4> {
        Mat4::try_view_from_direction(self.eye(mu), self.direction(mu))
    }

    /// The same camera for right-handed projections (`gluLookAt` towards
    /// `eye + d` with `+y` up), or `None` where the direction is zero or
    /// vertical.
    #[must_use]
    pub fn view_rh(&self, mu: Fx) -> Option<Mat4> {
        let eye = self.eye(mu);
        let d = crate::math::inv_sqrt::normalize(self.direction(mu))?;
        Mat4::try_look_at_rh(eye, eye + d, Vec3::Y)
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::geometry::curves::Bezier;
    use crate::math::fx;

    fn close(a: Vec3, b: Vec3) -> bool {
        (a - b).length() <= fx(0.002)
    }

    #[test]
    fn the_spline_passes_its_points_at_equal_steps() {
        let pts =
            [Vec3::ZERO, Vec3::from_f32(4.0, 0.0, 0.0), Vec3::from_f32(4.0, 0.0, 4.0), Vec3::from_f32(0.0, 1.0, 4.0)];
        let s = SplineCurve(CubicSpline::new(&pts).unwrap());
        for (k, p) in pts.iter().enumerate() {
            // k / 3 is rounded to 16 bits, so the points are met within that.
            assert!(close(s.point(crate::geometry::curves::step_param(k, 3)), *p), "point {k}");
        }
        // Central difference at P1, (P2 - P0) / 2, times 3 patches.
        assert!(close(s.tangent(crate::geometry::curves::step_param(1, 3)), Vec3::from_f32(6.0, 0.0, 6.0)));
        assert_eq!(s.point(fx(2.0)), pts[3]);
    }

    #[test]
    fn the_camera_looks_along_the_path_and_stays_upright() {
        let c = [
            Vec3::from_f32(0.0, 1.0, 0.0),
            Vec3::from_f32(0.0, 2.0, 6.0),
            Vec3::from_f32(6.0, 2.0, 6.0),
            Vec3::from_f32(6.0, 1.0, 0.0),
        ];
        let flight = FlightPath::new(Bezier::new(&c).unwrap());
        for k in 0..=8 {
            let mu = crate::geometry::curves::step_param(k, 8);
            let view = flight.view(mu).unwrap();
            // The eye goes to the origin, a point ahead onto +z.
            assert!(close(view.transform_point3(flight.eye(mu)), Vec3::ZERO));
            let d = crate::math::inv_sqrt::normalize(flight.direction(mu)).unwrap();
            let ahead = view.transform_point3(flight.eye(mu) + d);
            assert!(close(ahead, Vec3::Z), "{k}: {ahead:?}");
            // World up has no sideways component in the view: no roll.
            let up = view.transform_vector(Vec3::Y);
            assert!(up.y > Fx::ZERO && up.x.abs() <= Fx::from_bits(2), "{k}: {up:?}");
            let rh = flight.view_rh(mu).unwrap();
            assert!(close(rh.transform_point3(flight.eye(mu) + d), Vec3::NEG_Z));
        }
        let target = Vec3::from_f32(3.0, 0.0, 3.0);
        let orbit = flight.looking_at(target);
        let v = orbit.view(fx(0.5)).unwrap().transform_point3(target);
        assert!(v.x.abs() <= fx(0.002) && v.y.abs() <= fx(0.002) && v.z > Fx::ZERO, "{v:?}");
        // Straight up: no horizontal, no view.
        let up = FlightPath::new(Bezier::new(&[Vec3::ZERO, Vec3::Y]).unwrap());
        assert_eq!(up.view(fx(0.5)), None);
    }
}
