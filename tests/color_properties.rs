//! Invariants of blending, HSV and fast normalisation over random inputs.

use fixel::color::{blend, BlendMode, FromColor, Hsv, Rgb888, RgbFx, Rgba8888};
use fixel::math::inv_sqrt::normalize;
use fixel::math::{Fx, Vec3};
use proptest::prelude::*;

fn rgba() -> impl Strategy<Value = Rgba8888> {
    any::<[u8; 4]>().prop_map(|[r, g, b, a]| Rgba8888::new(r, g, b, a))
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(512))]

    #[test]
    fn over_an_opaque_pixel_lies_between_source_and_destination(s in rgba(), d in any::<[u8; 3]>()) {
        let d = Rgba8888::opaque(d[0], d[1], d[2]);
        let c = blend(s, d, BlendMode::Over);
        prop_assert_eq!(c.a, 255);
        for (x, (a, b)) in [c.r, c.g, c.b].into_iter().zip([(s.r, d.r), (s.g, d.g), (s.b, d.b)]) {
            prop_assert!(a.min(b) <= x && x <= a.max(b));
            // Within half an 8-bit step of the real-valued formula.
            let exact = (a as f64 * s.a as f64 + b as f64 * (255.0 - s.a as f64)) / 255.0;
            prop_assert!((x as f64 - exact).abs() <= 0.5);
        }
    }

    #[test]
    fn premultiplied_and_straight_over_agree(s in rgba(), d in any::<[u8; 3]>()) {
        // Premultiplying the source, then compositing, is straight over
        // within the rounding of the premultiplication.
        let d = Rgba8888::opaque(d[0], d[1], d[2]);
        let pm = |c: u8| ((c as u32 * s.a as u32 + 127) / 255) as u8;
        let p = blend(Rgba8888::new(pm(s.r), pm(s.g), pm(s.b), s.a), d, BlendMode::PremultipliedOver);
        let o = blend(s, d, BlendMode::Over);
        prop_assert!(p.r.abs_diff(o.r) <= 1 && p.g.abs_diff(o.g) <= 1 && p.b.abs_diff(o.b) <= 1, "{:?} {:?}", p, o);
    }

    #[test]
    fn hsv_round_trips(c in any::<[u8; 3]>()) {
        let c = Rgb888::new(c[0], c[1], c[2]);
        let h = Hsv::from_rgb(RgbFx::from_color(c));
        prop_assert_eq!(Rgb888::from_color(h.to_rgb()), c);
        if let Some(hue) = h.hue {
            prop_assert!(hue >= Fx::ZERO && hue < Fx::from_num(360));
        }
    }

    #[test]
    fn fast_normalisation_gives_unit_vectors(x in -1i32 << 30..1 << 30, y in -1i32 << 30..1 << 30, z in -1i32 << 30..1 << 30, shift in 0u32..30) {
        let v = Vec3::new(Fx::from_bits(x >> shift), Fx::from_bits(y >> shift), Fx::from_bits(z >> shift));
        match normalize(v) {
            None => prop_assert_eq!(v, Vec3::ZERO),
            Some(n) => {
                let len2 = n.length_squared_wide() as f64 / 2f64.powi(32);
                prop_assert!((len2 - 1.0).abs() <= 4.0 * 2f64.powi(-16), "{:?} -> {:?}", v, n);
            }
        }
    }
}
