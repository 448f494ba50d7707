//! The stencil test (lecture 4, "auxiliary buffers: alpha, stencil"): an
//! 8-bit value per pixel in caller memory that fragments test against a
//! reference and update, for masks such as a planar mirror, a portal or a
//! shadow volume.
//!
//! OpenGL's semantics: the test compares `reference & read_mask` with
//! `stored & read_mask` by a [`StencilFunc`]; the fragment then takes one of
//! three ways, each with its [`StencilOp`] —
//!
//! 1. **fail**: the stencil test failed (the fragment is dropped);
//! 2. **depth fail**: it passed, but the depth test failed (dropped);
//! 3. **pass**: both passed and the fragment shader kept it (written).
//!
//! The operation's result is written through `write_mask`:
//! `stored = (stored & !write_mask) | (op(stored) & write_mask)`.
//!
//! Both tests run before the fragment shader (early fragment tests, like
//! the depth test); a fragment the shader discards applies no operation
//! (it never reached the merge), so a shader that discards draws a cutout
//! into the stencil exactly as it draws into the colour buffer.
//!
//! Without a stencil buffer attached, or with the test disabled
//! ([`RasterState::stencil`](crate::raster::RasterState::stencil) `None`),
//! every fragment passes and nothing is written, as in OpenGL.

use super::{DepthFunc, Surface};

/// A stencil buffer: a [`Surface`] of 8-bit values in caller memory,
/// attached with [`Framebuffer::with_stencil`](super::Framebuffer::with_stencil).
pub type StencilBuffer<'a> = Surface<'a, u8>;

/// The stencil comparison: a fragment passes when
/// `func.passes(reference & read_mask, stored & read_mask)`, the comparisons
/// of the depth test with the reference in place of the incoming depth
/// (`Less` passes when the reference is smaller than the stored value, as
/// `GL_LESS`).
pub type StencilFunc = DepthFunc;

/// What a stencil operation writes (before the write mask), for a stored
/// value `s` and the reference `r`.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Hash)]
pub enum StencilOp {
    /// `s` (`GL_KEEP`).
    #[default]
    Keep,
    /// `0` (`GL_ZERO`).
    Zero,
    /// `r` (`GL_REPLACE`).
    Replace,
    /// `min(s + 1, 255)` (`GL_INCR`).
    IncrementClamp,
    /// `max(s - 1, 0)` (`GL_DECR`).
    DecrementClamp,
    /// `(s + 1) mod 256` (`GL_INCR_WRAP`).
    IncrementWrap,
    /// `(s - 1) mod 256` (`GL_DECR_WRAP`).
    DecrementWrap,
    /// `!s`, every bit flipped (`GL_INVERT`).
    Invert,
}

impl StencilOp {
    /// The operation's value for stored `s` and reference `r` (before the
    /// write mask).
    #[inline]
    #[must_use]
    pub const fn apply(self, s: u8, r: u8) -> u8 {
        match self {
            Self::Keep => s,
            Self::Zero => 0,
            Self::Replace => r,
            Self::IncrementClamp => s.saturating_add(1),
            Self::DecrementClamp => s.saturating_sub(1),
            Self::IncrementWrap => s.wrapping_add(1),
            Self::DecrementWrap => s.wrapping_sub(1),
            Self::Invert => !s,
        }
    }
}

/// The stencil state of one face: test, masks and the three operations.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub struct StencilFace {
    /// The comparison of the reference with the stored value.
    pub func: StencilFunc,
    /// The reference value (`glStencilFunc`'s `ref`).
    pub reference: u8,
    /// The bits compared (`glStencilFunc`'s `mask`).
    pub read_mask: u8,
    /// The bits an operation may change (`glStencilMask`).
    pub write_mask: u8,
    /// Applied when the stencil test fails.
    pub fail: StencilOp,
    /// Applied when the stencil test passes and the depth test fails.
    pub depth_fail: StencilOp,
    /// Applied when both pass and the fragment is written.
    pub pass: StencilOp,
}

impl Default for StencilFace {
    /// OpenGL's initial state: `ALWAYS`, reference 0, all bits compared and
    /// writable, every operation `KEEP`.
    fn default() -> Self {
        Self::new(StencilFunc::Always, 0)
    }
}

impl StencilFace {
    /// A test of `func` against `reference`, all bits compared and
    /// writable, all operations [`StencilOp::Keep`].
    #[must_use]
    pub const fn new(func: StencilFunc, reference: u8) -> Self {
        Self {
            func,
            reference,
            read_mask: 0xff,
            write_mask: 0xff,
            fail: StencilOp::Keep,
            depth_fail: StencilOp::Keep,
            pass: StencilOp::Keep,
        }
    }

    /// With the operations for stencil fail, depth fail and pass
    /// (`glStencilOp(sfail, dpfail, dppass)`).
    #[must_use]
    pub const fn with_ops(mut self, fail: StencilOp, depth_fail: StencilOp, pass: StencilOp) -> Self {
        self.fail = fail;
        self.depth_fail = depth_fail;
        self.pass = pass;
        self
    }

    /// With the compared bits.
    #[must_use]
    pub const fn with_read_mask(mut self, mask: u8) -> Self {
        self.read_mask = mask;
        self
    }

    /// With the writable bits.
    #[must_use]
    pub const fn with_write_mask(mut self, mask: u8) -> Self {
        self.write_mask = mask;
        self
    }

    /// Whether a fragment passes against the stored value `s`.
    #[inline]
    #[must_use]
    pub fn passes(&self, s: u8) -> bool {
        self.func.passes(self.reference & self.read_mask, s & self.read_mask)
    }

    /// `s` after `op`, through the write mask.
    #[inline]
    #[must_use]
    pub const fn update(&self, s: u8, op: StencilOp) -> u8 {
        (s & !self.write_mask) | (op.apply(s, self.reference) & self.write_mask)
    }
}

/// The stencil test of a draw: one [`StencilFace`] for front-facing and one
/// for back-facing triangles (OpenGL's `glStencilFuncSeparate`; two-sided
/// stencil counts shadow-volume faces in one pass). Lines and points are
/// front facing.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Hash)]
pub struct StencilTest {
    /// For front-facing primitives.
    pub front: StencilFace,
    /// For back-facing triangles.
    pub back: StencilFace,
}

impl StencilTest {
    /// The same state for both faces.
    #[must_use]
    pub const fn both(face: StencilFace) -> Self {
        Self { front: face, back: face }
    }

    /// The state for a primitive of the given facing.
    #[inline]
    #[must_use]
    pub const fn face(&self, front_facing: bool) -> &StencilFace {
        if front_facing {
            &self.front
        } else {
            &self.back
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn every_op_at_the_boundaries() {
        use StencilOp::*;
        // (op, [result for s = 0, 1, 254, 255]) with reference 7.
        let table = [
            (Keep, [0, 1, 254, 255]),
            (Zero, [0, 0, 0, 0]),
            (Replace, [7, 7, 7, 7]),
            (IncrementClamp, [1, 2, 255, 255]),
            (DecrementClamp, [0, 0, 253, 254]),
            (IncrementWrap, [1, 2, 255, 0]),
            (DecrementWrap, [255, 0, 253, 254]),
            (Invert, [255, 254, 1, 0]),
        ];
        for (op, expect) in table {
            assert_eq!([0, 1, 254, 255].map(|s| op.apply(s, 7)), expect, "{op:?}");
        }
    }

    #[test]
    fn write_mask_keeps_protected_bits() {
        let f = StencilFace::new(StencilFunc::Always, 0b1010_1010).with_write_mask(0x0f);
        // Replace writes only the low nibble of the reference.
        assert_eq!(f.update(0xf0, StencilOp::Replace), 0xfa);
        // Increment wraps inside the writable bits: 0x?f + 1 = 0x?0.
        assert_eq!(f.update(0x3f, StencilOp::IncrementWrap), 0x30);
        assert_eq!(f.update(0x00, StencilOp::DecrementWrap), 0x0f);
        assert_eq!(f.update(0xff, StencilOp::IncrementClamp), 0xff);
        assert_eq!(f.update(0x5a, StencilOp::Invert), 0x55);
        assert_eq!(f.update(0xab, StencilOp::Zero), 0xa0);
        assert_eq!(StencilFace::default().with_write_mask(0).update(9, StencilOp::Zero), 9);
    }

    #[test]
    fn test_compares_masked_reference_with_masked_value() {
        let f = StencilFace::new(StencilFunc::Equal, 1).with_read_mask(0x01);
        assert!(f.passes(1) && f.passes(0xff) && !f.passes(0) && !f.passes(0xfe));
        // GL_LESS: reference < stored.
        let less = StencilFace::new(StencilFunc::Less, 5);
        assert!(less.passes(6) && !less.passes(5) && !less.passes(0));
        assert!(!StencilFace::new(StencilFunc::Never, 0).passes(0));
        assert!(StencilFace::default().passes(0) && StencilFace::default().passes(255));
        let masked_out = StencilFace::new(StencilFunc::Equal, 0xf0).with_read_mask(0x0f);
        assert!(masked_out.passes(0x03 & 0xf0));
        let two = StencilTest { front: StencilFace::new(StencilFunc::Never, 0), back: StencilFace::default() };
        assert!(!two.face(true).passes(0) && two.face(false).passes(0));
    }
}
