//! 3D and 2D together, the way a small-RAM device draws them: a spinning
//! cube rendered in bands of 16 rows from a display list, with an
//! embedded-graphics HUD (text and a box) drawn into each band in frame
//! coordinates, each finished band presented to the display with one
//! `fill_contiguous`. Only a 320 x 16 colour + depth band (20 KiB) and the
//! display list exist; never a whole frame.
//!
//! ```text
//! cargo run --example hud                 # PNGs in target/example-frames/
//! cargo run --example hud --features sdl  # a window (apt-get install libsdl2-dev)
//! ```

mod common;

use common::cube::{self, LitMesh};
use embedded_graphics::mono_font::{ascii::FONT_6X10, MonoTextStyle};
use embedded_graphics::prelude::*;
use embedded_graphics::primitives::{PrimitiveStyle, Rectangle};
use embedded_graphics::text::Text;
use fixel::band::{BandMode, BandRenderer, DisplayList, DrawSink, ListedTriangle};
use fixel::prelude::*;

const BAND_ROWS: u32 = 16;

fn main() {
    let (w, h) = (common::SIZE.width, common::SIZE.height);
    let (vertices, indices) = (cube::vertices(), cube::indices());
    let frame_rect = PixelRect::new(0, 0, w as i32, h as i32).expect("frame");
    let mut storage = [ListedTriangle::<3>::EMPTY; 32];
    let mut color = vec![Rgb565::BLACK; (w * BAND_ROWS) as usize];
    let mut depth = vec![0u16; (w * BAND_ROWS) as usize];
    let style = MonoTextStyle::new(&FONT_6X10, Rgb565::WHITE);
    common::show("hud", |frame, display| {
        let mut list = DisplayList::<VertexColor<Rgb565>, 3>::new(&mut storage, frame_rect);
        let pipeline = Pipeline::new(LitMesh::spinning(frame as f32 * 0.05, w, h), VertexColor::<Rgb565>::new())
            .with_state(RasterState::new().with_cull(CullMode::Back));
        let label = format!("frame {frame:3}  bands of {BAND_ROWS} rows");
        let stats = BandRenderer::new(BAND_ROWS, BandMode::Listed)
            .render(
                &mut list,
                &mut color,
                &mut depth,
                Rgb565::new(3, 6, 8),
                |f| {
                    f.draw_indexed_cached(
                        &pipeline,
                        &vertices,
                        &indices,
                        Topology::TriangleList,
                        &mut VertexCache::<3, 8>::new(),
                    )
                    .map(|_| ())
                },
                |band| {
                    // The HUD, in frame coordinates: each band gets its rows of it.
                    Rectangle::new(Point::new(4, 4), Size::new(w - 8, 14))
                        .into_styled(PrimitiveStyle::with_stroke(Rgb565::YELLOW, 1))
                        .draw(&mut band.color)?;
                    Text::new(&label, Point::new(8, 14), style).draw(&mut band.color)?;
                    Text::new("fixel", Point::new(w as i32 - 36, h as i32 - 6), style).draw(&mut band.color)?;
                    band.color.present(display)?;
                    Ok::<(), Error>(())
                },
            )
            .expect("render");
        assert_eq!(stats.bands, h / BAND_ROWS);
    });
}
