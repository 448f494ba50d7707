//! [`MeshWriter`]: appends vertices and triangles to caller slices; the one
//! output path of every generator, loader and polygoniser.

use super::mesh::{Mesh, VertexIndex};
use super::MeshVertex;
use crate::Error;

/// How much room a mesh needs (or used).
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Hash)]
pub struct MeshSize {
    /// Vertices.
    pub vertices: usize,
    /// Triangles.
    pub triangles: usize,
}

impl MeshSize {
    /// The sizes of two meshes together (saturating).
    #[must_use]
    pub const fn plus(self, o: MeshSize) -> MeshSize {
        MeshSize {
            vertices: self.vertices.saturating_add(o.vertices),
            triangles: self.triangles.saturating_add(o.triangles),
        }
    }
}

/// Appends to a vertex slice and a triangle slice owned by the caller.
///
/// Writing past either slice, or a vertex number the index type cannot
/// hold, is [`Error::CapacityExceeded`] (nothing is written then).
#[derive(Debug)]
pub struct MeshWriter<'a, I> {
    vertices: &'a mut [MeshVertex],
    triangles: &'a mut [[I; 3]],
    size: MeshSize,
}

impl<'a, I: VertexIndex> MeshWriter<'a, I> {
    /// An empty writer over the two slices.
    pub fn new(vertices: &'a mut [MeshVertex], triangles: &'a mut [[I; 3]]) -> Self {
        Self { vertices, triangles, size: MeshSize::default() }
    }

    /// What has been written so far.
    #[must_use]
    pub fn size(&self) -> MeshSize {
        self.size
    }

    /// Appends a vertex and returns its index.
    pub fn push_vertex(&mut self, v: MeshVertex) -> Result<usize, Error> {
        let k = self.size.vertices;
        I::from_usize(k).ok_or(Error::CapacityExceeded)?;
        *self.vertices.get_mut(k).ok_or(Error::CapacityExceeded)? = v;
        self.size.vertices += 1;
        Ok(k)
    }

    /// Appends a triangle of vertex indices (each must be a vertex already
    /// written: [`Error::IndexOutOfBounds`] otherwise).
    pub fn push_triangle(&mut self, t: [usize; 3]) -> Result<(), Error> {
        let len = self.size.vertices;
        if let Some(&bad) = t.iter().find(|&&i| i >= len) {
            return Err(Error::IndexOutOfBounds { index: bad, len });
        }
        let slot = self.triangles.get_mut(self.size.triangles).ok_or(Error::CapacityExceeded)?;
        let mut out = [I::from_usize(0).ok_or(Error::CapacityExceeded)?; 3];
        for (o, &i) in out.iter_mut().zip(t.iter()) {
            *o = I::from_usize(i).ok_or(Error::CapacityExceeded)?;
        }
        *slot = out;
        self.size.triangles += 1;
        Ok(())
    }

    /// The vertex at `k`, if written.
    #[must_use]
    pub fn vertex(&self, k: usize) -> Option<&MeshVertex> {
        self.vertices[..self.size.vertices].get(k)
    }

    /// The vertices written so far.
    #[must_use]
    pub fn written_vertices(&self) -> &[MeshVertex] {
        &self.vertices[..self.size.vertices]
    }

    /// The written part of both slices, as mutable slices (for computing
    /// normals afterwards).
    pub fn written_mut(&mut self) -> (&mut [MeshVertex], &[[I; 3]]) {
        (&mut self.vertices[..self.size.vertices], &self.triangles[..self.size.triangles])
    }

    /// Ends writing and returns the written mesh.
    pub fn finish(self) -> Mesh<'a, I> {
        let (v, t) = (&self.vertices[..self.size.vertices], &self.triangles[..self.size.triangles]);
        // Every index was checked against the vertex count by `push_triangle`.
        Mesh::trusted(v, t)
    }
}
