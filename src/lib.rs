#![no_std]
#![deny(missing_docs, missing_debug_implementations, unsafe_op_in_unsafe_fn, unsafe_code)]
//! # fixel
//!
//! A 3D renderer in integer and fixed-point arithmetic only: `no_std`, no
//! heap, writing into framebuffers the caller owns — small and fast enough
//! for a microcontroller driving an SPI display, and exact enough that the
//! same scene gives the same bytes on a Cortex-M0, a Cortex-M4 and a desktop.
//!
//! ```
//! use fixel::prelude::*;
//!
//! // Caller-owned memory: a 64 x 48 colour buffer and a 16-bit depth buffer.
//! let (w, h) = (64, 48);
//! let mut color = [Rgb565::BLACK; 64 * 48];
//! let mut depth = [u16::MAX; 64 * 48];
//! let mut fb = Framebuffer::new(
//!     ColorBuffer::new(&mut color, w, h)?,
//!     DepthBuffer::new(&mut depth, w, h)?,
//! )?;
//!
//! // A vertex shader: model-view-projection, colour passed through.
//! struct Shader { mvp: Mat4 }
//! impl VertexShader<3> for Shader {
//!     type Input = (Vec3, [Fx; 3]);
//!     fn shade(&self, (p, rgb): &(Vec3, [Fx; 3])) -> ClipVertex<3> {
//!         ClipVertex::new(self.mvp.transform_point(*p), *rgb)
//!     }
//! }
//!
//! let proj = Mat4::try_perspective_rh_gl(Angle::from_degrees(fx_int(60)), aspect_ratio(w, h), fx(0.1), fx(100.0))?;
//! let view = Mat4::from_translation(Vec3::from_f32(0.0, 0.0, -3.0));
//! let triangle = [
//!     (Vec3::from_f32(-1.0, -1.0, 0.0), [fx(1.0), fx(0.0), fx(0.0)]),
//!     (Vec3::from_f32(1.0, -1.0, 0.0), [fx(0.0), fx(1.0), fx(0.0)]),
//!     (Vec3::from_f32(0.0, 1.0, 0.0), [fx(0.0), fx(0.0), fx(1.0)]),
//! ];
//! let pipeline = Pipeline::new(Shader { mvp: proj * view }, VertexColor::<Rgb565>::new())
//!     .with_state(RasterState::new().with_cull(CullMode::Back));
//! let stats = pipeline.draw(&mut fb, &triangle, Topology::TriangleList)?;
//! assert!(stats.fragments > 300);
//! let centre = color[24 * 64 + 32]; // all three vertex colours blend here
//! assert!(centre.r() > 0 && centre.g() > 0 && centre.b() > 0);
//! # Ok::<(), fixel::Error>(())
//! ```
//!
//! ## The pipeline, one module per stage
//!
//! [`vertex`] (user vertex shaders) → [`primitive`] (assembly) →
//! [`clip`] (homogeneous clipping) → [`setup`] (divide, viewport, culling,
//! edge functions) → [`raster`] (span traversal, interpolation) →
//! [`fragment`] (user fragment shaders) → [`target`] and [`color`] (depth
//! test, merging, caller-owned buffers). [`pipeline`] wires them together;
//! [`math`] holds the fixed-point maths they share; [`antialias`] renders
//! the same draws supersampled or multisampled, and filters finished
//! images. `ARCHITECTURE.md` in the repository explains the design and its
//! measured trade-offs.
//!
//! On top of the pipeline, the graphics-API layer of lectures 2, 4 and 5:
//! [`gl`] (matrix stacks, immediate mode), [`scene`] (a scene graph with
//! instancing and culling), [`anim`] (camera flights along splines,
//! animated transforms); stencil, polygon offset and double buffering are
//! in [`target`].
//!
//! ## Conventions
//!
//! - **Numbers**: [`math::Fx`] is 16.16 fixed point (`fixed::types::I16F16`),
//!   [`math::Fx64`] is 32.32 for matrices and clip-space positions; every
//!   format is listed with its range in [`math::fixed_point`].
//! - **Vectors and matrices**: column vectors, `M * v`, column-major storage;
//!   `T * S` applies `S` first. Angles are [`math::Angle`] (radians, 32.32).
//! - **Clip space**: OpenGL by default (`-w <= x, y, z <= w`), or zero-to-one
//!   depth ([`setup::ClipSpace`]). The `_rh` projections look down `-z`
//!   (OpenGL eye space), the `_lh` ones and the notes' canonical forms along
//!   `+z`.
//! - **Window**: origin top-left, y down, pixel `(i, j)` centred at
//!   `(i + 0.5, j + 0.5)`; positions snapped to 1/256 pixel; the top-left fill
//!   rule; depth in [0, 1] with 0 near.
//! - **Winding**: counter-clockwise in NDC is front facing by default
//!   ([`setup::FrontFace`]).
//! - **Errors, not panics**: wrong buffer sizes, bad indices and invalid
//!   projections are [`Error`]s; degenerate or out-of-range triangles are
//!   skipped, as documented on [`setup::TriangleSetup::new`].

#[cfg(feature = "alloc")]
extern crate alloc;
#[cfg(any(test, feature = "std"))]
extern crate std;

pub mod anim;
pub mod antialias;
pub mod band;
pub mod canvas;
pub mod clip;
pub mod color;
pub mod display;
pub mod effects;
mod error;
pub mod fog;
pub mod fragment;
pub mod geometry;
pub mod gl;
pub mod lighting;
pub mod math;
pub mod painter;
pub mod pipeline;
pub mod primitive;
pub mod radiosity;
pub mod raster;
pub mod raytrace;
pub mod scene;
pub mod scenes;
pub mod setup;
pub mod shaders;
pub mod target;
#[cfg(test)]
mod test_rng;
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
    pub use crate::math::{aspect_ratio, fx, fx_int, Angle, DVec3, DVec4, Fx, Fx64, Mat4, Vec2, Vec3, Vec4};
    pub use crate::pipeline::{DrawStats, Pipeline, VertexCache};
    pub use crate::primitive::{LineTopology, Topology};
    pub use crate::raster::{Interpolation, ProvokingVertex, RasterState};
    pub use crate::setup::{ClipSpace, CullMode, FrontFace, WindowVertex};
    pub use crate::shaders::{SolidColor, VertexColor};
    pub use crate::target::{ColorBuffer, Depth, DepthBuffer, DepthFunc, DepthState, Framebuffer, PixelRect};
    pub use crate::vertex::{ClipVertex, PassThrough, VertexShader};
    pub use crate::Error;
}
