//! TEMPORARY: nearest and bilinear sampling of the checker texture as small
//! integer fragment shaders, until fixel's texture module lands (then the
//! bench should use that module's samplers instead).
//!
//! Both read the `LitSphere` varyings: `u`, `v` in varyings 3 and 4 (16.16,
//! repeat addressing), the Lambert intensity `I` in varying 5, and output
//! `texel * I` rounded to nearest as [`Rgb888`]; the colour buffer's
//! [`Merge`](fixel::color::Merge) converts to its format.

use fixel::prelude::*;

use crate::scenes;

/// A 256 x 256 texture, row-major, row = v * 256.
pub struct Checker {
    texels: Box<[Rgb888; 65536]>,
}

impl Checker {
    /// The bench notes' checker.
    pub fn new() -> Self {
        let mut texels = Box::new([Rgb888::BLACK; 65536]);
        for (t, c) in texels.iter_mut().zip(scenes::checker_texture()) {
            *t = Rgb888::new(c[0], c[1], c[2]);
        }
        Self { texels }
    }

    /// Texel `(x, y)`, both wrapped to 0..256.
    #[inline(always)]
    fn at(&self, x: i32, y: i32) -> Rgb888 {
        self.texels[(((y & 255) << 8) | (x & 255)) as usize]
    }
}

/// The intensity varying as a 0.16 weight in 0..=65536.
#[inline(always)]
fn weight(i: Fx) -> u32 {
    i.to_bits().clamp(0, 1 << 16) as u32
}

/// `round(c * i / 65536)`.
#[inline(always)]
fn scale(c: u8, i: u32) -> u8 {
    ((c as u32 * i + (1 << 15)) >> 16) as u8
}

/// Nearest: texel `(floor(u * 256) & 255, floor(v * 256) & 255)`.
pub struct Nearest<'a>(pub &'a Checker);

impl FragmentShader<6> for Nearest<'_> {
    type Color = Rgb888;

    #[inline(always)]
    fn shade(&self, f: &Fragment<'_, 6>) -> Option<Rgb888> {
        let v = &f.varyings;
        // u * 256 in 16.16 is u's bits >> 8 as an integer; `>>` floors.
        let t = self.0.at(v[3].to_bits() >> 8, v[4].to_bits() >> 8);
        let i = weight(v[5]);
        Some(Rgb888::new(scale(t.r(), i), scale(t.g(), i), scale(t.b(), i)))
    }
}

/// Bilinear with texel centres at +0.5: `s = u * 256 - 0.5`, taps
/// `floor(s)` and `floor(s) + 1` (wrapped), weight `frac(s)` in 1/256.
pub struct Bilinear<'a>(pub &'a Checker);

impl FragmentShader<6> for Bilinear<'_> {
    type Color = Rgb888;

    #[inline(always)]
    fn shade(&self, f: &Fragment<'_, 6>) -> Option<Rgb888> {
        let v = &f.varyings;
        // s in 1/256 texel: u's bits are u * 65536 = (u * 256) * 256.
        let s = v[3].to_bits().wrapping_sub(128);
        let t = v[4].to_bits().wrapping_sub(128);
        let (x, y) = (s >> 8, t >> 8);
        let (ax, ay) = ((s & 255) as u32, (t & 255) as u32);
        let (t00, t10, t01, t11) = (self.0.at(x, y), self.0.at(x + 1, y), self.0.at(x, y + 1), self.0.at(x + 1, y + 1));
        let i = weight(v[5]) as u64;
        let lerp2 = |a: u8, b: u8, c: u8, d: u8| -> u8 {
            let top = a as u32 * (256 - ax) + b as u32 * ax;
            let bottom = c as u32 * (256 - ax) + d as u32 * ax;
            let texel = (top * (256 - ay) + bottom * ay) as u64; // texel * 65536
            ((texel * i + (1 << 31)) >> 32) as u8
        };
        Some(Rgb888::new(
            lerp2(t00.r(), t10.r(), t01.r(), t11.r()),
            lerp2(t00.g(), t10.g(), t01.g(), t11.g()),
            lerp2(t00.b(), t10.b(), t01.b(), t11.b()),
        ))
    }
}
