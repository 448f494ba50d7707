//! embedded-3dgfx drawing a frame in horizontal bands, the way fixel's
//! `BandRenderer` does on the same machine: each band is cleared, gets
//! every primitive with its points moved up by the band's first row, and is
//! streamed to the host file. The crate needs nothing for this: its
//! rasterizer takes the frame height from `zbuffer.len() / width`, skips
//! rows outside it and rejects triangles wholly above or below
//! (`tri_fully_off_screen`), so a band-sized z-buffer and colour target are
//! a small frame.
//!
//! The primitives of a frame are assembled once into a list of
//! [`LIST_TRIANGLES`] (fixel's display-list size on the machine: 640 on the
//! M4, none on the M0) when they fit, otherwise the vertex stage and
//! assembly run again for every band — fixel's `ListedOrRedraw` and
//! `Redraw`.

use super::scene::{assemble, rgb565_8, Full, Scene, CLEAR_RGB};
use embedded_3dgfx::pipeline::assemble::primitive::DrawPrimitive;
use embedded_3dgfx::pipeline::rasterize::draw::{
    draw_zbuffered_with_state, draw_zbuffered_with_textures_state, RasterState,
};
use embedded_3dgfx::pipeline::rasterize::texture::TextureManager;
use embedded_3dgfx::{clear_zbuffer, ZDepth, Z_MAX_VALUE};
use embedded_graphics_core::draw_target::DrawTarget;
use embedded_graphics_core::geometry::{OriginDimensions, Size};
use embedded_graphics_core::pixelcolor::Rgb565;
use embedded_graphics_core::Pixel;
use fixel::band::BandStats;
use fixel_firmware::harness::{frame_file, write_row, Failure, H, LIST_TRIANGLES, W};
use fixel_firmware::meter::Meter;

/// One band as the crate's `DrawTarget`, counting the pixels it is handed
/// (it calls `draw_iter` once per fragment that passes the depth test).
struct BandTarget<'a> {
    color: &'a mut [Rgb565],
    rows: u32,
    fragments: u32,
}

impl OriginDimensions for BandTarget<'_> {
    fn size(&self) -> Size {
        Size::new(W, self.rows)
    }
}

impl DrawTarget for BandTarget<'_> {
    type Color = Rgb565;
    type Error = core::convert::Infallible;

    #[inline(always)]
    fn draw_iter<I>(&mut self, pixels: I) -> Result<(), Self::Error>
    where
        I: IntoIterator<Item = Pixel<Self::Color>>,
    {
        for Pixel(p, c) in pixels {
            self.fragments += 1;
            if p.x >= 0 && p.y >= 0 && (p.x as u32) < W {
                if let Some(px) = self.color.get_mut(p.y as usize * W as usize + p.x as usize) {
                    *px = c;
                }
            }
        }
        Ok(())
    }
}

/// `prim` with its points moved up by `dy` rows.
fn shifted(mut prim: DrawPrimitive, dy: i32) -> DrawPrimitive {
    match &mut prim {
        DrawPrimitive::ColoredTriangleWithDepth { points, .. }
        | DrawPrimitive::GouraudTriangleWithDepth { points, .. }
        | DrawPrimitive::TexturedGouraudTriangleWithDepth { points, .. } => {
            for p in points {
                p.y -= dy;
            }
        }
        _ => {}
    }
    prim
}

/// Hands one primitive to the crate's rasterizer (the host run's `raster`).
fn raster(
    prim: DrawPrimitive,
    target: &mut BandTarget<'_>,
    depth: &mut [ZDepth],
    textures: &TextureManager<1>,
    state: &RasterState<'_>,
) {
    if matches!(prim, DrawPrimitive::TexturedGouraudTriangleWithDepth { .. }) {
        draw_zbuffered_with_textures_state(prim, target, depth, textures, state)
    } else {
        draw_zbuffered_with_state(prim, target, depth, state)
    }
}

/// One scene into `e3d-<scene>-<machine>.bin`, band by band
/// (`color.len() / W` rows each), the rendering (clears included, file
/// writes excluded) measured by `meter`.
#[inline(never)]
pub fn run(
    scene: Scene,
    color: &mut [Rgb565],
    depth: &mut [ZDepth],
    textures: &TextureManager<1>,
    texture_id: u32,
    meter: &mut Meter,
) -> Result<BandStats, Failure> {
    let mut file = frame_file("e3d-", scene.name())?;
    let band_rows = (color.len() as u32 / W).clamp(1, H);
    let clear = rgb565_8(CLEAR_RGB);
    let mut list = heapless::Vec::<DrawPrimitive, LIST_TRIANGLES>::new();
    let mut stats = BandStats::default();

    meter.begin();
    // Without a list (LIST_TRIANGLES = 0) no attempt to fill one, whose
    // vertex work up to the first primitive would be counted for nothing.
    let listed = LIST_TRIANGLES != 0 && assemble(scene, texture_id, &mut |p| list.push(p).map_err(|_| Full)).is_ok();
    if !listed {
        list.clear();
    }
    let mut y0 = 0;
    while y0 < H {
        let rows = band_rows.min(H - y0);
        let n = (rows * W) as usize;
        let (color, depth) = (&mut color[..n], &mut depth[..n]);
        color.fill(clear);
        clear_zbuffer(depth, Z_MAX_VALUE);
        let state = RasterState::new(W as usize, rows as usize);
        let mut target = BandTarget { color, rows, fragments: 0 };
        let dy = y0 as i32;
        if listed {
            for p in &list {
                raster(shifted(p.clone(), dy), &mut target, depth, textures, &state);
            }
        } else {
            let _ = assemble(scene, texture_id, &mut |p| {
                raster(shifted(p, dy), &mut target, depth, textures, &state);
                Ok(())
            });
        }
        stats.fragments += target.fragments;
        stats.bands += 1;
        meter.end(); // writing the band is not rendering
        for row in target.color.chunks_exact(W as usize) {
            write_row(&mut file, row)?;
        }
        meter.begin();
        y0 += rows;
    }
    meter.end();
    stats.listed = listed;
    stats.triangles = list.len();
    Ok(stats)
}
