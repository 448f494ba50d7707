//! Fuzzes the ASCII STL reader and the mesh builder: any bytes give facets
//! or one error, never a panic, and an error ends the stream.
#![no_main]

use fixel::geometry::load::{stl_to_mesh, StlAscii};
use libfuzzer_sys::fuzz_target;

fuzz_target!(|data: &[u8]| {
    let mut reader = StlAscii::new(data);
    while let Some(f) = reader.next() {
        if f.is_err() {
            assert!(reader.next().is_none());
            break;
        }
    }
    let _ = stl_to_mesh(data);
});
