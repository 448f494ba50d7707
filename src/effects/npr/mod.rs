//! Non-photorealistic rendering (lecture 15): "emphasizes object edges and
//! silhouettes", "either from z-buffer or in object space", with a toon
//! shading to go with the lines.
//!
//! - [`feature_lines`]: object space — silhouettes (`n . v` changes sign
//!   between adjacent faces, every frame), creases (dihedral angle above a
//!   threshold, once), boundaries; drawn as depth-tested lines.
//! - [`image_edges`]: from the depth (or a normal) buffer — Sobel for
//!   silhouettes, Laplace for creases — inked into the colour buffer.
//! - [`toon`]: the diffuse term quantised into bands, through the
//!   lighting's [`DiffuseRamp`](crate::lighting::DiffuseRamp) hook.

pub mod feature_lines;
pub mod image_edges;
pub mod toon;

pub use feature_lines::{draw_feature_lines, EdgeTable, FeatureKinds, HalfEdge, MeshEdge, NO_FACE};
pub use image_edges::{depth_value, edge_strength, ink_edges, laplace, normal_value, sobel, EdgeOperator, NormalColor};
pub use toon::toon_ramp;
