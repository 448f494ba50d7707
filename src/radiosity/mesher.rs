//! [`Surface`] and [`mesh_surfaces`]: dividing large polygons into patches
//! (lecture 14, "for large polygons we need to subdivide them").

use super::Patch;
use crate::color::RgbFx;
use crate::math::{Fx, Vec3};
use crate::Error;

/// A planar quadrilateral surface `c0 c1 c2 c3` (counter-clockwise around
/// its front side) to be divided into `nu x nv` patches: `nu` along
/// `c0 -> c1`, `nv` along `c0 -> c3`. Corners may form any planar convex
/// quadrilateral; patch corners are bilinear in it.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub struct Surface {
    /// The corners.
    pub corners: [Vec3; 4],
    /// Patches along `c0 -> c1`.
    pub nu: u16,
    /// Patches along `c0 -> c3`.
    pub nv: u16,
    /// `R` per channel.
    pub reflectance: RgbFx,
    /// `E` per channel.
    pub emission: RgbFx,
}

impl Surface {
    /// The number of patches, `nu nv`.
    #[must_use]
    pub fn patch_count(&self) -> usize {
        self.nu as usize * self.nv as usize
    }

    /// The point at grid vertex `(a, b)`, `0 <= a <= nu`, `0 <= b <= nv`
    /// (bilinear in the corners, exact fractions rounded once).
    #[must_use]
    pub fn vertex(&self, a: u16, b: u16) -> Vec3 {
        let (nu, nv) = (self.nu.max(1) as i64, self.nv.max(1) as i64);
        let (a, b) = (a.min(self.nu) as i64, b.min(self.nv) as i64);
        let [c0, c1, c2, c3] = self.corners;
        let w = [(nu - a) * (nv - b), a * (nv - b), a * b, (nu - a) * b];
        let d = nu * nv;
        // In i128: each weight is below 2^32 and a coordinate below 2^31.
        let comp = |f: fn(&Vec3) -> Fx| {
            let n: i128 = [c0, c1, c2, c3].iter().zip(w).map(|(c, k)| f(c).to_bits() as i128 * k as i128).sum();
            let d = d as i128;
            Fx::from_bits(((2 * n + d).div_euclid(2 * d)) as i32)
        };
        Vec3::new(comp(|v| v.x), comp(|v| v.y), comp(|v| v.z))
    }

    /// Patch `(i, j)` of the grid (`i` along `c0 -> c1`).
    #[must_use]
    pub fn patch(&self, i: u16, j: u16) -> Patch {
        // `vertex` clamps to the grid, so the last patch's far corners saturate.
        let (i1, j1) = (i.saturating_add(1), j.saturating_add(1));
        let p = [self.vertex(i, j), self.vertex(i1, j), self.vertex(i1, j1), self.vertex(i, j1)];
        Patch::new(p, self.reflectance, self.emission)
    }
}

/// Writes the patches of every surface into `out`, surface after surface,
/// row `j` after row `j` (patch `(i, j)` of surface `s` is at
/// `first[s] + j nu + i`), and returns how many were written.
/// [`Error::ScratchTooSmall`] when `out` is too short.
pub fn mesh_surfaces(surfaces: &[Surface], out: &mut [Patch]) -> Result<usize, Error> {
    let needed: usize = surfaces.iter().map(Surface::patch_count).sum();
    if out.len() < needed {
        return Err(Error::ScratchTooSmall { needed, available: out.len() });
    }
    let mut k = 0;
    for s in surfaces {
        for j in 0..s.nv {
            for i in 0..s.nu {
                out[k] = s.patch(i, j);
                k += 1;
            }
        }
    }
    Ok(k)
}
