//! Drawing a [`SceneGraph`]: frustum culling by bounding sphere, the draw
//! order, and lit drawing of every visible instance through
//! [`LitObject`].

use super::frustum::world_sphere;
use super::{Frustum, IndexList, NodeId, SceneGraph, SceneMesh};
use crate::color::{BlendMode, Merge, Rgba8888};
use crate::lighting::Lights;
use crate::math::wide::DVec4;
use crate::math::{Fx, Fx64, Mat4};
use crate::pipeline::DrawStats;
use crate::raster::RasterState;
use crate::shaders::{LitObject, Shading};
use crate::target::{DepthFormat, DepthState, Framebuffer, PixelRect};
use crate::Error;

/// Where the scene is seen from: world to eye (`view`) and eye to clip
/// space (`projection`), in either of fixel's conventions (see
/// [`camera`](crate::math::camera)), with OpenGL clip space.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub struct Camera {
    /// World to eye space.
    pub view: Mat4,
    /// Eye to clip space.
    pub projection: Mat4,
}

impl Camera {
    /// `projection * view`.
    #[must_use]
    pub fn clip_from_world(&self) -> Mat4 {
        self.projection * self.view
    }
}

/// The order visible instances are drawn in.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Hash)]
pub enum DrawOrder {
    /// Node order (parents before children).
    #[default]
    Submission,
    /// Nearest first: with a depth test, hidden pixels of later objects
    /// fail the early depth test before they are shaded (on 64-bit targets
    /// shaders without varyings are shaded first: see
    /// [`FragmentShader::shade`](crate::fragment::FragmentShader::shade)).
    FrontToBack,
    /// Farthest first (the painter's order: what blending needs).
    BackToFront,
    /// Opaque instances (material alpha 1) front to back, then transparent
    /// ones back to front, drawn with [`BlendMode::Over`] and without depth
    /// writes — the usual recipe for mixing the two.
    OpaqueThenTransparent,
}

/// One instance to draw: its node, the clip-space depth of its bounding
/// sphere's centre (the sort key: larger is farther, in both
/// conventions) and whether it is transparent.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub struct DrawItem {
    /// The node.
    pub node: NodeId,
    /// Clip `z` of the sphere's centre in units of `2^-32` (saturated).
    pub depth: i64,
    /// Material alpha below 1.
    pub transparent: bool,
}

impl DrawItem {
    /// An unused entry, for initialising the caller's scratch:
    /// `[DrawItem::EMPTY; 64]`.
    pub const EMPTY: Self = Self { node: NodeId(0), depth: 0, transparent: false };
}

/// The instances that survived culling, in draw order.
#[derive(Debug)]
pub struct Visible<'s> {
    /// In the order to draw them.
    pub items: &'s [DrawItem],
    /// Instances dropped by the frustum test.
    pub culled: u32,
}

/// How [`SceneGraph::render`] draws.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Hash)]
pub struct RenderOptions {
    /// Flat, Gouraud or Phong (lecture 6).
    pub shading: Shading,
    /// Culling, depth, stencil... for every instance (transparent ones get
    /// blending and read-only depth on top under
    /// [`DrawOrder::OpaqueThenTransparent`]).
    pub state: RasterState,
    /// The draw order.
    pub order: DrawOrder,
    /// The viewport (`None`: the colour buffer's rectangle).
    pub viewport: Option<PixelRect>,
}

/// What a [`SceneGraph::render`] did.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub struct SceneStats {
    /// Instances drawn.
    pub drawn: u32,
    /// Instances culled by their bounding spheres.
    pub culled: u32,
    /// The draws' counters, summed.
    pub draws: DrawStats,
}

impl SceneGraph<'_> {
    /// The shown mesh nodes whose bounding spheres (placed by their world
    /// matrices, as of the last [`update`](Self::update)) meet the view
    /// volume of `camera`, sorted by `order` into `scratch` (ties keep node
    /// order, so the result is deterministic).
    ///
    /// Errors: [`Error::IndexOutOfBounds`] for a node naming a mesh past
    /// the table, [`Error::ScratchTooSmall`] (with the number needed) when
    /// more instances are visible than `scratch` holds.
    pub fn visible<'s>(
        &self,
        camera: &Camera,
        meshes: &[SceneMesh<'_>],
        order: DrawOrder,
        scratch: &'s mut [DrawItem],
    ) -> Result<Visible<'s>, Error> {
        let clip = camera.clip_from_world();
        let frustum = Frustum::from_matrix(&clip);
        let (mut count, mut culled) = (0usize, 0u32);
        for (k, n) in self.nodes().iter().enumerate() {
            let Some(id) = n.mesh else { continue };
            if !n.is_shown() {
                continue;
            }
            let mesh =
                meshes.get(id.0 as usize).ok_or(Error::IndexOutOfBounds { index: id.0 as usize, len: meshes.len() })?;
            let (c, r) = world_sphere(&n.world(), &mesh.bounds);
            if frustum.culls(c, r) {
                culled += 1;
                continue;
            }
            let depth = clip.mul_dvec4(DVec4::new(c.x, c.y, c.z, Fx64::ONE)).z.to_bits();
            if let Some(slot) = scratch.get_mut(count) {
                *slot = DrawItem { node: NodeId(k as u16), depth, transparent: n.material.alpha < Fx::ONE };
            }
            count += 1;
        }
        if count > scratch.len() {
            return Err(Error::ScratchTooSmall { needed: count, available: scratch.len() });
        }
        let items = &mut scratch[..count];
        match order {
            DrawOrder::Submission => {}
            DrawOrder::FrontToBack => items.sort_unstable_by_key(|i| (i.depth, i.node)),
            DrawOrder::BackToFront => items.sort_unstable_by_key(|i| (core::cmp::Reverse(i.depth), i.node)),
            DrawOrder::OpaqueThenTransparent => items.sort_unstable_by_key(|i| {
                (i.transparent, if i.transparent { i.depth.saturating_neg() } else { i.depth }, i.node)
            }),
        }
        Ok(Visible { items, culled })
    }

    /// Draws every visible instance ([`visible`](Self::visible)) lit by
    /// `lights` (world space) with its node's material, as
    /// [`LitObject::draw`] does. An instance whose world matrix has no
    /// normals (scaled to zero: shrunk away) draws nothing.
    ///
    /// Errors: those of [`visible`](Self::visible), [`Error::SingularMatrix`]
    /// for a view matrix without an inverse, and those of the draws.
    #[allow(clippy::too_many_arguments)]
    pub fn render<C, D, const L: usize>(
        &self,
        fb: &mut Framebuffer<'_, C, D>,
        camera: &Camera,
        lights: &Lights<L>,
        meshes: &[SceneMesh<'_>],
        options: &RenderOptions,
        scratch: &mut [DrawItem],
    ) -> Result<SceneStats, Error>
    where
        C: Copy + Merge<Rgba8888>,
        D: DepthFormat,
    {
        if camera.view.try_inverse().is_none() {
            return Err(Error::SingularMatrix);
        }
        let visible = self.visible(camera, meshes, options.order, scratch)?;
        let mut stats = SceneStats { culled: visible.culled, ..SceneStats::default() };
        let transparent_state =
            options.state.with_blend(BlendMode::Over).with_depth(DepthState::new(options.state.depth.func, false));
        for item in visible.items {
            let Some(node) = self.node(item.node) else { continue };
            let Some(mesh) = node.mesh.and_then(|m| meshes.get(m.0 as usize)) else { continue };
            let object = match LitObject::try_new(node.world(), camera.view, camera.projection, lights, node.material) {
                Ok(o) => o,
                Err(Error::SingularMatrix) => continue,
                Err(e) => return Err(e),
            };
            let state = if item.transparent && options.order == DrawOrder::OpaqueThenTransparent {
                transparent_state
            } else {
                options.state
            };
            let (s, v, vp) = (options.shading, mesh.vertices, options.viewport);
            let d = match mesh.indices {
                IndexList::U8(i) => object.draw(fb, s, (v, i), state, vp)?,
                IndexList::U16(i) => object.draw(fb, s, (v, i), state, vp)?,
                IndexList::U32(i) => object.draw(fb, s, (v, i), state, vp)?,
            };
            stats.draws.accumulate(&d);
            stats.drawn += 1;
        }
        Ok(stats)
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::geometry::primitives::cube;
    use crate::math::{fx, Angle, Vec3};
    use crate::scene::{Node, Transform};

    fn camera() -> Camera {
        let projection =
            Mat4::try_perspective_rh_gl(Angle::from_degrees(fx(60.0)), Fx64::ONE, fx(0.5), fx(50.0)).unwrap();
        Camera { view: Mat4::try_look_at_rh(Vec3::from_f32(0.0, 0.0, 10.0), Vec3::ZERO, Vec3::Y).unwrap(), projection }
    }

    #[test]
    fn culled_sorted_and_checked() {
        let meshes = [SceneMesh::new(cube::mesh()).unwrap()];
        let mut storage = [Node::EMPTY; 8];
        let mut g = SceneGraph::new(&mut storage);
        let at = |x: f32, z: f32| Transform::from_translation(Vec3::from_f32(x, 0.0, z));
        let m = |a: f32| crate::lighting::Material::matte(crate::color::RgbFx::WHITE).with_alpha(fx(a));
        let near = g.add_mesh(None, at(0.0, 3.0), super::super::MeshId(0), m(1.0)).unwrap();
        let far = g.add_mesh(None, at(0.0, -5.0), super::super::MeshId(0), m(1.0)).unwrap();
        let glass = g.add_mesh(None, at(1.0, 0.0), super::super::MeshId(0), m(0.5)).unwrap();
        let glass_far = g.add_mesh(None, at(-1.0, -3.0), super::super::MeshId(0), m(0.5)).unwrap();
        g.add_mesh(None, at(0.0, 20.0), super::super::MeshId(0), m(1.0)).unwrap(); // behind the camera
        let group = g.add(None, at(40.0, 0.0)).unwrap();
        g.add_mesh(Some(group), at(0.0, 0.0), super::super::MeshId(0), m(1.0)).unwrap(); // far to the right
        g.update();
        let mut scratch = [DrawItem::EMPTY; 8];
        let order = |o, s: &mut [DrawItem]| -> std::vec::Vec<NodeId> {
            g.visible(&camera(), &meshes, o, s).unwrap().items.iter().map(|i| i.node).collect()
        };
        assert_eq!(order(DrawOrder::Submission, &mut scratch), [near, far, glass, glass_far]);
        assert_eq!(order(DrawOrder::FrontToBack, &mut scratch), [near, glass, glass_far, far]);
        assert_eq!(order(DrawOrder::BackToFront, &mut scratch), [far, glass_far, glass, near]);
        assert_eq!(order(DrawOrder::OpaqueThenTransparent, &mut scratch), [near, far, glass_far, glass]);
        assert_eq!(g.visible(&camera(), &meshes, DrawOrder::Submission, &mut scratch).unwrap().culled, 2);
        let mut small = [DrawItem::EMPTY; 3];
        assert_eq!(
            g.visible(&camera(), &meshes, DrawOrder::Submission, &mut small).err(),
            Some(Error::ScratchTooSmall { needed: 4, available: 3 })
        );
        assert_eq!(
            g.visible(&camera(), &[], DrawOrder::Submission, &mut scratch).err(),
            Some(Error::IndexOutOfBounds { index: 0, len: 0 })
        );
    }
}
