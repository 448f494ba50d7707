//! Edges in image space (lecture 15: "from z-buffer"): the depth image
//! differentiated once — "profile: 1st order differential operator (e.g.
//! Sobel)" — finds silhouettes, where depth jumps; differentiated twice —
//! "internal: 2nd order differential operator (e.g. Laplace)" — finds
//! creases, where the slope of the depth changes. The same operators over
//! a normal buffer (normals as colours, [`NormalColor`]) find creases
//! whatever the depth does.
//!
//! Both are 3 x 3 stencils, evaluated per pixel from the source values
//! with edges clamped (the border pixel repeated):
//!
//! ```text
//! Sobel:   Gx = [-1 0 1; -2 0 2; -1 0 1],  Gy = Gx^T,  |G| = floor(sqrt(Gx^2 + Gy^2))
//! Laplace: L  = [ 1 1 1;  1 -8 1;  1 1 1],             |L|
//! ```
//!
//! summed over the source's channels. Window depth is used as it is (16
//! bits of it): it is affine in screen space across a plane, so the
//! Laplacian of a flat face is zero (up to rounding) at any slope and only
//! creases and silhouettes remain.
//!
//! [`ink_edges`] writes an ink colour into a colour buffer wherever the
//! strength passes a threshold: no memory besides the buffers already
//! there, composable after any pass. These stencils read values through a
//! function rather than a fixed kernel over pixel channels: they are
//! signed and unclamped, which the anti-aliasing module's clamping
//! [`Kernel`](crate::antialias::Kernel)s do not provide. (Their channel
//! access, `depth_value` and `normal_value`, could share
//! [`PixelChannels`](crate::antialias::PixelChannels); not done yet.)

use crate::color::{unorm8, Rgb888, RgbColor};
use crate::fragment::{Fragment, FragmentShader};
use crate::math::fixed_point::isqrt_u64;
use crate::math::inv_sqrt::normalize;
use crate::math::{Fx, Vec3};
use crate::target::{ColorBuffer, DepthFormat, Surface};

/// Which differential operator [`ink_edges`] uses.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum EdgeOperator {
    /// First order: the Sobel gradient magnitude (silhouettes, "profile").
    Sobel,
    /// Second order: the absolute 8-neighbour Laplacian (creases,
    /// "internal").
    Laplace,
}

/// The values of a depth buffer element: window depth in 1/65536 steps.
#[inline]
#[must_use]
pub fn depth_value<D: DepthFormat>(d: D) -> [i32; 1] {
    [(d.to_depth().0 >> 16) as i32]
}

/// The values of a normal-buffer pixel: its three 8-bit channels.
#[inline]
#[must_use]
pub fn normal_value(c: Rgb888) -> [i32; 3] {
    [c.r() as i32, c.g() as i32, c.b() as i32]
}

/// The 3 x 3 neighbourhood of `(x, y)`, edges clamped, as `[row][column]`.
fn neighbourhood<T: Copy, const K: usize>(
    src: &Surface<'_, T>,
    value: &impl Fn(T) -> [i32; K],
    x: i32,
    y: i32,
) -> [[[i32; K]; 3]; 3] {
    let r = src.rect();
    core::array::from_fn(|j| {
        core::array::from_fn(|i| {
            let qx = x.saturating_add(i as i32 - 1).clamp(r.x0(), r.x1() - 1);
            let qy = y.saturating_add(j as i32 - 1).clamp(r.y0(), r.y1() - 1);
            src.get(qx, qy).map_or([0; K], value)
        })
    })
}

/// The Sobel gradient `(Gx, Gy)` of channel values at `(x, y)`, per
/// channel (x to the right, y down).
#[must_use]
pub fn sobel<T: Copy, const K: usize>(
    src: &Surface<'_, T>,
    value: impl Fn(T) -> [i32; K],
    x: i32,
    y: i32,
) -> [(i32, i32); K] {
    let n = neighbourhood(src, &value, x, y);
    core::array::from_fn(|c| {
        let v = |j: usize, i: usize| n[j][i][c];
        let gx = (v(0, 2) + 2 * v(1, 2) + v(2, 2)) - (v(0, 0) + 2 * v(1, 0) + v(2, 0));
        let gy = (v(2, 0) + 2 * v(2, 1) + v(2, 2)) - (v(0, 0) + 2 * v(0, 1) + v(0, 2));
        (gx, gy)
    })
}

/// The 8-neighbour Laplacian of channel values at `(x, y)`, per channel.
#[must_use]
pub fn laplace<T: Copy, const K: usize>(
    src: &Surface<'_, T>,
    value: impl Fn(T) -> [i32; K],
    x: i32,
    y: i32,
) -> [i32; K] {
    let n = neighbourhood(src, &value, x, y);
    core::array::from_fn(|c| n.iter().flatten().map(|v| v[c]).sum::<i32>() - 9 * n[1][1][c])
}

/// The edge strength of `op` at `(x, y)`: `floor(sqrt(Gx^2 + Gy^2))` or
/// `|L|`, summed over the channels.
#[must_use]
pub fn edge_strength<T: Copy, const K: usize>(
    src: &Surface<'_, T>,
    value: impl Fn(T) -> [i32; K],
    op: EdgeOperator,
    x: i32,
    y: i32,
) -> u32 {
    match op {
        EdgeOperator::Sobel => sobel(src, value, x, y)
            .iter()
            .map(|&(gx, gy)| isqrt_u64((gx as i64 * gx as i64 + gy as i64 * gy as i64) as u64) as u32)
            .fold(0, u32::saturating_add),
        EdgeOperator::Laplace => {
            laplace(src, value, x, y).iter().map(|l| l.unsigned_abs()).fold(0, u32::saturating_add)
        }
    }
}

/// Sets `ink` in `color` at every pixel of `color` (frame coordinates)
/// where the edge strength of `src` under `op` exceeds `threshold`;
/// returns how many were inked. `src` is read at the same frame positions
/// (pixels outside it are skipped).
pub fn ink_edges<T: Copy, C: Copy, const K: usize>(
    src: &Surface<'_, T>,
    value: impl Fn(T) -> [i32; K],
    op: EdgeOperator,
    threshold: u32,
    color: &mut ColorBuffer<'_, C>,
    ink: C,
) -> u32 {
    let r = color.rect().intersect(&src.rect());
    let mut n = 0;
    for y in r.y0()..r.y1() {
        for x in r.x0()..r.x1() {
            if edge_strength(src, &value, op, x, y) > threshold && color.set(x, y, ink) {
                n += 1;
            }
        }
    }
    n
}

/// A fragment shader for a normal buffer: the normal in varyings
/// `first..first + 3` (e.g. 3 with [`PhongVertex`](crate::shaders::PhongVertex)),
/// renormalised, written as the colour `(n + 1) / 2` per channel.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Hash)]
pub struct NormalColor {
    /// The varying holding the normal's x.
    pub first: usize,
}

impl<const N: usize> FragmentShader<N> for NormalColor {
    type Color = Rgb888;

    fn shade(&self, f: &Fragment<'_, N>) -> Option<Rgb888> {
        let c = |k: usize| f.varyings.get(self.first.saturating_add(k)).copied().unwrap_or(Fx::ZERO);
        let n = normalize(Vec3::new(c(0), c(1), c(2))).unwrap_or(Vec3::ZERO);
        let e = |v: Fx| unorm8((v.saturating_add(Fx::ONE)) >> 1);
        Some(Rgb888::new(e(n.x), e(n.y), e(n.z)))
    }
}
