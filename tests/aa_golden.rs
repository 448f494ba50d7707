//! Golden images of anti-aliasing (bit-exact; see tests/common for how to
//! bless them), and the measured edge error of each mode.

mod common;

use common::{check_golden, to_rgba};
use fixel::antialias::line::{self, LineStyle};
use fixel::antialias::{AaFramebuffer, AntiAliasing, ResolveFilter, Supersample, SupersampleGrid};
use fixel::band::DrawSink;
use fixel::prelude::*;
use fixel::raster;
use fixel::scenes::bench;
use fixel::scenes::shapes::{CUBE_CORNERS, CUBE_EDGES};
use fixel::setup::TriangleSetup;

const BG: Rgba8888 = Rgba8888::opaque(0x20, 0x20, 0x20);

/// A triangle in pixel coordinates with a colour per vertex.
type Tri = [(f32, f32, [f32; 3]); 3];

/// The lecture's "straight boundary": one long thin triangle at a shallow
/// slant, in a 64 x 48 panel.
fn slanted(color: [f32; 3]) -> Vec<Tri> {
    vec![[(2.3, 6.6, color), (61.7, 27.4, color), (60.2, 33.9, color)]]
}

/// A star of twelve thin triangles around (32, 32) in a 64 x 64 panel.
fn star(colored: bool) -> Vec<Tri> {
    (0..12)
        .map(|k| {
            let a = (k as f32 * 30.0 + 7.0).to_radians();
            let (d, p) = ((a.cos(), a.sin()), (-a.sin(), a.cos()));
            let tip = if !colored {
                [1.0; 3]
            } else if k % 2 == 0 {
                [1.0, 0.35, 0.2]
            } else {
                [0.25, 0.55, 1.0]
            };
            let mid = if colored { [1.0, 0.95, 0.6] } else { [1.0; 3] };
            let r = if k % 2 == 0 { 30.0 } else { 21.0 };
            [
                (32.0 + 1.7 * p.0, 32.0 + 1.7 * p.1, mid),
                (32.0 + r * d.0, 32.0 + r * d.1, tip),
                (32.0 - 1.7 * p.0, 32.0 - 1.7 * p.1, mid),
            ]
        })
        .collect()
}

/// Renders `tris` into a `w x h` image with `mode`, painter's order.
fn render(mode: AntiAliasing, tris: &[Tri], w: u32, h: u32, clear: Rgba8888) -> Vec<Rgba8888> {
    let n = mode.samples() * (w * h) as usize;
    let (mut color, mut depth) = (vec![clear; n], vec![0u16; n]);
    let rect = PixelRect::new(0, 0, w as i32, h as i32).unwrap();
    let mut target = AaFramebuffer::new(&mut color, &mut depth, rect, mode).unwrap();
    target.clear(clear);
    let state = RasterState::new().with_depth(DepthState::DISABLED);
    let shader = VertexColor::<Rgba8888>::new();
    for t in tris {
        let v = t.map(|(x, y, c)| {
            raster::prepared(&shader, WindowVertex::from_pixels(fx(x), fx(y), Depth(1 << 31), c.map(fx)))
        });
        if let Some(s) =
            TriangleSetup::with_extent(v, v[2].varyings, CullMode::None, FrontFace::Ccw, &rect, mode.extent())
        {
            target.draw_setup(&s, &shader, &state);
        }
    }
    let mut out = vec![clear; (w * h) as usize];
    target.resolve(&mut ColorBuffer::new(&mut out, w, h).unwrap()).unwrap();
    out
}

/// A composite image: panels pasted at positions, and zoomed crops.
struct Canvas {
    w: u32,
    px: Vec<Rgba8888>,
}

impl Canvas {
    fn new(w: u32, h: u32) -> Self {
        Self { w, px: vec![Rgba8888::BLACK; (w * h) as usize] }
    }

    /// Pastes `img` (`iw` wide) at `(x0, y0)`, cropped to `crop` (x, y, w, h)
    /// and magnified `zoom` times.
    fn paste(&mut self, img: &[Rgba8888], iw: u32, crop: (u32, u32, u32, u32), zoom: u32, x0: u32, y0: u32) {
        let (cx, cy, cw, ch) = crop;
        for y in 0..ch * zoom {
            for x in 0..cw * zoom {
                let s = img[((cy + y / zoom) * iw + cx + x / zoom) as usize];
                self.px[((y0 + y) * self.w + x0 + x) as usize] = s;
            }
        }
    }
}

const MODES: [AntiAliasing; 5] = [
    AntiAliasing::None,
    AntiAliasing::SSAA_2X2,
    AntiAliasing::SSAA_4X4,
    AntiAliasing::MSAA_4X,
    AntiAliasing::POST_FILTER,
];

/// Columns: no anti-aliasing, 2 x 2 and 4 x 4 supersampling (box), 4x
/// multisampling, the weighted 3 x 3 post-filter. Rows: the slanted
/// triangle, a 4x zoom of part of it, the star, a 4x zoom of part of it.
#[test]
fn straight_boundaries_in_every_mode() {
    let mut canvas = Canvas::new(320, 224);
    for (col, mode) in MODES.iter().enumerate() {
        let x0 = col as u32 * 64;
        let tri = render(*mode, &slanted([1.0; 3]), 64, 48, BG);
        canvas.paste(&tri, 64, (0, 0, 64, 48), 1, x0, 0);
        canvas.paste(&tri, 64, (34, 16, 16, 12), 4, x0, 48);
        let s = render(*mode, &star(true), 64, 64, BG);
        canvas.paste(&s, 64, (0, 0, 64, 64), 1, x0, 96);
        canvas.paste(&s, 64, (38, 18, 16, 16), 4, x0, 160);
    }
    check_golden("aa_straight_boundaries", 320, 224, &to_rgba(&canvas.px));
}

/// The exact area of pixel `(i, j)` covered by triangle `t` (f64 polygon
/// clipping, independent of fixel).
fn pixel_area(t: &[(f64, f64); 3], i: i32, j: i32) -> f64 {
    let mut poly: Vec<(f64, f64)> = t.to_vec();
    let (x0, y0, x1, y1) = (i as f64, j as f64, i as f64 + 1.0, j as f64 + 1.0);
    // Clip against x >= x0, x <= x1, y >= y0, y <= y1.
    let planes: [(f64, f64, f64); 4] = [(1.0, 0.0, -x0), (-1.0, 0.0, x1), (0.0, 1.0, -y0), (0.0, -1.0, y1)];
    for (a, b, c) in planes {
        let inside = |p: &(f64, f64)| a * p.0 + b * p.1 + c >= 0.0;
        let mut out = Vec::new();
        for k in 0..poly.len() {
            let (p, q) = (poly[k], poly[(k + 1) % poly.len()]);
            if inside(&p) {
                out.push(p);
            }
            if inside(&p) != inside(&q) {
                let (fp, fq) = (a * p.0 + b * p.1 + c, a * q.0 + b * q.1 + c);
                let s = fp / (fp - fq);
                out.push((p.0 + s * (q.0 - p.0), p.1 + s * (q.1 - p.1)));
            }
        }
        poly = out;
        if poly.is_empty() {
            return 0.0;
        }
    }
    let mut area = 0.0;
    for k in 0..poly.len() {
        let (p, q) = (poly[k], poly[(k + 1) % poly.len()]);
        area += p.0 * q.1 - q.0 * p.1;
    }
    (area / 2.0).abs()
}

/// Half-planes through a 48 x 48 panel at 60 angles from 0 to 177
/// degrees: each a big triangle with one edge through the panel (at a
/// fractional offset from its centre), the rest far outside.
fn edges_at_all_angles() -> Vec<Vec<Tri>> {
    (0..60)
        .map(|k| {
            let a = (k as f32 * 3.0 + 0.7).to_radians();
            let (d, n) = ((a.cos(), a.sin()), (-a.sin(), a.cos()));
            let (cx, cy) = (24.0 + 0.37 * n.0, 24.0 + 0.37 * n.1);
            let w = [1.0; 3];
            vec![[
                (cx - 60.0 * d.0, cy - 60.0 * d.1, w),
                (cx + 60.0 * d.0, cy + 60.0 * d.1, w),
                (cx + 60.0 * n.0, cy + 60.0 * n.1, w),
            ]]
        })
        .collect()
}

/// Mean and largest error, in 8-bit levels, of a mode's white-on-black
/// rendering of `shapes` against the exact pixel areas, over the pixels
/// their edges cross (0 < area < 1; the star's crowded centre left out).
fn edge_error(mode: AntiAliasing, shapes: &[(Vec<Tri>, u32, u32)]) -> (f64, f64) {
    let (mut sum, mut max, mut count) = (0.0f64, 0.0f64, 0u32);
    for (tris, w, h) in shapes {
        let img = render(mode, tris, *w, *h, Rgba8888::BLACK);
        for j in 0..*h as i32 {
            for i in 0..*w as i32 {
                let exact: f64 = tris
                    .iter()
                    .map(|t| pixel_area(&t.map(|(x, y, _)| (x as f64, y as f64)), i, j))
                    .sum::<f64>()
                    .min(1.0);
                let star_centre = *h == 64 && (i - 32).abs() < 4 && (j - 32).abs() < 4;
                if exact <= 0.0 || exact >= 1.0 || star_centre {
                    continue;
                }
                let e = (img[(j * *w as i32 + i) as usize].r as f64 - exact * 255.0).abs();
                sum += e;
                max = max.max(e);
                count += 1;
            }
        }
    }
    (sum / count as f64, max)
}

/// Each mode's edge error against the exact area coverage, printed (run
/// with `--nocapture`): over edges at 60 angles, over those within 10
/// degrees of an axis, and over the slanted triangle and the star.
///
/// Over all angles 4x multisampling is within 10% of 2 x 2 supersampling
/// (4 samples as well), and clearly better near the axes, where jaggies
/// show most: the rotated grid puts its 4 samples on 4 rows and 4 columns.
/// Its weak direction is 26.6 degrees, where pairs of samples line up (the
/// slanted triangle's edges are close to it). An f64 model of the two
/// patterns gives the same ratios: 17.8 vs 17.1 levels on average, 15.6 vs
/// 25.4 near the axes, per partly covered pixel.
#[test]
fn edge_error_against_exact_coverage() {
    let edges = edges_at_all_angles();
    let all: Vec<(Vec<Tri>, u32, u32)> = edges.iter().map(|t| (t.clone(), 48, 48)).collect();
    // Angles 0.7 + 3k degrees: within 10 of 0, 90 or 180.
    let near_axes: Vec<(Vec<Tri>, u32, u32)> = all
        .iter()
        .enumerate()
        .filter(|(k, _)| *k <= 3 || (27..=33).contains(k) || *k >= 57)
        .map(|(_, t)| t.clone())
        .collect();
    let shapes = [(slanted([1.0; 3]), 64u32, 48u32), (star(false), 64, 64)];
    let modes = [
        ("none", AntiAliasing::None),
        ("post-filter 3x3", AntiAliasing::POST_FILTER),
        ("SSAA 2x2 box", AntiAliasing::SSAA_2X2),
        ("SSAA 2x2 tent", AntiAliasing::Supersample(Supersample::new(SupersampleGrid::X2, ResolveFilter::Tent))),
        ("MSAA 4x", AntiAliasing::MSAA_4X),
        ("MSAA 8x", AntiAliasing::MSAA_8X),
        ("SSAA 4x4 box", AntiAliasing::SSAA_4X4),
    ];
    println!("edge error against the exact coverage, 8-bit levels: mean / largest");
    println!("  {:<16} {:>15} {:>15} {:>15}", "mode", "60 angles", "near the axes", "slanted + star");
    let (mut all_mean, mut axes_mean) = (std::collections::HashMap::new(), std::collections::HashMap::new());
    for (name, mode) in modes {
        let (a, a_max) = edge_error(mode, &all);
        let (h, h_max) = edge_error(mode, &near_axes);
        let (b, b_max) = edge_error(mode, &shapes);
        println!("  {name:<16} {a:7.1} / {a_max:5.1} {h:7.1} / {h_max:5.1} {b:7.1} / {b_max:5.1}");
        all_mean.insert(name, a);
        axes_mean.insert(name, h);
    }
    assert!(all_mean["MSAA 4x"] <= all_mean["SSAA 2x2 box"] * 1.1);
    assert!(axes_mean["MSAA 4x"] < axes_mean["SSAA 2x2 box"] * 0.8);
    assert!(all_mean["MSAA 8x"] < all_mean["MSAA 4x"] && all_mean["SSAA 4x4 box"] < all_mean["MSAA 8x"]);
    assert!(all_mean["SSAA 2x2 box"] < all_mean["post-filter 3x3"] && all_mean["post-filter 3x3"] < all_mean["none"]);
}

/// The benchmark sphere (the gouraud-mesh scene) with 4x multisampling.
#[test]
fn sphere_with_4x_multisampling() {
    let (w, h) = (320u32, 240u32);
    let mode = AntiAliasing::MSAA_4X;
    let n = mode.samples() * (w * h) as usize;
    let (mut color, mut depth) = (vec![BG; n], vec![0u16; n]);
    let rect = PixelRect::new(0, 0, w as i32, h as i32).unwrap();
    let mut target = AaFramebuffer::new(&mut color, &mut depth, rect, mode).unwrap();
    target.clear(Rgba8888::from_color(bench::CLEAR));
    let stats = bench::draw_gouraud_mesh::<Rgba8888, _, 64>(&mut target, w, h, &mut VertexCache::new()).unwrap();
    // Shaded once per pixel and triangle: the 25,709 pixels of the
    // single-sample image, plus the pixels on the silhouette whose centre
    // lies outside, plus a second shade of the pixels that two triangles'
    // shared edge crosses (about 1 in 4 of this small-triangle mesh).
    assert!(stats.fragments > 25_709 && stats.fragments < 25_709 * 13 / 10, "{}", stats.fragments);
    let mut out = vec![BG; (w * h) as usize];
    target.resolve(&mut ColorBuffer::new(&mut out, w, h).unwrap()).unwrap();
    check_golden("aa_sphere_msaa4", w, h, &to_rgba(&out));
}

/// The wireframe cube in four ways, side by side: Bresenham lines
/// (aliased), the same lines drawn at 4 x 4 the resolution and box-resolved
/// (the lecture's point: supersampling does not help line drawings), Wu
/// lines, and 2.5-pixel wide anti-aliased lines.
#[test]
fn wireframe_cube_aliased_and_smooth() {
    let (w, h) = (80u32, 80u32);
    let mvp = |w: u32, h: u32| {
        let proj =
            Mat4::try_perspective_rh_gl(Angle::from_degrees(fx(40.0)), aspect_ratio(w, h), fx(0.1), fx(100.0)).unwrap();
        let view = Mat4::from_translation(Vec3::from_f32(0.0, 0.0, -5.6));
        proj * view * Mat4::from_rotation_x(fx(0.45)) * Mat4::from_rotation_y(fx(0.6))
    };
    let corners = |w: u32, h: u32| CUBE_CORNERS.map(|p| ClipVertex::<0>::new(mvp(w, h).transform_point(p), []));
    let ink = Rgba8888::opaque(0xF0, 0xF0, 0xF0);
    let pipeline =
        Pipeline::new(PassThrough, SolidColor(ink)).with_state(RasterState::new().with_depth(DepthState::DISABLED));
    let edges = CUBE_EDGES.as_flattened();
    let panel = |style: LineStyle| {
        let mut px = vec![BG; (w * h) as usize];
        let mut fb = Framebuffer::color_only(ColorBuffer::new(&mut px, w, h).unwrap());
        line::draw_lines_indexed(&pipeline, &mut fb, &corners(w, h), edges, LineTopology::Lines, style).unwrap();
        px
    };
    let aliased = panel(LineStyle::Aliased);
    let smooth = panel(LineStyle::Smooth);
    let wide = panel(LineStyle::Wide(fx(2.5)));
    // Aliased lines at 4 x 4 the resolution, box-resolved.
    let mut hi = vec![BG; (16 * w * h) as usize];
    let mut fb = Framebuffer::color_only(ColorBuffer::new(&mut hi, 4 * w, 4 * h).unwrap());
    pipeline.draw_lines_indexed(&mut fb, &corners(4 * w, 4 * h), edges, LineTopology::Lines).unwrap();
    let mut supersampled = vec![BG; (w * h) as usize];
    Supersample::new(SupersampleGrid::X4, ResolveFilter::Box)
        .resolve_image(&fb.color, &mut ColorBuffer::new(&mut supersampled, w, h).unwrap())
        .unwrap();
    let mut canvas = Canvas::new(4 * w, 2 * h);
    for (k, img) in [&aliased, &supersampled, &smooth, &wide].iter().enumerate() {
        canvas.paste(img, w, (0, 0, w, h), 1, k as u32 * w, 0);
        canvas.paste(img, w, (44, 8, 20, 20), 4, k as u32 * w, h);
    }
    check_golden("aa_wireframe_cube", 4 * w, 2 * h, &to_rgba(&canvas.px));
}

#[test]
fn drawing_into_the_target_through_draw_sink_matches_draw_setup() {
    // The DrawSink path (geometry through the pipeline) sets triangles up
    // for the mode's sample extent: a sliver between pixel centres still
    // reaches the samples.
    let mode = AntiAliasing::MSAA_4X;
    let (mut color, mut depth) = (vec![Rgba8888::BLACK; 4 * 64], vec![0u16; 4 * 64]);
    let mut target = AaFramebuffer::new(&mut color, &mut depth, PixelRect::new(0, 0, 8, 8).unwrap(), mode).unwrap();
    target.clear(Rgba8888::BLACK);
    // x from 3.55 to 3.95 pixels (no centre), y from 1 to 7.
    let to_clip = |x: f32, y: f32| ClipVertex::from_vec4(Vec4::from_f32(x / 4.0 - 1.0, 1.0 - y / 4.0, 0.0, 1.0), []);
    let sliver = [to_clip(3.55, 1.0), to_clip(3.95, 7.0), to_clip(3.7, 7.0)];
    let stats =
        target.draw(&Pipeline::new(PassThrough, SolidColor(Rgba8888::WHITE)), &sliver, Topology::TriangleList).unwrap();
    assert_eq!(stats.triangles_rasterized, 1);
    // Of pixel column 3 (samples at x = 3.375, 3.875, 3.125, 3.625), the
    // sample at 3.625 (y = j + 0.875) lies between the sliver's edges
    // x = 3.55 + (y - 1) / 40 and x = 3.55 + (y - 1) / 15 for rows 2 and 3,
    // the one at 3.875 (y = j + 0.375) for row 6: three samples.
    let covered = (0..4)
        .flat_map(|s| (0..8).map(move |y| (s, y)))
        .filter(|&(s, y)| target.samples().sample(s, 3, y) == Some(Rgba8888::WHITE));
    assert_eq!(covered.collect::<Vec<_>>(), [(1, 6), (3, 2), (3, 3)]);
    assert_eq!(stats.fragments, 3);
}
