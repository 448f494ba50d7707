//! The peer of issue 8, embedded-3dgfx 0.7 (crates.io), drawing the
//! benchmark scenes it can draw — fill, gouraud-mesh, textured-nearest,
//! many-small; it has no bilinear sampling — at 160 x 120 in the same
//! harness, bands and machines as fixel's images (`src/main.rs`,
//! `src/bin/textured.rs`), through the raster-primitive API the host
//! benchmark uses (`benches/compare/e3d_side.rs`): Rgb565 + u16 depth
//! (`depth-u16`), LEQUAL (its `z < stored + 1`), whole-pixel vertices, no
//! fill rule. See `scene.rs` for the vertex stage, `bands.rs` for the bands,
//! `texture.rs` for the texture.
//!
//! Files: `e3d-<scene>-<machine>.bin` (Rgb565 little-endian, row 0 first;
//! `run.sh` checks their size only: the peer's pixels differ from fixel's
//! by design). Each scene prints the line fixel's images print (fragments =
//! pixels the crate wrote after its depth test, counted by the target);
//! textured-bilinear prints `unsupported`.
#![no_std]
#![no_main]

mod bands;
mod scene;
mod texture;

use cortex_m_rt::entry;
use cortex_m_semihosting::hprintln;
use embedded_3dgfx::pipeline::rasterize::texture::TextureManager;
use embedded_3dgfx::{ZDepth, Z_MAX_VALUE};
use embedded_graphics_core::pixelcolor::Rgb565;
use fixel_firmware::harness::{self, report, BAND_PIXELS, BAND_ROWS, H, MACHINE, TEXTURED_BAND_ROWS, W};
use fixel_firmware::meter::Meter;
use panic_semihosting as _;
use scene::Scene;

const _: () = assert!(scene::FRAME.0 == W && scene::FRAME.1 == H, "build.rs FRAME != harness frame");
const _: () = assert!(TEXTURED_BAND_ROWS <= BAND_ROWS, "the textured band must fit the band buffer");

#[entry]
fn main() -> ! {
    harness::start();
    let mut color = [Rgb565::new(0, 0, 0); BAND_PIXELS];
    let mut depth: [ZDepth; BAND_PIXELS] = [Z_MAX_VALUE; BAND_PIXELS];
    let mut textures = TextureManager::<1>::new();
    let Some(texture_id) = textures.add_texture(texture::texture()) else {
        hprintln!("machine={} FAILED adding the texture", MACHINE);
        harness::finish(BAND_ROWS, true)
    };
    let mut failed = false;
    for scene in Scene::ALL {
        let mut meter = Meter::default();
        // fixel's band height for the scene, so both redraw as often.
        let rows = if scene == Scene::TexturedNearest { TEXTURED_BAND_ROWS } else { BAND_ROWS };
        let n = (rows * W) as usize;
        let result = bands::run(scene, &mut color[..n], &mut depth[..n], &textures, texture_id, &mut meter);
        failed |= !report(scene.name(), result, &meter);
    }
    hprintln!("scene=textured-bilinear machine={} unsupported (embedded-3dgfx samples nearest only)", MACHINE);
    harness::finish(BAND_ROWS, failed)
}
