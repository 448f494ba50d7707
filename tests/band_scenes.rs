//! The standard scenes (fixel::scenes::bench) drawn into one framebuffer,
//! into a display list and band by band give the same bytes, with the
//! fragment counts the scene docs state. These are the frames the firmware
//! renders on the Cortex-M0 and M4 (examples/firmware).

use fixel::band::{BandMode, BandRenderer, DisplayList, DrawSink, ListedTriangle};
use fixel::fragment::FragmentShader;
use fixel::prelude::*;
use fixel::scenes::bench::{self, BenchScene};

fn full_frame(scene: BenchScene, w: u32, h: u32) -> (Vec<Rgb565>, u32) {
    let mut color = vec![Rgb565::from_color(bench::CLEAR); (w * h) as usize];
    let mut depth = vec![u16::MAX; (w * h) as usize];
    let mut fb =
        Framebuffer::new(ColorBuffer::new(&mut color, w, h).unwrap(), DepthBuffer::new(&mut depth, w, h).unwrap())
            .unwrap();
    let stats = match scene {
        BenchScene::Fill => bench::draw_fill::<Rgb565, _>(&mut fb),
        BenchScene::GouraudMesh => bench::draw_gouraud_mesh::<Rgb565, _, 40>(&mut fb, w, h, &mut VertexCache::new()),
        BenchScene::ManySmall => bench::draw_many_small::<Rgb565, _>(&mut fb, w, h),
    }
    .unwrap();
    (color, stats.fragments)
}

/// Renders in bands with a list of `capacity` triangles of the scene's type.
fn banded<FS, const N: usize>(
    w: u32,
    h: u32,
    band_height: u32,
    mode: BandMode,
    capacity: usize,
    mut scene: impl FnMut(&mut fixel::band::FrameDraws<'_, '_, '_, FS, Rgb565, u16, N, 8>) -> Result<(), Error>,
) -> (Vec<Rgb565>, fixel::band::BandStats)
where
    FS: FragmentShader<N> + Clone + PartialEq,
    Rgb565: fixel::color::Merge<FS::Color>,
{
    let frame = PixelRect::new(0, 0, w as i32, h as i32).unwrap();
    let mut storage = vec![ListedTriangle::<N>::EMPTY; capacity];
    let mut list = DisplayList::<FS, N>::new(&mut storage, frame);
    let n = (w * band_height) as usize;
    let (mut color, mut depth) = (vec![Rgb565::BLACK; n], vec![0u16; n]);
    let mut out = Vec::new();
    let stats = BandRenderer::new(band_height, mode)
        .render(&mut list, &mut color, &mut depth, Rgb565::from_color(bench::CLEAR), &mut scene, |band| {
            out.extend_from_slice(band.color.as_slice());
            Ok::<(), Error>(())
        })
        .unwrap();
    (out, stats)
}

fn banded_scene(
    scene: BenchScene,
    w: u32,
    h: u32,
    band_height: u32,
    mode: BandMode,
) -> (Vec<Rgb565>, fixel::band::BandStats) {
    match scene {
        BenchScene::Fill => banded(w, h, band_height, mode, 8, |f| bench::draw_fill::<Rgb565, _>(f).map(|_| ())),
        BenchScene::GouraudMesh => banded(w, h, band_height, mode, 600, |f| {
            bench::draw_gouraud_mesh::<Rgb565, _, 40>(f, w, h, &mut VertexCache::new()).map(|_| ())
        }),
        BenchScene::ManySmall => {
            banded(w, h, band_height, mode, 1024, |f| bench::draw_many_small::<Rgb565, _>(f, w, h).map(|_| ()))
        }
    }
}

#[test]
fn every_scene_is_the_same_in_bands() {
    let (w, h) = (160, 120);
    for scene in BenchScene::ALL {
        let (reference, fragments) = full_frame(scene, w, h);
        for band_height in [1, 16, 120] {
            if scene == BenchScene::ManySmall && band_height == 1 {
                continue; // 120 geometry passes of 20,000 triangles: slow in debug builds
            }
            for mode in [BandMode::ListedOrRedraw, BandMode::Redraw] {
                let (frame, stats) = banded_scene(scene, w, h, band_height, mode);
                assert!(frame == reference, "{} in bands of {band_height}, {mode:?}", scene.name());
                assert_eq!(stats.fragments, fragments, "{}", scene.name());
                // many-small does not fit a 1024-triangle list: redrawn.
                let expect_listed = mode != BandMode::Redraw && scene != BenchScene::ManySmall;
                assert_eq!(stats.listed, expect_listed, "{}", scene.name());
            }
        }
    }
}

#[test]
fn fragment_counts() {
    // fill: every pixel exactly once.
    assert_eq!(full_frame(BenchScene::Fill, 160, 120).1, 160 * 120);
    assert_eq!(full_frame(BenchScene::Fill, 320, 240).1, 320 * 240);
    // gouraud-mesh: the notes' 25,709 at 320x240 (the 3-varying shader has
    // the same positions as the 6-varying one of tests/bench_scenes.rs).
    assert_eq!(full_frame(BenchScene::GouraudMesh, 320, 240).1, 25_709);
    assert_eq!(full_frame(BenchScene::GouraudMesh, 160, 120).1, 6_427);
    // many-small: integer generation (see fixel::scenes::many_small for why
    // these differ slightly from the notes' f32 counts 119,446 and 171,611).
    assert_eq!(full_frame(BenchScene::ManySmall, 320, 240).1, 119_449);
    assert_eq!(full_frame(BenchScene::ManySmall, 640, 480).1, 171_607);
    assert_eq!(full_frame(BenchScene::ManySmall, 160, 120).1, 55_911);
    // Without a depth test: about 10 pixels per triangle, as the area says.
    let mut color = vec![Rgb565::BLACK; 320 * 240];
    let mut fb = Framebuffer::color_only(ColorBuffer::new(&mut color, 320, 240).unwrap());
    assert_eq!(bench::draw_many_small::<Rgb565, _>(&mut fb, 320, 240).unwrap().fragments, 198_944);
}

#[test]
fn the_gouraud_sphere_has_the_lit_spheres_pixels() {
    let (w, h) = (160u32, 120u32);
    let (reduced, _) = full_frame(BenchScene::GouraudMesh, w, h);
    let mut color = vec![Rgb565::from_color(bench::CLEAR); (w * h) as usize];
    let mut depth = vec![u16::MAX; (w * h) as usize];
    let mut fb =
        Framebuffer::new(ColorBuffer::new(&mut color, w, h).unwrap(), DepthBuffer::new(&mut depth, w, h).unwrap())
            .unwrap();
    let p = Pipeline::new(fixel::scenes::sphere::LitSphere::new(w, h), VertexColor::<Rgb565>::new())
        .with_state(bench::state(CullMode::Back));
    fb.draw_indexed_cached(
        &p,
        &fixel::scenes::sphere::VERTICES,
        fixel::scenes::sphere::index_list(),
        Topology::TriangleList,
        &mut VertexCache::<6, 40>::new(),
    )
    .unwrap();
    assert!(color == reduced);
}
