//! Ready-made shaders for common cases: constant and interpolated colours,
//! and the lit shading levels of lecture 6 ([`flat`], [`gouraud`],
//! [`phong`]) built on [`LitObject`].

mod color;
pub mod flat;
pub mod gouraud;
mod lit;
pub mod phong;

pub use color::{SolidColor, VertexColor, VertexRgba};
pub use gouraud::GouraudVertex;
pub use lit::{LitObject, Shading};
pub use phong::{PhongFragment, PhongVertex};
