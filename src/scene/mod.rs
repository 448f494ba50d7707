//! A small scene graph (lecture 4: "you can always build a declarative
//! pipeline on top of the imperative model"): a bounded tree of nodes in
//! caller memory, each with a local [`Transform`] composed with its
//! parent's, instancing one mesh of a table at many places and sizes
//! (lecture 1, "multiple instances"), a material per node, culling of whole
//! instances by bounding sphere against the view [`Frustum`], and a
//! [`DrawOrder`] for opaque and transparent objects.
//!
//! The graph only decides *what* to draw and *where*; drawing goes through
//! the same [`Pipeline`](crate::pipeline::Pipeline) as everything else
//! ([`SceneGraph::render`] uses [`LitObject`](crate::shaders::LitObject);
//! [`SceneGraph::visible`] hands back the sorted instances for drawing
//! with your own shaders).
//!
//! ```
//! use fixel::geometry::primitives::cube;
//! use fixel::lighting::{Light, Lights, Material, Specular};
//! use fixel::color::RgbFx;
//! use fixel::prelude::*;
//! use fixel::scene::*;
//!
//! let meshes = [SceneMesh::new(cube::mesh())?];
//! let mut storage = [Node::EMPTY; 8];
//! let mut graph = SceneGraph::new(&mut storage);
//! // One cube, three instances of different sizes in a row.
//! let row = graph.add(None, Transform::IDENTITY)?;
//! for (k, s) in [0.3f32, 0.5, 0.8].iter().enumerate() {
//!     let t = Transform::from_translation(Vec3::from_f32(k as f32 * 2.0 - 2.0, 0.0, 0.0)).with_uniform_scale(fx(*s));
//!     graph.add_mesh(Some(row), t, MeshId(0), Material::matte(RgbFx::from_f32(0.9, 0.5, 0.2)))?;
//! }
//! graph.update();
//!
//! let (w, h) = (64, 48);
//! let (mut color, mut depth) = ([Rgb565::BLACK; 64 * 48], [u16::MAX; 64 * 48]);
//! let mut fb = Framebuffer::new(ColorBuffer::new(&mut color, w, h)?, DepthBuffer::new(&mut depth, w, h)?)?;
//! let camera = Camera {
//!     view: Mat4::try_look_at_rh(Vec3::from_f32(0.0, 2.0, 6.0), Vec3::ZERO, Vec3::Y).unwrap(),
//!     projection: Mat4::try_perspective_rh_gl(Angle::from_degrees(fx_int(60)), aspect_ratio(w, h), fx(0.5), fx(50.0))?,
//! };
//! let lights = Lights::<1>::from_slice(Specular::BlinnPhong, &[Light::directional(Vec3::from_f32(-1.0, -1.0, -1.0), RgbFx::WHITE)])?;
//! let mut scratch = [DrawItem::EMPTY; 8];
//! let options = RenderOptions { order: DrawOrder::FrontToBack, ..RenderOptions::default() };
//! let stats = graph.render(&mut fb, &camera, &lights, &meshes, &options, &mut scratch)?;
//! assert_eq!((stats.drawn, stats.culled), (3, 0));
//! # Ok::<(), fixel::Error>(())
//! ```

mod frustum;
mod graph;
mod mesh;
mod render;
mod transform;

pub use frustum::Frustum;
pub use graph::{Node, NodeId, SceneGraph};
pub use mesh::{IndexList, MeshId, SceneIndex, SceneMesh};
pub use render::{Camera, DrawItem, DrawOrder, RenderOptions, SceneStats, Visible};
pub use transform::Transform;
