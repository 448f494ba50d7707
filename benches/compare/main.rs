//! Side-by-side benchmark of fixel against two crates.io peers (issue 8):
//! every standard scene of the bench notes at 320x240 and 640x480, drawn by
//! fixel (Rgba8888 + u32 depth and Rgb565 + u16 depth), euc 0.5.3 and
//! embedded-3dgfx 0.7, single thread, interleaved, medians; plus an ideal
//! span loop over the same pixels ("limit"), tgx's quoted figures, and how
//! fixel's cost grows with resolution and tessellation.
//!
//! ```text
//! cargo bench --bench compare               # full run, under a minute here
//! cargo bench --bench compare -- --quick    # 5 rounds per cell, no growth tables
//! cargo bench --bench compare -- --scene fill --res 320x240 --no-growth
//! cargo bench --bench compare -- --dump target/compare   # also write every frame as PNG
//! cargo bench --bench compare -- --wall     # wall-clock instead of thread CPU time
//! perf record target/release/deps/compare-<hash> --profile rgb565 --scene fill --seconds 5
//! ```

mod e3d_side;
mod euc_side;
mod fixel_side;
mod harness;
mod limit;
mod reference;
mod scenes;

use fixel::prelude::{DrawStats, Rgb565, Rgba8888};

use fixel_side::Fixel;
use harness::{measure, Clock, Counts, Plan, Renderer, Timing};
use limit::Limit;
use reference::DepthModel;
use scenes::Scene;

/// The command line.
struct Opts {
    quick: bool,
    growth: bool,
    res: Vec<(u32, u32)>,
    scenes: Vec<Scene>,
    /// `--profile FORMAT`: draw only fixel in that format (`rgba8888` or
    /// `rgb565`), first scene and resolution, for `seconds`, for a profiler.
    profile: Option<String>,
    seconds: f64,
    /// `--wall`: time with the wall clock instead of thread CPU time.
    wall: bool,
    /// `--dump DIR`: write every renderer's counting frame as a PNG.
    dump: Option<std::path::PathBuf>,
}

const USAGE: &str =
    "cargo bench --bench compare -- [--quick] [--no-growth] [--wall] [--dump DIR] [--res WxH]... [--scene NAME]...
    [--profile rgba8888|rgb565 [--seconds S]]   (loop fixel alone on the first scene and resolution, for perf)";

fn parse_args() -> Result<Opts, String> {
    let mut o = Opts {
        quick: false,
        growth: true,
        res: Vec::new(),
        scenes: Vec::new(),
        profile: None,
        seconds: 3.0,
        wall: false,
        dump: None,
    };
    let mut it = std::env::args().skip(1);
    while let Some(a) = it.next() {
        match a.as_str() {
            "--quick" => o.quick = true,
            "--no-growth" => o.growth = false,
            "--wall" => o.wall = true,
            "--dump" => o.dump = Some(it.next().ok_or("--dump needs a directory")?.into()),
            "--profile" => {
                let f = it.next().ok_or("--profile needs rgba8888 or rgb565")?;
                if f != "rgba8888" && f != "rgb565" {
                    return Err(format!("--profile {f}: use rgba8888 or rgb565"));
                }
                o.profile = Some(f);
            }
            "--seconds" => {
                o.seconds = it.next().and_then(|v| v.parse().ok()).ok_or("--seconds needs a number")?;
            }
            "--bench" => {} // cargo bench passes this to harness = false targets
            "--res" => {
                let v = it.next().ok_or("--res needs WxH")?;
                let (w, h) = v.split_once('x').ok_or("--res needs WxH")?;
                let (w, h) = (w.parse().map_err(|_| "bad width")?, h.parse().map_err(|_| "bad height")?);
                if !(1..=4096).contains(&w) || !(1..=4096).contains(&h) {
                    return Err("resolution out of range".into());
                }
                o.res.push((w, h));
            }
            "--scene" => {
                let v = it.next().ok_or("--scene needs a name")?;
                o.scenes.push(*Scene::ALL.iter().find(|s| s.name() == v).ok_or(format!("unknown scene {v}"))?);
            }
            "-h" | "--help" => {
                println!("{USAGE}\nscenes: fill gouraud-mesh textured-nearest textured-bilinear many-small");
                std::process::exit(0);
            }
            _ => return Err(format!("unknown argument {a}\n{USAGE}")),
        }
    }
    if o.res.is_empty() {
        o.res = scenes::RESOLUTIONS.to_vec();
    }
    if o.scenes.is_empty() {
        o.scenes = Scene::ALL.to_vec();
    }
    Ok(o)
}

// ---------------------------------------------------------------------------
// Header: machine, date, compiler
// ---------------------------------------------------------------------------

fn cpu_model() -> String {
    let info = std::fs::read_to_string("/proc/cpuinfo").unwrap_or_default();
    let field = |name: &str| {
        info.lines()
            .find(|l| l.split(':').next().is_some_and(|k| k.trim() == name))
            .and_then(|l| l.split_once(':'))
            .map(|(_, v)| v.trim().to_string())
    };
    let logical = info.lines().filter(|l| l.starts_with("processor")).count();
    let mut s = field("model name").unwrap_or_else(|| "unknown CPU".into());
    if let (Some(f), Some(m)) = (field("cpu family"), field("model")) {
        s += &format!(" (family {f}, model {m})");
    }
    if let Some(mhz) = field("cpu MHz") {
        s += &format!(", {mhz} MHz");
    }
    if let Some(c) = field("cache size") {
        s += &format!(", {c} cache");
    }
    format!("{s}, {logical} logical CPUs")
}

fn load_average() -> String {
    std::fs::read_to_string("/proc/loadavg")
        .map(|l| l.split_whitespace().take(3).collect::<Vec<_>>().join(" "))
        .unwrap_or_else(|_| "unknown".into())
}

/// Today's date (UTC) from the system clock, as YYYY-MM-DD.
fn today() -> String {
    let secs = std::time::SystemTime::now().duration_since(std::time::UNIX_EPOCH).map_or(0, |d| d.as_secs());
    // Days since 1970-01-01 to a civil date (Howard Hinnant's algorithm).
    let z = (secs / 86_400) as i64 + 719_468;
    let era = z.div_euclid(146_097);
    let doe = z - era * 146_097;
    let yoe = (doe - doe / 1460 + doe / 36_524 - doe / 146_096) / 365;
    let doy = doe - (365 * yoe + yoe / 4 - yoe / 100);
    let mp = (5 * doy + 2) / 153;
    let d = doy - (153 * mp + 2) / 5 + 1;
    let m = if mp < 10 { mp + 3 } else { mp - 9 };
    let y = yoe + era * 400 + (m <= 2) as i64;
    format!("{y:04}-{m:02}-{d:02}")
}

fn rustc_version() -> String {
    std::process::Command::new(std::env::var("RUSTC").unwrap_or_else(|_| "rustc".into()))
        .arg("-V")
        .output()
        .ok()
        .and_then(|o| String::from_utf8(o.stdout).ok())
        .map_or_else(|| "rustc (version unknown)".into(), |s| s.trim().to_string())
}

// ---------------------------------------------------------------------------
// Formatting
// ---------------------------------------------------------------------------

/// 1234567 -> "1,234,567".
fn thousands(n: u64) -> String {
    let s = n.to_string();
    let mut out = String::new();
    for (k, c) in s.chars().enumerate() {
        if k > 0 && (s.len() - k).is_multiple_of(3) {
            out.push(',');
        }
        out.push(c);
    }
    out
}

fn ms(v: f64) -> String {
    if v < 1.0 {
        format!("{v:.3}")
    } else {
        format!("{v:.2}")
    }
}

/// Mtri/s with three significant digits (the fill scene has only 2 triangles).
fn mtri(v: f64) -> String {
    if v < 1.0 {
        format!("{v:.3}")
    } else {
        format!("{v:.2}")
    }
}

fn mark(ok: bool) -> &'static str {
    if ok {
        "pass"
    } else {
        "**miss**"
    }
}

/// A difference from a reference count: "exact", "+2" or "+239 (+0.31%)".
fn versus(n: u64, reference: u64) -> String {
    let d = n as i64 - reference as i64;
    let pct = 100.0 * d as f64 / reference as f64;
    match d {
        0 => "exact".into(),
        _ if pct.abs() < 0.01 => format!("{d:+}"),
        _ => format!("{d:+} ({pct:+.2}%)"),
    }
}

// ---------------------------------------------------------------------------
// Targets of issue 8
// ---------------------------------------------------------------------------

/// At least this many times faster than euc (draw times, same run).
fn euc_target(s: Scene) -> f64 {
    match s {
        Scene::Fill => 8.0,
        Scene::GouraudMesh => 6.0,
        Scene::TexturedNearest => 5.0,
        Scene::TexturedBilinear | Scene::ManySmall => 4.0,
    }
}

/// At least this many times faster than embedded-3dgfx ("faster on every
/// scene it can draw").
fn e3d_target(s: Scene) -> f64 {
    match s {
        Scene::Fill | Scene::GouraudMesh => 1.5,
        Scene::ManySmall => 2.0,
        _ => 1.0,
    }
}

/// tgx's figures from the issue (C++, 320x240, Rgb565 + u16 depth, clears
/// excluded, measured on this kind of machine once): quoted, not measured.
fn tgx_quoted_ms(s: Scene, w: u32, h: u32) -> Option<f64> {
    if (w, h) != (320, 240) {
        return None;
    }
    match s {
        Scene::Fill => Some(0.108),
        Scene::GouraudMesh => Some(0.118),
        Scene::TexturedNearest => Some(0.206),
        Scene::TexturedBilinear => Some(0.562),
        Scene::ManySmall => None,
    }
}

// ---------------------------------------------------------------------------
// The main table
// ---------------------------------------------------------------------------

/// One measured or quoted line of the table.
struct Row {
    renderer: String,
    format: &'static str,
    timing: Option<Timing>,
    counts: Option<Counts>,
    triangles: u64,
    check: String,
    ratio: String,
}

/// The ratio cell and whether it met its target.
struct Ratio {
    text: String,
    ok: Option<bool>,
}

impl Ratio {
    /// fixel's share of the limit loop's speed (limit time / fixel time).
    fn share(value: f64, target: Option<f64>) -> Self {
        let pct = |v: f64| format!("{:.0}%", v * 100.0);
        match target {
            Some(t) => {
                let ok = value >= t;
                Ratio { text: format!("{} of limit (target >= {}) {}", pct(value), pct(t), mark(ok)), ok: Some(ok) }
            }
            None => Ratio { text: format!("{} of limit", pct(value)), ok: None },
        }
    }

    fn against(what: &str, value: f64, target: Option<f64>) -> Self {
        match target {
            Some(t) => {
                let ok = value >= t;
                Ratio { text: format!("{what} {value:.2}x (target >= {t}x) {}", mark(ok)), ok: Some(ok) }
            }
            None => Ratio { text: format!("{what} {value:.2}x"), ok: None },
        }
    }
}

/// Everything one scene at one resolution produced, for the summary.
struct CellResult {
    scene: Scene,
    res: (u32, u32),
    euc: Option<Ratio>,
    e3d: Option<Ratio>,
    tgx: Option<Ratio>,
    limit: [Option<Ratio>; 2],
    fixel_ms: [f64; 2],
}

const RGBA: &str = "Rgba8888 + u32";
const R565: &str = "Rgb565 + u16";

fn print_row(scene: Scene, (w, h): (u32, u32), r: &Row) {
    let cells = match (&r.timing, &r.counts) {
        (Some(t), Some(c)) => format!(
            "{} | {} | {} | {}–{} | {:.0} | {} | {} | {} | {}",
            ms(t.clear),
            ms(t.draw),
            ms(t.total),
            ms(t.draw_q1),
            ms(t.draw_q3),
            c.fragments as f64 / (t.draw * 1e3),
            mtri(r.triangles as f64 / (t.draw * 1e3)),
            thousands(c.fragments),
            r.check,
            thousands(c.covered),
        ),
        (Some(t), None) => format!("– | {} | – | – | – | – | – | {} | – ", ms(t.draw), r.check),
        _ => format!("– | – | – | – | – | – | – | {} | –", r.check),
    };
    println!("| {} | {w}x{h} | {} | {} | {cells} | {} |", scene.name(), r.renderer, r.format, r.ratio);
}

/// Writes a renderer's frame to `dir/NAME-SCENE-WxH.png`.
fn dump(dir: &std::path::Path, name: &str, scene: Scene, (w, h): (u32, u32), r: &dyn Renderer) {
    let bytes: Vec<u8> = r.rgb().into_iter().flatten().collect();
    let path = dir.join(format!("{name}-{}-{w}x{h}.png", scene.name()));
    if let Err(e) = std::fs::create_dir_all(dir).map_err(|e| e.to_string()).and_then(|_| {
        image::save_buffer(&path, &bytes, w, h, image::ExtendedColorType::Rgb8).map_err(|e| e.to_string())
    }) {
        eprintln!("--dump {}: {e}", path.display());
    }
}

fn run_cell(
    scene: Scene,
    (w, h): (u32, u32),
    plan: Plan,
    dump_dir: Option<&std::path::Path>,
    notes: &mut Vec<String>,
) -> CellResult {
    let mut f8 = Fixel::<Rgba8888, u32>::new(scene, w, h);
    let mut f5 = Fixel::<Rgb565, u16>::new(scene, w, h);
    let runs = f8.runs();
    let mut l8 = Limit::<Rgba8888, u32>::new(&runs, w, h);
    let mut l5 = Limit::<Rgb565, u16>::new(&runs, w, h);
    let mut euc = euc_side::Euc::new(scene, w, h);
    let mut e3d = e3d_side::E3d::new(scene, w, h);

    let c_f8 = f8.count();
    let c_f5 = f5.count();
    let c_l8 = l8.count();
    let c_l5 = l5.count();
    let c_euc = euc.count();
    let c_e3d = e3d.as_mut().map(|r| r.count());
    if let Some(dir) = dump_dir {
        dump(dir, "fixel-rgba8888", scene, (w, h), &f8);
        dump(dir, "fixel-rgb565", scene, (w, h), &f5);
        dump(dir, "limit-rgb565", scene, (w, h), &l5);
        dump(dir, "euc", scene, (w, h), &euc);
        if let Some(r) = &e3d {
            dump(dir, "embedded-3dgfx", scene, (w, h), r);
        }
    }

    let timings = {
        let mut list: Vec<&mut dyn Renderer> = vec![&mut f8, &mut f5, &mut l8, &mut l5, &mut euc];
        if let Some(r) = e3d.as_mut() {
            list.push(r);
        }
        measure(&mut list, plan)
    };
    let (t_f8, t_f5, t_l8, t_l5, t_euc) = (timings[0], timings[1], timings[2], timings[3], timings[4]);
    let t_e3d = timings.get(5).copied();
    for (f, c, name) in [(f8.stats.fragments, c_f8, RGBA), (f5.stats.fragments, c_f5, R565)] {
        if f as u64 != c.fragments {
            notes.push(format!(
                "WARNING: fixel {name} timed frames wrote {f} fragments, the counting frame {}",
                c.fragments
            ));
        }
    }

    // What fixel's counts must be.
    let notes_count = scene.notes_fragments(w, h);
    let fixel_expect = |model: DepthModel| -> Option<(u64, &'static str)> {
        match scene {
            Scene::Fill => notes_count.map(|n| (n, "notes")),
            Scene::ManySmall => Some((reference::many_small_fragments(w, h, true, model), "f64 ref")),
            _ => reference::sphere_fragments_snapped(w, h).map(|n| (n, "snapped ref")),
        }
    };
    let mut fixel_check = |c: &Counts, model: DepthModel| -> String {
        let mut s = match notes_count {
            Some(n) => format!("notes {}", versus(c.fragments, n)),
            None => "–".into(),
        };
        if let Some((e, what)) = fixel_expect(model) {
            if Some(e) != notes_count || e != c.fragments {
                s += &format!("; {what} {}", versus(c.fragments, e));
            }
            if e != c.fragments {
                s += " MISMATCH";
                notes.push(format!(
                    "MISMATCH: fixel {} {w}x{h}: {} fragments, expected {e}",
                    scene.name(),
                    c.fragments
                ));
            }
        }
        s
    };
    let peer_check = |c: &Counts| notes_count.map_or("–".into(), |n| format!("notes {}", versus(c.fragments, n)));

    let limit8 = Ratio::share(t_l8.draw / t_f8.draw, (scene == Scene::Fill).then_some(0.5));
    let limit5 = Ratio::share(t_l5.draw / t_f5.draw, (scene == Scene::Fill).then_some(0.5));
    let euc_ratio = Ratio::against("euc/fixel", t_euc.draw / t_f8.draw, Some(euc_target(scene)));
    let e3d_ratio = t_e3d.map(|t| Ratio::against("e3d/fixel", t.draw / t_f5.draw, Some(e3d_target(scene))));
    let tgx = tgx_quoted_ms(scene, w, h).map(|q| (q, Ratio::against("tgx/fixel", q / t_f5.draw, Some(1.0))));

    let tris = scene.triangles();
    let mut rows = vec![
        Row {
            renderer: "fixel".into(),
            format: RGBA,
            timing: Some(t_f8),
            counts: Some(c_f8),
            triangles: tris,
            check: fixel_check(&c_f8, DepthModel::U32),
            ratio: limit8.text.clone(),
        },
        Row {
            renderer: "fixel".into(),
            format: R565,
            timing: Some(t_f5),
            counts: Some(c_f5),
            triangles: tris,
            check: fixel_check(&c_f5, DepthModel::U16),
            ratio: limit5.text.clone(),
        },
        Row {
            renderer: "limit (ideal span loop)".into(),
            format: RGBA,
            timing: Some(t_l8),
            counts: Some(c_l8),
            triangles: tris,
            check: "fixel's spans".into(),
            ratio: "–".into(),
        },
        Row {
            renderer: "limit (ideal span loop)".into(),
            format: R565,
            timing: Some(t_l5),
            counts: Some(c_l5),
            triangles: tris,
            check: "fixel's spans".into(),
            ratio: "–".into(),
        },
        Row {
            renderer: "euc 0.5.3".into(),
            format: "RGBA u32 + f32",
            timing: Some(t_euc),
            counts: Some(c_euc),
            triangles: tris,
            check: peer_check(&c_euc),
            ratio: euc_ratio.text.clone(),
        },
    ];
    rows.push(match (t_e3d, c_e3d, &e3d_ratio) {
        (Some(t), Some(c), Some(r)) => Row {
            renderer: "embedded-3dgfx 0.7.2".into(),
            format: R565,
            timing: Some(t),
            counts: Some(c),
            triangles: tris,
            check: peer_check(&c),
            ratio: r.text.clone(),
        },
        _ => Row {
            renderer: "embedded-3dgfx 0.7.2".into(),
            format: R565,
            timing: None,
            counts: None,
            triangles: tris,
            check: "cannot draw: no bilinear sampling".into(),
            ratio: "–".into(),
        },
    });
    if let Some((q, r)) = &tgx {
        rows.push(Row {
            renderer: "tgx (C++) QUOTED, not measured".into(),
            format: R565,
            timing: Some(Timing { total: f64::NAN, draw: *q, clear: f64::NAN, draw_q1: *q, draw_q3: *q }),
            counts: None,
            triangles: tris,
            check: "–".into(),
            ratio: r.text.clone(),
        });
    }
    for r in &rows {
        print_row(scene, (w, h), r);
    }
    CellResult {
        scene,
        res: (w, h),
        euc: Some(euc_ratio),
        e3d: e3d_ratio,
        tgx: tgx.map(|(_, r)| r),
        limit: [Some(limit8), Some(limit5)],
        fixel_ms: [t_f8.draw, t_f5.draw],
    }
}

fn print_summary(results: &[CellResult]) {
    println!();
    println!("### Targets (ratios of draw times, clears excluded, same run)");
    println!();
    println!("| scene | res | fixel ms (8888/u32, 565/u16) | euc / fixel 8888 | e3d / fixel 565 | tgx (quoted) / fixel 565 | fixel's share of the limit's speed (8888 ; 565) |");
    println!("|---|---|---|---|---|---|---|");
    let cell = |r: &Option<Ratio>| r.as_ref().map_or("–".to_string(), |r| r.text.clone());
    for c in results {
        println!(
            "| {} | {}x{} | {}, {} | {} | {} | {} | {} ; {} |",
            c.scene.name(),
            c.res.0,
            c.res.1,
            ms(c.fixel_ms[0]),
            ms(c.fixel_ms[1]),
            cell(&c.euc).replace("euc/fixel ", ""),
            cell(&c.e3d).replace("e3d/fixel ", ""),
            cell(&c.tgx).replace("tgx/fixel ", ""),
            cell(&c.limit[0]).replace(" of limit", ""),
            cell(&c.limit[1]).replace(" of limit", ""),
        );
    }
    let all: Vec<bool> = results
        .iter()
        .flat_map(|c| [&c.euc, &c.e3d, &c.tgx, &c.limit[0], &c.limit[1]])
        .filter_map(|r| r.as_ref().and_then(|r| r.ok))
        .collect();
    println!();
    println!("{} of {} targets met.", all.iter().filter(|&&b| b).count(), all.len());
}

// ---------------------------------------------------------------------------
// Growth: resolution and tessellation
// ---------------------------------------------------------------------------

/// Least-squares line `y = a + b x`.
fn fit(points: &[(f64, f64)]) -> (f64, f64) {
    let n = points.len() as f64;
    let (sx, sy) = points.iter().fold((0.0, 0.0), |(a, b), (x, y)| (a + x, b + y));
    let (mx, my) = (sx / n, sy / n);
    let sxx: f64 = points.iter().map(|(x, _)| (x - mx) * (x - mx)).sum();
    let sxy: f64 = points.iter().map(|(x, y)| (x - mx) * (y - my)).sum();
    let b = if sxx > 0.0 { sxy / sxx } else { 0.0 };
    (my - b * mx, b)
}

/// One point of a sweep: counts, fixel's counters and timing.
type Point = (Counts, DrawStats, Timing);

/// Builds a fixel renderer in both formats for every point of a sweep,
/// counts each, and times all of them interleaved in one measurement.
fn sweep<P>(
    points: &[P],
    rgba: impl Fn(&P) -> Fixel<Rgba8888, u32>,
    r565: impl Fn(&P) -> Fixel<Rgb565, u16>,
    plan: Plan,
) -> [Vec<Point>; 2] {
    let mut f8: Vec<_> = points.iter().map(rgba).collect();
    let mut f5: Vec<_> = points.iter().map(r565).collect();
    let c8: Vec<_> = f8.iter_mut().map(|r| (r.count(), r.stats)).collect();
    let c5: Vec<_> = f5.iter_mut().map(|r| (r.count(), r.stats)).collect();
    let mut list: Vec<&mut dyn Renderer> = Vec::new();
    list.extend(f8.iter_mut().map(|r| r as &mut dyn Renderer));
    list.extend(f5.iter_mut().map(|r| r as &mut dyn Renderer));
    let t = measure(&mut list, plan);
    let (t8, t5) = t.split_at(points.len());
    let join = |c: Vec<(Counts, DrawStats)>, t: &[Timing]| c.into_iter().zip(t).map(|((c, s), t)| (c, s, *t)).collect();
    [join(c8, t8), join(c5, t5)]
}

fn growth_resolution(plan: Plan) {
    const RES: [(u32, u32); 4] = [(160, 120), (320, 240), (640, 480), (1280, 960)];
    let [r8, r5] = sweep(
        &RES,
        |&(w, h)| Fixel::new(Scene::GouraudMesh, w, h),
        |&(w, h)| Fixel::new(Scene::GouraudMesh, w, h),
        plan,
    );
    println!();
    println!("### Growth with resolution: gouraud-mesh (1984 triangles, 557 front-facing), fixel");
    println!();
    println!("| res | format | fragments | draw ms | ns / fragment | Mpix/s |");
    println!("|---|---|---|---|---|---|");
    for (format, results) in [(RGBA, &r8), (R565, &r5)] {
        let mut pts = Vec::new();
        for (&(w, h), (c, _, t)) in RES.iter().zip(results) {
            let f = c.fragments as f64;
            println!(
                "| {w}x{h} | {format} | {} | {} | {:.2} | {:.0} |",
                thousands(c.fragments),
                ms(t.draw),
                t.draw * 1e6 / f,
                f / (t.draw * 1e3)
            );
            pts.push((f, t.draw));
        }
        let (a, b) = fit(&pts);
        println!("| fit | {format} | draw = {a:.3} ms + {:.2} ns x fragments | | | |", b * 1e6);
    }
}

fn growth_tessellation(plan: Plan) {
    const N: [usize; 4] = [8, 16, 32, 64];
    let (w, h) = (320, 240);
    let [r8, r5] = sweep(&N, |&n| Fixel::tessellated(n, w, h), |&n| Fixel::tessellated(n, w, h), plan);
    println!();
    println!("### Growth with tessellation: gouraud-mesh at {w}x{h}, n x n quads (sphere rebuilt from f32), fixel");
    println!();
    println!(
        "| n | format | triangles | rasterized (after culling) | vertices shaded | fragments | draw ms | ns / triangle | Mtri/s |"
    );
    println!("|---|---|---|---|---|---|---|---|---|");
    for (format, results) in [(RGBA, &r8), (R565, &r5)] {
        let mut pts = Vec::new();
        for (&n, (c, s, t)) in N.iter().zip(results) {
            let tris = s.primitives as f64;
            println!(
                "| {n} | {format} | {} | {} | {} | {} | {} | {:.0} | {:.2} |",
                thousands(s.primitives as u64),
                thousands(s.triangles_rasterized as u64),
                thousands(s.vertices_shaded as u64),
                thousands(c.fragments),
                ms(t.draw),
                t.draw * 1e6 / tris,
                tris / (t.draw * 1e3)
            );
            pts.push((tris, t.draw));
        }
        let (a, b) = fit(&pts);
        println!("| fit | {format} | draw = {a:.3} ms + {:.0} ns x triangles | | | | | | |", b * 1e6);
    }
}

fn main() {
    let opts = match parse_args() {
        Ok(o) => o,
        Err(e) => {
            eprintln!("{e}");
            std::process::exit(2);
        }
    };
    if let Some(format) = &opts.profile {
        let (scene, (w, h)) = (opts.scenes[0], opts.res[0]);
        let frames = if format == "rgb565" {
            profile_loop(&mut Fixel::<Rgb565, u16>::new(scene, w, h), opts.seconds)
        } else {
            profile_loop(&mut Fixel::<Rgba8888, u32>::new(scene, w, h), opts.seconds)
        };
        let per = opts.seconds * 1e3 / frames as f64;
        println!(
            "fixel {format} {} {w}x{h}: {frames} frames in {} s, {per:.3} ms per frame",
            scene.name(),
            opts.seconds
        );
        return;
    }
    let clock = if opts.wall { Clock::Wall } else { Clock::ThreadCpu };
    let plan = if opts.quick {
        Plan { rounds: 5, round_ms: 3.0, warmup: 2, clock }
    } else {
        Plan { rounds: 31, round_ms: 12.0, warmup: 5, clock }
    };
    let started = std::time::Instant::now();
    println!(
        "## fixel side-by-side benchmark (`cargo bench --bench compare{}`)",
        std::env::args().skip(1).filter(|a| a != "--bench").fold(String::new(), |acc, a| if acc.is_empty() {
            format!(" -- {a}")
        } else {
            acc + " " + &a
        })
    );
    println!();
    println!("- machine: {}", cpu_model());
    println!("- date: {} (UTC); load average at start: {}", today(), load_average());
    println!(
        "- compiler: {}; cargo `bench` profile as shipped (opt-level 3, no LTO, no target-cpu){}",
        rustc_version(),
        if cfg!(debug_assertions) { " WARNING: debug assertions are on" } else { "" }
    );
    println!(
        "- single thread; per cell {} interleaved rounds of ~{} ms per renderer after {} warm-up frames; median of per-frame times, timed with {}",
        plan.rounds,
        plan.round_ms,
        plan.warmup,
        match plan.clock {
            Clock::ThreadCpu => "the thread's CPU time (time descheduled for other processes not counted; --wall for wall-clock)",
            Clock::Wall => "the wall clock",
        }
    );
    println!("- clear ms = colour + depth clear; draw ms = draw only (vertex work included, clears excluded); total = clear + draw");
    println!("- Mpix/s = fragments written (passed depth) / draw time; Mtri/s = triangles submitted / draw time");
    println!("- ratios compare draw times (clears excluded): euc against fixel Rgba8888 + u32, embedded-3dgfx and tgx against fixel Rgb565 + u16");
    println!();
    println!("| scene | res | renderer | colour + depth | clear ms | draw ms | total ms | draw p25–p75 | Mpix/s | Mtri/s | fragments | vs notes / reference | covered px | ratio |");
    println!("|---|---|---|---|---|---|---|---|---|---|---|---|---|---|");
    let mut notes = Vec::new();
    let mut results = Vec::new();
    for &res in &opts.res {
        for &scene in &opts.scenes {
            results.push(run_cell(scene, res, plan, opts.dump.as_deref(), &mut notes));
        }
    }
    print_summary(&results);
    if opts.growth && !opts.quick {
        growth_resolution(plan);
        growth_tessellation(plan);
    }

    println!();
    println!("### Notes");
    println!();
    for &(w, h) in &opts.res {
        if opts.scenes.contains(&Scene::ManySmall) {
            let unsnapped = reference::many_small_fragments(w, h, false, DepthModel::Exact);
            let snapped = reference::many_small_fragments(w, h, true, DepthModel::U32);
            let snapped16 = reference::many_small_fragments(w, h, true, DepthModel::U16);
            println!(
                "- many-small {w}x{h}, f64 reference (top-left rule, LEQUAL): unsnapped {} (notes, from euc: {}); snapped to 1/256 px as fixel does: {} with u32 depth, {} with u16 depth{}.",
                thousands(unsnapped),
                scene_notes(Scene::ManySmall, w, h),
                thousands(snapped),
                thousands(snapped16),
                if snapped == snapped16 { " (no depth tie decides a pixel)" } else { " (ties of the coarser depth pass LEQUAL)" }
            );
        }
    }
    if opts.scenes.contains(&Scene::ManySmall) {
        println!("- many-small, unsnapped f64 vs euc: euc tests coverage in f32; compared triangle by triangle, its coverage differs from exact f64 coverage on 2 of the 20,000 triangles at 320x240 and on 10 at 640x480, each by one pixel whose centre lies within 2e-5 px of an edge; after the depth test that nets 0 and +1 fragments.");
    }
    println!("- sphere: fixel snaps vertices to 1/256 px; the notes' 102,913 at 640x480 is the unsnapped count, 102,915 the snapped one (tests/bench_scenes.rs).");
    println!("- embedded-3dgfx: whole-pixel vertices, inclusive spans (shared edges drawn twice), so its fragments exceed the covered pixels; it has no bilinear sampling.");
    println!("- tgx rows are the issue's quoted figures (C++, 320x240, Rgb565 + u16, clears excluded), not measured in this run.");
    println!("- the limit loop visits fixel's own spans (recorded once with the depth test off) and does depth compare + write, Gouraud stepping and packing only.");
    for n in &notes {
        println!("- {n}");
    }
    println!();
    let wall = started.elapsed().as_secs_f64();
    let share = cpu_seconds().map_or("unknown".into(), |c| format!("{:.0}%", 100.0 * c / wall));
    println!(
        "(load average at end: {}; run took {wall:.0} s, of which this process was on a CPU {share}; {})",
        load_average(),
        match plan.clock {
            Clock::ThreadCpu =>
                "descheduled time is not in the frame times, but other load still shares caches and memory bandwidth",
            Clock::Wall =>
                "well under 100% means other load took the core and wall-clock cells may be slow: rerun then",
        }
    );
}

/// Clears and draws `r` for `seconds`; returns the number of frames.
fn profile_loop(r: &mut dyn Renderer, seconds: f64) -> u64 {
    let t0 = std::time::Instant::now();
    let mut frames = 0;
    while t0.elapsed().as_secs_f64() < seconds {
        r.clear();
        r.draw();
        frames += 1;
    }
    frames
}

/// CPU time (user + system) this process has used, from /proc/self/stat.
fn cpu_seconds() -> Option<f64> {
    let stat = std::fs::read_to_string("/proc/self/stat").ok()?;
    // Fields after the parenthesised command name; utime and stime are the
    // 14th and 15th fields of the line, in clock ticks (USER_HZ = 100 on Linux).
    let rest = stat.rsplit_once(')')?.1;
    let f: Vec<&str> = rest.split_whitespace().collect();
    let ticks: u64 = f.get(11)?.parse::<u64>().ok()? + f.get(12)?.parse::<u64>().ok()?;
    Some(ticks as f64 / 100.0)
}

fn scene_notes(s: Scene, w: u32, h: u32) -> String {
    s.notes_fragments(w, h).map_or("–".into(), thousands)
}
