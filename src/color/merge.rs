//! Fragment merging (lecture 4): how a shaded fragment's colour combines with
//! the colour already in the buffer.

use super::{FromColor, Gray8, Rgb565, Rgb888, Rgba8888};

/// How a fragment's colour is combined with the stored one.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Hash)]
#[non_exhaustive]
pub enum BlendMode {
    /// The fragment replaces the stored colour (no blending).
    #[default]
    Replace,
}

/// A colour buffer element that fragments of colour `S` can be merged into.
///
/// Implemented for fixel's colour types ([`Rgb565`], [`Rgb888`],
/// [`Rgba8888`], [`Gray8`]) from each of them, and for plain integers
/// (`u8`, `u16`, `u32`: ids, counters) from themselves. A custom pixel type
/// implements this one method.
pub trait Merge<S>: Copy {
    /// Writes `src` into `dst` as `mode` says.
    fn merge(dst: &mut Self, src: S, mode: BlendMode);
}

macro_rules! merge_colors {
    ($($dst:ty),*) => {$(
        impl<S: Copy> Merge<S> for $dst where $dst: FromColor<S> {
            #[inline(always)]
            fn merge(dst: &mut Self, src: S, mode: BlendMode) {
                match mode {
                    BlendMode::Replace => *dst = <$dst>::from_color(src),
                }
            }
        }
    )*};
}

merge_colors!(Rgb565, Rgb888, Rgba8888, Gray8);

macro_rules! merge_ints {
    ($($t:ty),*) => {$(
        impl Merge<$t> for $t {
            #[inline(always)]
            fn merge(dst: &mut Self, src: $t, _: BlendMode) {
                *dst = src;
            }
        }
    )*};
}

merge_ints!(u8, u16, u32);
