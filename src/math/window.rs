//! Normalisation from a world window to a viewport (lecture 1).
//!
//! `(X_w - W_xmin) / (W_xmax - W_xmin) = (X_v - V_xmin) / (V_xmax - V_xmin)`
//! rearranges to the linear pair `X_v = A X_w + B`, `Y_v = C Y_w + D`.

use super::fixed_point::{saturate_i32, Fx, FX_FRAC_BITS};
use super::vec::Vec2;
use crate::Error;

/// An axis-aligned rectangle given by two corners, in any units.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Window {
    /// The corner that maps to the other window's `min` corner.
    pub min: Vec2,
    /// The corner that maps to the other window's `max` corner.
    pub max: Vec2,
}

impl Window {
    /// A window from `x_min, y_min, x_max, y_max`, like the notes'
    /// `SetWindow(30, 10, 70, 50)`.
    #[must_use]
    pub const fn new(x_min: Fx, y_min: Fx, x_max: Fx, y_max: Fx) -> Self {
        Self { min: Vec2::new(x_min, y_min), max: Vec2::new(x_max, y_max) }
    }

    /// Whether `p` lies inside the window (edges included), whichever way
    /// round its corners are.
    #[must_use]
    pub fn contains(&self, p: Vec2) -> bool {
        let (x0, x1) = (self.min.x.min(self.max.x), self.min.x.max(self.max.x));
        let (y0, y1) = (self.min.y.min(self.max.y), self.min.y.max(self.max.y));
        p.x >= x0 && p.x <= x1 && p.y >= y0 && p.y <= y1
    }
}

/// The normalisation `X_v = A X_w + B`, `Y_v = C Y_w + D` from a world window
/// to a viewport.
///
/// To map world `y` up onto device rows counted downwards, give the viewport
/// with `min.y` at the bottom row and `max.y` at the top.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Normalisation {
    /// `A = (V_xmax - V_xmin) / (W_xmax - W_xmin)`.
    pub a: Fx,
    /// `B = V_xmin - A W_xmin`.
    pub b: Fx,
    /// `C = (V_ymax - V_ymin) / (W_ymax - W_ymin)`.
    pub c: Fx,
    /// `D = V_ymin - C W_ymin`.
    pub d: Fx,
}

impl Normalisation {
    /// Derives `A, B, C, D` from the two windows; fails when the world window
    /// has zero width or height, or a coefficient leaves the [`Fx`] range.
    pub fn try_new(world: Window, viewport: Window) -> Result<Self, Error> {
        let coef = |w0: Fx, w1: Fx, v0: Fx, v1: Fx| -> Result<(Fx, Fx), Error> {
            let dw = w1.to_bits() as i64 - w0.to_bits() as i64;
            let dv = v1.to_bits() as i64 - v0.to_bits() as i64;
            if dw == 0 {
                return Err(Error::DegenerateWindow);
            }
            let a = (dv << FX_FRAC_BITS) as i128;
            let q = (a + (dw as i128 / 2) * a.signum() * (dw as i128).signum()) / dw as i128;
            if q.abs() > i32::MAX as i128 {
                return Err(Error::OutOfRange);
            }
            let a = Fx::from_bits(q as i32);
            let b = v0.to_bits() as i64
                - super::fixed_point::round_shift(a.to_bits() as i64 * w0.to_bits() as i64, FX_FRAC_BITS);
            if b.abs() > i32::MAX as i64 {
                return Err(Error::OutOfRange);
            }
            Ok((a, Fx::from_bits(b as i32)))
        };
        let (a, b) = coef(world.min.x, world.max.x, viewport.min.x, viewport.max.x)?;
        let (c, d) = coef(world.min.y, world.max.y, viewport.min.y, viewport.max.y)?;
        Ok(Self { a, b, c, d })
    }

    /// Maps a world point to viewport coordinates, `(A x + B, C y + D)`,
    /// saturating.
    #[must_use]
    pub fn apply(&self, p: Vec2) -> Vec2 {
        let m = |k: Fx, v: Fx, off: Fx| {
            let w = k.to_bits() as i64 * v.to_bits() as i64 + ((off.to_bits() as i64) << FX_FRAC_BITS);
            Fx::from_bits(saturate_i32(super::fixed_point::round_shift(w, FX_FRAC_BITS)))
        };
        Vec2::new(m(self.a, p.x, self.b), m(self.c, p.y, self.d))
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::math::fx_int;

    fn w(a: i32, b: i32, c: i32, d: i32) -> Window {
        Window::new(fx_int(a), fx_int(b), fx_int(c), fx_int(d))
    }

    #[test]
    fn set_window_example() {
        // SetWindow(30, 10, 70, 50) onto a 200 x 200 pixel area, y flipped.
        let n = Normalisation::try_new(w(30, 10, 70, 50), w(0, 200, 200, 0)).unwrap();
        assert_eq!((n.a, n.b, n.c, n.d), (fx_int(5), fx_int(-150), fx_int(-5), fx_int(250)));
        assert_eq!(n.apply(Vec2::new(fx_int(30), fx_int(10))), Vec2::new(fx_int(0), fx_int(200)));
        assert_eq!(n.apply(Vec2::new(fx_int(70), fx_int(50))), Vec2::new(fx_int(200), fx_int(0)));
        assert_eq!(n.apply(Vec2::new(fx_int(40), fx_int(3))), Vec2::new(fx_int(50), fx_int(235)));
        assert!(!w(30, 10, 70, 50).contains(Vec2::new(fx_int(40), fx_int(3))));
        assert_eq!(Normalisation::try_new(w(1, 1, 1, 5), w(0, 0, 10, 10)), Err(Error::DegenerateWindow));
    }
}
