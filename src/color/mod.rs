//! Colour types and conversions.
//!
//! fixel stores pixels in embedded-graphics colour types ([`Rgb565`],
//! [`Rgb888`], [`Gray8`]) so a finished buffer can go to any display driver
//! unchanged, and adds [`Rgba8888`] for buffers with alpha. Conversions go
//! through [`FromColor`], which rounds every channel to nearest.

mod convert;
mod merge;
mod rgba;

pub use convert::{unorm8, FromColor, FromUnitRgb};
pub use embedded_graphics_core::pixelcolor::{Gray8, GrayColor, Rgb565, Rgb888, RgbColor};
pub use merge::{BlendMode, Merge};
pub use rgba::Rgba8888;
