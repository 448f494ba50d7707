//! [`TriangleSetup`]: everything the rasterizer needs for one triangle,
//! computed once — orientation, culling, edge functions, the pixel bounding
//! box and the barycentric gradients that drive attribute interpolation
//! (left out when no plane needs them: no varyings and one depth).

use super::{CullMode, EdgeFunction, FrontFace, WindowVertex};
use crate::math::fixed_point::{MAX_WINDOW_COORD, SUBPIXEL_BITS, SUBPIXEL_HALF, SUBPIXEL_ONE};
use crate::math::{Fx, Reciprocal};
use crate::target::PixelRect;

/// Fractional bits of barycentric coordinates and of the extra precision
/// kept below every interpolated attribute.
pub(crate) const BARY_BITS: u32 = 30;

/// Vertex depths are clamped to `[DEPTH_MARGIN, 2^32 - 1 - DEPTH_MARGIN]`
/// (see `raster::interpolate`: the drift of a depth accumulator over the
/// longest span stays inside it).
pub(crate) const DEPTH_MARGIN: u32 = 1 << 15;

/// Barycentric coordinates of the triangle as functions of the pixel.
///
/// `lambda_k(p) = E_k(p) / area2`, in 0.30 fixed point, where `E_k` is the
/// edge function of the edge opposite vertex `k` (lecture 9: "a barycentric
/// coordinate is a signed distance from a line", scaled so it is 1 at its
/// vertex). Only `lambda_1` and `lambda_2` are kept: `lambda_0 = 1 - l1 - l2`.
///
/// They are evaluated exactly (rounded down) once, at the centre of the
/// *origin* pixel (the top-left pixel of the vertices' bounding box, a
/// function of the vertices alone, never of a clip or band rectangle), and
/// are an integer-linear function of the pixel from there:
///
/// `lambda(i, j) = lambda(o) + (i - o_x) step_x + (j - o_y) step_y`
///
/// with the per-pixel steps rounded down. So any pixel's value is the same
/// whether it is evaluated directly or reached by stepping from a
/// neighbour (integer arithmetic, exact), and the error against the exact
/// quotient is below `1 + |i - o_x| + |j - o_y|` units of 2^-30 plus the
/// reciprocal's relative 2^-30.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Barycentrics {
    origin: (i32, i32),
    at_origin: (i64, i64),
    dx1: i64,
    dx2: i64,
    dy1: i64,
    dy2: i64,
}

impl Barycentrics {
    /// `(lambda_1, lambda_2)` at the centre of pixel `(i, j)`, 0.30 fixed point.
    #[inline]
    #[must_use]
    pub fn at(&self, i: i32, j: i32) -> (i64, i64) {
        // Window coordinates are below 2^24 in magnitude (MAX_WINDOW_COORD),
        // so the offsets fit easily; wrapping arithmetic is exact modulo
        // 2^64 and the true values are bounded inside the triangle.
        let (di, dj) = ((i as i64).wrapping_sub(self.origin.0 as i64), (j as i64).wrapping_sub(self.origin.1 as i64));
        (
            self.at_origin.0.wrapping_add(di.wrapping_mul(self.dx1)).wrapping_add(dj.wrapping_mul(self.dy1)),
            self.at_origin.1.wrapping_add(di.wrapping_mul(self.dx2)).wrapping_add(dj.wrapping_mul(self.dy2)),
        )
    }

    /// The change of `(lambda_1, lambda_2)` from one pixel to the next in x.
    #[inline]
    #[must_use]
    pub fn step_x(&self) -> (i64, i64) {
        (self.dx1, self.dx2)
    }

    /// The largest bit length of the four per-pixel steps' magnitudes.
    #[inline]
    fn step_bits(&self) -> u32 {
        let m = self.dx1.unsigned_abs() | self.dx2.unsigned_abs() | self.dy1.unsigned_abs() | self.dy2.unsigned_abs();
        64 - m.leading_zeros()
    }

    /// A bound on `|lambda_k - lambda_k*|` (units of 2^-30) at the centre of
    /// every pixel `(i, j)` inside the triangle whose offsets from the
    /// origin `o`, `di = i - o_x` and `dj = j - o_y`, are non-negative with
    /// `di + dj < reach`, for steps of bit length at most `step_bits`;
    /// `lambda_k* = 2^30 E_k / area2` is the exact value. `u64::MAX` where
    /// no useful bound exists.
    ///
    /// Each [`Reciprocal::mul_floor`] has a relative error below 2^-30 plus
    /// the floor's 1, so a step `s` (`|s| < S = 2^step_bits`) is off by
    /// `e_s < 1 + 2^-30 |s*| <= 3 + S / 2^29`. The origin's value is off by
    /// less than `1 + 2^-30 |lambda*(o)|`, and `|lambda*(o)| <= 2^30 + reach
    /// (S + e_s)` for a pixel inside the triangle (where `0 <= lambda* <=
    /// 2^30`) within `reach`; each of the `di + dj` steps adds `e_s`. Hence
    /// the error is below `3 + reach (e_s + 2 + (S + e_s) / 2^30)`.
    pub(crate) const fn error_bound(reach: u64, step_bits: u32) -> u64 {
        if step_bits > 40 {
            return u64::MAX;
        }
        let s = 1u64 << step_bits;
        let e_s = 3 + (s >> 29);
        let per_pixel = e_s + 2 + ((s + e_s) >> 30) + 1;
        reach.saturating_mul(per_pixel).saturating_add(3)
    }

    /// [`error_bound`](Self::error_bound) for the triangles that
    /// [`TriangleSetup::has_small_barycentric_error`]: a box reaching fewer
    /// than 2^11 pixels from the origin, steps below 2^33.
    pub(crate) const SMALL_ERROR: u64 = Self::error_bound(1 << 11, 33);

    /// The barycentrics of a triangle with edge functions `edges` (edge `k`
    /// opposite vertex `k`) and positive doubled area `area2`, from origin
    /// pixel `(i0, j0)`; `None` only for a zero area.
    #[inline(always)]
    fn of(edges: &[EdgeFunction; 3], area2: i64, (i0, j0): (i32, i32)) -> Option<Self> {
        let recip_area = Reciprocal::of(area2 as u64)?;
        // d(lambda)/dx per pixel = 256 A / area2; beyond +-1 per pixel no two
        // neighbouring centres can both be inside, so saturation is harmless.
        let step = |c: i64| recip_area.mul_floor(c << SUBPIXEL_BITS, BARY_BITS);
        // The origin: the unclipped box's top-left pixel centre.
        let (ox, oy) = ((i0 << SUBPIXEL_BITS) + SUBPIXEL_HALF, (j0 << SUBPIXEL_BITS) + SUBPIXEL_HALF);
        let exact = |e: &EdgeFunction| recip_area.mul_floor(e.eval(ox as i64, oy as i64), BARY_BITS);
        Some(Self {
            origin: (i0, j0),
            at_origin: (exact(&edges[1]), exact(&edges[2])),
            dx1: step(edges[1].a),
            dx2: step(edges[2].a),
            dy1: step(edges[1].b),
            dy2: step(edges[2].b),
        })
    }

    /// Zero at every pixel, from origin pixel `origin`: what a triangle
    /// whose planes are all constant evaluates them with (each plane is
    /// then its vertex 0 value, which is every vertex's).
    #[inline(always)]
    fn constant_at(origin: (i32, i32)) -> Self {
        Self { origin, at_origin: (0, 0), dx1: 0, dx2: 0, dy1: 0, dy2: 0 }
    }

    /// Pixel `(i, j)` relative to the origin pixel, where every
    /// [`LinearPlane`] is evaluated by two small products.
    #[inline(always)]
    pub(crate) fn offset(&self, i: i32, j: i32) -> PixelOffset {
        PixelOffset(i as i64 - self.origin.0 as i64, j as i64 - self.origin.1 as i64)
    }

    /// The change of `(lambda_1, lambda_2)` from one pixel to the next in y.
    #[inline]
    #[must_use]
    pub fn step_y(&self) -> (i64, i64) {
        (self.dy1, self.dy2)
    }
}

/// Barycentrics at any sub-pixel position, each evaluated exactly (rounded
/// down) from the edge functions: `lambda_k(x, y) = floor(2^30 E_k(x, y) /
/// area2)`. For sample positions off the pixel centres (multisampling);
/// the pixel-centre values of [`Barycentrics`] are the integer-linear form.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub(crate) struct SubpixelBarycentrics {
    e1: EdgeFunction,
    e2: EdgeFunction,
    recip_area: Reciprocal,
}

impl SubpixelBarycentrics {
    /// `(lambda_1, lambda_2)` at sub-pixel position `(x, y)`, 0.30 fixed point.
    #[inline]
    pub fn at(&self, x: i64, y: i64) -> (i64, i64) {
        (
            self.recip_area.mul_floor(self.e1.eval(x, y), BARY_BITS),
            self.recip_area.mul_floor(self.e2.eval(x, y), BARY_BITS),
        )
    }
}

/// A pixel relative to a triangle's origin pixel (see [`Barycentrics`]);
/// both offsets are below 2^16 in magnitude for any pixel of a frame, and
/// non-negative for a pixel of the triangle's box (the origin is its
/// top-left pixel), the only pixels a span visits.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub(crate) struct PixelOffset(pub i64, pub i64);

/// An attribute as a plane over the triangle: `a(p) = a0 + l1 (a1 - a0) +
/// l2 (a2 - a0)`, evaluated in units of 2^-30 of the attribute's raw value.
///
/// Inside the triangle the value is a convex combination of the vertex
/// values, so for raw values below 2^32 it stays below 2^62: `i64` holds it.
/// With the barycentrics integer-linear in the pixel, so is the plane:
/// `a(i, j) = a(o) + (i - o_x) dx + (j - o_y) dy` exactly (wrapping
/// arithmetic is exact modulo 2^64, and the true values are bounded), which
/// [`at_offset`](Self::at_offset) evaluates with two small products.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub(crate) struct LinearPlane {
    base: i64,
    d1: i64,
    d2: i64,
    /// The value at the origin pixel.
    at_origin: i64,
    /// The per-pixel steps in x and y modulo 2^64, for
    /// [`at_offset`](Self::at_offset).
    wrapping_step: (i64, i64),
    /// Per-pixel step in x, saturating (a step that saturates belongs to a
    /// sliver thinner than a pixel, where it is never taken).
    pub dx: i64,
    /// Per-pixel step in y, saturating.
    pub dy: i64,
}

impl LinearPlane {
    /// The accumulator at barycentrics `(l1, l2)`.
    #[inline]
    pub fn at(&self, l: (i64, i64)) -> i64 {
        // Wrapping arithmetic: inside the triangle the result is bounded (see
        // the type docs), outside it is never used.
        self.base.wrapping_add(l.0.wrapping_mul(self.d1)).wrapping_add(l.1.wrapping_mul(self.d2))
    }

    /// The constant plane `a` (a raw integer, |a| < 2^32).
    pub fn constant(a: i64) -> Self {
        let base = a.wrapping_shl(BARY_BITS);
        Self { base, d1: 0, d2: 0, at_origin: base, wrapping_step: (0, 0), dx: 0, dy: 0 }
    }

    /// Whether the plane is the same at every pixel ([`at_offset`](Self::at_offset)
    /// is the value at the origin for any offset): both steps zero.
    #[inline(always)]
    pub fn is_constant(&self) -> bool {
        self.wrapping_step == (0, 0)
    }

    /// The smallest and largest of the three vertex values (raw integers).
    #[inline(always)]
    pub fn vertex_range(&self) -> (i64, i64) {
        let a0 = self.base >> BARY_BITS;
        let (a1, a2) = (a0.wrapping_add(self.d1), a0.wrapping_add(self.d2));
        (a0.min(a1).min(a2), a0.max(a1).max(a2))
    }

    /// Whether [`dx`](Self::dx) is the exact step of
    /// [`at_offset`](Self::at_offset) (it saturates only for slivers).
    #[inline(always)]
    pub fn dx_is_exact(&self) -> bool {
        self.dx == self.wrapping_step.0
    }

    /// The accumulator at a pixel: equal to [`at`](Self::at) of that pixel's
    /// barycentrics.
    #[inline(always)]
    pub fn at_offset(&self, o: PixelOffset) -> i64 {
        #[cfg(target_pointer_width = "64")]
        return self.at_offset_signed(o);
        // On 32-bit targets the offsets as the `u32`s they are: each
        // product is one widening multiply and one multiply-add, where the
        // sign-extended `i64` product took three multiplies.
        #[cfg(not(target_pointer_width = "64"))]
        return at_unsigned_offset(self.at_origin, self.wrapping_step, o.0 as u32, o.1 as u32);
    }

    /// [`at_offset`](Self::at_offset) with the offsets as `i64`s: the form
    /// of 64-bit targets (on others only the tests compare it with the
    /// unsigned one).
    #[inline(always)]
    #[cfg_attr(not(target_pointer_width = "64"), allow(dead_code))]
    pub fn at_offset_signed(&self, o: PixelOffset) -> i64 {
        let (sx, sy) = self.wrapping_step;
        self.at_origin.wrapping_add(o.0.wrapping_mul(sx)).wrapping_add(o.1.wrapping_mul(sy))
    }
}

/// `a + x sx + y sy` modulo 2^64 with unsigned offsets: for `x, y` the
/// values of non-negative `i64` offsets, the same as the `i64` sum.
#[inline(always)]
#[cfg_attr(target_pointer_width = "64", allow(dead_code))]
fn at_unsigned_offset(a: i64, (sx, sy): (i64, i64), x: u32, y: u32) -> i64 {
    let at = (a as u64).wrapping_add((x as u64).wrapping_mul(sx as u64));
    at.wrapping_add((y as u64).wrapping_mul(sy as u64)) as i64
}

/// Where in a pixel coverage is sampled, which decides the pixels a
/// [`TriangleSetup`] considers (its bounding box).
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Hash)]
pub enum SampleExtent {
    /// At the pixel centre only (single-sample rasterization): a triangle
    /// whose vertex bounding box holds no pixel centre is skipped.
    #[default]
    Centre,
    /// Anywhere in the pixel square (multisampling and supersampling, whose
    /// sample positions lie off the centre): the bounding box holds every
    /// pixel whose square meets the vertices' bounding box, so a triangle
    /// between pixel centres is kept for its samples.
    Pixel,
}

/// A triangle that passed [`TriangleSetup`]'s rejections (range, zero area,
/// culling, no pixel of the clip), oriented to a positive area with depths
/// clamped and its pixel box found, without edge functions and
/// barycentrics: what a display list keeps of a triangle, to set it up
/// again band by band.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub(crate) struct OrientedTriangle<const N: usize> {
    /// The vertices in the setup's order.
    pub vertices: [WindowVertex<N>; 3],
    /// The provoking vertex's varyings.
    pub flat: [Fx; N],
    /// The original facing.
    pub front_facing: bool,
    /// The coverage extent it was accepted for.
    pub extent: SampleExtent,
    /// The pixel box inside the clip it was accepted for.
    pub bbox: PixelRect,
}

/// Keeps a vertex depth inside the interpolation's margin, so interpolated
/// depth stays in `[0, 2^32)` without per-pixel clamps (see
/// raster::interpolate).
#[inline(always)]
fn clamp_depth<const N: usize>(p: &mut WindowVertex<N>) {
    p.depth.0 = clamped_depth(p.depth.0);
}

/// Depth `z` clamped to the margins (see [`clamp_depth`]).
#[inline(always)]
fn clamped_depth(z: u32) -> u32 {
    z.clamp(DEPTH_MARGIN, u32::MAX - DEPTH_MARGIN)
}

/// What setup knows of a triangle after orienting it: the order of its
/// vertices, positive area, pixel box in the clip and unclipped first pixel.
struct OrientedParts {
    /// The vertices in positive order, as indices into the given three.
    order: [usize; 3],
    area2: i64,
    bbox: PixelRect,
    origin: (i32, i32),
    /// [`TriangleSetup::vertex_extent`].
    vertex_extent: u8,
}

/// How far the geometry half sets a triangle up before handing it on: the
/// full [`TriangleSetup`] for drawing, or the [`OrientedTriangle`] a display
/// list stores.
pub(crate) trait SetupStage<const N: usize>: Copy {
    /// What a surviving triangle becomes.
    type Output;
    /// The triangle `v` (provoking varyings `flat`) for the pixels of
    /// `clip`, or `None` when it is skipped.
    #[inline(always)]
    fn run(
        self,
        v: [&WindowVertex<N>; 3],
        flat: [Fx; N],
        cull: CullMode,
        front_face: FrontFace,
        clip: &PixelRect,
    ) -> Option<Self::Output> {
        let passed = rejections_at(positions(v), cull, front_face)?;
        self.run_passed(v, flat, passed, clip)
    }
    /// [`run`](Self::run) for a triangle whose rejections gave `passed`
    /// ([`rejections_at`] of its positions).
    fn run_passed(
        self,
        v: [&WindowVertex<N>; 3],
        flat: [Fx; N],
        passed: Passed,
        clip: &PixelRect,
    ) -> Option<Self::Output>;
}

/// What a triangle that passed the setup's first tests keeps of them: its
/// non-zero signed area and its facing.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub(crate) struct Passed {
    area2: i64,
    front_facing: bool,
}

impl Passed {
    /// The result for a triangle of signed area `area2` that passed (for
    /// facing `front_face`).
    #[inline(always)]
    pub(crate) fn of(area2: i64, front_face: FrontFace) -> Self {
        Self { area2, front_facing: front_face.is_front(area2) }
    }

    /// The signed area: never 0.
    #[inline(always)]
    pub(crate) fn area2(&self) -> i64 {
        self.area2
    }
}

/// The window positions of `v`.
#[inline(always)]
pub(crate) fn positions<const N: usize>(v: [&WindowVertex<N>; 3]) -> [(i32, i32); 3] {
    [(v[0].x, v[0].y), (v[1].x, v[1].y), (v[2].x, v[2].y)]
}

/// [`SetupStage`] to the full [`TriangleSetup`], for samples within the
/// extent.
#[derive(Clone, Copy, Debug)]
pub(crate) struct FullSetup(pub SampleExtent);

impl<const N: usize> SetupStage<N> for FullSetup {
    type Output = TriangleSetup<N>;
    #[inline(always)]
    fn run_passed(self, v: [&WindowVertex<N>; 3], flat: [Fx; N], p: Passed, clip: &PixelRect) -> Option<Self::Output> {
        TriangleSetup::accepted(v, flat, p.area2, p.front_facing, clip, self.0)
    }
}

/// [`SetupStage`] to the [`OrientedTriangle`] only, for samples within the
/// extent.
#[derive(Clone, Copy, Debug)]
pub(crate) struct OrientOnly(pub SampleExtent);

impl<const N: usize> SetupStage<N> for OrientOnly {
    type Output = OrientedTriangle<N>;
    #[inline(always)]
    fn run_passed(self, v: [&WindowVertex<N>; 3], flat: [Fx; N], p: Passed, clip: &PixelRect) -> Option<Self::Output> {
        TriangleSetup::oriented_passed(v.map(|p| *p), flat, p, clip, self.0)
    }
}

/// A triangle ready for rasterization: oriented, culled, with exact edge
/// functions and clipped to a pixel rectangle.
///
/// # Guarantees
/// The signed area is positive (vertices reordered if needed), every vertex
/// lies within +-[`MAX_WINDOW_COORD`] pixels, and the pixel bounding box is
/// non-empty and inside the clip rectangle given to [`TriangleSetup::new`].
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct TriangleSetup<const N: usize> {
    vertices: [WindowVertex<N>; 3],
    edges: [EdgeFunction; 3],
    area2: i64,
    bary: Barycentrics,
    bbox: PixelRect,
    front_facing: bool,
    extent: SampleExtent,
    /// [`Barycentrics::step_bits`], computed once for every plane.
    step_bits: u8,
    /// [`vertex_extent`](Self::vertex_extent): a byte, in the padding
    /// beside the flags.
    vertex_extent: u8,
    flat: [Fx; N],
}

impl<const N: usize> TriangleSetup<N> {
    /// Sets up the triangle `v[0], v[1], v[2]` for the pixels of `clip`.
    ///
    /// `flat` are the varyings used for flat shading (those of the provoking
    /// vertex). Returns `None` — the triangle covers nothing — when it is
    /// degenerate (zero area), culled, outside `clip`, or has a coordinate
    /// beyond +-[`MAX_WINDOW_COORD`] pixels (a documented skip, never an
    /// overflow).
    #[must_use]
    pub fn new(
        v: [WindowVertex<N>; 3],
        flat: [Fx; N],
        cull: CullMode,
        front_face: FrontFace,
        clip: &PixelRect,
    ) -> Option<Self> {
        Self::with_extent(v, flat, cull, front_face, clip, SampleExtent::Centre)
    }

    /// [`new`](Self::new) for coverage sampled within `extent` of each
    /// pixel: with [`SampleExtent::Pixel`] the bounding box (and the
    /// rejection of triangles outside it) is conservative for any sample
    /// position inside the pixel square.
    #[must_use]
    #[inline]
    pub fn with_extent(
        v: [WindowVertex<N>; 3],
        flat: [Fx; N],
        cull: CullMode,
        front_face: FrontFace,
        clip: &PixelRect,
        extent: SampleExtent,
    ) -> Option<Self> {
        // The rejections first, inline in the caller: a culled triangle
        // (half of a closed mesh) costs no call and no copy of its vertices.
        let Passed { area2, front_facing } = rejections_at(positions(v.each_ref()), cull, front_face)?;
        Self::accepted(v.each_ref(), flat, area2, front_facing, clip, extent)
    }

    /// The triangle [`with_extent`](Self::with_extent) would set up, up to
    /// its pixel box only (no edge functions or barycentrics): what a
    /// display list stores. `None` exactly when `with_extent` is `None`.
    /// (The pipeline takes it as [`OrientOnly`]; the tests by name.)
    #[cfg(test)]
    pub(crate) fn oriented(
        v: [WindowVertex<N>; 3],
        flat: [Fx; N],
        cull: CullMode,
        front_face: FrontFace,
        clip: &PixelRect,
        extent: SampleExtent,
    ) -> Option<OrientedTriangle<N>> {
        let passed = rejections_at(positions(v.each_ref()), cull, front_face)?;
        Self::oriented_passed(v, flat, passed, clip, extent)
    }

    /// The [`OrientedTriangle`] of `v` (what [`OrientOnly`] stores) after
    /// the rejections, which gave `passed`.
    #[inline(always)]
    fn oriented_passed(
        v: [WindowVertex<N>; 3],
        flat: [Fx; N],
        passed: Passed,
        clip: &PixelRect,
        extent: SampleExtent,
    ) -> Option<OrientedTriangle<N>> {
        let Passed { area2, front_facing } = passed;
        let OrientedParts { order, bbox, .. } = Self::oriented_parts(v.each_ref(), area2, clip, extent)?;
        // Chosen as whole arrays: `v` is a value here, and copied by index
        // (`ordered`) it went through a `memcpy` call per triangle (the M4's
        // display-list recording pass +6 %).
        let mut vertices = if order[1] == 1 { v } else { [v[0], v[2], v[1]] };
        vertices.iter_mut().for_each(clamp_depth);
        Some(OrientedTriangle { vertices, flat, front_facing, extent, bbox })
    }

    /// [`with_extent`](Self::with_extent) after the rejections: `area2` is
    /// the non-zero signed area of `v`, every vertex within range.
    #[inline(never)]
    pub(crate) fn accepted(
        v: [&WindowVertex<N>; 3],
        flat: [Fx; N],
        area2: i64,
        front_facing: bool,
        clip: &PixelRect,
        extent: SampleExtent,
    ) -> Option<Self> {
        let OrientedParts { order, area2, bbox, origin: (i0, j0), vertex_extent } =
            Self::oriented_parts(v, area2, clip, extent)?;
        let pos = |k: usize| (v[order[k]].x, v[order[k]].y);
        // Every vertex within +-2^22 (the rejections).
        let edge = EdgeFunction::new_in_range;
        let edges = [edge(pos(1), pos(2)), edge(pos(2), pos(0)), edge(pos(0), pos(1))];
        // Flat shapes at one depth (2D overlays, the many-small scene) need
        // no barycentrics: one reciprocal and six wide products fewer (see
        // `has_constant_depth`, whose depths are these, clamped).
        let z = |k: usize| clamped_depth(v[k].depth.0);
        // Step bits at most 64: a byte, in the padding beside the flags
        // (0 for the constant barycentrics, whose steps are 0: known here,
        // where computed after the choice they were 25 instructions a
        // triangle on the M4).
        let (bary, step_bits) = if N == 0 && z(0) == z(1) && z(1) == z(2) {
            (Barycentrics::constant_at((i0, j0)), 0)
        } else {
            let bary = Barycentrics::of(&edges, area2, (i0, j0))?;
            (bary, bary.step_bits() as u8)
        };
        // Copied once, last, straight into the result: chosen as whole
        // arrays first (`*v` or `[v[0], v[2], v[1]]`), the vertices were
        // scalarised field by field and spilled (M4: about 170
        // instructions per triangle).
        let vertices = Self::ordered(v, order);
        Some(Self { vertices, edges, area2, bary, bbox, front_facing, extent, step_bits, vertex_extent, flat })
    }

    /// The order of `v` to a positive area, that area, the pixel box inside
    /// `clip` and the unclipped box's first pixel; `None` when the box is
    /// empty.
    #[inline(always)]
    fn oriented_parts(
        v: [&WindowVertex<N>; 3],
        area2: i64,
        clip: &PixelRect,
        extent: SampleExtent,
    ) -> Option<OrientedParts> {
        let (order, area2) = if area2 > 0 { ([0, 1, 2], area2) } else { ([0, 2, 1], -area2) };

        // Pixel (i, j) is a candidate when its centre lies inside the
        // vertices' bounding box: 256 i + 128 in [x_min, x_max]; for the
        // whole pixel, when [256 i, 256 i + 256) meets [x_min, x_max].
        let (mut xmin, mut xmax, mut ymin, mut ymax) = (i32::MAX, i32::MIN, i32::MAX, i32::MIN);
        for p in v {
            xmin = xmin.min(p.x);
            xmax = xmax.max(p.x);
            ymin = ymin.min(p.y);
            ymax = ymax.max(p.y);
        }
        let (lo, hi) = match extent {
            SampleExtent::Centre => (SUBPIXEL_HALF - 1, SUBPIXEL_HALF),
            SampleExtent::Pixel => (0, 0),
        };
        let i0 = (xmin + lo) >> SUBPIXEL_BITS;
        let i1 = ((xmax - hi) >> SUBPIXEL_BITS) + 1;
        let j0 = (ymin + lo) >> SUBPIXEL_BITS;
        let j1 = ((ymax - hi) >> SUBPIXEL_BITS) + 1;
        let (bx0, bx1) = (i0.max(clip.x0()), i1.min(clip.x1()));
        let (by0, by1) = (j0.max(clip.y0()), j1.min(clip.y1()));
        if bx0 >= bx1 || by0 >= by1 {
            return None;
        }
        // Inside `clip`, so the rectangle's guarantees hold.
        let bbox = PixelRect::new(bx0, by0, bx1, by1).ok()?;
        // Vertices within +-2^22: the extent fits an i32.
        let e = (xmax - xmin).max(ymax - ymin);
        let vertex_extent = ((e + SUBPIXEL_ONE - 1) >> SUBPIXEL_BITS).min(u8::MAX as i32) as u8;
        Some(OrientedParts { order, area2, bbox, origin: (i0, j0), vertex_extent })
    }

    /// `v` in `order`, depths clamped ([`clamp_depth`]).
    #[inline(always)]
    fn ordered(v: [&WindowVertex<N>; 3], order: [usize; 3]) -> [WindowVertex<N>; 3] {
        order.map(|k| {
            let mut p = *v[k];
            clamp_depth(&mut p);
            p
        })
    }

    /// The barycentrics at arbitrary sub-pixel positions (one reciprocal
    /// of the area; `None` never happens for a set-up triangle, whose area
    /// is positive).
    pub(crate) fn subpixel_barycentrics(&self) -> Option<SubpixelBarycentrics> {
        let recip_area = Reciprocal::of(self.area2 as u64)?;
        Some(SubpixelBarycentrics { e1: self.edges[1], e2: self.edges[2], recip_area })
    }

    /// The vertices, reordered so the signed area is positive.
    #[must_use]
    pub fn vertices(&self) -> &[WindowVertex<N>; 3] {
        &self.vertices
    }

    /// The edge functions; `edges()[k]` is the edge opposite vertex `k`.
    #[must_use]
    pub fn edges(&self) -> &[EdgeFunction; 3] {
        &self.edges
    }

    /// The larger of the vertices' extents along x and y in whole pixels,
    /// rounded up, at most 255 (so `vertex_extent() <= n` exactly when
    /// the extent is at most `n` pixels, for `n < 255`).
    #[must_use]
    pub(crate) fn vertex_extent(&self) -> u32 {
        self.vertex_extent as u32
    }

    /// Twice the triangle's area in sub-pixel units squared (positive).
    #[must_use]
    pub fn area2(&self) -> i64 {
        self.area2
    }

    /// The pixels whose centres (or, set up for [`SampleExtent::Pixel`], any
    /// of whose points) may be covered, clipped.
    #[must_use]
    pub fn bbox(&self) -> PixelRect {
        self.bbox
    }

    /// The sample extent the triangle was set up for.
    #[must_use]
    pub fn extent(&self) -> SampleExtent {
        self.extent
    }

    /// Whether the triangle faces the viewer.
    #[must_use]
    pub fn front_facing(&self) -> bool {
        self.front_facing
    }

    /// The barycentric coordinates as functions of the pixel (computed on
    /// each call for a triangle without varyings at one depth, whose setup
    /// leaves them out).
    #[must_use]
    pub fn barycentrics(&self) -> Barycentrics {
        if self.has_constant_depth() {
            // The area is positive, so its reciprocal exists.
            return Barycentrics::of(&self.edges, self.area2, self.bary.origin).unwrap_or(self.bary);
        }
        self.bary
    }

    /// The barycentrics the triangle's planes are evaluated with:
    /// [`barycentrics`](Self::barycentrics), or for a triangle whose only
    /// plane is constant (no varyings, one depth) the origin with zero
    /// steps, which give that plane its value at every pixel.
    #[inline(always)]
    pub(crate) fn plane_barycentrics(&self) -> &Barycentrics {
        &self.bary
    }

    /// Whether the plane barycentrics lie within
    /// [`Barycentrics::SMALL_ERROR`] (units of 2^-30) of their exact values
    /// at every pixel centre of the box inside the triangle: the box reaches
    /// fewer than 2^11 pixels from the unclipped box's first pixel (the
    /// origin), and the steps are below 2^33 (every triangle but slivers).
    /// Two compares, where the bound itself took a product.
    #[inline(always)]
    pub(crate) fn has_small_barycentric_error(&self) -> bool {
        // Offsets from the origin to one past the clipped box's last pixel:
        // every pixel's `di + dj` is below their sum.
        let (ox, oy) = self.bary.origin;
        let reach = (self.bbox.x1() as i64 - ox as i64) + (self.bbox.y1() as i64 - oy as i64);
        !self.has_constant_depth() && reach <= 1 << 11 && self.step_bits <= 33
    }

    /// Whether every plane over vertex values whose differences have at
    /// most `d_bits` bits steps exactly ([`LinearPlane::dx_is_exact`]):
    /// [`plane`](Self::plane) saturates no step when `step_bits + d_bits
    /// <= 62` (for a triangle with varyings; one without them at a constant
    /// depth takes other barycentrics for other planes).
    #[inline(always)]
    #[cfg_attr(not(any(test, fixel_narrow_long_multiply)), allow(dead_code))]
    pub(crate) fn steps_exactly(&self, d_bits: u32) -> bool {
        self.step_bits as u32 + d_bits <= 62
    }

    /// Whether the triangle has no varyings and one depth at its three
    /// vertices (after the clamp to the depth margins). Its only plane, the
    /// depth, is then constant, so setup leaves the barycentrics out: the
    /// stored ones are the origin with zero steps, which evaluate any
    /// constant plane exactly, and [`barycentrics`](Self::barycentrics)
    /// computes the real ones when asked.
    #[inline(always)]
    pub(crate) fn has_constant_depth(&self) -> bool {
        let z = |k: usize| self.vertices[k].depth;
        N == 0 && z(0) == z(1) && z(1) == z(2)
    }

    /// The varyings used for flat shading.
    #[must_use]
    pub fn flat_varyings(&self) -> &[Fx; N] {
        &self.flat
    }

    /// Whether the centre of pixel `(i, j)` is covered (the reference test:
    /// all three edge functions with the top-left bias).
    #[must_use]
    pub fn covers(&self, i: i32, j: i32) -> bool {
        let x = ((i as i64) << SUBPIXEL_BITS) + SUBPIXEL_HALF as i64;
        let y = ((j as i64) << SUBPIXEL_BITS) + SUBPIXEL_HALF as i64;
        self.edges.iter().all(|e| e.covers(x, y))
    }

    /// The plane through per-vertex values `a` (raw integers, |a| < 2^32).
    #[inline]
    pub(crate) fn plane(&self, a: [i64; 3]) -> LinearPlane {
        if self.has_constant_depth() && (a[1] != a[0] || a[2] != a[0]) {
            // Not the triangle's own (constant) plane: with its barycentrics proper.
            let bary = self.barycentrics();
            return self.plane_with(&bary, bary.step_bits(), a);
        }
        self.plane_with(&self.bary, self.step_bits as u32, a)
    }

    /// [`plane`](Self::plane) with barycentrics `bary`, whose steps have
    /// bit length `step_bits`.
    #[inline(always)]
    fn plane_with(&self, bary: &Barycentrics, step_bits: u32, a: [i64; 3]) -> LinearPlane {
        let (d1, d2) = (a[1].wrapping_sub(a[0]), a[2].wrapping_sub(a[0]));
        let (s1, s2) = bary.step_x();
        let (t1, t2) = bary.step_y();
        let wrapping_step = (
            s1.wrapping_mul(d1).wrapping_add(s2.wrapping_mul(d2)),
            t1.wrapping_mul(d1).wrapping_add(t2.wrapping_mul(d2)),
        );
        // The saturating steps equal the wrapping ones unless a product or
        // the sum may leave i64: |s| < 2^a and |d| < 2^b give |s d| < 2^(a+b),
        // and a sum of two below 2^62 stays below 2^63. Bit lengths are a
        // few instructions; the saturating products are long on 32-bit cores.
        // max(bits(|d1|), bits(|d2|)), on 64-bit targets as bits(|d1| |
        // |d2|), one count (on the M4 that form cost the fill loop a register
        // where `plane` inlines: +6 %).
        let bits = |v: u64| 64 - v.leading_zeros();
        let (a1, a2) = (d1.unsigned_abs(), d2.unsigned_abs());
        let d_bits = if cfg!(target_pointer_width = "64") { bits(a1 | a2) } else { bits(a1).max(bits(a2)) };
        let (dx, dy) = if step_bits + d_bits <= 62 {
            wrapping_step
        } else {
            (
                s1.saturating_mul(d1).saturating_add(s2.saturating_mul(d2)),
                t1.saturating_mul(d1).saturating_add(t2.saturating_mul(d2)),
            )
        };
        let mut p = LinearPlane { base: a[0].wrapping_shl(BARY_BITS), d1, d2, at_origin: 0, wrapping_step, dx, dy };
        p.at_origin = p.at(bary.at_origin);
        p
    }

    /// `1/w` of each vertex, normalised so the largest is in [2^29, 2^30]
    /// (0.30 fixed point; at least 1).
    pub(crate) fn inv_w_normalised(&self) -> [i64; 3] {
        let s = self.vertices.map(|v| v.inv_w.shift());
        let s_min = s[0].min(s[1]).min(s[2]);
        let mut q = [0i64; 3];
        for k in 0..3 {
            let sh = s[k] - s_min + 2;
            q[k] = if sh >= 64 { 1 } else { ((self.vertices[k].inv_w.mantissa() >> sh) as i64).max(1) };
        }
        q
    }
}

/// What a triangle with window positions `v` keeps of the setup's first
/// tests (its signed area and facing), or `None` exactly when
/// [`TriangleSetup::new`] (or any setup stage) rejects it before its pixel
/// box: a coordinate out of range, zero area, or `cull` removes it. The
/// pipeline asks this of a cached triangle before copying its vertices out
/// of the cache, and hands the answer on to [`SetupStage::run_passed`].
#[inline(always)]
pub(crate) fn rejections_at(v: [(i32, i32); 3], cull: CullMode, front_face: FrontFace) -> Option<Passed> {
    let limit = MAX_WINDOW_COORD << SUBPIXEL_BITS;
    // -limit < c < limit exactly when c + limit - 1 lies in
    // [0, 2 limit - 2]: one unsigned compare per coordinate (a wrapped
    // sum is far above it), and one branch for all six.
    let outside = |c: i32| c.wrapping_add(limit - 1) as u32 > (2 * limit - 2) as u32;
    if v.iter().fold(false, |out, p| out | outside(p.0) | outside(p.1)) {
        return None;
    }
    rejections_in_range(v, cull, front_face)
}

/// Whether a vertex inside the guard band (`|x|, |y| <= G w` with `G =`
/// [`GUARD_BAND`](crate::clip::GUARD_BAND) and `w >= W_MIN`: outcode 0)
/// projects, by a pipeline's viewport, inside +-[`MAX_WINDOW_COORD`]
/// pixels, so [`rejections_in_range`] may skip the coordinate test. The
/// viewport's origin is within `M =` [`MAX_TARGET_SIZE`](crate::MAX_TARGET_SIZE)
/// and its size at most `M` (`Pipeline::viewport_in` checks both), so the
/// window coordinate `x0 + (x / w + 1) W / 2` lies within `M + (G + 1) M /
/// 2` pixels, and the reciprocal's and the snap's errors add far less than
/// one. Asserted at compile time; tested on random vertices and viewports
/// (`guard_band_projections_are_in_range`).
pub(crate) const GUARD_BAND_IN_RANGE: bool = {
    let m = crate::MAX_TARGET_SIZE as i64;
    m + (crate::clip::GUARD_BAND as i64 + 1) * m / 2 + 1 < MAX_WINDOW_COORD as i64
};
const _: () = assert!(GUARD_BAND_IN_RANGE);

/// [`rejections_at`] for positions known to lie within
/// +-[`MAX_WINDOW_COORD`] pixels, without testing them: the projections,
/// by a pipeline's viewport, of vertices inside the guard band (outcode 0;
/// see [`GUARD_BAND_IN_RANGE`]). The coordinate test was about 20
/// instructions of every triangle a Cortex-M4 assembles.
#[inline(always)]
pub(crate) fn rejections_in_range(v: [(i32, i32); 3], cull: CullMode, front_face: FrontFace) -> Option<Passed> {
    // Within +-2^22 sub-pixels the differences fit an i32 and the products
    // are 32 x 32 -> 64-bit.
    let d = |k: usize| (v[k].0 - v[0].0, v[k].1 - v[0].1);
    let ((x1, y1), (x2, y2)) = (d(1), d(2));
    let mul = crate::math::wide_mul::widening_mul;
    let area2 = mul(x1, y2) - mul(x2, y1);
    if area2 == 0 {
        return None;
    }
    let front_facing = front_face.is_front(area2);
    if cull.culls(front_facing) {
        return None;
    }
    Some(Passed { area2, front_facing })
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::raster::interpolate::DepthPlane;
    use crate::target::Depth;
    use crate::test_rng::xorshift;

    fn wv(x: i32, y: i32) -> WindowVertex<0> {
        WindowVertex::new(x, y, Depth::NEAR, [])
    }

    /// What [`GUARD_BAND_IN_RANGE`] claims: vertices inside the guard band
    /// (outcode 0), projected by any viewport a pipeline allows (origin
    /// within `MAX_TARGET_SIZE`, size up to it), land inside the range that
    /// [`rejections_at`] tests, so [`rejections_in_range`] gives its answer.
    /// Vertices at the band's edges (`x = +-2 w`), at `W_MIN` and at huge
    /// `w`, in both clip spaces, on viewports at the limits.
    #[test]
    fn guard_band_projections_are_in_range() {
        use crate::clip::{ClipVolume, Outcode, GUARD_BAND, W_MIN};
        use crate::math::{DVec4, Fx64};
        use crate::setup::{ClipSpace, Viewport};
        use crate::vertex::ClipVertex;
        let mut rnd = xorshift(0x6A09_E667);
        let m = crate::MAX_TARGET_SIZE as i32;
        let limit = (MAX_WINDOW_COORD << SUBPIXEL_BITS) as i64;
        let w_min = (W_MIN.to_bits() as i64) << 16;
        let (mut inside, mut worst) = (0, 0i64);
        for k in 0..60_000u32 {
            let size = |r: &mut dyn FnMut(u32) -> u32| if k % 5 == 0 { m } else { 1 + r(m as u32) as i32 };
            let (w, h) = (size(&mut rnd), size(&mut rnd));
            let origin = |r: &mut dyn FnMut(u32) -> u32| match k % 4 {
                0 => m,
                1 => -m,
                _ => r(2 * m as u32 + 1) as i32 - m,
            };
            let (x0, y0) = (origin(&mut rnd), origin(&mut rnd));
            let space = if k % 2 == 0 { ClipSpace::NegOneToOne } else { ClipSpace::ZeroToOne };
            let vp = Viewport { rect: PixelRect::new(x0, y0, x0 + w, y0 + h).unwrap(), clip_space: space };
            let volume = ClipVolume::new(space);
            let p = [0; 3].map(|_| {
                let cw = match rnd(4) {
                    0 => w_min + rnd(4) as i64,
                    1 => 1 << 32,
                    2 => (rnd(u32::MAX) as i64) << rnd(29),
                    _ => w_min + (rnd(u32::MAX) as i64),
                };
                let g = GUARD_BAND as i64 * cw;
                // A random fraction f < 1 of `a`: `floor(f a)`.
                let part = |r: &mut dyn FnMut(u32) -> u32, a: i64| ((r(u32::MAX) as i128 * a as i128) >> 32) as i64;
                let c = |r: &mut dyn FnMut(u32) -> u32| match r(4) {
                    0 => g,
                    1 => -g,
                    _ => part(r, 2 * g + 1) - g,
                };
                let (x, y) = (c(&mut rnd), c(&mut rnd));
                let z = match space {
                    ClipSpace::NegOneToOne => part(&mut rnd, 2 * cw + 1) - cw,
                    ClipSpace::ZeroToOne => part(&mut rnd, cw + 1),
                };
                let b = Fx64::from_bits;
                DVec4::new(b(x), b(y), b(z), b(cw))
            });
            if p.iter().any(|q| volume.outcode(*q) != Outcode::INSIDE) {
                continue;
            }
            inside += 1;
            let v = p.map(|q| vp.project(&ClipVertex::new(q, [])));
            for q in &v {
                worst = worst.max((q.x as i64).abs()).max((q.y as i64).abs());
            }
            let pos = v.map(|q| (q.x, q.y));
            for (cull, ff) in [(CullMode::None, FrontFace::Ccw), (CullMode::Back, FrontFace::Cw)] {
                assert_eq!(rejections_in_range(pos, cull, ff), rejections_at(pos, cull, ff), "{pos:?} in {vp:?}");
            }
        }
        assert!(inside > 40_000, "{inside} triangles inside the guard band");
        // The bound of `GUARD_BAND_IN_RANGE`, reached: M + (G + 1) M / 2 pixels.
        let m = m as i64;
        let bound = (m + (GUARD_BAND as i64 + 1) * m / 2) << SUBPIXEL_BITS;
        assert!(
            worst <= bound + SUBPIXEL_ONE as i64 && worst >= bound - SUBPIXEL_ONE as i64 && bound < limit,
            "{worst} {bound}"
        );
    }

    fn clip() -> PixelRect {
        PixelRect::new(0, 0, 64, 64).unwrap()
    }

    /// A triangle without varyings at one depth skips its barycentrics;
    /// set up with one (constant) varying it does not. The two give the same
    /// barycentrics, depth plane and plane of any values, for triangles of
    /// every size, on and off the clip rectangle.
    #[test]
    fn constant_depth_triangles_without_varyings_plane_as_with_barycentrics() {
        let clip = PixelRect::new(-40, -30, 360, 270).unwrap();
        let mut rnd = xorshift(0x51ed_270bu32);
        let mut checked = 0;
        for _ in 0..3000 {
            let r = [2, 9, 60, 400, 3000][rnd(5) as usize] * 256;
            let (cx, cy) = (rnd(400 * 256) as i32 - 40 * 256, rnd(300 * 256) as i32 - 30 * 256);
            let z = Depth([0, u32::MAX, rnd(u32::MAX)][rnd(3) as usize]);
            // One depth, or three that the clamp to the margins makes one.
            let zs = if rnd(4) == 0 { [0, 1, 2].map(|k| Depth(rnd(DEPTH_MARGIN) + k)) } else { [z; 3] };
            let p: [(i32, i32); 3] =
                core::array::from_fn(|_| (cx + rnd(2 * r) as i32 - r as i32, cy + rnd(2 * r) as i32 - r as i32));
            let v0: [WindowVertex<0>; 3] = core::array::from_fn(|k| WindowVertex::new(p[k].0, p[k].1, zs[k], []));
            let v1 = core::array::from_fn(|k| WindowVertex::new(p[k].0, p[k].1, zs[k], [Fx::ONE]));
            let Some(t0) = TriangleSetup::new(v0, [], CullMode::None, FrontFace::Ccw, &clip) else { continue };
            let t1 = TriangleSetup::new(v1, [Fx::ONE], CullMode::None, FrontFace::Ccw, &clip).unwrap();
            assert!(t0.has_constant_depth() && !t1.has_constant_depth());
            assert_eq!(t0.barycentrics(), t1.barycentrics(), "{p:?}");
            assert_eq!(DepthPlane::new(&t0), DepthPlane::new(&t1), "{p:?}");
            let a = [0; 3].map(|_| rnd(u32::MAX) as i64 - (1 << 31));
            let z = t0.vertices()[0].depth.0 as i64;
            for values in [a, [a[0]; 3], [z; 3], [a[0], a[0], a[2]]] {
                assert_eq!(t0.plane(values), t1.plane(values), "{p:?} {values:?}");
            }
            checked += 1;
        }
        assert!(checked > 2000, "{checked}");
    }

    /// The integer-linear barycentrics at every covered pixel centre lie
    /// within [`Barycentrics::error_bound`] of the exact `2^30 E_k / area2`
    /// (compared exactly in `i128`), and within `SMALL_ERROR` for the
    /// triangles with `has_small_barycentric_error`: triangles of every
    /// size from slivers to far beyond the clip rectangle (whose origin
    /// then lies far from the pixels drawn).
    #[test]
    fn barycentrics_stay_within_their_error_bound() {
        let clip = PixelRect::new(0, 0, 96, 64).unwrap();
        let mut rnd = xorshift(0xBA7_CE27);
        let (mut small, mut other, mut worst) = (0, 0, 0i128);
        for case in 0..6000 {
            // Every fourth a sliver: the third vertex near the first edge.
            let sliver = (case % 4 == 0).then_some(2);
            let p = crate::test_rng::triangle(&mut rnd, (96, 64), &[1, 3, 20, 200, 3000, 40_000], sliver);
            let v: [WindowVertex<1>; 3] =
                core::array::from_fn(|k| WindowVertex::new(p[k].0, p[k].1, Depth(k as u32), [Fx::ONE]));
            let Some(t) = TriangleSetup::new(v, [Fx::ONE], CullMode::None, FrontFace::Ccw, &clip) else { continue };
            let (ox, oy) = t.bary.origin;
            let reach = (t.bbox.x1() - ox) as u64 + (t.bbox.y1() - oy) as u64;
            let bound = Barycentrics::error_bound(reach, t.step_bits as u32);
            let is_small = t.has_small_barycentric_error();
            if is_small {
                assert!(bound <= Barycentrics::SMALL_ERROR, "{p:?}: {bound}");
                small += 1;
            } else {
                other += 1;
            }
            let b = t.bbox();
            for j in b.y0()..b.y1() {
                for i in b.x0()..b.x1() {
                    if !t.covers(i, j) {
                        continue;
                    }
                    let (x, y) = (((i as i64) << 8) + 128, ((j as i64) << 8) + 128);
                    let l = t.plane_barycentrics().at(i, j);
                    for (k, lambda) in [(1, l.0), (2, l.1)] {
                        // |lambda - 2^30 E / area2| * area2, exactly.
                        let e = t.edges[k].eval(x, y) as i128;
                        let off = (lambda as i128 * t.area2 as i128 - (e << 30)).abs();
                        assert!(off < bound as i128 * t.area2 as i128, "{p:?} ({i}, {j}) {k}: {off} {bound}");
                        worst = worst.max(off / t.area2 as i128);
                    }
                }
            }
        }
        assert!(small > 1000 && other > 100, "{small} {other}");
        // The bound is not vacuous: errors of a few units occur.
        assert!(worst >= 2, "{worst}");
    }

    #[test]
    fn orientation_culling_and_degenerates() {
        // Clockwise on screen (y down) = counter-clockwise in NDC = front.
        let ccw_ndc = [wv(0, 0), wv(0, 2560), wv(2560, 0)];
        let t = TriangleSetup::new(ccw_ndc, [], CullMode::None, FrontFace::Ccw, &clip()).unwrap();
        assert!(t.front_facing() && t.area2() > 0);
        assert!(TriangleSetup::new(ccw_ndc, [], CullMode::Back, FrontFace::Ccw, &clip()).is_some());
        assert!(TriangleSetup::new(ccw_ndc, [], CullMode::Front, FrontFace::Ccw, &clip()).is_none());
        assert!(TriangleSetup::new(ccw_ndc, [], CullMode::Back, FrontFace::Cw, &clip()).is_none());
        let line = [wv(0, 0), wv(100, 100), wv(200, 200)];
        assert!(TriangleSetup::new(line, [], CullMode::None, FrontFace::Ccw, &clip()).is_none());
        let huge = [wv(0, 0), wv(i32::MAX, 0), wv(0, 256)];
        assert!(TriangleSetup::new(huge, [], CullMode::None, FrontFace::Ccw, &clip()).is_none());
        let outside = [wv(-5000, 0), wv(-3000, 0), wv(-4000, 2000)];
        assert!(TriangleSetup::new(outside, [], CullMode::None, FrontFace::Ccw, &clip()).is_none());
    }

    /// A vertex coordinate is in range exactly when it lies strictly
    /// within `+-MAX_WINDOW_COORD` pixels, on either axis and vertex, up to
    /// the `i32` extremes; in range, the area is the exact cross product.
    #[test]
    fn coordinate_range_is_exclusive() {
        let limit = MAX_WINDOW_COORD << SUBPIXEL_BITS;
        for c in [i32::MIN, i32::MIN + 1, -limit - 1, -limit, -limit + 1, -1, 0, limit - 1, limit, limit + 1, i32::MAX]
        {
            let inside = -limit < c && c < limit;
            for k in 0..3 {
                for axis in 0..2 {
                    // A right triangle with legs of 2^20 sub-pixels away from
                    // the coordinate under test, so the area is never zero.
                    let mut v = [wv(0, 0), wv(1 << 20, 0), wv(0, 1 << 20)];
                    let (x, y) = if axis == 0 { (c, v[k].y) } else { (v[k].x, c) };
                    v[k] = wv(x, y);
                    let area = |v: &[WindowVertex<0>; 3]| {
                        let d = |k: usize| (v[k].x as i64 - v[0].x as i64, v[k].y as i64 - v[0].y as i64);
                        d(1).0 * d(2).1 - d(2).0 * d(1).1
                    };
                    let r = rejections_at(positions(v.each_ref()), CullMode::None, FrontFace::Ccw);
                    let expected = (inside && area(&v) != 0)
                        .then(|| Passed { area2: area(&v), front_facing: FrontFace::Ccw.is_front(area(&v)) });
                    assert_eq!(r, expected, "vertex {k} axis {axis} at {c}");
                }
            }
        }
    }

    /// The display list's oriented triangle is kept exactly when the full
    /// setup is, with the same vertices, box, facing and flat varyings.
    #[test]
    fn oriented_triangles_are_the_setups_without_edges() {
        let mut s = 0x1357_9bdfu32;
        let mut rnd = |m: i32| {
            s ^= s << 13;
            s ^= s >> 17;
            s ^= s << 5;
            (s % (2 * m as u32 + 1)) as i32 - m
        };
        let (mut kept, mut skipped) = (0, 0);
        for n in 0..6000 {
            let scale = [300, 5000, 40000, i32::MAX / 2][n % 4];
            let v = [0; 3].map(|_| {
                WindowVertex::new(
                    rnd(scale) + 8192,
                    rnd(scale) + 8192,
                    Depth((rnd(1 << 30) as u32) << 2),
                    [Fx::from_bits(rnd(1 << 20))],
                )
            });
            let flat = [Fx::from_bits(rnd(1000))];
            let cull = [CullMode::None, CullMode::Back, CullMode::Front][n % 3];
            let front = [FrontFace::Ccw, FrontFace::Cw][(n / 3) % 2];
            let extent = [SampleExtent::Centre, SampleExtent::Pixel][(n / 6) % 2];
            let full = TriangleSetup::with_extent(v, flat, cull, front, &clip(), extent);
            let oriented = TriangleSetup::oriented(v, flat, cull, front, &clip(), extent);
            match (full, oriented) {
                (Some(t), Some(o)) => {
                    kept += 1;
                    assert_eq!(
                        (&o.vertices, o.bbox, o.front_facing, o.extent, &o.flat),
                        (t.vertices(), t.bbox(), t.front_facing(), t.extent(), t.flat_varyings())
                    );
                }
                (None, None) => skipped += 1,
                (t, o) => panic!("{v:?}: setup {:?}, oriented {:?}", t.is_some(), o.is_some()),
            }
        }
        assert!(kept > 500 && skipped > 500, "{kept} {skipped}");
    }

    #[test]
    fn bounding_box_uses_pixel_centres() {
        // x from 128 (centre of pixel 0) to 383 (just before the centre of pixel 1 + 1).
        let t =
            TriangleSetup::new([wv(128, 128), wv(383, 128), wv(128, 640)], [], CullMode::None, FrontFace::Ccw, &clip())
                .unwrap();
        let b = t.bbox();
        assert_eq!((b.x0(), b.x1(), b.y0(), b.y1()), (0, 1, 0, 3));
        assert_eq!(t.extent(), SampleExtent::Centre);
        // Between the centres of pixels 0 and 1 (x in 140..370): no centre, so
        // skipped for centre sampling, kept for samples anywhere in the pixel.
        let v = [wv(140, 1300), wv(370, 1310), wv(200, 1400)];
        assert!(TriangleSetup::new(v, [], CullMode::None, FrontFace::Ccw, &clip()).is_none());
        let t =
            TriangleSetup::with_extent(v, [], CullMode::None, FrontFace::Ccw, &clip(), SampleExtent::Pixel).unwrap();
        let b = t.bbox();
        assert_eq!((b.x0(), b.x1(), b.y0(), b.y1(), t.extent()), (0, 2, 5, 6, SampleExtent::Pixel));
    }

    #[test]
    fn barycentrics_at_vertices() {
        // Vertices at pixel centres (0,0), (8,0), (0,8).
        let c = |i: i32| i * 256 + 128;
        let t = TriangleSetup::new(
            [wv(c(0), c(0)), wv(c(8), c(0)), wv(c(0), c(8))],
            [],
            CullMode::None,
            FrontFace::Ccw,
            &clip(),
        )
        .unwrap();
        let one = 1i64 << BARY_BITS;
        assert_eq!(t.barycentrics().at(0, 0), (0, 0));
        assert_eq!(t.barycentrics().at(8, 0), (one, 0));
        assert_eq!(t.barycentrics().at(0, 8), (0, one));
        assert_eq!(t.barycentrics().at(4, 4), (one / 2, one / 2));
        assert_eq!(t.barycentrics().step_x(), (one / 8, 0));
        let p = t.plane([0, 800, 1600]);
        assert_eq!(p.at(t.barycentrics().at(4, 2)) >> BARY_BITS, 4 * 100 + 2 * 200);
    }

    #[test]
    fn rejections_cull_as_the_modes_say() {
        // A counter-clockwise (in window space, y down) and a clockwise
        // triangle, and every mode: the branch-free `is_front` and `culls`
        // must be the modes' definitions, spelled out here.
        let ccw = [(0, 0), (0, 2560), (2560, 0)];
        let cw = [(0, 0), (2560, 0), (0, 2560)];
        for face in [FrontFace::Ccw, FrontFace::Cw] {
            assert!(!face.is_front(0), "{face:?}");
        }
        for p in [ccw, cw] {
            let d = |k: usize| ((p[k].0 - p[0].0) as i64, (p[k].1 - p[0].1) as i64);
            let area2 = d(1).0 * d(2).1 - d(2).0 * d(1).1;
            for cull in [CullMode::None, CullMode::Back, CullMode::Front] {
                for face in [FrontFace::Ccw, FrontFace::Cw] {
                    let front = match face {
                        FrontFace::Ccw => area2 < 0,
                        FrontFace::Cw => area2 > 0,
                    };
                    let culled = match cull {
                        CullMode::None => false,
                        CullMode::Back => !front,
                        CullMode::Front => front,
                    };
                    assert_eq!((face.is_front(area2), cull.culls(front)), (front, culled), "{cull:?} {face:?}");
                    let expect = if culled { None } else { Some(Passed { area2, front_facing: front }) };
                    assert_eq!(rejections_at(p, cull, face), expect, "{p:?} {cull:?} {face:?}");
                }
            }
        }
    }

    #[test]
    fn unsigned_offsets_equal_signed_ones() {
        let mut st = 0x9e37_79b9_7f4a_7c15u64;
        let mut rnd = move || {
            st ^= st << 13;
            st ^= st >> 7;
            st ^= st << 17;
            st
        };
        for _ in 0..100_000 {
            let (a, sx, sy) = (rnd() as i64, rnd() as i64, rnd() as i64);
            // Offsets of every size up to 2^32 - 1.
            let (x, y) = ((rnd() >> (32 + rnd() % 32)) as u32, (rnd() >> (32 + rnd() % 32)) as u32);
            let signed = a.wrapping_add((x as i64).wrapping_mul(sx)).wrapping_add((y as i64).wrapping_mul(sy));
            assert_eq!(at_unsigned_offset(a, (sx, sy), x, y), signed, "{a} {sx} {sy} {x} {y}");
        }
    }

    #[test]
    fn planes_at_pixel_offsets_equal_planes_at_barycentrics() {
        let clip = PixelRect::new(-64, -64, 400, 300).unwrap();
        let mut rnd = xorshift(0x2468_ace1u32);
        let mut checked = 0;
        for _ in 0..400 {
            let scale = 1 << rnd(12);
            let v: [WindowVertex<0>; 3] = core::array::from_fn(|_| {
                let mut c = |m: u32| (rnd(m * 256 / scale) * scale) as i32 - 64 * 256;
                WindowVertex::new(c(464), c(364), Depth(rnd(u32::MAX)), [])
            });
            let Some(t) = TriangleSetup::new(v, [], CullMode::None, FrontFace::Ccw, &clip) else { continue };
            let planes = [t.plane([rnd(1 << 31) as i64, -(rnd(1 << 20) as i64), 7]), t.plane([1, 1 << 32, -5])];
            let b = t.barycentrics();
            for j in t.bbox().y0()..t.bbox().y1() {
                for i in t.bbox().x0()..t.bbox().x1() {
                    for p in &planes {
                        let o = b.offset(i, j);
                        assert_eq!(p.at_offset(o), p.at(b.at(i, j)));
                        // The box's pixels have non-negative offsets, where
                        // the 32-bit targets' unsigned form is the signed one.
                        assert!(o.0 >= 0 && o.1 >= 0, "{o:?}");
                        let unsigned = at_unsigned_offset(p.at_origin, p.wrapping_step, o.0 as u32, o.1 as u32);
                        assert_eq!(unsigned, p.at_offset_signed(o));
                    }
                    checked += 1;
                }
            }
        }
        assert!(checked > 10_000, "{checked}");
    }
}
