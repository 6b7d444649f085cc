//! `crust`, `crust_stages` and `nn_crust`: no panic; every output edge is an edge of the samples'
//! Delaunay triangulation (the hull path for collinear samples), the edge list is sorted and
//! deduplicated, every chain's ids are in range and every edge's ends appear in a chain.
#![no_main]
use crustmesh::delaunay::{next_halfedge, Triangulation};
use crustmesh::Reconstruction;
use crustmesh_fuzz::Bytes;
use libfuzzer_sys::fuzz_target;

fn delaunay_edges(t: &Triangulation) -> Vec<(u32, u32)> {
    let mut e: Vec<(u32, u32)> = if t.is_empty() {
        t.hull.windows(2).map(|w| (w[0].min(w[1]), w[0].max(w[1]))).collect()
    } else {
        (0..t.triangles.len())
            .map(|h| {
                let (a, b) = (t.triangles[h], t.triangles[next_halfedge(h)]);
                (a.min(b), a.max(b))
            })
            .collect()
    };
    e.sort_unstable();
    e.dedup();
    e
}

fn check(name: &str, r: &Reconstruction, n: usize, edges: Option<&[(u32, u32)]>, coords: &[f64]) {
    assert_eq!(r.edges.len() % 2, 0, "{name}: odd edge list");
    let pairs: Vec<(u32, u32)> = r.edges.chunks_exact(2).map(|p| (p[0], p[1])).collect();
    assert!(pairs.windows(2).all(|w| w[0] < w[1]), "{name}: edges not sorted and unique: {pairs:?}");
    let mut in_chain = vec![false; n];
    assert_eq!(r.curves.len(), r.closed.len(), "{name}: closed flags");
    assert_eq!(r.curves.len(), r.manifold.len(), "{name}: manifold flags");
    for c in &r.curves {
        assert!(c.len() >= 2, "{name}: a chain of {} samples", c.len());
        for &i in c {
            assert!((i as usize) < n, "{name}: chain id {i} out of range (n = {n})");
            in_chain[i as usize] = true;
        }
    }
    for &(a, b) in &pairs {
        assert!(a < b && (b as usize) < n, "{name}: edge {a}-{b} out of range or not ordered");
        assert!(
            edges.map_or(true, |e| e.binary_search(&(a, b)).is_ok()),
            "{name}: edge {a}-{b} is not a Delaunay edge\ncoords: {coords:?}"
        );
        assert!(in_chain[a as usize] && in_chain[b as usize], "{name}: edge {a}-{b} in no chain");
    }
}

fuzz_target!(|data: &[u8]| {
    let mut b = Bytes::new(data);
    let coords = b.points(200);
    let n = coords.len() / 2;
    let t = match crustmesh::triangulate(&coords) {
        Ok(t) => t,
        Err(_) => {
            assert!(crustmesh::crust(&coords).is_err(), "crust accepted what triangulate refused");
            assert!(crustmesh::nn_crust(&coords).is_err(), "nn_crust accepted what triangulate refused");
            return;
        }
    };
    let edges = delaunay_edges(&t);
    let crust = crustmesh::crust(&coords).expect("crust failed where triangulate did not");
    check("crust", &crust, n, Some(&edges), &coords);
    let nn = crustmesh::nn_crust(&coords).expect("nn_crust failed where triangulate did not");
    check("nn_crust", &nn, n, Some(&edges), &coords);
    if n <= 60 {
        if let Ok(stages) = crustmesh::crust_stages(&coords) {
            // Del(S u V) may pick other diagonals of cocircular samples than Del(S): ranges only.
            check("crust_stages", &stages.result, n, None, &coords);
        }
    }
});
