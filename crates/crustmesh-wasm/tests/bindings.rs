//! The binding layer inside wasm (Node with `wasm-pack test --node`, Chromium with
//! `wasm-pack test --headless --chrome -- --features browser`): errors become JS `Error`s with a
//! message, the module keeps working after one, arrays come out in Delaunator's order.

use crustmesh::delaunay::Triangulation;
use crustmesh::Orientation;
use crustmesh_wasm as raw;
use wasm_bindgen::{JsCast, JsValue};
use wasm_bindgen_test::*;

#[cfg(feature = "browser")]
wasm_bindgen_test_configure!(run_in_browser);

fn message(e: wasm_bindgen::JsError) -> String {
    let value = JsValue::from(e);
    let error = value.dyn_ref::<js_sys::Error>().expect("a JS Error");
    String::from(error.message())
}

fn points(n: usize) -> Vec<f64> {
    // a deterministic spiral with some jitter: no three collinear in practice
    (0..n)
        .flat_map(|i| {
            let t = i as f64 * 0.618_033_988_75 * std::f64::consts::TAU;
            let r = (i as f64).sqrt();
            [r * t.cos() + 0.001 * (i % 7) as f64, r * t.sin()]
        })
        .collect()
}

#[wasm_bindgen_test]
fn triangulate_returns_delaunay_in_delaunators_order() {
    let coords = points(500);
    let mut t = raw::triangulate(&coords).map_err(message).unwrap();
    let (triangles, halfedges, hull) = (t.triangles(), t.halfedges(), t.hull());
    let tri = Triangulation::from_parts(500, triangles, halfedges, hull, Orientation::Clockwise).unwrap();
    crustmesh::check::check_triangulation(&coords, &tri).unwrap();
    // The same arrays as the native core builds for that orientation.
    let native = crustmesh::delaunay::triangulate_oriented(&coords, Orientation::Clockwise).unwrap();
    assert_eq!(tri, native);
}

#[wasm_bindgen_test]
fn errors_are_js_errors_and_the_module_keeps_working() {
    for (coords, expected) in [
        (vec![0.0, 0.0, 1.0], "length 3 is not a multiple of 2"),
        (vec![0.0, 0.0, f64::NAN, 1.0], "coords[2] is NaN"),
        (vec![0.0, 0.0, 1.0, f64::INFINITY], "coords[3] is Infinity"),
        (vec![0.0, 0.0, 1e300, 1.0], "coords[2] = 1e300 is outside the range"),
    ] {
        let e = raw::triangulate(&coords).err().expect("an error");
        let m = message(e);
        assert!(m.contains(expected), "{m}");
        let mut ok = raw::triangulate(&[0.0, 0.0, 1.0, 0.0, 0.0, 1.0]).map_err(message).unwrap();
        assert_eq!(ok.triangles().len(), 3);
    }
}

#[wasm_bindgen_test]
fn voronoi_rejects_inconsistent_arrays_without_panicking() {
    let coords = [0.0, 0.0, 1.0, 0.0, 0.0, 1.0, 1.0, 1.0];
    let bounds = [0.0, 0.0, 1.0, 1.0];
    let e = raw::voronoi(&coords, vec![0, 1, 9], vec![-1, -1, -1], vec![0, 1], &bounds).err().unwrap();
    assert!(message(e).contains("triangles[2] = 9 is not a point id"));
    let e = raw::voronoi(&coords, vec![0, 1, 2], vec![2, -1, -1], vec![0, 1, 2], &bounds).err().unwrap();
    assert!(message(e).contains("has no matching twin"));
    let e = raw::voronoi(&coords, vec![], vec![], vec![], &[0.0, 1.0]).err().unwrap();
    assert!(message(e).contains("bounds"));
    let e = raw::voronoi(&coords, vec![], vec![], vec![], &[1.0, 0.0, 0.0, 1.0]).err().unwrap();
    assert!(message(e).contains("xmin <= xmax"));
    // A good call still works, and the four cells are quarters.
    let mut t = raw::triangulate(&coords).map_err(message).unwrap();
    let mut v = raw::voronoi(&coords, t.triangles(), t.halfedges(), t.hull(), &bounds).map_err(message).unwrap();
    assert_eq!(v.offsets(), vec![0, 4, 8, 12, 16]);
    assert_eq!(v.cell_coords().len(), 32);
}

#[wasm_bindgen_test]
fn predicates_use_the_js_convention() {
    // Counter-clockwise with y up is clockwise on screen: negative in the JS convention.
    assert!(raw::orient2d(0.0, 0.0, 1.0, 0.0, 0.0, 1.0) < 0.0);
    assert!(raw::orient2d(0.0, 0.0, 0.0, 1.0, 1.0, 0.0) > 0.0);
    // (0,0), (0,1), (1,0) is in the JS triangles' order; its circumcircle contains (0.5, 0.5).
    assert!(raw::incircle(0.0, 0.0, 0.0, 1.0, 1.0, 0.0, 0.5, 0.5) < 0.0);
    assert!(raw::incircle(0.0, 0.0, 0.0, 1.0, 1.0, 0.0, 3.0, 3.0) > 0.0);
    assert_eq!(raw::circumcircle(0.0, 0.0, 2.0, 0.0, 0.0, 2.0)[..2], [1.0, 1.0]);
}

#[wasm_bindgen_test]
fn scenes_draw_and_reject_bad_input() {
    let mut scene = raw::RawScene::new(40, 30).map_err(message).unwrap();
    let edges = scene.layer("edges");
    scene.segments(edges, &[2.0, 2.0, 38.0, 28.0], &[0, 1], 0x0072b2ff, 1.0, 0).map_err(message).unwrap();
    assert_eq!(scene.render(), vec![0, 0, 40, 30], "the first frame is drawn in full");
    assert_eq!(scene.render(), vec![0, 0, 0, 0], "nothing changed");
    let pixels = scene.rgba(0, 0, 40, 30).0;
    assert_eq!(pixels.len(), 40 * 30 * 4);
    assert!(pixels.chunks(4).any(|p| p[0] < 100 && p[2] > 150), "the blue line is there");
    let e = scene.segments(edges, &[0.0, 0.0], &[0, 3], 0, 1.0, 0).err().unwrap();
    assert!(message(e).contains("ids[1] = 3 is not a point id"));
    let e = scene.points(edges, &[0.0, 0.0], 0, 3.0, 9).err().unwrap();
    assert!(message(e).contains("state: 9"));
    let e = raw::RawScene::new(0, 3).err().unwrap();
    assert!(message(e).contains("between 1 and"));
    assert!(scene.png().map_err(message).unwrap().starts_with(b"\x89PNG"));
}

/// A square with a square hole, as flat arrays.
fn square_with_hole() -> (Vec<f64>, Vec<u32>, Vec<f64>) {
    (
        vec![0.0, 0.0, 4.0, 0.0, 4.0, 4.0, 0.0, 4.0, 1.0, 1.0, 3.0, 1.0, 3.0, 3.0, 1.0, 3.0],
        vec![0, 1, 1, 2, 2, 3, 3, 0, 4, 5, 5, 6, 6, 7, 7, 4],
        vec![2.0, 2.0],
    )
}

#[wasm_bindgen_test]
fn refine_in_wasm_is_the_native_mesh_in_delaunators_order() {
    let (v, s, h) = square_with_hole();
    let options = js_sys::Object::new();
    js_sys::Reflect::set(&options, &"minAngle".into(), &30.0.into()).unwrap();
    js_sys::Reflect::set(&options, &"maxArea".into(), &0.1.into()).unwrap();
    let mut m = raw::refine(&v, &s, &h, &[], options.into()).map_err(message).unwrap();
    let (vertices, triangles) = (m.vertices(), m.triangles());
    let native = crustmesh::ruppert::refine(
        &crustmesh::Pslg::new(v.clone(), s.clone()).with_holes(h.clone()),
        &crustmesh::ruppert::RefineOptions { min_angle: 30.0, max_area: 0.1, ..Default::default() },
    )
    .unwrap();
    assert_eq!(vertices, native.vertices);
    // Each triangle reversed: Delaunator's order is clockwise with y up.
    let flipped: Vec<u32> = native.triangles.chunks_exact(3).flat_map(|t| [t[0], t[2], t[1]]).collect();
    assert_eq!(triangles, flipped);
    assert!(m.min_angle() >= 30.0);
}

#[wasm_bindgen_test]
fn meshing_errors_are_js_errors_and_the_refiner_steps() {
    let (v, s, h) = square_with_hole();
    // A segment to a missing vertex, a mistyped option, a bad enum value: Errors, no panic.
    let e = raw::constrained(&v, &[0, 9], &[], &[]).map(|_| ()).map_err(message).unwrap_err();
    assert!(e.contains("vertex 9"), "{e}");
    let options = js_sys::Object::new();
    js_sys::Reflect::set(&options, &"minAngle".into(), &"thirty".into()).unwrap();
    let e = raw::refine(&v, &s, &h, &[], options.into()).map(|_| ()).map_err(message).unwrap_err();
    assert!(e.contains("options.minAngle"), "{e}");
    let options = js_sys::Object::new();
    js_sys::Reflect::set(&options, &"encroachment".into(), &"ellipse".into()).unwrap();
    let e = raw::refine(&v, &s, &h, &[], options.into()).map(|_| ()).map_err(message).unwrap_err();
    assert!(e.contains("ellipse"), "{e}");
    // The module still works: a refiner steps to the end, each event an object with a type.
    let mut r = raw::RawRefiner::new(&v, &s, &h, &[], JsValue::UNDEFINED).map_err(message).unwrap();
    let mut steps = 0;
    while !r.is_done() {
        let event = r.step().map_err(message).unwrap();
        let kind = js_sys::Reflect::get(&event, &"type".into()).unwrap().as_string().unwrap();
        assert!(
            ["splitSegment", "insertCircumcenter", "insertOffCenter", "rejectCandidate", "skipTriangle", "done"]
                .contains(&kind.as_str()),
            "{kind}"
        );
        steps += 1;
        assert!(steps < 10_000, "the refiner ends");
    }
    assert!(r.mesh().min_angle() >= 20.0);
}

/// The bindings against the crate, both compiled to wasm; the package against native code is
/// tests/optimize.test.mjs (a fixture written natively).
#[wasm_bindgen_test]
fn smoothing_in_wasm_is_the_native_smoothing() {
    let (v, s, h) = square_with_hole();
    let native = crustmesh::ruppert::refine(
        &crustmesh::Pslg::new(v.clone(), s.clone()).with_holes(h.clone()),
        &crustmesh::ruppert::RefineOptions { min_angle: 28.0, max_area: 0.05, ..Default::default() },
    )
    .unwrap();
    let js_triangles: Vec<u32> = native.triangles.chunks_exact(3).flat_map(|t| [t[0], t[2], t[1]]).collect();
    let options = js_sys::Object::new();
    js_sys::Reflect::set(&options, &"iterations".into(), &15.0.into()).unwrap();
    for (name, f) in
        [("lloyd", raw::lloyd as fn(&[f64], &[u32], &[u32], &[u32], &[f64], JsValue) -> _), ("odt", raw::odt)]
    {
        let mut r =
            f(&native.vertices, &js_triangles, &native.segments, &native.segment_sources, &[], options.clone().into())
                .map_err(message)
                .unwrap();
        let mut m = r.mesh().unwrap();
        let o = crustmesh::smoothing::SmoothOptions { iterations: 15, ..Default::default() };
        let (expected, history) =
            if name == "lloyd" { crustmesh::lloyd::lloyd(&native, &o) } else { crustmesh::odt::odt(&native, &o) }
                .unwrap();
        assert_eq!(m.vertices(), expected.vertices, "{name}: the same positions, bit for bit");
        let flipped: Vec<u32> = expected.triangles.chunks_exact(3).flat_map(|t| [t[0], t[2], t[1]]).collect();
        assert_eq!(m.triangles(), flipped, "{name}: the same triangles in Delaunator's order");
        assert_eq!(r.take_energy(), history.energy, "{name}: the same energies");
    }
    // Bad input: a clockwise (y up) triangle is not Delaunator's order; the error says so.
    let e = raw::lloyd(&[0.0, 0.0, 1.0, 0.0, 0.0, 1.0], &[0, 1, 2], &[], &[], &[], JsValue::UNDEFINED)
        .map(|_| ())
        .map_err(message)
        .unwrap_err();
    assert!(e.contains("Delaunator's order"), "{e}");
}

#[wasm_bindgen_test]
fn polyhedra_and_their_measures_cross_as_typed_arrays() {
    let mut cube = raw::polyhedron("cube", &[1.0]).map_err(message).unwrap();
    assert_eq!(cube.volume(), 1.0);
    let (v, t) = (cube.vertices(), cube.triangles());
    assert_eq!((v.len(), t.len()), (24, 36));
    assert_eq!(raw::sharp_edges(&v, &t, 180.0).map_err(message).unwrap().len(), 24, "12 edges, no diagonal");
    let e = raw::polyhedron("cube", &[-1.0]).map(|_| ()).map_err(message).unwrap_err();
    assert!(e.contains("params.size"), "{e}");
    let e = raw::polyhedron("torus", &[1.0]).map(|_| ()).map_err(message).unwrap_err();
    assert!(e.contains("1 values for torus"), "{e}");
    let mut m = raw::mesh3d(&v, &t, JsValue::UNDEFINED, None).map_err(|_| "mesh3d failed").unwrap();
    let (vertices, tets) = (m.vertices(), m.tetrahedra());
    let kinds = m.feature_kinds();
    assert_eq!(kinds.len(), vertices.len() / 3);
    assert_eq!(m.feature_indices().len(), kinds.len());
    assert!(kinds[..8].iter().all(|&k| k == 0), "the cube's corners");
    assert_eq!(m.edges().len(), 24);
    assert!(m.subsegments().len() >= 24);
    let mins = raw::min_dihedrals(&vertices, &tets).map_err(message).unwrap();
    assert_eq!(mins, crustmesh::mesh3d::quality::min_dihedrals(&vertices, &tets));
    let e = raw::min_dihedrals(&vertices, &[0, 1, 2, 99_999]).map(|_| ()).map_err(message).unwrap_err();
    assert!(e.contains("tetrahedra: vertex id 99999 at index 3 is out of range"), "{e}");
    assert_eq!(raw::colormap("viridis", &[0.0, 1.0], 1.0).map_err(message).unwrap(), [0x440154ff, 0xfde725ff]);
    assert_eq!(raw::dot_sign(0.0, 0.0, 2.0, 0.0, 1.0, 0.5), -1.0);
}
