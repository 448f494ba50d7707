//! Ready-made shaders for common cases.

mod bump;
mod color;
mod environment;
mod procedural;
mod texture;

pub use bump::{BumpShader, Phong, TangentSpaceMesh};
pub use color::{SolidColor, VertexColor};
pub use environment::{EnvironmentShader, EyeSpaceMesh};
pub use procedural::{ProceduralShader, SolidMesh};
pub use texture::{LitColor, TextureShader, TexturedMesh};
