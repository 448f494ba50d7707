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
    /// For `n` below [`triangle_count`](Self::triangle_count) of a stream
    /// (the only ones a draw asks for); for larger `n` the positions wrap
    /// around `usize` (no panic) and index nothing meaningful.
    #[must_use]
    pub const fn triangle(self, n: usize) -> [usize; 3] {
        let (n1, n2) = (n.wrapping_add(1), n.wrapping_add(2));
        match self {
            Self::TriangleList => {
                let first = n.wrapping_mul(3);
                [first, first.wrapping_add(1), first.wrapping_add(2)]
            }
            Self::TriangleStrip => {
                if n.is_multiple_of(2) {
                    [n, n1, n2]
                } else {
                    [n1, n, n2]
                }
            }
            Self::TriangleFan => [0, n1, n2],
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
    /// pixel, for a stream of `count` vertices. For `n` below
    /// [`segment_count`](Self::segment_count)`(count)` (the only ones a draw
    /// asks for); for larger `n` the positions wrap around `usize`, and a
    /// loop of no vertices closes at position 0 (no panic).
    #[must_use]
    pub const fn segment(self, n: usize, count: usize) -> ([usize; 2], bool) {
        match self {
            Self::Lines => {
                let first = n.wrapping_mul(2);
                ([first, first.wrapping_add(1)], true)
            }
            Self::LineStrip => ([n, n.wrapping_add(1)], n.wrapping_add(2) == count),
            Self::LineLoop => ([n, if count == 0 { 0 } else { n.wrapping_add(1) % count }], false),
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
