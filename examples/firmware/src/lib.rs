//! The firmware images' shared parts (see the binaries in `src/bin` and
//! `src/main.rs`, and `run.sh`).
#![no_std]

pub mod checker_texture;
pub mod harness;
pub mod host_file;
pub mod meter;

#[cfg(not(target_endian = "little"))]
compile_error!("the frame files are little-endian Rgb565");
