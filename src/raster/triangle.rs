//! Filling a set-up triangle: spans, early depth test, fragment shader,
//! colour and depth writes. (On 64-bit targets shapes without varyings are
//! shaded first and their writes chosen by the test: [`flat_span`].)
//!
//! A span's pixels take one of three forms of the same loop, all writing
//! the same bytes (tests/raster_rules.rs): the general one
//! ([`FragmentShader::shade`] of every fragment); the clamp-free one, for
//! spans whose screen-linear varyings stay within the shader's
//! [`clamp_free_bounds`](FragmentShader::clamp_free_bounds) (on every
//! target but ARMv7-M and later, where `usat` clamps a channel in one
//! instruction); and the floor form, for shaders with
//! [`FLOOR_BITS`](FragmentShader::FLOOR_BITS) on spans of wide triangles
//! whose floors stay in range, which steps each channel's floor in the
//! top bits of a `u32`.

use core::marker::PhantomData;

use super::interpolate::{DepthAcc, DepthPlane, Derivatives, FloorSteps, Varyings, WithBarycentrics, WithVaryings};
use super::span::Spans;
use super::RasterState;
use crate::color::{BlendMode, Merge};
use crate::fragment::{Fragment, FragmentShader, ShaderRun};
use crate::math::Fx;
use crate::setup::TriangleSetup;
use crate::target::{Depth, DepthFormat, DepthFunc, DepthState, Framebuffer};

/// Rasterizes `t` into `fb`; returns the number of fragments written.
///
/// Spans are clipped to the framebuffer (and scissor), so a triangle set up
/// for a whole frame can be drawn into any band of it; nothing is ever
/// written out of bounds.
pub(crate) fn fill<const N: usize, C, D, FS>(
    t: &TriangleSetup<N>,
    fb: &mut Framebuffer<'_, C, D>,
    shader: &FS,
    state: &RasterState,
) -> u32
where
    C: Copy + Merge<FS::Color>,
    D: DepthFormat,
    FS: FragmentShader<N>,
{
    // Stencil and colour write masks run in their own span loop, chosen once
    // per triangle, so the loops below stay as they are.
    let ops = super::fragment_ops::active(fb, state);
    state.interpolation.dispatch(t, Fill { t, fb, shader, state, ops })
}

/// [`fill_with`] (or, with `ops`, the stencil and colour-mask loop) as a
/// computation over the interpolation mode.
struct Fill<'t, 'f, 'b, const N: usize, C, D, FS> {
    t: &'t TriangleSetup<N>,
    fb: &'f mut Framebuffer<'b, C, D>,
    shader: &'t FS,
    state: &'t RasterState,
    ops: bool,
}

impl<const N: usize, C, D, FS> WithVaryings<N> for Fill<'_, '_, '_, N, C, D, FS>
where
    C: Copy + Merge<FS::Color>,
    D: DepthFormat,
    FS: FragmentShader<N>,
{
    type Output = u32;
    #[inline(always)]
    fn run<V: Varyings<N>>(self, varyings: &V) -> u32 {
        if self.ops {
            super::fragment_ops::fill_with(varyings, self.t, self.fb, self.shader, self.state)
        } else {
            fill_with(varyings, self.t, self.fb, self.shader, self.state)
        }
    }
}

/// The per-span constants of the pixel loop.
struct SpanCx<'a, const N: usize, V, FS> {
    y: i32,
    x: i32,
    front_facing: bool,
    blend: crate::color::BlendMode,
    shader: &'a FS,
    varyings: &'a V,
    derivatives: &'a dyn Derivatives<N>,
    /// Whether every pixel of the span has the same depth (a flat shape at
    /// one depth).
    constant_depth: bool,
}

/// A depth test resolved at compile time for the usual cases, so the
/// pixel loop holds only that comparison.
trait DepthTest {
    fn pass<D: DepthFormat>(z: D, stored: D, state: &DepthState) -> bool;
    fn write(state: &DepthState) -> bool;
}

/// `LESS` with writes.
struct LessWrite;
/// `LEQUAL` with writes.
struct LessEqualWrite;
/// Any function and write mask, read from the state.
struct AnyTest;

impl DepthTest for LessWrite {
    #[inline(always)]
    fn pass<D: DepthFormat>(z: D, stored: D, _: &DepthState) -> bool {
        z < stored
    }
    #[inline(always)]
    fn write(_: &DepthState) -> bool {
        true
    }
}

impl DepthTest for LessEqualWrite {
    #[inline(always)]
    fn pass<D: DepthFormat>(z: D, stored: D, _: &DepthState) -> bool {
        z <= stored
    }
    #[inline(always)]
    fn write(_: &DepthState) -> bool {
        true
    }
}

impl DepthTest for AnyTest {
    #[inline(always)]
    fn pass<D: DepthFormat>(z: D, stored: D, state: &DepthState) -> bool {
        state.func.passes(z, stored)
    }
    #[inline(always)]
    fn write(state: &DepthState) -> bool {
        state.write
    }
}

/// The blend mode resolved at compile time for the common case, so a
/// replacing draw's pixel loop holds a plain store.
trait BlendChoice {
    fn mode(state: BlendMode) -> BlendMode;
}

/// [`BlendMode::Replace`].
struct ReplaceOnly;
/// The state's mode, read per pixel.
struct StateBlend;

impl BlendChoice for ReplaceOnly {
    #[inline(always)]
    fn mode(_: BlendMode) -> BlendMode {
        BlendMode::Replace
    }
}

impl BlendChoice for StateBlend {
    #[inline(always)]
    fn mode(state: BlendMode) -> BlendMode {
        state
    }
}

/// Whether span loops use the shader's clamp-free form
/// ([`FragmentShader::shade_in_bounds`]) where they can: on 64-bit targets
/// and on ARMv6-M, where each clamp is compares and branches (measured:
/// host fill -34 % instructions, M0 fill -15 %), but not on ARMv7-M and
/// later, where one `usat` clamps a channel and the second span loop only
/// costs registers (M4 fill +27 %). ARMv6-M is told apart by its missing
/// 32-bit compare-and-swap, the stable `cfg` that separates it.
const CLAMP_FREE_SPANS: bool =
    cfg!(any(target_pointer_width = "64", not(all(target_arch = "arm", target_has_atomic = "32"))));

/// Which of the shader's two forms a span loop calls.
trait Shading {
    fn shade<const N: usize, FS: FragmentShader<N>>(shader: &FS, f: &Fragment<'_, N>) -> Option<FS::Color>;
}

/// [`FragmentShader::shade`].
struct Shade;
/// [`FragmentShader::shade_in_bounds`], for a span whose varyings all lie
/// within the shader's [`clamp_free_bounds`](FragmentShader::clamp_free_bounds).
struct ShadeInBounds;

impl Shading for Shade {
    #[inline(always)]
    fn shade<const N: usize, FS: FragmentShader<N>>(shader: &FS, f: &Fragment<'_, N>) -> Option<FS::Color> {
        shader.shade(f)
    }
}

impl Shading for ShadeInBounds {
    #[inline(always)]
    fn shade<const N: usize, FS: FragmentShader<N>>(shader: &FS, f: &Fragment<'_, N>) -> Option<FS::Color> {
        shader.shade_in_bounds(f)
    }
}

/// One span with a depth buffer: [`flat_span`] for shapes without
/// varyings on 64-bit targets, else [`branching_span`].
#[allow(clippy::too_many_arguments)]
#[inline(always)]
fn depth_span<const N: usize, V, C, D, FS, T, B, Z, S>(
    cx: &SpanCx<'_, N, V, FS>,
    crow: &mut [C],
    drow: &mut [D],
    z: Z,
    dz: Z,
    acc: V::Acc,
    state: DepthState,
) -> u32
where
    V: Varyings<N>,
    C: Copy + Merge<FS::Color>,
    D: DepthFormat,
    FS: FragmentShader<N>,
    T: DepthTest,
    B: BlendChoice,
    Z: DepthAcc,
    S: Shading,
{
    if FLAT_SPANS_SELECT && N == 0 {
        flat_span::<N, V, C, D, FS, T, B, Z, S>(cx, crow, drow, z, dz, state)
    } else {
        branching_span::<N, V, C, D, FS, T, B, Z, S>(cx, crow, drow, z, dz, acc, state)
    }
}

/// Whether [`depth_span`] of a shape without varyings takes [`flat_span`]:
/// on 64-bit targets. Measured on the host (alternating profile loops,
/// many-small at 320x240, minimum of 5 or 6, in three sessions of runs):
/// -15 to -16 % (Rgba8888 + u32) and -13 to -17 % (Rgb565 + u16) in time.
/// On the Cortex-M4, whose branches cost a cycle or two, the selects are
/// more instructions than the branch (many-small +2.6 %, the M0's +0.9 %
/// besides its generator).
const FLAT_SPANS_SELECT: bool = cfg!(target_pointer_width = "64");

/// [`depth_span`] for a shape without varyings on 64-bit targets
/// ([`FLAT_SPANS_SELECT`]): every pixel is shaded, and its colour and depth
/// chosen by the depth test without a branch ([`Merge::select`]). Small
/// triangles overlapping at random depths (many-small) fail and pass the
/// test in no pattern a branch predictor learns. A span at one depth
/// (`cx.constant_depth`) keeps no depth accumulator.
#[allow(clippy::too_many_arguments)]
#[inline(always)]
fn flat_span<const N: usize, V, C, D, FS, T, B, Z, S>(
    cx: &SpanCx<'_, N, V, FS>,
    crow: &mut [C],
    drow: &mut [D],
    mut z: Z,
    dz: Z,
    state: DepthState,
) -> u32
where
    V: Varyings<N>,
    C: Copy + Merge<FS::Color>,
    D: DepthFormat,
    FS: FragmentShader<N>,
    T: DepthTest,
    B: BlendChoice,
    Z: DepthAcc,
    S: Shading,
{
    let mut frag = Fragment::with_source(cx.x, cx.y, Depth::FAR, cx.front_facing, [Fx::ZERO; N], cx.derivatives);
    let mut written = 0;
    let mut pixel = |c: &mut C, d: &mut D, frag: &Fragment<'_, N>, zs: D| {
        // Straight-line code: the choices below stay conditional moves.
        let shaded = S::shade(cx.shader, frag);
        let mut merged = *c;
        if let Some(col) = shaded {
            C::merge(&mut merged, col, B::mode(cx.blend));
        }
        let pass = shaded.is_some() & T::pass(zs, *d, &state);
        *c = C::select(pass, merged, *c);
        if T::write(&state) {
            *d = core::hint::select_unpredictable(pass, zs, *d);
        }
        written += pass as u32;
    };
    if cx.constant_depth {
        frag.depth = z.depth();
        let zs = D::from_depth(frag.depth);
        for (c, d) in crow.iter_mut().zip(drow.iter_mut()) {
            pixel(c, d, &frag, zs);
            frag.x += 1;
        }
    } else {
        for (c, d) in crow.iter_mut().zip(drow.iter_mut()) {
            frag.depth = z.depth();
            pixel(c, d, &frag, D::from_depth(frag.depth));
            frag.x += 1;
            z.step(dz);
        }
    }
    written
}

/// One span with a depth buffer: early depth test, shade, merge, write.
#[allow(clippy::too_many_arguments)]
#[inline(always)]
fn branching_span<const N: usize, V, C, D, FS, T, B, Z, S>(
    cx: &SpanCx<'_, N, V, FS>,
    crow: &mut [C],
    drow: &mut [D],
    mut z: Z,
    dz: Z,
    mut acc: V::Acc,
    state: DepthState,
) -> u32
where
    V: Varyings<N>,
    C: Copy + Merge<FS::Color>,
    D: DepthFormat,
    FS: FragmentShader<N>,
    T: DepthTest,
    B: BlendChoice,
    Z: DepthAcc,
    S: Shading,
{
    let mut written = 0;
    let skipped = core::cell::Cell::new(0u32);
    // Known at compile time (see `DEPTH_SPAN_COUNTS_SKIPPED`).
    let count_skips = DEPTH_SPAN_COUNTS_SKIPPED && N > 0;
    // The span's fragment, its row, facing and derivative source set once:
    // a shader that reads varyings by index keeps the fragment in memory,
    // and the pixel then stores only what changes.
    let mut frag = Fragment::with_source(cx.x, cx.y, Depth::FAR, cx.front_facing, [Fx::ZERO; N], cx.derivatives);
    let n = crow.len().min(drow.len());
    let (crow, drow) = (&mut crow[..n], &mut drow[..n]);
    for k in 0..n {
        let (c, d) = (&mut crow[k], &mut drow[k]);
        let zw = z.depth();
        let zs = D::from_depth(zw);
        let mut shaded = false;
        if T::pass(zs, *d, &state) {
            frag.x = cx.x + k as i32;
            frag.depth = zw;
            frag.varyings = cx.varyings.value_inside(&acc);
            if let Some(col) = S::shade(cx.shader, &frag) {
                C::merge(c, col, B::mode(cx.blend));
                if T::write(&state) {
                    *d = zs;
                }
                shaded = true;
                if !count_skips {
                    written += 1;
                }
            }
        }
        if count_skips && !shaded {
            count_skipped(&skipped);
        }
        z.step(dz);
        cx.varyings.step(&mut acc);
    }
    if count_skips {
        n as u32 - skipped.get()
    } else {
        written
    }
}

/// Whether [`depth_span`] of a shader with varyings counts the pixels it
/// does not write, out of line ([`count_skipped`]), instead of those it
/// writes in a register: on 32-bit targets, where that register was a step
/// reloaded every pixel (measured on the M4 in one piece: gouraud-mesh
/// -0.71 %, textured-nearest -0.85 %, bilinear -0.47 %, fill -0.33 %).
/// Flat shapes keep the register: their loop has one to spare, and
/// many-small's depth tests fail often (+2.75 % with the call).
const DEPTH_SPAN_COUNTS_SKIPPED: bool = cfg!(not(target_pointer_width = "64"));

/// One span of a shader with a floor form ([`FragmentShader::FLOOR_BITS`])
/// whose floors fit that form on every pixel: varyings 0..3 held as their
/// floors in the top bits of a `u32` each ([`Varyings::floor_accumulators`]),
/// so a pixel is the depth test, one shift per channel and the shader's
/// packing. The same pixels as [`depth_span`] (tests/raster_rules.rs).
/// Returns how many of the `min(crow.len(), drow.len())` pixels it wrote,
/// or with `RIGHT_TO_LEFT` how many it did not: there the caller, which
/// knows the length, subtracts (the written count kept the length live
/// through the loop, and on the M4 that register cost a spill per pixel,
/// 487,004 -> 505,772 instructions for the whole-frame fill; on x86-64 the
/// subtraction outside cost the sphere 0.4 % more instructions).
#[allow(clippy::too_many_arguments)]
#[inline(never)]
fn floor_span<const N: usize, C, D, FS, T, B, Z, const RIGHT_TO_LEFT: bool>(
    shader: &FS,
    crow: &mut [C],
    drow: &mut [D],
    z: Z,
    dz: Z,
    mut acc: [u32; 3],
    dx: [u32; 3],
    state: DepthState,
    blend: BlendMode,
) -> u32
where
    C: Copy + Merge<FS::Color>,
    D: DepthFormat,
    FS: FragmentShader<N>,
    T: DepthTest,
    B: BlendChoice,
    Z: DepthAcc,
{
    let Some(bits) = FS::FLOOR_BITS else { return 0 };
    // `b` is a constant of the shader: one immediate shift.
    let floor = |a: u32, b: u32| a.checked_shr(32u32.wrapping_sub(b)).unwrap_or(0);
    let n = crow.len().min(drow.len());
    let (crow, drow) = (&mut crow[..n], &mut drow[..n]);
    let skipped = core::cell::Cell::new(0u32);
    // `RIGHT_TO_LEFT` (32-bit targets, see `FLOOR_RIGHT_TO_LEFT`): from
    // the last pixel's values (`k` steps of wrapping adds are one wrapping
    // product, and a step back undoes one exactly), the same pixels.
    let last = if RIGHT_TO_LEFT { n.saturating_sub(1) as u32 } else { 0 };
    let mut z = z.step_by(dz, last);
    for (a, d) in acc.iter_mut().zip(dx) {
        *a = a.wrapping_add(d.wrapping_mul(last));
    }
    for i in 0..n {
        let k = if RIGHT_TO_LEFT { n - 1 - i } else { i };
        let (c, d) = (&mut crow[k], &mut drow[k]);
        let zs = D::from_depth(z.depth());
        // Early depth test: shaded only where it passes.
        let shaded = if T::pass(zs, *d, &state) {
            shader.shade_floors([floor(acc[0], bits[0]), floor(acc[1], bits[1]), floor(acc[2], bits[2])])
        } else {
            None
        };
        match shaded {
            Some(col) => {
                C::merge(c, col, B::mode(blend));
                if T::write(&state) {
                    *d = zs;
                }
            }
            _ => count_skipped(&skipped),
        }
        if RIGHT_TO_LEFT {
            z.step_back(dz);
            for (a, d) in acc.iter_mut().zip(dx) {
                *a = a.wrapping_sub(d);
            }
        } else {
            z.step(dz);
            for (a, d) in acc.iter_mut().zip(dx) {
                *a = a.wrapping_add(d);
            }
        }
    }
    if RIGHT_TO_LEFT {
        skipped.get()
    } else {
        n as u32 - skipped.get()
    }
}

/// The shortest span [`floor_span`] takes, and the narrowest triangle
/// that tries it: 16 pixels on 32-bit targets, where its check and call
/// cost about 100 instructions per span on the M4, which it saves back at
/// about 10 per pixel (taken for every span, it cost the M4's Gouraud
/// sphere, 3 pixels per span, +5 %; from 8 or 12 pixels, +0.8 % and
/// +0.2 %); 8 on 64-bit targets, where it pays from shorter spans
/// (alternating profile loops, the host's Gouraud sphere at 320x240 from
/// 16 pixels to: 12, -1 %; 8, -2 %; 6, -1.5 %; 4, -1 %; at 640x480 with 8,
/// -1.3 %; callgrind -0.9 %).
const FLOOR_SPAN_MIN: usize = if cfg!(target_pointer_width = "64") { 8 } else { 16 };

/// Whether every span loop of a 32-bit target steps the edge walk inline,
/// not only the loops of flat colour, whose spans cost little beyond their
/// walk (M4 many-small -2.9 % without its generator). For every loop it
/// first cost 6 KB of flash and the textured scenes 1 %; since the span
/// starts' unsigned offsets (`LinearVaryings::start`) it pays on the M4:
/// in one piece gouraud-mesh -0.9 %, the textured scenes -0.3 to -0.5 %,
/// fill -0.4 %, for 0.4-1.2 KB. Not on ARMv6-M, where it was a wash (fill
/// +0.17 %, the sphere -0.13 %) for 0.7-1.8 KB.
const INLINE_WALK_STEP: bool = !cfg!(fixel_no_long_multiply);

/// Whether [`floor_span`] walks its pixels right to left: on 32-bit
/// targets, where the loop then counts its index down to zero, so both
/// rows share it and its test is the decrement's flags (measured: the
/// M4's loop 21 -> 18 instructions a pixel, the M0's fill -15 %); on
/// x86-64 that order made fill and the sphere 2-3 % slower. Both orders
/// write the same pixels (`floor_span_orders_agree`).
const FLOOR_RIGHT_TO_LEFT: bool = cfg!(not(target_pointer_width = "64"));

/// Whether the triangle's [`Varyings::raw_range`] shows, for every span,
/// the clamp-free bounds `bounds` on the first `count` varyings
/// ([`Varyings::span_within`]) and the floor form in `floor_bits`
/// ([`Varyings::floor_accumulators`]). Out of line: one copy per mode,
/// where inlined into every span loop it took the Cortex-M0's image 4 KB.
#[inline(never)]
fn proven_span_tests<const N: usize, V: Varyings<N>>(
    varyings: &V,
    t: &TriangleSetup<N>,
    bounds: Option<&[Option<(i32, i32)>; N]>,
    count: usize,
    floor_bits: Option<[u32; 3]>,
) -> (bool, bool) {
    match varyings.raw_range(t) {
        Some(r) => (bounds.is_some_and(|b| r.within(b, count)), floor_bits.is_some_and(|bits| r.floors_fit(bits))),
        None => (false, false),
    }
}

/// One more pixel that [`floor_span`] did not write, out of line. The
/// count kept in a register cost the M4's loop a spill on every pixel
/// written (the usual case), and a call in the loop also keeps LLVM from
/// unrolling it four times, which spilled more (measured, M4 fill: 35.3
/// instructions per pixel with the count in a register, 28.5 without).
#[cold]
#[inline(never)]
fn count_skipped(n: &core::cell::Cell<u32>) {
    n.set(n.get() + 1);
}

fn fill_with<const N: usize, V, C, D, FS>(
    varyings: &V,
    t: &TriangleSetup<N>,
    fb: &mut Framebuffer<'_, C, D>,
    shader: &FS,
    state: &RasterState,
) -> u32
where
    V: Varyings<N>,
    C: Copy + Merge<FS::Color>,
    D: DepthFormat,
    FS: FragmentShader<N>,
{
    if D::BITS <= 16 {
        fill_with_depth::<N, V, C, D, FS, u32>(varyings, t, fb, shader, state)
    } else {
        fill_with_depth::<N, V, C, D, FS, i64>(varyings, t, fb, shader, state)
    }
}

/// [`fill_with`] for depth accumulator `Z`: the depth test and blend mode
/// resolved into the span loop's type.
fn fill_with_depth<const N: usize, V, C, D, FS, Z>(
    varyings: &V,
    t: &TriangleSetup<N>,
    fb: &mut Framebuffer<'_, C, D>,
    shader: &FS,
    state: &RasterState,
) -> u32
where
    V: Varyings<N>,
    C: Copy + Merge<FS::Color>,
    D: DepthFormat,
    FS: FragmentShader<N>,
    Z: DepthAcc,
{
    let ds = state.depth;
    let has_depth = fb.depth().is_some();
    let replace = state.blend == BlendMode::Replace;
    // Fast paths for the two usual opaque states, one general loop for the
    // rest: every extra specialisation is another copy of the span loop per
    // shader and interpolation mode, which a 256 KiB-flash part pays for.
    // The fast paths run the shader specialised to its configuration
    // (`FragmentShader::specialized`); the general loop runs it as it is.
    match (has_depth, ds.func, ds.write, replace) {
        (true, DepthFunc::Less, true, true) => {
            shader.specialized(SpansRun::<N, V, C, D, LessWrite, ReplaceOnly, Z>::new(varyings, t, fb, state))
        }
        (true, DepthFunc::LessEqual, true, true) => {
            shader.specialized(SpansRun::<N, V, C, D, LessEqualWrite, ReplaceOnly, Z>::new(varyings, t, fb, state))
        }
        _ => fill_spans_any::<N, V, C, D, FS, Z>(varyings, t, fb, shader, state),
    }
}

/// [`fill_spans`] for one depth test, blend choice and depth accumulator,
/// as a computation over the shader ([`FragmentShader::specialized`]).
struct SpansRun<'a, 'f, 'b, const N: usize, V, C, D, T, B, Z> {
    varyings: &'a V,
    t: &'a TriangleSetup<N>,
    fb: &'f mut Framebuffer<'b, C, D>,
    state: &'a RasterState,
    loop_types: PhantomData<(T, B, Z)>,
}

impl<'a, 'f, 'b, const N: usize, V, C, D, T, B, Z> SpansRun<'a, 'f, 'b, N, V, C, D, T, B, Z> {
    #[inline(always)]
    fn new(
        varyings: &'a V,
        t: &'a TriangleSetup<N>,
        fb: &'f mut Framebuffer<'b, C, D>,
        state: &'a RasterState,
    ) -> Self {
        Self { varyings, t, fb, state, loop_types: PhantomData }
    }
}

impl<const N: usize, V, C, D, T, B, Z, Col> ShaderRun<N, Col> for SpansRun<'_, '_, '_, N, V, C, D, T, B, Z>
where
    V: Varyings<N>,
    C: Copy + Merge<Col>,
    D: DepthFormat,
    T: DepthTest,
    B: BlendChoice,
    Z: DepthAcc,
{
    type Output = u32;

    const COMMON: bool = V::PERSPECTIVE;

    #[inline(always)]
    fn run<S: FragmentShader<N, Color = Col>>(self, shader: &S) -> u32 {
        fill_spans::<N, V, C, D, S, T, B, Z, true>(self.varyings, self.t, self.fb, shader, self.state)
    }
}

/// [`fill_spans`] for any depth test and blend state, out of line: its
/// loop stays out of the registers of the two fast paths beside it.
#[inline(never)]
fn fill_spans_any<const N: usize, V, C, D, FS, Z>(
    varyings: &V,
    t: &TriangleSetup<N>,
    fb: &mut Framebuffer<'_, C, D>,
    shader: &FS,
    state: &RasterState,
) -> u32
where
    V: Varyings<N>,
    C: Copy + Merge<FS::Color>,
    D: DepthFormat,
    FS: FragmentShader<N>,
    Z: DepthAcc,
{
    fill_spans::<N, V, C, D, FS, AnyTest, StateBlend, Z, false>(varyings, t, fb, shader, state)
}

/// The span loop for one depth-test type. With `FLOOR_FORM` (the usual
/// opaque states), a triangle wide enough for the shader's floor form
/// ([`FragmentShader::FLOOR_BITS`]) runs the loop that tries it, out of
/// line; every other triangle the loop without it. The other states keep
/// one loop: each form is another copy of the span loop in flash.
#[inline(always)]
fn fill_spans<const N: usize, V, C, D, FS, T, B, Z, const FLOOR_FORM: bool>(
    varyings: &V,
    t: &TriangleSetup<N>,
    fb: &mut Framebuffer<'_, C, D>,
    shader: &FS,
    state: &RasterState,
) -> u32
where
    V: Varyings<N>,
    C: Copy + Merge<FS::Color>,
    D: DepthFormat,
    FS: FragmentShader<N>,
    T: DepthTest,
    B: BlendChoice,
    Z: DepthAcc,
{
    // `None` at compile time for every shader and mode without the form.
    match FS::FLOOR_BITS.filter(|_| FLOOR_FORM).and_then(|bits| varyings.floor_steps(bits)) {
        Some(f) if t.bbox().width() as usize >= FLOOR_SPAN_MIN => {
            fill_spans_floor::<N, V, C, D, FS, T, B, Z>(varyings, t, fb, shader, state, f)
        }
        _ => span_loop::<N, V, C, D, FS, T, B, Z, false>(varyings, t, fb, shader, state, None),
    }
}

/// [`span_loop`] with the floor form, out of line: the two loops then
/// keep their registers apart.
#[inline(never)]
fn fill_spans_floor<const N: usize, V, C, D, FS, T, B, Z>(
    varyings: &V,
    t: &TriangleSetup<N>,
    fb: &mut Framebuffer<'_, C, D>,
    shader: &FS,
    state: &RasterState,
    floor_steps: FloorSteps,
) -> u32
where
    V: Varyings<N>,
    C: Copy + Merge<FS::Color>,
    D: DepthFormat,
    FS: FragmentShader<N>,
    T: DepthTest,
    B: BlendChoice,
    Z: DepthAcc,
{
    span_loop::<N, V, C, D, FS, T, B, Z, true>(varyings, t, fb, shader, state, Some(floor_steps))
}

/// Each span's start values from the barycentrics, then [`floor_span`]
/// where `floor_steps` allows and the span's floors fit, else
/// [`depth_span`] (or the plain loop without a depth buffer), with the
/// shader's clamp-free form where the span's varyings stay within its
/// bounds. `FLOOR` tells the two callers' instances apart, so each inlines
/// its own span closure.
#[inline(always)]
fn span_loop<const N: usize, V, C, D, FS, T, B, Z, const FLOOR: bool>(
    varyings: &V,
    t: &TriangleSetup<N>,
    fb: &mut Framebuffer<'_, C, D>,
    shader: &FS,
    state: &RasterState,
    floor_steps: Option<FloorSteps>,
) -> u32
where
    V: Varyings<N>,
    C: Copy + Merge<FS::Color>,
    D: DepthFormat,
    FS: FragmentShader<N>,
    T: DepthTest,
    B: BlendChoice,
    Z: DepthAcc,
{
    let depth_plane = DepthPlane::new(t);
    let bary = t.plane_barycentrics();
    let derivatives = WithBarycentrics { bary, varyings };
    // Inside the colour buffer (the clip rectangle's definition) and the
    // depth buffer (equal rectangles, but checked here once): every span
    // lies inside both, so `run_mut` finds its rows with one bounds check.
    let mut clip = super::clip_rect(fb, state);
    if let Some(d) = fb.depth() {
        clip = clip.intersect(&d.rect());
    }
    let ox = fb.color.rect().x0();
    let (color, mut depth) = fb.split();
    let front_facing = t.front_facing();
    let (ds, blend) = (state.depth, state.blend);
    let dz = Z::dx(&depth_plane);
    // Flat shapes (no varyings) at one depth, the many-small scene's
    // triangles and 2D overlays: each span's depth without its products.
    // Known `None` at compile time for shaders with varyings, whose loops
    // keep no branch for it.
    let z_constant = if N == 0 { depth_plane.constant_start::<Z>() } else { None };
    let constant_depth = N == 0 && z_constant.is_some();
    // `None` for most shaders, known at compile time: their loops hold
    // only `shade`. Beside the floor form on 64-bit targets only: there the
    // wide triangles' short spans (most of a mesh's) take it too (measured:
    // the host's Gouraud sphere -2 to -6 % in time, fill -1 %); on 32-bit
    // ones it would be a third loop in flash for a few spans.
    let raw_bounds = if CLAMP_FREE_SPANS && (!FLOOR || cfg!(target_pointer_width = "64")) {
        shader.clamp_free_bounds()
    } else {
        None
    };
    let bounds = raw_bounds.map(|b| varyings.acc_bounds(&b));
    // Both span tests at once for the whole triangle where the range of
    // its varyings shows them (every triangle of colours within their
    // channels' range but slivers and the huge): then no span tests its
    // ends.
    let floor_bits = FS::FLOOR_BITS.filter(|_| floor_steps.is_some());
    let (all_within, floors_fit) = if raw_bounds.is_some() || floor_bits.is_some() {
        proven_span_tests(varyings, t, raw_bounds.as_ref(), FS::CLAMP_FREE_VARYINGS, floor_bits)
    } else {
        (false, false)
    };
    let mut written = 0u32;
    // The walk's step inline ([`INLINE_WALK_STEP`]; on 64-bit targets it
    // always is).
    Spans::walk_within(t, &clip, N == 0 || INLINE_WALK_STEP, |span| {
        let (a, len) = ((span.x0 - ox) as usize, (span.x1 - span.x0) as usize);
        let Some(crow) = color.run_mut(span.y, a, len) else { return };
        let l = bary.offset(span.x0, span.y);
        // `N == 0` again here: read from the closure's environment, the
        // constant `None` was not folded on the M4 (+1 instruction a span).
        let mut z = match z_constant {
            Some(z) if N == 0 => z,
            _ => Z::start(&depth_plane, l),
        };
        let mut acc = varyings.start_span(l, len as u32);
        let cx = SpanCx {
            y: span.y,
            x: span.x0,
            front_facing,
            blend,
            shader,
            varyings,
            derivatives: &derivatives,
            constant_depth,
        };
        match depth.as_mut().and_then(|d| d.run_mut(span.y, a, len)) {
            Some(drow) => {
                let floors = match &floor_steps {
                    Some(f) if FLOOR && crow.len() >= FLOOR_SPAN_MIN => {
                        varyings.floor_accumulators(&acc, crow.len() as u32, f, floors_fit).map(|a| (a, f.dx))
                    }
                    _ => None,
                };
                written += match (floors, &bounds) {
                    (Some((a, dx)), _) => {
                        let count = floor_span::<N, C, D, FS, T, B, Z, FLOOR_RIGHT_TO_LEFT>(
                            shader, crow, drow, z, dz, a, dx, ds, blend,
                        );
                        // Both rows hold the span's `len` pixels.
                        if FLOOR_RIGHT_TO_LEFT {
                            len as u32 - count
                        } else {
                            count
                        }
                    }
                    (None, Some(b))
                        if all_within || varyings.span_within(&acc, crow.len() as u32, b, FS::CLAMP_FREE_VARYINGS) =>
                    {
                        depth_span::<_, _, _, _, _, T, B, Z, ShadeInBounds>(&cx, crow, drow, z, dz, acc, ds)
                    }
                    _ => depth_span::<_, _, _, _, _, T, B, Z, Shade>(&cx, crow, drow, z, dz, acc, ds),
                };
            }
            None => {
                for (k, c) in crow.iter_mut().enumerate() {
                    let frag = Fragment::with_source(
                        cx.x + k as i32,
                        cx.y,
                        z.depth(),
                        front_facing,
                        varyings.value_inside(&acc),
                        &derivatives,
                    );
                    if let Some(col) = shader.shade(&frag) {
                        C::merge(c, col, B::mode(blend));
                        written += 1;
                    }
                    z.step(dz);
                    varyings.step(&mut acc);
                }
            }
        }
    });
    written
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::color::{Rgb565, Rgba8888};
    use crate::raster::interpolate::LinearVaryings;
    use crate::setup::{CullMode, FrontFace, WindowVertex};
    use crate::shaders::VertexColor;
    use crate::target::PixelRect;

    /// A shader without varyings that reads the whole fragment and
    /// discards some pixels: each colour depends on `x`, `y` and depth.
    struct Checks;

    impl FragmentShader<0> for Checks {
        type Color = Rgba8888;
        fn shade(&self, f: &Fragment<'_, 0>) -> Option<Rgba8888> {
            let v = (f.x * 7 + f.y * 3) as u32;
            let a = if f.front_facing { 0x80 } else { 0x40 } | v as u8;
            (!v.is_multiple_of(5)).then(|| Rgba8888::new(v as u8, (f.depth.0 >> 8) as u8, (f.depth.0 >> 24) as u8, a))
        }
    }

    /// [`flat_span`] (branch-free, 64-bit targets) and [`branching_span`]
    /// write the same colours and depths and count the same pixels, for
    /// random spans of a shape without varyings over random rows: every
    /// depth test and write mask, blend modes, constant and sloped depth,
    /// both depth accumulators and colour formats, a shader that discards.
    #[test]
    fn flat_spans_equal_branching_spans() {
        trait Random {
            fn random(v: u32) -> Self;
        }
        impl Random for Rgb565 {
            fn random(v: u32) -> Self {
                Rgb565::new((v & 31) as u8, (v >> 5 & 63) as u8, (v >> 11 & 31) as u8)
            }
        }
        impl Random for Rgba8888 {
            fn random(v: u32) -> Self {
                let [r, g, b, a] = v.to_le_bytes();
                Rgba8888::new(r, g, b, a)
            }
        }
        fn run<C, D, Z, T, B>(
            rnd: &mut dyn FnMut(u32) -> u32,
            z: Z,
            dz: Z,
            constant: bool,
            ds: DepthState,
            blend: BlendMode,
        ) -> (u32, u32)
        where
            C: Copy + Merge<Rgba8888> + PartialEq + core::fmt::Debug + Random,
            D: DepthFormat,
            Z: DepthAcc,
            T: DepthTest,
            B: BlendChoice,
        {
            let v = |x: i32, y: i32| WindowVertex::<0>::new(x << 8, y << 8, Depth(0), []);
            let clip = PixelRect::new(0, 0, 64, 64).unwrap();
            let t = TriangleSetup::new([v(0, 0), v(60, 0), v(0, 60)], [], CullMode::None, FrontFace::Ccw, &clip)
                .expect("a triangle");
            let varyings = LinearVaryings::<0>::new(&t);
            let derivatives = WithBarycentrics { bary: t.plane_barycentrics(), varyings: &varyings };
            let (x, y) = (rnd(64) as i32, rnd(64) as i32);
            let cx = SpanCx {
                y,
                x,
                front_facing: rnd(2) == 0,
                blend,
                shader: &Checks,
                varyings: &varyings,
                derivatives: &derivatives,
                constant_depth: constant,
            };
            let n = rnd(40) as usize;
            let crow: std::vec::Vec<C> = (0..n).map(|_| C::random(rnd(1 << 16) << 16 | rnd(1 << 16))).collect();
            // Stored depths one unit below, at or above the fragment's (all
            // three outcomes of every test), or anywhere.
            let mut zk = z;
            let drow: std::vec::Vec<D> = (0..n)
                .map(|_| {
                    let zw = zk.depth().0;
                    zk.step(dz);
                    let unit = 1u32 << (32 - D::BITS);
                    let stored = match rnd(4) {
                        0 => zw.wrapping_sub(unit),
                        1 => zw,
                        2 => zw.wrapping_add(unit),
                        _ => rnd(1 << 16) << 16 | rnd(1 << 16),
                    };
                    D::from_depth(Depth(stored))
                })
                .collect();
            let (mut c1, mut d1, mut c2, mut d2) = (crow.clone(), drow.clone(), crow, drow);
            let flat = flat_span::<0, _, _, _, _, T, B, Z, Shade>(&cx, &mut c1, &mut d1, z, dz, ds);
            let branching = branching_span::<0, _, _, _, _, T, B, Z, Shade>(&cx, &mut c2, &mut d2, z, dz, [], ds);
            assert_eq!((flat, &c1, &d1), (branching, &c2, &d2), "{ds:?} {blend:?} constant {constant}");
            (flat, n as u32)
        }
        let mut rnd = crate::test_rng::xorshift(0xF1A7_5E1E);
        let funcs = [
            DepthFunc::Never,
            DepthFunc::Less,
            DepthFunc::Equal,
            DepthFunc::LessEqual,
            DepthFunc::Greater,
            DepthFunc::NotEqual,
            DepthFunc::GreaterEqual,
            DepthFunc::Always,
        ];
        let blends = [BlendMode::Replace, BlendMode::Over, BlendMode::Additive, BlendMode::Multiply];
        let mut totals = [(0u32, 0u32); 4];
        for case in 0..3000 {
            let constant = case % 2 == 0;
            // 16-bit depth: a u32 accumulator, the stored value its top half.
            let (z, dz) = (rnd(1 << 16) << 16 | rnd(1 << 16), if constant { 0 } else { rnd(1 << 12) });
            // 32-bit depth: an i64 accumulator, 30 fractional bits.
            let (z64, dz64) = ((z as i64) << 30, (dz as i64) << 30);
            let ds = DepthState { func: funcs[rnd(8) as usize], write: rnd(4) != 0 };
            let blend = blends[rnd(4) as usize];
            let r = &mut rnd;
            let (less, leq) = (DepthState::LESS_WRITE, DepthState::LESS_EQUAL_WRITE);
            let replace = BlendMode::Replace;
            let counts = [
                run::<Rgb565, u16, u32, LessWrite, ReplaceOnly>(r, z, dz, constant, less, replace),
                run::<Rgb565, u16, u32, LessEqualWrite, ReplaceOnly>(r, z, dz, constant, leq, replace),
                run::<Rgba8888, u32, i64, LessWrite, ReplaceOnly>(r, z64, dz64, constant, less, replace),
                run::<Rgba8888, u32, i64, LessEqualWrite, ReplaceOnly>(r, z64, dz64, constant, leq, replace),
            ];
            for (t, (w, n)) in totals.iter_mut().zip(counts) {
                *t = (t.0 + w, t.1 + n);
            }
            run::<Rgb565, u16, u32, AnyTest, StateBlend>(r, z, dz, constant, ds, blend);
            run::<Rgba8888, u32, i64, AnyTest, StateBlend>(r, z64, dz64, constant, ds, blend);
        }
        // Not vacuous: in every fast-path case pixels both pass and fail
        // (stored depths below, at and above the fragment's; a fifth discarded).
        for (written, pixels) in totals {
            assert!(written > pixels / 5 && written < 4 * pixels / 5, "{written} of {pixels}");
        }
    }

    /// [`floor_span`] left to right and right to left: the same colours,
    /// depths and written count, for random spans (lengths 0 to 200, both
    /// depth tests, both depth accumulators) over random depth rows, so
    /// that about half the pixels fail the test.
    #[test]
    fn floor_span_orders_agree() {
        let mut rnd = crate::test_rng::xorshift(0x5EED_F100);
        let shader = VertexColor::<Rgb565>::new();
        let rand_u32 = |rnd: &mut dyn FnMut(u32) -> u32| rnd(1 << 16) << 16 | rnd(1 << 16);
        let (mut total, mut skipped) = (0, 0);
        for case in 0..400 {
            let n = rnd(200) as usize;
            let mut drow = [0u16; 200];
            drow.iter_mut().for_each(|d| *d = rnd(1 << 16) as u16);
            let crow = [Rgb565::new(1, 2, 3); 200];
            let acc = [rand_u32(&mut rnd), rand_u32(&mut rnd), rand_u32(&mut rnd)];
            let dx = [rand_u32(&mut rnd), rand_u32(&mut rnd), rand_u32(&mut rnd)];
            let (z, dz) = (rand_u32(&mut rnd), rand_u32(&mut rnd) >> rnd(24));
            let (z64, dz64) = ((z as i64) << 30, (dz as i64) << 30);
            let (ds, blend) = (DepthState::LESS_EQUAL_WRITE, BlendMode::Replace);
            let run = |right_to_left: bool| {
                let (mut c, mut d, mut c2, mut d2) = (crow, drow, crow, drow);
                let (c_, d_, c2_, d2_) = (&mut c[..n], &mut d[..n], &mut c2[..n], &mut d2[..n]);
                // Written counts (the right-to-left form returns the skipped).
                let written = if right_to_left {
                    [
                        floor_span::<3, _, _, _, LessEqualWrite, ReplaceOnly, u32, true>(
                            &shader, c_, d_, z, dz, acc, dx, ds, blend,
                        ),
                        floor_span::<3, _, _, _, LessWrite, ReplaceOnly, i64, true>(
                            &shader, c2_, d2_, z64, dz64, acc, dx, ds, blend,
                        ),
                    ]
                    .map(|skipped| n as u32 - skipped)
                } else {
                    [
                        floor_span::<3, _, _, _, LessEqualWrite, ReplaceOnly, u32, false>(
                            &shader, c_, d_, z, dz, acc, dx, ds, blend,
                        ),
                        floor_span::<3, _, _, _, LessWrite, ReplaceOnly, i64, false>(
                            &shader, c2_, d2_, z64, dz64, acc, dx, ds, blend,
                        ),
                    ]
                };
                (c, d, c2, d2, written)
            };
            let (ltr, rtl) = (run(false), run(true));
            assert_eq!(ltr, rtl, "case {case}");
            total += n as u32;
            skipped += n as u32 - ltr.4[0];
        }
        // Both outcomes of the depth test occur, often.
        assert!(skipped > total / 4 && skipped < 3 * total / 4, "{skipped} of {total}");
    }
}
