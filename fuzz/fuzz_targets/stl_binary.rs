//! Fuzzes the binary STL reader and the mesh builder (welding, normals).
#![no_main]

use fixel::geometry::load::{stl_to_mesh, StlBinary};
use libfuzzer_sys::fuzz_target;

fuzz_target!(|data: &[u8]| {
    if let Ok(mut reader) = StlBinary::new(data) {
        let n = reader.facet_count();
        let mut seen = 0;
        while let Some(f) = reader.next() {
            seen += 1;
            if f.is_err() {
                assert!(reader.next().is_none());
                break;
            }
        }
        assert!(seen <= n);
    }
    let _ = stl_to_mesh(data);
});
