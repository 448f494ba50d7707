//! The benchmark's 256 x 256 checker texture and the textured-sphere
//! shaders of the bench-scene notes (textured-nearest, textured-bilinear).
//!
//! Texel `(x, y)` (row `y = floor(v * 256)`) is `(0xF0, 0xF0, 0xF0)` when
//! `((x >> 4) ^ (y >> 4)) & 1 == 0`, else `(0x20, 0x40, 0xA0)`: 16-texel
//! squares, repeat addressing. The fragment is `texel(u, v) * I` with the
//! sphere's intensity `I` ([`TexturedSphere`](super::sphere::TexturedSphere):
//! `u, v` in varyings 0 and 1, `I` in varying 2).

use crate::color::{FromColor, Rgba8888};
use crate::shaders::{LitColor, TextureShader};
use crate::texture::{Combine, MipChain, Sampler, TexelFormat};
use crate::Error;

/// Texels per side.
pub const SIZE: u32 = 256;

/// The light squares.
pub const LIGHT: Rgba8888 = Rgba8888::opaque(0xF0, 0xF0, 0xF0);

/// The dark squares.
pub const DARK: Rgba8888 = Rgba8888::opaque(0x20, 0x40, 0xA0);

/// Texel `(x, y)` of the checker.
#[must_use]
pub const fn texel(x: u32, y: u32) -> Rgba8888 {
    if ((x >> 4) ^ (y >> 4)) & 1 == 0 {
        LIGHT
    } else {
        DARK
    }
}

/// Fills `out` (`SIZE * SIZE` texels, row-major) with the checker;
/// [`Error::BufferSize`] for another length.
pub fn fill<C: FromColor<Rgba8888>>(out: &mut [C]) -> Result<(), Error> {
    let n = (SIZE * SIZE) as usize;
    if out.len() != n {
        return Err(Error::BufferSize { expected: n, actual: out.len() });
    }
    for (k, t) in out.iter_mut().enumerate() {
        *t = C::from_color(texel(k as u32 % SIZE, k as u32 / SIZE));
    }
    Ok(())
}

/// The fragment shader of textured-nearest ([`Sampler::NEAREST`]) or
/// textured-bilinear ([`Sampler::BILINEAR`]) over `texture`:
/// `texel(u, v) * I` with `u, v` and `I` from
/// [`TexturedSphere`](super::sphere::TexturedSphere)'s varyings 0..3.
#[must_use]
pub fn sphere_shader<F: TexelFormat>(texture: MipChain<'_, F>, sampler: Sampler) -> TextureShader<'_, F> {
    TextureShader::new(texture, sampler).with_uv(0).with_lit(LitColor::Intensity(2)).with_combine(Combine::Modulate)
}
