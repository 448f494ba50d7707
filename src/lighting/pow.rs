//! The specular exponent `x^q` (lecture 6, "the Phong model": `(v . r)^q`,
//! `(n . h)^q`) by repeated squaring in 0.32 fixed point.
//!
//! `x` in `[0, 1]` arrives as a 32.32 dot product ([`Vec3::dot_wide`]
//! keeps all 32 fractional bits of a product of two 16.16 vectors), so no
//! precision is lost before the power. `x^q` takes `floor(log2 q)` squarings
//! and at most as many extra products, each rounded to 2^-32: for
//! `q <= 256` at most 16 roundings, and near `x = 1` (where `x^(2^k)`
//! doubles relative errors at each squaring) the accumulated error stays
//! below `2 q 2^-32 <= 2^-23`.
//!
//! **Measured error** (test `specular_power_error_bound`, every `q` in
//! `1..=256` on 4097 values of `x` in `[0, 1]`, including both ends): the
//! 16.16 result of [`powi_unit`] is within 0.5 + 2^-10 steps of the exact
//! `x^q` (0.50000 measured), i.e. correctly rounded except within 2^-10 of
//! a tie. In a shaded highlight the larger error is upstream: the unit
//! vectors are rounded to 16.16, and `x^q` multiplies a relative error of
//! `x` by `q`.
//!
//! [`Vec3::dot_wide`]: crate::math::Vec3::dot_wide

use crate::math::fixed_point::saturate_i32;
use crate::math::Fx;

/// 1.0 in 0.32 (raw `2^32`).
const ONE: u64 = 1 << 32;

/// `x^q` for `x` given in 32.32 (raw `x 2^32`), clamped to `[0, 1]`, as a
/// 0.32 value in `[0, 2^32]`. `q = 0` gives 1 (also for `x = 0`).
#[must_use]
pub fn powi_q32(x: i64, q: u32) -> u64 {
    let x = x.clamp(0, ONE as i64) as u64;
    if q == 0 || x == ONE {
        return ONE;
    }
    // x < 2^32: every product below stays under 2^64.
    let mul = |a: u64, b: u64| (a * b + (1 << 31)) >> 32;
    let (mut base, mut q) = (x, q);
    let mut acc: Option<u64> = None;
    loop {
        if q & 1 == 1 {
            acc = Some(match acc {
                None => base,
                Some(a) => mul(a, base),
            });
        }
        q >>= 1;
        if q == 0 {
            break;
        }
        base = mul(base, base);
    }
    acc.unwrap_or(ONE)
}

/// `x^q` for a 16.16 `x` clamped to `[0, 1]`, rounded to 16.16.
#[must_use]
pub fn powi_unit(x: Fx, q: u32) -> Fx {
    let p = powi_q32((x.to_bits() as i64) << 16, q);
    Fx::from_bits(saturate_i32(((p + (1 << 15)) >> 16) as i64))
}

/// [`powi_q32`] rounded to 16.16, for a 32.32 input.
#[must_use]
pub fn powi_wide(x: i64, q: u32) -> Fx {
    let p = powi_q32(x, q);
    Fx::from_bits(saturate_i32(((p + (1 << 15)) >> 16) as i64))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn exact_cases() {
        assert_eq!(powi_unit(Fx::ONE, 256), Fx::ONE);
        assert_eq!(powi_unit(Fx::ZERO, 1), Fx::ZERO);
        assert_eq!(powi_unit(Fx::ZERO, 0), Fx::ONE);
        assert_eq!(powi_unit(Fx::from_num(0.5), 1), Fx::from_num(0.5));
        assert_eq!(powi_unit(Fx::from_num(0.5), 2), Fx::from_num(0.25));
        assert_eq!(powi_unit(Fx::from_num(0.5), 16), Fx::from_bits(1));
        assert_eq!(powi_unit(Fx::from_num(0.5), 17), Fx::from_bits(1)); // 0.5 step rounds up
        assert_eq!(powi_unit(Fx::from_num(-0.5), 3), Fx::ZERO);
        assert_eq!(powi_unit(Fx::from_num(7), 3), Fx::ONE);
        assert_eq!(powi_wide(1 << 31, 3), Fx::from_num(0.125));
    }

    #[test]
    fn specular_power_error_bound() {
        let mut worst = 0f64;
        for q in 1..=256u32 {
            for k in 0..=4096i64 {
                let x = k << 20; // k / 4096 in 32.32
                let exact = (x as f64 / 2f64.powi(32)).powi(q as i32);
                let got = powi_wide(x, q).to_num::<f64>();
                worst = worst.max((got - exact).abs() * 65536.0);
            }
            // Near 1, where errors grow fastest: the top 64 raw values.
            for x in (1i64 << 32) - 64..=1 << 32 {
                let exact = (x as f64 / 2f64.powi(32)).powi(q as i32);
                worst = worst.max((powi_wide(x, q).to_num::<f64>() - exact).abs() * 65536.0);
            }
        }
        std::println!("specular power: max error {worst:.5} steps over q = 1..=256");
        assert!(worst <= 0.5 + 1.0 / 1024.0, "{worst}");
    }
}
