//! `triangulate` (exact checker on Ok, a message on Err) and `voronoi` (convex cells inside the box
//! whose areas add up to the box's).
#![no_main]
use crustmesh::Orientation;
use crustmesh_fuzz::Bytes;
use libfuzzer_sys::fuzz_target;

fuzz_target!(|data: &[u8]| {
    let mut b = Bytes::new(data);
    let margin = b.u8();
    let coords = b.points(300);
    let t = match crustmesh::triangulate(&coords) {
        Ok(t) => t,
        Err(e) => {
            assert!(!e.to_string().is_empty(), "empty error message");
            return;
        }
    };
    if let Err(e) = crustmesh::check::check_triangulation(&coords, &t) {
        panic!("check_triangulation: {e}\ncoords: {coords:?}\ntriangles: {:?}", t.triangles);
    }
    if t.is_empty() {
        return;
    }
    // The box: the points' bounding box, grown (or shrunk: some points outside) by the margin.
    let (mut lo, mut hi) = ([f64::INFINITY; 2], [f64::NEG_INFINITY; 2]);
    for p in coords.chunks_exact(2) {
        for k in 0..2 {
            lo[k] = lo[k].min(p[k]);
            hi[k] = hi[k].max(p[k]);
        }
    }
    let f = (margin % 8) as f64 / 4.0 - 0.25; // -0.25 ..= 1.5
    let (w, h) = (hi[0] - lo[0], hi[1] - lo[1]);
    let bounds = [lo[0] - f * w, lo[1] - f * h, hi[0] + f * w, hi[1] + f * h];
    let box_area = (bounds[2] - bounds[0]) * (bounds[3] - bounds[1]);
    let v = match crustmesh::voronoi(&coords, &t, bounds) {
        Ok(v) => v,
        Err(e) => {
            // Only bounds that are not finite or not ordered are an error.
            assert!(!bounds.iter().all(|x| x.is_finite()), "voronoi refused finite bounds {bounds:?}: {e}");
            return;
        }
    };
    assert_eq!(v.len(), coords.len() / 2);
    if !(box_area.is_finite() && box_area > 0.0) {
        return;
    }
    // Only well-scaled boxes: corner rounding is relative to the coordinates' magnitude.
    let diag2 = (bounds[2] - bounds[0]).powi(2) + (bounds[3] - bounds[1]).powi(2);
    if !diag2.is_finite() || diag2 < 1e-200 {
        return;
    }
    let tol = 1e-9 * diag2.sqrt();
    let sign = if v.orientation() == Orientation::Clockwise { -1.0 } else { 1.0 };
    // Shoelace relative to the box's corner (no cancellation against the origin).
    let area = |cell: &[[f64; 2]]| {
        let m = cell.len();
        let mut twice = 0.0;
        for k in 0..m {
            let (p, q) = (cell[k], cell[(k + 1) % m]);
            let (px, py, qx, qy) = (p[0] - bounds[0], p[1] - bounds[1], q[0] - bounds[0], q[1] - bounds[1]);
            twice += px * qy - qx * py;
        }
        0.5 * twice * sign
    };
    let mut total = 0.0;
    for i in 0..v.len() {
        let cell = v.cell(i);
        for c in &cell {
            assert!(
                c[0] >= bounds[0] - tol
                    && c[0] <= bounds[2] + tol
                    && c[1] >= bounds[1] - tol
                    && c[1] <= bounds[3] + tol,
                "cell {i} corner {c:?} outside the box {bounds:?}\ncoords: {coords:?}"
            );
        }
        let m = cell.len();
        for k in 0..m {
            let (a, p, q) = (cell[k], cell[(k + 1) % m], cell[(k + 2) % m]);
            let cross = sign * ((p[0] - a[0]) * (q[1] - p[1]) - (p[1] - a[1]) * (q[0] - p[0]));
            assert!(
                cross >= -1e-9 * diag2,
                "cell {i} is not convex at corner {}: {cell:?}\ncoords: {coords:?}",
                (k + 1) % m
            );
        }
        let a = area(&cell);
        assert!(a >= -1e-9 * box_area, "cell {i} has negative area {a}: {cell:?}");
        total += a;
    }
    // Cell corners are rounded constructions: each may move by an ulp of the coordinates, which
    // changes a cell's area by up to an ulp times its perimeter. Beside 1e-9 of the box's area,
    // allow that for every cell (it matters only for boxes a few ulps wide, where the corners can
    // only be the box's own: F15).
    let scale = bounds.iter().fold(0.0f64, |m, x| m.max(x.abs()));
    let rounding = 4.0 * f64::EPSILON * scale * 2.0 * ((bounds[2] - bounds[0]) + (bounds[3] - bounds[1]));
    assert!(
        (total - box_area).abs() <= 1e-9 * box_area + rounding * v.len() as f64,
        "cells' areas add up to {total}, the box's is {box_area}\ncoords: {coords:?}\nbounds: {bounds:?}"
    );
});
