//! Special effects (lecture 15): billboards, particle systems, depth of
//! field, motion blur, lens flare and non-photorealistic rendering.
//!
//! Each effect is a step over fixel's own buffers — drawing into a
//! [`Framebuffer`](crate::target::Framebuffer) through the ordinary
//! pipeline, or reading finished [`ColorBuffer`](crate::target::ColorBuffer)s
//! and [`DepthBuffer`](crate::target::DepthBuffer)s and writing another —
//! so effects compose in any order, with memory the caller provides.

pub mod billboard;
pub mod depth_of_field;
pub mod lens_flare;
pub mod motion_blur;
pub mod npr;
pub mod particles;
pub mod sprites;
