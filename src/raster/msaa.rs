//! Multisample rasterization (lecture 9, anti-aliasing): coverage and depth
//! at every sample position of a pixel, the fragment shaded once per pixel
//! per triangle, and a depth test per sample.
//!
//! # Coverage, exactly, per sample
//! Sample `s` of pixel `(i, j)` lies at `(256 i + 128 + dx_s, 256 j + 128 +
//! dy_s)` (sub-pixels). It is covered by a triangle exactly when the centre
//! of pixel `(i, j)` is covered by the same triangle moved by `(-dx_s,
//! -dy_s)`: the moved triangle's edge functions are `E(p + d_s)`, with the
//! same `A` and `B` (so the same top-left classification) and the constant
//! shifted. [`sample_setup`] sets the moved triangle up with
//! [`TriangleSetup::new`], and its [`Spans`] are the pixels whose sample
//! `s` is covered, row by row. Everything the single-sample rasterizer
//! guarantees therefore holds at every sample: exact integer edge tests, the
//! top-left rule, and no gap and no double hit along an edge two triangles
//! share. The moved triangle's barycentrics at a pixel centre are the
//! original's at the sample (the edge values are equal), so depth and
//! varyings at a sample come from the same planes.
//!
//! # Shading once per pixel
//! A pixel whose samples are all covered is shaded at its centre, exactly
//! as without anti-aliasing (the centre lies inside the samples' convex
//! hull, hence inside the triangle): interior pixels cost one fragment
//! shader call, as before, and get the same colour. A partly covered pixel
//! is shaded once at its first covered sample (in pattern order), like
//! Direct3D's centroid sampling, so varyings are never extrapolated outside
//! the triangle. The colour goes to every covered sample that passes its
//! depth test.
//!
//! # Depth per sample
//! Each sample's depth is the triangle's depth plane evaluated at the
//! sample position, stepped along the row from the sample's first covered
//! pixel; the test is early (before shading, skipping the shader when no
//! sample passes) and per sample, and a passing sample stores its own
//! depth.

use super::interpolate::{
    DepthPlane, FlatVaryings, Interpolation, LinearVaryings, PerspectiveVaryings, Varyings, WithBarycentrics,
};
use super::span::Spans;
use super::RasterState;
use crate::color::Merge;
use crate::fragment::{Fragment, FragmentShader};
use crate::setup::{CullMode, FrontFace, TriangleSetup};
use crate::target::{DepthFormat, DepthFunc, Framebuffer, PixelRect};

/// `t` moved by `-offset` (sub-pixels), set up for the pixels of `clip`:
/// its pixel centres are the positions `centre + offset` of the original
/// (see the [module docs](self)). Same vertex order and facing; `None`
/// when no such position is covered.
pub(crate) fn sample_setup<const N: usize>(
    t: &TriangleSetup<N>,
    offset: (i32, i32),
    clip: &PixelRect,
) -> Option<TriangleSetup<N>> {
    let v = t.vertices().map(|mut p| {
        p.x = p.x.wrapping_sub(offset.0);
        p.y = p.y.wrapping_sub(offset.1);
        p
    });
    // The area stays positive, so `Cw` faces the viewer exactly when the
    // original did, and nothing is reordered or culled.
    let front = if t.front_facing() { FrontFace::Cw } else { FrontFace::Ccw };
    TriangleSetup::new(v, *t.flat_varyings(), CullMode::None, front, clip)
}

/// Rasterizes `t` into the sample `planes` (plane `k` holds the sample at
/// `offsets[k]` from each pixel centre, in sub-pixels); returns the number
/// of pixels shaded and written. `t` must be set up for
/// [`SampleExtent::Pixel`](crate::setup::SampleExtent::Pixel) so that its
/// bounding box holds every pixel with a covered sample. Patterns of 4 and
/// 8 samples are supported (the loops are compiled for each); other counts
/// draw nothing.
pub(crate) fn fill<const N: usize, C, D, FS>(
    planes: &mut [Framebuffer<'_, C, D>],
    offsets: &[(i32, i32)],
    t: &TriangleSetup<N>,
    shader: &FS,
    state: &RasterState,
) -> u32
where
    C: Copy + Merge<FS::Color>,
    D: DepthFormat,
    FS: FragmentShader<N>,
{
    match state.interpolation {
        Interpolation::Perspective if N > 0 => {
            by_count(&PerspectiveVaryings::new(t), planes, offsets, t, shader, state)
        }
        Interpolation::Linear => by_count(&LinearVaryings::new(t), planes, offsets, t, shader, state),
        _ => by_count(&FlatVaryings::new(t), planes, offsets, t, shader, state),
    }
}

fn by_count<const N: usize, V, C, D, FS>(
    varyings: &V,
    planes: &mut [Framebuffer<'_, C, D>],
    offsets: &[(i32, i32)],
    t: &TriangleSetup<N>,
    shader: &FS,
    state: &RasterState,
) -> u32
where
    V: Varyings<N>,
    C: Copy + Merge<FS::Color>,
    D: DepthFormat,
    FS: FragmentShader<N>,
{
    let cx = Context { varyings, t, shader, state };
    match (planes.len(), offsets.len()) {
        (4, 4) => by_test::<N, V, C, D, FS, 4>(&cx, planes, offsets),
        (8, 8) => by_test::<N, V, C, D, FS, 8>(&cx, planes, offsets),
        _ => 0,
    }
}

/// The triangle-wide inputs of the sample loops.
struct Context<'a, const N: usize, V, FS> {
    varyings: &'a V,
    t: &'a TriangleSetup<N>,
    shader: &'a FS,
    state: &'a RasterState,
}

/// Compiles the loops for the common depth tests; any other test reads the
/// function at each sample.
fn by_test<const N: usize, V, C, D, FS, const S: usize>(
    cx: &Context<'_, N, V, FS>,
    planes: &mut [Framebuffer<'_, C, D>],
    offsets: &[(i32, i32)],
) -> u32
where
    V: Varyings<N>,
    C: Copy + Merge<FS::Color>,
    D: DepthFormat,
    FS: FragmentShader<N>,
{
    match cx.state.depth.func {
        DepthFunc::Less => fill_with::<N, V, C, D, FS, S>(cx, planes, offsets, |z, s| z < s),
        DepthFunc::LessEqual => fill_with::<N, V, C, D, FS, S>(cx, planes, offsets, |z, s| z <= s),
        f => fill_with::<N, V, C, D, FS, S>(cx, planes, offsets, move |z, s| f.passes(z, s)),
    }
}

/// One sample position's view of the triangle.
struct SampleView<const N: usize> {
    setup: TriangleSetup<N>,
    spans: core::iter::Peekable<Spans>,
}

fn fill_with<const N: usize, V, C, D, FS, const S: usize>(
    cx: &Context<'_, N, V, FS>,
    planes: &mut [Framebuffer<'_, C, D>],
    offsets: &[(i32, i32)],
    passes: impl Fn(D, D) -> bool,
) -> u32
where
    V: Varyings<N>,
    C: Copy + Merge<FS::Color>,
    D: DepthFormat,
    FS: FragmentShader<N>,
{
    let (t, varyings, shader) = (cx.t, cx.varyings, cx.shader);
    let Some(first) = planes.first() else { return 0 };
    let clip = t.bbox().intersect(&first.color.rect());
    let ox = first.color.rect().x0();
    let has_depth = planes.iter().all(|p| p.depth().is_some());
    let write = has_depth && cx.state.depth.write;
    let blend = cx.state.blend;
    let mut views: [Option<SampleView<N>>; S] = core::array::from_fn(|k| {
        let setup = sample_setup(t, offsets.get(k).copied().unwrap_or((0, 0)), &clip)?;
        let spans = Spans::within(&setup, &clip).peekable();
        Some(SampleView { setup, spans })
    });
    let depth_plane = DepthPlane::new(t);
    let dz = depth_plane.dx();
    let bary = t.barycentrics();
    let derivatives = WithBarycentrics { bary, varyings };
    let front_facing = t.front_facing();
    let mut written = 0u32;

    for j in clip.y0()..clip.y1() {
        // This row's span a..b of each sample (empty (0, 0) if none), the
        // pixels any sample covers (lo..hi) and those all cover (f0..f1).
        let mut span = [(0i32, 0i32); S];
        let (mut lo, mut hi, mut f0, mut f1) = (i32::MAX, i32::MIN, i32::MIN, i32::MAX);
        for (k, v) in views.iter_mut().enumerate() {
            match v.as_mut().and_then(|v| v.spans.next_if(|s| s.y == j)) {
                Some(s) => {
                    span[k] = (s.x0, s.x1);
                    lo = lo.min(s.x0);
                    hi = hi.max(s.x1);
                    f0 = f0.max(s.x0);
                    f1 = f1.min(s.x1);
                }
                None => f1 = i32::MIN,
            }
        }
        if lo >= hi {
            continue;
        }
        if f0 >= f1 {
            (f0, f1) = (hi, hi); // no pixel has every sample covered
        }
        let (a, b) = ((lo - ox) as usize, (hi - ox) as usize);
        let mut it = planes.iter_mut();
        let mut rows: [(&mut [C], &mut [D]); S] = core::array::from_fn(|_| {
            let Some(p) = it.next() else { return (&mut [][..], &mut [][..]) };
            let (c, d) = p.split();
            let c = c.row_mut(j).and_then(|r| r.get_mut(a..b)).unwrap_or(&mut []);
            let d = d.and_then(|d| d.row_mut(j)).and_then(|r| r.get_mut(a..b)).unwrap_or(&mut []);
            (c, d)
        });
        // Sample k's depth accumulator at pixel lo, from its own first
        // covered pixel (exact inside the triangle), stepped by dz.
        let mut z = [0i64; S];
        for (k, v) in views.iter().enumerate() {
            if let (Some(v), (s0, s1)) = (v, span[k]) {
                if s0 < s1 {
                    let z0 = depth_plane.start(v.setup.barycentrics().at(s0, j));
                    z[k] = z0.wrapping_sub(dz.wrapping_mul((s0 - lo) as i64));
                }
            }
        }
        // The centre accumulators of the fully covered run f0..f1.
        let l = bary.at(f0.min(hi - 1), j);
        let mut acc = varyings.start(l);
        let mut zc = depth_plane.start(l);
        // Partly covered pixels lo..f0 and f1..hi, fully covered f0..f1.
        let mut x = lo;
        while x < hi {
            let (end, interior) = if x < f0 {
                (f0, false)
            } else if x < f1 {
                (f1, true)
            } else {
                (hi, false)
            };
            for x in x..end {
                let i = (x - lo) as usize;
                let covered = if interior {
                    (1u32 << S) - 1
                } else {
                    let mut m = 0;
                    for (k, &(s0, s1)) in span.iter().enumerate() {
                        m |= ((s0 <= x && x < s1) as u32) << k;
                    }
                    m
                };
                // Early depth test of each covered sample.
                let zq: [D; S] = core::array::from_fn(|k| D::from_depth(DepthPlane::value(z[k])));
                let mut pass = covered;
                if has_depth {
                    for (k, (q, row)) in zq.iter().zip(&rows).enumerate() {
                        if !row.1.get(i).is_some_and(|&stored| passes(*q, stored)) {
                            pass &= !(1 << k);
                        }
                    }
                }
                if pass != 0 {
                    let shaded = if interior {
                        Some((varyings.value(&acc), DepthPlane::value(zc)))
                    } else {
                        // The first covered sample, in pattern order.
                        let k = covered.trailing_zeros() as usize;
                        views.get(k).and_then(Option::as_ref).map(|v| {
                            let l = v.setup.barycentrics().at(x, j);
                            (varyings.value(&varyings.start(l)), DepthPlane::value(z[k]))
                        })
                    };
                    let color = shaded.and_then(|(values, depth)| {
                        shader.shade(&Fragment::with_source(x, j, depth, front_facing, values, &derivatives))
                    });
                    if let Some(col) = color {
                        for (k, (c, d)) in rows.iter_mut().enumerate() {
                            if pass & (1 << k) != 0 {
                                if let Some(c) = c.get_mut(i) {
                                    C::merge(c, col, blend);
                                }
                                if let (true, Some(d)) = (write, d.get_mut(i)) {
                                    *d = zq[k];
                                }
                            }
                        }
                        written += 1;
                    }
                }
                for zk in &mut z {
                    *zk = zk.wrapping_add(dz);
                }
                if interior {
                    varyings.step(&mut acc);
                    zc = zc.wrapping_add(dz);
                }
            }
            x = end;
        }
    }
    written
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::setup::{SampleExtent, WindowVertex};
    use crate::target::Depth;

    fn setup(p: [(i32, i32); 3], clip: PixelRect) -> Option<TriangleSetup<0>> {
        let v = p.map(|(x, y)| WindowVertex::new(x, y, Depth::NEAR, []));
        TriangleSetup::with_extent(v, [], CullMode::None, FrontFace::Ccw, &clip, SampleExtent::Pixel)
    }

    #[test]
    fn a_moved_setup_samples_the_original_off_centre() {
        let clip = PixelRect::new(0, 0, 32, 32).unwrap();
        let t = setup([(300, 200), (6000, 900), (2500, 7000)], clip).unwrap();
        for off in [(-96, -32), (32, 96), (127, -127), (0, 0)] {
            let s = sample_setup(&t, off, &clip).unwrap();
            for j in 0..32 {
                for i in 0..32 {
                    let (x, y) = ((i << 8) + 128 + off.0 as i64, (j << 8) + 128 + off.1 as i64);
                    let inside = t.edges().iter().all(|e| e.covers(x, y));
                    assert_eq!(s.covers(i as i32, j as i32), inside, "{off:?} ({i}, {j})");
                }
            }
            assert_eq!(s.front_facing(), t.front_facing());
            // Barycentrics at the moved centre are the original's at the sample.
            let e = t.edges();
            let (x, y) = (5 * 256 + 128 + off.0 as i64, 7 * 256 + 128 + off.1 as i64);
            let l = s.barycentrics().at(5, 7);
            let exact = |k: usize| (e[k].eval(x, y) as f64 / t.area2() as f64 * (1u64 << 30) as f64).floor() as i64;
            assert!((l.0 - exact(1)).abs() <= 1 && (l.1 - exact(2)).abs() <= 1);
        }
    }
}
