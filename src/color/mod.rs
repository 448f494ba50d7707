//! Colour types and conversions.
//!
//! fixel stores pixels in embedded-graphics colour types ([`Rgb565`],
//! [`Rgb888`], [`Gray8`]) so a finished buffer can go to any display driver
//! unchanged, and adds [`Rgba8888`] for buffers with alpha. Conversions go
//! through [`FromColor`], which rounds every channel to nearest.

mod cie;
mod convert;
mod hsv;
mod merge;
mod rgb_fx;
mod rgba;
mod write_mask;

pub use cie::{Chromaticity, Cie, RGB_TO_CIE};
pub use convert::{unit_from_u8, unorm, unorm8, FromColor, FromUnitRgb};
pub use embedded_graphics_core::pixelcolor::{Gray8, GrayColor, Rgb565, Rgb888, RgbColor};
pub use hsv::Hsv;
pub use merge::{blend, div255, BlendMode, Merge};
pub use rgb_fx::RgbFx;
pub use rgba::Rgba8888;
pub use write_mask::ColorMask;
