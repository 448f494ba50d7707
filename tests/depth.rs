//! Visibility: depth-buffer precision, the depth write mask and the
//! painter's algorithm.

use fixel::painter::SortKey;
use fixel::prelude::*;

const W: u32 = 64;
const H: u32 = 48;

/// Two parallel planes 0.01 apart at distance 50, tilted 30 degrees about y,
/// seen through gluPerspective(60 deg, 4:3, 0.1, 100). Returns the colour
/// indices (1 = near plane, 2 = far plane) after drawing in the given order.
fn planes<D: fixel::target::DepthFormat>(near_first: bool) -> Vec<u8> {
    let mut px = vec![0u8; (W * H) as usize];
    let mut depth = vec![D::FAR; (W * H) as usize];
    let mut fb =
        Framebuffer::new(ColorBuffer::new(&mut px, W, H).unwrap(), DepthBuffer::new(&mut depth, W, H).unwrap())
            .unwrap();
    let proj = Mat4::try_perspective_rh_gl(
        Angle::from_degrees(fx_int(60)),
        fixel::math::aspect_ratio(4, 3),
        fx(0.1),
        fx(100.0),
    )
    .unwrap();
    let quad = |z: f32| {
        let tilt = Mat4::from_translation(Vec3::from_f32(0.0, 0.0, z))
            * Mat4::from_rotation_y(Angle::from_degrees(fx_int(30)));
        let m = proj * tilt;
        [(-80.0, -60.0), (80.0, -60.0), (80.0, 60.0), (-80.0, -60.0), (80.0, 60.0), (-80.0, 60.0)]
            .map(|(x, y)| ClipVertex::<0>::new(m.transform_point(Vec3::from_f32(x, y, 0.0)), []))
    };
    let (near, far) = (quad(-50.0), quad(-50.01));
    let draw = |fb: &mut Framebuffer<'_, u8, D>, q: &[ClipVertex<0>; 6], c: u8| {
        Pipeline::new(PassThrough, SolidColor(c)).draw(fb, q, Topology::TriangleList).unwrap()
    };
    if near_first {
        draw(&mut fb, &near, 1);
        draw(&mut fb, &far, 2);
    } else {
        draw(&mut fb, &far, 2);
        draw(&mut fb, &near, 1);
    }
    px
}

#[test]
fn a_32_bit_depth_buffer_resolves_planes_a_hundredth_apart_at_fifty() {
    for order in [true, false] {
        let img = planes::<u32>(order);
        assert!(img.iter().all(|&c| c == 1), "near plane lost {} pixels", img.iter().filter(|&&c| c != 1).count());
    }
}

#[test]
fn a_16_bit_depth_buffer_fights() {
    // Not a requirement but the reason for the 32-bit buffer: with 16 bits
    // the two planes share depth values and the later one wins on some pixels.
    let img = planes::<u16>(false);
    let lost = img.iter().filter(|&&c| c == 2).count();
    assert!(lost > 0 && lost < img.len(), "{lost}");
}

#[test]
fn depth_writes_can_be_masked() {
    let mut px = vec![0u8; 16];
    let mut depth = vec![u16::MAX; 16];
    let mut fb =
        Framebuffer::new(ColorBuffer::new(&mut px, 4, 4).unwrap(), DepthBuffer::new(&mut depth, 4, 4).unwrap())
            .unwrap();
    let tri = [(-1.0, -1.0), (3.0, -1.0), (-1.0, 3.0)]
        .map(|(x, y)| ClipVertex::<0>::from_vec4(Vec4::from_f32(x, y, 0.0, 1.0), []));
    let read_only = RasterState::new().with_depth(DepthState::LESS_READ_ONLY);
    let s = Pipeline::new(PassThrough, SolidColor(7u8))
        .with_state(read_only)
        .draw(&mut fb, &tri, Topology::TriangleList)
        .unwrap();
    assert_eq!(s.fragments, 16);
    assert!(fb.depth().unwrap().as_slice().iter().all(|&d| d == u16::MAX));
    let never = RasterState::new().with_depth(DepthState::new(DepthFunc::Never, true));
    let s = Pipeline::new(PassThrough, SolidColor(9u8))
        .with_state(never)
        .draw(&mut fb, &tri, Topology::TriangleList)
        .unwrap();
    assert_eq!(s.fragments, 0);
    assert!(px.iter().all(|&c| c == 7));
}

/// Three overlapping squares at depths -2, -3, -4, submitted near to far:
/// the painter's algorithm (no depth buffer) and the z-buffer agree.
#[test]
fn painters_algorithm_matches_the_z_buffer_without_cycles() {
    let proj = Mat4::try_perspective_rh_gl(Angle::from_degrees(fx_int(60)), Fx64::ONE, fx(0.1), fx(100.0)).unwrap();
    let mut verts = Vec::new();
    let mut idx: Vec<u16> = Vec::new();
    for (k, (dx, z)) in [(0.0f32, -2.0f32), (0.4, -3.0), (0.8, -4.0)].iter().enumerate() {
        let b = verts.len() as u16;
        for (x, y) in [(-0.6f32, -0.6f32), (0.6, -0.6), (0.6, 0.6), (-0.6, 0.6)] {
            let p = proj.transform_point(Vec3::from_f32(x + dx, y + dx * 0.5, *z));
            verts.push(ClipVertex::<1>::new(p, [fx_int(k as i32 + 1)]));
        }
        idx.extend([b, b + 1, b + 2, b, b + 2, b + 3]);
    }
    struct Id;
    impl FragmentShader<1> for Id {
        type Color = u8;
        fn shade(&self, f: &Fragment<'_, 1>) -> Option<u8> {
            Some(f.varyings[0].to_num::<u8>())
        }
    }
    let flat = RasterState::new().with_interpolation(Interpolation::Flat);
    let mut zbuf_px = vec![0u8; 32 * 32];
    let mut depth = vec![u16::MAX; 32 * 32];
    let mut fb = Framebuffer::new(
        ColorBuffer::new(&mut zbuf_px, 32, 32).unwrap(),
        DepthBuffer::new(&mut depth, 32, 32).unwrap(),
    )
    .unwrap();
    Pipeline::new(PassThrough, Id)
        .with_state(flat)
        .draw_indexed(&mut fb, &verts, &idx, Topology::TriangleList)
        .unwrap();
    let mut painter_px = vec![0u8; 32 * 32];
    let mut fb = Framebuffer::color_only(ColorBuffer::new(&mut painter_px, 32, 32).unwrap());
    let mut scratch = [SortKey::default(); 6];
    let p = Pipeline::new(PassThrough, Id).with_state(flat.with_depth(DepthState::DISABLED));
    p.draw_indexed_sorted(&mut fb, &verts, &idx, &mut scratch).unwrap();
    assert_eq!(zbuf_px, painter_px);
    assert!(zbuf_px.contains(&1) && zbuf_px.contains(&2) && zbuf_px.contains(&3));
    // Drawn in submission order without a depth buffer the far squares
    // would paint over the near ones: the sort is doing the work.
    let mut unsorted = vec![0u8; 32 * 32];
    let mut fb = Framebuffer::color_only(ColorBuffer::new(&mut unsorted, 32, 32).unwrap());
    p.draw_indexed(&mut fb, &verts, &idx, Topology::TriangleList).unwrap();
    assert_eq!(
        p.draw_indexed_sorted(&mut fb, &verts, &idx, &mut scratch[..2]),
        Err(Error::ScratchTooSmall { needed: 6, available: 2 })
    );
    assert_ne!(unsorted, painter_px);
}
