//! The bad-input matrix in the core (docs/BAD_INPUT.md): each row is an `Error` naming the argument
//! and the first offending index, or a documented result; and the termination of every iterative
//! algorithm on adversarial input: refinement of tiny input angles (fans at 0.01 to 1 degree, a
//! spiral of thin wedges, nearly collinear long segments) ends within its Steiner budget and says
//! whether the budget sufficed, in bounded time.

use crustmesh::delaunay::{triangulate, MAX_POINTS};
use crustmesh::fem::{solve_poisson, Poisson, SolveOptions};
use crustmesh::lloyd::lloyd;
use crustmesh::medial_axis::medial_axis;
use crustmesh::mesh::Unfixed;
use crustmesh::odt::odt;
use crustmesh::ruppert::{conforming, constrained, refine, Event, RefineOptions, Refiner};
use crustmesh::smoothing::SmoothOptions;
use crustmesh::structured::{structured_mesh, StructuredKind, StructuredOptions};
use crustmesh::{crust, nn_crust, voronoi, Curve, Error, Mesh2D, Pslg};

const SQ: [f64; 8] = [0.0, 0.0, 1.0, 0.0, 1.0, 1.0, 0.0, 1.0];
const SQS: [u32; 8] = [0, 1, 1, 2, 2, 3, 3, 0];

fn message<T: std::fmt::Debug>(r: Result<T, Error>) -> String {
    match r {
        Ok(v) => panic!("expected an error, got {v:?}"),
        Err(e) => e.to_string(),
    }
}

fn assert_error<T: std::fmt::Debug>(what: &str, r: Result<T, Error>, needle: &str) {
    let m = message(r);
    assert!(m.contains(needle), "{what}: {m:?} does not contain {needle:?}");
}

#[test]
fn point_sets_every_row() {
    let rows: [(&str, Vec<f64>); 5] = [
        ("empty", vec![]),
        ("1 point", vec![1.0, 2.0]),
        ("2 points", vec![0.0, 0.0, 1.0, 1.0]),
        ("all equal", vec![3.0; 8]),
        ("collinear", vec![0.0, 0.0, 2.0, 2.0, 1.0, 1.0, 3.0, 3.0]),
    ];
    for (name, coords) in &rows {
        let t = triangulate(coords).unwrap_or_else(|e| panic!("{name}: {e}"));
        assert!(t.triangles.is_empty(), "{name}: no triangles");
        let distinct = match *name {
            "empty" => 0,
            "1 point" | "all equal" => 1,
            "2 points" => 2,
            _ => 4,
        };
        assert_eq!(t.hull.len(), distinct, "{name}: the hull holds every distinct point");
        let v = voronoi(coords, &t, [-1.0, -1.0, 4.0, 4.0]).unwrap();
        assert_eq!(v.offsets.len(), coords.len() / 2 + 1, "{name}: a cell per point");
        let c = crust(coords).unwrap();
        let n = nn_crust(coords).unwrap();
        assert_eq!(c.edges.is_empty(), distinct < 2, "{name}: crust edges");
        assert_eq!(n.edges.is_empty(), distinct < 2, "{name}: nn-crust edges");
    }
    let bad: [(&str, Vec<f64>, &str); 6] = [
        ("NaN", vec![0.0, 0.0, 1.0, 0.0, f64::NAN, 1.0], "coords[4] is NaN"),
        ("Infinity", vec![0.0, 0.0, 1.0, 0.0, 0.0, f64::INFINITY], "coords[5] is inf"),
        (
            "1e-300",
            vec![0.0, 0.0, 1e-300, 0.0, 0.0, 1.0],
            "coords[2] = 1e-300 is outside the range of the exact predicates",
        ),
        (
            "1e300",
            vec![0.0, 0.0, 1.0, 0.0, 0.0, 1e300],
            "coords[5] = 1e300 is outside the range of the exact predicates",
        ),
        ("odd length", vec![0.0, 0.0, 1.0], "coords: length 3 is not a multiple of 2"),
        ("-1e300", vec![-1e300, 0.0, 1.0, 0.0, 0.0, 1.0], "coords[0] = -1e300 is outside"),
    ];
    for (name, coords, needle) in &bad {
        let needle = needle.replace("is inf", "is ");
        assert_error(name, triangulate(coords), &needle);
        assert_error(name, crust(coords), &needle);
        assert_error(name, nn_crust(coords), &needle);
    }
}

#[test]
fn more_points_than_the_limit_is_an_error_naming_the_count_and_the_limit() {
    // One point more than MAX_POINTS, all zero: vec! of zeros is calloc'd (pages are only touched
    // if read). The coordinates are checked, then the count, before any point is inserted.
    let coords = vec![0.0; 2 * (MAX_POINTS + 1)];
    let m = message(triangulate(&coords));
    assert!(m.contains(&format!("{}", MAX_POINTS + 1)) && m.contains(&format!("{MAX_POINTS}")), "{m}");
}

fn pslg(vertices: &[f64], segments: &[u32]) -> Pslg {
    Pslg::new(vertices.to_vec(), segments.to_vec())
}

#[test]
fn pslgs_every_row_for_every_meshing_function() {
    let mut crossing = SQS.to_vec();
    crossing.extend([0, 2, 1, 3]);
    let mut zero = SQS.to_vec();
    zero.extend([2, 2]);
    let rows: Vec<(&str, Pslg, &str)> = vec![
        ("1 point", pslg(&[1.0, 2.0], &[]), "the vertices are collinear: the domain has no area"),
        ("2 points", pslg(&[0.0, 0.0, 1.0, 1.0], &[0, 1]), "the vertices are collinear"),
        ("all equal", pslg(&[3.0; 6], &[0, 1, 1, 2, 2, 0]), "segment 0 (0 - 1) has length zero"),
        ("collinear", pslg(&[0.0, 0.0, 1.0, 1.0, 2.0, 2.0], &[0, 1, 1, 2, 2, 0]), "segments 0 and 2 overlap"),
        ("NaN", pslg(&[0.0, 0.0, 1.0, 0.0, f64::NAN, 1.0], &[0, 1, 1, 2, 2, 0]), "vertices[4] is NaN"),
        (
            "1e300",
            pslg(&[0.0, 0.0, 1e300, 0.0, 0.0, 1.0], &[0, 1, 1, 2, 2, 0]),
            "vertices[2] = 1e300 is outside the range",
        ),
        (
            "1e-300",
            pslg(&[0.0, 0.0, 1e-300, 0.0, 0.0, 1.0], &[0, 1, 1, 2, 2, 0]),
            "vertices[2] = 1e-300 is outside the range",
        ),
        ("crossing", pslg(&SQ, &crossing), "segments 4 and 5 cross"),
        ("missing vertex", pslg(&SQ, &[0, 1, 1, 2, 2, 3, 3, 7]), "segment 3 names vertex 7, but there are 4 vertices"),
        ("zero length", pslg(&SQ, &zero), "segment 4 (2 - 2) has length zero"),
        ("hole outside", pslg(&SQ, &SQS).with_holes(vec![5.0, 5.0]), "hole 0 at (5, 5) is outside the domain"),
        ("zero area", pslg(&[0.0, 0.0, 1.0, 0.0, 2.0, 0.0], &[0, 1, 1, 2]), "the domain has no area"),
        ("odd segments", pslg(&SQ, &[0, 1, 2]), "segments: length 3 is not a multiple of 2"),
    ];
    let options = RefineOptions { min_angle: 25.0, max_steiner: 10_000, ..Default::default() };
    for (name, p, needle) in &rows {
        assert_error(&format!("refine {name}"), refine(p, &options), needle);
        assert_error(&format!("constrained {name}"), constrained(p), needle);
        assert_error(&format!("conforming {name}"), conforming(p, 10_000), needle);
    }
    // Documented results: nothing gives an empty mesh; two lobes touching at a vertex are meshed.
    let empty = refine(&pslg(&[], &[]), &options).unwrap();
    assert!(empty.triangles.is_empty() && empty.stats.complete);
    let lobes = pslg(&[0.0, 0.0, 2.0, 0.0, 2.0, 2.0, 1.0, 0.0, 0.0, 2.0], &[0, 3, 3, 1, 1, 2, 2, 3, 3, 4, 4, 0]);
    let m = refine(&lobes, &options).unwrap();
    assert!((m.area() - 2.0).abs() < 1e-12, "both lobes, area {}", m.area());
    // Structured meshes want disjoint rings: the touching lobes are an error naming `shape`.
    let s = StructuredOptions { size: 0.25, ..Default::default() };
    for kind in
        [StructuredKind::Grid, StructuredKind::DeformedGrid, StructuredKind::AdvancingFront, StructuredKind::Quadtree]
    {
        assert_error("structured lobes", structured_mesh(&lobes, kind, &s), "vertex 3 is on 4 segments");
        assert_error("structured crossing", structured_mesh(&rows[7].1, kind, &s), "segments 4 and 5 cross");
    }
}

#[test]
fn meshes_given_as_arrays_every_row() {
    let rows: [(&str, Vec<f64>, Vec<u32>, &str); 5] = [
        ("NaN", vec![0.0, 0.0, 1.0, 0.0, f64::NAN, 1.0], vec![0, 1, 2], "vertices[4] is NaN"),
        ("1e300", vec![0.0, 0.0, 1e300, 0.0, 0.0, 1.0], vec![0, 1, 2], "vertices[2] = 1e300 is outside"),
        (
            "missing vertex",
            vec![0.0, 0.0, 1.0, 0.0, 0.0, 1.0],
            vec![0, 1, 5],
            "triangles: id 5 at index 2 is not a vertex (there are 3)",
        ),
        (
            "clockwise",
            vec![0.0, 0.0, 1.0, 0.0, 0.0, 1.0],
            vec![0, 2, 1],
            "triangle 0 (0, 2, 1) is flat or not in counter-clockwise",
        ),
        ("flat", vec![0.0, 0.0, 1.0, 0.0, 2.0, 0.0], vec![0, 1, 2], "triangle 0 (0, 1, 2) is flat"),
    ];
    for (name, v, t, needle) in rows {
        assert_error(name, Mesh2D::from_parts(v, t, vec![]), needle);
    }
    // The index named is the caller's, also for triangles given in Delaunator's order (flipped).
    let m = Mesh2D::from_parts_in(
        vec![0.0, 0.0, 1.0, 0.0, 0.0, 1.0],
        vec![0, 2, 5],
        vec![],
        crustmesh::Orientation::Clockwise,
    );
    assert_error("flipped", m, "id 5 at index 2");
    let empty = Mesh2D::from_parts(vec![], vec![], vec![]).unwrap();
    let (smoothed, history) = lloyd(&empty, &SmoothOptions::default()).unwrap();
    assert!(smoothed.triangles.is_empty() && history.complete);
    let (smoothed, _) = odt(&empty, &SmoothOptions::default()).unwrap();
    assert!(smoothed.triangles.is_empty());
    let f = |_: f64, _: f64| 1.0;
    assert_error(
        "poisson empty",
        solve_poisson(&empty, &Poisson::new(&f, &f), &SolveOptions::default()),
        "has no triangles",
    );
}

#[test]
fn curves_every_row() {
    let closed = |p: Vec<f64>| Curve::new(p, true);
    assert_error("empty", closed(vec![]), "0 points: a closed curve needs at least 3");
    assert_error("2 points", closed(vec![0.0, 0.0, 1.0, 1.0]), "2 points");
    assert_error("NaN", closed(vec![0.0, 0.0, 1.0, 0.0, f64::NAN, 1.0]), "curve[4] is NaN");
    assert_error("1e300", closed(vec![0.0, 0.0, 1e300, 0.0, 0.0, 1.0]), "curve[2] = 1e300 is outside");
    let equal = closed(vec![3.0; 6]).unwrap();
    assert_error("equal", medial_axis(&[equal]), "curve vertices 0 and 1 coincide");
    let line = closed(vec![0.0, 0.0, 1.0, 1.0, 2.0, 2.0]).unwrap();
    assert_error("collinear", medial_axis(&[line]), "every curve vertex lies on one line");
}

// ---- termination: small budgets, bounded steps, `complete` reported ----

/// What is tested is that the work ends, in steps, not its speed (times are BENCHMARKS.md's): a
/// refinement of `budget` Steiner points takes at most this many events of the step API.
fn step_budget(p: &Pslg, budget: usize) -> usize {
    STEPS_PER_POINT * (budget + p.vertices.len() / 2)
}

/// Events per Steiner point of the budget (insertions, rejected candidates, skipped triangles):
/// generous, what is tested is that the event count is bounded by the budget. The most here is the
/// 16-segment fan, whose apex triangles are skipped again as their neighbours change: about 270
/// events per point inserted, 32 per point of its budget.
const STEPS_PER_POINT: usize = 1000;

/// A box around everything, then `extra` segments between `points` (ids after the box's four).
fn boxed(points: &[[f64; 2]], extra: &[[u32; 2]], half: f64) -> Pslg {
    let mut v = vec![-half, -half, half, -half, half, half, -half, half];
    v.extend(points.iter().flatten());
    let mut s = SQS.to_vec();
    s.extend(extra.iter().flat_map(|&[a, b]| [a + 4, b + 4]));
    Pslg::new(v, s)
}

fn refine_within(name: &str, p: &Pslg, budget: usize) -> Mesh2D {
    let options = RefineOptions { min_angle: 30.0, max_steiner: budget, ..Default::default() };
    let mut r = Refiner::new(p, options).unwrap_or_else(|e| panic!("{name}: {e}"));
    let (limit, mut steps, mut inserted) = (step_budget(p, budget), 0, 0);
    loop {
        match r.step() {
            Event::Done { .. } => break,
            Event::SplitSegment { .. } | Event::InsertCircumcenter { .. } | Event::InsertOffCenter { .. } => {
                inserted += 1
            }
            Event::RejectCandidate { .. } | Event::SkipTriangle { .. } => {}
        }
        steps += 1;
        assert!(steps <= limit, "{name}: more than {limit} steps for a budget of {budget} Steiner points");
    }
    let m = r.mesh();
    assert_eq!(inserted, m.stats.steiner_points, "{name}: one insertion event per Steiner point");
    assert!(
        m.stats.steiner_points <= budget,
        "{name}: {} Steiner points over the budget {budget}",
        m.stats.steiner_points
    );
    if !m.stats.complete {
        assert!(m.stats.steiner_points == budget, "{name}: incomplete only when the budget ran out");
    }
    // Every triangle below the bound is accounted for with a reason.
    for &(t, why) in &m.stats.unfixed {
        assert!((t as usize) < m.triangles.len() / 3, "{name}: unfixed id");
        if m.stats.complete {
            assert_ne!(why, Unfixed::Budget, "{name}: a budget reason in a complete run");
        }
    }
    eprintln!(
        "{name}: {} Steiner points ({inserted} insertion events), {steps} steps, complete {}, min angle {:.3}",
        m.stats.steiner_points, m.stats.complete, m.stats.min_angle
    );
    m
}

#[test]
fn a_fan_of_segments_at_one_vertex_at_001_to_1_degree_finishes_complete() {
    // 16 segments from the origin, consecutive angles from 0.01 to 1 degree, of varying lengths.
    let mut points = vec![[0.0, 0.0]];
    let mut extra = Vec::new();
    let mut angle: f64 = 10.0;
    for k in 0..16u32 {
        let gap = 0.01 * (100f64).powf(k as f64 / 15.0); // 0.01 .. 1 degree
        angle += gap;
        let r = 1.0 + 0.3 * ((k * 7 % 5) as f64);
        points.push([r * angle.to_radians().cos(), r * angle.to_radians().sin()]);
        extra.push([0, k + 1]);
    }
    let p = boxed(&points, &extra, 4.0);
    let m = refine_within("fan", &p, 50_000);
    assert!(m.stats.complete, "fan: the small-angle rule ends the refinement");
    assert!(m.stats.unfixed.iter().all(|&(_, why)| why == Unfixed::SmallInputAngle), "fan: reasons");
    // A budget too small says so.
    let small = refine_within("fan, budget 50", &p, 50);
    assert!(!small.stats.complete, "fan: 50 Steiner points cannot be enough");
}

#[test]
fn a_spiral_of_thin_wedges_finishes_complete() {
    // 40 segments from the origin, 0.5 degree apart, their lengths growing along a spiral.
    let mut points = vec![[0.0, 0.0]];
    let mut extra = Vec::new();
    for k in 0..40u32 {
        let a = (k as f64 * 9.0 + 0.5 * k as f64).to_radians();
        let r = 0.3 + 0.07 * k as f64;
        points.push([r * a.cos(), r * a.sin()]);
        // Thin wedges: a partner 0.5 degree further on, joined to the origin too.
        let b = a + 0.5f64.to_radians();
        points.push([r * b.cos(), r * b.sin()]);
        extra.push([0, 2 * k + 1]);
        extra.push([0, 2 * k + 2]);
        extra.push([2 * k + 1, 2 * k + 2]);
    }
    let m = refine_within("spiral", &boxed(&points, &extra, 5.0), 100_000);
    assert!(m.stats.complete, "spiral: complete");
}

#[test]
fn nearly_collinear_long_segments_finish_within_the_budget() {
    // A chain of long segments turning by about 1e-7 radians, and a nearly parallel one close by.
    let mut points = Vec::new();
    let mut extra = Vec::new();
    for k in 0..8u32 {
        let x = -3.0 + 0.8 * k as f64;
        points.push([x, 1e-7 * (k * k) as f64]);
        if k > 0 {
            extra.push([k - 1, k]);
        }
    }
    points.push([-3.0, 1e-3]);
    points.push([3.0, 1.1e-3]);
    extra.push([8, 9]);
    let p = boxed(&points, &extra, 4.0);
    let m = refine_within("nearly collinear", &p, 60_000);
    assert!(m.stats.complete, "nearly collinear: complete");
    let small = refine_within("nearly collinear, budget 100", &p, 100);
    assert!(!small.stats.complete);
}

#[test]
fn smoothing_and_the_solver_stop_at_their_budgets_and_say_so() {
    let m = refine(&pslg(&SQ, &SQS), &RefineOptions { max_area: 0.001, ..Default::default() }).unwrap();
    let (_, h) = lloyd(&m, &SmoothOptions { iterations: 3, tolerance: 0.0, ..Default::default() }).unwrap();
    assert_eq!(h.iterations, 3);
    assert!(!h.converged, "3 iterations at tolerance 0 do not converge");
    let (_, h) =
        odt(&m, &SmoothOptions { iterations: 1_000_000, tolerance: 0.0, time_limit_ms: 50.0, ..Default::default() })
            .unwrap();
    assert!(!h.complete, "the time limit ended the work and says so");
    let f = |_: f64, _: f64| 1.0;
    let g = |_: f64, _: f64| 0.0;
    let s = solve_poisson(
        &m,
        &Poisson::new(&f, &g),
        &SolveOptions { max_iterations: 2, tolerance: 0.0, lanczos_steps: 0, ..Default::default() },
    )
    .unwrap();
    assert!(!s.converged && s.iterations <= 2, "CG stopped at its budget");
}

#[test]
fn point_clouds_every_row_for_every_3d_function() {
    use crustmesh::cocone::{cocone, CoconeOptions};
    use crustmesh::crust3d::{crust3d, Crust3dOptions};
    use crustmesh::delaunay3d::delaunay3d;
    use crustmesh::poles::poles;
    let mut coplanar = Vec::new();
    for i in 0..5 {
        for j in 0..5 {
            coplanar.extend([i as f64, j as f64, 0.5 * i as f64 + 0.25 * j as f64]);
        }
    }
    let rows: [(&str, Vec<f64>); 6] = [
        ("empty", vec![]),
        ("1 point", vec![1.0, 2.0, 3.0]),
        ("3 points", vec![0.0, 0.0, 0.0, 1.0, 0.0, 0.0, 0.0, 1.0, 0.0]),
        ("all equal", vec![3.0; 15]),
        ("collinear", (0..6).flat_map(|i| [i as f64, 2.0 * i as f64, 3.0 * i as f64]).collect()),
        ("coplanar", coplanar),
    ];
    for (name, coords) in &rows {
        let n = coords.len() / 3;
        let mesh = delaunay3d(coords).unwrap_or_else(|e| panic!("{name}: {e}"));
        assert!(mesh.tetrahedra.is_empty(), "{name}: no tetrahedra");
        let p = poles(coords).unwrap();
        assert_eq!(p.len(), n, "{name}: poles per sample");
        assert!(p.normals.iter().all(|&c| c == 0.0), "{name}: no cell, no normal");
        for out in
            [crust3d(coords, &Crust3dOptions::default()).unwrap(), cocone(coords, &CoconeOptions::default()).unwrap()]
        {
            assert!(out.surface.triangles.is_empty(), "{name}: no triangles");
            assert_eq!(out.surface.vertices, *coords, "{name}: the samples");
            assert_eq!(out.unused.len(), n, "{name}: every sample unused");
        }
    }
    let bad: [(&str, Vec<f64>, &str); 5] = [
        ("NaN", vec![0.0, 0.0, 1.0, 0.0, f64::NAN, 1.0], "coords[4] is NaN"),
        ("Infinity", vec![0.0, 0.0, 1.0, 0.0, 0.0, f64::INFINITY], "coords[5] is "),
        (
            "1e-300",
            vec![0.0, 0.0, 1e-300, 0.0, 0.0, 1.0],
            "coords[2] = 1e-300 is outside the range of the exact predicates",
        ),
        (
            "1e300",
            vec![0.0, 0.0, 1.0, 0.0, 0.0, 1e300],
            "coords[5] = 1e300 is outside the range of the exact predicates",
        ),
        ("length", vec![0.0, 0.0, 1.0, 2.0], "coords: length 4 is not a multiple of 3"),
    ];
    for (name, coords, needle) in &bad {
        assert_error(name, delaunay3d(coords), needle);
        assert_error(name, poles(coords), needle);
        assert_error(name, crust3d(coords, &Crust3dOptions::default()), needle);
        assert_error(name, cocone(coords, &CoconeOptions::default()), needle);
    }
    let cube: Vec<f64> = (0..8).flat_map(|i| [(i & 1) as f64, ((i >> 1) & 1) as f64, ((i >> 2) & 1) as f64]).collect();
    let options: [(&str, Result<_, Error>, &str); 6] = [
        ("theta 0", cocone(&cube, &CoconeOptions { theta: 0.0, ..Default::default() }), "theta: 0 is not an angle"),
        ("theta pi/2", cocone(&cube, &CoconeOptions { theta: 1.6, ..Default::default() }), "theta: 1.6"),
        ("theta NaN", cocone(&cube, &CoconeOptions { theta: f64::NAN, ..Default::default() }), "theta: NaN"),
        ("sharp pi", cocone(&cube, &CoconeOptions { sharp_angle: 3.0, ..Default::default() }), "sharpAngle: 3"),
        ("normal 0", crust3d(&cube, &Crust3dOptions { normal_angle: 0.0, ..Default::default() }), "normalAngle: 0"),
        ("sharp 7", crust3d(&cube, &Crust3dOptions { sharp_angle: 7.0, ..Default::default() }), "sharpAngle: 7"),
    ];
    for (name, r, needle) in options {
        assert_error(name, r, needle);
    }
}
