//! [`UniformGrid`]: the regular grid of lecture 11.

use super::{Aabb, Geometry, Hit, Intersector, Mailbox, Ray, RayStats};
use crate::math::{fx_bits, Fx};
use crate::Error;

/// Caller memory for a [`UniformGrid`]; [`UniformGrid::required`] gives
/// the sizes.
#[derive(Debug)]
pub struct GridMemory<'a> {
    /// Cell list offsets: at least `cells + 1` elements.
    pub starts: &'a mut [u32],
    /// Cell lists (item indices), then the unbounded items.
    pub refs: &'a mut [u32],
    /// Mailbox marks: one per item.
    pub marks: &'a mut [u32],
}

/// Items are binned with their boxes grown by this much (2^-12), so a ray
/// whose entry cell is rounded across a boundary still meets them.
const BIN_MARGIN: Fx = fx_bits(16);

/// The regular grid of lecture 11 with a 3D-DDA walk and
/// mailboxing.
///
/// "Find the bounding box of the scene, choose a grid resolution
/// `(n_x, n_y, n_z)`, insert primitives into every cell they overlap; for
/// each cell along a ray: if it contains an intersection, return the
/// closest; mark objects so they are not re-intersected; do not return
/// intersections beyond the cell (there may be something closer)."
///
/// The cell lists live in caller memory in compressed form: `starts[c]..
/// starts[c + 1]` indexes `refs` for cell `c`. The walk is the 3D-DDA of
/// Amanatides and Woo: per axis the parameter `t_max` of the next cell
/// boundary and the step `t_delta` between boundaries, both from the ray's
/// stored `1 / d` (no division per cell). Unbounded items (planes) are kept
/// in a separate list and tested for every ray.
#[derive(Debug)]
pub struct UniformGrid<'a, G: ?Sized> {
    geometry: &'a G,
    bounds: Aabb,
    dims: [u32; 3],
    cell: [i64; 3],
    starts: &'a [u32],
    refs: &'a [u32],
    unbounded: core::ops::Range<usize>,
    mailbox: Mailbox<'a>,
}

struct Layout {
    bounds: Aabb,
    dims: [u32; 3],
    cell: [i64; 3],
}

impl Layout {
    fn new<G: Geometry + ?Sized>(g: &G, dims: [u32; 3]) -> Self {
        let bounds = (0..g.len()).filter_map(|i| g.bounds(i)).fold(Aabb::EMPTY, Aabb::union);
        let dims = dims.map(|d| d.clamp(1, 1024));
        let (mn, mx) = (bounds.min.to_array(), bounds.max.to_array());
        let cell = core::array::from_fn(|a| {
            let span = (mx[a].to_bits() as i64 - mn[a].to_bits() as i64).max(1);
            (span + dims[a] as i64 - 1) / dims[a] as i64 + 1
        });
        Self { bounds, dims, cell }
    }

    fn cells(&self) -> usize {
        self.dims.iter().map(|&d| d as usize).product()
    }

    fn index(&self, a: usize, v: Fx) -> u32 {
        let off = v.to_bits() as i64 - self.bounds.min.to_array()[a].to_bits() as i64;
        (off.div_euclid(self.cell[a])).clamp(0, self.dims[a] as i64 - 1) as u32
    }

    fn range(&self, b: &Aabb) -> [(u32, u32); 3] {
        let b = b.expanded(BIN_MARGIN);
        let (lo, hi) = (b.min.to_array(), b.max.to_array());
        core::array::from_fn(|a| (self.index(a, lo[a]), self.index(a, hi[a])))
    }

    fn flat(&self, c: [u32; 3]) -> usize {
        (c[2] as usize * self.dims[1] as usize + c[1] as usize) * self.dims[0] as usize + c[0] as usize
    }

    /// How many cells [`for_each_cell`](Self::for_each_cell) visits for `b`:
    /// the product of its index ranges, without visiting them.
    fn cell_count(&self, b: &Aabb) -> usize {
        let len = |(lo, hi): (u32, u32)| if hi < lo { 0 } else { (hi - lo) as usize + 1 };
        self.range(b).into_iter().fold(1usize, |n, r| n.saturating_mul(len(r)))
    }

    fn for_each_cell(&self, b: &Aabb, mut f: impl FnMut(usize)) {
        let [(x0, x1), (y0, y1), (z0, z1)] = self.range(b);
        for z in z0..=z1 {
            for y in y0..=y1 {
                for x in x0..=x1 {
                    f(self.flat([x, y, z]));
                }
            }
        }
    }
}

impl<'a, G: Geometry + ?Sized> UniformGrid<'a, G> {
    /// A resolution for about `density` cells per bounded item, shaped like
    /// the scene's bounding box (the notes: `grid_x` need not equal `grid_y`).
    #[must_use]
    pub fn dims_for(geometry: &G, density: u32) -> [u32; 3] {
        let l = Layout::new(geometry, [1, 1, 1]);
        let n = (0..geometry.len()).filter(|&i| geometry.bounds(i).is_some()).count().max(1) as u128;
        // Extents relative to the largest (0.16), then D^3 r_x r_y r_z = density n.
        let m = l.cell.iter().copied().max().unwrap_or(1).max(1) as u128;
        let r = l.cell.map(|c| ((c.max(1) as u128) << 16) / m);
        let prod = (r[0] * r[1] * r[2]).max(1);
        let d = icbrt(((density.max(1) as u128 * n) << 48) / prod) as u128;
        r.map(|ra| ((d * ra) >> 16).clamp(1, 128) as u32)
    }

    /// `(starts, refs)`: the sizes of [`GridMemory::starts`] and
    /// [`GridMemory::refs`] a grid of `dims` over `geometry` needs.
    #[must_use]
    pub fn required(geometry: &G, dims: [u32; 3]) -> (usize, usize) {
        let l = Layout::new(geometry, dims);
        // Counted per item as the product of its cell ranges: visiting the
        // cells took seconds for an item spanning a 1024^3 grid.
        let mut refs = 0usize;
        for i in 0..geometry.len() {
            let n = geometry.bounds(i).map_or(1, |b| l.cell_count(&b));
            refs = refs.saturating_add(n);
        }
        (l.cells() + 1, refs)
    }

    /// Builds the grid in `mem`. Errors: [`Error::ScratchTooSmall`] when a
    /// slice of `mem` is shorter than [`required`](Self::required) (or
    /// `marks` than the item count), [`Error::OutOfRange`] for more than
    /// 2^32 items.
    pub fn build(geometry: &'a G, dims: [u32; 3], mem: GridMemory<'a>) -> Result<Self, Error> {
        let n = geometry.len();
        if u32::try_from(n).is_err() {
            return Err(Error::OutOfRange);
        }
        if mem.marks.len() < n {
            return Err(Error::ScratchTooSmall { needed: n, available: mem.marks.len() });
        }
        let (need_starts, need_refs) = Self::required(geometry, dims);
        let l = Layout::new(geometry, dims);
        let cells = l.cells();
        let (have_starts, have_refs) = (mem.starts.len(), mem.refs.len());
        let starts = mem
            .starts
            .get_mut(..need_starts)
            .ok_or(Error::ScratchTooSmall { needed: need_starts, available: have_starts })?;
        let refs =
            mem.refs.get_mut(..need_refs).ok_or(Error::ScratchTooSmall { needed: need_refs, available: have_refs })?;
        // Count per cell, prefix-sum, fill with the offsets as cursors.
        starts.fill(0);
        for i in 0..n {
            if let Some(b) = geometry.bounds(i) {
                l.for_each_cell(&b, |c| starts[c + 1] += 1);
            }
        }
        for c in 0..cells {
            starts[c + 1] += starts[c];
        }
        let bounded = starts[cells] as usize;
        let mut next_unbounded = bounded;
        for i in 0..n {
            match geometry.bounds(i) {
                Some(b) => l.for_each_cell(&b, |c| {
                    refs[starts[c] as usize] = i as u32;
                    starts[c] += 1;
                }),
                None => {
                    refs[next_unbounded] = i as u32;
                    next_unbounded += 1;
                }
            }
        }
        // Each cursor now holds the next cell's start: shift back.
        for c in (1..=cells).rev() {
            starts[c] = starts[c - 1];
        }
        starts[0] = 0;
        Ok(Self {
            geometry,
            bounds: l.bounds,
            dims: l.dims,
            cell: l.cell,
            starts,
            refs,
            unbounded: bounded..next_unbounded,
            mailbox: Mailbox::new(mem.marks),
        })
    }

    /// The grid resolution.
    #[must_use]
    pub fn dims(&self) -> [u32; 3] {
        self.dims
    }

    fn test(&mut self, i: u32, ray: &Ray, limit: Fx, stats: &mut RayStats) -> Option<Hit> {
        if !self.mailbox.first_visit(i as usize) {
            return None;
        }
        stats.primitive_tests += 1;
        self.geometry.intersect(i as usize, ray, Fx::ZERO, limit)
    }

    fn walk(&mut self, ray: &Ray, t_max: Fx, stats: &mut RayStats, any: bool) -> Option<Hit> {
        self.mailbox.next_ray();
        let mut best: Option<Hit> = None;
        for k in self.unbounded.clone() {
            let i = self.refs.get(k).copied().unwrap_or(u32::MAX);
            if let Some(h) = self.test(i, ray, best.map_or(t_max, |h| h.t), stats) {
                if any {
                    return Some(h);
                }
                best = Some(h);
            }
        }
        stats.box_tests += 1;
        let Some((t0, _)) = self.bounds.clip(ray, Fx::ZERO, best.map_or(t_max, |h| h.t)) else { return best };
        let l = Layout { bounds: self.bounds, dims: self.dims, cell: self.cell };
        let entry = ray.at(t0).to_array();
        let mut idx: [i64; 3] = core::array::from_fn(|a| l.index(a, entry[a]) as i64);
        let o = ray.origin.to_array();
        let mn = self.bounds.min.to_array();
        let inv = ray.inverse_direction();
        let mut step = [0i64; 3];
        let mut next = [i64::MAX; 3];
        let mut delta = [i64::MAX; 3];
        for a in 0..3 {
            if let Some(inv) = inv[a] {
                step[a] = if inv > 0 { 1 } else { -1 };
                let boundary = mn[a].to_bits() as i64 + (idx[a] + i64::from(inv > 0)) * self.cell[a];
                let t = ((boundary - o[a].to_bits() as i64) as i128 * inv as i128) >> 32;
                next[a] = t.clamp(i64::MIN as i128, i64::MAX as i128) as i64;
                delta[a] = ((self.cell[a] as i128 * inv.unsigned_abs() as i128) >> 32).min(i64::MAX as i128) as i64;
            }
        }
        loop {
            stats.cells += 1;
            let c = l.flat([idx[0] as u32, idx[1] as u32, idx[2] as u32]);
            let (s, e) = (self.starts.get(c).copied().unwrap_or(0), self.starts.get(c + 1).copied().unwrap_or(0));
            for k in s..e {
                let i = self.refs.get(k as usize).copied().unwrap_or(u32::MAX);
                if let Some(h) = self.test(i, ray, best.map_or(t_max, |h| h.t), stats) {
                    if any {
                        return Some(h);
                    }
                    best = Some(h);
                }
            }
            let exit = next[0].min(next[1]).min(next[2]);
            let limit = best.map_or(t_max, |h| h.t).to_bits() as i64;
            // A hit inside this cell is the nearest; one beyond it may not be.
            if limit <= exit {
                return best;
            }
            let a = if next[0] == exit {
                0
            } else if next[1] == exit {
                1
            } else {
                2
            };
            idx[a] += step[a];
            if idx[a] < 0 || idx[a] >= self.dims[a] as i64 {
                return best;
            }
            next[a] = next[a].saturating_add(delta[a]);
        }
    }
}

/// `floor(cbrt(v))` by bisection.
fn icbrt(v: u128) -> u64 {
    let (mut lo, mut hi) = (0u64, 1u64 << 21);
    while lo < hi {
        let mid = (lo + hi).div_ceil(2);
        if (mid as u128).pow(3) <= v {
            lo = mid;
        } else {
            hi = mid - 1;
        }
    }
    lo
}

impl<G: Geometry + ?Sized> Intersector for UniformGrid<'_, G> {
    fn nearest(&mut self, ray: &Ray, t_max: Fx, stats: &mut RayStats) -> Option<Hit> {
        self.walk(ray, t_max, stats, false)
    }

    fn occluded(&mut self, ray: &Ray, t_max: Fx, stats: &mut RayStats) -> bool {
        self.walk(ray, t_max, stats, true).is_some()
    }
}
