//! Solving `B_i = E_i + R_i sum_j B_j F_ij` by gathering (lecture 14,
//! "Inverting the matrix", "Gauss-Seidel method for solving equations").

use super::{FormFactors, Patch};
use crate::color::RgbFx;
use crate::math::fixed_point::{mul, round_shift_i128, saturate_i32};
use crate::math::Fx;
use crate::Error;

/// `E_i + R_i sum_j F_ij B_j` for one patch and channel set: the row sum is
/// exact in 48 fractional bits (`i128`) and rounded once.
fn gather(f: &FormFactors<'_>, patches: &[Patch], i: usize, b: &[RgbFx]) -> RgbFx {
    let mut acc = [0i128; 3];
    for (j, bj) in b.iter().enumerate() {
        let fij = f.get(i, j) as i128;
        if fij == 0 {
            continue;
        }
        for (a, c) in acc.iter_mut().zip(bj.to_array()) {
            *a += fij * c.to_bits() as i128;
        }
    }
    let Some(p) = patches.get(i) else { return RgbFx::BLACK };
    let incident = acc
        .map(|a| Fx::from_bits(saturate_i32(round_shift_i128(a, 32).clamp(i64::MIN as i128, i64::MAX as i128) as i64)));
    p.emission + p.reflectance * RgbFx::from_array(incident)
}

fn check(f: &FormFactors<'_>, patches: &[Patch], b: &[RgbFx]) -> Result<(), Error> {
    for len in [patches.len(), b.len()] {
        if len != f.len() {
            return Err(Error::BufferSize { expected: f.len(), actual: len });
        }
    }
    Ok(())
}

/// One sweep of the notes' iteration `B_i^k = E_i + R_i sum_j B_j^(k-1) F_ij`:
/// every patch gathers from the previous estimate `prev`, into `next`.
/// This is the update the notes' three-patch table follows (step 1: 0, 5, 0;
/// step 2: 0.5, 5, 0.3; step 3: 0.515, 5.095, 0.31).
pub fn jacobi_step(f: &FormFactors<'_>, patches: &[Patch], prev: &[RgbFx], next: &mut [RgbFx]) -> Result<(), Error> {
    check(f, patches, prev)?;
    check(f, patches, next)?;
    for (i, out) in next.iter_mut().enumerate() {
        *out = gather(f, patches, i, prev);
    }
    Ok(())
}

/// One Gauss-Seidel sweep in place: patch `i` gathers from the values
/// already updated in this sweep for `j < i` ("the update equations"),
/// which converges at least as fast as [`jacobi_step`] for the diagonally
/// dominant radiosity matrix.
pub fn gauss_seidel_step(f: &FormFactors<'_>, patches: &[Patch], b: &mut [RgbFx]) -> Result<(), Error> {
    check(f, patches, b)?;
    for i in 0..b.len() {
        let v = gather(f, patches, i, b);
        b[i] = v;
    }
    Ok(())
}

/// `sweeps` Gauss-Seidel sweeps from `b` (start from `B = 0` or `B = E`),
/// calling `after(k, b)` after sweep `k` (1-based) so a partial solution
/// can be displayed ("the image will start dark and progressively
/// illuminate as the iteration proceeds").
pub fn gauss_seidel(
    f: &FormFactors<'_>,
    patches: &[Patch],
    b: &mut [RgbFx],
    sweeps: usize,
    mut after: impl FnMut(usize, &[RgbFx]),
) -> Result<(), Error> {
    for k in 1..=sweeps {
        gauss_seidel_step(f, patches, b)?;
        after(k, b);
    }
    Ok(())
}

/// The largest change of any channel between two estimates (for a
/// convergence test).
#[must_use]
pub fn max_change(a: &[RgbFx], b: &[RgbFx]) -> Fx {
    a.iter()
        .zip(b)
        .flat_map(|(x, y)| x.zip(*y, |p, q| p.saturating_sub(q).saturating_abs()).to_array())
        .max()
        .unwrap_or(Fx::ZERO)
}

/// The share `R_j (F_ji dB_i)` one patch receives from a shot (the shooting solver's update).
pub(crate) fn reflect_share(r: RgbFx, f: u32, db: RgbFx) -> RgbFx {
    let share = db.map(|c| Fx::from_bits(saturate_i32(((c.to_bits() as i64 * f as i64) + (1 << 31)) >> 32)));
    RgbFx::from_array([mul(r.r, share.r), mul(r.g, share.g), mul(r.b, share.b)])
}
