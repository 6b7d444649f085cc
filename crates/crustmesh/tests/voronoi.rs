//! Voronoi cells: true cells (every corner as close to its site as to any other point), convex,
//! tiling the box, on the fixtures and on degenerate sets.

mod common;

use common::{fixtures, Rng};
use crustmesh::geometry::polygon_area;
use crustmesh::{triangulate, voronoi, Error};

/// Corners are floating-point constructions; this fraction of the box diagonal bounds their error.
const CORNER_TOLERANCE: f64 = 1e-9;

fn bounds_of(coords: &[f64]) -> [f64; 4] {
    let (mut b0, mut b1, mut b2, mut b3) = (f64::INFINITY, f64::INFINITY, f64::NEG_INFINITY, f64::NEG_INFINITY);
    for p in coords.chunks_exact(2) {
        b0 = b0.min(p[0]);
        b1 = b1.min(p[1]);
        b2 = b2.max(p[0]);
        b3 = b3.max(p[1]);
    }
    let pad = 0.1 * (b2 - b0).max(b3 - b1).max(1.0);
    [b0 - pad, b1 - pad, b2 + pad, b3 + pad]
}

fn check_cells(name: &str, coords: &[f64], bounds: [f64; 4]) {
    let t = triangulate(coords).unwrap();
    let v = voronoi(coords, &t, bounds).unwrap();
    let [x0, y0, x1, y1] = bounds;
    let diagonal = (x1 - x0).hypot(y1 - y0);
    let n = coords.len() / 2;
    let mut total = 0.0;
    for i in 0..n {
        let cell = v.cell(i);
        if cell.is_empty() {
            continue;
        }
        let area = polygon_area(&cell);
        assert!(area >= 0.0, "{name}: cell {i} counter-clockwise");
        total += area;
        for c in &cell {
            let own = (coords[2 * i] - c[0]).hypot(coords[2 * i + 1] - c[1]);
            let nearest =
                (0..n).map(|j| (coords[2 * j] - c[0]).hypot(coords[2 * j + 1] - c[1])).fold(f64::INFINITY, f64::min);
            assert!(own - nearest <= CORNER_TOLERANCE * diagonal, "{name}: cell {i} has a corner nearer another point");
            assert!(c[0] >= x0 && c[0] <= x1 && c[1] >= y0 && c[1] <= y1, "{name}: cell {i} leaves the box");
        }
    }
    let box_area = (x1 - x0) * (y1 - y0);
    assert!((total - box_area).abs() <= 1e-12 * box_area, "{name}: cells tile the box ({total} vs {box_area})");
}

#[test]
fn fixture_cells_are_true_and_tile_the_box() {
    for (name, coords) in fixtures() {
        check_cells(&name, &coords, bounds_of(&coords));
    }
}

#[test]
fn degenerate_sets() {
    check_cells("one point", &[1.0, 2.0], [0.0, 0.0, 4.0, 4.0]);
    check_cells("two points", &[1.0, 2.0, 3.0, 3.0], [0.0, 0.0, 4.0, 4.0]);
    check_cells("collinear", &[0.0, 0.0, 1.0, 1.0, 3.0, 3.0, 2.0, 2.0], [-1.0, -1.0, 4.0, 4.0]);
    check_cells("duplicates", &[0.0, 0.0, 1.0, 0.0, 0.0, 1.0, 1.0, 0.0], [-1.0, -1.0, 2.0, 2.0]);
    let grid: Vec<f64> = (0..100).flat_map(|i| [(i % 10) as f64, (i / 10) as f64]).collect();
    check_cells("grid", &grid, [-0.5, -0.5, 9.5, 9.5]);
    let mut rng = Rng(3);
    let pts: Vec<f64> = (0..600).map(|_| rng.next_f64() * 10.0).collect();
    check_cells("points outside the box", &pts, [2.0, 2.0, 8.0, 8.0]);
}

#[test]
fn bad_bounds_are_errors() {
    let coords = [0.0, 0.0, 1.0, 0.0, 0.0, 1.0];
    let t = triangulate(&coords).unwrap();
    assert!(matches!(voronoi(&coords, &t, [1.0, 0.0, 0.0, 1.0]), Err(Error::InvalidBounds { .. })));
    assert!(matches!(voronoi(&coords, &t, [0.0, 0.0, f64::NAN, 1.0]), Err(Error::InvalidBounds { .. })));
}
