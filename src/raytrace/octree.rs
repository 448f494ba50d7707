//! [`Octree`]: the adaptive grid of lecture 11.

use super::{Aabb, Geometry, Hit, Intersector, Mailbox, Ray, RayStats};
use crate::math::{fx_bits, Fx, Vec3};
use crate::Error;

/// A node: its box and, for a leaf, its items `refs[first..first + count]`;
/// an inner node's eight children are `nodes[children..children + 8]`.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub struct OctreeNode {
    bounds: Aabb,
    first: u32,
    count: u32,
    children: u32,
}

/// Caller memory for an [`Octree`].
#[derive(Debug)]
pub struct OctreeMemory<'a> {
    /// Nodes: the more, the deeper the tree can go (9 per split).
    pub nodes: &'a mut [OctreeNode],
    /// Item lists: the unbounded items, the leaves' lists, and while
    /// building the lists of the nodes on the current path (at least one
    /// element per item, more for items in several leaves).
    pub refs: &'a mut [u32],
    /// Mailbox marks: one per item.
    pub marks: &'a mut [u32],
}

/// When a node is split.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct OctreeLimits {
    /// The deepest level (the root is level 0).
    pub max_depth: u8,
    /// A node with at most this many items stays a leaf.
    pub leaf_items: u32,
}

impl Default for OctreeLimits {
    fn default() -> Self {
        Self { max_depth: 8, leaf_items: 8 }
    }
}

/// Items are sorted into children with their boxes grown by 2^-12, as in
/// the uniform grid.
const BIN_MARGIN: Fx = fx_bits(16);

/// The adaptive grid of lecture 11 ("subdivide until each cell
/// contains no more than n elements, or maximum depth d is reached"), with
/// primitives pushed to the lowest level and a front-to-back walk.
///
/// Nodes and item lists live in caller memory. A node whose items would
/// not be separated by splitting (every child would get all of them), or
/// for which the memory is used up, stays a leaf: the tree is then less
/// deep than asked but still correct. The walk visits the children a ray
/// crosses in the order it enters them and stops as soon as the nearest
/// hit so far lies before the next child's entry.
#[derive(Debug)]
pub struct Octree<'a, G: ?Sized> {
    geometry: &'a G,
    nodes: &'a [OctreeNode],
    refs: &'a [u32],
    unbounded: core::ops::Range<usize>,
    mailbox: Mailbox<'a>,
}

/// Builds depth first with two regions in `refs`: the item lists of the
/// nodes on the current path form a stack growing up from the start, the
/// finished leaves' lists grow down from the end. Memory use is the leaf
/// lists plus at most `max_depth + 1` transient lists.
struct Builder<'b, G: ?Sized> {
    geometry: &'b G,
    nodes: &'b mut [OctreeNode],
    refs: &'b mut [u32],
    nodes_used: usize,
    leaves_bottom: usize,
    limits: OctreeLimits,
}

fn child_box(b: &Aabb, k: usize) -> Aabb {
    let c = b.centre();
    let pick = |bit: usize, lo: Fx, mid: Fx, hi: Fx| if k & bit == 0 { (lo, mid) } else { (mid, hi) };
    let (x0, x1) = pick(1, b.min.x, c.x, b.max.x);
    let (y0, y1) = pick(2, b.min.y, c.y, b.max.y);
    let (z0, z1) = pick(4, b.min.z, c.z, b.max.z);
    Aabb { min: Vec3::new(x0, y0, z0), max: Vec3::new(x1, y1, z1) }
}

impl<G: Geometry + ?Sized> Builder<'_, G> {
    /// Moves node `n`'s list (on top of the stack) to the leaf region.
    fn make_leaf(&mut self, n: usize) -> Result<(), Error> {
        let node = self.nodes[n];
        let (first, count) = (node.first as usize, node.count as usize);
        let dest = self.leaves_bottom.checked_sub(count).filter(|&d| d >= first); // may overlap its own list: copy_within moves
        let Some(dest) = dest else {
            return Err(Error::ScratchTooSmall { needed: self.refs.len() + count, available: self.refs.len() });
        };
        self.refs.copy_within(first..first + count, dest);
        self.leaves_bottom = dest;
        self.nodes[n].first = dest as u32;
        Ok(())
    }

    /// Splits node `n`, whose list `refs[first..first + count]` is on top of
    /// the stack, or makes it a leaf.
    fn split(&mut self, n: usize, depth: u8) -> Result<(), Error> {
        let node = self.nodes[n];
        if node.count <= self.limits.leaf_items
            || depth >= self.limits.max_depth
            || self.nodes_used + 8 > self.nodes.len()
        {
            return self.make_leaf(n);
        }
        let (first, end) = (node.first as usize, (node.first + node.count) as usize);
        let geometry = self.geometry;
        let overlaps = |k: usize, item: u32| {
            let b = child_box(&node.bounds, k);
            geometry.bounds(item as usize).is_some_and(|ib| ib.expanded(BIN_MARGIN).overlaps(&b))
        };
        // Would splitting separate anything, and does each child list fit?
        let counts: [usize; 8] =
            core::array::from_fn(|k| self.refs[first..end].iter().filter(|&&i| overlaps(k, i)).count());
        if counts.iter().all(|&c| c == node.count as usize) || counts.iter().any(|&c| end + c > self.leaves_bottom) {
            return self.make_leaf(n);
        }
        let first_child = self.nodes_used;
        self.nodes_used += 8;
        self.nodes[n].children = first_child as u32;
        for (k, &count) in counts.iter().enumerate() {
            // The child's list goes on the stack above the parent's.
            let mut top = end;
            for j in first..end {
                let item = self.refs[j];
                if overlaps(k, item) {
                    self.refs[top] = item;
                    top += 1;
                }
            }
            let bounds = child_box(&node.bounds, k);
            self.nodes[first_child + k] = OctreeNode { bounds, first: end as u32, count: count as u32, children: 0 };
            self.split(first_child + k, depth + 1)?;
        }
        Ok(())
    }
}

impl<'a, G: Geometry + ?Sized> Octree<'a, G> {
    /// Builds the tree in `mem`. Errors: [`Error::ScratchTooSmall`] when
    /// `marks` has fewer elements than the geometry has items, `nodes` is
    /// empty or `refs` cannot hold the leaves' lists (a split whose lists
    /// do not fit is not made; only running out for a leaf is an error);
    /// [`Error::OutOfRange`] for more than 2^32 items.
    pub fn build(geometry: &'a G, limits: OctreeLimits, mem: OctreeMemory<'a>) -> Result<Self, Error> {
        let n = geometry.len();
        if u32::try_from(n).is_err() {
            return Err(Error::OutOfRange);
        }
        for (needed, available) in [(n, mem.marks.len()), (n, mem.refs.len()), (1, mem.nodes.len())] {
            if available < needed {
                return Err(Error::ScratchTooSmall { needed, available });
            }
        }
        // Unbounded items first, then the root's list.
        let mut k = 0;
        for i in (0..n).filter(|&i| geometry.bounds(i).is_none()) {
            mem.refs[k] = i as u32;
            k += 1;
        }
        let unbounded = 0..k;
        let mut bounds = Aabb::EMPTY;
        for i in 0..n {
            if let Some(b) = geometry.bounds(i) {
                bounds = bounds.union(b);
                mem.refs[k] = i as u32;
                k += 1;
            }
        }
        mem.nodes[0] =
            OctreeNode { bounds, first: unbounded.end as u32, count: (k - unbounded.end) as u32, children: 0 };
        let leaves_bottom = mem.refs.len();
        let mut b = Builder { geometry, nodes: mem.nodes, refs: mem.refs, nodes_used: 1, leaves_bottom, limits };
        b.split(0, 0)?;
        let nodes_used = b.nodes_used;
        let nodes: &'a mut [OctreeNode] = b.nodes;
        let refs: &'a mut [u32] = b.refs;
        Ok(Self { geometry, nodes: &nodes[..nodes_used], refs, unbounded, mailbox: Mailbox::new(mem.marks) })
    }

    /// The nodes in use.
    #[must_use]
    pub fn node_count(&self) -> usize {
        self.nodes.len()
    }

    fn test(&mut self, i: u32, ray: &Ray, limit: Fx, stats: &mut RayStats) -> Option<Hit> {
        if !self.mailbox.first_visit(i as usize) {
            return None;
        }
        stats.primitive_tests += 1;
        self.geometry.intersect(i as usize, ray, Fx::ZERO, limit)
    }

    /// Visits node `n`, which the ray enters; returns `true` to stop (an
    /// occlusion query found a hit).
    fn visit(
        &mut self,
        n: usize,
        ray: &Ray,
        t_max: Fx,
        best: &mut Option<Hit>,
        stats: &mut RayStats,
        any: bool,
    ) -> bool {
        let Some(node) = self.nodes.get(n).copied() else { return false };
        if node.children == 0 {
            for k in node.first..node.first.saturating_add(node.count) {
                let i = self.refs.get(k as usize).copied().unwrap_or(u32::MAX);
                if let Some(h) = self.test(i, ray, best.map_or(t_max, |h| h.t), stats) {
                    *best = Some(h);
                    if any {
                        return true;
                    }
                }
            }
            return false;
        }
        // Children the ray crosses, nearest entry first (insertion sort of at most 8).
        let mut order: [(Fx, usize); 8] = [(Fx::MAX, 0); 8];
        let mut m = 0;
        for k in 0..8 {
            let c = node.children as usize + k;
            let Some(child) = self.nodes.get(c) else { continue };
            stats.box_tests += 1;
            if let Some((t0, _)) = child.bounds.clip(ray, Fx::ZERO, best.map_or(t_max, |h| h.t)) {
                let mut j = m;
                while j > 0 && order[j - 1].0 > t0 {
                    order[j] = order[j - 1];
                    j -= 1;
                }
                order[j] = (t0, c);
                m += 1;
            }
        }
        for &(t0, c) in &order[..m] {
            if best.is_some_and(|h| h.t < t0) {
                break;
            }
            if self.visit(c, ray, t_max, best, stats, any) {
                return true;
            }
        }
        false
    }

    fn walk(&mut self, ray: &Ray, t_max: Fx, stats: &mut RayStats, any: bool) -> Option<Hit> {
        self.mailbox.next_ray();
        let mut best: Option<Hit> = None;
        for k in self.unbounded.clone() {
            let i = self.refs.get(k).copied().unwrap_or(u32::MAX);
            if let Some(h) = self.test(i, ray, best.map_or(t_max, |h| h.t), stats) {
                best = Some(h);
                if any {
                    return best;
                }
            }
        }
        stats.box_tests += 1;
        let root = self.nodes.first().map(|n| n.bounds);
        if root.is_some_and(|b| b.clip(ray, Fx::ZERO, best.map_or(t_max, |h| h.t)).is_some()) {
            self.visit(0, ray, t_max, &mut best, stats, any);
        }
        best
    }
}

impl<G: Geometry + ?Sized> Intersector for Octree<'_, G> {
    fn nearest(&mut self, ray: &Ray, t_max: Fx, stats: &mut RayStats) -> Option<Hit> {
        self.walk(ray, t_max, stats, false)
    }

    fn occluded(&mut self, ray: &Ray, t_max: Fx, stats: &mut RayStats) -> bool {
        self.walk(ray, t_max, stats, true).is_some()
    }
}
