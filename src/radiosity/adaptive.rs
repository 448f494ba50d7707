//! Adaptive subdivision (lecture 14, "Adaptive meshing (a posteriori)",
//! "Subdivision of patches"): where neighbouring patches differ by more
//! than a threshold, split them into smaller elements.

use super::{Patch, Surface};
use crate::color::RgbFx;
use crate::math::Fx;
use crate::Error;

/// Marks the patches of `surface` (radiosities `b_s` in mesh order) whose
/// radiosity differs from a 4-neighbour's by more than `threshold` in some
/// channel; returns how many were marked. [`Error::BufferSize`] unless
/// `b_s` and `marks` have one element per patch.
pub fn mark_discontinuities(
    surface: &Surface,
    b_s: &[RgbFx],
    threshold: Fx,
    marks: &mut [bool],
) -> Result<usize, Error> {
    let n = surface.patch_count();
    for len in [b_s.len(), marks.len()] {
        if len != n {
            return Err(Error::BufferSize { expected: n, actual: len });
        }
    }
    let (nu, nv) = (surface.nu as usize, surface.nv as usize);
    let differs = |a: RgbFx, b: RgbFx| {
        a.zip(b, |p, q| p.saturating_sub(q).saturating_abs()).to_array().iter().any(|d| *d > threshold)
    };
    marks.fill(false);
    for j in 0..nv {
        for i in 0..nu {
            let k = j * nu + i;
            let right = i + 1 < nu && differs(b_s[k], b_s[k + 1]);
            let up = j + 1 < nv && differs(b_s[k], b_s[k + nu]);
            if right {
                marks[k] = true;
                marks[k + 1] = true;
            }
            if up {
                marks[k] = true;
                marks[k + nu] = true;
            }
        }
    }
    Ok(marks.iter().filter(|&&m| m).count())
}

/// The patches of `surface` with every marked one replaced by its four
/// quarter elements (the same reflectance and emission, a quarter of the
/// area), written to `out`; returns the count. A new solve on the refined
/// patches then resolves the discontinuity. [`Error::ScratchTooSmall`] when
/// `out` is too short, [`Error::BufferSize`] for a wrong `marks` length,
/// [`Error::InvalidDimensions`] for a grid of more than 32,767 patches a
/// side (its quarters are no `Surface`).
pub fn subdivide_marked(surface: &Surface, marks: &[bool], out: &mut [Patch]) -> Result<usize, Error> {
    if marks.len() != surface.patch_count() {
        return Err(Error::BufferSize { expected: surface.patch_count(), actual: marks.len() });
    }
    if surface.nu > i16::MAX as u16 || surface.nv > i16::MAX as u16 {
        return Err(Error::InvalidDimensions);
    }
    let needed = surface.patch_count() + 3 * marks.iter().filter(|&&m| m).count();
    if out.len() < needed {
        return Err(Error::ScratchTooSmall { needed, available: out.len() });
    }
    // The same surface at twice the resolution gives the quarters exactly.
    let fine = Surface { nu: 2 * surface.nu, nv: 2 * surface.nv, ..*surface };
    let mut k = 0;
    for j in 0..surface.nv {
        for i in 0..surface.nu {
            if marks[(j as usize) * surface.nu as usize + i as usize] {
                for (di, dj) in [(0, 0), (1, 0), (0, 1), (1, 1)] {
                    out[k] = fine.patch(2 * i + di, 2 * j + dj);
                    k += 1;
                }
            } else {
                out[k] = surface.patch(i, j);
                k += 1;
            }
        }
    }
    Ok(k)
}
