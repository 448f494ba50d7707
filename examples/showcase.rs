//! Renders fixel's showcase scenes to PNG files and prints where they are.
//!
//! ```text
//! cargo run --release --example showcase
//! ```
//!
//! Everything is rendered by the integer pipeline into plain slices; the
//! `image` crate (a dev-dependency) only writes the PNG files.

use fixel::color::{FromColor, Rgb888, Rgba8888};
use fixel::prelude::*;
use fixel::scenes::showcase;
use std::path::{Path, PathBuf};

type SceneFn = fn(&mut Framebuffer<'_, Rgb888, u32>) -> Result<DrawStats, Error>;

fn render(w: u32, h: u32, scene: SceneFn) -> (Vec<Rgb888>, DrawStats) {
    let mut color = vec![showcase::BACKGROUND; (w * h) as usize];
    let mut depth = vec![u32::MAX; (w * h) as usize];
    let mut fb =
        Framebuffer::new(ColorBuffer::new(&mut color, w, h).unwrap(), DepthBuffer::new(&mut depth, w, h).unwrap())
            .unwrap();
    let stats = scene(&mut fb).expect("scene renders");
    (color, stats)
}

fn save(dir: &Path, name: &str, w: u32, h: u32, pixels: &[Rgb888]) -> PathBuf {
    let rgba: Vec<u8> = pixels
        .iter()
        .flat_map(|&c| {
            let p = Rgba8888::from_color(c);
            [p.r, p.g, p.b, p.a]
        })
        .collect();
    let path = dir.join(format!("{name}.png"));
    image::save_buffer(&path, &rgba, w, h, image::ExtendedColorType::Rgba8).expect("write PNG");
    path
}

fn main() {
    let dir = PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("target/showcase");
    std::fs::create_dir_all(&dir).expect("create target/showcase");
    let scenes: [(&str, u32, u32, SceneFn); 6] = [
        ("gouraud_triangle", 320, 240, showcase::gouraud_triangle),
        ("tetrahedron", 320, 240, showcase::tetrahedron),
        ("cube_views", 480, 480, showcase::cube_views),
        ("sphere", 320, 240, showcase::sphere),
        ("interpenetrating", 320, 240, showcase::interpenetrating),
        ("inside_box", 320, 240, showcase::inside_box),
    ];
    println!("fixel showcase: rendering {} scenes", scenes.len() + 1);
    // An overview sheet of 320 x 240 tiles, 3 across.
    let (tw, th) = (320u32, 240u32);
    let mut sheet = vec![Rgb888::new(0, 0, 0); (3 * tw * 2 * th) as usize];
    for (k, (name, w, h, scene)) in scenes.into_iter().enumerate() {
        let (px, stats) = render(w, h, scene);
        let path = save(&dir, name, w, h, &px);
        println!("  {:<18} {:>7} fragments  {}", name, stats.fragments, path.display());
        let (tile, _) = render(tw, th, scene);
        let (ox, oy) = ((k as u32 % 3) * tw, (k as u32 / 3) * th);
        for y in 0..th {
            let dst = ((oy + y) * 3 * tw + ox) as usize;
            sheet[dst..dst + tw as usize].copy_from_slice(&tile[(y * tw) as usize..((y + 1) * tw) as usize]);
        }
    }
    let path = save(&dir, "overview", 3 * tw, 2 * th, &sheet);
    println!("  {:<18} {:>7}            {}", "overview", "", path.display());
    let (w, h) = (480u32, 180u32);
    let bg = Rgb888::new(0x10, 0x10, 0x18);
    let mut px = vec![bg; (w * h) as usize];
    let mut buf = ColorBuffer::new(&mut px, w, h).unwrap();
    showcase::set_window(
        &mut buf,
        bg,
        Rgb888::new(0x60, 0x90, 0xE0),
        Rgb888::new(0xFF, 0xE0, 0x40),
        Rgb888::new(0x50, 0x50, 0x50),
    )
    .expect("set_window renders");
    let path = save(&dir, "set_window", w, h, &px);
    println!("  {:<18} {:>7}            {}", "set_window", "", path.display());
    println!("done: open the PNG files in {}", dir.display());
}
