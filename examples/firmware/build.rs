//! Picks the memory map from TARGET and passes -Tlink.x to the linker.
//!
//! Done here, not in .cargo/config.toml: that file is only read when cargo
//! runs inside this folder, and with --manifest-path (CI) the link argument
//! would silently disappear, leaving an ELF without a vector table.
use std::{env, fs, path::PathBuf};

fn main() {
    let target = env::var("TARGET").unwrap_or_default();
    // (memory map, machine tag used in the frame file names)
    let (memory, tag) = if target.starts_with("thumbv6m") {
        ("microbit.x", "m0")
    } else if target.starts_with("thumbv7em") {
        ("an386.x", "m4")
    } else {
        panic!(
            "fixel-firmware: unsupported target {target:?}: build with --target thumbv6m-none-eabi (micro:bit) \
             or --target thumbv7em-none-eabihf (mps2-an386)"
        );
    };
    let out = PathBuf::from(env::var("OUT_DIR").expect("cargo sets OUT_DIR"));
    fs::copy(PathBuf::from("memory").join(memory), out.join("memory.x")).expect("memory map");
    println!("cargo:rustc-link-search={}", out.display());
    println!("cargo:rustc-link-arg-bins=-Tlink.x");
    println!("cargo:rustc-env=FW_MACHINE={tag}");
    println!("cargo::rustc-check-cfg=cfg(fw_m0)");
    if tag == "m0" {
        println!("cargo:rustc-cfg=fw_m0");
    }
    println!("cargo:rerun-if-changed=memory");
    println!("cargo:rerun-if-changed=build.rs");
}
