//! The 2D Delaunay triangulation: Delaunator's fixtures and random point sets, checked exactly.

mod common;

use common::{fixtures, hull_area_exact, incircle_exact, orient_exact, Big, Rng};
use crustmesh::check::check_triangulation;
use crustmesh::delaunay::{next_halfedge, triangulate_oriented, EMPTY};
use crustmesh::{triangulate, Orientation, Triangulation};

/// Everything the issue asks of a triangulation, with the big-integer oracle (independent of the
/// crate's own predicates) for orientation, the empty-circumcircle property and the areas.
fn assert_exact(name: &str, coords: &[f64], t: &Triangulation) {
    check_triangulation(coords, t).unwrap_or_else(|e| panic!("{name}: {e}"));
    let sign = if t.orientation() == Orientation::CounterClockwise { 1 } else { -1 };
    let mut sum = Big::zero();
    for tri in t.triangles.chunks_exact(3) {
        let o = orient_exact(coords, tri[0], tri[1], tri[2]);
        assert_eq!(o.signum(), sign, "{name}: triangle {tri:?} orientation");
        sum = sum.add(&o);
    }
    if !t.is_empty() {
        assert_eq!(sum, hull_area_exact(coords, &t.hull), "{name}: hull area = sum of triangle areas");
    }
    for e in 0..t.halfedges.len() {
        let o = t.halfedges[e];
        if o == EMPTY || (o as usize) < e {
            continue;
        }
        let tri = &t.triangles[3 * (e / 3)..3 * (e / 3) + 3];
        let far = t.triangles[next_halfedge(next_halfedge(o as usize))];
        assert!(incircle_exact(coords, tri[0], tri[1], tri[2], far) * sign <= 0, "{name}: edge {e} is not Delaunay");
    }
}

#[test]
fn delaunator_fixtures_are_exactly_delaunay() {
    for (name, coords) in fixtures() {
        let t = triangulate(&coords).unwrap();
        assert_exact(&name, &coords, &t);
        let js = triangulate_oriented(&coords, Orientation::Clockwise).unwrap();
        assert_exact(&name, &coords, &js);
        let mut flipped = t.clone();
        flipped.reverse_orientation();
        assert_eq!(flipped, js, "{name}: reverse_orientation gives the layout built directly");
    }
}

fn uniform(n: usize, rng: &mut Rng) -> Vec<f64> {
    (0..2 * n).map(|_| rng.next_f64() * 100.0).collect()
}

#[test]
fn random_sets_including_degenerate_ones() {
    let mut rng = Rng(42);
    let mut cases: Vec<(String, Vec<f64>)> = Vec::new();
    for n in [3, 4, 5, 7, 10, 50, 300, 5000] {
        cases.push((format!("uniform {n}"), uniform(n, &mut rng)));
    }
    // Grids: many cocircular quadruples.
    for side in [2, 3, 10, 40] {
        cases.push((
            format!("grid {side}"),
            (0..side * side).flat_map(|i| [(i % side) as f64, (i / side) as f64]).collect(),
        ));
    }
    // All points on one circle (exactly representable: a 3-4-5 family), plus the centre.
    let circle: Vec<f64> = [
        (5.0, 0.0),
        (4.0, 3.0),
        (3.0, 4.0),
        (0.0, 5.0),
        (-3.0, 4.0),
        (-4.0, 3.0),
        (-5.0, 0.0),
        (-4.0, -3.0),
        (-3.0, -4.0),
        (0.0, -5.0),
        (3.0, -4.0),
        (4.0, -3.0),
    ]
    .iter()
    .flat_map(|&(x, y)| [x, y])
    .collect();
    cases.push(("cocircular".into(), circle.clone()));
    cases.push(("cocircular + centre".into(), [circle, vec![0.0, 0.0]].concat()));
    // Duplicates and near-duplicates (2^-50 apart), many collinear points on the hull.
    let mut dup = uniform(200, &mut rng);
    for k in 0..100 {
        let i = rng.below(200);
        dup.extend_from_slice(&[dup[2 * i], dup[2 * i + 1]]);
        if k % 3 == 0 {
            dup.extend_from_slice(&[dup[2 * i] + dup[2 * i] * 2f64.powi(-50), dup[2 * i + 1]]);
        }
    }
    cases.push(("duplicates".into(), dup));
    let mut hull_line: Vec<f64> = (0..50).flat_map(|i| [i as f64, 0.0]).collect();
    hull_line
        .extend(uniform(100, &mut rng).iter().enumerate().map(|(k, v)| if k % 2 == 1 { v + 1.0 } else { v / 2.0 }));
    cases.push(("collinear hull edge".into(), hull_line));
    for (name, coords) in cases {
        let t = triangulate(&coords).unwrap();
        assert!(!t.is_empty(), "{name}");
        assert_exact(&name, &coords, &t);
        assert_eq!(triangulate(&coords).unwrap(), t, "{name}: deterministic");
    }
}

#[test]
fn duplicates_use_the_smallest_index() {
    let coords = [1.0, 1.0, 0.0, 0.0, 1.0, 0.0, 0.0, 0.0, 0.0, 1.0, 1.0, 1.0, 0.0, 0.0];
    let t = triangulate(&coords).unwrap();
    let mut used: Vec<u32> = t.triangles.clone();
    used.sort();
    used.dedup();
    assert_eq!(used, vec![0, 1, 2, 4]);
}

#[test]
fn triangle_free_input_lists_the_line_like_delaunator() {
    assert_eq!(triangulate(&[]).unwrap().hull, Vec::<u32>::new());
    assert_eq!(triangulate(&[3.0, 4.0]).unwrap().hull, vec![0]);
    assert_eq!(triangulate(&[3.0, 4.0, 1.0, 2.0]).unwrap().hull, vec![1, 0]);
    assert_eq!(triangulate(&[1.0, 1.0, 1.0, 1.0]).unwrap().hull, vec![0]);
    // Sorted by the x offset from point 0 (the y offset for a vertical line), duplicates once.
    let t = triangulate(&[2.0, 1.0, 0.0, 0.0, 4.0, 2.0, 6.0, 3.0, -2.0, -1.0, 4.0, 2.0]).unwrap();
    assert!(t.is_empty());
    assert_eq!(t.hull, vec![4, 1, 0, 2, 3]);
    let t = triangulate(&[5.0, 3.0, 5.0, -1.0, 5.0, 7.0]).unwrap();
    assert_eq!(t.hull, vec![1, 0, 2]);
}

#[test]
fn bad_input_is_an_error_not_a_panic() {
    use crustmesh::Error;
    assert!(matches!(triangulate(&[0.0, 1.0, 2.0]), Err(Error::OddLength { len: 3, .. })));
    assert!(matches!(triangulate(&[0.0, 1.0, f64::NAN, 0.0]), Err(Error::NonFinite { index: 2, .. })));
    assert!(matches!(triangulate(&[0.0, 1.0, 0.0, f64::NEG_INFINITY]), Err(Error::NonFinite { index: 3, .. })));
    assert!(matches!(triangulate(&[0.0, 1e61, 0.0, 0.0]), Err(Error::OutOfRange { index: 1, .. })));
    assert!(matches!(triangulate(&[0.0, 0.0, 1e-44, 0.0]), Err(Error::OutOfRange { index: 2, .. })));
    // The extremes of the range are fine.
    let big = crustmesh::predicates::MAX_COORDINATE;
    assert_exact(
        "extremes",
        &[0.0, 0.0, big, 0.0, 0.0, big, big / 3.0, big / 7.0],
        &triangulate(&[0.0, 0.0, big, 0.0, 0.0, big, big / 3.0, big / 7.0]).unwrap(),
    );
    let small = crustmesh::predicates::MIN_COORDINATE;
    let tiny = [small, small, 2.0 * small, small, small, 3.0 * small, 5.0 * small, 4.0 * small];
    assert_exact("tiny", &tiny, &triangulate(&tiny).unwrap());
}

/// The checker must fail on broken triangulations, or passing it means nothing.
#[test]
fn the_checker_catches_broken_triangulations() {
    let coords = [0.0, 0.0, 4.0, 0.0, 4.0, 3.0, 0.0, 3.0, 1.0, 1.0];
    let good = triangulate(&coords).unwrap();
    check_triangulation(&coords, &good).unwrap();

    let mut wrong_orientation = good.clone();
    let e = wrong_orientation.triangles.len() - 1;
    wrong_orientation.triangles.swap(e, e - 1);
    assert!(check_triangulation(&coords, &wrong_orientation).is_err());

    let mut asymmetric = good.clone();
    let inner = asymmetric.halfedges.iter().position(|&h| h != EMPTY).unwrap();
    asymmetric.halfedges[inner] = EMPTY;
    assert!(check_triangulation(&coords, &asymmetric).is_err());

    // Flip a diagonal of the square without the inner point: a non-Delaunay edge.
    let square = [0.0, 0.0, 4.0, 0.0, 4.1, 3.0, 0.0, 3.0];
    let t = triangulate(&square).unwrap();
    check_triangulation(&square, &t).unwrap();
    let (a, b) = (t.triangles[0..3].to_vec(), t.triangles[3..6].to_vec());
    let shared: Vec<u32> = a.iter().copied().filter(|v| b.contains(v)).collect();
    let lone_a = *a.iter().find(|v| !shared.contains(v)).unwrap();
    let lone_b = *b.iter().find(|v| !shared.contains(v)).unwrap();
    let flipped = [lone_a, lone_b, shared[0], lone_b, lone_a, shared[1]];
    let mut fixed = Vec::new();
    for tri in flipped.chunks(3) {
        let p = |i: u32| [square[2 * i as usize], square[2 * i as usize + 1]];
        if crustmesh::predicates::orient2d(p(tri[0]), p(tri[1]), p(tri[2])) > 0.0 {
            fixed.extend_from_slice(tri);
        } else {
            fixed.extend_from_slice(&[tri[0], tri[2], tri[1]]);
        }
    }
    let bad = Triangulation::from_triangles(4, fixed, Orientation::CounterClockwise).unwrap();
    let err = check_triangulation(&square, &bad).unwrap_err();
    assert!(err.contains("not Delaunay"), "{err}");

    let mut missing = good.clone();
    missing.hull.pop();
    assert!(check_triangulation(&coords, &missing).is_err());
}

#[test]
fn from_triangles_rebuilds_halfedges_and_hull() {
    let mut rng = Rng(7);
    let coords = uniform(400, &mut rng);
    let t = triangulate(&coords).unwrap();
    let rebuilt = Triangulation::from_triangles(400, t.triangles.clone(), Orientation::CounterClockwise).unwrap();
    assert_eq!(rebuilt.halfedges, t.halfedges);
    assert_eq!(rebuilt.hull.len(), t.hull.len());
    let start = t.hull.iter().position(|&v| v == rebuilt.hull[0]).unwrap();
    let rotated: Vec<u32> = (0..t.hull.len()).map(|k| t.hull[(start + k) % t.hull.len()]).collect();
    assert_eq!(rebuilt.hull, rotated);
    assert!(Triangulation::from_triangles(3, vec![0, 1, 2, 0, 1, 2], Orientation::CounterClockwise).is_err());
    assert!(Triangulation::from_triangles(3, vec![0, 1, 5], Orientation::CounterClockwise).is_err());
}

#[test]
fn find_and_neighbors_agree_with_brute_force() {
    let mut rng = Rng(11);
    let coords = uniform(2000, &mut rng);
    let t = triangulate(&coords).unwrap();
    let mut start = 0;
    for _ in 0..500 {
        let (x, y) = (rng.next_f64() * 120.0 - 10.0, rng.next_f64() * 120.0 - 10.0);
        let d = |i: usize| (coords[2 * i] - x).powi(2) + (coords[2 * i + 1] - y).powi(2);
        let best = (0..2000).map(d).fold(f64::INFINITY, f64::min);
        let found = t.find(&coords, x, y, start).unwrap();
        assert_eq!(d(found), best);
        start = found;
    }
    assert_eq!(t.find(&coords, f64::NAN, 0.0, 0), None);
    let (offsets, list) = t.neighbors(2000);
    for i in 0..2000 {
        let mine: std::collections::BTreeSet<u32> =
            list[offsets[i] as usize..offsets[i + 1] as usize].iter().copied().collect();
        let mut expected = std::collections::BTreeSet::new();
        for e in 0..t.triangles.len() {
            let (a, b) = (t.triangles[e], t.triangles[next_halfedge(e)]);
            if a as usize == i {
                expected.insert(b);
            }
            if b as usize == i {
                expected.insert(a);
            }
        }
        assert_eq!(mine, expected, "neighbours of {i}");
        assert_eq!(offsets[i + 1] - offsets[i], expected.len() as u32, "no neighbour twice");
    }
}
