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
//! [`TriangleSetup::new`] (supersampling rasterizes each sample plane so),
//! and its [`Spans`](super::span::Spans) are the pixels whose sample `s` is
//! covered, row by row; `SampleSpans` walks those spans of all samples at
//! once, with exact integer steps, and equals them. Everything the
//! single-sample rasterizer guarantees therefore holds at every sample:
//! exact integer edge tests, the top-left rule, and no gap and no double
//! hit along an edge two triangles share. Depth and varyings at a sample
//! come from the triangle's planes at the sample's barycentrics
//! (`SubpixelBarycentrics`, exact at every sample).
//!
//! # Shading once per pixel
//! A pixel whose samples are all covered is shaded at its centre, as
//! without anti-aliasing (the centre lies inside the samples' convex hull,
//! hence inside the triangle): interior pixels cost one fragment shader
//! call, as before, and get the same colour (up to the rounding of where a
//! row's interpolation starts; equal on the fill scene, tested). A partly
//! covered pixel
//! is shaded once at its first covered sample (in pattern order), like
//! Direct3D's centroid sampling, so varyings are never extrapolated outside
//! the triangle. The colour goes to every covered sample that passes its
//! depth test.
//!
//! # Depth per sample
//! Each sample's depth is the triangle's depth plane at the sample
//! position: the plane at the pixel centre, stepped along the row, plus the
//! sample's triangle-wide offset, all modulo 2^64 (exact wherever the value
//! is read, inside the triangle), from one evaluation per row at a covered
//! sample. The test is early (before shading, skipping the shader when no
//! sample passes) and per sample, and a passing sample stores its own
//! depth.

use super::interpolate::{DepthAcc, DepthPlane, Varyings, WithBarycentrics, WithVaryings};
use super::RasterState;
use crate::color::Merge;
use crate::fragment::{Fragment, FragmentShader};
use crate::math::fixed_point::{SUBPIXEL_BITS, SUBPIXEL_HALF};
use crate::setup::{CullMode, FrontFace, TriangleSetup};
use crate::target::{DepthFormat, Framebuffer, PixelRect};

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

/// Most samples per pixel of a multisample pattern.
pub(crate) const MAX_MSAA_SAMPLES: usize = 8;

/// Rasterizes `t` into the sample `planes` (plane `k` holds the sample at
/// `offsets[k]` from each pixel centre, in sub-pixels; up to
/// [`MAX_MSAA_SAMPLES`], further planes are left alone); returns the number
/// of pixels shaded and written. `t` must be set up for
/// [`SampleExtent::Pixel`](crate::setup::SampleExtent::Pixel) so that its
/// bounding box holds every pixel with a covered sample.
///
/// The loops are compiled once per interpolation mode (the sample count and
/// the depth test are read at run time): about 13 KB of Cortex-M4 code
/// each, where specialising them for 4 and 8 samples and three depth tests
/// as well took 250 KB — more than a small device's flash.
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
    state.interpolation.dispatch(t, MsaaFill { planes, offsets, t, shader, state })
}

/// [`fill`] once the interpolation mode is a type.
struct MsaaFill<'p, 'b, 'o, 't, 's, 'r, C, D, const N: usize, FS> {
    planes: &'p mut [Framebuffer<'b, C, D>],
    offsets: &'o [(i32, i32)],
    t: &'t TriangleSetup<N>,
    shader: &'s FS,
    state: &'r RasterState,
}

impl<C, D, const N: usize, FS> WithVaryings<N> for MsaaFill<'_, '_, '_, '_, '_, '_, C, D, N, FS>
where
    C: Copy + Merge<FS::Color>,
    D: DepthFormat,
    FS: FragmentShader<N>,
{
    type Output = u32;
    fn run<V: Varyings<N>>(self, varyings: &V) -> u32 {
        fill_with(varyings, self.planes, self.offsets, self.t, self.shader, self.state)
    }
}

/// One edge of a triangle, stepped row by row for every sample: the
/// column bound `floor(K_k / den)` of sample `k` as quotient `q[k]` and
/// remainder `r[k]` (see [`SampleSpans`]); for a horizontal edge (`den`
/// 0), `q[k]` is the edge value at the sample and `step_q` its row step.
#[derive(Clone, Copy, Debug)]
struct EdgeSteps<const S: usize> {
    left: bool,
    den: i64,
    step_q: i64,
    step_r: i64,
    q: [i64; S],
    r: [i64; S],
}

/// The covered pixels of every sample position, row by row: the spans of
/// the triangles moved by each sample's offset (see the [module
/// docs](self)), walked together.
///
/// For sample `k` at `(dx, dy)` from the centre, row `j`, and an edge with
/// `A != 0`, pixel `x0 + i` is inside the edge's half-plane when
/// `256 A i + K >= 0` with `K = A (128 + dx) + B (256 j + 128 + dy) + C +
/// bias + 256 A x0` — the centre test of [`Spans`](super::span::Spans) for the moved triangle.
/// A left edge (`A > 0`) bounds the span by `i >= -floor(K / 256|A|)`, a
/// right edge by `i <= floor(K / 256|A|)`; a horizontal edge keeps or drops
/// the whole row. From one row to the next `K` grows by `256 B` for every
/// sample, so the quotients and remainders step exactly by the same
/// `256 B = step_q 256|A| + step_r`: a few additions per edge, sample and
/// row, no setup per sample and no multiplication per row. Equal to the
/// moved triangles' [`TriangleSetup::covers`] at every pixel, hence to their
/// [`Spans`](super::span::Spans) (tested).
#[derive(Clone, Debug)]
struct SampleSpans<const S: usize> {
    edges: [EdgeSteps<S>; 3],
    /// Samples in use, at most `S`.
    n: usize,
    x0: i32,
    width: i64,
}

impl<const S: usize> SampleSpans<S> {
    /// The walker for the first `n` of `offsets`, `t`'s rows from `j0`,
    /// columns `x0..x0 + width`.
    fn new<const N: usize>(
        t: &TriangleSetup<N>,
        offsets: &[(i32, i32); S],
        n: usize,
        x0: i32,
        j0: i32,
        width: i64,
    ) -> Self {
        let edges = t.edges().map(|e| {
            let y = ((j0 as i64) << SUBPIXEL_BITS) + SUBPIXEL_HALF as i64;
            let base = e.b * y + e.c + e.bias;
            let step = e.b << SUBPIXEL_BITS;
            if e.a == 0 {
                let q = offsets.map(|(_, dy)| base + e.b * dy as i64);
                return EdgeSteps { left: false, den: 0, step_q: step, step_r: 0, q, r: [0; S] };
            }
            let den = e.a.abs() << SUBPIXEL_BITS;
            let base = base + e.a * (SUBPIXEL_HALF as i64 + ((x0 as i64) << SUBPIXEL_BITS));
            let k = offsets.map(|(dx, dy)| base + e.a * dx as i64 + e.b * dy as i64);
            EdgeSteps {
                left: e.a > 0,
                den,
                step_q: step.div_euclid(den),
                step_r: step.rem_euclid(den),
                q: k.map(|k| k.div_euclid(den)),
                r: k.map(|k| k.rem_euclid(den)),
            }
        });
        Self { edges, n: n.min(S), x0, width }
    }

    /// The spans `a..b` of each sample on the current row (`(0, 0)` when
    /// empty), then one row down.
    #[inline]
    fn next_row(&mut self) -> [(i32, i32); S] {
        let mut lo = [0i64; S];
        let mut hi = [self.width - 1; S];
        for e in &mut self.edges {
            for k in 0..self.n {
                if e.den == 0 {
                    if e.q[k] < 0 {
                        hi[k] = -1;
                    }
                    e.q[k] += e.step_q;
                    continue;
                }
                if e.left {
                    lo[k] = lo[k].max(-e.q[k]);
                } else {
                    hi[k] = hi[k].min(e.q[k]);
                }
                e.q[k] += e.step_q;
                e.r[k] += e.step_r;
                if e.r[k] >= e.den {
                    e.r[k] -= e.den;
                    e.q[k] += 1;
                }
            }
        }
        // lo and hi lie within the bounding box when lo <= hi.
        core::array::from_fn(|k| {
            if k < self.n && lo[k] <= hi[k] {
                (self.x0 + lo[k] as i32, self.x0 + hi[k] as i32 + 1)
            } else {
                (0, 0)
            }
        })
    }
}

/// The sub-pixel coordinate of a sample `d` from the centre of pixel
/// column (or row) `i`.
#[inline(always)]
fn sample_x(i: i32, d: i32) -> i64 {
    ((i as i64) << SUBPIXEL_BITS) + SUBPIXEL_HALF as i64 + d as i64
}

// Not inlined into `fill`: one frame per interpolation mode would
// otherwise share the stack (4.6 KB on a Cortex-M4 instead of 1.5 KB).
#[inline(never)]
fn fill_with<const N: usize, V, C, D, FS>(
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
    const S: usize = MAX_MSAA_SAMPLES;
    let n = planes.len().min(offsets.len()).min(S);
    let func = state.depth.func;
    let Some(first) = planes.first() else { return 0 };
    let clip = t.bbox().intersect(&first.color.rect());
    let ox = first.color.rect().x0();
    let has_depth = planes.iter().take(n).all(|p| p.depth().is_some());
    let write = has_depth && state.depth.write;
    let blend = state.blend;
    let mut pos = [(0i32, 0i32); S];
    for (p, o) in pos.iter_mut().zip(offsets) {
        *p = *o;
    }
    let mut walker = SampleSpans::new(t, &pos, n, clip.x0(), clip.y0(), clip.width() as i64);
    let depth_plane = DepthPlane::new(t);
    let dz = <i64 as DepthAcc>::dx(&depth_plane);
    let depth = |acc: i64| acc.depth();
    let Some(exact) = t.subpixel_barycentrics() else { return 0 };
    let bary = t.plane_barycentrics();
    let step = bary.step_x();
    let derivatives = WithBarycentrics { bary, varyings };
    let front_facing = t.front_facing();
    // Barycentrics and depth of sample k minus those of the pixel centre:
    // triangle-wide constants (from vertex 0, where nothing saturates),
    // exact modulo 2^64 like every plane evaluation.
    let v0 = t.vertices()[0];
    let (vx, vy) = (v0.x as i64, v0.y as i64);
    let l0 = exact.at(vx, vy);
    let dl: [(i64, i64); S] = core::array::from_fn(|k| {
        if k >= n {
            return (0, 0);
        }
        let (dx, dy) = pos[k];
        let l = exact.at(vx + dx as i64, vy + dy as i64);
        (l.0.wrapping_sub(l0.0), l.1.wrapping_sub(l0.1))
    });
    let plane = t.plane(t.vertices().map(|p| p.depth.0 as i64));
    let dzs: [i64; S] = dl.map(|l| plane.at(l).wrapping_sub(plane.at((0, 0))));
    let mut written = 0u32;

    for j in clip.y0()..clip.y1() {
        // This row's span a..b of each sample (empty (0, 0) if none), the
        // pixels any sample covers (lo..hi) and those all cover (f0..f1).
        let span = walker.next_row();
        let (mut lo, mut hi, mut f0, mut f1) = (i32::MAX, i32::MIN, i32::MIN, i32::MAX);
        for &(s0, s1) in &span[..n] {
            if s0 < s1 {
                lo = lo.min(s0);
                hi = hi.max(s1);
                f0 = f0.max(s0);
                f1 = f1.min(s1);
            } else {
                f1 = i32::MIN;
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
            let c = c.row_span_mut(j, a, b).unwrap_or(&mut []);
            let d = d.and_then(|d| d.row_span_mut(j, a, b)).unwrap_or(&mut []);
            (c, d)
        });
        // Barycentrics and depth at the centre of pixel lo, from the first
        // covered sample of the row (inside the triangle, so evaluated
        // without saturation), kept modulo 2^64: the centre may lie outside
        // the triangle, but every value read (at a covered sample, or at
        // the centre of a fully covered pixel) lies inside, so its bits are
        // exact.
        let kr = span.iter().position(|&(s0, s1)| s0 < s1).unwrap_or(0);
        let ((s0, _), (dx, dy)) = (span[kr], pos[kr]);
        let lr = exact.at(sample_x(s0, dx), sample_x(j, dy));
        let back = (s0 - lo) as i64;
        let mut lc = (
            lr.0.wrapping_sub(dl[kr].0).wrapping_sub(back.wrapping_mul(step.0)),
            lr.1.wrapping_sub(dl[kr].1).wrapping_sub(back.wrapping_mul(step.1)),
        );
        let mut zc =
            <i64 as DepthAcc>::start(&depth_plane, lr).wrapping_sub(dzs[kr]).wrapping_sub(back.wrapping_mul(dz));
        // The varyings of the fully covered run f0..f1, stepped from f0 as
        // in the single-sample rasterizer.
        let mut acc = if f0 < f1 { Some(varyings.start(bary.at(f0, j))) } else { None };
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
                    (1u32 << n) - 1
                } else {
                    let mut m = 0;
                    for (k, &(s0, s1)) in span[..n].iter().enumerate() {
                        m |= ((s0 <= x && x < s1) as u32) << k;
                    }
                    m
                };
                // Early depth test of each covered sample.
                let zq: [D; S] = core::array::from_fn(|k| D::from_depth(depth(zc.wrapping_add(dzs[k]))));
                let mut pass = covered;
                if has_depth {
                    for (k, (q, row)) in zq.iter().zip(&rows).enumerate().take(n) {
                        if !row.1.get(i).is_some_and(|&stored| func.passes(*q, stored)) {
                            pass &= !(1 << k);
                        }
                    }
                }
                if pass != 0 {
                    let shaded = match (&acc, interior) {
                        (Some(acc), true) => Some((varyings.value(acc), depth(zc))),
                        _ => {
                            // The first covered sample, in pattern order.
                            let k = covered.trailing_zeros() as usize;
                            dl.get(k).map(|d| {
                                let l = (lc.0.wrapping_add(d.0), lc.1.wrapping_add(d.1));
                                (varyings.value(&varyings.start(l)), depth(zc.wrapping_add(dzs[k])))
                            })
                        }
                    };
                    let color = shaded.and_then(|(values, depth)| {
                        shader.shade(&Fragment::with_source(x, j, depth, front_facing, values, &derivatives))
                    });
                    if let Some(col) = color {
                        for (k, (c, d)) in rows.iter_mut().enumerate().take(n) {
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
                zc = zc.wrapping_add(dz);
                lc = (lc.0.wrapping_add(step.0), lc.1.wrapping_add(step.1));
                if let (Some(acc), true) = (&mut acc, interior) {
                    varyings.step(acc);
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
    fn sample_spans_equal_the_moved_setups() {
        let clip = PixelRect::new(-8, -8, 40, 40).unwrap();
        let mut s = 0x5eed_1234u32;
        let mut rnd = |m: i32| {
            s ^= s << 13;
            s ^= s >> 17;
            s ^= s << 5;
            (s % (2 * m as u32)) as i32 - m
        };
        let pattern4 = [(-32, -96), (96, -32), (-96, 32), (32, 96)];
        for n in 0..1500 {
            let scale = [300, 2500, 9000][n % 3];
            let c = 16 * 256;
            let p = [(); 3].map(|_| (c + rnd(scale), c + rnd(scale)));
            let p = if n % 7 == 0 { [p[0], (p[1].0, p[0].1), p[2]] } else { p }; // horizontal edges
            let Some(t) = setup(p, clip) else { continue };
            let b = t.bbox();
            let mut walker = SampleSpans::new(&t, &pattern4, 4, b.x0(), b.y0(), b.width() as i64);
            for j in b.y0()..b.y1() {
                let spans = walker.next_row();
                for (k, &off) in pattern4.iter().enumerate() {
                    let moved = sample_setup(&t, off, &clip);
                    for i in b.x0()..b.x1() {
                        let inside = spans[k].0 <= i && i < spans[k].1;
                        assert_eq!(
                            inside,
                            moved.as_ref().is_some_and(|m| m.covers(i, j)),
                            "{p:?} sample {k} ({i}, {j})"
                        );
                    }
                }
            }
        }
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
            // Within the integer-linear form's bound (Barycentrics): 1 unit
            // plus one per pixel from the origin, plus the reciprocal's.
            let bound = 2 + 5 + 7;
            assert!((l.0 - exact(1)).abs() <= bound && (l.1 - exact(2)).abs() <= bound, "{l:?}");
        }
    }
}
