//! The fragment operations beyond the depth test (lecture 4, "fragment
//! merging"; "auxiliary buffers: alpha, stencil"): the stencil test and its
//! operations and the colour write mask, in OpenGL's order —
//!
//! ```text
//! scissor -> stencil test -> depth test -> fragment shader -> stencil pass op
//!   -> blend -> colour write mask -> depth write
//! ```
//!
//! This is a second span loop, chosen once per triangle by
//! [`active`]: only a draw with a stencil test and a stencil buffer
//! attached, or with a colour mask other than all channels, comes here;
//! every other draw runs the depth-specialised loop of `triangle`
//! unchanged, so the stencil costs nothing when unused. It is built from the
//! same parts — [`Spans`], [`DepthPlane`], the [`Varyings`] modes and
//! [`Fragment::with_source`] — so the pixels covered and the values
//! interpolated are exactly those of the other loop. Lines and points go
//! through [`put`], one fragment at a time, whatever their state.

use super::interpolate::{DepthAcc, DepthPlane, Varyings, WithBarycentrics};
use super::span::Spans;
use super::RasterState;
use crate::color::{BlendMode, ColorMask, Merge};
use crate::fragment::{Fragment, FragmentShader};
use crate::math::Fx;
use crate::setup::TriangleSetup;
use crate::target::{Depth, DepthFormat, DepthState, Framebuffer, StencilFace};

/// Whether a draw with `state` into `fb` needs the fragment operations of
/// this module: a stencil test with a stencil buffer to test against, or a
/// colour write mask.
#[inline]
pub(crate) fn active<C: Copy, D: DepthFormat>(fb: &Framebuffer<'_, C, D>, state: &RasterState) -> bool {
    !state.color_mask.is_all() || (state.stencil.is_some() && fb.stencil().is_some())
}

/// The per-fragment operations of one primitive, resolved from the state
/// and the primitive's facing.
#[derive(Clone, Copy, Debug)]
struct FragmentOps {
    stencil: Option<StencilFace>,
    depth: DepthState,
    blend: BlendMode,
    mask: ColorMask,
}

impl FragmentOps {
    fn new(state: &RasterState, front_facing: bool) -> Self {
        Self {
            stencil: state.stencil.map(|s| *s.face(front_facing)),
            depth: state.depth,
            blend: state.blend,
            mask: state.color_mask,
        }
    }

    /// Tests and writes one fragment of depth `z` at the pixel `c`, with
    /// its stored depth `d` and stencil `s` where those buffers exist;
    /// `shade` runs only for a fragment that passed both tests. Whether the
    /// fragment was written (passed and not discarded).
    #[inline(always)]
    fn apply<C, D, S>(
        &self,
        c: &mut C,
        d: Option<&mut D>,
        s: Option<&mut u8>,
        z: Depth,
        shade: impl FnOnce() -> Option<S>,
    ) -> bool
    where
        C: Copy + Merge<S>,
        D: DepthFormat,
    {
        let mut stencil = self.stencil.zip(s);
        if let Some((f, v)) = stencil.as_mut() {
            if !f.passes(**v) {
                **v = f.update(**v, f.fail);
                return false;
            }
        }
        let zs = D::from_depth(z);
        if let Some(stored) = d.as_deref() {
            if !self.depth.func.passes(zs, *stored) {
                if let Some((f, v)) = stencil.as_mut() {
                    **v = f.update(**v, f.depth_fail);
                }
                return false;
            }
        }
        let Some(col) = shade() else { return false };
        if let Some((f, v)) = stencil.as_mut() {
            **v = f.update(**v, f.pass);
        }
        let old = *c;
        C::merge(c, col, self.blend);
        if !self.mask.is_all() {
            *c = C::write_masked(old, *c, self.mask);
        }
        if self.depth.write {
            if let Some(stored) = d {
                *stored = zs;
            }
        }
        true
    }
}

/// Rasterizes `t` with the full fragment operations; returns the number of
/// fragments written. Same contract as `triangle::fill_with`. Never
/// inlined, so the ordinary loop's function stays as it was.
#[inline(never)]
pub(crate) fn fill_with<const N: usize, V, C, D, FS>(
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

/// [`fill_with`] for depth accumulator `Z` (the one `triangle` uses for `D`).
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
    let depth_plane = DepthPlane::new(t);
    let bary = t.plane_barycentrics();
    let derivatives = WithBarycentrics { bary, varyings };
    let clip = super::clip_rect(fb, state);
    let ox = fb.color.rect().x0();
    let front_facing = t.front_facing();
    let ops = FragmentOps::new(state, front_facing);
    let dz = Z::dx(&depth_plane);
    let (color, mut depth, mut stencil) = fb.attachments();
    let mut written = 0u32;
    for span in Spans::within(t, &clip) {
        let (a, b) = ((span.x0 - ox) as usize, (span.x1 - ox) as usize);
        let Some(crow) = color.row_span_mut(span.y, a, b) else { continue };
        // All attachments cover the colour buffer's rectangle (checked when
        // attached), so these rows exist whenever the colour row does.
        let mut drow = depth.as_mut().and_then(|d| d.row_span_mut(span.y, a, b));
        let mut srow = stencil.as_mut().and_then(|s| s.row_span_mut(span.y, a, b));
        let l = bary.offset(span.x0, span.y);
        let (mut z, mut acc) = (Z::start(&depth_plane, l), varyings.start_span(l, (span.x1 - span.x0) as u32));
        for (k, c) in crow.iter_mut().enumerate() {
            let zw = z.depth();
            let d = drow.as_mut().and_then(|r| r.get_mut(k));
            let s = srow.as_mut().and_then(|r| r.get_mut(k));
            let x = span.x0 + k as i32;
            let shade = || {
                shader.shade(&Fragment::with_source(x, span.y, zw, front_facing, varyings.value(&acc), &derivatives))
            };
            if ops.apply(c, d, s, zw, shade) {
                written += 1;
            }
            z.step(dz);
            varyings.step(&mut acc);
        }
    }
    written
}

/// Tests, shades and writes one front-facing fragment of a line or point:
/// stencil (when tested and attached), depth (when attached), the fragment
/// shader, merging and the write masks; whether it was written.
pub(crate) fn put<const N: usize, C, D, FS>(
    fb: &mut Framebuffer<'_, C, D>,
    x: i32,
    y: i32,
    depth: Depth,
    varyings: [Fx; N],
    shader: &FS,
    state: &RasterState,
) -> bool
where
    C: Copy + Merge<FS::Color>,
    D: DepthFormat,
    FS: FragmentShader<N>,
{
    let ops = FragmentOps::new(state, true);
    let (color, zbuf, sbuf) = fb.attachments();
    let Some(c) = color.get_mut(x, y) else { return false };
    let d = zbuf.and_then(|z| z.get_mut(x, y));
    let s = sbuf.and_then(|s| s.get_mut(x, y));
    ops.apply(c, d, s, depth, || shader.shade(&Fragment::new(x, y, depth, true, varyings)))
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::target::{ColorBuffer, DepthBuffer, DepthFunc, StencilBuffer, StencilFunc, StencilOp, StencilTest};

    /// One pixel with colour 10, depth 100 and the given stencil value;
    /// a fragment of colour 20 at depth `z` through `face` (both sides).
    fn one(stencil: u8, z: u16, face: StencilFace, depth: DepthState) -> (u8, u16, u8, bool) {
        let (mut c, mut d, mut s) = ([10u8], [100u16], [stencil]);
        let mut fb = Framebuffer::new(ColorBuffer::new(&mut c, 1, 1).unwrap(), DepthBuffer::new(&mut d, 1, 1).unwrap())
            .unwrap()
            .with_stencil(StencilBuffer::new(&mut s, 1, 1).unwrap())
            .unwrap();
        let state = RasterState::new().with_depth(depth).with_stencil(Some(StencilTest::both(face)));
        let zw = u16::to_depth(z);
        let written = put(&mut fb, 0, 0, zw, [], &crate::shaders::SolidColor(20u8), &state);
        (c[0], d[0], s[0], written)
    }

    #[test]
    fn each_way_applies_its_op() {
        let ops = |f| StencilFace::new(f, 5).with_ops(StencilOp::IncrementWrap, StencilOp::Invert, StencilOp::Replace);
        let less = DepthState::LESS_WRITE;
        // Stencil fails (5 == 4 is false): fail op, nothing else.
        assert_eq!(one(4, 50, ops(StencilFunc::Equal), less), (10, 100, 5, false));
        assert_eq!(one(255, 50, ops(StencilFunc::Equal), less), (10, 100, 0, false)); // wraps
                                                                                      // Stencil passes, depth fails: depth-fail op.
        assert_eq!(one(5, 150, ops(StencilFunc::Equal), less), (10, 100, !5, false));
        // Both pass: pass op, colour and depth written.
        assert_eq!(one(5, 50, ops(StencilFunc::Equal), less), (20, 50, 5, true));
        assert_eq!(one(0, 50, ops(StencilFunc::Always), less), (20, 50, 5, true));
        // Without depth writes the depth stays; NotEqual 5 != 0 passes.
        let ro = DepthState::new(DepthFunc::Less, false);
        assert_eq!(one(0, 50, ops(StencilFunc::NotEqual), ro), (20, 100, 5, true));
    }

    #[test]
    fn discarded_fragments_and_masks_leave_the_stencil() {
        struct Discard;
        impl FragmentShader<0> for Discard {
            type Color = u8;
            fn shade(&self, _: &Fragment<'_, 0>) -> Option<u8> {
                None
            }
        }
        let (mut c, mut s) = ([10u8; 2], [3u8; 2]);
        let mut fb = Framebuffer::color_only(ColorBuffer::new(&mut c, 2, 1).unwrap())
            .with_stencil(StencilBuffer::new(&mut s, 2, 1).unwrap())
            .unwrap();
        let face =
            StencilFace::new(StencilFunc::Always, 9).with_ops(StencilOp::Keep, StencilOp::Keep, StencilOp::Replace);
        let state = RasterState::new().with_stencil(Some(StencilTest::both(face))).with_color_mask(ColorMask::NONE);
        assert!(active(&fb, &state));
        assert!(!put(&mut fb, 0, 0, Depth::NEAR, [], &Discard, &state));
        // No colour channel writable: the stencil is marked, colour kept.
        assert!(put(&mut fb, 1, 0, Depth::NEAR, [], &crate::shaders::SolidColor(20u8), &state));
        assert!(!put(&mut fb, 2, 0, Depth::NEAR, [], &crate::shaders::SolidColor(20u8), &state));
        assert_eq!((c, s), ([10, 10], [3, 9]));
    }

    #[test]
    fn only_draws_that_need_it_come_here() {
        let mut c = [0u8; 1];
        let fb = Framebuffer::color_only(ColorBuffer::new(&mut c, 1, 1).unwrap());
        let stencil = RasterState::new().with_stencil(Some(StencilTest::default()));
        assert!(!active(&fb, &RasterState::new()));
        assert!(!active(&fb, &stencil)); // no stencil buffer: the test always passes
        assert!(active(&fb, &RasterState::new().with_color_mask(ColorMask::new(true, true, true, false))));
    }
}
