//! Height maps (lecture 8): bump mapping — "the partial derivatives of the
//! texture tell us how to alter the true surface normal" — and
//! displacement mapping — "use the texture map to actually move the surface
//! point", before visibility is determined.
//!
//! A [`HeightMap`] reads heights in [0, 1] from a texture's red channel
//! (the luma of a grey map), bilinearly with 16-bit precision, and its
//! partial derivatives by central differences one texel apart:
//! `h_u = (h(u + 1/W) - h(u - 1/W)) W / 2`, likewise `h_v`.
//!
//! Bump mapping perturbs the interpolated unit normal `n` in the tangent
//! frame (`t` along increasing `u`, `b = w (n x t)` along increasing `v`,
//! `w` the frame's handedness): `n' = normalize(n - k (h_u t + h_v b))`,
//! Blinn's perturbation with `k` the height scale divided by the surface
//! length of one unit of `u` (a single strength here). [`tangents`] builds
//! per-vertex tangents from a mesh's `u, v`.
//!
//! Displacement mapping ([`displace`]) moves each vertex along its normal
//! by `h(u, v) scale + bias`; the silhouette changes, which bump mapping
//! cannot do.

use super::{Sampler, TexelFormat, Texture};
use crate::geometry::MeshVertex;
use crate::math::fixed_point::mul;
use crate::math::{DVec3, Fx, Fx64, Vec3, Vec4};
use crate::primitive::Index;
use crate::Error;

/// A height field over texture space: heights in [0, 1] from the red
/// channel of `texture`, addressed as `sampler` says (its filters are
/// ignored: heights are always bilinear).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct HeightMap<'a, F: TexelFormat> {
    /// The heights (red channel, 0..=255 for 0..=1).
    pub texture: Texture<'a, F>,
    /// Addressing of the heights (usually repeat).
    pub sampler: Sampler,
}

impl<'a, F: TexelFormat> HeightMap<'a, F> {
    /// A height map over `texture` with repeat addressing.
    #[must_use]
    pub fn new(texture: Texture<'a, F>) -> Self {
        Self { texture, sampler: Sampler::BILINEAR }
    }

    /// The bilinear height at `(u, v)` in [0, 1], 16 fractional bits:
    /// `sum w_ij r_ij / 255` with the filter's weights.
    #[must_use]
    pub fn height(&self, u: Fx, v: Fx) -> Fx {
        let (t, a, b) = self.sampler.bilinear_taps(&self.texture, u, v);
        let (ia, ib) = (256 - a, 256 - b);
        let s = ia * ib * t[0].r as u32 + a * ib * t[1].r as u32 + ia * b * t[2].r as u32 + a * b * t[3].r as u32;
        Fx::from_bits(((s + 127) / 255) as i32)
    }

    /// The partial derivatives `(dh/du, dh/dv)` at `(u, v)` (height units
    /// per unit of texture coordinate), by central differences one texel
    /// apart.
    #[must_use]
    pub fn gradient(&self, u: Fx, v: Fx) -> (Fx, Fx) {
        let (w, h) = (self.texture.width() as i32, self.texture.height() as i32);
        let du = Fx::from_bits((1 << 16) / w);
        let dv = Fx::from_bits((1 << 16) / h);
        let diff = |p: Fx, q: Fx, texels: i32| {
            Fx::from_bits(((p.to_bits() as i64 - q.to_bits() as i64) * texels as i64 / 2) as i32)
        };
        (
            diff(self.height(u.saturating_add(du), v), self.height(u.saturating_sub(du), v), w),
            diff(self.height(u, v.saturating_add(dv)), self.height(u, v.saturating_sub(dv)), h),
        )
    }
}

/// Blinn's bump mapping: the unit normal `n` tilted against the height
/// gradient `(h_u, h_v)` in the tangent frame of `tangent` (`xyz` along
/// increasing `u`, `w` the sign of the bitangent `b = w (n x t)` along
/// increasing `v`): `normalize(n - strength (h_u t + h_v b))`, with `t`
/// first made perpendicular to `n`. `n` unchanged if the frame degenerates.
#[must_use]
pub fn perturb_normal(n: Vec3, tangent: Vec4, gradient: (Fx, Fx), strength: Fx) -> Vec3 {
    let t3 = tangent.truncate();
    let Some(t) = (t3 - n * n.dot(t3)).try_normalize() else { return n };
    let b = if tangent.w < Fx::ZERO { t.cross(n) } else { n.cross(t) };
    let (gu, gv) = (mul(gradient.0, strength), mul(gradient.1, strength));
    (n - t * gu - b * gv).try_normalize().unwrap_or(n)
}

/// Displacement mapping: moves every vertex along its normal by
/// `h(u, v) scale + bias` (`h` from `map` at the vertex's `u, v`).
/// Normals are left as they are (recompute them if the lighting should
/// follow the new shape; a bump map with the same heights is the cheap
/// way).
pub fn displace<F: TexelFormat>(vertices: &mut [MeshVertex], map: &HeightMap<'_, F>, scale: Fx, bias: Fx) {
    for v in vertices {
        let d = mul(map.height(v.uv.x, v.uv.y), scale).saturating_add(bias);
        v.position += v.normal * d;
    }
}

/// A mesh vertex with its tangent: `xyz` the unit direction of increasing
/// `u`, perpendicular to the normal; `w` = +1 or -1, the handedness (the
/// direction of increasing `v` is `w (n x t)`).
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Hash)]
pub struct TangentVertex {
    /// Position, normal, texture coordinates.
    pub vertex: MeshVertex,
    /// Tangent and handedness.
    pub tangent: Vec4,
}

/// Per-vertex tangents of an indexed triangle mesh from its `u, v`: every
/// triangle's `dP/du` (and `dP/dv` for the handedness),
/// `T = (e1 dv2 - e2 dv1) sign(det)` with edges `e1, e2` and
/// `det = du1 dv2 - du2 dv1`, in exact 32.32 and normalised, is summed at
/// its vertices;
/// each sum is then made perpendicular to the vertex normal and
/// normalised. Writes `out[i]` for vertex `i` (`out` as long as
/// `vertices`); a vertex no triangle with non-degenerate `u, v` touches
/// gets a tangent perpendicular to its normal.
///
/// Errors: [`Error::BufferSize`] when `out` is shorter than `vertices`,
/// [`Error::IndexOutOfBounds`] for an index past the vertices.
pub fn tangents<I: Index>(vertices: &[MeshVertex], indices: &[I], out: &mut [TangentVertex]) -> Result<(), Error> {
    if out.len() < vertices.len() {
        return Err(Error::BufferSize { expected: vertices.len(), actual: out.len() });
    }
    if let Some(bad) = indices.iter().map(|i| i.to_usize()).find(|&i| i >= vertices.len()) {
        return Err(Error::IndexOutOfBounds { index: bad, len: vertices.len() });
    }
    for (o, v) in out.iter_mut().zip(vertices) {
        *o = TangentVertex { vertex: *v, tangent: Vec4::ZERO };
    }
    let wide = |a: Fx, b: Fx| a.to_bits() as i64 * b.to_bits() as i64; // 32.32
    for tri in indices.chunks_exact(3) {
        let k = [tri[0].to_usize(), tri[1].to_usize(), tri[2].to_usize()];
        let [p0, p1, p2] = k.map(|i| vertices[i]);
        let (e1, e2) = (p1.position - p0.position, p2.position - p0.position);
        let (d1, d2) = (p1.uv - p0.uv, p2.uv - p0.uv);
        let det = wide(d1.x, d2.y).saturating_sub(wide(d2.x, d1.y));
        if det == 0 {
            continue;
        }
        let sign = det.signum();
        let combine = |a: Vec3, ka: Fx, b: Vec3, kb: Fx| {
            let c = |x: Fx, y: Fx| Fx64::from_bits(wide(x, ka).saturating_sub(wide(y, kb)).saturating_mul(sign));
            DVec3::new(c(a.x, b.x), c(a.y, b.y), c(a.z, b.z))
        };
        let Some(t) = combine(e1, d2.y, e2, d1.y).try_normalize() else { continue };
        let bt = combine(e2, d1.x, e1, d2.x); // dP/dv (unnormalised)
        for &i in &k {
            let n = DVec3::from_vec3(vertices[i].normal);
            let hand = if n.cross(t).dot_wide(bt) < 0 { -Fx::ONE } else { Fx::ONE };
            let o = &mut out[i].tangent;
            let t = t.to_vec3();
            *o = Vec4::new(
                o.x.saturating_add(t.x),
                o.y.saturating_add(t.y),
                o.z.saturating_add(t.z),
                o.w.saturating_add(hand),
            );
        }
    }
    for o in out.iter_mut().take(vertices.len()) {
        let n = o.vertex.normal;
        let sum = o.tangent.truncate();
        let t = (sum - n * n.dot(sum))
            .try_normalize()
            .or_else(|| n.cross(Vec3::Y).try_normalize())
            .or_else(|| n.cross(Vec3::X).try_normalize())
            .unwrap_or(Vec3::X);
        let w = if o.tangent.w < Fx::ZERO { -Fx::ONE } else { Fx::ONE };
        o.tangent = t.extend(w);
    }
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::color::Gray8;
    use crate::math::Vec2;

    fn ramp_x() -> std::vec::Vec<Gray8> {
        // Height rising 32 per texel along x: h = 32 x / 255, W = 8.
        (0..64).map(|i| Gray8::new(((i % 8) * 32) as u8)).collect()
    }

    #[test]
    fn heights_and_gradients() {
        let texels = ramp_x();
        let map = HeightMap {
            texture: Texture::from_colors(&texels, 8, 8).unwrap(),
            sampler: Sampler::BILINEAR
                .with_address(crate::texture::AddressMode::ClampToEdge, crate::texture::AddressMode::Repeat),
        };
        let f = Fx::from_num;
        // Texel centre 2 (u = 2.5/8): height 64/255.
        assert_eq!(map.height(f(2.5 / 8.0), f(0.5)), Fx::from_bits((64 * 65536 + 127) / 255));
        // Between centres 2 and 3: 80/255.
        assert_eq!(map.height(f(3.0 / 8.0), f(0.5)), Fx::from_bits((80 * 65536 + 127) / 255));
        // dh/du = 32/255 per texel * 8 texels per unit = 1.0039; dh/dv = 0.
        let (gu, gv) = map.gradient(f(3.0 / 8.0), f(0.5));
        assert!((gu.to_num::<f64>() - 256.0 / 255.0).abs() < 1e-3, "{gu}");
        assert_eq!(gv, Fx::ZERO);
    }

    #[test]
    fn perturbation_tilts_against_the_slope() {
        let f = Fx::from_num;
        let n = Vec3::Z;
        let t = Vec4::new(f(1.0), f(0.0), f(0.0), f(1.0));
        assert_eq!(perturb_normal(n, t, (Fx::ZERO, Fx::ZERO), f(1.0)), n);
        // Rising along u: the normal leans towards -t.
        let p = perturb_normal(n, t, (f(1.0), f(0.0)), f(1.0));
        let h = f(core::f32::consts::FRAC_1_SQRT_2);
        assert!((p - Vec3::new(-h, f(0.0), h)).length() < f(0.0002), "{p:?}");
        // Rising along v: b = n x t = +y, so it leans to -y; mirrored frames lean to +y.
        assert!(perturb_normal(n, t, (f(0.0), f(0.5)), f(1.0)).y < f(-0.4));
        let mirrored = Vec4::new(f(1.0), f(0.0), f(0.0), f(-1.0));
        assert!(perturb_normal(n, mirrored, (f(0.0), f(0.5)), f(1.0)).y > f(0.4));
    }

    #[test]
    fn displacement_moves_along_normals() {
        let texels = ramp_x();
        let map = HeightMap::new(Texture::from_colors(&texels, 8, 8).unwrap());
        let f = Fx::from_num;
        let mut v = [MeshVertex::new(Vec3::ZERO, Vec3::Y, Vec2::new(f(2.5 / 8.0), f(0.5)))];
        displace(&mut v, &map, f(2.0), f(-0.25));
        // 2 * 64/255 - 0.25 = 0.25196
        assert!((v[0].position.y.to_num::<f64>() - (2.0 * 64.0 / 255.0 - 0.25)).abs() < 1e-4);
        assert_eq!((v[0].position.x, v[0].position.z), (Fx::ZERO, Fx::ZERO));
    }

    #[test]
    fn tangents_of_a_quad_follow_u() {
        let f = Fx::from_num;
        let vert = |x: f32, y: f32, u: f32, v: f32| {
            MeshVertex::new(Vec3::new(f(x), f(y), f(0.0)), Vec3::Z, Vec2::new(f(u), f(v)))
        };
        // u along +x, v down (along -y): b = n x t = z x x = +y is up, so
        // the frame is mirrored (w = -1).
        let quad =
            [vert(0.0, 0.0, 0.0, 1.0), vert(1.0, 0.0, 1.0, 1.0), vert(1.0, 1.0, 1.0, 0.0), vert(0.0, 1.0, 0.0, 0.0)];
        let mut out = [TangentVertex::default(); 4];
        tangents(&quad, &[0u8, 1, 2, 0, 2, 3], &mut out).unwrap();
        for o in out {
            assert_eq!(o.tangent, Vec4::new(f(1.0), f(0.0), f(0.0), f(-1.0)));
        }
        // v up instead: right-handed.
        let up = quad.map(|mut v| {
            v.uv.y = Fx::ONE - v.uv.y;
            v
        });
        tangents(&up, &[0u8, 1, 2, 0, 2, 3], &mut out).unwrap();
        assert!(out.iter().all(|o| o.tangent.w == Fx::ONE));
        assert_eq!(tangents(&quad, &[0u8, 1, 9], &mut out), Err(Error::IndexOutOfBounds { index: 9, len: 4 }));
        assert_eq!(tangents(&quad, &[0u8, 1, 2], &mut out[..3]), Err(Error::BufferSize { expected: 4, actual: 3 }));
    }
}
