//! [`Mat4`]: a 4x4 fixed-point matrix acting on column vectors.
//!
//! Stored column-major (`cols[j]` is column `j`), multiplied as `M * v` with
//! `v` a column vector, exactly as the matrices are written in the course
//! notes. Entries are [`Fx64`] (32.32): a composed model-view-projection
//! matrix keeps about 30 significant bits, which the sub-pixel precision of
//! the rasterizer needs. The constructors for transforms, views and
//! projections live in [`transform`](super::transform),
//! [`camera`](super::camera) and [`projection`](super::projection).

use super::fixed_point::{round_shift_i128, Fx};
use super::vec::{Vec3, Vec4};
use super::wide::{div_shift_round, narrow, saturate_i64, widen, DVec4, Fx64, FX64_FRAC_BITS};
use core::ops::Mul;

/// A 4x4 matrix of [`Fx64`], column-major, for column vectors (`M * v`).
///
/// A vertex shader applying the same matrix to every vertex should hold a
/// [`PreparedMat4`](super::PreparedMat4): the same products, with the
/// entries' ranges checked once instead of per vector on 32-bit cores.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub struct Mat4 {
    /// The four columns: the images of the x, y, z axes and of the origin
    /// (lecture 2: "the columns are the original axis system after
    /// transforming").
    pub cols: [DVec4; 4],
}

impl Default for Mat4 {
    fn default() -> Self {
        Self::IDENTITY
    }
}

const O: Fx64 = Fx64::ZERO;
const I: Fx64 = Fx64::ONE;

impl Mat4 {
    /// The identity matrix.
    pub const IDENTITY: Self =
        Self::from_cols(DVec4::new(I, O, O, O), DVec4::new(O, I, O, O), DVec4::new(O, O, I, O), DVec4::new(O, O, O, I));

    /// The zero matrix.
    pub const ZERO: Self = Self::from_cols(DVec4::ZERO, DVec4::ZERO, DVec4::ZERO, DVec4::ZERO);

    /// Builds a matrix from its four columns.
    #[inline]
    #[must_use]
    pub const fn from_cols(c0: DVec4, c1: DVec4, c2: DVec4, c3: DVec4) -> Self {
        Self { cols: [c0, c1, c2, c3] }
    }

    /// Builds a matrix from rows of [`Fx64`], the way matrices are printed in
    /// the notes.
    #[must_use]
    pub const fn from_rows_wide(r: [[Fx64; 4]; 4]) -> Self {
        Self::from_cols(
            DVec4::new(r[0][0], r[1][0], r[2][0], r[3][0]),
            DVec4::new(r[0][1], r[1][1], r[2][1], r[3][1]),
            DVec4::new(r[0][2], r[1][2], r[2][2], r[3][2]),
            DVec4::new(r[0][3], r[1][3], r[2][3], r[3][3]),
        )
    }

    /// Builds a matrix from rows of [`Fx`] (widened exactly).
    #[must_use]
    pub const fn from_rows(r: [[Fx; 4]; 4]) -> Self {
        let mut w = [[Fx64::ZERO; 4]; 4];
        let mut i = 0;
        while i < 16 {
            w[i / 4][i % 4] = widen(r[i / 4][i % 4]);
            i += 1;
        }
        Self::from_rows_wide(w)
    }

    /// Builds a matrix from rows of `f32` at the API edge (saturating, NaN
    /// becomes zero).
    #[must_use]
    pub fn from_rows_f32(r: [[f32; 4]; 4]) -> Self {
        let mut m = [[Fx64::ZERO; 4]; 4];
        for (row, src) in m.iter_mut().zip(r.iter()) {
            for (e, s) in row.iter_mut().zip(src.iter()) {
                *e = if s.is_nan() { Fx64::ZERO } else { Fx64::saturating_from_num(*s) };
            }
        }
        Self::from_rows_wide(m)
    }

    /// The entry in row `row` and column `col` (indices taken modulo 4).
    #[inline]
    #[must_use]
    pub const fn get(&self, row: usize, col: usize) -> Fx64 {
        let c = &self.cols[col & 3];
        match row & 3 {
            0 => c.x,
            1 => c.y,
            2 => c.z,
            _ => c.w,
        }
    }

    /// Row `i` (taken modulo 4).
    #[inline]
    #[must_use]
    pub const fn row(&self, i: usize) -> DVec4 {
        DVec4::new(self.get(i, 0), self.get(i, 1), self.get(i, 2), self.get(i, 3))
    }

    /// The rows as arrays.
    #[must_use]
    pub const fn to_rows(&self) -> [[Fx64; 4]; 4] {
        let mut out = [[Fx64::ZERO; 4]; 4];
        let mut i = 0;
        while i < 16 {
            out[i / 4][i % 4] = self.get(i / 4, i % 4);
            i += 1;
        }
        out
    }

    /// The transpose.
    #[must_use]
    pub const fn transpose(&self) -> Self {
        Self::from_cols(self.row(0), self.row(1), self.row(2), self.row(3))
    }

    /// `M * v` for a [`Vec4`]: each component is a sum of four exact products
    /// (48 fractional bits) rounded once to 32.32.
    #[inline]
    #[must_use]
    pub fn mul_vec4(&self, v: Vec4) -> DVec4 {
        let [x, y, z, w] = super::wide_mul::mat_vec_shr16(self, v.to_array().map(Fx::to_bits)).map(Fx64::from_bits);
        DVec4::new(x, y, z, w)
    }

    /// `M * v` for a [`DVec4`], 64 fractional bits rounded once (saturating).
    #[must_use]
    pub fn mul_dvec4(&self, v: DVec4) -> DVec4 {
        let r = |i: usize| Fx64::from_bits(saturate_i64(round_shift_i128(self.row(i).dot_wide(v), FX64_FRAC_BITS)));
        DVec4::new(r(0), r(1), r(2), r(3))
    }

    /// Transforms the point `(x, y, z, 1)`.
    #[inline]
    #[must_use]
    pub fn transform_point(&self, p: Vec3) -> DVec4 {
        self.mul_vec4(p.to_point())
    }

    /// Transforms a point and narrows `x, y, z` to a [`Vec3`] (for affine
    /// matrices, whose `w` stays 1).
    #[inline]
    #[must_use]
    pub fn transform_point3(&self, p: Vec3) -> Vec3 {
        self.transform_point(p).truncate()
    }

    /// Transforms a direction `(x, y, z, 0)` (translation does not apply),
    /// narrowed to a [`Vec3`].
    #[inline]
    #[must_use]
    pub fn transform_vector(&self, v: Vec3) -> Vec3 {
        // The rows of mul_vec4 without the unused w row.
        let b = v.to_direction().to_array().map(Fx::to_bits);
        let [x, y, z] = super::wide_mul::mat_vec_shr16(self, b).map(|c| narrow(Fx64::from_bits(c)));
        Vec3::new(x, y, z)
    }

    /// Transforms a point and divides by `w`; `None` when `w` is zero.
    #[must_use]
    pub fn project_point(&self, p: Vec3) -> Option<Vec3> {
        self.transform_point(p).try_to_cartesian()
    }

    /// The matrix with every entry narrowed to [`Fx`] and widened back
    /// (what a 16.16 matrix would hold); used to compare precision.
    #[must_use]
    pub fn rounded_to_fx(&self) -> Self {
        let mut r = self.to_rows();
        for row in r.iter_mut() {
            for e in row.iter_mut() {
                *e = widen(narrow(*e));
            }
        }
        Self::from_rows_wide(r)
    }

    /// The determinant, saturated to [`Fx64`].
    #[must_use]
    pub fn determinant(&self) -> Fx64 {
        let (_, det, shifts) = self.cofactors();
        // det(E) = det' 2^40 2^(sum s_i); the raw Fx64 value is that times 2^-96.
        let e: i32 = shifts.iter().sum::<i32>() - 56;
        let v = if e >= 0 {
            det.checked_shl(e as u32).unwrap_or(if det < 0 { i128::MIN } else { i128::MAX })
        } else {
            round_shift_i128(det, (-e).min(127) as u32)
        };
        Fx64::from_bits(saturate_i64(v))
    }

    /// The inverse, or `None` if the matrix is singular (or its inverse leaves
    /// the [`Fx64`] range).
    ///
    /// Each row is first scaled by a power of two so its largest entry has 40
    /// significant bits (exact, and undone afterwards), then the cofactors are
    /// formed exactly in `i128` and each entry takes one rounded division:
    /// for well-conditioned matrices `M * M^-1` is the identity to within a
    /// few 2^-32.
    #[must_use]
    pub fn try_inverse(&self) -> Option<Self> {
        let (cof, det, shifts) = self.cofactors();
        if det == 0 {
            return None;
        }
        let mut out = [[Fx64::ZERO; 4]; 4];
        for (i, row) in out.iter_mut().enumerate() {
            for (j, e) in row.iter_mut().enumerate() {
                // E^-1 = A^-1 D with A = D E, D = diag(2^-s): entry (i, j) is
                // adj(A)[i][j] / det(A) * 2^-s_j, and raw Fx64 adds 2^64.
                let k = 64 - shifts[j];
                let q = if k >= 0 {
                    div_shift_round(cof[j][i], det, k as u32)?
                } else {
                    round_shift_i128(div_shift_round(cof[j][i], det, 0)?, (-k) as u32)
                };
                if q > i64::MAX as i128 || q < i64::MIN as i128 {
                    return None;
                }
                *e = Fx64::from_bits(q as i64);
            }
        }
        Some(Self::from_rows_wide(out))
    }

    /// The inverse, or the zero matrix if it has none.
    #[must_use]
    pub fn inverse_or_zero(&self) -> Self {
        self.try_inverse().unwrap_or(Self::ZERO)
    }

    /// For `A = D E` (each row of the raw entries `E` scaled by `2^-s_i` so
    /// its largest entry has 40 bits): the cofactors of `A` divided by 2^40
    /// (so `cof[r][c]` is the cofactor of entry `(r, c)`), `det(A) / 2^40`,
    /// and the shifts `s_i`.
    fn cofactors(&self) -> ([[i128; 4]; 4], i128, [i32; 4]) {
        let m = self.to_rows();
        let mut a = [[0i128; 4]; 4];
        let mut shifts = [0i32; 4];
        for r in 0..4 {
            let max = m[r].iter().map(|e| e.to_bits().unsigned_abs()).max().unwrap_or(0);
            let s = if max == 0 { 0 } else { (64 - max.leading_zeros()) as i32 - 40 };
            shifts[r] = s;
            for c in 0..4 {
                let v = m[r][c].to_bits() as i128;
                a[r][c] = if s >= 0 { round_shift_i128(v, s as u32) } else { v << (-s) as u32 };
            }
        }
        let mut cof = [[0i128; 4]; 4];
        for (r, row) in cof.iter_mut().enumerate() {
            for (c, e) in row.iter_mut().enumerate() {
                let rs = others(r);
                let cs = others(c);
                let g = |i: usize, j: usize| a[rs[i]][cs[j]];
                // |minor| < 6 * 2^120.
                let minor = g(0, 0) * (g(1, 1) * g(2, 2) - g(1, 2) * g(2, 1))
                    - g(0, 1) * (g(1, 0) * g(2, 2) - g(1, 2) * g(2, 0))
                    + g(0, 2) * (g(1, 0) * g(2, 1) - g(1, 1) * g(2, 0));
                let minor = round_shift_i128(minor, 40);
                *e = if (r + c) % 2 == 0 { minor } else { -minor };
            }
        }
        // |det| < 4 * 2^40 * 2^83.
        let det = (0..4).map(|c| a[0][c] * cof[0][c]).sum();
        (cof, det, shifts)
    }
}

const fn others(i: usize) -> [usize; 3] {
    match i {
        0 => [1, 2, 3],
        1 => [0, 2, 3],
        2 => [0, 1, 3],
        _ => [0, 1, 2],
    }
}

impl Mul for Mat4 {
    type Output = Self;
    /// The product `self * rhs` (apply `rhs` first); each entry is exact
    /// before one rounding to 32.32.
    fn mul(self, rhs: Self) -> Self {
        Self::from_cols(
            self.mul_dvec4(rhs.cols[0]),
            self.mul_dvec4(rhs.cols[1]),
            self.mul_dvec4(rhs.cols[2]),
            self.mul_dvec4(rhs.cols[3]),
        )
    }
}

impl Mul<Vec4> for Mat4 {
    type Output = DVec4;
    #[inline]
    fn mul(self, v: Vec4) -> DVec4 {
        self.mul_vec4(v)
    }
}

impl Mul<DVec4> for Mat4 {
    type Output = DVec4;
    #[inline]
    fn mul(self, v: DVec4) -> DVec4 {
        self.mul_dvec4(v)
    }
}

#[cfg(test)]
pub(crate) mod tests {
    use super::*;

    /// Largest entry-wise difference, in units of 2^-32.
    pub(crate) fn max_diff(a: &Mat4, b: &Mat4) -> i64 {
        let (a, b) = (a.to_rows(), b.to_rows());
        let mut d = 0i64;
        for r in 0..4 {
            for c in 0..4 {
                d = d.max((a[r][c].to_bits().saturating_sub(b[r][c].to_bits())).saturating_abs());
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
        assert_eq!(m.get(0, 3), Fx64::from_num(4));
        assert_eq!(m.transpose().get(0, 3), Fx64::from_num(13));
        assert_eq!(m * Vec4::from_f32(1.0, 0.0, 0.0, 1.0), DVec4::from_vec4(Vec4::from_f32(5.0, 13.0, 21.0, 29.0)));
        assert_eq!(m.determinant(), Fx64::ZERO);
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
        assert!(max_diff(&(m * inv), &Mat4::IDENTITY) <= 4);
        assert!(max_diff(&(inv * m), &Mat4::IDENTITY) <= 4);
        assert_eq!(m.determinant(), Fx64::from_num(25));
        // Large entries: scaled before the cofactors.
        let big = Mat4::from_rows_f32([
            [20000.0, 0.0, 0.0, 1.0],
            [0.0, 0.001, 0.0, 0.0],
            [0.0, 0.0, 3.0, 0.0],
            [0.0, 0.0, 0.0, 1.0],
        ]);
        let inv = big.try_inverse().unwrap();
        assert!((inv.get(0, 0).to_num::<f64>() - 1.0 / 20000.0).abs() < 1e-9);
        assert!((inv.get(1, 1).to_num::<f64>() - 1.0 / big.get(1, 1).to_num::<f64>()).abs() < 1e-6);
    }

    #[test]
    fn extreme_entries_do_not_overflow() {
        let mx = Fx64::MAX;
        let mn = Fx64::MIN;
        let m = Mat4::from_rows_wide([[mx; 4], [mn; 4], [mx, mn, mx, mn], [mn, mx, mn, mx]]);
        let _ = m.try_inverse();
        let _ = m.determinant();
        let _ = m * m;
        let _ = m * Vec4::new(Fx::MAX, Fx::MIN, Fx::MAX, Fx::MIN);
        let tiny = Mat4::from_rows_wide([[Fx64::DELTA, O, O, O], [O, I, O, O], [O, O, I, O], [O, O, O, I]]);
        assert_eq!(tiny.try_inverse(), None); // 2^32 is outside the Fx64 range
        let _ = narrow(Fx64::ZERO);
    }
}
