//! Ready-made shaders for common cases.

mod color;
mod texture;

pub use color::{SolidColor, VertexColor};
pub use texture::{LitColor, TextureShader, TexturedMesh};
