//! The depth test (lecture 9, "the z-buffer algorithm").

/// How an incoming fragment's depth compares with the stored one for the
/// fragment to pass.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Hash)]
pub enum DepthFunc {
    /// Never passes.
    Never,
    /// Passes if incoming < stored (the default: of two equal depths the
    /// first drawn stays).
    #[default]
    Less,
    /// Passes if incoming == stored.
    Equal,
    /// Passes if incoming <= stored.
    LessEqual,
    /// Passes if incoming > stored.
    Greater,
    /// Passes if incoming != stored.
    NotEqual,
    /// Passes if incoming >= stored.
    GreaterEqual,
    /// Always passes.
    Always,
}

impl DepthFunc {
    /// Whether `incoming` passes against `stored`.
    #[inline(always)]
    #[must_use]
    pub fn passes<D: Ord>(self, incoming: D, stored: D) -> bool {
        match self {
            Self::Never => false,
            Self::Less => incoming < stored,
            Self::Equal => incoming == stored,
            Self::LessEqual => incoming <= stored,
            Self::Greater => incoming > stored,
            Self::NotEqual => incoming != stored,
            Self::GreaterEqual => incoming >= stored,
            Self::Always => true,
        }
    }
}

/// The depth test and whether passing fragments write their depth.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
#[non_exhaustive]
pub struct DepthState {
    /// The comparison.
    pub func: DepthFunc,
    /// Whether a passing fragment stores its depth.
    pub write: bool,
}

impl DepthState {
    /// `LESS` with depth writes: the z-buffer algorithm of lecture 9.
    pub const LESS_WRITE: Self = Self { func: DepthFunc::Less, write: true };
    /// `LEQUAL` with depth writes (the benchmark scenes' setting).
    pub const LESS_EQUAL_WRITE: Self = Self { func: DepthFunc::LessEqual, write: true };
    /// Test with `LESS` but never write (e.g. transparent geometry drawn after
    /// the opaque scene).
    pub const LESS_READ_ONLY: Self = Self { func: DepthFunc::Less, write: false };
    /// No depth test and no writes: draw order decides (painter's algorithm,
    /// 2D drawing).
    pub const DISABLED: Self = Self { func: DepthFunc::Always, write: false };

    /// A depth state from its parts.
    #[must_use]
    pub const fn new(func: DepthFunc, write: bool) -> Self {
        Self { func, write }
    }
}

impl Default for DepthState {
    fn default() -> Self {
        Self::LESS_WRITE
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn every_comparison() {
        use DepthFunc::*;
        let table = [
            (Never, [false, false, false]),
            (Less, [true, false, false]),
            (Equal, [false, true, false]),
            (LessEqual, [true, true, false]),
            (Greater, [false, false, true]),
            (NotEqual, [true, false, true]),
            (GreaterEqual, [false, true, true]),
            (Always, [true, true, true]),
        ];
        for (f, expect) in table {
            assert_eq!([f.passes(1, 2), f.passes(2, 2), f.passes(3, 2)], expect, "{f:?}");
        }
    }
}
