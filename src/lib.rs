#![no_std]
#![deny(missing_docs, missing_debug_implementations, unsafe_op_in_unsafe_fn, unsafe_code)]
#![doc = "fixel: integer and fixed-point 3D rendering (work in progress)."]

#[cfg(feature = "alloc")]
extern crate alloc;
#[cfg(any(test, feature = "std"))]
extern crate std;

pub mod clip;
pub mod color;
mod error;
pub mod fragment;
pub mod geometry;
pub mod math;
pub mod pipeline;
pub mod primitive;
pub mod raster;
pub mod scenes;
pub mod setup;
pub mod shaders;
pub mod target;
pub mod texture;
pub mod vertex;

pub use error::Error;

/// Largest width or height of a framebuffer, viewport or scissor (4096).
pub const MAX_TARGET_SIZE: u32 = 4096;

/// The names most programs need.
pub mod prelude {
    pub use crate::color::{FromColor, Gray8, Rgb565, Rgb888, RgbColor, Rgba8888};
    pub use crate::fragment::{Fragment, FragmentShader};
    pub use crate::geometry::MeshVertex;
    pub use crate::math::{fx, fx_int, DVec4, Fx, Fx64, Mat4, Vec2, Vec3, Vec4};
    pub use crate::pipeline::{DrawStats, Pipeline, VertexCache};
    pub use crate::primitive::{LineTopology, Topology};
    pub use crate::raster::{Interpolation, ProvokingVertex, RasterState};
    pub use crate::setup::{ClipSpace, CullMode, FrontFace, WindowVertex};
    pub use crate::shaders::{SolidColor, VertexColor};
    pub use crate::target::{ColorBuffer, Depth, DepthBuffer, DepthFunc, DepthState, Framebuffer, PixelRect};
    pub use crate::vertex::{ClipVertex, PassThrough, VertexShader};
    pub use crate::Error;
}
