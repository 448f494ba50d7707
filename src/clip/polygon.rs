//! Sutherland–Hodgman clipping of a convex polygon against a [`ClipVolume`].

use super::plane::{ClipVolume, MAX_USER_PLANES};
use crate::math::fixed_point::lerp_q32;
use crate::math::wide::{div_shift_round, saturate_i64};
use crate::math::{DVec4, Fx, Fx64};
use crate::vertex::ClipVertex;

/// Most vertices a clipped triangle can have: 3, plus one per plane.
pub const MAX_POLYGON_VERTICES: usize = 3 + 7 + MAX_USER_PLANES;

/// A convex polygon in clip space, at most [`MAX_POLYGON_VERTICES`] vertices.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct ClipPolygon<const N: usize> {
    vertices: heapless::Vec<ClipVertex<N>, MAX_POLYGON_VERTICES>,
}

/// The point where segment `inside -> outside` crosses a plane, given the
/// signed distances `d_in >= 0 > d_out`: `t = d_in / (d_in - d_out)` as a
/// 0.32 fraction, applied to position and varyings alike.
pub(crate) fn intersect<const N: usize>(
    inside: &ClipVertex<N>,
    outside: &ClipVertex<N>,
    d_in: i128,
    d_out: i128,
) -> ClipVertex<N> {
    let den = d_in.saturating_sub(d_out); // > 0
    let t = div_shift_round(d_in, den, 32).unwrap_or(0).clamp(0, u32::MAX as i128) as u32;
    let l = |a: Fx, b: Fx| Fx::from_bits(lerp_q32(a.to_bits(), b.to_bits(), t));
    let lw = |a: Fx64, b: Fx64| {
        let (a, b) = (a.to_bits() as i128, b.to_bits() as i128);
        let off = crate::math::fixed_point::round_shift_i128((b - a) * t as i128, 32);
        Fx64::from_bits(saturate_i64(a + off))
    };
    let (p, q) = (inside.position, outside.position);
    let mut varyings = inside.varyings;
    for (v, o) in varyings.iter_mut().zip(outside.varyings.iter()) {
        *v = l(*v, *o);
    }
    ClipVertex { position: DVec4::new(lw(p.x, q.x), lw(p.y, q.y), lw(p.z, q.z), lw(p.w, q.w)), varyings }
}

impl<const N: usize> ClipPolygon<N> {
    /// The triangle `a, b, c` as a polygon.
    #[must_use]
    pub fn triangle(a: ClipVertex<N>, b: ClipVertex<N>, c: ClipVertex<N>) -> Self {
        let mut vertices = heapless::Vec::new();
        for v in [a, b, c] {
            let _ = vertices.push(v); // capacity >= 3
        }
        Self { vertices }
    }

    /// The vertices, in order (same winding as the input).
    #[must_use]
    pub fn vertices(&self) -> &[ClipVertex<N>] {
        &self.vertices
    }

    /// Clips against every plane of `volume` whose bit is set in `planes`
    /// (e.g. the union of the vertices' outcodes). Afterwards the polygon is
    /// empty or has at least three vertices.
    pub fn clip(&mut self, volume: &ClipVolume, planes: u16) {
        for i in 0..volume.len() {
            if planes & (1 << i) == 0 {
                continue;
            }
            self.clip_plane(volume, i);
            if self.vertices.len() < 3 {
                self.vertices.clear();
                return;
            }
        }
    }

    fn clip_plane(&mut self, volume: &ClipVolume, plane: usize) {
        let mut out: heapless::Vec<ClipVertex<N>, MAX_POLYGON_VERTICES> = heapless::Vec::new();
        let n = self.vertices.len();
        for k in 0..n {
            let s = &self.vertices[(k + n - 1) % n];
            let e = &self.vertices[k];
            let ds = volume.distance(plane, s.position);
            let de = volume.distance(plane, e.position);
            // A convex polygon gains at most one vertex per plane, so the
            // pushes below never exceed the capacity for in-range inputs;
            // were they to, the extra vertex is dropped, never written out
            // of bounds.
            match (ds >= 0, de >= 0) {
                (true, true) => {
                    let _ = out.push(*e);
                }
                (true, false) => {
                    let _ = out.push(intersect(s, e, ds, de));
                }
                (false, true) => {
                    let _ = out.push(intersect(e, s, de, ds));
                    let _ = out.push(*e);
                }
                (false, false) => {}
            }
        }
        self.vertices = out;
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::setup::ClipSpace;

    fn cv(x: f32, y: f32, z: f32, w: f32, t: f32) -> ClipVertex<1> {
        ClipVertex::from_vec4(crate::math::Vec4::from_f32(x, y, z, w), [crate::math::fx(t)])
    }

    #[test]
    fn triangle_crossing_the_near_plane() {
        let vol = ClipVolume::new(ClipSpace::NegOneToOne);
        // One vertex behind the near plane (z < -w).
        let mut p = ClipPolygon::triangle(
            cv(0.0, 0.0, 0.0, 1.0, 0.0),
            cv(1.0, 0.0, 0.0, 1.0, 1.0),
            cv(0.0, 1.0, -3.0, 1.0, 2.0),
        );
        let codes = [0u16, 0, 1 << 1];
        p.clip(&vol, codes.iter().fold(0, |a, c| a | c));
        let v = p.vertices();
        assert_eq!(v.len(), 4);
        for q in v {
            assert!(q.position.z >= -q.position.w);
        }
        let fx = |v: Fx64| crate::math::wide::narrow(v);
        // The cut point from (0,0,0) to (0,1,-3) at z = -1 is a third of the way.
        let cut = v.iter().find(|q| q.position.x == Fx64::ZERO && q.position.y > Fx64::ZERO).unwrap();
        assert!((fx(cut.position.y).to_num::<f64>() - 1.0 / 3.0).abs() < 1e-4);
        assert!((cut.varyings[0].to_num::<f64>() - 2.0 / 3.0).abs() < 1e-4);
    }

    #[test]
    fn fully_outside_and_behind() {
        let vol = ClipVolume::new(ClipSpace::NegOneToOne);
        let mut p = ClipPolygon::triangle(
            cv(0.0, 0.0, 0.0, -1.0, 0.0),
            cv(1.0, 0.0, 0.0, -1.0, 0.0),
            cv(0.0, 1.0, 0.0, -2.0, 0.0),
        );
        p.clip(&vol, 0x7F);
        assert!(p.vertices().is_empty());
        // A triangle spanning from in front of the camera to behind it keeps
        // only the part with w >= W_MIN.
        let mut p = ClipPolygon::triangle(
            cv(0.0, 0.0, 0.5, 1.0, 0.0),
            cv(0.5, 0.0, 0.5, 1.0, 0.0),
            cv(0.0, 0.5, 0.5, -1.0, 0.0),
        );
        p.clip(&vol, 0x7F);
        assert!(p.vertices().len() >= 3);
        for q in p.vertices() {
            assert!(q.position.w >= crate::math::wide::widen(crate::clip::W_MIN));
        }
    }

    #[test]
    fn shared_edges_are_cut_identically() {
        let vol = ClipVolume::new(ClipSpace::NegOneToOne);
        let a = cv(-3.0, -0.5, 0.0, 1.0, 0.0);
        let b = cv(0.5, 0.7, 0.2, 1.0, 1.0);
        let mut t1 = ClipPolygon::triangle(a, b, cv(0.0, -1.0, 0.0, 1.0, 0.0));
        let mut t2 = ClipPolygon::triangle(b, a, cv(0.0, 1.0, 0.0, 1.0, 0.0));
        t1.clip(&vol, 0x7F);
        t2.clip(&vol, 0x7F);
        // Both polygons are cut at x = -2w on two edges; they share b and the
        // cut of the shared edge a-b, which must be bit-identical.
        assert_eq!((t1.vertices().len(), t2.vertices().len()), (4, 4));
        let shared = t1.vertices().iter().filter(|v| t2.vertices().contains(v)).count();
        assert_eq!(shared, 2);
    }
}
