//! Golden images of the core pipeline (bit-exact; see tests/common for how to
//! bless them).

mod common;

use common::{check_golden, to_rgba};
use fixel::prelude::*;
use fixel::scenes::showcase;

fn render(
    w: u32,
    h: u32,
    f: impl FnOnce(&mut Framebuffer<'_, Rgb888, u32>) -> Result<DrawStats, Error>,
) -> (Vec<u8>, DrawStats) {
    let mut color = vec![showcase::BACKGROUND; (w * h) as usize];
    let mut depth = vec![u32::MAX; (w * h) as usize];
    let mut fb =
        Framebuffer::new(ColorBuffer::new(&mut color, w, h).unwrap(), DepthBuffer::new(&mut depth, w, h).unwrap())
            .unwrap();
    let stats = f(&mut fb).unwrap();
    (to_rgba(&color), stats)
}

#[test]
fn gouraud_triangle() {
    let (img, s) = render(160, 120, showcase::gouraud_triangle);
    assert!(s.fragments > 5000);
    check_golden("core_gouraud_triangle", 160, 120, &img);
}

#[test]
fn set_window_and_draw_line() {
    let (w, h) = (320u32, 120u32);
    let mut color = vec![Rgb888::new(0x10, 0x10, 0x18); (w * h) as usize];
    let mut buf = ColorBuffer::new(&mut color, w, h).unwrap();
    showcase::set_window(
        &mut buf,
        Rgb888::new(0x10, 0x10, 0x18),
        Rgb888::new(0x60, 0x90, 0xE0),
        Rgb888::new(0xFF, 0xE0, 0x40),
        Rgb888::new(0x50, 0x50, 0x50),
    )
    .unwrap();
    check_golden("core_set_window", w, h, &to_rgba(&color));
}

#[test]
fn tetrahedron() {
    let (img, s) = render(160, 120, showcase::tetrahedron);
    assert_eq!(s.primitives, 4 + 6);
    check_golden("core_tetrahedron", 160, 120, &img);
}

#[test]
fn cube_in_three_views() {
    let (img, _) = render(360, 360, showcase::cube_views);
    check_golden("core_cube_views", 360, 360, &img);
}

#[test]
fn benchmark_sphere() {
    let (img, s) = render(320, 240, showcase::sphere);
    assert_eq!(s.fragments, 25_709);
    check_golden("core_sphere", 320, 240, &img);
}

#[test]
fn interpenetrating_triangles() {
    let (img, _) = render(160, 120, showcase::interpenetrating);
    check_golden("core_interpenetrating", 160, 120, &img);
}

#[test]
fn camera_inside_a_box() {
    let (img, s) = render(160, 120, showcase::inside_box);
    assert!(s.clipped > 0, "{s:?}");
    // Every pixel shows a wall: nothing is lost to clipping.
    assert_eq!(s.fragments, 160 * 120);
    check_golden("core_inside_box", 160, 120, &img);
}
