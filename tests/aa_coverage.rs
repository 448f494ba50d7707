//! Coverage per sample: analytic sample counts at an edge, watertight
//! meshes at every sample, and supersampling equal to rendering at k times
//! the resolution.

mod common;

use fixel::antialias::{AaFramebuffer, AntiAliasing, PixelChannels};
use fixel::color::BlendMode;
use fixel::prelude::*;
use fixel::setup::{SampleExtent, TriangleSetup};
use proptest::prelude::*;

const C: i32 = 4 * 256 + 128; // centre of pixel 4 in sub-pixels

fn target_of<'a>(
    color: &'a mut [Rgba8888],
    depth: &'a mut [u16],
    w: i32,
    h: i32,
    mode: AntiAliasing,
) -> AaFramebuffer<'a, Rgba8888> {
    let mut t = AaFramebuffer::new(color, depth, PixelRect::new(0, 0, w, h).unwrap(), mode).unwrap();
    t.clear(Rgba8888::BLACK);
    t
}

fn setup(p: [(i32, i32); 3], w: i32, h: i32) -> TriangleSetup<0> {
    let v = p.map(|(x, y)| WindowVertex::new(x, y, Depth(1 << 30), []));
    let clip = PixelRect::new(0, 0, w, h).unwrap();
    TriangleSetup::with_extent(v, [], CullMode::None, FrontFace::Ccw, &clip, SampleExtent::Pixel).unwrap()
}

/// Samples of pixel (4, 4) covered by a large triangle with one edge
/// through the pixel, for each mode.
fn covered_samples(mode: AntiAliasing, tri: [(i32, i32); 3]) -> usize {
    let n = mode.samples() * 81;
    let (mut color, mut depth) = (vec![Rgba8888::BLACK; n], vec![0u16; n]);
    let mut target = target_of(&mut color, &mut depth, 9, 9, mode);
    target.draw_setup(&setup(tri, 9, 9), &SolidColor(Rgba8888::WHITE), &RasterState::new());
    (0..mode.samples()).filter(|&s| target.samples().sample(s, 4, 4) == Some(Rgba8888::WHITE)).count()
}

/// A triangle whose only edge near pixel (4, 4) is the vertical line
/// `x = C + e`, interior to its left.
fn left_of(e: i32) -> [(i32, i32); 3] {
    [(C + e, -3000), (C + e, 5000), (C - 4000, 1000)]
}

/// A triangle whose only edge near pixel (4, 4) is the line
/// `y - C = x - C + e` (45 degrees, y down), interior below it.
fn below_diagonal(e: i32) -> [(i32, i32); 3] {
    [(C - 3000, C - 3000 + e), (C + 3000, C + 3000 + e), (C - 3000, C + 3000)]
}

/// The counts, by hand from the sample offsets (sub-pixels from the pixel
/// centre, see `MultisamplePattern` and `SupersampleGrid`):
///
/// - standard 4: dx = -32, 96, -96, 32 (dy = -96, -32, 32, 96);
/// - standard 8: dx = 16, -16, 80, -48, -80, -112, 48, 112;
/// - 2 x 2 grid: dx = -64, 64 in each of 2 rows; 4 x 4: -96, -32, 32, 96 in
///   each of 4 rows.
///
/// Left of `x = e`: the samples with dx < e. Below the diagonal moved down
/// by e: the samples with dy - dx > e; for the standard 4 pattern dy - dx =
/// -64, -128, 128, 64.
#[test]
fn edge_through_a_pixel_covers_the_samples_on_its_side() {
    let cases = [
        (AntiAliasing::MSAA_4X, left_of(10), 2),          // -32, -96
        (AntiAliasing::MSAA_4X, left_of(40), 3),          // -32, -96, 32
        (AntiAliasing::MSAA_4X, left_of(-40), 1),         // -96
        (AntiAliasing::MSAA_4X, left_of(100), 4),         // all
        (AntiAliasing::MSAA_4X, left_of(-100), 0),        // none
        (AntiAliasing::MSAA_4X, below_diagonal(0), 2),    // 128, 64
        (AntiAliasing::MSAA_4X, below_diagonal(70), 1),   // 128
        (AntiAliasing::MSAA_4X, below_diagonal(-100), 3), // -64, 128, 64
        (AntiAliasing::MSAA_8X, left_of(10), 4),          // -16, -48, -80, -112
        (AntiAliasing::MSAA_8X, left_of(60), 6),          // and 16, 48
        (AntiAliasing::MSAA_8X, left_of(-90), 1),         // -112
        (AntiAliasing::SSAA_2X2, left_of(10), 2),         // -64 in both rows
        (AntiAliasing::SSAA_2X2, left_of(70), 4),
        (AntiAliasing::SSAA_4X4, left_of(10), 8),       // -96, -32 in 4 rows
        (AntiAliasing::SSAA_4X4, left_of(-50), 4),      // -96 in 4 rows
        (AntiAliasing::SSAA_4X4, below_diagonal(0), 6), // dy - dx > 0 off the diagonal
        (AntiAliasing::None, left_of(10), 1),
        (AntiAliasing::None, left_of(-10), 0),
    ];
    for (mode, tri, expect) in cases {
        assert_eq!(covered_samples(mode, tri), expect, "{mode:?} {tri:?}");
    }
}

/// The resolve of a pixel with 2 of 4 samples covered is the exact average.
#[test]
fn half_covered_pixel_resolves_to_the_average() {
    for (mode, fg, bg, expect) in [
        (AntiAliasing::MSAA_4X, 200, 100, 150),
        (AntiAliasing::MSAA_4X, 255, 0, 128), // 127.5 rounds up
        (AntiAliasing::SSAA_2X2, 200, 100, 150),
    ] {
        let n = mode.samples() * 81;
        let (mut color, mut depth) = (vec![Rgba8888::BLACK; n], vec![0u16; n]);
        let mut target = target_of(&mut color, &mut depth, 9, 9, mode);
        target.clear(Rgba8888::opaque(bg, bg, bg));
        let fg = Rgba8888::opaque(fg, fg, fg);
        target.draw_setup(&setup(left_of(10), 9, 9), &SolidColor(fg), &RasterState::new());
        let mut px = vec![Rgba8888::BLACK; 81];
        target.resolve(&mut ColorBuffer::new(&mut px, 9, 9).unwrap()).unwrap();
        assert_eq!(px[4 * 9 + 4], Rgba8888::opaque(expect, expect, expect), "{mode:?}");
    }
}

/// A mesh over the rectangle `0..w x 0..h` pixels: a grid of quads with
/// jittered interior vertices, each split along a random diagonal, in
/// random orientation.
fn mesh(seed: u32, w: i32, h: i32, n: i32) -> Vec<[(i32, i32); 3]> {
    let mut s = seed | 1;
    let mut rnd = |m: i32| {
        s ^= s << 13;
        s ^= s >> 17;
        s ^= s << 5;
        (s % (2 * m as u32 + 1)) as i32 - m
    };
    let (cw, ch) = (w * 256 / n, h * 256 / n);
    let mut grid = vec![(0, 0); ((n + 1) * (n + 1)) as usize];
    for j in 0..=n {
        for i in 0..=n {
            let (mut x, mut y) = (i * w * 256 / n, j * h * 256 / n);
            // Jitter inside the cell; the boundary stays the rectangle.
            if i > 0 && i < n {
                x += rnd(cw / 4 - 1);
            }
            if j > 0 && j < n {
                y += rnd(ch / 4 - 1);
            }
            grid[(j * (n + 1) + i) as usize] = (x, y);
        }
    }
    let mut tris = Vec::new();
    for j in 0..n {
        for i in 0..n {
            let v = |a: i32, b: i32| grid[((j + b) * (n + 1) + i + a) as usize];
            let (p00, p10, p01, p11) = (v(0, 0), v(1, 0), v(0, 1), v(1, 1));
            let pair = if rnd(1) > 0 { [[p00, p10, p11], [p00, p11, p01]] } else { [[p00, p10, p01], [p10, p11, p01]] };
            for mut t in pair {
                if rnd(1) > 0 {
                    t.swap(1, 2);
                }
                tris.push(t);
            }
        }
    }
    tris
}

fn render_mesh(
    mode: AntiAliasing,
    tris: &[[(i32, i32); 3]],
    w: i32,
    h: i32,
    counting: bool,
) -> (Vec<Rgba8888>, Vec<Rgba8888>) {
    let n = mode.samples() * (w * h) as usize;
    let (mut color, mut depth) = (vec![Rgba8888::BLACK; n], vec![0u16; n]);
    let resolved = {
        let mut target = target_of(&mut color, &mut depth, w, h, mode);
        let clip = PixelRect::new(0, 0, w, h).unwrap();
        let state = if counting {
            RasterState::new().with_depth(DepthState::DISABLED).with_blend(BlendMode::Additive)
        } else {
            RasterState::new().with_depth(DepthState::DISABLED)
        };
        let ink = if counting { Rgba8888::opaque(1, 1, 1) } else { Rgba8888::opaque(40, 180, 90) };
        for t in tris {
            let v = t.map(|(x, y)| WindowVertex::new(x, y, Depth(1 << 30), []));
            if let Some(s) = TriangleSetup::with_extent(v, [], CullMode::None, FrontFace::Ccw, &clip, mode.extent()) {
                target.draw_setup(&s, &SolidColor(ink), &state);
            }
        }
        let mut px = vec![Rgba8888::BLACK; (w * h) as usize];
        target.resolve(&mut ColorBuffer::new(&mut px, w as u32, h as u32).unwrap()).unwrap();
        px
    };
    (color, resolved)
}

proptest! {
    #![proptest_config(common::cases(24))]

    /// Every sample of every pixel is covered by exactly one triangle of a
    /// mesh sharing its edges (the mesh covers the whole target), with
    /// multisampling and supersampling alike; a flat-coloured mesh resolves
    /// to a flat image.
    #[test]
    fn meshes_cover_every_sample_exactly_once(seed in any::<u32>(), n in 2i32..9, tiny in any::<bool>()) {
        // Small cells make sliver triangles that cover samples but no pixel centre.
        let (w, h) = if tiny { (3, 2) } else { (23, 17) };
        let tris = mesh(seed, w, h, n);
        for mode in [AntiAliasing::MSAA_4X, AntiAliasing::MSAA_8X, AntiAliasing::SSAA_2X2, AntiAliasing::None] {
            let (samples, _) = render_mesh(mode, &tris, w, h, true);
            for (k, c) in samples.iter().enumerate() {
                prop_assert_eq!(c.r, 1, "{:?}: sample {} of pixel {} covered {} times", mode, k / (w * h) as usize, k % (w * h) as usize, c.r);
            }
            let (_, resolved) = render_mesh(mode, &tris, w, h, false);
            prop_assert!(resolved.iter().all(|&p| p == Rgba8888::opaque(40, 180, 90)), "{:?}: seams after resolve", mode);
        }
    }
}

/// Supersampling's sample planes hold exactly the coverage of rendering the
/// same snapped triangles, scaled by k, at k times the resolution.
#[test]
fn supersampling_covers_like_the_k_times_image() {
    let (w, h) = (21, 15);
    let tris = mesh(0xC0FFEE, w, h, 5);
    for (mode, k) in [(AntiAliasing::SSAA_2X2, 2), (AntiAliasing::SSAA_4X4, 4)] {
        let (samples, _) = render_mesh(mode, &tris[..17], w, h, true);
        let (hw, hh) = (w * k, h * k);
        let mut hi = vec![Rgba8888::BLACK; (hw * hh) as usize];
        let mut fb = Framebuffer::color_only(ColorBuffer::new(&mut hi, hw as u32, hh as u32).unwrap());
        let state = RasterState::new().with_blend(BlendMode::Additive);
        for t in &tris[..17] {
            let v = t.map(|(x, y)| WindowVertex::new(x * k, y * k, Depth(1 << 30), []));
            fixel::raster::draw_triangle(&mut fb, v, &SolidColor(Rgba8888::opaque(1, 1, 1)), &state);
        }
        for y in 0..hh {
            for x in 0..hw {
                let s = ((y % k) * k + x % k) as usize;
                let p = ((y / k) * w + x / k) as usize;
                let plane = samples[s * (w * h) as usize + p];
                assert_eq!(plane.r, hi[(y * hw + x) as usize].r, "k = {k}, hi-res pixel ({x}, {y})");
            }
        }
        assert!(samples.iter().any(|c| c.r == 1) && samples.iter().any(|c| c.r == 0));
    }
}

#[test]
fn pixel_channels_are_public_for_custom_filters() {
    assert_eq!(<Rgb565 as PixelChannels>::MAX, [31, 63, 31, 0]);
}

/// Fully covered pixels are shaded at their centre: on the fill scene the
/// multisampled image equals the single-sample one away from the two
/// triangles' shared diagonal.
#[test]
fn interior_pixels_match_the_single_sample_image() {
    let (w, h) = (64u32, 48u32);
    let mut images = Vec::new();
    for mode in [AntiAliasing::None, AntiAliasing::MSAA_4X] {
        let n = mode.samples() * (w * h) as usize;
        let (mut color, mut depth) = (vec![Rgba8888::BLACK; n], vec![0u16; n]);
        let mut target =
            AaFramebuffer::new(&mut color, &mut depth, PixelRect::new(0, 0, w as i32, h as i32).unwrap(), mode)
                .unwrap();
        target.clear(Rgba8888::BLACK);
        fixel::scenes::bench::draw_fill::<Rgba8888, _>(&mut target).unwrap();
        let mut out = vec![Rgba8888::BLACK; (w * h) as usize];
        target.resolve(&mut ColorBuffer::new(&mut out, w, h).unwrap()).unwrap();
        images.push(out);
    }
    let (mut same, mut differ) = (0, 0);
    for y in 0..h as i32 {
        for x in 0..w as i32 {
            // The diagonal from (0, h) to (w, 0): keep two pixels away.
            let d = (x as f64 / w as f64 + y as f64 / h as f64 - 1.0).abs() * w as f64;
            if d < 2.0 {
                continue;
            }
            let k = (y * w as i32 + x) as usize;
            if images[0][k] == images[1][k] {
                same += 1
            } else {
                differ += 1
            }
        }
    }
    assert_eq!(differ, 0, "{differ} interior pixels differ ({same} equal)");
}
