//! What each anti-aliasing mode costs on two benchmark scenes of the
//! bench-scene notes at 320 x 240, Rgb565 with `u16` depth: gouraud-mesh
//! (the lit UV sphere: 557 small triangles, edges everywhere) and fill (two
//! screen-sized triangles: almost only interior pixels). Time per frame
//! relative to no anti-aliasing, fragment shader calls, sample memory.
//!
//! ```text
//! cargo run --release --example aa_cost [RUNS [FRAMES [MODE]]]
//! ```
//!
//! (`MODE`: only the modes whose name contains it, e.g. `MSAA`, for
//! profiling.)
//! The modes are timed round-robin, `RUNS` times `FRAMES` frames each
//! (default 15 x 20), and the median run is reported, so a busy machine
//! disturbs every mode alike. "render" is clearing the samples and drawing
//! the scene, "resolve" turning the samples into the output image.

use fixel::antialias::{AaFramebuffer, AntiAliasing, ResolveFilter, Supersample, SupersampleGrid};
use fixel::band::DrawSink;
use fixel::prelude::*;
use fixel::scenes::bench::{self, BenchScene};
use std::hint::black_box;
use std::time::Instant;

const W: u32 = 320;
const H: u32 = 240;

/// How a frame is rendered: the plain single-sample framebuffer (the
/// baseline), or an anti-aliasing target in a mode.
#[derive(Clone, Copy)]
enum Setup {
    Plain,
    Target(AntiAliasing),
}

struct Buffers {
    samples: Vec<Rgb565>,
    depth: Vec<u16>,
    out: Vec<Rgb565>,
}

/// A benchmark scene drawn into any sink.
fn draw<S>(scene: BenchScene, sink: &mut S) -> DrawStats
where
    S: DrawSink<VertexColor<Rgb565>, 3>,
{
    match scene {
        BenchScene::Fill => bench::draw_fill::<Rgb565, _>(sink),
        _ => bench::draw_gouraud_mesh::<Rgb565, _, 40>(sink, W, H, &mut VertexCache::new()),
    }
    .expect("draw")
}

/// Renders one frame; returns (render seconds, resolve seconds, fragments).
fn frame(scene: BenchScene, setup: Setup, b: &mut Buffers) -> (f64, f64, u32) {
    let clear = Rgb565::from_color(bench::CLEAR);
    let rect = PixelRect::new(0, 0, W as i32, H as i32).expect("rect");
    match setup {
        Setup::Plain => {
            let t0 = Instant::now();
            let mut fb = Framebuffer::new(
                ColorBuffer::new(&mut b.out, W, H).expect("colour"),
                DepthBuffer::new(&mut b.depth[..(W * H) as usize], W, H).expect("depth"),
            )
            .expect("framebuffer");
            fb.clear(clear);
            let stats = draw(scene, &mut fb);
            (t0.elapsed().as_secs_f64(), 0.0, stats.fragments)
        }
        Setup::Target(mode) => {
            let t0 = Instant::now();
            let mut target = AaFramebuffer::new(&mut b.samples, &mut b.depth, rect, mode).expect("target");
            target.clear(clear);
            let stats = draw(scene, &mut target);
            let t1 = Instant::now();
            target.resolve(&mut ColorBuffer::new(&mut b.out, W, H).expect("out")).expect("resolve");
            (t1.duration_since(t0).as_secs_f64(), t1.elapsed().as_secs_f64(), stats.fragments)
        }
    }
}

fn median(v: &mut [f64]) -> f64 {
    v.sort_by(|a, b| a.total_cmp(b));
    v[v.len() / 2]
}

fn main() {
    let words: Vec<String> = std::env::args().skip(1).collect();
    let args: Vec<usize> = words.iter().filter_map(|a| a.parse().ok()).collect();
    let only = words.get(2).cloned().unwrap_or_default();
    let runs = args.first().copied().unwrap_or(15).max(1);
    let frames = args.get(1).copied().unwrap_or(20).max(1);
    let ss = |g, f| Setup::Target(AntiAliasing::Supersample(Supersample::new(g, f)));
    let setups: [(&str, Setup); 10] = [
        ("no AA (Framebuffer)", Setup::Plain),
        ("none (AaFramebuffer)", Setup::Target(AntiAliasing::None)),
        ("post-filter 3x3", Setup::Target(AntiAliasing::POST_FILTER)),
        ("SSAA 2x2 box", ss(SupersampleGrid::X2, ResolveFilter::Box)),
        ("SSAA 2x2 weighted", ss(SupersampleGrid::X2, ResolveFilter::Weighted)),
        ("SSAA 2x2 tent", ss(SupersampleGrid::X2, ResolveFilter::Tent)),
        ("SSAA 4x4 box", ss(SupersampleGrid::X4, ResolveFilter::Box)),
        ("SSAA 4x4 tent", ss(SupersampleGrid::X4, ResolveFilter::Tent)),
        ("MSAA 4x", Setup::Target(AntiAliasing::MSAA_4X)),
        ("MSAA 8x", Setup::Target(AntiAliasing::MSAA_8X)),
    ];
    let n = 16 * (W * H) as usize;
    let mut b =
        Buffers { samples: vec![Rgb565::BLACK; n], depth: vec![0; n], out: vec![Rgb565::BLACK; (W * H) as usize] };
    for scene in [BenchScene::GouraudMesh, BenchScene::Fill] {
        let mut times = vec![(Vec::new(), Vec::new()); setups.len()];
        let mut fragments = vec![0; setups.len()];
        for _ in 0..runs {
            for (k, (name, setup)) in setups.iter().enumerate() {
                if k > 0 && !name.contains(only.as_str()) {
                    continue;
                }
                let (mut r, mut s) = (0.0, 0.0);
                for _ in 0..frames {
                    let (a, c, f) = frame(scene, *setup, &mut b);
                    (r, s, fragments[k]) = (r + a, s + c, f);
                    black_box(&b.out);
                }
                times[k].0.push(r / frames as f64);
                times[k].1.push(s / frames as f64);
            }
        }
        let medians: Vec<(f64, f64)> =
            times.iter_mut().map(|(r, s)| if r.is_empty() { (0.0, 0.0) } else { (median(r), median(s)) }).collect();
        let base = medians[0].0;
        println!("\n{}, {W}x{H} Rgb565 + u16 depth, median of {runs} runs x {frames} frames", scene.name());
        println!(
            "{:<22} {:>10} {:>11} {:>10} {:>9} {:>11} {:>12}",
            "mode", "render ms", "resolve ms", "total ms", "vs no AA", "fragments", "samples KiB"
        );
        for (k, (name, setup)) in setups.iter().enumerate() {
            if k > 0 && !name.contains(only.as_str()) {
                continue;
            }
            let (r, s) = medians[k];
            let mem = match setup {
                Setup::Plain => AntiAliasing::None.sample_bytes(W, H, 2, 2),
                Setup::Target(m) => m.samples() * (W * H) as usize * 4,
            };
            println!(
                "{name:<22} {:>10.3} {:>11.3} {:>10.3} {:>8.2}x {:>11} {:>12.0}",
                r * 1e3,
                s * 1e3,
                (r + s) * 1e3,
                (r + s) / base,
                fragments[k],
                mem as f64 / 1024.0
            );
        }
    }
}
