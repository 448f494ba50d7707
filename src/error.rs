//! The crate's error type.

use core::fmt;

/// Everything that can go wrong in fixel, as a value: no operation panics.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
#[non_exhaustive]
pub enum Error {
    /// A float input was NaN or infinite.
    NotFinite,
    /// A value does not fit the fixed-point range it is converted to.
    OutOfRange,
    /// Projection parameters describe no valid view volume (e.g. `near <= 0`,
    /// `far <= near`, an empty window or a field of view outside (0, pi)).
    InvalidProjection,
    /// A world window has zero width or height.
    DegenerateWindow,
    /// A buffer slice has the wrong length for the dimensions given.
    BufferSize {
        /// Elements the dimensions need.
        expected: usize,
        /// Elements the slice has.
        actual: usize,
    },
    /// A width or height is zero or larger than [`MAX_TARGET_SIZE`](crate::MAX_TARGET_SIZE),
    /// or a stride is smaller than the width.
    InvalidDimensions,
    /// The colour and depth buffers of a framebuffer differ in size or position.
    AttachmentMismatch,
    /// A viewport or scissor rectangle is empty or outside the supported range.
    InvalidRect,
    /// A vertex index points past the end of the vertex slice.
    IndexOutOfBounds {
        /// The offending index.
        index: usize,
        /// The number of vertices.
        len: usize,
    },
    /// A caller-supplied scratch buffer is too small for the draw.
    ScratchTooSmall {
        /// Elements needed.
        needed: usize,
        /// Elements available.
        available: usize,
    },
    /// A bounded collection (clip planes, display list, stack...) is full.
    CapacityExceeded,
    /// A matrix stack was popped with only its bottom matrix left
    /// (OpenGL's `GL_STACK_UNDERFLOW`).
    StackUnderflow,
    /// A call out of order: an immediate-mode `begin` inside `begin`, a
    /// vertex or `end` without `begin` (OpenGL's `GL_INVALID_OPERATION`), or
    /// a scene-graph node whose parent does not exist.
    InvalidOperation,
    /// A matrix that must be inverted has none (e.g. a model matrix with a
    /// zero scale, whose normals are undefined).
    SingularMatrix,
    /// A model file (STL, OBJ) is malformed, truncated or out of range; the
    /// error names the line or byte offset and what was expected there.
    Parse(crate::geometry::load::ParseError),
    /// A filter kernel has an even or too large size, a zero or too large
    /// divisor, or weights too large to be summed exactly (see
    /// [`Kernel`](crate::antialias::Kernel)).
    InvalidKernel,
}

impl fmt::Display for Error {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            Self::NotFinite => f.write_str("float value is NaN or infinite"),
            Self::OutOfRange => f.write_str("value outside the fixed-point range"),
            Self::InvalidProjection => f.write_str("projection parameters describe no valid view volume"),
            Self::DegenerateWindow => f.write_str("world window has zero width or height"),
            Self::BufferSize { expected, actual } => {
                write!(f, "buffer has {actual} elements, dimensions need {expected}")
            }
            Self::InvalidDimensions => f.write_str("width, height or stride out of range"),
            Self::AttachmentMismatch => f.write_str("colour and depth buffers differ in size or position"),
            Self::InvalidRect => f.write_str("viewport or scissor rectangle empty or out of range"),
            Self::IndexOutOfBounds { index, len } => {
                write!(f, "vertex index {index} out of bounds for {len} vertices")
            }
            Self::ScratchTooSmall { needed, available } => {
                write!(f, "scratch buffer holds {available} elements, the draw needs {needed}")
            }
            Self::CapacityExceeded => f.write_str("bounded collection is full"),
            Self::StackUnderflow => f.write_str("matrix stack popped below its bottom matrix"),
            Self::InvalidOperation => f.write_str("call out of order"),
            Self::SingularMatrix => f.write_str("matrix has no inverse"),
            Self::Parse(e) => write!(f, "model file: {e}"),
            Self::InvalidKernel => f.write_str("filter kernel size, divisor or weights out of range"),
        }
    }
}

impl core::error::Error for Error {}

/// Lets `?` pass the result of an infallible operation (e.g. drawing into a
/// [`ColorBuffer`](crate::target::ColorBuffer) or presenting to an
/// in-memory display) where a fixel [`Error`] is expected.
impl From<core::convert::Infallible> for Error {
    fn from(e: core::convert::Infallible) -> Self {
        match e {}
    }
}
