//! Lens flare (lecture 15, "Lens Flare Rendering"): "all lens flares lie
//! on the line between light source and image center", "rendered with
//! differently sized textured quads and alpha blending", and only when
//! the light is inside the image.
//!
//! [`LensFlare::draw`] projects the light, checks it is on screen and
//! measures how much of it the scene hides — the fraction of a small
//! square of depth-buffer pixels around it that are farther than the
//! light ([`light_visibility`]) — then draws each [`FlareElement`] as a
//! screen-aligned billboard ([`billboard::quad_vertices`]) at `light +
//! t (centre - light)` in NDC, on top of everything (no depth test), with
//! its alpha scaled by the visibility, so the flare fades out as an
//! object passes in front of the light instead of popping.
//!
//! Memory: none besides the sprite textures (e.g. 32 x 32 [`Rgba8888`]
//! baked [`sprites`](super::sprites), 4 KiB each).

use super::billboard::{self, QUAD_VARYINGS};
use crate::color::{unit_from_u8, Merge, Rgba8888};
use crate::fragment::FragmentShader;
use crate::math::fixed_point::mul;
use crate::math::wide::widen;
use crate::math::{DVec4, Fx, Fx64, Mat4, Vec3};
use crate::pipeline::DrawStats;
use crate::raster::RasterState;
use crate::target::{Depth, DepthBuffer, DepthFormat, DepthState, Framebuffer, PixelRect};
use crate::Error;

/// One flare element: a sprite placed on the light–centre line.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub struct FlareElement {
    /// Position on the line: 0 at the light, 1 at the image centre, 2 the
    /// light mirrored through the centre (any value works).
    pub t: Fx,
    /// Half the sprite's side as a fraction of the image height.
    pub size: Fx,
    /// Tint and opacity (modulates the sprite).
    pub color: Rgba8888,
    /// Which of the shaders given to [`LensFlare::draw`] draws it.
    pub sprite: usize,
}

/// Where a point light lands on screen.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub struct LightOnScreen {
    /// NDC `x, y` of the light.
    pub ndc: (Fx, Fx),
    /// The pixel it falls in (frame coordinates).
    pub pixel: (i32, i32),
    /// Its window depth.
    pub depth: Depth,
}

/// Projects world point `light` with `view_projection` into `viewport`:
/// `None` when it is behind the camera or outside the view volume (not on
/// screen: no flare).
#[must_use]
pub fn project_light(view_projection: &Mat4, light: Vec3, viewport: PixelRect) -> Option<LightOnScreen> {
    let c = view_projection.transform_point(light);
    if c.w <= Fx64::ZERO {
        return None;
    }
    let inside = |v: Fx64| v.to_bits().unsigned_abs() <= c.w.to_bits() as u64;
    if !(inside(c.x) && inside(c.y) && inside(c.z)) {
        return None;
    }
    let ndc = |v: Fx64| {
        let q = ((v.to_bits() as i128) << 16) / c.w.to_bits() as i128;
        Fx::from_bits(q.clamp(-(1 << 16), 1 << 16) as i32)
    };
    let (x, y, z) = (ndc(c.x), ndc(c.y), ndc(c.z));
    let px = |n: Fx, size: u32| ((n.to_bits() as i64 + (1 << 16)) * size as i64) >> 17;
    let pixel = (
        (viewport.x0() as i64 + px(x, viewport.width())).min(viewport.x1() as i64 - 1) as i32,
        (viewport.y0() as i64 + px(-y, viewport.height())).min(viewport.y1() as i64 - 1) as i32,
    );
    let depth = Depth::from_unorm(Fx::from_bits((z.to_bits() + (1 << 16)) >> 1));
    Some(LightOnScreen { ndc: (x, y), pixel, depth })
}

/// The fraction of the `(2 radius + 1)^2` depth-buffer pixels around the
/// light's pixel (inside the buffer) whose stored depth is not nearer than
/// the light: 1 for an unoccluded light, 0 for a hidden one.
#[must_use]
pub fn light_visibility<D: DepthFormat>(depth: &DepthBuffer<'_, D>, light: &LightOnScreen, radius: u8) -> Fx {
    let r = radius as i32;
    let (mut seen, mut total) = (0i64, 0i64);
    let at = D::from_depth(light.depth);
    for y in light.pixel.1 - r..=light.pixel.1 + r {
        for x in light.pixel.0 - r..=light.pixel.0 + r {
            if let Some(stored) = depth.get(x, y) {
                total += 1;
                seen += (stored >= at) as i64;
            }
        }
    }
    if total == 0 {
        return Fx::ZERO;
    }
    Fx::from_bits(((seen << 16) / total) as i32)
}

/// A lens flare: its elements and how they are blended.
#[derive(Clone, Copy, Debug)]
pub struct LensFlare<'a> {
    /// The elements, drawn in order.
    pub elements: &'a [FlareElement],
    /// Blend mode and scissor (the depth test is always off: a flare
    /// happens inside the lens, "always on top").
    pub state: RasterState,
    /// Radius of the occlusion test square, in pixels.
    pub occlusion_radius: u8,
}

impl<'a> LensFlare<'a> {
    /// The elements with additive blending and a 5 x 5 occlusion test.
    #[must_use]
    pub fn new(elements: &'a [FlareElement]) -> Self {
        Self { elements, state: RasterState::new().with_blend(crate::color::BlendMode::Additive), occlusion_radius: 2 }
    }

    /// Draws the flare of world-space `light` seen through
    /// `view_projection`, testing occlusion against `fb`'s depth buffer
    /// (without one the light counts as visible); `sprites[e.sprite]`
    /// shades element `e` (elements naming a missing sprite are skipped).
    /// Returns the visibility used and the draw counters (no fragments when
    /// the light is off screen or hidden).
    pub fn draw<C, D, FS>(
        &self,
        fb: &mut Framebuffer<'_, C, D>,
        view_projection: &Mat4,
        light: Vec3,
        sprites: &[FS],
    ) -> Result<(Fx, DrawStats), Error>
    where
        C: Copy + Merge<FS::Color>,
        D: DepthFormat,
        FS: FragmentShader<QUAD_VARYINGS>,
    {
        let rect = fb.color.rect();
        let Some(on) = project_light(view_projection, light, rect) else {
            return Ok((Fx::ZERO, DrawStats::default()));
        };
        let visibility = fb.depth().map_or(Fx::ONE, |d| light_visibility(d, &on, self.occlusion_radius));
        let mut stats = DrawStats::default();
        if visibility == Fx::ZERO {
            return Ok((visibility, stats));
        }
        let state = self.state.with_depth(DepthState::DISABLED);
        // NDC units per image height: 2; x is narrowed by the aspect ratio.
        let aspect = Fx::from_bits(((rect.height() as i64) << 16).checked_div(rect.width() as i64).unwrap_or(0) as i32);
        for e in self.elements {
            let Some(shader) = sprites.get(e.sprite) else { continue };
            let along = Fx::ONE.saturating_sub(e.t);
            let (cx, cy) = (mul(on.ndc.0, along), mul(on.ndc.1, along));
            let hy = e.size.saturating_mul_int(2);
            let hx = mul(hy, aspect);
            let corner = |sx: Fx, sy: Fx| {
                DVec4::new(
                    widen(cx.saturating_add(mul(sx, hx))),
                    widen(cy.saturating_add(mul(sy, hy))),
                    Fx64::ZERO,
                    Fx64::ONE,
                )
            };
            let (n, p) = (Fx::NEG_ONE, Fx::ONE);
            let corners = [corner(n, n), corner(p, n), corner(n, p), corner(p, p)];
            let c = e.color;
            let rgba = [unit_from_u8(c.r), unit_from_u8(c.g), unit_from_u8(c.b), mul(unit_from_u8(c.a), visibility)];
            stats.accumulate(&billboard::draw_quad(fb, &state, shader, &billboard::quad_vertices(corners, rgba))?);
        }
        Ok((visibility, stats))
    }
}
