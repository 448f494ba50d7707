//! Ready-made shaders for common cases.

mod color;

pub use color::{SolidColor, VertexColor};
