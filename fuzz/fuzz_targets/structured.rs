//! `structured_mesh` of every kind, `advancing_front_steps` and `quadtree_cells` on small polygons
//! (sizes bounded: at most about 30 divisions of the bounding box's diagonal, max_triangles
//! 20,000): no panic; on Ok triangles counter-clockwise (exact) and each directed edge used once,
//! and the front's steps are the mesh's triangles.
#![no_main]
use crustmesh::structured::{
    advancing_front_steps, quadtree_cells, structured_mesh, StructuredKind, StructuredOptions,
};
use crustmesh::Pslg;
use crustmesh_fuzz::{check_oriented_manifold, ensure, polygon, Bytes};
use libfuzzer_sys::fuzz_target;

fuzz_target!(|data: &[u8]| {
    let mut b = Bytes::new(data);
    let which = b.u8();
    let divisions = b.u8();
    let (coords, starts) = polygon(&mut b, 24);
    let Ok(shape) = Pslg::polygon(&coords, &starts) else { return };
    let (mut lo, mut hi) = ([f64::INFINITY; 2], [f64::NEG_INFINITY; 2]);
    for p in coords.chunks_exact(2) {
        for k in 0..2 {
            lo[k] = lo[k].min(p[k]);
            hi[k] = hi[k].max(p[k]);
        }
    }
    let diag = (hi[0] - lo[0]).hypot(hi[1] - lo[1]);
    let size = if divisions < 16 { 0.0 } else { diag / (2 + divisions % 29) as f64 };
    let options = StructuredOptions { size, max_triangles: 20_000 };
    let kinds =
        [StructuredKind::Grid, StructuredKind::DeformedGrid, StructuredKind::AdvancingFront, StructuredKind::Quadtree];
    let kind = kinds[which as usize % 4];
    match structured_mesh(&shape, kind, &options) {
        Ok(mesh) => ensure(check_oriented_manifold(&mesh), &format!("{kind:?}"), &mesh),
        Err(e) => assert!(!e.to_string().is_empty()),
    }
    if which & 4 != 0 {
        if let Ok((mesh, steps)) = advancing_front_steps(&shape, &options) {
            ensure(check_oriented_manifold(&mesh), "advancing_front_steps", &mesh);
            assert_eq!(steps.len(), mesh.len(), "one step per triangle");
            for (k, s) in steps.iter().enumerate() {
                assert_eq!(&s.triangle[..], &mesh.triangles[3 * k..3 * k + 3], "step {k}");
            }
        }
    }
    if which & 8 != 0 {
        if let Ok(cells) = quadtree_cells(&shape, &options) {
            for c in &cells {
                assert!(c[0] < c[2] && c[1] < c[3], "empty quadtree cell {c:?}");
            }
        }
    }
});
