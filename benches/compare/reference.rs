//! An independent f64 count of the many-small fragments, to explain fixel's
//! count against the notes' (which is euc's: unsnapped float coverage), the
//! way `tests/bench_scenes.rs` does for the sphere.
//!
//! Same input as fixel (the f32 clip coordinates rounded to 32.32), window
//! position `(x_ndc + 1) W / 2`, `(1 - y_ndc) H / 2` in f64, optionally
//! snapped to 1/256 pixel (round half to even, as fixel's viewport does);
//! pixel centres sampled with the top-left rule; depth tested `<=` with
//! writes, either on the exact z or on fixel's stored depth
//! (`round((z + 1) / 2 * 2^32)`, and its top 16 bits for a u16 buffer).

use fixel::math::Fx64;

use crate::scenes;

/// How the reference stores depth.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum DepthModel {
    /// z itself (what euc compares, up to its f32 rounding).
    Exact,
    /// fixel's window depth in 0.32 (a u32 depth buffer).
    U32,
    /// Its top 16 bits (a u16 depth buffer).
    U16,
}

/// Fragments of many-small at `w x h` passing the depth test.
pub fn many_small_fragments(w: u32, h: u32, snap: bool, depth: DepthModel) -> u64 {
    let q = |v: f32| Fx64::saturating_from_num(v);
    let mut zbuf = vec![f64::INFINITY; (w * h) as usize];
    let mut count = 0;
    for tri in scenes::many_small(w, h) {
        let win = tri.map(|p| {
            let (x, y) = (q(p[0]).to_num::<f64>(), q(p[1]).to_num::<f64>());
            let s = [(x + 1.0) * w as f64 / 2.0, (1.0 - y) * h as f64 / 2.0];
            if snap {
                s.map(|v| (v * 256.0).round_ties_even() / 256.0)
            } else {
                s
            }
        });
        let z_bits = q(tri[0][2]).to_bits() as i128;
        let d32 = ((z_bits + (1i128 << 32) + 1) >> 1).clamp(0, u32::MAX as i128) as u64;
        let z = match depth {
            DepthModel::Exact => q(tri[0][2]).to_num::<f64>(),
            DepthModel::U32 => d32 as f64,
            DepthModel::U16 => (d32 >> 16) as f64,
        };
        let [a, b, c] = win;
        let area = (b[0] - a[0]) * (c[1] - a[1]) - (c[0] - a[0]) * (b[1] - a[1]);
        if area == 0.0 {
            continue;
        }
        // Orient the edges so the inside is positive.
        let edges = if area > 0.0 { [(a, b), (b, c), (c, a)] } else { [(c, b), (b, a), (a, c)] };
        let lo = |k: usize| a[k].min(b[k]).min(c[k]).floor() as i64;
        let hi = |k: usize| a[k].max(b[k]).max(c[k]).ceil() as i64;
        for y in lo(1).max(0)..hi(1).min(h as i64) {
            for x in lo(0).max(0)..hi(0).min(w as i64) {
                let p = [x as f64 + 0.5, y as f64 + 0.5];
                let inside = edges.iter().all(|(u, v)| {
                    let e = (v[0] - u[0]) * (p[1] - u[1]) - (v[1] - u[1]) * (p[0] - u[0]);
                    let (ea, eb) = (u[1] - v[1], v[0] - u[0]);
                    e > 0.0 || (e == 0.0 && (ea > 0.0 || (ea == 0.0 && eb > 0.0)))
                });
                let k = (y * w as i64 + x) as usize;
                if inside && z <= zbuf[k] {
                    zbuf[k] = z;
                    count += 1;
                }
            }
        }
    }
    count
}

/// The sphere counts fixel must reproduce: the notes' unsnapped 25,709 at
/// 320x240, and 102,915 at 640x480 where snapping to 1/256 pixel moves two
/// pixel centres inside (`tests/bench_scenes.rs` proves both with its own f64
/// reference).
pub fn sphere_fragments_snapped(w: u32, h: u32) -> Option<u64> {
    match (w, h) {
        (320, 240) => Some(25_709),
        (640, 480) => Some(102_915),
        _ => None,
    }
}
