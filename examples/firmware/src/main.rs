//! fixel's standard benchmark scenes (`fixel::scenes::bench`) rendered at
//! 160 x 120 in horizontal bands on an emulated Cortex-M, each band streamed
//! to a host file through semihosting; QEMU then exits with status 0, or 1
//! after printing what failed.
//!
//! | machine | core | band | display list |
//! |---|---|---|---|
//! | micro:bit (`m0`) | Cortex-M0, 16 KiB RAM | 8 rows (5 KiB colour + depth) | none: the geometry is re-run per band (`BandMode::Redraw`) |
//! | mps2-an386 (`m4`) | Cortex-M4F | 16 rows (10 KiB) | 640 triangles (60 KiB at 3 varyings, 37.5 KiB flat); a frame that does not fit is redrawn per band (`ListedOrRedraw`) |
//!
//! The M4 list is sized like a 256 KiB part would allow, not like QEMU's
//! 4 MiB: the sphere fits, many-small (20,000 triangles) falls back.
//! Files: `<scene>-<machine>.bin`, Rgb565 little-endian, row 0 first —
//! byte-identical to what `cargo run --example bench_frames` renders on the
//! host in one full frame. Each scene prints one line with its fragment
//! count, band count, whether it was listed, and the SysTick ticks spent
//! rendering (not writing); `run.sh` turns these into instructions.
#![no_std]
#![no_main]

mod host_file;
mod meter;

use cortex_m_rt::entry;
use cortex_m_semihosting::{debug, hprintln};
use embedded_graphics_core::pixelcolor::IntoStorage;
use fixel::band::{BandRenderer, BandStats, DisplayList, FrameDraws, ListedTriangle};
use fixel::color::{FromColor, Merge, Rgb565};
use fixel::fragment::FragmentShader;
use fixel::pipeline::VertexCache;
use fixel::scenes::bench::{self, BenchScene};
use fixel::Error;
use host_file::HostFile;
use meter::Meter;
use panic_semihosting as _;

#[cfg(not(target_endian = "little"))]
compile_error!("the frame files are little-endian Rgb565");

/// Machine tag from build.rs: `m0` or `m4`.
const MACHINE: &str = env!("FW_MACHINE");
const W: u32 = 160;
const H: u32 = 120;

#[cfg(fw_m0)]
mod config {
    pub const BAND_ROWS: u32 = 8;
    pub const LIST_TRIANGLES: usize = 0;
    pub const MODE: fixel::band::BandMode = fixel::band::BandMode::Redraw;
    /// Vertex cache slots for the sphere (a grid row is 33 vertices).
    pub const CACHE: usize = 12;
}
#[cfg(not(fw_m0))]
mod config {
    pub const BAND_ROWS: u32 = 16;
    pub const LIST_TRIANGLES: usize = 640;
    pub const MODE: fixel::band::BandMode = fixel::band::BandMode::ListedOrRedraw;
    pub const CACHE: usize = 40;
}
use config::{BAND_ROWS, CACHE, LIST_TRIANGLES, MODE};

const BAND_PIXELS: usize = (W * BAND_ROWS) as usize;

/// Why a scene failed.
enum Failure {
    Render(Error),
    HostFile,
}

impl From<Error> for Failure {
    fn from(e: Error) -> Self {
        Self::Render(e)
    }
}

/// One scene into `<scene>-<machine>.bin`, band by band. Not inlined, so
/// each scene's locals (list, vertex cache, batches) share the stack with
/// the next scene's instead of adding up in `main`'s frame.
#[inline(never)]
fn run<FS, const N: usize>(
    name: &str,
    color: &mut [Rgb565],
    depth: &mut [u16],
    meter: &mut Meter,
    mut scene: impl FnMut(&mut FrameDraws<'_, '_, '_, FS, Rgb565, u16, N, 8>) -> Result<(), Error>,
) -> Result<BandStats, Failure>
where
    FS: FragmentShader<N> + Clone + PartialEq,
    Rgb565: Merge<FS::Color>,
{
    // "<scene>-<machine>.bin\0"
    let mut file_name = [0u8; 40];
    let parts = [name.as_bytes(), b"-", MACHINE.as_bytes(), b".bin\0"];
    let mut n = 0;
    for p in parts {
        file_name.get_mut(n..n + p.len()).ok_or(Failure::HostFile)?.copy_from_slice(p);
        n += p.len();
    }
    let mut file = HostFile::create(&file_name[..n]).map_err(|_| Failure::HostFile)?;

    let frame = fixel::target::PixelRect::new(0, 0, W as i32, H as i32)?;
    let mut storage = [ListedTriangle::<N>::EMPTY; LIST_TRIANGLES];
    let mut list = DisplayList::<FS, N>::new(&mut storage, frame);
    let clear = Rgb565::from_color(bench::CLEAR);
    meter.begin();
    let stats = BandRenderer::new(BAND_ROWS, MODE).render(&mut list, color, depth, clear, &mut scene, |band| {
        meter.end(); // writing the band is not rendering
        let mut row_bytes = [0u8; 2 * W as usize];
        for y in band.color.rect().y0()..band.color.rect().y1() {
            for (b, p) in row_bytes.chunks_exact_mut(2).zip(band.color.row(y).unwrap_or(&[])) {
                b.copy_from_slice(&p.into_storage().to_le_bytes());
            }
            file.write_all(&row_bytes).map_err(|_| Failure::HostFile)?;
        }
        meter.begin();
        Ok::<(), Failure>(())
    });
    meter.end();
    stats
}

#[entry]
fn main() -> ! {
    meter::paint_stack();
    let Some(mut cp) = cortex_m::Peripherals::take() else {
        debug::exit(debug::EXIT_FAILURE);
        loop {}
    };
    meter::start_systick(&mut cp.SYST);

    let mut color = [Rgb565::new(0, 0, 0); BAND_PIXELS];
    let mut depth = [0u16; BAND_PIXELS];
    let mut failed = false;
    for scene in BenchScene::ALL {
        let mut meter = Meter::default();
        let (c, d, m) = (&mut color[..], &mut depth[..], &mut meter);
        let result = match scene {
            BenchScene::Fill => run(scene.name(), c, d, m, |f| bench::draw_fill::<Rgb565, _>(f).map(|_| ())),
            BenchScene::GouraudMesh => run(scene.name(), c, d, m, |f| {
                let mut cache = VertexCache::<3, CACHE>::new();
                bench::draw_gouraud_mesh::<Rgb565, _, CACHE>(f, W, H, &mut cache).map(|_| ())
            }),
            BenchScene::ManySmall => {
                run(scene.name(), c, d, m, |f| bench::draw_many_small::<Rgb565, _>(f, W, H).map(|_| ()))
            }
        };
        match result {
            Ok(s) => hprintln!(
                "scene={} machine={} fragments={} bands={} listed={} triangles={} systick_ticks={}",
                scene.name(),
                MACHINE,
                s.fragments,
                s.bands,
                s.listed as u8,
                s.triangles,
                meter.ticks
            ),
            Err(Failure::Render(e)) => {
                failed = true;
                hprintln!("scene={} machine={} FAILED render: {}", scene.name(), MACHINE, e);
            }
            Err(Failure::HostFile) => {
                failed = true;
                hprintln!("scene={} machine={} FAILED writing the host file", scene.name(), MACHINE);
            }
        }
    }
    hprintln!(
        "machine={} band_rows={} list_triangles={} stack_bytes={}",
        MACHINE,
        BAND_ROWS,
        LIST_TRIANGLES,
        meter::stack_high_water()
    );
    debug::exit(if failed { debug::EXIT_FAILURE } else { debug::EXIT_SUCCESS });
    loop {
        cortex_m::asm::wfi();
    }
}
