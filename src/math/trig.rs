//! Sine, cosine, tangent and arctangent in fixed point.
//!
//! fixel builds rotation and projection matrices from angles without any
//! floating point, so the same angle gives the same matrix bits on a
//! Cortex-M0 (no FPU), a Cortex-M4 and a desktop. `micromath`'s `f32`
//! approximations are off by up to about 1e-3 — far more than the 1.5e-5
//! step of [`Fx`] — and soft-float is slow on an M0, so none is used here.
//!
//! Method: the angle (radians, [`Fx`]) is multiplied by `2/pi` in 64.61 bits
//! to get the quadrant and a 0.30 fraction of a quarter turn; `sin` and `cos`
//! of the remaining angle `r` in [0, pi/2) come from their Taylor series to
//! `r^13` and `r^14` (truncation error below 6e-8) evaluated by Horner's rule
//! in 2.30 fixed point. Results are within one [`Fx`] step of the exact value.

use super::fixed_point::{saturate_i32, Fx};

/// `2/pi` in 0.61 fixed point.
const TWO_OVER_PI_Q61: i128 = 1_467_945_251_641_000_613; // round(2/pi * 2^61)
/// `pi/2` in 2.30 fixed point.
const HALF_PI_Q30: i64 = 1_686_629_713; // round(pi/2 * 2^30)
const Q: u32 = 30;

/// pi in [`Fx`].
pub const PI: Fx = Fx::from_bits(205_887); // round(pi * 2^16)
/// pi / 2 in [`Fx`].
pub const FRAC_PI_2: Fx = Fx::from_bits(102_944);
/// pi / 4 in [`Fx`].
pub const FRAC_PI_4: Fx = Fx::from_bits(51_472);
/// 2 pi in [`Fx`].
pub const TAU: Fx = Fx::from_bits(411_775);

#[inline]
const fn mul_q30(a: i64, b: i64) -> i64 {
    (a * b + (1 << (Q - 1))) >> Q
}

/// `n / d` truncated, as `i64` division does, for `d > 0`: in 32 bits when
/// `n` is in [0, 2^32) (every Taylor term of an angle in [0, pi/2]), where a
/// division by a constant is a multiplication; a 64-bit division is a
/// library call of some hundred instructions on a 32-bit core.
#[inline]
const fn div_term(n: i64, d: i64) -> i64 {
    if n >= 0 && n < 1 << 32 && d > 0 && d < 1 << 32 {
        (n as u32 / d as u32) as i64
    } else {
        n / d
    }
}

/// `(sin r, cos r)` in 2.30 for `r` in [0, pi/2] given in 2.30.
const fn sin_cos_q30(r: i64) -> (i64, i64) {
    let one = 1i64 << Q;
    let r2 = mul_q30(r, r);
    // sin r = r (1 - r^2/(2*3) (1 - r^2/(4*5) (1 - ... )))
    let mut s = one;
    let mut k = 12i64;
    while k >= 2 {
        s = one - div_term(mul_q30(r2, s), k * (k + 1));
        k -= 2;
    }
    let sin = mul_q30(r, s);
    // cos r = 1 - r^2/(1*2) (1 - r^2/(3*4) (1 - ... ))
    let mut c = one;
    let mut k = 13i64;
    while k >= 1 {
        c = one - div_term(mul_q30(r2, c), k * (k + 1));
        k -= 2;
    }
    (sin, c)
}

/// `(sin a, cos a)` for an angle `a` in radians; within one step of exact.
///
/// A `const fn`, so tables of vertices can be built at compile time.
#[must_use]
pub const fn sin_cos(angle: Fx) -> (Fx, Fx) {
    let (s, c) = quadrant_sin_cos_q30(super::wide::widen(angle).to_bits());
    (Fx::from_bits(saturate_i32((s + (1 << 13)) >> 14)), Fx::from_bits(saturate_i32((c + (1 << 13)) >> 14)))
}

/// `(sin a, cos a)` as [`Fx64`](super::wide::Fx64), accurate to about
/// 2^-30, for building matrices.
#[must_use]
pub const fn sin_cos_wide(angle: Fx) -> (super::wide::Fx64, super::wide::Fx64) {
    sin_cos_of_wide(super::wide::widen(angle))
}

/// `(sin a, cos a)` of an [`Fx64`](super::wide::Fx64) angle in radians, as
/// [`Fx64`](super::wide::Fx64), accurate to about 2^-30.
#[must_use]
pub const fn sin_cos_of_wide(angle: super::wide::Fx64) -> (super::wide::Fx64, super::wide::Fx64) {
    let (s, c) = quadrant_sin_cos_q30(angle.to_bits());
    (super::wide::Fx64::from_bits(s << 2), super::wide::Fx64::from_bits(c << 2))
}

/// `(sin a, cos a)` in 2.30 with the quadrant applied, for an angle in raw
/// 32.32 radians.
const fn quadrant_sin_cos_q30(angle: i64) -> (i64, i64) {
    // Quarter turns in 64.93 fixed point (32 + 61 fractional bits);
    // |angle| < 2^63 and 2/pi < 2^61 keep the product inside i128.
    let turns = angle as i128 * TWO_OVER_PI_Q61;
    let quadrant = ((turns >> 93) & 3) as u8;
    let frac = ((turns >> (93 - Q)) & ((1 << Q) - 1)) as i64; // 0.30 of a quarter turn
    let r = (frac * HALF_PI_Q30) >> Q;
    let (s, c) = sin_cos_q30(r);
    match quadrant {
        0 => (s, c),
        1 => (c, -s),
        2 => (-s, -c),
        _ => (-c, s),
    }
}

/// `sin a` for an angle in radians.
#[must_use]
pub const fn sin(angle: Fx) -> Fx {
    sin_cos(angle).0
}

/// `cos a` for an angle in radians.
#[must_use]
pub const fn cos(angle: Fx) -> Fx {
    sin_cos(angle).1
}

/// `tan a`, saturating near odd multiples of pi/2.
#[must_use]
pub fn tan(angle: Fx) -> Fx {
    let (s, c) = sin_cos(angle);
    super::fixed_point::checked_div(s, c).unwrap_or(if s >= Fx::ZERO { Fx::MAX } else { Fx::MIN })
}

/// Degrees to radians: `deg * pi / 180`, rounded.
#[must_use]
pub fn to_radians(degrees: Fx) -> Fx {
    // pi/180 in 0.40 fixed point.
    const PI_OVER_180_Q40: i128 = 19_190_098_069; // round(pi/180 * 2^40)
    let v = (degrees.to_bits() as i128 * PI_OVER_180_Q40 + (1 << 39)) >> 40;
    Fx::from_bits(v as i32)
}

/// `atan(2^-i)` in 2.30 radians, the CORDIC rotation angles.
const ATAN_POW2_Q30: [i64; 31] = [
    843_314_857,
    497_837_829,
    263_043_837,
    133_525_159,
    67_021_687,
    33_543_516,
    16_775_851,
    8_388_437,
    4_194_283,
    2_097_149,
    1_048_576,
    524_288,
    262_144,
    131_072,
    65_536,
    32_768,
    16_384,
    8_192,
    4_096,
    2_048,
    1_024,
    512,
    256,
    128,
    64,
    32,
    16,
    8,
    4,
    2,
    1,
];

/// pi in 2.30 fixed point.
const PI_Q30: i64 = 3_373_259_426;

/// The angle of the vector `(x, y)` (any common scale, |x|, |y| < 2^62) in
/// 2.30 radians, in (-pi, pi]; 0 for the zero vector.
///
/// CORDIC vectoring: the vector is scaled so its larger coordinate has 31
/// bits, turned into the right half-plane by a half turn if needed, then
/// rotated towards the x axis by `+-atan(2^-i)`, `i = 0..31`, summing the
/// angles. Error about 2^-27 rad.
#[must_use]
pub const fn atan2_q30(y: i64, x: i64) -> i64 {
    if x == 0 && y == 0 {
        return 0;
    }
    let m = if x.unsigned_abs() > y.unsigned_abs() { x.unsigned_abs() } else { y.unsigned_abs() };
    // Bring the larger magnitude into [2^30, 2^31): CORDIC's gain (1.65)
    // and the sum of two coordinates then stay below 2^33.
    let lz = m.leading_zeros() as i32;
    let (mut x, mut y) = if lz >= 33 { (x << (lz - 33), y << (lz - 33)) } else { (x >> (33 - lz), y >> (33 - lz)) };
    let mut angle = 0i64;
    if x < 0 {
        angle = if y >= 0 { PI_Q30 } else { -PI_Q30 };
        x = -x;
        y = -y;
    }
    let mut i = 0;
    while i < ATAN_POW2_Q30.len() {
        let (dx, dy) = (y >> i, x >> i);
        if y > 0 {
            x += dx;
            y -= dy;
            angle += ATAN_POW2_Q30[i];
        } else if y < 0 {
            x -= dx;
            y += dy;
            angle -= ATAN_POW2_Q30[i];
        }
        i += 1;
    }
    angle
}

/// `atan2(y, x)`: the angle of the vector `(x, y)` in radians, in
/// (-pi, pi], within one step of exact; 0 for `(0, 0)`.
#[must_use]
pub const fn atan2(y: Fx, x: Fx) -> Fx {
    let a = atan2_q30(y.to_bits() as i64, x.to_bits() as i64);
    Fx::from_bits(((a + (1 << 13)) >> 14) as i32)
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The series with plain `i64` divisions (what `div_term` replaces).
    fn sin_cos_q30_by_i64_division(r: i64) -> (i64, i64) {
        let one = 1i64 << Q;
        let r2 = mul_q30(r, r);
        let mut s = one;
        for k in [12i64, 10, 8, 6, 4, 2] {
            s = one - mul_q30(r2, s) / (k * (k + 1));
        }
        let mut c = one;
        for k in [13i64, 11, 9, 7, 5, 3, 1] {
            c = one - mul_q30(r2, c) / (k * (k + 1));
        }
        (mul_q30(r, s), c)
    }

    #[test]
    fn taylor_terms_divide_as_i64_does() {
        for n in [0i64, 1, 181, 182, 183, (1 << 32) - 1, 1 << 32, -1, -182, -(1 << 40), i64::MAX, i64::MIN + 1] {
            for d in [1i64, 2, 6, 182, 1 << 31, (1 << 32) - 1, 1 << 32, 1 << 40] {
                assert_eq!(div_term(n, d), n / d, "{n} / {d}");
            }
        }
        // Every angle a quarter turn reduces to, sampled densely, and the ends.
        let top = (HALF_PI_Q30 * ((1 << Q) - 1)) >> Q;
        let mut r = 0;
        while r <= top {
            assert_eq!(sin_cos_q30(r), sin_cos_q30_by_i64_division(r), "r = {r}");
            r += 4093;
        }
        assert_eq!(sin_cos_q30(top), sin_cos_q30_by_i64_division(top));
    }

    #[test]
    fn atan2_within_one_step_of_f64() {
        let step = 1.0 / 65536.0;
        let mut s = 0x1357_9bdfu32;
        for k in 0..40_000 {
            s ^= s << 13;
            s ^= s >> 17;
            s ^= s << 5;
            let y = (s as i32) >> (k % 24);
            let x = (s.rotate_left(11) as i32) >> ((k / 3) % 24);
            let got = atan2(Fx::from_bits(y), Fx::from_bits(x)).to_num::<f64>();
            let exact = (y as f64).atan2(x as f64);
            let d = (got - exact).abs();
            // -pi and pi are the same direction; (-pi, pi] picks pi.
            assert!(
                d <= step || (d - 2.0 * core::f64::consts::PI).abs() <= step,
                "atan2({y}, {x}) = {got}, not {exact}"
            );
        }
        let f = Fx::from_num;
        assert_eq!(atan2(f(0.0), f(0.0)), Fx::ZERO);
        assert_eq!(atan2(f(0.0), f(-3.0)), PI);
        assert_eq!(atan2(f(-1.0), f(0.0)), -FRAC_PI_2);
        assert_eq!(atan2(f(1.0), f(1.0)), FRAC_PI_4);
        assert_eq!(atan2(Fx::MIN, Fx::MIN), Fx::from_num(-3.0 * core::f64::consts::FRAC_PI_4));
    }

    #[test]
    fn constants_match_f64() {
        for (c, v) in [
            (PI, core::f64::consts::PI),
            (FRAC_PI_2, core::f64::consts::FRAC_PI_2),
            (FRAC_PI_4, core::f64::consts::FRAC_PI_4),
            (TAU, core::f64::consts::TAU),
        ] {
            assert_eq!(c, Fx::from_num(v));
        }
        let two_over_pi = TWO_OVER_PI_Q61 as f64 / 2f64.powi(61);
        assert!((two_over_pi - 2.0 / core::f64::consts::PI).abs() < 1e-16);
    }

    #[test]
    fn within_one_step_of_f64() {
        let step = 1.0 / 65536.0;
        for raw in (-2_000_000i32..2_000_000).step_by(97).chain([0, 1, -1, i32::MAX, i32::MIN]) {
            let a = Fx::from_bits(raw);
            let (s, c) = sin_cos(a);
            let x = a.to_num::<f64>();
            assert!((s.to_num::<f64>() - x.sin()).abs() <= step, "sin {x}");
            assert!((c.to_num::<f64>() - x.cos()).abs() <= step, "cos {x}");
        }
    }

    #[test]
    fn exact_at_quadrant_points() {
        assert_eq!(sin_cos(Fx::ZERO), (Fx::ZERO, Fx::ONE));
        let (s, c) = sin_cos(FRAC_PI_2);
        assert_eq!((s, c.abs() <= Fx::DELTA), (Fx::ONE, true));
        assert_eq!(to_radians(Fx::from_num(180)), PI);
        assert!((tan(FRAC_PI_4) - Fx::ONE).abs() <= Fx::DELTA);
    }
}
