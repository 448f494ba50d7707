//! Triangle setup (lectures 4 and 9): the perspective divide and viewport
//! mapping to snapped window coordinates, back-face culling, and the exact
//! integer edge functions with the top-left fill rule that the rasterizer
//! walks.

mod cull;
mod edge;
pub(crate) mod triangle;
mod viewport;
mod window_vertex;

pub use cull::{CullMode, FrontFace};
pub use edge::EdgeFunction;
pub use triangle::{Barycentrics, SampleExtent, TriangleSetup};
pub use viewport::{ClipSpace, Viewport};
pub use window_vertex::WindowVertex;
