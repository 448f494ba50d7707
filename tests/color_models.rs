//! Lecture 7's colour models with exact numbers: the notes' HSV formulas on
//! known colours, the monitor RGB to CIE matrix on the primaries.

use fixel::color::{Chromaticity, Cie, FromColor, Hsv, Rgb888, RgbFx};
use fixel::math::{fx_int, Fx};

fn hsv(r: u8, g: u8, b: u8) -> Hsv {
    Hsv::from_rgb(RgbFx::from_color(Rgb888::new(r, g, b)))
}

fn deg(d: i32) -> Option<Fx> {
    Some(fx_int(d))
}

#[test]
fn hsv_of_known_colours() {
    let (one, zero) = (Fx::ONE, Fx::ZERO);
    // Pure red: none of the notes' strict cases holds; b = g = 0 tie.
    assert_eq!(hsv(255, 0, 0), Hsv { hue: deg(0), saturation: one, value: one });
    // Yellow: r > b and g > b, Hue = 120 (1 - 0) / ((1 - 0) + (1 - 0)) = 60.
    assert_eq!(hsv(255, 255, 0), Hsv { hue: deg(60), saturation: one, value: one });
    assert_eq!(hsv(0, 255, 0).hue, deg(120));
    // Cyan: g > r and b > r, 120 + 120 * 1 / 2 = 180.
    assert_eq!(hsv(0, 255, 255).hue, deg(180));
    assert_eq!(hsv(0, 0, 255).hue, deg(240));
    assert_eq!(hsv(255, 0, 255).hue, deg(300));
    // Grey, white and black: hue undefined, S = 0.
    for v in [0u8, 128, 255] {
        let h = hsv(v, v, v);
        assert_eq!((h.hue, h.saturation), (None, zero));
        assert_eq!(h.value, fixel::color::unit_from_u8(v));
    }
    // Orange (1, 0.5, 0): the notes' formula gives 120 * 0.5 / 1.5 = 40.
    assert_eq!(Hsv::from_rgb(RgbFx::from_f32(1.0, 0.5, 0.0)).hue, deg(40));
    // S = (max - min) / max = (0.8 - 0.2) / 0.8 = 0.75; V = 0.8.
    let h = Hsv::from_rgb(RgbFx::from_f32(0.8, 0.2, 0.5));
    assert_eq!((h.saturation, h.value), (Fx::from_num(0.75), fixel::math::fx(0.8)));
    // Hue = 240 + 120 (0.8 - 0.2) / ((0.8 - 0.2) + (0.5 - 0.2)) = 320.
    assert!((h.hue.unwrap().to_num::<f64>() - 320.0).abs() < 2e-3, "{:?}", h.hue);
}

#[test]
fn hsv_round_trips_every_8_bit_grid_colour() {
    for r in (0..=255u8).step_by(15) {
        for g in (0..=255u8).step_by(15) {
            for b in (0..=255u8).step_by(5) {
                let c = Rgb888::new(r, g, b);
                let back = Rgb888::from_color(Hsv::from_rgb(RgbFx::from_color(c)).to_rgb());
                assert_eq!(back, c, "{c:?} -> {:?}", Hsv::from_rgb(RgbFx::from_color(c)));
            }
        }
    }
    // Hue wraps modulo 360.
    let h = Hsv { hue: Some(fx_int(420)), saturation: Fx::ONE, value: Fx::ONE };
    assert_eq!(Rgb888::from_color(h.to_rgb()), Rgb888::new(255, 255, 0));
}

#[test]
fn cie_matrix_on_the_primaries() {
    let c = |v: f64| Fx::from_num(v);
    let approx = |a: Fx, e: f64| (a.to_num::<f64>() - e).abs() < 1e-5;
    // The columns of the notes' matrix: red (0.628, 0.346, 0.026), green
    // (0.268, 0.588, 0.144), blue (0.150, 0.070, 0.780).
    for (rgb, xyz) in [
        (RgbFx::from_f32(1.0, 0.0, 0.0), [0.628, 0.346, 0.026]),
        (RgbFx::from_f32(0.0, 1.0, 0.0), [0.268, 0.588, 0.144]),
        (RgbFx::from_f32(0.0, 0.0, 1.0), [0.150, 0.070, 0.780]),
    ] {
        let t = Cie::from_rgb(rgb);
        assert!(approx(t.x, xyz[0]) && approx(t.y, xyz[1]) && approx(t.z, xyz[2]), "{t:?}");
        // The columns sum to 1, so the chromaticity is the column itself.
        assert_eq!(t.chromaticity(), Some(Chromaticity { x: t.x, y: t.y }));
        assert_eq!(t.chromaticity().map(|ch| (ch.x, ch.y)), Some((c(xyz[0]), c(xyz[1]))));
    }
    // White: (1.046, 1.004, 0.95), chromaticity (0.3487, 0.3347), near the
    // notes' white point x = y = 0.33.
    let w = Cie::from_rgb(RgbFx::WHITE).chromaticity().unwrap();
    assert!(approx(w.x, 1.046 / 3.0) && approx(w.y, 1.004 / 3.0), "{w:?}");
    assert_eq!(Cie::from_rgb(RgbFx::BLACK).chromaticity(), None);
}
