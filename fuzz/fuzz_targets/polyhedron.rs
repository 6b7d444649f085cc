//! The input side of 3D meshing: `Polyhedron::validated` on mutated test domains (a cube, an
//! octahedron or a coarse icosphere with vertices nudged by a few ulps or moved to grid points,
//! faces flipped, dropped or rewired), and the tetrahedral-mesh readers (`read_medit`,
//! `read_tetgen_node`, `read_tetgen_ele`) on arbitrary text. No panic; a validated polyhedron is a
//! closed oriented manifold with positive volume, and the verdict does not change when the
//! vertices are renumbered, the triangles' corners rotated, or the coordinates permuted (x, y, z
//! to y, z, x: an exact rotation); the readers' results write back and read again to the same
//! data.
#![no_main]
use crustmesh::formats::tetmesh::{
    read_medit, read_tetgen_ele, read_tetgen_node, write_medit, write_tetgen_ele, write_tetgen_node,
};
use crustmesh::polyhedron::{cube, icosphere, octahedron, Polyhedron};
use crustmesh_fuzz::{nudge, Bytes};
use libfuzzer_sys::fuzz_target;

fn verdict(vertices: &[f64], triangles: &[u32]) -> bool {
    match Polyhedron::validated(vertices, triangles) {
        Ok(p) => {
            let r = p.report();
            assert!(r.is_closed_manifold(), "validated but not a closed manifold: {r:?}");
            assert!(p.volume() > 0.0, "validated with volume {}", p.volume());
            true
        }
        Err(e) => {
            assert!(!e.to_string().is_empty());
            false
        }
    }
}

fn readers(text: &str) {
    if let Ok((v, t, b)) = read_medit(text) {
        assert!(v.iter().all(|x| x.is_finite()));
        let n = v.len() / 3;
        assert!(t.iter().chain(&b).all(|&i| (i as usize) < n));
        let again = read_medit(&write_medit(&v, &t, &b)).expect("re-reading a written .mesh");
        assert_eq!(again, (v, t, b));
    }
    if let Ok((v, first)) = read_tetgen_node(text) {
        assert!(first <= 1 && v.iter().all(|x| x.is_finite()));
        let (again, _) = read_tetgen_node(&write_tetgen_node(&v)).expect("re-reading a written .node");
        assert_eq!(again, v);
        for base in [0, 1] {
            if let Ok(t) = read_tetgen_ele(text, base, v.len() / 3) {
                assert!(t.iter().all(|&i| (i as usize) < v.len() / 3));
                assert_eq!(read_tetgen_ele(&write_tetgen_ele(&t), 1, v.len() / 3).expect("re-reading a written .ele"), t);
            }
        }
    }
}

fuzz_target!(|data: &[u8]| {
    let mut b = Bytes::new(data);
    let which = b.u8();
    if which % 4 == 3 {
        readers(&String::from_utf8_lossy(b.rest()));
        return;
    }
    let base = match which % 4 {
        0 => cube(2.0),
        1 => octahedron(2.0),
        _ => icosphere(2.0, 1),
    };
    let (mut v, mut t) = (base.vertices, base.triangles);
    let n = v.len() / 3;
    for _ in 0..b.below(8) {
        match b.u8() % 6 {
            // A coordinate nudged by a few ulps, or moved to a grid point (touching and crossing).
            0 => {
                let k = b.below(v.len() - 1);
                v[k] = nudge(v[k], b.below(9) as i64 - 4);
            }
            1 => {
                let k = b.below(v.len() - 1);
                v[k] = (b.below(9) as f64 - 4.0) * 0.5;
            }
            // A face flipped, dropped, or a corner rewired to another vertex.
            2 if !t.is_empty() => {
                let f = b.below(t.len() / 3 - 1);
                t.swap(3 * f + 1, 3 * f + 2);
            }
            3 if t.len() > 3 => {
                let f = b.below(t.len() / 3 - 1);
                t.drain(3 * f..3 * f + 3);
            }
            4 if !t.is_empty() => {
                let k = b.below(t.len() - 1);
                t[k] = b.below(n - 1) as u32;
            }
            // A vertex moved to another one's place (merged by position, not by id).
            _ => {
                let (i, j) = (b.below(n - 1), b.below(n - 1));
                for c in 0..3 {
                    v[3 * i + c] = v[3 * j + c];
                }
            }
        }
    }
    let ok = verdict(&v, &t);
    // Renumbered vertices (a rotation of the ids) and rotated corners.
    let shift = 1 + b.below(n - 2); // 1..n (Bytes::below is inclusive)
    let mut v2 = vec![0.0; v.len()];
    for i in 0..n {
        let j = (i + shift) % n;
        v2[3 * j..3 * j + 3].copy_from_slice(&v[3 * i..3 * i + 3]);
    }
    let t2: Vec<u32> = t
        .chunks_exact(3)
        .flat_map(|f| [f[1], f[2], f[0]].map(|i| ((i as usize + shift) % n) as u32))
        .collect();
    assert_eq!(verdict(&v2, &t2), ok, "renumbering changed the verdict\nvertices: {v:?}\ntriangles: {t:?}");
    // x, y, z -> y, z, x: an exact rotation.
    let v3: Vec<f64> = v.chunks_exact(3).flat_map(|p| [p[1], p[2], p[0]]).collect();
    assert_eq!(verdict(&v3, &t), ok, "rotating the axes changed the verdict\nvertices: {v:?}\ntriangles: {t:?}");
});
