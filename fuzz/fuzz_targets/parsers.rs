//! Triangle's readers: the first byte picks `read_node`, `read_ele`, `read_poly` or `read_xy` (and
//! the `.ele`'s numbering, the `.poly`'s companion `.node`), the rest is the text (lossy UTF-8).
//! No panic; on Ok, writing the data back and reading it again gives the same data.
#![no_main]
use crustmesh::formats::triangle::{
    read_ele, read_node, read_poly, read_xy, write_ele_with_attributes, write_node, write_poly, EleFile, NodeFile,
};
use libfuzzer_sys::fuzz_target;

fn companion() -> NodeFile {
    read_node("4 2 1 1\n1 0 0 0.5 1\n2 1 0 0.5 1\n3 1 1 0.5 0\n4 0 1 0.5 2\n").unwrap()
}

fuzz_target!(|data: &[u8]| {
    let Some((&selector, rest)) = data.split_first() else { return };
    let text = String::from_utf8_lossy(rest);
    match selector % 4 {
        0 => {
            if let Ok(file) = read_node(&text) {
                let written = write_node(&file);
                let again = read_node(&written).unwrap_or_else(|e| panic!("re-reading {written:?}: {e}"));
                assert_eq!(again, file, "node round trip through {written:?}");
            }
        }
        1 => {
            let first = (selector as usize >> 2) & 1;
            let n_points = (selector as usize >> 3) * 4;
            if let Ok(file) = read_ele(&text, first, n_points) {
                assert!(file.triangles.iter().all(|&v| (v as usize) < n_points));
                assert_eq!(file.attributes.len(), file.attributes_per_triangle * file.triangles.len() / 3);
                let written =
                    write_ele_with_attributes(&file.triangles, &file.attributes, file.attributes_per_triangle, first);
                let again =
                    read_ele(&written, first, n_points).unwrap_or_else(|e| panic!("re-reading {written:?}: {e}"));
                // write_ele numbers the triangles from the node file's first index (a file without
                // triangles has no first index: 0).
                let first_index = if file.triangles.is_empty() { 0 } else { first };
                let expected = EleFile { first_index, ..file };
                assert_eq!(again, expected, "ele round trip through {written:?}");
            }
        }
        2 => {
            let nodes = (selector & 4 != 0).then(companion);
            if let Ok(file) = read_poly(&text, nodes.clone()) {
                let n = file.nodes.len();
                assert!(file.segments.iter().all(|&v| (v as usize) < n));
                let written = write_poly(&file);
                let again = read_poly(&written, nodes).unwrap_or_else(|e| panic!("re-reading {written:?}: {e}"));
                assert_eq!(again, file, "poly round trip through {written:?}");
            }
        }
        _ => {
            if let Ok(coords) = read_xy(&text) {
                assert!(coords.len() % 2 == 0 && coords.iter().all(|c| c.is_finite()));
                let written: String = coords.chunks_exact(2).map(|p| format!("{} {}\n", p[0], p[1])).collect();
                assert_eq!(read_xy(&written).unwrap(), coords);
            }
        }
    }
});
