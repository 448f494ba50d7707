//! [`RoundingDivisor`]: exact rounded division by a fixed integer, with one
//! multiplication per quotient and no division instruction (a Cortex-M0
//! has none).

/// Division by a fixed `d`, rounded to nearest with ties upwards:
/// `round(n / d) = floor((n + floor(d / 2)) / d)` (for odd `d` no tie can
/// occur), for every numerator `n <= MAX_NUMERATOR`.
///
/// The quotient is `((n + floor(d/2)) * m) >> s` with `l = ceil(log2 d)`,
/// `s = 31 + l` and `m = ceil(2^s / d)`: since `0 <= m d - 2^s < d <= 2^l`,
/// this equals the true floor for every numerator below `2^31` (Granlund
/// and Montgomery, "Division by invariant integers using multiplication",
/// theorem 4.2). `m < 2^33` and the numerator is below `2^31`, so the
/// product fits a `u64`. Exact for every input in range, the same on every
/// target; checked against `/` in the tests.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub(crate) struct RoundingDivisor {
    half: u32,
    magic: u64,
    shift: u32,
}

impl RoundingDivisor {
    /// The largest numerator [`round`](Self::round) accepts.
    pub const MAX_NUMERATOR: u32 = 1 << 30;
    /// The largest divisor.
    pub const MAX_DIVISOR: u32 = 1 << 30;
    /// Division by 1 (what [`new`](Self::new) gives for 1).
    pub const ONE: Self = Self { half: 0, magic: 1 << 31, shift: 31 };

    /// Division by `d`; `None` for 0 or a divisor above [`MAX_DIVISOR`](Self::MAX_DIVISOR).
    #[must_use]
    pub const fn new(d: u32) -> Option<Self> {
        if d == 0 || d > Self::MAX_DIVISOR {
            return None;
        }
        let l = if d == 1 { 0 } else { 32 - (d - 1).leading_zeros() };
        let shift = 31 + l;
        let magic = (1u64 << shift).div_ceil(d as u64);
        Some(Self { half: d / 2, magic, shift })
    }

    /// `round(n / d)`, ties upwards; `n` is clamped to [`MAX_NUMERATOR`](Self::MAX_NUMERATOR).
    #[inline(always)]
    #[must_use]
    pub fn round(&self, n: u32) -> u32 {
        let n = n.min(Self::MAX_NUMERATOR) + self.half;
        ((n as u64 * self.magic) >> self.shift) as u32
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn equals_rounded_division() {
        let mut s = 0x2545_f491u32;
        let mut rnd = || {
            s ^= s << 13;
            s ^= s >> 17;
            s ^= s << 5;
            s
        };
        let mut divisors: std::vec::Vec<u32> = (1..=1100).collect();
        divisors.extend([36 * 4, 36 * 16, 1 << 20, (1 << 20) + 1, 1 << 29, (1 << 30) - 1, 1 << 30]);
        for _ in 0..200 {
            divisors.push(rnd() % (1 << 30) + 1);
        }
        for &d in &divisors {
            let r = RoundingDivisor::new(d).unwrap();
            let exact = |n: u32| ((n as u64 + (d / 2) as u64) / d as u64) as u32;
            let edges = [0, 1, d / 2, d / 2 + 1, d - 1, d, d + 1, RoundingDivisor::MAX_NUMERATOR];
            for n in edges.into_iter().chain((0..200).map(|_| rnd() % (RoundingDivisor::MAX_NUMERATOR + 1))) {
                assert_eq!(r.round(n), exact(n), "{n} / {d}");
            }
        }
        // The half-covered pixel: (255 + 255 + 0 + 0) / 4 = 127.5 rounds up.
        assert_eq!(RoundingDivisor::new(4).unwrap().round(510), 128);
        assert_eq!(RoundingDivisor::new(36).unwrap().round(36 * 200 + 17), 200);
        assert_eq!(RoundingDivisor::new(36).unwrap().round(36 * 200 + 18), 201);
        assert_eq!(RoundingDivisor::new(1), Some(RoundingDivisor::ONE));
        assert!(RoundingDivisor::new(0).is_none() && RoundingDivisor::new((1 << 30) + 1).is_none());
    }
}
