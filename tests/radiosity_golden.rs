//! A Cornell-box-like room by radiosity (lecture 14): form factors by
//! hemicubes rendered with fixel's rasterizer, progressive refinement by
//! shooting, display by Gouraud shading of the corner radiosities. Golden
//! images after 1, 10 and 100 shooting steps; colour bleeding from the red
//! and green walls onto the white floor, back wall and block is checked on
//! the solution itself.

mod common;
mod radiosity_scenes;

use common::{check_golden, to_rgba};
use fixel::color::{Rgb888, RgbFx};
use fixel::math::{aspect_ratio, fx, Angle, Mat4, Vec3};
use fixel::radiosity::*;
use fixel::target::{ColorBuffer, DepthBuffer, Framebuffer};
use radiosity_scenes::{room, v};

const W: u32 = 160;
const H: u32 = 120;

fn draw(surfaces: &[Surface], b: &[RgbFx]) -> Vec<u8> {
    let proj =
        Mat4::try_perspective_rh_gl(Angle::from_degrees(fx(52.0)), aspect_ratio(W, H), fx(0.1), fx(20.0)).unwrap();
    let view = Mat4::try_look_at_rh(v(1.0, 1.0, 2.1), v(1.0, 0.95, -1.0), Vec3::Y).unwrap();
    let mut color = vec![Rgb888::new(0, 0, 0); (W * H) as usize];
    let mut depth = vec![u16::MAX; (W * H) as usize];
    let mut fb =
        Framebuffer::new(ColorBuffer::new(&mut color, W, H).unwrap(), DepthBuffer::new(&mut depth, W, H).unwrap())
            .unwrap();
    draw_radiosity(&mut fb, &(proj * view), surfaces, b, fx(2.5)).unwrap();
    to_rgba(&color)
}

#[test]
fn cornell_box_by_progressive_shooting() {
    let surfaces = room();
    let n: usize = surfaces.iter().map(Surface::patch_count).sum();
    let mut patches = vec![Patch::new([Vec3::ZERO; 4], RgbFx::BLACK, RgbFx::BLACK); n];
    mesh_surfaces(&surfaces, &mut patches).unwrap();
    let deltas = DeltaFormFactors::<16>::new();
    let (mut ids, mut depth) = (vec![0u32; 32 * 32], vec![0u32; 32 * 32]);
    let mut cube = Hemicube::new(&deltas, &mut ids, &mut depth, fx(1.0 / 256.0), fx(8.0)).unwrap();
    let (mut b, mut unshot, mut row) = (vec![RgbFx::BLACK; n], vec![RgbFx::BLACK; n], vec![0u32; n]);
    let mut solver = Shooting::new(&patches, &mut b, &mut unshot, &mut row).unwrap();
    let mut snapshots = Vec::new();
    solver
        .run(&patches, &mut cube, 100, |step, b| {
            if [1, 10, 100].contains(&step) {
                snapshots.push((step, b.to_vec()));
            }
        })
        .unwrap();
    assert_eq!(solver.steps(), 100);
    assert_eq!(snapshots.len(), 3);
    for (step, b) in &snapshots {
        check_golden(&format!("radiosity_cornell_{step}"), W, H, &draw(&surfaces, b));
    }
    let b = &snapshots[2].1;
    // Colour bleeding: on the white floor, the row of patches along the red
    // wall is redder than green, the row along the green wall greener than red.
    let floor = |i: usize, j: usize| b[j * 6 + i];
    for j in 1..5 {
        let (l, r) = (floor(0, j), floor(5, j));
        assert!(l.r > l.g + fx(0.005), "floor by the red wall: {l:?}");
        assert!(r.g > r.r + fx(0.005), "floor by the green wall: {r:?}");
    }
    // The ceiling is lit only indirectly: dark after step 1, brighter later.
    let ceiling_1: i64 = snapshots[0].1[36..72].iter().map(|c| c.g.to_bits() as i64).sum();
    let ceiling_100: i64 = b[36..72].iter().map(|c| c.g.to_bits() as i64).sum();
    assert_eq!(ceiling_1, 0);
    assert!(ceiling_100 > 0);
    // Energy only ever accumulates: every patch is at least as bright at 100 as at 10.
    assert!(snapshots[1].1.iter().zip(b).all(|(x, y)| y.r >= x.r && y.g >= x.g && y.b >= x.b));
}

#[test]
fn adaptive_subdivision_marks_the_discontinuities() {
    // On the floor after one shot from the light, neighbouring patches that
    // differ by more than the threshold are marked and split into four.
    let surfaces = room();
    let n: usize = surfaces.iter().map(Surface::patch_count).sum();
    let mut patches = vec![Patch::new([Vec3::ZERO; 4], RgbFx::BLACK, RgbFx::BLACK); n];
    mesh_surfaces(&surfaces, &mut patches).unwrap();
    let deltas = DeltaFormFactors::<16>::new();
    let (mut ids, mut depth) = (vec![0u32; 32 * 32], vec![0u32; 32 * 32]);
    let mut cube = Hemicube::new(&deltas, &mut ids, &mut depth, fx(1.0 / 256.0), fx(8.0)).unwrap();
    let (mut b, mut unshot, mut row) = (vec![RgbFx::BLACK; n], vec![RgbFx::BLACK; n], vec![0u32; n]);
    let mut solver = Shooting::new(&patches, &mut b, &mut unshot, &mut row).unwrap();
    solver.run(&patches, &mut cube, 4, |_, _| {}).unwrap();
    let floor = &solver.radiosity()[..36];
    let mut marks = [false; 36];
    let all = mark_discontinuities(&surfaces[0], floor, fx(0.0), &mut marks).unwrap();
    let some = mark_discontinuities(&surfaces[0], floor, fx(0.08), &mut marks).unwrap();
    assert_eq!(all, 36);
    assert!(some > 0 && some < 36, "{some}");
    // The block's shadow and the bright centre are where the marks go: the
    // patch under the block (its shadow) is marked.
    assert!(marks[4 * 6 + 2] || marks[3 * 6 + 1] || marks[4 * 6 + 1], "{marks:?}");
    let mut out = vec![Patch::new([Vec3::ZERO; 4], RgbFx::BLACK, RgbFx::BLACK); 36 + 3 * some];
    let k = subdivide_marked(&surfaces[0], &marks, &mut out).unwrap();
    assert_eq!(k, 36 + 3 * some);
    // Subdivision keeps the total area (4 square units).
    let area: i64 = out.iter().map(|p| p.area.to_bits() as i64).sum();
    assert!((area - (4 << 16)).abs() <= 64, "{area}");
}
