//! [`SceneGraph`]: a bounded tree of [`Node`]s in caller memory, each
//! placed relative to its parent.

use super::{MeshId, Transform};
use crate::color::RgbFx;
use crate::lighting::Material;
use crate::math::{Fx, Mat4};
use crate::Error;

/// A node's position in its [`SceneGraph`].
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, PartialOrd, Ord)]
pub struct NodeId(pub u16);

/// One node: a local transform relative to its parent, and optionally a
/// mesh (an instance of a table entry) with its own material.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Node {
    /// Placement in the parent's space (the root's parent is the world).
    pub transform: Transform,
    /// The mesh drawn here, if any (a group node has none).
    pub mesh: Option<MeshId>,
    /// The mesh's material (per node: instances of one mesh may differ).
    /// An `alpha` below 1 makes it transparent for
    /// [`DrawOrder::OpaqueThenTransparent`](super::DrawOrder::OpaqueThenTransparent).
    pub material: Material,
    /// Whether this node and its subtree are drawn.
    pub visible: bool,
    parent: Option<NodeId>,
    world: Mat4,
    world_visible: bool,
}

/// Mid-grey, matte: the material of nodes that do not say.
const GREY: Material = Material {
    ambient: RgbFx::new(Fx::from_bits(3277), Fx::from_bits(3277), Fx::from_bits(3277)),
    diffuse: RgbFx::new(Fx::from_bits(32768), Fx::from_bits(32768), Fx::from_bits(32768)),
    specular: RgbFx::new(Fx::ZERO, Fx::ZERO, Fx::ZERO),
    shininess: 1,
    alpha: Fx::ONE,
};

impl Node {
    /// An unused entry, for initialising the caller's storage:
    /// `[Node::EMPTY; 32]`.
    pub const EMPTY: Self = Self {
        transform: Transform::IDENTITY,
        mesh: None,
        material: GREY,
        visible: true,
        parent: None,
        world: Mat4::IDENTITY,
        world_visible: true,
    };

    /// The parent, `None` for a root.
    #[must_use]
    pub fn parent(&self) -> Option<NodeId> {
        self.parent
    }

    /// Model to world: the product of the local matrices from the root
    /// down to this node, as of the last [`SceneGraph::update`].
    #[must_use]
    pub fn world(&self) -> Mat4 {
        self.world
    }

    /// Whether this node and all its ancestors are visible (as of the last
    /// update).
    #[must_use]
    pub fn is_shown(&self) -> bool {
        self.world_visible
    }
}

/// A tree of at most `storage.len()` nodes (and at most 65535), in the
/// caller's slice.
///
/// A node's parent is always added before it, so the nodes are in
/// parent-before-child order and [`update`](Self::update) composes every
/// world matrix in one forward pass: `world(n) = world(parent) *
/// local(n)` — the transformation of a part is that of the whole it
/// belongs to, followed by its own (a wheel turns on an axle that moves
/// with the car).
///
/// ```
/// use fixel::scene::{Node, SceneGraph, Transform};
/// use fixel::math::Vec3;
///
/// let mut storage = [Node::EMPTY; 4];
/// let mut g = SceneGraph::new(&mut storage);
/// let arm = g.add(None, Transform::from_translation(Vec3::X)).unwrap();
/// let hand = g.add(Some(arm), Transform::from_translation(Vec3::Y)).unwrap();
/// g.update();
/// assert_eq!(g.node(hand).unwrap().world().transform_point3(Vec3::ZERO), Vec3::from_f32(1.0, 1.0, 0.0));
/// ```
#[derive(Debug)]
pub struct SceneGraph<'a> {
    nodes: &'a mut [Node],
    len: usize,
}

impl<'a> SceneGraph<'a> {
    /// An empty graph storing nodes in `storage`.
    pub fn new(storage: &'a mut [Node]) -> Self {
        Self { nodes: storage, len: 0 }
    }

    /// Nodes in the graph.
    #[must_use]
    pub fn len(&self) -> usize {
        self.len
    }

    /// Whether the graph has no node.
    #[must_use]
    pub fn is_empty(&self) -> bool {
        self.len == 0
    }

    /// Removes every node.
    pub fn clear(&mut self) {
        self.len = 0;
    }

    /// Adds a group node (no mesh) under `parent` (`None`: a root).
    /// [`Error::CapacityExceeded`] when the storage is full,
    /// [`Error::InvalidOperation`] when `parent` is not in the graph.
    pub fn add(&mut self, parent: Option<NodeId>, transform: Transform) -> Result<NodeId, Error> {
        if parent.is_some_and(|p| p.0 as usize >= self.len) {
            return Err(Error::InvalidOperation);
        }
        let k = self.len;
        if k >= u16::MAX as usize {
            return Err(Error::CapacityExceeded);
        }
        let slot = self.nodes.get_mut(k).ok_or(Error::CapacityExceeded)?;
        *slot = Node { transform, parent, ..Node::EMPTY };
        self.len += 1;
        Ok(NodeId(k as u16))
    }

    /// Adds a node drawing `mesh` with `material` (an instance).
    pub fn add_mesh(
        &mut self,
        parent: Option<NodeId>,
        transform: Transform,
        mesh: MeshId,
        material: Material,
    ) -> Result<NodeId, Error> {
        let id = self.add(parent, transform)?;
        if let Some(n) = self.node_mut(id) {
            n.mesh = Some(mesh);
            n.material = material;
        }
        Ok(id)
    }

    /// The node `id`, if it exists.
    #[must_use]
    pub fn node(&self, id: NodeId) -> Option<&Node> {
        self.nodes().get(id.0 as usize)
    }

    /// The node `id` for changing its transform, mesh, material or
    /// visibility (world matrices follow at the next update).
    pub fn node_mut(&mut self, id: NodeId) -> Option<&mut Node> {
        let len = self.len;
        self.nodes.get_mut(..len)?.get_mut(id.0 as usize)
    }

    /// The nodes, parents before children.
    #[must_use]
    pub fn nodes(&self) -> &[Node] {
        self.nodes.get(..self.len).unwrap_or(&[])
    }

    /// Recomputes every world matrix and visibility from the local
    /// transforms, parents first (one pass, no recursion, no stack).
    pub fn update(&mut self) {
        let len = self.len.min(self.nodes.len());
        for k in 0..len {
            let (done, rest) = self.nodes.split_at_mut(k);
            let Some(n) = rest.first_mut() else { break };
            let local = n.transform.matrix();
            // Parents come first (checked by `add`).
            match n.parent.and_then(|p| done.get(p.0 as usize)) {
                Some(p) => {
                    n.world = p.world * local;
                    n.world_visible = p.world_visible && n.visible;
                }
                None => {
                    n.world = local;
                    n.world_visible = n.visible;
                }
            }
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::math::{fx, Vec3};

    #[test]
    fn children_compose_with_their_parents() {
        let mut storage = [Node::EMPTY; 4];
        let mut g = SceneGraph::new(&mut storage);
        let sun = g.add(None, Transform::IDENTITY.with_rotation_y(fx(core::f32::consts::FRAC_PI_2))).unwrap();
        let planet = g.add(Some(sun), Transform::from_translation(Vec3::from_f32(4.0, 0.0, 0.0))).unwrap();
        let moon = g
            .add(Some(planet), Transform::from_translation(Vec3::from_f32(1.0, 0.0, 0.0)).with_uniform_scale(fx(0.5)))
            .unwrap();
        assert_eq!(g.add(Some(NodeId(9)), Transform::IDENTITY), Err(Error::InvalidOperation));
        g.update();
        // The sun's quarter turn about y takes +x to -z.
        let p = g.node(moon).unwrap().world().transform_point3(Vec3::from_f32(2.0, 0.0, 0.0));
        assert!((p - Vec3::from_f32(0.0, 0.0, -6.0)).length() <= fx(0.001), "{p:?}");
        g.node_mut(planet).unwrap().visible = false;
        g.update();
        assert!(g.node(sun).unwrap().is_shown() && !g.node(moon).unwrap().is_shown());
        g.add(None, Transform::IDENTITY).unwrap();
        assert_eq!(g.add(None, Transform::IDENTITY), Err(Error::CapacityExceeded));
        assert_eq!((g.len(), g.node(NodeId(4))), (4, None));
    }
}
