//! [`Material`]: the reflection coefficients of lecture 6's model.

use crate::color::RgbFx;
use crate::math::{fx, Fx};

/// Surface reflection properties (lecture 6): `L = k_a + (k_d (n . l) +
/// k_s (v . r)^q) E` per channel, plus an opacity for blending.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub struct Material {
    /// `k_a`: the ambient term, added as is ("a hack" for indirect light).
    pub ambient: RgbFx,
    /// `k_d`: the diffuse reflection coefficient.
    pub diffuse: RgbFx,
    /// `k_s`: the specular reflection coefficient.
    pub specular: RgbFx,
    /// `q`: the specular reflection exponent (shininess). Any value works;
    /// the error bound of [`pow`](super::pow) is measured for `1..=256`.
    pub shininess: u32,
    /// Opacity written as the fragment's alpha, `[0, 1]` (1 is opaque).
    pub alpha: Fx,
}

impl Material {
    /// A plastic-like material of colour `color`: `k_a = 0.1 color`,
    /// `k_d = color`, `k_s = 1` (white highlights), exponent `q`, opaque.
    #[must_use]
    pub fn plastic(color: RgbFx, q: u32) -> Self {
        Self { ambient: color.scale(fx(0.1)), diffuse: color, specular: RgbFx::WHITE, shininess: q, alpha: Fx::ONE }
    }

    /// A purely diffuse (matte) material: no specular term.
    #[must_use]
    pub fn matte(color: RgbFx) -> Self {
        Self { specular: RgbFx::BLACK, ..Self::plastic(color, 1) }
    }

    /// With the given specular coefficient.
    #[must_use]
    pub const fn with_specular(mut self, k_s: RgbFx) -> Self {
        self.specular = k_s;
        self
    }

    /// With the given ambient term.
    #[must_use]
    pub const fn with_ambient(mut self, k_a: RgbFx) -> Self {
        self.ambient = k_a;
        self
    }

    /// With the given opacity.
    #[must_use]
    pub const fn with_alpha(mut self, alpha: Fx) -> Self {
        self.alpha = alpha;
        self
    }
}
