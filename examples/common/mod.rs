//! What the simulator examples share: showing an animation either headless
//! (the default: a few frames written as PNGs, so the examples run on a
//! fresh machine and in CI) or in an SDL window (`--features sdl`, which
//! needs `apt-get install libsdl2-dev`).

#![allow(dead_code)] // each example uses part of it

pub mod cube;

use embedded_graphics::pixelcolor::Rgb565;
use embedded_graphics::prelude::*;
use embedded_graphics_simulator::{OutputSettingsBuilder, SimulatorDisplay};

/// Display size of every example.
pub const SIZE: Size = Size::new(320, 240);

/// The examples' lens: `gluPerspective(60 deg, w / h, 0.1, 100)`.
pub fn lens(w: u32, h: u32) -> fixel::math::Mat4 {
    use fixel::math::{fx, Angle, Mat4};
    Mat4::try_perspective_rh_gl(Angle::from_degrees(fx(60.0)), fixel::math::aspect_ratio(w, h), fx(0.1), fx(100.0))
        .expect("valid projection")
}

/// Frames written by a headless run.
const HEADLESS_FRAMES: [u32; 3] = [0, 20, 40];

/// Runs `draw(frame, display)` as an animation named `name`: headless, the
/// frames of `HEADLESS_FRAMES` go to `target/example-frames/NAME-FRAME.png`
/// (or the folder given as the first argument); with the `sdl` feature, a
/// window shows frame after frame until it is closed.
pub fn show(name: &str, mut draw: impl FnMut(u32, &mut SimulatorDisplay<Rgb565>)) {
    let mut display = SimulatorDisplay::<Rgb565>::new(SIZE);
    let settings = OutputSettingsBuilder::new().scale(2).build();
    #[cfg(feature = "sdl")]
    {
        use embedded_graphics_simulator::{SimulatorEvent, Window};
        let _ = HEADLESS_FRAMES;
        let mut window = Window::new(name, &settings);
        for frame in 0u32.. {
            draw(frame, &mut display);
            window.update(&display);
            if window.events().any(|e| e == SimulatorEvent::Quit) {
                return;
            }
        }
    }
    #[cfg(not(feature = "sdl"))]
    {
        let dir = std::env::args()
            .nth(1)
            .map(std::path::PathBuf::from)
            .unwrap_or_else(|| std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("target/example-frames"));
        std::fs::create_dir_all(&dir).expect("create the output folder");
        for frame in HEADLESS_FRAMES {
            draw(frame, &mut display);
            let path = dir.join(format!("{name}-{frame}.png"));
            display.to_rgb_output_image(&settings).save_png(&path).expect("write the PNG");
            println!("{}", path.display());
        }
    }
}
