//! Back-face culling by winding.

/// Which winding, seen in normalised device coordinates (x right, y up),
/// faces the viewer.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Hash)]
pub enum FrontFace {
    /// Counter-clockwise triangles face the viewer (OpenGL's default).
    #[default]
    Ccw,
    /// Clockwise triangles face the viewer.
    Cw,
}

/// Which triangles to discard before rasterization.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Hash)]
pub enum CullMode {
    /// Draw both sides.
    #[default]
    None,
    /// Discard triangles facing away from the viewer.
    Back,
    /// Discard triangles facing the viewer.
    Front,
}

impl CullMode {
    /// Whether a triangle with the given facing is discarded.
    #[inline]
    #[must_use]
    pub const fn culls(self, front_facing: bool) -> bool {
        // None: never; Back: when not front facing; Front: when front
        // facing. As comparisons of the discriminant, not a branch per mode
        // (the setup asks this of every triangle).
        !matches!(self, Self::None) && front_facing == matches!(self, Self::Front)
    }
}

impl FrontFace {
    /// Whether a triangle whose signed window-space area (y down, see
    /// [`TriangleSetup`](super::TriangleSetup)) is `area2` faces the viewer.
    ///
    /// Window y points down, so a counter-clockwise triangle in NDC has a
    /// negative window-space area.
    #[inline]
    #[must_use]
    pub const fn is_front(self, area2: i64) -> bool {
        // Ccw: area2 < 0; Cw: area2 > 0. For a non-zero area (all the
        // setup asks about) one comparison of the sign with the mode.
        area2 != 0 && (area2 < 0) != matches!(self, Self::Cw)
    }
}
