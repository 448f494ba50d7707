//! Object-space feature lines (lecture 15, "Line Detection in Object
//! Space"): silhouettes, "points at which n . v = 0" — edges between a
//! front-facing and a back-facing triangle, view dependent, found every
//! frame — and creases, "points at which angle > threshold" — edges whose
//! two faces meet at a dihedral angle above a threshold, view independent,
//! found once ("pre-processing"). Mesh boundaries (edges of one face) are
//! kept as a third kind.
//!
//! [`EdgeTable::build`] pairs the triangles' edges by their end
//! *positions* (not indices), so meshes that duplicate vertices along
//! seams and hard edges — a cube with a normal per face, the teapot's
//! patches — still get their adjacency. It sorts `3 T` half-edges in a
//! caller scratch slice ([`HalfEdge`], 32 bytes each) and writes at most
//! `3 T` [`MeshEdge`]s (20 bytes each; a closed mesh has `3 T / 2` edges):
//! for the 32 x 32 UV sphere (1984 triangles) 186 KiB of scratch during
//! the build and 116 KiB of table room, for the teapot at 6 x 6 quads per
//! patch (2256 triangles, 3432 edges) 211 KiB and 132 KiB. None of it
//! depends on the frame buffer size.
//!
//! [`draw_feature_lines`] draws the selected edges through
//! [`Pipeline::draw_lines`] with the depth test on and the state's polygon
//! offset pulling them towards the viewer, so a line on a visible surface
//! is not hidden by the surface it lies on (hidden inner silhouettes stay
//! hidden).

use crate::color::Merge;
use crate::fragment::FragmentShader;
use crate::geometry::normals::area_vector;
use crate::geometry::Mesh;
use crate::math::wide::DVec3;
use crate::math::{Fx, Mat4, Vec3};
use crate::pipeline::{DrawStats, Pipeline};
use crate::primitive::{Index, LineTopology};
use crate::raster::RasterState;
use crate::target::{DepthFormat, Framebuffer};
use crate::vertex::{ClipVertex, VertexShader};
use crate::Error;

/// No face (the other side of a boundary edge).
pub const NO_FACE: u32 = u32::MAX;

/// One triangle edge keyed by its end positions, the sort record of
/// [`EdgeTable::build`].
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, PartialOrd, Ord, Hash)]
pub struct HalfEdge {
    /// The smaller end position's bits, then the larger's.
    key: [i32; 6],
    face: u32,
    from: u32,
}

/// An edge of a mesh: its end vertices, the one or two faces that share
/// it and whether it is a crease.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Hash)]
pub struct MeshEdge {
    /// Vertex index of one end.
    pub a: u32,
    /// Vertex index of the other end.
    pub b: u32,
    /// The faces on either side; `faces[1]` is [`NO_FACE`] on a boundary.
    pub faces: [u32; 2],
    /// Whether the faces meet at more than the crease angle.
    pub crease: bool,
}

/// Which feature lines to draw.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub struct FeatureKinds {
    /// Edges between a front- and a back-facing face (n . v changes sign).
    pub silhouettes: bool,
    /// Edges whose dihedral angle exceeds the table's threshold.
    pub creases: bool,
    /// Edges with only one face.
    pub boundaries: bool,
}

impl FeatureKinds {
    /// All three kinds.
    pub const ALL: Self = Self { silhouettes: true, creases: true, boundaries: true };
}

/// The edges of a mesh with their faces and crease flags, in caller
/// memory.
#[derive(Debug)]
pub struct EdgeTable<'a> {
    edges: &'a [MeshEdge],
}

fn bits(p: Vec3) -> [i32; 3] {
    [p.x.to_bits(), p.y.to_bits(), p.z.to_bits()]
}

impl<'a> EdgeTable<'a> {
    /// Builds the table of `mesh` into `out` using `scratch` (both at least
    /// `3 T` entries for `T` triangles, else [`Error::ScratchTooSmall`]).
    /// Two faces are adjacent when they share an edge's two end positions;
    /// an edge shared by more than two faces (non-manifold) is recorded as
    /// boundary edges, one per face. The edge is a crease when its faces'
    /// unit normals satisfy `n0 . n1 < cos(crease_angle)` (pass
    /// `cos(angle)` as `crease_cos`, e.g. 0.5 for 60 degrees).
    pub fn build<I: Index>(
        mesh: &Mesh<'_, I>,
        crease_cos: Fx,
        scratch: &mut [HalfEdge],
        out: &'a mut [MeshEdge],
    ) -> Result<Self, Error> {
        let t = mesh.triangle_count();
        let needed = 3 * t;
        for len in [scratch.len(), out.len()] {
            if len < needed {
                return Err(Error::ScratchTooSmall { needed, available: len });
            }
        }
        let tris = mesh.triangles();
        let pos = |i: I| mesh.vertices().get(i.to_usize()).map_or(Vec3::ZERO, |v| v.position);
        for (f, tri) in tris.iter().enumerate() {
            for k in 0..3 {
                let (i, j) = (tri[k], tri[(k + 1) % 3]);
                let (p, q) = (bits(pos(i)), bits(pos(j)));
                let (lo, hi) = if p <= q { (p, q) } else { (q, p) };
                scratch[3 * f + k] = HalfEdge {
                    key: [lo[0], lo[1], lo[2], hi[0], hi[1], hi[2]],
                    face: f as u32,
                    from: (3 * f + k) as u32,
                };
            }
        }
        let half = &mut scratch[..needed];
        half.sort_unstable();
        let normal = |f: u32| mesh.face_normal(f as usize);
        let ends = |h: &HalfEdge| {
            let f = (h.from / 3) as usize;
            let k = (h.from % 3) as usize;
            let tri = tris.get(f).copied();
            tri.map_or((0, 0), |tri| (tri[k].to_usize() as u32, tri[(k + 1) % 3].to_usize() as u32))
        };
        let mut n = 0;
        let mut i = 0;
        while i < half.len() {
            let mut j = i + 1;
            while j < half.len() && half[j].key == half[i].key {
                j += 1;
            }
            let (a, b) = ends(&half[i]);
            if j - i == 2 {
                let (f0, f1) = (half[i].face, half[i + 1].face);
                let crease = match (normal(f0), normal(f1)) {
                    (Some(n0), Some(n1)) => n0.dot(n1) < crease_cos,
                    _ => false,
                };
                out[n] = MeshEdge { a, b, faces: [f0, f1], crease };
                n += 1;
            } else {
                for h in &half[i..j] {
                    let (a, b) = ends(h);
                    out[n] = MeshEdge { a, b, faces: [h.face, NO_FACE], crease: false };
                    n += 1;
                }
            }
            i = j;
        }
        Ok(Self { edges: &out[..n] })
    }

    /// The edges.
    #[must_use]
    pub fn edges(&self) -> &'a [MeshEdge] {
        self.edges
    }

    /// Whether `edge` of `mesh` is a silhouette seen from the model-space
    /// point `eye`: one face front-facing (`n . (eye - p) > 0`, exact), the
    /// other not.
    #[must_use]
    pub fn is_silhouette<I: Index>(mesh: &Mesh<'_, I>, edge: &MeshEdge, eye: Vec3) -> bool {
        let [f0, f1] = edge.faces;
        if f1 == NO_FACE {
            return false;
        }
        let facing = |f: u32| {
            mesh.positions(f as usize).is_some_and(|[a, b, c]| {
                let n = area_vector(a, b, c);
                n.dot_wide(DVec3::from_vec3(eye - a)) > 0
            })
        };
        facing(f0) != facing(f1)
    }
}

/// The line vertex shader: model positions through `mvp`, no varyings.
struct Positions(Mat4);

impl VertexShader<0> for Positions {
    type Input = Vec3;

    #[inline]
    fn shade(&self, p: &Vec3) -> ClipVertex<0> {
        ClipVertex::new(self.0.transform_point(*p), [])
    }
}

/// Draws the edges of `table` of the kinds selected, seen from model-space
/// `eye`, as lines shaded by `shader` with `state`: depth-tested as
/// `state` says, and with its [`PolygonOffset`](crate::target::PolygonOffset)
/// — give the lines a negative one (e.g. factor -1, units -4) so they win
/// against the faces they lie on.
#[allow(clippy::too_many_arguments)]
pub fn draw_feature_lines<C, D, FS, I: Index>(
    fb: &mut Framebuffer<'_, C, D>,
    mesh: &Mesh<'_, I>,
    table: &EdgeTable<'_>,
    kinds: FeatureKinds,
    mvp: &Mat4,
    eye: Vec3,
    shader: FS,
    state: &RasterState,
) -> Result<DrawStats, Error>
where
    C: Copy + Merge<FS::Color>,
    D: DepthFormat,
    FS: FragmentShader<0>,
{
    let pipeline = Pipeline::new(Positions(*mvp), shader).with_state(*state);
    let mut stats = DrawStats::default();
    let pos = |i: u32| mesh.vertices().get(i as usize).map_or(Vec3::ZERO, |v| v.position);
    for e in table.edges() {
        let boundary = e.faces[1] == NO_FACE;
        let selected = (kinds.boundaries && boundary)
            || (kinds.creases && e.crease)
            || (kinds.silhouettes && EdgeTable::is_silhouette(mesh, e, eye));
        if selected {
            stats.accumulate(&pipeline.draw_lines(fb, &[pos(e.a), pos(e.b)], LineTopology::Lines)?);
        }
    }
    Ok(stats)
}
