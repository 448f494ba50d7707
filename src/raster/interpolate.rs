//! Attribute interpolation across a span: depth always screen-linear,
//! varyings perspective-correct, screen-linear or flat.
//!
//! Every interpolated quantity is a [`LinearPlane`] of the triangle,
//! evaluated exactly from the barycentrics at the start of each span and
//! then stepped by one addition per pixel (no per-pixel multiply or
//! division for linear attributes). The arithmetic, which is the definition
//! of fixel's interpolation (every target computes exactly this):
//!
//! - **Depth** ([`DepthPlane`], [`DepthAcc`]): for 32-bit depth buffers an
//!   `i64` accumulator with 30 fractional bits below the 0.32 window depth,
//!   `z = acc >> 30`; for 16-bit buffers the 0.32 depth itself in a `u32`,
//!   stepped by the rounded per-pixel change. Vertex depths are first
//!   clamped to `[2^15, 2^32 - 2^15]` (a change of 8e-6, below half a step
//!   of a 16-bit buffer), which keeps the rounding drift of either
//!   accumulator from ever leaving [0, 2^32): no per-pixel clamp.
//! - **Linear varyings** ([`LinearVaryings`]): an `i32` accumulator per
//!   varying in block floating point with one exponent per triangle: with
//!   `b` the bit length of the largest vertex value of any varying (raw
//!   16.16), `acc = value * 2^(30 - b)`, so `|acc| < 2^30`; `raw = acc >>
//!   (30 - b)`. Unit-range varyings keep 29 fractional bits (stepping error
//!   over 4096 pixels below 2^-18 of a 16.16 step); a varying 2^k times
//!   smaller than the largest keeps k bits fewer. Linear varyings must stay
//!   below 16384 in magnitude (larger values saturate there). 64-bit
//!   targets step the same accumulators shifted into the high half of an
//!   `i64` (`LinearAcc`), which reads them with a constant shift.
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
//!   vertex values. On 32-bit cores with a long multiply, a triangle whose
//!   pixels are proven to pass the divide's range tests
//!   (`PerspectiveVaryings::in_range`: vertex `w` within a ratio of 32 to
//!   64, values in `[-4096, 4096)`, no sliver thinner than about 1/8
//!   pixel) reads its pixels without them.
//!
//! - **Span-subdivided perspective** ([`SubdividedVaryings`]) does that
//!   divide only at the first pixel of every run of `every` pixels and at
//!   the span's last pixel, and steps each varying linearly in between
//!   (one addition per varying and pixel, with 16 bits below the raw
//!   value and the step rounded towards zero: the classic
//!   software-renderer trade-off). Both ends of a run are exact, so
//!   the error is that of linear interpolation of the hyperbola `f = B / Q`
//!   between two exact samples `n <= every` pixels apart: `|err| <= n^2 / 8
//!   max |f''|`, and with `f'' = -2 (Q'/Q) f'` (`B`, `Q` affine in x,
//!   `Q = 1/w`),
//!
//!   ```text
//!   |v_subdivided - v_perspective| <= every^2 / 4 * max |w_x / w| * max |v_x|  (+ 2 steps)
//!   ```
//!
//!   over the run, where `w_x / w` is the relative change of clip `w` from
//!   one pixel to the next and `v_x` the perspective-correct varying's
//!   change per pixel; the 2 steps are the rounding of either result.
//!   Pixels at the start of a run (and at the end of a span) are
//!   bit-identical to the perspective mode.
//!
//! Each mode is a type implementing [`Varyings`], so the span loop is
//! compiled once per mode with nothing but that mode's work in it.

use crate::math::{Fx, Reciprocal};
use crate::setup::triangle::{LinearPlane, PixelOffset, BARY_BITS};
use crate::setup::{Barycentrics, TriangleSetup};
use crate::target::Depth;

/// How varyings vary across a primitive.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Hash)]
pub enum Interpolation {
    /// Perspective-correct: linear in eye space (the default).
    #[default]
    Perspective,
    /// Perspective-correct at the first pixel of every run of `every`
    /// pixels of a span and at the span's last pixel, linear in screen space
    /// in between: one division per `every` pixels instead of one per pixel.
    ///
    /// Error bound (linear interpolation of the hyperbola `B/Q` between
    /// two exact samples at most `every` pixels apart, lecture 8):
    ///
    /// ```text
    /// |v - v_perspective| <= every^2 / 4 * max |w_x / w| * max |v_x|  (+ 2 steps)
    /// ```
    ///
    /// with the maxima over the run, `w_x / w` the relative change of clip
    /// `w` per pixel and `v_x` the varying's change per pixel. Run starts
    /// and span ends are bit-identical to [`Interpolation::Perspective`];
    /// `every` of 0 or 1 is that mode; 8 or 16 are the usual choices.
    /// Derivatives are those of the exact perspective-correct varyings.
    Subdivided {
        /// Pixels between exact divides (1..=65535).
        every: u16,
    },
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

/// `(x >> s) as i32` for `s < 32` (the accumulators' `down` is in
/// [1, 30]): bits `s..s + 32` of `x`, the same for the arithmetic and the
/// logical shift, which on a 32-bit core is two word shifts and an or with
/// no test for `s >= 32`.
#[inline(always)]
#[cfg_attr(target_pointer_width = "64", allow(dead_code))]
fn low_word_of_shift(x: i64, s: u32) -> i32 {
    ((x as u64) >> (s & 31)) as u32 as i32
}

/// The reciprocal of `max(q, 1)` by `q`'s high word first, for 32-bit
/// targets: one test of it takes the 32-bit path, where a maximum of the
/// `i64` and its conversion took about fifteen conditional instructions a
/// pixel on the M4. The same value as `Reciprocal::of(max(q, 1))` (tested).
#[inline(always)]
#[cfg_attr(target_pointer_width = "64", allow(dead_code))]
fn reciprocal_high_word_first(q: i64) -> Option<Reciprocal> {
    if (q as u64) >> 32 == 0 {
        Reciprocal::of_u32((q as u32).max(1))
    } else if q < 0 {
        Reciprocal::of_u32(1)
    } else {
        Reciprocal::of(q as u64)
    }
}

fn to_fx(v: i64) -> Fx {
    Fx::from_bits(crate::math::fixed_point::saturate_i32(shift_round(v, BARY_BITS)))
}

/// Where a plane is evaluated: at barycentrics `(l1, l2)` (any point,
/// e.g. a sub-pixel sample) or at a pixel by its [`PixelOffset`] from the
/// triangle's origin (two small products); both give the same value at a
/// pixel centre.
pub(crate) trait PlanePoint: Copy {
    /// The plane's accumulator here.
    fn eval(self, p: &LinearPlane) -> i64;
}

impl PlanePoint for (i64, i64) {
    #[inline(always)]
    fn eval(self, p: &LinearPlane) -> i64 {
        p.at(self)
    }
}

impl PlanePoint for PixelOffset {
    #[inline(always)]
    fn eval(self, p: &LinearPlane) -> i64 {
        p.at_offset(self)
    }
}

/// Window depth across the triangle (screen-linear).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub(crate) struct DepthPlane(LinearPlane);

impl DepthPlane {
    /// The depth plane of `t`. Inline where the depth is constant (a
    /// flat shape: `plane` of three equal values, without its products),
    /// so that case is no call: on the Cortex-M4 the call was about 20
    /// instructions of many-small's triangles.
    #[inline(always)]
    pub fn new<const N: usize>(t: &TriangleSetup<N>) -> Self {
        if t.has_constant_depth() {
            return Self(LinearPlane::constant(t.vertices()[0].depth.0 as i64));
        }
        Self::sloped(t)
    }

    /// [`new`](Self::new) for a depth that is not constant.
    #[inline(never)]
    fn sloped<const N: usize>(t: &TriangleSetup<N>) -> Self {
        Self(t.plane(t.vertices().map(|p| p.depth.0 as i64)))
    }

    /// The depth accumulator every pixel starts a span with when the plane
    /// is constant over the pixels (both steps zero: a flat shape at one
    /// depth), so a span start needs no products; `None` otherwise. The
    /// same as [`DepthAcc::start`] at any pixel: its products by the steps
    /// are zero.
    #[inline(always)]
    pub fn constant_start<Z: DepthAcc>(&self) -> Option<Z> {
        self.0.is_constant().then(|| Z::start(self, PixelOffset(0, 0)))
    }
}

/// The window depth at a pixel, stepped along a span: the plane's value at
/// the span's first pixel, then one addition per pixel.
pub(crate) trait DepthAcc: Copy {
    /// The accumulator at `l`, rounding bias included.
    fn start(p: &DepthPlane, l: impl PlanePoint) -> Self;
    /// The per-pixel step.
    fn dx(p: &DepthPlane) -> Self;
    /// One pixel to the right.
    fn step(&mut self, dx: Self);
    /// One pixel to the left: undoes [`step`](Self::step) exactly.
    fn step_back(&mut self, dx: Self);
    /// `k` pixels to the right: `k` [`step`](Self::step)s, exactly.
    fn step_by(self, dx: Self, k: u32) -> Self;
    /// The depth it holds.
    fn depth(self) -> Depth;
}

/// For 32-bit depth buffers: 30 fractional bits below the 0.32 depth in an
/// `i64` (see the [module docs](self)).
impl DepthAcc for i64 {
    #[inline(always)]
    fn start(p: &DepthPlane, l: impl PlanePoint) -> Self {
        l.eval(&p.0) + HALF
    }
    #[inline(always)]
    fn dx(p: &DepthPlane) -> Self {
        p.0.dx
    }
    #[inline(always)]
    fn step(&mut self, dx: Self) {
        *self = self.wrapping_add(dx);
    }
    #[inline(always)]
    fn step_back(&mut self, dx: Self) {
        *self = self.wrapping_sub(dx);
    }
    #[inline(always)]
    fn step_by(self, dx: Self, k: u32) -> Self {
        self.wrapping_add(dx.wrapping_mul(k as i64))
    }
    #[inline(always)]
    fn depth(self) -> Depth {
        Depth((self >> BARY_BITS) as u32)
    }
}

/// For depth buffers of 16 bits or fewer: the 0.32 depth itself in a `u32`,
/// start and step rounded to nearest. The step's rounding drifts by at most
/// half a unit of 2^-32 per pixel, 2^14 units over the longest span
/// (2^15 pixels), inside the vertex depth margin of 2^15
/// ([`DEPTH_MARGIN`](crate::setup::triangle::DEPTH_MARGIN)), so the
/// accumulator never wraps, and far below the 2^16 units of one stored
/// step.
impl DepthAcc for u32 {
    #[inline(always)]
    fn start(p: &DepthPlane, l: impl PlanePoint) -> Self {
        ((l.eval(&p.0) + HALF) >> BARY_BITS) as u32
    }
    #[inline(always)]
    fn dx(p: &DepthPlane) -> Self {
        shift_round(p.0.dx, BARY_BITS) as i32 as u32
    }
    #[inline(always)]
    fn step(&mut self, dx: Self) {
        *self = self.wrapping_add(dx);
    }
    #[inline(always)]
    fn step_back(&mut self, dx: Self) {
        *self = self.wrapping_sub(dx);
    }
    #[inline(always)]
    fn step_by(self, dx: Self, k: u32) -> Self {
        self.wrapping_add(dx.wrapping_mul(k))
    }
    #[inline(always)]
    fn depth(self) -> Depth {
        Depth(self)
    }
}

/// A computation over one triangle that needs its interpolation mode as a
/// type (a span loop): [`Interpolation::dispatch`] runs it with the mode's
/// [`Varyings`], so every loop sees the same modes.
pub(crate) trait WithVaryings<const N: usize> {
    /// What the computation returns.
    type Output;
    /// Runs with the triangle's varyings.
    fn run<V: Varyings<N>>(self, varyings: &V) -> Self::Output;
}

impl Interpolation {
    /// Runs `f` with the [`Varyings`] of this mode for triangle `t` (modes
    /// that need varyings fall back to flat when there are none).
    #[inline(always)]
    pub(crate) fn dispatch<const N: usize, F: WithVaryings<N>>(self, t: &TriangleSetup<N>, f: F) -> F::Output {
        match self {
            Interpolation::Perspective | Interpolation::Subdivided { every: 0 | 1 } if N > 0 => {
                f.run(&PerspectiveVaryings::new(t))
            }
            Interpolation::Subdivided { every } if N > 0 => f.run(&SubdividedVaryings::new(t, every)),
            Interpolation::Linear => f.run(&LinearVaryings::new(t)),
            // Flat is linear interpolation of the provoking vertex's values
            // at all three vertices: exactly those values everywhere, with
            // no span loop of its own (one copy fewer per shader).
            _ => f.run(&LinearVaryings::flat(t)),
        }
    }
}

/// One interpolation mode: how varyings are set up per triangle, started
/// per span, stepped per pixel and read. Each mode's planes come from an
/// inherent `new(&TriangleSetup)`.
pub(crate) trait Varyings<const N: usize>: Sized {
    /// The per-pixel state.
    type Acc: Copy;
    /// Whether the mode is [`Interpolation::Perspective`].
    const PERSPECTIVE: bool = false;
    /// The state at `l`.
    fn start(&self, l: impl PlanePoint) -> Self::Acc;
    /// The state at `l`, the first pixel of a span of `len` pixels (modes
    /// that look ahead along the span use `len`; the others are
    /// [`start`](Self::start)).
    #[inline(always)]
    fn start_span(&self, l: impl PlanePoint, len: u32) -> Self::Acc {
        let _ = len;
        self.start(l)
    }
    /// One pixel to the right.
    fn step(&self, acc: &mut Self::Acc);
    /// The varyings.
    fn value(&self, acc: &Self::Acc) -> [Fx; N];
    /// [`value`](Self::value) at the centre of a pixel inside the
    /// triangle, reached by [`step`](Self::step)s from a span's start: what
    /// the span loops read. The same value; a mode may leave out tests
    /// that such pixels are proven to pass (the default is `value`).
    #[inline(always)]
    fn value_inside(&self, acc: &Self::Acc) -> [Fx; N] {
        self.value(acc)
    }
    /// `bounds` on the varyings (raw 16.16, inclusive; `None`: any) as bounds on this
    /// mode's accumulators, for [`span_within`](Self::span_within) (once
    /// per triangle).
    #[inline(always)]
    fn acc_bounds(&self, bounds: &[Option<(i32, i32)>; N]) -> AccBounds<N> {
        AccBounds(*bounds)
    }
    /// Whether on every pixel of the span of `len` pixels starting at `acc`
    /// each varying lies within the bounds `b` came from; `false` (the
    /// default) where the mode cannot tell from the span's ends.
    #[inline(always)]
    fn span_within(&self, acc: &Self::Acc, len: u32, b: &AccBounds<N>, count: usize) -> bool {
        let _ = (acc, len, b, count);
        false
    }
    /// Bounds on the raw value of each varying at every pixel of every
    /// span of `t`, from which [`span_within`](Self::span_within) and
    /// [`floor_accumulators`](Self::floor_accumulators) need not test the
    /// spans (once per triangle); `None` (the default) where the mode
    /// cannot bound them.
    #[inline(always)]
    fn raw_range(&self, t: &TriangleSetup<N>) -> Option<RawRange<N>> {
        let _ = t;
        None
    }
    /// The form of [`floor_accumulators`](Self::floor_accumulators) for
    /// varyings 0..3 whose floors are read in `bits` bits (once per
    /// triangle); `None` (the default) where the mode has no such form, or
    /// where this triangle's accumulators carry too many fractional bits.
    #[inline(always)]
    fn floor_steps(&self, bits: [u32; 3]) -> Option<FloorSteps> {
        let _ = bits;
        None
    }
    /// Varyings 0..3 of the span of `len` pixels starting at `acc` as
    /// `u32`s holding each floor in its top `bits_i` bits, stepped by
    /// [`FloorSteps::dx`]; `None` unless every pixel of the span has each
    /// floor in `[0, 2^bits_i)`, where that form is exact; with `proven`
    /// (the triangle's [`raw_range`](Self::raw_range) shows it,
    /// [`RawRange::floors_fit`]) that is known, and not tested. Called only
    /// with steps from [`floor_steps`](Self::floor_steps).
    #[inline(always)]
    fn floor_accumulators(&self, acc: &Self::Acc, len: u32, steps: &FloorSteps, proven: bool) -> Option<[u32; 3]> {
        let _ = (acc, len, steps, proven);
        None
    }
    /// `(d/dx, d/dy)` of varying `i` at barycentrics `l`, per pixel.
    fn derivatives(&self, l: (i64, i64), i: usize) -> (Fx, Fx);
    /// [`derivatives`](Self::derivatives) of the varyings `idx` into `out`
    /// (as many as the shorter of the two); modes with a per-pixel divide
    /// share it between them.
    fn derivatives_of(&self, l: (i64, i64), idx: &[usize], out: &mut [(Fx, Fx)]) {
        for (o, &i) in out.iter_mut().zip(idx) {
            *o = self.derivatives(l, i);
        }
    }
    /// `(d/dx, d/dy)` of varying `i` interpolated linearly in screen space
    /// through the three vertex values: one value per triangle (equal to
    /// [`derivatives`](Self::derivatives) in the linear mode, zero in the
    /// flat one).
    fn affine_derivatives(&self, bary: &Barycentrics, i: usize) -> (Fx, Fx);
}

/// A triangle's form of [`Varyings::floor_accumulators`].
#[derive(Clone, Copy, Debug)]
pub(crate) struct FloorSteps {
    /// The left shift from the mode's accumulators.
    shift: [u32; 3],
    /// The largest accumulator whose floor fits the bits.
    limit: [u32; 3],
    /// The per-pixel steps of the floor accumulators (modulo 2^32).
    pub dx: [u32; 3],
}

/// Bounds on a [`Varyings`] mode's accumulators, from bounds on the
/// varyings ([`Varyings::acc_bounds`]).
#[derive(Clone, Copy, Debug)]
pub(crate) struct AccBounds<const N: usize>([Option<(i32, i32)>; N]);

/// Inclusive bounds `[lo, hi]` on the raw (16.16) value of each varying of
/// a triangle over all its pixels ([`Varyings::raw_range`]).
#[derive(Clone, Copy, Debug)]
pub(crate) struct RawRange<const N: usize>([(i64, i64); N]);

impl<const N: usize> RawRange<N> {
    /// Whether the first `count` varyings (all from `N` on) stay within
    /// `bounds` (raw, inclusive; `None`: any), as
    /// [`Varyings::span_within`] asks of each span.
    #[inline(always)]
    pub fn within(&self, bounds: &[Option<(i32, i32)>; N], count: usize) -> bool {
        let inside = |(&(lo, hi), b): (&(i64, i64), &Option<(i32, i32)>)| match *b {
            Some((b_lo, b_hi)) => b_lo as i64 <= lo && hi <= b_hi as i64,
            None => true,
        };
        // As in `span_within`: `take` only below `N` (it kept the loop).
        let mut all = self.0.iter().zip(bounds);
        if count < N {
            all.take(count).all(inside)
        } else {
            all.all(inside)
        }
    }

    /// Whether varyings 0..3 have their floors in `[0, 2^bits_i)`, as
    /// [`Varyings::floor_accumulators`] asks of each span.
    #[inline(always)]
    pub fn floors_fit(&self, bits: [u32; 3]) -> bool {
        N >= 3 && self.0.iter().zip(bits).all(|(&(lo, hi), b)| lo >= 0 && hi < 1i64 << (16 + b.min(40)))
    }
}

/// How far (in accumulator units) a [`LinearVaryings`] accumulator of a
/// triangle with
/// [`has_small_barycentric_error`](TriangleSetup::has_small_barycentric_error)
/// may lie from its vertex values' range: `2 + (w + 1) / 2 + 4 e` for a box
/// width `w <= 2^11` and barycentric error `e <=`
/// [`Barycentrics::SMALL_ERROR`] (see [`LinearVaryings::raw_range`]).
const ACC_MARGIN: i64 = 2 + ((1 << 11) + 1) / 2 + 4 * Barycentrics::SMALL_ERROR as i64;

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
    /// `2^(down - 1) + 2^(out - 1) 2^down`: the plane's rounding to the
    /// accumulator and the accumulator's rounding to 16.16 in one addition,
    /// `start = (plane + bias) >> down` (floor of floors is the floor).
    bias: i64,
    /// Whether a varying is beyond the documented range (|raw| >= 2^30), so
    /// the accumulators saturate.
    saturate: bool,
    /// The per-pixel steps of the `i32` accumulators.
    dx: [i32; N],
    /// The steps as [`LinearAcc`]s (on 32-bit targets `dx` itself).
    #[cfg(target_pointer_width = "64")]
    dx_acc: [LinearAcc; N],
}

/// A linear varying's accumulator as the span loop steps it. On 32-bit
/// targets the `i32` block-floating accumulator `acc` itself, read as
/// `acc >> out`. On 64-bit targets `acc 2^(32 - out)` in an `i64`, read as
/// its high half (`>> 32`): a constant shift, where `>> out` took a register
/// for the shift count and a move per varying on x86-64.
///
/// The two are the same values: with `out = 0` (every varying beyond the
/// documented range has it) the `i64` is the `i32` in the high half, and
/// wraps with it; with `out > 0` the `i32` accumulator of a span inside the
/// triangle stays below 2^31 in magnitude (see [`LinearVaryings::start`]),
/// so neither wraps, and `floor(acc 2^(32 - out) / 2^32) = acc >> out`.
#[cfg(target_pointer_width = "64")]
type LinearAcc = i64;
/// See the 64-bit definition.
#[cfg(not(target_pointer_width = "64"))]
type LinearAcc = i32;

impl<const N: usize> LinearVaryings<N> {
    /// The planes of `t`'s varyings and their shared exponent.
    pub fn new(t: &TriangleSetup<N>) -> Self {
        let v = t.vertices();
        let raw = |i: usize| [0, 1, 2].map(|k| v[k].varyings[i].to_bits());
        // The bits of every |raw| or-ed in 32 bits (raw values are i32): its
        // bit length is that of the largest (all `with_planes` needs), one
        // instruction per value where a maximum took two.
        let mut max = 0u32;
        let mut plane = |i: usize| {
            let raw = raw(i);
            max = raw.iter().fold(max, |m, x| m | x.unsigned_abs());
            t.plane(raw.map(i64::from))
        };
        let planes = if cfg!(target_pointer_width = "64") {
            // Copies of a zero plane, overwritten: on x86-64 a few stores,
            // and the loop inlines (built in place, the closure stayed out
            // of line: +1 % on the host's Gouraud sphere).
            let mut planes = [t.plane([0; 3]); N];
            for (i, p) in planes.iter_mut().enumerate() {
                *p = plane(i);
            }
            planes
        } else {
            // Built in place: on Cortex-M the zero copies were a memclr
            // call per triangle (measured: -1.8 % on the M4's sphere).
            core::array::from_fn(plane)
        };
        Self::with_planes(planes, max as u64)
    }

    /// Flat shading: constant planes of the provoking vertex's varyings.
    /// Every pixel reads them back exactly: the start is `a 2^out + 2^(out -
    /// 1)` (the bias below 2^down adds nothing under the floor), the step 0,
    /// and the value `acc >> out = a`.
    pub fn flat(t: &TriangleSetup<N>) -> Self {
        let flat = t.flat_varyings();
        let planes = flat.map(|v| LinearPlane::constant(v.to_bits() as i64));
        // As in `new`: the or of the magnitudes has the largest one's bit length.
        let max = flat.iter().fold(0u32, |m, v| m | v.to_bits().unsigned_abs()) as u64;
        Self::with_planes(planes, max)
    }

    /// The accumulators' exponent and steps for `planes`, whose raw vertex
    /// values have bit lengths at most that of `max`.
    #[inline(always)]
    fn with_planes(planes: [LinearPlane; N], max: u64) -> Self {
        // b = bit length of the largest |raw|, in 1..=30 (larger values
        // saturate: the documented range of linear varyings is |v| < 16384).
        let bits = 64 - max.leading_zeros();
        let down = bits.clamp(1, 30);
        let out = 30 - down;
        let mut dx = [0; N];
        for (d, p) in dx.iter_mut().zip(planes.iter()) {
            *d = crate::math::fixed_point::saturate_i32(shift_round(p.dx, down));
        }
        let half = if out > 0 { 1i64 << (out - 1) } else { 0 };
        let bias = (1i64 << (down - 1)) + (half << down);
        Self {
            planes,
            down,
            out,
            bias,
            saturate: bits > 30,
            dx,
            #[cfg(target_pointer_width = "64")]
            dx_acc: dx.map(|d| (d as i64) << (32 - out)),
        }
    }

    /// An `i32` accumulator as a 64-bit [`LinearAcc`].
    #[cfg(target_pointer_width = "64")]
    #[inline(always)]
    fn widen(&self, a: i32) -> LinearAcc {
        (a as i64) << (32 - self.out)
    }

    /// The `i32` accumulator of a [`LinearAcc`] (exact: `widen`'s low bits
    /// stay zero under the steps).
    #[inline(always)]
    fn narrow(&self, a: LinearAcc) -> i32 {
        #[cfg(target_pointer_width = "64")]
        return (a >> (32 - self.out)) as i32;
        #[cfg(not(target_pointer_width = "64"))]
        return a;
    }

    /// The per-pixel steps of the [`LinearAcc`]s.
    #[inline(always)]
    fn acc_steps(&self) -> &[LinearAcc; N] {
        #[cfg(target_pointer_width = "64")]
        return &self.dx_acc;
        #[cfg(not(target_pointer_width = "64"))]
        return &self.dx;
    }

    /// The raw 16.16 value of a [`LinearAcc`]: `acc >> out`.
    #[inline(always)]
    fn read(&self, a: LinearAcc) -> i32 {
        #[cfg(target_pointer_width = "64")]
        return (a >> 32) as i32;
        #[cfg(not(target_pointer_width = "64"))]
        return a >> self.out;
    }

    /// [`Varyings::start`] for varyings beyond the documented range, each
    /// accumulator clamped to `i32`: the out-of-line branch of 64-bit
    /// targets (see `start`). Returned narrow, and widened by the caller:
    /// up to four `i32`s come back in registers, where the `i64`s came
    /// back through the caller's accumulators in memory, which the span
    /// loop then reloaded with a store-forwarding stall (11 % of the host
    /// sphere's floor-form spans in `perf`).
    #[cfg(target_pointer_width = "64")]
    #[cold]
    #[inline(never)]
    fn start_saturating(&self, l: impl PlanePoint) -> [i32; N] {
        let mut acc = [0; N];
        for (a, p) in acc.iter_mut().zip(self.planes.iter()) {
            let v = l.eval(p).wrapping_add(self.bias) >> self.down;
            *a = crate::math::fixed_point::saturate_i32(v);
        }
        acc
    }
}

impl<const N: usize> Varyings<N> for LinearVaryings<N> {
    type Acc = [LinearAcc; N];

    #[inline(always)]
    fn start(&self, l: impl PlanePoint) -> [LinearAcc; N] {
        // Inside the triangle a plane of raw values below 2^b is below
        // 2^(b + 30) (b <= 30 unless saturating), so the sum stays in i64
        // and the shifted value below 2^30 + 2^29: it fits i32.
        //
        // On 64-bit targets a branch per span to the out-of-line clamps
        // (computed and discarded, they were 21 of a Gouraud span's 173
        // instructions on the host). On Cortex-M the clamps stay inline: the
        // branch cost the M4's fill loop a register (+4 %).
        #[cfg(target_pointer_width = "64")]
        if N > 0 && self.saturate {
            return self.start_saturating(l).map(|a| self.widen(a));
        }
        let mut acc = [0; N];
        for (a, p) in acc.iter_mut().zip(self.planes.iter()) {
            // At a span's first pixel on 32-bit targets `eval` is
            // `at_offset`'s unsigned form, two multiplies a product where
            // the signed one took three. (It once cost the M4's fill loop a
            // register, +7 %, when the floor form's loop was inline; since
            // it is out of line the unsigned form saves about 15
            // instructions a span: gouraud-mesh -1.1 %.)
            let x = l.eval(p).wrapping_add(self.bias);
            // 64-bit: `(x >> down) 2^(32 - out)` with `32 - out = down + 2`
            // is `x` with its low `down` bits cleared, times 4 (the `i32`
            // accumulator fits, so nothing is truncated).
            #[cfg(target_pointer_width = "64")]
            {
                *a = (x & (-1i64 << self.down)) << 2;
            }
            // 32-bit: in range, only the low word of `x >> down` is kept
            // (three instructions where the 64-bit shift took eight on the
            // M4: gouraud-mesh -1 %).
            #[cfg(not(target_pointer_width = "64"))]
            {
                let low = low_word_of_shift(x, self.down);
                *a = if self.saturate { crate::math::fixed_point::saturate_i32(x >> self.down) } else { low };
            }
        }
        acc
    }

    #[inline(always)]
    fn step(&self, acc: &mut [LinearAcc; N]) {
        for (a, d) in acc.iter_mut().zip(self.acc_steps()) {
            *a = a.wrapping_add(*d);
        }
    }

    #[inline(always)]
    fn value(&self, acc: &[LinearAcc; N]) -> [Fx; N] {
        acc.map(|a| Fx::from_bits(self.read(a)))
    }

    /// The value `acc >> out` lies in `[lo, hi]` exactly when `acc` lies in
    /// `[lo 2^out, (hi + 1) 2^out - 1]`; clamped to the `i32` range, which
    /// the accumulators then provably never leave (below).
    #[inline(always)]
    fn acc_bounds(&self, bounds: &[Option<(i32, i32)>; N]) -> AccBounds<N> {
        let to_i32 = |v: i64| v.clamp(i32::MIN as i64, i32::MAX as i64) as i32;
        // out <= 29: no shift overflows an i64.
        AccBounds(
            bounds.map(|b| {
                b.map(|(lo, hi)| (to_i32((lo as i64) << self.out), to_i32(((hi as i64 + 1) << self.out) - 1)))
            }),
        )
    }

    /// Pixel `k` of the span holds `acc + k dx` exactly as long as that
    /// stays in the `i32` range (the steps wrap only outside it), and
    /// `acc + k dx` is monotone in `k`: both ends within the (`i32`) bounds,
    /// every pixel is. With `len <= 2^16` and `|dx| <= 2^31` the `i64`
    /// product is exact.
    #[inline(always)]
    fn span_within(&self, acc: &[LinearAcc; N], len: u32, b: &AccBounds<N>, count: usize) -> bool {
        if len > 1 << 16 {
            return false;
        }
        let steps = len.saturating_sub(1) as i64;
        let within = |((&a, &d), b): ((&LinearAcc, &i32), &Option<(i32, i32)>)| match *b {
            Some((lo, hi)) => {
                let a = self.narrow(a);
                let last = a as i64 + steps * d as i64;
                (lo..=hi).contains(&a) && (lo as i64..=hi as i64).contains(&last)
            }
            None => true,
        };
        // `count` is a constant of the shader. Below N only those varyings
        // are read (the others' span starts stay dead code); at N the plain
        // form, which measured 3-10 % faster than `take(N)` on the host.
        let mut all = acc.iter().zip(&self.dx).zip(&b.0);
        if count < N {
            all.take(count).all(within)
        } else {
            all.all(within)
        }
    }

    /// A raw value `v = acc >> out` has its floor `v >> 16 = acc >> (16 +
    /// out)` in `[0, 2^b)` exactly when `0 <= acc <= 2^(16 + b + out) - 1`
    /// (the `limit`, at most `i32::MAX`), and then in the top `b` bits of
    /// `acc << (16 - b - out)`, below 2^32 (so `out <= 16 - b` is needed).
    /// Shifting is a ring homomorphism modulo 2^32, so the shifted
    /// accumulator stepped by the shifted step is the shifted accumulator at
    /// every pixel, exactly, while the span stays within the limit.
    #[inline(always)]
    fn floor_steps(&self, bits: [u32; 3]) -> Option<FloorSteps> {
        if N < 3 || self.saturate {
            return None;
        }
        let (mut shift, mut limit) = ([0; 3], [0; 3]);
        for i in 0..3 {
            shift[i] = 16u32.checked_sub(bits[i].checked_add(self.out)?)?;
            limit[i] = (u32::MAX >> shift[i]).min(i32::MAX as u32);
        }
        let dx = core::array::from_fn(|i| (self.dx[i] as u32).wrapping_shl(shift[i]));
        Some(FloorSteps { shift, limit, dx })
    }

    /// The accumulator of pixel `k` is `acc + k dx` (the `i32` steps do not
    /// wrap where the true values lie within the limit), monotone in `k`:
    /// with both ends within the limit, every pixel is. With `len <= 2^16`
    /// and `|dx| < 2^31` the `i64` product is exact.
    #[inline(always)]
    fn floor_accumulators(&self, acc: &[LinearAcc; N], len: u32, steps: &FloorSteps, proven: bool) -> Option<[u32; 3]> {
        if N < 3 || (!proven && len > 1 << 16) {
            return None;
        }
        let mut out = [0; 3];
        for (i, o) in out.iter_mut().enumerate() {
            let a = self.narrow(*acc.get(i)?);
            if !proven {
                let end = a as i64 + len.saturating_sub(1) as i64 * self.dx[i] as i64;
                if a as u32 > steps.limit[i] || end as u64 > steps.limit[i] as u64 {
                    return None;
                }
            }
            *o = (a as u32) << steps.shift[i];
        }
        Some(out)
    }

    /// The start of a span is `a_0 = floor((P + bias) / 2^down)` for the
    /// plane's value `P` (units of 2^-30 raw) at its first pixel, and pixel
    /// `k` holds `a_0 + k dx` with `|dx - p.dx / 2^down| <= 1/2`, so within
    /// `(T_k - 1 - k / 2, T_k + k / 2]` of `T_k = (P_k + bias) / 2^down`,
    /// where `P_k` is the plane at that pixel and `k` is below the box's
    /// width. `P_k` is a convex combination of the vertex values `v` (`|v|
    /// < 2^b`), off by at most `e (|v_1 - v_0| + |v_2 - v_0|) < e 2^(b +
    /// 2)` for barycentrics within `e` of their exact values, below `4 e`
    /// in accumulator units (`down >= b`); a vertex value itself is the
    /// accumulator `v 2^out + floor(bias / 2^down)`, with that rounding
    /// below `2^out`. For a triangle with
    /// [`has_small_barycentric_error`](TriangleSetup::has_small_barycentric_error)
    /// every accumulator therefore lies within [`ACC_MARGIN`] of the
    /// vertex values' range (`|v 2^out| < 2^30`, so inside `i32`: none
    /// wraps on the way), and each value read, `a >> out`, within
    /// `(ACC_MARGIN >> out) + 1` of theirs.
    #[inline(always)]
    fn raw_range(&self, t: &TriangleSetup<N>) -> Option<RawRange<N>> {
        if self.saturate || !t.has_small_barycentric_error() {
            return None;
        }
        let margin = (ACC_MARGIN >> self.out) + 1;
        let mut range = [(0, 0); N];
        for ((r, p), &dx) in range.iter_mut().zip(&self.planes).zip(&self.dx) {
            // `dx` rounds `p.dx` unless either saturated.
            if !p.dx_is_exact() || dx == i32::MAX || dx == i32::MIN {
                return None;
            }
            let (lo, hi) = p.vertex_range();
            *r = (lo - margin, hi + margin);
        }
        Some(RawRange(range))
    }

    fn derivatives(&self, _: (i64, i64), i: usize) -> (Fx, Fx) {
        self.planes.get(i).map_or((Fx::ZERO, Fx::ZERO), |p| (to_fx(p.dx), to_fx(p.dy)))
    }

    fn affine_derivatives(&self, _: &Barycentrics, i: usize) -> (Fx, Fx) {
        self.derivatives((0, 0), i)
    }
}

/// Perspective-correct varyings via perspective-correct barycentrics.
#[derive(Clone, Copy, Debug)]
pub(crate) struct PerspectiveVaryings<const N: usize> {
    /// `b1`, `b2`, `q`.
    planes: [LinearPlane; 3],
    /// `a_0 2^30 + 2^29`: each vertex 0 value in the offsets' units with
    /// their rounding bias.
    a0: [i64; N],
    d1: [i64; N],
    d2: [i64; N],
    /// The operands of [`value_narrow`](Self::value_narrow) (32-bit
    /// targets with a 32 x 32 -> 64-bit multiply, and the tests that compare
    /// it with the general form).
    #[cfg(any(test, fixel_narrow_long_multiply))]
    narrow: NarrowOperands<N>,
}

/// The least normalised `1/w` of a triangle whose pixels
/// [`PerspectiveVaryings::in_range`] proves: 2^24. The largest `q_k` is in
/// `[2^29, 2^30]`, so every triangle whose vertices' `w` lie within a
/// ratio of 32 passes, and some up to a ratio of 64.
#[cfg(any(test, fixel_narrow_long_multiply))]
const IN_RANGE_MIN_Q: i64 = 1 << 24;

/// The vertex values (raw 16.16) of a triangle whose pixels
/// [`PerspectiveVaryings::in_range`] proves lie in `[-2^28, 2^28)`
/// (-4096.0 to 4096.0): `raw + 2^28` below `2^29` as a `u32`.
#[cfg(any(test, fixel_narrow_long_multiply))]
const IN_RANGE_RAW_LIMIT: u32 = 1 << 28;

/// A triangle's vertex values as [`PerspectiveVaryings::value_narrow`]
/// reads them.
#[derive(Clone, Copy, Debug)]
#[cfg(any(test, fixel_narrow_long_multiply))]
struct NarrowOperands<const N: usize> {
    /// Every `d1`, `d2` is below 2^29 in magnitude: the triangle's pixels
    /// may take the narrow form.
    fits: bool,
    /// Every pixel inside the triangle is proven to take the narrow form
    /// without its tests ([`PerspectiveVaryings::in_range`]).
    in_range: bool,
    /// `d1`, `d2` and `a_0` as `i32`s (the differences' low words: exact
    /// when `fits`). Kept apart from the `i64` arrays: read from those as
    /// `d as i32`, the compiler multiplied the `i64`s again (measured on the
    /// Cortex-M4: textured-nearest +4 %).
    d1: [i32; N],
    d2: [i32; N],
    a0: [i32; N],
}

#[cfg(any(test, fixel_narrow_long_multiply))]
impl<const N: usize> NarrowOperands<N> {
    /// The varyings `a_0 + round(lambda'_1 d_1 + lambda'_2 d_2)` for
    /// perspective-correct barycentrics `l1, l2` (0.30, below 2^31) in
    /// 32-bit operands: each product one `smull` or `smlal`, the sum one
    /// saturating addition (`value_narrow`'s proof of equality with
    /// `at_lambdas`).
    #[inline(always)]
    fn at_lambdas(&self, l1: i32, l2: i32) -> [Fx; N] {
        use crate::math::wide_mul::widening_mul;
        let mut out = [Fx::ZERO; N];
        for (i, o) in out.iter_mut().enumerate() {
            let off = widening_mul(l1, self.d1[i]) + widening_mul(l2, self.d2[i]) + HALF;
            *o = Fx::from_bits(self.a0[i].saturating_add((off >> BARY_BITS) as i32));
        }
        out
    }
}

impl<const N: usize> PerspectiveVaryings<N> {
    /// The `b1`, `b2`, `q` planes of `t` and its vertex values.
    pub fn new(t: &TriangleSetup<N>) -> Self {
        let v = t.vertices();
        let q = t.inv_w_normalised();
        let planes = [t.plane([0, q[1], 0]), t.plane([0, 0, q[2]]), t.plane(q)];
        let (mut a0, mut d1, mut d2) = ([0; N], [0; N], [0; N]);
        for i in 0..N {
            let raw = |k: usize| v[k].varyings[i].to_bits() as i64;
            a0[i] = (raw(0) << BARY_BITS) + HALF;
            d1[i] = raw(1) - raw(0);
            d2[i] = raw(2) - raw(0);
        }
        #[cfg(any(test, fixel_narrow_long_multiply))]
        let narrow = {
            let small = |d: &[i64; N]| d.iter().all(|&d| d.unsigned_abs() < 1 << 29);
            // Each `raw + 2^28` or-ed in: below 2^29 exactly when all are.
            let biased = v
                .iter()
                .flat_map(|p| p.varyings)
                .fold(0u32, |or, a| or | (a.to_bits() as u32).wrapping_add(IN_RANGE_RAW_LIMIT));
            // The q planes' differences are below 2^31 (31 bits):
            // `steps_exactly` answers for them without comparing the steps
            // (slivers aside).
            let in_range = N > 0
                && biased < 2 * IN_RANGE_RAW_LIMIT
                && q[0].min(q[1]).min(q[2]) >= IN_RANGE_MIN_Q
                && t.has_small_barycentric_error()
                && (t.steps_exactly(31) || planes.iter().all(LinearPlane::dx_is_exact));
            NarrowOperands {
                fits: small(&d1) && small(&d2),
                in_range,
                d1: d1.map(|d| d as i32),
                d2: d2.map(|d| d as i32),
                a0: core::array::from_fn(|i| v[0].varyings[i].to_bits()),
            }
        };
        Self {
            planes,
            a0,
            d1,
            d2,
            #[cfg(any(test, fixel_narrow_long_multiply))]
            narrow,
        }
    }

    /// Whether every pixel inside the triangle is proven to have `q` in
    /// `[2^23, 2^31)`, both `lambda'_k` in `[0, 2^31)` and every varying's
    /// sum inside `i32`, so that [`value_in_range`](Self::value_in_range)
    /// equals [`value`](Varyings::value) there. True for a triangle whose
    /// vertex values are in `[-2^28, 2^28)` ([`IN_RANGE_RAW_LIMIT`]) and
    /// `q_k` at least [`IN_RANGE_MIN_Q`], whose planes step exactly
    /// (`steps_exactly`, or else each `dx_is_exact`) and
    /// whose barycentrics stay within `E` = [`Barycentrics::SMALL_ERROR`]
    /// (`has_small_barycentric_error`). The proof:
    ///
    /// - Each accumulator is its plane at the pixel's barycentrics (the
    ///   steps are exact), `base + l1 d1 + l2 d2` with `l` within `E` of the
    ///   exact `l*`: so `q = acc_q >> 30` is within `2E + 1` of the exact
    ///   `q* = sum l*_k q_k` (`|d| < 2^30`) and `b_k` within `E + 1` of
    ///   `b*_k = l*_k q_k <= q*`. Inside the triangle `q* >= min q_k >=
    ///   2^24`, so `q` lies in `[2^24 - 2E - 1, 2^30 + 2E]`, inside `[2^23,
    ///   2^31)`: the reciprocal's shift `s = 33 - lz(q)` is in `[25, 32]`.
    /// - `lambda'_k = floor(max(b_k, 0) m / 2^s) <= 2^30 b_k / q` (`m` is a
    ///   floor), at most `2^30 (q* + E + 1) / (q* - 2E - 1) < 1.012 2^30`.
    /// - With `|a_k| <= 2^28`, `|d_k| < 2^29` and the sum
    ///   `a_0 + (lambda'_1 d_1 + lambda'_2 d_2 + 2^29) / 2^30` is below
    ///   `2^28 + 1.012 2^30 + 1 < 2^31` in magnitude: no saturation.
    ///
    /// Tested at every pixel of random triangles, the bounds themselves
    /// included (`in_range_values_equal_the_general_ones`).
    #[inline(always)]
    #[cfg(any(test, fixel_narrow_long_multiply))]
    pub(crate) fn in_range(&self) -> bool {
        self.narrow.in_range
    }

    /// [`value`](Varyings::value) at a pixel that
    /// [`in_range`](Self::in_range) proves, without the tests that pixel
    /// passes: the products of [`value_narrow`](Self::value_narrow), whose
    /// tests it passes (`|d_k| < 2^29`, `s` in `[1, 32]`, `lambda'_k <
    /// 2^31`), with `b_k` taken as `max(b_k, 0)` as the general form takes
    /// it (below 2^31: a `u32`), and the divide without its tests for `q`
    /// (in `[2^23, 2^31)`: its own maximum with 1, and its high word 0).
    /// For 32-bit cores with a 32 x 32 -> 64-bit multiply: measured on the
    /// Cortex-M4 in one piece, textured-nearest and bilinear about 25
    /// instructions fewer a pixel (-2.1 % and -1.9 % a frame, with the
    /// per-triangle test), for 3.3-3.4 KB of flash. In `i64` operands on the
    /// Cortex-M0 it saved 0.4 % for 3.7 KB, on x86-64 0.2-0.5 % of the
    /// textured frames' instructions with no time difference the machine
    /// could resolve: those keep `value`.
    #[inline(always)]
    #[cfg(any(test, fixel_narrow_long_multiply))]
    fn value_in_range(&self, acc: &[i64; 3]) -> [Fx; N] {
        let n = &self.narrow;
        let (m, shift) = Reciprocal::parts_of_u32(low_word_of_shift(acc[2], BARY_BITS) as u32);
        let s = shift - BARY_BITS;
        // max(b, 0) from the low word and the accumulator's sign.
        let b = |a: i64| if a < 0 { 0 } else { low_word_of_shift(a, BARY_BITS) as u32 };
        let lambda = |b: u32| ((b as u64 * m) >> s) as u32 as i32;
        n.at_lambdas(lambda(b(acc[0])), lambda(b(acc[1])))
    }

    /// The reciprocal of `q` (0.30) for accumulators `acc`.
    #[inline(always)]
    fn reciprocal(acc: &[i64; 3]) -> Reciprocal {
        // `max(q, 1)`; inside the triangle q < 2^31 (see `inv_w_normalised`).
        let q = acc[2] >> BARY_BITS;
        // On 64-bit targets as one maximum and a conversion: the 32-bit
        // targets' form measured 32 % slower on the host's Rgba8888
        // textured-nearest sphere (with fewer instructions).
        #[cfg(target_pointer_width = "64")]
        let r = {
            let q = q.max(1) as u64;
            match u32::try_from(q) {
                Ok(q) => Reciprocal::of_u32(q),
                Err(_) => Reciprocal::of(q),
            }
        };
        #[cfg(not(target_pointer_width = "64"))]
        let r = reciprocal_high_word_first(q);
        r.unwrap_or(Reciprocal::ONE)
    }

    /// [`reciprocal`](Self::reciprocal)'s mantissa and shift, for 64-bit
    /// targets: a `q` below 2^32 (every pixel inside a triangle) by
    /// [`Reciprocal::parts_of_u32`], whose quotient goes straight into the
    /// products. Host, 320×240 Rgb565, alternating `--profile` loops
    /// (minimum of 10 rounds), with its x86-64 divide: textured-nearest
    /// 0.456 → 0.437 ms (−4 %), textured-bilinear 0.682 → 0.640 ms (−6 %).
    #[cfg(target_pointer_width = "64")]
    #[inline(always)]
    fn reciprocal_parts(acc: &[i64; 3]) -> (u64, u32) {
        let q = acc[2] >> BARY_BITS;
        // One test for q in [1, 2^32): `q - 1` below 2^32 - 1 (every pixel
        // inside a triangle); the rest, q <= 0 as 1, out of the loop's way.
        if ((q as u64).wrapping_sub(1)) < u32::MAX as u64 {
            Reciprocal::parts_of_u32(q as u32)
        } else {
            let r = Reciprocal::of(q.max(1) as u64).unwrap_or(Reciprocal::ONE);
            (r.mantissa(), r.shift())
        }
    }

    /// `(lambda'_1, lambda'_2)` in 0.30 from the accumulators and `r`, their
    /// [`reciprocal`](Self::reciprocal).
    #[inline(always)]
    #[cfg_attr(target_pointer_width = "64", allow(dead_code))]
    fn lambdas(acc: &[i64; 3], r: Reciprocal) -> (i64, i64) {
        Self::lambdas_of(acc, r.mantissa(), r.shift())
    }

    /// [`lambdas`](Self::lambdas) for the reciprocal's mantissa `m` and
    /// shift.
    #[inline(always)]
    fn lambdas_of(acc: &[i64; 3], m: u64, shift: u32) -> (i64, i64) {
        // Inside the triangle b < 2^31 and the mantissa <= 2^32: the product
        // fits a u64 (wrapping, as in release builds, elsewhere).
        let s = shift - BARY_BITS;
        let div = |b: i64| -> i64 {
            let b = (b >> BARY_BITS).max(0) as u64;
            if s >= 64 {
                0
            } else {
                (b.wrapping_mul(m) >> s) as i64
            }
        };
        (div(acc[0]), div(acc[1]))
    }

    /// [`value`](Varyings::value) in 32-bit operands, for 32-bit cores with
    /// a 32 x 32 -> 64-bit multiply (on ARMv6-M, `fixel_no_long_multiply`,
    /// it measured 1 % fewer instructions on the textured scenes for 9.7 KB
    /// more flash in each image, so it is left out there); `None` where they
    /// would not give its value. `Some` for a triangle
    /// whose `d_k` are below 2^29 in magnitude ([`NarrowOperands::fits`]:
    /// varyings within 8192 of each other) at a pixel where both `b_k`
    /// lie in `[0, 2^32)`, both `lambda'_k` in `[0, 2^31)` and the
    /// reciprocal's `s = shift - 30` is at most 32: every pixel inside such
    /// a triangle, where `b_k <= q <= 2^30` (so `s <= 32`) and `lambda'_k`
    /// is at most about `2^30`.
    ///
    /// Equal to `value` wherever it is `Some`:
    /// - `b_k` is its own maximum with 0, so `p_k = b_k m` and `lambda'_k =
    ///   floor(p_k / 2^s)` are [`lambdas`](Self::lambdas)'s, and `lambda'_k
    ///   < 2^31` exactly when `p_k < 2^(s + 31)`, when its high word is below
    ///   `2^(s - 1)` (tested so: with the quotient itself tested, the
    ///   compiler knew its high word was zero and multiplied the `i64`
    ///   again, three multiplies a product);
    /// - `|lambda'_k d_k| < 2^60`, so `off = lambda'_1 d_1 + lambda'_2 d_2`
    ///   and `a_0 2^30 + 2^29 + off` are exact `i64` sums, the general
    ///   path's wrapping ones;
    /// - with `a_0` an integer, `floor((a_0 2^30 + 2^29 + off) / 2^30) = a_0
    ///   + t`, `t = floor((off + 2^29) / 2^30)`, and `|t| < 2^31 - 3`: so
    ///   the general path's `i32` saturation of the sum is the saturating
    ///   `i32` addition `a_0 + t`.
    ///
    /// Measured on the Cortex-M4 textured sphere: 265 instructions a pixel
    /// instead of 312 (each product one `smull` or `smlal` where the `i64`
    /// form took three multiplies and the operands' high words, and one
    /// `qadd` for the saturating sum).
    #[inline(always)]
    #[cfg(any(test, fixel_narrow_long_multiply))]
    fn value_narrow(&self, acc: &[i64; 3], r: Reciprocal) -> Option<[Fx; N]> {
        let n = &self.narrow;
        if !n.fits {
            return None;
        }
        let s = r.shift() - BARY_BITS;
        if !(1..=32).contains(&s) {
            return None;
        }
        let b = |a: i64| u32::try_from(a >> BARY_BITS).ok();
        let (b1, b2) = (b(acc[0])?, b(acc[1])?);
        let (p1, p2) = (b1 as u64 * r.mantissa(), b2 as u64 * r.mantissa());
        if ((p1 >> 32) as u32 | (p2 >> 32) as u32) >> (s - 1) != 0 {
            return None;
        }
        Some(n.at_lambdas((p1 >> s) as u32 as i32, (p2 >> s) as u32 as i32))
    }

    /// The varyings `a_0 + l1 (a_1 - a_0) + l2 (a_2 - a_0)` for
    /// perspective-correct barycentrics `l1, l2` in 0.30.
    #[inline(always)]
    fn at_lambdas(&self, l1: i64, l2: i64) -> [Fx; N] {
        let mut out = [Fx::ZERO; N];
        for (i, o) in out.iter_mut().enumerate() {
            // a_0 + round(off / 2^30) as one sum, `a_0 + floor((off + 2^29) /
            // 2^30)` (a_0 an integer); wrapping, as the offsets are, for
            // barycentrics far outside the triangle.
            let off = l1.wrapping_mul(self.d1[i]).wrapping_add(l2.wrapping_mul(self.d2[i]));
            let v = self.a0[i].wrapping_add(off) >> BARY_BITS;
            *o = Fx::from_bits(crate::math::fixed_point::saturate_i32(v));
        }
        out
    }

    /// `(d lambda'_1, d lambda'_2)` in x and in y (0.30) at accumulators
    /// `acc`: with `lambda'_k = B_k / Q` and `B_k`, `Q` linear, the quotient
    /// rule `d lambda'_k = (dB_k Q - B_k dQ) / Q^2 = (dB_k - lambda'_k dQ) / Q`,
    /// the `1/Q` being the reciprocal the varyings use (relative error below
    /// 2^-30): one reciprocal and eight products for all the varyings.
    fn lambda_derivatives(&self, acc: &[i64; 3]) -> [[i128; 2]; 2] {
        let r = Self::reciprocal(acc);
        // y / q = y m / 2^s with s in [32, 95]: |y| <= 2^63 and m <= 2^32
        // keep every product inside i128.
        let (m, sh) = (r.mantissa() as i128, r.shift());
        let sat = crate::math::wide::saturate_i64;
        let lam = |b: i64| (((b >> BARY_BITS) as i128 * m) >> (sh - BARY_BITS)).clamp(0, ONE as i128);
        let l = [lam(acc[0]), lam(acc[1])];
        let d = |db: i64, dq: i64, l: i128| -> i128 {
            let num = sat(db as i128 - ((l * dq as i128) >> BARY_BITS)) as i128;
            sat((num * m + (1 << (sh - 1))) >> sh) as i128
        };
        let [p1, p2, pq] = &self.planes;
        [[d(p1.dx, pq.dx, l[0]), d(p2.dx, pq.dx, l[1])], [d(p1.dy, pq.dy, l[0]), d(p2.dy, pq.dy, l[1])]]
    }

    /// Varying `i`'s derivative from the barycentric ones:
    /// `dv = d1 d lambda'_1 + d2 d lambda'_2`.
    fn chain(&self, i: usize, d: [i128; 2]) -> Fx {
        let v = (d[0] * self.d1[i] as i128 + d[1] * self.d2[i] as i128) >> BARY_BITS;
        Fx::from_bits(crate::math::fixed_point::saturate_i32(crate::math::wide::saturate_i64(v)))
    }
}

impl<const N: usize> Varyings<N> for PerspectiveVaryings<N> {
    type Acc = [i64; 3];
    const PERSPECTIVE: bool = true;

    #[inline(always)]
    fn start(&self, l: impl PlanePoint) -> [i64; 3] {
        self.planes.map(|p| l.eval(&p))
    }

    #[inline(always)]
    fn step(&self, acc: &mut [i64; 3]) {
        for (a, p) in acc.iter_mut().zip(self.planes.iter()) {
            *a = a.wrapping_add(p.dx);
        }
    }

    #[inline(always)]
    fn value(&self, acc: &[i64; 3]) -> [Fx; N] {
        if N == 0 {
            return [Fx::ZERO; N];
        }
        #[cfg(target_pointer_width = "64")]
        let (l1, l2) = {
            let (m, shift) = Self::reciprocal_parts(acc);
            Self::lambdas_of(acc, m, shift)
        };
        #[cfg(not(target_pointer_width = "64"))]
        let (l1, l2) = {
            let r = Self::reciprocal(acc);
            // 32-bit cores with a 32 x 32 -> 64-bit multiply: in 32-bit
            // operands where they give the same value.
            #[cfg(fixel_narrow_long_multiply)]
            if let Some(v) = self.value_narrow(acc, r) {
                return v;
            }
            Self::lambdas(acc, r)
        };
        self.at_lambdas(l1, l2)
    }

    #[inline(always)]
    fn value_inside(&self, acc: &[i64; 3]) -> [Fx; N] {
        #[cfg(fixel_narrow_long_multiply)]
        if self.in_range() {
            return self.value_in_range(acc);
        }
        self.value(acc)
    }

    fn derivatives(&self, l: (i64, i64), i: usize) -> (Fx, Fx) {
        let mut out = [(Fx::ZERO, Fx::ZERO)];
        self.derivatives_of(l, &[i], &mut out);
        out[0]
    }

    fn derivatives_of(&self, l: (i64, i64), idx: &[usize], out: &mut [(Fx, Fx)]) {
        let [dx, dy] = self.lambda_derivatives(&self.start(l));
        for (o, &i) in out.iter_mut().zip(idx) {
            *o = if i < N { (self.chain(i, dx), self.chain(i, dy)) } else { (Fx::ZERO, Fx::ZERO) };
        }
    }

    fn affine_derivatives(&self, bary: &Barycentrics, i: usize) -> (Fx, Fx) {
        if i >= N {
            return (Fx::ZERO, Fx::ZERO);
        }
        let slope = |(s1, s2): (i64, i64)| {
            let v = s1.saturating_mul(self.d1[i]).saturating_add(s2.saturating_mul(self.d2[i]));
            to_fx(v)
        };
        (slope(bary.step_x()), slope(bary.step_y()))
    }
}

/// Fractional bits below the raw 16.16 value of the subdivided mode's
/// stepped varyings, so `every` steps of a truncated increment stay far
/// below one step of the result.
const STEP_BITS: u32 = 16;

/// Span-subdivided perspective-correct varyings: exact at run starts and
/// span ends, each varying stepped linearly between (one addition per
/// varying and pixel).
#[derive(Clone, Copy, Debug)]
pub(crate) struct SubdividedVaryings<const N: usize> {
    exact: PerspectiveVaryings<N>,
    every: u32,
}

/// The per-pixel state of [`SubdividedVaryings`].
#[derive(Clone, Copy, Debug)]
pub(crate) struct RunAcc<const N: usize> {
    /// The exact accumulators at the run's last pixel (at the current
    /// pixel when `run_left` is 0).
    exact: [i64; 3],
    /// The current pixel's varyings (raw, times `2^STEP_BITS`) and their
    /// step along the run.
    value: [i64; N],
    step: [i64; N],
    /// The exact varyings at the run's last pixel.
    end: [Fx; N],
    /// Pixels left in the run and in the span after the current one.
    run_left: u32,
    span_left: u32,
    /// Started without the span's length ([`start`](Varyings::start)):
    /// every pixel is exact. With it, a run is empty only past the span's
    /// last pixel, which is never read.
    open: bool,
}

/// `x << STEP_BITS` for a raw varying.
#[inline(always)]
fn widened(v: Fx) -> i64 {
    (v.to_bits() as i64) << STEP_BITS
}

/// `d / n` rounded towards zero for `|d| < 2^48` and `1 <= n < 2^16`: a
/// 32-bit division where the quotient's operands fit (one instruction on
/// cores with a divider), else a 64-bit one; exact either way, so the
/// same on every target.
#[inline(always)]
fn run_step(d: i64, n: u32) -> i64 {
    match i32::try_from(d) {
        Ok(d) => (d / n as i32) as i64,
        Err(_) => d / n as i64,
    }
}

impl<const N: usize> SubdividedVaryings<N> {
    /// The planes of `t`, divided exactly every `every` pixels (0 counts as
    /// 1).
    pub fn new(t: &TriangleSetup<N>, every: u16) -> Self {
        Self { exact: PerspectiveVaryings::new(t), every: every.max(1) as u32 }
    }

    /// Starts a run at the current pixel, whose varyings are exact (in
    /// `c.value`) at accumulators `c.exact`: the run ends `n = min(every,
    /// span_left)` pixels on (never past the span, so both samples are
    /// inside the triangle), exact there, with each varying stepped by
    /// `(end - start) / n` (rounded towards zero, so every step stays
    /// between the two exact values) in between.
    #[inline(never)]
    fn begin_run(&self, c: &mut RunAcc<N>) {
        let n = c.span_left.min(self.every);
        c.run_left = n;
        if n == 0 {
            return;
        }
        for (e, p) in c.exact.iter_mut().zip(self.exact.planes.iter()) {
            *e = e.wrapping_add(p.dx.wrapping_mul(n as i64));
        }
        c.end = self.exact.value(&c.exact);
        for i in 0..N {
            // Both ends are i32 values: the difference is below 2^33.
            c.step[i] = run_step(widened(c.end[i]) - c.value[i], n);
        }
    }

    /// The exact varyings one pixel on, for a state whose span length is
    /// unknown ([`start`](Varyings::start)).
    #[cold]
    #[inline(never)]
    fn step_exact(&self, c: &mut RunAcc<N>) {
        self.exact.step(&mut c.exact);
        c.value = self.exact.value(&c.exact).map(widened);
    }
}

impl<const N: usize> Varyings<N> for SubdividedVaryings<N> {
    type Acc = RunAcc<N>;

    #[inline(always)]
    fn start(&self, l: impl PlanePoint) -> RunAcc<N> {
        // Without the span's length every pixel is a run's last: exact.
        RunAcc { open: true, ..self.start_span(l, 0) }
    }

    #[inline(always)]
    fn start_span(&self, l: impl PlanePoint, len: u32) -> RunAcc<N> {
        let exact = self.exact.start(l);
        let mut c = RunAcc {
            exact,
            value: [0; N],
            step: [0; N],
            end: [Fx::ZERO; N],
            run_left: 0,
            span_left: len.saturating_sub(1),
            open: false,
        };
        if N > 0 {
            c.value = self.exact.value(&exact).map(widened);
            self.begin_run(&mut c);
        }
        c
    }

    #[inline(always)]
    fn step(&self, c: &mut RunAcc<N>) {
        if N == 0 {
            return;
        }
        c.span_left = c.span_left.saturating_sub(1);
        if c.run_left == 0 {
            // Past a known span's end nothing is read: no divide there.
            if c.open {
                self.step_exact(c);
            }
            return;
        }
        c.run_left -= 1;
        if c.run_left == 0 {
            c.value = c.end.map(widened);
            self.begin_run(c);
        } else {
            for (v, d) in c.value.iter_mut().zip(&c.step) {
                *v += d;
            }
        }
    }

    #[inline(always)]
    fn value(&self, c: &RunAcc<N>) -> [Fx; N] {
        // Between two i32 values (the steps round towards zero): no
        // saturation.
        c.value.map(|v| Fx::from_bits((v >> STEP_BITS) as i32))
    }

    fn derivatives(&self, l: (i64, i64), i: usize) -> (Fx, Fx) {
        self.exact.derivatives(l, i)
    }

    fn derivatives_of(&self, l: (i64, i64), idx: &[usize], out: &mut [(Fx, Fx)]) {
        self.exact.derivatives_of(l, idx, out);
    }

    fn affine_derivatives(&self, bary: &Barycentrics, i: usize) -> (Fx, Fx) {
        self.exact.affine_derivatives(bary, i)
    }
}

/// Derivatives of a triangle's varyings at any pixel, for fragments.
pub(crate) trait Derivatives<const N: usize> {
    /// `(d/dx, d/dy)` of the varyings `idx` at pixel `(x, y)` into `out`.
    fn at_all(&self, x: i32, y: i32, idx: &[usize], out: &mut [(Fx, Fx)]);
    /// `(d/dx, d/dy)` of varying `i` interpolated linearly in screen space,
    /// one value per triangle.
    fn affine(&self, i: usize) -> (Fx, Fx);
}

/// A mode's planes with the triangle's barycentrics.
pub(crate) struct WithBarycentrics<'a, V> {
    pub bary: &'a Barycentrics,
    pub varyings: &'a V,
}

impl<const N: usize, V: Varyings<N>> Derivatives<N> for WithBarycentrics<'_, V> {
    fn at_all(&self, x: i32, y: i32, idx: &[usize], out: &mut [(Fx, Fx)]) {
        self.varyings.derivatives_of(self.bary.at(x, y), idx, out);
    }
    fn affine(&self, i: usize) -> (Fx, Fx) {
        self.varyings.affine_derivatives(self.bary, i)
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::raster::Spans;
    use crate::setup::{CullMode, FrontFace, WindowVertex};
    use crate::target::PixelRect;
    use crate::test_rng::xorshift;

    /// `DepthPlane::constant_start` is `DepthAcc::start` at every pixel of
    /// triangles at one depth (either accumulator), and `None` for
    /// triangles whose depths differ.
    #[test]
    fn constant_depth_start_equals_the_start_at_every_pixel() {
        let clip = PixelRect::new(0, 0, 128, 128).unwrap();
        let mut rnd = xorshift(0xC0_DE97);
        let (mut constant, mut varying) = (0, 0);
        for case in 0..4000 {
            let z: [u32; 3] = core::array::from_fn(|_| rnd(u32::MAX) | rnd(2));
            let z = if case % 2 == 0 { [z[0]; 3] } else { z };
            let v: [WindowVertex<0>; 3] = core::array::from_fn(|k| {
                WindowVertex::new(rnd(128 * 256) as i32, rnd(128 * 256) as i32, Depth(z[k]), [])
            });
            let Some(t) = TriangleSetup::new(v, [], CullMode::None, FrontFace::Ccw, &clip) else {
                continue;
            };
            let plane = DepthPlane::new(&t);
            let (narrow, wide) = (plane.constant_start::<u32>(), plane.constant_start::<i64>());
            if z[0] != z[1] || z[1] != z[2] {
                assert_eq!((narrow, wide), (None, None), "{z:?}");
                varying += 1;
                continue;
            }
            constant += 1;
            for span in Spans::new(&t) {
                let l = t.barycentrics().offset(span.x0, span.y);
                assert_eq!(narrow, Some(<u32 as DepthAcc>::start(&plane, l)), "{z:?} {span:?}");
                assert_eq!(wide, Some(<i64 as DepthAcc>::start(&plane, l)), "{z:?} {span:?}");
            }
        }
        assert!(constant > 1000 && varying > 1000, "{constant} {varying}");
    }

    /// Random perspective triangles with two varyings, `w` in 0.125..40.
    fn triangles(seed: u32, count: usize) -> impl Iterator<Item = (TriangleSetup<2>, i64)> {
        let clip = PixelRect::new(0, 0, 256, 256).unwrap();
        let mut rnd = xorshift(seed);
        (0..count).filter_map(move |_| {
            let w: [i32; 3] = core::array::from_fn(|_| rnd(40 << 16) as i32 + (1 << 13));
            let ratio = (w[0].max(w[1]).max(w[2]) / w[0].min(w[1]).min(w[2])) as i64 + 1;
            let v: [WindowVertex<2>; 3] = core::array::from_fn(|k| {
                let uv = [Fx::from_bits(rnd(1 << 23) as i32 - (1 << 22)), Fx::from_bits(rnd(1 << 17) as i32)];
                let p = WindowVertex::new(rnd(256 * 256) as i32, rnd(256 * 256) as i32, Depth(0), uv);
                p.with_w(Fx::from_bits(w[k]))
            });
            TriangleSetup::new(v, [Fx::ZERO; 2], CullMode::None, FrontFace::Ccw, &clip).map(|t| (t, ratio))
        })
    }

    /// `value_narrow` and the general form of `value` at `acc`: equal
    /// wherever the narrow form answers. Returns whether it did.
    fn narrow_agrees<const N: usize>(p: &PerspectiveVaryings<N>, acc: &[i64; 3]) -> bool {
        let r = PerspectiveVaryings::<N>::reciprocal(acc);
        let (l1, l2) = PerspectiveVaryings::<N>::lambdas(acc, r);
        let general = p.at_lambdas(l1, l2);
        let narrow = p.value_narrow(acc, r);
        assert!(narrow.is_none() || narrow == Some(general), "{acc:?}: {narrow:?} vs {general:?}");
        narrow.is_some()
    }

    #[test]
    fn narrow_perspective_products_equal_the_general_form() {
        // Every pixel of random perspective triangles (|d| < 2^24) takes
        // the narrow form, with the general form's value.
        let mut pixels = 0u32;
        for (t, _) in triangles(0x4a77_0001, 300) {
            let p = PerspectiveVaryings::new(&t);
            assert!(p.narrow.fits);
            let bary = t.barycentrics();
            Spans::new(&t).for_each_span(|span| {
                let mut acc = p.start(bary.at(span.x0, span.y));
                for _ in span.x0..span.x1 {
                    assert!(narrow_agrees(&p, &acc), "{acc:?}");
                    p.step(&mut acc);
                    pixels += 1;
                }
            });
        }
        assert!(pixels > 100_000, "{pixels}");
        // Around every limit: differences just inside and outside 2^29,
        // vertex values at the ends of the i32 range (so the general form
        // saturates), b anywhere from negative to beyond 2^32, q from 1 to
        // beyond 2^31 (s beyond 32), lambda' up to far beyond 2^31.
        let mut rnd = xorshift(0x4a77_0002);
        let clip = PixelRect::new(0, 0, 64, 64).unwrap();
        let (mut some, mut none, mut not_narrow) = (0u32, 0u32, 0u32);
        let edges = [i32::MIN, i32::MIN + 1, -(1 << 29), 0, (1 << 29) - 1, i32::MAX - 1, i32::MAX];
        for k in 0..4000u32 {
            let base = if k % 3 == 0 { edges[(k / 3 % 7) as usize] } else { rnd(u32::MAX) as i32 };
            // A difference below 2^29, 2^29 - 1, 2^20 or 2^31 in magnitude.
            let mut d = |r: u32| {
                let m = [1 << 29, (1 << 29) - 1, 1 << 20, 1 << 31][(r % 4) as usize] as i64;
                let v = Fx::from_bits(base.saturating_add(((rnd(u32::MAX) as i64 % m) as i32).wrapping_abs()));
                if r & 4 == 0 {
                    v
                } else {
                    Fx::from_bits(base.saturating_sub(v.to_bits().wrapping_sub(base)))
                }
            };
            let b0 = Fx::from_bits(base);
            let values = [[b0, d(k)], [d(k / 4), d(k / 8)], [d(k / 16), b0]];
            let w: [i32; 3] = core::array::from_fn(|_| rnd(40 << 16) as i32 + 1);
            let v: [WindowVertex<2>; 3] = core::array::from_fn(|i| {
                let (x, y) = [(0, 0), (60 << 8, 5 << 8), (7 << 8, 50 << 8)][i];
                WindowVertex::new(x, y, Depth(0), values[i]).with_w(Fx::from_bits(w[i]))
            });
            let Some(t) = TriangleSetup::new(v, [Fx::ZERO; 2], CullMode::None, FrontFace::Ccw, &clip) else {
                continue;
            };
            let p = PerspectiveVaryings::new(&t);
            not_narrow += u32::from(!p.narrow.fits);
            for _ in 0..25 {
                // q of 1 to 40 bits; b mostly a fraction of it, up to
                // twice it (lambda' up to 2^31), some negative or anywhere.
                let top = [1, 12, 20, 30, 31, 32, 40][rnd(7) as usize];
                let q = (((rnd(u32::MAX) as u64) << 32 | rnd(u32::MAX) as u64) >> (64 - top)) as i64;
                let mut b = || match rnd(8) {
                    0 => -(rnd(1 << 20) as i64),
                    1 => ((rnd(u32::MAX) as i64) << 32 | rnd(u32::MAX) as i64) >> rnd(30),
                    k => ((q as i128 * rnd(1 << 16) as i128 * k as i128) >> 18) as i64,
                };
                let acc = [b(), b(), q].map(|v| v.wrapping_shl(BARY_BITS) | rnd(1 << BARY_BITS) as i64);
                if narrow_agrees(&p, &acc) {
                    some += 1;
                } else {
                    none += 1;
                }
            }
        }
        std::eprintln!("narrow: {some} some, {none} none, {not_narrow} triangles not narrow");
        assert!(some > 10_000 && none > 10_000 && not_narrow > 500, "{some} {none} {not_narrow}");
    }

    #[test]
    fn perspective_reciprocal_is_that_of_max_q_1() {
        // The reciprocal of max(q, 1), q = acc >> 30, by the general `of`,
        // in this target's form, the 32-bit targets' high-word-first one
        // (around each of its branches) and the 64-bit targets' parts.
        let edges = [i64::MIN, -(1 << 40), -1, 0, 1, 2, 3, (1 << 31) - 1, 1 << 31, (1 << 32) - 1, 1 << 32, 1 << 40];
        let mut s = 0x9e37_79b9u32;
        let random = (0..20_000).map(|_| {
            s ^= s << 13;
            s ^= s >> 17;
            s ^= s << 5;
            (s as i64) << (s % 24)
        });
        for q in edges.into_iter().chain(random) {
            for low in [0, 1, (1 << 30) - 1] {
                let acc = q.wrapping_shl(BARY_BITS).wrapping_add(low);
                let expected = Reciprocal::of((acc >> BARY_BITS).max(1) as u64).unwrap();
                assert_eq!(PerspectiveVaryings::<0>::reciprocal(&[0, 0, acc]), expected, "{acc}");
                assert_eq!(reciprocal_high_word_first(acc >> BARY_BITS), Some(expected), "{acc}");
                #[cfg(target_pointer_width = "64")]
                assert_eq!(
                    PerspectiveVaryings::<0>::reciprocal_parts(&[0, 0, acc]),
                    (expected.mantissa(), expected.shift()),
                    "{acc}"
                );
            }
        }
    }

    #[test]
    fn low_word_of_shift_is_the_truncated_shift() {
        // Every shift the accumulators use, on the i64 range's edges, the
        // words' edges and random values.
        let mut rnd = xorshift(0x51ED_2701);
        let edges = [0i64, 1, -1, i64::MAX, i64::MIN, 1 << 31, -(1 << 31), 1 << 32, -(1 << 32)];
        let random = (0..20_000).map(|_| ((rnd(u32::MAX) as i64) << 32 | rnd(u32::MAX) as i64) >> rnd(63));
        for x in edges.into_iter().chain(random) {
            for s in 0..32 {
                assert_eq!(low_word_of_shift(x, s), (x >> s) as i32, "x = {x:#x}, s = {s}");
            }
        }
    }

    #[test]
    fn linear_accumulators_are_the_i32_block_floating_ones() {
        // The span loop's accumulators (`LinearAcc`, i64 on 64-bit targets)
        // against the i32 definition every target shares: start `(plane +
        // bias) >> down` (clamped beyond the documented range), wrapping
        // i32 steps, value `acc >> out`. Vertex values from 2^-16 to the i32
        // extremes, so every exponent `out` from 29 down to 0 is exercised.
        let clip = PixelRect::new(0, 0, 96, 96).unwrap();
        let mut rnd = xorshift(0x0bad_cafe);
        let (mut pixels, mut outs) = (0u64, 0u32);
        for _ in 0..3000 {
            let bits = 1 + rnd(32);
            let v: [WindowVertex<3>; 3] = core::array::from_fn(|_| {
                // Uniform in [-2^(bits - 1), 2^(bits - 1)): the shifted draw
                // less half its range, modulo 2^32 for 32 bits.
                let mut raw =
                    || Fx::from_bits(((rnd(u32::MAX) >> (32 - bits)) as i32).wrapping_sub((1i64 << (bits - 1)) as i32));
                let vary = [raw(), raw(), raw()];
                WindowVertex::new(rnd(96 * 256) as i32, rnd(96 * 256) as i32, Depth(0), vary)
            });
            let Some(t) = TriangleSetup::new(v, [Fx::ZERO; 3], CullMode::None, FrontFace::Ccw, &clip) else {
                continue;
            };
            let lv = LinearVaryings::new(&t);
            outs |= 1 << lv.out;
            for span in Spans::new(&t) {
                let l = t.barycentrics().offset(span.x0, span.y);
                let mut reference: [i32; 3] = core::array::from_fn(|i| {
                    let v = (l.eval(&lv.planes[i]).wrapping_add(lv.bias)) >> lv.down;
                    if lv.saturate {
                        crate::math::fixed_point::saturate_i32(v)
                    } else {
                        i32::try_from(v).expect("inside the triangle the accumulator fits i32")
                    }
                });
                let mut acc = lv.start(l);
                for _ in span.x0..span.x1 {
                    let expected = reference.map(|a| Fx::from_bits(a >> lv.out));
                    assert_eq!(lv.value(&acc), expected, "{span:?} out {}", lv.out);
                    assert_eq!(acc.map(|a| lv.narrow(a)), reference);
                    lv.step(&mut acc);
                    for (r, d) in reference.iter_mut().zip(lv.dx) {
                        *r = r.wrapping_add(d);
                    }
                    pixels += 1;
                }
            }
        }
        assert!(pixels > 100_000, "{pixels}");
        // Every exponent from 0 (saturating) to 29 occurred.
        assert_eq!(outs, (1 << 30) - 1, "{outs:#x}");
    }

    #[test]
    fn linear_start_saturates_beyond_the_documented_range() {
        // Vertex values up to the i32 extremes (|raw| >= 2^30 sets
        // `saturate`), evaluated at barycentrics inside and far outside the
        // triangle: every accumulator is the clamped `(plane + bias) >> down`.
        let clip = PixelRect::new(0, 0, 64, 64).unwrap();
        let mut rnd = xorshift(0x2468_ace1);
        let (mut clamped, mut tested) = (0, 0);
        for _ in 0..500 {
            let v: [WindowVertex<2>; 3] = core::array::from_fn(|_| {
                let big = |r: u32| {
                    Fx::from_bits(
                        [i32::MIN, i32::MAX, (r as i32).wrapping_sub(1 << 30), (r as i32) << 1][(r % 4) as usize],
                    )
                };
                WindowVertex::new(
                    rnd(64 * 256) as i32,
                    rnd(64 * 256) as i32,
                    Depth(0),
                    [big(rnd(u32::MAX)), big(rnd(u32::MAX))],
                )
            });
            let Some(t) = TriangleSetup::new(v, [Fx::ZERO; 2], CullMode::None, FrontFace::Ccw, &clip) else {
                continue;
            };
            let lv = LinearVaryings::new(&t);
            assert!(lv.saturate && lv.down == 30);
            for _ in 0..8 {
                let l = (rnd(5 << 20) as i64 - (2 << 20), rnd(5 << 20) as i64 - (2 << 20));
                let l = (l.0 << (BARY_BITS - 20), l.1 << (BARY_BITS - 20));
                let acc = lv.start(l);
                for (a, p) in acc.iter().zip(&lv.planes) {
                    let exact = (l.eval(p).wrapping_add(lv.bias)) >> lv.down;
                    let a = lv.narrow(*a) as i64;
                    assert_eq!(a, exact.clamp(i32::MIN.into(), i32::MAX.into()), "{l:?}");
                    clamped += usize::from(exact != a);
                    tested += 1;
                }
            }
        }
        // Both sides of the clamp are exercised.
        assert!(clamped > tested / 10 && clamped < tested * 9 / 10, "{clamped} of {tested}");
    }

    #[test]
    fn span_within_is_exactly_every_pixel_within() {
        // Three screen-linear varyings around the bounds (raw 16.16).
        let bounds = [Some((3 << 16, (12 << 16) - 1)), None, Some((-(1 << 18), 1 << 18))];
        let clip = PixelRect::new(0, 0, 128, 128).unwrap();
        let mut rnd = xorshift(0x1357_9bdf);
        let (mut inside, mut outside) = (0, 0);
        for _ in 0..3000 {
            let scale = [1 << 16, 1 << 20, 1 << 28][rnd(3) as usize];
            let v: [WindowVertex<3>; 3] = core::array::from_fn(|_| {
                let mut raw = |m: u32, c: i32| Fx::from_bits(rnd(m) as i32 - (m / 2) as i32 + c);
                let vary = [raw(14 << 16, 7 << 16), raw(scale, 0), raw(3 << 20, 0)];
                WindowVertex::new(rnd(128 * 256) as i32, rnd(128 * 256) as i32, Depth(0), vary)
            });
            let Some(t) = TriangleSetup::new(v, [Fx::ZERO; 3], CullMode::None, FrontFace::Ccw, &clip) else {
                continue;
            };
            let lv = LinearVaryings::new(&t);
            let b = lv.acc_bounds(&bounds);
            for span in Spans::new(&t) {
                let len = (span.x1 - span.x0) as u32;
                let start = lv.start(t.barycentrics().offset(span.x0, span.y));
                // All three varyings, or only the first two (the third's
                // bounds, which most spans leave, are then ignored).
                for count in [3, 2] {
                    let claimed = lv.span_within(&start, len, &b, count);
                    let (mut acc, mut every) = (start, true);
                    for _ in 0..len {
                        let value = lv.value(&acc);
                        for (v, b) in value.iter().zip(&bounds).take(count) {
                            if let Some((lo, hi)) = *b {
                                every &= (lo..=hi).contains(&v.to_bits());
                            }
                        }
                        lv.step(&mut acc);
                    }
                    assert_eq!(claimed, every, "{span:?} {count}");
                    if every {
                        inside += 1;
                    } else {
                        outside += 1;
                    }
                }
            }
        }
        assert!(inside > 1000 && outside > 1000, "{inside} {outside}");
    }

    /// [`LinearVaryings::raw_range`] holds at every pixel of every span (the
    /// values the span loops read, stepped as they step them, with no `i32`
    /// wrap on the way), and where it shows a span test passes, that test
    /// passes on every span: the clamp-free bounds
    /// ([`Varyings::span_within`]) and the floor form
    /// ([`Varyings::floor_accumulators`], equal with and without `proven`).
    /// Colours in their channels' range, wider and negative values, far
    /// vertices and slivers.
    #[test]
    fn raw_range_holds_at_every_pixel_and_proves_the_span_tests() {
        let clip = PixelRect::new(0, 0, 96, 80).unwrap();
        let mut rnd = xorshift(0x4A_77E5);
        let bits = [5, 6, 5];
        let bounds = [Some((0, (32 << 16) - 1)), Some((0, (64 << 16) - 1)), Some((0, (32 << 16) - 1))];
        let (mut proven, mut unproven, mut spans) = (0, 0, 0);
        for case in 0..5000 {
            let sliver = (case % 5 == 0).then_some(1);
            let mut p = crate::test_rng::triangle(&mut rnd, (96, 80), &[2, 12, 60, 500, 5000], sliver);
            if case % 3 == 0 {
                // Vertices on pixel centres, where a pixel takes a vertex's
                // value and the range has no slack inside the triangle.
                p.iter_mut().for_each(|q| *q = (q.0 & !255 | 128, q.1 & !255 | 128));
            }
            // Prepared colours ([0.5, max + 0.5] in channel units), or values
            // reaching past the channels, or of any sign and size.
            let kind = rnd(3);
            let v: [WindowVertex<3>; 3] = core::array::from_fn(|k| {
                let mut ch = |max: u32| {
                    let raw = match kind {
                        0 => rnd(max << 16) + (1 << 15),
                        1 => rnd((max + 2) << 16),
                        _ => rnd(1 << 30) << rnd(2) >> rnd(12),
                    };
                    Fx::from_bits(if kind == 2 && rnd(2) == 0 { -(raw as i32) } else { raw as i32 })
                };
                WindowVertex::new(p[k].0, p[k].1, Depth(0), [ch(31), ch(63), ch(31)])
            });
            let Some(t) = TriangleSetup::new(v, [Fx::ZERO; 3], CullMode::None, FrontFace::Ccw, &clip) else {
                continue;
            };
            let lv = LinearVaryings::new(&t);
            let Some(range) = lv.raw_range(&t) else {
                unproven += 1;
                continue;
            };
            proven += 1;
            let within = range.within(&bounds, 3);
            let floors_fit = range.floors_fit(bits);
            let acc_bounds = lv.acc_bounds(&bounds);
            let steps = lv.floor_steps(bits);
            for span in Spans::new(&t) {
                let len = (span.x1 - span.x0) as u32;
                let start = lv.start(t.barycentrics().offset(span.x0, span.y));
                let mut acc = start;
                for k in 0..len as i64 {
                    for i in 0..3 {
                        let (lo, hi) = range.0[i];
                        let value = lv.value(&acc)[i].to_bits() as i64;
                        assert!((lo..=hi).contains(&value), "{p:?} {span:?} {k} {i}: {value} {:?}", range.0[i]);
                        let exact = lv.narrow(start[i]) as i64 + k * lv.dx[i] as i64;
                        assert_eq!(lv.narrow(acc[i]) as i64, exact, "{p:?} {span:?} {k} {i}");
                    }
                    lv.step(&mut acc);
                }
                if within {
                    assert!(lv.span_within(&start, len, &acc_bounds, 3), "{p:?} {span:?}");
                }
                if let (true, Some(steps)) = (floors_fit, &steps) {
                    let checked = lv.floor_accumulators(&start, len, steps, false);
                    assert!(checked.is_some(), "{p:?} {span:?}");
                    assert_eq!(checked, lv.floor_accumulators(&start, len, steps, true), "{p:?} {span:?}");
                }
                spans += usize::from(within && floors_fit);
            }
        }
        assert!(proven > 2000 && unproven > 50 && spans > 10_000, "{proven} {unproven} {spans}");
    }

    /// [`PerspectiveVaryings::in_range`]: at every pixel of every span of
    /// the random triangles it proves, both of its forms equal the general
    /// `value`, and the bounds its proof claims hold (`q` in `[2^23,
    /// 2^31)`, `lambda'_k < 1.012 2^30`, every sum inside `i32`). Vertex
    /// `w` ratios up to about 100 (both sides of the proof's limit) and
    /// 20,000, and powers of two 64 and 128 apart (`q_k` exactly 2^24 and
    /// 2^23); vertex values up to the proof's limits (exactly `-2^28` and
    /// `2^28 - 1` too) and past them to `i32::MAX`; vertices on pixel
    /// centres, slivers, boxes up to 1,000 pixels wide, and clip
    /// rectangles far from the frame's origin.
    #[test]
    fn in_range_values_equal_the_general_ones() {
        let mut rnd = xorshift(0x014A_46E5);
        let (mut proven, mut unproven, mut pixels, mut worst) = (0, 0, 0u64, 0i64);
        for case in 0..6000 {
            // Far from the origin (within the window range) for some.
            let (x0, y0) = if case % 13 == 0 { (-12_000, 9_000) } else { (0, 0) };
            let clip = PixelRect::from_origin_size(x0, y0, 1200, 1000).unwrap();
            let sliver = (case % 7 == 0).then_some(1);
            let radii: &[u32] = if case % 50 == 0 { &[300, 600] } else { &[2, 8, 30, 90] };
            let (w, h) = if case % 50 == 0 { (1200, 1000) } else { (120, 100) };
            let mut p = crate::test_rng::triangle(&mut rnd, (w, h), radii, sliver);
            if case % 3 == 0 {
                p.iter_mut().for_each(|q| *q = (q.0 & !255 | 128, q.1 & !255 | 128));
            }
            p.iter_mut().for_each(|q| *q = (q.0 + (x0 << 8), q.1 + (y0 << 8)));
            // w from 1/8 up, the vertices' apart by ratios up to about 100
            // (both sides of the proof's limit) or 20,000; or exactly 1/8,
            // 8 and 16.
            let spread = 1 + if case % 4 == 0 { rnd(20_000) } else { rnd(100) };
            let powers = case % 11 == 0;
            let kind = rnd(5);
            let v: [WindowVertex<3>; 3] = core::array::from_fn(|k| {
                let w = if powers {
                    [1 << 13, 1 << 19, 1 << 20][rnd(3) as usize]
                } else {
                    (1 << 13) + rnd(1 << 13) * (1 + rnd(spread))
                };
                let mut value = || {
                    let raw = match kind {
                        0 => rnd(1 << 17) as i32,
                        1 => ((1 << 28) - 1 - rnd(1 << 20)) as i32,
                        2 => (i32::MAX as u32 - rnd(1 << 12)) as i32,
                        3 => return Fx::from_bits(if rnd(2) == 0 { -(1 << 28) } else { (1 << 28) - 1 }),
                        _ => (rnd(1 << 30) >> rnd(8)) as i32,
                    };
                    Fx::from_bits(if rnd(2) == 0 { -raw } else { raw })
                };
                let uv = [value(), value(), value()];
                WindowVertex::new(p[k].0, p[k].1, Depth(0), uv).with_w(Fx::from_bits(w as i32))
            });
            let Some(t) = TriangleSetup::new(v, [Fx::ZERO; 3], CullMode::None, FrontFace::Ccw, &clip) else {
                continue;
            };
            let pv = PerspectiveVaryings::new(&t);
            if !pv.in_range() {
                unproven += 1;
                continue;
            }
            proven += 1;
            for span in Spans::new(&t) {
                let mut acc = pv.start_span(t.barycentrics().offset(span.x0, span.y), (span.x1 - span.x0) as u32);
                for _ in span.x0..span.x1 {
                    let general = pv.value(&acc);
                    assert_eq!(pv.value_in_range(&acc), general, "{p:?} {span:?} {acc:?}");
                    assert_eq!(pv.value_inside(&acc), general);
                    let q = acc[2] >> BARY_BITS;
                    assert!((1 << 23..1 << 31).contains(&q), "{p:?} {span:?}: q = {q}");
                    let (l1, l2) = PerspectiveVaryings::<3>::lambdas(&acc, PerspectiveVaryings::<3>::reciprocal(&acc));
                    assert!(l1.max(l2) < (1 << 30) + (1 << 30) / 80, "{p:?} {span:?}: {l1} {l2}");
                    worst = worst.max(l1.max(l2) - (1 << 30));
                    for i in 0..3 {
                        let sum = (pv.a0[i] + l1 * pv.d1[i] + l2 * pv.d2[i]) >> BARY_BITS;
                        assert!(i32::try_from(sum).is_ok(), "{p:?} {span:?} {i}: {sum}");
                    }
                    pv.step(&mut acc);
                    pixels += 1;
                }
            }
        }
        assert!(proven > 2000 && unproven > 500 && pixels > 1_000_000, "{proven} {unproven} {pixels}");
        // The slack used of the proof's 1.012: lambda' above 1 by this many units of 2^-30.
        assert!(worst < 1 << 22, "{worst}");
    }

    /// The quotient rule evaluated exactly (`i128` long division), the
    /// reference for the reciprocal form used per pixel.
    fn exact(p: &PerspectiveVaryings<2>, acc: &[i64; 3], i: usize) -> (i64, i64) {
        let q = acc[2].max(1) as i128;
        let d = |k: usize, dx: bool| -> i64 {
            let pl = &p.planes;
            let (db, dq) = if dx { (pl[k].dx, pl[2].dx) } else { (pl[k].dy, pl[2].dy) };
            let num = db as i128 * q - acc[k] as i128 * dq as i128;
            crate::math::wide::div_shift_round(num, q * q, BARY_BITS).map_or(0, crate::math::wide::saturate_i64)
        };
        let dv =
            |dx: bool| ((d(0, dx) as i128 * p.d1[i] as i128 + d(1, dx) as i128 * p.d2[i] as i128) >> BARY_BITS) as i64;
        (dv(true), dv(false))
    }

    #[test]
    fn perspective_derivatives_match_the_exact_quotient_rule() {
        let (mut worst, mut checked) = (0i64, 0u32);
        for (t, ratio) in triangles(0x0bad_5eed, 60) {
            let p = PerspectiveVaryings::new(&t);
            let bary = t.barycentrics();
            Spans::new(&t).for_each_span(|span| {
                for x in span.x0..span.x1 {
                    let l = bary.at(x, span.y);
                    let acc = p.start(l);
                    let mut both = [(Fx::ZERO, Fx::ZERO); 2];
                    p.derivatives_of(l, &[0, 1], &mut both);
                    for (i, &(fx_, fy_)) in both.iter().enumerate() {
                        assert_eq!(p.derivatives(l, i), (fx_, fy_));
                        let (ex, ey) = exact(&p, &acc, i);
                        let err =
                            |f: Fx, e: i64| (f.to_bits() as i64 - e.clamp(i32::MIN as i64, i32::MAX as i64)).abs();
                        // One step of rounding plus the relative error of 1/Q: Q
                        // loses its bits below 2^-30 (as for the varyings), and
                        // Q >= 2^29 / (w_max / w_min) inside the triangle.
                        let tol = |e: i64| 1 + e.abs() * ratio / (1 << 28);
                        assert!(err(fx_, ex) <= tol(ex) && err(fy_, ey) <= tol(ey), "{fx_} {fy_} vs {ex} {ey}");
                        worst = worst.max(err(fx_, ex)).max(err(fy_, ey));
                        checked += 1;
                    }
                }
            });
        }
        assert!(checked > 50_000, "{checked}");
        std::eprintln!("worst derivative difference: {worst} steps over {checked}");
    }

    #[test]
    fn run_steps_are_the_truncated_quotient_on_either_path() {
        let mut rnd = xorshift(0x57e9);
        for k in 0..20_000u32 {
            // Both sides of the i32 path's limit, and up to the 2^48 the
            // widened differences reach.
            let bits = [20, 31, 32, 40, 48][(k % 5) as usize];
            let d = ((rnd(u32::MAX) as i64) << 16 | rnd(1 << 16) as i64) >> (48 - bits);
            let d = if k & 1 == 0 { d } else { -d };
            let n = 1 + rnd(u16::MAX as u32);
            assert_eq!(run_step(d, n), d / n as i64, "{d} / {n}");
        }
        assert_eq!(run_step(i32::MIN as i64, 1), i32::MIN as i64);
        assert_eq!(run_step(i32::MIN as i64 - 1, 2), (i32::MIN as i64 - 1) / 2);
    }

    #[test]
    fn subdivided_is_exact_at_run_starts_and_span_ends() {
        for every in [1u16, 2, 7, 16] {
            for (t, _) in triangles(0x5eed_0001 ^ every as u32, 40) {
                let p = PerspectiveVaryings::new(&t);
                let s = SubdividedVaryings::new(&t, every);
                let bary = t.barycentrics();
                Spans::new(&t).for_each_span(|span| {
                    let len = (span.x1 - span.x0) as u32;
                    let l = bary.at(span.x0, span.y);
                    let (mut a, mut b) = (p.start(l), s.start_span(l, len));
                    for k in 0..len {
                        if k % every as u32 == 0 || k + 1 == len {
                            assert_eq!(p.value(&a), s.value(&b), "every {every}, pixel {k} of {len}");
                        }
                        p.step(&mut a);
                        s.step(&mut b);
                    }
                });
            }
        }
    }
}
