//! The checker texture of the textured scenes (`fixel::scenes::checker`),
//! in flash and read in place: no copy, no RAM.
//!
//! | machine | storage | flash |
//! |---|---|---|
//! | m4 | [`Indexed8`]: one palette byte per texel | 64 KiB |
//! | m0 | [`Bits1`]: one bit per texel (this file) | 8 KiB |
//!
//! The micro:bit's 256 KiB flash cannot hold the 64 KiB indexed texture
//! next to the renderer (about 200 KB), so the M0 stores one bit per
//! texel. Both decode to exactly `checker::LIGHT` and `checker::DARK`, the
//! texels the host's `Rgba8888` texture holds, so every frame must be
//! byte-identical to the host's.
//!
//! `TexelFormat` addresses texel `k` as whole elements
//! `k * ELEMENTS..`, so a sub-byte format cannot be the texture's slice
//! itself: [`Bits1`] holds its packed bits and the texture's slice is one
//! zero-sized [`Texel`] marker per texel (zero bytes), which keeps
//! `Texture`'s size checks and addressing unchanged.

use core::fmt;
use fixel::color::Rgba8888;
#[cfg(any(feature = "texture-fast-paths", not(fw_m0)))]
use fixel::fragment::ShaderRun;
use fixel::fragment::{Fragment, FragmentShader};
use fixel::math::Fx;
use fixel::scenes::checker;
use fixel::shaders::TextureShader;
#[cfg(not(fw_m0))]
use fixel::texture::Indexed8;
use fixel::texture::{MipChain, Sampler, TexelFormat, Texture};

/// Texels in the texture.
const TEXELS: usize = (checker::SIZE * checker::SIZE) as usize;

/// The palette: index 0 light, 1 dark (`((x >> 4) ^ (y >> 4)) & 1`).
static PALETTE: [Rgba8888; 2] = [checker::LIGHT, checker::DARK];

/// Palette index of texel `k` (row-major).
const fn index(k: usize) -> u8 {
    let (x, y) = (k % checker::SIZE as usize, k / checker::SIZE as usize);
    (((x >> 4) ^ (y >> 4)) & 1) as u8
}

/// One palette byte per texel, computed at compile time.
#[cfg(not(fw_m0))]
static INDICES: [u8; TEXELS] = {
    let mut out = [0u8; TEXELS];
    let mut k = 0;
    while k < TEXELS {
        out[k] = index(k);
        k += 1;
    }
    out
};

/// One bit per texel, texel `k` is bit `k % 32` of word `k / 32`.
#[cfg(fw_m0)]
static BITS: [u32; TEXELS / 32] = {
    let mut out = [0u32; TEXELS / 32];
    let mut k = 0;
    while k < TEXELS {
        out[k / 32] |= (index(k) as u32) << (k % 32);
        k += 1;
    }
    out
};

/// A texel's place in a [`Bits1`] texture's slice (zero bytes).
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub struct Texel;

#[cfg(fw_m0)]
static MARKERS: [Texel; TEXELS] = [Texel; TEXELS];

/// Two-colour texels, one bit each in `bits` (texel `k`: bit `k % 32` of
/// word `k / 32`, 0 selects `palette[0]`); a texel past the bits decodes
/// as transparent black.
#[derive(Clone, Copy)]
pub struct Bits1 {
    /// The packed texels.
    pub bits: &'static [u32],
    /// The two colours.
    pub palette: &'static [Rgba8888; 2],
}

impl fmt::Debug for Bits1 {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(f, "Bits1({} texels, {:?})", self.bits.len() * 32, self.palette)
    }
}

impl PartialEq for Bits1 {
    /// The same storage (not a comparison of 8 KiB of bits).
    fn eq(&self, other: &Self) -> bool {
        core::ptr::eq(self.bits, other.bits) && core::ptr::eq(self.palette, other.palette)
    }
}

impl TexelFormat for Bits1 {
    type Element = Texel;
    const ELEMENTS: usize = 1;

    #[inline(always)]
    fn decode(&self, _: &[Texel], index: usize) -> Rgba8888 {
        match self.bits.get(index / 32) {
            Some(w) => self.palette[((w >> (index % 32)) & 1) as usize],
            None => Rgba8888::TRANSPARENT,
        }
    }
}

/// This machine's texel format.
#[cfg(fw_m0)]
pub type Format = Bits1;
/// This machine's texel format.
#[cfg(not(fw_m0))]
pub type Format = Indexed8<'static>;

/// The checker over its flash storage.
pub fn texture() -> Result<Texture<'static, Format>, fixel::Error> {
    #[cfg(fw_m0)]
    return Texture::with_format(&MARKERS, Bits1 { bits: &BITS, palette: &PALETTE }, checker::SIZE, checker::SIZE);
    #[cfg(not(fw_m0))]
    return Texture::with_format(&INDICES, Indexed8::new(&PALETTE), checker::SIZE, checker::SIZE);
}

/// [`checker::sphere_shader`] with the `Clone + PartialEq` a band renderer
/// needs to group listed triangles by draw (fixel's `TextureShader` is not
/// `PartialEq`: it holds a slice). Equal means the same texture storage,
/// sampler and varyings.
#[derive(Clone, Debug)]
pub struct SphereShader(pub TextureShader<'static, Format>);

impl SphereShader {
    /// The textured sphere's shader with `sampler`.
    pub fn new(sampler: Sampler) -> Result<Self, fixel::Error> {
        Ok(Self(checker::sphere_shader(MipChain::single(texture()?), sampler)))
    }
}

impl PartialEq for SphereShader {
    fn eq(&self, other: &Self) -> bool {
        let (a, b) = (&self.0, &other.0);
        let (ta, tb) = (a.texture.base(), b.texture.base());
        a.texture.len() == 1
            && b.texture.len() == 1
            && core::ptr::eq(ta.data(), tb.data())
            && ta.format() == tb.format()
            && (ta.width(), ta.height()) == (tb.width(), tb.height())
            && (a.sampler, a.combine, a.uv, a.lit, a.lod) == (b.sampler, b.combine, b.uv, b.lit, b.lod)
    }
}

impl FragmentShader<3> for SphereShader {
    type Color = Rgba8888;

    /// Out of line on the M0: the raster stage has a span loop per
    /// interpolation mode and depth-test path, and inlining the sampler into
    /// each would not fit the micro:bit's flash (see the module docs).
    #[cfg_attr(fw_m0, inline(never))]
    #[cfg_attr(not(fw_m0), inline(always))]
    fn shade(&self, f: &Fragment<'_, 3>) -> Option<Rgba8888> {
        self.0.shade(f)
    }

    #[inline(always)]
    fn prepare(&self, varyings: [Fx; 3]) -> [Fx; 3] {
        self.0.prepare(varyings)
    }

    /// The texture shader's own specialised span loops: on the M4 always
    /// (fixel runs its lit layouts so on ARMv7-M), on the M0 with fixel's
    /// `texture-fast-paths` feature. Without it the M0 runs this wrapper as
    /// it is (its `shade` kept out of line); forwarding there would run
    /// the inner shader, inlined into every span loop (34 KB more flash).
    #[cfg(any(feature = "texture-fast-paths", not(fw_m0)))]
    #[inline(always)]
    fn specialized<R: ShaderRun<3, Rgba8888>>(&self, run: R) -> R::Output {
        self.0.specialized(run)
    }
}
