//! Drawing particles (lecture 15: "points, line, triangle or sprite
//! texture"): as points, as streaks along their motion, or as view-facing
//! billboards; sorted back to front for "over" blending, or in any order
//! for additive blending (set in the [`RasterState`]).
//!
//! Everything goes through the ordinary pipeline — clipping, the depth
//! test (use [`DepthState::LESS_READ_ONLY`](crate::target::DepthState::LESS_READ_ONLY)
//! so particles are hidden by the opaque scene but do not hide each
//! other), the blend mode and the colour buffer's [`Merge`]. Memory: the
//! particles themselves (sorting is in place) and a few vertices on the
//! stack.

use super::Particle;
use crate::color::{unit_from_u8, Merge, Rgb888, RgbColor, Rgba8888};
use crate::effects::billboard::{draw_quad, quad_vertices, sprite_corners, QUAD_VARYINGS};
use crate::fragment::FragmentShader;
use crate::math::fixed_point::mul;
use crate::math::{Fx, Mat4, Vec2};
use crate::pipeline::{DrawStats, Pipeline};
use crate::primitive::LineTopology;
use crate::raster::RasterState;
use crate::shaders::VertexRgba;
use crate::target::{DepthFormat, Framebuffer};
use crate::vertex::{ClipVertex, PassThrough, VertexShader};
use crate::Error;

/// How particles change over their lives (shared by all of a system's
/// particles): the birth colour fades linearly to `end_rgb` (or stays),
/// the birth alpha to `end_alpha`, and the size scales linearly to
/// `end_scale` times the birth size.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub struct ParticleLook {
    /// Colour at death; `None` keeps the birth colour.
    pub end_rgb: Option<Rgb888>,
    /// Alpha at death (0: fade out).
    pub end_alpha: u8,
    /// Size at death as a multiple of the birth size.
    pub end_scale: Fx,
}

fn lerp(a: Fx, b: Fx, t: Fx) -> Fx {
    a.saturating_add(mul(t, b.saturating_sub(a)))
}

impl ParticleLook {
    /// Fades to transparent, colour and size unchanged.
    pub const FADE_OUT: Self = Self { end_rgb: None, end_alpha: 0, end_scale: Fx::ONE };

    /// The colour (0..1 channels) of `p` at its present age.
    #[must_use]
    pub fn color(&self, p: &Particle) -> [Fx; 4] {
        let t = p.life_fraction();
        let c = p.color;
        let e = self.end_rgb.map_or([c.r, c.g, c.b], |e| [e.r(), e.g(), e.b()]);
        let start = [c.r, c.g, c.b, c.a];
        let end = [e[0], e[1], e[2], self.end_alpha];
        core::array::from_fn(|k| lerp(unit_from_u8(start[k]), unit_from_u8(end[k]), t))
    }

    /// The half size of `p` at its present age.
    #[must_use]
    pub fn size(&self, p: &Particle) -> Fx {
        mul(p.size, lerp(Fx::ONE, self.end_scale, p.life_fraction()))
    }
}

/// Sorts particles back to front for the eye of `view` (farthest, most
/// negative eye `z`, first), in place: no scratch memory. Ties keep a
/// deterministic order (by position bits).
pub fn sort_back_to_front(particles: &mut [Particle], view: &Mat4) {
    particles.sort_unstable_by_key(|p| {
        let z = view.transform_point(p.position).z.to_bits();
        (z, p.position.x.to_bits(), p.position.y.to_bits(), p.position.z.to_bits())
    });
}

fn clip<const N: usize>(mvp: &Mat4, p: crate::math::Vec3, varyings: [Fx; N]) -> ClipVertex<N> {
    ClipVertex::new(mvp.transform_point(p), varyings)
}

/// Draws each particle as a square point of `size` pixels (the
/// pipeline's [`draw_points`](Pipeline::draw_points), one call for all of
/// them), coloured by `look`; `mvp` is projection times view.
pub fn draw_points<C, D>(
    fb: &mut Framebuffer<'_, C, D>,
    particles: &[Particle],
    mvp: &Mat4,
    look: &ParticleLook,
    size: u32,
    state: &RasterState,
) -> Result<DrawStats, Error>
where
    C: Copy + Merge<Rgba8888>,
    D: DepthFormat,
{
    Pipeline::new(PointVertex { mvp, look }, VertexRgba).with_state(*state).draw_points(fb, particles, size)
}

/// A particle as a vertex: its position through `mvp`, its present colour
/// as varyings.
struct PointVertex<'a> {
    mvp: &'a Mat4,
    look: &'a ParticleLook,
}

impl VertexShader<4> for PointVertex<'_> {
    type Input = Particle;

    #[inline]
    fn shade(&self, p: &Particle) -> ClipVertex<4> {
        clip(self.mvp, p.position, self.look.color(p))
    }
}

/// Draws each particle as a line from where it was `length` time units ago
/// (along its present velocity) to where it is, fading from transparent at
/// the tail to its colour at the head: rain, sparks, fast sprays.
pub fn draw_streaks<C, D>(
    fb: &mut Framebuffer<'_, C, D>,
    particles: &[Particle],
    mvp: &Mat4,
    look: &ParticleLook,
    length: Fx,
    state: &RasterState,
) -> Result<DrawStats, Error>
where
    C: Copy + Merge<Rgba8888>,
    D: DepthFormat,
{
    let pipeline = Pipeline::new(PassThrough, VertexRgba).with_state(*state);
    let mut stats = DrawStats::default();
    for p in particles {
        let head = look.color(p);
        let tail = [head[0], head[1], head[2], Fx::ZERO];
        let segment = [clip(mvp, p.position - p.velocity * length, tail), clip(mvp, p.position, head)];
        stats.accumulate(&pipeline.draw_lines(fb, &segment, LineTopology::Lines)?);
    }
    Ok(stats)
}

/// Draws each particle as a view-facing billboard of its present size
/// ([`sprite_corners`]) shaded by `shader` with the billboard varyings
/// ([`QUAD_VARYINGS`]: `u, v`, then the particle's colour), e.g. a
/// [`TextureShader`](crate::shaders::TextureShader) of a soft disc
/// modulated by the colour ([`LitColor::Rgba(2)`](crate::shaders::LitColor)).
pub fn draw_sprites<C, D, FS>(
    fb: &mut Framebuffer<'_, C, D>,
    particles: &[Particle],
    view: &Mat4,
    projection: &Mat4,
    look: &ParticleLook,
    shader: &FS,
    state: &RasterState,
) -> Result<DrawStats, Error>
where
    C: Copy + Merge<FS::Color>,
    D: DepthFormat,
    FS: FragmentShader<QUAD_VARYINGS>,
{
    let mut stats = DrawStats::default();
    for p in particles {
        let s = look.size(p);
        let corners = sprite_corners(projection, view.transform_point3(p.position), Vec2::new(s, s));
        stats.accumulate(&draw_quad(fb, state, shader, &quad_vertices(corners, look.color(p)))?);
    }
    Ok(stats)
}
