//! The rasterization rules, checked through the rasterizer's own entry point
//! (window-space triangles): pixel centres, the top-left rule, sub-pixel
//! snapping, watertightness, extreme coordinates and derivatives.

mod common;

use fixel::color::{BlendMode, FromUnitRgb, Merge};
use fixel::prelude::*;
use fixel::raster;
use proptest::prelude::*;
use std::cell::RefCell;

/// A fragment shader that counts hits per pixel (and never writes colour
/// through the buffer: the count is the output).
struct Count<'a> {
    w: i32,
    hits: &'a RefCell<Vec<u8>>,
}

impl<const N: usize> FragmentShader<N> for Count<'_> {
    type Color = u8;
    fn shade(&self, f: &Fragment<'_, N>) -> Option<u8> {
        let mut h = self.hits.borrow_mut();
        let k = (f.y * self.w + f.x) as usize;
        h[k] = h[k].saturating_add(1);
        Some(b'#')
    }
}

fn c(i: i32) -> i32 {
    i * 256 + 128
}

fn wv(x: i32, y: i32) -> WindowVertex<0> {
    WindowVertex::new(x, y, Depth::NEAR, [])
}

/// Draws triangles (sub-pixel coordinates) into a `w x h` grid and returns
/// the ASCII picture and the per-pixel hit counts.
fn draw(w: u32, h: u32, tris: &[[(i32, i32); 3]]) -> (Vec<String>, Vec<u8>) {
    let mut px = vec![b'.'; (w * h) as usize];
    let hits = RefCell::new(vec![0u8; (w * h) as usize]);
    {
        let mut fb = Framebuffer::color_only(ColorBuffer::new(&mut px, w, h).unwrap());
        let shader = Count { w: w as i32, hits: &hits };
        for t in tris {
            raster::draw_triangle(&mut fb, t.map(|(x, y)| wv(x, y)), &shader, &RasterState::new());
        }
    }
    let rows = px.chunks(w as usize).map(|r| String::from_utf8(r.to_vec()).unwrap()).collect();
    (rows, hits.into_inner())
}

#[test]
fn pixel_centres_and_the_top_left_rule() {
    // A right triangle with its legs through pixel centres: the top and left
    // edges are inside, the diagonal (a right edge) is outside.
    let (img, _) = draw(6, 5, &[[(c(0), c(0)), (c(4), c(0)), (c(0), c(4))]]);
    assert_eq!(img, ["####..", "###...", "##....", "#.....", "......"]);
    // The same square's other half takes the diagonal: together each pixel
    // of the 5 x 5 centre grid is covered exactly once... except the far
    // edges (bottom and right), which belong to no triangle of this quad.
    let (img, hits) =
        draw(6, 5, &[[(c(0), c(0)), (c(4), c(0)), (c(0), c(4))], [(c(4), c(0)), (c(4), c(4)), (c(0), c(4))]]);
    assert_eq!(img, ["####..", "####..", "####..", "####..", "......"]);
    assert!(hits.iter().all(|&n| n <= 1));
}

#[test]
fn both_windings_cover_the_same_pixels() {
    let a = draw(9, 9, &[[(300, 200), (2100, 700), (900, 2200)]]).0;
    let b = draw(9, 9, &[[(300, 200), (900, 2200), (2100, 700)]]).0;
    assert_eq!(a, b);
}

#[test]
fn degenerate_triangles_cover_nothing() {
    let (img, _) = draw(4, 4, &[[(c(0), c(0)), (c(3), c(3)), (c(1), c(1))], [(c(2), c(2)); 3]]);
    assert!(img.iter().all(|r| r == "...."));
}

#[test]
fn sub_pixel_positions_decide_coverage() {
    // An edge 1/256 pixel left of a centre covers it; exactly on it (a left
    // edge) too; 1/256 to the right does not.
    for (x, expect) in [(127, '#'), (128, '#'), (129, '.')] {
        let (img, _) = draw(2, 2, &[[(x, 0), (x, 512), (512, 0)]]);
        assert_eq!(img[0].chars().next(), Some(expect), "edge at {x}");
    }
}

#[test]
fn extreme_coordinates_do_not_overflow() {
    let m = (1 << 22) - 1;
    let tris = [
        [(-m, -m), (m, -m), (-m, m)],
        [(m, m), (-m, m), (m, -m)],
        [(-m, -m), (m, m), (-m, m - 1)],
        [(i32::MIN, 0), (i32::MAX, 0), (0, i32::MAX)],
        [(0, 0), (m, 1), (1, m)],
    ];
    let (_, hits) = draw(64, 64, &tris[..2]);
    // The two halves of a huge square cover the 64 x 64 target exactly once.
    assert!(hits.iter().all(|&n| n == 1));
    let _ = draw(64, 64, &tris);
}

/// A jittered grid mesh: `n x n` quads over the square `[lo, hi]^2` (in
/// sub-pixels), shared vertices, both diagonals at random.
fn grid_mesh(n: usize, lo: i32, hi: i32, jitter: &[(i32, i32)], flips: &[bool]) -> Vec<[(i32, i32); 3]> {
    let step = (hi - lo) / n as i32;
    let at = |i: usize, j: usize| {
        let (jx, jy) =
            if i == 0 || j == 0 || i == n || j == n { (0, 0) } else { jitter[(i * (n + 1) + j) % jitter.len()] };
        (lo + i as i32 * step + jx, lo + j as i32 * step + jy)
    };
    let mut tris = Vec::new();
    for i in 0..n {
        for j in 0..n {
            let (a, b, c, d) = (at(i, j), at(i + 1, j), at(i, j + 1), at(i + 1, j + 1));
            if flips[(i * n + j) % flips.len()] {
                tris.push([a, b, d]);
                tris.push([a, d, c]);
            } else {
                tris.push([a, b, c]);
                tris.push([b, d, c]);
            }
        }
    }
    tris
}

proptest! {
    #![proptest_config(common::cases(48))]

    /// Random meshes with shared edges are watertight: every pixel whose
    /// centre is inside the mesh's outline is covered exactly once.
    #[test]
    fn meshes_are_watertight(
        n in 2usize..7,
        jitter in proptest::collection::vec((-300i32..300, -300i32..300), 49),
        flips in proptest::collection::vec(any::<bool>(), 36),
        lo in 100i32..600,
    ) {
        let hi = lo + 30 * 256;
        let (_, hits) = draw(40, 40, &grid_mesh(n, lo, hi, &jitter, &flips));
        for y in 0..40 {
            for x in 0..40 {
                let (cx, cy) = (c(x), c(y));
                let inside = cx >= lo && cx < hi - (hi - lo) % n as i32 && cy >= lo && cy < hi - (hi - lo) % n as i32;
                let h = hits[(y * 40 + x) as usize];
                prop_assert!(h <= 1, "pixel ({x}, {y}) covered {h} times");
                if inside {
                    prop_assert_eq!(h, 1, "gap at ({}, {})", x, y);
                }
            }
        }
    }

    /// Coverage is invariant under translation by whole pixels.
    #[test]
    fn coverage_is_translation_invariant(
        p in proptest::array::uniform3((0i32..2560, 0i32..2560)),
        dx in 0i32..10, dy in 0i32..10,
    ) {
        let t = [p[0], p[1], p[2]];
        let moved = t.map(|(x, y)| (x + dx * 256, y + dy * 256));
        let (a, _) = draw(24, 24, &[t]);
        let (b, _) = draw(24, 24, &[moved]);
        for y in 0..24 - dy as usize {
            prop_assert_eq!(&a[y][..24 - dx as usize], &b[y + dy as usize][dx as usize..]);
        }
    }
}

#[test]
fn derivatives_match_finite_differences() {
    // A perspective triangle: u goes 0 -> 8 with w from 1 to 4.
    let v = |x: i32, y: i32, w: f32, u: f32| WindowVertex::<1>::new(x, y, Depth::NEAR, [fx(u)]).with_w(fx(w));
    let tri = [v(c(0), c(0), 1.0, 0.0), v(c(60), c(0), 4.0, 8.0), v(c(0), c(60), 1.0, 0.0)];
    type Log = RefCell<Vec<(i32, i32, f64, f64, f64)>>;
    struct D<'a>(&'a Log);
    impl FragmentShader<1> for D<'_> {
        type Color = u8;
        fn shade(&self, f: &Fragment<'_, 1>) -> Option<u8> {
            let (dx, dy) = f.derivatives(0).unwrap();
            self.0.borrow_mut().push((f.x, f.y, f.varyings[0].to_num(), dx.to_num(), dy.to_num()));
            Some(1)
        }
    }
    for mode in [Interpolation::Perspective, Interpolation::Linear] {
        let log = RefCell::new(Vec::new());
        let mut px = vec![0u8; 64 * 64];
        let mut fb = Framebuffer::color_only(ColorBuffer::new(&mut px, 64, 64).unwrap());
        raster::draw_triangle(&mut fb, tri, &D(&log), &RasterState::new().with_interpolation(mode));
        let log = log.into_inner();
        let at = |x: i32, y: i32| log.iter().find(|e| e.0 == x && e.1 == y).copied();
        let mut checked = 0;
        for &(x, y, u, dx, dy) in &log {
            if let (Some(r), Some(d)) = (at(x + 1, y), at(x, y + 1)) {
                // Central-ish check: the derivative lies between the
                // forward differences at this pixel and the next.
                let fdx = r.2 - u;
                let fdy = d.2 - u;
                assert!((dx - fdx).abs() < 0.02 + fdx.abs() * 0.05, "{mode:?} dx at ({x},{y}): {dx} vs {fdx}");
                assert!((dy - fdy).abs() < 0.02 + fdy.abs() * 0.05, "{mode:?} dy at ({x},{y}): {dy} vs {fdy}");
                checked += 1;
            }
        }
        assert!(checked > 1000);
    }
}

/// Varying 0's integer part clamped to 10..=20, mixed with varying 1: with
/// `fast`, the clamp-free form for spans that stay inside (counted).
struct ClampedBand<'a> {
    fast: bool,
    in_bounds: &'a std::cell::Cell<u32>,
}

impl ClampedBand<'_> {
    fn colour(f: &Fragment<'_, 2>, band: i32) -> u8 {
        (band as u8) ^ (f.varyings[1].to_bits() >> 12) as u8
    }
}

impl FragmentShader<2> for ClampedBand<'_> {
    type Color = u8;
    fn shade(&self, f: &Fragment<'_, 2>) -> Option<u8> {
        Some(Self::colour(f, (f.varyings[0].to_bits() >> 16).clamp(10, 20)))
    }
    // Only varying 0 is read through a clamp; with a count below N the
    // rasterizer checks that one only.
    const CLAMP_FREE_VARYINGS: usize = 1;
    fn clamp_free_bounds(&self) -> Option<[Option<(i32, i32)>; 2]> {
        self.fast.then_some([Some((10 << 16, (21 << 16) - 1)), Some((0, 0))])
    }
    fn shade_in_bounds(&self, f: &Fragment<'_, 2>) -> Option<u8> {
        self.in_bounds.set(self.in_bounds.get() + 1);
        Some(Self::colour(f, f.varyings[0].to_bits() >> 16))
    }
}

#[test]
fn clamp_free_spans_equal_the_clamped_shader() {
    let (w, h) = (96u32, 80u32);
    let mut rnd = common::xorshift(0x5eed_1234u32);
    // Triangles whose varying 0 runs from well below the band to well
    // above it, so spans lie inside, outside and across it.
    let tris = random_triangles(&mut rnd, (w, h), 400, &[4, 16, 40], |rnd| {
        [Fx::from_bits(rnd(30 << 16) as i32), Fx::from_bits(rnd(1 << 20) as i32 - (1 << 19))]
    });
    let depths = [
        DepthState::LESS_EQUAL_WRITE,
        DepthState::new(DepthFunc::Less, true),
        DepthState::new(DepthFunc::Greater, false),
    ];
    for interpolation in [Interpolation::Linear, Interpolation::Flat, Interpolation::Perspective] {
        for depth in depths {
            let state = RasterState::new().with_interpolation(interpolation).with_depth(depth);
            let render = |fast: bool| {
                let in_bounds = std::cell::Cell::new(0);
                let (mut px, mut z) = (vec![0u8; (w * h) as usize], vec![u16::MAX / 2; (w * h) as usize]);
                let mut fb =
                    Framebuffer::new(ColorBuffer::new(&mut px, w, h).unwrap(), DepthBuffer::new(&mut z, w, h).unwrap())
                        .unwrap();
                let shader = ClampedBand { fast, in_bounds: &in_bounds };
                let written: u32 = tris.iter().map(|t| raster::draw_triangle(&mut fb, *t, &shader, &state)).sum();
                (px, z, written, in_bounds.get())
            };
            let (clamped, fast) = (render(false), render(true));
            assert_eq!((&fast.0, &fast.1, fast.2), (&clamped.0, &clamped.1, clamped.2), "{interpolation:?} {depth:?}");
            assert_eq!(clamped.3, 0);
            if interpolation == Interpolation::Perspective {
                // Only screen-linear spans can be bounded by their ends.
                assert_eq!(fast.3, 0);
            } else if cfg!(target_pointer_width = "64") {
                // Both forms ran: some spans inside the band, some not.
                assert!(fast.3 > 100 && fast.3 < fast.2, "{interpolation:?} {depth:?}: {} of {}", fast.3, fast.2);
            }
        }
    }
}

/// The two usual opaque states (the span loops' fast paths), a test
/// without writes and additive blending (the general loop).
fn depth_and_blend_states() -> [RasterState; 4] {
    [
        RasterState::new().with_depth(DepthState::LESS_EQUAL_WRITE),
        RasterState::new().with_depth(DepthState::new(DepthFunc::Less, true)),
        RasterState::new().with_depth(DepthState::new(DepthFunc::Greater, false)),
        RasterState::new().with_depth(DepthState::LESS_EQUAL_WRITE).with_blend(BlendMode::Additive),
    ]
}

/// `n` triangles in a `w` x `h` window, each with its vertices within a
/// radius from `radii` (pixels) of a random point, at random depths, with
/// varyings from `varyings`.
fn random_triangles<const N: usize>(
    rnd: &mut impl FnMut(u32) -> u32,
    (w, h): (u32, u32),
    n: usize,
    radii: &[u32],
    mut varyings: impl FnMut(&mut dyn FnMut(u32) -> u32) -> [Fx; N],
) -> Vec<[WindowVertex<N>; 3]> {
    (0..n)
        .map(|_| {
            let (cx, cy) = (rnd(w * 256) as i32, rnd(h * 256) as i32);
            let r = radii[rnd(radii.len() as u32) as usize] * 256;
            core::array::from_fn(|_| {
                let v = varyings(rnd);
                let (x, y) = (cx + rnd(2 * r) as i32 - r as i32, cy + rnd(2 * r) as i32 - r as i32);
                WindowVertex::new(x, y, Depth(rnd(u32::MAX)), v)
            })
        })
        .collect()
}

/// Counts the fragments it shades, and discards those whose varying 1 is
/// negative; its clamp-free form (varying 0 within a byte's range) counts
/// its own calls too.
struct DiscardingCount<'a> {
    shaded: &'a std::cell::Cell<u32>,
    in_bounds: &'a std::cell::Cell<u32>,
}

impl FragmentShader<2> for DiscardingCount<'_> {
    type Color = u8;
    fn shade(&self, f: &Fragment<'_, 2>) -> Option<u8> {
        if f.varyings[1] < Fx::ZERO {
            return None;
        }
        self.shaded.set(self.shaded.get() + 1);
        Some((f.varyings[0].to_bits() >> 16).clamp(0, 255) as u8)
    }
    const CLAMP_FREE_VARYINGS: usize = 1;
    fn clamp_free_bounds(&self) -> Option<[Option<(i32, i32)>; 2]> {
        Some([Some((0, (256 << 16) - 1)), None])
    }
    fn shade_in_bounds(&self, f: &Fragment<'_, 2>) -> Option<u8> {
        self.in_bounds.set(self.in_bounds.get() + 1);
        self.shade(f)
    }
}

/// The count a draw returns is the number of fragments shaded and written,
/// through depth tests that fail (random depths over overlapping
/// triangles) and fragments the shader discards, in every depth and blend
/// state and interpolation mode (the span loops count them in two ways:
/// on 32-bit targets, the pixels not written).
#[test]
fn draws_count_the_fragments_they_write() {
    let (w, h) = (64u32, 48u32);
    let mut rnd = common::xorshift(0xC0_4E75);
    let tris = random_triangles(&mut rnd, (w, h), 300, &[2, 8, 30], |rnd| {
        [Fx::from_bits(rnd(200 << 16) as i32), Fx::from_bits(rnd(2 << 16) as i32 - (1 << 16))]
    });
    for interpolation in [Interpolation::Linear, Interpolation::Flat, Interpolation::Perspective] {
        for state in depth_and_blend_states() {
            let state = state.with_interpolation(interpolation);
            let (mut px, mut z) = (vec![0u8; (w * h) as usize], vec![u16::MAX / 2; (w * h) as usize]);
            let mut fb =
                Framebuffer::new(ColorBuffer::new(&mut px, w, h).unwrap(), DepthBuffer::new(&mut z, w, h).unwrap())
                    .unwrap();
            let (shaded, in_bounds) = (std::cell::Cell::new(0), std::cell::Cell::new(0));
            let shader = DiscardingCount { shaded: &shaded, in_bounds: &in_bounds };
            let written: u32 = tris.iter().map(|t| raster::draw_triangle(&mut fb, *t, &shader, &state)).sum();
            assert_eq!(written, shaded.get(), "{interpolation:?} {state:?}");
            assert!(written > 1000, "{interpolation:?} {state:?}: {written}");
            // The clamp-free form ran, where the targets have it (64-bit
            // ones and ARMv6-M), for the usual states' screen-linear spans.
            let usual = state.blend == BlendMode::Replace && state.depth.write;
            if cfg!(target_pointer_width = "64") && usual && interpolation != Interpolation::Perspective {
                assert!(in_bounds.get() > 100, "{interpolation:?} {state:?}: {}", in_bounds.get());
            }
        }
    }
}

/// [`VertexColor`] with only its general form: `shade` and `prepare`, no
/// clamp-free or floor form.
struct GeneralVertexColor<C>(VertexColor<C>);

impl<C: FromUnitRgb, const N: usize> FragmentShader<N> for GeneralVertexColor<C> {
    type Color = C;
    fn shade(&self, f: &Fragment<'_, N>) -> Option<C> {
        self.0.shade(f)
    }
}

/// [`VertexColor`] with all its forms, counting the pixels its floor form
/// shades.
struct CountingVertexColor<'a, C> {
    shader: VertexColor<C>,
    floors: &'a std::cell::Cell<u32>,
}

impl<C: FromUnitRgb, const N: usize> FragmentShader<N> for CountingVertexColor<'_, C> {
    type Color = C;
    fn shade(&self, f: &Fragment<'_, N>) -> Option<C> {
        self.shader.shade(f)
    }
    const CLAMP_FREE_VARYINGS: usize = <VertexColor<C> as FragmentShader<N>>::CLAMP_FREE_VARYINGS;
    fn clamp_free_bounds(&self) -> Option<[Option<(i32, i32)>; N]> {
        FragmentShader::<N>::clamp_free_bounds(&self.shader)
    }
    fn shade_in_bounds(&self, f: &Fragment<'_, N>) -> Option<C> {
        self.shader.shade_in_bounds(f)
    }
    const FLOOR_BITS: Option<[u32; 3]> = <VertexColor<C> as FragmentShader<N>>::FLOOR_BITS;
    fn shade_floors(&self, floors: [u32; 3]) -> Option<C> {
        self.floors.set(self.floors.get() + 1);
        FragmentShader::<N>::shade_floors(&self.shader, floors)
    }
}

/// The floor form of Gouraud shading (`FragmentShader::FLOOR_BITS`) writes
/// exactly the colours, depths and counts of the general form, for every
/// integer-channel format, interpolation mode and depth state, on
/// triangles whose colours run inside, across and outside the channel
/// ranges; and both forms run.
fn floor_form_equals_the_general_form<C>()
where
    C: FromUnitRgb + PartialEq + core::fmt::Debug + Default + Merge<C>,
{
    let (w, h) = (120u32, 90u32);
    let mut rnd = common::xorshift(0x0f10_0a5eu32);
    let max = C::PREPARED_MAX.unwrap();
    let tris: Vec<[WindowVertex<4>; 3]> = (0..500)
        .map(|_| {
            let (cx, cy) = (rnd(w * 256) as i32, rnd(h * 256) as i32);
            let r = [3, 12, 40, 100][rnd(4) as usize] * 256;
            // Channels inside the range, or across its lower or upper end
            // (by up to a quarter of it), so that many spans cross an end.
            let kind = rnd(3) as i32;
            core::array::from_fn(|_| {
                let v = core::array::from_fn(|i| {
                    let m = (max[i.min(2)] as i32 + 1) << 16;
                    let lo = [0, -m / 4, 3 * m / 4][kind as usize];
                    let span = if kind == 0 { m } else { m / 2 };
                    Fx::from_bits(lo + rnd(span as u32) as i32)
                });
                let (x, y) = (cx + rnd(2 * r) as i32 - r as i32, cy + rnd(2 * r) as i32 - r as i32);
                WindowVertex::new(x, y, Depth(rnd(u32::MAX)), v)
            })
        })
        .collect();
    for interpolation in [Interpolation::Linear, Interpolation::Flat, Interpolation::Perspective] {
        for state in depth_and_blend_states() {
            let state = state.with_interpolation(interpolation);
            let floors = std::cell::Cell::new(0);
            let render = |floor_form: bool| {
                let (mut px, mut z) = (vec![C::default(); (w * h) as usize], vec![u16::MAX / 2; (w * h) as usize]);
                let mut fb =
                    Framebuffer::new(ColorBuffer::new(&mut px, w, h).unwrap(), DepthBuffer::new(&mut z, w, h).unwrap())
                        .unwrap();
                let written: u32 = if floor_form {
                    let shader = CountingVertexColor { shader: VertexColor::<C>::new(), floors: &floors };
                    tris.iter().map(|t| raster::draw_triangle(&mut fb, *t, &shader, &state)).sum()
                } else {
                    let shader = GeneralVertexColor(VertexColor::<C>::new());
                    tris.iter().map(|t| raster::draw_triangle(&mut fb, *t, &shader, &state)).sum()
                };
                (px, z, written)
            };
            let (general, floor) = (render(false), render(true));
            assert_eq!(floor, general, "{interpolation:?} {state:?}");
            // The form runs for screen-linear varyings in the usual opaque
            // states (the others keep one span loop).
            let usual =
                state.blend == BlendMode::Replace && state.depth.write && state.depth.func != DepthFunc::Greater;
            if interpolation == Interpolation::Perspective || !usual {
                assert_eq!(floors.get(), 0, "{interpolation:?} {state:?}");
            } else {
                // Both forms ran: spans inside the ranges, and spans too
                // short for the form or with a floor outside.
                let (f, all) = (floors.get(), general.2);
                assert!(f > 1000 && f < all, "{interpolation:?} {state:?}: {f} of {all}");
            }
        }
    }
}

#[test]
fn floor_form_of_gouraud_shading_equals_the_general_form() {
    assert_eq!(<VertexColor<Rgb565> as FragmentShader<3>>::FLOOR_BITS, Some([5, 6, 5]));
    assert_eq!(<VertexColor<Rgba8888> as FragmentShader<4>>::FLOOR_BITS, Some([8; 3]));
    assert_eq!(<VertexColor<Rgb888> as FragmentShader<2>>::FLOOR_BITS, None);
    assert_eq!(<VertexColor<Gray8> as FragmentShader<3>>::FLOOR_BITS, None);
    floor_form_equals_the_general_form::<Rgb565>();
    floor_form_equals_the_general_form::<Rgb888>();
    floor_form_equals_the_general_form::<Rgba8888>();
}

/// A shader declaring floor widths beyond 16 bits (or whose sum with the
/// accumulators' fraction overflows) is drawn by the general form, without
/// a panic.
struct OutOfRangeFloors;

impl FragmentShader<3> for OutOfRangeFloors {
    type Color = u8;
    fn shade(&self, _: &Fragment<'_, 3>) -> Option<u8> {
        Some(1)
    }
    const FLOOR_BITS: Option<[u32; 3]> = Some([u32::MAX, 0, 17]);
    fn shade_floors(&self, _: [u32; 3]) -> Option<u8> {
        Some(2)
    }
}

#[test]
fn out_of_range_floor_bits_take_the_general_form() {
    let (w, h) = (64u32, 48u32);
    let (mut px, mut z) = (vec![0u8; (w * h) as usize], vec![u16::MAX; (w * h) as usize]);
    let mut fb =
        Framebuffer::new(ColorBuffer::new(&mut px, w, h).unwrap(), DepthBuffer::new(&mut z, w, h).unwrap()).unwrap();
    let v = |x: i32, y: i32| WindowVertex::new(x * 256, y * 256, Depth(1 << 30), [Fx::from_bits(1 << 16); 3]);
    let state = RasterState::new().with_depth(DepthState::LESS_EQUAL_WRITE).with_interpolation(Interpolation::Linear);
    let written = raster::draw_triangle(&mut fb, [v(0, 0), v(0, 48), v(64, 0)], &OutOfRangeFloors, &state);
    assert!(written > 1000);
    assert!(px.iter().all(|&c| c != 2));
    assert_eq!(px.iter().filter(|&&c| c == 1).count(), written as usize);
}

/// A triangle's sub-pixel vertices, its one depth and its colour.
type FlatTriangle = ([(i32, i32); 3], Depth, Rgb565);

/// A flat triangle at one depth without varyings (which skips its
/// barycentrics) writes exactly the pixels, depths and counts of the same
/// triangle carrying one constant varying (which does not), in the usual
/// and the general depth and blend states and with a colour write mask
/// (the fragment-operations loop): small, large and off-screen triangles,
/// overlapping, at depths including both ends.
#[test]
fn constant_depth_triangles_without_varyings_draw_as_with_barycentrics() {
    let (w, h) = (96u32, 72u32);
    let mut rnd = common::xorshift(0x7e57_c0deu32);
    let tris: Vec<FlatTriangle> = (0..800)
        .map(|_| {
            let r = [1, 3, 10, 40, 200][rnd(5) as usize] * 256;
            let (cx, cy) = (rnd((w + 40) * 256) as i32 - 20 * 256, rnd((h + 40) * 256) as i32 - 20 * 256);
            let p = core::array::from_fn(|_| (cx + rnd(2 * r) as i32 - r as i32, cy + rnd(2 * r) as i32 - r as i32));
            let z = Depth([0, u32::MAX, rnd(u32::MAX)][rnd(3) as usize]);
            (p, z, Rgb565::new(rnd(32) as u8, rnd(64) as u8, rnd(32) as u8))
        })
        .collect();
    let masked = RasterState::new()
        .with_depth(DepthState::LESS_EQUAL_WRITE)
        .with_color_mask(fixel::color::ColorMask::new(true, false, true, true));
    for state in depth_and_blend_states().into_iter().chain([masked]) {
        let render = |one_varying: bool| {
            let (mut px, mut z) = (vec![Rgb565::BLACK; (w * h) as usize], vec![u32::MAX / 2; (w * h) as usize]);
            let mut fb =
                Framebuffer::new(ColorBuffer::new(&mut px, w, h).unwrap(), DepthBuffer::new(&mut z, w, h).unwrap())
                    .unwrap();
            let written: u32 = tris
                .iter()
                .map(|&(p, depth, c)| {
                    let shader = SolidColor(c);
                    if one_varying {
                        let v = p.map(|(x, y)| WindowVertex::new(x, y, depth, [Fx::ONE]));
                        raster::draw_triangle(&mut fb, v, &shader, &state)
                    } else {
                        let v = p.map(|(x, y)| WindowVertex::new(x, y, depth, []));
                        raster::draw_triangle(&mut fb, v, &shader, &state)
                    }
                })
                .sum();
            (px, z, written)
        };
        let (skipped, general) = (render(false), render(true));
        assert!(general.2 > 5000, "{state:?}: {}", general.2);
        assert_eq!(skipped, general, "{state:?}");
    }
}
