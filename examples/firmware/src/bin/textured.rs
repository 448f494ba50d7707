//! fixel's textured benchmark scenes (`fixel::scenes::bench::TexturedScene`:
//! textured-nearest, textured-bilinear) at 160 x 120 in bands, like
//! `src/main.rs`, with the checker texture in flash
//! (`fixel_firmware::checker_texture`: 64 KiB indexed on the M4, 8 KiB of
//! bits on the M0). A separate image because the textured sphere's span
//! loops and sampler (about 115 KB on the M0) do not fit the micro:bit's
//! flash next to the other scenes.
#![no_std]
#![no_main]

use cortex_m_rt::entry;
use fixel::color::Rgb565;
use fixel::pipeline::VertexCache;
use fixel::scenes::bench::{self, TexturedScene};
use fixel_firmware::checker_texture::SphereShader;
use fixel_firmware::harness::{self, report, run, Failure, CACHE, H, W};
use fixel_firmware::meter::Meter;
use panic_semihosting as _;

/// Rows per band (6 on the M0: see `harness::config`).
const ROWS: u32 = harness::TEXTURED_BAND_ROWS;
const BAND_PIXELS: usize = (W * ROWS) as usize;

#[entry]
fn main() -> ! {
    harness::start();
    let mut color = [Rgb565::new(0, 0, 0); BAND_PIXELS];
    let mut depth = [0u16; BAND_PIXELS];
    let mut failed = false;
    for scene in TexturedScene::ALL {
        let mut meter = Meter::default();
        let result = SphereShader::new(scene.sampler()).map_err(Failure::from).and_then(|shader| {
            run(scene.name(), &mut color, &mut depth, &mut meter, |f| {
                let mut cache = VertexCache::<3, CACHE>::new();
                bench::draw_textured_sphere(f, W, H, shader.clone(), &mut cache).map(|_| ())
            })
        });
        failed |= !report(scene.name(), result, &meter);
    }
    harness::finish(ROWS, failed)
}
