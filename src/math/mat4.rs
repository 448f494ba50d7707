//! [`Mat4`]: a 4x4 fixed-point matrix acting on column vectors.
//!
//! Stored column-major (`cols[j]` is column `j`), multiplied as `M * v` with
//! `v` a column vector, exactly as the matrices are written in the course
//! notes. The constructors for transforms, views and projections live in
//! [`transform`](super::transform), [`camera`](super::camera) and
//! [`projection`](super::projection).

use super::fixed_point::{saturate_i32, Fx, FX_FRAC_BITS};
use super::vec::{Vec3, Vec4};
use core::ops::Mul;

/// A 4x4 matrix of [`Fx`], column-major, for column vectors (`M * v`).
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub struct Mat4 {
    /// The four columns: the images of the x, y, z axes and of the origin
    /// (lecture 2: "the columns are the original axis system after
    /// transforming").
    pub cols: [Vec4; 4],
}

impl Default for Mat4 {
    fn default() -> Self {
        Self::IDENTITY
    }
}

const O: Fx = Fx::ZERO;
const I: Fx = Fx::ONE;

impl Mat4 {
    /// The identity matrix.
    pub const IDENTITY: Self =
        Self::from_cols(Vec4::new(I, O, O, O), Vec4::new(O, I, O, O), Vec4::new(O, O, I, O), Vec4::new(O, O, O, I));

    /// The zero matrix.
    pub const ZERO: Self = Self::from_cols(Vec4::ZERO, Vec4::ZERO, Vec4::ZERO, Vec4::ZERO);

    /// Builds a matrix from its four columns.
    #[inline]
    #[must_use]
    pub const fn from_cols(c0: Vec4, c1: Vec4, c2: Vec4, c3: Vec4) -> Self {
        Self { cols: [c0, c1, c2, c3] }
    }

    /// Builds a matrix from rows, the way matrices are printed in the notes.
    #[must_use]
    pub const fn from_rows(r: [[Fx; 4]; 4]) -> Self {
        Self::from_cols(
            Vec4::new(r[0][0], r[1][0], r[2][0], r[3][0]),
            Vec4::new(r[0][1], r[1][1], r[2][1], r[3][1]),
            Vec4::new(r[0][2], r[1][2], r[2][2], r[3][2]),
            Vec4::new(r[0][3], r[1][3], r[2][3], r[3][3]),
        )
    }

    /// Builds a matrix from rows of `f32` at the API edge (saturating, NaN
    /// becomes zero; see [`fx`](super::fx)).
    #[must_use]
    pub fn from_rows_f32(r: [[f32; 4]; 4]) -> Self {
        let mut m = [[Fx::ZERO; 4]; 4];
        for (row, src) in m.iter_mut().zip(r.iter()) {
            for (e, s) in row.iter_mut().zip(src.iter()) {
                *e = super::fx(*s);
            }
        }
        Self::from_rows(m)
    }

    /// The entry in row `row` and column `col` (both 0..4; other values
    /// are taken modulo 4).
    #[inline]
    #[must_use]
    pub const fn get(&self, row: usize, col: usize) -> Fx {
        let c = &self.cols[col & 3];
        match row & 3 {
            0 => c.x,
            1 => c.y,
            2 => c.z,
            _ => c.w,
        }
    }

    /// Row `i` (taken modulo 4) as a vector.
    #[inline]
    #[must_use]
    pub const fn row(&self, i: usize) -> Vec4 {
        Vec4::new(self.get(i, 0), self.get(i, 1), self.get(i, 2), self.get(i, 3))
    }

    /// The rows as arrays.
    #[must_use]
    pub const fn to_rows(&self) -> [[Fx; 4]; 4] {
        let mut out = [[Fx::ZERO; 4]; 4];
        let mut i = 0;
        while i < 4 {
            out[i] = self.row(i).to_array();
            i += 1;
        }
        out
    }

    /// The transpose.
    #[must_use]
    pub const fn transpose(&self) -> Self {
        Self::from_cols(self.row(0), self.row(1), self.row(2), self.row(3))
    }

    /// `M * v`: each component is a sum of four products accumulated in
    /// 32.32 and rounded once.
    #[inline]
    #[must_use]
    pub fn mul_vec4(&self, v: Vec4) -> Vec4 {
        let [c0, c1, c2, c3] = self.cols;
        let (x, y, z, w) = (v.x.to_bits() as i64, v.y.to_bits() as i64, v.z.to_bits() as i64, v.w.to_bits() as i64);
        let row = |a: Fx, b: Fx, c: Fx, d: Fx| {
            let acc = (a.to_bits() as i64 * x)
                .saturating_add(b.to_bits() as i64 * y)
                .saturating_add(c.to_bits() as i64 * z)
                .saturating_add(d.to_bits() as i64 * w);
            super::fixed_point::from_wide(acc)
        };
        Vec4::new(
            row(c0.x, c1.x, c2.x, c3.x),
            row(c0.y, c1.y, c2.y, c3.y),
            row(c0.z, c1.z, c2.z, c3.z),
            row(c0.w, c1.w, c2.w, c3.w),
        )
    }

    /// Transforms a point `(x, y, z, 1)`; returns the homogeneous result.
    #[inline]
    #[must_use]
    pub fn transform_point(&self, p: Vec3) -> Vec4 {
        self.mul_vec4(p.to_point())
    }

    /// Transforms a direction `(x, y, z, 0)`: translation does not apply.
    #[inline]
    #[must_use]
    pub fn transform_vector(&self, v: Vec3) -> Vec3 {
        self.mul_vec4(v.to_direction()).truncate()
    }

    /// Transforms a point and divides by `w` (projection to Cartesian);
    /// `None` when the transformed `w` is zero.
    #[must_use]
    pub fn project_point(&self, p: Vec3) -> Option<Vec3> {
        self.transform_point(p).try_to_cartesian()
    }

    /// The determinant, exact up to the final rounding, saturated to [`Fx`].
    #[must_use]
    pub fn determinant(&self) -> Fx {
        let (_, det) = self.cofactors();
        // det has 48 fractional bits.
        let v = super::fixed_point::round_shift_i128(det, 32);
        Fx::from_bits(saturate_i32(v.clamp(i64::MIN as i128, i64::MAX as i128) as i64))
    }

    /// The inverse, or `None` if the matrix is singular (or so close to
    /// singular that the inverse leaves the [`Fx`] range).
    ///
    /// Computed from exact `i128` cofactors and one rounded division per
    /// entry, so for well-conditioned matrices `M * M^-1` is the identity to
    /// within a few steps.
    #[must_use]
    pub fn try_inverse(&self) -> Option<Self> {
        let (cof, det) = self.cofactors();
        if det == 0 {
            return None;
        }
        let mut out = [[Fx::ZERO; 4]; 4];
        for (i, row) in out.iter_mut().enumerate() {
            for (j, e) in row.iter_mut().enumerate() {
                // inverse[i][j] = cofactor[j][i] / det. cof has 32 fractional
                // bits, det 48; shift the numerator by 32 for a 16-bit result.
                let n = cof[j][i].checked_shl(32)?;
                let q = div_round_i128(n, det);
                if q > i32::MAX as i128 || q < i32::MIN as i128 {
                    return None;
                }
                *e = Fx::from_bits(q as i32);
            }
        }
        Some(Self::from_rows(out))
    }

    /// The inverse, or the zero matrix if it has none.
    #[must_use]
    pub fn inverse_or_zero(&self) -> Self {
        self.try_inverse().unwrap_or(Self::ZERO)
    }

    /// Cofactor matrix (32 fractional bits) and determinant (48 bits).
    fn cofactors(&self) -> ([[i128; 4]; 4], i128) {
        let m = self.to_rows();
        let a = |r: usize, c: usize| m[r][c].to_bits() as i128;
        let mut cof = [[0i128; 4]; 4];
        for (r, row) in cof.iter_mut().enumerate() {
            for (c, e) in row.iter_mut().enumerate() {
                let rs = rows_except(r);
                let cs = rows_except(c);
                // 3x3 minor: 48 fractional bits, |minor| < 2^96.
                let minor = a(rs[0], cs[0]) * (a(rs[1], cs[1]) * a(rs[2], cs[2]) - a(rs[1], cs[2]) * a(rs[2], cs[1]))
                    - a(rs[0], cs[1]) * (a(rs[1], cs[0]) * a(rs[2], cs[2]) - a(rs[1], cs[2]) * a(rs[2], cs[0]))
                    + a(rs[0], cs[2]) * (a(rs[1], cs[0]) * a(rs[2], cs[1]) - a(rs[1], cs[1]) * a(rs[2], cs[0]));
                let minor = super::fixed_point::round_shift_i128(minor, FX_FRAC_BITS);
                *e = if (r + c) % 2 == 0 { minor } else { -minor };
            }
        }
        // |det| < 4 * 2^31 * 2^80 = 2^113.
        let det = (0..4).map(|c| a(0, c) * cof[0][c]).sum();
        (cof, det)
    }
}

const fn rows_except(i: usize) -> [usize; 3] {
    match i {
        0 => [1, 2, 3],
        1 => [0, 2, 3],
        2 => [0, 1, 3],
        _ => [0, 1, 2],
    }
}

fn div_round_i128(n: i128, d: i128) -> i128 {
    let neg = (n < 0) != (d < 0);
    let (n, d) = (n.unsigned_abs(), d.unsigned_abs());
    let q = ((n + d / 2) / d) as i128;
    if neg {
        -q
    } else {
        q
    }
}

impl Mul for Mat4 {
    type Output = Self;
    /// The product `self * rhs` (apply `rhs` first). Each entry is a row-column
    /// dot product accumulated in 32.32 and rounded once.
    fn mul(self, rhs: Self) -> Self {
        Self::from_cols(
            self.mul_vec4(rhs.cols[0]),
            self.mul_vec4(rhs.cols[1]),
            self.mul_vec4(rhs.cols[2]),
            self.mul_vec4(rhs.cols[3]),
        )
    }
}

impl Mul<Vec4> for Mat4 {
    type Output = Vec4;
    #[inline]
    fn mul(self, v: Vec4) -> Vec4 {
        self.mul_vec4(v)
    }
}

#[cfg(test)]
pub(crate) mod tests {
    use super::*;

    /// Largest entry-wise difference, in steps of 2^-16.
    pub(crate) fn max_diff_steps(a: &Mat4, b: &Mat4) -> i64 {
        let (a, b) = (a.to_rows(), b.to_rows());
        let mut d = 0;
        for r in 0..4 {
            for c in 0..4 {
                d = d.max((a[r][c].to_bits() as i64 - b[r][c].to_bits() as i64).abs());
            }
        }
        d
    }

    #[test]
    fn rows_and_columns() {
        let m = Mat4::from_rows_f32([
            [1.0, 2.0, 3.0, 4.0],
            [5.0, 6.0, 7.0, 8.0],
            [9.0, 10.0, 11.0, 12.0],
            [13.0, 14.0, 15.0, 16.0],
        ]);
        assert_eq!(m.get(0, 3), Fx::from_num(4));
        assert_eq!(m.cols[3], Vec4::from_f32(4.0, 8.0, 12.0, 16.0));
        assert_eq!(m.transpose().get(0, 3), Fx::from_num(13));
        assert_eq!(m * Vec4::from_f32(1.0, 0.0, 0.0, 1.0), Vec4::from_f32(5.0, 13.0, 21.0, 29.0));
        assert_eq!(m.determinant(), Fx::ZERO);
        assert_eq!(m.try_inverse(), None);
        assert_eq!(m.inverse_or_zero(), Mat4::ZERO);
    }

    #[test]
    fn general_inverse() {
        let m = Mat4::from_rows_f32([
            [2.0, 0.0, 1.0, 3.0],
            [1.0, 3.0, 0.0, -1.0],
            [0.0, 1.0, 4.0, 2.0],
            [0.0, 0.0, 0.0, 1.0],
        ]);
        let inv = m.try_inverse().unwrap();
        assert!(max_diff_steps(&(m * inv), &Mat4::IDENTITY) <= 2);
        assert!(max_diff_steps(&(inv * m), &Mat4::IDENTITY) <= 2);
        assert_eq!(m.determinant(), Fx::from_num(25));
    }

    #[test]
    fn extreme_entries_do_not_overflow() {
        let m = Mat4::from_rows([
            [Fx::MAX; 4],
            [Fx::MIN; 4],
            [Fx::MAX, Fx::MIN, Fx::MAX, Fx::MIN],
            [Fx::MIN, Fx::MAX, Fx::MIN, Fx::MAX],
        ]);
        let _ = m.try_inverse();
        let _ = m.determinant();
        let _ = m * m;
        let d = Mat4::from_rows([[Fx::MAX, O, O, O], [O, Fx::MAX, O, O], [O, O, Fx::MAX, O], [O, O, O, Fx::MAX]]);
        let inv = d.try_inverse().unwrap();
        assert_eq!(inv.get(0, 0), Fx::from_bits(2));
        let tiny = Mat4::from_rows([[Fx::DELTA, O, O, O], [O, I, O, O], [O, O, I, O], [O, O, O, I]]);
        assert_eq!(tiny.try_inverse(), None); // 65536 is outside the Fx range
    }
}
