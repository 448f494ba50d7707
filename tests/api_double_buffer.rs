//! Double buffering: frames drawn into the back buffer while the front one
//! is presented through embedded-graphics, and the same band by band with
//! two band buffers — the display ends up with exactly the pixels of
//! drawing into one full framebuffer.

use fixel::band::{DisplayList, ListedTriangle};
use fixel::prelude::*;
use fixel::scenes::bench;
use fixel::target::DoubleBuffer;

const W: u32 = 160;
const H: u32 = 120;

fn clear() -> Rgb565 {
    Rgb565::from_color(bench::CLEAR)
}

/// The benchmark sphere drawn into one full frame.
fn reference() -> Vec<Rgb565> {
    let mut color = vec![clear(); (W * H) as usize];
    let mut depth = vec![u16::MAX; (W * H) as usize];
    let mut fb =
        Framebuffer::new(ColorBuffer::new(&mut color, W, H).unwrap(), DepthBuffer::new(&mut depth, W, H).unwrap())
            .unwrap();
    bench::draw_gouraud_mesh::<Rgb565, _, 40>(&mut fb, W, H, &mut VertexCache::new()).unwrap();
    color
}

#[test]
fn frames_are_presented_one_behind_the_drawing() {
    let frame = PixelRect::new(0, 0, W as i32, H as i32).unwrap();
    let (mut a, mut b) = (vec![Rgb565::BLACK; (W * H) as usize], vec![Rgb565::BLACK; (W * H) as usize]);
    let mut depth = vec![u16::MAX; (W * H) as usize];
    let mut shown = vec![Rgb565::BLACK; (W * H) as usize];
    let mut display = ColorBuffer::new(&mut shown, W, H).unwrap(); // any embedded-graphics DrawTarget
    let mut chain = DoubleBuffer::new(&mut a, &mut b);
    let mut presented = 0;
    for k in 0..3 {
        let (back, front) = chain.split(frame).unwrap();
        // Frame k - 1 goes to the display while frame k is drawn.
        if let Some(f) = front {
            f.present(&mut display).unwrap();
            presented += 1;
        }
        let mut fb = Framebuffer::new(back, DepthBuffer::new(&mut depth, W, H).unwrap()).unwrap();
        fb.clear(if k == 2 { clear() } else { Rgb565::RED });
        if k == 2 {
            bench::draw_gouraud_mesh::<Rgb565, _, 40>(&mut fb, W, H, &mut VertexCache::new()).unwrap();
        }
        chain.swap();
    }
    assert_eq!(presented, 2);
    assert!(display.as_slice().iter().all(|&c| c == Rgb565::RED)); // frame 1, not the half-drawn frame 2
    chain.front().unwrap().present(&mut display).unwrap();
    assert!(display.as_slice() == reference().as_slice());
}

#[test]
fn bands_through_two_band_buffers_give_the_full_frame() {
    let frame = PixelRect::new(0, 0, W as i32, H as i32).unwrap();
    let mut storage = vec![ListedTriangle::<3>::EMPTY; 600];
    let mut list = DisplayList::<VertexColor<Rgb565>, 3>::new(&mut storage, frame);
    bench::draw_gouraud_mesh::<Rgb565, _, 40>(&mut list, W, H, &mut VertexCache::new()).unwrap();
    let rows = 16;
    let (mut a, mut b) = (vec![Rgb565::BLACK; (W * rows) as usize], vec![Rgb565::BLACK; (W * rows) as usize]);
    let mut depth = vec![0u16; (W * rows) as usize];
    let mut shown = vec![Rgb565::BLACK; (W * H) as usize];
    let mut display = ColorBuffer::new(&mut shown, W, H).unwrap();
    let mut chain = DoubleBuffer::new(&mut a, &mut b);
    let mut fragments = 0;
    let bands = chain
        .render_bands(
            frame,
            rows,
            &mut depth,
            clear(),
            |fb| {
                fragments += list.rasterize(fb)?;
                Ok::<(), Error>(())
            },
            |band| Ok(band.present(&mut display)?),
        )
        .unwrap();
    assert_eq!(bands, 8);
    assert!(fragments > 3000);
    assert!(display.as_slice() == reference().as_slice());
    // A buffer smaller than a band is an error, not a panic.
    let mut small = vec![Rgb565::BLACK; 10];
    let mut other = vec![Rgb565::BLACK; (W * rows) as usize];
    let mut chain = DoubleBuffer::new(&mut small, &mut other);
    let r = chain.render_bands(frame, rows, &mut depth, clear(), |_| Ok::<(), Error>(()), |_| Ok(()));
    assert_eq!(r, Err(Error::BufferSize { expected: (W * rows) as usize, actual: 10 }));
}
