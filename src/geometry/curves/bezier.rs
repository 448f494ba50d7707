//! [`Bezier`]: Bezier curves of any degree (lecture 12), evaluated by de
//! Casteljau's construction and by the Bernstein blend.

use super::affine::{lerp, mul, narrow, param, scale, scale_int, wide};
use super::curve::Curve;
use crate::math::{DVec3, Fx, Fx64, Vec3};
use crate::Error;

/// Most control points a [`Bezier`] may have (degree 15): de Casteljau's
/// construction works in a stack array of this many points.
pub const MAX_BEZIER_POINTS: usize = 16;

/// A Bezier curve over `N + 1` control points `P_0 ..= P_N` (degree `N`):
/// it interpolates `P_0` and `P_N`, and its slope at each end is the line
/// to the neighbouring control point.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Bezier<'a> {
    control: &'a [Vec3],
}

/// `C(n, k)` for `n < MAX_BEZIER_POINTS`.
const fn binomial(n: usize, k: usize) -> i64 {
    let mut r = 1i64;
    let mut i = 0;
    while i < k {
        r = r * (n - i) as i64 / (i + 1) as i64;
        i += 1;
    }
    r
}

impl<'a> Bezier<'a> {
    /// A curve over 1 to [`MAX_BEZIER_POINTS`] control points
    /// ([`Error::CapacityExceeded`] otherwise; none is
    /// [`Error::InvalidDimensions`]).
    pub fn new(control: &'a [Vec3]) -> Result<Self, Error> {
        match control.len() {
            0 => Err(Error::InvalidDimensions),
            n if n > MAX_BEZIER_POINTS => Err(Error::CapacityExceeded),
            _ => Ok(Self { control }),
        }
    }

    /// The control points.
    #[must_use]
    pub fn control(&self) -> &'a [Vec3] {
        self.control
    }

    /// The degree `N` (control points minus one).
    #[must_use]
    pub fn degree(&self) -> usize {
        self.control.len() - 1
    }

    /// De Casteljau's construction at `mu`, level by level: `visit(r, pts)`
    /// gets level `r = 0 ..= N` with its `N + 1 - r` points
    /// `P_(r,i) = (1 - mu) P_(r-1,i) + mu P_(r-1,i+1)`; the single point of
    /// level `N` is `P(mu)`. This is what the notes draw for `mu = 0.25`,
    /// `0.6` and `0.9`.
    pub fn construction(&self, mu: Fx, mut visit: impl FnMut(usize, &[Vec3])) {
        let t = param(mu);
        let mut pts = [DVec3::ZERO; MAX_BEZIER_POINTS];
        let n = self.control.len();
        for (p, c) in pts.iter_mut().zip(self.control) {
            *p = wide(*c);
        }
        for r in 0..n {
            let len = n - r;
            let mut out = [Vec3::ZERO; MAX_BEZIER_POINTS];
            for (o, p) in out.iter_mut().zip(&pts[..len]) {
                *o = narrow(*p);
            }
            visit(r, &out[..len]);
            for i in 0..len.saturating_sub(1) {
                pts[i] = lerp(pts[i], pts[i + 1], t);
            }
        }
    }

    /// `P(mu)` by de Casteljau's construction, in 32.32.
    #[must_use]
    pub fn de_casteljau_wide(&self, mu: Fx64) -> DVec3 {
        Self::casteljau(self.control.iter().map(|c| wide(*c)), self.control.len(), mu)
    }

    fn casteljau(points: impl Iterator<Item = DVec3>, n: usize, t: Fx64) -> DVec3 {
        let mut pts = [DVec3::ZERO; MAX_BEZIER_POINTS];
        for (p, c) in pts.iter_mut().zip(points) {
            *p = c;
        }
        for len in (1..n).rev() {
            for i in 0..len {
                pts[i] = lerp(pts[i], pts[i + 1], t);
            }
        }
        pts[0]
    }

    /// `P(mu)` by de Casteljau's construction.
    #[must_use]
    pub fn de_casteljau(&self, mu: Fx) -> Vec3 {
        narrow(self.de_casteljau_wide(param(mu)))
    }

    /// The Bernstein weight `W(N, i, mu) = C(N, i) mu^i (1 - mu)^(N - i)` in
    /// 32.32.
    #[must_use]
    pub fn bernstein_weight(n: usize, i: usize, mu: Fx64) -> Fx64 {
        if i > n || n >= MAX_BEZIER_POINTS {
            return Fx64::ZERO;
        }
        let one_minus = Fx64::ONE.saturating_sub(mu);
        let mut w = Fx64::from_bits(binomial(n, i) << 32);
        for _ in 0..i {
            w = mul(w, mu);
        }
        for _ in i..n {
            w = mul(w, one_minus);
        }
        w
    }

    /// `P(mu) = sum W(N, i, mu) P_i` (the Bernstein blend), in 32.32.
    #[must_use]
    pub fn bernstein_wide(&self, mu: Fx64) -> DVec3 {
        let n = self.degree();
        self.control
            .iter()
            .enumerate()
            .fold(DVec3::ZERO, |acc, (i, p)| acc + scale(wide(*p), Self::bernstein_weight(n, i, mu)))
    }

    /// `P(mu)` by the Bernstein blend.
    #[must_use]
    pub fn bernstein(&self, mu: Fx) -> Vec3 {
        narrow(self.bernstein_wide(param(mu)))
    }

    /// `P'(mu) = N sum W(N-1, i, mu) (P_(i+1) - P_i)`: the derivative is the
    /// degree `N - 1` curve of the control polygon's edges, times `N`.
    #[must_use]
    pub fn tangent_wide(&self, mu: Fx64) -> DVec3 {
        let n = self.degree();
        if n == 0 {
            return DVec3::ZERO;
        }
        let edges = self.control.windows(2).map(|w| scale_int(wide(w[1]) - wide(w[0]), n as i64));
        Self::casteljau(edges, n, mu)
    }
}

impl Curve for Bezier<'_> {
    fn point(&self, mu: Fx) -> Vec3 {
        self.de_casteljau(mu)
    }

    fn tangent(&self, mu: Fx) -> Vec3 {
        narrow(self.tangent_wide(param(mu)))
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn binomials() {
        assert_eq!([binomial(3, 0), binomial(3, 1), binomial(3, 2), binomial(3, 3)], [1, 3, 3, 1]);
        assert_eq!(binomial(15, 7), 6435);
    }

    #[test]
    fn end_points_and_end_slopes() {
        let c = [
            Vec3::from_f32(0.0, 0.0, 0.0),
            Vec3::from_f32(1.0, 2.0, 0.0),
            Vec3::from_f32(3.0, 2.0, 0.0),
            Vec3::from_f32(4.0, 0.0, 0.0),
        ];
        let b = Bezier::new(&c).unwrap();
        assert_eq!(b.point(Fx::ZERO), c[0]);
        assert_eq!(b.point(Fx::ONE), c[3]);
        assert_eq!(b.tangent(Fx::ZERO), Vec3::from_f32(3.0, 6.0, 0.0)); // 3 (P1 - P0)
        assert_eq!(b.tangent(Fx::ONE), Vec3::from_f32(3.0, -6.0, 0.0)); // 3 (P3 - P2)
        assert_eq!(Bezier::new(&[]), Err(Error::InvalidDimensions));
        assert_eq!(Bezier::new(&[Vec3::ZERO; 17]), Err(Error::CapacityExceeded));
        let mut levels = 0;
        b.construction(Fx::from_num(0.5), |r, pts| {
            assert_eq!(pts.len(), 4 - r);
            levels += 1;
        });
        assert_eq!(levels, 4);
    }
}
