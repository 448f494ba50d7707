//! What every firmware image shares: the machine's band configuration,
//! rendering one scene band by band into `<scene>-<machine>.bin`, and the
//! result line `run.sh` parses.

use crate::host_file::HostFile;
use crate::meter::Meter;
use cortex_m_semihosting::hprintln;
use embedded_graphics_core::pixelcolor::IntoStorage;
use fixel::band::{BandRenderer, BandStats, DisplayList, FrameDraws, ListedTriangle};
use fixel::color::{FromColor, Merge, Rgb565};
use fixel::fragment::FragmentShader;
use fixel::scenes::bench;
use fixel::Error;

/// Machine tag from build.rs: `m0` or `m4`.
pub const MACHINE: &str = env!("FW_MACHINE");
/// Frame width.
pub const W: u32 = 160;
/// Frame height.
pub const H: u32 = 120;

/// The micro:bit's bands.
#[cfg(fw_m0)]
pub mod config {
    /// Rows per band.
    pub const BAND_ROWS: u32 = 8;
    /// Rows per band of the textured scenes: the 8-row band leaves too
    /// little of the 16 KiB for the stack of fixel's 6-varying pipeline
    /// (136 bytes measured), so 6 rows (peers use the same, for equal bands).
    pub const TEXTURED_BAND_ROWS: u32 = 6;
    /// Display list capacity (triangles).
    pub const LIST_TRIANGLES: usize = 0;
    /// How the frame is banded.
    pub const MODE: fixel::band::BandMode = fixel::band::BandMode::Redraw;
    /// Vertex cache slots for the sphere: a grid row is 33 vertices, so 34
    /// direct-mapped slots keep each vertex until the next row's triangles
    /// use it again: every vertex is shaded once per band (12 slots shaded
    /// most of them twice: the sphere's frame took 71 % more instructions).
    /// About 1 KiB of the 16 KiB stays free at the stack's high water.
    pub const CACHE: usize = 34;
}
/// The mps2-an386's bands.
#[cfg(all(not(fw_m0), not(feature = "full-frame")))]
pub mod config {
    /// Rows per band.
    pub const BAND_ROWS: u32 = 16;
    /// Rows per band of the textured scenes.
    pub const TEXTURED_BAND_ROWS: u32 = BAND_ROWS;
    /// Display list capacity (triangles).
    pub const LIST_TRIANGLES: usize = 640;
    /// How the frame is banded.
    pub const MODE: fixel::band::BandMode = fixel::band::BandMode::ListedOrRedraw;
    /// Vertex cache slots for the sphere.
    pub const CACHE: usize = 40;
}
/// The mps2-an386 with the `full-frame` feature: one band of the whole
/// frame (19,200 pixels of colour and depth, 75 KiB), drawn once.
#[cfg(all(not(fw_m0), feature = "full-frame"))]
pub mod config {
    /// Rows per band: the frame's.
    pub const BAND_ROWS: u32 = super::H;
    /// Rows per band of the textured scenes.
    pub const TEXTURED_BAND_ROWS: u32 = BAND_ROWS;
    /// No display list: the one band draws the scene as it is submitted.
    pub const LIST_TRIANGLES: usize = 0;
    /// How the frame is banded.
    pub const MODE: fixel::band::BandMode = fixel::band::BandMode::Redraw;
    /// Vertex cache slots for the sphere.
    pub const CACHE: usize = 40;
}
#[cfg(all(fw_m0, feature = "full-frame"))]
compile_error!("full-frame needs 75 KiB for the frame's buffers: the micro:bit has 16 KiB of RAM");
pub use config::{BAND_ROWS, CACHE, LIST_TRIANGLES, MODE, TEXTURED_BAND_ROWS};

/// Pixels in one band buffer.
pub const BAND_PIXELS: usize = (W * BAND_ROWS) as usize;

/// Why a scene failed.
pub enum Failure {
    /// The renderer returned an error.
    Render(Error),
    /// Semihosting could not create or write the file.
    HostFile,
}

impl From<Error> for Failure {
    fn from(e: Error) -> Self {
        Self::Render(e)
    }
}

/// Creates `<renderer><scene>-<machine>.bin` on the host (`renderer` is
/// empty for fixel, `"<peer>-"` for a peer: the names `run.sh` expects).
pub fn frame_file(renderer: &str, scene: &str) -> Result<HostFile, Failure> {
    let mut file_name = [0u8; 48];
    let parts = [renderer.as_bytes(), scene.as_bytes(), b"-", MACHINE.as_bytes(), b".bin\0"];
    let mut n = 0;
    for p in parts {
        file_name.get_mut(n..n + p.len()).ok_or(Failure::HostFile)?.copy_from_slice(p);
        n += p.len();
    }
    HostFile::create(&file_name[..n]).map_err(|_| Failure::HostFile)
}

/// Appends one frame row (at most [`W`] pixels), Rgb565 little-endian.
pub fn write_row(file: &mut HostFile, row: &[Rgb565]) -> Result<(), Failure> {
    let mut bytes = [0u8; 2 * W as usize];
    let mut n = 0;
    for (b, p) in bytes.chunks_exact_mut(2).zip(row) {
        b.copy_from_slice(&p.into_storage().to_le_bytes());
        n += 2;
    }
    file.write_all(&bytes[..n]).map_err(|_| Failure::HostFile)
}

/// One scene into `<scene>-<machine>.bin`, band by band. Not inlined, so
/// each scene's locals (list, vertex cache, batches) share the stack with
/// the next scene's instead of adding up in `main`'s frame.
#[inline(never)]
pub fn run<FS, const N: usize>(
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
    let mut file = frame_file("", name)?;

    let frame = fixel::target::PixelRect::new(0, 0, W as i32, H as i32)?;
    let mut storage = [ListedTriangle::<N>::EMPTY; LIST_TRIANGLES];
    let mut list = DisplayList::<FS, N>::new(&mut storage, frame);
    let clear = Rgb565::from_color(bench::CLEAR);
    meter.begin();
    let stats =
        BandRenderer::new(color.len() as u32 / W, MODE).render(&mut list, color, depth, clear, &mut scene, |band| {
            meter.end(); // writing the band is not rendering
            for y in band.color.rect().y0()..band.color.rect().y1() {
                write_row(&mut file, band.color.row(y).unwrap_or(&[]))?;
            }
            meter.begin();
            Ok::<(), Failure>(())
        });
    meter.end();
    stats
}

/// Measures the many-small scene's triangle generator alone (20,000
/// triangles, once per band as the redrawn scene runs it, each one
/// generated in place as `bench::draw_many_small` takes it) and prints a
/// `generator=` line, so that the renderer's share of that scene's count
/// can be told from the generator's (which both renderers run inside
/// their measured region).
pub fn report_generator(band_rows: u32) {
    let bands = H.div_ceil(band_rows);
    let mut meter = Meter::default();
    let mut triangles = 0u32;
    for _ in 0..bands {
        // One region per band: each must stay shorter than a SysTick wrap.
        meter.begin();
        let mut generator = fixel::scenes::many_small::Triangles::new(W, H);
        let mut tri = [fixel::vertex::ClipVertex::new(fixel::math::DVec4::ZERO, []); 3];
        while generator.next_into(&mut tri) {
            core::hint::black_box(&mut tri);
            triangles += 1;
        }
        meter.end();
    }
    hprintln!(
        "generator=many-small machine={} triangles={} bands={} systick_ticks={}",
        MACHINE,
        triangles,
        bands,
        meter.ticks
    );
}

/// Prints a scene's result line; `false` if it failed.
pub fn report(name: &str, result: Result<BandStats, Failure>, meter: &Meter) -> bool {
    let ok = result.is_ok();
    match result {
        Ok(s) => hprintln!(
            "scene={} machine={} fragments={} bands={} listed={} triangles={} systick_ticks={}",
            name,
            MACHINE,
            s.fragments,
            s.bands,
            s.listed as u8,
            s.triangles,
            meter.ticks
        ),
        Err(Failure::Render(e)) => hprintln!("scene={} machine={} FAILED render: {}", name, MACHINE, e),
        Err(Failure::HostFile) => hprintln!("scene={} machine={} FAILED writing the host file", name, MACHINE),
    }
    ok
}

/// Starts an image: paints the stack (for [`meter::stack_high_water`](crate::meter::stack_high_water))
/// and starts SysTick; exits with failure if the core peripherals are taken.
pub fn start() {
    crate::meter::paint_stack();
    let Some(mut cp) = cortex_m::Peripherals::take() else {
        cortex_m_semihosting::debug::exit(cortex_m_semihosting::debug::EXIT_FAILURE);
        return;
    };
    crate::meter::start_systick(&mut cp.SYST);
}

/// Ends an image: prints the machine line (`band_rows`: the image's band
/// height) with the stack high-water mark and exits QEMU with success
/// unless `failed`.
pub fn finish(band_rows: u32, failed: bool) -> ! {
    use cortex_m_semihosting::debug;
    hprintln!(
        "machine={} band_rows={} list_triangles={} stack_bytes={}",
        MACHINE,
        band_rows,
        LIST_TRIANGLES,
        crate::meter::stack_high_water()
    );
    debug::exit(if failed { debug::EXIT_FAILURE } else { debug::EXIT_SUCCESS });
    loop {
        cortex_m::asm::wfi();
    }
}
