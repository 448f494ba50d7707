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
    /// Equal positions after rounding each coordinate to a multiple of
    /// `2^(shift - 16)` (so `shift = 0` means bit-equal positions; 4 merges
    /// points on the same grid cell of about 2.4e-4). Normals and texture
    /// coordinates are ignored (the first vertex's are kept). Points closer
    /// than a cell but on either side of a cell boundary stay apart.
    Position {
        /// Low bits of each coordinate ignored, 0..=16.
        shift: u32,
    },
    /// Equal in every attribute (position, normal, uv), as OBJ corners that
    /// name the same `v/vt/vn` are.
    Exact,
}

/// Empty slot marker.
const EMPTY: u32 = u32::MAX;

/// Merges equal vertices while writing them through a [`MeshWriter`].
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

    fn key(&self, v: &MeshVertex) -> [i32; 8] {
        let q = |c: Fx, shift: u32| {
            if shift == 0 {
                c.to_bits()
            } else {
                // Round to nearest multiple of 2^shift (in i64: no overflow).
                ((c.to_bits() as i64 + (1 << (shift - 1))) >> shift) as i32
            }
        };
        match self.mode {
            WeldMode::Position { shift } => {
                let s = shift.min(16);
                let p = v.position;
                [q(p.x, s), q(p.y, s), q(p.z, s), 0, 0, 0, 0, 0]
            }
            WeldMode::Exact => {
                let (p, n, t) = (v.position, v.normal, v.uv);
                [p.x, p.y, p.z, n.x, n.y, n.z, t.x, t.y].map(|c| c.to_bits())
            }
        }
    }

    fn hash(key: &[i32; 8]) -> u64 {
        // FNV-1a over the 32 key bytes: simple, deterministic everywhere.
        let mut h: u64 = 0xcbf2_9ce4_8422_2325;
        for k in key {
            for b in k.to_le_bytes() {
                h = (h ^ b as u64).wrapping_mul(0x0000_0100_0000_01b3);
            }
        }
        h
    }

    /// The index of a vertex equal to `v` (see [`WeldMode`]), writing `v`
    /// as a new vertex if there is none yet.
    pub fn insert<I: VertexIndex>(&mut self, v: MeshVertex, out: &mut MeshWriter<'_, I>) -> Result<usize, Error> {
        let n = self.slots.len();
        if n == 0 {
            return Err(Error::CapacityExceeded);
        }
        let key = self.key(&v);
        let mut at = (Self::hash(&key) % n as u64) as usize;
        for _ in 0..n {
            match self.slots[at] {
                EMPTY => {
                    let k = out.push_vertex(v)?;
                    self.slots[at] = u32::try_from(k).map_err(|_| Error::CapacityExceeded)?;
                    return Ok(k);
                }
                k => {
                    if out.vertex(k as usize).is_some_and(|w| self.key(w) == key) {
                        return Ok(k as usize);
                    }
                }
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
        // Snapping merges near-equal positions on the same grid cell.
        let mut slots = [0u32; 4];
        let mut w = Welder::new(&mut slots, WeldMode::Position { shift: 4 });
        let a = MeshVertex { position: Vec3::new(Fx::from_bits(1000), Fx::ZERO, Fx::ZERO), ..MeshVertex::default() };
        let b = MeshVertex { position: Vec3::new(Fx::from_bits(1003), Fx::ZERO, Fx::ZERO), ..MeshVertex::default() };
        let i = w.insert(a, &mut out).unwrap();
        assert_eq!(w.insert(b, &mut out), Ok(i));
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
