//! Ready-made shaders for common cases: constant and interpolated colours,
//! and the lit shading levels of lecture 6 ([`flat`], [`gouraud`],
//! [`phong`]) built on [`LitObject`].

mod bump;
mod color;
mod environment;
pub mod flat;
pub mod gouraud;
mod lit;
pub mod phong;
mod procedural;
mod texture;

pub use bump::{BumpShader, TangentSpaceMesh};
pub use color::{SolidColor, VertexColor, VertexRgba};
pub use environment::{EnvironmentShader, EyeSpaceMesh};
pub use gouraud::GouraudVertex;
pub use lit::{LitObject, Shading};
pub use phong::{PhongFragment, PhongVertex};
pub use procedural::{ProceduralShader, SolidMesh};
pub use texture::{LitColor, TextureShader, TexturedMesh};
