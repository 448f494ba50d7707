//! embedded-graphics text and shapes drawn under and over a 3D frame (a HUD
//! with an fps counter), compared with a golden PNG; and the same HUD drawn
//! into each band of a banded frame gives the same pixels.

mod common;

use embedded_graphics::mono_font::{ascii::FONT_6X10, MonoTextStyle};
use embedded_graphics::prelude::*;
use embedded_graphics::primitives::{PrimitiveStyle, Rectangle};
use embedded_graphics::text::Text;
use fixel::band::{BandMode, BandRenderer, DisplayList, ListedTriangle};
use fixel::prelude::*;
use fixel::scenes::bench;

const W: u32 = 160;
const H: u32 = 120;

/// The HUD: a dark box with an fps counter in the top-left corner.
fn hud<T: DrawTarget<Color = Rgb565>>(target: &mut T) -> Result<(), T::Error> {
    Rectangle::new(Point::new(2, 2), Size::new(44, 13))
        .into_styled(PrimitiveStyle::with_fill(Rgb565::new(2, 4, 2)))
        .draw(target)?;
    Text::new("60 fps", Point::new(5, 11), MonoTextStyle::new(&FONT_6X10, Rgb565::YELLOW)).draw(target)?;
    Ok(())
}

fn sphere(fb: &mut Framebuffer<'_, Rgb565, u16>) {
    bench::draw_gouraud_mesh::<Rgb565, _, 40>(fb, W, H, &mut VertexCache::new()).unwrap();
}

fn full_frame(under: bool) -> Vec<Rgb565> {
    let mut color = vec![Rgb565::from_color(bench::CLEAR); (W * H) as usize];
    let mut depth = vec![u16::MAX; (W * H) as usize];
    {
        let mut fb =
            Framebuffer::new(ColorBuffer::new(&mut color, W, H).unwrap(), DepthBuffer::new(&mut depth, W, H).unwrap())
                .unwrap();
        if under {
            // 2D under the 3D frame: the sphere covers the middle of it.
            Text::new("under the sphere", Point::new(32, 64), MonoTextStyle::new(&FONT_6X10, Rgb565::CYAN))
                .draw(&mut fb.color)
                .unwrap();
        }
        sphere(&mut fb);
        hud(&mut fb.color).unwrap();
    }
    color
}

#[test]
fn text_over_and_under_a_3d_frame() {
    let frame = full_frame(true);
    common::check_golden("eg_hud", W, H, &common::to_rgba(&frame));
}

#[test]
fn the_hud_drawn_per_band_is_the_hud_of_the_frame() {
    let reference = full_frame(false);
    let rect = PixelRect::new(0, 0, W as i32, H as i32).unwrap();
    let mut storage = vec![ListedTriangle::<3>::EMPTY; 600];
    let mut list = DisplayList::<VertexColor<Rgb565>, 3>::new(&mut storage, rect);
    let (mut color, mut depth) = (vec![Rgb565::BLACK; (W * 7) as usize], vec![0u16; (W * 7) as usize]);
    let mut out = Vec::new();
    BandRenderer::new(7, BandMode::Listed)
        .render(
            &mut list,
            &mut color,
            &mut depth,
            Rgb565::from_color(bench::CLEAR),
            |f| bench::draw_gouraud_mesh::<Rgb565, _, 40>(f, W, H, &mut VertexCache::new()).map(|_| ()),
            |band| {
                // Frame coordinates: each band keeps the part of the HUD in its rows.
                hud(&mut band.color)?;
                out.extend_from_slice(band.color.as_slice());
                Ok::<(), Error>(())
            },
        )
        .unwrap();
    assert!(out == reference);
}
