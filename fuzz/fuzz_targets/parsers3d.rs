//! The point-cloud and surface readers: the first byte picks `read_xyz`, `read_off`, `read_obj` or
//! `read_ply` (ASCII or binary: the rest is raw bytes for `.ply`, lossy UTF-8 text otherwise). No
//! panic; on Ok every value is finite and every triangle indexes the vertices, and writing the
//! data back (`write_off`, `write_obj`, `write_ply`; x y z lines for `.xyz`) and reading it again
//! gives the same data.
#![no_main]
use crustmesh::formats::points3d::{read_obj, read_off, read_ply, read_xyz, write_obj, write_off, write_ply, Surface};
use libfuzzer_sys::fuzz_target;

fn sane(s: &Surface) {
    assert!(s.vertices.len() % 3 == 0 && s.vertices.iter().all(|c| c.is_finite()));
    assert!(s.triangles.len() % 3 == 0 && s.triangles.iter().all(|&v| (v as usize) < s.vertices.len() / 3));
}

fuzz_target!(|data: &[u8]| {
    let Some((&selector, rest)) = data.split_first() else { return };
    let text = String::from_utf8_lossy(rest);
    match selector % 4 {
        0 => {
            if let Ok(coords) = read_xyz(&text) {
                assert!(coords.len() % 3 == 0 && coords.iter().all(|c| c.is_finite()));
                let written: String = coords.chunks_exact(3).map(|p| format!("{} {} {}\n", p[0], p[1], p[2])).collect();
                assert_eq!(read_xyz(&written).unwrap(), coords);
            }
        }
        1 => {
            if let Ok(s) = read_off(&text) {
                sane(&s);
                let written = write_off(&s.vertices, &s.triangles);
                assert_eq!(read_off(&written).unwrap_or_else(|e| panic!("re-reading {written:?}: {e}")), s);
            }
        }
        2 => {
            if let Ok(s) = read_obj(&text) {
                sane(&s);
                let written = write_obj(&s.vertices, &s.triangles);
                assert_eq!(read_obj(&written).unwrap_or_else(|e| panic!("re-reading {written:?}: {e}")), s);
            }
        }
        _ => {
            if let Ok(s) = read_ply(rest) {
                sane(&s);
                let written = write_ply(&s.vertices, &s.triangles);
                assert_eq!(read_ply(written.as_bytes()).unwrap_or_else(|e| panic!("re-reading {written:?}: {e}")), s);
            }
        }
    }
});
