//! [`AreaLight`]: a rectangular light sampled by several shadow rays for
//! soft shadows (lecture 10, "Soft shadows").

use crate::math::Vec3;

/// Gives light `light` of the scene's [`Lights`](crate::lighting::Lights)
/// (a point light) an extent: the rectangle centred on its position with
/// edge vectors `u` and `v`. Shading still uses the centre for `l` and the
/// attenuation; the shadow factor `s` becomes the fraction of
/// `samples x samples` jittered shadow rays to points of the rectangle that
/// reach it, which gives a penumbra.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub struct AreaLight {
    /// The index of the light it extends.
    pub light: usize,
    /// The first edge of the rectangle.
    pub u: Vec3,
    /// The second edge.
    pub v: Vec3,
    /// Shadow rays per side (`samples^2` per shading point), at least 1.
    pub samples: u8,
}
