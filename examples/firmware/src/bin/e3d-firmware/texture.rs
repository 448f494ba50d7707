//! The checker texture for embedded-3dgfx, in flash. Its `Texture` borrows
//! `&'static` texels, so they are statics built at compile time from the
//! host benchmark's texture (`build.rs`: `checker8.bin`, `checker4.bin`).
//!
//! | machine | format | flash |
//! |---|---|---|
//! | m4 | `Rgb565`, the host run's format | 128 KiB |
//! | m0 | `Palettized4`: a nibble per texel, 2-colour palette | 32 KiB |
//!
//! Both are the full 256 x 256 texture and decode to the same texels; the
//! M0's format only costs the crate's nibble extraction per texel (the
//! 128 KiB Rgb565 texture does not fit the micro:bit next to the renderer).

use super::scene::{rgb565_8, TEX_PALETTE, TEX_SIZE};
use embedded_3dgfx::pipeline::rasterize::texture::Texture;
use embedded_graphics_core::pixelcolor::Rgb565;

/// Texels in the texture.
const TEXELS: usize = (TEX_SIZE * TEX_SIZE) as usize;

/// The palette: index 0 light, 1 dark.
const COLORS: [Rgb565; 2] = [rgb565_8(TEX_PALETTE[0]), rgb565_8(TEX_PALETTE[1])];
/// [`COLORS`] where the palettized texture can borrow it.
#[cfg(fw_m0)]
static PALETTE: [Rgb565; 2] = COLORS;

/// Row-major palette indices, one byte per texel.
#[cfg(not(fw_m0))]
const INDICES: &[u8; TEXELS] = include_bytes!(concat!(env!("OUT_DIR"), "/checker8.bin"));

/// The texels, decoded at compile time.
#[cfg(not(fw_m0))]
static TEXTURE: [Rgb565; TEXELS] = {
    let mut out = [COLORS[0]; TEXELS];
    let mut k = 0;
    while k < TEXELS {
        out[k] = COLORS[INDICES[k] as usize];
        k += 1;
    }
    out
};

/// Row-major palette indices, two texels per byte, even texel high.
#[cfg(fw_m0)]
static NIBBLES: [u8; TEXELS / 2] = *include_bytes!(concat!(env!("OUT_DIR"), "/checker4.bin"));

/// The checker over its flash storage.
pub fn texture() -> Texture {
    #[cfg(not(fw_m0))]
    return Texture::new(&TEXTURE, TEX_SIZE, TEX_SIZE);
    #[cfg(fw_m0)]
    return Texture::new_palettized4(&NIBBLES, &PALETTE, TEX_SIZE, TEX_SIZE);
}
