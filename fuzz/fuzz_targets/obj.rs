//! Fuzzes the OBJ reader: the counting pass and the reading pass must agree,
//! and the mesh builder must not panic.
#![no_main]

use fixel::geometry::load::{obj_to_mesh, Obj, ObjTables};
use fixel::math::{Vec2, Vec3};
use libfuzzer_sys::fuzz_target;

fuzz_target!(|data: &[u8]| {
    if let Ok(c) = Obj::counts(data) {
        let (mut p, mut t, mut n) =
            (vec![Vec3::ZERO; c.positions], vec![Vec2::ZERO; c.uvs], vec![Vec3::ZERO; c.normals]);
        let read = Obj::new(data, ObjTables { positions: &mut p, uvs: &mut t, normals: &mut n });
        let mut triangles = 0;
        for f in read {
            assert!(f.is_ok(), "counting accepted what reading rejected");
            triangles += 1;
        }
        assert_eq!(triangles, c.triangles);
    }
    let _ = obj_to_mesh(data);
});
