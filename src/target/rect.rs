//! [`PixelRect`]: a half-open rectangle of whole pixels.

use crate::math::fixed_point::MAX_WINDOW_COORD;
use crate::{Error, MAX_TARGET_SIZE};
use embedded_graphics_core::geometry::{Point, Size};
use embedded_graphics_core::primitives::Rectangle;

/// A rectangle of pixels `x0 <= x < x1`, `y0 <= y < y1` in frame coordinates
/// (origin top-left, y down).
///
/// # Guarantees
/// `x0 <= x1`, `y0 <= y1`, all coordinates lie in
/// [-[`MAX_WINDOW_COORD`], [`MAX_WINDOW_COORD`]], and width and height are at
/// most [`MAX_TARGET_SIZE`]. The rasterizer relies on this and never checks
/// again.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, Default)]
pub struct PixelRect {
    x0: i32,
    y0: i32,
    x1: i32,
    y1: i32,
}

impl PixelRect {
    /// The rectangle `x0..x1` by `y0..y1`; [`Error::InvalidRect`] if it breaks
    /// the guarantees.
    pub const fn new(x0: i32, y0: i32, x1: i32, y1: i32) -> Result<Self, Error> {
        let m = MAX_WINDOW_COORD;
        if x0 > x1 || y0 > y1 || x0 < -m || y0 < -m || x1 > m || y1 > m {
            return Err(Error::InvalidRect);
        }
        if (x1 - x0) as u32 > MAX_TARGET_SIZE || (y1 - y0) as u32 > MAX_TARGET_SIZE {
            return Err(Error::InvalidRect);
        }
        Ok(Self { x0, y0, x1, y1 })
    }

    /// The rectangle with top-left corner `(x, y)` and the given size.
    pub const fn from_origin_size(x: i32, y: i32, width: u32, height: u32) -> Result<Self, Error> {
        if width > MAX_TARGET_SIZE || height > MAX_TARGET_SIZE {
            return Err(Error::InvalidRect);
        }
        Self::new(x, y, x.saturating_add(width as i32), y.saturating_add(height as i32))
    }

    /// Converts an embedded-graphics rectangle.
    pub fn from_rectangle(r: &Rectangle) -> Result<Self, Error> {
        Self::from_origin_size(r.top_left.x, r.top_left.y, r.size.width, r.size.height)
    }

    /// As an embedded-graphics rectangle.
    #[must_use]
    pub fn to_rectangle(&self) -> Rectangle {
        Rectangle::new(Point::new(self.x0, self.y0), Size::new(self.width(), self.height()))
    }

    /// Left edge (inclusive).
    #[must_use]
    pub const fn x0(&self) -> i32 {
        self.x0
    }
    /// Top edge (inclusive).
    #[must_use]
    pub const fn y0(&self) -> i32 {
        self.y0
    }
    /// Right edge (exclusive).
    #[must_use]
    pub const fn x1(&self) -> i32 {
        self.x1
    }
    /// Bottom edge (exclusive).
    #[must_use]
    pub const fn y1(&self) -> i32 {
        self.y1
    }
    /// Width in pixels.
    #[must_use]
    pub const fn width(&self) -> u32 {
        (self.x1 - self.x0) as u32
    }
    /// Height in pixels.
    #[must_use]
    pub const fn height(&self) -> u32 {
        (self.y1 - self.y0) as u32
    }
    /// Whether it contains no pixel.
    #[must_use]
    pub const fn is_empty(&self) -> bool {
        self.x0 == self.x1 || self.y0 == self.y1
    }

    /// The overlap of two rectangles (possibly empty).
    #[inline]
    #[must_use]
    pub fn intersect(&self, o: &Self) -> Self {
        let x0 = self.x0.max(o.x0);
        let y0 = self.y0.max(o.y0);
        let x1 = self.x1.min(o.x1).max(x0);
        let y1 = self.y1.min(o.y1).max(y0);
        Self { x0, y0, x1, y1 }
    }

    /// Whether pixel `(x, y)` lies inside.
    #[must_use]
    pub const fn contains(&self, x: i32, y: i32) -> bool {
        x >= self.x0 && x < self.x1 && y >= self.y0 && y < self.y1
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn construction_and_intersection() {
        let a = PixelRect::new(0, 0, 10, 10).unwrap();
        let b = PixelRect::from_origin_size(5, -5, 10, 10).unwrap();
        let i = a.intersect(&b);
        assert_eq!((i.x0(), i.y0(), i.x1(), i.y1()), (5, 0, 10, 5));
        let far = PixelRect::new(20, 20, 30, 30).unwrap();
        assert!(a.intersect(&far).is_empty());
        assert_eq!(PixelRect::new(3, 0, 2, 5), Err(Error::InvalidRect));
        assert_eq!(PixelRect::from_origin_size(0, 0, 5000, 1), Err(Error::InvalidRect));
        assert_eq!(PixelRect::from_origin_size(i32::MAX, 0, 1, 1), Err(Error::InvalidRect));
        assert_eq!(PixelRect::from_rectangle(&a.to_rectangle()), Ok(a));
    }
}
