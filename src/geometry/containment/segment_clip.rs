//! Line segment clipping against a convex volume (the four cases of
//! lecture 3, plane by plane: the result is a single segment) and against
//! a concave volume (all crossings with the boundary cut the segment into
//! pieces that are alternately inside and outside).

use super::plane::Plane;
use super::ray_parity::polyhedron_contains;
use crate::geometry::curves::affine::{lerp, narrow, wide};
use crate::geometry::Mesh;
use crate::math::wide::div_shift_round;
use crate::math::{Fx64, Vec3};
use crate::primitive::Index;
use crate::Error;

/// The point `p + t (q - p)`, rounded.
fn along(p: Vec3, q: Vec3, t: Fx64) -> Vec3 {
    narrow(lerp(wide(p), wide(q), t))
}

/// The parameter `fp / (fp - fq)` where the segment crosses a plane, in
/// 32.32, rounded; `fp` and `fq` have opposite signs.
fn crossing(fp: i128, fq: i128) -> Fx64 {
    let t = div_shift_round(fp, fp - fq, 32).unwrap_or(0);
    Fx64::from_bits(t.clamp(0, 1 << 32) as i64)
}

/// A convex volume: the intersection of the half-spaces `F(p) >= 0` of its
/// planes (lecture 3, definition 2; normals towards the interior, as the
/// frustum planes are).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct ConvexVolume<'a> {
    planes: &'a [Plane],
}

impl<'a> ConvexVolume<'a> {
    /// The volume bounded by `planes` (inside where every `F >= 0`).
    #[must_use]
    pub const fn new(planes: &'a [Plane]) -> Self {
        Self { planes }
    }

    /// Writes the inward planes of a closed convex mesh (counter-clockwise
    /// faces, so each face plane is flipped) into `out`; returns the
    /// volume. [`Error::ScratchTooSmall`] if `out` has fewer entries than
    /// the mesh has triangles.
    pub fn from_mesh<I: Index>(mesh: &Mesh<'_, I>, out: &'a mut [Plane]) -> Result<Self, Error> {
        let n = mesh.triangle_count();
        let available = out.len();
        let slots = out.get_mut(..n).ok_or(Error::ScratchTooSmall { needed: n, available })?;
        for (k, slot) in slots.iter_mut().enumerate() {
            let [a, b, c] = mesh.positions(k).unwrap_or([Vec3::ZERO; 3]);
            *slot = Plane::through(a, b, c).flipped();
        }
        Ok(Self { planes: &out[..n] })
    }

    /// Whether `p` is inside or on the boundary.
    #[must_use]
    pub fn contains(&self, p: Vec3) -> bool {
        self.planes.iter().all(|h| h.value(p) >= 0)
    }

    /// The part of segment `p q` inside the volume, or `None`.
    ///
    /// For each plane (lecture 3): both ends inside — pass; both outside —
    /// clipped out; one outside — that end is moved to the crossing. The
    /// crossings are kept as parameters (32.32) and the end points computed
    /// once at the end, so the result does not drift with the plane count.
    #[must_use]
    pub fn clip_segment(&self, p: Vec3, q: Vec3) -> Option<(Vec3, Vec3)> {
        let (mut t0, mut t1) = (Fx64::ZERO, Fx64::ONE);
        for h in self.planes {
            let (fp, fq) = (h.value(p), h.value(q));
            match (fp >= 0, fq >= 0) {
                (true, true) => {}
                (false, false) => return None,
                (true, false) => t1 = t1.min(crossing(fp, fq)),
                (false, true) => t0 = t0.max(crossing(fp, fq)),
            }
            if t0 > t1 {
                return None;
            }
        }
        Some((along(p, q, t0), along(p, q, t1)))
    }
}

/// `v - p` in raw 16.16 units, exact.
fn raw_diff(v: Vec3, p: Vec3) -> [i128; 3] {
    let d = |a: crate::math::Fx, b: crate::math::Fx| a.to_bits() as i128 - b.to_bits() as i128;
    [d(v.x, p.x), d(v.y, p.y), d(v.z, p.z)]
}

/// Whether the line through `p` with direction `d` passes through triangle
/// `(a, b, c)`: the three triple products `[d, a - p, b - p]`, ... agree in
/// sign (boundary included), exact.
fn line_hits(p: Vec3, d: [i128; 3], a: Vec3, b: Vec3, c: Vec3) -> bool {
    let det = |u: [i128; 3], v: [i128; 3]| {
        d[0] * (u[1] * v[2] - u[2] * v[1]) - d[1] * (u[0] * v[2] - u[2] * v[0]) + d[2] * (u[0] * v[1] - u[1] * v[0])
    };
    let (ra, rb, rc) = (raw_diff(a, p), raw_diff(b, p), raw_diff(c, p));
    let s = [det(ra, rb), det(rb, rc), det(rc, ra)];
    s.iter().all(|&x| x >= 0) || s.iter().all(|&x| x <= 0)
}

/// Clips segment `p q` against a closed (possibly concave) triangle mesh
/// (lecture 3, "clipping to concave volumes"): every crossing of the
/// segment with a face is found and sorted, cutting the segment into
/// pieces that alternate between inside and outside; the inside pieces are
/// written to `out` (adjacent ones merged) and their number returned.
///
/// `crossings` is caller scratch for the crossing parameters (one per face
/// the segment can cross). Each piece is classified by the ray test at its
/// midpoint rather than by alternation alone, which gives the notes'
/// alternation for ordinary crossings and stays right when the segment
/// only touches an edge or vertex. Errors: [`Error::ScratchTooSmall`] if
/// `crossings` or `out` is too small.
pub fn clip_segment_concave<I: Index>(
    mesh: &Mesh<'_, I>,
    p: Vec3,
    q: Vec3,
    crossings: &mut [Fx64],
    out: &mut [(Vec3, Vec3)],
) -> Result<usize, Error> {
    let d = raw_diff(q, p);
    let mut n = 0;
    for k in 0..mesh.triangle_count() {
        let Some([a, b, c]) = mesh.positions(k) else { continue };
        let h = Plane::through(a, b, c);
        let (fp, fq) = (h.value(p), h.value(q));
        if (fp > 0 && fq < 0 || fp < 0 && fq > 0) && line_hits(p, d, a, b, c) {
            let t = crossing(fp, fq);
            let available = crossings.len();
            *crossings.get_mut(n).ok_or(Error::ScratchTooSmall { needed: n + 1, available })? = t;
            n += 1;
        }
    }
    let hits = &mut crossings[..n];
    hits.sort_unstable();
    let mut written = 0;
    let mut start = Fx64::ZERO;
    let mut open: Option<Fx64> = None;
    let bounds = hits.iter().copied().chain(core::iter::once(Fx64::ONE));
    for end in bounds {
        if end <= start {
            continue; // a repeated crossing (an edge shared by two faces)
        }
        let mid = Fx64::from_bits(start.to_bits() + ((end.to_bits() - start.to_bits()) >> 1));
        let inside = polyhedron_contains(mesh, along(p, q, mid));
        match (inside, open) {
            (true, None) => open = Some(start),
            (false, Some(s)) => {
                let available = out.len();
                *out.get_mut(written).ok_or(Error::ScratchTooSmall { needed: written + 1, available })? =
                    (along(p, q, s), along(p, q, start));
                written += 1;
                open = None;
            }
            _ => {}
        }
        start = end;
    }
    if let Some(s) = open {
        let available = out.len();
        *out.get_mut(written).ok_or(Error::ScratchTooSmall { needed: written + 1, available })? = (along(p, q, s), q);
        written += 1;
    }
    Ok(written)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::geometry::primitives::cube;
    use crate::math::Fx;

    fn v(x: f32, y: f32, z: f32) -> Vec3 {
        Vec3::from_f32(x, y, z)
    }

    #[test]
    fn convex_clipping_the_four_cases() {
        let c = cube::mesh();
        let mut planes = [Plane::through(Vec3::ZERO, Vec3::ZERO, Vec3::ZERO); 12];
        let vol = ConvexVolume::from_mesh(&c, &mut planes).unwrap();
        assert_eq!(vol.clip_segment(v(-3.0, 0.0, 0.0), v(3.0, 0.0, 0.0)), Some((v(-1.0, 0.0, 0.0), v(1.0, 0.0, 0.0))));
        assert_eq!(vol.clip_segment(v(0.0, 0.0, 0.0), v(0.0, 4.0, 0.0)), Some((v(0.0, 0.0, 0.0), v(0.0, 1.0, 0.0))));
        assert_eq!(
            vol.clip_segment(v(0.5, 0.5, 0.5), v(-0.5, 0.0, 0.25)),
            Some((v(0.5, 0.5, 0.5), v(-0.5, 0.0, 0.25)))
        );
        assert_eq!(vol.clip_segment(v(2.0, 0.0, 0.0), v(2.0, 3.0, 0.0)), None);
        // Outside every plane only in turn: misses the corner.
        assert_eq!(vol.clip_segment(v(0.0, 3.0, 0.0), v(3.0, 0.0, 0.0)), None);
        assert!(vol.contains(v(1.0, 1.0, 1.0)) && !vol.contains(v(1.0, 1.0, 1.01)));
    }

    #[test]
    fn concave_clipping_alternates() {
        // Two unit cubes side by side (x in [-3, -1] and [1, 3]): one closed,
        // non-convex volume.
        let mut verts = [crate::geometry::MeshVertex::default(); 48];
        let mut tris = [[0u8; 3]; 24];
        for (k, vert) in verts.iter_mut().enumerate() {
            *vert = cube::VERTICES[k % 24];
            vert.position.x += Fx::from_num(if k < 24 { -2 } else { 2 });
        }
        for (k, t) in tris.iter_mut().enumerate() {
            *t = cube::TRIANGLES[k % 12].map(|i| i + if k < 12 { 0 } else { 24 });
        }
        let m = Mesh::new(&verts, &tris).unwrap();
        let (mut hits, mut out) = ([Fx64::ZERO; 8], [(Vec3::ZERO, Vec3::ZERO); 4]);
        let n = clip_segment_concave(&m, v(-5.0, 0.25, 0.5), v(5.0, 0.25, 0.5), &mut hits, &mut out).unwrap();
        assert_eq!(&out[..n], &[(v(-3.0, 0.25, 0.5), v(-1.0, 0.25, 0.5)), (v(1.0, 0.25, 0.5), v(3.0, 0.25, 0.5))]);
        // Starting inside: the first piece begins at p.
        let n = clip_segment_concave(&m, v(2.0, 0.0, 0.0), v(-2.0, 0.0, 0.0), &mut hits, &mut out).unwrap();
        assert_eq!(&out[..n], &[(v(2.0, 0.0, 0.0), v(1.0, 0.0, 0.0)), (v(-1.0, 0.0, 0.0), v(-2.0, 0.0, 0.0))]);
        // Too little scratch is an error, not a partial answer.
        assert!(clip_segment_concave(&m, v(-5.0, 0.25, 0.5), v(5.0, 0.25, 0.5), &mut hits[..2], &mut out).is_err());
        assert!(clip_segment_concave(&m, v(-5.0, 0.25, 0.5), v(5.0, 0.25, 0.5), &mut hits, &mut out[..1]).is_err());
    }
}
