//! Attribute interpolation across a span: depth always screen-linear,
//! varyings perspective-correct, screen-linear or flat.
//!
//! Every interpolated quantity is a [`LinearPlane`] of the triangle,
//! evaluated exactly from the barycentrics at the start of each span and
//! then stepped by one addition per pixel (no per-pixel multiply or
//! division for linear attributes). The arithmetic, which is the definition
//! of fixel's interpolation (every target computes exactly this):
//!
//! - **Depth** ([`DepthPlane`]): an `i64` accumulator with 30 fractional
//!   bits below the 0.32 window depth; `z = acc >> 30`. Vertex depths are
//!   first clamped to `[2^8, 2^32 - 2^8]` (a change of 6e-8), which keeps
//!   the rounding error of the plane (a few units of 2^-32) from ever leaving
//!   [0, 2^32): no per-pixel clamp.
//! - **Linear varyings** ([`LinearVaryings`]): an `i32` accumulator per
//!   varying in block floating point with one exponent per triangle: with
//!   `b` the bit length of the largest vertex value of any varying (raw
//!   16.16), `acc = value * 2^(30 - b)`, so `|acc| < 2^30`; `raw = acc >>
//!   (30 - b)`. Unit-range varyings keep 29 fractional bits (stepping error
//!   over 4096 pixels below 2^-18 of a 16.16 step); a varying 2^k times
//!   smaller than the largest keeps k bits fewer. Linear varyings must stay
//!   below 16384 in magnitude (larger values saturate there).
//! - Both add half a step to the span's start value, so the per-pixel
//!   shift rounds to nearest.
//! - **Perspective-correct varyings** ([`PerspectiveVaryings`], the
//!   default; rasterization rules: "interpolate a/w and 1/w linearly, divide
//!   per pixel") in barycentric form: `b_k = lambda_k q_k` and
//!   `q = sum lambda_k q_k` (with `q_k = 1/w_k`, normalised to 0.30) are
//!   linear in screen space (`i64` accumulators); per pixel one
//!   [`Reciprocal`] of `q` gives the perspective-correct barycentrics
//!   `lambda'_k = b_k / q` by one 64-bit product each, and each varying is
//!   `a_0 + lambda'_1 (a_1 - a_0) + lambda'_2 (a_2 - a_0)`: the same
//!   quotient as `(a/w) / (1/w)`, with every intermediate bounded by the
//!   vertex values.
//!
//! Each mode is a type implementing [`Varyings`], so the span loop is
//! compiled once per mode with nothing but that mode's work in it.

use crate::math::{Fx, Reciprocal};
use crate::setup::triangle::{LinearPlane, BARY_BITS};
use crate::setup::{Barycentrics, TriangleSetup};
use crate::target::Depth;

/// How varyings vary across a primitive.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Hash)]
pub enum Interpolation {
    /// Perspective-correct: linear in eye space (the default).
    #[default]
    Perspective,
    /// Linear in screen space (`noperspective`); cheaper, and the notes'
    /// affine texture distortion.
    Linear,
    /// Constant: the varyings of the provoking vertex.
    Flat,
}

const ONE: i64 = 1 << BARY_BITS;
const HALF: i64 = ONE >> 1;

#[inline(always)]
fn shift_round(v: i64, s: u32) -> i64 {
    crate::math::fixed_point::round_shift(v, s)
}

fn to_fx(v: i64) -> Fx {
    Fx::from_bits(crate::math::fixed_point::saturate_i32(shift_round(v, BARY_BITS)))
}

/// Window depth across the triangle (screen-linear).
#[derive(Clone, Copy, Debug)]
pub(crate) struct DepthPlane(LinearPlane);

impl DepthPlane {
    pub fn new<const N: usize>(t: &TriangleSetup<N>) -> Self {
        Self(t.plane(t.vertices().map(|p| p.depth.0 as i64)))
    }

    /// The accumulator at barycentrics `l`, rounding bias included.
    #[inline(always)]
    pub fn start(&self, l: (i64, i64)) -> i64 {
        self.0.at(l) + HALF
    }

    /// The per-pixel step.
    #[inline(always)]
    pub fn dx(&self) -> i64 {
        self.0.dx
    }

    /// The depth an accumulator holds.
    #[inline(always)]
    pub fn value(acc: i64) -> Depth {
        Depth((acc >> BARY_BITS) as u32)
    }
}

/// One interpolation mode: how varyings are set up per triangle, started
/// per span, stepped per pixel and read.
pub(crate) trait Varyings<const N: usize>: Sized {
    /// The per-pixel state.
    type Acc: Copy;
    /// The mode's planes for triangle `t`.
    fn new(t: &TriangleSetup<N>) -> Self;
    /// The state at barycentrics `l`.
    fn start(&self, l: (i64, i64)) -> Self::Acc;
    /// One pixel to the right.
    fn step(&self, acc: &mut Self::Acc);
    /// The varyings.
    fn value(&self, acc: &Self::Acc) -> [Fx; N];
    /// `(d/dx, d/dy)` of varying `i` at barycentrics `l`, per pixel.
    fn derivatives(&self, l: (i64, i64), i: usize) -> (Fx, Fx);
}

/// Flat shading: the provoking vertex's varyings everywhere.
#[derive(Clone, Copy, Debug)]
pub(crate) struct FlatVaryings<const N: usize>([Fx; N]);

impl<const N: usize> Varyings<N> for FlatVaryings<N> {
    type Acc = ();
    fn new(t: &TriangleSetup<N>) -> Self {
        Self(*t.flat_varyings())
    }
    #[inline(always)]
    fn start(&self, _: (i64, i64)) {}
    #[inline(always)]
    fn step(&self, _: &mut ()) {}
    #[inline(always)]
    fn value(&self, _: &()) -> [Fx; N] {
        self.0
    }
    fn derivatives(&self, _: (i64, i64), _: usize) -> (Fx, Fx) {
        (Fx::ZERO, Fx::ZERO)
    }
}

/// Screen-linear varyings with narrow block-floating accumulators sharing
/// one exponent per triangle.
#[derive(Clone, Copy, Debug)]
pub(crate) struct LinearVaryings<const N: usize> {
    planes: [LinearPlane; N],
    /// The planes (30 fractional bits) are shifted right by `down` into the
    /// accumulators...
    down: u32,
    /// ...and the accumulators right by `out = 30 - down` to raw 16.16.
    out: u32,
    dx: [i32; N],
}

impl<const N: usize> Varyings<N> for LinearVaryings<N> {
    type Acc = [i32; N];

    fn new(t: &TriangleSetup<N>) -> Self {
        let v = t.vertices();
        let zero = t.plane([0; 3]);
        let mut planes = [zero; N];
        let mut max = 0u64;
        for (i, p) in planes.iter_mut().enumerate() {
            let a = [0, 1, 2].map(|k| v[k].varyings[i].to_bits() as i64);
            max = a.iter().fold(max, |m, x| m.max(x.unsigned_abs()));
            *p = t.plane(a);
        }
        // b = bit length of the largest |raw|, in 1..=30 (larger values
        // saturate: the documented range of linear varyings is |v| < 16384).
        let down = (64 - max.leading_zeros()).clamp(1, 30);
        let mut dx = [0; N];
        for (d, p) in dx.iter_mut().zip(planes.iter()) {
            *d = shift_round(p.dx, down).clamp(i32::MIN as i64, i32::MAX as i64) as i32;
        }
        Self { planes, down, out: 30 - down, dx }
    }

    #[inline(always)]
    fn start(&self, l: (i64, i64)) -> [i32; N] {
        let half = if self.out > 0 { 1i64 << (self.out - 1) } else { 0 };
        let mut acc = [0; N];
        for (a, p) in acc.iter_mut().zip(self.planes.iter()) {
            *a = (shift_round(p.at(l), self.down) + half).clamp(i32::MIN as i64, i32::MAX as i64) as i32;
        }
        acc
    }

    #[inline(always)]
    fn step(&self, acc: &mut [i32; N]) {
        for (a, d) in acc.iter_mut().zip(self.dx.iter()) {
            *a = a.wrapping_add(*d);
        }
    }

    #[inline(always)]
    fn value(&self, acc: &[i32; N]) -> [Fx; N] {
        acc.map(|a| Fx::from_bits(a >> self.out))
    }

    fn derivatives(&self, _: (i64, i64), i: usize) -> (Fx, Fx) {
        self.planes.get(i).map_or((Fx::ZERO, Fx::ZERO), |p| (to_fx(p.dx), to_fx(p.dy)))
    }
}

/// Perspective-correct varyings via perspective-correct barycentrics.
#[derive(Clone, Copy, Debug)]
pub(crate) struct PerspectiveVaryings<const N: usize> {
    /// `b1`, `b2`, `q`.
    planes: [LinearPlane; 3],
    a0: [i64; N],
    d1: [i64; N],
    d2: [i64; N],
}

impl<const N: usize> PerspectiveVaryings<N> {
    /// `(lambda'_1, lambda'_2)` in 0.30 from the accumulators.
    #[inline(always)]
    fn lambdas(acc: &[i64; 3]) -> (i64, i64) {
        let q = (acc[2] >> BARY_BITS).max(1) as u64;
        let r = Reciprocal::of(q).unwrap_or(Reciprocal::ONE);
        // b < 2^31 and the mantissa <= 2^32: the product fits a u64.
        let s = r.shift() - BARY_BITS;
        let div = |b: i64| -> i64 {
            let b = (b >> BARY_BITS).max(0) as u64;
            if s >= 64 {
                0
            } else {
                ((b * r.mantissa()) >> s) as i64
            }
        };
        (div(acc[0]), div(acc[1]))
    }
}

impl<const N: usize> Varyings<N> for PerspectiveVaryings<N> {
    type Acc = [i64; 3];

    fn new(t: &TriangleSetup<N>) -> Self {
        let v = t.vertices();
        let q = t.inv_w_normalised();
        let planes = [t.plane([0, q[1], 0]), t.plane([0, 0, q[2]]), t.plane(q)];
        let (mut a0, mut d1, mut d2) = ([0; N], [0; N], [0; N]);
        for i in 0..N {
            let raw = |k: usize| v[k].varyings[i].to_bits() as i64;
            a0[i] = raw(0);
            d1[i] = raw(1) - a0[i];
            d2[i] = raw(2) - a0[i];
        }
        Self { planes, a0, d1, d2 }
    }

    #[inline(always)]
    fn start(&self, l: (i64, i64)) -> [i64; 3] {
        self.planes.map(|p| p.at(l))
    }

    #[inline(always)]
    fn step(&self, acc: &mut [i64; 3]) {
        for (a, p) in acc.iter_mut().zip(self.planes.iter()) {
            *a = a.wrapping_add(p.dx);
        }
    }

    #[inline(always)]
    fn value(&self, acc: &[i64; 3]) -> [Fx; N] {
        let mut out = [Fx::ZERO; N];
        if N == 0 {
            return out;
        }
        let (l1, l2) = Self::lambdas(acc);
        for (i, o) in out.iter_mut().enumerate() {
            let off = l1.wrapping_mul(self.d1[i]).wrapping_add(l2.wrapping_mul(self.d2[i]));
            let v = self.a0[i] + ((off + HALF) >> BARY_BITS);
            *o = Fx::from_bits(v.clamp(i32::MIN as i64, i32::MAX as i64) as i32);
        }
        out
    }

    fn derivatives(&self, l: (i64, i64), i: usize) -> (Fx, Fx) {
        if i >= N {
            return (Fx::ZERO, Fx::ZERO);
        }
        // lambda'_k = B_k / Q with B_k, Q linear:
        // d lambda'_k = (dB_k Q - B_k dQ) / Q^2, then
        // dv = d1 d lambda'_1 + d2 d lambda'_2.
        let b = [self.planes[0].at(l), self.planes[1].at(l)];
        let q = self.planes[2].at(l).max(1) as i128;
        let d = |k: usize, dx: bool| -> i64 {
            let p = &self.planes;
            let (db, dq) = if dx { (p[k].dx, p[2].dx) } else { (p[k].dy, p[2].dy) };
            let num = db as i128 * q - b[k] as i128 * dq as i128;
            crate::math::wide::div_shift_round(num, q * q, BARY_BITS).map_or(0, crate::math::wide::saturate_i64)
        };
        let dv = |dx: bool| {
            let v = (d(0, dx) as i128 * self.d1[i] as i128 + d(1, dx) as i128 * self.d2[i] as i128) >> BARY_BITS;
            Fx::from_bits(crate::math::fixed_point::saturate_i32(crate::math::wide::saturate_i64(v)))
        };
        (dv(true), dv(false))
    }
}

/// Derivatives of a triangle's varyings at any pixel, for fragments.
pub(crate) trait Derivatives<const N: usize> {
    /// `(d/dx, d/dy)` of varying `i` at pixel `(x, y)`.
    fn at(&self, x: i32, y: i32, i: usize) -> (Fx, Fx);
}

/// A mode's planes with the triangle's barycentrics.
pub(crate) struct WithBarycentrics<'a, V> {
    pub bary: &'a Barycentrics,
    pub varyings: &'a V,
}

impl<const N: usize, V: Varyings<N>> Derivatives<N> for WithBarycentrics<'_, V> {
    fn at(&self, x: i32, y: i32, i: usize) -> (Fx, Fx) {
        self.varyings.derivatives(self.bary.at(x, y), i)
    }
}
