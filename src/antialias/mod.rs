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
//! correct rounding. Samples are averaged as stored (display-encoded
//! values, as fixel shades), at each format's own channel depth
//! ([`PixelChannels`]).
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
//!
//! # Cost (measured)
//! The gouraud-mesh benchmark scene (557 lit triangles of about 46 pixels:
//! edges everywhere) and the fill scene (two screen-sized triangles: almost
//! only interior pixels), Rgb565 with `u16` depth, time for clearing,
//! drawing and resolving relative to drawing into a plain
//! [`Framebuffer`](crate::target::Framebuffer). Host: x86-64, 320 x 240,
//! median of 15 runs of 20 frames (`cargo run --release --example
//! aa_cost`; the plain frame takes 0.43 ms and 0.25 ms). Cortex-M4: exact
//! instruction counts under QEMU (mps2-an386), 160 x 120 in bands of 8 rows
//! from a display list against the plain whole frame, measured before the
//! single-sample span loop's last speed-ups (so against a slower plain
//! frame: 8.8 M and 6.4 M instructions then); they include the banding's
//! own cost, the "none" row.
//!
//! | mode | host, mesh | host, fill | M4, mesh | M4, fill | shader calls (mesh, 320 x 240) |
//! |---|---|---|---|---|---|
//! | none (this target) | 0.99 | 1.00 | 1.18 (banded) | 1.03 | 25,709 |
//! | post-filter 3 x 3 | 2.5 | 3.7 | 1.73 | 1.78 | 25,709 |
//! | SSAA 2 x 2, box | 4.3 | 5.4 | 3.51 | 4.39 | 102,914 |
//! | SSAA 2 x 2, weighted or tent | 8.1 | 12 | | | 102,914 |
//! | SSAA 4 x 4, box | 15 | 20 | | | 411,628 |
//! | SSAA 4 x 4, tent | 29 | 45 | | | 411,628 |
//! | MSAA 4x | 4.9 | 6.6 | 2.74 | 2.30 | 32,072 |
//! | MSAA 8x | 7.6 | 11 | | | 34,440 |
//!
//! The single-sample span loop has specialised fast paths that the
//! multisample loop (one generic loop per interpolation mode, with four or
//! eight depth tests and colour writes per pixel) does not, so MSAA's
//! ratios grew as the plain frame got faster (they were 3.5 and 1.9 when
//! both loops were generic).
//!
//! Multisampling shades once per pixel and triangle: interior pixels cost
//! one shader call as without anti-aliasing (fill: 77,120 calls against
//! 76,800; the rest of its cost is four depth tests and colour writes per
//! pixel, and the resolve), while a pixel on an edge two triangles share is
//! shaded by both (mesh: 25% more calls). Supersampling shades every
//! sample. The weighted and tent resolves read 2k x 2k or (k+2) x (k+2)
//! samples per pixel and cost more than the box, which averages each
//! pixel's own samples.
//!
//! Edge quality, measured against the exact area each pixel's edge covers
//! (test `aa_golden::edge_error_against_exact_coverage`; mean error in
//! 8-bit levels over the pixels edges cross):
//!
//! | mode | 60 edge angles | within 10 degrees of an axis |
//! |---|---|---|
//! | none | 26.0 | 29.3 |
//! | post-filter 3 x 3 | 16.8 | 15.6 |
//! | SSAA 2 x 2, box | 8.8 | 11.9 |
//! | MSAA 4x | 9.5 | 7.7 |
//! | MSAA 8x | 5.9 | 4.3 |
//! | SSAA 4 x 4, box | 3.0 | 4.7 |
//!
//! 4x multisampling is as good as 2 x 2 supersampling (the same number of
//! samples) over all angles and clearly better near the axes, where jaggies
//! show most; the post-filter only blurs the steps.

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
