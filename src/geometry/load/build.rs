//! From a stream of [`Facet`]s to an indexed [`Mesh`] in caller memory:
//! weld, drop triangles that welding collapsed, and compute smooth vertex
//! normals where the file has none. One generic path for every format.

use super::error::ParseError;
use super::facet::Facet;
use super::weld::{WeldMode, Welder};
use crate::geometry::mesh::{Mesh, VertexIndex};
use crate::geometry::mesh_writer::{MeshSize, MeshWriter};
use crate::geometry::normals::vertex_normals;
use crate::geometry::MeshVertex;
use crate::math::DVec3;
use crate::Error;

/// The caller memory a loaded mesh is built in.
///
/// For a file of `t` triangles: `vertices` and `normal_scratch` need at most
/// `3 t` entries (fewer after welding; the loaders report `t`),
/// `triangles` needs `t`, and `weld_slots` should have about twice as many
/// entries as the mesh will have vertices.
#[derive(Debug)]
pub struct MeshMemory<'m, I> {
    /// The vertex table to fill.
    pub vertices: &'m mut [MeshVertex],
    /// The face table to fill.
    pub triangles: &'m mut [[I; 3]],
    /// Hash slots of the [`Welder`].
    pub weld_slots: &'m mut [u32],
    /// One accumulator per vertex for the averaged normals.
    pub normal_scratch: &'m mut [DVec3],
}

/// What building a mesh did.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Hash)]
pub struct BuildReport {
    /// Triangles read from the file.
    pub facets: usize,
    /// Triangles dropped because welding merged two of their corners.
    pub collapsed: usize,
    /// The size of the mesh written.
    pub size: MeshSize,
}

/// Builds an indexed mesh from any stream of facets.
///
/// Every facet is welded by `mode`; triangles whose corners weld together
/// are dropped (and counted). If `smooth_normals` is set, vertex normals
/// are then recomputed from the geometry
/// ([`vertex_normals`]). The first
/// error of the stream, or a caller buffer that is too small, is returned
/// and no mesh is: never a partial mesh.
pub fn build_mesh<'m, I: VertexIndex>(
    facets: impl IntoIterator<Item = Result<Facet, ParseError>>,
    mode: WeldMode,
    smooth_normals: bool,
    memory: MeshMemory<'m, I>,
) -> Result<(Mesh<'m, I>, BuildReport), Error> {
    let MeshMemory { vertices, triangles, weld_slots, normal_scratch } = memory;
    let mut out = MeshWriter::new(vertices, triangles);
    let mut welder = Welder::new(weld_slots, mode);
    let mut report = BuildReport::default();
    for f in facets {
        let f = f?;
        report.facets += 1;
        let mut idx = [0usize; 3];
        for (i, c) in idx.iter_mut().zip(f.corners) {
            *i = welder.insert(c, &mut out)?;
        }
        if idx[0] == idx[1] || idx[1] == idx[2] || idx[0] == idx[2] {
            report.collapsed += 1;
            continue;
        }
        out.push_triangle(idx)?;
    }
    if smooth_normals {
        let (v, t) = out.written_mut();
        vertex_normals(v, t, normal_scratch)?;
    }
    report.size = out.size();
    Ok((out.finish(), report))
}
