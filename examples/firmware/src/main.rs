//! fixel's untextured benchmark scenes (`fixel::scenes::bench::BenchScene`:
//! fill, gouraud-mesh, many-small) rendered at 160 x 120 in horizontal
//! bands on an emulated Cortex-M, each band streamed to a host file through
//! semihosting; QEMU then exits with status 0, or 1 after printing what
//! failed. The textured scenes are a separate image (`src/bin/textured.rs`):
//! all five scenes in one image need about 330 KB of flash on the M0, more
//! than the micro:bit's 256 KiB.
//!
//! | machine | core | band | display list |
//! |---|---|---|---|
//! | micro:bit (`m0`) | Cortex-M0, 16 KiB RAM | 8 rows (5 KiB colour + depth) | none: the geometry is re-run per band (`BandMode::Redraw`) |
//! | mps2-an386 (`m4`) | Cortex-M4F | 16 rows (10 KiB) | 640 triangles (60 KiB at 3 varyings, 37.5 KiB flat); a frame that does not fit is redrawn per band (`ListedOrRedraw`) |
//! | mps2-an386, feature `full-frame` (`m4full`) | Cortex-M4F | the whole frame, 120 rows (75 KiB) | none: one band, drawn once |
//!
//! The M4 list is sized like a 256 KiB part would allow, not like QEMU's
//! 4 MiB: the sphere fits, many-small (20,000 triangles) falls back.
//! Files: `<scene>-<machine>.bin`, Rgb565 little-endian, row 0 first —
//! byte-identical to what `cargo run --example bench_frames` renders on the
//! host in one full frame. Each scene prints one line with its fragment
//! count, band count, whether it was listed, and the SysTick ticks spent
//! rendering (not writing); `run.sh` turns these into instructions.
#![no_std]
#![no_main]

use cortex_m_rt::entry;
use fixel::color::Rgb565;
use fixel::pipeline::VertexCache;
use fixel::scenes::bench::{self, BenchScene};
use fixel_firmware::harness::{self, report, run, BAND_PIXELS, BAND_ROWS, CACHE, H, W};
use fixel_firmware::meter::Meter;
use panic_semihosting as _;

#[entry]
fn main() -> ! {
    harness::start();
    let mut color = [Rgb565::new(0, 0, 0); BAND_PIXELS];
    let mut depth = [0u16; BAND_PIXELS];
    let mut failed = false;
    for scene in BenchScene::ALL {
        let mut meter = Meter::default();
        let (c, d, m) = (&mut color[..], &mut depth[..], &mut meter);
        let result = match scene {
            BenchScene::Fill => run(scene.name(), c, d, m, |f| bench::draw_fill::<Rgb565, _>(f).map(|_| ())),
            BenchScene::GouraudMesh => run(scene.name(), c, d, m, |f| {
                let mut cache = VertexCache::<3, CACHE>::new();
                bench::draw_gouraud_mesh::<Rgb565, _, CACHE>(f, W, H, &mut cache).map(|_| ())
            }),
            BenchScene::ManySmall => {
                run(scene.name(), c, d, m, |f| bench::draw_many_small::<Rgb565, _>(f, W, H).map(|_| ()))
            }
        };
        failed |= !report(scene.name(), result, &meter);
    }
    harness::report_generator(BAND_ROWS);
    harness::finish(BAND_ROWS, failed)
}
