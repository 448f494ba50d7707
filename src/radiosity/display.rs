//! Displaying a solution (lecture 14, steps 4 and 5): radiosity averaged to
//! the patch corners and Gouraud-shaded by the rasterizer.

use super::Surface;
use crate::color::FromUnitRgb;
use crate::color::{Merge, RgbFx};
use crate::math::fixed_point::saturate_i32;
use crate::math::{Fx, Mat4, Vec3};
use crate::pipeline::{DrawStats, Pipeline};
use crate::primitive::Topology;
use crate::raster::RasterState;
use crate::setup::CullMode;
use crate::shaders::VertexColor;
use crate::target::{DepthFormat, Framebuffer};
use crate::vertex::{ClipVertex, VertexShader};
use crate::Error;

/// The radiosity at grid vertex `(a, b)` of a surface: the mean of the
/// (one to four) patches of the surface that share the vertex. `b_s` holds
/// the surface's patches in mesh order (`j nu + i`); missing entries count
/// as black.
#[must_use]
pub fn corner_radiosity(surface: &Surface, b_s: &[RgbFx], a: u16, b: u16) -> RgbFx {
    let (nu, nv) = (surface.nu as i64, surface.nv as i64);
    let mut sum = [0i64; 3];
    let mut n = 0i64;
    for (i, j) in
        [(a as i64 - 1, b as i64 - 1), (a as i64, b as i64 - 1), (a as i64 - 1, b as i64), (a as i64, b as i64)]
    {
        if i < 0 || j < 0 || i >= nu || j >= nv {
            continue;
        }
        let c = b_s.get((j * nu + i) as usize).copied().unwrap_or(RgbFx::BLACK);
        for (s, v) in sum.iter_mut().zip(c.to_array()) {
            *s += v.to_bits() as i64;
        }
        n += 1;
    }
    let n = n.max(1);
    RgbFx::from_array(sum.map(|s| Fx::from_bits(saturate_i32((2 * s + n).div_euclid(2 * n)))))
}

/// Positions in, clip positions and the vertex colour (scaled by the
/// exposure) out.
#[derive(Clone, Copy, Debug)]
struct ColoredVertex(Mat4);

impl VertexShader<3> for ColoredVertex {
    type Input = (Vec3, [Fx; 3]);

    fn shade(&self, (p, c): &(Vec3, [Fx; 3])) -> ClipVertex<3> {
        ClipVertex::new(self.0.transform_point(*p), *c)
    }
}

/// Draws every surface's patches Gouraud-shaded with the corner radiosities
/// ([`corner_radiosity`]) times `exposure`, clamped to `[0, 1]`, through
/// `view_projection`, back faces culled. `radiosity` is the whole solution
/// in [`mesh_surfaces`](super::mesh_surfaces) order.
pub fn draw_radiosity<C, D>(
    fb: &mut Framebuffer<'_, C, D>,
    view_projection: &Mat4,
    surfaces: &[Surface],
    radiosity: &[RgbFx],
    exposure: Fx,
) -> Result<DrawStats, Error>
where
    C: Copy + Merge<C> + FromUnitRgb,
    D: DepthFormat,
{
    let pipe = Pipeline::new(ColoredVertex(*view_projection), VertexColor::<C>::new())
        .with_state(RasterState::new().with_cull(CullMode::Back));
    let mut stats = DrawStats::default();
    let mut first = 0usize;
    for s in surfaces {
        let b_s = radiosity.get(first..first + s.patch_count()).unwrap_or(&[]);
        let corner = |a: u16, b: u16| {
            let c = corner_radiosity(s, b_s, a, b).scale(exposure);
            (s.vertex(a, b), c.to_array())
        };
        for j in 0..s.nv {
            for i in 0..s.nu {
                let q = [corner(i, j), corner(i + 1, j), corner(i + 1, j + 1), corner(i, j + 1)];
                stats.accumulate(&pipe.draw_indexed(fb, &q, &[0u8, 1, 2, 0, 2, 3], Topology::TriangleList)?);
            }
        }
        first += s.patch_count();
    }
    Ok(stats)
}
