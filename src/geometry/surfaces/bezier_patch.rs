//! [`BezierPatch`]: the bicubic Bezier patch, the tensor product of two
//! cubic Bezier curves (lectures 12–13; the patches of Newell's teapot).

use super::patch::Patch;
use crate::geometry::curves::affine::{lerp, narrow, param, scale_int, wide};
use crate::math::{DVec3, Fx, Fx64, Vec3};

/// A bicubic Bezier patch over a 4 x 4 grid of control points:
/// `P(mu, nu) = sum_i sum_j W(3, i, mu) W(3, j, nu) P_ij`, with `i` along
/// `mu` (the rows of `control`) and `j` along `nu`.
///
/// The patch interpolates its four corner control points; its edges are the
/// cubic Bezier curves of the outer rows and columns.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub struct BezierPatch {
    /// `control[i][j]`: row `i` (mu), column `j` (nu).
    pub control: [[Vec3; 4]; 4],
}

/// A cubic Bezier's point and derivative at `t` by de Casteljau, in 32.32.
fn cubic(p: [DVec3; 4], t: Fx64) -> (DVec3, DVec3) {
    let a = [lerp(p[0], p[1], t), lerp(p[1], p[2], t), lerp(p[2], p[3], t)];
    let b = [lerp(a[0], a[1], t), lerp(a[1], a[2], t)];
    // The derivative of a cubic Bezier is 3 (b1 - b0) at the last level.
    (lerp(b[0], b[1], t), scale_int(b[1] - b[0], 3))
}

impl BezierPatch {
    /// A patch from its control grid.
    #[must_use]
    pub const fn new(control: [[Vec3; 4]; 4]) -> Self {
        Self { control }
    }

    /// The point and both partial derivatives, in 32.32.
    #[must_use]
    pub fn evaluate_wide(&self, mu: Fx64, nu: Fx64) -> (DVec3, DVec3, DVec3) {
        // Each row i is a cubic in nu: its point and nu-derivative.
        let mut pts = [DVec3::ZERO; 4];
        let mut dnu = [DVec3::ZERO; 4];
        for (i, row) in self.control.iter().enumerate() {
            (pts[i], dnu[i]) = cubic(row.map(wide), nu);
        }
        let (p, dmu) = cubic(pts, mu);
        let (dv, _) = cubic(dnu, mu);
        (p, dmu, dv)
    }
}

impl Patch for BezierPatch {
    fn point(&self, mu: Fx, nu: Fx) -> Vec3 {
        narrow(self.evaluate_wide(param(mu), param(nu)).0)
    }

    fn partials(&self, mu: Fx, nu: Fx) -> (Vec3, Vec3) {
        let (_, du, dv) = self.evaluate_wide(param(mu), param(nu));
        (narrow(du), narrow(dv))
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::geometry::curves::{Bezier, Curve};

    fn grid() -> [[Vec3; 4]; 4] {
        let mut c = [[Vec3::ZERO; 4]; 4];
        for (i, row) in c.iter_mut().enumerate() {
            for (j, p) in row.iter_mut().enumerate() {
                let h = [[0.0, 1.0, 1.0, 0.0], [1.0, 3.0, 2.0, 1.0], [0.5, 2.0, 4.0, 1.0], [0.0, 1.0, 1.0, 0.0]][i][j];
                *p = Vec3::from_f32(i as f32, j as f32, h);
            }
        }
        c
    }

    #[test]
    fn corners_edges_and_partials() {
        let b = BezierPatch::new(grid());
        let (z, o) = (Fx::ZERO, Fx::ONE);
        assert_eq!(b.point(z, z), b.control[0][0]);
        assert_eq!(b.point(o, o), b.control[3][3]);
        assert_eq!(b.point(o, z), b.control[3][0]);
        // The nu = 0 edge is the Bezier curve of column 0.
        let col: [Vec3; 4] = core::array::from_fn(|i| b.control[i][0]);
        let edge = Bezier::new(&col).unwrap();
        let m = Fx::from_num(0.3);
        assert_eq!(b.point(m, z), edge.point(m));
        assert_eq!(b.partials(m, z).0, edge.tangent(m));
        // Upward normal over this height field (x along mu, y along nu).
        assert!(b.normal(Fx::from_num(0.5), Fx::from_num(0.5)).unwrap().z > Fx::ZERO);
    }
}
