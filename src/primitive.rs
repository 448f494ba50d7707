//! Primitive assembly (lectures 4–5): turning a vertex or index stream into
//! triangles and line segments, with OpenGL's winding rules for strips.

/// How a vertex (or index) stream forms triangles.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Hash)]
pub enum Topology {
    /// Every three vertices form a triangle (`GL_TRIANGLES`).
    #[default]
    TriangleList,
    /// Each vertex after the second forms a triangle with the two before it
    /// (`GL_TRIANGLE_STRIP`); every other triangle is reversed, `(n+1, n,
    /// n+2)` for odd `n`, so all keep the winding of the first.
    TriangleStrip,
    /// Each vertex after the second forms a triangle with the previous one
    /// and the first (`GL_TRIANGLE_FAN`): `(0, n+1, n+2)`.
    TriangleFan,
}

impl Topology {
    /// The number of triangles `count` vertices form.
    #[must_use]
    pub const fn triangle_count(self, count: usize) -> usize {
        match self {
            Self::TriangleList => count / 3,
            Self::TriangleStrip | Self::TriangleFan => count.saturating_sub(2),
        }
    }

    /// Positions (into the stream) of the vertices of triangle `n`, in
    /// drawing order; the provoking vertex of OpenGL is the last of them.
    #[must_use]
    pub const fn triangle(self, n: usize) -> [usize; 3] {
        match self {
            Self::TriangleList => [3 * n, 3 * n + 1, 3 * n + 2],
            Self::TriangleStrip => {
                if n % 2 == 0 {
                    [n, n + 1, n + 2]
                } else {
                    [n + 1, n, n + 2]
                }
            }
            Self::TriangleFan => [0, n + 1, n + 2],
        }
    }
}

/// How a vertex (or index) stream forms line segments.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Hash)]
pub enum LineTopology {
    /// Every two vertices form a segment; both end pixels are drawn.
    #[default]
    Lines,
    /// A connected polyline; joins are drawn once (each segment but the last
    /// omits its end pixel).
    LineStrip,
    /// A closed polyline; every segment omits its end pixel.
    LineLoop,
}

impl LineTopology {
    /// The number of segments `count` vertices form.
    #[must_use]
    pub const fn segment_count(self, count: usize) -> usize {
        match self {
            Self::Lines => count / 2,
            Self::LineStrip => count.saturating_sub(1),
            Self::LineLoop => {
                if count >= 2 {
                    count
                } else {
                    0
                }
            }
        }
    }

    /// Stream positions of segment `n`'s ends, and whether to draw its last
    /// pixel, for a stream of `count` vertices.
    #[must_use]
    pub const fn segment(self, n: usize, count: usize) -> ([usize; 2], bool) {
        match self {
            Self::Lines => ([2 * n, 2 * n + 1], true),
            Self::LineStrip => ([n, n + 1], n + 2 == count),
            Self::LineLoop => ([n, (n + 1) % count], false),
        }
    }
}

/// An index type for indexed draws.
pub trait Index: Copy {
    /// The index as a `usize`.
    fn to_usize(self) -> usize;
}

impl Index for u8 {
    #[inline]
    fn to_usize(self) -> usize {
        self as usize
    }
}
impl Index for u16 {
    #[inline]
    fn to_usize(self) -> usize {
        self as usize
    }
}
impl Index for u32 {
    #[inline]
    fn to_usize(self) -> usize {
        self as usize
    }
}
impl Index for usize {
    #[inline]
    fn to_usize(self) -> usize {
        self
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn strips_keep_the_first_winding() {
        let s = Topology::TriangleStrip;
        assert_eq!(s.triangle_count(6), 4);
        assert_eq!(
            [s.triangle(0), s.triangle(1), s.triangle(2), s.triangle(3)],
            [[0, 1, 2], [2, 1, 3], [2, 3, 4], [4, 3, 5]]
        );
        let f = Topology::TriangleFan;
        assert_eq!([f.triangle(0), f.triangle(1), f.triangle(2)], [[0, 1, 2], [0, 2, 3], [0, 3, 4]]);
        assert_eq!(Topology::TriangleList.triangle_count(7), 2);
        assert_eq!(Topology::TriangleStrip.triangle_count(1), 0);
    }

    #[test]
    fn line_segments() {
        assert_eq!(LineTopology::Lines.segment_count(5), 2);
        assert_eq!(LineTopology::LineStrip.segment(0, 3), ([0, 1], false));
        assert_eq!(LineTopology::LineStrip.segment(1, 3), ([1, 2], true));
        assert_eq!(LineTopology::LineLoop.segment_count(3), 3);
        assert_eq!(LineTopology::LineLoop.segment(2, 3), ([2, 0], false));
        assert_eq!(LineTopology::LineLoop.segment_count(1), 0);
    }
}
