//! [`AntiAliasing`]: the one setting that chooses how a frame is
//! anti-aliased.

use super::{Kernel, MultisamplePattern, ResolveFilter, Supersample, SupersampleGrid};
use crate::setup::SampleExtent;

/// How a frame is anti-aliased. It is a property of the render target
/// ([`AaFramebuffer`](super::AaFramebuffer),
/// [`AaBandRenderer`](super::AaBandRenderer)): the same pipelines and draw
/// calls render with any mode.
///
/// | mode | samples per pixel | fragment shader runs | resolve |
/// |---|---|---|---|
/// | [`None`](Self::None) | 1, at the centre | once per covered pixel | copy |
/// | [`Supersample`](Self::Supersample) | `k^2` on a grid | once per covered sample | [`ResolveFilter`] |
/// | [`Multisample`](Self::Multisample) | 4 or 8 | once per pixel per triangle | average |
/// | [`PostFilter`](Self::PostFilter) | 1, at the centre | once per covered pixel | [`Kernel`] convolution |
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Hash)]
pub enum AntiAliasing {
    /// No anti-aliasing: coverage at pixel centres.
    #[default]
    None,
    /// Supersampling: every sample of a `k x k` grid rasterized and shaded
    /// as a pixel of the `k`-times image, then filtered down.
    ///
    /// Coverage is exactly that of the `k`-times image of the same snapped
    /// vertices; attributes equal it within interpolation rounding. One
    /// difference: [`Fragment::derivatives`](crate::fragment::Fragment::derivatives)
    /// stay per output pixel, so texture level-of-detail is chosen for the
    /// output pixel (textures come out slightly softer than from a genuine
    /// `k`-times render, never more aliased).
    Supersample(Supersample),
    /// Multisampling: coverage and depth at every sample of the pattern, the
    /// colour shaded once per pixel and triangle; resolved by averaging.
    Multisample(MultisamplePattern),
    /// The lecture's "much faster" alternative: render without
    /// anti-aliasing, then blur the finished image with a convolution.
    PostFilter(Kernel),
}

impl AntiAliasing {
    /// 2 x 2 supersampling, box resolve.
    pub const SSAA_2X2: Self = Self::Supersample(Supersample::new(SupersampleGrid::X2, ResolveFilter::Box));
    /// 4 x 4 supersampling, box resolve.
    pub const SSAA_4X4: Self = Self::Supersample(Supersample::new(SupersampleGrid::X4, ResolveFilter::Box));
    /// 4-sample multisampling (the standard rotated grid).
    pub const MSAA_4X: Self = Self::Multisample(MultisamplePattern::Standard4);
    /// 8-sample multisampling (the standard pattern).
    pub const MSAA_8X: Self = Self::Multisample(MultisamplePattern::Standard8);
    /// The lecture's weighted 3 x 3 average over the finished image.
    pub const POST_FILTER: Self = Self::PostFilter(Kernel::WEIGHTED_3X3);

    /// Samples stored per pixel.
    #[must_use]
    pub const fn samples(&self) -> usize {
        match self {
            Self::None | Self::PostFilter(_) => 1,
            Self::Supersample(s) => (s.grid.factor() * s.grid.factor()) as usize,
            Self::Multisample(p) => p.count(),
        }
    }

    /// Where sample `s` lies, in sub-pixels from the pixel centre (see
    /// [`SupersampleGrid::offset`] and [`MultisamplePattern`]).
    #[must_use]
    pub const fn sample_offset(&self, s: usize) -> (i32, i32) {
        match self {
            Self::None | Self::PostFilter(_) => (0, 0),
            Self::Supersample(ss) => ss.grid.offset(s),
            Self::Multisample(p) => p.offset(s),
        }
    }

    /// Where in a pixel coverage is sampled: triangles must be set up for
    /// it.
    #[must_use]
    pub const fn extent(&self) -> SampleExtent {
        match self {
            Self::None | Self::PostFilter(_) => SampleExtent::Centre,
            Self::Supersample(_) | Self::Multisample(_) => SampleExtent::Pixel,
        }
    }

    /// Rows (and columns) of neighbouring pixels the resolve of a pixel
    /// reads, on each side: a band of output rows needs this many more
    /// sample rows above and below it.
    #[must_use]
    pub const fn margin(&self) -> u32 {
        match self {
            Self::None | Self::Multisample(_) => 0,
            Self::Supersample(s) => s.filter.margin(),
            Self::PostFilter(k) => k.radius(),
        }
    }

    /// Bytes of sample memory (colour and depth) for `rows` output rows of
    /// a `width`-pixel frame with `color_bytes` per colour and
    /// `depth_bytes` per depth value, rendered in bands:
    /// `samples x width x (rows + 2 margin) x (color_bytes + depth_bytes)`.
    /// For a whole frame, `rows` is its height and the margin rows are not
    /// needed (subtract them); the output image (`width x rows x
    /// color_bytes`) comes on top in every mode.
    #[must_use]
    pub const fn sample_bytes(&self, width: u32, rows: u32, color_bytes: usize, depth_bytes: usize) -> usize {
        let rows = rows.saturating_add(2 * self.margin()) as usize;
        self.samples()
            .saturating_mul(width as usize)
            .saturating_mul(rows)
            .saturating_mul(color_bytes.saturating_add(depth_bytes))
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn samples_offsets_and_margins() {
        let weighted = AntiAliasing::Supersample(Supersample::new(SupersampleGrid::X4, ResolveFilter::Weighted));
        assert_eq!(
            [AntiAliasing::None, AntiAliasing::SSAA_2X2, AntiAliasing::SSAA_4X4, AntiAliasing::MSAA_4X]
                .map(|m| m.samples()),
            [1, 4, 16, 4]
        );
        assert_eq!((AntiAliasing::MSAA_8X.samples(), AntiAliasing::POST_FILTER.samples()), (8, 1));
        assert_eq!((weighted.margin(), AntiAliasing::SSAA_4X4.margin(), AntiAliasing::POST_FILTER.margin()), (1, 0, 1));
        assert_eq!(AntiAliasing::PostFilter(Kernel::BINOMIAL_5X5).margin(), 2);
        assert_eq!(AntiAliasing::MSAA_4X.sample_offset(3), (32, 96));
        assert_eq!(AntiAliasing::SSAA_2X2.sample_offset(1), (64, -64));
        assert_eq!(AntiAliasing::None.extent(), SampleExtent::Centre);
        assert_eq!(AntiAliasing::MSAA_8X.extent(), SampleExtent::Pixel);
    }
}
