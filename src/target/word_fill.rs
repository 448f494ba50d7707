//! Clearing a run of `u16` or `u32` depths in blocks of aligned words.
//!
//! On bare-metal targets a store loop of `FAR` over a depth buffer becomes a
//! call of compiler-builtins' `memset` (the bytes of `FAR` are all `0xFF`),
//! which stores one word per loop test: about 3 instructions a word on the
//! Cortex-M4. Eight words held in eight registers are four `strd` a block
//! there (LLVM unrolls four blocks): about 0.6 instructions a word. ARMv6-M
//! takes blocks of four words.

/// An integer a depth buffer stores, which fills a 32-bit word by
/// repetition: `u16` and `u32` only (the trait is sealed).
pub(crate) trait WordFill: Copy + sealed::Sealed {
    /// `self` repeated through 32 bits.
    fn word(self) -> u32;
}

mod sealed {
    /// Implemented for `u16` and `u32` only, which
    /// [`fill_words`](super::fill_words)'s safety argument relies on.
    pub trait Sealed {}
    impl Sealed for u16 {}
    impl Sealed for u32 {}
}

impl WordFill for u16 {
    #[inline(always)]
    fn word(self) -> u32 {
        self as u32 * 0x0001_0001
    }
}

impl WordFill for u32 {
    #[inline(always)]
    fn word(self) -> u32 {
        self
    }
}

/// Whether [`clear_depths`] takes [`fill_words`]: on bare-metal targets,
/// whose `memset` is compiler-builtins' word loop. Hosted targets take
/// `fill`, which calls their C library's `memset`.
const CLEAR_IN_WORDS: bool = cfg!(target_os = "none");

/// Sets every element of `run` to `value`: the clear of a `u16` or `u32`
/// depth buffer ([`DepthFormat::fill`](super::DepthFormat::fill)).
#[inline]
pub(crate) fn clear_depths<T: WordFill>(run: &mut [T], value: T) {
    if CLEAR_IN_WORDS {
        fill_words(run, value);
    } else {
        run.fill(value);
    }
}

/// Words a block: 8 where eight registers are free (Cortex-M3 and up), 4
/// on ARMv6-M, whose multiple stores take only the eight low registers
/// (measured on the M0 with 8: fill +0.7 %, the textured scenes +0.13 %,
/// the words spilled).
const BLOCK: usize = if cfg!(fixel_no_long_multiply) { 4 } else { 8 };

/// Sets every element of `run` to `value`, as `run.fill(value)` does: the
/// 4-aligned middle of the run as blocks of [`BLOCK`] words, the ends one
/// element at a time.
#[inline]
pub(crate) fn fill_words<T: WordFill>(run: &mut [T], value: T) {
    fill_in_blocks::<T, BLOCK>(run, value);
}

/// [`fill_words`] with blocks of `B` words.
#[allow(unsafe_code)]
#[inline(always)]
fn fill_in_blocks<T: WordFill, const B: usize>(run: &mut [T], value: T) {
    // SAFETY: `T` is `u16` or `u32` (sealed above): plain integers without
    // padding, so the run's memory may be viewed as `[u32; B]`s, which
    // are plain integers too, and any bits written through that view are
    // valid `T`s. `align_to_mut` only splits the slice, and the three
    // parts borrow disjoint parts of `run` for as long as `run` is
    // borrowed here.
    let (head, words, tail) = unsafe { run.align_to_mut::<[u32; B]>() };
    // Opaque to the optimiser, so that it can neither turn the loops back
    // into `memset` nor fold the block's words into one register: each
    // word its own value, held in a register of its own (one array through
    // `black_box` stayed in memory, and every block was copied from it by
    // two `ldm` and two `stm`).
    let value = core::hint::black_box(value);
    let word = value.word();
    let block: [u32; B] = core::array::from_fn(|_| core::hint::black_box(word));
    head.iter_mut().for_each(|d| *d = value);
    for w in words {
        *w = block;
    }
    tail.iter_mut().for_each(|d| *d = value);
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Every start alignment, lengths 0 to 39, 1,000 and 1,001, both block
    /// sizes: the same elements as `fill`, nothing outside the run touched.
    #[test]
    fn word_fills_equal_fill() {
        fn check<T: WordFill + PartialEq + core::fmt::Debug>(values: [T; 3], guard: T) {
            for start in 0..4 {
                for len in (0..40).chain([1000, 1001]) {
                    for &v in &values {
                        let mut a = [guard; 1100];
                        let mut b = a;
                        fill_in_blocks::<T, 4>(&mut a[start..start + len], v);
                        let mut c = b;
                        fill_in_blocks::<T, 8>(&mut c[start..start + len], v);
                        let mut d = b;
                        fill_words(&mut d[start..start + len], v);
                        b[start..start + len].fill(v);
                        assert_eq!(a, b, "blocks of 4: start {start}, length {len}, value {v:?}");
                        assert_eq!(c, b, "blocks of 8: start {start}, length {len}, value {v:?}");
                        assert_eq!(d, b, "start {start}, length {len}, value {v:?}");
                    }
                }
            }
        }
        check::<u16>([u16::MAX, 0x1234, 0], 0x5A5A);
        check::<u32>([u32::MAX, 0x1234_5678, 0], 0x5A5A_5A5A);
    }

    /// The repeated words.
    #[test]
    fn words_repeat_the_value() {
        assert_eq!(0xABCDu16.word(), 0xABCD_ABCD);
        assert_eq!(u16::MAX.word(), u32::MAX);
        assert_eq!(0x1234_5678u32.word(), 0x1234_5678);
    }
}
