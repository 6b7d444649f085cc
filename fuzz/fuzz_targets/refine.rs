//! `refine` (options decoded: angle bound 0..34, area bound, off-centres, encroachment, order, a
//! Steiner budget of 2000), `constrained`, `conforming` and `triangulate_polygon` on small PSLGs:
//! no panic; on Ok the exact mesh checker passes against the validated PSLG.
#![no_main]
use crustmesh::check::check_mesh;
use crustmesh::ruppert::{Encroachment, Order};
use crustmesh::{Pslg, RefineOptions};
use crustmesh_fuzz::{ensure, pslg, Bytes};
use libfuzzer_sys::fuzz_target;

fuzz_target!(|data: &[u8]| {
    let mut b = Bytes::new(data);
    let which = b.u8();
    let min_angle = b.unit() * 34.0;
    let area_byte = b.u8();
    let flags = b.u8();
    let d = pslg(&mut b, 40);
    let scale = b.scale;
    let max_area = if area_byte < 128 { 0.0 } else { (area_byte - 127) as f64 * 0.05 * scale * scale };
    let options = RefineOptions {
        min_angle,
        max_area,
        off_centers: flags & 1 == 0,
        max_steiner: 2000,
        size: None,
        encroachment: if flags & 2 == 0 { Encroachment::Lens } else { Encroachment::Circle },
        order: if flags & 4 == 0 { Order::ShortestEdgeFirst } else { Order::WorstFirst },
    };
    let run = |what: &str, result: crustmesh::Result<crustmesh::Mesh2D>, against: &Pslg| match result {
        Ok(mesh) => {
            let v = against.validated().unwrap_or_else(|e| panic!("{what} accepted an invalid PSLG ({e})"));
            ensure(check_mesh(&v, &mesh), what, &mesh);
        }
        Err(e) => assert!(!e.to_string().is_empty()),
    };
    if which & 1 == 0 {
        run("refine", crustmesh::refine(&d.pslg, &options), &d.pslg);
    }
    if which & 2 == 0 {
        run("constrained", crustmesh::constrained(&d.pslg), &d.pslg);
    }
    if which & 4 == 0 {
        run("conforming", crustmesh::conforming(&d.pslg, 2000), &d.pslg);
    }
    if let Some((coords, starts)) = &d.polygon {
        if let Ok(p) = Pslg::polygon(coords, starts) {
            run("triangulate_polygon", crustmesh::ruppert::triangulate_polygon(coords, starts), &p);
        }
    }
});
