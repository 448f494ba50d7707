//! Fragment shaders that colour from a constant or from interpolated
//! vertex colours (Gouraud).

use crate::color::{prepare_channel, prepared_channel, FromUnitRgb, Rgba8888};
use crate::fragment::{Fragment, FragmentShader};
use crate::math::Fx;
use core::marker::PhantomData;

/// Colours every fragment with one colour (for any number of varyings).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct SolidColor<C>(pub C);

impl<C: Copy, const N: usize> FragmentShader<N> for SolidColor<C> {
    type Color = C;

    #[inline(always)]
    fn shade(&self, _: &Fragment<'_, N>) -> Option<C> {
        Some(self.0)
    }
}

/// Gouraud colour: varyings 0, 1, 2 are red, green and blue in [0, 1]
/// (clamped per vertex), output as `C` with each channel rounded to nearest
/// at `C`'s depth, once: the vertex colours are
/// [prepared](FromUnitRgb::prepare_rgb) in `C`'s channel units before
/// interpolation, so a pixel costs one floor per channel
/// ([`FromUnitRgb::from_prepared_rgb`]). A [`Fragment`] built by hand must
/// carry prepared values ([`FragmentShader::prepare`]).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct VertexColor<C>(PhantomData<C>);

impl<C> VertexColor<C> {
    /// The shader.
    #[must_use]
    pub const fn new() -> Self {
        Self(PhantomData)
    }
}

impl<C> Default for VertexColor<C> {
    fn default() -> Self {
        Self::new()
    }
}

impl<C: FromUnitRgb, const N: usize> FragmentShader<N> for VertexColor<C> {
    type Color = C;

    #[inline(always)]
    fn shade(&self, f: &Fragment<'_, N>) -> Option<C> {
        let ch = |i: usize| f.varyings.get(i).copied().unwrap_or(Fx::ZERO);
        Some(C::from_prepared_rgb([ch(0), ch(1), ch(2)]))
    }

    #[inline(always)]
    fn prepare(&self, mut v: [Fx; N]) -> [Fx; N] {
        let ch = |i: usize| v.get(i).copied().unwrap_or(Fx::ZERO);
        let p = C::prepare_rgb([ch(0), ch(1), ch(2)]);
        for (o, p) in v.iter_mut().zip(p) {
            *o = p;
        }
        v
    }

    /// Red, green and blue, for formats with integer channels.
    const CLAMP_FREE_VARYINGS: usize = if C::PREPARED_MAX.is_none() {
        0
    } else if N < 3 {
        N
    } else {
        3
    };

    /// For formats with integer channels: `floor(v_i)` in `[0, max_i]`,
    /// i.e. raw values `0..=(max_i + 1) 2^16 - 1`, where the channel clamp
    /// does nothing (varyings past the third are not read).
    #[inline(always)]
    fn clamp_free_bounds(&self) -> Option<[Option<(i32, i32)>; N]> {
        let max = C::PREPARED_MAX?;
        let mut bounds = [None; N];
        for (b, m) in bounds.iter_mut().zip(max) {
            *b = Some((0, ((m as i32 + 1) << 16) - 1));
        }
        Some(bounds)
    }

    #[inline(always)]
    fn shade_in_bounds(&self, f: &Fragment<'_, N>) -> Option<C> {
        let ch = |i: usize| f.varyings.get(i).copied().unwrap_or(Fx::ZERO);
        Some(C::from_prepared_rgb_in_range([ch(0), ch(1), ch(2)]))
    }

    /// For formats with integer channels and at least three varyings:
    /// `b_i = floor(log2(max_i + 1))`, so a floor below `2^b_i` is at most
    /// `max_i` and [`shade`](FragmentShader::shade) does not clamp it.
    const FLOOR_BITS: Option<[u32; 3]> = match C::PREPARED_MAX {
        Some([r, g, b]) if N >= 3 => Some([floor_log2_succ(r), floor_log2_succ(g), floor_log2_succ(b)]),
        _ => None,
    };

    #[inline(always)]
    fn shade_floors(&self, floors: [u32; 3]) -> Option<C> {
        Some(C::from_floors(floors))
    }
}

/// `floor(log2(v + 1))`: the bits of every value up to `v` that a full
/// field of bits can hold.
const fn floor_log2_succ(v: u16) -> u32 {
    (v as u32 + 1).ilog2()
}

/// Gouraud colour with alpha: varyings 0..4 are red, green, blue and alpha
/// in [0, 1] (clamped per vertex), output as [`Rgba8888`] rounded to
/// nearest once (prepared per vertex in 8-bit units, as for
/// [`VertexColor`]), so the colour buffer can blend it (see
/// [`BlendMode`](crate::color::BlendMode)). Missing varyings read as 0
/// (alpha as 1).
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub struct VertexRgba;

impl<const N: usize> FragmentShader<N> for VertexRgba {
    type Color = Rgba8888;

    #[inline(always)]
    fn shade(&self, f: &Fragment<'_, N>) -> Option<Rgba8888> {
        let ch = |i: usize, missing: u8| f.varyings.get(i).map_or(missing, |v| prepared_channel(*v, 255));
        Some(Rgba8888::new(ch(0, 0), ch(1, 0), ch(2, 0), ch(3, 255)))
    }

    #[inline(always)]
    fn prepare(&self, mut v: [Fx; N]) -> [Fx; N] {
        for c in v.iter_mut().take(4) {
            *c = prepare_channel(*c, 255);
        }
        v
    }
}
