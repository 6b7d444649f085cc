//! Structured meshes (grid, deformed grid, advancing front, quadtree) on a square, an L-shape, a
//! 64-sided disk and a square with a hole: exact validity, coverage, boundary recovery, edge lengths,
//! angles, the quadtree's balance, the front's replay, and bad input.

use crustmesh::check::check_mesh;
use crustmesh::predicates::orient2d;
use crustmesh::structured::{
    advancing_front_steps, front_after, quadtree_cells, structured_mesh, Apex, StructuredKind, StructuredOptions,
};
use crustmesh::{Mesh2D, Pslg};
use std::collections::{HashMap, HashSet};

const KINDS: [StructuredKind; 4] =
    [StructuredKind::Grid, StructuredKind::DeformedGrid, StructuredKind::AdvancingFront, StructuredKind::Quadtree];

fn square() -> Pslg {
    Pslg::polygon(&[0.0, 0.0, 1.0, 0.0, 1.0, 1.0, 0.0, 1.0], &[]).unwrap()
}

fn l_shape() -> Pslg {
    Pslg::polygon(&[0.0, 0.0, 2.0, 0.0, 2.0, 1.0, 1.0, 1.0, 1.0, 2.0, 0.0, 2.0], &[]).unwrap()
}

fn disk() -> Pslg {
    let coords: Vec<f64> = (0..64)
        .flat_map(|k| {
            let t = std::f64::consts::TAU * k as f64 / 64.0;
            [t.cos(), t.sin()]
        })
        .collect();
    Pslg::polygon(&coords, &[]).unwrap()
}

/// A 4 x 4 square with a 1.6 x 1.2 rectangular hole, the hole ring given clockwise.
fn holed() -> Pslg {
    let coords = [0.0, 0.0, 4.0, 0.0, 4.0, 4.0, 0.0, 4.0, 1.2, 1.4, 1.2, 2.6, 2.8, 2.6, 2.8, 1.4];
    Pslg::polygon(&coords, &[4]).unwrap()
}

fn polygon_area(pslg: &Pslg) -> f64 {
    // Rings oriented either way: sum |area| of the outer minus the holes (here: first ring outer).
    let v = &pslg.vertices;
    // Relative to the first vertex: far from the origin the shoelace would cancel.
    let p = |i: u32| [v[2 * i as usize] - v[0], v[2 * i as usize + 1] - v[1]];
    let mut rings: Vec<f64> = Vec::new();
    let mut twice = 0.0;
    let mut first = pslg.segments[0];
    for s in pslg.segments.chunks_exact(2) {
        let (a, b) = (p(s[0]), p(s[1]));
        twice += a[0] * b[1] - b[0] * a[1];
        if s[1] == first {
            rings.push(twice.abs() / 2.0);
            twice = 0.0;
            first = u32::MAX;
        } else if first == u32::MAX {
            first = s[0];
        }
    }
    rings[0] - rings[1..].iter().sum::<f64>()
}

fn length(mesh: &Mesh2D, a: u32, b: u32) -> f64 {
    let (p, q) = (mesh.vertex(a), mesh.vertex(b));
    (p[0] - q[0]).hypot(p[1] - q[1])
}

/// What every structured mesh that fits the shape must satisfy, checked exactly where it can be:
/// triangles counter-clockwise (exact), every directed edge used once and every undirected edge by at
/// most two triangles, the edges used once are exactly the mesh segments (directed, domain on the
/// left), each mesh segment lies on the input segment its source names, each input segment is covered
/// by its mesh segments (lengths add up), every ring vertex is a mesh vertex, and the area is the
/// polygon's to 1e-9 relative.
fn check_fits(pslg: &Pslg, mesh: &Mesh2D) -> Result<(), String> {
    let mut directed = HashSet::new();
    for (t, c) in mesh.triangles.chunks_exact(3).enumerate() {
        if orient2d(mesh.vertex(c[0]), mesh.vertex(c[1]), mesh.vertex(c[2])) <= 0.0 {
            return Err(format!("triangle {t} {c:?} is not counter-clockwise"));
        }
        for k in 0..3 {
            if !directed.insert((c[k], c[(k + 1) % 3])) {
                return Err(format!("edge {}-{} used twice in one direction", c[k], c[(k + 1) % 3]));
            }
        }
    }
    let boundary: HashSet<(u32, u32)> =
        directed.iter().copied().filter(|&(a, b)| !directed.contains(&(b, a))).collect();
    let segments: HashSet<(u32, u32)> = mesh.segments.chunks_exact(2).map(|s| (s[0], s[1])).collect();
    if boundary != segments {
        return Err(format!(
            "boundary edges ({}) and segments ({}) differ, e.g. {:?}",
            boundary.len(),
            segments.len(),
            boundary.symmetric_difference(&segments).next()
        ));
    }
    let v = &pslg.vertices;
    let p = |i: u32| [v[2 * i as usize], v[2 * i as usize + 1]];
    let mut covered: HashMap<u32, f64> = HashMap::new();
    for (k, s) in mesh.segments.chunks_exact(2).enumerate() {
        let source = mesh.segment_sources[k];
        let input = &pslg.segments[2 * source as usize..2 * source as usize + 2];
        let (a, b) = (p(input[0]), p(input[1]));
        let len = (b[0] - a[0]).hypot(b[1] - a[1]);
        for &w in s {
            let q = mesh.vertex(w);
            let off = ((b[0] - a[0]) * (q[1] - a[1]) - (b[1] - a[1]) * (q[0] - a[0])).abs() / len;
            if off > 1e-9 * len {
                return Err(format!("segment {k} vertex {w} is {off} off its input segment {source}"));
            }
        }
        *covered.entry(source).or_default() += length(mesh, s[0], s[1]);
    }
    for (k, s) in pslg.segments.chunks_exact(2).enumerate() {
        let (a, b) = (p(s[0]), p(s[1]));
        let len = (b[0] - a[0]).hypot(b[1] - a[1]);
        let c = covered.get(&(k as u32)).copied().unwrap_or(0.0);
        if (c - len).abs() > 1e-9 * len {
            return Err(format!("input segment {k} of length {len} is covered by {c}"));
        }
        for w in s {
            if mesh.vertex(*w) != p(*w) || !mesh.triangles.contains(w) {
                return Err(format!("ring vertex {w} is not a mesh vertex with its input id"));
            }
        }
    }
    let (area, expected) = (mesh.area(), polygon_area(pslg));
    if (area - expected).abs() > 1e-9 * expected {
        return Err(format!("area {area}, polygon area {expected}"));
    }
    Ok(())
}

fn edge_range(mesh: &Mesh2D) -> (f64, f64) {
    let mut range = (f64::INFINITY, 0.0f64);
    for t in mesh.triangles.chunks_exact(3) {
        for k in 0..3 {
            let l = length(mesh, t[k], t[(k + 1) % 3]);
            range = (range.0.min(l), range.1.max(l));
        }
    }
    range
}

fn options(size: f64) -> StructuredOptions {
    StructuredOptions { size, ..Default::default() }
}

fn inside_polygon(pslg: &Pslg, q: [f64; 2]) -> bool {
    let v = &pslg.vertices;
    let p = |i: u32| [v[2 * i as usize], v[2 * i as usize + 1]];
    let mut inside = false;
    for s in pslg.segments.chunks_exact(2) {
        let (mut a, mut b) = (p(s[0]), p(s[1]));
        if a[1] > b[1] {
            std::mem::swap(&mut a, &mut b);
        }
        if a[1] <= q[1] && q[1] < b[1] && orient2d(a, b, q) > 0.0 {
            inside = !inside;
        }
    }
    inside
}

#[test]
fn meshes_that_fit_the_shape_are_valid_and_cover_it() {
    let h = 0.1;
    let cases: Vec<(&str, Pslg, Vec<StructuredKind>)> = vec![
        (
            "square",
            square(),
            vec![StructuredKind::DeformedGrid, StructuredKind::AdvancingFront, StructuredKind::Quadtree],
        ),
        ("L", l_shape(), vec![StructuredKind::AdvancingFront, StructuredKind::Quadtree]),
        ("disk", disk(), vec![StructuredKind::DeformedGrid, StructuredKind::AdvancingFront, StructuredKind::Quadtree]),
        ("holed", holed(), vec![StructuredKind::AdvancingFront, StructuredKind::Quadtree]),
    ];
    for (name, shape, kinds) in cases {
        for kind in kinds {
            let mesh = structured_mesh(&shape, kind, &options(h)).unwrap();
            check_fits(&shape, &mesh).unwrap_or_else(|e| panic!("{name} {kind:?}: {e}"));
            assert_eq!(mesh.triangle_attributes.len(), mesh.len());
            assert_eq!(mesh.segments.len(), 2 * mesh.segment_sources.len());
            assert_eq!(
                mesh.stats.steiner_points,
                mesh.vertices.len() / 2 - shape.vertices.len() / 2,
                "{name} {kind:?}"
            );
            if kind == StructuredKind::Quadtree {
                // Constrained Delaunay as well: the full exact mesh checker passes.
                check_mesh(&shape, &mesh).unwrap_or_else(|e| panic!("{name} quadtree: {e}"));
            }
        }
    }
}

#[test]
fn edge_lengths_follow_the_size() {
    // Measured: grid 1..1.414 h; deformed 0.213..1.9 h on the disk (its corners squeeze the
    // cells), 1..1.414 h on the square; front 0.70..1.68 h; quadtree 0.27..3.6 h (graded cells).
    let h = 0.1;
    let bounds = |kind| match kind {
        StructuredKind::Grid => (0.99, 1.42),
        StructuredKind::DeformedGrid => (0.2, 3.0),
        StructuredKind::AdvancingFront => (0.3, 3.0),
        StructuredKind::Quadtree => (0.25, 8.0 * std::f64::consts::SQRT_2),
    };
    for (name, shape) in [("square", square()), ("disk", disk())] {
        for kind in KINDS {
            let mesh = structured_mesh(&shape, kind, &options(h)).unwrap();
            let (lo, hi) = edge_range(&mesh);
            let (a, b) = bounds(kind);
            assert!(lo >= a * h && hi <= b * h, "{name} {kind:?}: edges {lo}..{hi}, expected {a}h..{b}h");
        }
    }
}

#[test]
fn advancing_front_angles() {
    // Measured with the default constants over h in {0.07, 0.1, 0.14}: square >= 26.0 degrees,
    // disk >= 22.5; the holed square (h = 0.25) 27.3, the L-shape 20.5.
    for f in [0.7, 1.0, 1.4] {
        let square_mesh = structured_mesh(&square(), StructuredKind::AdvancingFront, &options(0.1 * f)).unwrap();
        assert!(square_mesh.stats.min_angle >= 25.0, "square, h = {}: {}", 0.1 * f, square_mesh.stats.min_angle);
        let disk_mesh = structured_mesh(&disk(), StructuredKind::AdvancingFront, &options(0.1 * f)).unwrap();
        assert!(disk_mesh.stats.min_angle >= 22.0, "disk, h = {}: {}", 0.1 * f, disk_mesh.stats.min_angle);
        assert!(square_mesh.stats.max_angle <= 120.0 && disk_mesh.stats.max_angle <= 130.0);
    }
    let l = structured_mesh(&l_shape(), StructuredKind::AdvancingFront, &options(0.1)).unwrap();
    assert!(l.stats.min_angle >= 20.0, "L: {}", l.stats.min_angle);
    let holed_mesh = structured_mesh(&holed(), StructuredKind::AdvancingFront, &options(0.25)).unwrap();
    assert!(holed_mesh.stats.min_angle >= 25.0, "holed: {}", holed_mesh.stats.min_angle);
}

#[test]
fn advancing_front_replays_step_by_step() {
    let (mesh, steps) = advancing_front_steps(&holed(), &options(0.25)).unwrap();
    assert_eq!(steps.len(), mesh.len());
    for (k, s) in steps.iter().enumerate() {
        assert_eq!(&mesh.triangles[3 * k..3 * k + 3], &s.triangle);
    }
    assert!(steps.iter().any(|s| s.apex == Apex::New) && steps.iter().any(|s| s.apex == Apex::Existing));
    assert_eq!(front_after(&mesh, &steps, 0), mesh.segments);
    assert!(front_after(&mesh, &steps, steps.len()).is_empty());
    assert!(front_after(&mesh, &steps, usize::MAX).is_empty());
    // Every intermediate front is a set of closed loops (in-degree = out-degree at every vertex),
    // and a step's base edge a -> b is on the front before it.
    for k in (0..steps.len()).step_by(7) {
        let front = front_after(&mesh, &steps, k);
        let mut balance: HashMap<u32, i32> = HashMap::new();
        for e in front.chunks_exact(2) {
            *balance.entry(e[0]).or_default() += 1;
            *balance.entry(e[1]).or_default() -= 1;
        }
        assert!(balance.values().all(|&b| b == 0), "step {k}");
        let t = steps[k].triangle;
        if steps[k].apex != Apex::Closure {
            assert!(front.chunks_exact(2).any(|e| e == [t[0], t[1]]), "step {k}: base not on the front");
        }
    }
}

#[test]
fn deformed_grid_of_the_disk_is_unfolded_and_fits() {
    let mesh = structured_mesh(&disk(), StructuredKind::DeformedGrid, &options(0.05)).unwrap();
    for t in mesh.triangles.chunks_exact(3) {
        assert!(orient2d(mesh.vertex(t[0]), mesh.vertex(t[1]), mesh.vertex(t[2])) > 0.0);
    }
    check_fits(&disk(), &mesh).unwrap();
    // A triangle gets a fourth corner; a slightly non-convex shape still maps.
    let triangle = Pslg::polygon(&[0.0, 0.0, 1.0, 0.0, 0.3, 1.0], &[]).unwrap();
    check_fits(&triangle, &structured_mesh(&triangle, StructuredKind::DeformedGrid, &options(0.1)).unwrap()).unwrap();
    let dented = Pslg::polygon(&[0.0, 0.0, 1.0, 0.0, 1.0, 1.0, 0.5, 0.85, 0.0, 1.0], &[]).unwrap();
    check_fits(&dented, &structured_mesh(&dented, StructuredKind::DeformedGrid, &options(0.1)).unwrap()).unwrap();
    // The L-shape folds the map: a clear error rather than a bad mesh.
    let e = structured_mesh(&l_shape(), StructuredKind::DeformedGrid, &options(0.1)).unwrap_err().to_string();
    assert!(e.starts_with("shape:") && e.contains("folds over"), "{e}");
}

/// Whether the closed box meets the segment ab (exact).
fn box_meets(b: [f64; 4], p: [f64; 2], q: [f64; 2]) -> bool {
    if p[0].max(q[0]) < b[0] || p[0].min(q[0]) > b[2] || p[1].max(q[1]) < b[1] || p[1].min(q[1]) > b[3] {
        return false;
    }
    let o = [[b[0], b[1]], [b[2], b[1]], [b[2], b[3]], [b[0], b[3]]].map(|c| orient2d(p, q, c));
    !(o.iter().all(|&x| x > 0.0) || o.iter().all(|&x| x < 0.0))
}

#[test]
fn quadtree_is_balanced_and_fine_at_the_boundary() {
    for (name, shape, h) in
        [("square", square(), 0.1), ("disk", disk(), 0.05), ("holed", holed(), 0.2), ("L", l_shape(), 0.1)]
    {
        let cells = quadtree_cells(&shape, &options(h)).unwrap();
        let size = |c: &[f64; 4]| c[2] - c[0];
        let v = &shape.vertices;
        let p = |i: u32| [v[2 * i as usize], v[2 * i as usize + 1]];
        let mut largest = 0.0f64;
        for c in &cells {
            let on_boundary = shape.segments.chunks_exact(2).any(|s| box_meets(*c, p(s[0]), p(s[1])));
            if on_boundary {
                assert!(size(c) <= h, "{name}: boundary cell {c:?} larger than h");
            } else if inside_polygon(&shape, [(c[0] + c[2]) / 2.0, (c[1] + c[3]) / 2.0]) {
                largest = largest.max(size(c));
                assert!(size(c) <= 8.0 * h, "{name}: inner cell {c:?} larger than 8h");
            }
        }
        // Leaves sharing a piece of edge differ by at most a factor 2.
        for (i, a) in cells.iter().enumerate() {
            for b in &cells[i + 1..] {
                let overlap_x = a[2].min(b[2]) - a[0].max(b[0]);
                let overlap_y = a[3].min(b[3]) - a[1].max(b[1]);
                let share = (overlap_x > 0.0 && overlap_y == 0.0) || (overlap_y > 0.0 && overlap_x == 0.0);
                if share {
                    let r = size(a) / size(b);
                    assert!((0.5..=2.0).contains(&r), "{name}: neighbours {a:?} and {b:?}");
                }
            }
        }
        // The leaves tile the root square.
        let area: f64 = cells.iter().map(|c| size(c) * (c[3] - c[1])).sum();
        let side = cells.iter().map(|c| c[2]).fold(0.0f64, f64::max)
            - cells.iter().map(|c| c[0]).fold(f64::INFINITY, f64::min);
        assert!((area - side * side).abs() <= 1e-9 * side * side, "{name}");
        if name == "holed" {
            assert!(largest > h, "{name}: the inside should be graded (largest inner cell {largest})");
        }
    }
}

#[test]
fn grid_keeps_no_triangle_in_the_hole() {
    let shape = holed();
    let h = 0.25;
    let mesh = structured_mesh(&shape, StructuredKind::Grid, &options(h)).unwrap();
    assert!(!mesh.is_empty());
    for t in mesh.triangles.chunks_exact(3) {
        let [a, b, c] = [t[0], t[1], t[2]].map(|v| mesh.vertex(v));
        let g = [(a[0] + b[0] + c[0]) / 3.0, (a[1] + b[1] + c[1]) / 3.0];
        assert!(inside_polygon(&shape, g), "centroid {g:?} is not in the domain");
        assert!(!(g[0] > 1.2 && g[0] < 2.8 && g[1] > 1.4 && g[1] < 2.6), "centroid {g:?} in the hole");
        assert!(orient2d(a, b, c) > 0.0);
    }
    assert!(mesh.area() < polygon_area(&shape) + 1.0 && mesh.area() > polygon_area(&shape) - 1.0);
    // The staircase: boundary edges not on an input segment have source u32::MAX; those on one name it.
    assert!(mesh.segment_sources.contains(&u32::MAX));
    assert!(mesh.segment_sources.iter().any(|&s| s != u32::MAX));
    for (k, s) in mesh.segments.chunks_exact(2).enumerate() {
        let src = mesh.segment_sources[k];
        if src != u32::MAX {
            let i = &shape.segments[2 * src as usize..2 * src as usize + 2];
            let v = &shape.vertices;
            let (p, q) =
                ([v[2 * i[0] as usize], v[2 * i[0] as usize + 1]], [v[2 * i[1] as usize], v[2 * i[1] as usize + 1]]);
            assert_eq!(orient2d(p, q, mesh.vertex(s[0])), 0.0);
            assert_eq!(orient2d(p, q, mesh.vertex(s[1])), 0.0);
        }
    }
}

#[test]
fn bad_input_names_the_argument() {
    let message = |r: Result<Mesh2D, crustmesh::Error>| r.unwrap_err().to_string();
    for kind in KINDS {
        let e = message(structured_mesh(&square(), kind, &StructuredOptions { size: 1e-6, ..Default::default() }));
        assert!(e.starts_with("size:") && e.contains("maxTriangles"), "{kind:?}: {e}");
        let e = message(structured_mesh(&square(), kind, &options(f64::NAN)));
        assert!(e.starts_with("size:"), "{e}");
        let e = message(structured_mesh(&square(), kind, &StructuredOptions { size: 0.1, max_triangles: 0 }));
        assert!(e.starts_with("maxTriangles:"), "{e}");
        let nan = Pslg::new(vec![0.0, 0.0, 1.0, f64::NAN, 1.0, 1.0], vec![0, 1, 1, 2, 2, 0]);
        let e = message(structured_mesh(&nan, kind, &options(0.1)));
        assert!(e.starts_with("vertices[3]"), "{e}");
        let open = Pslg::new(vec![0.0, 0.0, 1.0, 0.0, 1.0, 1.0], vec![0, 1, 1, 2]);
        assert!(message(structured_mesh(&open, kind, &options(0.1))).starts_with("shape:"));
        let points = Pslg::new(vec![0.0, 0.0, 1.0, 0.0], vec![]);
        assert!(message(structured_mesh(&points, kind, &options(0.1))).starts_with("shape:"));
        let crossing = Pslg::new(vec![0.0, 0.0, 1.0, 1.0, 1.0, 0.0, 0.0, 1.0], vec![0, 1, 1, 2, 2, 3, 3, 0]);
        assert!(message(structured_mesh(&crossing, kind, &options(0.1))).starts_with("segments:"));
        let seeded = holed().with_holes(vec![0.5, 0.5]);
        assert!(message(structured_mesh(&seeded, kind, &options(0.5))).starts_with("holes:"));
        // Empty in, empty out; automatic size.
        assert!(structured_mesh(&Pslg::default(), kind, &options(0.1)).unwrap().is_empty());
        assert!(!structured_mesh(&square(), kind, &options(0.0)).unwrap().is_empty());
        assert!(!structured_mesh(&square(), kind, &options(-1.0)).unwrap().is_empty());
    }
    let e = message(structured_mesh(&holed(), StructuredKind::DeformedGrid, &options(0.5)));
    assert!(e.starts_with("shape:") && e.contains("without holes"), "{e}");
    assert!(quadtree_cells(&square(), &options(1e-7)).unwrap_err().to_string().starts_with("size:"));
    assert!(advancing_front_steps(&square(), &options(1e-7)).unwrap_err().to_string().starts_with("size:"));
}

#[test]
fn tiny_and_thin_shapes_terminate_with_valid_meshes() {
    // Much larger h than the shape, a thin sliver, coordinates far from the origin.
    let thin = Pslg::polygon(&[0.0, 0.0, 10.0, 0.0, 10.0, 0.05, 0.0, 0.05], &[]).unwrap();
    let far = Pslg::polygon(&[1e9, 1e9, 1e9 + 1.0, 1e9, 1e9 + 1.0, 1e9 + 1.0, 1e9, 1e9 + 1.0], &[]).unwrap();
    for shape in [thin, far, square()] {
        for h in [0.3, 5.0, 0.0] {
            for kind in [StructuredKind::AdvancingFront, StructuredKind::Quadtree, StructuredKind::DeformedGrid] {
                let mesh = structured_mesh(&shape, kind, &options(h)).unwrap();
                check_fits(&shape, &mesh).unwrap_or_else(|e| panic!("{kind:?} h = {h}: {e}"));
            }
            structured_mesh(&shape, StructuredKind::Grid, &options(h)).unwrap();
        }
    }
}
