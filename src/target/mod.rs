//! The output stage: colour, depth and stencil buffers in caller memory,
//! the depth and stencil tests, the polygon offset that biases depth, the
//! rectangles (viewport, scissor) that bound what is written, and double
//! buffering for the display stage.

mod depth_buffer;
mod depth_test;
mod double_buffer;
mod framebuffer;
mod polygon_offset;
mod rect;
mod sample_buffers;
pub mod stencil;
mod surface;
mod word_fill;

pub use depth_buffer::{Depth, DepthFormat};
pub use depth_test::{DepthFunc, DepthState};
pub use double_buffer::{DoubleBuffer, FrontBuffer};
pub use framebuffer::Framebuffer;
pub use polygon_offset::PolygonOffset;
pub use rect::PixelRect;
pub use sample_buffers::{SampleBuffers, MAX_SAMPLES};
pub use stencil::{StencilBuffer, StencilFace, StencilFunc, StencilOp, StencilTest};
pub(crate) use surface::element_count;
pub use surface::{ColorBuffer, DepthBuffer, Surface};
#[cfg(feature = "embedded-graphics")]
mod draw_target;
#[cfg(feature = "embedded-graphics")]
mod present;
