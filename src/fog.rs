//! Distance fog (lecture 15): the surface colour blended towards a fog
//! colour by a factor that falls with the distance `d` from the eye,
//!
//! ```text
//! c = f c_s + (1 - f) c_f
//! linear:              f = (d_end - d) / (d_end - d_start)
//! exponential:         f = e^(-d_f d)
//! squared exponential: f = e^(-(d_f d)^2)
//! ```
//!
//! with `f` clamped to `[0, 1]`. The exponentials use
//! [`exp_neg`] (within 0.5002 of a 16.16 step).
//! The lit shaders apply a scene's fog per vertex (Gouraud, flat) or per
//! pixel (Phong shading) with `d = |eye - p|`, as the notes' shader does.

use crate::color::RgbFx;
use crate::math::exp::exp_neg;
use crate::math::fixed_point::{checked_div, mul};
use crate::math::Fx;

/// How the fog factor depends on distance (lecture 15).
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum FogMode {
    /// `f = (end - d) / (end - start)`: no fog before `start`, only fog
    /// after `end`. With `end <= start` the fog is a wall at `end`.
    Linear {
        /// `d_start`: where fog begins.
        start: Fx,
        /// `d_end`: where the fog colour is reached.
        end: Fx,
    },
    /// `f = e^(-density d)`.
    Exponential {
        /// `d_f`, per distance unit.
        density: Fx,
    },
    /// `f = e^(-(density d)^2)`.
    SquaredExponential {
        /// `d_f`, per distance unit.
        density: Fx,
    },
}

/// A fog: its mode and colour.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub struct Fog {
    /// How thick it is with distance.
    pub mode: FogMode,
    /// `c_f`, the fog colour.
    pub color: RgbFx,
}

impl Fog {
    /// A fog of colour `color` in mode `mode`.
    #[must_use]
    pub const fn new(mode: FogMode, color: RgbFx) -> Self {
        Self { mode, color }
    }

    /// The fog factor `f` in `[0, 1]` at eye distance `d` (1: clear).
    #[must_use]
    pub fn factor(&self, d: Fx) -> Fx {
        let f = match self.mode {
            FogMode::Linear { start, end } => {
                if end <= start {
                    if d < end {
                        Fx::ONE
                    } else {
                        Fx::ZERO
                    }
                } else {
                    checked_div(end.saturating_sub(d), end.saturating_sub(start)).unwrap_or(Fx::ZERO)
                }
            }
            FogMode::Exponential { density } => exp_neg(mul(density, d)),
            FogMode::SquaredExponential { density } => {
                let x = mul(density, d);
                exp_neg(mul(x, x))
            }
        };
        f.clamp(Fx::ZERO, Fx::ONE)
    }

    /// `c = f c_s + (1 - f) c_f` at eye distance `d`.
    #[must_use]
    pub fn apply(&self, surface: RgbFx, d: Fx) -> RgbFx {
        surface.mix(self.color, self.factor(d))
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::math::{fx, fx_int};

    #[test]
    fn factors_by_hand() {
        let lin = Fog::new(FogMode::Linear { start: fx_int(2), end: fx_int(10) }, RgbFx::WHITE);
        assert_eq!(lin.factor(fx_int(0)), Fx::ONE);
        assert_eq!(lin.factor(fx_int(6)), fx(0.5));
        assert_eq!(lin.factor(fx_int(8)), fx(0.25));
        assert_eq!(lin.factor(fx_int(20)), Fx::ZERO);
        let wall = Fog::new(FogMode::Linear { start: fx_int(5), end: fx_int(5) }, RgbFx::WHITE);
        assert_eq!((wall.factor(fx_int(4)), wall.factor(fx_int(5))), (Fx::ONE, Fx::ZERO));
        // e^-1 = 0.367879; e^-(0.5 * 2)^2 = e^-1; e^-(0.33 * 3) = e^-0.99.
        let e1 = Fx::from_num(core::f64::consts::E.recip());
        let ex = Fog::new(FogMode::Exponential { density: fx(0.5) }, RgbFx::WHITE);
        assert_eq!(ex.factor(fx_int(2)), e1);
        let ex2 = Fog::new(FogMode::SquaredExponential { density: fx(0.5) }, RgbFx::WHITE);
        assert_eq!(ex2.factor(fx_int(2)), e1);
        assert!(ex2.factor(fx_int(1)) > ex.factor(fx_int(1))); // exp2 starts slower
        assert!(ex2.factor(fx_int(4)) < ex.factor(fx_int(4))); // and ends faster
        assert_eq!(ex.factor(Fx::ZERO), Fx::ONE);
        // c = f c_s + (1 - f) c_f.
        let grey = Fog::new(FogMode::Linear { start: fx_int(2), end: fx_int(10) }, RgbFx::splat(fx(0.5)));
        assert_eq!(grey.apply(RgbFx::from_f32(1.0, 0.0, 0.5), fx_int(6)), RgbFx::from_f32(0.75, 0.25, 0.5));
    }
}
