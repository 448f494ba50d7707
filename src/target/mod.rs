//! The output stage: colour and depth buffers in caller memory, the depth
//! test, and the rectangles (viewport, scissor) that bound what is written.

mod depth_buffer;
mod depth_test;
mod framebuffer;
mod rect;
mod sample_buffers;
mod surface;

pub use depth_buffer::{Depth, DepthFormat};
pub use depth_test::{DepthFunc, DepthState};
pub use framebuffer::Framebuffer;
pub use rect::PixelRect;
pub use sample_buffers::{SampleBuffers, MAX_SAMPLES};
pub use surface::{ColorBuffer, DepthBuffer, Surface};
#[cfg(feature = "embedded-graphics")]
mod draw_target;
#[cfg(feature = "embedded-graphics")]
mod present;
