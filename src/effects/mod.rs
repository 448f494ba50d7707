//! Special effects (lecture 15): billboards, particle systems, depth of
//! field, motion blur, lens flare and non-photorealistic rendering.
//!
//! Each effect is a step over fixel's own buffers — drawing into a
//! [`Framebuffer`](crate::target::Framebuffer) through the ordinary
//! pipeline (billboards, particles, lens flares, feature lines, the
//! velocity pass), or reading finished [`ColorBuffer`](crate::target::ColorBuffer)s
//! and [`DepthBuffer`](crate::target::DepthBuffer)s and writing another
//! (depth of field, motion blur, image-space edges) — so effects compose
//! in any order, with memory the caller provides.
//!
//! | module | what | memory for a 320 x 240 frame (beyond the frame itself) |
//! |---|---|---|
//! | [`billboard`] | view-facing and axis-aligned quads | none |
//! | [`particles`] | pool, emitter, forces, Euler / RK4, points, streaks, sprites | 40 B per particle (inline pool); sorting in place |
//! | [`sprites`] | disc, ring, hexagon, star textures | 4 KiB per 32 x 32 [`Rgba8888`](crate::color::Rgba8888) sprite |
//! | [`depth_of_field`] | thin-lens CoC, CoC-driven gather | an output colour buffer (150 KiB Rgb565, 225 KiB Rgb888) + 2.4 KiB of tiles |
//! | [`motion_blur`] | accumulation buffer; velocity buffer and blur | accumulator 450 KiB; velocity buffer 300 KiB + output buffer + 4.7 KiB of tiles |
//! | [`lens_flare`] | depth-tested, faded flare elements | the sprites only |
//! | [`npr`] | silhouettes, creases, Sobel / Laplace edges, toon | none for image edges and toon; 32 B per triangle scratch and 60 B per triangle of edge table for feature lines (frame size independent) |
//!
//! Time per frame on the host (release, one core of the shared 2-core
//! machine, medians; `cargo run --release --example effects_bench`):
//! depth of field 20–29 ms with radius up to 8 px, 16–23 ms up to 4 px
//! (most of the frame blurred), continuous motion blur 2.8–3.4 ms plus 0.08 ms for the velocity pass,
//! accumulating and resolving 8 sub-frames 1.2–5 ms (plus rendering them),
//! Sobel or Laplace edges 1.3–1.4 ms, 1000 particle sprites 1.3 ms (points
//! 0.06 ms), a step of 1000 particles 0.02 ms (Euler) or 0.06 ms (RK4), a
//! 4-element lens flare 0.5 ms.
//!
//! Everything per particle and per pixel is integer or fixed point; random
//! numbers come from a seeded generator, so the results are the same bytes
//! on every target.

pub mod billboard;
pub mod depth_of_field;
pub mod lens_flare;
pub mod motion_blur;
pub mod npr;
pub mod particles;
pub mod sprites;
mod tile_max;
