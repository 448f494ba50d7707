//! What happens when a display list is full: a clear error, no partial
//! frame, and (in `ListedOrRedraw`) a redraw that still gives the exact
//! frame.

use fixel::band::{BandMode, BandRenderer, DisplayList, DrawSink, ListedTriangle};
use fixel::prelude::*;

const W: u32 = 64;
const H: u32 = 48;

/// `n` thin horizontal strips, each two triangles, in one draw.
fn strips(n: usize) -> Vec<ClipVertex<0>> {
    let mut v = Vec::new();
    for k in 0..n {
        let y0 = -1.0 + 2.0 * k as f32 / n as f32;
        let y1 = y0 + 1.5 / n as f32;
        for (x, y) in [(-0.9, y0), (0.9, y0), (0.9, y1), (-0.9, y0), (0.9, y1), (-0.9, y1)] {
            v.push(ClipVertex::from_vec4(Vec4::from_f32(x, y, 0.0, 1.0), []));
        }
    }
    v
}

fn frame() -> PixelRect {
    PixelRect::new(0, 0, W as i32, H as i32).unwrap()
}

#[test]
fn a_full_list_is_an_error_and_never_draws_a_partial_frame() {
    let vertices = strips(4); // 8 triangles
    let pipeline = Pipeline::new(PassThrough, SolidColor(Rgb565::WHITE));
    let mut storage = [ListedTriangle::<0>::EMPTY; 5];
    let mut list = DisplayList::<_, 0>::new(&mut storage, frame());
    let err = list.draw(&pipeline, &vertices, Topology::TriangleList).unwrap_err();
    assert_eq!(err, Error::ScratchTooSmall { needed: 8, available: 5 });
    assert_eq!(list.len(), 5);
    // Later draws are refused at once, and so is rasterizing.
    assert_eq!(list.draw(&pipeline, &vertices[..3], Topology::TriangleList).unwrap_err(), err);
    let mut pixels = [Rgb565::BLACK; (W * H) as usize];
    let mut fb = Framebuffer::color_only(ColorBuffer::new(&mut pixels, W, H).unwrap());
    assert_eq!(list.rasterize(&mut fb), Err(err));
    assert!(pixels.iter().all(|&p| p == Rgb565::BLACK));
    // After clear the list works again.
    list.clear();
    assert_eq!(list.status(), Ok(()));
    list.draw(&pipeline, &vertices[..12], Topology::TriangleList).unwrap();
    assert_eq!(list.len(), 4);
}

#[test]
fn a_full_draw_table_is_an_error() {
    let tri = &strips(1)[..3];
    let mut storage = [ListedTriangle::<0>::EMPTY; 8];
    let mut list = DisplayList::<SolidColor<Rgb565>, 0, 2>::new(&mut storage, frame());
    for c in [Rgb565::RED, Rgb565::RED, Rgb565::GREEN, Rgb565::GREEN] {
        // Equal consecutive draws share an entry: two entries suffice.
        list.draw(&Pipeline::new(PassThrough, SolidColor(c)), tri, Topology::TriangleList).unwrap();
    }
    assert_eq!(list.draw_count(), 2);
    let blue = Pipeline::new(PassThrough, SolidColor(Rgb565::BLUE));
    assert_eq!(list.draw(&blue, tri, Topology::TriangleList), Err(Error::CapacityExceeded));
    assert_eq!(list.status(), Err(Error::CapacityExceeded));
    assert_eq!(list.len(), 4);
}

fn render(mode: BandMode, capacity: usize) -> Result<(Vec<Rgb565>, bool, u32), Error> {
    let vertices = strips(6); // 12 triangles
    let pipeline = Pipeline::new(PassThrough, VertexColor::<Rgb565>::new());
    let mut storage = vec![ListedTriangle::<0>::EMPTY; capacity];
    let mut list = DisplayList::<_, 0>::new(&mut storage, frame());
    let (mut color, mut depth) = ([Rgb565::BLACK; W as usize * 5], [0u16; W as usize * 5]);
    let mut out = Vec::new();
    let mut bands_seen = 0;
    let stats = BandRenderer::new(5, mode).render(
        &mut list,
        &mut color,
        &mut depth,
        Rgb565::BLUE,
        // The scene ignores the draw's result on purpose: the renderer
        // checks the list itself.
        |f| {
            let _ = f.draw(&pipeline, &vertices, Topology::TriangleList);
            Ok(())
        },
        |band| {
            bands_seen += 1;
            out.extend_from_slice(band.color.as_slice());
            Ok::<(), Error>(())
        },
    )?;
    assert_eq!(bands_seen, stats.bands);
    Ok((out, stats.listed, stats.fragments))
}

#[test]
fn band_renderer_overflow_outcomes() {
    let (reference, listed, fragments) = render(BandMode::Listed, 12).unwrap();
    assert!(listed && fragments > 0);
    // Listed: the error, and no band is handed out.
    assert_eq!(render(BandMode::Listed, 11).unwrap_err(), Error::ScratchTooSmall { needed: 12, available: 11 });
    // ListedOrRedraw: the geometry is re-run per band; same pixels.
    let (redrawn, listed, redrawn_fragments) = render(BandMode::ListedOrRedraw, 11).unwrap();
    assert!(!listed);
    assert_eq!((redrawn, redrawn_fragments), (reference.clone(), fragments));
    let (no_list, listed, _) = render(BandMode::Redraw, 0).unwrap();
    assert!(!listed && no_list == reference);
}

#[test]
fn band_buffer_too_small_is_an_error() {
    let mut storage = [ListedTriangle::<0>::EMPTY; 1];
    let mut list = DisplayList::<SolidColor<Rgb565>, 0>::new(&mut storage, frame());
    let (mut color, mut depth) = ([Rgb565::BLACK; 10], [0u16; 10]);
    let r = BandRenderer::new(4, BandMode::Listed).render(
        &mut list,
        &mut color,
        &mut depth,
        Rgb565::BLACK,
        |_| Ok(()),
        |_| Ok::<(), Error>(()),
    );
    assert_eq!(r, Err(Error::BufferSize { expected: 256, actual: 10 }));
}
