//! Anti-aliased band rendering equals whole-frame rendering, for every
//! mode, from a display list or redrawn; and the memory each mode needs.

use fixel::antialias::{
    AaBandRenderer, AaFramebuffer, AntiAliasing, Kernel, ResolveFilter, Supersample, SupersampleGrid,
};
use fixel::band::{BandMode, DisplayList, ListedTriangle};
use fixel::prelude::*;
use fixel::scenes::bench;

const W: u32 = 160;
const H: u32 = 120;

fn modes() -> [AntiAliasing; 8] {
    [
        AntiAliasing::None,
        AntiAliasing::SSAA_2X2,
        AntiAliasing::Supersample(Supersample::new(SupersampleGrid::X2, ResolveFilter::Tent)),
        AntiAliasing::Supersample(Supersample::new(SupersampleGrid::X4, ResolveFilter::Weighted)),
        AntiAliasing::MSAA_4X,
        AntiAliasing::MSAA_8X,
        AntiAliasing::POST_FILTER,
        AntiAliasing::PostFilter(Kernel::BINOMIAL_5X5),
    ]
}

/// The gouraud-mesh scene and a fan of thin triangles (edges between pixel
/// centres), drawn into any sink; the fragments written.
fn scene<S: fixel::band::DrawSink<VertexColor<Rgb565>, 3>>(sink: &mut S) -> Result<u32, Error> {
    let sphere = bench::draw_gouraud_mesh::<Rgb565, _, 40>(sink, W, H, &mut VertexCache::new())?;
    let v = |x: f32, y: f32, c: [f32; 3]| ClipVertex::from_vec4(Vec4::from_f32(x, y, -0.5, 1.0), c.map(fx));
    let fan: Vec<ClipVertex<3>> = (0..9)
        .flat_map(|k| {
            let a = k as f32 * 0.31 + 0.2;
            [
                v(-0.8, -0.7, [1.0, 1.0, 1.0]),
                v(-0.8 + 0.9 * a.cos(), -0.7 + 0.9 * a.sin(), [0.2, 0.9, 0.4]),
                v(-0.8 + 0.9 * (a + 0.03).cos(), -0.7 + 0.9 * (a + 0.03).sin(), [0.2, 0.4, 0.9]),
            ]
        })
        .collect();
    let pipeline = Pipeline::new(PassThrough, VertexColor::<Rgb565>::new()).with_state(bench::state(CullMode::None));
    let fan = sink.draw(&pipeline, &fan, Topology::TriangleList)?;
    Ok(sphere.fragments + fan.fragments)
}

fn whole_frame(mode: AntiAliasing) -> (Vec<Rgb565>, u32) {
    let n = mode.samples() * (W * H) as usize;
    let (mut color, mut depth) = (vec![Rgb565::BLACK; n], vec![0u16; n]);
    let rect = PixelRect::new(0, 0, W as i32, H as i32).unwrap();
    let mut target = AaFramebuffer::new(&mut color, &mut depth, rect, mode).unwrap();
    target.clear(Rgb565::from_color(bench::CLEAR));
    let fragments = scene(&mut target).unwrap();
    let mut out = vec![Rgb565::BLACK; (W * H) as usize];
    target.resolve(&mut ColorBuffer::new(&mut out, W, H).unwrap()).unwrap();
    (out, fragments)
}

fn banded(mode: AntiAliasing, band_height: u32, band_mode: BandMode, capacity: usize) -> (Vec<Rgb565>, bool) {
    let renderer = AaBandRenderer::new(band_height, band_mode, mode);
    let n = renderer.sample_elements(W);
    let (mut samples, mut depth) = (vec![Rgb565::BLACK; n], vec![0u16; n]);
    let mut out = vec![Rgb565::BLACK; (W * band_height) as usize];
    let mut storage = vec![ListedTriangle::<3>::EMPTY; capacity];
    let mut list = DisplayList::<_, 3>::new(&mut storage, PixelRect::new(0, 0, W as i32, H as i32).unwrap());
    let mut frame = vec![Rgb565::BLACK; (W * H) as usize];
    let stats = renderer
        .render(
            &mut list,
            &mut samples,
            &mut depth,
            &mut out,
            Rgb565::from_color(bench::CLEAR),
            |draws| scene(draws).map(|_| ()),
            |band| {
                let r = band.rect();
                for y in r.y0()..r.y1() {
                    let row = band.row(y).unwrap();
                    frame[(y as u32 * W) as usize..][..W as usize].copy_from_slice(row);
                }
                Ok::<(), Error>(())
            },
        )
        .unwrap();
    assert_eq!(stats.bands, H.div_ceil(band_height));
    (frame, stats.listed)
}

#[test]
fn bands_equal_the_whole_frame_in_every_mode() {
    for mode in modes() {
        let (whole, fragments) = whole_frame(mode);
        assert!(fragments > 5000, "{mode:?}");
        for (band_height, band_mode) in
            [(7, BandMode::Listed), (32, BandMode::Redraw), (2, BandMode::Redraw), (H, BandMode::Listed)]
        {
            let (frame, listed) = banded(mode, band_height, band_mode, 2000);
            assert_eq!(listed, band_mode == BandMode::Listed);
            assert!(frame == whole, "{mode:?} in bands of {band_height} ({band_mode:?}) differs");
        }
    }
}

#[test]
fn a_full_display_list_falls_back_to_redrawing() {
    let mode = AntiAliasing::MSAA_4X;
    let (whole, _) = whole_frame(mode);
    let (frame, listed) = banded(mode, 16, BandMode::ListedOrRedraw, 100);
    assert!(!listed);
    assert!(frame == whole);
}

/// The table in the `antialias` module docs: a 320 x 240 Rgb565 frame with
/// `u16` depth, whole and in bands of 16 rows.
#[test]
fn memory_per_mode() {
    let kib = |b: usize| b as f64 / 1024.0;
    let weighted = |g| AntiAliasing::Supersample(Supersample::new(g, ResolveFilter::Weighted));
    let table = [
        (AntiAliasing::None, 300.0, 20.0),
        (AntiAliasing::POST_FILTER, 300.0, 22.5),
        (AntiAliasing::SSAA_2X2, 1200.0, 80.0),
        (weighted(SupersampleGrid::X2), 1200.0, 90.0),
        (AntiAliasing::SSAA_4X4, 4800.0, 320.0),
        (weighted(SupersampleGrid::X4), 4800.0, 360.0),
        (AntiAliasing::MSAA_4X, 1200.0, 80.0),
        (AntiAliasing::MSAA_8X, 2400.0, 160.0),
    ];
    for (mode, frame, band) in table {
        // A whole frame needs no margin rows.
        let whole = mode.sample_bytes(320, 240, 2, 2) - mode.sample_bytes(320, 0, 2, 2);
        assert_eq!(kib(whole), frame, "{mode:?}");
        assert_eq!(kib(mode.sample_bytes(320, 16, 2, 2)), band, "{mode:?}");
        let renderer = AaBandRenderer::new(16, BandMode::Listed, mode);
        assert_eq!(renderer.sample_elements(320) * 4, mode.sample_bytes(320, 16, 2, 2));
    }
    assert_eq!(kib(AntiAliasing::MSAA_4X.sample_bytes(320, 4, 2, 2)), 20.0);
}
