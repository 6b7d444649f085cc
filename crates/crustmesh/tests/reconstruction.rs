//! The course's reconstruction theorems, as properties over random smooth closed curves (random
//! Fourier shapes, several components, some with narrow necks) sampled by the epsilon-sampler.

mod common;

use common::{random_shapes, Rng, TestShape};
use crustmesh::curve::{Curve, Shape};
use crustmesh::kdtree::KdTree;
use crustmesh::lfs::FeatureSize;
use crustmesh::sampling::{epsilon_sample, epsilon_sample_with, sampling_epsilon_with, Sample, SampleOptions};
use crustmesh::{crust, crust_stages, nn_crust, triangulate, Reconstruction};
use std::collections::BTreeSet;

/// Dense vertices per curve: the polylines the sampler and lfs work on.
const DENSE: usize = 2000;

/// Each sample joined to its two neighbours along its curve: the polygon to recover.
fn ground_truth(s: &Sample) -> BTreeSet<(u32, u32)> {
    let mut truth = BTreeSet::new();
    let n = s.curve.len();
    let mut start = 0;
    while start < n {
        let mut end = start;
        while end < n && s.curve[end] == s.curve[start] {
            end += 1;
        }
        for i in start..end {
            let j = if i + 1 < end { i + 1 } else { start };
            truth.insert(((i as u32).min(j as u32), (i as u32).max(j as u32)));
        }
        start = end;
    }
    truth
}

fn edge_set(r: &Reconstruction) -> BTreeSet<(u32, u32)> {
    r.edges.chunks_exact(2).map(|e| (e[0], e[1])).collect()
}

fn shapes(count: usize, seed: u64) -> Vec<Vec<TestShape>> {
    let mut rng = Rng(seed);
    (0..count).map(|k| random_shapes(&mut rng, k % 3 == 0)).collect()
}

fn drawn(shapes: &[TestShape], n: usize) -> Vec<Curve> {
    shapes.iter().map(|s| s.polyline(n)).collect()
}

fn cases(count: usize, seed: u64) -> Vec<Vec<Curve>> {
    shapes(count, seed).iter().map(|s| drawn(s, DENSE)).collect()
}

/// The largest ratio, over the vertices of `curve` (with lfs `lfs` there), of the distance to the
/// nearest of `points` over lfs: the definition of the achieved epsilon, independently of
/// `sampling_epsilon_with` (a k-d tree over the samples instead of a Delaunay walk).
fn achieved_epsilon(points: &[f64], curve: &Curve, lfs: &[f64]) -> f64 {
    let tree = KdTree::new(points);
    let mut worst: f64 = 0.0;
    for (i, &l) in lfs.iter().enumerate() {
        let x = curve.point(i);
        let j = tree.nearest(x).unwrap().0;
        let d = (points[2 * j] - x[0]).hypot(points[2 * j + 1] - x[1]);
        worst = worst.max(d / l);
    }
    worst
}

#[test]
fn sampler_achieves_what_it_is_asked_without_oversampling() {
    // The achieved epsilon against an lfs reference computed at ten times the density: lfs at the
    // reference vertices once per case, the nearest sample by a k-d tree, the ratio's maximum (the
    // definition), checked once against `sampling_epsilon_with`.
    for (k, shapes) in shapes(6, 11).into_iter().enumerate() {
        let curves = drawn(&shapes, DENSE);
        let reference = drawn(&shapes, 10 * DENSE);
        let (f, f_reference) = (FeatureSize::new(&curves).unwrap(), FeatureSize::new(&reference).unwrap());
        let lfs: Vec<Vec<f64>> = reference.iter().map(|c| f_reference.along(c)).collect();
        for eps in [0.1, 0.25, 0.4, 0.8] {
            let s = epsilon_sample_with(&curves, eps, &SampleOptions::default(), &f).unwrap();
            let achieved =
                reference.iter().zip(&lfs).map(|(c, l)| achieved_epsilon(&s.points, c, l)).fold(0.0, f64::max);
            if eps == 0.25 {
                let by_library = sampling_epsilon_with(&s.points, &reference, &f_reference).unwrap();
                assert!((by_library - achieved).abs() <= 1e-12 * achieved, "case {k}: {by_library} {achieved}");
            }
            assert!(s.complete, "case {k} eps {eps}");
            assert!(achieved <= eps && achieved >= 0.8 * eps, "case {k}: asked {eps}, achieved {achieved}");
        }
    }
}

#[test]
fn crust_is_exact_at_epsilon_one_quarter() {
    for (k, curves) in cases(12, 21).into_iter().enumerate() {
        let f = FeatureSize::new(&curves).unwrap();
        for eps in [0.1, 0.18, 0.25] {
            let s = epsilon_sample_with(&curves, eps, &SampleOptions::default(), &f).unwrap();
            let r = crust(&s.points).unwrap();
            assert_eq!(edge_set(&r), ground_truth(&s), "case {k} eps {eps}: the crust is the polygon");
            assert_eq!(r.curves.len(), curves.len());
            assert!(r.closed.iter().all(|&c| c) && r.manifold.iter().all(|&m| m));
        }
    }
}

#[test]
fn crust_contains_every_curve_edge_at_epsilon_0_4() {
    for (k, curves) in cases(12, 31).into_iter().enumerate() {
        let f = FeatureSize::new(&curves).unwrap();
        for eps in [0.3, 0.35, 0.4] {
            let s = epsilon_sample_with(&curves, eps, &SampleOptions::default(), &f).unwrap();
            let r = edge_set(&crust(&s.points).unwrap());
            for e in ground_truth(&s) {
                assert!(r.contains(&e), "case {k} eps {eps}: curve edge {e:?} is in the crust");
            }
        }
    }
}

#[test]
fn nn_crust_is_exact_below_one_third() {
    for (k, curves) in cases(12, 41).into_iter().enumerate() {
        let f = FeatureSize::new(&curves).unwrap();
        for eps in [0.1, 0.25, 0.32] {
            let s = epsilon_sample_with(&curves, eps, &SampleOptions::default(), &f).unwrap();
            let r = nn_crust(&s.points).unwrap();
            assert_eq!(edge_set(&r), ground_truth(&s), "case {k} eps {eps}: NN-crust is the polygon");
        }
    }
}

#[test]
fn curve_neighbours_are_delaunay_neighbours_below_one() {
    for (k, curves) in cases(12, 51).into_iter().enumerate() {
        let f = FeatureSize::new(&curves).unwrap();
        for eps in [0.5, 0.8, 0.95] {
            let s = epsilon_sample_with(&curves, eps, &SampleOptions::default(), &f).unwrap();
            let t = triangulate(&s.points).unwrap();
            let mut delaunay = BTreeSet::new();
            for e in 0..t.triangles.len() {
                let (a, b) = (t.triangles[e], t.triangles[crustmesh::delaunay::next_halfedge(e)]);
                delaunay.insert((a.min(b), a.max(b)));
            }
            for e in ground_truth(&s) {
                assert!(delaunay.contains(&e), "case {k} eps {eps}: curve edge {e:?} is a Delaunay edge");
            }
        }
    }
}

#[test]
fn one_step_crust_equals_the_two_step_crust() {
    for (k, curves) in cases(10, 61).into_iter().enumerate() {
        let f = FeatureSize::new(&curves).unwrap();
        for eps in [0.2, 0.5, 1.0, 2.0] {
            let s = epsilon_sample_with(&curves, eps, &SampleOptions::default(), &f).unwrap();
            let one = crust(&s.points).unwrap();
            let two = crust_stages(&s.points).unwrap();
            assert_eq!(one.edges, two.result.edges, "case {k} eps {eps}");
            // The stages are consistent: kept + discarded = the Delaunay edges of the samples.
            let delaunay_edges = (3 * two.delaunay.len() + two.delaunay.hull.len()) / 2;
            assert_eq!(two.kept.len() / 2 + two.discarded.len() / 2, delaunay_edges);
            assert_eq!(two.combined_points.len(), s.points.len() + two.voronoi_vertices.len());
        }
    }
}

#[test]
fn on_point_clouds_the_one_step_crust_keeps_every_two_step_edge() {
    // Away from its domain (no curve, random points) the local test looks at the Voronoi vertices
    // around each edge only; it can keep an edge that a farther Voronoi vertex would remove, never
    // drop one.
    let mut rng = Rng(71);
    let mut extra = 0;
    let mut total = 0;
    for n in [5, 12, 40, 150, 600] {
        for _ in 0..4 {
            let points: Vec<f64> = (0..2 * n).map(|_| rng.next_f64()).collect();
            let one = edge_set(&crust(&points).unwrap());
            let two = edge_set(&crust_stages(&points).unwrap().result);
            assert!(two.is_subset(&one), "cloud {n}");
            extra += one.len() - two.len();
            total += two.len();
        }
    }
    assert!(extra * 20 < total, "rare: {extra} extra edges over {total}");
}

#[test]
fn lfs_of_ellipses_matches_the_closed_form() {
    // For the ellipse x = a cos t, y = b sin t (a > b), the inner medial axis is the segment
    // |x| <= a - b^2/a on the major axis and dominates lfs: lfs(t) = distance to that segment.
    for (a, b) in [(2.0, 1.0), (3.0, 0.5), (1.5, 1.2)] {
        let c = Curve::parametric(Shape::Ellipse { a, b }, 2000);
        let f = FeatureSize::new(std::slice::from_ref(&c)).unwrap();
        let end = a - b * b / a;
        let mut worst: f64 = 0.0;
        for i in 0..c.len() {
            let [x, y] = c.point(i);
            let px = x.clamp(-end, end);
            let truth = (x - px).hypot(y);
            worst = worst.max((f.at([x, y]) - truth).abs());
        }
        let smallest = b * b / a;
        eprintln!("ellipse {a} x {b}: lfs error {worst:.2e}, {:.2}% of the smallest lfs", 100.0 * worst / smallest);
        assert!(worst < 0.02 * smallest, "ellipse {a} x {b}: lfs error {worst} vs smallest lfs {smallest}");
    }
}

#[test]
fn a_one_sample_is_not_enough() {
    // The slides' warning, constructed: 1-samples of a five-petal rose, each as sparse as the
    // definition allows from its start, searched until one defeats both the crust and NN-crust
    // (they join samples that are not neighbours along the curve). The theorems need epsilon < 1.
    let shape = Shape::Rose { a: 0.5, k: 5 };
    let curve = Curve::parametric(shape, DENSE);
    let reference = [Curve::parametric(shape, 10 * DENSE)];
    let f = FeatureSize::new(&reference).unwrap();
    let dense = FeatureSize::new(std::slice::from_ref(&curve)).unwrap();
    let reference_lfs = f.along(&reference[0]);
    let mut found = None;
    'search: for target in [1.0, 0.99, 0.98, 0.97] {
        for start in (0..curve.len()).step_by(25) {
            let rotated: Vec<f64> = (0..curve.len()).flat_map(|k| curve.point((start + k) % curve.len())).collect();
            let rotated = Curve { points: rotated, closed: true };
            let options = SampleOptions { min_spacing: 0.0, safety: 1.0 };
            let s = epsilon_sample_with(std::slice::from_ref(&rotated), target, &options, &dense).unwrap();
            // The cheap conditions first; the sample's epsilon (against the fine reference) last.
            let truth = ground_truth(&s);
            if edge_set(&crust(&s.points).unwrap()) == truth || edge_set(&nn_crust(&s.points).unwrap()) == truth {
                continue;
            }
            let eps = achieved_epsilon(&s.points, &reference[0], &reference_lfs);
            if eps <= 1.0 {
                let by_library = sampling_epsilon_with(&s.points, &reference, &f).unwrap();
                assert!((by_library - eps).abs() <= 1e-12 * eps, "{by_library} {eps}");
                found = Some((target, start, eps));
                break 'search;
            }
        }
    }
    let (target, start, eps) = found.expect("a 1-sample that both reconstructions get wrong");
    eprintln!("a {eps:.3}-sample (asked {target}, from vertex {start}) defeats the crust and NN-crust");
}

#[test]
fn bad_input_gives_errors_or_documented_results() {
    assert!(crust(&[0.0, 0.0, f64::NAN, 1.0]).is_err());
    assert!(nn_crust(&[0.0, 0.0, 1.0]).is_err());
    assert_eq!(crust(&[]).unwrap().edge_count(), 0);
    // Two points: one edge; collinear points: the chain along the line.
    assert_eq!(crust(&[0.0, 0.0, 1.0, 0.0]).unwrap().edges, vec![0, 1]);
    let line = crust(&[0.0, 0.0, 2.0, 0.0, 1.0, 0.0]).unwrap();
    assert_eq!(line.curves, vec![vec![0, 2, 1]]);
    assert_eq!((line.closed[0], line.manifold[0]), (false, true));
    // Duplicates: the copy is in no edge.
    let dup = nn_crust(&[0.0, 0.0, 1.0, 0.0, 0.0, 1.0, 1.0, 0.0]).unwrap();
    assert!(dup.edges.iter().all(|&v| v != 3));
    // Noisy samples still give a valid edge set, with the broken parts flagged.
    let mut rng = Rng(5);
    let noisy: Vec<f64> = (0..200)
        .flat_map(|i| {
            let t = i as f64 / 200.0 * std::f64::consts::TAU;
            let r = 1.0 + 0.15 * (rng.next_f64() - 0.5);
            [r * t.cos(), r * t.sin()]
        })
        .collect();
    for r in [crust(&noisy).unwrap(), nn_crust(&noisy).unwrap()] {
        let covered: usize = r.curves.iter().map(|c| c.len()).sum();
        assert!(covered <= 200);
        assert_eq!(r.curves.len(), r.closed.len());
        assert_eq!(r.curves.len(), r.manifold.len());
    }
    assert!(epsilon_sample(
        &[Curve::parametric(Shape::Ellipse { a: 1.0, b: 1.0 }, 100)],
        0.0,
        &SampleOptions::default()
    )
    .is_err());
}
