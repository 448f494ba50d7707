//! Sprite shapes for billboards, particles and lens flares (lecture 15:
//! "star, ring or hexagonal shapes"): white texels whose alpha is the
//! shape, as [`Procedural`] textures to [`bake`](crate::texture::procedural::bake)
//! into caller memory (e.g. 32 x 32 [`Rgba8888`] = 4 KiB each) and then
//! sample with a [`TextureShader`](crate::shaders::TextureShader) tinted by
//! the vertex colour.
//!
//! Shapes are functions of the texture coordinates `(u, v)` in `[0, 1]^2`,
//! centred at `(1/2, 1/2)`, with `r` the distance from the centre scaled so
//! the inscribed circle is `r = 1`; all fixed point.

use crate::color::{unorm8, Rgba8888};
use crate::math::fixed_point::{mul, sqrt};
use crate::math::trig::{atan2, cos};
use crate::math::{Fx, Vec3};
use crate::texture::procedural::Procedural;

/// `(2u - 1, 2v - 1)`, the sprite's centred coordinates in `[-1, 1]`.
fn centred(p: Vec3) -> (Fx, Fx) {
    let c = |t: Fx| t.saturating_mul_int(2).saturating_sub(Fx::ONE);
    (c(p.x), c(p.y))
}

fn radius(x: Fx, y: Fx) -> Fx {
    sqrt(mul(x, x).saturating_add(mul(y, y)))
}

fn white(alpha: Fx) -> Rgba8888 {
    Rgba8888::new(255, 255, 255, unorm8(alpha))
}

/// A soft round spot, alpha `(1 - r^2)^2` inside the circle: a smooth
/// falloff to zero at the edge (smoke, sparks, glows).
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Hash)]
pub struct SoftDisc;

impl Procedural for SoftDisc {
    fn color(&self, p: Vec3) -> Rgba8888 {
        let (x, y) = centred(p);
        let k = (Fx::ONE - mul(x, x).saturating_add(mul(y, y))).max(Fx::ZERO);
        white(mul(k, k))
    }
}

/// A ring of radius `radius` (0..1) and half width `width`: alpha
/// `1 - |r - radius| / width`, clamped to zero.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub struct Ring {
    /// Where the ring is brightest, as a fraction of the sprite's half side.
    pub radius: Fx,
    /// Distance from `radius` at which the ring fades to nothing.
    pub width: Fx,
}

impl Procedural for Ring {
    fn color(&self, p: Vec3) -> Rgba8888 {
        let (x, y) = centred(p);
        let d = radius(x, y).saturating_sub(self.radius).saturating_abs();
        // A width of zero or below draws nothing.
        let a = if self.width > Fx::ZERO {
            crate::math::fixed_point::checked_div(d, self.width).map_or(Fx::ZERO, |t| Fx::ONE - t.min(Fx::ONE))
        } else {
            Fx::ZERO
        };
        white(a)
    }
}

/// A regular hexagon (flat top and bottom) filling the sprite, alpha
/// `opacity` inside with a soft edge of `edge` (fraction of the half side),
/// the aperture-blade shape of lens flares.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub struct Hexagon {
    /// Alpha inside the hexagon.
    pub opacity: Fx,
    /// Width of the fade at the border.
    pub edge: Fx,
}

impl Procedural for Hexagon {
    fn color(&self, p: Vec3) -> Rgba8888 {
        let (x, y) = centred(p);
        // Hexagon "radius" (apothem units): max(|y|, |x| sin 60 + |y| cos 60).
        const SIN60: Fx = Fx::from_bits(56756);
        let (ax, ay) = (x.saturating_abs(), y.saturating_abs());
        let d = ay.max(mul(ax, SIN60).saturating_add(ay >> 1));
        let inside = crate::math::fixed_point::checked_div(Fx::ONE.saturating_sub(d), self.edge)
            .map_or(if d < Fx::ONE { Fx::ONE } else { Fx::ZERO }, |t| t.clamp(Fx::ZERO, Fx::ONE));
        white(mul(inside, self.opacity))
    }
}

/// A glow with `rays` thin spikes (a star burst around a light): alpha
/// `(1 - r)^2 (1/2 + 1/2 |cos(rays theta / 2)|^8)`.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub struct Star {
    /// Number of spikes (even numbers give symmetric stars).
    pub rays: u8,
}

impl Procedural for Star {
    fn color(&self, p: Vec3) -> Rgba8888 {
        let (x, y) = centred(p);
        let fall = (Fx::ONE - radius(x, y)).max(Fx::ZERO);
        let theta = atan2(y, x);
        let c = cos(theta.saturating_mul_int(self.rays as i32) >> 1).abs();
        let c2 = mul(c, c);
        let c8 = mul(mul(c2, c2), mul(c2, c2));
        let spikes = (Fx::ONE + c8) >> 1;
        white(mul(mul(fall, fall), spikes))
    }
}
