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
//! Over a multisampled or supersampled frame, draw lines into the resolved
//! image (for bands, in the band callback, with the pipeline's viewport set
//! to the whole frame): their coverage already is their anti-aliasing.
//!
//! ```
//! use fixel::antialias::line::{draw_line, LineStyle};
//! use fixel::color::{Gray8, GrayColor, Rgba8888};
//! use fixel::target::ColorBuffer;
//!
//! let mut px = [Gray8::new(0); 8 * 4];
//! let mut buf = ColorBuffer::new(&mut px, 8, 4)?;
//! // From the centre of pixel (0, 1) to that of (7, 1), then a quarter of a
//! // pixel lower: rows 1 and 2 share the coverage 3 : 1.
//! let (c, q) = (128, 64);
//! draw_line(&mut buf, (c, 256 + c + q), (7 * 256 + c, 256 + c + q), LineStyle::Smooth, Rgba8888::WHITE);
//! assert_eq!((px[8 + 3].luma(), px[16 + 3].luma()), (191, 64));
//! assert_eq!((px[3].luma(), px[24 + 3].luma()), (0, 0));
//! # Ok::<(), fixel::Error>(())
//! ```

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
