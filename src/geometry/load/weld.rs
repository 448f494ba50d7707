//! [`Welder`]: merges equal vertices of a triangle soup (STL stores every
//! corner of every facet separately) into shared, indexed vertices, so
//! averaged vertex normals make Gouraud shading smooth across facets.
//!
//! An open-addressing hash table over a caller slice of `u32` slots, linear
//! probing: bounded memory, at most `slots.len()` probes per vertex.

use super::super::mesh::VertexIndex;
use super::super::mesh_writer::MeshWriter;
use super::super::MeshVertex;
use crate::math::Fx;
use crate::Error;

/// What makes two vertices the same.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum WeldMode {
    /// Positions within `2^(shift - 16)` of each other on every axis merge
    /// (`shift = 0`: bit-equal positions only; 4: within about 2.4e-4).
    /// Normals and texture coordinates are ignored (the first vertex's are
    /// kept). A vertex merges with the first stored vertex found within
    /// the tolerance, so the result does not depend on grid alignment.
    Position {
        /// Tolerance as a power of two in 16.16 steps, 0..=16.
        shift: u32,
    },
    /// Equal in every attribute (position, normal, uv), as OBJ corners that
    /// name the same `v/vt/vn` are.
    Exact,
}

/// Empty slot marker.
const EMPTY: u32 = u32::MAX;

/// A hash key: grid cell (tolerant mode) or all attribute bits (exact).
type Key = [i64; 8];

/// Merges equal vertices while writing them through a [`MeshWriter`].
///
/// With a tolerance, each vertex is stored under its grid cell (cells of
/// twice the tolerance); a lookup searches the 8 cells that can hold a
/// vertex within the tolerance (on each axis the vertex's own cell and the
/// nearer neighbour).
#[derive(Debug)]
pub struct Welder<'s> {
    slots: &'s mut [u32],
    mode: WeldMode,
}

impl<'s> Welder<'s> {
    /// A welder over `slots` (cleared here). Give it more slots than the
    /// mesh will have vertices — twice as many keeps probes short; a full
    /// table is [`Error::CapacityExceeded`].
    pub fn new(slots: &'s mut [u32], mode: WeldMode) -> Self {
        slots.fill(EMPTY);
        Self { slots, mode }
    }

    /// The tolerance in raw 16.16 units (0 for exact matching).
    fn tolerance(&self) -> i64 {
        match self.mode {
            WeldMode::Position { shift: 0 } | WeldMode::Exact => 0,
            WeldMode::Position { shift } => 1 << shift.min(16),
        }
    }

    /// The key a vertex is stored under.
    fn key(&self, v: &MeshVertex) -> Key {
        let t = self.tolerance();
        let p = [v.position.x, v.position.y, v.position.z].map(|c| c.to_bits() as i64);
        match self.mode {
            WeldMode::Exact => {
                let (n, uv) = (v.normal, v.uv);
                let b = |c: Fx| c.to_bits() as i64;
                [p[0], p[1], p[2], b(n.x), b(n.y), b(n.z), b(uv.x), b(uv.y)]
            }
            WeldMode::Position { .. } if t == 0 => [p[0], p[1], p[2], 0, 0, 0, 0, 0],
            WeldMode::Position { .. } => {
                let c = p.map(|x| x.div_euclid(2 * t));
                [c[0], c[1], c[2], 0, 0, 0, 0, 0]
            }
        }
    }

    /// Whether a stored vertex `w` matches `v` under the mode.
    fn matches(&self, w: &MeshVertex, v: &MeshVertex) -> bool {
        let t = self.tolerance();
        if t == 0 {
            return self.key(w) == self.key(v);
        }
        let close = |a: Fx, b: Fx| (a.to_bits() as i64 - b.to_bits() as i64).abs() <= t;
        close(w.position.x, v.position.x) && close(w.position.y, v.position.y) && close(w.position.z, v.position.z)
    }

    /// The keys to search for `v`: its own, or with a tolerance the 8 cells
    /// that can hold a vertex within it.
    fn candidates(&self, v: &MeshVertex) -> ([Key; 8], usize) {
        let own = self.key(v);
        let t = self.tolerance();
        if t == 0 {
            return ([own; 8], 1);
        }
        let p = [v.position.x, v.position.y, v.position.z].map(|c| c.to_bits() as i64);
        let near = p.map(|x| if x.rem_euclid(2 * t) < t { -1 } else { 1 });
        let mut out = [own; 8];
        for (k, key) in out.iter_mut().enumerate() {
            for axis in 0..3 {
                if k >> axis & 1 == 1 {
                    key[axis] += near[axis];
                }
            }
        }
        (out, 8)
    }

    fn hash(key: &Key) -> u64 {
        // FNV-1a over the key bytes: simple, deterministic everywhere.
        let mut h: u64 = 0xcbf2_9ce4_8422_2325;
        for k in key {
            for b in k.to_le_bytes() {
                h = (h ^ b as u64).wrapping_mul(0x0000_0100_0000_01b3);
            }
        }
        h
    }

    /// The index of a stored vertex matching `v` (see [`WeldMode`]), or
    /// `v` written as a new vertex. At most `9 x slots` probes (8 candidate
    /// cells and the insertion), however the keys collide.
    pub fn insert<I: VertexIndex>(&mut self, v: MeshVertex, out: &mut MeshWriter<'_, I>) -> Result<usize, Error> {
        let n = self.slots.len();
        if n == 0 {
            return Err(Error::CapacityExceeded);
        }
        let (keys, count) = self.candidates(&v);
        for key in &keys[..count] {
            let mut at = (Self::hash(key) % n as u64) as usize;
            for _ in 0..n {
                let k = self.slots[at];
                if k == EMPTY {
                    break;
                }
                if let Some(w) = out.vertex(k as usize) {
                    if self.key(w) == *key && self.matches(w, &v) {
                        return Ok(k as usize);
                    }
                }
                at = if at + 1 == n { 0 } else { at + 1 };
            }
        }
        // Not found: store under the vertex's own key.
        let mut at = (Self::hash(&keys[0]) % n as u64) as usize;
        for _ in 0..n {
            if self.slots[at] == EMPTY {
                let k = out.push_vertex(v)?;
                self.slots[at] = u32::try_from(k).map_err(|_| Error::CapacityExceeded)?;
                return Ok(k);
            }
            at = if at + 1 == n { 0 } else { at + 1 };
        }
        Err(Error::CapacityExceeded)
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::math::Vec3;

    #[test]
    fn merges_equal_positions_only() {
        let mut slots = [0u32; 8];
        let mut verts = [MeshVertex::default(); 4];
        let mut tris = [[0u16; 3]; 0];
        let mut out = MeshWriter::new(&mut verts, &mut tris);
        let mut w = Welder::new(&mut slots, WeldMode::Position { shift: 0 });
        let p = |x: f32| MeshVertex { position: Vec3::from_f32(x, 1.0, 2.0), ..MeshVertex::default() };
        assert_eq!(w.insert(p(0.0), &mut out), Ok(0));
        assert_eq!(w.insert(p(1.0), &mut out), Ok(1));
        let mut again = p(0.0);
        again.normal = Vec3::Z;
        assert_eq!(w.insert(again, &mut out), Ok(0));
        assert_eq!(out.size().vertices, 2);
        // A tolerance merges near-equal positions wherever the grid is: 31
        // and 32 are in different cells of 32 but within 16 of each other.
        let mut slots = [0u32; 4];
        let mut w = Welder::new(&mut slots, WeldMode::Position { shift: 4 });
        let at =
            |x: i32| MeshVertex { position: Vec3::new(Fx::from_bits(x), Fx::ZERO, Fx::ZERO), ..MeshVertex::default() };
        let i = w.insert(at(31), &mut out).unwrap();
        assert_eq!(w.insert(at(32), &mut out), Ok(i));
        assert_eq!(w.insert(at(15), &mut out), Ok(i));
        assert_eq!(w.insert(at(14), &mut out), Ok(i + 1));
    }

    #[test]
    fn a_full_table_is_an_error_not_a_loop() {
        let mut slots = [0u32; 2];
        let mut verts = [MeshVertex::default(); 8];
        let mut tris = [[0u16; 3]; 0];
        let mut out = MeshWriter::new(&mut verts, &mut tris);
        let mut w = Welder::new(&mut slots, WeldMode::Exact);
        for x in 0..2 {
            w.insert(MeshVertex { position: Vec3::from_f32(x as f32, 0.0, 0.0), ..MeshVertex::default() }, &mut out)
                .unwrap();
        }
        let third = MeshVertex { position: Vec3::from_f32(5.0, 0.0, 0.0), ..MeshVertex::default() };
        assert_eq!(w.insert(third, &mut out), Err(Error::CapacityExceeded));
    }
}
