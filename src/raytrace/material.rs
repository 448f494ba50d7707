//! [`TraceMaterial`]: a surface for the ray tracer — lecture 6's
//! [`Material`] plus the coefficients of the secondary rays.

use crate::color::RgbFx;
use crate::lighting::Material;
use crate::math::{fx, Fx, Vec3};

/// A surface colour pattern.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Hash)]
pub enum Pattern {
    /// The material's own colours everywhere.
    #[default]
    Solid,
    /// A 3D checkerboard of cubes of edge `size`: where
    /// `floor(x / size) + floor(y / size) + floor(z / size)` is odd, the
    /// ambient and diffuse colours become `other` (`0.1 other` ambient).
    Checker {
        /// The edge of a square.
        size: Fx,
        /// The second colour.
        other: RgbFx,
    },
}

/// How a surface shades, reflects and transmits (lecture 10,
/// "Recursive ray tracing: putting it all together"):
///
/// ```text
/// L = k_a + sum_j s_j (k_d (n . l_j) + k_s (v . r_j)^q) I_j
///       + k_reflected L_reflected + k_refracted L_refracted
/// ```
///
/// With [`fresnel`](Self::fresnel) set to `k(0)`, Schlick's `k` at the hit
/// splits the secondary light instead: `k_reflected = k reflect`,
/// `k_refracted = (1 - k) transmit` (the notes' "better: mix reflected and
/// refracted light according to the Fresnel factor").
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub struct TraceMaterial {
    /// The local model's coefficients (`k_a`, `k_d`, `k_s`, `q`).
    pub surface: Material,
    /// `k_reflected` per channel (zero: not a mirror).
    pub reflect: RgbFx,
    /// `k_refracted` per channel (zero: opaque).
    pub transmit: RgbFx,
    /// The index of refraction of the inside (air outside is 1).
    pub ior: Fx,
    /// `k_fresnel(0)` for Schlick's approximation, or `None` for constant
    /// coefficients ("traditional ray tracing").
    pub fresnel: Option<Fx>,
    /// Glossiness: the spread of the reflected rays around the mirror
    /// direction (0 is a perfect mirror; about 0.05 to 0.3 is glossy).
    pub gloss: Fx,
    /// A colour pattern.
    pub pattern: Pattern,
}

impl TraceMaterial {
    /// An opaque, non-reflecting surface.
    #[must_use]
    pub const fn opaque(surface: Material) -> Self {
        Self {
            surface,
            reflect: RgbFx::BLACK,
            transmit: RgbFx::BLACK,
            ior: Fx::ONE,
            fresnel: None,
            gloss: Fx::ZERO,
            pattern: Pattern::Solid,
        }
    }

    /// A mirror of reflectance `k` over `surface`.
    #[must_use]
    pub const fn mirror(surface: Material, k: RgbFx) -> Self {
        Self { reflect: k, ..Self::opaque(surface) }
    }

    /// Clear glass of index `ior` with Schlick's `k(0) = 0.04`; `surface`
    /// should be dark (it adds only highlights).
    #[must_use]
    pub fn glass(surface: Material, ior: Fx) -> Self {
        Self { reflect: RgbFx::WHITE, transmit: RgbFx::WHITE, ior, fresnel: Some(fx(0.04)), ..Self::opaque(surface) }
    }

    /// With a pattern.
    #[must_use]
    pub const fn with_pattern(mut self, pattern: Pattern) -> Self {
        self.pattern = pattern;
        self
    }

    /// With glossy reflection of the given spread.
    #[must_use]
    pub const fn with_gloss(mut self, gloss: Fx) -> Self {
        self.gloss = gloss;
        self
    }

    /// The local material at point `p` (the pattern applied).
    #[must_use]
    pub fn at(&self, p: Vec3) -> Material {
        match self.pattern {
            Pattern::Solid => self.surface,
            Pattern::Checker { size, other } => {
                let s = size.to_bits().max(1) as i64;
                let parity = p.to_array().iter().map(|c| (c.to_bits() as i64).div_euclid(s)).sum::<i64>() & 1;
                if parity == 0 {
                    self.surface
                } else {
                    Material { ambient: other.scale(fx(0.1)), diffuse: other, ..self.surface }
                }
            }
        }
    }
}
