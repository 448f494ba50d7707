//! Shared test helpers: golden PNG comparison and buffer conversions.
//!
//! Golden images live in `tests/golden/NAME.png` and are compared byte for
//! byte. Set `FIXEL_BLESS=1` to (re)write them — on purpose, after looking
//! at the result. On a mismatch the actual image, the expected one and a
//! diff (differing pixels red, the rest dimmed) are written to
//! `target/golden-failures/` and the test fails with their paths.
#![allow(dead_code)]

use fixel::color::{FromColor, Rgba8888};
use std::path::PathBuf;

fn root() -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR"))
}

/// Converts any colour buffer contents to RGBA bytes.
pub fn to_rgba<C: Copy>(pixels: &[C]) -> Vec<u8>
where
    Rgba8888: FromColor<C>,
{
    pixels
        .iter()
        .flat_map(|&c| {
            let p = Rgba8888::from_color(c);
            [p.r, p.g, p.b, p.a]
        })
        .collect()
}

fn save(path: &PathBuf, w: u32, h: u32, rgba: &[u8]) {
    std::fs::create_dir_all(path.parent().unwrap()).unwrap();
    image::save_buffer(path, rgba, w, h, image::ExtendedColorType::Rgba8).unwrap();
}

/// Compares an RGBA image with `tests/golden/{name}.png` (see module docs).
pub fn check_golden(name: &str, w: u32, h: u32, rgba: &[u8]) {
    assert_eq!(rgba.len(), (w * h * 4) as usize, "{name}: wrong buffer size");
    let golden = root().join("tests/golden").join(format!("{name}.png"));
    if std::env::var_os("FIXEL_BLESS").is_some() {
        save(&golden, w, h, rgba);
        eprintln!("blessed {}", golden.display());
        return;
    }
    let failures = root().join("target/golden-failures");
    let actual_path = failures.join(format!("{name}.actual.png"));
    let expected = match image::open(&golden) {
        Ok(img) => img.to_rgba8(),
        Err(e) => {
            save(&actual_path, w, h, rgba);
            panic!(
                "{name}: cannot read {} ({e}); actual image written to {}; run with FIXEL_BLESS=1 to create it",
                golden.display(),
                actual_path.display()
            );
        }
    };
    if expected.dimensions() == (w, h) && expected.as_raw().as_slice() == rgba {
        return;
    }
    save(&actual_path, w, h, rgba);
    let expected_path = failures.join(format!("{name}.expected.png"));
    expected.save(&expected_path).unwrap();
    let mut diff = vec![0u8; rgba.len()];
    let mut bad = 0usize;
    if expected.dimensions() == (w, h) {
        for (i, (a, e)) in rgba.chunks(4).zip(expected.as_raw().chunks(4)).enumerate() {
            let px = &mut diff[i * 4..i * 4 + 4];
            if a != e {
                bad += 1;
                px.copy_from_slice(&[255, 0, 0, 255]);
            } else {
                px.copy_from_slice(&[a[0] / 4, a[1] / 4, a[2] / 4, 255]);
            }
        }
    }
    let diff_path = failures.join(format!("{name}.diff.png"));
    save(&diff_path, w, h, &diff);
    panic!(
        "{name}: {bad} pixels differ from {} (sizes {:?} vs {:?}); see {}, {} and {}",
        golden.display(),
        expected.dimensions(),
        (w, h),
        actual_path.display(),
        expected_path.display(),
        diff_path.display()
    );
}

/// Renders a coverage grid as ASCII art: `#` where `covered(x, y)`.
pub fn ascii(w: i32, h: i32, covered: impl Fn(i32, i32) -> char) -> Vec<String> {
    (0..h).map(|y| (0..w).map(|x| covered(x, y)).collect()).collect()
}

/// Proptest settings: `default` cases, or `PROPTEST_CASES` when set (for a
/// long run by hand).
pub fn cases(default: u32) -> proptest::test_runner::Config {
    let cases = std::env::var("PROPTEST_CASES").ok().and_then(|v| v.parse().ok()).unwrap_or(default);
    proptest::test_runner::Config { cases, ..Default::default() }
}

/// A xorshift32 generator (`x ^= x << 13; x ^= x >> 17; x ^= x << 5`) from
/// `seed` (non-zero), returning each value modulo the `n` it is called with.
pub fn xorshift(mut seed: u32) -> impl FnMut(u32) -> u32 {
    move |n| {
        seed ^= seed << 13;
        seed ^= seed >> 17;
        seed ^= seed << 5;
        seed % n
    }
}
