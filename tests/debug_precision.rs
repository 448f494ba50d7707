use fixel::prelude::*;
use fixel::scenes::sphere;
use fixel::setup::Viewport;

#[test]
fn snapped_positions_vs_f64() {
    for (w, h) in [(320u32, 240u32), (640, 480)] {
        let shader = sphere::LitSphere::new(w, h);
        let vp = Viewport::new(PixelRect::new(0, 0, w as i32, h as i32).unwrap());
        let (rx, ry) = (0.4f64, 0.7f64);
        let f = 1.0 / (30f64.to_radians()).tan();
        let aspect = w as f64 / h as f64;
        let (n, fa) = (0.1f64, 100.0f64);
        let mut diffs = 0;
        let mut maxerr = 0f64;
        for i in 0..=32 {
            for j in 0..=32 {
                let th = std::f64::consts::PI * i as f64 / 32.0;
                let ph = 2.0 * std::f64::consts::PI * j as f64 / 32.0;
                let p = [th.sin() * ph.cos(), th.cos(), th.sin() * ph.sin()];
                let qv = sphere::VERTICES[i * 33 + j].position;
                let p = if std::env::var("QUANT").is_ok() { [qv.x.to_num::<f64>()/256.0, qv.y.to_num::<f64>()/256.0, qv.z.to_num::<f64>()/256.0] } else { p };
                // Ry(0.7) then Rx(0.4)
                let (c, s) = (ry.cos(), ry.sin());
                let q = [c * p[0] + s * p[2], p[1], -s * p[0] + c * p[2]];
                let (c, s) = (rx.cos(), rx.sin());
                let r = [q[0], c * q[1] - s * q[2], s * q[1] + c * q[2]];
                let e = [r[0], r[1], r[2] - 2.5];
                let clip = [f / aspect * e[0], f * e[1], (fa + n) / (n - fa) * e[2] + 2.0 * fa * n / (n - fa), -e[2]];
                let xw = (clip[0] / clip[3] + 1.0) * w as f64 / 2.0 * 256.0;
                let yw = (1.0 - clip[1] / clip[3]) * h as f64 / 2.0 * 256.0;
                let v = fixel::vertex::VertexShader::shade(&shader, &sphere::VERTICES[i * 33 + j]);
                let wv = vp.project(&v);
                let ex = xw.round_ties_even() as i32;
                let ey = yw.round_ties_even() as i32;
                maxerr = maxerr.max((wv.x as f64 - xw).abs()).max((wv.y as f64 - yw).abs());
                if ex != wv.x || ey != wv.y {
                    diffs += 1;
                }
            }
        }
        eprintln!("{w}x{h}: {diffs} of 1089 vertices snap differently; max err {maxerr:.3} subpixels");
    }
}

#[test]
fn mvp_entries_vs_f64() {
    let m = sphere::model_view_projection(640, 480);
    let (rx, ry) = (0.4f64, 0.7f64);
    let f = 1.0 / (30f64.to_radians()).tan();
    let aspect = 640.0 / 480.0;
    let (n, fa) = (0.1f64, 100.0f64);
    // rows of P*V*M in f64
    let (cx, sx, cy, sy) = (rx.cos(), rx.sin(), ry.cos(), ry.sin());
    let mrot = [[cy, 0.0, sy], [sx * sy, cx, -sx * cy], [-cx * sy, sx, cx * cy]];
    let p = [[f / aspect, 0.0, 0.0, 0.0], [0.0, f, 0.0, 0.0], [0.0, 0.0, (fa + n) / (n - fa), 2.0 * fa * n / (n - fa)], [0.0, 0.0, -1.0, 0.0]];
    let mut vm = [[0.0; 4]; 4];
    for r in 0..3 { for c in 0..3 { vm[r][c] = mrot[r][c]; } }
    vm[2][3] = -2.5; vm[3][3] = 1.0;
    for r in 0..4 { for c in 0..4 {
        let mut e = 0.0; for k in 0..4 { e += p[r][k] * vm[k][c]; }
        let got = m.get(r, c).to_num::<f64>();
        if (got - e).abs() > 1e-9 { eprintln!("({r},{c}) got {got} want {e} diff {:e}", got - e); }
    }}
}

fn ref_count(w: u32, h: u32, snap: bool, f32mode: bool) -> u64 {
    let (rx, ry) = (0.4f64, 0.7f64);
    let f = 1.0 / (30f64.to_radians()).tan();
    let aspect = w as f64 / h as f64;
    let mut win = vec![[0f64; 2]; 1089];
    for i in 0..=32 {
        for j in 0..=32 {
            let th = std::f64::consts::PI * i as f64 / 32.0;
            let ph = 2.0 * std::f64::consts::PI * j as f64 / 32.0;
            let p = [th.sin() * ph.cos(), th.cos(), th.sin() * ph.sin()];
            let (c, s) = (ry.cos(), ry.sin());
            let q = [c * p[0] + s * p[2], p[1], -s * p[0] + c * p[2]];
            let (c, s) = (rx.cos(), rx.sin());
            let r = [q[0], c * q[1] - s * q[2], s * q[1] + c * q[2]];
            let e = [r[0], r[1], r[2] - 2.5];
            let clip = [f / aspect * e[0], f * e[1], -e[2]];
            let mut xw = (clip[0] / clip[2] + 1.0) * w as f64 / 2.0;
            let mut yw = (1.0 - clip[1] / clip[2]) * h as f64 / 2.0;
            if f32mode { xw = xw as f32 as f64; yw = yw as f32 as f64; }
            if snap { xw = (xw * 256.0).round_ties_even() / 256.0; yw = (yw * 256.0).round_ties_even() / 256.0; }
            win[i * 33 + j] = [xw, yw];
        }
    }
    let mut count = 0u64;
    for t in sphere::INDICES.iter() {
        let [a, b, c] = t.map(|k| win[k as usize]);
        let area = (b[0] - a[0]) * (c[1] - a[1]) - (c[0] - a[0]) * (b[1] - a[1]);
        if area >= 0.0 { continue; } // window y down: CCW in NDC has negative area: front iff area < 0
        let (a, b, c) = (a, c, b); // orient positive
        let edges = [(b, c), (c, a), (a, b)];
        let minx = a[0].min(b[0]).min(c[0]).floor().max(0.0) as i32;
        let maxx = a[0].max(b[0]).max(c[0]).ceil().min(w as f64) as i32;
        let miny = a[1].min(b[1]).min(c[1]).floor().max(0.0) as i32;
        let maxy = a[1].max(b[1]).max(c[1]).ceil().min(h as f64) as i32;
        for y in miny..maxy {
            for x in minx..maxx {
                let p = [x as f64 + 0.5, y as f64 + 0.5];
                let inside = edges.iter().all(|(u, v)| {
                    let e = (v[0] - u[0]) * (p[1] - u[1]) - (v[1] - u[1]) * (p[0] - u[0]);
                    let ea = u[1] - v[1];
                    let eb = v[0] - u[0];
                    let tl = ea > 0.0 || (ea == 0.0 && eb > 0.0);
                    e > 0.0 || (e == 0.0 && tl)
                });
                if inside { count += 1; }
            }
        }
    }
    count
}

#[test]
fn reference_counts() {
    for (w, h) in [(320, 240), (640, 480)] {
        eprintln!("{w}x{h}: f64 snapped {} / f64 unsnapped {} / f32-rounded unsnapped {}", ref_count(w, h, true, false), ref_count(w, h, false, false), ref_count(w, h, false, true));
    }
}
