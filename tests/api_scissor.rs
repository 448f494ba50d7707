//! The scissor rectangle (lecture 5): triangles, lines and points drawn
//! through the rasterizer and the pipeline write exactly the pixels inside
//! it that they would write without it, and nothing outside.

use fixel::prelude::*;
use fixel::raster::{draw_line, draw_point, draw_triangle};

const W: u32 = 24;
const H: u32 = 18;

/// One way of drawing into a framebuffer under a state.
type Draw<'d> = &'d dyn Fn(&mut Framebuffer<'_, u8, u16>, &RasterState);

/// The pixels `draw` writes (1) into a cleared buffer under `state`.
fn written(state: &RasterState, draw: Draw<'_>) -> Vec<u8> {
    let mut color = vec![0u8; (W * H) as usize];
    let mut fb = Framebuffer::color_only(ColorBuffer::new(&mut color, W, H).unwrap());
    draw(&mut fb, state);
    color
}

#[test]
fn only_pixels_inside_the_scissor_are_written() {
    let px = |x: i32, y: i32| WindowVertex::<0>::new(x * 256 + 37, y * 256 + 91, Depth(1 << 31), []);
    let draws: [(&str, Draw<'_>); 4] = [
        ("triangle", &|fb, s| {
            draw_triangle(fb, [px(-3, -2), px(27, 4), px(5, 21)], &SolidColor(1u8), s);
        }),
        ("line", &|fb, s| {
            draw_line(fb, &px(-2, 16), &px(25, 1), &SolidColor(1u8), s);
        }),
        ("point", &|fb, s| {
            draw_point(fb, &px(7, 6), 9, &SolidColor(1u8), s);
        }),
        ("pipeline", &|fb, s| {
            let v = |x: f32, y: f32| ClipVertex::<0>::from_vec4(Vec4::from_f32(x, y, 0.0, 1.0), []);
            let quad = [v(-0.9, -0.8), v(0.95, -0.9), v(0.7, 0.9), v(-0.9, -0.8), v(0.7, 0.9), v(-0.8, 0.85)];
            Pipeline::new(PassThrough, SolidColor(1u8)).with_state(*s).draw(fb, &quad, Topology::TriangleList).unwrap();
        }),
    ];
    let scissor = PixelRect::new(5, 3, 17, 11).unwrap();
    for (name, draw) in draws {
        let full = written(&RasterState::new(), draw);
        let cut = written(&RasterState::new().with_scissor(Some(scissor)), draw);
        let mut inside = 0;
        for y in 0..H as i32 {
            for x in 0..W as i32 {
                let k = (y as u32 * W + x as u32) as usize;
                let expect = if scissor.contains(x, y) { full[k] } else { 0 };
                assert_eq!(cut[k], expect, "{name}: pixel ({x}, {y})");
                inside += (expect == 1) as u32;
            }
        }
        assert!(inside > 0, "{name}: the scissor should keep some pixels");
        assert!(full.iter().filter(|&&c| c == 1).count() as u32 > inside, "{name}: and cut some");
    }
}
