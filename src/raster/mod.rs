//! Rasterization (lecture 9): which pixels a primitive covers, and the values
//! interpolated there.
//!
//! The stages, one file each: [`span`] walks the exact edge functions of a
//! [`TriangleSetup`] row by row; `interpolate` steps depth and varyings;
//! `triangle` runs the early depth test, the fragment shader and the
//! writes; `fragment_ops` holds the full per-fragment operations (stencil
//! test, depth test, colour write mask): the span loop of draws that use a
//! stencil or a mask, and the fragment path of lines and points;
//! [`mod@line`] draws Bresenham lines and [`point`] square points; `msaa`
//! rasterizes into several samples per pixel, shading once per pixel.
//!
//! The functions here are the rasterizer's own entry points: they take
//! vertices already in window coordinates ([`WindowVertex`]: sub-pixel
//! positions, depth, `1/w`, varyings), so 2D vector drawing and tests of the
//! fill rule use exactly the setup, fill rule, depth test and fragment stage
//! the 3D pipeline uses.

mod fragment_ops;
pub(crate) mod interpolate;
pub mod line;
pub(crate) mod msaa;
pub mod point;
pub mod span;
mod state;
mod triangle;

pub use interpolate::Interpolation;
pub use line::LinePixels;
pub use point::{draw_point, PointPixels, MAX_POINT_SIZE};
pub use span::{Span, Spans};
pub use state::{ProvokingVertex, RasterState};

use crate::color::Merge;
use crate::fragment::FragmentShader;
use crate::setup::{TriangleSetup, WindowVertex};
use crate::target::{DepthFormat, Framebuffer, PixelRect};

/// The pixels a draw may write: the colour buffer's rectangle, narrowed by
/// the scissor.
pub(crate) fn clip_rect<C: Copy, D: DepthFormat>(fb: &Framebuffer<'_, C, D>, state: &RasterState) -> PixelRect {
    scissored(fb.color.rect(), state)
}

/// `r` narrowed by the scissor of `state`.
pub(crate) fn scissored(r: PixelRect, state: &RasterState) -> PixelRect {
    match &state.scissor {
        Some(s) => r.intersect(s),
        None => r,
    }
}

/// Draws one triangle given in window coordinates; returns the number of
/// fragments written.
///
/// Culling, the fill rule, depth test, interpolation and scissor follow
/// `state`. A degenerate, culled or out-of-range triangle draws nothing.
pub fn draw_triangle<const N: usize, C, D, FS>(
    fb: &mut Framebuffer<'_, C, D>,
    vertices: [WindowVertex<N>; 3],
    shader: &FS,
    state: &RasterState,
) -> u32
where
    C: Copy + Merge<FS::Color>,
    D: DepthFormat,
    FS: FragmentShader<N>,
{
    let clip = clip_rect(fb, state);
    let mut vertices = vertices.map(|v| prepared(shader, v));
    let flat = match state.provoking {
        ProvokingVertex::First => vertices[0].varyings,
        ProvokingVertex::Last => vertices[2].varyings,
    };
    state.polygon_offset.offset_triangle(&mut vertices);
    match TriangleSetup::new(vertices, flat, state.cull, state.front_face, &clip) {
        Some(t) => triangle::fill(&t, fb, shader, state),
        None => 0,
    }
}

/// `v` with its varyings mapped by the shader's
/// [`prepare`](FragmentShader::prepare), once per vertex before setup: what
/// the pipeline and the drawing functions here do to every vertex.
#[inline(always)]
pub fn prepared<const N: usize, FS: FragmentShader<N>>(shader: &FS, mut v: WindowVertex<N>) -> WindowVertex<N> {
    v.varyings = shader.prepare(v.varyings);
    v
}

/// Draws an already set-up triangle; returns the number of fragments written.
///
/// The setup's varyings are used as they are: a triangle set up by hand
/// (not by a [`Pipeline`](crate::pipeline::Pipeline)) should hold varyings
/// passed through the shader's [`prepare`](FragmentShader::prepare) (see
/// [`prepared`]), as [`draw_triangle`] does.
pub fn draw_setup<const N: usize, C, D, FS>(
    fb: &mut Framebuffer<'_, C, D>,
    t: &TriangleSetup<N>,
    shader: &FS,
    state: &RasterState,
) -> u32
where
    C: Copy + Merge<FS::Color>,
    D: DepthFormat,
    FS: FragmentShader<N>,
{
    triangle::fill(t, fb, shader, state)
}

/// Draws a line between two window vertices (both end pixels included);
/// returns the number of fragments written.
pub fn draw_line<const N: usize, C, D, FS>(
    fb: &mut Framebuffer<'_, C, D>,
    a: &WindowVertex<N>,
    b: &WindowVertex<N>,
    shader: &FS,
    state: &RasterState,
) -> u32
where
    C: Copy + Merge<FS::Color>,
    D: DepthFormat,
    FS: FragmentShader<N>,
{
    let clip = clip_rect(fb, state);
    let (a, b) = state.polygon_offset.offset_line(prepared(shader, *a), prepared(shader, *b));
    line::draw(fb, &a, &b, true, &clip, shader, state)
}
