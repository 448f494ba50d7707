//! [`PointGrid`]: a grid of points (a terrain map, lecture 13) cut into
//! Coons patches whose edges are cubic spline patches with
//! central-difference gradients, so neighbouring patches join seamlessly.

use super::coons::CoonsPatch;
use crate::geometry::curves::{central_difference, Cubic};
use crate::math::Vec3;
use crate::Error;

/// A Coons patch with four cubic spline patches as edges.
pub type CubicCoons = CoonsPatch<Cubic, Cubic, Cubic, Cubic>;

/// A `rows x cols` grid of points, row-major: point `(i, j)` is
/// `points[i * cols + j]`. Rows run along `mu` (the notes' `x`), columns
/// along `nu` (`y`).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct PointGrid<'a> {
    points: &'a [Vec3],
    rows: usize,
    cols: usize,
}

impl<'a> PointGrid<'a> {
    /// A grid over `points`; at least 2 x 2, and `points.len()` must be
    /// `rows * cols` ([`Error::BufferSize`]).
    pub fn new(points: &'a [Vec3], rows: usize, cols: usize) -> Result<Self, Error> {
        if rows < 2 || cols < 2 {
            return Err(Error::InvalidDimensions);
        }
        let expected = rows.checked_mul(cols).ok_or(Error::InvalidDimensions)?;
        if points.len() != expected {
            return Err(Error::BufferSize { expected, actual: points.len() });
        }
        Ok(Self { points, rows, cols })
    }

    /// The number of patches along `mu` and `nu`: `(rows - 1, cols - 1)`.
    #[must_use]
    pub fn cells(&self) -> (usize, usize) {
        (self.rows - 1, self.cols - 1)
    }

    /// Point `(i, j)`, if inside the grid.
    #[must_use]
    pub fn get(&self, i: usize, j: usize) -> Option<Vec3> {
        if i < self.rows && j < self.cols {
            self.points.get(i * self.cols + j).copied()
        } else {
            None
        }
    }

    fn around(&self, i: usize, j: usize, di: usize, dj: usize) -> Option<(Option<Vec3>, Vec3, Option<Vec3>)> {
        let here = self.get(i, j)?;
        let prev = i.checked_sub(di).zip(j.checked_sub(dj)).and_then(|(a, b)| self.get(a, b));
        Some((prev, here, self.get(i + di, j + dj)))
    }

    /// `dP/dmu` at `(i, j)`: `(P(i+1, j) - P(i-1, j)) / 2`, one-sided on the
    /// border (see [`central_difference`]).
    #[must_use]
    pub fn gradient_mu(&self, i: usize, j: usize) -> Vec3 {
        self.around(i, j, 1, 0).map_or(Vec3::ZERO, |(p, h, n)| central_difference(p, h, n))
    }

    /// `dP/dnu` at `(i, j)`: `(P(i, j+1) - P(i, j-1)) / 2`, one-sided on the
    /// border.
    #[must_use]
    pub fn gradient_nu(&self, i: usize, j: usize) -> Vec3 {
        self.around(i, j, 0, 1).map_or(Vec3::ZERO, |(p, h, n)| central_difference(p, h, n))
    }

    /// The Coons patch on the cell with corners `(i, j)` and
    /// `(i + 1, j + 1)`, as in lecture 13's worked example: each edge is the
    /// cubic spline patch between its two corners with their gradients
    /// along the edge. `None` outside the grid.
    #[must_use]
    pub fn cell(&self, i: usize, j: usize) -> Option<CubicCoons> {
        let p = |a: usize, b: usize| self.get(a, b);
        let (p00, p01, p10, p11) = (p(i, j)?, p(i, j + 1)?, p(i + 1, j)?, p(i + 1, j + 1)?);
        let (gm, gn) = (|a, b| self.gradient_mu(a, b), |a, b| self.gradient_nu(a, b));
        Some(CoonsPatch::new(
            Cubic::hermite(p00, gm(i, j), p10, gm(i + 1, j)),
            Cubic::hermite(p01, gm(i, j + 1), p11, gm(i + 1, j + 1)),
            Cubic::hermite(p00, gn(i, j), p01, gn(i, j + 1)),
            Cubic::hermite(p10, gn(i + 1, j), p11, gn(i + 1, j + 1)),
        ))
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::geometry::curves::Curve;
    use crate::geometry::surfaces::Patch;
    use crate::math::{DVec3, Fx};

    /// Lecture 13's terrain map, rows x = 8..=11, columns y = 3..=6; the
    /// notes' unknown corners ('.') are 0 and do not touch the centre cell.
    fn terrain() -> [Vec3; 16] {
        let h = [[0, 10, 9, 0], [14, 12, 11, 10], [15, 13, 14, 10], [0, 10, 11, 0]];
        core::array::from_fn(|k| {
            let (i, j) = (k / 4, k % 4);
            Vec3::from_f32((8 + i) as f32, (3 + j) as f32, h[i][j] as f32)
        })
    }

    fn v(x: f32, y: f32, z: f32) -> Vec3 {
        Vec3::from_f32(x, y, z)
    }

    #[test]
    fn the_notes_coons_patch_example() {
        let pts = terrain();
        let g = PointGrid::new(&pts, 4, 4).unwrap();
        // Gradients in the x / mu direction at the four corners.
        assert_eq!(g.gradient_mu(1, 1), v(1.0, 0.0, 1.5));
        assert_eq!(g.gradient_mu(2, 1), v(1.0, 0.0, -1.0));
        assert_eq!(g.gradient_mu(1, 2), v(1.0, 0.0, 2.5));
        assert_eq!(g.gradient_mu(2, 2), v(1.0, 0.0, 0.0));
        // ... and in the y / nu direction.
        assert_eq!(g.gradient_nu(1, 1), v(0.0, 1.0, -1.5));
        assert_eq!(g.gradient_nu(2, 1), v(0.0, 1.0, -0.5));
        assert_eq!(g.gradient_nu(1, 2), v(0.0, 1.0, -1.0));
        assert_eq!(g.gradient_nu(2, 2), v(0.0, 1.0, -1.5));
        let c = g.cell(1, 1).unwrap();
        assert_eq!(c.corners(), [v(9.0, 4.0, 12.0), v(9.0, 5.0, 11.0), v(10.0, 4.0, 13.0), v(10.0, 5.0, 14.0)]);
        // P(mu, 0) = a3 mu^3 + a2 mu^2 + a1 mu + a0 with the notes' a0, a1, a2
        // (a3 is (0, 0, -1.5): the notes' 0.5 does not reach P(1, 0)).
        let a = c.mu0.coefficients.map(DVec3::to_vec3);
        assert_eq!(a, [v(9.0, 4.0, 12.0), v(1.0, 0.0, 1.5), v(0.0, 0.0, 1.0), v(0.0, 0.0, -1.5)]);
        // The patch reproduces its edges and corners.
        let (z, o, m) = (Fx::ZERO, Fx::ONE, Fx::from_num(0.3));
        assert_eq!(c.point(z, z), v(9.0, 4.0, 12.0));
        assert_eq!(c.point(o, o), v(10.0, 5.0, 14.0));
        assert_eq!(c.point(m, z), c.mu0.point(m));
        assert_eq!(c.point(o, m), c.nu1.point(m));
        // Interior points against the formula in f64.
        let h = |p0: f64, d0: f64, p1: f64, d1: f64, t: f64| {
            let (a2, a3) = (-3.0 * p0 - 2.0 * d0 + 3.0 * p1 - d1, 2.0 * p0 + d0 - 2.0 * p1 + d1);
            p0 + d0 * t + a2 * t * t + a3 * t * t * t
        };
        for (mu, nu) in [(0.5, 0.5), (0.25, 0.75), (0.9, 0.1)] {
            let z = h(12.0, 1.5, 13.0, -1.0, mu) * (1.0 - nu)
                + h(11.0, 2.5, 14.0, 0.0, mu) * nu
                + h(12.0, -1.5, 11.0, -1.0, nu) * (1.0 - mu)
                + h(13.0, -0.5, 14.0, -1.5, nu) * mu
                - 11.0 * (1.0 - mu) * nu
                - 13.0 * mu * (1.0 - nu)
                - 12.0 * (1.0 - mu) * (1.0 - nu)
                - 14.0 * mu * nu;
            let p = c.point(Fx::from_num(mu), Fx::from_num(nu));
            assert!((p.z.to_num::<f64>() - z).abs() < 4e-5, "{mu} {nu}: {p:?} vs {z}");
            assert!((p.x.to_num::<f64>() - (9.0 + mu)).abs() < 4e-5);
            assert!((p.y.to_num::<f64>() - (4.0 + nu)).abs() < 4e-5);
        }
    }
}
