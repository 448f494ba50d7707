//! Environment maps (lecture 8): "simulate reflections by using the
//! direction of the reflected ray to index a spherical texture map at
//! infinity" — every reflected ray is assumed to start at the same point.
//!
//! The reflected view direction is `r = e - 2 (n . e) n` for the unit
//! direction `e` from the eye to the surface point and the unit normal `n`,
//! both in eye space. Two maps:
//!
//! - [`SphereMap`]: the image of a mirror ball seen from far away along
//!   -z (OpenGL's sphere map): `m = 2 sqrt(r_x^2 + r_y^2 + (r_z + 1)^2)`,
//!   `u = r_x / m + 1/2`, `v = 1/2 - r_y / m` (`v` down the rows). One
//!   texture, but the directions behind the ball crowd into its rim.
//! - [`CubeMap`]: six square faces indexed by the major axis of `r`
//!   ([`CubeFace`]): even sampling of all directions, six textures.
//!
//! Both can be baked from any [`Procedural`] environment (a function of
//! the direction) with [`bake_sphere_map`] and [`bake_cube_face`].

use super::cube::CubeFace;
use super::procedural::{bake_with, Procedural};
use super::{AddressMode, MipChain, Sampler, TexelFormat, Texture};
use crate::color::{FromColor, Rgba8888};
use crate::math::fixed_point::isqrt_u64;
use crate::math::{Fx, Vec3};
use crate::Error;

/// The reflection of the incident direction `i` about the unit normal
/// `n`: `i - 2 (n . i) n`, which is [`lighting::reflect`](crate::lighting::reflect)
/// of `-i` (that one takes the direction towards the light).
#[inline]
#[must_use]
pub fn reflect(i: Vec3, n: Vec3) -> Vec3 {
    crate::lighting::reflect(-i, n)
}

/// Texture coordinates of the unit direction `r` in a sphere map (see the
/// [module docs](self)); the direction straight away from the viewer
/// (`r = -z`, the ball's rim) gives the rim point `(1, 1/2)`.
#[must_use]
pub fn sphere_map_uv(r: Vec3) -> (Fx, Fx) {
    let sq = |v: i64| (v * v) as u64;
    let z1 = r.z.to_bits() as i64 + (1 << 16);
    let len2 = sq(r.x.to_bits() as i64).saturating_add(sq(r.y.to_bits() as i64)).saturating_add(sq(z1));
    let m = 2 * isqrt_u64(len2) as i64; // 16.16
    if m == 0 {
        return (Fx::ONE, Fx::from_bits(1 << 15));
    }
    let q = |c: Fx| ((c.to_bits() as i64) << 16) / m;
    let clamp = |v: i64| Fx::from_bits(v.clamp(0, 1 << 16) as i32);
    (clamp(q(r.x) + (1 << 15)), clamp((1 << 15) - q(r.y)))
}

/// The unit direction a sphere-map texel at `(u, v)` shows, or `None`
/// outside the ball: with `x = 2u - 1`, `y = 1 - 2v` and the ball normal
/// `n = (x, y, sqrt(1 - x^2 - y^2))`, `r = 2 n_z n - (0, 0, 1)`.
#[must_use]
pub fn sphere_map_direction(u: Fx, v: Fx) -> Option<Vec3> {
    let (u, v) = (u.to_bits().clamp(0, 1 << 16) as i64, v.to_bits().clamp(0, 1 << 16) as i64);
    let x = 2 * u - (1 << 16);
    let y = (1 << 16) - 2 * v;
    let rest = (1i64 << 32) - x * x - y * y;
    if rest < 0 {
        return None;
    }
    let nz = isqrt_u64(rest as u64) as i64; // 16.16
    let f = |c: i64| Fx::from_bits(((2 * nz * c) >> 16) as i32);
    Some(Vec3::new(f(x), f(y), Fx::from_bits((((2 * nz * nz) >> 16) - (1 << 16)) as i32)))
}

/// An environment: a colour for every direction.
pub trait EnvironmentMap {
    /// The colour seen along unit direction `r` (eye space).
    fn lookup(&self, r: Vec3) -> Rgba8888;
}

/// A sphere map: one texture, sampled at level 0 with the sampler's
/// magnification filter (the footprint of a reflected ray is not known).
#[derive(Clone, Debug)]
pub struct SphereMap<'a, F: TexelFormat> {
    /// The mirror-ball image.
    pub texture: MipChain<'a, F>,
    /// Filters (addressing should clamp).
    pub sampler: Sampler,
}

impl<F: TexelFormat> EnvironmentMap for SphereMap<'_, F> {
    #[inline]
    fn lookup(&self, r: Vec3) -> Rgba8888 {
        let (u, v) = sphere_map_uv(r);
        self.sampler.sample_level(self.texture.base(), self.sampler.mag, u, v)
    }
}

/// A cube map: six square textures in [`CubeFace`] order, sampled with the
/// sampler's magnification filter and clamped to each face's edge.
#[derive(Clone, Copy, Debug)]
pub struct CubeMap<'a, F: TexelFormat> {
    /// The faces, `faces[f.index()]` for face `f`.
    pub faces: [Texture<'a, F>; 6],
    /// Filters (the addressing modes are replaced by clamp-to-edge).
    pub sampler: Sampler,
}

impl<F: TexelFormat> EnvironmentMap for CubeMap<'_, F> {
    #[inline]
    fn lookup(&self, r: Vec3) -> Rgba8888 {
        let (face, s, t) = CubeFace::project(r);
        let sampler = self.sampler.with_address(AddressMode::ClampToEdge, AddressMode::ClampToEdge);
        sampler.sample_level(&self.faces[face.index()], sampler.mag, s, t)
    }
}

/// A unit vector for a direction of any length (`None` for zero), the
/// form procedural environments are evaluated with.
fn unit(d: Vec3) -> Vec3 {
    d.try_normalize().unwrap_or(Vec3::NEG_Z)
}

/// Bakes a `size x size` sphere map of `env` (evaluated at unit
/// directions) into `out`; texels outside the ball get the rim direction
/// `-z`. [`Error::BufferSize`] unless `out` has `size * size` texels.
pub fn bake_sphere_map<P: Procedural + ?Sized, C: FromColor<Rgba8888>>(
    env: &P,
    out: &mut [C],
    size: u32,
) -> Result<(), Error> {
    bake_with(out, size, size, |u, v| env.color(sphere_map_direction(u, v).map_or(Vec3::NEG_Z, unit)))
}

/// Bakes face `face` of a cube map of `env` (`size x size` texels) into
/// `out`. [`Error::BufferSize`] unless `out` has `size * size` texels.
pub fn bake_cube_face<P: Procedural + ?Sized, C: FromColor<Rgba8888>>(
    env: &P,
    face: CubeFace,
    out: &mut [C],
    size: u32,
) -> Result<(), Error> {
    bake_with(out, size, size, |s, t| env.color(unit(face.direction(s, t))))
}

/// `k` of the way from `a` to `b` (unit interval [`Fx`]), per channel: a
/// helper for partially reflective surfaces.
#[must_use]
pub fn mix(a: Rgba8888, b: Rgba8888, k: Fx) -> Rgba8888 {
    let t = (k.to_bits().clamp(0, 1 << 16) >> 8) as u32;
    super::filter::lerp(a, b, t)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn reflection() {
        let f = Fx::from_num;
        let n = Vec3::Y;
        assert_eq!(reflect(Vec3::new(f(1.0), f(-1.0), f(0.0)), n), Vec3::new(f(1.0), f(1.0), f(0.0)));
        assert_eq!(reflect(Vec3::NEG_Z, Vec3::Z), Vec3::Z);
    }

    #[test]
    fn sphere_map_centre_rim_and_round_trip() {
        let f = Fx::from_num;
        // Straight back at the viewer: the centre of the ball.
        assert_eq!(sphere_map_uv(Vec3::Z), (f(0.5), f(0.5)));
        // Up: the normal halfway to the top, n = (0, sin 45, cos 45): v = 1/2 - sin45/2.
        let (u, v) = sphere_map_uv(Vec3::Y);
        assert_eq!(u, f(0.5));
        assert!((v.to_num::<f64>() - (0.5 - 0.5 * 0.5f64.sqrt())).abs() < 2e-5);
        assert_eq!(sphere_map_uv(Vec3::NEG_Z), (f(1.0), f(0.5)));
        assert_eq!(sphere_map_direction(f(0.5), f(0.5)), Some(Vec3::Z));
        assert_eq!(sphere_map_direction(f(0.01), f(0.01)), None);
        for (u, v) in [(0.3, 0.6), (0.5, 0.1), (0.8, 0.45), (0.2, 0.2)] {
            let r = sphere_map_direction(f(u), f(v)).unwrap();
            let (u2, v2) = sphere_map_uv(r);
            assert!((u2 - f(u)).abs() < f(0.0005) && (v2 - f(v)).abs() < f(0.0005), "{u} {v}: {u2} {v2}");
            assert!((r.length() - Fx::ONE).abs() < f(0.0005));
        }
    }

    #[test]
    fn cube_map_looks_up_the_major_face() {
        let texels: std::vec::Vec<[Rgba8888; 4]> = (0..6u8)
            .map(|k| {
                [
                    Rgba8888::opaque(k * 40, 0, 0),
                    Rgba8888::opaque(k * 40, 1, 0),
                    Rgba8888::opaque(k * 40, 2, 0),
                    Rgba8888::opaque(k * 40, 3, 0),
                ]
            })
            .collect();
        let faces: [Texture<'_, _>; 6] = core::array::from_fn(|k| Texture::from_colors(&texels[k], 2, 2).unwrap());
        let cube = CubeMap { faces, sampler: Sampler::NEAREST };
        let f = Fx::from_num;
        // -Y, towards (+x, -z): s = 0.75, t = 0.75 -> texel (1, 1).
        assert_eq!(cube.lookup(Vec3::new(f(0.5), f(-1.0), f(-0.5))), Rgba8888::opaque(120, 3, 0));
        assert_eq!(cube.lookup(Vec3::new(f(-1.0), f(0.2), f(0.3))).r, 40);
        // Baking face +Z of a direction-coloured environment.
        let env = |d: Vec3| {
            Rgba8888::opaque((d.x.to_bits() >> 9).clamp(0, 255) as u8, (d.z.to_bits() >> 9).clamp(0, 255) as u8, 0)
        };
        let mut out = [Rgba8888::TRANSPARENT; 16];
        bake_cube_face(&env, CubeFace::PosZ, &mut out, 4).unwrap();
        // z is at least 1 / sqrt(1 + 2 * 0.75^2) = 0.686 (the corner texel centres): 87 / 128.
        assert!(out.iter().all(|c| c.g >= 87), "{out:?}");
        assert!(out[3].r > out[0].r); // x grows along s
    }
}
