//! Anti-aliased lines: coverage per pixel, written as alpha through the
//! blending machinery.
//!
//! The lecture notes that supersampling "does not work for line drawings":
//! a line one pixel wide drawn at `k` times the resolution is `1/k` pixel
//! wide after the resolve, a faint thread that still steps. A line needs
//! its own coverage instead — how much of each pixel it covers — and that
//! coverage becomes the alpha of the line's colour, blended
//! ([`BlendMode::Over`](crate::color::BlendMode::Over)) over what is there:
//!
//! - [`WuLine`]: Xiaolin Wu's thin line, two pixels per column split by the
//!   line's exact height (the smooth wireframe line);
//! - [`WideLine`]: any width, coverage from the distance to the line.
//!
//! [`LineStyle`] chooses, with [`LineStyle::Aliased`] (Bresenham) for
//! comparison; [`draw_line`] draws one into a colour buffer, and
//! [`draw_lines`] / [`draw_lines_indexed`] draw a pipeline's line stream
//! (depth-tested and shaded like
//! [`Pipeline::draw_lines`](crate::pipeline::Pipeline::draw_lines)) with any style.

mod draw;
mod wide;
mod wu;

pub use draw::{draw_line, draw_lines, draw_lines_indexed, StyledLine};
pub use wide::{WideLine, MAX_LINE_WIDTH};
pub use wu::WuLine;

use crate::math::Fx;

/// One pixel of a line and how much of it the line covers, 0 to 255.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub struct LinePixel {
    /// Column.
    pub x: i32,
    /// Row.
    pub y: i32,
    /// Coverage, 255 for a fully covered pixel.
    pub coverage: u8,
}

/// How lines are drawn.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Hash)]
pub enum LineStyle {
    /// Bresenham's line: one fully covered pixel per step (jagged).
    Aliased,
    /// Xiaolin Wu's anti-aliased thin line ([`WuLine`]).
    #[default]
    Smooth,
    /// An anti-aliased line of the given width in pixels ([`WideLine`]).
    Wide(Fx),
}
