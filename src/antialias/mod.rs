//! Anti-aliasing (lecture 9, "alias effects"): supersampling, multisampling,
//! convolution filtering and anti-aliased lines.
//!
//! Jagged boundaries come from undersampling: one coverage sample per pixel
//! cannot show a boundary crossing the pixel. The remedies, from the most
//! to the least expensive:
//!
//! - **Supersampling** ([`AntiAliasing::Supersample`]): compute the picture
//!   at `k` times the resolution and average the samples of each pixel
//!   ([`ResolveFilter`]). Sample `(a, b)` of every pixel is one plane, drawn
//!   by the ordinary rasterizer on the triangle shifted by the sample's
//!   offset — exactly the coverage of the `k`-times image of the same
//!   snapped triangles.
//! - **Multisampling** ([`AntiAliasing::Multisample`]): coverage and depth
//!   at 4 or 8 positions per pixel ([`MultisamplePattern`]), the fragment
//!   shader run once per pixel and triangle; edges as smooth as
//!   supersampling with the same number of samples, interior pixels at the
//!   cost of one shader call (see `raster::msaa` in the source for the
//!   exactness argument).
//! - **Convolution filtering** ([`Kernel`], [`AntiAliasing::PostFilter`]):
//!   the lecture's "much faster" way, a weighted local average over the
//!   finished image — cheap, but it blurs everything, not just edges.
//! - **Anti-aliased lines** ([`mod@line`]): supersampling "does not work for line
//!   drawings" (a one-pixel line drawn at `k` times the resolution resolves
//!   to a faint thin line), so lines get their own coverage, Xiaolin Wu's
//!   for thin lines and a distance-based one for wide lines, written as
//!   alpha through the blending machinery.
//!
//! The mode is one setting on the render target — [`AaFramebuffer`] for a
//! frame in memory, [`AaBandRenderer`] band by band — and the same
//! pipelines and [`DrawSink`](crate::band::DrawSink) scenes render with any
//! mode. Everything is integer arithmetic: coverage by exact edge
//! functions, resolves and filters as exact integer sums divided once with
//! correct rounding.
//!
//! # Memory
//! For a 320 x 240 Rgb565 frame with a `u16` depth buffer (4 bytes per
//! sample), from [`AntiAliasing::sample_bytes`]; the output image (150 KiB,
//! or 10 KiB for a 16-row band) comes on top:
//!
//! | mode | samples | whole frame | band of 16 rows |
//! |---|---|---|---|
//! | none | 1 | 300 KiB | 20 KiB |
//! | post-filter 3 x 3 | 1 | 300 KiB | 22.5 KiB |
//! | SSAA 2 x 2, box | 4 | 1200 KiB | 80 KiB |
//! | SSAA 2 x 2, weighted or tent | 4 | 1200 KiB | 90 KiB |
//! | SSAA 4 x 4, box | 16 | 4800 KiB | 320 KiB |
//! | SSAA 4 x 4, weighted or tent | 16 | 4800 KiB | 360 KiB |
//! | MSAA 4x | 4 | 1200 KiB | 80 KiB |
//! | MSAA 8x | 8 | 2400 KiB | 160 KiB |
//!
//! A band also needs its display list (see [`crate::band`]) unless the
//! scene is redrawn per band. On a device, MSAA 4x in bands of 4 rows
//! needs 20 KiB of samples for a 320-pixel-wide display.

mod bands;
mod channels;
mod convolve;
mod divisor;
mod kernel;
pub mod line;
mod mode;
mod pattern;
mod resolve;
mod target;

pub use bands::{AaBandRenderer, AaFrameDraws};
pub use channels::PixelChannels;
pub use kernel::{Kernel, MAX_KERNEL_SIDE};
pub use mode::AntiAliasing;
pub use pattern::{MultisamplePattern, SupersampleGrid};
pub use resolve::{ResolveFilter, Supersample};
pub use target::AaFramebuffer;
