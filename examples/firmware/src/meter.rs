//! Measuring the render: instruction-count markers for
//! `shared/tools/count-insns.sh`, SysTick as a deterministic instruction
//! counter under `qemu -icount shift=0`, and the stack high-water mark.

use core::arch::asm;
use cortex_m::peripheral::{syst::SystClkSource, SYST};

/// Start of a measured region. The bodies differ so the linker cannot fold
/// the two markers, and the asm has no `nomem`, so the compiler cannot move
/// the render's stores across it (fat LTO sees everything else).
#[no_mangle]
#[inline(never)]
pub extern "C" fn bench_begin() {
    unsafe { asm!("nop") }
}

/// End of a measured region.
#[no_mangle]
#[inline(never)]
pub extern "C" fn bench_end() {
    unsafe { asm!("nop", "nop") }
}

/// Free-running SysTick on the core clock (24-bit, counting down). Under
/// `-icount shift=0` one tick is a fixed number of instructions (x40 on
/// mps2-an386 at 25 MHz, x62.5 on the micro:bit at 16 MHz); without
/// `-icount` it follows host time and is noise.
pub fn start_systick(syst: &mut SYST) {
    syst.set_clock_source(SystClkSource::Core);
    syst.set_reload(0x00FF_FFFF);
    syst.clear_current();
    syst.enable_counter();
}

/// Accumulates SysTick ticks over begin/end pairs (each pair must be
/// shorter than one 2^24-tick wrap).
#[derive(Default)]
pub struct Meter {
    start: u32,
    /// Ticks inside the measured regions so far.
    pub ticks: u64,
}

impl Meter {
    /// Opens a region.
    #[inline(always)]
    pub fn begin(&mut self) {
        self.start = SYST::get_current();
        bench_begin();
    }

    /// Closes the region opened last.
    #[inline(always)]
    pub fn end(&mut self) {
        bench_end();
        let now = SYST::get_current();
        self.ticks += (self.start.wrapping_sub(now) & 0x00FF_FFFF) as u64;
    }
}

extern "C" {
    static mut _stack_end: u32; // cortex-m-rt: lowest address the stack may use
    static mut _stack_start: u32; // cortex-m-rt: initial stack pointer (end of RAM)
}

const PAINT: u32 = 0xDEAD_BEEF;
/// Paint at most this much (the M4 machine has MiBs of RAM).
const PAINT_MAX: usize = 256 * 1024;

fn paint_low() -> usize {
    let lo = core::ptr::addr_of_mut!(_stack_end) as usize;
    let hi = core::ptr::addr_of_mut!(_stack_start) as usize;
    lo.max(hi.saturating_sub(PAINT_MAX))
}

/// Fills the unused stack below the current stack pointer with a pattern.
#[inline(never)]
pub fn paint_stack() {
    let sp = cortex_m::register::msp::read() as usize - 64;
    let mut p = paint_low();
    while p < sp {
        unsafe { core::ptr::write_volatile(p as *mut u32, PAINT) };
        p += 4;
    }
}

/// Bytes of stack used since [`paint_stack`]: from the top of RAM down to
/// the lowest overwritten word.
pub fn stack_high_water() -> usize {
    let hi = core::ptr::addr_of_mut!(_stack_start) as usize;
    let mut p = paint_low();
    while p < hi && unsafe { core::ptr::read_volatile(p as *const u32) } == PAINT {
        p += 4;
    }
    hi - p
}
