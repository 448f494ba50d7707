//! The fragment stage (lecture 4, "fragment shading"): a user fragment shader
//! turns each covered sample's interpolated data into a colour, or discards
//! it.

use crate::math::Fx;
use crate::raster::interpolate::Derivatives;
use crate::target::Depth;

/// What the rasterizer hands a fragment shader for one covered pixel.
#[derive(Clone, Copy)]
pub struct Fragment<'a, const N: usize> {
    /// Pixel column in frame coordinates.
    pub x: i32,
    /// Pixel row in frame coordinates (0 at the top).
    pub y: i32,
    /// Window depth at the pixel centre. With a depth buffer attached it is
    /// normally tested before the shader runs (early depth test); see
    /// [`FragmentShader::shade`] for the one exception.
    pub depth: Depth,
    /// Whether the primitive faces the viewer (see
    /// [`FrontFace`](crate::setup::FrontFace)). Lines and points are front
    /// facing.
    pub front_facing: bool,
    /// The varyings interpolated at the pixel centre as the pipeline's
    /// [`Interpolation`](crate::raster::Interpolation) mode says.
    pub varyings: [Fx; N],
    source: Option<&'a dyn Derivatives<N>>,
}

impl<const N: usize> core::fmt::Debug for Fragment<'_, N> {
    fn fmt(&self, f: &mut core::fmt::Formatter<'_>) -> core::fmt::Result {
        f.debug_struct("Fragment")
            .field("x", &self.x)
            .field("y", &self.y)
            .field("depth", &self.depth)
            .field("front_facing", &self.front_facing)
            .field("varyings", &self.varyings)
            .field("has_derivatives", &self.source.is_some())
            .finish()
    }
}

impl<const N: usize> Fragment<'static, N> {
    /// A fragment with no triangle behind it (no derivatives), e.g. for lines
    /// or for testing a shader.
    #[must_use]
    pub const fn new(x: i32, y: i32, depth: Depth, front_facing: bool, varyings: [Fx; N]) -> Self {
        Self { x, y, depth, front_facing, varyings, source: None }
    }
}

impl<'a, const N: usize> Fragment<'a, N> {
    pub(crate) fn with_source(
        x: i32,
        y: i32,
        depth: Depth,
        front_facing: bool,
        varyings: [Fx; N],
        source: &'a dyn Derivatives<N>,
    ) -> Self {
        Self { x, y, depth, front_facing, varyings, source: Some(source) }
    }

    /// The screen-space derivatives `(dv/dx, dv/dy)` of varying `i` at this
    /// pixel, per pixel, for the interpolation mode in use (for
    /// perspective-correct varyings they vary across the triangle: the
    /// quotient rule with the pixel's reciprocal of `1/w`, within a step or
    /// two of the exact value). `None` for fragments of lines and points, or
    /// when `i >= N`.
    ///
    /// Computed on demand, so shaders that do not ask pay nothing; used for
    /// texture level-of-detail.
    #[must_use]
    pub fn derivatives(&self, i: usize) -> Option<(Fx, Fx)> {
        self.derivatives_of([i]).map(|[d]| d)
    }

    /// [`derivatives`](Self::derivatives) of several varyings at once (e.g.
    /// `[u, v]` for a texture's level of detail): the perspective divide and
    /// the barycentric derivatives are computed once for all of them. `None`
    /// for fragments of lines and points, or when an index is `>= N`.
    #[must_use]
    pub fn derivatives_of<const K: usize>(&self, varyings: [usize; K]) -> Option<[(Fx, Fx); K]> {
        if varyings.iter().any(|&i| i >= N) {
            return None;
        }
        let mut out = [(Fx::ZERO, Fx::ZERO); K];
        self.source?.at_all(self.x, self.y, &varyings, &mut out);
        Some(out)
    }

    /// The derivatives `(dv/dx, dv/dy)` of varying `i` interpolated
    /// linearly in screen space across the whole triangle: the same for
    /// every fragment of a triangle (the cheap, per-triangle approximation
    /// of [`derivatives`](Self::derivatives), used for per-triangle texture
    /// level-of-detail; equal to it in
    /// [`Interpolation::Linear`](crate::raster::Interpolation::Linear)
    /// mode, zero in the flat one). Four products, no division. `None` for
    /// fragments of lines and points, or when `i >= N`.
    #[must_use]
    pub fn affine_derivatives(&self, i: usize) -> Option<(Fx, Fx)> {
        if i >= N {
            return None;
        }
        Some(self.source?.affine(i))
    }
}

/// A fragment shader: colours a [`Fragment`], or discards it with `None`.
///
/// A discarded fragment writes neither colour nor depth.
pub trait FragmentShader<const N: usize> {
    /// The colour this shader outputs; the colour buffer merges it in with
    /// [`Merge`](crate::color::Merge).
    type Color: Copy;

    /// Shades one fragment.
    ///
    /// Fragments normally reach the shader only after passing the depth
    /// test. On 64-bit targets, triangles of shaders without varyings
    /// (`N = 0`) drawn with a depth buffer and without stencil or colour
    /// mask are shaded at every covered pixel, and the depth test then
    /// chooses which results are written (a branch-free span loop, for
    /// overlapping small shapes whose test a processor cannot predict):
    /// the pixels written are the same, but the shader also sees fragments
    /// that fail the test, so it should have no side effects and be cheap.
    fn shade(&self, fragment: &Fragment<'_, N>) -> Option<Self::Color>;

    /// Maps one vertex's varyings before they are interpolated (after
    /// clipping and projection, once per vertex); fragments then see the
    /// interpolation of the mapped values. Interpolation commutes with an
    /// affine map of each varying, so a shader can move per-pixel
    /// arithmetic here (e.g. [`VertexColor`](crate::shaders::VertexColor)
    /// scales unit colours to its format's channel units once per vertex).
    /// The default leaves them unchanged.
    #[inline(always)]
    fn prepare(&self, varyings: [Fx; N]) -> [Fx; N] {
        varyings
    }

    /// How many leading varyings [`clamp_free_bounds`](Self::clamp_free_bounds)
    /// may bound (the rasterizer checks only those; entries past them are
    /// ignored); 0, the default: the shader has no clamp-free form.
    const CLAMP_FREE_VARYINGS: usize = 0;

    /// Inclusive bounds `(lo, hi)` on each varying's raw 16.16 value (`None`:
    /// any value) inside which [`shade_in_bounds`](Self::shade_in_bounds)
    /// gives exactly [`shade`](Self::shade)'s result: for a shader that
    /// clamps what it reads, the range where the clamps cannot act. The
    /// rasterizer checks them for screen-linear varyings: once per triangle
    /// where the vertex values, with a proven margin for rounding, lie
    /// within them, else per span, whose values change monotonically, so
    /// its two ends bound every pixel of it. `None` (the default): no such
    /// form.
    #[inline(always)]
    fn clamp_free_bounds(&self) -> Option<[Option<(i32, i32)>; N]> {
        None
    }

    /// [`shade`](Self::shade) for a fragment whose varyings all lie within
    /// [`clamp_free_bounds`](Self::clamp_free_bounds); it must return what
    /// `shade` returns there. The default is `shade`.
    #[inline(always)]
    fn shade_in_bounds(&self, fragment: &Fragment<'_, N>) -> Option<Self::Color> {
        self.shade(fragment)
    }

    /// `Some([b0, b1, b2])` for a shader whose colour, for every fragment
    /// whose varyings 0, 1, 2 have floors `f_i` in `[0, 2^b_i)` (`b_i <=
    /// 16`), depends only on those floors: [`shade_floors`](Self::shade_floors)
    /// gives it (a Gouraud shader of a format with integer channels). The
    /// rasterizer then steps, for spans whose floors stay in range, each of
    /// those varyings with its floor in the top bits of one register, with
    /// nothing to shift or clamp per pixel. `None`, the default: no such form.
    const FLOOR_BITS: Option<[u32; 3]> = None;

    /// The colour of a fragment whose varyings 0, 1, 2 have floors
    /// `floors`, each below `2^b_i` ([`FLOOR_BITS`](Self::FLOOR_BITS)):
    /// what [`shade`](Self::shade) returns for it.
    /// Called only when [`FLOOR_BITS`](Self::FLOOR_BITS) is `Some`; the
    /// default, for shaders without that form, discards.
    #[inline(always)]
    fn shade_floors(&self, floors: [u32; 3]) -> Option<Self::Color> {
        let _ = floors;
        None
    }

    /// Runs `run` with this shader, or with one that returns the same colour
    /// for every fragment but has this shader's current configuration (its
    /// run-time choices: which varyings it reads, which mode it is in) fixed
    /// in its type, so that the span loop `run` compiles for it holds no
    /// per-pixel choices. An override must keep that promise for all that
    /// the loop calls on the shader it passes: [`shade`](Self::shade), and
    /// its clamp-free form if it declares one. The
    /// rasterizer calls it once per triangle, for the span loops of the
    /// usual opaque states (`LESS` or `LEQUAL` with depth writes, no
    /// blending). The default runs `self`.
    #[inline(always)]
    fn specialized<R: ShaderRun<N, Self::Color>>(&self, run: R) -> R::Output
    where
        Self: Sized,
    {
        run.run(self)
    }
}

/// A computation over a fragment shader whose colour is `C`, generic in the
/// shader's type: what [`FragmentShader::specialized`] runs (for the
/// rasterizer, one triangle's span loop).
pub trait ShaderRun<const N: usize, C> {
    /// What the computation returns.
    type Output;

    /// Whether the computation is a common one: where each specialised
    /// copy of a loop costs flash that counts, a shader may keep its
    /// specialised copies for common computations only. `true` unless the
    /// computation says otherwise; the rasterizer's span loops say it for
    /// perspective-correct varyings (what textures use) alone.
    const COMMON: bool = true;

    /// Runs the computation with `shader`.
    fn run<S: FragmentShader<N, Color = C>>(self, shader: &S) -> Self::Output;
}

/// A borrowed shader shades (and prepares) as the shader itself, so a
/// pipeline can use a shader it does not own.
impl<FS: FragmentShader<N>, const N: usize> FragmentShader<N> for &FS {
    type Color = FS::Color;

    #[inline(always)]
    fn shade(&self, fragment: &Fragment<'_, N>) -> Option<Self::Color> {
        (**self).shade(fragment)
    }

    #[inline(always)]
    fn prepare(&self, varyings: [Fx; N]) -> [Fx; N] {
        (**self).prepare(varyings)
    }

    const CLAMP_FREE_VARYINGS: usize = FS::CLAMP_FREE_VARYINGS;

    #[inline(always)]
    fn clamp_free_bounds(&self) -> Option<[Option<(i32, i32)>; N]> {
        (**self).clamp_free_bounds()
    }

    #[inline(always)]
    fn shade_in_bounds(&self, fragment: &Fragment<'_, N>) -> Option<Self::Color> {
        (**self).shade_in_bounds(fragment)
    }

    const FLOOR_BITS: Option<[u32; 3]> = FS::FLOOR_BITS;

    #[inline(always)]
    fn shade_floors(&self, floors: [u32; 3]) -> Option<Self::Color> {
        (**self).shade_floors(floors)
    }

    #[inline(always)]
    fn specialized<R: ShaderRun<N, Self::Color>>(&self, run: R) -> R::Output {
        (**self).specialized(run)
    }
}
