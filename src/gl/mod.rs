//! The OpenGL-style layer of lecture 5, for programmers coming from
//! OpenGL ES 1.x or TinyGL: [`MatrixStack`]s per [`MatrixMode`]
//! (`glPushMatrix` / `glPopMatrix`) and [`Immediate`] mode (`glBegin` /
//! `glVertex` / `glEnd`), both on top of the one
//! [`Pipeline`](crate::pipeline::Pipeline).
//!
//! | OpenGL | fixel |
//! |---|---|
//! | `glMatrixMode`, `glPushMatrix`, `glPopMatrix`, `glLoadMatrix`, `glMultMatrix`, `glTranslate`, `glRotate`, `glScale` | [`Matrices`], [`MatrixStack`] |
//! | `glBegin` / `glColor` / `glNormal` / `glTexCoord` / `glVertex` / `glEnd`, `glPointSize` | [`Immediate`] |
//! | `GL_POINTS` ... `GL_POLYGON` | [`Primitive`]; for vertex arrays [`Topology`](crate::primitive::Topology), [`LineTopology`](crate::primitive::LineTopology), [`Pipeline::draw_points`](crate::pipeline::Pipeline::draw_points) |
//! | `glStencilFunc`, `glStencilOp`, `glStencilMask` | [`StencilTest`](crate::target::StencilTest) in [`RasterState::stencil`](crate::raster::RasterState::stencil) |
//! | `glColorMask`, `glDepthMask`, `glPolygonOffset`, `glScissor` | [`RasterState`](crate::raster::RasterState) |
//! | double-buffered swap | [`DoubleBuffer`](crate::target::DoubleBuffer) |

mod immediate;
mod matrix_stack;

pub use immediate::{Immediate, ImmediateLighting, ImmediateVertex, Primitive, IMMEDIATE_VARYINGS};
pub use matrix_stack::{Matrices, MatrixMode, MatrixStack};
