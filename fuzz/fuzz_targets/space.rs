//! The 3D entry points: `delaunay3d` (with the exact checker), `poles`, `crust3d` and `cocone`
//! (angles and hole closing decoded from the input). On success: the tetrahedralization passes
//! `delaunay3d::check`; one pole triple per sample; every surface triangle indexes the samples, no
//! edge has three triangles or two in the same direction (the manifold extraction's guarantee),
//! every cocone triangle not added by hole closing is a face of Del(S), and `unused` lists exactly
//! the samples in no triangle. Errors: the same acceptance as `delaunay3d`, with a message.
#![no_main]
use crustmesh::cocone::{cocone, CoconeOptions};
use crustmesh::crust3d::{crust3d, Crust3dOptions, Reconstruction3d};
use crustmesh::delaunay3d::{check, delaunay3d, FACES};
use crustmesh_fuzz::Bytes;
use libfuzzer_sys::fuzz_target;

fn verify(name: &str, coords: &[f64], r: &Reconstruction3d) {
    let n = coords.len() / 3;
    assert_eq!(r.surface.vertices, coords, "{name}: the samples");
    let report = crustmesh::manifold::check(n, &r.surface.triangles);
    assert_eq!(report, r.report, "{name}: the report");
    assert_eq!(report.degenerate_faces, 0, "{name}: {report:?}");
    assert_eq!(report.non_manifold_edges, 0, "{name}: {report:?}\n{coords:?}");
    assert_eq!(report.misoriented_edges, 0, "{name}: {report:?}\n{coords:?}");
    let mut used = vec![false; n];
    r.surface.triangles.iter().for_each(|&v| used[v as usize] = true);
    let unused: Vec<u32> = (0..n as u32).filter(|&v| !used[v as usize]).collect();
    assert_eq!(unused, r.unused, "{name}: unused samples");
}

fuzz_target!(|data: &[u8]| {
    let mut b = Bytes::new(data);
    let theta = 0.05 + 1.4 * b.unit();
    let normal_angle = 0.1 + 1.6 * b.unit();
    let close = b.below(8);
    let coords = b.points3d(80);
    let n = coords.len() / 3;
    let mesh = match delaunay3d(&coords) {
        Ok(m) => m,
        Err(e) => {
            assert!(!e.to_string().is_empty());
            assert!(crustmesh::poles::poles(&coords).is_err(), "poles accepted what delaunay3d refused");
            assert!(cocone(&coords, &CoconeOptions::default()).is_err(), "cocone accepted what delaunay3d refused");
            return;
        }
    };
    if let Err(e) = check(&coords, &mesh) {
        panic!("delaunay3d: {e}\n{coords:?}");
    }
    let poles = crustmesh::poles::poles(&coords).expect("poles of valid samples");
    assert_eq!(poles.len(), n);
    assert_eq!(poles.positive.len(), 3 * n);
    let options = CoconeOptions { theta, close_holes: close, ..Default::default() };
    match cocone(&coords, &options) {
        Ok(r) => {
            verify("cocone", &coords, &r);
            if close < 3 {
                let mut faces: Vec<[u32; 3]> = Vec::new();
                for tet in mesh.tetrahedra.chunks_exact(4) {
                    for f in FACES {
                        let mut t = f.map(|j| tet[j]);
                        t.sort_unstable();
                        faces.push(t);
                    }
                }
                faces.sort_unstable();
                for t in r.surface.triangles.chunks_exact(3) {
                    let mut s = [t[0], t[1], t[2]];
                    s.sort_unstable();
                    assert!(faces.binary_search(&s).is_ok(), "cocone: {s:?} is not a Delaunay triangle\n{coords:?}");
                }
            }
        }
        Err(e) => panic!("cocone refused valid samples: {e}"),
    }
    let options = Crust3dOptions { normal_angle, close_holes: close, ..Default::default() };
    match crust3d(&coords, &options) {
        Ok(r) => verify("crust3d", &coords, &r),
        // Poles far outside the data can make the union too large only in count; never here.
        Err(e) => panic!("crust3d refused valid samples: {e}"),
    }
});
