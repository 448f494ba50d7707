//! [`ListedTriangle`]: one set-up triangle stored compactly in a display list.

use crate::math::fixed_point::SubPixel;
use crate::math::{Fx, Reciprocal};
use crate::setup::triangle::OrientedTriangle;
use crate::setup::{CullMode, FrontFace, SampleExtent, TriangleSetup, WindowVertex};
use crate::target::{Depth, PixelRect};

/// A triangle of a [`DisplayList`](super::DisplayList): its three window
/// vertices after clipping, projection and orientation, and what is needed
/// to set it up again for one band.
///
/// A [`TriangleSetup`] keeps the edge functions and barycentric gradients
/// (368 bytes for 3 varyings on a 64-bit host); this keeps only the vertices and re-runs the
/// setup for each band the triangle touches — a few multiplications and one
/// reciprocal, cheap next to rasterizing — and the setup is a pure function
/// of the vertices, so the band sees exactly the triangle the full frame
/// would. Size: `60 + 12 N` bytes (96 for `N = 3`, checked by a test).
///
/// The vertices are stored in the setup's order (positive area) with the
/// original facing, so the new setup neither reorders nor culls them. For a
/// draw with [`Interpolation::Flat`](crate::raster::Interpolation::Flat) the
/// vertices' varyings are never read, so the first vertex's slot carries the
/// flat (provoking-vertex) varyings instead of a separate copy. The
/// [`SampleExtent`] the triangle was set up for is kept too, so a
/// multisampled band sees the triangles between pixel centres as well.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct ListedTriangle<const N: usize> {
    x: [SubPixel; 3],
    y: [SubPixel; 3],
    depth: [u32; 3],
    /// `Reciprocal::mantissa() - 1`, which lies in [2^31 - 1, 2^32).
    inv_w_mantissa: [u32; 3],
    varyings: [[Fx; N]; 3],
    inv_w_shift: [u8; 3],
    front_facing: bool,
    extent: SampleExtent,
    draw: u16,
    /// The rows `rows[0]..rows[1]` of the triangle's bounding box.
    rows: [i16; 2],
}

impl<const N: usize> ListedTriangle<N> {
    /// An unused entry, for initialising the caller's storage:
    /// `[ListedTriangle::EMPTY; 512]`.
    pub const EMPTY: Self = Self {
        x: [0; 3],
        y: [0; 3],
        depth: [0; 3],
        inv_w_mantissa: [0; 3],
        varyings: [[Fx::ZERO; N]; 3],
        inv_w_shift: [0; 3],
        front_facing: false,
        extent: SampleExtent::Centre,
        draw: 0,
        rows: [0; 2],
    };

    /// Stores `t`, drawn by draw number `draw`; `flat` says whether that
    /// draw interpolates flat (see the type docs).
    pub(crate) fn new(t: &OrientedTriangle<N>, draw: u16, flat: bool) -> Self {
        let v = &t.vertices;
        let b = t.bbox;
        let mut varyings = v.map(|p| p.varyings);
        if flat {
            varyings[0] = t.flat;
        }
        // Mantissas lie in [2^31, 2^32] and shifts in [32, 95] (Reciprocal's
        // guarantees); bounding boxes within +-MAX_WINDOW_COORD = 2^14.
        Self {
            x: v.map(|p| p.x),
            y: v.map(|p| p.y),
            depth: v.map(|p| p.depth.0),
            inv_w_mantissa: v.map(|p| (p.inv_w.mantissa() - 1) as u32),
            varyings,
            inv_w_shift: v.map(|p| p.inv_w.shift() as u8),
            front_facing: t.front_facing,
            extent: t.extent,
            draw,
            rows: [b.y0() as i16, b.y1() as i16],
        }
    }

    /// The draw this triangle belongs to.
    pub(crate) fn draw(&self) -> usize {
        self.draw as usize
    }

    /// Whether the triangle's bounding box has a pixel in rows `y0..y1`.
    #[inline]
    pub(crate) fn touches_rows(&self, y0: i32, y1: i32) -> bool {
        (self.rows[0] as i32) < y1 && (self.rows[1] as i32) > y0
    }

    /// The triangle set up again for the pixels of `clip` (e.g. one band);
    /// `None` if it has no pixel there.
    pub(crate) fn setup(&self, clip: &PixelRect) -> Option<TriangleSetup<N>> {
        let vertex = |k: usize| {
            let inv_w = Reciprocal::from_parts(self.inv_w_mantissa[k] as u64 + 1, self.inv_w_shift[k] as u32)
                .unwrap_or(Reciprocal::ONE);
            WindowVertex { x: self.x[k], y: self.y[k], depth: Depth(self.depth[k]), inv_w, varyings: self.varyings[k] }
        };
        // Positive area: front facing under `Cw` exactly when it was front
        // facing originally, and never reordered.
        let front = if self.front_facing { FrontFace::Cw } else { FrontFace::Ccw };
        let v = [vertex(0), vertex(1), vertex(2)];
        TriangleSetup::with_extent(v, self.varyings[0], CullMode::None, front, clip, self.extent)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn bytes_per_triangle() {
        assert_eq!(core::mem::size_of::<ListedTriangle<0>>(), 60);
        assert_eq!(core::mem::size_of::<ListedTriangle<3>>(), 96);
        assert_eq!(core::mem::size_of::<ListedTriangle<6>>(), 132);
        // What storing the setup itself would cost.
        assert_eq!(core::mem::size_of::<TriangleSetup<3>>(), 288);
    }

    #[test]
    fn setup_round_trips_with_facing_and_order() {
        let clip = PixelRect::new(0, 0, 64, 64).unwrap();
        let wv = |x, y, k: u32| WindowVertex::new(x, y, Depth(k * 1000), [Fx::from_num(k)]).with_w(Fx::from_num(k + 1));
        for (cull_order, front) in [(false, FrontFace::Ccw), (true, FrontFace::Ccw), (false, FrontFace::Cw)] {
            let mut v = [wv(100, 100, 1), wv(9000, 300, 2), wv(2000, 12000, 3)];
            if cull_order {
                v.swap(1, 2);
            }
            let t = TriangleSetup::new(v, [Fx::ONE], CullMode::None, front, &clip).unwrap();
            let o = TriangleSetup::oriented(v, [Fx::ONE], CullMode::None, front, &clip, SampleExtent::Centre).unwrap();
            let back = ListedTriangle::new(&o, 7, false).setup(&clip).unwrap();
            assert_eq!(back.vertices(), t.vertices());
            assert_eq!(back.edges(), t.edges());
            assert_eq!(back.barycentrics(), t.barycentrics());
            assert_eq!(back.front_facing(), t.front_facing());
            assert_eq!(back.bbox(), t.bbox());
            let flat = ListedTriangle::new(&o, 7, true).setup(&clip).unwrap();
            assert_eq!(flat.flat_varyings(), t.flat_varyings());
            let band = PixelRect::new(0, 20, 64, 21).unwrap();
            assert_eq!(ListedTriangle::new(&o, 7, false).setup(&band).unwrap().bbox().height(), 1);
        }
        // A triangle between pixel centres, kept for multisampling, stays so.
        let v = [wv(140, 1300, 1), wv(370, 1310, 2), wv(200, 1400, 3)];
        let t = TriangleSetup::with_extent(v, [Fx::ONE], CullMode::None, FrontFace::Ccw, &clip, SampleExtent::Pixel)
            .unwrap();
        let o =
            TriangleSetup::oriented(v, [Fx::ONE], CullMode::None, FrontFace::Ccw, &clip, SampleExtent::Pixel).unwrap();
        let back = ListedTriangle::new(&o, 0, false).setup(&clip).unwrap();
        assert_eq!((back.extent(), back.bbox()), (SampleExtent::Pixel, t.bbox()));
    }
}
