//! fixel's ray tracer on an emulated Cortex-M: the classic Whitted scene
//! (`fixel::raytrace::classic`) at 160 x 120, traced in bands of 8 rows into
//! an Rgb565 colour buffer, with SysTick counting the instructions spent
//! tracing. Prints the rays cast, the ticks and an FNV-1a hash of the frame
//! (little-endian Rgb565, row 0 first), which `cargo run --release
//! --example raytrace` prints for the host render: equal hashes show the
//! integer tracer gives the same bytes on both.
//!
//! ```text
//! cargo build --release --manifest-path examples/firmware/Cargo.toml \
//!     --target thumbv7em-none-eabihf --bin raytrace
//! qemu-system-arm -machine mps2-an386 -cpu cortex-m4 -nographic -monitor none -serial none \
//!     -semihosting-config enable=on,target=native -icount shift=0 \
//!     -kernel examples/firmware/target/thumbv7em-none-eabihf/release/raytrace
//! ```
//!
//! Instructions = ticks x 40 on mps2-an386 (25 MHz), x 62.5 on the micro:bit.
#![no_std]
#![no_main]

#[path = "../meter.rs"]
mod meter;

use cortex_m_rt::entry;
use cortex_m_semihosting::{debug, hprintln};
use embedded_graphics_core::pixelcolor::IntoStorage;
use fixel::color::Rgb565;
use fixel::raytrace::{classic, render, BruteForce, RayStats, Scene, Settings, Tracer};
use fixel::target::{ColorBuffer, PixelRect};
use meter::Meter;
use panic_semihosting as _;

const MACHINE: &str = env!("FW_MACHINE");
const W: u32 = 160;
const H: u32 = 120;
const BAND_ROWS: u32 = 8;

fn trace() -> Result<(RayStats, u64, u64), fixel::Error> {
    let prims = classic::primitives()?;
    let materials = classic::materials();
    let lights = classic::lights::<1>()?;
    let scene = Scene { materials: &materials, lights: &lights, area_lights: &[], background: classic::SKY };
    let mut tracer = Tracer::new(BruteForce::new(&prims[..]), scene, Settings::default());
    let camera = classic::camera(PixelRect::new(0, 0, W as i32, H as i32)?)?;
    let mut band = [Rgb565::new(0, 0, 0); (W * BAND_ROWS) as usize];
    let mut meter = Meter::default();
    let mut hash: u64 = 0xcbf2_9ce4_8422_2325;
    for y0 in (0..H).step_by(BAND_ROWS as usize) {
        let mut buffer = ColorBuffer::new(&mut band, W, BAND_ROWS)?.with_origin(0, y0 as i32)?;
        meter.begin();
        render(&mut tracer, &camera, &mut buffer);
        meter.end();
        for p in band.iter() {
            for b in p.into_storage().to_le_bytes() {
                hash = (hash ^ b as u64).wrapping_mul(0x0100_0000_01b3);
            }
        }
    }
    Ok((tracer.stats, meter.ticks, hash))
}

#[entry]
fn main() -> ! {
    meter::paint_stack();
    let Some(mut cp) = cortex_m::Peripherals::take() else {
        debug::exit(debug::EXIT_FAILURE);
        loop {
            cortex_m::asm::wfi();
        }
    };
    meter::start_systick(&mut cp.SYST);
    match trace() {
        Ok((s, ticks, hash)) => {
            hprintln!(
                "scene=whitted machine={} rays={} shadow_rays={} primitive_tests={} systick_ticks={} frame_fnv1a={:016x} stack_bytes={}",
                MACHINE,
                s.rays,
                s.shadow_rays,
                s.primitive_tests,
                ticks,
                hash,
                meter::stack_high_water()
            );
            debug::exit(debug::EXIT_SUCCESS);
        }
        Err(e) => {
            hprintln!("scene=whitted machine={} FAILED: {}", MACHINE, e);
            debug::exit(debug::EXIT_FAILURE);
        }
    }
    loop {
        cortex_m::asm::wfi();
    }
}
