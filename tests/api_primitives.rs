//! The primitive types of lecture 5 through the pipeline: strip and fan
//! assembly against hand-worked index lists (with OpenGL's winding, checked
//! by back-face culling), points with a size, and every type in one golden
//! frame (`api_primitives`).

mod common;

use embedded_graphics::mono_font::{ascii::FONT_5X7, MonoTextStyle};
use embedded_graphics::prelude::{Point, Primitive as _};
use embedded_graphics::text::Text;
use embedded_graphics::Drawable;
use fixel::gl::{Immediate, Matrices, Primitive};
use fixel::prelude::*;

const W: u32 = 240;
const H: u32 = 180;

/// Positions in pixels (y down) with an RGB colour.
struct Pixels {
    mvp: Mat4,
}

impl VertexShader<3> for Pixels {
    type Input = (Vec3, [Fx; 3]);
    fn shade(&self, (p, c): &(Vec3, [Fx; 3])) -> ClipVertex<3> {
        ClipVertex::new(self.mvp.transform_point(*p), *c)
    }
}

fn pixel_mvp(w: u32, h: u32) -> Mat4 {
    let mut m = Matrices::<1, 1, 1>::new();
    m.load_pixel_ortho(w, h).unwrap();
    m.model_view_projection()
}

fn v(x: f32, y: f32, c: [f32; 3]) -> (Vec3, [Fx; 3]) {
    (Vec3::from_f32(x, y, 0.0), c.map(fx))
}

fn pipeline(w: u32, h: u32) -> Pipeline<Pixels, VertexColor<Rgb888>> {
    Pipeline::new(Pixels { mvp: pixel_mvp(w, h) }, VertexColor::new())
        .with_state(RasterState::new().with_cull(CullMode::Back).with_depth(DepthState::DISABLED))
}

/// A vertex table whose entries, taken in the order `strip`, run top,
/// bottom, top, bottom... left to right: a strip that faces the viewer.
fn zigzag(strip: &[usize], len: usize, x0: f32, y0: f32) -> Vec<(Vec3, [Fx; 3])> {
    let mut table = vec![v(0.0, 0.0, [0.0, 0.0, 0.0]); len];
    for (k, &i) in strip.iter().enumerate() {
        let c = [k as f32 / 5.0, 1.0 - k as f32 / 5.0, 0.5];
        table[i] = v(x0 + 8.0 * k as f32, y0 + if k % 2 == 0 { 0.0 } else { 20.0 }, c);
    }
    table
}

fn render(draw: impl FnOnce(&mut Framebuffer<'_, Rgb888, u16>) -> DrawStats) -> (Vec<Rgb888>, DrawStats) {
    let mut color = vec![Rgb888::BLACK; 64 * 32];
    let mut fb = Framebuffer::color_only(ColorBuffer::new(&mut color, 64, 32).unwrap());
    let stats = draw(&mut fb);
    (color, stats)
}

#[test]
fn strips_and_fans_equal_their_hand_worked_triangle_lists() {
    // Strip 7 3 9 1 4 8: triangles (7 3 9), (9 3 1) reversed, (9 1 4),
    // (4 1 8) reversed — every one keeps the first one's winding.
    let strip = [7u8, 3, 9, 1, 4, 8];
    let strip_by_hand = [7u8, 3, 9, 9, 3, 1, 9, 1, 4, 4, 1, 8];
    let t = Topology::TriangleStrip;
    let assembled: Vec<[u8; 3]> = (0..t.triangle_count(6)).map(|n| t.triangle(n).map(|k| strip[k])).collect();
    assert_eq!(assembled.concat(), strip_by_hand);
    // Fan 5 0 2 6 1: (5 0 2), (5 2 6), (5 6 1).
    let fan = [5u8, 0, 2, 6, 1];
    let fan_by_hand = [5u8, 0, 2, 5, 2, 6, 5, 6, 1];
    let f = Topology::TriangleFan;
    let assembled: Vec<[u8; 3]> = (0..f.triangle_count(5)).map(|n| f.triangle(n).map(|k| fan[k])).collect();
    assert_eq!(assembled.concat(), fan_by_hand);

    // Through the pipeline with back faces culled: the strip draws exactly
    // the pixels of its hand-worked list, all four triangles front facing.
    let table = zigzag(&strip.map(usize::from), 10, 4.0, 4.0);
    let p = pipeline(64, 32);
    let (a, sa) = render(|fb| p.draw_indexed(fb, &table, &strip, Topology::TriangleStrip).unwrap());
    let (b, sb) = render(|fb| p.draw_indexed(fb, &table, &strip_by_hand, Topology::TriangleList).unwrap());
    assert_eq!((sa.triangles_rasterized, sb.triangles_rasterized), (4, 4));
    assert_eq!(sa.fragments, sb.fragments);
    assert!(a == b && sa.fragments > 200);
    // Reversing the strip's winding culls all of it.
    let reversed = [3u8, 7, 1, 9, 8, 4];
    let (_, sr) = render(|fb| p.draw_indexed(fb, &table, &reversed, Topology::TriangleStrip).unwrap());
    assert_eq!((sr.primitives, sr.triangles_rasterized), (4, 0));

    // A fan around a centre vertex, counter-clockwise on screen.
    let mut ring = vec![v(32.0, 16.0, [1.0, 1.0, 1.0]); 7];
    for (k, i) in [0usize, 2, 6, 1].iter().enumerate() {
        let a = k as f32 * 1.2;
        ring[*i] = v(32.0 + 14.0 * a.cos(), 16.0 - 14.0 * a.sin(), [0.2, 0.6, 1.0]);
    }
    ring[5] = v(32.0, 16.0, [1.0, 1.0, 1.0]);
    let (a, sa) = render(|fb| p.draw_indexed(fb, &ring, &fan, Topology::TriangleFan).unwrap());
    let (b, sb) = render(|fb| p.draw_indexed(fb, &ring, &fan_by_hand, Topology::TriangleList).unwrap());
    assert_eq!((sa.triangles_rasterized, a == b, sa.fragments), (3, true, sb.fragments));
}

#[test]
fn points_cover_size_squared_pixels_and_are_clipped_by_the_viewport() {
    let p = pipeline(64, 32);
    for size in 1..=6u32 {
        let pts = [v(20.3, 10.7, [1.0, 1.0, 1.0]), v(40.5, 20.5, [1.0, 0.0, 0.0])];
        let (_, s) = render(|fb| p.draw_points(fb, &pts, size).unwrap());
        assert_eq!((s.primitives, s.fragments), (2, 2 * size * size), "size {size}");
    }
    // Half of a size-4 point at the left edge is drawn; one outside the
    // guard band is rejected; indices are checked.
    let edge = [v(0.0, 10.0, [1.0, 1.0, 1.0]), v(-1000.0, 10.0, [1.0, 1.0, 1.0])];
    let (px, s) = render(|fb| p.draw_points(fb, &edge, 4).unwrap());
    assert_eq!((s.fragments, s.rejected), (8, 1));
    assert_eq!(px[8 * 64], Rgb888::WHITE);
    let (_, s) = render(|fb| p.draw_points_indexed(fb, &edge, &[0u8, 0, 0], 1).unwrap());
    assert_eq!(s.fragments, 3);
    let mut color = vec![Rgb888::BLACK; 4];
    let mut fb = Framebuffer::color_only(ColorBuffer::new(&mut color, 2, 2).unwrap());
    assert_eq!(
        p.draw_points_indexed(&mut fb, &edge, &[2u8], 1).err(),
        Some(Error::IndexOutOfBounds { index: 2, len: 2 })
    );
}

/// Every primitive type in one frame, one cell each (labelled).
fn all_primitives() -> Vec<u8> {
    let mut color = vec![Rgb888::new(12, 14, 20); (W * H) as usize];
    let mut fb = Framebuffer::color_only(ColorBuffer::new(&mut color, W, H).unwrap());
    let p = pipeline(W, H);
    let cell = |i: usize, j: usize| (i as f32 * 60.0, j as f32 * 60.0);
    let hsv = |k: usize, n: usize| {
        let h = k as f32 / n as f32 * 6.0;
        let f = |o: f32| ((h + o) % 6.0 - 3.0).abs().clamp(1.0, 2.0) - 1.0;
        [1.0 - f(0.0), 1.0 - f(4.0), 1.0 - f(2.0)]
    };
    let ring = |cx: f32, cy: f32, r: f32, n: usize, start: usize| -> Vec<(Vec3, [Fx; 3])> {
        (0..n)
            .map(|k| {
                let a = (k + start) as f32 * core::f32::consts::TAU / n as f32;
                v(cx + r * a.cos(), cy - r * a.sin(), hsv(k, n))
            })
            .collect()
    };
    let mut labels: Vec<(&str, (f32, f32))> = Vec::new();

    // Row 0: points of sizes 1..6, lines, a line strip, a line loop.
    let (x, y) = cell(0, 0);
    let pts: Vec<_> = (0..6).map(|k| v(x + 6.0 + 9.0 * k as f32 + 0.5, y + 22.5, hsv(k, 6))).collect();
    for (k, pt) in pts.iter().enumerate() {
        p.draw_points(&mut fb, core::slice::from_ref(pt), k as u32 + 1).unwrap();
    }
    let idx: Vec<u8> = (0..6).collect();
    let below: Vec<_> = pts.iter().map(|(q, c)| (*q + Vec3::from_f32(0.0, 14.0, 0.0), *c)).collect();
    p.draw_points_indexed(&mut fb, &below, &idx[..], 3).unwrap();
    labels.push(("POINTS", (x, y)));
    let (x, y) = cell(1, 0);
    let segs = [
        v(x + 6.0, y + 6.0, [1.0, 0.3, 0.3]),
        v(x + 54.0, y + 14.0, [1.0, 1.0, 0.3]),
        v(x + 6.0, y + 20.0, [0.3, 1.0, 0.3]),
        v(x + 30.0, y + 44.0, [0.3, 1.0, 1.0]),
        v(x + 54.0, y + 24.0, [0.3, 0.3, 1.0]),
        v(x + 40.0, y + 46.0, [1.0, 0.3, 1.0]),
    ];
    p.draw_lines(&mut fb, &segs, LineTopology::Lines).unwrap();
    labels.push(("LINES", (x, y)));
    let (x, y) = cell(2, 0);
    let zig: Vec<_> =
        (0..7).map(|k| v(x + 6.0 + 8.0 * k as f32, y + if k % 2 == 0 { 8.0 } else { 42.0 }, hsv(k, 7))).collect();
    p.draw_lines(&mut fb, &zig, LineTopology::LineStrip).unwrap();
    labels.push(("STRIP", (x, y)));
    let (x, y) = cell(3, 0);
    p.draw_lines(&mut fb, &ring(x + 30.0, y + 25.0, 20.0, 5, 0), LineTopology::LineLoop).unwrap();
    labels.push(("LOOP", (x, y)));

    // Row 1: triangles, a strip, a fan, an indexed strip over a grid.
    let (x, y) = cell(0, 1);
    let tris = [
        v(x + 6.0, y + 6.0, [1.0, 0.0, 0.0]),
        v(x + 6.0, y + 40.0, [0.0, 1.0, 0.0]),
        v(x + 34.0, y + 22.0, [0.0, 0.0, 1.0]),
        v(x + 30.0, y + 44.0, [1.0, 1.0, 0.0]),
        v(x + 54.0, y + 44.0, [0.0, 1.0, 1.0]),
        v(x + 54.0, y + 8.0, [1.0, 0.0, 1.0]),
    ];
    p.draw(&mut fb, &tris, Topology::TriangleList).unwrap();
    labels.push(("TRIS", (x, y)));
    let (x, y) = cell(1, 1);
    let band: Vec<_> = (0..8)
        .map(|k| v(x + 4.0 + 7.4 * k as f32, y + 8.0 + if k % 2 == 0 { 0.0 } else { 30.0 } + k as f32, hsv(k, 8)))
        .collect();
    p.draw(&mut fb, &band, Topology::TriangleStrip).unwrap();
    labels.push(("T-STRIP", (x, y)));
    let (x, y) = cell(2, 1);
    let mut fan = vec![v(x + 30.0, y + 25.0, [1.0, 1.0, 1.0])];
    fan.extend(ring(x + 30.0, y + 25.0, 21.0, 9, 0));
    fan.push(fan[1]);
    p.draw(&mut fb, &fan, Topology::TriangleFan).unwrap();
    labels.push(("T-FAN", (x, y)));
    let (x, y) = cell(3, 1);
    // A 4 x 2 grid of vertices; the strip visits columns top, bottom.
    let grid: Vec<_> = (0..8)
        .map(|k| {
            let (i, j) = (k % 4, k / 4);
            v(x + 6.0 + 16.0 * i as f32, y + 8.0 + 34.0 * j as f32, hsv(k, 8))
        })
        .collect();
    p.draw_indexed(&mut fb, &grid, &[0u16, 4, 1, 5, 2, 6, 3, 7], Topology::TriangleStrip).unwrap();
    labels.push(("IDX STRIP", (x, y)));

    // Row 2: an indexed fan, indexed lines (a wireframe), immediate-mode
    // quads and a quad strip, an immediate-mode polygon.
    let (x, y) = cell(0, 2);
    let hexagon = ring(x + 30.0, y + 25.0, 21.0, 6, 0);
    p.draw_indexed(&mut fb, &hexagon, &[0u8, 1, 2, 3, 4, 5], Topology::TriangleFan).unwrap();
    labels.push(("IDX FAN", (x, y)));
    let (x, y) = cell(1, 2);
    let star = ring(x + 30.0, y + 25.0, 21.0, 5, 0);
    p.draw_lines_indexed(&mut fb, &star, &[0u8, 2, 2, 4, 4, 1, 1, 3, 3, 0], LineTopology::Lines).unwrap();
    labels.push(("IDX LINES", (x, y)));
    let mut gl = Immediate::<16>::new();
    gl.matrices.load_pixel_ortho(W, H).unwrap();
    gl.state = RasterState::new().with_cull(CullMode::Back).with_depth(DepthState::DISABLED);
    let (x, y) = cell(2, 2);
    gl.begin(Primitive::Quads);
    for (k, (qx, qy)) in [(6.0, 6.0), (32.0, 6.0), (6.0, 26.0), (32.0, 26.0)].iter().enumerate() {
        let c = hsv(k, 4);
        gl.color3f(c[0], c[1], c[2]).vertex2f(x + qx, y + qy).vertex2f(x + qx, y + qy + 16.0);
        gl.color3f(1.0, 1.0, 1.0).vertex2f(x + qx + 20.0, y + qy + 16.0).vertex2f(x + qx + 20.0, y + qy);
    }
    gl.end(&mut fb).unwrap();
    gl.begin(Primitive::QuadStrip);
    for k in 0..5 {
        let c = hsv(k, 5);
        gl.color3f(c[0], c[1], c[2])
            .vertex2f(x + 6.0 + 11.5 * k as f32, y + 44.0)
            .vertex2f(x + 6.0 + 11.5 * k as f32, y + 50.0);
    }
    gl.end(&mut fb).unwrap();
    labels.push(("QUADS", (x, y)));
    let (x, y) = cell(3, 2);
    gl.begin(Primitive::Polygon);
    for (vx, vy, c) in ring(x + 30.0, y + 25.0, 21.0, 7, 0).iter().map(|(q, c)| (q.x, q.y, *c)) {
        gl.color([c[0], c[1], c[2], Fx::ONE]).vertex(Vec3::new(vx, vy, Fx::ZERO));
    }
    gl.end(&mut fb).unwrap();
    labels.push(("POLYGON", (x, y)));

    let style = MonoTextStyle::new(&FONT_5X7, Rgb888::new(200, 200, 200));
    for (text, (x, y)) in labels {
        Text::new(text, Point::new(x as i32 + 3, y as i32 + 57), style).draw(&mut fb.color).unwrap();
    }
    let grid_style = embedded_graphics::primitives::PrimitiveStyle::with_stroke(Rgb888::new(40, 44, 56), 1);
    for i in 1..4 {
        embedded_graphics::primitives::Line::new(Point::new(i * 60, 0), Point::new(i * 60, H as i32))
            .into_styled(grid_style)
            .draw(&mut fb.color)
            .unwrap();
    }
    for j in 1..3 {
        embedded_graphics::primitives::Line::new(Point::new(0, j * 60), Point::new(W as i32, j * 60))
            .into_styled(grid_style)
            .draw(&mut fb.color)
            .unwrap();
    }
    common::to_rgba(&color)
}

#[test]
fn every_primitive_type_in_one_frame() {
    common::check_golden("api_primitives", W, H, &all_primitives());
}
