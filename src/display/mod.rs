//! The display stage (lecture 4): what happens to finished pixels before
//! scan-out. [`GammaTable`] encodes linear shading for the display's
//! response (sRGB or a plain power); [`dither`] reduces 8-bit channels to a
//! 16-bit panel's 5/6/5 bits without banding; [`DisplayEncoder`] does both
//! on a buffer, a band or inside the fragment stage ([`Dithered`]).
//!
//! # Example
//! ```
//! use fixel::color::{Rgb565, Rgb888};
//! use fixel::display::{DisplayEncoder, GammaTable};
//! use fixel::target::ColorBuffer;
//!
//! // A band of 4 rows at y = 8 of the frame, shaded into 8 bits...
//! let mut shaded = [Rgb888::new(100, 100, 100); 16 * 4];
//! let mut panel = [Rgb565::new(0, 0, 0); 16 * 4];
//! let src = ColorBuffer::new(&mut shaded, 16, 4).unwrap().with_origin(0, 8).unwrap();
//! let mut dst = ColorBuffer::new(&mut panel, 16, 4).unwrap().with_origin(0, 8).unwrap();
//! // ...then gamma-encoded and dithered for the panel.
//! DisplayEncoder::DITHERED.with_gamma(&GammaTable::SRGB).encode_surface(&src, &mut dst);
//! // sRGB(100/255) = 170/255 = 20.67/31 red levels: 20 or 21 only.
//! assert!(panel.iter().all(|p| p.r() == 20 || p.r() == 21));
//! # use fixel::color::RgbColor;
//! ```

pub mod dither;
mod encoder;
mod gamma;

pub use encoder::{DisplayEncoder, Dithered};
pub use gamma::GammaTable;
