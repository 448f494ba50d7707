//! What the `api_*` tests share: generated meshes in owned memory, their
//! edge lists for wireframes, and a frame of colour, depth and stencil.
#![allow(dead_code)] // each test uses part of it

use fixel::geometry::primitives::{teapot, teapot_size, torus, torus_size, uv_sphere, uv_sphere_size};
use fixel::geometry::{Mesh, MeshSize, MeshVertex, MeshWriter};
use fixel::prelude::*;

/// A mesh in owned memory (the library writes into these slices).
pub struct OwnedMesh {
    pub vertices: Vec<MeshVertex>,
    pub triangles: Vec<[u16; 3]>,
}

impl OwnedMesh {
    fn build(size: MeshSize, f: impl FnOnce(&mut MeshWriter<'_, u16>) -> Result<MeshSize, Error>) -> Self {
        let mut vertices = vec![MeshVertex::default(); size.vertices];
        let mut triangles = vec![[0u16; 3]; size.triangles];
        let mut out = MeshWriter::new(&mut vertices, &mut triangles);
        let written = f(&mut out).unwrap();
        vertices.truncate(written.vertices);
        triangles.truncate(written.triangles);
        Self { vertices, triangles }
    }

    /// The mesh over the owned tables.
    pub fn mesh(&self) -> Mesh<'_, u16> {
        Mesh::new(&self.vertices, &self.triangles).unwrap()
    }

    /// The flat index list.
    pub fn indices(&self) -> &[u16] {
        self.triangles.as_flattened()
    }

    /// Every edge once, as a line list (pairs of indices), for a wireframe.
    pub fn edges(&self) -> Vec<u16> {
        let mut e: Vec<(u16, u16)> = self
            .triangles
            .iter()
            .flat_map(|t| [(t[0], t[1]), (t[1], t[2]), (t[2], t[0])])
            .map(|(a, b)| (a.min(b), a.max(b)))
            .collect();
        e.sort_unstable();
        e.dedup();
        e.into_iter().flat_map(|(a, b)| [a, b]).collect()
    }
}

/// The Utah teapot at `n x n` quads per patch (z up).
pub fn teapot_mesh(n: usize) -> OwnedMesh {
    OwnedMesh::build(teapot_size(n), |out| teapot(n, out))
}

/// A UV sphere of radius 1.
pub fn sphere_mesh(slices: usize, stacks: usize) -> OwnedMesh {
    OwnedMesh::build(uv_sphere_size(slices, stacks), |out| uv_sphere(Fx::ONE, slices, stacks, out))
}

/// A torus of radii 1 and `minor`.
pub fn torus_mesh(minor: f32, slices: usize, stacks: usize) -> OwnedMesh {
    OwnedMesh::build(torus_size(slices, stacks), |out| torus(Fx::ONE, fx(minor), slices, stacks, out))
}
