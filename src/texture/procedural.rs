//! Procedural textures (lecture 8): "write a function F(p) -> colour".
//!
//! A [`Procedural`] texture is evaluated at a point `p` — a 3D point in
//! object space (a solid texture), or `(u, v, 0)` for a 2D one — rather
//! than read from texels. Built in: [`Checker`], [`Stripes`] and
//! [`Noise`] (fractal value noise between two colours); any
//! `Fn(Vec3) -> Rgba8888` is one too. [`bake`] turns one into texels, e.g.
//! for a height map or an environment map, so it can be filtered and
//! mipmapped.

use super::noise::fractal;
use crate::color::{FromColor, Rgba8888};
use crate::math::{Fx, Vec3};
use crate::target::element_count;
use crate::Error;

/// A texture defined by a function of a point.
pub trait Procedural {
    /// The colour at `p`.
    fn color(&self, p: Vec3) -> Rgba8888;
}

impl<F: Fn(Vec3) -> Rgba8888> Procedural for F {
    #[inline]
    fn color(&self, p: Vec3) -> Rgba8888 {
        self(p)
    }
}

/// A 3D checkerboard: `a` where `floor(x s) + floor(y s) + floor(z s)` is
/// even, else `b` (`s` cells per unit). With `z = 0` it is the 2D checker.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub struct Checker {
    /// Cells per unit length.
    pub scale: Fx,
    /// The colour of the even cells (containing the origin's corner).
    pub a: Rgba8888,
    /// The colour of the odd cells.
    pub b: Rgba8888,
}

impl Procedural for Checker {
    #[inline]
    fn color(&self, p: Vec3) -> Rgba8888 {
        let cell = |v: Fx| ((v.to_bits() as i64 * self.scale.to_bits() as i64) >> 32) as i32;
        if (cell(p.x) ^ cell(p.y) ^ cell(p.z)) & 1 == 0 {
            self.a
        } else {
            self.b
        }
    }
}

/// Parallel stripes: `a` where `floor(p . direction)` is even, else `b`;
/// the stripes are perpendicular to `direction`, `1 / |direction|` wide.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub struct Stripes {
    /// Across the stripes, one unit of `p . direction` per stripe.
    pub direction: Vec3,
    /// The colour of the even stripes.
    pub a: Rgba8888,
    /// The colour of the odd stripes.
    pub b: Rgba8888,
}

impl Procedural for Stripes {
    #[inline]
    fn color(&self, p: Vec3) -> Rgba8888 {
        // The exact 32.32 dot product, floored to whole stripes.
        if (p.dot_wide(self.direction) >> 32) & 1 == 0 {
            self.a
        } else {
            self.b
        }
    }
}

/// Fractal value noise ([`fractal`]) of `p * scale`,
/// mapping 0 to `a` and 1 to `b` channel by channel.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub struct Noise {
    /// Lattice cells per unit length.
    pub scale: Fx,
    /// Octaves (1..=8).
    pub octaves: u8,
    /// Chooses the pattern.
    pub seed: u32,
    /// The colour at noise 0.
    pub a: Rgba8888,
    /// The colour at noise 1.
    pub b: Rgba8888,
}

impl Procedural for Noise {
    fn color(&self, p: Vec3) -> Rgba8888 {
        let n = fractal(p * self.scale, self.seed, self.octaves).to_bits() as i32; // 0..65536
        let ch = |a: u8, b: u8| (a as i32 + (((b as i32 - a as i32) * n + (1 << 15)) >> 16)) as u8;
        let (a, b) = (self.a, self.b);
        Rgba8888::new(ch(a.r, b.r), ch(a.g, b.g), ch(a.b, b.b), ch(a.a, b.a))
    }
}

/// Evaluates `texture` at the texel centres `((x + 0.5) / width,
/// (y + 0.5) / height, 0)` of a `width x height` texture into `out`
/// (row-major, exactly `width * height` texels, else
/// [`Error::BufferSize`]).
pub fn bake<P: Procedural + ?Sized, C: FromColor<Rgba8888>>(
    texture: &P,
    out: &mut [C],
    width: u32,
    height: u32,
) -> Result<(), Error> {
    bake_with(out, width, height, |u, v| texture.color(Vec3::new(u, v, Fx::ZERO)))
}

/// Fills a `width x height` texel slice with `f(u, v)` at the texel
/// centres (the mapping behind [`bake`], also used to bake environment
/// maps).
pub(crate) fn bake_with<C: FromColor<Rgba8888>>(
    out: &mut [C],
    width: u32,
    height: u32,
    mut f: impl FnMut(Fx, Fx) -> Rgba8888,
) -> Result<(), Error> {
    let n = element_count(width, height);
    if width == 0 || height == 0 {
        return Err(Error::InvalidDimensions);
    }
    if out.len() != n {
        return Err(Error::BufferSize { expected: n, actual: out.len() });
    }
    // Centre of texel k in 16.16: (2k + 1) / (2 size), rounded.
    let centre =
        |k: u32, size: u32| Fx::from_bits(((((2 * k as i64 + 1) << 16) + size as i64) / (2 * size as i64)) as i32);
    for (i, t) in out.iter_mut().enumerate() {
        let (x, y) = (i as u32 % width, i as u32 / width);
        *t = C::from_color(f(centre(x, width), centre(y, height)));
    }
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;

    const A: Rgba8888 = Rgba8888::WHITE;
    const B: Rgba8888 = Rgba8888::BLACK;

    #[test]
    fn checker_and_stripes() {
        let f = Fx::from_num;
        let c = Checker { scale: f(2.0), a: A, b: B };
        assert_eq!(c.color(Vec3::new(f(0.1), f(0.1), f(0.0))), A);
        assert_eq!(c.color(Vec3::new(f(0.6), f(0.1), f(0.0))), B);
        assert_eq!(c.color(Vec3::new(f(0.6), f(0.6), f(0.0))), A);
        assert_eq!(c.color(Vec3::new(f(-0.1), f(0.1), f(0.0))), B); // floor(-0.2) = -1
        assert_eq!(c.color(Vec3::new(f(0.1), f(0.1), f(0.7))), B);
        let s = Stripes { direction: Vec3::new(f(4.0), f(0.0), f(0.0)), a: A, b: B };
        assert_eq!([0.1, 0.3, 0.55, -0.1].map(|x| s.color(Vec3::new(f(x), f(9.0), f(0.0)))), [A, B, A, B]);
        let diagonal = Stripes { direction: Vec3::new(f(1.0), f(1.0), f(0.0)), a: A, b: B };
        assert_eq!(diagonal.color(Vec3::new(f(0.6), f(0.6), f(0.0))), B);
    }

    #[test]
    fn noise_spans_its_colours_and_bakes() {
        let n = Noise { scale: Fx::from_num(8), octaves: 3, seed: 5, a: B, b: A };
        let mut texels = [Rgba8888::TRANSPARENT; 64 * 64];
        bake(&n, &mut texels, 64, 64).unwrap();
        let (lo, hi) = texels.iter().fold((255, 0), |(l, h), t| (t.r.min(l), t.r.max(h)));
        assert!(lo < 80 && hi > 175, "{lo}..{hi}");
        assert!(texels.iter().all(|t| t.r == t.g && t.g == t.b && t.a == 255));
        let mut small = [crate::color::Gray8::new(0); 3];
        assert_eq!(bake(&n, &mut small[..], 2, 2), Err(Error::BufferSize { expected: 4, actual: 3 }));
        // A closure is a procedural texture; texel centres are at +0.5.
        let mut uv = [Rgba8888::TRANSPARENT; 2];
        let probe = |p: Vec3| Rgba8888::new((p.x.to_bits() >> 8) as u8, (p.y.to_bits() >> 8) as u8, 0, 0);
        bake(&probe, &mut uv, 2, 1).unwrap();
        assert_eq!(uv.map(|c| (c.r, c.g)), [(64, 128), (192, 128)]);
    }
}
