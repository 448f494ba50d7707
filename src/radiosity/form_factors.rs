//! [`FormFactors`]: the matrix `F_ij` in caller memory, reciprocity, and
//! [`FormFactorRows`], where the solvers get rows from.

use super::{Hemicube, Patch};
use crate::Error;

/// The form factor from patch `i` to patch `j`, `F_ij`, as a 0.32 fraction
/// (`value / 2^32`; a form factor is below 1).
pub type FormFactor = u32;

/// `F_ji = F_ij |A_i| / |A_j|` (lecture 14, "form factor reciprocity"),
/// saturating below 1; 0 when `|A_j| = 0`.
#[must_use]
pub fn reciprocal(f_ij: FormFactor, a_i: crate::math::Fx, a_j: crate::math::Fx) -> FormFactor {
    let (ai, aj) = (a_i.to_bits().max(0) as u64, a_j.to_bits().max(0) as u64);
    if aj == 0 {
        return 0;
    }
    ((f_ij as u64 * ai + aj / 2) / aj).min(u32::MAX as u64) as u32
}

/// Something that yields row `i` of the form factor matrix: a stored
/// [`FormFactors`] or a [`Hemicube`] computing it on demand (progressive
/// refinement needs one row per step, so the matrix need never be stored).
pub trait FormFactorRows {
    /// Writes `F_ij` for all `j` into `row` (`row.len() == patches.len()`).
    fn row(&mut self, patches: &[Patch], i: usize, row: &mut [FormFactor]) -> Result<(), Error>;
}

impl<const HALF: usize> FormFactorRows for Hemicube<'_, HALF> {
    fn row(&mut self, patches: &[Patch], i: usize, row: &mut [FormFactor]) -> Result<(), Error> {
        self.form_factors(patches, i, row)
    }
}

/// An `n x n` form factor matrix, row-major over a caller slice
/// (`4 n^2` bytes: the notes' "we will need four bytes for each").
#[derive(Debug)]
pub struct FormFactors<'a> {
    n: usize,
    data: &'a mut [FormFactor],
}

impl<'a> FormFactors<'a> {
    /// A zero matrix for `n` patches; [`Error::BufferSize`] unless
    /// `data.len() == n^2`.
    pub fn new(n: usize, data: &'a mut [FormFactor]) -> Result<Self, Error> {
        let expected = n.checked_mul(n).ok_or(Error::OutOfRange)?;
        if data.len() != expected {
            return Err(Error::BufferSize { expected, actual: data.len() });
        }
        data.fill(0);
        Ok(Self { n, data })
    }

    /// The matrix from `f64` entries at the API edge (e.g. the notes'
    /// worked examples), rounded to 0.32 and clamped to `[0, 1)`; NaN is 0.
    pub fn from_f64(n: usize, data: &'a mut [FormFactor], entries: &[f64]) -> Result<Self, Error> {
        let m = Self::new(n, data)?;
        if entries.len() != m.data.len() {
            return Err(Error::BufferSize { expected: m.data.len(), actual: entries.len() });
        }
        for (d, &e) in m.data.iter_mut().zip(entries) {
            *d = if e.is_nan() { 0 } else { (e.clamp(0.0, 1.0) * 4_294_967_296.0 + 0.5).min(u32::MAX as f64) as u32 };
        }
        Ok(m)
    }

    /// Fills every row with `source` (e.g. a hemicube per patch).
    pub fn compute<S: FormFactorRows>(&mut self, patches: &[Patch], source: &mut S) -> Result<(), Error> {
        if patches.len() != self.n {
            return Err(Error::BufferSize { expected: self.n, actual: patches.len() });
        }
        for (i, row) in self.data.chunks_exact_mut(self.n.max(1)).enumerate() {
            source.row(patches, i, row)?;
        }
        Ok(())
    }

    /// The number of patches.
    #[must_use]
    pub fn len(&self) -> usize {
        self.n
    }

    /// Whether the matrix is empty.
    #[must_use]
    pub fn is_empty(&self) -> bool {
        self.n == 0
    }

    /// `F_ij`, 0 outside the matrix.
    #[must_use]
    pub fn get(&self, i: usize, j: usize) -> FormFactor {
        if i >= self.n || j >= self.n {
            return 0;
        }
        self.data.get(i * self.n + j).copied().unwrap_or(0)
    }

    /// Row `i`, or an empty slice outside the matrix.
    #[must_use]
    pub fn row_slice(&self, i: usize) -> &[FormFactor] {
        self.data.get(i * self.n..(i + 1) * self.n).unwrap_or(&[])
    }
}

impl FormFactorRows for FormFactors<'_> {
    fn row(&mut self, _: &[Patch], i: usize, row: &mut [FormFactor]) -> Result<(), Error> {
        let src = self.row_slice(i);
        if src.len() != row.len() {
            return Err(Error::BufferSize { expected: src.len(), actual: row.len() });
        }
        row.copy_from_slice(src);
        Ok(())
    }
}
