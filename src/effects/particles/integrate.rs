//! Numerical integration of `dx/dt = v(x(t), t)` (lecture 15, "Particle
//! systems / Integration"): explicit Euler and fourth-order Runge–Kutta,
//! exactly as the notes give them, over a state of `N` [`Fx`] values.
//!
//! ```text
//! Euler: x_{k+1} = x_k + h v(x_k, t_k)
//! RK4:   x_{k+1} = x_k + h/6 (c1 + 2 c2 + 2 c3 + c4)
//!        c1 = v(x_k, t_k)
//!        c2 = v(x_k + h/2 c1, t_k + h/2)
//!        c3 = v(x_k + h/2 c2, t_k + h/2)
//!        c4 = v(x_k + h c3, t_k + h)
//! ```
//!
//! Each intermediate state `x + s c` is formed from the exact 32.32 product
//! and rounded once to 16.16; the RK4 sum `c1 + 2 c2 + 2 c3 + c4` is exact
//! in `i64` and `x + h/6 sum` is rounded once. Results saturate at the
//! ends of the [`Fx`] range, so a diverging system stays finite.
//!
//! On the notes' kind of test field, the rotation `dx/dt = -y, dy/dt = x`
//! (circles about the origin), one full turn from `(1, 0)` in 64 steps
//! ends `3.6e-1` from the start with Euler (the radius grows by
//! `sqrt(1 + h^2)` per step) and `6.2e-5` from it with RK4 (test
//! `effects_particles::rk4_beats_euler_on_the_circle`).

use crate::math::fixed_point::{round_shift, saturate_i32};
use crate::math::Fx;

/// A vector field `v(x, t)` over states of `N` values: the right-hand side
/// of the ODE. Any `Fn(&[Fx; N], Fx) -> [Fx; N]` is one.
pub trait VectorField<const N: usize> {
    /// The derivative `dx/dt` at state `x` and time `t`.
    fn velocity(&self, x: &[Fx; N], t: Fx) -> [Fx; N];
}

impl<const N: usize, F: Fn(&[Fx; N], Fx) -> [Fx; N]> VectorField<N> for F {
    #[inline]
    fn velocity(&self, x: &[Fx; N], t: Fx) -> [Fx; N] {
        self(x, t)
    }
}

/// Which integration scheme a particle system uses.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Hash)]
pub enum Integrator {
    /// Explicit Euler: one field evaluation per step, error `O(h)` per unit
    /// time.
    #[default]
    Euler,
    /// Classic Runge–Kutta of fourth order: four evaluations, error
    /// `O(h^4)`.
    Rk4,
}

/// `x + s d` with the product exact and the sum rounded once (`s` in
/// 16.16, so `s d` has 32 fractional bits).
#[inline]
fn add_scaled(x: i32, d: i64, s: i32) -> i32 {
    saturate_i32(x as i64 + round_shift(d.saturating_mul(s as i64), 16))
}

fn offset<const N: usize>(x: &[Fx; N], d: &[Fx; N], s: Fx) -> [Fx; N] {
    core::array::from_fn(|i| Fx::from_bits(add_scaled(x[i].to_bits(), d[i].to_bits() as i64, s.to_bits())))
}

/// One explicit Euler step of size `h` from `(x, t)`.
#[must_use]
pub fn euler_step<const N: usize>(field: &impl VectorField<N>, x: &[Fx; N], t: Fx, h: Fx) -> [Fx; N] {
    offset(x, &field.velocity(x, t), h)
}

/// One RK4 step of size `h` from `(x, t)`.
#[must_use]
pub fn rk4_step<const N: usize>(field: &impl VectorField<N>, x: &[Fx; N], t: Fx, h: Fx) -> [Fx; N] {
    let half = Fx::from_bits(h.to_bits() >> 1);
    let c1 = field.velocity(x, t);
    let c2 = field.velocity(&offset(x, &c1, half), t.saturating_add(half));
    let c3 = field.velocity(&offset(x, &c2, half), t.saturating_add(half));
    let c4 = field.velocity(&offset(x, &c3, h), t.saturating_add(h));
    core::array::from_fn(|i| {
        let b = |c: &[Fx; N]| c[i].to_bits() as i64;
        let sum = b(&c1) + 2 * b(&c2) + 2 * b(&c3) + b(&c4); // < 6 * 2^31
                                                             // x + h sum / 6: the product (at most 2^34 * 2^31) is exact in
                                                             // i128 with 16 fractional bits, divided by 6 once, ties up.
        let p = (sum as i128) * (h.to_bits() as i128);
        let rounded = (p + (3 << 16)).div_euclid(6 << 16);
        Fx::from_bits(saturate_i32(
            (x[i].to_bits() as i64).saturating_add(rounded.clamp(i64::MIN as i128, i64::MAX as i128) as i64),
        ))
    })
}

impl Integrator {
    /// One step of size `h` from `(x, t)` with this scheme.
    #[must_use]
    pub fn step<const N: usize>(self, field: &impl VectorField<N>, x: &[Fx; N], t: Fx, h: Fx) -> [Fx; N] {
        match self {
            Self::Euler => euler_step(field, x, t, h),
            Self::Rk4 => rk4_step(field, x, t, h),
        }
    }
}
