//! Angles of the round primitives: `mu` in [0, 1] as a fraction of a
//! turn, with sine and cosine in 32.32.

use crate::math::trig::sin_cos_of_wide;
use crate::math::wide::widen;
use crate::math::{Fx, Fx64};

/// `2 pi` in 32.32 (`round(2 pi 2^32)`).
pub const TAU_WIDE: Fx64 = Fx64::from_bits(26_986_075_410);

/// `pi` in 32.32.
pub const PI_WIDE: Fx64 = Fx64::from_bits(13_493_037_705);

/// `(sin, cos)` of the angle `t * full` for a parameter `t` in [0, 1] and
/// `full` = [`TAU_WIDE`] or [`PI_WIDE`], accurate to about `2^-30`.
#[must_use]
pub fn sin_cos_of(t: Fx, full: Fx64) -> (Fx64, Fx64) {
    sin_cos_of_wide(crate::geometry::curves::affine::mul(widen(t), full))
}
