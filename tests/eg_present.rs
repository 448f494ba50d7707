//! Presenting a band to an embedded-graphics display is one
//! `fill_contiguous` over the band's rectangle, never pixel by pixel, and
//! converts colours when the display's type differs.

use embedded_graphics::mock_display::MockDisplay;
use embedded_graphics::pixelcolor::BinaryColor;
use embedded_graphics::prelude::*;
use embedded_graphics::primitives::Rectangle;
use fixel::band::{BandMode, BandRenderer, DisplayList, DrawSink, ListedTriangle};
use fixel::prelude::*;

/// Records every call a presenter makes.
#[derive(Default)]
struct CountingDisplay<C> {
    draw_iter_calls: usize,
    fill_solid_calls: usize,
    fills: Vec<(Rectangle, Vec<C>)>,
}

impl<C: PixelColor> Dimensions for CountingDisplay<C> {
    fn bounding_box(&self) -> Rectangle {
        Rectangle::new(Point::zero(), Size::new(64, 48))
    }
}

impl<C: PixelColor> DrawTarget for CountingDisplay<C> {
    type Color = C;
    type Error = core::convert::Infallible;

    fn draw_iter<I: IntoIterator<Item = Pixel<C>>>(&mut self, pixels: I) -> Result<(), Self::Error> {
        self.draw_iter_calls += 1;
        pixels.into_iter().for_each(drop);
        Ok(())
    }

    fn fill_contiguous<I: IntoIterator<Item = C>>(&mut self, area: &Rectangle, colors: I) -> Result<(), Self::Error> {
        self.fills.push((*area, colors.into_iter().collect()));
        Ok(())
    }

    fn fill_solid(&mut self, _: &Rectangle, _: C) -> Result<(), Self::Error> {
        self.fill_solid_calls += 1;
        Ok(())
    }
}

#[test]
fn each_band_is_one_fill_contiguous() {
    let frame = PixelRect::new(0, 0, 64, 48).unwrap();
    let tri = [(-1.0, -1.0, 1.0, 0.0, 0.0), (1.0, -1.0, 0.0, 1.0, 0.0), (0.0, 1.0, 0.0, 0.0, 1.0)]
        .map(|(x, y, r, g, b)| ClipVertex::from_vec4(Vec4::from_f32(x, y, 0.0, 1.0), [fx(r), fx(g), fx(b)]));
    let pipeline = Pipeline::new(PassThrough, VertexColor::<Rgb565>::new());
    let mut storage = [ListedTriangle::<3>::EMPTY; 4];
    let mut list = DisplayList::<_, 3>::new(&mut storage, frame);
    let (mut color, mut depth) = ([Rgb565::BLACK; 64 * 10], [0u16; 64 * 10]);
    let mut display = CountingDisplay::<Rgb888>::default();
    let mut expected = Vec::new();
    BandRenderer::new(10, BandMode::Listed)
        .render(
            &mut list,
            &mut color,
            &mut depth,
            Rgb565::BLACK,
            |f| f.draw(&pipeline, &tri, Topology::TriangleList).map(|_| ()),
            |band| {
                expected.push((band.color.rect(), band.color.as_slice().to_vec()));
                Ok::<(), Error>(band.color.present(&mut display)?)
            },
        )
        .unwrap();
    assert_eq!((display.draw_iter_calls, display.fill_solid_calls), (0, 0));
    assert_eq!(display.fills.len(), 5, "48 rows in bands of 10");
    for ((area, colors), (rect, pixels)) in display.fills.iter().zip(&expected) {
        assert_eq!(*area, rect.to_rectangle());
        let converted: Vec<Rgb888> = pixels.iter().map(|&p| Rgb888::from_color(p)).collect();
        assert_eq!(*colors, converted);
    }
    assert_eq!(display.fills[4].0, Rectangle::new(Point::new(0, 40), Size::new(64, 8)));
    assert!(display.fills[2].1.iter().any(|&c| c != Rgb888::BLACK), "the triangle reached the display");
}

#[test]
fn a_strided_buffer_presents_only_its_pixels() {
    // A 3x2 view into rows of 5.
    let mut pixels = [Rgb565::BLACK; 8];
    for (k, p) in pixels.iter_mut().enumerate() {
        *p = if k % 5 < 3 { Rgb565::WHITE } else { Rgb565::RED };
    }
    let view = ColorBuffer::with_stride(&mut pixels, 3, 2, 5).unwrap().with_origin(1, 1).unwrap();
    let mut display = MockDisplay::<BinaryColor>::new();
    view.present_with(&mut display, |c| BinaryColor::from(c == Rgb565::WHITE)).unwrap();
    display.assert_pattern(&["    ", " ###", " ###"]);
}
